"""The network refining GCCC's proposals, and the mean of the two estimates (engine/pipeline/matchers.py)."""
import json

import numpy as np
import pytest

from tcsatmvs.engine.views import load_views


@pytest.fixture(scope="module")
def window(mixed512):
    """A 128 x 192 window of the 512 x 512 'mixed' scene's nadir view: (image, RPC, sources, RPCs,
    scene range), the RPCs cropped to the windows (the sources' windows as wide as the views)."""
    meta = json.loads((mixed512 / "scene.json").read_text())
    views = load_views([str(mixed512 / v["file"]) for v in meta["view"]])
    k = meta["nadir_view"]
    ref, srcs = views[k], [v for i, v in enumerate(views) if i != k]
    c0, r0, cols, rows = 140, 160, 192, 128
    return (ref.read(c0, r0, cols, rows), ref.rpc.crop(c0, r0), [s.read(0, 0, s.width, s.height) for s in srcs],
            [s.rpc for s in srcs], tuple(meta["height_range_m"]))


def test_the_blend_is_the_mean_of_gccc_and_the_network(window):
    """proposal_weight w: w · GCCC's height + (1 − w) · the network's where both have one, the
    network's alone elsewhere; w = 0 is the refinement itself, and the σ and confidence stay the
    network's."""
    from tcsatmvs.engine.errors import EngineError
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.pipeline.matchers import MatcherSpec, NetworkMatcher
    from tcsatmvs.engine.pipeline.proposals import gccc_proposal

    ref, rpc, srcs, rpcs, heights = window

    def run(w):
        try:
            m = NetworkMatcher(MatcherSpec("tcsatmvs", "cpu", network=NetworkSettings(
                proposal="gccc", proposal_weight=w, probe_range=False)))
        except EngineError as exc:  # no torch, no weights
            pytest.skip(str(exc))
        return m(ref, rpc, srcs, rpcs, heights)

    alone, blend = run(0.0), run(0.5)
    g = gccc_proposal(ref, rpc, srcs, rpcs, heights)
    both = np.isfinite(alone.height) & np.isfinite(g)
    assert both.mean() > 0.5 and np.isfinite(alone.height).mean() > both.mean() - 1e-9
    np.testing.assert_allclose(blend.height[both], 0.5 * (alone.height[both] + g[both]), atol=1e-4)
    only_net = np.isfinite(alone.height) & ~np.isfinite(g)
    np.testing.assert_array_equal(blend.height[only_net], alone.height[only_net])
    np.testing.assert_array_equal(np.isfinite(blend.height), np.isfinite(alone.height))
    np.testing.assert_array_equal(blend.sigma, alone.sigma)
    np.testing.assert_array_equal(blend.confidence, alone.confidence)
    assert np.abs(alone.height - g)[both].max() > 0.01  # the two estimates differ: the mean is not either


def test_the_refining_matcher_takes_the_cards_weights_and_weight():
    """Without settings it runs the card's refine weights with GCCC's proposals and the card's
    weight; a given weight stays; it cannot adapt (adaptation trains the two stages without
    proposals)."""
    import os

    from tcsatmvs.engine.errors import EngineError
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.pipeline.matchers import (
        ADAPT,
        MatcherSpec,
        RefiningMatcher,
        default_weights,
        refine_weights,
        shipped_card,
    )

    card = shipped_card()
    assert default_weights("tcsatmvs+gccc") == refine_weights(card)
    assert os.path.basename(refine_weights(card)) == card.refine_weights == "tcsatmvs_refine.pt"
    assert ADAPT not in RefiningMatcher.capabilities
    try:
        m = RefiningMatcher()
    except EngineError as exc:  # no torch
        pytest.skip(str(exc))
    assert (m.settings.proposal, m.settings.proposal_weight) == ("gccc", card.refine_proposal_weight)
    given = RefiningMatcher(MatcherSpec("tcsatmvs+gccc", network=NetworkSettings(proposal="gccc", proposal_weight=0.2)))
    assert given.settings.proposal_weight == 0.2
    plain = RefiningMatcher(MatcherSpec("tcsatmvs+gccc", network=NetworkSettings(stage2_planes=8)))
    assert (plain.settings.stage2_planes, plain.settings.proposal_weight) == (8, card.refine_proposal_weight)


def test_weighted_heights_renormalize_over_the_estimates_a_pixel_has():
    from tcsatmvs.engine.pipeline.matchers import weighted_heights

    h = np.array([1.0, 2.0, np.nan, 4.0], np.float32)
    g = np.array([4.0, np.nan, 5.0, 1.0], np.float32)
    n = np.array([7.0, 5.0, 6.0, np.nan], np.float32)
    out = weighted_heights(h, 1 / 3, [(1 / 3, g), (1 / 3, n)])
    np.testing.assert_allclose(out, [4.0, 3.5, np.nan, 2.5], rtol=1e-6)   # thirds; halves where one is missing
    np.testing.assert_array_equal(weighted_heights(h, 1.0, []), h)


