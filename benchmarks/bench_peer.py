"""The peers, side by side: CARS (CNES) and s2p (CMLA) beside our pipeline on the same views.

Run: ``make bench-peer`` (it makes ``.cars-venv`` with ``pip install cars`` and ``.s2p-venv``
with s2p built against Debian's libraries, never touching the plugin's venv; then it runs
``bench_synthetic_peers.py``). On the real views s2p runs on the oriented views beside CARS, and
each of our DSMs' own noise comes from the three-cornered hat with the two (``--no-s2p``: CARS
only).  On a synthetic scene both DSMs are scored against the ground truth (where all
views see the ground, the truth sampled bilinearly at each DSM's cell centres: both estimate the
surface there, CARS by a Gaussian-weighted mean of its points, as our default); on the real
Pléiades views the two DSMs are compared with each other.  Wall time
and peak memory (of the whole process tree, from ``/usr/bin/time``) are printed for both.

On real views CARS runs twice: on the RPCs as delivered (what a user of CARS gets by default) and
on the views oriented by our Adjust RPCs (the same VRTs a user of the plugin gets), so that the
comparison can tell the matchers apart from the orientation. ``--peer-pairs`` also runs CARS on
each pair of the reference with another view and prints how far those pairs' DSMs lie apart:
CARS corrects each pair's epipolar rows, not the views' pointing along the epipolar lines
(docs/orientation.md).

CARS is configured as its 1.3 documentation and our earlier runs say: multiprocessing with 2
workers, the reference paired with every other view, a flat initial elevation at the scene's
mean height (CARS starts from sea level otherwise), ellipsoidal heights (``geoid: false``), the
same resolution and EPSG as ours, and no region of interest (with a resolution, 1.3.0 crashes).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import difference, noise_table, on_grid_of, oriented_views, peer_ready, run_cars, run_s2p, timed  # noqa: E402


def run_ours(views: list[str], out: str, resolution: float, method: str = "auto", adjust: str = "shift",
             heights=None, datum: str = "reference", model=None, dem=None) -> tuple[float, float]:
    """Our pipeline in a fresh process; ``method`` "auto", "gccc", "tcsatmvs", "tcsatmvs+gccc" (the
    network refining GCCC's heights, the refined heights alone) or "tcsatmvs+gccc+blend" (the mean
    of both), "tcsatmvs+gccc+three" (half GCCC's height, a quarter each the refined and the plain
    network's: the matcher as the shipped card runs it); ``model`` the network's weights (None: each
    matcher's default ones); ``dem`` a coarse DEM for the heights (``InitialDEM``, its heights read
    from the file or as EGM96, the default margin)."""
    parts = method.split("+")
    refine = "gccc" in parts[1:]
    w, w_n = {"blend": (0.5, 0.0), "three": (0.5, 0.25)}.get(parts[-1], (0.0, 0.0))
    network = "NetworkSettings(proposal=%r, proposal_weight=%r, network_weight=%r)" % (
        "gccc" if refine else None, w, w_n)
    code = ("import sys; sys.path.insert(0, %r); from _package import import_package; import_package(); "
            "from tcsatmvs.engine.pipeline import FusionSettings, MatcherSettings, NetworkSettings, "
            "OrientationSettings, reconstruct_dsm; from tcsatmvs.engine.dem import InitialDEM; "
            "reconstruct_dsm(%r, %r, MatcherSettings(%r, model_path=%r, network=%s), "
            "FusionSettings(resolution=%r), OrientationSettings(%r, %r, height_range=%r, initial_dem=%s))") % (
                str(ROOT / "scripts"), views, out, "tcsatmvs+gccc" if refine else parts[0],
                model if parts[0] != "gccc" else None, network, resolution, adjust, datum, heights,
                f"InitialDEM({dem!r})" if dem else None)
    wall, peak, _ = timed([str(ROOT / ".venv" / "bin" / "python"), "-c", code])
    return wall, peak


def against_peer(ours: str, peer: str) -> dict:
    """Our DSM against the peer's: median, NMAD and the share within 1 m of the difference (raw
    and after Nuth & Kääb), the shift, and the share of the peer's valid cells we cover."""
    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm

    s = evaluate_dsm(ours, peer, EvaluationSettings(coregister=True)).summary
    mine, theirs = on_grid_of(ours, peer)
    cover = float(np.isfinite(mine[np.isfinite(theirs)]).mean())
    d = mine - theirs
    d = d[np.isfinite(d)]
    within = float(np.mean(np.abs(d) < 1.0))
    within_co = float(np.mean(np.abs(d - np.median(d)) < 1.0))
    return {"median": s["median"], "nmad": s["nmad"], "cells": s["valid_cells"], "shift": s["shift"],
            "co_nmad": s["coregistered"]["nmad"], "within_1m": within, "within_1m_about_median": within_co,
            "covers_peer": cover}


