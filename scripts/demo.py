"""`make demo`: the plugin's main job through qgis_process on a generated tri-view scene.

1. `tcsatmvs:syntheticscene`: a 1024 x 1024 "mixed" scene seen by three pushbroom
   views (forward +22°, nadir, backward −22°, ZY-3-like, 2.1 m GSD) with exact
   ground truth, ideal (REALISM=0: the scene the README's figures were measured on); each
   view's RPC is fitted to its physical camera (Tao & Hu); the
   fit residuals are printed.
2. `tcsatmvs:rpcfootprint` for every view (and for the real Pléiades triplet in
   ../shared/data where present), printing the viewing angles.
3. `tcsatmvs:rpcproject` ground -> image -> ground on the nadir view, printing
   the round-trip error.
4. `tcsatmvs:reconstructdsm` with the default matcher (automatic: the network refining GCCC
   when torch and the shipped weights are there, else GCCC), views given by repeating INPUTS.
5. `tcsatmvs:dsmaccuracy` of that DSM against the ground truth (MAE, RMSE, completeness),
   and of a DSM rasterized from the true height maps (what a perfect matcher would reach).
"""
from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _package import ROOT, import_package  # noqa: E402


def qgis_run(qgis_process: str, alg: str, **params) -> dict:
    cmd = [qgis_process, "--json", "run", alg, "--"]
    for k, v in params.items():  # a list repeats the parameter, as qgis_process wants it
        cmd += [f"{k}={x}" for x in v] if isinstance(v, list) else [f"{k}={v}"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"qgis_process failed ({alg}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return json.loads(proc.stdout[proc.stdout.index("{"):])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--qgis-process", default="/usr/bin/qgis_process.bin")
    ap.add_argument("--out", default="demo_output")
    args = ap.parse_args()
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    import_package()

    print("1. tcsatmvs:syntheticscene through qgis_process (1024 x 1024, three views)")
    scene = out / "scene"
    if scene.exists():
        shutil.rmtree(scene)  # the demo's own previous output
    res = qgis_run(args.qgis_process, "tcsatmvs:syntheticscene", SEED=1, WIDTH=1024, HEIGHT=1024,
                   TERRAIN=3, VIEWS=3, GSD=2.1, REALISM=0, OUTPUT_FOLDER=scene)
    meta = json.loads((scene / "scene.json").read_text())
    for v in meta["view"]:
        print(f"  {v['file']}: pitch {v['pitch_deg']:+5.1f}°, RPC fit RMS {v['rpc_fit_px']['rms']:.1e} px, "
              f"max {v['rpc_fit_px']['max']:.1e} px, ground truth for {100 * v['valid_ground_truth']:.1f}% "
              "of pixels")
    print(f"  DSM {res['results']['DSM']}, preview {scene / 'preview.png'}")
    views = [scene / v["file"] for v in meta["view"]]

    print("2. tcsatmvs:rpcfootprint through qgis_process")
    real = sorted((ROOT.parent / "shared" / "data").glob("pleiades_*/img_*.tif"))
    for view in views + real:
        dest = out / f"footprint_{view.parent.name}_{view.stem}.geojson"
        res = qgis_run(args.qgis_process, "tcsatmvs:rpcfootprint", INPUT=view, OUTPUT=dest)
        feat = json.loads(Path(res["results"]["OUTPUT"]).read_text())["features"][0]
        p = feat["properties"]
        print(f"  {view.parent.name}/{view.name}: zenith {p['zenith']:5.2f}°, azimuth "
              f"{p['azimuth']:6.2f}° at {p['height']:.0f} m -> {dest.name}")

    print("3. tcsatmvs:rpcproject ground -> image -> ground on the nadir view")
    from tcsatmvs.engine.rpc import RPCModel

    nadir = views[1]
    rpc = RPCModel.from_file(str(nadir))
    cols, rows = np.meshgrid(np.linspace(0, 1023, 4), np.linspace(0, 1023, 4))
    heights = np.linspace(*meta["height_range_m"], cols.size)
    lon, lat = rpc.localize(cols.ravel(), rows.ravel(), heights)
    pts = out / "ground_points.geojson"
    pts.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"id": i, "h": float(h)},
         "geometry": {"type": "Point", "coordinates": [float(x), float(y)]}}
        for i, (x, y, h) in enumerate(zip(lon, lat, heights))]}))
    img_pts = out / "image_points.geojson"
    qgis_run(args.qgis_process, "tcsatmvs:rpcproject", INPUT=pts, IMAGE=nadir, DIRECTION=0,
             HEIGHT_FIELD="h", OUTPUT=img_pts)
    feats = json.loads(img_pts.read_text())["features"]
    err = max(np.hypot(f["properties"]["col"] - c, f["properties"]["row"] - r)
              for f, c, r in zip(feats, cols.ravel(), rows.ravel()))
    print(f"  {len(feats)} points projected; max |image error| = {err:.2e} px -> {img_pts.name}")
    back = out / "back_to_ground.geojson"
    qgis_run(args.qgis_process, "tcsatmvs:rpcproject", INPUT=img_pts, IMAGE=nadir, DIRECTION=1,
             HEIGHT_FIELD="h", COL_FIELD="col", ROW_FIELD="row", OUTPUT=back)
    feats = json.loads(back.read_text())["features"]
    metres = max(np.hypot((f["properties"]["lon"] - x) * np.cos(np.radians(y)),
                          f["properties"]["lat"] - y) * 111_319.5
                 for f, x, y in zip(feats, lon, lat))
    print(f"  localized back: max ground error = {metres:.2e} m -> {back.name}")

    print("4. tcsatmvs:reconstructdsm on the three views, INPUTS repeated, the default (automatic) matcher")
    dsm = out / "dsm.tif"
    res = qgis_run(args.qgis_process, "tcsatmvs:reconstructdsm", INPUTS=views, OUTPUT=dsm,
                   OUTPUT_POINTS=out / "points.laz", OUTPUT_QUALITY=out / "quality")
    summary = json.loads(Path(res["results"]["OUTPUT_SUMMARY"]).read_text())
    matcher = {"gccc": "GCCC", "tcsatmvs": "TC-SatMVS", "tcsatmvs+gccc": "TC-SatMVS refining GCCC"}.get(
        summary["method"], summary["method"])
    print(f"  matcher {matcher} (chosen at the reference's {summary['reference_gsd_m']:.2f} m GSD)")
    print(f"  {dsm} ({summary['points']} points, {summary['resolution_m']:.2f} m cells, "
          f"{sum(summary['timings_s'].values()):.0f} s); the run's report {res['results']['OUTPUT_REPORT']}")

    print("5. tcsatmvs:dsmaccuracy against the scene's 1.05 m ground truth (sampled bilinearly at the")
    print("   DSM's cell centres, where its cells estimate the surface), where all views see the ground")
    gt_dsm = rasterize_ground_truth(scene, meta, out / "dsm_from_true_heights.tif")
    for name, path in ((f"{matcher} DSM", dsm), ("DSM from the true height maps (the floor on this grid)", gt_dsm)):
        stem = "accuracy_report" if path == dsm else "accuracy_report_true_heights"
        res = qgis_run(args.qgis_process, "tcsatmvs:dsmaccuracy", DSM=path, REFERENCE_DSM=scene / "dsm.tif",
                       CLASSES=scene / "classes.tif", REGION=scene / "coverage.tif",
                       REGION_MIN=len(views), REFERENCE_RESAMPLING=0, COREGISTER="true",
                       EVALUATION_GRID=0,
                       OUTPUT_HTML=out / f"{stem}.html", OUTPUT_JSON=out / f"{stem}.json")
        r = res["results"]
        print(f"  {name}: MAE {r['MAE']:.2f} m, RMSE {r['RMSE']:.2f} m, < 2.5 m "
              f"{100 * r['WITHIN_2_5M']:.1f}%, completeness {100 * r['COMPLETENESS']:.1f}% "
              f"-> {out / (stem + '.html')}")
    print(f"Outputs in {out}")


