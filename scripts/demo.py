"""`make demo`: RPC tools through qgis_process on generated tri-view images.

1. Three pushbroom views (forward +22°, nadir, backward −22°, ZY-3-like, 2.1 m GSD)
   of one place; each view's RPC is fitted to its physical camera (Tao & Hu) and
   stored in the GeoTIFF RPC tag; the fit residuals are printed.
2. `tcsatmvs:rpcfootprint` for every view (and for the real Pléiades triplet in
   ../shared/data where present), printing the viewing angles.
3. `tcsatmvs:rpcproject` ground -> image -> ground on the nadir view, printing
   the round-trip error.
Until the DSM pipeline lands, this is the main job the plugin can show.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _package import ROOT, import_package  # noqa: E402


def make_views(out: Path, size: int = 1024) -> list[Path]:
    from osgeo import gdal

    from tcsatmvs.engine.rpc import RPCModel
    from tcsatmvs.engine.sensor import PushbroomCamera

    gdal.UseExceptions()
    rng = np.random.default_rng(2024)
    paths = []
    for name, pitch in (("forward", 22.0), ("nadir", 0.0), ("backward", -22.0)):
        cam = PushbroomCamera(lon=114.35, lat=30.52, width=size, height=size, pitch=pitch,
                              roll=1.5, drift=20.0)
        ground, image = cam.control_points(0.0, 600.0)
        rpc = RPCModel.fit(ground, image, image_size=(size, size), source=name)
        r = rpc.fit_report
        print(f"  {name:8s} pitch {pitch:+5.1f}°  RPC fit on {r.n_points} virtual control points: "
              f"RMS {r.rms:.2e} px, max {r.max:.2e} px")
        path = out / f"view_{name}.tif"
        tmp = out / f".tmp_view_{name}.tif"
        ds = gdal.GetDriverByName("GTiff").Create(str(tmp), size, size, 1, gdal.GDT_UInt16,
                                                   ["COMPRESS=DEFLATE", "TILED=YES"])
        ds.GetRasterBand(1).WriteArray(rng.integers(200, 4000, (size, size), dtype=np.uint16))
        ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
        ds = None
        os.replace(tmp, path)
        paths.append(path)
    return paths


def qgis_run(qgis_process: str, alg: str, **params) -> dict:
    cmd = [qgis_process, "--json", "run", alg, "--"] + [f"{k}={v}" for k, v in params.items()]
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

    print("1. Generating three views with RPCs fitted to pushbroom cameras")
    views = make_views(out)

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
    heights = np.linspace(0, 600, cols.size)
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
    print(f"Outputs in {out}")


if __name__ == "__main__":
    main()
