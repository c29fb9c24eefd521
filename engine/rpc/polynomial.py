"""The RPC00B cubic polynomial basis, shared by numpy and torch.

Term order (GDAL, NITF RPC00B), with L, P, H the three normalised inputs
(for the forward model: longitude, latitude, height):

    1, L, P, H, LP, LH, PH, L², P², H², PLH, L³, LP², LH², L²P, P³, PH², L²H, P²H, H³

A polynomial is a coefficient vector of length 20.  Its partial derivatives
with respect to L and P are again polynomials in the same basis, so they are
precomputed as 20 x 20 matrices (:data:`D_L`, :data:`D_P`): one evaluation of
the 20 monomials then gives values *and* the analytic Jacobian with a single
matrix product.  The same code runs on numpy arrays and torch tensors.
"""
from __future__ import annotations

from typing import Any

import numpy as np

#: exponents (of L, P, H) of the 20 RPC00B terms, in order
TERMS: tuple[tuple[int, int, int], ...] = (
    (0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1),
    (1, 1, 0), (1, 0, 1), (0, 1, 1), (2, 0, 0), (0, 2, 0), (0, 0, 2),
    (1, 1, 1), (3, 0, 0), (1, 2, 0), (1, 0, 2), (2, 1, 0),
    (0, 3, 0), (0, 1, 2), (2, 0, 1), (0, 2, 1), (0, 0, 3),
)
_INDEX = {e: i for i, e in enumerate(TERMS)}


def _derivative_matrix(axis: int) -> np.ndarray:
    """Matrix D (20 x 20) with d/dx_axis (c · m) = (D @ c) · m."""
    d = np.zeros((20, 20))
    for i, e in enumerate(TERMS):
        if e[axis] == 0:
            continue
        lowered = list(e)
        lowered[axis] -= 1
        d[_INDEX[tuple(lowered)], i] = e[axis]
    return d


D_L = _derivative_matrix(0)
D_P = _derivative_matrix(1)

#: permutation of the coefficients that swaps the roles of L and P
SWAP_LP = np.array([_INDEX[(e[1], e[0], e[2])] for e in TERMS])


def is_torch(x: Any) -> bool:
    """True for a torch tensor (without importing torch)."""
    return type(x).__module__.startswith("torch")


def monomials(l: Any, p: Any, h: Any) -> Any:
    """The 20 monomials of flat inputs.

    Args:
        l, p, h: 1-D numpy arrays or torch tensors of equal length N.
    Returns:
        (20, N) array of the same kind, in RPC00B order.
    """
    lp, lh, ph = l * p, l * h, p * h
    ll, pp, hh = l * l, p * p, h * h
    terms = (
        None, l, p, h, lp, lh, ph, ll, pp, hh,
        lp * h, ll * l, l * pp, l * hh, ll * p, pp * p, p * hh, ll * h, pp * h, hh * h,
    )
    if is_torch(l):
        import torch

        return torch.stack((torch.ones_like(l),) + terms[1:])
    out = np.empty((20, l.shape[0]), dtype=np.float64)
    out[0] = 1.0
    for i in range(1, 20):
        out[i] = terms[i]
    return out


def coefficient_matrix(rows: np.ndarray, like: Any) -> Any:
    """The (K, 20) float64 coefficient matrix as an array of the kind of ``like``."""
    if is_torch(like):
        import torch

        return torch.as_tensor(rows, dtype=like.dtype, device=like.device)
    return rows


def evaluate(coefs: np.ndarray, l: Any, p: Any, h: Any) -> Any:
    """Evaluate K polynomials at N points: (K, 20) · (20, N) -> (K, N)."""
    return coefficient_matrix(coefs, l) @ monomials(l, p, h)
