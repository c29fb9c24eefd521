"""The network's search range from a reduced-resolution GCCC probe (engine/pipeline/height_probe.py)."""
import json

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.pipeline.height_probe import NARROW_IF_BELOW, downsample, probe_height_range
from tcsatmvs.engine.views import load_views


@pytest.fixture(scope="module")
def scene(mixed512):
    """(views, nadir index, its true heights, scene range) of the 512 x 512 'mixed' scene."""
    out = mixed512
    meta = json.loads((out / "scene.json").read_text())
    views = load_views([str(out / v["file"]) for v in meta["view"]])
    k = meta["nadir_view"]
    truth = gdal.Open(str(out / meta["view"][k]["height_map"])).ReadAsArray().astype(np.float64)
    truth[truth == meta["nodata"]] = np.nan
    return views, k, truth, tuple(meta["height_range_m"])


@pytest.fixture(scope="module")
def tile(scene):
    """The whole nadir view as one tile: (image, RPC, sources, RPCs, true heights, scene range)."""
    views, k, truth, heights = scene
    ref, srcs = views[k], [v for i, v in enumerate(views) if i != k]
    return (ref.read(0, 0, ref.width, ref.height), ref.rpc, [s.read(0, 0, s.width, s.height) for s in srcs],
            [s.rpc for s in srcs], truth, heights)


def test_downsample_is_the_block_mean():
    a = np.arange(30, dtype=np.float32).reshape(5, 6)
    d = downsample(a, 2)
    assert d.shape == (2, 3) and d[0, 0] == pytest.approx(np.mean([0, 1, 6, 7]))


def test_a_wide_range_is_narrowed_to_the_surface(tile):
    ref, rpc, srcs, rpcs, truth, (lo, hi) = tile
    given = (lo - 500.0, hi + 500.0)
    n_lo, n_hi = probe_height_range(ref, rpc, srcs, rpcs, given)
    assert n_hi - n_lo < NARROW_IF_BELOW * (given[1] - given[0])
    t_lo, t_hi = np.nanpercentile(truth, [0.5, 99.5])
    assert n_lo <= t_lo and n_hi >= t_hi, ((n_lo, n_hi), (t_lo, t_hi))
    assert given[0] <= n_lo and n_hi <= given[1]


def test_a_range_close_to_the_surface_is_kept(tile):
    ref, rpc, srcs, rpcs, truth, (lo, hi) = tile
    assert probe_height_range(ref, rpc, srcs, rpcs, (lo, hi)) == (lo, hi)


def test_featureless_images_keep_the_given_range(tile):
    ref, rpc, srcs, rpcs, truth, (lo, hi) = tile
    flat = np.full_like(ref, 100.0)
    given = (lo - 500.0, hi + 500.0)
    assert probe_height_range(flat, rpc, [np.full_like(s, 100.0) for s in srcs], rpcs, given) == given


@pytest.mark.slow
def test_the_network_is_accurate_over_a_wide_range_only_with_the_probe(scene):
    """±500 m around the scene's range (a real RPC's is wider still): without the probe the
    height-map MAE about doubles (1.27 → 2.45 m when this test was written), with it it is as
    good as over the scene's own range (1.14 m)."""
    from tcsatmvs.engine.errors import EngineError
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.pipeline.matchers import MatcherSpec, NetworkMatcher
    from tcsatmvs.engine.pipeline.tiled_matching import estimate_height_map

    views, k, truth, (lo, hi) = scene
    try:
        NetworkMatcher(MatcherSpec("tcsatmvs", "cpu"))
    except EngineError as exc:  # no torch, no weights
        pytest.skip(str(exc))

    def mae(heights, probe):
        m = NetworkMatcher(MatcherSpec("tcsatmvs", "cpu", network=NetworkSettings(probe_range=probe)))
        h = estimate_height_map(views[k], [v for i, v in enumerate(views) if i != k], heights, m)[0].height
        e = np.abs(h - truth)[np.isfinite(truth)]
        assert np.mean(np.isfinite(e)) > 0.95
        return float(np.nanmean(e))

    wide = (lo - 500.0, hi + 500.0)
    with_probe, without, own = mae(wide, True), mae(wide, False), mae((lo, hi), False)
    assert with_probe < 0.7 * without, (with_probe, without)
    assert with_probe < own + 0.3, (with_probe, own)


@pytest.mark.slow
def test_gccc_adds_coarse_planes_over_a_wide_range(tile):
    """64 coarsest-level planes over ±4,000 m are ~13 px of parallax apart and alias (1 % of the
    pixels within 2.5 m when written); with max_step_px (the default: 512 planes here) GCCC stays
    near its accuracy over the scene's own range (68 against 74 %)."""
    from tcsatmvs.engine.matching.gccc import GCCCParams, gccc_height_map

    ref, rpc, srcs, rpcs, truth, (lo, hi) = tile
    wide = (lo - 4000.0, hi + 4000.0)

    def within(params):
        h, _ = gccc_height_map(ref, rpc, srcs, rpcs, wide, params)
        return float(np.mean(np.abs(h - truth)[np.isfinite(truth)] < 2.5))

    dense, fixed = within(GCCCParams()), within(GCCCParams(max_step_px=None))
    own = float(np.mean(np.abs(gccc_height_map(ref, rpc, srcs, rpcs, (lo, hi))[0] - truth)[np.isfinite(truth)] < 2.5))
    assert dense > fixed + 0.3 and dense > own - 0.1, (dense, fixed, own)
