"""GCCC's correlation window on realistic synthetic scenes: our DSM with each window against the
truth, s2p's beside it, on the cells both keep and by land cover.

Run: ``.venv/bin/python benchmarks/bench_window.py`` (s2p once ``.s2p-venv`` exists: ``make
.s2p-venv/.installed``; ``--peers none`` without it). Each scene of ``--scenes`` (terrain:seed;
by default tuning seeds: never those ``bench_synthetic_peers.py`` scores) is made at 0.5 m with
``realism="real"`` (``--no-jitter``: the same scene without the attitude jitter, which no
pipeline can undo from three along-track views; ``--jitter``: only part of it, see
:data:`JITTER_MODES`), three views. Ours runs with the defaults and,
for each of ``--windows``, GCCCParams(window=N) for GCCC and for the proposal the refining
network starts from (``default``: the windows from the GSD, ``window_for_gsd``: GCCC's own 2.5 m,
a proposal's 4.5 m); s2p with its
defaults. Each DSM (cells of ``--cell`` GSDs) is scored against the truth where all views see the
ground: NMAD and completeness as they are, then over the cells every DSM covers, all of them and
by the truth's land cover (trees, with their steep crowns, dominate a mountain scene's error).
``--matcher gccc`` runs GCCC alone instead of the defaults. ``--hat --peers cars,s2p`` runs the
peers on the views oriented by our Adjust RPCs (as ``bench_peer.py`` does on the real views) and
prints each of ours' own noise by the three-cornered hat beside its NMAD to the truth, and the
correlation of the three pipelines' errors: what the hat of the real views can and cannot see.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Optional, get_args, get_type_hints

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()
from bench_synthetic_peers import score  # noqa: E402
from peers import nmad, peer_ready, run_peer, three_cornered_hat  # noqa: E402

#: tuning scenes: seeds of no training set, test or scored benchmark
SCENES = "mountains:6101,mixed:6101,mountains:6102,mixed:6102"
#: which attitude jitter the scene's views get: "all" (realism="real"'s, the default), "none",
#: only its "col" (across-track) or "row" (along-track) axis; or the first side view's row jitter
#: J(r) alone on both side views and none on the nadir one: "sym" (+J, +J: the two pairs' heights
#: disagree, which the views' redundancy shows) or "anti" (+J, −J: the side views' row parallax
#: per metre has opposite signs, so this is a height error J/p that every view agrees on, which no
#: tie point or matcher can tell from relief); "unobservable": the drawn jitter with its observable
#: half removed, what a perfect correction of the side views' rows from their disagreement would
#: leave (±(J0 − J2)/2 on the side views, none on the nadir one, the across-track part as drawn)
JITTER_MODES = ("all", "none", "col", "row", "sym", "anti", "unobservable")


def on_truth_grid(dsms: dict[str, str], scene: Path, n_views: int) -> dict:
    """The scene's truth (bilinear), land cover and where all ``n_views`` views see the ground,
    and each DSM (nearest cell) as it is and moved by its own Nuth & Kääb shift onto the truth, all
    on the first DSM's grid: read and co-registered once for every figure of the scene."""
    import numpy as np

    from tcsatmvs.engine.accuracy.coregister import apply_shift, nuth_kaab
    from tcsatmvs.engine.accuracy.grids import open_raster, read_on_grid

    grid = open_raster(next(iter(dsms.values()))).grid
    truth = read_on_grid(open_raster(str(scene / "dsm.tif")), grid, "bilinear")
    seen = read_on_grid(open_raster(str(scene / "coverage.tif")), grid, "near") >= n_views
    on = {k: read_on_grid(open_raster(p), grid, "near") for k, p in dsms.items()}
    moved = {k: apply_shift(v, nuth_kaab(np.where(seen, v, np.nan), truth, grid.cell), grid.cell)
             for k, v in on.items()}
    return {"truth": truth, "seen": seen & np.isfinite(truth), "on": on, "moved": moved,
            "classes": read_on_grid(open_raster(str(scene / "classes.tif")), grid, "near")}


def everywhere(region, arrays: dict):
    """``region`` where every array of ``arrays`` has a height."""
    import numpy as np

    return region & np.logical_and.reduce([np.isfinite(v) for v in arrays.values()])


