"""``preview.png``: the views side by side and the DSM as a coloured hillshade."""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from ..geotiff import write_png


def _stretch(a: np.ndarray) -> np.ndarray:
    lo, hi = np.percentile(a, (1, 99))
    return np.clip((a - lo) / max(hi - lo, 1e-6) * 255, 0, 255).astype(np.uint8)


def hillshade(dsm: np.ndarray, cell: float, azimuth: float = 315.0, altitude: float = 45.0) -> np.ndarray:
    """Classic hillshade in [0, 1] (light from the north-west by default)."""
    dz_drow, dz_dcol = np.gradient(dsm.astype(np.float32), cell)
    slope = np.arctan(np.hypot(dz_dcol, dz_drow))
    aspect = np.arctan2(-dz_dcol, dz_drow)
    az, alt = np.radians(360.0 - azimuth + 90.0), np.radians(altitude)
    shade = np.sin(alt) * np.cos(slope) + np.cos(alt) * np.sin(slope) * np.cos(az - aspect)
    return np.clip(shade, 0, 1)


def _fit(a: np.ndarray, size: int) -> np.ndarray:
    f = size / max(a.shape)
    return ndimage.zoom(a, f, order=1) if f < 1 else a


def write_preview(path: str, view_paths: list[str], dsm: np.ndarray, cell: float, tile: int = 480) -> None:
    """Write a PNG: views (contrast-stretched) then the DSM (terrain colours x hillshade)."""
    from matplotlib import colormaps
    from osgeo import gdal

    gdal.UseExceptions()

    panels = []
    for p in view_paths:
        img = gdal.Open(p).ReadAsArray().astype(np.float32)
        g = _stretch(_fit(img, tile))
        panels.append(np.repeat(g[:, :, None], 3, axis=2))
    small = _fit(dsm, tile)
    norm = (small - small.min()) / max(float(np.ptp(small)), 1e-6)
    rgb = colormaps["terrain"](0.25 + 0.72 * norm)[:, :, :3]  # land colours, no sea blue
    shade = hillshade(small, cell * dsm.shape[1] / small.shape[1])[:, :, None]
    panels.append((rgb * (0.35 + 0.65 * shade) * 255).astype(np.uint8))
    hmax = max(p.shape[0] for p in panels)
    gap = np.full((hmax, 8, 3), 255, np.uint8)
    row = []
    for p in panels:
        pad = np.full((hmax, p.shape[1], 3), 255, np.uint8)
        pad[: p.shape[0]] = p
        row += [pad, gap]
    write_png(path, np.concatenate(row[:-1], axis=1))
