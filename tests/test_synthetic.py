"""Synthetic scenes: the ground truth must be right, or every figure built on it is worthless."""
import json
import os

import numpy as np
import pytest
from osgeo import gdal
from pyproj import Transformer
from scipy import ndimage

from tcsatmvs.engine.errors import SceneError
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.synthetic import make_scene
from tcsatmvs.engine.synthetic.scene import MASK_NONE, MASK_SMOOTH, view_angles


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("scenes") / "mixed"
    make_scene(str(out), seed=11, size=(256, 256), terrain="mixed")
    return out


@pytest.fixture(scope="module")
def urban(tmp_path_factory):
    out = tmp_path_factory.mktemp("scenes") / "urban"
    make_scene(str(out), seed=12, size=(256, 256), terrain="urban")
    return out


def read(path):
    return gdal.Open(str(path)).ReadAsArray()


def load(scene):
    meta = json.loads((scene / "scene.json").read_text())
    ds = gdal.Open(str(scene / "dsm.tif"))
    return meta, ds.ReadAsArray().astype(np.float64), ds.GetGeoTransform()


def test_outputs_and_metadata(scene):
    meta, dsm, gt = load(scene)
    names = sorted(os.listdir(scene))
    assert names == sorted(["scene.json", "preview.png", "dsm.tif", "classes.tif", "coverage.tif"] +
                           [f"{k}_{i}.tif" for k in ("view", "height", "mask", "visibility")
                            for i in range(3)])
    assert meta["views"] == 3 and meta["nadir_view"] == 1 and meta["terrain"] == "mixed"
    assert [v["pitch_deg"] for v in meta["view"]] == [22.0, 0.0, -22.0]
    # on a sphere: the ±22° views are seen from satellites a central angle γ either side
    rs, r = 6371e3 + 500e3, 6371e3 + 300.0
    gamma = np.arcsin(rs / r * np.sin(np.radians(22))) - np.radians(22)
    assert meta["base_to_height"]["0-2"] == pytest.approx(2 * rs * np.sin(gamma) / 500e3, rel=0.01)
    for v in meta["view"]:
        assert v["rpc_fit_px"]["max"] < 0.01
        img = gdal.Open(str(scene / v["file"]))
        assert img.GetRasterBand(1).DataType == gdal.GDT_UInt16
        assert img.GetMetadata("RPC") and img.GetGeoTransform(can_return_null=True) is None
    ds = gdal.Open(str(scene / "dsm.tif"))
    assert ds.GetRasterBand(1).DataType == gdal.GDT_Float32
    assert ds.GetRasterBand(1).GetNoDataValue() == -9999.0
    assert "UTM zone 50N" in ds.GetProjection()
    assert gt[1] == pytest.approx(1.05)
    cov = read(scene / "coverage.tif")
    assert cov.max() == 3 and 0.3 < (cov == 3).mean() < 1.0  # the world extends beyond the overlap


def test_determinism_same_seed_same_bytes(tmp_path):
    for k in (1, 2):
        make_scene(str(tmp_path / f"s{k}"), seed=5, size=(96, 96), terrain="urban")
    make_scene(str(tmp_path / "other"), seed=6, size=(96, 96), terrain="urban")
    for name in os.listdir(tmp_path / "s1"):
        assert (tmp_path / "s1" / name).read_bytes() == (tmp_path / "s2" / name).read_bytes(), name
    assert (tmp_path / "s1" / "dsm.tif").read_bytes() != (tmp_path / "other" / "dsm.tif").read_bytes()


def test_ground_truth_heights_agree_with_the_dsm(scene):
    """Localize pixels with their ground-truth height through the fitted RPC; sample dsm.tif."""
    meta, dsm, gt = load(scene)
    to_utm = Transformer.from_crs("EPSG:4326", meta["crs"], always_xy=True)
    for v in meta["view"]:
        rpc = RPCModel.from_file(str(scene / v["file"]))
        h = read(scene / v["height_map"]).astype(np.float64)
        mask = read(scene / v["mask"])
        rows, cols = np.nonzero(mask == MASK_SMOOTH)
        k = np.random.default_rng(0).choice(rows.size, 3000, replace=False)
        rows, cols = rows[k], cols[k]
        lon, lat = rpc.localize(cols.astype(float), rows.astype(float), h[rows, cols])
        e, n = to_utm.transform(lon, lat)
        r = (n - gt[3]) / gt[5] - 0.5
        c = (e - gt[0]) / gt[1] - 0.5
        z = ndimage.map_coordinates(dsm, [r, c], order=1)
        err = np.abs(z - h[rows, cols])
        assert np.median(err) < 0.05
        assert np.quantile(err, 0.95) < 0.5, v["file"]