def common_by_class(g: dict, class_names: dict) -> dict:
    """NMAD (m) of each DSM against the truth over the cells every DSM covers where all views see
    the ground (``g``: :func:`on_truth_grid`), all of them and per land-cover class of the truth
    (``class_names``: value → name), and over the cells every DSM covers once each is moved by its
    own shift (what is left without the plan offset that the reference view's pointing error gives
    every pipeline alike); and by :func:`building_edges`, with each DSM's median error there."""
    import numpy as np

    truth, on, moved = g["truth"], g["on"], g["moved"]
    ok, ok_moved = everywhere(g["seen"], on), everywhere(g["seen"], moved)
    out = {"cells": int(ok.sum()), "nmad": {k: nmad(v, truth, ok) for k, v in on.items()}, "by_class": {},
           "coregistered": {"cells": int(ok_moved.sum()), "nmad": {k: nmad(v, truth, ok_moved)
                                                                   for k, v in moved.items()}}}
    for c, name in class_names.items():
        m = ok & (g["classes"] == c)
        if m.sum() >= 500:
            out["by_class"][name] = {"cells": int(m.sum()), "nmad": {k: nmad(v, truth, m) for k, v in on.items()}}
    for name, m in building_edges(g["classes"], class_names).items():
        m = ok & m
        if m.sum() >= 500:
            d = {k: (v - truth)[m] for k, v in on.items()}
            out["by_class"][name] = {"cells": int(m.sum()), "nmad": {k: nmad(v, truth, m) for k, v in on.items()},
                                     "median": {k: float(np.median(x)) for k, x in d.items()}}
    return out


def building_edges(classes, class_names: dict, cells: int = 2) -> dict:
    """Where a height step is: the buildings' cells more than ``cells`` cells inside a roof
    ("roof interior"), those at most ``cells`` in ("roof rim") and the other cells at most
    ``cells`` cells out ("beside a building": a DSM that fattens its buildings is high there)."""
    from scipy import ndimage

    codes = [c for c, n in class_names.items() if n == "building"]
    if not codes:
        return {}
    b = classes == codes[0]
    inside, outside = ndimage.distance_transform_edt(b), ndimage.distance_transform_edt(~b)
    return {"roof interior": b & (inside > cells), "roof rim": b & (inside <= cells),
            "beside a building": ~b & (outside <= cells)}


def jitter_of_mode(mode: str, seed: int):
    """``engine.synthetic.pointing.attitude_jitter`` reduced to ``mode`` (:data:`JITTER_MODES`),
    for :func:`..synthetic.scene.make_scene` (``seed``) to call in the views' order (0, 1, 2; the
    middle one nadir); the description it records stays the full draw's."""
    import numpy as np

    from tcsatmvs.engine.synthetic.pointing import attitude_jitter, pointing_error

    drawn, side = [], {}

    def draw_of(view: int, realism, rows: int) -> np.ndarray:
        """View ``view``'s row jitter as make_scene draws it (its realism stream: the pointing
        error, then the jitter; replayed once), checked against the draw itself where both exist."""
        if view not in side:
            rng = np.random.default_rng([int(seed), 8, view])
            pointing_error(rng, realism)
            side[view] = attitude_jitter(rng, realism, rows)[0][1]
        return side[view]

    def jitter(rng, realism, rows):
        (dcol, drow), parts = attitude_jitter(rng, realism, rows)
        drawn.append(drow)
        if mode in ("col", "row"):
            return (dcol * (mode == "col"), drow * (mode == "row")), parts
        if mode == "unobservable":
            view = len(drawn) - 1
            j0, j2 = draw_of(0, realism, rows), draw_of(2, realism, rows)
            if view != 1 and not np.array_equal(drow, j0 if view == 0 else j2):
                sys.exit("make_scene no longer draws the jitter as bench_window.jitter_of_mode replays it")
            return (dcol, {0: 0.5, 1: 0.0, 2: -0.5}[view] * (j0 - j2)), parts
        sign = {0: 1.0, 1: 0.0, 2: 1.0 if mode == "sym" else -1.0}[len(drawn) - 1]
        return (np.zeros_like(dcol), drawn[0] * sign), parts
    return jitter


def gccc_overrides(text: str) -> dict:
    """``"levels=2,band=3"`` → {"levels": 2, "band": 3.0}: GCCCParams fields, each value of its
    default's type; an unknown field or a bad value exits with its name."""
    from tcsatmvs.engine.matching import GCCCParams

    hints = get_type_hints(GCCCParams)  # Optional[X] → X: the type a value is read as
    kinds = {f.name: next(t for t in (get_args(hints[f.name]) or (hints[f.name],)) if t is not type(None))
             for f in dataclasses.fields(GCCCParams)}
    out = {}
    for item in filter(None, (t.strip() for t in text.split(","))):
        name, _, value = item.partition("=")
        if name not in kinds or not value:
            sys.exit(f"--gccc: {item!r} is not NAME=VALUE with NAME one of {', '.join(kinds)}")
        kind = kinds[name]
        try:
            out[name] = None if value == "None" else kind(value)
        except ValueError:
            sys.exit(f"--gccc: {name} needs a {kind.__name__}, got {value!r}")
    return out


