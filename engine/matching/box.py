"""Window means of image stacks by shifted sums: GCCC's correlation windows.

``torch.nn.functional.avg_pool2d`` on the CPU sums every window afresh (window² additions a
pixel); a box filter is separable and a window sum of width w is a sum of power-of-two block sums
(binary doubling), so each axis costs about log2(w) + popcount(w) additions of whole arrays: 5 a
pixel for the 9-pixel window at 0.5 m against 81. The additions are always in the same order, so
the result does not depend on threads. Windows that reach over the border average their pixels
inside only (``count_include_pad=False``).

Shapes: (K, H, W) float tensors; the window is odd, in pixels.
"""
from __future__ import annotations


def _window_sums(x, window: int, dim: int):
    """Sums over ``window`` consecutive elements along ``dim`` of ``x`` zero-padded by
    ``window // 2`` each side: the same length as ``x`` along ``dim``."""
    import torch.nn.functional as F

    pad = window // 2
    n = x.shape[dim]
    padding = [0, 0] * (x.dim() - 1 - dim) + [pad, pad]  # F.pad counts from the last dimension
    blocks = {1: F.pad(x, padding)}  # size → sums of `size` consecutive elements, from each start
    size = 1
    while 2 * size <= window:
        b = blocks[size]
        length = b.shape[dim] - size
        blocks[2 * size] = b.narrow(dim, 0, length) + b.narrow(dim, size, length)
        size *= 2
    out, offset = None, 0
    while size >= 1:  # the binary digits of `window`, largest block first
        if window & size:
            part = blocks[size].narrow(dim, offset, n)
            out = part.clone() if out is None else out.add_(part)
            offset += size
        size //= 2
    return out


def _counts(n: int, window: int, device):
    """How many of the ``window`` positions centred on each of ``n`` lie inside (float32)."""
    import torch

    pad = window // 2
    i = torch.arange(n, device=device)
    return ((i + pad).clamp(max=n - 1) - (i - pad).clamp(min=0) + 1).to(torch.float32)


def box_mean(x, window: int):
    """Mean of ``x`` (K, H, W) over each pixel's ``window`` × ``window`` neighbourhood, of its
    pixels inside the image only (``avg_pool2d(..., count_include_pad=False)``'s values to
    rounding)."""
    _, h, w = x.shape
    s = _window_sums(_window_sums(x, window, 2), window, 1)
    n = _counts(h, window, x.device)[:, None] * _counts(w, window, x.device)[None, :]
    return s.div_(n)
