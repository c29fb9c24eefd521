"""A model of a full scene on 1 to 128 workers, from dask's own task stream of a measured run.

Run: ``.venv/bin/python benchmarks/bench_scene_model.py [--workers 2] [--side 40000]``. The real
Pléiades triplet of ``../shared/data`` is reconstructed with the defaults on a local cluster of
``--workers`` worker processes (the pipeline's own local cluster, its scheduler's address given
to ``reconstruct_dsm``), while a second client records the scheduler's task stream
(``distributed.get_task_stream``): every task's compute time by kind (the tiles' matching,
the fusion's consistency blocks), the bytes each tile task reads (its reference tile and source
windows, from the task itself) and writes (its ``.npz`` in the work folder), and the stages the
client runs itself (orientation, the median, the rasterization: the run summary's timings and
log).

Then a full scene of ``--side``² pixels a view (a Pléiades primary scene is about 40,000²),
three views, is predicted for 1, 2, 8, 32 and 128 workers of one core each: its tiles by the
pipeline's own tiling (``make_tiles`` at the default tile bound), each costing the measured
seconds per tile pixel; the consistency blocks likewise per pixel; the client's stages per
pixel where they scale with the scene (median, rasterization) and as measured where they do not
(orientation: the tie points are searched on views reduced to a fixed size); dask's scheduling
overhead (``--task-overhead-ms`` a task, 1 ms by distributed's documentation) and the bytes per
second the work folder must serve. The printed table and ``--json`` are what docs/scale-out.md
quotes.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def task_kind(key) -> str:
    """'tile', 'block' or 'other' from a task's key."""
    k = key if isinstance(key, str) else str(key[0] if isinstance(key, tuple) else key)
    return "tile" if "tcsatmvs-tile" in k else "block" if "run_block_task" in k else "other"


def compute_seconds(entry: dict) -> float:
    return sum(s["stop"] - s["start"] for s in entry.get("startstops", ()) if s.get("action") == "compute")


def stage_seconds(log: str) -> dict:
    """Seconds between the run log's stage lines: the median, the consistency filter, the
    rasterization and the writing (the client's own stages)."""
    marks = []
    for line in log.splitlines():
        for name, text in (("median", "median of the height maps"), ("consistency", "consistency filter"),
                           ("rasterization", "rasterizing"), ("writing", "writing the DSM"), ("end", "done")):
            if text in line:
                marks.append((name, float(line.split()[0].rstrip("s")) if line.split()[0][0].isdigit() else None))
    return {a: b - t for (a, t), (_, b) in zip(marks, marks[1:]) if t is not None and b is not None}


