"""The views-to-DSM pipeline: each stage alone, then end to end on small synthetic scenes."""
import json
import os
from pathlib import Path

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.errors import PipelineError, RPCError
from tcsatmvs.engine.fusion.consistency import consistent_heights
from tcsatmvs.engine.network.card import ModelCard
from tcsatmvs.engine.pipeline import FusionSettings, MatcherSettings, Outputs, prepare, reconstruct_dsm
from tcsatmvs.engine.pipeline.tiled_matching import TILE_HW, tile_size_for_memory
from tcsatmvs.engine.progress import Progress
from tcsatmvs.engine.rpc.warp import QuadraticWarp
from tcsatmvs.engine.rpc.windows import cores, make_tiles
from tcsatmvs.engine.synthetic import make_scene


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("pipe") / "scene"
    make_scene(str(out), seed=41, size=(256, 256), terrain="mixed")
    meta = json.loads((out / "scene.json").read_text())
    return out, meta, [str(out / v["file"]) for v in meta["view"]]


def test_tiles_cover_the_image_exactly_once():
    for w, h in ((5120, 5120), (1000, 700), (300, 200)):
        count = np.zeros((h, w), np.int32)
        for t in make_tiles(w, h, TILE_HW):
            (a, b), (c, d) = t.core_rows, t.core_cols
            assert t.r0 <= a < b <= t.r0 + t.h and t.c0 <= c < d <= t.c0 + t.w
            count[a:b, c:d] += 1
        assert (count == 1).all()
    assert cores([0, 730], 768, 1498) == [(0, 749), (749, 1498)]
    # the fewest tiles within the bound, of one size, spread evenly: a 1,028 x 1,040 view in six
    # tiles of 360 x 533 (not 384 x 768 overlapping by 508 columns), overlapping by ≥ 5 % of the bound
    tiles = make_tiles(1028, 1040, TILE_HW)
    assert len(tiles) == 6 and {(t.h, t.w) for t in tiles} == {(360, 533)}
    assert sorted({t.c0 for t in tiles}) == [0, 495] and sorted({t.r0 for t in tiles}) == [0, 340, 680]
    assert make_tiles(700, 300, TILE_HW)[0].w == 700 and len(make_tiles(700, 300, TILE_HW)) == 1
    assert tile_size_for_memory(0.5) < tile_size_for_memory(8)


def test_quadratic_warp_matches_exact_projection(scene):
    out, meta, views = scene
    from tcsatmvs.engine.rpc import RPCModel

    ref, src = RPCModel.from_file(views[1]), RPCModel.from_file(views[0])
    lo, hi = meta["height_range_m"]
    warp = QuadraticWarp(ref, src, (320, 320), lo, hi)
    for h in np.linspace(lo, hi, 7):
        col, row = warp(np.full((320, 320), h))
        r, c = np.meshgrid(np.arange(320.0), np.arange(320.0), indexing="ij")
        lon, lat = ref.localize(c, r, np.full_like(c, h))
        ec, er = src.project(lon, lat, np.full_like(c, h))
        assert np.max(np.hypot(col - ec, row - er)) < 0.01


def test_setup_orders_nadir_first_and_checks_overlap(scene, tmp_path):
    out, meta, views = scene
    ordered, (lo, hi) = prepare(views)
    assert ordered[0].path == views[meta["nadir_view"]] and hi > lo
    with pytest.raises(PipelineError, match="at least two views"):
        prepare(views[:1])
    with pytest.raises(PipelineError, match=r"minimum height \(500 m\) must be below the maximum height \(100 m\)"):
        prepare(views, heights=(500.0, 100.0))
    # a view elsewhere on Earth does not overlap
    far = str(tmp_path / "far.tif")
    import sys

    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from helpers import synthetic_camera, write_image

    from tcsatmvs.engine.rpc import RPCModel

    cam = synthetic_camera(lon=10.0, lat=45.0)
    rpc = RPCModel.fit(*cam.control_points(0.0, 1200.0), image_size=(1200, 1000))
    write_image(far, rpc, 1200, 1000)
    with pytest.raises(PipelineError, match="far.tif does not overlap"):
        prepare(views + [far])


def test_consistency_removes_a_planted_outlier(scene):
    out, meta, views = scene
    ordered, _ = prepare(views)
    truth = []
    for v in ordered:
        name = v.path.replace("view_", "height_")
        h = gdal.Open(name).ReadAsArray().astype(np.float32)
        truth.append(np.where(h > -9999, h, np.nan))
    planted = [t.copy() for t in truth]
    planted[0][100:110, 100:110] += 25.0  # a blunder in the reference's height map
    conf = [np.ones_like(t) for t in truth]
    fused, _ = consistent_heights(ordered, planted, conf, 0.5)
    assert np.isnan(fused[0][100:110, 100:110]).all()
    keep = np.isfinite(fused[0])
    assert keep.mean() > 0.8
    assert np.nanmax(np.abs(fused[0] - truth[0])) < 2.0


