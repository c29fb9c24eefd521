"""Self-supervised fine-tuning on unlabelled views (engine/network/selfsup.py)."""
import json
import random

import numpy as np
import pytest
import torch

from tcsatmvs.engine.datasets.whu_tlc import standardize
from tcsatmvs.engine.errors import TrainingError
from tcsatmvs.engine.network.selfsup import UnlabelledScene, parse_scenes, photometric_error, selfsup_loss, ssim_error
from tcsatmvs.engine.network.train import TrainConfig, train
from tcsatmvs.engine.rpc.windows import reach_window
from tcsatmvs.engine.views import load_views


@pytest.fixture(scope="module")
def scene(whu):
    """The synthetic scene behind the shared WHU-TLC fixture (conftest.py): views and truth."""
    d = whu.parent / "scene"
    return d, json.loads((d / "scene.json").read_text()), None


def _views(d):
    return [str(d / f"view_{i}.tif") for i in range(3)]


def test_ssim_error_is_zero_for_equal_images_and_grows_with_difference():
    a = torch.randn(1, 1, 32, 40)
    assert float(ssim_error(a, a).max()) < 1e-5
    assert float(ssim_error(a, torch.randn(1, 1, 32, 40)).mean()) > 0.2


def test_photometric_error_is_lowest_at_the_true_heights(scene):
    from osgeo import gdal

    d, meta, _ = scene
    views = load_views(_views(d))
    lo, hi = meta["height_range_m"]
    r0, c0, h, w = 96, 80, 128, 192
    truth = gdal.Open(str(d / "height_0.tif")).ReadAsArray()[r0:r0 + h, c0:c0 + w].astype(np.float32)
    imgs = [views[0].read(c0, r0, w, h)]
    rpcs = [views[0].rpc.crop(c0, r0, w, h)]
    for v in views[1:]:
        a, c, ww, hh = reach_window(views[0].rpc, v.rpc, r0, c0, h, w, (lo, hi), (v.height, v.width))
        imgs.append(v.read(a, c, ww, hh))
        rpcs.append(v.rpc.crop(a, c, ww, hh))
    t = [torch.as_tensor(standardize(i))[None, None] for i in imgs]
    ok = torch.as_tensor(np.isfinite(truth) & (truth > -1000))
    base = torch.as_tensor(np.where(ok.numpy(), truth, 0.5 * (lo + hi)))

    def mean_error(dh):
        e = photometric_error(t, rpcs, base + dh, (lo, hi))
        m = ok & torch.isfinite(e)
        return float(e[m].mean())

    at_truth = mean_error(0.0)
    for dh in (-8.0, -3.0, 3.0, 8.0):
        assert mean_error(dh) > at_truth + 0.01, dh
    # the gradient of the loss pulls a shifted height map back towards the truth
    shift = torch.tensor(4.0, requires_grad=True)
    e = photometric_error(t, rpcs, base + shift, (lo, hi))
    e[ok & torch.isfinite(e)].mean().backward()
    assert float(shift.grad) > 0


def test_unlabelled_scene_windows_and_clear_errors(scene, tmp_path):
    d, meta, _ = scene
    s = UnlabelledScene(_views(d), tuple(meta["height_range_m"]))
    v, r, hr = s.sample((128, 256), random.Random(3), "cpu")
    assert len(v) == len(r) == 3 and v[0].shape == (1, 1, 128, 256) and hr == tuple(meta["height_range_m"])
    assert abs(float(v[0].mean())) < 1e-4 and abs(float(v[0].std()) - 1) < 1e-2
    with pytest.raises(TrainingError, match="at least two views"):
        UnlabelledScene(_views(d)[:1], (0, 1))
    with pytest.raises(TrainingError, match="empty height range"):
        UnlabelledScene(_views(d), (300, 200))
    with pytest.raises(TrainingError, match="one range per scene"):
        parse_scenes([_views(d)], [])
    with pytest.raises(TrainingError, match="is required"):
        parse_scenes([_views(d)], [None])
    with pytest.raises(TrainingError, match="nothing.tif"):
        UnlabelledScene([_views(d)[0], str(tmp_path / "nothing.tif")], (0, 1))