def test_the_third_estimate_is_the_plain_networks(window):
    """network_weight w_n: the plain network's own heights (its two stages over the same range)
    take that share; with w = w_n = 1/3 the output is the mean of GCCC's, the refined and the
    plain network's heights where all three exist."""
    from tcsatmvs.engine.errors import EngineError, PipelineError
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.pipeline.matchers import MatcherSpec, NetworkMatcher
    from tcsatmvs.engine.pipeline.proposals import gccc_proposal

    ref, rpc, srcs, rpcs, heights = window
    try:
        three = NetworkMatcher(MatcherSpec("tcsatmvs", "cpu", network=NetworkSettings(
            proposal="gccc", proposal_weight=1 / 3, network_weight=1 / 3, probe_range=False)))
        refined = NetworkMatcher(MatcherSpec("tcsatmvs", "cpu", network=NetworkSettings(
            proposal="gccc", probe_range=False)))
        plain = NetworkMatcher(MatcherSpec("tcsatmvs", "cpu", network=NetworkSettings(probe_range=False)))
    except EngineError as exc:  # no torch, no weights
        pytest.skip(str(exc))
    r, p, t = refined(ref, rpc, srcs, rpcs, heights), plain(ref, rpc, srcs, rpcs, heights), \
        three(ref, rpc, srcs, rpcs, heights)
    g = gccc_proposal(ref, rpc, srcs, rpcs, heights)
    all3 = np.isfinite(r.height) & np.isfinite(g) & np.isfinite(p.height)
    assert all3.mean() > 0.5
    np.testing.assert_allclose(t.height[all3], ((r.height + g + p.height) / 3)[all3], atol=1e-4)
    np.testing.assert_array_equal(np.isfinite(t.height), np.isfinite(r.height))
    # below network_from_gsd_m (this 2.1 m window, 5 m asked) no third estimate: the refined takes its share
    coarse = NetworkMatcher(MatcherSpec("tcsatmvs", "cpu", network=NetworkSettings(
        proposal="gccc", proposal_weight=1 / 3, network_weight=1 / 3, network_from_gsd_m=5.0, probe_range=False)))
    two = coarse(ref, rpc, srcs, rpcs, heights)
    both = np.isfinite(r.height) & np.isfinite(g)
    np.testing.assert_allclose(two.height[both], ((2 * r.height + g) / 3)[both], atol=1e-4)
    with pytest.raises(PipelineError, match=r"network_weight must lie in \[0, 1 − proposal_weight\]"):
        NetworkSettings(proposal="gccc", proposal_weight=0.7, network_weight=0.5)


def test_the_plain_network_shares_the_refining_runs_first_stage(window):
    """The refining weights froze the shipped features and stage 1: the third estimate takes the
    refining run's first stage instead of computing its own, and the heights are those of the
    two separate runs, to the bit; a network with other stage-1 weights computes its own."""
    import torch

    from tcsatmvs.engine.errors import EngineError
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.pipeline.matchers import MatcherSpec, RefiningMatcher

    ref, rpc, srcs, rpcs, heights = window
    settings = NetworkSettings(proposal="gccc", proposal_weight=0.5, network_weight=0.25, network_from_gsd_m=0.0,
                               probe_range=False)
    try:
        m = RefiningMatcher(MatcherSpec("tcsatmvs+gccc", "cpu", network=settings))
    except EngineError as exc:  # no torch, no weights
        pytest.skip(str(exc))
    assert m._plain_shares_first_stage()
    shared = m(ref, rpc, srcs, rpcs, heights)
    m._plain_shares = False  # the two runs apart, as before the first stage was shared
    apart = m(ref, rpc, srcs, rpcs, heights)
    np.testing.assert_array_equal(shared.height, apart.height)
    np.testing.assert_array_equal(shared.sigma, apart.sigma)
    other = m._plain_model()
    with torch.no_grad():
        next(other.reg1.parameters()).add_(1e-3)
    assert not other.shares_first_stage(m.model)


def test_gcccs_window_and_the_proposals_window(monkeypatch):
    """GCCC's own heights take a window spanning WINDOW_GROUND_M (5 px at 0.5 m, 7 px at 0.3 m,
    never below 5 px); a proposal's GCCC the window the network's stage 2 was trained on (9 px at
    0.5 m), unless the run sets a window or its extent, which the proposal then keeps; the height
    probe the proposals' extent, as its ranges were measured with."""
    from tcsatmvs.engine.matching import GCCCParams, window_for_gsd
    from tcsatmvs.engine.matching.gccc import PROPOSAL_WINDOW_GROUND_M
    from tcsatmvs.engine.pipeline import proposals

    assert [window_for_gsd(g) for g in (0.3, 0.5, 0.7, 1.0, 2.1)] == [7, 5, 5, 5, 5]
    assert [window_for_gsd(g, PROPOSAL_WINDOW_GROUND_M) for g in (0.3, 0.5, 0.7, 1.0, 2.1)] == [15, 9, 5, 5, 5]
    seen = []
    monkeypatch.setattr(proposals, "gccc_height_map", lambda *a: (seen.append(a[5]), (None, None))[1])
    for given in (None, GCCCParams(sgm_p1=0.2), GCCCParams(window=7), GCCCParams(window_ground_m=3.0)):
        proposals.gccc_proposal(None, None, [], [], (0.0, 1.0), "cpu", given)
    assert [(p.window, p.window_ground_m) for p in seen] == [
        (None, PROPOSAL_WINDOW_GROUND_M), (None, PROPOSAL_WINDOW_GROUND_M), (7, None), (None, 3.0)]
    assert seen[1].sgm_p1 == 0.2  # the run's other parameters stay
    from tcsatmvs.engine.pipeline.height_probe import PROBE_PARAMS

    assert PROBE_PARAMS.window is None and PROBE_PARAMS.window_ground_m == PROPOSAL_WINDOW_GROUND_M  # the probe too
