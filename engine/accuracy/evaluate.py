"""``evaluate_dsm``: every accuracy figure of a DSM against a reference, in bounded memory.

Stages: open both rasters (CRS and geotransform required) → one evaluation grid (the DSM's by
default) → both staged onto it strip by strip, in ellipsoidal heights (:mod:`.staged`) → raw
figures, per class, per slope bin → Nuth & Kääb co-registration on a sample of the slopes →
co-registered figures. Every pass reads the grid in strips of rows (a row of halo where slopes
are taken, the shift's reach where the DSM is moved), so memory is bounded by
``max_memory_gb`` whatever the scene's size, and the figures are those of the same formulas on
the whole grids (medians and quantiles exact: :mod:`.streamed`).
"""
from __future__ import annotations

import contextlib
import dataclasses
import datetime
import math
import os
from typing import Optional

import numpy as np
from scipy import ndimage

from ..errors import MetricsError
from ..geotiff import gdal_cache_limit
from ..progress import Progress
from .coregister import Samples, Shift, apply_shift, fit_shift, gradients, sample_ranks, usable_cells
from .grids import open_raster, vertical_of
from .metrics import SLOPE_BINS
from .staged import Staged, stage
from .streamed import Comparison, finish

#: "auto": what the raster's CRS says (ellipsoidal when it says nothing)
VERTICAL = ("ellipsoid", "egm96", "egm2008", "auto")
#: resampling of the reference onto the DSM's grid (GDAL names): bilinear by default; when the
#: reference is much finer, "average", or "max" to match a DSM aggregated with the maximum
RESAMPLING = ("bilinear", "average", "max", "med")
#: the longer side (cells) of the pictures' thinned grids
PICTURE_CELLS = 900
#: bins of the difference histogram
HISTOGRAM_BINS = 160


@dataclasses.dataclass
class Pictures:
    """What the report draws: the grids thinned (every ``step``-th row and column: DSM,
    reference, co-registered DSM or None) and the histogram of the differences (raw and
    co-registered, None without co-registration) on ``bins``."""

    estimate: np.ndarray
    reference: np.ndarray
    coregistered: Optional[np.ndarray]
    step: int
    bins: np.ndarray
    raw_counts: np.ndarray
    coregistered_counts: Optional[np.ndarray]


@dataclasses.dataclass
class Evaluation:
    """The result (``summary``, JSON-ready), the pictures' data, the staged grids (for the
    difference raster) and the shift applied (None: no co-registration)."""

    summary: dict
    pictures: Pictures
    staged: Staged
    shift: Optional[Shift]
    geotransform: tuple
    wkt: str
    #: the memory bound it ran within (GiB): the difference raster is written within it too
    max_memory_gb: float = 4.0


@dataclasses.dataclass(frozen=True)
class EvaluationSettings:
    """How a DSM is compared with a reference.

    Attributes:
        classes: optional class raster (integers > 0; resampled by nearest neighbour).
        class_names: {value: name} for the class blocks.
        coregister: estimate and apply the Nuth & Kääb shift (raw figures are kept too).
        grid: "dsm" (resample the reference onto the DSM's grid) or "reference".
        dsm_vertical, reference_vertical: "auto" (what the raster's CRS says, ellipsoidal when it
            says nothing), "ellipsoid", "egm96" or "egm2008".
        region: optional raster restricting the evaluation to cells whose value is at least
            ``region_min`` (an area of interest, or a synthetic scene's ``coverage.tif`` with
            ``region_min`` = the number of views: the area every view sees).
        reference_resampling: "bilinear" (default), "average", "max" or "med" (median): how the
            reference is resampled onto the DSM's grid ("max" matches a DSM rasterized with the
            maximum per cell, as the paper's).
        max_memory_gb: the bound on working memory (GiB): it sizes the strips the grids are read in.
    """

    classes: Optional[str] = None
    class_names: Optional[dict] = None
    coregister: bool = True
    grid: str = "dsm"
    dsm_vertical: str = "auto"
    reference_vertical: str = "auto"
    region: Optional[str] = None
    region_min: float = 1.0
    reference_resampling: str = "bilinear"
    max_memory_gb: float = 4.0