def rasterize_ground_truth(scene: Path, meta: dict, dest: Path) -> Path:
    """All views' ground-truth heights as points, rasterized as the pipeline does by default on
    a 2.5 x GSD grid: the floor of the method on this grid."""
    from osgeo import gdal

    from tcsatmvs.engine.fusion import heightmap_to_points, rasterize
    from tcsatmvs.engine.geotiff import write_geotiff
    from tcsatmvs.engine.pipeline import FusionSettings
    from tcsatmvs.engine.rpc import RPCModel

    epsg = int(meta["crs"].split(":")[1])
    xs, ys, zs = [], [], []
    for v in meta["view"]:
        h = gdal.Open(str(scene / v["height_map"])).ReadAsArray().astype(np.float64)
        h[h == meta["nodata"]] = np.nan
        x, y, z = heightmap_to_points(h, RPCModel.from_file(str(scene / v["file"])), epsg)
        xs.append(x), ys.append(y), zs.append(z)
    dsm, grid = rasterize(np.concatenate(xs), np.concatenate(ys), np.concatenate(zs),
                          2.5 * meta["gsd_m"], FusionSettings().aggregation)
    write_geotiff(str(dest), np.where(np.isfinite(dsm), dsm, -9999.0).astype(np.float32),
                  geotransform=grid.geotransform(), epsg=epsg, nodata=-9999.0)
    return dest


if __name__ == "__main__":
    main()