def test_uncertainty_aware_consistency_keeps_an_uncontradicted_view(scene):
    """The nadir reference is right, both off-nadir maps 15 m off: without σ nothing of the
    reference survives; with σ it survives, at its own heights, only when the wrong views are
    uncertain (σ 10 m) and the reference certain (σ 1 m)."""
    out, meta, views = scene
    ordered, _ = prepare(views)
    truth = []
    for v in ordered:
        h = gdal.Open(v.path.replace("view_", "height_")).ReadAsArray().astype(np.float32)
        truth.append(np.where(h > -9999, h, np.nan))
    planted = [truth[0]] + [t + 15.0 for t in truth[1:]]
    conf = [np.ones_like(t) for t in truth]

    def ref_kept(sig_ref, sig_others, max_own=4.2):
        sig = [np.full_like(truth[0], sig_ref)] + [np.full_like(t, sig_others) for t in truth[1:]]
        settings = FusionSettings(rescue_sigma_factor=2.0, rescue_max_sigma_gsd=max_own)
        fused, _ = consistent_heights(ordered, planted, conf, 0.5, settings, sigmas=sig, gsd=1.0)
        return fused[0]

    valid = np.isfinite(truth[0])
    plain = np.isfinite(consistent_heights(ordered, planted, conf, 0.5)[0][0])
    assert plain[valid].mean() < 0.05
    kept = ref_kept(1.0, 10.0)
    assert np.isfinite(kept)[valid].mean() > 0.8
    rescued = np.isfinite(kept) & ~plain
    assert np.abs(kept - truth[0])[rescued].max() < 1e-3  # its own height, not averaged with wrong ones
    assert np.isfinite(ref_kept(1.0, 1.0))[valid].mean() < 0.05   # confidently contradicted
    assert np.isfinite(ref_kept(8.0, 10.0))[valid].mean() < 0.05  # itself uncertain
    assert np.isfinite(ref_kept(1.0, 10.0, max_own=0.0))[valid].mean() < 0.05  # rescue off
    with pytest.raises(PipelineError, match="2 sigma maps for 3 height maps"):
        consistent_heights(ordered, planted, conf, 0.5, sigmas=[truth[0], truth[1]], gsd=1.0)


def test_end_to_end_small_scene(scene, tmp_path):
    out, meta, views = scene
    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm

    dsm = str(tmp_path / "dsm.tif")
    s = reconstruct_dsm(views, dsm, outputs=Outputs(points=str(tmp_path / "p.las"), height_maps=str(tmp_path / "maps")))
    assert s.reference == views[meta["nadir_view"]] and s.points > 10000
    assert all(0.0 <= v.rescued < 0.1 for v in s.views)  # pixels only the σ rescue kept
    ds = gdal.Open(dsm)
    assert ds.GetRasterBand(1).GetNoDataValue() == -9999.0 and "UTM" in ds.GetProjection()
    assert ds.GetGeoTransform()[1] == pytest.approx(2.5 * 2.1, rel=0.05)
    assert ds.GetRasterBand(1).GetOverviewCount() >= 0
    summary = json.loads((tmp_path / "dsm.json").read_text())
    assert summary["points"] == s.points and summary == s.to_dict()
    import laspy

    las = laspy.read(str(tmp_path / "p.las"))
    assert len(las.points) == s.points
    assert sorted(p.name for p in (tmp_path / "maps").iterdir())[:1] == ["view_0_confidence.tif"]
    ev = evaluate_dsm(dsm, str(out / "dsm.tif"), EvaluationSettings(coregister=False))
    # close to the truth where it reconstructs (the world is larger than the views' coverage)
    assert ev.summary["median"] == pytest.approx(0.0, abs=2.0) and ev.summary["nmad"] < 2.0
    assert ev.summary["within_7_5m"] > 0.85


def test_cancel_writes_nothing(scene, tmp_path):
    out, meta, views = scene
    with pytest.raises(InterruptedError):
        reconstruct_dsm(views, str(tmp_path / "dsm.tif"), progress=Progress(is_canceled=lambda: True))
    assert list(tmp_path.iterdir()) == []


def test_view_without_rpc_is_named(scene, tmp_path):
    out, meta, views = scene
    plain = str(tmp_path / "plain.tif")
    gdal.GetDriverByName("GTiff").Create(plain, 50, 50, 1)
    with pytest.raises(RPCError, match="plain.tif: no RPC found"):
        reconstruct_dsm(views[:1] + [plain], str(tmp_path / "dsm.tif"))


