"""Height maps on disk read back as the :class:`.stages.HeightMaps` that :func:`.stages.fuse` takes.

The rasters are those *Estimate height maps* writes (image geometry, the view's RPC attached,
nodata −9999), edited or not. Their matcher's confidence threshold and σ rasters come from the
``heightmaps.json`` beside them where it lists these very maps.
"""
from __future__ import annotations

import json
import os
from typing import Optional, Sequence

import numpy as np

from ..errors import PipelineError, RPCError
from ..fusion.fuse_maps import MapRasters
from ..geotiff import open_dataset
from ..progress import Progress
from ..rpc import RPCModel
from ..views import View, ground_sampling_distance
from .matchers import DEFAULT_MIN_CONFIDENCE
from .stages import HeightMaps
from .summary import RunSummary

#: the summary ``estimate_height_maps`` writes beside the rasters, read back by ``fuse_height_maps``
SUMMARY_NAME = "heightmaps.json"


def _map_view(path: str) -> View:
    """The view a raster in image geometry belongs to (its RPC and size)."""
    try:
        rpc = RPCModel.from_file(path)
    except RPCError as exc:
        raise PipelineError(f"{exc} (a height map must carry its view's RPC)") from exc
    ds = open_dataset(path, PipelineError)
    return View(path, rpc, ds.RasterXSize, ds.RasterYSize)


def _raster_size(path: str) -> tuple[int, int]:
    ds = open_dataset(path, PipelineError)
    return ds.RasterXSize, ds.RasterYSize


def summary_beside(height_maps: Sequence[str]) -> RunSummary:
    """The ``heightmaps.json`` beside the first height map (an empty summary where absent or
    unreadable)."""
    path = os.path.join(os.path.dirname(os.path.abspath(height_maps[0])), SUMMARY_NAME)
    try:
        with open(path, encoding="utf-8") as f:
            meta = json.load(f)
        return RunSummary.from_dict(meta) if isinstance(meta, dict) else RunSummary()
    except (OSError, ValueError, TypeError):
        return RunSummary()


def _lists_these(meta: RunSummary, height_maps: Sequence[str]) -> bool:
    """Whether ``heightmaps.json`` lists these very height maps (in this order)."""
    return [os.path.abspath(p) for p in meta.height_maps or []] == [os.path.abspath(p) for p in height_maps]


def _listed_sigmas(meta: RunSummary, height_maps: Sequence[str]) -> Optional[list[str]]:
    """The σ rasters ``heightmaps.json`` lists when it lists these very height maps and they exist."""
    listed = meta.sigmas
    return listed if listed and _lists_these(meta, height_maps) and all(os.path.exists(p) for p in listed) else None


def _listed_image(meta: RunSummary, height_maps: Sequence[str], k: int, view: View) -> Optional[View]:
    """The image the ``k``-th height map was matched in, where ``heightmaps.json`` lists these very
    maps and the image (or its window) is there with the map's size: its colours go to the
    points; None otherwise."""
    if not _lists_these(meta, height_maps) or k >= len(meta.views) or not os.path.exists(meta.views[k].path):
        return None
    record = meta.views[k]
    if record.size and list(record.size) != [view.width, view.height]:
        return None
    col0, row0 = (record.window or [0, 0])[:2]
    try:
        ds = open_dataset(record.path, PipelineError)
    except PipelineError:
        return None
    if col0 + view.width > ds.RasterXSize or row0 + view.height > ds.RasterYSize:
        return None
    band = meta.band if meta.band is not None else 1
    return View(record.path, view.rpc, view.width, view.height, band=int(band), col0=int(col0), row0=int(row0))


def _typical_height(path: str, fallback: float) -> float:
    """The median height of a raster read at about 512 x 512 (nearest), ``fallback`` if none."""
    ds = open_dataset(path, PipelineError)
    band = ds.GetRasterBand(1)
    w, h = min(512, ds.RasterXSize), min(512, ds.RasterYSize)
    a = band.ReadAsArray(0, 0, ds.RasterXSize, ds.RasterYSize, buf_xsize=w, buf_ysize=h).astype(np.float32)
    nodata = band.GetNoDataValue()
    if nodata is not None and not np.isnan(nodata):
        a[a == np.float32(nodata)] = np.nan
    return float(np.nanmedian(a)) if np.isfinite(a).any() else fallback


def read_height_maps(height_maps: Sequence[str], confidences: Optional[Sequence[str]] = None,
                     sigmas: Optional[Sequence[str]] = None, min_confidence: Optional[float] = None,
                     progress: Optional[Progress] = None) -> HeightMaps:
    """The :class:`.stages.HeightMaps` of per-view height rasters (each with its RPC): confidences
    optional (then all 1); σ rasters (m) optional, default those ``heightmaps.json`` lists for these
    very maps; ``min_confidence`` default the matcher's from ``heightmaps.json`` (GCCC's without
    one). The range is the first map's median height; the GSD its RPC's at the height offset."""
    if len(height_maps) < 2:
        raise PipelineError(f"at least two height maps are needed, got {len(height_maps)}")
    for name, given in (("confidence", confidences), ("sigma", sigmas)):
        if given is not None and len(given) != len(height_maps):
            raise PipelineError(f"{len(given)} {name} rasters for {len(height_maps)} height maps")
    progress = progress or Progress()
    meta = summary_beside(height_maps)
    if min_confidence is None:
        try:
            min_confidence = float(meta.min_confidence if meta.min_confidence is not None
                                   else DEFAULT_MIN_CONFIDENCE)
        except (ValueError, TypeError):
            min_confidence = DEFAULT_MIN_CONFIDENCE
    if sigmas is None:
        sigmas = _listed_sigmas(meta, height_maps)
    maps = []
    for k, path in enumerate(height_maps):
        progress.check()
        view = _map_view(path)
        for name, given in (("confidence", confidences), ("sigma", sigmas)):
            if given and _raster_size(given[k]) != (view.width, view.height):
                raise PipelineError(f"{given[k]}: the {name} raster has another size than the height map {path}")
        maps.append(MapRasters(view, path, confidences[k] if confidences else None, sigmas[k] if sigmas else None,
                               image=_listed_image(meta, height_maps, k, view)))
    ref = maps[0].view
    mid = _typical_height(height_maps[0], ref.rpc.height_off)
    return HeightMaps(maps, min_confidence, (mid, mid), ground_sampling_distance(ref, ref.rpc.height_off))
