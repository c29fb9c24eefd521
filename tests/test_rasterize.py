"""Rasterization: a known point lands in the right cell; aggregation; nodata; ground truth."""
import json

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.fusion import DSMGrid, heightmap_to_points, rasterize
from tcsatmvs.engine.rpc import RPCModel


def test_known_point_in_the_right_cell():
    grid = DSMGrid(x0=1000.0, y0=2000.0, resolution=5.0, rows=4, cols=6)
    dsm, g = rasterize([1012.4], [1986.0], [42.0], 5.0, grid=grid)
    # x 1012.4 → column 2 (1010-1015); y 1986 → row 2 (1990-1985)
    assert dsm[2, 2] == 42.0 and np.isnan(np.delete(dsm.ravel(), 2 * 6 + 2)).all()
    assert g.geotransform() == (1000.0, 5.0, 0.0, 2000.0, 0.0, -5.0)


@pytest.mark.parametrize("agg,expected", [("max", 9.0), ("mean", 5.0), ("median", 4.5)])
def test_aggregations(agg, expected):
    z = [1.0, 4.0, 5.0, 9.0, 6.0, 5.0][:4]
    dsm, _ = rasterize([0.5, 1.5, 2.5, 3.5], [-0.5, -1.5, -2.5, -3.5], z, 5.0, agg,
                       grid=DSMGrid(0.0, 0.0, 5.0, 1, 1))
    assert dsm[0, 0] == pytest.approx({"max": 9.0, "mean": 4.75, "median": 4.5}[agg])


def test_covering_grid_and_errors():
    dsm, g = rasterize([3.0, 27.0], [-1.0, -14.0], [1.0, 2.0], 5.0)
    assert (g.x0, g.y0, g.rows, g.cols) == (0.0, 0.0, 3, 6)
    assert dsm[0, 0] == 1.0 and dsm[2, 5] == 2.0 and np.isnan(dsm).sum() == 16
    with pytest.raises(PipelineError, match="aggregation must be one of"):
        rasterize([0.0], [0.0], [0.0], 5.0, "sum")
    with pytest.raises(PipelineError, match="no valid point"):
        rasterize([np.nan], [0.0], [0.0], 5.0)


def test_ground_truth_height_maps_rasterize_onto_the_dsm(tmp_path):
    from tcsatmvs.engine.synthetic import make_scene

    make_scene(str(tmp_path / "s"), seed=4, size=(160, 160), terrain="hills")
    meta = json.loads((tmp_path / "s" / "scene.json").read_text())
    epsg = int(meta["crs"].split(":")[1])
    h = gdal.Open(str(tmp_path / "s" / "height_1.tif")).ReadAsArray().astype(np.float64)
    h[h == -9999] = np.nan
    h[gdal.Open(str(tmp_path / "s" / "mask_1.tif")).ReadAsArray() != 2] = np.nan  # smooth surfaces
    rpc = RPCModel.from_file(str(tmp_path / "s" / "view_1.tif"))
    x, y, z = heightmap_to_points(h, rpc, epsg)
    ds = gdal.Open(str(tmp_path / "s" / "dsm.tif"))
    gt = ds.GetGeoTransform()
    truth = ds.ReadAsArray()
    from scipy import ndimage

    fc, fr = (x - gt[0]) / gt[1] - 0.5, (y - gt[3]) / gt[5] - 0.5
    # each point lies on the true surface (bilinear DSM there), on open ground
    cls = gdal.Open(str(tmp_path / "s" / "classes.tif")).ReadAsArray()[fr.round().astype(int),
                                                                      fc.round().astype(int)]
    err = np.abs(ndimage.map_coordinates(truth, [fr, fc], order=1) - z)[cls == 1]
    assert np.median(err) < 0.05 and np.quantile(err, 0.95) < 0.5
    # and the points rasterized at 5 m give a DSM close to the truth at the cell centres
    dsm, grid = rasterize(x, y, z, 5.0, "median")
    rr, cc = np.nonzero(np.isfinite(dsm))
    ex, ny = grid.x0 + (cc + 0.5) * 5.0, grid.y0 - (rr + 0.5) * 5.0
    t = ndimage.map_coordinates(truth, [(ny - gt[3]) / gt[5] - 0.5, (ex - gt[0]) / gt[1] - 0.5], order=1)
    assert np.median(np.abs(dsm[rr, cc] - t)) < 1.0


@pytest.mark.parametrize("agg", ["max", "mean", "median"])
def test_incremental_rasterizer_equals_one_shot(agg):
    from tcsatmvs.engine.fusion import Rasterizer

    rng = np.random.default_rng(5)
    x, y, z = rng.uniform(100, 400, 5000), rng.uniform(-300, -50, 5000), rng.normal(50, 10, 5000)
    one, g1 = rasterize(x, y, z, 5.0, agg)
    big = DSMGrid.covering(np.array([0.0, 500.0]), np.array([-400.0, 0.0]), 5.0)
    r = Rasterizer(big, agg)
    for k in range(0, 5000, 700):
        r.add(x[k:k + 700], y[k:k + 700], z[k:k + 700])
    two, g2 = r.result()
    assert (g1.x0, g1.y0, g1.rows, g1.cols) == (g2.x0, g2.y0, g2.rows, g2.cols)
    np.testing.assert_allclose(two, one, rtol=1e-6, equal_nan=True)


