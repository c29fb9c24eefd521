"""Standard products of the fusion: the vertical datum in the heights and the CRS, LAS/LAZ with
colours, view index and σ, quality layers on the DSM's grid. The fused rasters are the true
height maps of a synthetic scene (no matching: the fusion alone is under test)."""
import json
import subprocess

import numpy as np
import pytest
from osgeo import gdal
from pyproj import CRS, Transformer

from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.fusion.fuse_maps import MapRasters, fuse_rasters
from tcsatmvs.engine.fusion.las import check_points_path
from tcsatmvs.engine.fusion.settings import FusionSettings
from tcsatmvs.engine.geoid import geoid_of_crs, undulation
from tcsatmvs.engine.synthetic import make_scene
from tcsatmvs.engine.vertical import UndulationGrid, product_crs, to_2d
from tcsatmvs.engine.views import load_views

CRS_OUT = CRS.from_epsg(32650)
RES = 2.0


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("products") / "scene"
    make_scene(str(out), seed=7, size=(160, 160), terrain="mixed")
    meta = json.loads((out / "scene.json").read_text())
    views = load_views([str(out / v["file"]) for v in meta["view"]])
    return views, [str(out / v["height_map"]) for v in meta["view"]]


def _fuse(scene, folder, **kw):
    views, maps = scene
    datum = kw.pop("datum", "ellipsoid")
    fill = kw.pop("fill", 0)
    rasters = [MapRasters(v, m, image=v) for v, m in zip(views, maps)]
    fusion = FusionSettings(median_size=1, vertical_datum=datum, fill_holes_cells=fill)
    return fuse_rasters(rasters, str(folder / "dsm.tif"), RES, CRS_OUT, 0.0, str(folder / "work"), fusion,
                        side=64, **kw)


def _read(path):
    ds = gdal.Open(str(path))
    band = ds.GetRasterBand(1)
    a = band.ReadAsArray().astype(np.float64)
    nodata = band.GetNoDataValue()
    if nodata is not None:
        a[a == nodata] = np.nan
    return a, ds.GetGeoTransform(), CRS.from_wkt(ds.GetProjection()), band.GetUnitType()


def test_undulation_grid_is_projs_own(scene):
    """The interpolated grid against gdaltransform (PROJ's command line) at several points."""
    box = (200000.0, 3370000.0, 230000.0, 3400000.0)
    grid = UndulationGrid(box, CRS_OUT, "egm96")
    to_geo = Transformer.from_crs(CRS_OUT, "EPSG:4326", always_xy=True)
    rng = np.random.default_rng(3)
    xs, ys = rng.uniform(box[0], box[2], 6), rng.uniform(box[1], box[3], 6)
    for x, y in zip(xs, ys):
        lon, lat = to_geo.transform(x, y)
        out = subprocess.run(["gdaltransform", "-s_srs", "EPSG:4326+5773", "-t_srs", "EPSG:4979"],
                             input=f"{lon} {lat} 0\n", capture_output=True, text=True, check=True).stdout.split()
        assert float(grid(np.array([x]), np.array([y]))[0]) == pytest.approx(float(out[2]), abs=0.005)


