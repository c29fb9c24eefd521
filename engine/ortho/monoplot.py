"""Mono-plotting: image points to ground points, where their lines of sight meet the DSM.

An image point (col, row; RPC convention, (0, 0) = centre of the top-left pixel) is localized at
the DSM's highest and lowest heights: the line of sight between, straight over a scene's relief.
Walking down from the top every half DSM cell along the ground, the first height at which the
surface reaches the ray brackets the first surface the sensor sees; bisection narrows it to a
millimetre and the point is localized exactly at that height. A constant height is not assumed:
a point on a roof lands on the roof, one on a slope where the slope is.
"""
from __future__ import annotations

import dataclasses
from typing import Optional

import numpy as np

from ..errors import PipelineError
from ..progress import Progress
from ..rpc import RPCModel
from .surface import Surface

#: the status of a point, by code
STATUS = {0: "hit", 1: "outside the DSM", 2: "no intersection", 3: "outside the image"}
BISECTIONS = 24
#: points walked down their line of sight at a time (memory: about 50 bytes per point and step,
#: a step every half DSM cell along the ground)
CHUNK = 512


@dataclasses.dataclass
class GroundPoints:
    """Ground points of image points, each (N,): ``lon``, ``lat`` (degrees), ``x``, ``y`` (in the
    DSM's ``crs``), ``height`` (metres above the ellipsoid), NaN where ``status`` (codes of
    :data:`STATUS`) is not 0."""

    lon: np.ndarray
    lat: np.ndarray
    x: np.ndarray
    y: np.ndarray
    height: np.ndarray
    status: np.ndarray
    crs: object


def monoplot(rpc: RPCModel, dsm: str, cols: np.ndarray, rows: np.ndarray,
             image_size: Optional[tuple[int, int]] = None, progress=None) -> GroundPoints:
    """Ground points of image points on the DSM.

    Args:
        rpc: the view's RPC; dsm: a DSM raster (heights above the ellipsoid, metres, any CRS).
        cols, rows: (N,) image points, RPC convention.
        image_size: (width, height) of the image (pixels); None: the RPC's image size, else unchecked.
        progress: a :class:`..progress.Progress` or a ``progress(fraction, message)`` callback.
    Returns:
        the :class:`GroundPoints`.
    """
    from pyproj import Transformer

    progress = Progress.of(progress)
    surface = Surface(dsm)
    to_dsm = Transformer.from_crs("EPSG:4326", surface.crs, always_xy=True)
    cols, rows = np.asarray(cols, np.float64).ravel(), np.asarray(rows, np.float64).ravel()
    if cols.shape != rows.shape:
        raise PipelineError(f"{cols.size} columns for {rows.size} rows")
    size = tuple(image_size) if image_size else getattr(rpc, "image_size", None)
    n = cols.size
    out = {k: np.full(n, np.nan) for k in ("lon", "lat", "x", "y", "height")}
    status = np.full(n, 3, np.int64)
    inside = np.isfinite(cols) & np.isfinite(rows)
    if size:
        inside &= (cols >= -0.5) & (cols <= size[0] - 0.5) & (rows >= -0.5) & (rows <= size[1] - 0.5)
    lo, hi = surface.range[0] - 1.0, surface.range[1] + 1.0
    res = min(abs(surface.geotransform[1]), abs(surface.geotransform[5]))
    for s0 in range(0, n, CHUNK):
        progress.check()
        progress(s0 / max(n, 1))
        k = s0 + np.flatnonzero(inside[s0:s0 + CHUNK])
        if k.size == 0:
            continue
        h, st = _walk(rpc, surface, to_dsm, cols[k], rows[k], lo, hi, res)
        status[k] = st
        hit = k[st == 0]
        if hit.size:
            lon, lat = rpc.localize(cols[hit], rows[hit], h[st == 0])
            x, y = to_dsm.transform(lon, lat)
            out["lon"][hit], out["lat"][hit] = lon, lat
            out["x"][hit], out["y"][hit], out["height"][hit] = x, y, h[st == 0]
    progress(1.0)
    return GroundPoints(**out, status=status, crs=surface.crs)


def _walk(rpc, surface: Surface, to_dsm, cols, rows, lo: float, hi: float, res: float):
    """(heights, status) of points walked down their lines of sight from ``hi`` to ``lo``."""
    lon_hi, lat_hi = rpc.localize(cols, rows, np.full(cols.shape, hi))
    lon_lo, lat_lo = rpc.localize(cols, rows, np.full(cols.shape, lo))
    xh, yh = (np.asarray(a) for a in to_dsm.transform(lon_hi, lat_hi))
    xl, yl = (np.asarray(a) for a in to_dsm.transform(lon_lo, lat_lo))
    # the ray in the DSM's CRS, linear in height (its curvature over the relief is far below a mm)
    run = np.hypot(xh - xl, yh - yl)
    steps = int(np.clip(np.ceil(run.max() / (0.5 * res)), 1, 100000)) + 1
    t = np.linspace(0.0, 1.0, steps)                      # 0 at hi, 1 at lo
    z = hi + (lo - hi) * t[None, :]
    xs = xh[:, None] + (xl - xh)[:, None] * t[None, :]
    ys = yh[:, None] + (yl - yh)[:, None] * t[None, :]
    s = surface.sample(xs, ys)
    above = s >= z                                        # the surface reaches the ray: NaN is False
    first = np.where(above.any(axis=1), above.argmax(axis=1), -1)
    b0, b1, b2, b3 = surface.bounds()
    within = ((xs >= b0) & (xs <= b2) & (ys >= b1) & (ys <= b3)).any(axis=1)
    status = np.where(first >= 0, 0, np.where(within, 2, 1))
    heights = np.full(cols.shape, np.nan)
    k = np.flatnonzero(first >= 0)
    if k.size:
        f = first[k]
        a = np.where(f > 0, t[np.maximum(f - 1, 0)], 0.0)   # ray above the surface
        b = t[f]                                            # ray at or below it
        for _ in range(BISECTIONS):
            m = 0.5 * (a + b)
            zm = hi + (lo - hi) * m
            sm = surface.sample(xh[k] + (xl - xh)[k] * m, yh[k] + (yl - yh)[k] * m)
            below = sm >= zm
            # a hole (NaN) between a and b: keep the side known above
            a, b = np.where(below, a, m), np.where(below, m, b)
        heights[k] = hi + (lo - hi) * 0.5 * (a + b)
    return heights, status
