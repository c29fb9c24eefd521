"""Geometric consistency across per-view height maps (paper section 2.5; MVSNet fusion).

A pixel p of view i with height h is reprojected into view j (localize through
i's RPC at h, project through j's); j's height there, h_j, is localized back
through j and projected into i.  p is consistent with j when the round trip
lands within ``max_reprojection_px`` of p and |h_j − h| is below
``max_height_diff_m`` metres.  Pixels consistent with at least ``min_views``
other views are kept; their fused height is the mean of h and the consistent
h_j.  Pixel convention RPC native.

With per-view height uncertainties (``sigmas``, the network's σ of Eq. 8, metres) a pixel
this test rejects is still kept, at its own height, when it is certain (σ_i ≤
``rescue_max_sigma_gsd`` GSDs), at least one other view has a height where it reprojects, and none of
them contradicts it with confidence: every such h_j lies within max(``max_height_diff``,
``rescue_sigma_factor``·σ_j) of h.  Why (not in the paper): on an untextured roof, a reference
whose sources all lie on one side of it (an off-nadir view of an along-track triplet) sees
a plateau of equally good heights, and the expectation of Eq. (7) takes its middle — a
ramp across the roof, tens of metres from end to end, with a large σ; the nadir view's
sources lie on both sides, its plateau is centred on the truth and its σ small, yet two
wrong neighbours left it no view to agree with. The second result tells such pixels apart.
"""
from __future__ import annotations

from typing import Callable, Optional, Sequence

import numpy as np
from scipy import ndimage

from ..errors import PipelineError
from ..progress import Progress
from ..views import View
from .settings import FusionSettings

#: sample(j, rows, cols) → view j's map at those (float, inside the view) pixels, nearest value
Sampler = Callable[[int, np.ndarray, np.ndarray], np.ndarray]


def array_sampler(maps: Sequence[Optional[np.ndarray]]) -> Sampler:
    """The :data:`Sampler` of in-memory (rows, cols) maps."""
    def sample(j, rows, cols):
        return ndimage.map_coordinates(maps[j], [rows, cols], order=0, mode="nearest")
    return sample


def consistent_pixels(i: int, views: Sequence[View], rows: np.ndarray, cols: np.ndarray, h: np.ndarray,
                      own_sigma: Optional[np.ndarray], sample_height: Sampler, sample_sigma: Optional[Sampler],
                      settings: FusionSettings, max_own_sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(value, keep, saved) of view ``i``'s pixels at (``rows``, ``cols``) with heights ``h`` (m,
    float64, all finite and photometrically kept): the fused height, whether it is kept, and
    whether only the uncertainty rescue kept it (``sample_sigma`` None: no rescue)."""
    vi = views[i]
    c, r = cols.astype(np.float64), rows.astype(np.float64)
    lon, lat = vi.rpc.localize(c, r, h)
    total, count = h.copy(), np.zeros(h.size, np.int32)
    seen, uncontradicted = np.zeros(h.size, np.int32), np.zeros(h.size, np.int32)
    rescue = sample_sigma is not None
    for j, vj in enumerate(views):
        if j == i:
            continue
        cj, rj = vj.rpc.project(lon, lat, h)
        inside = (cj >= 0) & (cj <= vj.width - 1) & (rj >= 0) & (rj <= vj.height - 1)
        hq = np.full(h.size, np.nan)
        if inside.any():
            hq[inside] = sample_height(j, rj[inside], cj[inside])
        good = np.isfinite(hq)
        back_c = np.full(h.size, np.nan)
        back_r = np.full(h.size, np.nan)
        if good.any():
            lo2, la2 = vj.rpc.localize(cj[good], rj[good], hq[good])
            back_c[good], back_r[good] = vi.rpc.project(lo2, la2, hq[good])
        err = np.hypot(back_c - c, back_r - r)
        agree = good & (err < settings.max_reprojection_px) & (np.abs(hq - h) < settings.max_height_diff_m)
        total[agree] += hq[agree]
        count[agree] += 1
        if rescue:
            sq = np.full(h.size, np.nan)
            if inside.any():
                sq[inside] = sample_sigma(j, rj[inside], cj[inside])
            seen += good
            with np.errstate(invalid="ignore"):
                uncontradicted += good & (np.abs(hq - h) <= np.fmax(settings.max_height_diff_m,
                                                                   settings.rescue_sigma_factor * sq))
    keep = count >= settings.min_views
    value = total / (count + 1)
    saved = np.zeros(h.size, bool)
    if rescue:
        saved = ~keep & (seen >= 1) & (uncontradicted == seen) & (own_sigma <= max_own_sigma)
        value[saved] = h[saved]
        keep |= saved
    return value, keep, saved


def consistent_heights(views: Sequence[View], heights: Sequence[np.ndarray], confidences: Sequence[np.ndarray],
                       min_confidence: float, settings: FusionSettings = FusionSettings(),
                       sigmas: Optional[Sequence[np.ndarray]] = None, gsd: float = 0.0,
                       chunk: int = 1 << 20,
                       progress: Optional[Progress] = None) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(fused, rescued): per view the filtered, fused height map (float32, NaN where rejected) and
    the bool map of the pixels only the uncertainty rescue kept, of in-memory maps.

    Args:
        min_confidence: the photometric filter's threshold (the matcher's).
        settings: ``min_views``, ``max_reprojection_px``, ``max_height_diff_m`` and the
            rescue's two settings (:class:`.settings.FusionSettings`).
        sigmas: None, or one (rows, cols) σ map (m) per view: the rescue above, for pixels whose
            own σ is at most ``settings.rescue_max_sigma_gsd`` · ``gsd`` (m).
        progress: reports each view's share and is asked for cancellation every ``chunk`` pixels.
    """
    progress = progress or Progress()
    max_own_sigma = settings.rescue_max_sigma_gsd * gsd
    if sigmas is not None and len(sigmas) != len(heights):
        raise PipelineError(f"{len(sigmas)} sigma maps for {len(heights)} height maps")
    rescue = sigmas is not None and max_own_sigma > 0
    sample_h = array_sampler(heights)
    sample_s = array_sampler(sigmas) if rescue else None
    out, rescued = [], []
    for i, (hi, ci) in enumerate(zip(heights, confidences)):
        fused = np.full(hi.shape, np.nan, np.float32)
        kept_by_rescue = np.zeros(hi.shape, bool)
        flat_h, flat_c = hi.reshape(-1), ci.reshape(-1)
        for s0 in range(0, flat_h.size, chunk):  # pixel chunks: bounded memory on large scenes
            progress.check()
            progress((i + s0 / flat_h.size) / len(heights))
            part = slice(s0, s0 + chunk)
            ok = np.isfinite(flat_h[part]) & (flat_c[part] >= min_confidence)  # photometric filter
            idx = s0 + np.flatnonzero(ok)
            if idx.size == 0:
                continue
            rows, cols = np.divmod(idx, hi.shape[1])
            own = sigmas[i].reshape(-1)[idx] if rescue else None
            value, keep, saved = consistent_pixels(i, views, rows, cols, flat_h[idx].astype(np.float64), own,
                                                   sample_h, sample_s, settings, max_own_sigma)
            kept_by_rescue.reshape(-1)[idx[saved]] = True
            fused.reshape(-1)[idx[keep]] = value[keep].astype(np.float32)
        out.append(fused)
        rescued.append(kept_by_rescue)
    return out, rescued
