"""GCCC's least-squares stage along the rays (MPGC after SAT-PP) on realistic synthetic scenes.

Run: ``.venv/bin/python benchmarks/bench_lsm.py [--scenes mountains:6101,mixed:6101,urban:6101]
[--iterations 0,1,2,3]``. Each scene (terrain:seed; seeds of their own, none of the scored
benchmarks' or the tests') is made at 0.5 m with ``realism="real"``, three views. Two measures for
each number of Gauss–Newton steps (``GCCCParams.lsm_iterations``):

- the reference view's height map alone, matched with the true RPCs (``scene.json``'s
  ``true_rpc``: the matching without the orientation), against the view's true heights where the
  ground is seen: NMAD, MAE, the share with a height;
- the whole pipeline with GCCC on the views as delivered (oriented by the run), the DSM at
  1.25 m against the truth where all views see the ground: NMAD raw and co-registered, MAE.

The real views' counterpart is ``bench_real_gsd.py --methods auto,gccc --heights none --scales 1
--lsm-iterations N`` (the three-cornered hat with CARS and s2p).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def map_figures(h, truth, seen) -> str:
    import numpy as np

    e = (h - truth)[np.isfinite(h) & seen]
    med = float(np.median(e))
    return (f"NMAD {1.4826 * np.median(np.abs(e - med)):.3f} m, MAE {np.mean(np.abs(e)):.3f} m, "
            f"with a height {100 * np.isfinite(h).mean():.1f} %")


def main() -> None:
    import numpy as np
    import torch
    from osgeo import gdal

    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm
    from tcsatmvs.engine.matching import GCCCParams, gccc_height_map
    from tcsatmvs.engine.pipeline import FusionSettings, MatcherSettings, reconstruct_dsm
    from tcsatmvs.engine.rpc import RPCModel
    from tcsatmvs.engine.synthetic import make_scene

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default="mountains:6101,mixed:6101,urban:6101")
    ap.add_argument("--size", type=int, default=768)
    ap.add_argument("--iterations", default="0,1,2,3")
    args = ap.parse_args()
    torch.set_num_threads(1)
    steps = [int(v) for v in args.iterations.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        for item in args.scenes.split(","):
            terrain, seed = item.split(":")
            d = Path(tmp) / f"{terrain}_{seed}"
            meta = make_scene(str(d), seed=int(seed), size=(args.size, args.size), terrain=terrain, gsd=0.5,
                              realism="real")
            k = meta["nadir_view"]
            order = [k] + [i for i in range(len(meta["view"])) if i != k]
            imgs = [gdal.Open(str(d / meta["view"][i]["file"])).ReadAsArray().astype(np.float32) for i in order]
            rpcs = [RPCModel.from_gdal_metadata(meta["view"][i]["true_rpc"]) for i in order]
            truth = gdal.Open(str(d / f"height_{k}.tif")).ReadAsArray().astype(np.float32)
            seen = gdal.Open(str(d / f"visibility_{k}.tif")).ReadAsArray() >= 2
            views = [str(d / v["file"]) for v in meta["view"]]
            print(f"{terrain} seed {seed}, {args.size}² at 0.5 m (real):", flush=True)
            for n in steps:
                p = GCCCParams(lsm_iterations=n)
                t = time.perf_counter()
                h, _ = gccc_height_map(imgs[0], rpcs[0], imgs[1:], rpcs[1:], tuple(meta["height_range_m"]), p)
                dt = time.perf_counter() - t
                out = str(d / f"dsm_{n}.tif")
                reconstruct_dsm(views, out, MatcherSettings("gccc", gccc=p), FusionSettings(resolution=1.25))
                s = evaluate_dsm(out, str(d / "dsm.tif"), EvaluationSettings(
                    coregister=True, reference_resampling="bilinear", region=str(d / "coverage.tif"),
                    region_min=len(views))).summary
                print(f"  {n} steps: height map (true RPCs) {map_figures(h, truth, seen)}, {dt:.2f} s; DSM NMAD "
                      f"{s['nmad']:.3f} m (co-registered {s['coregistered']['nmad']:.3f} m), MAE {s['mae']:.3f} m, "
                      f"completeness {100 * s['completeness']:.1f} %", flush=True)


if __name__ == "__main__":
    main()
