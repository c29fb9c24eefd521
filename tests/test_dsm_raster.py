"""Rasterization tile by tile of the DSM: the whole grid's cells, every point once, holes filled
as on the whole DSM."""
import json

import numpy as np
import pytest
from pyproj import CRS, Transformer

from tcsatmvs.engine.fusion import DSMGrid, Rasterizer, fill_holes, iter_points, rasterize
from tcsatmvs.engine.fusion.dsm_raster import rasterize_tiles, tile_window, write_dsm
from tcsatmvs.engine.geotiff import read_window
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.synthetic import make_scene
from tcsatmvs.engine.views import load_views

CRS_OUT = CRS.from_epsg(32650)
#: the DSM cell (m); the scene's GSD is 2.1 m
RES = 2.0


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """The true height maps of a three-view scene as the fused rasters, with their views."""
    out = tmp_path_factory.mktemp("tiles") / "scene"
    make_scene(str(out), seed=7, size=(160, 160), terrain="hills")
    meta = json.loads((out / "scene.json").read_text())
    views = load_views([str(out / v["file"]) for v in meta["view"]])
    maps = [str(out / v["height_map"]) for v in meta["view"]]
    ranges = [(float(np.nanmin(a)), float(np.nanmax(a))) for a in (read_window(p, 0, 10**6) for p in maps)]
    return views, maps, ranges


def _all_points(views, maps):
    to_out = Transformer.from_crs("EPSG:4326", CRS_OUT, always_xy=True)
    parts = [p for v, m in zip(views, maps) for p in iter_points(read_window(m, 0, 10**6), v.rpc, to_out)]
    return [np.concatenate(a) for a in zip(*parts)]


@pytest.mark.parametrize("aggregation", ["gaussian", "max", "median", "mean"])
def test_tiles_give_the_cells_of_the_whole_grid(scene, tmp_path, aggregation):
    views, maps, ranges = scene
    x, y, z = _all_points(views, maps)
    grid = DSMGrid.covering(x, y, RES)
    whole, _ = rasterize(x, y, z, RES, aggregation, grid=grid)
    tiled = rasterize_tiles(views, maps, ranges, grid, CRS_OUT, aggregation, 24, str(tmp_path / "grid.tif"))
    assert grid.rows > 3 * 24 and grid.cols > 3 * 24          # many tiles, each with edges
    assert tiled.points == x.size
    np.testing.assert_allclose(read_window(tiled.path, 0, 10**6), whole, rtol=0, atol=1e-4)
    np.testing.assert_array_equal(np.isnan(read_window(tiled.path, 0, 10**6)), np.isnan(whole))


def test_the_dsm_is_the_window_with_values_its_holes_filled_as_on_the_whole(scene, tmp_path):
    from osgeo import gdal

    views, maps, ranges = scene
    x, y, z = _all_points(views, maps)
    pad = 20.0  # cells without points all around: the DSM is cropped to those with
    grid = DSMGrid.covering(np.r_[x.min() - pad, x.max() + pad], np.r_[y.min() - pad, y.max() + pad], RES)
    tiled = rasterize_tiles(views, maps, ranges, grid, CRS_OUT, "max", 24, str(tmp_path / "grid.tif"))
    dsm_grid, valid, _ = write_dsm(tiled, str(tmp_path / "dsm.tif"), CRS_OUT.to_wkt(), -9999.0, 24, fill_cells=3)
    r = Rasterizer(grid, "max")
    r.add(x, y, z)
    whole, crop = r.result(crop=True)
    assert (dsm_grid.x0, dsm_grid.y0, dsm_grid.rows, dsm_grid.cols) == (crop.x0, crop.y0, crop.rows, crop.cols)
    filled = fill_holes(whole, 3)
    out = gdal.Open(str(tmp_path / "dsm.tif"))
    got = out.ReadAsArray()
    assert out.GetRasterBand(1).GetOverviewCount() >= 1 or min(got.shape) < 128
    np.testing.assert_array_equal(got == -9999.0, np.isnan(filled))
    np.testing.assert_allclose(np.where(got == -9999.0, np.nan, got), filled, atol=1e-4)
    assert valid == pytest.approx(np.isfinite(filled).mean())


def test_a_tile_window_holds_every_pixel_whose_point_falls_in_the_tile(scene):
    views, maps, ranges = scene
    v, m = views[1], maps[1]
    to_out = Transformer.from_crs("EPSG:4326", CRS_OUT, always_xy=True)
    to_geo = Transformer.from_crs(CRS_OUT, "EPSG:4326", always_xy=True)
    h = read_window(m, 0, 10**6)
    rows, cols = np.nonzero(np.isfinite(h))
    lon, lat = v.rpc.localize(cols.astype(float), rows.astype(float), h[rows, cols].astype(float))
    px, py = to_out.transform(lon, lat)
    grid = DSMGrid.covering(np.asarray(px), np.asarray(py), 1.0)
    tile = DSMGrid(grid.x0 + 60, grid.y0 - 80, 1.0, 50, 60)
    inside = ((px >= tile.x0) & (px < tile.x0 + 60) & (py <= tile.y0) & (py > tile.y0 - 50))
    r0, r1, c0, c1 = tile_window(v.rpc, tile, to_geo, ranges[1], v.width, v.height)
    assert inside.sum() > 100
    assert rows[inside].min() >= r0 and rows[inside].max() < r1
    assert cols[inside].min() >= c0 and cols[inside].max() < c1
    assert (r1 - r0) * (c1 - c0) < 4 * inside.sum()         # a window, not the image


def test_a_view_of_another_place_gives_no_window(scene):
    views = scene[0]
    rpc: RPCModel = views[0].rpc
    to_geo = Transformer.from_crs(CRS_OUT, "EPSG:4326", always_xy=True)
    far = DSMGrid(100000.0, 1000000.0, 1.0, 10, 10)
    assert tile_window(rpc, far, to_geo, (0.0, 10.0), views[0].width, views[0].height) is None