def ncc(a, b):
    a = a - a.mean(axis=-1, keepdims=True)
    b = b - b.mean(axis=-1, keepdims=True)
    return (a * b).sum(-1) / np.sqrt((a * a).sum(-1) * (b * b).sum(-1) + 1e-12)


def test_images_encode_the_geometry(scene):
    """A plane sweep of nadir patches against the other views peaks at the true height."""
    meta, _, _ = load(scene)
    rpcs = [RPCModel.from_file(str(scene / v["file"])) for v in meta["view"]]
    imgs = [read(scene / v["file"]).astype(np.float64) for v in meta["view"]]
    h = read(scene / "height_1.tif").astype(np.float64)
    mask = read(scene / "mask_1.tif")
    vis = read(scene / "visibility_1.tif")
    rng = np.random.default_rng(1)
    rows, cols = np.nonzero((mask == MASK_SMOOTH) & (vis == 2))
    inner = (rows > 12) & (rows < 243) & (cols > 12) & (cols < 243)
    rows, cols = rows[inner], cols[inner]
    k = rng.choice(rows.size, 800, replace=False)
    rows, cols = rows[k], cols[k]
    dr, dc = np.meshgrid(np.arange(-5, 6), np.arange(-5, 6), indexing="ij")  # 11 x 11 patches
    pr = (rows[:, None] + dr.ravel()[None]).astype(float)
    pc = (cols[:, None] + dc.ravel()[None]).astype(float)
    ref = imgs[1][pr.astype(int), pc.astype(int)]
    # the test is of geometry, not of a matcher: every patch pixel is placed at its own
    # ground-truth height (plus the offset), on patches with texture (water and bare roofs
    # are deliberately nearly uniform: the paper's weak-texture case)
    hp = h[pr.astype(int), pc.astype(int)]
    valid = hp.min(axis=1) > -9999
    keep = valid & (ref.std(axis=1) >= np.median(ref.std(axis=1)[valid]))
    pr, pc, ref, hp = pr[keep], pc[keep], ref[keep], hp[keep]
    assert keep.sum() > 200
    offsets = np.arange(-10.0, 10.01, 0.5)
    for j in (0, 2):
        scores = []
        for offset in offsets:
            hh = hp + offset
            lon, lat = rpcs[1].localize(pc, pr, hh)
            c, r = rpcs[j].project(lon, lat, hh)
            other = ndimage.map_coordinates(imgs[j], [r.ravel(), c.ravel()], order=1).reshape(r.shape)
            scores.append(ncc(ref, other))
        scores = np.array(scores)  # (offsets, points)
        best = offsets[np.argmax(scores, axis=0)]
        assert np.median(scores[offsets == 0.0]) > 0.8        # the true height matches
        # the mean score peaks there (0.5 m is a tenth of a pixel of parallax)
        assert abs(offsets[np.argmax(scores.mean(axis=1))]) <= 0.5
        assert abs(np.median(best)) <= 0.5                    # without bias
        # one pixel of parallax is about 4.8 m here: most peaks lie within it
        assert np.mean(np.abs(best) <= 5.0) > 0.85
        # heights a few metres wrong match worse, and 10 m (2 px) wrong clearly worse
        mean = dict(zip(offsets, scores.mean(axis=1)))
        assert max(mean[-5.0], mean[5.0]) < mean[0.0] - 0.05
        assert max(mean[-10.0], mean[10.0]) < mean[0.0] - 0.2