def read_bytes_per_tile_pixel(paths, summary: dict) -> float:
    """Bytes a tile task reads from the views (its reference tile and each source's window over
    the run's height range, at each file's sample size) per reference tile pixel."""
    from osgeo import gdal

    from tcsatmvs.engine.pipeline.tile_tasks import source_window, tile_tasks
    from tcsatmvs.engine.views import load_views

    views = load_views([v["path"] for v in summary["views"]])
    size = {v.path: gdal.GetDataTypeSize(gdal.Open(v.path).GetRasterBand(1).DataType) // 8 for v in views}
    heights = tuple(summary["height_range_m"])
    total = ref_px = 0
    for task in tile_tasks(views, heights, tuple(summary["tile_size"])):
        ref, srcs = task.ref.view(), [s.view() for s in task.sources]
        ref_px += task.tile.h * task.tile.w
        total += task.tile.h * task.tile.w * size[ref.path]
        for src in srcs:
            win = source_window(ref, src, task.tile, heights)
            if win is not None:
                total += win[2] * win[3] * size[src.path]
    return total / max(ref_px, 1)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2, help="worker processes of the measured run (default 2)")
    ap.add_argument("--side", type=int, default=40000, help="pixels a side of the predicted scene's views")
    ap.add_argument("--task-overhead-ms", type=float, default=1.0, help="dask's scheduling cost a task")
    ap.add_argument("--json", help="write the measurements and the prediction to this file")
    args = ap.parse_args()

    import numpy as np
    from distributed import get_task_stream

    from tcsatmvs.engine.pipeline import RunSettings, reconstruct_dsm
    from tcsatmvs.engine.pipeline.cluster import open_client
    from tcsatmvs.engine.pipeline.tiled_matching import TILE_HW
    from tcsatmvs.engine.rpc.windows import make_tiles

    data = ROOT.parent / "shared" / "data" / "pleiades_triplet"
    views = [str(data / n) for n in ("img_02.tif", "img_01.tif", "img_03.tif")]
    with tempfile.TemporaryDirectory() as tmp, open_client(f"local:{args.workers}") as client:
        lines = []

        def progress(fraction, message=None):
            if message:
                lines.append(f"{time.perf_counter() - t0:.2f} {message}")

        with get_task_stream(client=client) as stream:
            t0 = time.perf_counter()
            s = reconstruct_dsm(views, os.path.join(tmp, "dsm.tif"),
                                run=RunSettings(scheduler=client.scheduler.address,
                                                work_folder=os.path.join(tmp, "work")),
                                progress=progress).to_dict()
            wall = time.perf_counter() - t0
        tasks = stream.data
        npz = [p.stat().st_size for p in Path(tmp, "work").rglob("*.npz")] if Path(tmp, "work").exists() else []
    by_kind: dict[str, list[float]] = {}
    for e in tasks:
        by_kind.setdefault(task_kind(e["key"]), []).append(compute_seconds(e))
    tile_px = sum(t.h * t.w for v in s["views"] for t in make_tiles(v["size"][0], v["size"][1],
                                                                     tuple(s["tile_size"])))
    view_px = sum(v["size"][0] * v["size"][1] for v in s["views"])
    stages = stage_seconds("\n".join(lines))
    tiles = by_kind.get("tile", [])
    blocks = by_kind.get("block", [])
    measured = {
        "wall_s": wall, "workers": args.workers, "timings_s": s["timings_s"], "client_stages_s": stages,
        "tile_tasks": len(tiles), "tile_task_s": {"sum": float(np.sum(tiles)), "median": float(np.median(tiles)),
                                                  "max": float(np.max(tiles))} if tiles else None,
        "block_tasks": len(blocks), "block_task_s_sum": float(np.sum(blocks)) if blocks else 0.0,
        "tile_pixels": tile_px, "view_pixels": view_px,
        "tile_written_bytes_mean": float(np.mean(npz)) if npz else None,
    }
    s_per_tile_px = measured["tile_task_s"]["sum"] / tile_px
    s_per_block_px = measured["block_task_s_sum"] / view_px
    scaled = ("median", "rasterization", "writing")
    client_per_px = sum(stages.get(k, 0.0) for k in scaled) / view_px
    fixed = s["timings_s"].get("setup", 0.0) + s["timings_s"].get("orientation", 0.0)
    read_per_px = read_bytes_per_tile_pixel(views, s)
    written_per_px = (measured["tile_written_bytes_mean"] or 0.0) / (tile_px / max(len(tiles), 1))
    measured.update(read_bytes_per_tile_pixel=read_per_px, written_bytes_per_tile_pixel=written_per_px)
    # the full scene: three views of side² pixels, the default tile bound
    full_tiles = make_tiles(args.side, args.side, TILE_HW)
    n_tasks = 3 * len(full_tiles)
    full_view_px = 3 * args.side ** 2
    px = full_tiles[0].h * full_tiles[0].w
    t_tile = s_per_tile_px * px
    rows = []
    for n in (1, 2, 8, 32, 128):
        match = math.ceil(n_tasks / n) * t_tile + n_tasks * args.task_overhead_ms / 1000.0
        consistency = s_per_block_px * full_view_px / n
        client = client_per_px * full_view_px
        total = fixed + match + consistency + client
        rate = n * (read_per_px + written_per_px) * px / t_tile
        rows.append({"workers": n, "matching_s": match, "consistency_s": consistency, "client_s": client,
                     "total_s": total, "work_folder_mb_per_s": rate / 1e6})
    print(f"measured: the real triplet, defaults, local:{args.workers}: {wall:.1f} s; {len(tiles)} tile tasks "
          f"(compute {measured['tile_task_s']['sum']:.1f} s, median {measured['tile_task_s']['median']:.2f} s), "
          f"{len(blocks)} consistency blocks ({measured['block_task_s_sum']:.1f} s); the client's stages "
          + ", ".join(f"{k} {v:.2f} s" for k, v in stages.items())
          + f"; tiles written {measured['tile_written_bytes_mean'] or 0:.0f} B a task on average")
    print(f"per pixel: matching {1e6 * s_per_tile_px:.2f} s/Mpx of tile, consistency {1e6 * s_per_block_px:.2f} "
          f"s/Mpx of view, client {1e6 * client_per_px:.2f} s/Mpx of view; orientation and set-up {fixed:.1f} s")
    print(f"predicted: three views of {args.side}² px, {n_tasks} tile tasks of {full_tiles[0].h} x {full_tiles[0].w} "
          f"({t_tile:.2f} s each):")
    print("| workers | matching | consistency | client (median, rasterization) | total | work folder |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['workers']} | {r['matching_s'] / 3600:.2f} h | {r['consistency_s'] / 3600:.2f} h | "
              f"{r['client_s'] / 3600:.2f} h | **{r['total_s'] / 3600:.2f} h** | "
              f"{r['work_folder_mb_per_s']:.0f} MB/s |")
    if args.json:
        Path(args.json).write_text(json.dumps({"measured": measured, "predicted": rows, "side": args.side}, indent=2))


if __name__ == "__main__":  # the local cluster's workers start by spawn: this guard is required
    main()
