"""Means of several matchers' DSMs, offline, scored by the three-cornered hat.

Run after ``bench_real_gsd.py --methods gccc,tcsatmvs+gccc,tcsatmvs --keep KEEP --peer-cache CACHE``::

    .venv/bin/python benchmarks/ensemble_sweep.py --keep KEEP --peer-cache CACHE --scales 1,0.5,0.25

prints, per scale, the own noise (m) of each weighting of GCCC's DSM (``gccc``), the refining
network's (``tcsatmvs+gccc``, its heights alone) and the network alone's (``tcsatmvs``), and its
ratio to GCCC's, by the hat with CARS and s2p on the views as delivered (the 0.5 m peers: scale 1).
The mean is taken cell by cell of the fused DSMs, over the cells where every input has a height;
the weightings are fixed in :data:`WEIGHTINGS` (none fitted to the case scored).
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np
from osgeo import gdal

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_real_gsd import noise_table  # noqa: E402
from peers import on_one_grid  # noqa: E402

INPUTS = ("gccc", "tcsatmvs+gccc", "tcsatmvs")
#: (GCCC, the refined heights, the network alone): GCCC alone, the shipped mean of two, thirds
WEIGHTINGS = ((1, 0, 0), (0.5, 0.5, 0), (1 / 3, 1 / 3, 1 / 3), (0.5, 0.25, 0.25), (0.5, 0, 0.5), (0, 0.5, 0.5))


def weighted(dsms: dict[str, str], weights: dict[str, float], out: str) -> str:
    """``out``: Σ w · DSM over ``dsms`` (name → path) on the first one's grid, NaN where any is."""
    first = next(iter(dsms.values()))
    g = on_one_grid(dsms, first)
    ref = gdal.Open(first)
    ds = gdal.GetDriverByName("GTiff").Create(out, ref.RasterXSize, ref.RasterYSize, 1, gdal.GDT_Float32)
    ds.SetGeoTransform(ref.GetGeoTransform())
    ds.SetProjection(ref.GetProjection())
    band = ds.GetRasterBand(1)
    band.SetNoDataValue(float("nan"))
    band.WriteArray(sum(w * g[k] for k, w in weights.items()).astype(np.float32))  # 0 · NaN: NaN
    ds = None
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keep", required=True)
    ap.add_argument("--peer-cache", required=True)
    ap.add_argument("--scales", default="1,0.5,0.25")
    ap.add_argument("--cell", type=float, default=1.0)
    ap.add_argument("--json")
    args = ap.parse_args()
    cache = Path(args.peer_cache, f"scale_1_cell_{args.cell:g}")
    peers = {p: str(cache / p / "dsm.tif") for p in ("cars", "s2p")}
    results = {}
    for f in (float(s) for s in args.scales.split(",")):
        folder = Path(args.keep, f"scale_{f:g}")
        dsms = {m: str(folder / f"{m}.tif") for m in INPUTS}
        with tempfile.TemporaryDirectory() as tmp:
            mixes = {}
            for w in WEIGHTINGS:
                name = "/".join(f"{x:.2f}" for x in w)
                mixes[name] = weighted(dsms, dict(zip(INPUTS, w)), f"{tmp}/{name.replace('/', '_')}.tif")
            table = noise_table(mixes, peers, peers["cars"])
        base = table["methods"]["1.00/0.00/0.00"]["sigma"]
        results[f] = {m: (round(h["sigma"], 4), round(h["sigma"] / base, 3)) for m, h in table["methods"].items()}
        print(f"scale {f:g} (GCCC / refined / network alone → own noise m, × GCCC), {table['cells']} cells:",
              flush=True)
        for m, (s, r) in results[f].items():
            print(f"  {m}: {s:.3f} m  {r:.3f} ×", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps({str(k): v for k, v in results.items()}, indent=2))


if __name__ == "__main__":
    main()
