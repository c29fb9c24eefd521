"""Views-to-DSM speed, memory and accuracy on a synthetic tri-view scene.

Run: ``.venv/bin/python benchmarks/bench_dsm.py --size 1024 --seed 101`` (with ``--scene-dir D``
the scene is generated into D by a first run and reused by the next, which then measures the
pipeline's memory alone) (target: a 1024 x 1024
tri-view scene end to end within 3 minutes and 4 GB on a 2-core machine).  The scene is
generated first (not timed); the DSM is scored against the scene's ground truth, and so is a
DSM rasterized from the scene's true height maps on the same grid (the floor of the method),
both where every view sees the ground (the scene's coverage.tif), with the 1.05 m truth
resampled onto the DSM grid by maximum (as the DSM aggregates its points) and by bilinear.
"""
from __future__ import annotations

import argparse
import json
import resource
import sys
import tempfile
import time
from pathlib import Path


ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--terrain", default="mixed")
    ap.add_argument("--max-memory-gb", type=float, default=4.0)
    ap.add_argument("--scene-dir", help="reuse the scene in this folder (generated there first if it "
                    "holds none), so that the peak memory reported is the pipeline's alone")
    args = ap.parse_args()
    from tcsatmvs.engine.accuracy import evaluate_dsm
    from tcsatmvs.engine.pipeline import reconstruct_dsm
    from tcsatmvs.engine.synthetic import make_scene
    from demo import rasterize_ground_truth

    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(args.scene_dir) if args.scene_dir else Path(tmp) / "scene"
        if not (scene / "scene.json").exists():
            make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain=args.terrain)
            if args.scene_dir:
                print(f"scene written to {scene}; run again to measure the pipeline in a fresh process")
                return
        meta = json.loads((scene / "scene.json").read_text())
        views = [str(scene / v["file"]) for v in meta["view"]]
        base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        t = time.perf_counter()
        s = reconstruct_dsm(views, f"{tmp}/dsm.tif", max_memory_gb=args.max_memory_gb)
        wall = time.perf_counter() - t
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 / 1024
        # judged where every view sees the ground (coverage.tif), as a real reference DSM is
        # clipped to the views' overlap
        region = dict(region=str(scene / "coverage.tif"), region_min=len(views))
        floor = rasterize_ground_truth(scene, meta, Path(tmp) / "true.tif")
        rows = []
        for resampling in ("max", "bilinear"):  # the truth aggregated as the DSM is, and plain
            for name, path in (("GCCC", f"{tmp}/dsm.tif"), ("true height maps", str(floor))):
                m = evaluate_dsm(path, str(scene / "dsm.tif"), coregister=False,
                                 reference_resampling=resampling, **region).summary
                rows.append((f"{name}, reference by {resampling}", m))
    print(f"{args.size} x {args.size} tri-view '{args.terrain}' seed {args.seed}: {wall:.1f} s, peak RSS "
          f"{peak:.2f} GiB (before the pipeline: {base / 1024 / 1024:.2f} GiB); "
          + ", ".join(f"{k} {v:.1f} s" for k, v in s["timings_s"].items()))
    for name, m in rows:
        print(f"  {name:36s} MAE {m['mae']:.2f} m, RMSE {m['rmse']:.2f} m, < 2.5 m {100 * m['within_2_5m']:.1f}%,"
              f" completeness {100 * m['completeness']:.1f}%, bias {m['bias']:+.2f} m, NMAD {m['nmad']:.2f} m")


if __name__ == "__main__":
    main()
