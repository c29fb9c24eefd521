"""Orthorectification of real Pléiades views beside GDAL's RPC warp, in the same run.

Run: ``.venv/bin/python benchmarks/bench_ortho.py [--dsm DSM.tif] [--figure docs/ortho_over_hillshade.png]``.
Without ``--dsm`` the triplet's DSM is reconstructed first (GCCC, the default orientation). Each
view is orthorectified onto the same grid (its GSD, the DSM's CRS) by this plugin — a plain warp
(``TRUE_ORTHO`` off) and a true orthoimage — and by ``gdalwarp -rpc -to RPC_DEM=<dsm> -r bilinear``.
Printed: the times and their ratio to GDAL's, the shift between our plain warp and GDAL's (a
least-squares gradient fit over the cells both have, in output cells), the share of cells valid in
one only, and the share the true orthoimage hides. ``--figure`` renders the first view's true
orthoimage over the DSM's hillshade (hidden cells show the hillshade through).
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()

DATA = ROOT.parent / "shared" / "data" / "pleiades_triplet"


def lk_shift(a, b, ok):
    """(dx, dy) output cells by which ``b`` lies shifted against ``a`` over the cells ``ok``."""
    import numpy as np
    from scipy import ndimage

    ok = ndimage.binary_erosion(ok, iterations=3)
    gy, gx = np.gradient(a)
    jac = np.stack([gx[ok], gy[ok]], 1)
    step = np.linalg.lstsq(jac, (a - b)[ok], rcond=None)[0]
    return float(step[0]), float(step[1])


def figure(ortho: str, dsm: str, out: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from osgeo import gdal

    from tcsatmvs.engine.synthetic.preview import hillshade

    o = gdal.Open(ortho)
    og = o.GetGeoTransform()
    img = o.ReadAsArray().astype(float)
    img[img == 0] = np.nan
    # the DSM resampled onto the orthoimage's grid, for its hillshade
    warped = gdal.Warp("", dsm, format="MEM", outputBounds=(og[0], og[3] + og[5] * o.RasterYSize,
                                                             og[0] + og[1] * o.RasterXSize, og[3]),
                       width=o.RasterXSize, height=o.RasterYSize, resampleAlg="bilinear", dstNodata=-9999)
    z = warped.ReadAsArray().astype(float)
    z[z == -9999] = np.nan
    shade = hillshade(np.where(np.isfinite(z), z, np.nanmedian(z)), og[1])
    lo, hi = np.nanpercentile(img, [1, 99])
    fig, ax = plt.subplots(figsize=(7, 7 * img.shape[0] / img.shape[1]))
    ax.imshow(shade, cmap="gray", vmin=0, vmax=1)
    ax.imshow(np.clip((img - lo) / (hi - lo), 0, 1), cmap="gray", vmin=0, vmax=1, alpha=0.6)
    ax.set_axis_off()
    fig.tight_layout(pad=0)
    fig.savefig(out, dpi=90)
    print(f"figure: {out}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dsm", help="the DSM (default: reconstruct the triplet's)")
    ap.add_argument("--figure", help="a PNG of the first view's true orthoimage over the DSM's hillshade")
    ap.add_argument("--keep-dsm", help="save the reconstructed DSM there (for --dsm in a later run)")
    args = ap.parse_args()

    import numpy as np
    from osgeo import gdal

    from tcsatmvs.engine.ortho import OrthoSettings, orthorectify
    from tcsatmvs.engine.pipeline import MatcherSettings, reconstruct_dsm

    views = sorted(str(p) for p in DATA.glob("img_*.tif"))
    if not views:
        raise SystemExit(f"no views in {DATA}")
    with tempfile.TemporaryDirectory() as tmp:
        dsm = args.dsm
        if not dsm:
            dsm = str(Path(tmp) / "dsm.tif")
            t = time.perf_counter()
            reconstruct_dsm(views, dsm, MatcherSettings(method="gccc"))
            print(f"DSM of the triplet (GCCC): {time.perf_counter() - t:.0f} s")
            if args.keep_dsm:
                gdal.Translate(args.keep_dsm, dsm)
        print("view | ours plain s | ours true s | gdalwarp s | plain / gdal | true / gdal | shift (dx, dy) cells | "
              "valid in one only | hidden")
        for k, view in enumerate(views):
            plain, true, ref = (str(Path(tmp) / f"{n}_{k}.tif") for n in ("plain", "true", "gdal"))
            t0 = time.perf_counter()
            s = orthorectify(view, plain, dsm, OrthoSettings(true_ortho=False)).to_dict()
            t1 = time.perf_counter()
            st = orthorectify(view, true, dsm, OrthoSettings(true_ortho=True)).to_dict()
            t2 = time.perf_counter()
            gt, (w, h), res = s["geotransform"], s["size"], s["resolution_m"]
            subprocess.run(["gdalwarp", "-q", "-rpc", "-to", f"RPC_DEM={dsm}", "-t_srs", s["crs"], "-te", str(gt[0]),
                            str(gt[3] - h * res), str(gt[0] + w * res), str(gt[3]), "-ts", str(w), str(h),
                            "-r", "bilinear", "-dstnodata", "0", "-co", "TILED=YES", "-co", "COMPRESS=DEFLATE",
                            view, ref], check=True)
            t3 = time.perf_counter()
            a = gdal.Open(plain).ReadAsArray().astype(np.float64)
            b = gdal.Open(ref).ReadAsArray().astype(np.float64)
            dx, dy = lk_shift(a, b, (a > 0) & (b > 0))
            one = float(((a > 0) != (b > 0)).mean())
            gd = t3 - t2
            print(f"{Path(view).name} | {t1 - t0:.2f} | {t2 - t1:.2f} | {gd:.2f} | {(t1 - t0) / gd:.2f} | "
                  f"{(t2 - t1) / gd:.2f} | ({dx:+.4f}, {dy:+.4f}) | {100 * one:.3f} % | "
                  f"{100 * st['hidden_cells']:.2f} %", flush=True)
            if k == 0 and args.figure:
                figure(true, dsm, args.figure)


if __name__ == "__main__":
    main()