def test_occluded_pixels_are_marked_and_not_used(urban):
    meta, dsm, gt = load(urban)
    rpcs = [RPCModel.from_file(str(urban / v["file"])) for v in meta["view"]]
    to_utm = Transformer.from_crs("EPSG:4326", meta["crs"], always_xy=True)
    h1 = read(urban / "height_1.tif")
    vis = read(urban / "visibility_1.tif")
    mask = read(urban / "mask_1.tif")
    occluded = vis == 0
    assert 0 < occluded.mean() < 0.2  # a city hides some ground from the oblique views
    assert np.all(h1[occluded] == -9999.0) and np.all(mask[occluded] == MASK_NONE)
    # independent check: cast the nadir ray by brute force, find the point it sees,
    # and confirm an obstacle stands in front of it in both oblique views
    rows, cols = np.nonzero(occluded & ~np.isin(np.arange(256), [0, 255])[None, :])
    pick = np.random.default_rng(2).choice(rows.size, min(60, rows.size), replace=False)
    heights = np.linspace(meta["height_range_m"][1] + 1, meta["height_range_m"][0] - 1, 4000)
    confirmed = 0
    for r, c in zip(rows[pick], cols[pick]):
        lon, lat = rpcs[1].localize(np.full_like(heights, c, dtype=float),
                                    np.full_like(heights, r, dtype=float), heights)
        e, n = to_utm.transform(lon, lat)
        z = ndimage.map_coordinates(dsm, [(n - gt[3]) / gt[5] - 0.5, (e - gt[0]) / gt[1] - 0.5], order=1)
        k = np.argmax(heights <= z)
        hp, lp, ap = heights[k], lon[k], lat[k]
        blocked = 0
        for j in (0, 2):
            # heights along view j's line of sight from the point upwards
            up = np.linspace(hp + 0.5, meta["height_range_m"][1] + 1, 400)
            cj, rj = rpcs[j].project(lp, ap, hp)
            lo2, la2 = rpcs[j].localize(np.full_like(up, cj), np.full_like(up, rj), up)
            e2, n2 = to_utm.transform(lo2, la2)
            z2 = ndimage.map_coordinates(dsm, [(n2 - gt[3]) / gt[5] - 0.5, (e2 - gt[0]) / gt[1] - 0.5],
                                         order=1)
            blocked += bool(np.any(z2 > up + 0.2))
        confirmed += blocked == 2
    assert confirmed >= 0.9 * len(pick)


def test_view_angles():
    assert view_angles(2) == [(22.0, 0.0), (-22.0, 0.0)]
    five = view_angles(5)
    assert five[:3] == [(22.0, 0.0), (0.0, 0.0), (-22.0, 0.0)] and len(five) == 5
    assert five[3][1] > 0 > five[4][1]


def test_bad_parameters(tmp_path):
    with pytest.raises(SceneError, match="terrain must be one of"):
        make_scene(str(tmp_path / "a"), seed=1, terrain="desert")
    with pytest.raises(SceneError, match="at least 2 views"):
        make_scene(str(tmp_path / "a"), seed=1, views=1)
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x.txt").write_text("keep me")
    with pytest.raises(SceneError, match="not empty"):
        make_scene(str(tmp_path / "full"), seed=1, size=(64, 64))
    assert (tmp_path / "full" / "x.txt").read_text() == "keep me"


def test_cancel_leaves_nothing(tmp_path):
    calls = []

    def cancel():
        calls.append(1)
        return len(calls) > 3

    with pytest.raises(InterruptedError):
        make_scene(str(tmp_path / "c"), seed=1, size=(128, 128), is_canceled=cancel)
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("terrain, median_max, p90_max", [("mountains", 45.0, 65.0), ("hills", 15.0, 30.0)])
def test_bare_ground_slopes_are_those_of_real_terrain(terrain, median_max, p90_max):
    """Ground away from objects, over a 1.6 km scene: slopes a real landscape has (version 1 of
    the generator, with no roll-off of the fine scales, gave 76° / 84° in the mountains)."""
    from tcsatmvs.engine.accuracy.coregister import gradients
    from tcsatmvs.engine.synthetic.world import GROUND, STYLES, effective_relief, make_world

    extent = 1613.0
    w = make_world(np.random.default_rng(5), terrain, (0.0, 0.0, extent, extent), 2.1, 32650, 300.0,
                   effective_relief(STYLES[terrain], extent))
    tan_slope, _ = gradients(w.dsm, (w.cell, w.cell))
    slope = np.degrees(np.arctan(tan_slope))
    open_ground = ndimage.binary_erosion(w.classes == GROUND, iterations=3)
    assert open_ground.mean() > 0.2
    median, p90 = np.percentile(slope[open_ground], [50, 90])
    assert 2.0 < median < median_max and p90 < p90_max, (median, p90)


def test_fbm_roll_off_removes_the_fine_scales():
    from tcsatmvs.engine.synthetic.noise import fbm

    rough = fbm(np.random.default_rng(1), (256, 256), beta=3.3)
    smooth = fbm(np.random.default_rng(1), (256, 256), beta=3.3, smallest=25.0)
    assert abs(float(smooth.std()) - 1.0) < 1e-3  # still unit std
    assert np.abs(np.diff(smooth, axis=1)).mean() < 0.5 * np.abs(np.diff(rough, axis=1)).mean()
