"""Scale-out: the same reconstruction in-process and on a dask LocalCluster, timed in one run.

Run: ``.venv/bin/python benchmarks/bench_scaleout.py --size 512 --workers 2 [--method gccc]``.
Prints each run's wall time (setup and the cluster's start included), the cluster's time as a
ratio of the in-process one, and how far the two DSMs differ (cells valid in one only; the
largest height difference). Since 0.12 every tile runs on one torch thread, in-process (tiles
side by side, as many as cores and the memory bound hold) and in a worker, so the two DSMs are
the same whatever ``--threads`` (the process's torch threads, default cores // workers). On a
machine with as many cores as workers the cluster cannot be faster: it shows the overhead of
tasks, workers loading the matcher and tiles through the work folder; the gain is on more
machines (a scheduler address, ``--scheduler``).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=512, help="scene side in pixels")
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--terrain", default="mixed")
    ap.add_argument("--method", default="gccc", choices=("gccc", "tcsatmvs"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler", default=None, help="a scheduler address instead of local:WORKERS")
    ap.add_argument("--threads", type=int, default=None, help="PyTorch threads of the in-process run")
    ap.add_argument("--max-memory-gb", type=float, default=1.0, help="bounds the tiles (smaller: more tasks)")
    args = ap.parse_args()

    import numpy as np
    import torch
    from osgeo import gdal

    from tcsatmvs.engine.pipeline import MatcherSettings, RunSettings, reconstruct_dsm
    from tcsatmvs.engine.synthetic import make_scene

    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "scene"
        make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain=args.terrain)
        meta = json.loads((scene / "scene.json").read_text())
        views = [str(scene / v["file"]) for v in meta["view"]]
        settings = MatcherSettings(method=args.method, device="cpu")
        threads = args.threads or max(1, (os.cpu_count() or 1) // args.workers)
        torch.set_num_threads(threads)
        t0 = time.perf_counter()
        here = reconstruct_dsm(views, f"{tmp}/here.tif", settings, run=RunSettings(args.max_memory_gb)).to_dict()
        t_here = time.perf_counter() - t0
        scheduler = args.scheduler or f"local:{args.workers}"
        t0 = time.perf_counter()
        there = reconstruct_dsm(views, f"{tmp}/there.tif", settings,
                                run=RunSettings(args.max_memory_gb, scheduler)).to_dict()
        t_there = time.perf_counter() - t0
        a = gdal.Open(f"{tmp}/here.tif").ReadAsArray()
        b = gdal.Open(f"{tmp}/there.tif").ReadAsArray()
        tiles = here["tile_size"]
        both = (a > -9999) & (b > -9999)
        print(f"scene {args.size}² {args.terrain} seed {args.seed}, {args.method}, tiles {tiles[0]} x {tiles[1]}, "
              f"{os.cpu_count()} cores")
        print(f"in-process ({here.get('tiles_at_once', 1)} tiles at once, one torch thread each): {t_here:.1f} s "
              f"(matching {here['timings_s']['height_maps']:.1f} s)")
        print(f"{scheduler}: {t_there:.1f} s (matching {there['timings_s']['height_maps']:.1f} s) = "
              f"{t_there / t_here:.2f} x in-process")
        print(f"cells valid in one DSM only: {int(((a > -9999) != (b > -9999)).sum())} of {a.size}; "
              f"largest height difference {float(np.abs(a - b)[both].max()) if both.any() else 0.0:.2e} m; "
              f"points {here['points']} / {there['points']}")


if __name__ == "__main__":  # the local cluster's workers start by spawn: this guard is required
    main()