def run_ours(views: list[str], out: str, cell: float, window, matcher: str = "auto",
             pair_combination: Optional[str] = None, overrides: Optional[dict] = None) -> float:
    from tcsatmvs.engine.matching import GCCCParams
    from tcsatmvs.engine.pipeline import FusionSettings, MatcherSettings, reconstruct_dsm

    gccc = {k: v for k, v in (("window", window), ("pair_combination", pair_combination)) if v is not None}
    gccc.update(overrides or {})
    t = time.perf_counter()
    reconstruct_dsm(views, out, MatcherSettings(matcher, gccc=GCCCParams(**gccc) if gccc else None),
                    FusionSettings(resolution=cell))
    return time.perf_counter() - t


def run_scene(terrain: str, seed: int, args, tmp: Path) -> dict:
    import tcsatmvs.engine.synthetic.scene as scene_module
    from tcsatmvs.engine.synthetic import make_scene
    from tcsatmvs.engine.synthetic.realism import Realism

    scene = tmp / f"{terrain}_{seed}"
    realism = Realism(jitter_px=0.0) if args.jitter == "none" else "real"
    drawn = scene_module.attitude_jitter
    if args.jitter not in ("all", "none"):
        scene_module.attitude_jitter = jitter_of_mode(args.jitter, seed)
    try:
        make_scene(str(scene), seed=seed, size=(args.size, args.size), terrain=terrain, gsd=0.5, realism=realism)
    finally:
        scene_module.attitude_jitter = drawn
    meta = json.loads((scene / "scene.json").read_text())
    views = [str(scene / v["file"]) for v in meta["view"]]
    nadir = meta["nadir_view"]
    if args.jitter in ("sym", "anti", "unobservable") and (len(views), nadir) != (3, 1):
        sys.exit(f"--jitter {args.jitter} needs three views, the middle one nadir; the scene has {len(views)}, "
                 f"nadir view {nadir}")
    views = [views[nadir]] + [v for i, v in enumerate(views) if i != nadir]
    cell = args.cell * 0.5
    runs, dsms = {}, {}
    for w in args.windows.split(","):
        name = f"window {w}"
        out = str(scene / f"ours_{w}.tif")
        seconds = run_ours(views, out, cell, None if w == "default" else int(w), args.matcher, args.pair_combination,
                           args.gccc)
        dsms[name] = out
        runs[name] = {"seconds": seconds, **score(out, scene, len(views))}
    peer_views = views
    if args.hat:  # the peers on the views oriented as ours are (bench_peer.py's protocol): one datum
        from peers import oriented_views

        peer_views = oriented_views(views, str(scene / "oriented"))
    for peer in [p for p in args.peers.split(",") if p != "none"]:
        wall, _, dsm = run_peer(peer, peer_views, str(scene / peer), cell, int(meta["crs"].split(":")[1]),
                                tuple(meta["height_range_m"]))
        dsms[peer] = dsm
        runs[peer] = {"seconds": wall, **score(dsm, scene, len(views))}
    g = on_truth_grid(dsms, scene, len(views))
    out = {"terrain": terrain, "seed": seed, "jitter": args.jitter, "gccc": args.gccc, "runs": runs,
           "common": common_by_class(g, {int(k): v for k, v in meta["classes"].items()})}
    if args.hat:
        out["hat"] = hat_and_correlation(g)
    return out


def hat_and_correlation(g: dict) -> dict:
    """On the cells every DSM covers, each co-registered (``g``: :func:`on_truth_grid`): each of
    ours' own noise by the three-cornered hat with CARS and s2p (``peers.three_cornered_hat``)
    against its NMAD to the truth; and the correlation of the errors against the truth (clipped to
    ±3 m about their medians): how much of them the pipelines share."""
    import numpy as np

    truth, moved = g["truth"], g["moved"]
    ok = everywhere(g["seen"], moved)
    cs = nmad(moved["cars"], moved["s2p"], ok)
    err = {k: np.clip((v - truth)[ok] - np.median((v - truth)[ok]), -3.0, 3.0) for k, v in moved.items()}
    out = {"cells": int(ok.sum()), "cars_s2p": cs, "ours": {},
           "correlation": {f"{a}~{b}": float(np.corrcoef(err[a], err[b])[0, 1])
                           for i, a in enumerate(err) for b in list(err)[i + 1:]}}
    for k in [k for k in moved if k.startswith("window")]:
        out["ours"][k] = {"hat": three_cornered_hat(nmad(moved[k], moved["cars"], ok), nmad(moved[k], moved["s2p"], ok),
                                                    cs),
                          "truth": nmad(moved[k], truth, ok)}
    return out


