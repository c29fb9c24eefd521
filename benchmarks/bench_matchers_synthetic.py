"""Our matchers on held-out synthetic scenes, scored against the truth: does the network's lead stay?

Run: ``.venv/bin/python benchmarks/bench_matchers_synthetic.py`` (about 10 min on a 2-core CPU).
Each scene (``--scenes``: SEED:GSD:REALISM, 768 × 768 "mixed" tri-view; seeds 4001–4003 are in no
training or validation split of any run) is reconstructed by each matcher (``--methods``, as in
``bench_real_gsd.py``: a network's METHOD@WEIGHTS runs those weights) with cells of 2.5 GSDs (the
pipeline's default), and each DSM scored against the scene's true DSM where all views see the
ground (the truth sampled bilinearly at the DSM's cell centres). Printed: MAE, RMSE, NMAD, the
share within 2.5 m, completeness, the MAE's ratio to GCCC's, and the time. ``--json`` keeps them.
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
from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm  # noqa: E402
from tcsatmvs.engine.pipeline import FusionSettings, OrientationSettings, reconstruct_dsm  # noqa: E402
from tcsatmvs.engine.synthetic import make_scene  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from matcher_specs import matcher_settings, parse_methods  # noqa: E402

METHODS = ("auto", "gccc", "tcsatmvs", "tcsatmvs+gccc", "tcsatmvs+gccc+blend")


def parse_scene(text: str) -> tuple[int, float, str]:
    """SEED:GSD:REALISM → (seed, GSD m, "ideal" or "real")."""
    try:
        seed, gsd, realism = text.split(":")
        out = int(seed), float(gsd), realism
    except ValueError:
        sys.exit(f"bench_matchers_synthetic: --scenes item {text!r}: SEED:GSD:REALISM expected (4001:0.5:real)")
    if realism not in ("ideal", "real") or not out[1] > 0:
        sys.exit(f"bench_matchers_synthetic: --scenes item {text!r}: a positive GSD and ideal or real expected")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default="4001:0.5:real,4002:2.0:real,4003:2.1:ideal",
                    help="SEED:GSD:REALISM items, comma-separated")
    ap.add_argument("--size", type=int, default=768, help="scene width and height, pixels")
    ap.add_argument("--methods", default="gccc,tcsatmvs,tcsatmvs+gccc",
                    help="gccc, tcsatmvs, tcsatmvs+gccc (the network refining GCCC's heights), a network's "
                    "METHOD@WEIGHTS for other weights; comma-separated")
    ap.add_argument("--json", help="write every figure to this JSON file")
    args = ap.parse_args()
    scenes = [parse_scene(s) for s in args.scenes.split(",") if s]
    methods = parse_methods(args.methods, "bench_matchers_synthetic", METHODS)
    report = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed, gsd, realism in scenes:
            folder = Path(tmp) / f"scene_{seed}"
            meta = make_scene(str(folder), seed=seed, size=(args.size, args.size), terrain="mixed", gsd=gsd,
                              realism=realism)
            views = [str(folder / v["file"]) for v in meta["view"]]
            nadir = meta["nadir_view"]
            views = [views[nadir]] + [v for i, v in enumerate(views) if i != nadir]
            heights = tuple(meta["height_range_m"])
            print(f"scene {seed}: {args.size}² mixed, {gsd:g} m, {realism}, heights {heights[0]:.0f}–"
                  f"{heights[1]:.0f} m", flush=True)
            rows = {}
            for method in methods:
                out = os.path.join(tmp, f"dsm_{seed}_{len(rows)}.tif")
                t = time.perf_counter()
                reconstruct_dsm(views, out, matcher_settings(method), FusionSettings(),
                                OrientationSettings(height_range=heights))
                dt = time.perf_counter() - t
                s = evaluate_dsm(out, str(folder / "dsm.tif"), EvaluationSettings(
                    coregister=False, reference_resampling="bilinear", region=str(folder / "coverage.tif"),
                    region_min=len(views))).summary
                rows[method] = {k: s[k] for k in ("mae", "rmse", "nmad", "within_2_5m", "completeness")}
                rows[method]["seconds"] = dt
                ratio = rows[method]["mae"] / rows["gccc"]["mae"] if "gccc" in rows else float("nan")
                print(f"  {method}: MAE {s['mae']:.2f} m ({ratio:.2f} × GCCC's), RMSE {s['rmse']:.2f} m, NMAD "
                      f"{s['nmad']:.2f} m, within 2.5 m {100 * s['within_2_5m']:.1f} %, completeness "
                      f"{100 * s['completeness']:.1f} %, {dt:.0f} s", flush=True)
            report.append({"seed": seed, "gsd_m": gsd, "realism": realism, "size": args.size, "methods": rows})
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
