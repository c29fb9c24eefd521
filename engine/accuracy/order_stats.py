"""Exact order statistics of values that come in blocks, in bounded memory.

The k-th smallest of N values (a median, a quantile) without holding the N values: each pass
over the blocks counts the values of the current candidate set in :data:`BINS` bins of its range
and keeps the bin that holds rank k, until the set is small enough (:data:`COLLECT`) to be
kept and partitioned, or holds one value only. A value's bin is ``floor((v − lo) / (hi − lo) ·
BINS)`` clipped to the bins, monotone in v, and membership of the set is the chain of bins
chosen so far — so the result is the same k-th value ``np.partition`` gives on all of them.
A selection of a few hundred million values takes two or three passes.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

#: bins of each refinement level
BINS = 4096
#: the candidate set is collected once it holds at most this many values
COLLECT = 2_000_000


class Selection:
    """The ``k``-th smallest (0-based) of the ``n`` values fed to it in each pass; ``lo``, ``hi``:
    their range (all of them lie in it); ``collect``: the candidate set's size that is kept
    (default :data:`COLLECT`)."""

    def __init__(self, k: int, lo: float, hi: float, n: Optional[int] = None, key=None,
                 collect: Optional[int] = None) -> None:
        self.k, self.key = int(k), key
        self.collect = COLLECT if collect is None else int(collect)
        self.levels: list[tuple[float, float, int]] = []  # (lo, hi, chosen bin)
        self.range = (float(lo), float(hi))
        self.below = 0           # values below the candidate set
        self.size: Optional[int] = n     # values in the candidate set (None: not known)
        self.value: Optional[float] = None
        self._reset()

    @property
    def done(self) -> bool:
        return self.value is not None

    def _collecting(self) -> bool:
        return self.size is not None and self.size <= self.collect

    def _reset(self) -> None:
        self._counts = np.zeros(BINS, np.int64)
        self._kept: list[np.ndarray] = []
        self._min, self._max = np.inf, -np.inf

    @staticmethod
    def _bin(v: np.ndarray, lo: float, hi: float) -> np.ndarray:
        if not hi > lo:
            return np.zeros(v.shape, np.int64)
        return np.clip(np.floor((v.astype(np.float64) - lo) / (hi - lo) * BINS), 0, BINS - 1).astype(np.int64)

    def _members(self, v: np.ndarray) -> np.ndarray:
        for lo, hi, b in self.levels:
            v = v[self._bin(v, lo, hi) == b]
            if v.size == 0:
                break
        return v

    def feed(self, values: np.ndarray) -> None:
        """One block's values (any order; each value fed once a pass)."""
        if self.done:
            return
        v = self._members(np.asarray(values).ravel())
        if v.size == 0:
            return
        self._min, self._max = min(self._min, float(v.min())), max(self._max, float(v.max()))
        if self._collecting():
            self._kept.append(v.copy())
        else:
            lo, hi = self.range
            self._counts += np.bincount(self._bin(v, lo, hi), minlength=BINS)

    def end_pass(self) -> None:
        """Narrow the candidate set (or take the value) once every block was fed."""
        if self.done:
            return
        if self._collecting():
            v = np.concatenate(self._kept) if self._kept else np.empty(0)
            r = self.k - self.below
            if not 0 <= r < v.size:
                raise ValueError(f"rank {self.k} not among the values (set of {v.size}, {self.below} below)")
            self.value = float(np.partition(v, r)[r])
            return
        if self._min == self._max:          # one value, however many times
            self.value = self._min
            return
        cum = np.cumsum(self._counts)
        r = self.k - self.below
        b = int(np.searchsorted(cum, r, side="right"))
        lo, hi = self.range
        self.levels.append((lo, hi, b))
        self.below += int(cum[b - 1]) if b else 0
        self.size = int(self._counts[b])
        w = (hi - lo) / BINS
        self.range = (lo + b * w - w, lo + (b + 1) * w + w)  # the bin's values, with a margin
        self._reset()


def select_all(selections: list[Selection], blocks) -> None:
    """Run passes until every selection is done; ``blocks()`` yields, for every block, a dict
    {key: values} of the selections' keys (a key missing: no values in that block)."""
    while not all(s.done for s in selections):
        for values in blocks():
            for s in selections:
                if not s.done and s.key in values:
                    s.feed(values[s.key])
        for s in selections:
            s.end_pass()


def lerp(a: float, b: float, t: float) -> float:
    """numpy's linear interpolation between neighbouring order statistics (``np.quantile``)."""
    diff = b - a
    return b - diff * (1 - t) if t >= 0.5 else a + diff * t


__all__ = ["Selection", "select_all", "lerp", "BINS", "COLLECT"]
