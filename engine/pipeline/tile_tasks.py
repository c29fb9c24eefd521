"""Matching as tasks: one (reference view, tile) a task, its result a file in a work folder.

A task carries only what a process elsewhere can use: image paths, RPC models, the tile window,
the height range and the matcher's settings — never an open dataset or a model.
:func:`run_tile_task` is what a worker runs: it builds the matcher once per process
(:func:`cached_matcher`), matches the tile and writes the tile's core to the work folder
(atomically: a tile file is complete or absent). The work folder's ``run.json`` holds a key over
everything that decides the tiles (views, RPCs, heights, matcher, weights, tile size, plugin
version), so a run that was killed resumes from the tiles it finished, and a changed run starts
afresh.

Shapes: tile arrays (core rows, core cols) float32; heights metres; pixel convention RPC native.
"""
from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import os
import shutil
from typing import Optional, Sequence

import numpy as np

from ..rpc import RPCModel
from ..rpc.windows import Tile, border_reach, make_tiles
from ..views import View
from .matchers import WEIGHTS, Matcher, MatcherSpec, MatchResult, capabilities

KEY_VERSION = 1
#: source pixels read beyond what a tile's border rays reach (the matchers' windows)
SOURCE_MARGIN_PX = 48


def source_window(ref: View, src: View, tile, heights: tuple[float, float],
                  margin: int = SOURCE_MARGIN_PX) -> Optional[tuple[int, int, int, int]]:
    """(c0, r0, w, h) of the source pixels the tile's rays reach, or None if none."""
    cols, rows = border_reach(ref.rpc, src.rpc, tile.c0, tile.r0, tile.w, tile.h, heights)
    c0 = int(max(0, np.floor(np.nanmin(cols)) - margin))
    r0 = int(max(0, np.floor(np.nanmin(rows)) - margin))
    c1 = int(min(src.width, np.ceil(np.nanmax(cols)) + margin + 1))
    r1 = int(min(src.height, np.ceil(np.nanmax(rows)) + margin + 1))
    if c1 - c0 < 16 or r1 - r0 < 16:
        return None
    return c0, r0, c1 - c0, r1 - r0


@dataclasses.dataclass(frozen=True)
class ViewRef:
    """A view as a task carries it: path, RPC (the model itself, pickled with its inverse, so a
    worker localizes exactly as this process does), size (pixels), the band matched, its mask."""

    path: str
    rpc: RPCModel
    width: int
    height: int
    band: int = 1
    mask: Optional[str] = None
    col0: int = 0
    row0: int = 0

    @classmethod
    def of(cls, view: View) -> "ViewRef":
        return cls(view.path, view.rpc, view.width, view.height, view.band, view.mask, view.col0, view.row0)

    def view(self) -> View:
        return View(self.path, self.rpc, self.width, self.height, band=self.band, mask=self.mask,
                    col0=self.col0, row0=self.row0)


@dataclasses.dataclass(frozen=True)
class TileTask:
    """Match tile ``tile_index`` of view ``view_index`` (``ref``) against ``sources``."""

    view_index: int
    tile_index: int
    ref: ViewRef
    sources: tuple[ViewRef, ...]
    tile: Tile
    heights: tuple[float, float]


_MATCHERS: dict[MatcherSpec, Matcher] = {}


def cached_matcher(spec: MatcherSpec) -> Matcher:
    """The matcher of ``spec``, built once per process (a worker loads the weights once)."""
    if spec not in _MATCHERS:
        _MATCHERS[spec] = spec.build()
    return _MATCHERS[spec]


def match_tile(task: TileTask, matcher: Matcher) -> Optional[dict]:
    """{"height", "confidence", "sigma" (or None)} of the tile's core, or None when no source
    window reaches it."""
    ref, *sources = [task.ref.view()] + [s.view() for s in task.sources]
    tile = task.tile
    imgs, rpcs = [], []
    for src in sources:
        win = source_window(ref, src, tile, task.heights)
        if win is None:
            continue
        c0, r0, w, h = win
        img = src.read(c0, r0, w, h)
        usable = src.read_valid(c0, r0, w, h)  # nodata and masked source pixels: NaN, never matched
        imgs.append(img if usable.all() else np.where(usable, img, np.nan).astype(np.float32))
        rpcs.append(src.rpc.crop(c0, r0, w, h))
    if not imgs:
        return None
    out = matcher(ref.read(tile.c0, tile.r0, tile.w, tile.h), ref.rpc.crop(tile.c0, tile.r0, tile.w, tile.h),
                  imgs, rpcs, task.heights)
    (a, b), (c, d) = tile.core_rows, tile.core_cols
    sl = (slice(a - tile.r0, b - tile.r0), slice(c - tile.c0, d - tile.c0))
    valid = ref.read_valid(tile.c0, tile.r0, tile.w, tile.h)[sl]  # nodata and masked pixels get no height
    height = out.height[sl] if valid.all() else np.where(valid, out.height[sl], np.nan).astype(np.float32)
    return {"height": height, "confidence": out.confidence[sl],
            "sigma": None if out.sigma is None else out.sigma[sl]}


