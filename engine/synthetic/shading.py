"""Sun illumination of the world: Lambert shading, ambient light and cast shadows.

Lambertian radiance does not depend on the viewer, so it is computed once on
the world grid (rows, cols) and sampled by every view.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage


def sun_vector(azimuth: float, elevation: float) -> np.ndarray:
    """Unit vector towards the sun in (east, north, up); angles in degrees (azimuth from north)."""
    a, e = np.radians(azimuth), np.radians(elevation)
    return np.array([np.sin(a) * np.cos(e), np.cos(a) * np.cos(e), np.sin(e)])


def lambert(dsm: np.ndarray, cell: float, sun: np.ndarray,
            chunk: int = 1024) -> tuple[np.ndarray, np.ndarray]:
    """cos(incidence) clipped at 0, and the slope magnitude |∇z| (float32, rows x cols).

    Central differences, computed in row strips with a one-row halo (bounded memory).
    """
    rows = dsm.shape[0]
    cos_out = np.empty(dsm.shape, np.float32)
    slope_out = np.empty(dsm.shape, np.float32)
    for r0 in range(0, rows, chunk):
        r1 = min(rows, r0 + chunk)
        a, b = max(0, r0 - 1), min(rows, r1 + 1)
        dz_drow, dz_dcol = np.gradient(dsm[a:b].astype(np.float32), cell)
        dz_de, dz_dn = dz_dcol[r0 - a:r0 - a + r1 - r0], -dz_drow[r0 - a:r0 - a + r1 - r0]
        norm = np.sqrt(dz_de * dz_de + dz_dn * dz_dn + 1.0)
        cos_i = (-dz_de * sun[0] - dz_dn * sun[1] + sun[2]) / norm
        cos_out[r0:r1] = np.clip(cos_i, 0.0, 1.0)
        slope_out[r0:r1] = np.sqrt(dz_de**2 + dz_dn**2)
    return cos_out, slope_out


def cast_shadows(dsm: np.ndarray, cell: float, azimuth: float, elevation: float,
                 chunk: int = 1024) -> np.ndarray:
    """Share of each cell in shadow (0 lit, 1 shadowed; soft at edges), float32.

    The grid is resampled so that one axis points at the sun; along it a cell
    at distance s is shadowed when some cell further towards the sun rises above
    the sun ray: max_{s' > s} (h(s') − s'·tan e) > h(s) − s·tan e (a reversed
    cumulative maximum), then resampled back.
    """
    rows, cols = dsm.shape
    a = np.radians(azimuth)
    to_sun = np.array([-np.cos(a), np.sin(a)])  # (d_row, d_col) towards the sun
    side = np.array([to_sun[1], -to_sun[0]])
    diag = int(np.ceil(np.hypot(rows, cols))) + 2
    centre = np.array([(rows - 1) / 2.0, (cols - 1) / 2.0])
    j = np.arange(diag, dtype=np.float32) - diag / 2.0
    drop = (j * (cell * np.tan(np.radians(elevation)))).astype(np.float32)
    low = float(dsm.min()) - 1e4
    shadow = np.zeros((diag, diag), dtype=np.uint8)  # rotated grid: across-sun x towards-sun
    for i0 in range(0, diag, chunk):  # strips across the sun direction: bounded memory
        i = np.arange(i0, min(diag, i0 + chunk), dtype=np.float32)[:, None] - diag / 2.0
        src_r = centre[0] + i * side[0] + j[None, :] * to_sun[0]
        src_c = centre[1] + i * side[1] + j[None, :] * to_sun[1]
        g = ndimage.map_coordinates(dsm, [src_r, src_c], order=1, mode="constant", cval=low)
        g -= drop[None, :]
        ahead = np.maximum.accumulate(g[:, ::-1], axis=1)[:, ::-1]
        shadow[i0:i0 + len(i), :-1] = (ahead[:, 1:] > g[:, :-1] + 0.05 * cell) * 255
    out = np.empty((rows, cols), dtype=np.float32)
    c = np.arange(cols, dtype=np.float32)[None, :] - centre[1]
    for r0 in range(0, rows, chunk):  # back to the world grid, in row strips
        dr = np.arange(r0, min(rows, r0 + chunk), dtype=np.float32)[:, None] - centre[0]
        back_i = dr * side[0] + c * side[1] + diag / 2.0
        back_j = dr * to_sun[0] + c * to_sun[1] + diag / 2.0
        out[r0:r0 + len(dr)] = ndimage.map_coordinates(
            shadow, [back_i, back_j], order=1, mode="nearest", output=np.float32) / 255.0
    return out


def radiance(albedo: np.ndarray, dsm: np.ndarray, cell: float, azimuth: float, elevation: float,
             ambient: float = 0.22) -> tuple[np.ndarray, np.ndarray]:
    """Radiance albedo · (ambient + (1 − ambient) · cos i · lit), and the slope |∇z| (float32)."""
    sun = sun_vector(azimuth, elevation)
    light, slope = lambert(dsm, cell, sun)
    light *= 1.0 - cast_shadows(dsm, cell, azimuth, elevation)
    light *= np.float32(1.0 - ambient)
    light += np.float32(ambient)
    light *= albedo
    return light, slope
