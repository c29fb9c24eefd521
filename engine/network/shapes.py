"""Shape checks at the network's entry points, in one notation: ``"1 1 H W"``, ``"D H W"``.

A letter stands for any size, and the same letter in the shapes checked together must be the
same size; a number must match exactly. A mismatch raises ``ValueError`` naming the argument,
its shape and the one expected (after kornia's ``KORNIA_CHECK_SHAPE``).
"""
from __future__ import annotations

from typing import Optional


def check_shape(x, spec: str, name: str, sizes: Optional[dict] = None) -> dict:
    """Check ``x.shape`` against ``spec`` (``"1 1 H W"``); ``sizes`` carries the letters' sizes
    between calls (a new dict when None). Returns it, updated."""
    sizes = {} if sizes is None else sizes
    want = spec.split()
    shape = tuple(int(v) for v in x.shape)
    if len(shape) != len(want):
        raise ValueError(f"{name} must have shape ({', '.join(want)}), got {shape}")
    for dim, (key, size) in enumerate(zip(want, shape)):
        if key.isdigit():
            ok = size == int(key)
        else:
            ok = sizes.setdefault(key, size) == size
        if not ok:
            expected = key if key.isdigit() else f"{key} = {sizes[key]}"
            raise ValueError(f"{name} must have shape ({', '.join(want)}), got {shape}: dimension {dim} "
                             f"is {size}, expected {expected}")
    return sizes