def cars_pairs(views: list[str], tmp: str, tag: str, resolution: float, epsg: int, mid: float) -> None:
    """CARS on each pair (the first view with every other) alone, and how far apart their DSMs
    lie: CARS corrects each pair's epipolar rows from its sparse matches, not the views' pointing
    along the epipolar lines, so each pair's heights carry its own bias."""
    dsms = []
    for i, v in enumerate(views[1:], 1):
        out = os.path.join(tmp, f"cars_{tag}_pair{i}")
        os.makedirs(out)
        dsms.append((Path(v).stem, run_cars([views[0], v], out, resolution, epsg, mid)[2]))
    for i in range(len(dsms)):
        for j in range(i + 1, len(dsms)):
            med, nmad, cells = difference(dsms[i][1], dsms[j][1])
            print(f"  CARS on the {tag} RPCs, pair ({Path(views[0]).stem}, {dsms[i][0]}) − pair "
                  f"({Path(views[0]).stem}, {dsms[j][0]}): median {med:+.2f} m, NMAD {nmad:.2f} m over "
                  f"{cells} cells", flush=True)


def dem_runs(name: str, views: list[str], heights, methods: list[str], resolution: float, dem: str,
             tmp: str, model=None, peer_dsm=None) -> None:
    """Each matcher with and without the coarse DEM ``dem`` (the default orientation): the time,
    the heights searched (the run's range, the tiles' mean), the two DSMs' difference, and with
    ``peer_dsm`` each one's NMAD against it."""
    for method in methods:
        rows = {}
        for tag, d in (("range", None), ("dem", dem)):
            out = os.path.join(tmp, f"demrun_{method}_{tag}.tif")
            t, m = run_ours(views, out, resolution, method, "shift", heights, "reference", model, d)
            rows[tag] = (out, t, m, json.loads(Path(out).with_suffix(".json").read_text()))
        (a, ta, _, sa), (b, tb, _, sb) = rows["range"], rows["dem"]
        med, nmad, cells = difference(b, a)
        mine, theirs = on_grid_of(b, a)
        ok = np.isfinite(mine) & np.isfinite(theirs)
        lo, hi = sa["height_range_m"]
        dlo, dhi = sb["height_range_m"]
        tiles = sb["initial_dem"]["tile_range_m"]["mean"]
        print(f"{name}, {method}: without a DEM {ta:.1f} s searching {lo:.0f}–{hi:.0f} m; with the DEM {tb:.1f} s "
              f"({tb / ta:.2f} ×) searching {dlo:.0f}–{dhi:.0f} m, its tiles {tiles:.0f} m on average; "
              f"the DSMs differ by median {med:+.3f} m, NMAD {nmad:.3f} m, "
              f"{100 * np.mean(np.abs(mine[ok] - theirs[ok]) < 0.5):.1f} % within 0.5 m over {cells} cells; "
              f"valid cells {sa['dsm_valid_cells']:.4f} → {sb['dsm_valid_cells']:.4f}", flush=True)
        if peer_dsm:
            pa, pb = against_peer(a, peer_dsm), against_peer(b, peer_dsm)
            print(f"  against CARS on the delivered views: NMAD {pa['nmad']:.3f} → {pb['nmad']:.3f} m, within 1 m "
                  f"{100 * pa['within_1m']:.1f} → {100 * pb['within_1m']:.1f} %", flush=True)


def hat_with_s2p(name: str, runs: list, cars_dsm: str, oriented: list[str], tmp: str, resolution: float,
                 epsg: int, t_cars: float) -> None:
    """s2p on the oriented views (beside CARS on the same views, ``cars_dsm``), then each of our
    DSMs' own noise by the three-cornered hat with the two peers (σ²_ours = (N²_ours,cars +
    N²_ours,s2p − N²_cars,s2p) / 2 over the cells every DSM covers, on CARS's grid), and the peers'."""
    out = os.path.join(tmp, "s2p")
    os.makedirs(out)
    t_s2p, m_s2p, s2p_dsm = run_s2p(oriented, out, resolution, epsg)
    ours = {f"{summary['method']} adjust={adjust}": path for adjust, path, _, _, summary in runs}
    hat = noise_table(ours, {"cars": cars_dsm, "s2p": s2p_dsm}, cars_dsm)
    print(f"{name}, own noise by the three-cornered hat with CARS and s2p on the oriented views (s2p "
          f"{t_s2p:.1f} s {m_s2p:.2f} GiB, {t_s2p / t_cars:.2f} × CARS), over the {hat['cells']} cells every "
          f"DSM covers: NMAD CARS − s2p {hat['nmad_cars_s2p']:.3f} m", flush=True)
    for (adjust, _, t, _, summary), (m, h) in zip(runs, hat["methods"].items()):
        print(f"  {m:30s} NMAD − CARS {h['nmad_cars']:.3f} m, − s2p {h['nmad_s2p']:.3f} m → own noise "
              f"{h['sigma']:.3f} m (CARS {h['sigma_cars']:.3f} m, s2p {h['sigma_s2p']:.3f} m); covers "
              f"{100 * h['covers_peers']:.1f} % of the peers' common cells; {t / t_cars:.2f} × CARS's time, "
              f"{t / t_s2p:.2f} × s2p's", flush=True)