class WorkFolder:
    """Tile results of one run in ``path`` (a folder the workers share): ``run.json`` with the
    run's key, ``tiles/v<view>_t<tile>.npz`` (or ``.none`` where no source reaches the tile)."""

    def __init__(self, path: str, key: str = "") -> None:
        self.path = os.path.abspath(path)
        self.key = key
        self.tiles = os.path.join(self.path, "tiles")

    def open(self) -> int:
        """Make the folder ready; tiles of another run (another key) are removed. Returns the
        number of finished tiles kept."""
        meta = os.path.join(self.path, "run.json")
        try:
            with open(meta, encoding="utf-8") as f:
                same = json.load(f).get("key") == self.key
        except (OSError, ValueError, AttributeError):
            same = False
        if not same and os.path.isdir(self.tiles):
            shutil.rmtree(self.tiles)
        os.makedirs(self.tiles, exist_ok=True)
        if not same:
            from ..atomic import atomic_write_text

            atomic_write_text(meta, json.dumps({"key": self.key, "what": "tcsatmvs matching tiles"}, indent=2))
        return sum(1 for name in os.listdir(self.tiles) if not name.startswith("."))

    def tile_path(self, view_index: int, tile_index: int) -> str:
        return os.path.join(self.tiles, f"v{view_index}_t{tile_index}.npz")

    def done(self, task: TileTask) -> bool:
        p = self.tile_path(task.view_index, task.tile_index)
        return os.path.exists(p) or os.path.exists(p[:-4] + ".none")

    def save(self, task: TileTask, arrays: Optional[dict]) -> str:
        """Write a tile's arrays (None: no source reached it) atomically; returns the path."""
        path = self.tile_path(task.view_index, task.tile_index)
        if arrays is None:
            path = path[:-4] + ".none"
            open(path, "wb").close()
            return path
        tmp = os.path.join(self.tiles, f".tmp-v{task.view_index}_t{task.tile_index}-{os.getpid()}.npz")
        np.savez(tmp, **{k: v for k, v in arrays.items() if v is not None})
        os.replace(tmp, path)
        return path

    def load(self, task: TileTask) -> Optional[dict]:
        path = self.tile_path(task.view_index, task.tile_index)
        if not os.path.exists(path):
            return None
        with np.load(path) as z:
            return {"height": z["height"], "confidence": z["confidence"],
                    "sigma": z["sigma"] if "sigma" in z.files else None}

    def remove(self) -> None:
        shutil.rmtree(self.path, ignore_errors=True)


def run_tile_task(task: TileTask, spec: MatcherSpec, work_path: str) -> str:
    """What a worker runs: match the tile with the process's matcher, on one torch thread as
    in-process matching does (the same sums, the same heights: a worker's threads run tiles side
    by side instead), and save it in the work folder ``work_path`` (returns the tile's file)."""
    try:
        import torch

        torch.set_num_threads(1)  # a worker process of ours: left so for its next tiles
    except ImportError:
        pass
    return WorkFolder(work_path).save(task, match_tile(task, cached_matcher(spec)))


def tile_tasks(views: Sequence[View], heights: tuple[float, float], tile_hw, dem=None) -> list[TileTask]:
    """Every (reference view, tile) task: each view as reference in turn, the others as sources;
    each searching ``heights`` (m), or with ``dem`` (a :class:`..dem.LoadedDEM`) the DEM's heights
    over the tile's footprint with its margin, within ``heights`` (:func:`tile_heights`)."""
    refs = [ViewRef.of(v) for v in views]
    tasks = []
    lo, hi = float(heights[0]), float(heights[1])
    for i, v in enumerate(views):
        sources = tuple(r for j, r in enumerate(refs) if j != i)
        for k, tile in enumerate(make_tiles(v.width, v.height, tile_hw)):
            rng = (lo, hi) if dem is None else tile_heights(v, tile, dem, (lo, hi))
            tasks.append(TileTask(i, k, refs[i], sources, tile, rng))
    return tasks


def tile_heights(view: View, tile: Tile, dem, heights: tuple[float, float]) -> tuple[float, float]:
    """The DEM's (lowest − margin, highest + margin) over the tile's footprint (its window, halo
    included, localized at both ends of ``heights``: the ground any of its pixels can see),
    clipped to ``heights``; ``heights`` itself where the DEM holds no value there."""
    lo, hi = heights
    cs, rs = np.meshgrid(np.linspace(tile.c0 - 0.5, tile.c0 + tile.w - 0.5, 4),
                         np.linspace(tile.r0 - 0.5, tile.r0 + tile.h - 0.5, 4))
    lon, lat = [], []
    for z in (lo, hi):
        a, b = view.rpc.localize(cs.ravel(), rs.ravel(), np.full(cs.size, z))
        lon.append(np.asarray(a)), lat.append(np.asarray(b))
    lon, lat = np.concatenate(lon), np.concatenate(lat)
    ok = np.isfinite(lon) & np.isfinite(lat)
    found = dem.range_over(lon[ok], lat[ok]) if ok.any() else None
    if found is None:
        return float(lo), float(hi)
    t_lo, t_hi = max(lo, found[0]), min(hi, found[1])
    return (float(t_lo), float(t_hi)) if t_hi > t_lo else (float(lo), float(hi))


