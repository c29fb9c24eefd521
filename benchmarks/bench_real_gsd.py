"""Real imagery at several ground sampling distances: our matchers against CARS and s2p.

Run: ``make bench-gsd`` (``.venv/bin/python benchmarks/bench_real_gsd.py`` once ``.cars-venv``
and ``.s2p-venv`` exist; the Pléiades triplet of ``../shared/data/pleiades_triplet``, 0.5 m,
at 0.5, 1 and 2 m; about 25 min on a 2-core CPU). Each view is block-averaged by each
``--scales`` factor (GDAL "average" over 1/f × 1/f pixels; its RPC scaled with
:meth:`RPCModel.scale`, so that pixel (0, 0) stays the centre of the top-left pixel), then each
matcher reconstructs a DSM with cells of ``--cell`` × the GSD, and so do the peers (``--peers``,
:mod:`peers`) on the same views oriented by our Adjust RPCs (shift, the reference fixed): the
matchers' differences, not the orientation's.

Without a reference DSM, each DSM's own noise comes from the three-cornered hat over it and the
two peers (σ²_a = (N²_ab + N²_ac − N²_bc) / 2, N the pairwise NMAD), all NMADs over the cells
where every DSM of that GSD has a height, on CARS's grid. Block-averaged views blunt the peers as
much as ours, and their errors grow together (at 2 m CARS and s2p lie 5.6 m NMAD apart, more than
either from ours, and the hat has no solution), so each coarser GSD is also scored against the
peers on the views as delivered (scale 1, run whether asked or not; a finer and independent
pair). Also printed: the share of each view's
pixels that pass our cross-view consistency check, our DSM's coverage of the cells the peers
share, and the times. ``--json`` keeps every figure.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()
from osgeo import gdal  # noqa: E402

from tcsatmvs.engine.accuracy.grids import open_raster, read_on_grid  # noqa: E402
from tcsatmvs.engine.matching import GCCCParams  # noqa: E402
from tcsatmvs.engine.pipeline import FusionSettings, NetworkSettings, OrientationSettings, reconstruct_dsm  # noqa: E402
from tcsatmvs.engine.rpc.geodesy import utm_epsg  # noqa: E402
from tcsatmvs.engine.rpc.model import RPCModel  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from matcher_specs import matcher_settings, parse_methods, weights_of  # noqa: E402
from peers import noise_table, oriented_views, peer_ready, run_peer  # noqa: E402

gdal.UseExceptions()


def resample_views(views: list[str], f: float, folder: str) -> list[str]:
    """Copies of ``views`` resampled by ``f`` into ``folder``, each with its RPC scaled by ``f``."""
    out = []
    for k, src in enumerate(views):
        rpc = RPCModel.from_file(src).scale(f)
        ds = gdal.Open(src)
        dst = os.path.join(folder, f"view_{k}.tif")
        o = gdal.Translate(dst, ds, width=max(1, round(ds.RasterXSize * f)),
                           height=max(1, round(ds.RasterYSize * f)), resampleAlg="average")
        o.SetMetadata(rpc.to_gdal_metadata(), "RPC")
        o = None
        out.append(dst)
    return out


def peer_dsm(peer: str, views: list[str], folder: str, cell: float, epsg: int, heights: tuple[float, float],
             cache: "Path | None") -> tuple[str, dict]:
    """(DSM path, {seconds, peak_gib}) of ``peer`` on ``views``: from ``cache`` (a folder) when it
    holds them, else run in ``folder`` and, with a ``cache``, kept there."""
    if cache is not None and (cache / "dsm.tif").exists():
        return str(cache / "dsm.tif"), json.loads((cache / "run.json").read_text())
    t, peak, dsm = run_peer(peer, views, folder, cell, epsg, heights)
    run = {"seconds": t, "peak_gib": peak}
    if cache is not None:
        cache.mkdir(parents=True, exist_ok=True)
        gdal.Translate(str(cache / "dsm.tif"), dsm)
        (cache / "run.json").write_text(json.dumps(run))
    return dsm, run


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data" / "pleiades_triplet"),
                    help="folder with img_01.tif, img_02.tif[, img_03.tif …] (RPCs inside; at least two)")
    ap.add_argument("--reference", default="img_02.tif", help="the reference view's file name (default img_02.tif, "
                    "the triplet's near-nadir view; another name or a missing one: the first)")
    ap.add_argument("--gsd", type=float, default=0.5, help="GSD of the given images, metres")
    ap.add_argument("--scales", default="1,0.5,0.25", help="block-averaging factors, comma-separated "
                    "(0.5: 2 × 2 pixels averaged)")
    ap.add_argument("--cell", type=float, default=1.0, help="DSM cell size in GSDs, ours and the peers' (default 1)")
    ap.add_argument("--heights", default="50,330", help="height range MIN,MAX in metres; 'none': our runs search "
                    "what a run without HEIGHT_MIN/HEIGHT_MAX searches (the tie points' heights with a margin), "
                    "the peers' flat initial elevation stays at the middle of 50-330 m")
    ap.add_argument("--score", action="append", default=[], metavar="NAME=DSM",
                    help="also score this DSM of the views as delivered (made elsewhere, e.g. by another "
                         "checkout) in the GSD 1 three-cornered hat; repeatable")
    ap.add_argument("--model", default=None, help="network weights (default: the shipped ones)")
    ap.add_argument("--methods", default="gccc,tcsatmvs",
                    help="matchers, comma-separated: gccc, tcsatmvs, tcsatmvs+adapt (the network adapted "
                    "to the views first, --adapt iterations), tcsatmvs+gccc (the network refining GCCC's heights); "
                    "a network's METHOD@WEIGHTS runs those weights instead of --model's")
    ap.add_argument("--peers", default="cars,s2p", help="the two peers of the three-cornered hat on the oriented "
                    "views (default cars,s2p; 'none': our figures alone)")
    ap.add_argument("--adapt", type=int, default=300, help="adaptation iterations of tcsatmvs+adapt (default 300)")
    ap.add_argument("--stage2-planes", type=int, help="network: stage-2 planes at inference "
                    "(default the pipeline's, NetworkSettings.stage2_planes)")
    ap.add_argument("--min-confidence", type=float, help="network: confidence below which a pixel has "
                    "no height (default the pipeline's, NetworkSettings.min_confidence)")
    ap.add_argument("--no-probe", action="store_true", help="network: search the given range as it is, "
                    "without the reduced-resolution GCCC probe of the tile's heights (NetworkSettings.probe_range)")
    ap.add_argument("--lsm-iterations", type=int, help="GCCC (and GCCC's proposals): least-squares steps along "
                    "the rays after its finest level (GCCCParams.lsm_iterations; default: GCCC's default)")
    ap.add_argument("--pair-combination", choices=("mean", "soft"), help="GCCC (and GCCC's proposals): how the "
                    "views' NCC are combined (GCCCParams.pair_combination; unset: GCCC's mean, the proposals' soft)")
    ap.add_argument("--window", type=int, help="GCCC (and GCCC's proposals): the correlation window, pixels, odd "
                    "(GCCCParams.window; default: from the GSD)")
    ap.add_argument("--json", help="write every figure to this JSON file")
    ap.add_argument("--keep", help="folder keeping our DSMs (scale_<f>/<method>.tif, '@' and '/' in a method's "
                    "name as '_') for later analysis")
    ap.add_argument("--peer-cache", help="folder keeping the peers' DSMs (and times) of each scale: a later run "
                    "with the same data, scales and cells reuses them instead of running the peers again")
    args = ap.parse_args()
    views = sorted(str(p) for p in Path(args.data).glob("img_*.tif"))
    if len(views) < 2:
        sys.exit(f"bench_real_gsd: {args.data}: at least two images img_*.tif expected, found {len(views)}")
    views.sort(key=lambda v: Path(v).name != args.reference)  # the reference first, the others in order
    network = NetworkSettings(**{k: getattr(args, k) for k in ("stage2_planes", "min_confidence")
                                 if getattr(args, k) is not None}, probe_range=not args.no_probe)
    try:
        scales = [float(s) for s in args.scales.split(",")]
        ours_range = None if args.heights == "none" else tuple(float(v) for v in args.heights.split(","))
        lo, hi = ours_range or (50.0, 330.0)
        scored = dict(item.split("=", 1) for item in args.score)
    except ValueError:
        sys.exit(f"bench_real_gsd: --scales {args.scales!r} / --heights {args.heights!r}: numbers expected")
    methods = parse_methods(args.methods, "bench_real_gsd")
    if any(not 0 < s <= 1 for s in scales):
        sys.exit(f"bench_real_gsd: --scales must lie in (0, 1], got {args.scales}")
    peers = [] if args.peers == "none" else [p for p in args.peers.split(",") if p]
    asked = set(scales)
    if peers:  # the peers on the views as delivered come first: every coarser GSD is scored against them too
        scales = sorted(asked | {1.0}, reverse=True)
    centre = RPCModel.from_file(views[0])
    epsg = utm_epsg(centre.long_off, centre.lat_off)
    if peers and (sorted(peers) != ["cars", "s2p"]):
        sys.exit(f"bench_real_gsd: --peers {args.peers!r}: cars,s2p or none expected")
    missing = [p for p in peers if not peer_ready(p)]
    if missing:
        sys.exit(f"bench_real_gsd: peer(s) {', '.join(missing)} not installed: run "
                 "make .cars-venv/.installed .s2p-venv/.installed (or --peers none)")
    print(f"{len(views)} views from {args.data} (reference {Path(views[0]).name}), {args.gsd:g} m, heights "
          f"{'as a run without a range' if ours_range is None else f'{lo:g}-{hi:g} m'}, cells {args.cell:g} GSD; "
          f"network: stage-2 planes {network.stage2_planes}, "
          f"height probe {'on' if network.probe_range else 'off'}, min confidence {network.min_confidence:g}; "
          f"peers {', '.join(peers) or 'none'}", flush=True)
    report = {"data": args.data, "views": [Path(v).name for v in views], "cell_gsd": args.cell,
              "weights": {m: weights_of(m, args.model) for m in methods},
              "heights": [lo, hi], "scales": []}
    full = {}
    with tempfile.TemporaryDirectory() as tmp:
        for f in scales:
            folder = os.path.join(tmp, f"scale_{f:g}")
            os.makedirs(folder)
            vs = views if f == 1 else resample_views(views, f, folder)
            gsd = args.gsd / f
            cell = args.cell * gsd
            row = {"scale": f, "gsd_m": gsd, "cell_m": cell, "methods": {}, "peers": {}}
            dsms = {}
            for method in (methods if f in asked else []):
                out = os.path.join(folder, f"dsm_{len(dsms)}.tif")
                t = time.perf_counter()
                gccc = {k: v for k, v in (("lsm_iterations", args.lsm_iterations), ("window", args.window),
                                          ("pair_combination", args.pair_combination)) if v is not None}
                matcher = matcher_settings(method, args.model, network, args.adapt,
                                           GCCCParams(**gccc) if gccc else None)
                s = reconstruct_dsm(vs, out, matcher, FusionSettings(resolution=cell),
                                    OrientationSettings(height_range=ours_range)).to_dict()
                dt = time.perf_counter() - t
                r = open_raster(out)
                cover = float(np.mean(np.isfinite(read_on_grid(r, r.grid))))
                cons = "/".join(f"{100 * v['consistent']:.0f}" for v in s["views"])
                print(f"  GSD {gsd:g} m (scale {f:g}), cells {cell:g} m, {method}: consistent {cons} %, "
                      f"DSM coverage {100 * cover:.1f} %, {dt:.1f} s", flush=True)
                if args.keep:
                    kept = Path(args.keep, f"scale_{f:g}")
                    kept.mkdir(parents=True, exist_ok=True)
                    gdal.Translate(str(kept / (method.replace("@", "_").replace("/", "_") + ".tif")), out)
                row["methods"][method] = {"seconds": dt, "coverage": cover,
                                          "consistent": [v["consistent"] for v in s["views"]]}
                dsms[method] = out
                epsg = int(s["crs"].split(":")[1])  # the peers write in our DSM's CRS
            if f == 1:
                dsms.update(scored)
            if peers:
                oriented = oriented_views(vs, os.path.join(folder, "oriented"))
                found = {}
                for p in peers:
                    cache = Path(args.peer_cache, f"scale_{f:g}_cell_{args.cell:g}", p) if args.peer_cache else None
                    reused = cache is not None and (cache / "dsm.tif").exists()
                    found[p], run = peer_dsm(p, oriented, os.path.join(folder, p), cell, epsg, (lo, hi), cache)
                    row["peers"][p] = run
                    print(f"  GSD {gsd:g} m: {p}'s DSM from {cache} (its run took {run['seconds']:.1f} s)" if reused
                          else f"  GSD {gsd:g} m: {p} on the oriented views {run['seconds']:.1f} s, "
                          f"{run['peak_gib']:.2f} GiB", flush=True)
                if f == 1:
                    full = found
                tables = [("hat", f"the peers at {gsd:g} m", found)] if dsms else []
                if f != 1:
                    tables.append(("hat_full", f"the peers at {args.gsd:g} m (the views as delivered)", full))
                for key, label, pd in tables:
                    hat = row[key] = noise_table(dsms, pd, pd["cars"])
                    print(f"  GSD {gsd:g} m against {label}, over the {hat['cells']} cells every DSM covers: "
                          f"NMAD cars − s2p {hat['nmad_cars_s2p']:.3f} m", flush=True)
                    for m, h in hat["methods"].items():
                        ref = hat["methods"].get("gccc", h)["sigma"]
                        print(f"    {m}: NMAD − cars {h['nmad_cars']:.3f} m, − s2p {h['nmad_s2p']:.3f} m → own noise "
                              f"{h['sigma']:.3f} m ({h['sigma'] / ref:.2f} × GCCC's; cars {h['sigma_cars']:.3f}, "
                              f"s2p {h['sigma_s2p']:.3f} m); covers {100 * h['covers_peers']:.1f} % of the peers' "
                              "common cells" + (
                                  f"; {row['methods'][m]['seconds'] / row['peers']['cars']['seconds']:.2f} × CARS's "
                                  "time" if m in row["methods"] else " (scored as given)"),
                              flush=True)
            report["scales"].append(row)
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
