"""The adjustment's image-space corrections folded into the RPCs, so that everything downstream
works unchanged: a shift moves the image offsets (exact); an affine is refitted into new
polynomials (``RPCModel.fit`` over virtual control points of the corrected model). Writing
adjusted views: a VRT over the untouched image carrying the adjusted RPC.
"""
from __future__ import annotations

import os
from typing import Optional

import numpy as np

from ..atomic import atomic_output
from ..rpc import RPCModel
from ..rpc.bias import apply_correction

#: virtual control points of the affine refit: an n x n image grid on this many height layers
FIT_GRID = 21
FIT_LAYERS = 7


def shifted_rpc(rpc: RPCModel, dcol: float, drow: float) -> RPCModel:
    """The RPC whose image coordinates are this one's + (dcol, drow) pixels: only the offsets move."""
    out = rpc.copy()
    out.samp_off += dcol
    out.line_off += drow
    if out.inverse is not None:
        out.inverse = out.inverse.shifted(-dcol, -drow)
    if out._fitted_inverse is not None:
        out._fitted_inverse = out._fitted_inverse.shifted(-dcol, -drow)
    return out


def corrected_rpc(rpc: RPCModel, model: str, params: dict, size: tuple[int, int],
                  heights: Optional[tuple[float, float]] = None) -> RPCModel:
    """``rpc`` with the correction of Eq. 2.1 (``model``, ``params`` pixels) folded in.

    ``size``: the image's (width, height); ``heights``: the range (m) the refit of an affine must
    serve (default the RPC's own). The refit's residuals are in ``fit_report`` (pixels)."""
    if model == "shift" or all(abs(params.get(k, 0.0)) == 0.0 for k in ("a1", "a2", "b1", "b2")):
        out = shifted_rpc(rpc, params["a0"], params["b0"])
        out.source = f"{rpc.source} [adjusted: shift {params['a0']:+.3f}, {params['b0']:+.3f} px]"
        return out
    lo, hi = heights if heights is not None else rpc.height_range
    w, h = size
    c, r, z = np.meshgrid(np.linspace(-0.5, w - 0.5, FIT_GRID), np.linspace(-0.5, h - 0.5, FIT_GRID),
                          np.linspace(lo, hi, FIT_LAYERS), indexing="ij")
    c, r, z = c.ravel(), r.ravel(), z.ravel()
    lon, lat = rpc.localize(c, r, z)
    ok = np.isfinite(lon) & np.isfinite(lat)
    dc, dr = apply_correction(model, params, c[ok], r[ok], size)
    out = RPCModel.fit(np.stack([lon[ok], lat[ok], z[ok]], axis=1), np.stack([c[ok] + dc, r[ok] + dr], axis=1),
                       image_size=rpc.image_size or size,
                       source=f"{rpc.source} [adjusted: affine]")
    out.err_bias, out.err_rand = rpc.err_bias, rpc.err_rand
    return out


def write_vrt(image: str, rpc: RPCModel, path: str) -> None:
    """A VRT over ``image`` (untouched) whose RPC metadata domain is ``rpc``: QGIS, GDAL and every
    algorithm open it as the image with the adjusted RPC. Written atomically."""
    from osgeo import gdal

    gdal.UseExceptions()
    with atomic_output(path) as tmp:
        ds = gdal.Translate(tmp, os.path.abspath(image), format="VRT")
        ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
        ds.FlushCache()
        ds = None
