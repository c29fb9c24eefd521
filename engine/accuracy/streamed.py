"""The figures of :func:`.metrics.height_metrics`, from differences that come strip by strip.

A :class:`Comparison` (all cells, a class, a slope bin) adds each strip's counts and sums; its
medians and quantiles are exact order statistics over all its cells (:mod:`.order_stats`), so
the figures are those of :func:`.metrics.height_metrics` on the whole grids (sums to float64
rounding).
"""
from __future__ import annotations

from typing import Callable, Iterator, Optional

import numpy as np

from .metrics import KEYS
from .order_stats import Selection, lerp, select_all

#: the smallest candidate set kept, whatever the memory bound
MIN_COLLECT = 100_000
#: the share thresholds (m) of the figures
SHARES = ("share_below_2m", "share_2_to_5m", "share_above_5m")


class Comparison:
    """Counts and sums of one comparison's differences d = DSM − reference (float32, m)."""

    def __init__(self) -> None:
        self.n_ref = self.n_est = self.n = 0
        self.s_abs = self.s_d = self.s_d2 = 0.0
        self.c_2_5 = self.c_7_5 = self.c_2 = self.c_2_5m = self.c_5 = 0
        self.d_min, self.d_max, self.a_max = np.inf, -np.inf, 0.0
        self.figures: dict = {}

    def add(self, d: np.ndarray, n_ref: int, n_est: int) -> None:
        self.n_ref += n_ref
        self.n_est += n_est
        if d.size == 0:
            return
        a = np.abs(d)
        self.n += d.size
        self.s_abs += float(a.sum(dtype=np.float64))
        self.s_d += float(d.sum(dtype=np.float64))
        self.s_d2 += float(np.square(d, dtype=np.float64).sum())
        self.c_2_5 += int(np.count_nonzero(a < 2.5))
        self.c_7_5 += int(np.count_nonzero(a < 7.5))
        self.c_2 += int(np.count_nonzero(a < 2.0))
        self.c_2_5m += int(np.count_nonzero((a >= 2.0) & (a <= 5.0)))
        self.c_5 += int(np.count_nonzero(a > 5.0))
        self.d_min, self.d_max = min(self.d_min, float(d.min())), max(self.d_max, float(d.max()))
        self.a_max = max(self.a_max, float(a.max()))

    def result(self, median: float, nmad: float, le90: float) -> dict:
        """The figures (:data:`.metrics.KEYS` and the shares), None where there is no cell."""
        n, n_ref = self.n, self.n_ref
        out = {"valid_cells": n, "reference_cells": n_ref, "estimated_cells": self.n_est,
               "completeness": (n / n_ref) if n_ref else None}  # Eq. 15
        if n == 0:
            for k in KEYS + SHARES:
                out.setdefault(k, None)
            return out
        mean = self.s_d / n
        out.update({
            "mae": self.s_abs / n,                                  # Eq. 12
            "rmse": float(np.sqrt(self.s_d2 / n)),                  # Eq. 13
            "within_2_5m": self.c_2_5 / n,                          # Eq. 14, α = 2.5
            "within_7_5m": self.c_7_5 / n,                          # Eq. 14, α = 7.5
            "bias": mean,
            "median": median,
            "std": float(np.sqrt(max(self.s_d2 / n - mean * mean, 0.0))),
            "nmad": nmad,
            "le90": le90,
            "max_abs_error": self.a_max,
            "share_below_2m": self.c_2 / n,
            "share_2_to_5m": self.c_2_5m / n,
            "share_above_5m": self.c_5 / n,
        })
        return out


def _median_ranks(n: int) -> tuple[int, int]:
    return (n - 1) // 2, n // 2


def _quantile_ranks(n: int, q: float = 0.9) -> tuple[int, int, float]:
    """(the two order statistics ``np.quantile``'s linear method takes for ``q`` of n values, the
    weight of the second)."""
    p = q * (n - 1)
    lo = int(np.floor(p))
    return lo, min(lo + 1, n - 1), p - lo


def _median(lo: float, hi: float) -> float:
    """np.median of float32 values from its two middle order statistics (their float32 mean)."""
    return float(np.mean(np.array([lo, hi], np.float32)))


def finish(comparisons: dict, differences: Callable[[], Iterator[dict]], max_bytes: Optional[int] = None) -> dict:
    """{key: figures} of ``comparisons`` ({key: Comparison}, every strip added);
    ``differences()`` yields, strip by strip, {key: that strip's d (float32)} again (passes of
    the order statistics: the medians of d and the 90 % quantile of |d|, then the medians of
    |d − median|). ``max_bytes``: the memory bound, an eighth of which the candidate sets kept at
    once may take (None: :data:`.order_stats.COLLECT` values each)."""
    live = {key: c for key, c in comparisons.items() if c.n}
    collect = None if max_bytes is None else max(MIN_COLLECT, int(max_bytes / 8 / 8 / max(1, 4 * len(live))))
    medians: dict = {}

    def values_of(key, kind, d):
        if kind == "d":
            return d
        if kind == "a":
            return np.abs(d)
        return np.abs(d - np.float32(medians[key]))

    def run(selections) -> dict:
        def blocks():
            for strip in differences():
                out, cache = {}, {}
                for s in selections:
                    key, kind, _ = s.key
                    if s.done or key not in strip:
                        continue
                    if (key, kind) not in cache:
                        cache[(key, kind)] = values_of(key, kind, strip[key])
                    out[s.key] = cache[(key, kind)]
                yield out
        select_all(selections, blocks)
        return {s.key: s.value for s in selections}

    first = []
    for key, c in live.items():
        q1, q2, _ = _quantile_ranks(c.n)
        first += [Selection(k, c.d_min, c.d_max, c.n, key=(key, "d", k), collect=collect)
                  for k in sorted(set(_median_ranks(c.n)))]
        first += [Selection(k, 0.0, c.a_max, c.n, key=(key, "a", k), collect=collect) for k in sorted({q1, q2})]
    values = run(first)
    second, le90 = [], {}
    for key, c in live.items():
        k1, k2 = _median_ranks(c.n)
        med = medians[key] = _median(values[(key, "d", k1)], values[(key, "d", k2)])
        q1, q2, t = _quantile_ranks(c.n)
        le90[key] = lerp(values[(key, "a", q1)], values[(key, "a", q2)], t)
        top = float(np.float32(max(abs(c.d_min - med), abs(c.d_max - med))) * np.float32(1.0001)) + 1e-6
        second += [Selection(k, 0.0, top, c.n, key=(key, "e", k), collect=collect) for k in sorted({k1, k2})]
    values.update(run(second))
    out = {}
    for key, c in comparisons.items():
        if key not in live:
            out[key] = c.result(None, None, None)
            continue
        k1, k2 = _median_ranks(c.n)
        nmad = float(1.4826 * _median(values[(key, "e", k1)], values[(key, "e", k2)]))
        out[key] = c.result(medians[key], nmad, le90[key])
    return out


__all__ = ["Comparison", "finish"]