def test_geoid_heights_are_the_ellipsoidal_less_n_in_a_compound_crs(scene, tmp_path):
    (tmp_path / "e").mkdir(), (tmp_path / "g").mkdir()
    ell = _fuse(scene, tmp_path / "e")
    geo = _fuse(scene, tmp_path / "g", datum="egm96")
    a, gt, crs_e, unit_e = _read(tmp_path / "e" / "dsm.tif")
    b, gt_b, crs_g, unit_g = _read(tmp_path / "g" / "dsm.tif")
    assert gt == gt_b and unit_e == unit_g == "metre"
    assert geoid_of_crs(crs_g) == "egm96" and crs_g.is_compound and geoid_of_crs(crs_e) == "ellipsoid"
    assert crs_g.sub_crs_list[0] == CRS_OUT and to_2d(crs_e) == CRS_OUT
    assert ell.points == geo.points and np.array_equal(np.isnan(a), np.isnan(b))
    rows, cols = np.nonzero(np.isfinite(a))
    x, y = gt[0] + (cols + 0.5) * gt[1], gt[3] + (rows + 0.5) * gt[5]
    lon, lat = Transformer.from_crs(CRS_OUT, "EPSG:4326", always_xy=True).transform(x, y)
    n = undulation(lon, lat, "egm96")
    assert -20 < n.mean() < -5  # Wuhan: EGM96 about 13 m below the ellipsoid
    np.testing.assert_allclose(b[rows, cols], a[rows, cols] - n, atol=0.01)
    with pytest.raises(PipelineError, match="holds EGM96 geoid heights but the vertical datum asked"):
        FusionSettings(crs="EPSG:32650+5773")
    assert FusionSettings(crs="EPSG:32650+5773", vertical_datum="egm96").vertical_datum == "egm96"
    assert geoid_of_crs(product_crs(CRS_OUT, "egm2008")) == "egm2008"


def test_laz_carries_colours_views_and_the_compound_crs(scene, tmp_path):
    import laspy

    views, _ = scene
    fused = _fuse(scene, tmp_path, datum="egm96", out_points=str(tmp_path / "p.laz"))
    las = laspy.read(str(tmp_path / "p.laz"))
    assert las.header.are_points_compressed and len(las.points) == fused.points
    assert geoid_of_crs(las.header.parse_crs()) == "egm96"
    view = np.asarray(las["view"])
    assert set(np.unique(view)) == {0, 1, 2} and np.array_equal(view, np.asarray(las.point_source_id))
    # the colours are the views' grey at the points' pixels (16-bit images: unscaled)
    red, green, blue = (np.asarray(las[c]) for c in ("red", "green", "blue"))
    assert np.array_equal(red, green) and np.array_equal(red, blue) and np.array_equal(red, las.intensity)
    assert red.max() > 1000
    # a point's colour is its pixel's: reproject the first view's points into it
    first = view == 0
    v = views[0]
    lon, lat = Transformer.from_crs(CRS_OUT, "EPSG:4326", always_xy=True).transform(
        np.asarray(las.x)[first], np.asarray(las.y)[first])
    h = np.asarray(las.z)[first] + undulation(lon, lat, "egm96")
    c, r = v.rpc.project(lon, lat, h)
    img = v.read()
    pix = img[np.rint(r).astype(int), np.rint(c).astype(int)]
    assert np.mean(pix == red[first]) > 0.99


def test_a_point_cloud_name_is_checked_before_any_work(tmp_path, monkeypatch):
    with pytest.raises(PipelineError, match=r"p\.xyz must end in \.las or \.laz"):
        check_points_path(str(tmp_path / "p.xyz"))
    import laspy

    monkeypatch.setattr(laspy.LazBackend, "detect_available", staticmethod(lambda: ()))
    with pytest.raises(PipelineError, match=r"lazrs backend: install it with .*pip install.* lazrs"):
        check_points_path(str(tmp_path / "p.laz"))
    check_points_path(str(tmp_path / "p.las"))


