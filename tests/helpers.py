"""Shared test data: RPCs fitted to a physical pushbroom camera, images with RPCs."""
import numpy as np
from osgeo import gdal

from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.sensor import PushbroomCamera

gdal.UseExceptions()


def synthetic_camera(pitch=22.0, roll=2.0, width=1200, height=1000, lon=114.35, lat=30.52):
    return PushbroomCamera(lon=lon, lat=lat, width=width, height=height, pitch=pitch, roll=roll,
                           drift=20.0)


def synthetic_rpc(pitch=22.0, roll=2.0, width=1200, height=1000, h_range=(0.0, 1200.0)):
    """(camera, RPC fitted to it with inverse) over ``h_range`` metres."""
    cam = synthetic_camera(pitch, roll, width, height)
    g, i = cam.control_points(*h_range)
    return cam, RPCModel.fit(g, i, image_size=(width, height))


def write_image(path, rpc, width, height, driver="GTiff", options=(), value=100):
    """A uint16 image carrying ``rpc`` in GDAL's RPC domain."""
    drv = gdal.GetDriverByName(driver)
    if driver == "GTiff":
        ds = drv.Create(str(path), width, height, 1, gdal.GDT_UInt16, list(options))
        ds.GetRasterBand(1).Fill(value)
        ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
        ds = None
        return path
    mem = gdal.GetDriverByName("MEM").Create("", width, height, 1, gdal.GDT_UInt16)
    mem.GetRasterBand(1).Fill(value)
    mem.SetMetadata(rpc.to_gdal_metadata(), "RPC")
    drv.CreateCopy(str(path), mem, options=list(options))
    return path


def gdal_project(path, lon, lat, h, threshold=1e-9):
    """GDAL's RPC transformer: ground to pixel, converted to the RPC convention (−0.5)."""
    ds = gdal.Open(str(path))
    tr = gdal.Transformer(ds, None, ["METHOD=RPC", f"RPC_PIXEL_ERROR_THRESHOLD={threshold}"])
    pts = np.stack([lon, lat, h], axis=1).tolist()
    out, ok = tr.TransformPoints(1, pts)
    out = np.asarray(out)
    return out[:, 0] - 0.5, out[:, 1] - 0.5, np.asarray(ok, dtype=bool)


def image_grid(rpc, n=41, margin=0.0, heights=7):
    """Pixel grid over the whole image (corners included) and height range."""
    c0, c1, r0, r1 = rpc.image_domain()
    c0, c1, r0, r1 = c0 - 0.5 - margin, c1 + 0.5 + margin, r0 - 0.5 - margin, r1 + 0.5 + margin
    cols, rows, hs = np.meshgrid(np.linspace(c0, c1, n), np.linspace(r0, r1, n),
                                 np.linspace(*rpc.height_range, heights), indexing="ij")
    return cols.ravel(), rows.ravel(), hs.ravel()


def true_tie_observations(rpcs, height, nodata, n, seed, ref=0):
    """Perfect tie observations: ``n`` random valid pixels of view ``ref``'s ground-truth
    ``height`` map (2-D array, ``nodata`` invalid) localized through ``rpcs[ref]`` and projected
    through every true RPC in ``rpcs``. Returns (TiePoints, lon, lat, h)."""
    from tcsatmvs.engine.orientation.tiepoints import TiePoints

    rng = np.random.default_rng(seed)
    rows, cols = np.nonzero(height > nodata)
    pick = rng.choice(rows.size, n, replace=False)
    r, c = rows[pick].astype(float), cols[pick].astype(float)
    h = height[rows[pick], cols[pick]]
    lon, lat = rpcs[ref].localize(c, r, h)
    cols_, rows_ = zip(*(rpc.project(lon, lat, h) for rpc in rpcs))
    tp = TiePoints(np.tile(np.arange(n), len(rpcs)), np.repeat(np.arange(len(rpcs)), n),
                   np.concatenate(cols_), np.concatenate(rows_), h.copy())
    return tp, lon, lat, h


def triangulate(views, tp):
    """Residual RMS (px) and heights of ``tp`` triangulated with the views' RPCs as they are."""
    from tcsatmvs.engine.orientation.adjustment import _first_ground, _Problem, _residuals, _solve

    prob = _Problem(views, "shift", [])
    obs = {"track": tp.track, "view": tp.view, "col": tp.col, "row": tp.row}
    ground, _ = _solve(prob, obs, {}, _first_ground(views, tp), np.zeros((0, 2)), estimate_params=False)
    return float(np.sqrt(np.mean(_residuals(prob, obs, ground, np.zeros((0, 2))) ** 2))), ground[:, 2]


def package_preamble() -> str:
    """Python source that imports this checkout as the package ``tcsatmvs`` (as conftest.py does),
    for a script run in a subprocess."""
    import runpy
    from pathlib import Path

    return runpy.run_path(str(Path(__file__).resolve().parent.parent / "checkout.py"))["preamble"]()
