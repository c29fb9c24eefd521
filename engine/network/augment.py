"""Photometric augmentation that matches real imagery: per-view gain, offset, gamma, blur, noise.

Applied to the 8-bit grey crops before standardisation; geometry is untouched
(the RPCs stay exact).  Each view draws its own values, as real views differ
in exposure, sun and atmosphere.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage


class Photometric:
    """Callable ``aug(image (H, W) float32 in 0..255, view_index) → image``.

    gain ∈ [1/g, g], offset ∈ ±o grey levels, gamma ∈ [1/γ, γ], Gaussian blur σ ∈ [0, b] px
    with probability 0.5, Gaussian noise σ ∈ [0, n] grey levels.
    """

    def __init__(self, seed: int = 0, gain: float = 1.3, offset: float = 20.0, gamma: float = 1.3,
                 blur: float = 1.0, noise: float = 4.0) -> None:
        self.rng = np.random.default_rng(seed)
        self.gain, self.offset, self.gamma, self.blur, self.noise = gain, offset, gamma, blur, noise

    def __call__(self, img: np.ndarray, view: int) -> np.ndarray:
        r = self.rng
        x = np.clip(img.astype(np.float32) / 255.0, 0.0, 1.0)
        x = x ** np.float32(np.exp(r.uniform(-1, 1) * np.log(self.gamma)))
        x = (x * np.float32(np.exp(r.uniform(-1, 1) * np.log(self.gain)))
             + np.float32(r.uniform(-1, 1) * self.offset / 255.0))
        if self.blur > 0 and r.random() < 0.5:
            x = ndimage.gaussian_filter(x, r.uniform(0.0, self.blur))
        x = x + r.normal(0.0, r.uniform(0.0, self.noise) / 255.0, x.shape).astype(np.float32)
        return (np.clip(x, 0.0, 1.0) * 255.0).astype(np.float32)