def test_quality_layers_count_the_points_and_mark_the_filled_cells(scene, tmp_path):
    import laspy

    (tmp_path / "a").mkdir(), (tmp_path / "b").mkdir()
    plain = _fuse(scene, tmp_path / "a", out_points=str(tmp_path / "a" / "p.las"),
                  out_quality=str(tmp_path / "a" / "q"))
    filled = _fuse(scene, tmp_path / "b", fill=3, out_quality=str(tmp_path / "b" / "q"))
    q = {k: _read(p) for k, p in plain.quality.items()}
    points, spread, views = q["points"][0], q["spread"][0], q["views"][0]
    assert q["spread"][3] == "metre" and q["points"][1] == _read(tmp_path / "a" / "dsm.tif")[1]
    assert points.sum() == plain.points
    # each cell's count, spread and views from the point cloud itself
    las = laspy.read(str(tmp_path / "a" / "p.las"))
    gt = q["points"][1]
    col = np.floor((np.asarray(las.x) - gt[0]) / gt[1]).astype(int)
    row = np.floor((np.asarray(las.y) - gt[3]) / gt[5]).astype(int)
    idx = row * points.shape[1] + col
    count = np.bincount(idx, minlength=points.size).reshape(points.shape)
    # the LAS holds x, y to 1 mm: a point within 1 mm of a cell's edge may cross it there
    same = count == points
    assert same.mean() > 0.995 and np.abs(count - points).max() <= 2
    z = np.asarray(las.z)
    mean = np.bincount(idx, weights=z, minlength=points.size) / np.maximum(count.ravel(), 1)
    var = np.bincount(idx, weights=(z - mean[idx]) ** 2, minlength=points.size) / np.maximum(count.ravel(), 1)
    want = np.where(count.ravel() >= 2, np.sqrt(var), np.nan).reshape(points.shape)
    np.testing.assert_allclose(spread[same], want[same], atol=2e-3)  # LAS heights at 1 mm
    bits = np.zeros(points.size, np.int64)
    np.bitwise_or.at(bits, idx, 1 << np.asarray(las["view"]).astype(np.int64))
    np.testing.assert_array_equal(views[same], bits.reshape(points.shape)[same])
    assert (bits == 7).mean() > 0.3  # most cells seen by all three views
    # filled: exactly the cells the fill gave a height that the plain DSM lacks
    a, b = _read(tmp_path / "a" / "dsm.tif")[0], _read(tmp_path / "b" / "dsm.tif")[0]
    mask = _read(filled.quality["filled"])[0]
    assert a.shape == b.shape
    np.testing.assert_array_equal(mask == 1, np.isfinite(b) & ~np.isfinite(a))
    assert 0 < filled.filled_cells == pytest.approx((mask == 1).mean())
    assert np.all(_read(plain.quality["filled"])[0] == 0)


def test_a_fusion_run_writes_its_summary_report_and_log(scene, tmp_path):
    """fuse_height_maps through the pipeline: the JSON summary and the HTML report (offline: no
    link out, pictures embedded) where asked, the log beside the report."""
    from tcsatmvs.engine.pipeline import Outputs, RunSettings, fuse_height_maps

    _, maps = scene
    out = Outputs(points=str(tmp_path / "p.laz"), quality=str(tmp_path / "q"), summary=str(tmp_path / "run.json"),
                  report=str(tmp_path / "run.html"))
    s = fuse_height_maps(maps, str(tmp_path / "dsm.tif"), fusion=FusionSettings(vertical_datum="egm96"), outputs=out,
                         run=RunSettings(command="qgis_process run tcsatmvs:fuseheightmaps -- ..."))
    doc = json.loads((tmp_path / "run.json").read_text())
    assert doc["vertical_datum"] == "egm96" and "EGM96" in doc["crs_name"] and doc["point_cloud"].endswith("p.laz")
    assert set(doc["quality"]) == {"points", "spread", "views", "filled"} and doc["peak_memory_mb"]["process"] > 50
    assert not (tmp_path / "dsm.json").exists()
    page = (tmp_path / "run.html").read_text()
    assert page.count("data:image/png;base64,") >= 3 and "http://" not in page and "https://" not in page
    assert "qgis_process run tcsatmvs:fuseheightmaps" in page and "EGM96" in page
    log = (tmp_path / "run.log").read_text()
    assert "consistency filter" in log and log.strip().endswith("done")
    assert s.dsm_filled_cells == 0.0


