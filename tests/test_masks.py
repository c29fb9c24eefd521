"""Masks and nodata: a view's masked or nodata pixels get no height and are never matched as a source;
every other height is unchanged."""
import json

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.pipeline import MatcherSettings, OrientationSettings, estimate_height_maps


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """(views nadir first, the folder) of a small synthetic tri-view scene."""
    from tcsatmvs.engine.synthetic import make_scene

    out = tmp_path_factory.mktemp("masks")
    meta = make_scene(str(out / "s"), seed=47, size=(128, 128), terrain="hills")
    views = [str(out / "s" / v["file"]) for v in meta["view"]]
    k = meta["nadir_view"]
    return [views[k]] + [v for i, v in enumerate(views) if i != k], out


def _heights(folder, view):
    from pathlib import Path

    a = gdal.Open(str(Path(folder) / (Path(view).stem + "_height.tif"))).ReadAsArray().astype(np.float64)
    return np.where(a == -9999, np.nan, a)


def _run(views, folder, **orientation):
    estimate_height_maps(views, str(folder), MatcherSettings("gccc", device="cpu"),
                         OrientationSettings(adjust="none", **orientation))
    return json.loads((folder / "heightmaps.json").read_text())


def test_a_planted_cloud_gives_no_heights_and_the_rest_is_unchanged(scene):
    views, out = scene
    ref = gdal.Open(views[0])
    cloud = np.zeros((ref.RasterYSize, ref.RasterXSize), np.uint8)
    cloud[40:80, 40:90] = 1
    mask = out / "cloud.tif"
    ds = gdal.GetDriverByName("GTiff").Create(str(mask), cloud.shape[1], cloud.shape[0], 1, gdal.GDT_Byte)
    ds.GetRasterBand(1).WriteArray(cloud)
    ds = None
    plain = _run(views, out / "plain")
    masked = _run(views, out / "masked", masks=[str(mask), None, None])
    assert [v.get("mask") for v in masked["views"]] == [str(mask), None, None]
    a, b = _heights(out / "plain", views[0]), _heights(out / "masked", views[0])
    assert np.isfinite(a[cloud == 1]).mean() > 0.9 and not np.isfinite(b[cloud == 1]).any()
    np.testing.assert_array_equal(b[cloud == 0], a[cloud == 0])
    for v in views[1:]:  # the other views' heights: changed only where they see the cloud (12 % of the ground)
        c, d = _heights(out / "masked", v), _heights(out / "plain", v)
        same = (np.abs(c - d) < 0.05) | (np.isnan(c) & np.isnan(d))   # the rest to float rounding
        assert 0.6 < same.mean() < 1.0   # (with the correlation window and the SGM paths around it)
    assert plain["views"][0].get("mask") is None


def test_nodata_pixels_get_no_height(scene):
    views, out = scene
    src = gdal.Open(views[0])
    copy = str(out / "nodata_view.tif")
    ds = gdal.GetDriverByName("GTiff").CreateCopy(copy, src)
    band = ds.GetRasterBand(1)
    pixels = band.ReadAsArray()
    pixels[:, :30] = 0  # a black border, declared nodata
    band.WriteArray(pixels)
    band.SetNoDataValue(0)
    ds = None
    _run([copy] + views[1:], out / "nodata")
    h = _heights(out / "nodata", copy)
    assert not np.isfinite(h[:, :30]).any() and np.isfinite(h[:, 45:]).mean() > 0.9


def test_a_mask_of_another_size_or_count_is_named(scene):
    views, out = scene
    small = out / "small.tif"
    gdal.GetDriverByName("GTiff").Create(str(small), 10, 10, 1, gdal.GDT_Byte)
    with pytest.raises(PipelineError, match=r"small\.tif: the mask of .*view_\d\.tif is 10 × 10 pixels, the view 128"):
        _run(views, out / "bad1", masks=[None, str(small), None])
    with pytest.raises(PipelineError, match=r"1 mask\(s\) for 3 views"):
        _run(views, out / "bad2", masks=[str(small)])
    assert not (out / "bad1" / "heightmaps.json").exists()


