"""Orientation on real views: tie residuals, and the per-reference DSMs' agreement, per ``adjust``.

Run: ``.venv/bin/python benchmarks/bench_orientation.py`` (the Pléiades triplet of
``../shared/data/pleiades_triplet``, 0.5 m, heights 50–330 m; about 3 min on a 2-core CPU);
``--data ../shared/data/pleiades_pair --heights 2200,2450`` for the pair. For each ``--adjust``
the DSM is reconstructed with the defaults at twice the GSD; then every view's consistent heights
(its own height map, where the matcher is confident) are rasterized alone on the DSM's grid, and the per-reference DSMs'
pairwise median differences and NMAD are printed beside the tie points' residuals before and
after the adjustment. Views that disagree in height are what the adjustment is there to mend:
without it each reference's DSM sits at its own height.
"""
from __future__ import annotations

import argparse
import glob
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
from pyproj import CRS, Transformer  # noqa: E402

from tcsatmvs.engine.accuracy.metrics import height_metrics  # noqa: E402
from tcsatmvs.engine.fusion import DSMGrid, Rasterizer, iter_points  # noqa: E402
from tcsatmvs.engine.pipeline import (  # noqa: E402
    FusionSettings,
    OrientationSettings,
    Outputs,
    reconstruct_dsm,
)
from tcsatmvs.engine.rpc import RPCModel  # noqa: E402

gdal.UseExceptions()


def _band(path: str) -> np.ndarray:
    src = gdal.Open(path)  # kept open while its band is read
    band = src.GetRasterBand(1)
    a = band.ReadAsArray().astype(np.float32)
    a[a == band.GetNoDataValue()] = np.nan
    return a


def per_reference_dsms(summary: dict, maps: str) -> list[np.ndarray]:
    """Each view's own height map (its pixels of at least the matcher's confidence) rasterized
    alone, the median per cell, on the DSM's grid: what that reference alone says."""
    ds = gdal.Open(summary["dsm"])
    gt = ds.GetGeoTransform()
    grid = DSMGrid(gt[0], gt[3], gt[1], ds.RasterYSize, ds.RasterXSize)
    to_out = Transformer.from_crs("EPSG:4326", CRS.from_wkt(ds.GetProjection()), always_xy=True)
    out = []
    for v in summary["views"]:
        path = os.path.join(maps, Path(v["path"]).stem + "_height.tif")
        h = _band(path)
        h[~(_band(path.replace("_height.tif", "_confidence.tif")) >= summary["min_confidence"])] = np.nan
        raster = Rasterizer(grid, "median")
        for x, y, z in iter_points(h, RPCModel.from_file(path), to_out):
            raster.add(x, y, z)
        out.append(raster.result(crop=False)[0])
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data" / "pleiades_triplet"))
    ap.add_argument("--heights", default="50,330", help="MIN,MAX metres (ellipsoidal)")
    ap.add_argument("--adjust", default="none,shift,affine")
    ap.add_argument("--resolution", type=float, default=1.0, help="DSM cell (m)")
    args = ap.parse_args()
    views = sorted(glob.glob(os.path.join(args.data, "*.tif")))
    lo, hi = (float(v) for v in args.heights.split(","))
    print(f"{len(views)} views of {args.data}, heights {lo:g}–{hi:g} m, DSM cell {args.resolution:g} m", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for adjust in args.adjust.split(","):
            maps = os.path.join(tmp, f"maps_{adjust}")
            t = time.perf_counter()
            s = reconstruct_dsm(views, os.path.join(tmp, f"dsm_{adjust}.tif"),
                                fusion=FusionSettings(resolution=args.resolution),
                                orientation=OrientationSettings(adjust, height_range=(lo, hi)),
                                outputs=Outputs(height_maps=maps)).to_dict()
            wall = time.perf_counter() - t
            cover = s["dsm_valid_cells"]
            cons = "/".join(f"{100 * v['consistent']:.0f}" for v in s["views"])
            print(f"adjust={adjust}: {wall:.1f} s, matcher {s['method']}, consistent {cons} %, "
                  f"DSM coverage {100 * cover:.1f} %", flush=True)
            o = s.get("orientation")
            if o:
                print(f"  {o['tracks']} tie tracks, {o['rejected_observations']} observations rejected; "
                      f"orientation {s['timings_s'].get('orientation', float('nan')):.1f} s", flush=True)
                for v in o["views"]:
                    p = ", ".join(f"{k} {x:+.3f}" for k, x in v["parameters"].items())
                    print(f"  {Path(v['file']).name}: {p} px; tie residual RMS {v['rms_before_px']:.3f} → "
                          f"{v['rms_after_px']:.3f} px (max {v['max_after_px']:.3f}), {v['tie_points']} observations")
            dsms = per_reference_dsms(s, maps)
            names = [Path(v["path"]).name for v in s["views"]]
            for i in range(len(dsms)):
                for j in range(i + 1, len(dsms)):
                    m = height_metrics(dsms[i], dsms[j])
                    print(f"  per-reference DSMs {names[i]} − {names[j]}: median {m['median']:+.2f} m, "
                          f"NMAD {m['nmad']:.2f} m over {m['valid_cells']} cells", flush=True)
            print("  summary orientation:", json.dumps({"model": o["model"]} if o else None))


if __name__ == "__main__":
    main()
