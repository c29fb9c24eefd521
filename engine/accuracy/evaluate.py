"""``evaluate_dsm``: every accuracy figure of a DSM against a reference.

Stages: open both rasters (CRS and geotransform required) → one evaluation
grid (the DSM's by default) → vertical datum to ellipsoidal → raw metrics,
per class, per slope bin → Nuth & Kääb co-registration → co-registered
metrics.  Returns the JSON-ready result and the arrays the report plots.
"""
from __future__ import annotations

import dataclasses
import datetime
from typing import Optional

import numpy as np

from ..errors import MetricsError
from ..progress import Progress
from .coregister import apply_shift, gradients, nuth_kaab
from .grids import geoid_to_ellipsoid, open_raster, read_on_grid
from .metrics import by_class, by_slope, height_metrics

VERTICAL = ("ellipsoid", "egm96", "egm2008")
#: resampling of the reference onto the DSM's grid (GDAL names): bilinear by default; when the
#: reference is much finer, "average", or "max" to match a DSM aggregated with the maximum
RESAMPLING = ("bilinear", "average", "max", "med")


@dataclasses.dataclass
class Evaluation:
    """The result (``summary``, JSON-ready) and the arrays behind the plots."""

    summary: dict
    estimate: np.ndarray
    reference: np.ndarray
    coregistered: Optional[np.ndarray]
    slope: np.ndarray
    geotransform: tuple
    wkt: str


@dataclasses.dataclass(frozen=True)
class EvaluationSettings:
    """How a DSM is compared with a reference.

    Attributes:
        classes: optional class raster (integers > 0; resampled by nearest neighbour).
        class_names: {value: name} for the class blocks.
        coregister: estimate and apply the Nuth & Kääb shift (raw figures are kept too).
        grid: "dsm" (resample the reference onto the DSM's grid) or "reference".
        dsm_vertical, reference_vertical: "ellipsoid", "egm96" or "egm2008".
        region: optional raster restricting the evaluation to cells whose value is at least
            ``region_min`` (an area of interest, or a synthetic scene's ``coverage.tif`` with
            ``region_min`` = the number of views: the area every view sees).
        reference_resampling: "bilinear" (default), "average", "max" or "med" (median): how the
            reference is resampled onto the DSM's grid ("max" matches a DSM rasterized with the
            maximum per cell, as the paper's).
    """

    classes: Optional[str] = None
    class_names: Optional[dict] = None
    coregister: bool = True
    grid: str = "dsm"
    dsm_vertical: str = "ellipsoid"
    reference_vertical: str = "ellipsoid"
    region: Optional[str] = None
    region_min: float = 1.0
    reference_resampling: str = "bilinear"


def evaluate_dsm(dsm: str, reference: str, settings: EvaluationSettings = EvaluationSettings(),
                 progress=None) -> Evaluation:
    """Compare ``dsm`` with ``reference`` (paths of single-band rasters, heights in metres) as
    ``settings`` says (:class:`EvaluationSettings`).

    ``progress``: a :class:`..progress.Progress` or a ``progress(fraction, message)`` callback; the
    cancellation is asked between the stages (it raises InterruptedError).
    """
    classes, class_names, coregister, grid = settings.classes, settings.class_names, settings.coregister, settings.grid
    dsm_vertical, reference_vertical = settings.dsm_vertical, settings.reference_vertical
    region, region_min, reference_resampling = settings.region, settings.region_min, settings.reference_resampling
    report = Progress.of(progress)
    for name, v in (("dsm_vertical", dsm_vertical), ("reference_vertical", reference_vertical)):
        if v not in VERTICAL:
            raise MetricsError(f"{name} must be one of {', '.join(VERTICAL)}; got {v!r}")
    if reference_resampling not in RESAMPLING:
        raise MetricsError(f"reference_resampling must be one of {', '.join(RESAMPLING)}; "
                           f"got {reference_resampling!r}")
    if grid not in ("dsm", "reference"):
        raise MetricsError(f"grid must be 'dsm' or 'reference'; got {grid!r}")
    est_r, ref_r = open_raster(dsm), open_raster(reference)
    target = est_r.grid if grid == "dsm" else ref_r.grid
    report.check()
    report(0.05, "resampling onto the evaluation grid")
    est = read_on_grid(est_r, target)
    report.check()
    ref = read_on_grid(ref_r, target, resampling=reference_resampling)
    if region:
        reg = read_on_grid(open_raster(region), target, resampling="near")
        outside = ~(np.isfinite(reg) & (reg >= region_min))
        ref[outside] = np.nan
        est[outside] = np.nan
    if not np.isfinite(est).any():
        raise MetricsError(f"{dsm}: no valid cell (all nodata) on the evaluation grid")
    if not np.isfinite(ref).any():
        raise MetricsError(f"{reference}: no valid cell (all nodata) on the evaluation grid")
    if not (np.isfinite(est) & np.isfinite(ref)).any():
        raise MetricsError(f"{dsm} and {reference} do not overlap (no cell valid in both)")
    if dsm_vertical != "ellipsoid":
        est = geoid_to_ellipsoid(est, target, dsm_vertical)
    if reference_vertical != "ellipsoid":
        ref = geoid_to_ellipsoid(ref, target, reference_vertical)
    cell = target.cell
    north_up = target.geotransform[5] < 0
    report.check()
    report(0.2, "metrics")
    tan_slope, aspect = gradients(ref, cell, north_up)
    slope = np.degrees(np.arctan(tan_slope)).astype(np.float32)
    cls = None
    if classes:
        cls_r = open_raster(classes)
        cls = read_on_grid(cls_r, target, resampling="near")
        cls = np.where(np.isfinite(cls), cls, 0).astype(np.int32)
    summary = height_metrics(est, ref)
    if cls is not None:
        summary["classes"] = by_class(est, ref, cls, class_names)
    summary["slope_bins"] = by_slope(est, ref, slope)
    moved = None
    if coregister:
        report.check()
        report(0.4, "co-registration (Nuth & Kääb)")
        shift = nuth_kaab(est, ref, cell, north_up=north_up, tan_slope=tan_slope, aspect=aspect)
        moved = apply_shift(est, shift, cell, north_up=north_up)
        co = height_metrics(moved, ref)
        if cls is not None:
            co["classes"] = by_class(moved, ref, cls, class_names)
        co["slope_bins"] = by_slope(moved, ref, slope)
        summary["coregistered"] = co
        summary["shift"] = shift.as_dict()
    report.check()
    summary["provenance"] = {
        "dsm": {"path": dsm, "crs": est_r.crs_name, "cell_m": list(est_r.grid.cell),
                "size": [est_r.grid.width, est_r.grid.height], "vertical": dsm_vertical},
        "reference": {"path": reference, "crs": ref_r.crs_name, "cell_m": list(ref_r.grid.cell),
                      "size": [ref_r.grid.width, ref_r.grid.height], "vertical": reference_vertical},
        "classes": classes,
        "region": None if not region else {"path": region, "min_value": region_min},
        "evaluation_grid": grid,
        "reference_resampling": reference_resampling if grid == "dsm" else None,
        "evaluation_cell_m": list(cell),
        "difference": "DSM minus reference (positive: the DSM is higher)",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }
    report(0.7, "done")
    return Evaluation(summary=summary, estimate=est, reference=ref, coregistered=moved, slope=slope,
                      geotransform=target.geotransform, wkt=target.wkt)