def test_tie_points_avoid_masked_pixels(real_images, tmp_path):
    """The real pair, its first view's left half masked and its second's bottom quarter nodata: no
    tie point observation lands there, in either view; the rest still orient the pair."""
    import dataclasses

    from tcsatmvs.engine.orientation.tiepoints import find_tie_points
    from tcsatmvs.engine.views import load_views

    a, b = (str(p) for p in real_images[:2])
    views = load_views([a, b])
    w, h = views[0].width, views[0].height
    mask = np.zeros((h, w), np.uint8)
    mask[:, : w // 2] = 1
    path = tmp_path / "left.tif"
    ds = gdal.GetDriverByName("GTiff").Create(str(path), w, h, 1, gdal.GDT_Byte)
    ds.GetRasterBand(1).WriteArray(mask)
    ds = None
    copy = str(tmp_path / "b_nodata.tif")
    ds = gdal.GetDriverByName("GTiff").CreateCopy(copy, gdal.Open(b))
    band = ds.GetRasterBand(1)
    pixels = band.ReadAsArray()
    cut = 3 * views[1].height // 4
    pixels[cut:] = 0
    band.WriteArray(pixels)
    band.SetNoDataValue(0)
    ds = None
    plain = find_tie_points(views, (2200.0, 2450.0))
    v0 = dataclasses.replace(views[0], mask=str(path))
    v1 = load_views([copy, a])[0]
    tp = find_tie_points([v0, v1], (2200.0, 2450.0))
    first, second = tp.view == 0, tp.view == 1
    assert first.sum() >= 8 and np.all(tp.col[first] >= w // 2)
    assert np.all(tp.row[second] < cut + 0.5)
    assert np.any(plain.col[plain.view == 0] < w // 2) and np.any(plain.row[plain.view == 1] >= cut)  # not the scene


def test_a_cloud_in_a_source_view_is_not_matched_where_it_is_masked(scene):
    """A bright cloud planted over a third of a source view corrupts the reference's heights
    where the reference sees it through that view; masked, those heights come from the other
    source and stay the clear sky's."""
    views, out = scene
    if not (out / "plain" / "heightmaps.json").exists():
        _run(views, out / "plain")
    src = gdal.Open(views[1])
    clouded = str(out / "clouded_view.tif")
    ds = gdal.GetDriverByName("GTiff").CreateCopy(clouded, src)
    band = ds.GetRasterBand(1)
    pixels = band.ReadAsArray().astype(np.float64)
    rng = np.random.default_rng(3)
    cloud = np.zeros(pixels.shape, np.uint8)
    cloud[:, 40:100] = 1
    pixels[cloud == 1] = pixels.max() * 1.5 + rng.normal(0, 0.02 * pixels.std(), (cloud == 1).sum())
    band.WriteArray(pixels.astype(np.float32) if pixels.dtype.kind == "f" else pixels)
    ds = None
    mask = str(out / "clouded_mask.tif")
    m = gdal.GetDriverByName("GTiff").Create(mask, cloud.shape[1], cloud.shape[0], 1, gdal.GDT_Byte)
    m.GetRasterBand(1).WriteArray(cloud)
    m = None
    with_cloud = [views[0], clouded, views[2]]
    _run(with_cloud, out / "cloud_unmasked")
    _run(with_cloud, out / "cloud_masked", masks=[None, mask, None])
    clear = _heights(out / "plain", views[0])
    err = {k: np.abs(_heights(out / k, views[0]) - clear) for k in ("cloud_unmasked", "cloud_masked")}
    bad = {k: float(np.mean(~(e < 2.0))) for k, e in err.items()}   # off by 2 m or more, or no height
    assert bad["cloud_unmasked"] > 0.05 and bad["cloud_masked"] < 0.5 * bad["cloud_unmasked"], bad
