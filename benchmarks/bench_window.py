"""GCCC's correlation window on realistic synthetic scenes: our DSM with each window against the
truth, s2p's beside it, on the cells both keep and by land cover.

Run: ``.venv/bin/python benchmarks/bench_window.py`` (s2p once ``.s2p-venv`` exists: ``make
.s2p-venv/.installed``; ``--peers none`` without it). Each scene of ``--scenes`` (terrain:seed;
by default tuning seeds: never those ``bench_synthetic_peers.py`` scores) is made at 0.5 m with
``realism="real"`` (``--no-jitter``: the same scene without the attitude jitter, which no
pipeline can undo from three along-track views), three views. Ours runs with the defaults and,
for each of ``--windows``, GCCCParams(window=N) for GCCC and for the proposal the refining
network starts from (``default``: the window from the GSD, ``window_for_gsd``); s2p with its
defaults. Each DSM (cells of ``--cell`` GSDs) is scored against the truth where all views see the
ground: NMAD and completeness as they are, then over the cells every DSM covers, all of them and
by the truth's land cover (trees, with their steep crowns, dominate a mountain scene's error).
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()
from bench_synthetic_peers import score  # noqa: E402
from peers import peer_ready, run_peer  # noqa: E402

#: tuning scenes: seeds of no training set, test or scored benchmark
SCENES = "mountains:6101,mixed:6101,mountains:6102,mixed:6102"


def nmad(d) -> float:
    import numpy as np

    return float(1.4826 * np.median(np.abs(d - np.median(d)))) if d.size else float("nan")


def common_by_class(dsms: dict[str, str], scene: Path, n_views: int) -> dict:
    """NMAD (m) of each DSM against the truth over the cells every DSM covers where all views see
    the ground, all of them and per land-cover class of the truth (on the first DSM's grid), and
    over the cells every DSM covers once each is moved by its own Nuth & Kääb shift onto the truth
    (what is left without the plan offset that the reference view's pointing error gives every
    pipeline alike)."""
    import numpy as np

    from tcsatmvs.engine.accuracy.coregister import apply_shift, nuth_kaab
    from tcsatmvs.engine.accuracy.grids import open_raster, read_on_grid

    meta = json.loads((scene / "scene.json").read_text())
    grid = open_raster(next(iter(dsms.values()))).grid
    truth = read_on_grid(open_raster(str(scene / "dsm.tif")), grid, "bilinear")
    classes = read_on_grid(open_raster(str(scene / "classes.tif")), grid, "near")
    seen = read_on_grid(open_raster(str(scene / "coverage.tif")), grid, "near") >= n_views
    on = {k: read_on_grid(open_raster(p), grid, "near") for k, p in dsms.items()}
    ok = seen & np.isfinite(truth) & np.logical_and.reduce([np.isfinite(v) for v in on.values()])
    names = {int(k): v for k, v in meta["classes"].items()}
    out = {"cells": int(ok.sum()), "nmad": {k: nmad((v - truth)[ok]) for k, v in on.items()}, "by_class": {}}
    cell = grid.cell
    moved = {k: apply_shift(v, nuth_kaab(np.where(seen, v, np.nan), truth, cell), cell) for k, v in on.items()}
    ok_moved = seen & np.isfinite(truth) & np.logical_and.reduce([np.isfinite(v) for v in moved.values()])
    out["coregistered"] = {"cells": int(ok_moved.sum()), "nmad": {k: nmad((v - truth)[ok_moved])
                                                                  for k, v in moved.items()}}
    for c, name in names.items():
        m = ok & (classes == c)
        if m.sum() >= 500:
            out["by_class"][name] = {"cells": int(m.sum()), "nmad": {k: nmad((v - truth)[m]) for k, v in on.items()}}
    return out


def run_ours(views: list[str], out: str, cell: float, window) -> float:
    from tcsatmvs.engine.matching import GCCCParams
    from tcsatmvs.engine.pipeline import FusionSettings, MatcherSettings, reconstruct_dsm

    t = time.perf_counter()
    reconstruct_dsm(views, out, MatcherSettings("auto", gccc=None if window is None else GCCCParams(window=window)),
                    FusionSettings(resolution=cell))
    return time.perf_counter() - t


def run_scene(terrain: str, seed: int, args, tmp: Path) -> dict:
    from tcsatmvs.engine.synthetic import make_scene
    from tcsatmvs.engine.synthetic.realism import Realism

    scene = tmp / f"{terrain}_{seed}"
    realism = Realism(jitter_px=0.0) if args.no_jitter else "real"
    make_scene(str(scene), seed=seed, size=(args.size, args.size), terrain=terrain, gsd=0.5, realism=realism)
    meta = json.loads((scene / "scene.json").read_text())
    views = [str(scene / v["file"]) for v in meta["view"]]
    nadir = meta["nadir_view"]
    views = [views[nadir]] + [v for i, v in enumerate(views) if i != nadir]
    cell = args.cell * 0.5
    runs, dsms = {}, {}
    for w in args.windows.split(","):
        name = f"window {w}"
        out = str(scene / f"ours_{w}.tif")
        seconds = run_ours(views, out, cell, None if w == "default" else int(w))
        dsms[name] = out
        runs[name] = {"seconds": seconds, **score(out, scene, len(views))}
    for peer in [p for p in args.peers.split(",") if p != "none"]:
        wall, _, dsm = run_peer(peer, views, str(scene / peer), cell, int(meta["crs"].split(":")[1]),
                                tuple(meta["height_range_m"]))
        dsms[peer] = dsm
        runs[peer] = {"seconds": wall, **score(dsm, scene, len(views))}
    return {"terrain": terrain, "seed": seed, "jitter": not args.no_jitter, "runs": runs,
            "common": common_by_class(dsms, scene, len(views))}


def print_scene(r: dict) -> None:
    common = r["common"]
    peer = next((k for k in r["runs"] if not k.startswith("window")), None)
    print(f"{r['terrain']} seed {r['seed']}{'' if r['jitter'] else ', no jitter'}: "
          f"{common['cells']} cells every DSM covers", flush=True)
    for name, x in r["runs"].items():
        ratio = f" ({common['nmad'][name] / common['nmad'][peer]:.3f} × {peer})" if peer and peer != name else ""
        co = common["coregistered"]["nmad"]
        co_ratio = f" ({co[name] / co[peer]:.3f} ×)" if peer and peer != name else ""
        print(f"  {name:14s} NMAD {x['nmad']:.3f} m, completeness {100 * x['completeness']:.1f} %, on the common "
              f"cells {common['nmad'][name]:.3f} m{ratio}, each co-registered {co[name]:.3f} m{co_ratio}, "
              f"{x['seconds']:.1f} s", flush=True)
    for cls, c in common["by_class"].items():
        print(f"    {cls:12s} ({c['cells']:6d} cells) " +
              ", ".join(f"{k} {v:.3f}" for k, v in c["nmad"].items()), flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", default=SCENES, help=f"terrain:seed, comma-separated (default {SCENES})")
    ap.add_argument("--windows", default="default,5,7", help="GCCC's windows, odd pixels, or 'default' "
                    "(default: default,5,7)")
    ap.add_argument("--size", type=int, default=1024, help="view size, pixels (default 1024)")
    ap.add_argument("--cell", type=float, default=2.5, help="DSM cell in GSDs (default 2.5)")
    ap.add_argument("--peers", default="s2p", help="s2p, cars, both or none (default s2p)")
    ap.add_argument("--no-jitter", action="store_true", help="scenes without the attitude jitter")
    ap.add_argument("--json", help="write every figure to this JSON file")
    args = ap.parse_args()
    for p in [p for p in args.peers.split(",") if p != "none"]:
        if not peer_ready(p):
            sys.exit(f"{p} is not installed: make .{p}-venv/.installed, or --peers none")
    results = []
    with tempfile.TemporaryDirectory(prefix="tcsatmvs_window_") as tmp:
        for item in args.scenes.split(","):
            terrain, seed = item.split(":")
            results.append(run_scene(terrain, int(seed), args, Path(tmp)))
            print_scene(results[-1])
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
