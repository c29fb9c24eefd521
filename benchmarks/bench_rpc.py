"""RPC projection and localization speed against rpcm and GDAL (through rasterio).

Same run, same 1e6 points, same RPC (the real Pléiades crop of ../shared/data
when present, else an RPC fitted to a pushbroom camera).  Prints wall times
(best of ``--repeat``), the ratios the targets are stated in, and the accuracy
of every method against an exact round trip.

Run: ``make bench`` (it makes ``.bench-venv`` with rpcm and rasterio, never
touching the plugin's venv).  Targets (issue "Foundation"):
projection <= 0.5 x rpcm; localization <= 0.1 x rpcm and <= 1.0 x GDAL at a
1e-6 px threshold.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()
from tcsatmvs.engine.rpc import RPCModel  # noqa: E402


def best_time(fn, repeat: int) -> tuple[float, object]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def load(image: Path | None):
    import rasterio

    if image is not None and image.exists():
        with rasterio.open(image) as src:
            md, size, rpcs = src.tags(ns="RPC"), (src.width, src.height), src.rpcs
        return RPCModel.from_gdal_metadata(md, str(image), image_size=size), md, rpcs, str(image)
    sys.path.insert(0, str(ROOT / "tests"))
    from helpers import synthetic_rpc  # noqa: E402  (needs GDAL only for images)

    _, rpc = synthetic_rpc()
    rpc.inverse = None
    md = rpc.to_gdal_metadata()
    from rasterio.rpc import RPC

    rpcs = RPC.from_gdal(md)
    return rpc, md, rpcs, "synthetic pushbroom RPC"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--image", type=Path,
                    default=ROOT.parent / "shared" / "data" / "pleiades_triplet" / "img_02.tif")
    args = ap.parse_args()
    import rpcm
    from rasterio.transform import RPCTransformer

    rpc, md, rpcs, name = load(args.image)
    n = args.points
    rng = np.random.default_rng(0)
    c0, c1, r0, r1 = rpc.image_domain()
    col = rng.uniform(c0 - 0.5, c1 + 0.5, n)
    row = rng.uniform(r0 - 0.5, r1 + 0.5, n)
    h = rng.uniform(*rpc.height_range, n)
    rpc.localize(col[:10], row[:10], h[:10])  # fit the inverse start once, outside the timing
    lon, lat = rpc.localize(col, row, h)
    print(f"RPC: {name}; {n} points over the whole image and height range {rpc.height_range}")
    print(f"numpy {np.__version__}, rpcm {getattr(rpcm, '__version__', '?')}")

    peer = rpcm.RPCModel(md)
    print("\nprojection (ground -> image)")
    t_ours, (pc, pr) = best_time(lambda: rpc.project(lon, lat, h), args.repeat)
    t_rpcm, (qc, qr) = best_time(lambda: peer.projection(lon, lat, h), args.repeat)
    print(f"  ours  {t_ours:7.3f} s   max |error| {np.max(np.hypot(pc - col, pr - row)):.1e} px")
    print(f"  rpcm  {t_rpcm:7.3f} s   max |ours - rpcm| {np.max(np.hypot(pc - qc, pr - qr)):.1e} px")
    print(f"  ratio ours / rpcm = {t_ours / t_rpcm:.3f}   (target <= 0.5)")

    print("\nlocalization (image + height -> ground), threshold 1e-6 px")
    t_ours, (ol, oa) = best_time(lambda: rpc.localize(col, row, h), args.repeat)
    t_rpcm, (ql, qa) = best_time(lambda: peer.localization(col, row, h), 1)
    with RPCTransformer(rpcs, RPC_PIXEL_ERROR_THRESHOLD=1e-6) as tr:
        # rasterio's offset='center' adds 0.5: GDAL's corner pixels = RPC convention + 0.5
        t_gdal, (gl, ga) = best_time(lambda: tr.xy(row, col, zs=h, offset="center"), args.repeat)
    gl, ga = np.asarray(gl), np.asarray(ga)

    def err(lo, la):
        cc, rr = rpc.project(lo, la, h)
        e = np.hypot(cc - col, rr - row)
        return np.nanmax(e), int(np.count_nonzero(~np.isfinite(e)))

    for label, t, (lo, la) in (("ours", t_ours, (ol, oa)), ("rpcm", t_rpcm, (ql, qa)),
                               ("GDAL", t_gdal, (gl, ga))):
        e, bad = err(lo, la)
        print(f"  {label:5s} {t:7.3f} s   max round-trip error {e:.1e} px, NaN {bad}")
    print(f"  ratio ours / rpcm = {t_ours / t_rpcm:.3f}   (target <= 0.1)")
    print(f"  ratio ours / GDAL = {t_ours / t_gdal:.3f}   (target <= 1.0)")


if __name__ == "__main__":
    main()
