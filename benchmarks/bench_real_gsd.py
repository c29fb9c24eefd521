"""Real imagery at several ground sampling distances: GCCC against the network, no reference DSM.

Run: ``.venv/bin/python benchmarks/bench_real_gsd.py`` (the Pléiades triplet of
``../shared/data/pleiades_triplet``, 0.5 m; about 2 min on a 2-core CPU).  Each view is
resampled by each ``--scales`` factor (GDAL "average"; its RPC scaled with
:meth:`RPCModel.scale`, so that pixel corners scale by the factor), then both matchers
reconstruct a DSM at twice the resampled GSD.  Without a reference, the figures are the share of
each view's pixels that pass the cross-view consistency check, the DSM's coverage of its grid,
and the agreement of the two DSMs where both have a height.  The shipped weights were trained on
synthetic views at 2.1, 1.0 and 0.5 m: this shows how far their behaviour on real images depends
on the GSD.
"""
from __future__ import annotations

import argparse
import dataclasses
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
from tcsatmvs.engine.accuracy.metrics import height_metrics  # noqa: E402
from tcsatmvs.engine.pipeline import (  # noqa: E402
    FusionSettings,
    MatcherSettings,
    NetworkSettings,
    OrientationSettings,
    reconstruct_dsm,
)
from tcsatmvs.engine.rpc.model import RPCModel  # noqa: E402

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


def agreement(a_path: str, b_path: str) -> str:
    """Median, NMAD and share within 2.5 m of a − b where both DSMs have a height (b onto a's grid, nearest)."""
    a = open_raster(a_path)
    m = height_metrics(read_on_grid(a, a.grid), read_on_grid(open_raster(b_path), a.grid, "near"))
    if not m["valid_cells"]:
        return "no common cell"
    return f"median {m['median']:+.2f} m, NMAD {m['nmad']:.2f} m, {100 * m['within_2_5m']:.1f} % within 2.5 m"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data" / "pleiades_triplet"),
                    help="folder with img_01.tif, img_02.tif[, img_03.tif …] (RPCs inside; at least two)")
    ap.add_argument("--gsd", type=float, default=0.5, help="GSD of the given images, metres")
    ap.add_argument("--scales", default="1,0.5,0.25", help="resampling factors, comma-separated")
    ap.add_argument("--heights", default="50,330", help="height range MIN,MAX in metres")
    ap.add_argument("--model", default=None, help="network weights (default: the shipped ones)")
    ap.add_argument("--methods", default="gccc,tcsatmvs",
                    help="matchers, comma-separated: gccc, tcsatmvs, tcsatmvs+adapt (the network adapted "
                    "to the views first, --adapt iterations), tcsatmvs+gccc (the network refining GCCC's heights); "
                    "default the first two; the agreement needs both")
    ap.add_argument("--adapt", type=int, default=300, help="adaptation iterations of tcsatmvs+adapt (default 300)")
    ap.add_argument("--stage2-planes", type=int, help="network: stage-2 planes at inference "
                    "(default the pipeline's, NetworkSettings.stage2_planes)")
    ap.add_argument("--min-confidence", type=float, help="network: confidence below which a pixel has "
                    "no height (default the pipeline's, NetworkSettings.min_confidence)")
    ap.add_argument("--no-probe", action="store_true", help="network: search the given range as it is, "
                    "without the reduced-resolution GCCC probe of the tile's heights (NetworkSettings.probe_range)")
    args = ap.parse_args()
    views = sorted(str(p) for p in Path(args.data).glob("img_*.tif"))
    if len(views) < 2:
        sys.exit(f"bench_real_gsd: {args.data}: at least two images img_*.tif expected, found {len(views)}")
    network = NetworkSettings(**{k: getattr(args, k) for k in ("stage2_planes", "min_confidence")
                                 if getattr(args, k) is not None}, probe_range=not args.no_probe)
    try:
        scales = [float(s) for s in args.scales.split(",")]
        lo, hi = (float(v) for v in args.heights.split(","))
    except ValueError:
        sys.exit(f"bench_real_gsd: --scales {args.scales!r} / --heights {args.heights!r}: numbers expected")
    methods = [m for m in args.methods.split(",") if m]
    if not methods or any(m not in ("gccc", "tcsatmvs", "tcsatmvs+adapt", "tcsatmvs+gccc") for m in methods):
        sys.exit(f"bench_real_gsd: --methods {args.methods!r}: gccc, tcsatmvs, tcsatmvs+adapt and/or tcsatmvs+gccc "
                 "expected")
    if any(not 0 < s <= 1 for s in scales):
        sys.exit(f"bench_real_gsd: --scales must lie in (0, 1], got {args.scales}")
    print(f"{len(views)} views from {args.data}, {args.gsd:g} m, heights {lo:g}-{hi:g} m; network: "
          f"stage-2 planes {network.stage2_planes}, "
          f"height probe {'on' if network.probe_range else 'off'}, "
          f"min confidence {network.min_confidence:g}", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for f in scales:
            folder = os.path.join(tmp, f"scale_{f:g}")
            os.makedirs(folder)
            vs = views if f == 1 else resample_views(views, f, folder)
            gsd = args.gsd / f
            dsms = {}
            for method in methods:
                out = os.path.join(folder, f"{method}.tif")
                t = time.perf_counter()
                matcher = MatcherSettings(method.split("+")[0], model_path=args.model if method != "gccc" else None,
                                          adapt_iterations=args.adapt if method.endswith("+adapt") else 0,
                                          network=dataclasses.replace(
                                              network, proposal="gccc" if method.endswith("+gccc") else None))
                s = reconstruct_dsm(vs, out, matcher, FusionSettings(resolution=2 * gsd),
                                    OrientationSettings(height_range=(lo, hi))).to_dict()
                dt = time.perf_counter() - t
                r = open_raster(out)
                cover = float(np.mean(np.isfinite(read_on_grid(r, r.grid))))
                cons = "/".join(f"{100 * v['consistent']:.0f}" for v in s["views"])
                valid = "/".join(f"{100 * v['height_map_valid']:.0f}" for v in s["views"])
                print(f"  GSD {gsd:g} m (scale {f:g}), DSM {2 * gsd:g} m, {method:14s}: with a height {valid} %, "
                      f"consistent {cons} %, "
                      f"DSM coverage {100 * cover:.1f} %, {dt:.1f} s", flush=True)
                dsms[method] = out
            if "gccc" in dsms and "tcsatmvs" in dsms:
                print(f"  GSD {gsd:g} m: network − GCCC {agreement(dsms['tcsatmvs'], dsms['gccc'])}", flush=True)


if __name__ == "__main__":
    main()
