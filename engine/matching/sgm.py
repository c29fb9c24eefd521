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


def _runs(keys) -> list[tuple[int, int, tuple]]:
    """(start, stop, key) of the runs of equal consecutive ``keys``."""
    runs, start = [], 0
    for b in range(1, len(keys) + 1):
        if b == len(keys) or keys[b] != keys[start]:
            runs.append((start, b, keys[start]))
            start = b
    return runs


def _scan(lines, p1: float, p2: float, moves):
    """:func:`_aggregate_columns` of one cost along several directions at once.

    ``lines`` (N, K, M): the cost as N scan steps (columns, or rows for the vertical directions)
    of K planes and M positions. ``moves``: one (sense, shift) a direction: sense +1 walks the
    steps 0 … N − 1, −1 walks them back; the predecessor of position y is position y − shift of
    the step before. Returns (N, B, K, M), direction b's aggregation in the steps' own order.

    One Python loop over the steps for all the directions, the same arithmetic on every element
    as :func:`_aggregate_columns`, so the same values. The predecessors are copied into a buffer
    padded with a plane of ``big`` either side (the neighbours k ± 1 of the first and last
    planes) and with zeros on the positions that have no predecessor: there min_i L = 0 and the
    best step costs 0, so L = C, a scan line's start. A hole (a position whose costs are NaN)
    stays NaN and restarts the scan after it."""
    import torch

    N, K, M = lines.shape
    B = len(moves)
    out = torch.empty((N, B, K, M), dtype=lines.dtype, device=lines.device)
    big = torch.finfo(lines.dtype).max / 4
    holes = bool(torch.isnan(lines).any())
    lp_pad = torch.zeros((B, K + 2, M), dtype=lines.dtype, device=lines.device)
    lp_pad[:, 0], lp_pad[:, K + 1] = big, big
    lp = lp_pad[:, 1:K + 1]
    m = torch.empty((B, M), dtype=lines.dtype, device=lines.device)
    step = torch.empty((B, K, M), dtype=lines.dtype, device=lines.device)
    runs = _runs(list(moves))
    for b0, b1, (sense, _) in runs:  # a scan line's first step is its cost
        first = 0 if sense > 0 else N - 1
        out[first, b0:b1] = lines[first]
    for i in range(1, N):
        for b0, b1, (sense, d) in runs:
            prev = out[i - 1 if sense > 0 else N - i, b0:b1]
            if d == 0:
                lp[b0:b1].copy_(prev)
            elif d > 0:
                lp[b0:b1, :, d:].copy_(prev[:, :, :-d])
            else:
                lp[b0:b1, :, :d].copy_(prev[:, :, -d:])
        if holes:
            torch.nan_to_num_(lp, nan=0.0)
        torch.amin(lp, 1, out=m)
        torch.minimum(lp_pad[:, 2:], lp_pad[:, :K], out=step)  # L(k + 1), L(k − 1)
        step.add_(p1)
        torch.minimum(lp, step, out=step)
        torch.minimum(step, (m + p2)[:, None], out=step)
        for b0, b1, (sense, _) in runs:
            j = i if sense > 0 else N - 1 - i
            o = out[j, b0:b1]
            torch.add(lines[j], step[b0:b1], out=o)
            o.sub_(m[b0:b1, None])
    return out


def sgm(cost, p1: float, p2: float):
    """The cost summed over the 8 directions' aggregations (same shape as ``cost``): the six
    directions that step along the columns scanned together, then the two along the rows
    (:func:`_scan`), summed in :data:`DIRECTIONS`' order."""
    along_cols = sorted((d for d in DIRECTIONS if d[1] != 0), key=lambda d: (-d[1], d[0]))
    agg = _scan(cost.permute(2, 0, 1).contiguous(), p1, p2, [(dc, dr) for dr, dc in along_cols])
    by_dir = {d: agg[:, b].permute(1, 2, 0) for b, d in enumerate(along_cols)}  # (K, H, W) views
    along_rows = sorted((d for d in DIRECTIONS if d[1] == 0), key=lambda d: -d[0])
    agg = _scan(cost.permute(1, 0, 2).contiguous(), p1, p2, [(dr, 0) for dr, _ in along_rows])
    by_dir.update({d: agg[:, b].permute(1, 0, 2) for b, d in enumerate(along_rows)})
    total = None
    for d in DIRECTIONS:
        total = by_dir[d].contiguous() if total is None else total.add_(by_dir[d])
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
