"""Orientation: tie points and the block adjustment recover pointing errors planted in the RPCs."""
import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
from helpers import triangulate, true_tie_observations
from osgeo import gdal

from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.orientation import GroundControlPoint, corrected_rpc, find_tie_points, orient_views
from tcsatmvs.engine.orientation.adjustment import _Problem
from tcsatmvs.engine.orientation.correction import shifted_rpc
from tcsatmvs.engine.orientation.tiepoints import TiePoints
from tcsatmvs.engine.views import load_views

#: what is planted: the nadir view exact, one off-nadir view's offsets moved by (+1.5, −1.0) px,
#: the other's RPC off by an affine (its linear part up to 0.25 px at the image's edges, about
#: what the real triplet's views show)
SHIFT = (1.5, -1.0)
AFFINE = {"a0": -0.8, "a1": 0.15, "a2": -0.1, "b0": 0.5, "b1": 0.1, "b2": 0.15}


def _write(path, src, rpc):
    ds = gdal.Translate(str(path), src)
    ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
    ds = None
    return str(path)


def _crop(src, path, window=(128, 128, 256, 256)):
    """The window (col0, row0, width, height) of the image ``src`` with its RPC cropped alike."""
    from tcsatmvs.engine.rpc import RPCModel

    rpc = RPCModel.from_file(str(src)).crop(*window)
    ds = gdal.Translate(str(path), str(src), srcWin=list(window))
    ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
    ds = None
    return str(path)


@pytest.fixture(scope="module")
def planted(mixed512, tmp_path_factory):
    """(biased view paths nadir first, true views in the same order, scene metadata)."""
    meta = json.loads((mixed512 / "scene.json").read_text())
    order = [meta["nadir_view"]] + [i for i in range(len(meta["view"])) if i != meta["nadir_view"]]
    truth = load_views([str(mixed512 / meta["view"][i]["file"]) for i in order])
    out = tmp_path_factory.mktemp("planted")
    size = (truth[0].width, truth[0].height)
    lo, hi = meta["height_range_m"]
    biased = [
        _write(out / "view_a.tif", truth[0].path, truth[0].rpc),
        _write(out / "view_b.tif", truth[1].path, shifted_rpc(truth[1].rpc, *SHIFT)),
        _write(out / "view_c.tif", truth[2].path, corrected_rpc(truth[2].rpc, "affine", AFFINE, size,
                                                              (lo - 20, hi + 20))),
    ]
    return biased, truth, meta


def _true_observations(truth, meta, n=400, seed=0):
    """Tie observations of true ground points (from the nadir view's ground truth) in every view,
    projected through the true RPCs: what perfect tie points would be; and those points."""
    height = gdal.Open(truth[0].path.replace("view_", "height_")).ReadAsArray().astype(float)
    return true_tie_observations([tv.rpc for tv in truth], height, meta["nodata"], n, seed)


@pytest.fixture(scope="module")
def true_tie_points(planted):
    """Tie points matched in the unbiased views (one search of each whole 512² master)."""
    _, truth, meta = planted
    lo, hi = meta["height_range_m"]
    return find_tie_points(truth, (lo - 20, hi + 20))


def test_tie_points_lie_where_the_true_cameras_put_them(planted, true_tie_points):
    """Matched in the unbiased views, the tie points agree with the truth to a tenth of a pixel."""
    _, truth, _ = planted
    tp = true_tie_points
    assert tp.tracks > 150 and (tp.pair_counts(3)[np.triu_indices(3, 1)] > 60).all()
    rms, _ = triangulate(truth, tp)
    assert rms < 0.1, rms