def assemble(view: View, tasks: Sequence[TileTask], results: Sequence[Optional[dict]]) -> MatchResult:
    """The full view's :class:`.matchers.MatchResult` from its tiles' cores."""
    full = (view.height, view.width)
    out = MatchResult(np.full(full, np.nan, np.float32), np.full(full, -1.0, np.float32))
    for task, arrays in zip(tasks, results):
        if arrays is None:
            continue
        (a, b), (c, d) = task.tile.core_rows, task.tile.core_cols
        out.height[a:b, c:d] = arrays["height"]
        out.confidence[a:b, c:d] = arrays["confidence"]
        if arrays["sigma"] is not None:
            if out.sigma is None:
                out.sigma = np.full(full, np.nan, np.float32)
            out.sigma[a:b, c:d] = arrays["sigma"]
    return out


def tiles_to_rasters(views: Sequence[View], tasks: Sequence[TileTask], work: WorkFolder, folder: str,
                     names: Optional[Sequence[str]] = None, nodata: Optional[float] = None,
                     with_rpc: bool = False, progress=None) -> tuple[list[dict], list[float]]:
    """Each view's tiles (in ``work``) as height, confidence and (where the matcher gave one) σ
    rasters in ``folder``, tile core by tile core: ``<name>_<kind>.tif`` with ``names`` (default
    ``v<i>``), ``nodata`` (None: NaN, a work raster) and the view's RPC attached when
    ``with_rpc`` (each written atomically then). Returns ({kind: path} per view, the share of
    each view's pixels with a height)."""
    from ..geotiff import geotiff_writer

    os.makedirs(folder, exist_ok=True)
    paths, valid = [], []
    for i, v in enumerate(views):
        mine = [t for t in tasks if t.view_index == i]
        files = [work.tile_path(t.view_index, t.tile_index) for t in mine]
        has_sigma = False
        for f in files:
            if os.path.exists(f):
                with np.load(f) as z:
                    has_sigma = "sigma" in z.files
                break
        kinds = ("height", "confidence", "sigma") if has_sigma else ("height", "confidence")
        name = names[i] if names else f"v{i}"
        out = {k: os.path.join(folder, f"{name}_{k}.tif") for k in kinds}
        rpc = v.rpc.to_gdal_metadata() if with_rpc else None
        count = 0
        with contextlib.ExitStack() as stack:
            writers = {k: stack.enter_context(geotiff_writer(p, v.width, v.height, rpc=rpc, nodata=nodata,
                                                             atomic=with_rpc)) for k, p in out.items()}
            for t in mine:
                if progress is not None:
                    progress.check()
                arrays = work.load(t)
                if arrays is None:
                    continue
                (a, _), (c, _) = t.tile.core_rows, t.tile.core_cols
                for k, write in writers.items():
                    write(arrays[k], a, c)
                count += int(np.isfinite(arrays["height"]).sum())
        paths.append(out)
        valid.append(count / (v.width * v.height))
    return paths, valid


def _file_stamp(path: Optional[str]) -> Optional[list]:
    if not path or not os.path.exists(path):
        return None
    st = os.stat(path)
    return [os.path.abspath(path), st.st_size, st.st_mtime_ns]


def plugin_version() -> str:
    """The plugin's version from its metadata.txt ("unknown" where absent)."""
    path = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "metadata.txt")
    try:
        with open(path, encoding="utf-8") as f:
            for line in f:
                if line.startswith("version="):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def run_key(views: Sequence[View], heights, spec: MatcherSpec, tile_hw, extra: Optional[dict] = None) -> str:
    """A hash of everything that decides the tiles: the views (path, size, file stamp, RPC as
    oriented, band, mask file stamp, window), the height range, the matcher (method, weights
    file stamp, its parameters), the tile size, the plugin's version and ``extra`` (the adaptation's settings)."""
    from .matchers import default_weights

    spec_d = {"method": spec.method, "device": spec.device,
              "weights": _file_stamp(spec.model_path or default_weights(spec.method))
              if WEIGHTS in capabilities(spec.method) else None,
              "gccc": None if spec.gccc is None else dataclasses.asdict(spec.gccc),
              "network": None if spec.network is None else dataclasses.asdict(spec.network)}
    doc = {"v": KEY_VERSION, "version": plugin_version(), "extra": extra, "heights": [float(h) for h in heights],
           "tile": list(tile_hw), "matcher": spec_d,
           "views": [[_file_stamp(v.path), v.width, v.height, sorted(v.rpc.to_gdal_metadata().items()), v.band,
                      _file_stamp(v.mask) if v.mask else None, v.col0, v.row0] for v in views]}
    return hashlib.sha256(json.dumps(doc, sort_keys=True, default=str).encode()).hexdigest()
