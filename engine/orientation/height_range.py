"""The heights a run searches when none are given: the tie points' heights with a margin.

A view's RPC covers HEIGHT_OFF ± HEIGHT_SCALE, often a kilometre or more (40–1,090 m on the
Provence triplet, whose ground lies between about 50 and 330 m), and searching all of it makes
every tile read larger source windows and sweep more planes. The tie points the orientation
finds are ground points seen by the views (hundreds over a scene, textured ground and roofs
alike): their 1st and 99th percentiles of height, widened by a margin for what they miss (tall,
thin objects, hidden valley floors), bound the surface as s2p's and CARS's sparse matches bound
their disparity ranges. Percentiles, not the extremes: a track seen by two views only has no
residual that tells a wrong match along the epipolar line, and one such blunder would stretch
the range by hundreds of metres. Too few tie points: the RPCs' range stays.

Heights in metres above the ellipsoid.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

#: the tie points' heights taken as the surface's extent (percentiles)
PERCENTILES = (1.0, 99.0)
#: the margin each side, as a share of that extent, and at least MARGIN_MIN_M
MARGIN_SHARE = 0.5
MARGIN_MIN_M = 100.0
#: fewer tie points than this (finite heights): keep the RPCs' range
MIN_TIE_POINTS = 20


def tie_extent(tie_heights: Optional[np.ndarray]) -> Optional[tuple[int, float, float]]:
    """(count, lo, hi): how many tie points have a height and their :data:`PERCENTILES` (m);
    None when fewer than MIN_TIE_POINTS do."""
    if tie_heights is None:
        return None
    h = np.asarray(tie_heights, dtype=np.float64)
    h = h[np.isfinite(h)]
    if h.size < MIN_TIE_POINTS:
        return None
    t_lo, t_hi = np.percentile(h, PERCENTILES)
    return int(h.size), float(t_lo), float(t_hi)


def tie_point_range(tie_heights: Optional[np.ndarray], within: tuple[float, float],
                    given: Optional[tuple] = None) -> Optional[tuple[float, float]]:
    """(lo, hi) metres: the tie points' :data:`PERCENTILES` of height (:func:`tie_extent`) widened
    by max(MARGIN_SHARE × their span, MARGIN_MIN_M) each side, inside ``within`` (the RPCs'
    range); a bound of ``given`` (lo, hi; None = not given) stays as given. None when there are
    fewer than MIN_TIE_POINTS heights or the range would not be narrower than ``within``."""
    extent = tie_extent(tie_heights)
    if extent is None:
        return None
    _, t_lo, t_hi = extent
    margin = max(MARGIN_SHARE * (t_hi - t_lo), MARGIN_MIN_M)
    lo, hi = max(within[0], t_lo - margin), min(within[1], t_hi + margin)
    given = given or (None, None)
    lo = float(given[0]) if given[0] is not None else lo
    hi = float(given[1]) if given[1] is not None else hi
    if not hi > lo or (lo <= within[0] and hi >= within[1]):
        return None
    return lo, hi