def test_tie_points_searched_block_by_block_are_those_of_the_whole_image(planted, true_tie_points, monkeypatch):
    """In blocks of 100 pixels (instead of one over the 512² views) the tie points are the same,
    bit for bit, and no read takes more than a block, its halo and the search window."""
    from tcsatmvs.engine import views as views_module
    from tcsatmvs.engine.orientation import tiepoints

    _, truth, meta = planted
    lo, hi = meta["height_range_m"]
    whole = true_tie_points
    reads, read = [], views_module.View.read

    def spy(self, col0=0, row0=0, width=None, height=None):
        out = read(self, col0, row0, width, height)
        reads.append(out.size)
        return out

    monkeypatch.setattr(views_module.View, "read", spy)
    monkeypatch.setattr(tiepoints, "BLOCK_PX", 100)
    blocks = find_tie_points(truth, (lo - 20, hi + 20))
    for name in ("track", "view", "col", "row", "height"):
        np.testing.assert_array_equal(getattr(blocks, name), getattr(whole, name))
    assert len(reads) > 30 and max(reads) < 0.35 * truth[0].width * truth[0].height, (len(reads), max(reads))


def test_tie_points_alone_orient_the_views_to_each_other(planted):
    """From tie points alone the biased views become consistent again within 0.1 px: true tie
    observations triangulate with the adjusted RPCs as with the true ones (before: ≫ 0.1 px),
    their heights off by the datum only, which the affine model leaves free: a plane."""
    biased, truth, meta = planted
    views = load_views(biased)
    lo, hi = meta["height_range_m"]
    perfect, lon, lat, h_true = _true_observations(truth, meta)
    before, _ = triangulate(views, perfect)
    assert before > 0.4, before
    o = orient_views(views, (lo - 20, hi + 20), "affine")
    after, h = triangulate(o.views, perfect)
    assert after < 0.1, (before, after)
    plane = np.stack([np.ones_like(lon), lon - lon.mean(), lat - lat.mean()], axis=1)
    dh = h - h_true
    off_plane = dh - plane @ np.linalg.lstsq(plane, dh, rcond=None)[0]
    assert np.std(off_plane) < 0.2, np.std(off_plane)  # a datum, not a deformation
    report = o.summary()
    assert report["model"] == "affine" and report["reference"] == biased[0]
    assert report["views"][0]["parameters"] == {k: 0.0 for k in AFFINE}  # the reference held fixed
    for v in report["views"]:  # the tie points' own residuals: their measurement noise is left
        assert v["rms_after_px"] < 0.15 and v["rms_before_px"] > 0.3 and v["tie_points"] > 100
    # the shift model: the shifted view is mended, the affine one as far as a shift can
    o = orient_views(views, (lo - 20, hi + 20), "shift")
    assert triangulate(o.views[:2], _subset(perfect, (0, 1)))[0] < 0.1


def _subset(tp, keep):
    sel = np.isin(tp.view, keep)
    return TiePoints(tp.track[sel], np.searchsorted(keep, tp.view[sel]), tp.col[sel], tp.row[sel], tp.height)


def test_control_points_orient_the_views_absolutely(planted):
    """With ground control points every view, the nadir one too, gets its true RPC back: true
    ground points project within 0.1 px of where the true cameras put them."""
    biased, truth, meta = planted
    views = load_views(biased)
    lo, hi = meta["height_range_m"]
    _, lon, lat, h = _true_observations(truth, meta, n=12, seed=3)
    gcps = []
    for v, tv in enumerate(truth):
        pc, pr = tv.rpc.project(lon, lat, h)
        gcps += [GroundControlPoint(float(a), float(b), float(z), v, float(c), float(r), f"g{k}")
                 for k, (a, b, z, c, r) in enumerate(zip(lon, lat, h, pc, pr))]
    o = orient_views(views, (lo - 20, hi + 20), "affine", gcps=gcps)
    assert o.summary()["reference"] is None
    _, glon, glat, gh = _true_observations(truth, meta, n=300, seed=5)
    for adjusted, tv in zip(o.views, truth):
        ac, ar = adjusted.rpc.project(glon, glat, gh)
        tc, tr = tv.rpc.project(glon, glat, gh)
        assert np.max(np.hypot(ac - tc, ar - tr)) < 0.1, adjusted.path
    assert all(np.hypot(*g["residual_m"]) < 0.2 for g in o.adjustment.gcps)


