"""A coarse DEM for the heights searched: geoid heights converted, each tile its own range, coverage checked."""
import json
import subprocess

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.dem import InitialDEM
from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.geoid import geoid_of_crs, undulation
from tcsatmvs.engine.geotiff import write_geotiff
from tcsatmvs.engine.pipeline import MatcherSettings, OrientationSettings, reconstruct_dsm

GCCC = MatcherSettings("gccc", device="cpu")


def coarse_dem(scene_dsm: str, out: str, cell_deg: float = 3e-4, geoid: bool = True, keep=None) -> str:
    """The scene's true DSM averaged into cells of ``cell_deg`` degrees (about 30 m, GLO-30's),
    in EPSG:4326, as EGM96 geoid heights (``geoid``) or ellipsoidal ones; ``keep``: the share of
    its columns kept from the west (a DEM that covers only part of the scene)."""
    ds = gdal.Warp("", scene_dsm, format="MEM", dstSRS="EPSG:4326", xRes=cell_deg, yRes=cell_deg,
                   resampleAlg="average", dstNodata=-9999)
    a = ds.GetRasterBand(1).ReadAsArray().astype(np.float64)
    gt = ds.GetGeoTransform()
    rows, cols = a.shape
    lon = gt[0] + (np.arange(cols) + 0.5) * gt[1]
    lat = gt[3] + (np.arange(rows) + 0.5) * gt[5]
    if geoid:
        a = np.where(a == -9999, a, a - undulation(*np.meshgrid(lon, lat), "egm96"))
    if keep is not None:
        a[:, int(keep * cols):] = -9999
    write_geotiff(out, a.astype(np.float32), gt, nodata=-9999, wkt=ds.GetProjection())
    return out


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """(views, folder, the run without a DEM, its DSM) of a small synthetic tri-view scene."""
    from tcsatmvs.engine.synthetic import make_scene

    out = tmp_path_factory.mktemp("dem")
    make_scene(str(out / "s"), seed=46, size=(160, 160), terrain="hills")
    views = [str(out / "s" / f"view_{i}.tif") for i in range(3)]
    plain = reconstruct_dsm(views, str(out / "plain.tif"), GCCC)
    return views, out, plain


def _heights(path):
    a = gdal.Open(str(path)).ReadAsArray().astype(np.float64)
    return np.where(a == -9999, np.nan, a)


def test_the_egm96_undulation_is_projs():
    for lon, lat in ((5.4, 43.5), (114.35, 30.52), (-70.0, -20.0), (0.0, 0.0)):
        out = subprocess.run(["gdaltransform", "-s_srs", "EPSG:4326+5773", "-t_srs", "EPSG:4979"],
                             input=f"{lon} {lat} 0\n", capture_output=True, text=True, check=True).stdout.split()
        assert float(undulation(lon, lat)) == pytest.approx(float(out[2]), abs=1e-3)
    from pyproj import CRS

    assert geoid_of_crs(CRS.from_user_input("EPSG:32631+5773")) == "egm96"
    assert geoid_of_crs(CRS.from_user_input("EPSG:4979")) == "ellipsoid"
    assert geoid_of_crs(CRS.from_user_input("EPSG:32631")) is None
    # CARS's DSMs: the map CRS compounded with a vertical CRS of WGS 84 ellipsoidal heights
    cars = CRS.from_wkt(f'COMPOUNDCRS["EPSG:32631 + WGS84 ellipsoidal height", {CRS("EPSG:32631").to_wkt()}, '
                        'VERTCRS["WGS 84 ellipsoidal height", VDATUM["WGS 84"], CS[vertical,1], '
                        'AXIS["ellipsoidal height (h)", up], LENGTHUNIT["metre", 1, ID["EPSG", 9001]]]]')
    assert geoid_of_crs(cars) == "ellipsoid"
    with pytest.raises(PipelineError, match="NAVD88"):
        geoid_of_crs(CRS.from_user_input("EPSG:26918+5703"))


