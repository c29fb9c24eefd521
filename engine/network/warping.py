"""Differentiable RPC warping of source features onto the reference grid (paper 2.2.1).

For a reference pixel p (full-resolution coordinates) and a height h, the
source pixel is q(p, h) = P_src(L_ref(p, h), h): L the reference RPC's
localization, P the source RPC's projection, both through the torch RPC
engine in float64.  Over a height range q is, to far below a hundredth of a
pixel, a quadratic in h (the RPC is a ratio of cubics with tiny higher terms),
so q is computed exactly at three node heights and interpolated (Lagrange)
for every plane and pixel, including the per-pixel planes of stage 2.

Pixel convention: RPC native ((0, 0) = centre of the top-left pixel).  A
feature map of stride s holds full-resolution pixel s·i at index i, so its
continuous coordinate is q / s and ``grid_sample(align_corners=True)`` reads
it exactly (normalised x = 2 (q / s) / (W − 1) − 1; SatMVS's code is half a
pixel off here).  This is the RPC "scaled for the 1/4 stage" about the
top-left pixel centre.
"""
from __future__ import annotations

import math
from typing import Sequence

import torch
import torch.nn.functional as F

from ..rpc import RPCModel
from ..rpc.warp import lagrange_weights, lattice_nodes, quadratic_coefficients