def test_bad_input_is_named(planted, tmp_path):
    biased, truth, meta = planted
    lo, hi = meta["height_range_m"]
    with pytest.raises(PipelineError, match="at least two"):
        orient_views(load_views(biased)[:1], (lo, hi))
    with pytest.raises(PipelineError, match="correction model must be one of"):
        orient_views(load_views(biased), (lo, hi), "projective")
    flat = []
    for k, p in enumerate(biased[:2]):
        ds = gdal.Translate(str(tmp_path / f"flat_{k}.tif"), p)
        ds.GetRasterBand(1).Fill(1000)
        ds = None
        flat.append(str(tmp_path / f"flat_{k}.tif"))
    with pytest.raises(PipelineError, match="flat_0.tif and .*flat_1.tif: 0 tie points found"):
        orient_views(load_views(flat), (lo, hi))


@pytest.mark.slow
def test_the_default_orientation_mends_the_dsm_of_biased_views(planted, mixed512, tmp_path):
    """The DSM from the biased views with the pipeline's default (adjust="shift") is within 5 % of
    the unbiased views' MAE, once its height datum — which tie points alone cannot observe (the
    views' errors along the epipolar curves are a common height) — is removed by Nuth & Kääb;
    without the orientation it is worse; the summary records what was applied."""
    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm
    from tcsatmvs.engine.pipeline import MatcherSettings, OrientationSettings, reconstruct_dsm

    biased, truth, meta = planted
    # the central 256 x 256 pixels of every view (RPCs cropped exactly): the planted errors
    # unchanged, a quarter of the matching (MAE 1.94 unbiased, 1.94 adjusted, 3.22 raw)
    biased = [_crop(p, tmp_path / f"crop_{Path(p).name}") for p in biased]
    truth = [dataclasses.replace(t, path=_crop(t.path, tmp_path / f"crop_true_{Path(t.path).name}"))
             for t in truth]
    gccc = MatcherSettings("gccc")
    region = dict(region=str(mixed512 / "coverage.tif"), region_min=3, coregister=True,
                  reference_resampling="max")

    def mae(views, name, adjust="shift"):
        s = reconstruct_dsm(views, str(tmp_path / f"{name}.tif"), gccc, orientation=OrientationSettings(adjust))
        ev = evaluate_dsm(str(tmp_path / f"{name}.tif"), str(mixed512 / "dsm.tif"),
                          EvaluationSettings(**region)).summary
        return ev["coregistered"]["mae"], s

    unbiased, _ = mae([v.path for v in truth], "unbiased", adjust="none")
    adjusted, summary = mae(biased, "adjusted")
    raw, _ = mae(biased, "raw", adjust="none")
    assert adjusted <= 1.05 * unbiased < raw, (unbiased, adjusted, raw)
    o = summary.orientation
    assert o["model"] == "shift" and o["reference"] == biased[0] and len(o["views"]) == 3
    with pytest.raises(PipelineError, match="adjust must be one of none, shift, affine"):
        reconstruct_dsm(biased, str(tmp_path / "x.tif"), gccc, orientation=OrientationSettings("projective"))


def _remaining_error_px(views, truth, a, lon, lat, h):
    """(views,) RMS pixels between where each corrected view and its true camera put true ground
    points: what the orientation leaves of the planted pointing errors."""
    out = []
    for v, (bv, tv) in enumerate(zip(views, truth)):
        bc, br = bv.rpc.project(lon, lat, h)
        dc, dr = a.correction(v, bc, br, (bv.width, bv.height))
        tc, tr = tv.rpc.project(lon, lat, h)
        out.append(float(np.sqrt(np.mean((bc + dc - tc) ** 2 + (br + dr - tr) ** 2))))
    return np.array(out)