def _on_dsm_grid_difference(raster, dsm) -> float:
    """Median |raster − dsm| (m) over the cells both have, the raster placed on the DSM's grid."""
    a, b = gdal.Open(raster), gdal.Open(dsm)
    ga, gb = a.GetGeoTransform(), b.GetGeoTransform()
    assert ga[1] == pytest.approx(gb[1]) and a.GetProjection() == b.GetProjection()
    za, zb = a.ReadAsArray().astype(float), b.ReadAsArray().astype(float)
    za[za == -9999], zb[zb == -9999] = np.nan, np.nan
    on = np.full(zb.shape, np.nan)
    dc, dr = int(round((ga[0] - gb[0]) / gb[1])), int(round((gb[3] - ga[3]) / gb[1]))
    r0, c0 = max(0, dr), max(0, dc)
    r1, c1 = min(zb.shape[0], dr + za.shape[0]), min(zb.shape[1], dc + za.shape[1])
    on[r0:r1, c0:c1] = za[r0 - dr:r1 - dr, c0 - dc:c1 - dc]
    both = np.isfinite(on) & np.isfinite(zb)
    assert both.mean() > 0.5
    return float(np.median(np.abs(on - zb)[both]))


@pytest.mark.slow
def test_the_two_halves_equal_the_whole(scene, tmp_path):
    from tcsatmvs.engine.pipeline import estimate_height_maps, fuse_height_maps

    out, meta, views = scene
    net = MatcherSettings("tcsatmvs")  # the network alone: its σ without GCCC's full-resolution run
    s = estimate_height_maps(views, str(tmp_path / "maps"), net,
                             outputs=Outputs(height_maps_ortho=str(tmp_path / "maps_on_map")))
    assert len(s.height_maps) == 3 and s.reference == views[meta["nadir_view"]]
    assert s.method == "tcsatmvs" and len(s.sigmas) == 3  # the network's σ (Eq. 8) beside
    fused = fuse_height_maps(s.height_maps, str(tmp_path / "dsm.tif"), s.confidences)
    whole = reconstruct_dsm(views, str(tmp_path / "whole.tif"), net,
                            outputs=Outputs(height_maps_ortho=str(tmp_path / "on_map")))
    assert fused.uncertainty_rescue == whole.uncertainty_rescue == {
        "max_own_sigma_m": pytest.approx(4 * whole.reference_gsd_m, abs=1e-3), "sigma_factor": 1.5}
    # the fusion's part of the summary is the same stage's, whichever entry point ran it
    assert [v.consistent for v in fused.views] == [v.consistent for v in whole.views]
    assert (fused.min_confidence, fused.median_size, fused.dsm_size) == (
        whole.min_confidence, whole.median_size, whole.dsm_size)
    a = gdal.Open(str(tmp_path / "dsm.tif")).ReadAsArray()
    b = gdal.Open(str(tmp_path / "whole.tif")).ReadAsArray()
    assert fused.points == whole.points
    np.testing.assert_array_equal(a, b)
    # each view's height map on the map (OUTPUT_HEIGHT_MAPS_ORTHO) lies on the DSM it was fused into
    assert [os.path.basename(p) for p in s.height_maps_ortho] == [
        os.path.basename(p).replace("_height.tif", "_height_ortho.tif") for p in s.height_maps]
    on_map = sorted((tmp_path / "on_map").glob("*_height_ortho.tif"))
    assert len(on_map) == 3
    for p in on_map + [Path(p) for p in s.height_maps_ortho]:  # the same grid: 2.5 GSDs, UTM
        assert _on_dsm_grid_difference(str(p), str(tmp_path / "whole.tif")) < 0.5
    with pytest.raises(PipelineError, match="a height map must carry its view's RPC"):
        plain = str(tmp_path / "plain.tif")
        gdal.GetDriverByName("GTiff").Create(plain, 20, 20, 1, gdal.GDT_Float32)
        fuse_height_maps([plain, s.height_maps[0]], str(tmp_path / "x.tif"))


