"""Adjusting the RPCs of image files: oriented views as VRTs and the adjustment's report.

``adjust_rpc_files`` reads the views, finds the tie points, runs the block adjustment (with
control points where given) and writes, per view, ``<name>.vrt`` — a VRT over the untouched
image carrying the adjusted RPC, which QGIS and every algorithm open as the image — and
``adjustment.json`` (per view, in the order given: file, model, parameters, tie points, residuals
before and after; control points' residuals). Outputs are complete or absent.
"""
from __future__ import annotations

import json
import os
import warnings
from typing import Callable, Optional, Sequence

from ..atomic import atomic_folder
from ..errors import PipelineError
from ..progress import Progress
from ..vertical import to_ellipsoidal
from ..views import height_range, prepare_run
from .adjustment import MODELS, GroundControlPoint
from .correction import write_vrt
from .orient import orient_views

#: the keys of a control point record (:func:`adjust_rpc_files`)
GCP_KEYS = ("lon", "lat", "height", "image", "col", "row")


def _control_points(records: Sequence[dict], views, names: Sequence[str],
                    heights_datum: str = "ellipsoid") -> list[GroundControlPoint]:
    """GroundControlPoints of ``records`` (:data:`GCP_KEYS`, ``name`` optional); the image named
    by file name without folder, as among ``names``; each point inside its image (or the window
    of it that an extent cut: the point then moves into the window's pixels); heights in
    ``heights_datum``, made ellipsoidal (:func:`..vertical.to_ellipsoidal`)."""
    out = []
    for k, g in enumerate(records):
        label = g.get("name") or f"GCP {k + 1}"
        missing = [key for key in GCP_KEYS if g.get(key) is None]
        if missing:
            raise PipelineError(f"{label}: no {', '.join(missing)}")
        if g["image"] not in names:
            raise PipelineError(f"{label}: the image {g['image']!r} is none of the views ({', '.join(names)})")
        v = names.index(g["image"])
        view = views[v]
        col, row = float(g["col"]) - view.col0, float(g["row"]) - view.row0
        if not (-0.5 <= col <= view.width - 0.5 and -0.5 <= row <= view.height - 0.5):
            where = (f"the window the extent reaches ({view.width} x {view.height} px at ({view.col0}, "
                     f"{view.row0}))" if view.col0 or view.row0 else f"{view.width} x {view.height} px")
            raise PipelineError(f"{label}: ({float(g['col']):g}, {float(g['row']):g}) lies outside {g['image']} "
                                f"({where}, RPC pixel convention)")
        h = float(to_ellipsoidal(float(g["height"]), float(g["lon"]), float(g["lat"]), heights_datum))
        out.append(GroundControlPoint(float(g["lon"]), float(g["lat"]), h, v, col, row, label))
    return out


def adjust_rpc_files(paths: Sequence[str], out_folder: str, model: str = "shift", reference: Optional[str] = None,
                     gcps: Sequence[dict] = (), height_range_m: Optional[tuple] = None,
                     progress: Optional[Callable[[float, str], None]] = None,
                     is_canceled: Optional[Callable[[], bool]] = None, anchor: str = "reference",
                     band: int = 1, extent=None, dem=None, heights_datum: str = "ellipsoid",
                     datum: Optional[str] = None) -> dict:
    """Orient the views ``paths`` and write ``<name>.vrt`` per view and ``adjustment.json`` into
    ``out_folder`` (new or empty); returns the report.

    Args:
        model: "shift" (2 parameters a view) or "affine" (6).
        reference: the view held fixed without control points (default the most nadir).
        gcps: control points, dicts with ``lon``, ``lat`` (degrees), ``height`` (m, in ``heights_datum``),
            ``image`` (the view's file name without folder), ``col``, ``row`` (pixels, RPC
            convention) and optionally ``name``; with them the orientation is absolute.
        height_range_m: (min, max) metres for the tie points' search; default the RPCs'.
        heights_datum: the vertical datum of the control points' heights and ``height_range_m``
            ("ellipsoid", "egm96", "egm2008").
        band: the band the tie points are matched on (1-based; 0 = each view's mean).
        extent: an area of interest (:class:`..extent.Extent`): the tie points are sought only in
            the window of each view it reaches; the corrections, estimated there, are written
            into each whole view's RPC.
        dem: a coarse DEM (:class:`..dem.InitialDEM`): the tie points search its heights over
            the area, with its margin, instead of the RPCs' range.
        datum: the 0.11 name of ``anchor``, for this version only (a DeprecationWarning).
        anchor: without control points, "reference" (held fixed) or "mean" (every view corrected,
            the corrections smallest in total).
    """
    if datum is not None:
        warnings.warn("adjust_rpc_files(datum=...) is deprecated and goes in the next version: use anchor=...",
                      DeprecationWarning, stacklevel=2)
        anchor = datum
    progress = Progress.of(progress, is_canceled)
    if model not in MODELS:
        raise PipelineError(f"the correction model must be one of {', '.join(MODELS)}; got {model!r}")
    names = [os.path.basename(str(p)) for p in paths]
    stems = [os.path.splitext(n)[0] for n in names]
    if len(set(stems)) != len(stems):
        raise PipelineError(f"two views share a name ({', '.join(names)}): their VRTs would collide")
    out_folder = os.path.abspath(out_folder)
    if os.path.isdir(out_folder) and os.listdir(out_folder):
        raise PipelineError(f"{out_folder}: the output folder exists and is not empty")
    prepared = prepare_run(list(paths), reference, height_range_m, band, extent=extent, dem=dem,
                           heights_datum=heights_datum)
    ordered, heights = prepared.views, prepared.heights
    by_path = {v.path: v for v in ordered}
    views = [by_path[str(p)] for p in paths]                      # the order given
    ref = [str(p) for p in paths].index(ordered[0].path)
    points = _control_points(gcps, views, names, heights_datum)
    if points:  # search the heights the control points span too
        heights = height_range(views, (min(heights[0], min(g.height for g in points) - 50.0),
                                       max(heights[1], max(g.height for g in points) + 50.0)))
    o = orient_views(views, heights, model, ref, points, progress=progress.sub(0.0, 0.9), anchor=anchor)
    report = o.summary()
    for entry, name in zip(report["views"], names):
        entry["file"] = name
    report["reference"] = None if report["reference"] is None else os.path.basename(report["reference"])
    with atomic_folder(out_folder, ".tmp-adjust-") as tmp:  # an empty folder there may go
        progress(0.95, "writing the adjusted views")
        for v, stem, entry in zip(o.views, stems, report["views"]):
            write_vrt(v.path, whole_view_rpc(v), os.path.join(tmp, f"{stem}.vrt"))
            entry["vrt"] = f"{stem}.vrt"
        with open(os.path.join(tmp, "adjustment.json"), "w", encoding="utf-8") as f:
            json.dump(report, f, indent=2)
        progress.check()
    progress(1.0, "done")
    return report


def whole_view_rpc(view):
    """The RPC of ``view``'s whole file: a window's RPC (:meth:`..views.View.window`) moved back
    by its offset (exact: only the image offsets move)."""
    if not (view.col0 or view.row0):
        return view.rpc
    from osgeo import gdal

    ds = gdal.Open(view.path)
    out = view.rpc.crop(-view.col0, -view.row0, ds.RasterXSize, ds.RasterYSize)
    out.source = view.rpc.source
    return out