def test_the_mean_datum_leaves_less_of_random_pointing_errors(planted):
    """Every view given an independent random shift (σ 1 px): holding one view fixed leaves the
    whole block off by that view's error; the mean datum (corrections smallest in total) by
    about their average, so over a dozen draws what is left is clearly smaller; the relative
    orientation is the same either way, and the corrections are the minimum-norm ones in plan."""
    from tcsatmvs.engine.orientation.adjustment import _ground_jacobian, adjust

    _, truth, meta = planted
    perfect, lon, lat, h = _true_observations(truth, meta, n=200, seed=7)
    rng = np.random.default_rng(11)
    left = {"reference": [], "mean": []}
    for draw in range(12):
        errors = rng.normal(0.0, 1.0, (len(truth), 2))
        views = [dataclasses.replace(tv, rpc=shifted_rpc(tv.rpc, *e)) for tv, e in zip(truth, errors)]
        tp = TiePoints(perfect.track, perfect.view, perfect.col, perfect.row, perfect.height + 15.0)
        for datum in left:
            a = adjust(views, tp, "shift", 0, datum=datum)
            assert a.datum == datum and (a.reference == 0) == (datum == "reference")
            assert max(a.rms_after_px) < 0.01
            left[datum].append(_remaining_error_px(views, truth, a, lon, lat, h))
            if datum == "mean" and draw == 0:
                theta = np.array([[p["a0"], p["b0"]] for p in a.parameters])
                prob = _Problem(views, "shift", [])
                idx = np.arange(len(lon))
                jac = np.stack([_ground_jacobian(prob, np.full(idx.size, v), lon, lat, h, np.zeros((0, 2)))
                                .mean(axis=0) for v in range(len(views))])             # (V, 2, 3)
                gradient = np.einsum("vki,vk->i", jac[:, :, :2], theta)  # of Σ|θ_v + J_v Δ|² at Δ = 0 (plan)
                assert np.abs(gradient).max() < 1e-3 * np.abs(jac).max() * np.abs(theta).max(), gradient
    ref, mean = np.sqrt(np.mean(np.square(left["reference"]))), np.sqrt(np.mean(np.square(left["mean"])))
    assert mean < 0.8 * ref, (mean, ref)
    with pytest.raises(PipelineError, match="anchor must be one of reference, mean"):
        adjust(views, tp, "shift", 0, datum="median")


def test_an_extent_orients_in_its_windows_and_corrects_the_whole_views(planted, tmp_path):
    """Adjust RPCs with an area of interest: tie points only in the windows it reaches, and the
    VRTs carry each whole view's corrected RPC (the window's offset moved back, exactly), with
    the corrections the whole views give, to a tenth of a pixel."""
    from tcsatmvs.engine.extent import Extent
    from tcsatmvs.engine.orientation.files import adjust_rpc_files
    from tcsatmvs.engine.rpc import RPCModel

    biased, truth, meta = planted
    lo, hi = meta["height_range_m"]
    mid = 0.5 * (lo + hi)
    (lon0, lon1), (lat0, lat1) = (np.sort(a) for a in truth[0].rpc.localize(
        np.array([176.0, 336.0]), np.array([336.0, 176.0]), np.full(2, mid)))
    extent = Extent(float(lon0), float(lat0), float(lon1), float(lat1))
    rng = (lo - 20, hi + 20)
    part = adjust_rpc_files(biased, str(tmp_path / "part"), "shift", height_range_m=rng, extent=extent)
    whole = adjust_rpc_files(biased, str(tmp_path / "whole"), "shift", height_range_m=rng)
    for p, w, src in zip(part["views"], whole["views"], biased):
        assert 30 < p["tie_points"] < w["tie_points"]
        for k in ("a0", "b0"):
            assert abs(p["parameters"][k] - w["parameters"][k]) < 0.1, (p, w)
        vrt, original = RPCModel.from_file(str(tmp_path / "part" / p["vrt"])), RPCModel.from_file(src)
        assert vrt.samp_off - original.samp_off == pytest.approx(p["parameters"]["a0"], abs=1e-9)
        assert vrt.line_off - original.line_off == pytest.approx(p["parameters"]["b0"], abs=1e-9)


