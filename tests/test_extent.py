"""An area of interest: each view read and matched in the window the extent reaches, the DSM on the extent."""
import json

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.extent import WINDOW_MARGIN_PX, Extent, extent_window
from tcsatmvs.engine.pipeline import MatcherSettings, OrientationSettings, reconstruct_dsm
from tcsatmvs.engine.views import load_views


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    """(views, folder, the whole run's DSM, its summary) of a synthetic tri-view scene."""
    from tcsatmvs.engine.synthetic import make_scene

    out = tmp_path_factory.mktemp("extent")
    meta = make_scene(str(out / "s"), seed=47, size=(192, 192), terrain="hills")
    views = [str(out / "s" / v["file"]) for v in meta["view"]]
    summary = reconstruct_dsm(views, str(out / "whole.tif"), MatcherSettings("gccc", device="cpu"),
                              orientation=OrientationSettings(adjust="none"))
    return views, out, str(out / "whole.tif"), summary


def _bounds(path):
    ds = gdal.Open(path)
    x0, dx, _, y1, _, dy = ds.GetGeoTransform()
    return x0, y1 + ds.RasterYSize * dy, x0 + ds.RasterXSize * dx, y1


def _heights(path):
    a = gdal.Open(path).ReadAsArray().astype(np.float64)
    return np.where(a == -9999, np.nan, a)


def test_a_window_reads_the_files_pixels_and_its_rpc_moves_by_the_offset(whole):
    views = whole[0]
    view = load_views(views[:2])[0]
    win = view.window(30, 40, 50, 60)
    full = gdal.Open(views[0]).ReadAsArray().astype(np.float32)
    np.testing.assert_array_equal(win.read(), full[40:100, 30:80])
    np.testing.assert_array_equal(win.read(5, 6, 7, 8), full[46:54, 35:42])
    lon, lat = view.rpc.localize(55.0, 70.0, view.rpc.height_off)
    c, r = win.rpc.project(lon, lat, view.rpc.height_off)
    assert (float(c), float(r)) == pytest.approx((25.0, 30.0), abs=1e-6)
    assert (win.window(1, 2, 3, 4).col0, win.window(1, 2, 3, 4).row0) == (31, 42)


def test_the_dsm_covers_the_extent_and_agrees_with_the_whole_run(whole):
    views, out, whole_dsm, summary = whole
    x0, y0, x1, y1 = _bounds(whole_dsm)
    e = Extent(x0 + 0.35 * (x1 - x0), y0 + 0.4 * (y1 - y0), x0 + 0.6 * (x1 - x0), y0 + 0.65 * (y1 - y0), summary.crs)
    reconstruct_dsm(views, str(out / "part.tif"), MatcherSettings("gccc", device="cpu"),
                           orientation=OrientationSettings(adjust="none", extent=e))
    res = summary.resolution_m
    b = _bounds(str(out / "part.tif"))
    for got, want in zip(b, (e.xmin, e.ymin, e.xmax, e.ymax)):
        assert abs(got - want) < res + 1e-6      # the extent, to a cell
    assert b[0] <= e.xmin and b[1] <= e.ymin and b[2] >= e.xmax and b[3] >= e.ymax
    doc = json.loads((out / "part.json").read_text())
    assert doc["extent"]["crs"] == summary.crs
    for rec in doc["views"]:                     # each view ran in a window smaller than the file
        c0, r0, w, h = rec["window"]
        assert w * h < 0.6 * 192 * 192 and rec["size"] == [w, h]
    a = _heights(str(out / "part.tif"))
    gt, wt = gdal.Open(str(out / "part.tif")).GetGeoTransform(), gdal.Open(whole_dsm).GetGeoTransform()
    c, r = round((gt[0] - wt[0]) / res), round((wt[3] - gt[3]) / res)
    ref = _heights(whole_dsm)[r:r + a.shape[0], c:c + a.shape[1]]
    assert np.isfinite(a).mean() > 0.95
    gsd = summary.reference_gsd_m
    assert np.nanmedian(np.abs(a - ref)) < 0.1 * gsd   # the same heights, up to the tiles' layout
    assert np.nanpercentile(np.abs(a - ref), 95) < 0.5 * gsd


def test_an_extent_outside_every_view_is_named_with_its_distance(whole):
    views, out, _, summary = whole
    x0, y0, x1, y1 = _bounds(whole[2])
    far = Extent(x1 + 5000, y0, x1 + 5400, y0 + 400, summary.crs)
    with pytest.raises(PipelineError, match=r"lies outside every view: [45]\.\d\d km from the nearest, .*view_\d\.tif"):
        reconstruct_dsm(views, str(out / "far.tif"), MatcherSettings("gccc", device="cpu"),
                        orientation=OrientationSettings(adjust="none", extent=far))
    assert not (out / "far.tif").exists() and not (out / "far.json").exists()
    with pytest.raises(PipelineError, match=r"is empty: xmin must be below xmax"):
        Extent(10, 0, 5, 1)
    with pytest.raises(PipelineError, match=r"CRS 'EPSG:9999999' is unknown to PROJ"):
        Extent(0, 0, 1, 1, "EPSG:9999999")


def test_the_window_spans_the_parallax_of_the_height_range(whole):
    grown = []
    for view in load_views(whole[0]):
        lon, lat = view.rpc.localize(96.0, 96.0, view.rpc.height_off)
        e = Extent(float(lon) - 1e-4, float(lat) - 1e-4, float(lon) + 1e-4, float(lat) + 1e-4)
        h = view.rpc.height_off
        narrow, wide = extent_window(view, e, (h - 1, h + 1)), extent_window(view, e, (h - 300, h + 300))
        assert narrow[2] >= 2 * WINDOW_MARGIN_PX and narrow[0] > 0
        grown.append(wide[2] * wide[3] - narrow[2] * narrow[3])
    assert max(grown) > 20 * 77 and min(grown) >= 0   # the oblique views' windows take the parallax
