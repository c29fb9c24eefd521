"""Procedural noise: spectral fBm, ridged noise, value noise for textures.

All functions take a ``numpy.random.Generator`` so that a seed fixes every
output bit for bit.  Arrays are float32 (rows, cols) unless stated.
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from scipy import ndimage


def fbm(rng: np.random.Generator, shape: tuple[int, int], beta: float = 3.2,
        cutoff: float = 2.0, smallest: Optional[float] = None) -> np.ndarray:
    """Fractional Brownian surface by spectral synthesis, zero mean, unit std.

    Args:
        shape: (rows, cols) of the output grid.
        beta: spectral exponent (power ∝ 1 / f^beta); 3.2 gives terrain-like relief.
        cutoff: frequencies below this many cycles per grid are damped, so the
            surface has no single dominant tilt.
        smallest: wavelength (grid cells) below which the spectrum rolls off as a Gaussian
            (None: none). A pure power law with beta < 4 puts ever more slope into ever finer
            scales, so terrain would be rough at the finest scale however smooth it is large.
            Measured in cells of the longer axis (``f`` counts cycles per each axis's own
            extent): on a non-square grid the shorter axis keeps wavelengths down to
            smallest · short / long.
    """
    rows, cols = shape
    fy = np.fft.fftfreq(rows)[:, None] * rows
    fx = np.fft.rfftfreq(cols)[None, :] * cols
    f = np.hypot(fx, fy)
    f[0, 0] = 1.0
    amplitude = f ** (-beta / 2.0) * (1.0 - np.exp(-((f / cutoff) ** 2)))
    if smallest is not None:
        amplitude = amplitude * np.exp(-((f * smallest / max(rows, cols)) ** 2))
    amplitude[0, 0] = 0.0
    phase = rng.uniform(0.0, 2.0 * np.pi, amplitude.shape)
    spectrum = amplitude * rng.normal(1.0, 0.3, amplitude.shape) * np.exp(1j * phase)
    surface = np.fft.irfft2(spectrum, s=shape)
    surface -= surface.mean()
    std = surface.std()
    return (surface / (std if std > 0 else 1.0)).astype(np.float32)


def ridged(surface: np.ndarray) -> np.ndarray:
    """Ridged transform of a unit-std noise: sharp crests, rounded valleys, in [0, 1]."""
    r = 1.0 - np.abs(np.tanh(surface))
    return (r * r).astype(np.float32)


def upsample(coarse: np.ndarray, shape: tuple[int, int], order: int = 3) -> np.ndarray:
    """Spline resampling (cubic by default) of a coarse grid onto ``shape``."""
    zoom = (shape[0] / coarse.shape[0], shape[1] / coarse.shape[1])
    out = ndimage.zoom(coarse.astype(np.float32), zoom, order=order, mode="nearest", grid_mode=True)
    return out[: shape[0], : shape[1]].astype(np.float32)


def texture(rng: np.random.Generator, shape: tuple[int, int], scales: tuple[float, ...] = (1, 3, 9, 27),
            weights: tuple[float, ...] = (0.35, 0.3, 0.2, 0.15)) -> np.ndarray:
    """Multi-scale value noise (cell sizes ``scales`` in grid cells), zero mean, unit std."""
    out = np.zeros(shape, dtype=np.float32)
    for s, w in zip(scales, weights):
        if s <= 1:
            layer = rng.standard_normal(shape, dtype=np.float32)
        else:
            small = (max(2, int(np.ceil(shape[0] / s)) + 1), max(2, int(np.ceil(shape[1] / s)) + 1))
            layer = upsample(rng.standard_normal(small, dtype=np.float32), shape, order=1)
            layer /= max(float(layer[::4, ::4].std()), 1e-6)
        layer *= np.float32(w)
        out += layer
        del layer
    out -= np.float32(out[::4, ::4].mean())
    out /= np.float32(max(float(out[::4, ::4].std()), 1e-6))
    return out
