"""Terrain-independent least-squares fit of rational cubic polynomials.

Tao & Hu (2001), as the SAT-PP seed describes it (section 2: virtual control
points on several height layers, least squares with Tikhonov regularization
against oscillations).  For one image coordinate y (normalised) the model

    y = N(L, P, H) / D(L, P, H),   D = 1 + b_2 m_2 + ... + b_20 m_20

is linearised as  N - y (D - 1) = y,  unknowns z = (a_1..a_20, b_2..b_20), and
solved as a ridge regression

    min_z || W (A z - y) ||² + λ² || z ||²          (Tikhonov)

where A = [m_1..m_20, -y m_2..-y m_20].  The linearised residual is D times the
true one, so the weights W = 1 / D(z_previous) are iterated (Tao & Hu's
iterative solution), which makes the minimised quantity the real residual.
"""
from __future__ import annotations

import numpy as np

from .polynomial import monomials

#: default Tikhonov parameter λ (normalised units); small enough not to bias
#: noise-free virtual control points, large enough to damp oscillations
DEFAULT_REGULARIZATION = 1e-8


def fit_rational(
    l: np.ndarray,
    p: np.ndarray,
    h: np.ndarray,
    y: np.ndarray,
    regularization: float = DEFAULT_REGULARIZATION,
    iterations: int = 3,
) -> tuple[np.ndarray, np.ndarray]:
    """Fit y ≈ N(l, p, h) / D(l, p, h) with D's constant term fixed to 1.

    Args:
        l, p, h: (N,) normalised inputs (about [-1, 1]).
        y: (N,) normalised target.
        regularization: Tikhonov λ.
        iterations: reweighting passes (1 = plain linearised least squares).
    Returns:
        (num, den): two (20,) float64 coefficient vectors in RPC00B order.
    """
    m = monomials(l, p, h).T  # (N, 20)
    a = np.concatenate([m, -y[:, None] * m[:, 1:]], axis=1)  # (N, 39)
    weights = np.ones_like(y)
    reg = regularization * np.eye(a.shape[1])
    zeros = np.zeros(a.shape[1])
    num = den = None
    for _ in range(max(1, iterations)):
        lhs = np.concatenate([a * weights[:, None], reg])
        rhs = np.concatenate([y * weights, zeros])
        z = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
        num = z[:20]
        den = np.concatenate([[1.0], z[20:]])
        d = m @ den
        if np.any(d == 0) or not np.all(np.isfinite(d)):
            break
        weights = 1.0 / d
    return num, den


def normalization(values: np.ndarray) -> tuple[float, float]:
    """Offset (mid-range) and scale (half range) of a coordinate, as RPCs define them."""
    lo, hi = float(np.min(values)), float(np.max(values))
    return (lo + hi) / 2.0, (hi - lo) / 2.0
