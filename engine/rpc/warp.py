"""RPC warping of source images onto a reference grid at height hypotheses.

For a reference pixel p and a height h the source pixel is
q(p, h) = P_src(L_ref(p, h), h), with L the RPC localization and P the
projection.  q is very nearly a quadratic function of h for every p (the RPC
is cubic in h with tiny higher terms over a height range), so q is computed
exactly at three heights and interpolated (Lagrange) for every plane: the
plane sweep then costs three localizations instead of one per plane.  The
interpolation error is checked against exact values by the tests.

Pixel convention: RPC native ((0, 0) = centre of the top-left pixel), which
``grid_sample(align_corners=True)`` matches exactly.
"""
from __future__ import annotations

import numpy as np

from .model import RPCModel


def lagrange_weights(nodes, h):
    """The three quadratic Lagrange basis weights at heights ``h`` (numpy or torch) for the
    node heights ``nodes`` (h0, h1, h2): q(h) = w0 q(h0) + w1 q(h1) + w2 q(h2)."""
    h0, h1, h2 = (float(v) for v in nodes)
    w0 = (h - h1) * (h - h2) / ((h0 - h1) * (h0 - h2))
    w1 = (h - h0) * (h - h2) / ((h1 - h0) * (h1 - h2))
    w2 = (h - h0) * (h - h1) / ((h2 - h0) * (h2 - h1))
    return w0, w1, w2


#: lattice step (pixels) of the exact RPC evaluations; between them the mapping is interpolated
#: bilinearly (at a fixed height the image-to-image mapping is smooth to ~1e-7 px / px², so the
#: interpolation costs < 1e-5 px; the network's :class:`..network.warping.PairWarp` does the same)
LATTICE = 8


def lattice_nodes(n: int) -> int:
    """Lattice positions (every :data:`LATTICE`-th, the last included) along a side of ``n``
    pixels; ``n`` itself where the lattice would not be coarser."""
    return min(n, -(-(n - 1) // LATTICE) + 1)


def quadratic_coefficients(q):
    """(q1, a, b) of q(t) = q1 + t (a + b t) through the values ``q[..., k, :, :]`` at t = −1, 0, +1
    (k = 0, 1, 2: the nodes equally spaced; numpy or torch)."""
    q0, q1, q2 = q[..., 0, :, :], q[..., 1, :, :], q[..., 2, :, :]
    return q1, 0.5 * (q2 - q0), 0.5 * (q0 + q2) - q1


def _linear_interpolation_matrix(n: int, nodes: int) -> np.ndarray:
    """(n, nodes) weights that interpolate values at ``nodes`` equally spaced positions over
    0 … n − 1 (both ends included) linearly onto the n integer positions."""
    x = np.arange(n, dtype=np.float64) * (nodes - 1) / max(n - 1, 1)
    i = np.minimum(np.floor(x).astype(int), nodes - 2) if nodes > 1 else np.zeros(n, int)
    f = x - i
    m = np.zeros((n, nodes), dtype=np.float64)
    m[np.arange(n), i] = 1.0 - f
    if nodes > 1:
        m[np.arange(n), i + 1] += f
    return m


class QuadraticWarp:
    """Source coordinates of a reference grid as quadratics in height.

    The mapping is exact at three node heights on a lattice of every :data:`LATTICE`-th pixel
    (the last row and column included) and bilinear between the lattice's pixels.

    Args:
        ref_rpc, src_rpc: the two RPCs (for the grids being matched, i.e. cropped/scaled).
        shape: (rows, cols) of the reference grid.
        h_lo, h_hi: the height range (m) the quadratics must serve.
    """

    def __init__(self, ref_rpc: RPCModel, src_rpc: RPCModel, shape: tuple[int, int],
                 h_lo: float, h_hi: float) -> None:
        rows, cols = shape
        nr, nc = lattice_nodes(rows), lattice_nodes(cols)
        r, c = np.meshgrid(np.linspace(0, rows - 1, nr), np.linspace(0, cols - 1, nc), indexing="ij")
        self.nodes = np.array([h_lo, 0.5 * (h_lo + h_hi), h_hi], dtype=np.float64)
        qc, qr = [], []
        for h in self.nodes:
            lon, lat = ref_rpc.localize(c, r, np.full_like(c, h))
            sc, sr = src_rpc.project(lon, lat, np.full_like(c, h))
            qc.append(sc)
            qr.append(sr)
        mr, mc = _linear_interpolation_matrix(rows, nr), _linear_interpolation_matrix(cols, nc)
        self.qc = mr @ np.stack(qc).astype(np.float64) @ mc.T  # (3, rows, cols)
        self.qr = mr @ np.stack(qr).astype(np.float64) @ mc.T

    def parallax_rate(self) -> float:
        """Median image displacement in the source per metre of height (pixels / m)."""
        dc = (self.qc[2] - self.qc[0]) / (self.nodes[2] - self.nodes[0])
        dr = (self.qr[2] - self.qr[0]) / (self.nodes[2] - self.nodes[0])
        return float(np.median(np.hypot(dc, dr)))

    def weights(self, h):
        """Lagrange basis weights (3, ...) at heights ``h`` (numpy or torch)."""
        return lagrange_weights(self.nodes, h)

    def __call__(self, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Source (col, row) for heights ``h`` of shape (..., rows, cols) (numpy float64)."""
        w = self.weights(np.asarray(h, dtype=np.float64))
        col = w[0] * self.qc[0] + w[1] * self.qc[1] + w[2] * self.qc[2]
        row = w[0] * self.qr[0] + w[1] * self.qr[1] + w[2] * self.qr[2]
        return col, row

    def torch(self, h, device=None):
        """The same on torch tensors: ``h`` (..., rows, cols) → (col, row) float32 tensors.

        With the nodes equally spaced, q(t) = q1 + t (q2 − q0) / 2 + t² (q0 + q2 − 2 q1) / 2 for
        t = (h − h1) / (h2 − h1): two coefficients a pixel in float32 (a few 1e-5 px at a
        thousand pixels, what a float32 coordinate holds anyway)."""
        col, row, _, _ = self._quadratics(h, device)
        return col, row

    def torch_with_rate(self, h, device=None):
        """(col, row, ∂col/∂h, ∂row/∂h) of :meth:`torch` at heights ``h``: the source pixels
        and how fast they move along the ray (pixels per metre), float32 tensors."""
        col, row, t, (_, a, b) = self._quadratics(h, device)
        half = np.float32(self.nodes[2] - self.nodes[1])
        return col, row, (a[0] + 2 * b[0] * t) / half, (a[1] + 2 * b[1] * t) / half

    def _quadratics(self, h, device):
        """(col, row, t, (q1, a, b)) at heights ``h``: the float32 coefficients
        (:func:`quadratic_coefficients`, on the device, cached) and t = (h − h1) / (h2 − h1)."""
        import torch

        dev = device or h.device
        if getattr(self, "_poly", None) is None or self._poly[0].device != torch.device(dev):
            q = np.stack([self.qc, self.qr])  # (2, 3, rows, cols)
            self._poly = tuple(torch.as_tensor(v, dtype=torch.float32, device=dev) for v in quadratic_coefficients(q))
        q1, a, b = self._poly
        t = (h.to(torch.float32) - np.float32(self.nodes[1])) / np.float32(self.nodes[2] - self.nodes[1])
        return q1[0] + t * (a[0] + b[0] * t), q1[1] + t * (a[1] + b[1] * t), t, self._poly