def test_selfsup_loss_has_both_stages_and_a_gradient(scene):
    from tcsatmvs.engine.network import TCSatMVS

    d, meta, _ = scene
    s = UnlabelledScene(_views(d), tuple(meta["height_range_m"]))
    v, r, hr = s.sample((64, 128), random.Random(1), "cpu")
    torch.manual_seed(0)
    m = TCSatMVS()
    loss, parts = selfsup_loss(m(v, r, hr), v, r, hr)
    assert set(parts) == {"photo1", "photo2", "smooth"} and all(np.isfinite(list(parts.values())))
    loss.backward()
    assert any(p.grad is not None and float(p.grad.abs().sum()) > 0 for p in m.features.parameters())


def test_training_with_a_real_scene(scene, whu, tmp_path):
    d, meta, _ = scene
    root = whu
    real = ((tuple(_views(d)), tuple(meta["height_range_m"])),)
    cfg = TrainConfig(str(root), str(tmp_path / "run"), epochs=1, iterations=1, crop_hw=(64, 128),
                      val_samples=1, real_scenes=real)
    log = train(cfg)["log"]
    assert {"train_selfsup", "val_photometric", "val_mae"} <= set(log[0])
    assert np.isfinite(log[0]["train_selfsup"]) and np.isfinite(log[0]["val_photometric"])
    with pytest.raises(TrainingError, match="empty height range"):
        train(TrainConfig(str(root), str(tmp_path / "r2"), epochs=1, real_scenes=((tuple(_views(d)), (5, 1)),)))
    with pytest.raises(TrainingError, match="selfsup_weight"):
        train(TrainConfig(str(root), str(tmp_path / "r3"), epochs=1, real_scenes=real, selfsup_weight=0))


def test_selfsup_loss_without_stage_1_term(scene):
    """A zero stage weight drops that stage's photometric term (stage 2 trained alone)."""
    from tcsatmvs.engine.network import TCSatMVS

    d, meta, _ = scene
    v, r, hr = UnlabelledScene(_views(d), tuple(meta["height_range_m"])).sample((64, 128), random.Random(1), "cpu")
    torch.manual_seed(0)
    m = TCSatMVS()
    _, parts = selfsup_loss(m(v, r, hr), v, r, hr, weights=(0.0, 2.0))
    assert set(parts) == {"photo2", "smooth"}


@pytest.mark.slow
def test_stage2_alone_trains_on_a_real_scene_with_proposals(scene, whu, tmp_path):
    """With a proposer the real scene's windows get proposals too (training and the fixed
    validation windows), and stage 1 stays as it started."""
    from tcsatmvs.engine.network import TCSatMVS
    from tcsatmvs.engine.network.weights import load_model, save_model
    from tcsatmvs.engine.pipeline.proposals import gccc_proposer

    d, meta, _ = scene
    start = tmp_path / "start.pt"
    torch.manual_seed(7)
    save_model(TCSatMVS(), str(start))
    shapes, gccc = [], gccc_proposer()

    def proposer(views, rpcs, hr):
        shapes.append(tuple(views[0].shape[-2:]))
        return gccc(views, rpcs, hr)

    real = ((tuple(_views(d)), tuple(meta["height_range_m"])),)
    cfg = TrainConfig(str(whu), str(tmp_path / "run"), epochs=1, iterations=1, crop_hw=(64, 128),
                      val_samples=1, real_scenes=real, init_weights=str(start), proposal="gccc")
    log = train(cfg, proposer=proposer)["log"]
    assert np.isfinite(log[0]["train_selfsup"]) and np.isfinite(log[0]["val_photometric"])
    # 1 labelled step + 1 real step + 1 labelled validation sample + 4 fixed real windows
    assert len(shapes) == 7 and shapes.count(tuple(cfg.real_window)) >= 6
    a, b = load_model(str(start))[0].state_dict(), load_model(str(tmp_path / "run" / "last.pt"))[0].state_dict()
    assert all(torch.equal(a[n], b[n]) for n in a if n.startswith(("features.", "reg1.")))