def test_the_fusions_median_needs_no_torch(scene, tmp_path, monkeypatch):
    """The 5 x 5 median of fine-GSD fusion runs on numpy: with torch unimportable the fusion runs."""
    import sys

    monkeypatch.setitem(sys.modules, "torch", None)
    views, maps = scene
    rasters = [MapRasters(v, m) for v, m in zip(views, maps)]
    fused = fuse_rasters(rasters, str(tmp_path / "dsm.tif"), RES, CRS_OUT, 0.0, str(tmp_path / "work"),
                         FusionSettings(median_size=5), side=64)
    assert fused.median == 5 and fused.valid_cells > 0.5


def test_typed_geoid_heights_are_made_ellipsoidal_and_a_geoid_dsm_is_read_as_such(scene, tmp_path):
    """HEIGHT_MIN/MAX, a control point's height and an orthoimage's constant height given in EGM96
    become ellipsoidal (N added); a DSM in EGM96 heights is sampled as ellipsoidal heights."""
    from tcsatmvs.engine.orientation.files import _control_points
    from tcsatmvs.engine.ortho.surface import Surface
    from tcsatmvs.engine.views import prepare_run

    views, maps = scene
    paths = [v.path for v in views]
    ring = np.concatenate([v.rpc.footprint(v.rpc.height_off, points_per_edge=4) for v in views])
    n = undulation(ring[:, 0], ring[:, 1], "egm96")
    ell = prepare_run(paths, heights=(100.0, 300.0)).heights
    geo = prepare_run(paths, heights=(100.0, 300.0), heights_datum="egm96").heights
    assert geo == pytest.approx((100.0 + n.min(), 300.0 + n.max())) and ell == (100.0, 300.0)
    lon, lat = float(ring[0, 0]), float(ring[0, 1])
    gcp = {"lon": lon, "lat": lat, "height": 150.0, "image": "view_0.tif", "col": 10.0, "row": 10.0}
    [p] = _control_points([gcp], views, [f"view_{i}.tif" for i in range(3)], "egm96")
    assert p.height == pytest.approx(150.0 + float(undulation(lon, lat, "egm96")), abs=1e-6)
    # a DSM of this plugin in EGM96 heights, read back by the orthorectification's surface
    (tmp_path / "e").mkdir(), (tmp_path / "g").mkdir()
    _fuse(scene, tmp_path / "e")
    _fuse(scene, tmp_path / "g", datum="egm96")
    a, b = Surface(str(tmp_path / "e" / "dsm.tif")), Surface(str(tmp_path / "g" / "dsm.tif"))
    assert b.datum == "egm96" and a.datum == "ellipsoid" and b.crs == CRS_OUT
    x0, dx, _, y0, _, dy = a.geotransform
    xs = x0 + dx * np.linspace(20, a.width - 20, 50)
    ys = y0 + dy * np.linspace(20, a.height - 20, 50)
    sa, sb = a.sample(xs, ys), b.sample(xs, ys)
    ok = np.isfinite(sa) & np.isfinite(sb)
    assert ok.sum() > 20 and np.abs(sa[ok] - sb[ok]).max() < 0.02


def test_an_orthoimages_constant_geoid_height_is_made_ellipsoidal(scene, tmp_path):
    from tcsatmvs.engine.ortho import OrthoSettings, orthorectify

    views, _ = scene
    v = views[1]
    lon, lat = v.rpc.localize((v.width - 1) / 2, (v.height - 1) / 2, 150.0)
    n = float(undulation(lon, lat, "egm96"))
    orthorectify(v.path, str(tmp_path / "geo.tif"), settings=OrthoSettings(height=150.0, height_datum="egm96"))
    orthorectify(v.path, str(tmp_path / "ell.tif"), settings=OrthoSettings(height=150.0 + n))
    a, b = (gdal.Open(str(tmp_path / f)) for f in ("geo.tif", "ell.tif"))
    assert a.GetGeoTransform() == pytest.approx(b.GetGeoTransform())
    np.testing.assert_allclose(a.ReadAsArray().astype(float), b.ReadAsArray().astype(float), atol=1.0)