def test_gaussian_incremental_equals_one_shot_on_the_same_grid():
    from tcsatmvs.engine.fusion import Rasterizer

    rng = np.random.default_rng(6)
    x, y, z = rng.uniform(100, 400, 5000), rng.uniform(-300, -50, 5000), rng.normal(50, 10, 5000)
    big = DSMGrid.covering(np.array([0.0, 500.0]), np.array([-400.0, 0.0]), 5.0)
    one, _ = rasterize(x, y, z, 5.0, "gaussian", grid=big)
    r = Rasterizer(big, "gaussian")
    for k in range(0, 5000, 700):
        r.add(x[k:k + 700], y[k:k + 700], z[k:k + 700])
    two, _ = r.result(crop=False)
    np.testing.assert_allclose(two, one, rtol=1e-6, equal_nan=True)


def test_gaussian_weights_a_point_by_its_distance_to_each_cell_centre():
    grid = DSMGrid(x0=0.0, y0=0.0, resolution=1.0, rows=5, cols=5)
    # a point at the centre of cell (2, 2) and one a quarter cell east of cell (2, 3)'s centre
    dsm, _ = rasterize([2.5, 3.75], [-2.5, -2.5], [10.0, 20.0], 1.0, "gaussian", grid=grid)
    w = lambda d: np.exp(-d * d / (2 * 0.25))  # noqa: E731 (σ = half a cell)
    assert dsm[2, 2] == pytest.approx(10.0)       # the second point is 1.25 cells away
    assert dsm[2, 3] == pytest.approx((10 * w(1) + 20 * w(0.25)) / (w(1) + w(0.25)))
    assert dsm[2, 4] == pytest.approx(20.0)       # only the second point is within a cell
    assert dsm[1, 2] == pytest.approx(10.0) and np.isnan(dsm[0, 0]) and np.isnan(dsm[1, 4])


def test_gaussian_is_unbiased_on_a_slope_where_the_maximum_is_not():
    """On a plane of slope 1 sampled densely, the cell maximum lies about s · res / 2 above the
    surface at the cell centre; the Gaussian mean lies on it."""
    rng = np.random.default_rng(7)
    x, y = rng.uniform(0, 100, 200_000), rng.uniform(-100, 0, 200_000)
    z = 3.0 + 1.0 * x
    grid = DSMGrid(0.0, 0.0, 2.0, 50, 50)
    centre_x = grid.x0 + (np.arange(50) + 0.5) * 2.0
    truth = 3.0 + centre_x[None, :].repeat(50, 0)
    inner = np.s_[2:-2, 2:-2]
    top, _ = rasterize(x, y, z, 2.0, "max", grid=grid)
    gauss, _ = rasterize(x, y, z, 2.0, "gaussian", grid=grid)
    assert np.median((top - truth)[inner]) > 0.9               # about s · res / 2 = 1 m
    assert abs(np.median((gauss - truth)[inner])) < 0.02
    assert np.quantile(np.abs(gauss - truth)[inner], 0.95) < 0.15   # the points fall at random


def test_fill_holes_only_on_request():
    from tcsatmvs.engine.fusion import fill_holes

    dsm = np.full((20, 20), 10.0, np.float32)
    dsm[8:11, 8:11] = np.nan
    dsm[:, :2] = np.nan
    filled = fill_holes(dsm, max_distance=3)
    assert np.isfinite(filled[8:11, 8:11]).all() and np.allclose(filled[8:11, 8:11], 10.0)
    assert np.isnan(dsm[9, 9])  # the input is not modified


def test_nan_median_filter_removes_spikes_keeps_steps_and_holes():
    from tcsatmvs.engine.fusion.median import nan_median_filter

    a = np.zeros((40, 50), np.float32)
    a[:, 25:] = 10.0                      # a wall: must stay sharp
    a[10, 10] = 50.0                      # a spike: must go
    a[30, 5] = np.nan                     # a hole: stays a hole
    b = nan_median_filter(a, 3, rows_per_chunk=7)
    assert b[10, 10] == 0.0 and np.isnan(b[30, 5])
    np.testing.assert_array_equal(b[:, 24], 0.0)
    np.testing.assert_array_equal(b[:, 25], 10.0)
    # brute force on random data with holes (lower middle value for even counts)
    rng = np.random.default_rng(1)
    c = rng.normal(size=(30, 31)).astype(np.float32)
    c[rng.random(c.shape) < 0.2] = np.nan
    d = nan_median_filter(c, 5, rows_per_chunk=4)
    p = np.pad(c, 2, constant_values=np.nan)
    for i in range(30):
        for j in range(31):
            v = np.sort(p[i:i + 5, j:j + 5][np.isfinite(p[i:i + 5, j:j + 5])])
            if np.isfinite(c[i, j]) and v.size >= 13:
                assert d[i, j] == v[(v.size - 1) // 2]
            else:
                assert np.isnan(d[i, j])
    with pytest.raises(ValueError, match="odd"):
        nan_median_filter(c, 4)


def test_atomic_output_gets_the_usual_permissions(tmp_path):
    import os

    from tcsatmvs.engine.atomic import atomic_write_text

    atomic_write_text(str(tmp_path / "a.txt"), "x")
    umask = os.umask(0)
    os.umask(umask)
    assert (os.stat(tmp_path / "a.txt").st_mode & 0o777) == (0o666 & ~umask)