def test_auto_method_follows_the_cards_gsd_rule(scene, tmp_path, monkeypatch):
    """'auto' picks the network at or above the card's default_from_gsd_m, GCCC below it or
    without a network; recommended_default true picks the network at every GSD; the refine rule
    picks the network refining GCCC from its GSD (not for an adapted network)."""
    import tcsatmvs.engine.pipeline.matchers as m

    card = {"recommended_default": False, "default_from_gsd_m": 1.0}

    def as_card(rules):
        return lambda: ModelCard("w.pt", **rules)
    monkeypatch.setattr(m, "shipped_card", lambda: as_card(card)())
    monkeypatch.setattr(m, "network_available", lambda model_path=None: True)
    assert [m.default_method(g) for g in (0.5, 0.99, 1.0, 2.1, None)] == \
        ["gccc", "gccc", "tcsatmvs", "tcsatmvs", "gccc"]
    # a network adapted to the views first has its own threshold where the card gives one
    assert m.default_method(0.5, adapted=True) == "gccc"
    card["adapted_default_from_gsd_m"] = 0.45
    assert [m.default_method(g, adapted=True) for g in (0.4, 0.499, 1.0, None)] == \
        ["gccc", "tcsatmvs", "tcsatmvs", "gccc"]
    assert m.default_method(0.499) == "gccc"
    card["recommended_default"] = True
    assert m.default_method(0.3) == m.default_method(None) == "tcsatmvs"
    card.clear()
    assert m.default_method(2.1) == "gccc"
    # the refine rule comes first where it applies; adaptation fine-tunes the two stages, not it
    card.update(refine_from_gsd_m=0.0, refine_weights="r.pt", adapted_default_from_gsd_m=0.45)
    assert [m.default_method(g) for g in (0.3, 2.1, None)] == ["tcsatmvs+gccc", "tcsatmvs+gccc", "gccc"]
    assert m.default_method(0.5, adapted=True) == "tcsatmvs"
    monkeypatch.setattr(m, "network_available", lambda model_path=None: model_path is None)
    assert m.default_method(0.5) == "gccc"  # the refine weights missing
    card.clear()
    monkeypatch.setattr(m, "network_available", lambda model_path=None: False)
    card.update(recommended_default=True, default_from_gsd_m=1.0)
    assert m.default_method(2.1) == "gccc"
    monkeypatch.undo()

    from types import SimpleNamespace

    from tcsatmvs.engine.pipeline.stages import matcher_message

    gccc = SimpleNamespace(name="gccc", capabilities=frozenset())
    net = SimpleNamespace(name="tcsatmvs", capabilities=frozenset({"weights"}))
    auto = MatcherSettings("auto", model_path="mine.pt")
    assert matcher_message(gccc, auto, 0.5) == ("matcher gccc (automatic at 0.50 m GSD); the weights mine.pt are "
                                                "not used: choose the method tcsatmvs or tcsatmvs+gccc to use them")
    assert matcher_message(net, auto, 2.1) == "matcher tcsatmvs (automatic at 2.10 m GSD)"
    assert matcher_message(gccc, MatcherSettings("gccc"), 0.5) == "matcher gccc"

    out, meta, views = scene  # 2.1 m GSD
    if not m.network_available():
        pytest.skip("torch or the shipped weights are missing")
    # "auto" is resolved once the reference view's GSD is known, before any matching (the run that
    # follows, and its summary's method_automatic: test_algorithms' default-matcher test)
    from tcsatmvs.engine.pipeline.settings import OrientationSettings, RunSettings
    from tcsatmvs.engine.pipeline.stages import RunContext, choose_matcher, orient

    oriented = orient(views, OrientationSettings(adjust="none"), RunContext(RunSettings(), str(tmp_path)), Progress())
    gsd = oriented.gsd
    assert choose_matcher(MatcherSettings("auto"), gsd).name == "tcsatmvs+gccc" and gsd == pytest.approx(2.1, abs=0.1)
    monkeypatch.setattr(m, "shipped_card", as_card({"default_from_gsd_m": 5.0}))
    assert choose_matcher(MatcherSettings("auto"), gsd).name == "gccc"
    assert choose_matcher(MatcherSettings("tcsatmvs"), gsd).name == "tcsatmvs"  # explicit, whatever the card says
    # 'auto' with adaptation asked for: the card's adapted threshold (here below the scene's 2.1 m)
    monkeypatch.setattr(m, "shipped_card", as_card({"default_from_gsd_m": 5.0, "adapted_default_from_gsd_m": 2.0}))
    assert choose_matcher(MatcherSettings("auto", adapt_iterations=1), gsd).name == "tcsatmvs"


def test_gccc_matchers_photometric_filter_follows_its_threshold():
    from tcsatmvs.engine.matching import GCCCParams
    from tcsatmvs.engine.pipeline.matchers import GCCCMatcher, MatcherSpec

    assert GCCCMatcher().min_confidence == GCCCParams().min_score == 0.35
    assert GCCCMatcher(MatcherSpec("gccc", gccc=GCCCParams(min_score=0.2))).min_confidence == 0.2
