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


class QuadraticWarp:
    """Source coordinates of a reference grid as quadratics in height.

    Args:
        ref_rpc, src_rpc: the two RPCs (for the grids being matched, i.e. cropped/scaled).
        shape: (rows, cols) of the reference grid.
        h_lo, h_hi: the height range (m) the quadratics must serve.
    """

    def __init__(self, ref_rpc: RPCModel, src_rpc: RPCModel, shape: tuple[int, int],
                 h_lo: float, h_hi: float) -> None:
        rows, cols = shape
        r, c = np.meshgrid(np.arange(rows, dtype=np.float64), np.arange(cols, dtype=np.float64),
                           indexing="ij")
        self.nodes = np.array([h_lo, 0.5 * (h_lo + h_hi), h_hi], dtype=np.float64)
        qc, qr = [], []
        for h in self.nodes:
            lon, lat = ref_rpc.localize(c, r, np.full_like(c, h))
            sc, sr = src_rpc.project(lon, lat, np.full_like(c, h))
            qc.append(sc)
            qr.append(sr)
        self.qc = np.stack(qc).astype(np.float64)  # (3, rows, cols)
        self.qr = np.stack(qr).astype(np.float64)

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
        """The same on torch tensors: ``h`` (..., rows, cols) → (col, row) float32 tensors."""
        import torch

        qc = torch.as_tensor(self.qc, dtype=torch.float64, device=device or h.device)
        qr = torch.as_tensor(self.qr, dtype=torch.float64, device=device or h.device)
        w = self.weights(h.to(torch.float64))
        col = w[0] * qc[0] + w[1] * qc[1] + w[2] * qc[2]
        row = w[0] * qr[0] + w[1] * qr[1] + w[2] * qr[2]
        return col.to(torch.float32), row.to(torch.float32)