def print_scene(r: dict) -> None:
    common = r["common"]
    peers = [k for k in r["runs"] if not k.startswith("window")]
    peer = min(peers, key=lambda k: common["nmad"][k]) if peers else None  # the better peer on the common cells
    print(f"{r['terrain']} seed {r['seed']}{'' if r['jitter'] == 'all' else ', jitter ' + r['jitter']}: "
          f"{common['cells']} cells every DSM covers", flush=True)
    for name, x in r["runs"].items():
        ratio = f" ({common['nmad'][name] / common['nmad'][peer]:.3f} × {peer})" if peer and peer != name else ""
        co = common["coregistered"]["nmad"]
        co_ratio = f" ({co[name] / co[peer]:.3f} ×)" if peer and peer != name else ""
        print(f"  {name:14s} NMAD {x['nmad']:.3f} m, completeness {100 * x['completeness']:.1f} %, on the common "
              f"cells {common['nmad'][name]:.3f} m{ratio}, each co-registered {co[name]:.3f} m{co_ratio}, "
              f"{x['seconds']:.1f} s", flush=True)
    for cls, c in common["by_class"].items():
        median = c.get("median")
        print(f"    {cls:12s} ({c['cells']:6d} cells) " +
              ", ".join(f"{k} {v:.3f}" + (f" (median {median[k]:+.2f} m)" if median else "")
                        for k, v in c["nmad"].items()), flush=True)
    if "hat" in r:
        h = r["hat"]
        print(f"  three-cornered hat on the {h['cells']} cells every DSM covers, each co-registered: " +
              ", ".join(f"{k} {v['hat']:.3f} m (truth {v['truth']:.3f} m)" for k, v in h["ours"].items()), flush=True)
        print("  errors' correlation: " + ", ".join(f"{k} {v:.2f}" for k, v in h["correlation"].items()), flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", default=SCENES, help=f"terrain:seed, comma-separated (default {SCENES})")
    ap.add_argument("--windows", default="default,5,7", help="GCCC's windows, odd pixels, or 'default' "
                    "(default: default,5,7)")
    ap.add_argument("--size", type=int, default=1024, help="view size, pixels (default 1024)")
    ap.add_argument("--cell", type=float, default=2.5, help="DSM cell in GSDs (default 2.5)")
    ap.add_argument("--peers", default="s2p", help="s2p, cars, both or none (default s2p)")
    ap.add_argument("--jitter", default="all", choices=JITTER_MODES, help="the views' attitude jitter: all "
                    "(default), none, col or row alone, sym or anti (one row jitter on both side views, "
                    "the pairs disagreeing or a height error), unobservable (the drawn one less its "
                    "observable half): JITTER_MODES")
    ap.add_argument("--no-jitter", action="store_const", dest="jitter", const="none", help="--jitter none")
    ap.add_argument("--pair-combination", choices=("mean", "soft"), help="GCCC's combination of the views' "
                    "NCC (GCCCParams.pair_combination; with the defaults, the proposals' too; unset: "
                    "GCCC's mean, the proposals' soft)")
    ap.add_argument("--gccc", default="", help="more GCCCParams fields, NAME=VALUE comma-separated "
                    "(e.g. levels=2,band=3)")
    ap.add_argument("--matcher", default="auto", help="our matcher: auto (the defaults) or gccc (default auto)")
    ap.add_argument("--hat", action="store_true", help="CARS and s2p on the views oriented by our Adjust RPCs, "
                    "and each of ours' own noise by the three-cornered hat beside its NMAD to the truth, with "
                    "the errors' correlation (needs --peers cars,s2p)")
    ap.add_argument("--json", help="write every figure to this JSON file")
    args = ap.parse_args()
    if args.hat and set(args.peers.split(",")) != {"cars", "s2p"}:
        sys.exit("--hat needs --peers cars,s2p")
    args.gccc = gccc_overrides(args.gccc)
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