def real_scene(name: str, views: list[str], heights, methods: list[str], adjusts: list[str],
               resolution: float, peers: list[str], pairs: bool, datums: list[str] = ("reference",),
               model=None, initial_dem=None, s2p: bool = True) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        if initial_dem:
            dem, cars_dsm = initial_dem, None
            if initial_dem == "peer":  # GLO-30's stand-in, from CARS on the delivered views
                from peers import coarse_dem

                from tcsatmvs.engine.rpc.geodesy import utm_epsg
                from tcsatmvs.engine.views import height_range, load_views

                os.makedirs(os.path.join(tmp, "cars_dem"))
                loaded = load_views(views)
                mid = float(np.mean(heights or height_range(loaded)))
                lon, lat = loaded[0].rpc.localize((loaded[0].width - 1) / 2, (loaded[0].height - 1) / 2, mid)
                _, _, cars_dsm = run_cars(views, os.path.join(tmp, "cars_dem"), resolution,
                                          utm_epsg(float(lon), float(lat)), mid)
                dem = coarse_dem(cars_dsm, os.path.join(tmp, "coarse_dem.tif"))
            dem_runs(name, views, heights, methods, resolution, dem, tmp, model, cars_dsm)
            return
        runs = []
        for adjust in adjusts:
            for datum in (datums if adjust != "none" else ["reference"]):
                for method in methods:
                    out = os.path.join(tmp, f"ours_{method}_{adjust}_{datum}.tif")
                    t, m = run_ours(views, out, resolution, method, adjust, heights, datum, model)
                    tag = adjust if datum == "reference" else f"{adjust}/{datum}"
                    summary = json.loads(Path(out).with_suffix(".json").read_text())
                    summary["method"] = method  # as asked: tcsatmvs+gccc is the network's run too
                    runs.append((tag, out, t, m, summary))
        epsg = int(runs[0][4]["crs"].split(":")[1])
        mid = float(np.mean(heights)) if heights else float(np.mean(runs[0][4]["height_range_m"]))
        inputs = {"delivered": views}
        if "oriented" in peers or pairs:
            inputs["oriented"] = oriented_views(views, os.path.join(tmp, "oriented"))
        cars_dsms = {}
        for peer in peers:
            out = os.path.join(tmp, f"cars_{peer}")
            os.makedirs(out)
            t_cars, m_cars, cars_dsm = run_cars(inputs[peer], out, resolution, epsg, mid)
            cars_dsms[peer] = cars_dsm
            print(f"{name}, {resolution:g} m cells, our DSMs against CARS's on the {peer} RPCs; CARS "
                  f"{t_cars:.1f} s {m_cars:.2f} GiB", flush=True)
            for adjust, ours, t, m, summary in runs:
                a = against_peer(ours, cars_dsm)
                sh = a["shift"]
                print(f"  {summary['method']:13s} adjust={adjust:11s} {t:6.1f}s {m:4.2f} GiB "
                      f"({t / t_cars:.2f} × CARS): "
                      f"median {a['median']:+.2f} m, NMAD {a['nmad']:.2f} m (co-registered {a['co_nmad']:.2f} m), "
                      f"within 1 m {100 * a['within_1m']:.1f} % ({100 * a['within_1m_about_median']:.1f} % about "
                      f"the median), covers {100 * a['covers_peer']:.1f} % of CARS's cells, Nuth & Kääb shift "
                      f"({sh['dx']:+.2f}, {sh['dy']:+.2f}, {sh['dz']:+.2f}) m over {a['cells']} cells", flush=True)
        if s2p and "oriented" in cars_dsms:
            hat_with_s2p(name, runs, cars_dsms["oriented"], inputs["oriented"], tmp, resolution, epsg, t_cars)
        if pairs and len(views) > 2:
            for tag in ("delivered", "oriented"):
                cars_pairs(inputs[tag], tmp, tag, resolution, epsg, mid)


