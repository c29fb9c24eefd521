"""Views-to-DSM speed, memory and accuracy on a synthetic tri-view scene.

Run: ``.venv/bin/python benchmarks/bench_dsm.py --size 1024 --seed 101`` (with ``--scene-dir D``
the scene is generated into D by a first run and reused by the next, which then measures the
pipeline's memory alone) (target: a 1024 x 1024
tri-view scene end to end within 3 minutes and 4 GB on a 2-core machine).  The scene is
generated first (not timed); the DSM is scored against the scene's ground truth, and so is a
DSM rasterized from the scene's true height maps on the same grid (the floor of the method),
both where every view sees the ground (the scene's coverage.tif), with the 1.05 m truth
resampled onto the DSM grid as the DSM's cells are defined first (bilinearly, at the cell
centres, for the default "gaussian" cells; by maximum for "max" cells) and the other way second.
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


def heightmap_scores(scene: Path, meta: dict, maps: str) -> dict:
    """Height-map metrics of every view's raw height map against the scene's true one, pooled."""
    import numpy as np
    from osgeo import gdal

    from tcsatmvs.engine.accuracy.metrics import heightmap_metrics

    est, truth = [], []
    for v in meta["view"]:
        stem = Path(v["file"]).stem
        e = gdal.Open(f"{maps}/{stem}_height.tif").ReadAsArray().astype(np.float64)
        t = gdal.Open(str(scene / v["height_map"])).ReadAsArray().astype(np.float64)
        est.append(np.where(e > -9999, e, np.nan).ravel())
        truth.append(np.where(t > meta["nodata"], t, np.nan).ravel())
    return heightmap_metrics(np.concatenate(est), np.concatenate(truth))


def gccc_params(args):
    """GCCCParams with --window, --min-score and --sgm, or None for the defaults."""
    from tcsatmvs.engine.matching import GCCCParams

    kw = {}
    if args.window:
        kw["window"] = args.window
    if args.min_score is not None:
        kw["min_score"] = args.min_score
    if args.sgm:
        kw["sgm_p1"], kw["sgm_p2"] = (float(v) for v in args.sgm.split(","))
    return GCCCParams(**kw) if kw else None


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--terrain", default="mixed")
    ap.add_argument("--gsd", type=float, default=2.1,
                    help="ground sampling distance of a generated scene in metres (default 2.1)")
    ap.add_argument("--realism", default="ideal", help="the scene: ideal (default) or real "
                    "(engine.synthetic.realism: pointing errors, reflectance, detector, jitter, JPEG 2000)")
    ap.add_argument("--multi-date", action="store_true", help="with --realism real: views on different dates")
    ap.add_argument("--max-memory-gb", type=float, default=4.0)
    ap.add_argument("--methods", default="gccc", help="comma-separated: gccc, tcsatmvs (the network, "
                    "shipped weights unless --model), tcsatmvs+adapt (the network adapted to the views first, "
                    "--adapt iterations)")
    ap.add_argument("--adapt", type=int, default=300, help="adaptation iterations of tcsatmvs+adapt (default 300)")
    ap.add_argument("--aggregation", help="the DSM cells' aggregation of the points (default FusionSettings')")
    ap.add_argument("--median", type=int, help="median size of the height maps (default the pipeline's)")
    ap.add_argument("--window", type=int, help="GCCC correlation window (default GCCCParams')")
    ap.add_argument("--min-score", type=float, help="GCCC's SNCC threshold (default GCCCParams')")
    ap.add_argument("--sgm", help="GCCC's semi-global penalties P1,P2 (default GCCCParams'; 0,0 = none)")
    ap.add_argument("--model", help="network weights (default models/tcsatmvs_synthetic.pt)")
    ap.add_argument("--adjust", default="shift", help="orient the views first: none, shift (the pipeline's "
                    "default) or affine")
    ap.add_argument("--scene-dir", help="reuse the scene in this folder (generated there first if it "
                    "holds none), so that the peak memory reported is the pipeline's alone")
    ap.add_argument("--heights", help="height range MIN,MAX (m) given to the pipeline (default the RPCs', "
                    "which for a synthetic scene is its own, tight range; a real RPC's spans a kilometre and more)")
    ap.add_argument("--no-probe", action="store_true", help="network: search the given range as it is, "
                    "without the reduced-resolution GCCC probe of the tile's heights (NetworkSettings.probe_range)")
    args = ap.parse_args()
    from demo import rasterize_ground_truth

    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm
    from tcsatmvs.engine.pipeline import (
        FusionSettings,
        MatcherSettings,
        NetworkSettings,
        OrientationSettings,
        Outputs,
        RunSettings,
        reconstruct_dsm,
    )
    from tcsatmvs.engine.synthetic import make_scene

    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(args.scene_dir) if args.scene_dir else Path(tmp) / "scene"
        if not (scene / "scene.json").exists():
            realism = {"multi_date": True} if args.multi_date else args.realism
            make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain=args.terrain,
                       gsd=args.gsd, realism=realism)
            if args.scene_dir:
                print(f"scene written to {scene}; run again to measure the pipeline in a fresh process")
                return
        meta = json.loads((scene / "scene.json").read_text())
        views = [str(scene / v["file"]) for v in meta["view"]]
        heights = None
        if args.heights:
            try:
                heights = tuple(float(v) for v in args.heights.split(","))
            except ValueError:
                sys.exit(f"bench_dsm: --heights {args.heights!r}: MIN,MAX in metres expected")
        print(f"height range given: {'%g-%g m' % heights if heights else 'the RPCs'}; scene "
              f"{meta['height_range_m'][0]:.1f}-{meta['height_range_m'][1]:.1f} m; network height probe "
              f"{'off' if args.no_probe else 'on'}", flush=True)
        # judged where every view sees the ground (coverage.tif), as a real reference DSM is
        # clipped to the views' overlap
        region = dict(region=str(scene / "coverage.tif"), region_min=len(views))
        runs = []
        fusion = FusionSettings(median_size=args.median,
                                **({"aggregation": args.aggregation} if args.aggregation else {}))
        for method in args.methods.split(","):
            if method not in ("gccc", "tcsatmvs", "tcsatmvs+adapt"):
                sys.exit(f"bench_dsm: --methods: unknown method {method!r}")
            base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
            t = time.perf_counter()
            matcher = MatcherSettings(method.split("+")[0], model_path=args.model,
                                      gccc=gccc_params(args),
                                      adapt_iterations=args.adapt if method.endswith("+adapt") else 0,
                                      network=NetworkSettings(probe_range=False) if args.no_probe else None)
            s = reconstruct_dsm(views, f"{tmp}/dsm_{method}.tif", matcher, fusion,
                                OrientationSettings(args.adjust, height_range=heights), RunSettings(args.max_memory_gb),
                                Outputs(height_maps=f"{tmp}/maps_{method}")).to_dict()
            wall = time.perf_counter() - t
            peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 / 1024
            runs.append((method, f"{tmp}/dsm_{method}.tif", wall, peak, base, s))
            hm = heightmap_scores(scene, meta, f"{tmp}/maps_{method}")
            print(f"  {method} height maps (image geometry, before fusion): MAE {hm['mae']:.2f} m, "
                  f"< 2.5 m {100 * hm['within_2_5m']:.1f}%, < 7.5 m {100 * hm['within_7_5m']:.1f}%, "
                  f"completeness {100 * hm['completeness']:.1f}%; consistent across views "
                  + "/".join(f"{100 * v['consistent']:.0f}" for v in s["views"]) + " %", flush=True)
        floor = rasterize_ground_truth(scene, meta, Path(tmp) / "true.tif")
        rows = []
        matching = "max" if fusion.aggregation == "max" else "bilinear"
        for resampling in (matching, {"max": "bilinear", "bilinear": "max"}[matching]):
            for name, path in [(r[0], r[1]) for r in runs] + [("true height maps", str(floor))]:
                m = evaluate_dsm(path, str(scene / "dsm.tif"), EvaluationSettings(
                    coregister=True, reference_resampling=resampling, **region)).summary
                rows.append((f"{name}, reference by {resampling}", m))
    for method, _, wall, peak, base, s in runs:
        print(f"{args.size} x {args.size} tri-view '{args.terrain}' seed {args.seed} at {meta['gsd_m']} m GSD, "
              f"{method} on {s['device']}: "
              f"{wall:.1f} s, peak RSS {peak:.2f} GiB (before the pipeline: {base / 1024 / 1024:.2f} GiB); "
              + ", ".join(f"{k} {v:.1f} s" for k, v in s["timings_s"].items()))
    for name, m in rows:
        print(f"  {name:36s} MAE {m['mae']:.2f} m, RMSE {m['rmse']:.2f} m, < 2.5 m {100 * m['within_2_5m']:.1f}%,"
              f" completeness {100 * m['completeness']:.1f}%, bias {m['bias']:+.2f} m, NMAD {m['nmad']:.2f} m "
              f"(co-registered {m['coregistered']['nmad']:.2f} m, Nuth & Kääb shift "
              f"({m['shift']['dx']:+.2f}, {m['shift']['dy']:+.2f}, {m['shift']['dz']:+.2f}) m)")
    by = {name: m for name, m in rows}
    a = runs[0][0]
    for b, _, wall, _, _, _ in runs[1:]:  # every later method against the first, same run
        ma, mb = by[f"{a}, reference by {matching}"], by[f"{b}, reference by {matching}"]
        print(f"  {b} / {a}: MAE ratio {mb['mae'] / ma['mae']:.3f}, completeness "
              f"{100 * (mb['completeness'] - ma['completeness']):+.2f} points ({100 * ma['completeness']:.2f} -> "
              f"{100 * mb['completeness']:.2f} %), time ratio "
              f"{wall / runs[0][2]:.2f}")


if __name__ == "__main__":
    main()
