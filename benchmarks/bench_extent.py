"""An area of interest against the same area cut out beforehand, and against the whole scene.

Run: ``.venv/bin/python benchmarks/bench_extent.py --size 1024 --extent-m 700 [--method gccc]``.
One synthetic scene (``--size`` pixels a side at 2.1 m GSD); three reconstructions, timed in
this one run, each with the pipeline's defaults (orientation included) and the same matcher:

- *whole*: the whole scene;
- *extent*: the whole views with ``OrientationSettings(extent=…)``, a square of ``--extent-m``
  metres at the scene's centre;
- *cut-out*: each view cut beforehand to the window that extent reaches (``gdal_translate
  -srcwin`` with its RPC cropped alike, as a user would cut a product), run without an extent.

Prints the seconds of each, the extent's time as a ratio of the cut-out's and of the whole's, and
how far the DSMs agree on the extent's cells (the share valid, the median and 95th percentile of
the height differences against the whole scene's DSM, metres), and the scene's error there.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def _read(path):
    import numpy as np
    from osgeo import gdal

    ds = gdal.Open(path)
    a = ds.ReadAsArray().astype(np.float64)
    return np.where(a == -9999, np.nan, a), ds.GetGeoTransform()


def _on(grid_of: str, path: str):
    """``path``'s DSM on ``grid_of``'s grid (same cell and CRS, aligned on its multiples)."""
    import numpy as np

    a, gt = _read(grid_of)
    b, bt = _read(path)
    out = np.full_like(a, np.nan)
    c, r = round((bt[0] - gt[0]) / gt[1]), round((gt[3] - bt[3]) / gt[1])
    ra, rb = max(0, r), max(0, -r)
    ca, cb = max(0, c), max(0, -c)
    h = min(a.shape[0] - ra, b.shape[0] - rb)
    w = min(a.shape[1] - ca, b.shape[1] - cb)
    if h > 0 and w > 0:
        out[ra:ra + h, ca:ca + w] = b[rb:rb + h, cb:cb + w]
    return out


def warped_on(grid_of: str, path: str):
    """``path`` (any grid) resampled bilinearly onto ``grid_of``'s grid: the scene's true DSM."""
    import numpy as np
    from osgeo import gdal

    ref = gdal.Open(grid_of)
    gt = ref.GetGeoTransform()
    bounds = (gt[0], gt[3] + ref.RasterYSize * gt[5], gt[0] + ref.RasterXSize * gt[1], gt[3])
    ds = gdal.Warp("", path, format="MEM", outputBounds=bounds, width=ref.RasterXSize, height=ref.RasterYSize,
                   dstSRS=ref.GetProjection(), resampleAlg="bilinear", dstNodata=-9999)
    a = ds.ReadAsArray().astype(np.float64)
    return np.where(a == -9999, np.nan, a)


def cut_out(view: str, out: str, window) -> str:
    """The window (col0, row0, width, height) of ``view`` as a GeoTIFF with its RPC cropped alike."""
    from osgeo import gdal

    from tcsatmvs.engine.rpc import RPCModel

    rpc = RPCModel.from_file(view).crop(*window)
    ds = gdal.Translate(out, view, srcWin=list(window))
    ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
    ds = None
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=1024, help="scene side in pixels (2.1 m GSD)")
    ap.add_argument("--extent-m", type=float, default=700.0, help="side of the square extent, metres")
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--terrain", default="mixed")
    ap.add_argument("--method", default="gccc")
    ap.add_argument("--json", help="write the figures to this JSON file")
    args = ap.parse_args()

    import numpy as np

    from tcsatmvs.engine.extent import Extent, extent_window
    from tcsatmvs.engine.pipeline import MatcherSettings, OrientationSettings, reconstruct_dsm
    from tcsatmvs.engine.synthetic import make_scene
    from tcsatmvs.engine.views import height_range, load_views

    matcher = MatcherSettings(method=args.method, device="cpu")
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "scene"
        make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain=args.terrain)
        meta = json.loads((scene / "scene.json").read_text())
        views = [str(scene / v["file"]) for v in meta["view"]]
        from osgeo import gdal

        truth, tt = _read(str(scene / "dsm.tif"))
        crs = gdal.Open(str(scene / "dsm.tif")).GetProjection()
        cx, cy = tt[0] + tt[1] * truth.shape[1] / 2, tt[3] + tt[5] * truth.shape[0] / 2
        half = args.extent_m / 2
        extent = Extent(cx - half, cy - half, cx + half, cy + half, crs)

        times = {}
        t0 = time.perf_counter()
        whole = reconstruct_dsm(views, f"{tmp}/whole.tif", matcher)
        times["whole"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        part = reconstruct_dsm(views, f"{tmp}/extent.tif", matcher, orientation=OrientationSettings(extent=extent))
        times["extent"] = time.perf_counter() - t0
        loaded = load_views(views)
        heights = height_range(loaded)
        t0 = time.perf_counter()
        cuts = [cut_out(v.path, f"{tmp}/cut_{k}.tif", extent_window(v, extent, heights)) for k, v in enumerate(loaded)]
        reconstruct_dsm(cuts, f"{tmp}/cutout.tif", matcher)
        times["cut-out"] = time.perf_counter() - t0

        ref = f"{tmp}/extent.tif"
        a = _read(ref)[0]
        rows = {}
        for name, path in (("extent", ref), ("cut-out", f"{tmp}/cutout.tif"), ("whole", f"{tmp}/whole.tif")):
            b = a if name == "extent" else _on(ref, path)
            d = b - _on(ref, f"{tmp}/whole.tif")
            err = b - warped_on(ref, str(scene / "dsm.tif"))
            rows[name] = {"seconds": round(times[name], 1), "valid": round(float(np.isfinite(b).mean()), 4),
                          "vs_whole_median_m": round(float(np.nanmedian(np.abs(d))), 3),
                          "vs_whole_p95_m": round(float(np.nanpercentile(np.abs(d), 95)), 3),
                          "truth_mae_m": round(float(np.nanmean(np.abs(err))), 3)}
        windows = [rec.window for rec in part.views]
        print(f"scene {args.size}² px at {whole.reference_gsd_m:.2f} m GSD, extent {args.extent_m:g} m square, "
              f"matcher {whole.method}; the extent's windows {windows}")
        print(f"{'run':<8} {'s':>7} {'valid':>6} {'|Δ whole| med':>14} {'p95':>6} {'MAE truth':>10}")
        for name, r in rows.items():
            print(f"{name:<8} {r['seconds']:>7.1f} {r['valid']:>6.3f} {r['vs_whole_median_m']:>14.3f} "
                  f"{r['vs_whole_p95_m']:>6.3f} {r['truth_mae_m']:>10.3f}")
        ratios = {"extent_over_cutout": round(times["extent"] / times["cut-out"], 3),
                  "extent_over_whole": round(times["extent"] / times["whole"], 3)}
        print(f"extent / cut-out {ratios['extent_over_cutout']:.2f} ×; "
              f"extent / whole {ratios['extent_over_whole']:.2f} ×")
        if args.json:
            Path(args.json).write_text(json.dumps({"args": vars(args), "runs": rows, "ratios": ratios,
                                                   "windows": windows}, indent=2))


if __name__ == "__main__":
    main()
