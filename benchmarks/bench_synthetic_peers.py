"""Realistic synthetic scenes with exact truth: our DSM against CARS's and s2p's on the same views.

Run: ``.venv/bin/python benchmarks/bench_synthetic_peers.py`` (once ``.cars-venv`` and
``.s2p-venv`` exist: ``make .cars-venv/.installed .s2p-venv/.installed``; ``make bench-peer``
runs it too). Each scene of ``--scenes`` (terrain:seed; by default the "mountains" and "mixed"
terrains, two seeds each that no training run, tuning or test used) is made at ``--gsd`` 0.5 m
with ``realism="real"`` (pointing errors, MTF, jitter, JPEG 2000: docs/synthetic-scenes.md), three
views. Then, on the views as delivered, each pipeline as its user runs it: ours with its
defaults (``--methods``; no height range: the run's tie points set it), CARS 1.3.0 (a flat
initial elevation at the middle of the scene's heights, the reference paired with each other
view, 2 workers) and s2p 1.0b25 (its defaults, 2 processes), every DSM with cells of ``--cell``
GSDs in the scene's UTM zone.

Each DSM is scored against the truth where all views see the ground (the truth sampled
bilinearly at the DSM's cell centres): NMAD, MAE and completeness as they are, NMAD after
Nuth & Kääb co-registration (the pointing errors move every DSM by a datum of its own), and NMAD
over the cells every DSM covers (s2p keeps about half the cells of a mountain scene, the easier
half: its NMAD over its own cells is not comparable with that of a DSM that keeps them all); the
ratios of our NMADs to the better peer's (issue 38 asks at most 0.8) and the times. ``--json``
keeps every figure.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()
from bench_peer import run_ours  # noqa: E402
from peers import peer_ready, run_peer  # noqa: E402

#: terrain:seed of the scored scenes: seeds no training set (1000-1299, 3901...), no tuning run
#: and no test uses
SCENES = "mountains:7101,mountains:7202,mixed:7101,mixed:7202"


def score(dsm: str, scene: Path, n_views: int) -> dict:
    """NMAD, MAE, completeness (raw) and the co-registered NMAD of ``dsm`` against the scene's
    truth where all ``n_views`` views see the ground."""
    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm

    s = evaluate_dsm(dsm, str(scene / "dsm.tif"), EvaluationSettings(
        coregister=True, reference_resampling="bilinear", region=str(scene / "coverage.tif"),
        region_min=n_views)).summary
    return {"nmad": s["nmad"], "mae": s["mae"], "completeness": s["completeness"], "median": s["median"],
            "co_nmad": s["coregistered"]["nmad"], "shift": s["shift"]}


def common_cells(dsms: dict[str, str], scene: Path, n_views: int) -> dict:
    """NMAD (m) of each DSM against the truth over the cells every DSM covers where all views see
    the ground (a pipeline that keeps half the cells is scored on the cells the others keep too),
    on the first DSM's grid: the truth bilinear at its cell centres, the others by nearest cell."""
    import numpy as np

    from tcsatmvs.engine.accuracy.grids import open_raster, read_on_grid

    grid = open_raster(next(iter(dsms.values()))).grid
    truth = read_on_grid(open_raster(str(scene / "dsm.tif")), grid, "bilinear")
    seen = read_on_grid(open_raster(str(scene / "coverage.tif")), grid, "near") >= n_views
    on = {k: read_on_grid(open_raster(p), grid, "near") for k, p in dsms.items()}
    region = seen & np.isfinite(truth)
    ok = region & np.logical_and.reduce([np.isfinite(v) for v in on.values()])
    out = {"cells": int(ok.sum()), "region_cells": int(region.sum()), "nmad": {}}
    for k, v in on.items():
        d = (v - truth)[ok]
        out["nmad"][k] = float(1.4826 * np.median(np.abs(d - np.median(d)))) if d.size else float("nan")
    return out