class _Strips:
    """Strip-by-strip reads of the staged grids: heights, the reference's slope and aspect (a
    row of halo), classes, the DSM moved by a shift (the shift's reach as halo)."""

    def __init__(self, staged: Staged, north_up: bool) -> None:
        self.staged, self.north_up = staged, north_up
        self.cell = (abs(staged.grid.geotransform[1]), abs(staged.grid.geotransform[5]))

    def __call__(self, shift: Optional[Shift] = None):
        st = self.staged
        for r0, r1 in st.strips():
            ref_h = st.read("reference", r0 - 1, r1 + 1)
            h0 = r0 - max(0, r0 - 1)
            ref = ref_h[h0:h0 + (r1 - r0)]
            tan_slope, aspect = gradients(ref_h, self.cell, self.north_up)
            tan_slope, aspect = tan_slope[h0:h0 + (r1 - r0)], aspect[h0:h0 + (r1 - r0)]
            est = st.read("estimate", r0, r1)
            strip = {"r0": r0, "r1": r1, "reference": ref, "estimate": est, "tan_slope": tan_slope,
                     "aspect": aspect, "slope": np.degrees(np.arctan(tan_slope)).astype(np.float32),
                     "classes": st.read("classes", r0, r1).astype(np.int32) if st.classes else None}
            if shift is not None and st.coregistered:
                strip["coregistered"] = st.read("coregistered", r0, r1)
            elif shift is not None:
                reach = int(math.ceil(abs(shift.dy) / self.cell[1])) + 2
                win = st.read("estimate", r0 - reach, r1 + reach)
                a0 = r0 - max(0, r0 - reach)
                strip["coregistered"] = apply_shift(win, shift, self.cell, self.north_up)[a0:a0 + (r1 - r0)]
            yield strip


def _groups(strip: dict, class_values, names) -> dict:
    """{comparison key: mask of the strip's cells (None = all)}: ("all",), ("class", name),
    ("slope", i)."""
    out = {("all",): None}
    if strip["classes"] is not None:
        for v in class_values:
            out[("class", (names or {}).get(int(v), str(int(v))))] = strip["classes"] == v
    for i, (lo, hi) in enumerate(zip(SLOPE_BINS[:-1], SLOPE_BINS[1:])):
        out[("slope", i)] = (strip["slope"] >= lo) & (strip["slope"] < hi)
    return out


def _differences(strip: dict, variant: str, groups: dict) -> dict:
    """{(variant, *key): (d of the cells valid in both, reference cells, estimated cells)}."""
    est, ref = strip[variant], strip["reference"]
    ref_ok, est_ok = np.isfinite(ref), np.isfinite(est)
    out = {}
    for key, mask in groups.items():
        r_ok = ref_ok if mask is None else ref_ok & mask
        e_ok = est_ok if mask is None else est_ok & mask
        both = r_ok & e_ok
        d = (est[both] - ref[both]).astype(np.float32)
        out[(variant, *key)] = (d, int(np.count_nonzero(r_ok)), int(np.count_nonzero(e_ok)))
    return out


def _collect_samples(strips: _Strips, n_usable: int) -> Samples:
    """The co-registration's samples, as :func:`.coregister.nuth_kaab` picks them on the whole grid."""
    ranks = sample_ranks(n_usable)
    parts, seen = [], 0
    for s in strips():
        usable = usable_cells(s["reference"], s["tan_slope"])
        flat = np.flatnonzero(usable)
        if ranks is not None:
            lo, hi = np.searchsorted(ranks, [seen, seen + flat.size])
            pick = flat[ranks[lo:hi] - seen]
        else:
            pick = flat
        seen += flat.size
        rr, cc = np.unravel_index(pick, usable.shape)
        asp = s["aspect"][rr, cc]
        parts.append((rr + s["r0"], cc, s["reference"][rr, cc], s["tan_slope"][rr, cc], np.cos(asp), np.sin(asp)))
    return Samples(*(np.concatenate(p) for p in zip(*parts)))


