"""The heights a tile's surface spans, from GCCC at reduced resolution: the network's search range.

The network is trained on crops whose height range is their scene's (tens to a hundred and
fifty metres), and its first stage divides whatever range it is given into 32 planes. A real
scene's range, as RPCs give it (HEIGHT_OFF ± HEIGHT_SCALE: a kilometre and more) or as a user
sets it to be safe, is many times wider, and over it the network falls apart, while GCCC,
whose coarse-to-fine pyramid sweeps the whole range only at its coarsest level, does not
(docs/network.md, "The search range"). So before the network runs, GCCC matches the tile with
the views downsampled (cheap: a quarter of the pixels at factor 2) over the given range, and
the network searches the heights it found, widened by a margin, when they are much narrower
than the range given. Where GCCC proposes and the network refines, the proposal (GCCC at full
resolution over the given range) is taken on the probe's grid instead, and no probe runs
(:func:`surface_range`).

Shapes: images (rows, cols), any numeric type; heights metres (ellipsoidal); pixel convention
RPC native.
"""
from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from ..fusion.median import nan_median_filter
from ..matching import GCCCParams, gccc_height_map
from ..matching.gccc import PROPOSAL_WINDOW_GROUND_M
from ..rpc import RPCModel

#: resolution factor of the probe (2: a quarter of the pixels)
PROBE_FACTOR = 2
#: percentiles of the probe's heights taken as the surface's extent, after a MEDIAN x MEDIAN
#: median: stray matches are isolated and the median removes them, objects are not
PROBE_PERCENTILES = (0.5, 99.5)
MEDIAN = 5
#: margin added below and above: this share of the extent, and at least MIN_MARGIN_M metres
#: (tall, narrow objects that the downsampled probe misses stay inside the search)
MARGIN_FRACTION = 0.25
MIN_MARGIN_M = 25.0
#: the probe's range replaces the given one only when narrower than this share of it
NARROW_IF_BELOW = 0.5
#: fewer probe pixels with a height than this share of the probe: keep the given range
MIN_VALID_SHARE = 0.05
#: the probe's GCCC: two levels, no semi-global aggregation, SNCC threshold 0.5, its window
#: spanning the proposals' 4.5 m (the network's search ranges were measured with it so; its
#: percentiles already discard stray matches)
PROBE_PARAMS = GCCCParams(levels=2, sgm_p1=0.0, sgm_p2=0.0, min_score=0.5, lsm_iterations=0,
                          window_ground_m=PROPOSAL_WINDOW_GROUND_M)


def downsample(img: np.ndarray, f: int) -> np.ndarray:
    """Mean over f x f blocks (the image cut to a multiple of f), float32."""
    a = np.asarray(img, dtype=np.float32)
    r, c = (a.shape[0] // f) * f, (a.shape[1] // f) * f
    return a[:r, :c].reshape(r // f, f, c // f, f).mean(axis=(1, 3))


def probe_height_range(ref_img: np.ndarray, ref_rpc: RPCModel, src_imgs: Sequence[np.ndarray],
                       src_rpcs: Sequence[RPCModel], height_range: tuple[float, float],
                       device: str = "cpu", factor: int = PROBE_FACTOR,
                       params: Optional[GCCCParams] = None) -> tuple[float, float]:
    """(lo, hi) metres for the network to search: the probe's extent plus margins, within
    ``height_range``; ``height_range`` itself when the probe finds too little or is not much
    narrower (:data:`NARROW_IF_BELOW`)."""
    lo, hi = (float(v) for v in height_range)
    if min(ref_img.shape) < 16 * factor:
        return lo, hi
    ref = downsample(ref_img, factor)
    srcs = [downsample(s, factor) for s in src_imgs]
    rpc_f = 1.0 / factor
    h, _ = gccc_height_map(ref, ref_rpc.scale(rpc_f), srcs, [r.scale(rpc_f) for r in src_rpcs], (lo, hi),
                           params or PROBE_PARAMS, device)
    return surface_range(h, (lo, hi))


def surface_range(h: np.ndarray, height_range: tuple[float, float]) -> tuple[float, float]:
    """The probe's rule on a height map ``h`` (metres, NaN = none) of the tile searched over
    ``height_range``: its :data:`PROBE_PERCENTILES` after a :data:`MEDIAN` median, plus margins,
    within the range; the range itself when ``h`` has too few heights or the narrowed range is not
    much narrower. GCCC's full-resolution proposal answers the probe's question where the
    network refines it (:class:`.matchers.RefiningMatcher`)."""
    lo, hi = (float(v) for v in height_range)
    h = nan_median_filter(np.asarray(h, dtype=np.float32), MEDIAN)
    v = h[np.isfinite(h)]
    if v.size < MIN_VALID_SHARE * h.size:
        return lo, hi
    p_lo, p_hi = np.percentile(v, PROBE_PERCENTILES)
    margin = max(MIN_MARGIN_M, MARGIN_FRACTION * (p_hi - p_lo))
    n_lo, n_hi = max(lo, float(p_lo) - margin), min(hi, float(p_hi) + margin)
    if n_hi - n_lo >= NARROW_IF_BELOW * (hi - lo):
        return lo, hi
    return n_lo, n_hi