def run_scene(terrain: str, seed: int, args, tmp: Path) -> dict:
    """One scene: made, reconstructed by ours and the peers, each DSM scored."""
    from tcsatmvs.engine.synthetic import make_scene

    scene = tmp / f"{terrain}_{seed}"
    make_scene(str(scene), seed=seed, size=(args.size, args.size), terrain=terrain, gsd=args.gsd, realism="real")
    meta = json.loads((scene / "scene.json").read_text())
    views = [str(scene / v["file"]) for v in meta["view"]]
    nadir = meta["nadir_view"]
    views = [views[nadir]] + [v for i, v in enumerate(views) if i != nadir]
    epsg = int(meta["crs"].split(":")[1])
    cell = args.cell * args.gsd
    heights = tuple(meta["height_range_m"])
    runs, dsms = {}, {}
    for method in args.methods.split(","):
        out = str(scene / f"ours_{method}.tif")
        wall, peak = run_ours(views, out, cell, method)
        dsms[f"ours ({method})"] = out
        runs[f"ours ({method})"] = {"seconds": wall, "peak_gib": peak, **score(out, scene, len(views))}
    for peer in args.peers.split(","):
        wall, peak, dsm = run_peer(peer, views, str(scene / peer), cell, epsg, heights)
        dsms[peer] = dsm
        runs[peer] = {"seconds": wall, "peak_gib": peak, **score(dsm, scene, len(views))}
    if args.keep:
        kept = Path(args.keep, f"{terrain}_{seed}")
        kept.mkdir(parents=True, exist_ok=True)
        from osgeo import gdal

        for name, path in dsms.items():
            gdal.Translate(str(kept / (name.replace(" ", "_").replace("(", "").replace(")", "") + ".tif")), path)
    return {"terrain": terrain, "seed": seed, "size": args.size, "gsd_m": args.gsd, "cell_m": cell,
            "heights_m": list(heights), "runs": runs, "common": common_cells(dsms, scene, len(views))}


def print_scene(r: dict, peers: list[str]) -> None:
    print(f"{r['terrain']} seed {r['seed']}, {r['size']}² at {r['gsd_m']:g} m (real), {r['cell_m']:g} m cells, "
          f"heights {r['heights_m'][0]:.0f}-{r['heights_m'][1]:.0f} m, scored where all views see the ground:")
    best_peer = min((r["runs"][p] for p in peers), key=lambda x: x["nmad"])
    best_peer_co = min(r["runs"][p]["co_nmad"] for p in peers)
    common = r["common"]["nmad"]
    best_common = min(common[p] for p in peers)
    for name, x in r["runs"].items():
        ratio = "" if name in peers else (f"  ({x['nmad'] / best_peer['nmad']:.2f} × the better peer's NMAD, "
                                          f"{x['co_nmad'] / best_peer_co:.2f} × co-registered, "
                                          f"{common[name] / best_common:.2f} × on the common cells)")
        print(f"  {name:22s} NMAD {x['nmad']:.3f} m, co-registered {x['co_nmad']:.3f} m, on the common cells "
              f"{common[name]:.3f} m, MAE {x['mae']:.3f} m, completeness {100 * x['completeness']:.1f} %, "
              f"{x['seconds']:.1f} s, {x['peak_gib']:.2f} GiB{ratio}", flush=True)
    print(f"  (common cells: {r['common']['cells']} of the {r['common']['region_cells']} where all views see "
          "the ground)", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default=SCENES, help=f"terrain:seed, comma-separated (default {SCENES})")
    ap.add_argument("--size", type=int, default=1024, help="view size, pixels (default 1024)")
    ap.add_argument("--gsd", type=float, default=0.5, help="GSD at nadir, metres (default 0.5)")
    ap.add_argument("--cell", type=float, default=2.5, help="DSM cell in GSDs, every pipeline's (default 2.5)")
    ap.add_argument("--methods", default="auto", help="our matchers, comma-separated (default auto: the defaults)")
    ap.add_argument("--peers", default="cars,s2p", help="cars, s2p or both (default)")
    ap.add_argument("--json", help="write every figure to this JSON file")
    ap.add_argument("--keep", help="folder keeping every DSM (<terrain>_<seed>/<pipeline>.tif)")
    args = ap.parse_args()
    peers = [p for p in args.peers.split(",") if p]
    missing = [p for p in peers if not peer_ready(p)]
    if missing:
        sys.exit(f"bench_synthetic_peers: {', '.join(missing)} not installed: make .cars-venv/.installed "
                 ".s2p-venv/.installed")
    try:
        scenes = [(t, int(s)) for t, s in (item.split(":") for item in args.scenes.split(","))]
    except ValueError:
        sys.exit(f"bench_synthetic_peers: --scenes {args.scenes!r}: terrain:seed[,terrain:seed...] expected")
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for terrain, seed in scenes:
            r = run_scene(terrain, seed, args, Path(tmp))
            print_scene(r, peers)
            results.append(r)
    ours = [k for k in results[0]["runs"] if k not in peers] if results else []
    for name in ours:
        ratios = [r["runs"][name]["nmad"] / min(r["runs"][p]["nmad"] for p in peers) for r in results]
        co = [r["runs"][name]["co_nmad"] / min(r["runs"][p]["co_nmad"] for p in peers) for r in results]
        cc = [r["common"]["nmad"][name] / min(r["common"]["nmad"][p] for p in peers) for r in results]
        print(f"{name}: NMAD {' / '.join(f'{v:.2f}' for v in ratios)} × the better peer's "
              f"(co-registered {' / '.join(f'{v:.2f}' for v in co)}; on the common cells "
              f"{' / '.join(f'{v:.2f}' for v in cc)})", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