def score(dsm: str, truth: str, coverage: str, n_views: int) -> dict:
    sys.path.insert(0, str(ROOT / "scripts"))
    from _package import import_package

    import_package()
    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm

    return evaluate_dsm(dsm, truth, EvaluationSettings(coregister=False, reference_resampling="bilinear",
                                                       region=coverage, region_min=n_views)).summary


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--skip-synthetic", action="store_true")
    ap.add_argument("--skip-real", action="store_true")
    ap.add_argument("--no-s2p", action="store_true",
                    help="on the real views, CARS only (no s2p, no three-cornered hat)")
    ap.add_argument("--methods", default="auto,gccc", help="our matchers on the real views "
                    "(comma-separated; default auto (the defaults), gccc: auto, gccc, tcsatmvs, tcsatmvs+gccc "
                    "(the network refining GCCC's heights, its heights alone), tcsatmvs+gccc+blend (the mean of "
                    "both))")
    ap.add_argument("--adjust", default="shift", help="our orientation: none, shift (default) or affine; "
                    "comma-separated to compare them on the real views in one run")
    ap.add_argument("--datum", default="reference",
                    help="what holds our orientation without control points: reference (the reference view "
                    "fixed, default) or mean (the views' mean pointing); comma-separated to compare them")
    ap.add_argument("--peer", default="delivered,oriented",
                    help="CARS's input on the real views: the RPCs as delivered, the views oriented by our "
                    "Adjust RPCs (shift), or both (comma-separated; default both)")
    ap.add_argument("--model", help="the network's weights on the real views (default: the shipped ones)")
    ap.add_argument("--scenes", default="triplet,pair", help="the real scenes: triplet, pair or both (default)")
    ap.add_argument("--initial-dem", help="instead of the peer comparison: each matcher with and without this "
                    "coarse DEM on the real views (a file, or 'peer': a 1\" EGM96 DEM averaged from CARS's DSM "
                    "of the delivered views, GLO-30's stand-in where none can be downloaded)")
    ap.add_argument("--peer-pairs", action="store_true",
                    help="also CARS on each pair of the reference with another view, delivered and oriented, "
                    "and the height difference between those pairs' DSMs (four more CARS runs on the triplet)")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "scripts"))
    from _package import import_package

    import_package()
    from tcsatmvs.engine.synthetic import make_scene

    if not args.skip_synthetic:
        with tempfile.TemporaryDirectory() as tmp:
            scene = Path(tmp) / "scene"
            make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain="mixed")
            meta = json.loads((scene / "scene.json").read_text())
            views = [str(scene / v["file"]) for v in meta["view"]]
            nadir = meta["nadir_view"]
            views = [views[nadir]] + [v for i, v in enumerate(views) if i != nadir]
            epsg = int(meta["crs"].split(":")[1])
            res = 2.5 * meta["gsd_m"]
            mean_h = float(np.mean(meta["height_range_m"]))
            ours = os.path.join(tmp, "ours.tif")
            t_ours, m_ours = run_ours(views, ours, res, "gccc", args.adjust.split(",")[0])
            t_cars, m_cars, cars_dsm = run_cars(views, tmp, res, epsg, mean_h)
            print(f"synthetic {args.size}² 'mixed' seed {args.seed}, {res:.2f} m cells, scored against the truth:")
            for name, path, t, m in (("ours (GCCC)", ours, t_ours, m_ours), ("CARS 1.3", cars_dsm, t_cars, m_cars)):
                s = score(path, str(scene / "dsm.tif"), str(scene / "coverage.tif"), len(views))
                print(f"  {name:12s} {t:7.1f} s {m:5.2f} GiB  MAE {s['mae']:.2f} m, RMSE {s['rmse']:.2f} m, "
                      f"< 2.5 m {100 * s['within_2_5m']:.1f}%, completeness {100 * s['completeness']:.1f}%",
                      flush=True)
    if args.skip_real:
        return
    data = ROOT.parent / "shared" / "data"
    triplet = sorted((data / "pleiades_triplet").glob("img_*.tif"))
    methods = args.methods.split(",")
    scenes = args.scenes.split(",")
    s2p = not args.no_s2p and peer_ready("s2p")
    if not args.no_s2p and not s2p:
        print("s2p is not installed (make .s2p-venv/.installed): CARS only", flush=True)
    if len(triplet) == 3 and "triplet" in scenes:  # img_02 is the reference
        real_scene("Pléiades triplet", [str(triplet[1]), str(triplet[0]), str(triplet[2])], None, methods,
                   args.adjust.split(","), 0.5, args.peer.split(","), args.peer_pairs, args.datum.split(","),
                   args.model, args.initial_dem, s2p)
    pair = sorted((data / "pleiades_pair").glob("img_*.tif"))
    if len(pair) == 2 and "pair" in scenes:  # no range given either: the tie points' heights, as a user's run
        real_scene("Pléiades pair", [str(p) for p in pair], None, methods,
                   args.adjust.split(","), 0.5, args.peer.split(","), args.peer_pairs, args.datum.split(","),
                   args.model, args.initial_dem, s2p)

if __name__ == "__main__":
    main()