def test_a_geoid_dem_narrows_each_tile_and_leaves_the_dsm(scene):
    """A 30 m DEM of EGM96 heights without a vertical CRS (read as EGM96): the run's range is the
    DEM's over the scene with its margin; given a wide range (as real RPCs give one), each tile
    searches the DEM's heights over its footprint instead, and the DSM is the plain run's (a DEM
    read as ellipsoidal heights instead would be 14 m off here)."""
    views, out, plain = scene
    dem = coarse_dem(str(out / "s" / "dsm.tif"), str(out / "dem_egm96.tif"))
    s = reconstruct_dsm(views, str(out / "dem.tif"), GCCC,
                        orientation=OrientationSettings(initial_dem=InitialDEM(dem, margin_m=20.0)))
    doc = json.loads((out / "dem.json").read_text())
    assert doc["initial_dem"]["converted_from"] == "egm96" and doc["initial_dem"]["margin_m"] == 20.0
    lo, hi = s.height_range_m
    truth = _heights(out / "s" / "dsm.tif")
    assert lo == pytest.approx(np.nanmin(truth) - 20, abs=3)   # 30 m cells average the peaks away: hi is lower
    assert np.nanmax(truth) - 15 < hi < np.nanmax(truth) + 23
    wide = reconstruct_dsm(views, str(out / "wide.tif"), GCCC, orientation=OrientationSettings(
        height_range=(0.0, 600.0), initial_dem=InitialDEM(dem, margin_m=20.0)))
    assert wide.height_range_m == [0.0, 600.0]
    assert json.loads((out / "wide.json").read_text())["initial_dem"]["tile_range_m"]["max"] < hi - lo + 1e-6
    for path in (out / "dem.tif", out / "wide.tif"):
        a, b = _heights(path), _heights(out / "plain.tif")
        assert a.shape == b.shape
        both = np.isfinite(a) & np.isfinite(b)
        assert both.sum() > 0.97 * np.isfinite(b).sum()
        assert np.median(np.abs(a[both] - b[both])) < 0.1 * s.reference_gsd_m


def test_an_ellipsoidal_dem_said_so_gives_the_same_range(scene):
    views, out, _ = scene
    geo = coarse_dem(str(out / "s" / "dsm.tif"), str(out / "dem_g.tif"))
    ell = coarse_dem(str(out / "s" / "dsm.tif"), str(out / "dem_e.tif"), geoid=False)
    from tcsatmvs.engine.views import prepare_run

    a = prepare_run(views, dem=InitialDEM(geo)).heights
    b = prepare_run(views, dem=InitialDEM(ell, heights="ellipsoid")).heights
    c = prepare_run(views, dem=InitialDEM(ell)).heights     # read as EGM96: off by the undulation
    assert a == pytest.approx(b, abs=0.5)
    assert abs(c[0] - a[0]) > 10


def test_a_dem_that_misses_part_of_the_area_is_named(scene):
    views, out, _ = scene
    half = coarse_dem(str(out / "s" / "dsm.tif"), str(out / "dem_half.tif"), keep=0.5)
    with pytest.raises(PipelineError, match=r"dem_half\.tif: the initial DEM does not cover the views' common "
                                            r"footprint: it has no height over \d+ % of it, at longitude 114\.\d+"):
        reconstruct_dsm(views, str(out / "bad.tif"), GCCC,
                        orientation=OrientationSettings(initial_dem=InitialDEM(half)))
    assert not (out / "bad.tif").exists()
    with pytest.raises(PipelineError, match=r"nowhere\.tif: the initial DEM is not a file"):
        InitialDEM(str(out / "nowhere.tif"))
    with pytest.raises(PipelineError, match=r"heights must be one of auto, egm96, egm2008, ellipsoid"):
        InitialDEM(half, heights="geoid")