def test_the_tie_points_bound_the_heights_searched():
    """The tie points' 1st and 99th percentiles of height widened by half their span (100 m at
    least), inside the RPCs' range: a blunder of a two-view track (no residual tells it) does not
    stretch it; a given bound stays; too few tie points, or no narrowing: None (the RPCs' range
    stays)."""
    from tcsatmvs.engine.orientation.height_range import tie_point_range

    h = np.linspace(100.0, 300.0, 101)
    assert tie_point_range(h, (0.0, 1000.0)) == pytest.approx((2.0, 398.0))  # 102–298 m ± 100 m
    assert tie_point_range(np.append(h, 900.0), (0.0, 1000.0))[1] < 420.0  # one blunder
    assert tie_point_range(np.linspace(100.0, 110.0, 101), (0.0, 1000.0)) == pytest.approx((0.1, 209.9))
    assert tie_point_range(h, (80.0, 1000.0)) == pytest.approx((80.0, 398.0))
    assert tie_point_range(h, (0.0, 1000.0), (None, 900.0)) == pytest.approx((2.0, 900.0))
    assert tie_point_range(np.append(h, np.nan), (0.0, 1000.0)) == pytest.approx((2.0, 398.0))
    assert tie_point_range(h[:19], (0.0, 1000.0)) is None
    assert tie_point_range(h, (10.0, 390.0)) is None and tie_point_range(None, (0.0, 1.0)) is None


def _widened(path, out, height_scale):
    """A copy of the view ``path`` whose RPC serves HEIGHT_OFF ± ``height_scale`` m (as delivered
    RPCs do, a kilometre and more) and maps every point as the original does: the height is
    normalised by the new scale, so each coefficient of a monomial with H^e takes (new / old)^e."""
    from tcsatmvs.engine.rpc import RPCModel

    rpc = RPCModel.from_file(path)
    k = height_scale / rpc.height_scale
    e = np.array([0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 1, 0, 0, 2, 0, 0, 2, 1, 1, 3])  # H's power, RPC00B order
    wide = RPCModel(**{a: getattr(rpc, a) for a in (
        "line_off", "samp_off", "lat_off", "long_off", "height_off", "line_scale", "samp_scale", "lat_scale",
        "long_scale")}, height_scale=height_scale, image_size=rpc.image_size,
        **{a: getattr(rpc, a) * k ** e for a in ("line_num", "line_den", "samp_num", "samp_den")})
    return _write(out, path, wide)


def test_a_run_without_a_range_searches_the_tie_points_heights(planted, mixed512, tmp_path):
    """Views whose RPCs serve ±1 km: without HEIGHT_MIN/HEIGHT_MAX the run searches the tie
    points' heights with a margin, with or without an orientation (the tie points are then
    searched for the range alone), the scene's heights inside; the DSM is as good as that of a
    run given the scene's range."""
    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm
    from tcsatmvs.engine.pipeline import MatcherSettings, OrientationSettings, reconstruct_dsm
    from tcsatmvs.engine.rpc import RPCModel

    _, truth, meta = planted
    lo, hi = meta["height_range_m"]
    views = [_widened(_crop(t.path, tmp_path / f"crop_{Path(t.path).name}"), tmp_path / f"wide_{Path(t.path).name}",
                      1000.0) for t in truth]
    rpc = RPCModel.from_file(views[0])
    assert rpc.height_range[1] - rpc.height_range[0] == pytest.approx(2000.0)
    region = EvaluationSettings(region=str(mixed512 / "coverage.tif"), region_min=3, coregister=False)
    mae = {}
    for name, o in (("none", OrientationSettings("none")), ("shift", OrientationSettings("shift")),
                    ("given", OrientationSettings("none", height_range=(lo - 20, hi + 20)))):
        s = reconstruct_dsm(views, str(tmp_path / f"{name}.tif"), MatcherSettings("gccc"), orientation=o)
        mae[name] = evaluate_dsm(str(tmp_path / f"{name}.tif"), str(mixed512 / "dsm.tif"), region).summary["mae"]
        if name == "given":
            assert s.height_range_from == "given"
            continue
        assert s.height_range_from == "tie points"
        assert s.height_range_m[0] <= lo and hi <= s.height_range_m[1] < s.height_range_m[0] + 400
    assert mae["none"] <= 1.1 * mae["given"] and mae["shift"] <= 1.1 * mae["given"], mae
