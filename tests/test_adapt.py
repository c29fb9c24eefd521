"""Self-supervised adaptation of the network to the views it matches (engine/network/adapt.py)."""
import dataclasses
import json

import pytest
import torch

from tcsatmvs.engine.errors import PipelineError, TrainingError
from tcsatmvs.engine.network import load_model
from tcsatmvs.engine.network.adapt import adapt_model
from tcsatmvs.engine.pipeline import MatcherSettings, Outputs, estimate_height_maps, reconstruct_dsm
from tcsatmvs.engine.progress import Progress
from tcsatmvs.engine.synthetic import make_scene
from tcsatmvs.engine.views import load_views


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("adapt") / "scene"
    make_scene(str(out), seed=48, size=(256, 256), terrain="mixed")
    meta = json.loads((out / "scene.json").read_text())
    return out, meta, [str(out / v["file"]) for v in meta["view"]]


def _weights(model):
    return {k: v.detach().clone() for k, v in model.state_dict().items()}


def _differ(a, b) -> bool:
    return any(not torch.equal(a[k], b[k]) for k in a)


@pytest.mark.slow
def test_adaptation_changes_the_weights_the_same_way_twice(scene):
    _, meta, paths = scene
    views = load_views(paths)
    shipped = _weights(load_model()[0])
    runs = []
    for _ in range(2):
        model, _ = load_model()
        s = adapt_model(model, views, tuple(meta["height_range_m"]), 3)
        assert s["iterations"] == 3 and not s["canceled"] and not model.training
        assert s["loss_before"] > 0 and s["loss_after"] > 0 and s["seconds"] > 0
        runs.append(_weights(model))
    assert _differ(runs[0], shipped)
    assert all(torch.allclose(runs[0][k], runs[1][k], atol=1e-6) for k in shipped)


@pytest.mark.slow
def test_adaptation_lowers_the_photometric_loss(scene):
    """On two fixed check windows, after 6 steps at a higher rate than the default (to be quick:
    0.2632 → 0.2458; seeded, so the same every run)."""
    _, meta, paths = scene
    model, _ = load_model()
    s = adapt_model(model, load_views(paths), tuple(meta["height_range_m"]), 6, lr=5e-4, check_windows=2)
    assert s["loss_after"] < s["loss_before"], s


def test_adaptation_stops_when_canceled_and_refuses_bad_input(scene):
    _, meta, paths = scene
    views = load_views(paths)
    calls = []

    def canceled():
        calls.append(1)
        return len(calls) > 2

    model, _ = load_model()
    s = adapt_model(model, views, tuple(meta["height_range_m"]), 10, is_canceled=canceled, check_windows=1)
    assert s["iterations"] == 2 and s["canceled"] and not model.training
    for bad in (0, -3, 1.5, 10 ** 6):
        with pytest.raises(TrainingError, match="integer in 1.."):
            adapt_model(model, views, (0, 1), bad)
    with pytest.raises(TrainingError, match="at least two views"):
        adapt_model(model, views[:1], (0, 1), 1)
    tiny = [dataclasses.replace(views[0], width=60)] + views[1:]
    with pytest.raises(TrainingError, match="view_0.tif: 60 x .*at least 64 x 64"):
        adapt_model(model, tiny, (0, 100), 1)


@pytest.mark.slow
def test_pipeline_adapts_the_network_and_saves_it(scene, tmp_path):
    _, _, paths = scene
    out = tmp_path / "adapted.pt"
    lines = []
    s = estimate_height_maps(paths, str(tmp_path / "maps"), MatcherSettings("tcsatmvs", "cpu", adapt_iterations=2),
                             outputs=Outputs(adapted_model=str(out)), progress=lambda f, m: lines.append(m))
    assert s.adaptation["iterations"] == 2 and s.adaptation["model"] == str(out)
    assert any(m.startswith("adapted to the views: 2 iterations") for m in lines)
    model, meta = load_model(str(out))
    assert meta["adapted_to"] == [v.path for v in s.views] and meta["iterations"] == 2
    assert _differ(_weights(model), _weights(load_model()[0]))
    assert json.loads((tmp_path / "maps" / "heightmaps.json").read_text())["adaptation"]["iterations"] == 2
    # GCCC has nothing to adapt: it says so and goes on
    lines.clear()
    s = estimate_height_maps(paths, str(tmp_path / "g"), MatcherSettings("gccc", adapt_iterations=5),
                             progress=lambda f, m: lines.append(m))
    assert s.adaptation is None and any("adaptation (5 iterations) skipped" in m for m in lines)


def test_pipeline_adaptation_errors_and_cancellation(scene, tmp_path):
    _, _, paths = scene
    with pytest.raises(PipelineError, match="without adaptation iterations"):
        reconstruct_dsm(paths, str(tmp_path / "d.tif"), MatcherSettings("tcsatmvs"),
                        outputs=Outputs(adapted_model=str(tmp_path / "a.pt")))
    with pytest.raises(PipelineError, match="adapt_iterations must be a whole number"):
        reconstruct_dsm(paths, str(tmp_path / "d.tif"), MatcherSettings("tcsatmvs", adapt_iterations=-1))
    calls = []
    with pytest.raises(InterruptedError):
        reconstruct_dsm(paths, str(tmp_path / "d.tif"), MatcherSettings("tcsatmvs", "cpu", adapt_iterations=50),
                        outputs=Outputs(adapted_model=str(tmp_path / "a.pt")),
                        progress=Progress(is_canceled=lambda: calls.append(1) or len(calls) > 3))
    assert list(tmp_path.iterdir()) == []
