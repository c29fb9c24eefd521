"""Semi-global aggregation of a plane-sweep cost (Hirschmüller 2008) over per-pixel planes.

For each of 8 directions r the cost is aggregated along the image's scan lines,

    L_r(p, k) = C(p, k) + min(L_r(p − r, k), L_r(p − r, k ± 1) + P1, min_i L_r(p − r, i) + P2)
                − min_i L_r(p − r, i),

and the directions are summed. The planes are indexed per pixel: at GCCC's coarsest level they
are the same heights everywhere (plain SGM); at the finer levels plane k of a pixel is its own
band's k-th height around a centre that varies smoothly from pixel to pixel, so index k of two
neighbours is nearly the same height, as tSGM's per-pixel ranges do (Rothermel et al. 2012).
P1 penalises a step of one plane between neighbours, P2 any larger jump (an edge).

Shapes: cost (K, H, W) float32 tensors; the result the same.
"""
from __future__ import annotations

#: the 8 directions (drow, dcol)
DIRECTIONS = ((0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (-1, -1), (1, -1), (-1, 1))


def _aggregate_columns(cost, p1: float, p2: float, drow: int):
    """L along +columns (left to right), each step also moving ``drow`` rows (−1, 0, +1)."""
    import torch

    K, H, W = cost.shape
    out = torch.empty_like(cost)
    big = torch.finfo(cost.dtype).max / 4
    prev = cost[:, :, 0]
    out[:, :, 0] = prev
    for x in range(1, W):
        if drow == 0:
            lp = prev
        else:  # the predecessor of row y is row y − drow of the previous column
            lp = torch.full_like(prev, float("nan"))
            if drow > 0:
                lp[:, drow:] = prev[:, :-drow]
            else:
                lp[:, :drow] = prev[:, -drow:]
        start = torch.isnan(lp[0])
        lp = torch.nan_to_num(lp, nan=0.0)
        m = lp.min(0).values
        up = torch.cat([lp[1:], torch.full_like(lp[:1], big)])
        down = torch.cat([torch.full_like(lp[:1], big), lp[:-1]])
        best = torch.minimum(torch.minimum(lp, torch.minimum(up, down) + p1), (m + p2)[None])
        cur = cost[:, :, x] + best - m[None]
        cur = torch.where(start[None], cost[:, :, x], cur)
        out[:, :, x] = cur
        prev = cur
    return out


def _aggregate_batch(costs, p1: float, p2: float, drows):
    """:func:`_aggregate_columns` of every volume of ``costs`` (B, K, H, W) at once, volume b
    moving ``drows[b]`` rows a step: one Python loop over the columns for all of them, the same
    operations on every element, so the same values."""
    import torch

    B, K, H, W = costs.shape
    out = torch.empty_like(costs)
    big = torch.finfo(costs.dtype).max / 4
    groups = {d: [b for b in range(B) if drows[b] == d] for d in set(drows)}
    prev = costs[:, :, :, 0]
    out[:, :, :, 0] = prev
    for x in range(1, W):
        lp = torch.full_like(prev, float("nan")) if len(groups) > 1 or 0 not in groups else prev
        for d, idx in groups.items():
            if d == 0:
                if lp is not prev:
                    lp[idx] = prev[idx]
            elif d > 0:
                lp[idx, :, d:] = prev[idx, :, :-d]
            else:
                lp[idx, :, :d] = prev[idx, :, -d:]
        start = torch.isnan(lp[:, 0])
        lp = torch.nan_to_num(lp, nan=0.0)
        m = lp.min(1).values
        up = torch.cat([lp[:, 1:], torch.full_like(lp[:, :1], big)], 1)
        down = torch.cat([torch.full_like(lp[:, :1], big), lp[:, :-1]], 1)
        best = torch.minimum(torch.minimum(lp, torch.minimum(up, down) + p1), (m + p2)[:, None])
        cur = costs[:, :, :, x] + best - m[:, None]
        cur = torch.where(start[:, None], costs[:, :, :, x], cur)
        out[:, :, :, x] = cur
        prev = cur
    return out


def sgm(cost, p1: float, p2: float):
    """The cost summed over the 8 directions' aggregations (same shape as ``cost``): the six
    directions that step along the columns aggregated together, then the two along the rows
    (:func:`_aggregate_batch`), summed in :data:`DIRECTIONS`' order."""
    import torch

    along_cols = [(dr, dc) for dr, dc in DIRECTIONS if dc != 0]
    vols = torch.stack([cost if dc > 0 else cost.flip(2) for _, dc in along_cols])
    agg = _aggregate_batch(vols, p1, p2, [dr for dr, _ in along_cols])
    by_dir = {d: (a if d[1] > 0 else a.flip(2)) for d, a in zip(along_cols, agg)}
    along_rows = [(dr, dc) for dr, dc in DIRECTIONS if dc == 0]
    t = cost.transpose(1, 2)
    vols = torch.stack([t if dr > 0 else t.flip(2) for dr, _ in along_rows]).contiguous()
    agg = _aggregate_batch(vols, p1, p2, [0] * len(along_rows))
    by_dir.update({d: (a if d[0] > 0 else a.flip(2)).transpose(1, 2) for d, a in zip(along_rows, agg)})
    total = None
    for d in DIRECTIONS:
        total = by_dir[d] if total is None else total + by_dir[d]
    return total


def sgm_by_direction(cost, p1: float, p2: float):
    """:func:`sgm` one direction after the other (its reference: the same values, 3–4 × slower)."""
    total = None
    for dr, dc in DIRECTIONS:
        c, transposed = cost, False
        if dc == 0:  # a vertical direction: along the rows of the transposed volume
            c, transposed, dr, dc = cost.transpose(1, 2), True, 0, dr
        if dc < 0:
            c = c.flip(2)
        agg = _aggregate_columns(c.contiguous(), p1, p2, dr)
        if dc < 0:
            agg = agg.flip(2)
        if transposed:
            agg = agg.transpose(1, 2)
        total = agg if total is None else total + agg
    return total