class PairWarp:
    """Source coordinates of a strided reference grid as quadratics in height.

    Args:
        ref_rpc, src_rpc: RPCs of the reference and source images (full resolution).
        grid_hw: (rows, cols) of the strided reference grid; its pixel (i, j) is the
            full-resolution reference pixel (stride·i, stride·j).
        stride: reference grid stride in full-resolution pixels (4 for stage 1, 1 for stage 2).
        h_lo, h_hi: heights (m) the quadratics must serve (planes may lie a little outside).
    """

    def __init__(self, ref_rpc: RPCModel, src_rpc: RPCModel, grid_hw: tuple[int, int], stride: int,
                 h_lo: float, h_hi: float, device: torch.device) -> None:
        rows, cols = grid_hw
        # the exact mapping is evaluated on a lattice of every LATTICE-th grid pixel (last row and
        # column included, :func:`..rpc.warp.lattice_nodes`) and interpolated bilinearly: at a fixed
        # height the image-to-image mapping is smooth to ~1e-7 px / px², so this costs < 1e-5 px
        # (checked by the tests)
        nr, nc = lattice_nodes(rows), lattice_nodes(cols)
        r = torch.linspace(0, rows - 1, nr, dtype=torch.float64, device=device) * stride
        c = torch.linspace(0, cols - 1, nc, dtype=torch.float64, device=device) * stride
        r, c = torch.meshgrid(r, c, indexing="ij")
        self.nodes = (float(h_lo), 0.5 * (h_lo + h_hi), float(h_hi))
        qc, qr = [], []
        for h in self.nodes:
            hh = torch.full_like(c, h)
            lon, lat = ref_rpc.localize(c, r, hh)
            sc, sr = src_rpc.project(lon, lat, hh)
            qc.append(sc)
            qr.append(sr)
        q = torch.stack(qc + qr)[None]  # (1, 6, nr, nc) full-resolution source pixels
        if (nr, nc) != (rows, cols):
            q = F.interpolate(q, size=(rows, cols), mode="bilinear", align_corners=True)
        self.qc = q[0, :3].contiguous()  # (3, rows, cols) float64
        self.qr = q[0, 3:].contiguous()

    def source_pixels(self, h: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(col, row) float64 full-resolution source pixels for heights ``h`` (..., rows, cols)."""
        w0, w1, w2 = lagrange_weights(self.nodes, h.to(torch.float64))
        col = w0 * self.qc[0] + w1 * self.qc[1] + w2 * self.qc[2]
        row = w0 * self.qr[0] + w1 * self.qr[1] + w2 * self.qr[2]
        return col, row

    def _grid_polynomial(self, stride: int, hs: int, ws: int) -> tuple[torch.Tensor, ...]:
        """(g1, a, b), each (2, rows, cols) float32: the grid_sample coordinates (x, y) of the
        source pixels in a feature map of stride ``stride`` and size (hs, ws) as
        g(t) = g1 + t (a + b t), t = (h − h1) / (h2 − h1) (the nodes equally spaced), cached."""
        key = (stride, hs, ws)
        cache = self.__dict__.setdefault("_grids", {})
        if key not in cache:
            q = torch.stack([self.qc, self.qr])  # (2, 3, rows, cols) float64
            scale = torch.tensor([2.0 / (stride * max(ws - 1, 1)), 2.0 / (stride * max(hs - 1, 1))],
                                 dtype=q.dtype, device=q.device)
            g = q * scale[:, None, None, None] - 1.0
            cache[key] = tuple(v.float() for v in quadratic_coefficients(g))
        return cache[key]

    def sample(self, features: torch.Tensor, h: torch.Tensor, stride: int) -> tuple[torch.Tensor, torch.Tensor]:
        """Warp ``features`` (1, C, Hs, Ws) of stride ``stride`` to the planes ``h`` (D, rows, cols).

        The sampling coordinates are the quadratics of :meth:`source_pixels` in float32, in
        grid_sample's normalized units (a few 1e-5 px, the resolution of a float32 grid
        coordinate anyway). Returns (warped (D, C, rows, cols), inside (D, 1, rows, cols) bool).
        """
        hs, ws = features.shape[-2:]
        g1, a, b = self._grid_polynomial(stride, hs, ws)
        h1, half = self.nodes[1], self.nodes[2] - self.nodes[1]
        t = (h.to(torch.float32) - h1) / half
        gx = g1[0] + t * (a[0] + b[0] * t)
        gy = g1[1] + t * (a[1] + b[1] * t)
        # inside: the source pixel within half a pixel of the feature map's outer centres
        x_lo, x_hi = -1.0 / max(ws - 1, 1) - 1.0, (2.0 * ws - 1.0) / max(ws - 1, 1) - 1.0
        y_lo, y_hi = -1.0 / max(hs - 1, 1) - 1.0, (2.0 * hs - 1.0) / max(hs - 1, 1) - 1.0
        inside = (gx >= x_lo) & (gx <= x_hi) & (gy >= y_lo) & (gy <= y_hi) & torch.isfinite(gx) & torch.isfinite(gy)
        grid = torch.stack([gx, gy], -1).nan_to_num(-2.0).to(features.dtype)  # (D, rows, cols, 2)
        d = grid.shape[0]
        warped = F.grid_sample(features.expand(d, -1, -1, -1), grid, mode="bilinear",
                               padding_mode="zeros", align_corners=True)
        return warped, inside[:, None]


def variance_cost(ref: torch.Tensor, warped: Sequence[torch.Tensor],
                  inside: Sequence[torch.Tensor]) -> torch.Tensor:
    """Eq. (6): the variance of the feature volumes across views, Σ_i (V_i − V̄)² / N.

    ``ref`` (1, C, H, W) is replicated over the planes; ``warped[k]`` (D, C, H, W) with
    ``inside[k]`` (D, 1, H, W).  Where a source ray leaves its image that view is left out of
    the mean and the variance (N counts the views present), instead of entering as zeros.
    Where the ray leaves every source image the reference is alone and its variance would be 0,
    a perfect match, and the network would choose heights no source sees at the images'
    borders (docs/network.md, "Rays that leave the source images").  There the cost is that of the reference against one
    zero feature, (V_0 / 2)², the variance of Eq. (6) with N = 2 and the absent source as
    zeros, as MVSNet's zero padding would give: a poor match, so the planes some source sees
    win (the paper is silent on rays that leave the images).
    """
    n = 1.0
    s = ref
    s2 = ref * ref
    for w, m in zip(warped, inside):
        m = m.to(w.dtype)
        n = n + m
        s = s + w * m
        s2 = s2 + w * w * m
    mean = s / n
    var = (s2 / n - mean * mean).clamp_min(0.0)
    if not warped:
        return var
    alone = n < 1.5  # (D, 1, H, W): no source sees this plane
    return torch.where(alone, 0.25 * ref * ref, var)


def plane_heights(lo: float, hi: float, n: int, shape: tuple[int, int], device) -> torch.Tensor:
    """(n, rows, cols) float32 fronto-parallel planes lo … hi (stage 1)."""
    h = torch.linspace(lo, hi, n, dtype=torch.float32, device=device)
    return h[:, None, None].expand(n, *shape).contiguous()


def upsample_strided(x: torch.Tensor, stride: int, size: tuple[int, int]) -> torch.Tensor:
    """Bilinear upsampling of a strided map (1, C, h, w) to the full grid ``size`` (pixel i of the
    strided map is full pixel stride·i; beyond the last strided pixel the edge is held)."""
    h, w = x.shape[-2:]
    rows = torch.arange(size[0], dtype=torch.float64, device=x.device) / stride
    cols = torch.arange(size[1], dtype=torch.float64, device=x.device) / stride
    gy = (2.0 * rows / max(h - 1, 1) - 1.0).clamp(-1, 1)
    gx = (2.0 * cols / max(w - 1, 1) - 1.0).clamp(-1, 1)
    gy, gx = torch.meshgrid(gy, gx, indexing="ij")
    grid = torch.stack([gx, gy], -1)[None].to(x.dtype)
    return F.grid_sample(x, grid, mode="bilinear", padding_mode="border", align_corners=True)


def strided_shape(hw: tuple[int, int], stride: int) -> tuple[int, int]:
    return (math.ceil(hw[0] / stride), math.ceil(hw[1] / stride))


__all__ = ["PairWarp", "variance_cost", "plane_heights", "upsample_strided", "strided_shape"]
