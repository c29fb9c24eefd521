"""The uncertainty-aware consistency filter's two settings, swept on one scene's network height maps.

Run: ``.venv/bin/python benchmarks/bench_rescue.py --seed 1910`` (the selection scene the
shipped settings were chosen on; README "Uncertainty-aware consistency").  The network's
height, confidence and σ maps of a synthetic tri-view scene are computed once (the pipeline's
tiles, shipped weights); then the same maps are fused without the rescue and with every pair of
(largest own σ in GSDs, factor on the other views' σ), and each DSM is scored against the
scene's truth where every view sees the ground (max cells against the max-aggregated truth, the
protocol the settings were chosen by before the default cells became Gaussian).  Printed:
MAE, RMSE, < 2.5 m, completeness per pair, and the pair the selection rule picks — the highest
completeness among the pairs whose MAE and RMSE are no higher than without the rescue.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=1910)
    ap.add_argument("--terrain", default="mixed")
    ap.add_argument("--gsd", type=float, default=2.1)
    ap.add_argument("--max-sigma-gsd", default="1,1.5,2,3,4", help="own-σ limits to try, in GSDs")
    ap.add_argument("--factors", default="1,1.5,2,3", help="factors on the other views' σ to try")
    ap.add_argument("--scene-dir", help="reuse (or generate once into) this folder")
    args = ap.parse_args()
    try:
        limits = [float(v) for v in args.max_sigma_gsd.split(",")]
        factors = [float(v) for v in args.factors.split(",")]
    except ValueError:
        sys.exit("bench_rescue: --max-sigma-gsd and --factors take comma-separated numbers")

    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm
    from tcsatmvs.engine.pipeline import FusionSettings, MatcherSettings, Outputs, fuse_height_maps, reconstruct_dsm
    from tcsatmvs.engine.synthetic import make_scene

    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(args.scene_dir) if args.scene_dir else Path(tmp) / "scene"
        if not (scene / "scene.json").exists():
            make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain=args.terrain,
                       gsd=args.gsd)
        meta = json.loads((scene / "scene.json").read_text())
        views = [str(scene / v["file"]) for v in meta["view"]]
        maps = Path(tmp) / "maps"
        s = reconstruct_dsm(views, f"{tmp}/pipeline.tif", MatcherSettings("tcsatmvs"),
                            outputs=Outputs(height_maps=str(maps)))
        stems = [Path(v.path).stem for v in s.views]  # the pipeline's order, reference first
        kinds = {k: [str(maps / f"{st}_{k}.tif") for st in stems] for k in ("height", "confidence", "sigma")}
        region = dict(region=str(scene / "coverage.tif"), region_min=len(views))

        def score(limit: float, factor: float) -> dict:
            out = f"{tmp}/dsm_{limit:g}_{factor:g}.tif"
            # max cells against the max-aggregated truth: the protocol the shipped settings were chosen by
            fusion = FusionSettings(aggregation="max", min_confidence=s.min_confidence,
                                    rescue_max_sigma_gsd=limit, rescue_sigma_factor=factor,
                                    resolution=s.resolution_m, crs=s.crs)
            fuse_height_maps(kinds["height"], out, kinds["confidence"], kinds["sigma"], fusion)
            return evaluate_dsm(out, str(scene / "dsm.tif"), EvaluationSettings(
                coregister=False, reference_resampling="max", **region)).summary

        base = score(0.0, 0.0)
        rows = [(limit, factor, score(limit, factor)) for limit in limits for factor in factors]
    line = "MAE {mae:.3f} m, RMSE {rmse:.3f} m, < 2.5 m {w:.1f} %, completeness {c:.2f} %"

    def fmt(m):
        return line.format(mae=m["mae"], rmse=m["rmse"], w=100 * m["within_2_5m"], c=100 * m["completeness"])

    print(f"'{args.terrain}' seed {args.seed}, {args.size}² at {meta['gsd_m']} m GSD, network height maps "
          f"{s.timings_s['height_maps']:.0f} s")
    print(f"  no rescue:                          {fmt(base)}")
    for limit, factor, m in rows:
        print(f"  own σ ≤ {limit:g} GSD, others within {factor:g} σ: {fmt(m)} "
              f"({100 * (m['completeness'] - base['completeness']):+.2f} points)")
    ok = [r for r in rows if r[2]["mae"] <= base["mae"] and r[2]["rmse"] <= base["rmse"]]
    if ok:
        limit, factor, m = max(ok, key=lambda r: r[2]["completeness"])
        print(f"  rule (highest completeness, MAE and RMSE no higher): own σ ≤ {limit:g} GSD, factor {factor:g}")
    else:
        print("  rule: no pair keeps MAE and RMSE: no rescue")


if __name__ == "__main__":
    main()
