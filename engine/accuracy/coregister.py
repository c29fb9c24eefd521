"""Co-registration of a DSM onto a reference: Nuth & Kääb (2011).

If the DSM is the reference displaced horizontally by t and vertically by v,
D(p) = z(p − t) + v, then on slopes (tan α, downslope aspect ψ) Nuth & Kääb's
relation is

    dh / tan α = a · cos(b − ψ) + v / tan α,   t = (a sin b, a cos b)   (east, north).

Multiplied by tan α it is linear in (a cos b, a sin b, v) with the regressors
(tan α cos ψ, tan α sin ψ, 1); that form is fitted (it keeps the vertical
offset a constant, where dividing by tan α would not).  The fit is iterated on
the DSM resampled at p + T (T the shift found so far) until the update is
below the tolerance; the vertical offset is then the median difference.  The
result is the translation that moves the DSM onto the reference:
(−T_east, −T_north, −v).
"""
from __future__ import annotations

import dataclasses
from typing import Optional

import numpy as np
from scipy import ndimage


@dataclasses.dataclass
class Shift:
    """Translation in metres (east, north, up) that moves the DSM onto the reference."""

    dx: float
    dy: float
    dz: float
    iterations: int
    converged: bool

    def as_dict(self) -> dict:
        return {"dx": self.dx, "dy": self.dy, "dz": self.dz, "iterations": self.iterations,
                "converged": self.converged}


def _sample(a: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Bilinear samples of a NaN-holed grid (NaN where any neighbour is NaN)."""
    return ndimage.map_coordinates(a, [rows, cols], order=1, mode="constant", cval=np.nan)


def gradients(reference: np.ndarray, cell: tuple[float, float],
              north_up: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """tan(slope) and downslope aspect (radians, clockwise from north) of a surface, float32."""
    sx, sy = cell
    dz_dr, dz_dc = np.gradient(reference.astype(np.float32))
    dz_dx = dz_dc / np.float32(sx)
    dz_dy = dz_dr / np.float32(-sy if north_up else sy)
    return np.hypot(dz_dx, dz_dy), np.arctan2(-dz_dx, -dz_dy)


#: the slopes Nuth & Kääb's fit uses (degrees): flat cells carry no shift, steep ones are noise
MIN_SLOPE_DEG, MAX_SLOPE_DEG = 3.0, 70.0


def usable_cells(reference: np.ndarray, tan_slope: np.ndarray) -> np.ndarray:
    """The cells the fit may use: a reference height and a slope within the fit's bounds."""
    ok = np.isfinite(reference) & np.isfinite(tan_slope) & (tan_slope > np.tan(np.radians(MIN_SLOPE_DEG)))
    return ok & (tan_slope < np.tan(np.radians(MAX_SLOPE_DEG)))


def sample_ranks(n_usable: int, max_samples: int = 1_000_000, seed: int = 0) -> Optional[np.ndarray]:
    """The ranks (raster order among the usable cells) of the fit's samples: every k-th from a
    fixed-seed random start when there are more than ``max_samples``; None: all of them."""
    if n_usable <= max_samples:
        return None
    step = n_usable / max_samples
    start = np.random.default_rng(seed).uniform(0, step)
    return (start + step * np.arange(max_samples)).astype(np.int64)


@dataclasses.dataclass
class Samples:
    """The fit's cells: (row, col) on the grid, the reference height there, tan(slope) and the
    downslope aspect's cosine and sine."""

    rows: np.ndarray
    cols: np.ndarray
    z: np.ndarray
    tan_slope: np.ndarray
    cos_aspect: np.ndarray
    sin_aspect: np.ndarray


def fit_shift(sample, samples: Samples, cell: tuple[float, float], north_up: bool = True,
              max_iterations: int = 30, tolerance_cells: float = 0.002) -> Shift:
    """Nuth & Kääb's iterations on ``samples``; ``sample(rows, cols)`` gives the DSM bilinearly
    at fractional cells (NaN where a neighbour is missing)."""
    sx, sy = cell
    sy_signed = -sy if north_up else sy
    rows, cols, z = samples.rows, samples.cols, samples.z.astype(np.float64)
    ts = samples.tan_slope.astype(np.float64)
    cos_a, sin_a = samples.cos_aspect, samples.sin_aspect
    tx = ty = 0.0
    converged = False
    it = 0
    for it in range(1, max_iterations + 1):
        dh = sample(rows + ty / sy_signed, cols + tx / sx) - z
        ok = np.isfinite(dh)
        if ok.sum() < 100:
            break
        med = np.median(dh[ok])
        nmad = 1.4826 * np.median(np.abs(dh[ok] - med))
        ok &= np.abs(dh - med) < max(3.0 * nmad, 1e-6)  # outliers: trees, buildings, errors
        if ok.sum() < 100:
            break
        design = np.stack([ts[ok] * cos_a[ok], ts[ok] * sin_a[ok], np.ones(ok.sum())], axis=1)
        (a_cos, a_sin, _), *_ = np.linalg.lstsq(design, dh[ok], rcond=None)
        tx += a_sin
        ty += a_cos
        if np.hypot(a_sin / sx, a_cos / sy) < tolerance_cells:
            converged = True
            break
    dh = sample(rows + ty / sy_signed, cols + tx / sx) - z
    vz = float(np.nanmedian(dh)) if np.isfinite(dh).any() else 0.0
    return Shift(dx=-float(tx), dy=-float(ty), dz=-vz, iterations=it, converged=converged)


def nuth_kaab(estimate: np.ndarray, reference: np.ndarray, cell: tuple[float, float],
              north_up: bool = True, max_iterations: int = 30, tolerance_cells: float = 0.002,
              max_samples: int = 1_000_000, seed: int = 0, tan_slope: np.ndarray = None,
              aspect: np.ndarray = None) -> Shift:
    """Estimate the shift of ``estimate`` (DSM) relative to ``reference`` (same grid, in memory).

    Args:
        estimate, reference: (rows, cols) float heights in metres, NaN where invalid.
        cell: (x size, y size) in metres (positive); ``north_up``: rows run southwards.
        tan_slope, aspect: the reference's :func:`gradients`, when already computed.
    """
    if tan_slope is None or aspect is None:
        tan_slope, aspect = gradients(reference, cell, north_up)
    flat = np.flatnonzero(usable_cells(reference, tan_slope))
    ranks = sample_ranks(flat.size, max_samples, seed)
    if ranks is not None:
        flat = flat[ranks]
    rows, cols = np.unravel_index(flat, reference.shape)
    samples = Samples(rows, cols, reference[rows, cols], tan_slope[rows, cols], np.cos(aspect[rows, cols]),
                      np.sin(aspect[rows, cols]))
    return fit_shift(lambda r, c: _sample(estimate, r, c), samples, cell, north_up, max_iterations,
                     tolerance_cells)


def apply_shift(estimate: np.ndarray, shift: Shift, cell: tuple[float, float],
                north_up: bool = True) -> np.ndarray:
    """The DSM moved by ``shift`` and resampled on its own grid (float32, NaN-aware)."""
    sx, sy = cell
    sy_signed = -sy if north_up else sy
    rows, cols = np.indices(estimate.shape, dtype=np.float64)
    # the moved DSM at p is the original at p − (dx, dy), plus dz
    out = ndimage.map_coordinates(estimate, [rows - shift.dy / sy_signed, cols - shift.dx / sx],
                                  order=1, mode="constant", cval=np.nan, output=np.float32)
    return out + np.float32(shift.dz)