def _strip_sampler(staged: Staged):
    """``sample(rows, cols)``: the DSM bilinearly at fractional cells, read strip by strip (NaN
    where a neighbour is missing or outside the grid), as on the whole grid."""
    def sample(rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        out = np.full(rows.shape, np.nan)
        base = np.floor(rows).astype(np.int64)
        for r0, r1 in staged.strips():
            sel = np.flatnonzero((base >= r0) & (base < r1))
            if sel.size == 0:
                continue
            a0 = max(0, r0 - 2)
            win = staged.read("estimate", a0, r1 + 2)
            out[sel] = ndimage.map_coordinates(win, [rows[sel] - a0, cols[sel]], order=1, mode="constant",
                                               cval=np.nan)
        # rows beyond the grid take no strip: NaN, as outside the whole grid
        return out
    return sample


def _thin_rows(a: np.ndarray, r0: int, step: int) -> np.ndarray:
    """The strip's rows and columns of the whole grid's every ``step``-th, copied (a view would
    hold the whole strip)."""
    first = (-r0) % step
    return a[first::step, ::step].copy()


def evaluate_dsm(dsm: str, reference: str, settings: EvaluationSettings = EvaluationSettings(),
                 progress=None) -> Evaluation:
    """Compare ``dsm`` with ``reference`` (paths of single-band rasters, heights in metres) as
    ``settings`` says (:class:`EvaluationSettings`), within ``settings.max_memory_gb``.

    ``progress``: a :class:`..progress.Progress` or a ``progress(fraction, message)`` callback; the
    cancellation is asked between the strips (it raises InterruptedError). GDAL's block cache is
    held to an eighth of the memory bound meanwhile.
    """
    if not settings.max_memory_gb > 0:
        raise MetricsError(f"max_memory_gb must be positive, got {settings.max_memory_gb!r}")
    with gdal_cache_limit(int(settings.max_memory_gb * 1024**3 / 8)):
        return _evaluate(dsm, reference, settings, progress)


def _evaluate(dsm: str, reference: str, settings: EvaluationSettings, progress) -> Evaluation:
    s = settings
    report = Progress.of(progress)
    for name, v in (("dsm_vertical", s.dsm_vertical), ("reference_vertical", s.reference_vertical)):
        if v not in VERTICAL:
            raise MetricsError(f"{name} must be one of {', '.join(VERTICAL)}; got {v!r}")
    if s.reference_resampling not in RESAMPLING:
        raise MetricsError(f"reference_resampling must be one of {', '.join(RESAMPLING)}; "
                           f"got {s.reference_resampling!r}")
    if s.grid not in ("dsm", "reference"):
        raise MetricsError(f"grid must be 'dsm' or 'reference'; got {s.grid!r}")
    est_r, ref_r = open_raster(dsm), open_raster(reference)
    dsm_vertical = vertical_of(est_r) if s.dsm_vertical == "auto" else s.dsm_vertical
    reference_vertical = vertical_of(ref_r) if s.reference_vertical == "auto" else s.reference_vertical
    target = est_r.grid if s.grid == "dsm" else ref_r.grid
    report.check()
    report(0.05, "resampling onto the evaluation grid")
    staged = stage(est_r, ref_r, target, s.max_memory_gb, s.reference_resampling, dsm_vertical,
                   reference_vertical, open_raster(s.region) if s.region else None, s.region_min,
                   open_raster(s.classes) if s.classes else None, report)
    north_up = target.geotransform[5] < 0
    strips = _Strips(staged, north_up)
    step = max(1, int(np.ceil(max(target.width, target.height) / PICTURE_CELLS)))

    report(0.2, "metrics")
    comps: dict = {}
    thin_e, thin_r, n_usable = [], [], 0
    any_est = any_ref = any_both = False
    for strip in strips():
        report.check()
        groups = _groups(strip, staged.class_values, s.class_names)
        for key, (d, n_ref, n_est) in _differences(strip, "estimate", groups).items():
            comps.setdefault(key, Comparison()).add(d, n_ref, n_est)
        e, r = strip["estimate"], strip["reference"]
        any_est |= bool(np.isfinite(e).any())
        any_ref |= bool(np.isfinite(r).any())
        any_both |= bool((np.isfinite(e) & np.isfinite(r)).any())
        thin_e.append(_thin_rows(e, strip["r0"], step))
        thin_r.append(_thin_rows(r, strip["r0"], step))
        n_usable += int(np.count_nonzero(usable_cells(r, strip["tan_slope"])))
    if not any_est:
        raise MetricsError(f"{dsm}: no valid cell (all nodata) on the evaluation grid")
    if not any_ref:
        raise MetricsError(f"{reference}: no valid cell (all nodata) on the evaluation grid")
    if not any_both:
        raise MetricsError(f"{dsm} and {reference} do not overlap (no cell valid in both)")

    shift = None
    if s.coregister:
        report.check()
        report(0.4, "co-registration (Nuth & Kääb)")
        samples = _collect_samples(strips, n_usable)
        shift = fit_shift(_strip_sampler(staged), samples, strips.cell, north_up)

    raw_thin = np.concatenate(thin_e) - np.concatenate(thin_r)
    raw_ok = np.abs(raw_thin[np.isfinite(raw_thin)])
    hlim = max(float(np.quantile(raw_ok, 0.995)) if raw_ok.size else 0.5, 0.5)
    bins = np.linspace(-hlim, hlim, HISTOGRAM_BINS + 1)
    raw_counts = np.zeros(HISTOGRAM_BINS, np.int64)
    co_counts = np.zeros(HISTOGRAM_BINS, np.int64) if shift is not None else None
    thin_c = []
    report(0.5, "co-registered metrics" if shift is not None else "histogram")
    with contextlib.ExitStack() as stack:
        write_co = stack.enter_context(staged.writer("coregistered")) if shift is not None else None
        for strip in strips(shift):
            report.check()
            d = strip["estimate"] - strip["reference"]
            raw_counts += np.histogram(d[np.isfinite(d)], bins=bins)[0]
            if shift is None:
                continue
            write_co(strip["coregistered"], strip["r0"], 0)  # later passes read it, not move it again
            groups = _groups(strip, staged.class_values, s.class_names)
            for key, (dc, n_ref, n_est) in _differences(strip, "coregistered", groups).items():
                comps.setdefault(key, Comparison()).add(dc, n_ref, n_est)
            dc = strip["coregistered"] - strip["reference"]
            co_counts += np.histogram(dc[np.isfinite(dc)], bins=bins)[0]
            thin_c.append(_thin_rows(strip["coregistered"], strip["r0"], step))
    if shift is not None:
        staged.coregistered = os.path.join(staged.folder, "coregistered.tif")

    report(0.6, "medians and quantiles")

    def differences():
        for strip in strips(shift):
            report.check()
            groups = _groups(strip, staged.class_values, s.class_names)
            out = {k: v[0] for k, v in _differences(strip, "estimate", groups).items()}
            if shift is not None:
                out.update({k: v[0] for k, v in _differences(strip, "coregistered", groups).items()})
            yield out

    figures = finish(comps, differences, int(s.max_memory_gb * 1024**3))
    summary = _block(figures, "estimate", staged.classes is not None)
    if shift is not None:
        summary["coregistered"] = _block(figures, "coregistered", staged.classes is not None)
        summary["shift"] = shift.as_dict()
    summary["provenance"] = {
        "dsm": {"path": dsm, "crs": est_r.crs_name, "cell_m": list(est_r.grid.cell),
                "size": [est_r.grid.width, est_r.grid.height], "vertical": dsm_vertical},
        "reference": {"path": reference, "crs": ref_r.crs_name, "cell_m": list(ref_r.grid.cell),
                      "size": [ref_r.grid.width, ref_r.grid.height], "vertical": reference_vertical},
        "classes": s.classes,
        "region": None if not s.region else {"path": s.region, "min_value": s.region_min},
        "evaluation_grid": s.grid,
        "reference_resampling": s.reference_resampling if s.grid == "dsm" else None,
        "evaluation_cell_m": list(target.cell),
        "difference": "DSM minus reference (positive: the DSM is higher)",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }
    report(0.7, "done")
    pictures = Pictures(np.concatenate(thin_e), np.concatenate(thin_r),
                        np.concatenate(thin_c) if thin_c else None, step, bins, raw_counts, co_counts)
    return Evaluation(summary, pictures, staged, shift, target.geotransform, target.wkt, s.max_memory_gb)


def _block(figures: dict, variant: str, with_classes: bool) -> dict:
    """One variant's figures as the summary has them: all cells, "classes", "slope_bins"."""
    out = dict(figures[(variant, "all")])
    if with_classes:
        out["classes"] = {k[2]: v for k, v in figures.items() if k[0] == variant and k[1] == "class"}
    rows = []
    for i, (lo, hi) in enumerate(zip(SLOPE_BINS[:-1], SLOPE_BINS[1:])):
        m = dict(figures[(variant, "slope", i)])
        m.update({"slope_min_deg": lo, "slope_max_deg": hi})
        rows.append(m)
    out["slope_bins"] = rows
    return out


__all__ = ["evaluate_dsm", "Evaluation", "EvaluationSettings", "Pictures", "VERTICAL", "RESAMPLING"]
