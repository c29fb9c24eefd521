"""The TC-SatMVS network: blocks, RPC warping, cost, regression, loss, weights, training."""
import json
import os
import random

import numpy as np
import pytest
import torch

from tcsatmvs.engine.datasets import WHUTLCDataset, rpc_from_vector
from tcsatmvs.engine.errors import ModelError
from tcsatmvs.engine.network import TCSatMVS, load_model, save_model
from tcsatmvs.engine.network.blocks import ContextualAttention, ConvGRUCell
from tcsatmvs.engine.network.features import FeatureNet
from tcsatmvs.engine.network.loss import tcsatmvs_loss
from tcsatmvs.engine.network.model import regress, stage2_range
from tcsatmvs.engine.network.regularization import RecurrentRegularizer
from tcsatmvs.engine.network.train import TrainConfig, prepare_sample, train
from tcsatmvs.engine.network.warping import PairWarp, upsample_strided, variance_cost

PAPER_PARAMETERS = 624_546


def test_size_within_the_papers_count_and_file_limit(tmp_path):
    m = TCSatMVS()
    counts = m.parameter_counts()
    print(counts)
    assert counts["total"] == sum(v for k, v in counts.items() if k != "total")
    assert counts["total"] <= PAPER_PARAMETERS
    save_model(m, str(tmp_path / "w.pt"))
    assert os.path.getsize(tmp_path / "w.pt") <= 2.6e6
    uses = {type(mod).__name__ for mod in m.modules()}
    assert {"PixelShuffle", "ContextualAttention", "ConvGRUCell"} <= uses
    assert "ConvTranspose2d" not in uses
    assert any(isinstance(mod, torch.nn.Conv2d) and mod.groups > 1 for mod in m.modules())


def test_feature_shapes_on_odd_sizes():
    f = FeatureNet().eval()
    with torch.no_grad():
        c, d = f(torch.randn(1, 1, 101, 70))
    assert c.shape == (1, 32, 26, 18) and d.shape == (1, 8, 101, 70)


def test_contextual_attention_is_local():
    torch.manual_seed(0)
    blk = ContextualAttention(16).eval()
    x = torch.randn(1, 16, 20, 20)
    y = x.clone()
    y[..., 0, 0] += 10.0  # changes reach at most the 3 x 3 key window plus the 3 x 3 value window
    with torch.no_grad():
        d = (blk(x) - blk(y)).abs().sum(1)[0]
    assert d[0:3, 0:3].max() > 0 and float(d[5:, :].max()) == 0.0 and float(d[:, 5:].max()) == 0.0


def test_gru_keeps_state_and_regularizer_accepts_a_generator():
    cell = ConvGRUCell(4, 6)
    h = cell(torch.randn(1, 4, 8, 8), None)
    assert h.shape == (1, 6, 8, 8) and h.abs().max() < 1
    reg = RecurrentRegularizer(4)
    out = reg(torch.randn(1, 4, 10, 14) for _ in range(5))
    assert out.shape == (1, 5, 10, 14)


def _crop(whu, index=0):
    ds = WHUTLCDataset(str(whu), "train")
    item = ds[index]
    return item, [rpc_from_vector(r.numpy()) for r in item["rpcs"]]


def test_warp_matches_exact_rpc_and_pixel_convention(whu):
    item, rpcs = _crop(whu)
    lo, hi = item["height_range"].tolist()
    for stride in (1, 4):
        hw = (-(-384 // stride), -(-768 // stride))
        w = PairWarp(rpcs[0], rpcs[1], hw, stride, lo, hi, torch.device("cpu"))
        h = torch.rand(1, *hw, dtype=torch.float64) * (hi - lo) + lo
        col, row = w.source_pixels(h)
        rr, cc = np.meshgrid(np.arange(hw[0]) * stride, np.arange(hw[1]) * stride, indexing="ij")
        lon, lat = rpcs[0].localize(cc.astype(float), rr.astype(float), h[0].numpy())
        ec, er = rpcs[1].project(lon, lat, h[0].numpy())
        assert np.abs(col[0].numpy() - ec).max() < 1e-4 and np.abs(row[0].numpy() - er).max() < 1e-4
        # a source "feature" holding its own full-resolution column: sampling reads the column back
        hs, ws = -(-384 // stride), -(-768 // stride)
        feat = (torch.arange(ws, dtype=torch.float32) * stride).expand(1, 1, hs, ws).contiguous()
        warped, inside = w.sample(feat, h.float(), stride)
        ok = (inside[0, 0] & (col[0] >= 0) & (col[0] <= (ws - 1) * stride)
              & (row[0] >= 0) & (row[0] <= (hs - 1) * stride))
        assert ok.float().mean() > 0.5
        err = (warped[0, 0] - col[0].float()).abs()[ok]
        assert float(err.max()) < 2e-3


def test_identity_warp_reproduces_the_reference(whu):
    item, rpcs = _crop(whu)
    lo, hi = item["height_range"].tolist()
    feat = torch.randn(1, 3, 96, 192)
    w = PairWarp(rpcs[0], rpcs[0], (96, 192), 4, lo, hi, torch.device("cpu"))
    warped, inside = w.sample(feat, torch.full((2, 96, 192), 0.5 * (lo + hi)), 4)
    assert bool(inside.all())
    assert float((warped - feat).abs().max()) < 1e-3


def test_variance_cost_is_eq6_and_leaves_out_views_outside():
    ref = torch.randn(1, 4, 5, 6)
    a, b = torch.randn(2, 4, 5, 6), torch.randn(2, 4, 5, 6)
    yes = torch.ones(2, 1, 5, 6, dtype=torch.bool)
    cost = variance_cost(ref, [a, b], [yes, yes])
    stack = torch.stack([ref.expand(2, -1, -1, -1), a, b])
    assert torch.allclose(cost, stack.var(0, unbiased=False), atol=1e-5)
    no = torch.zeros_like(yes)
    cost2 = variance_cost(ref, [a, b], [yes, no])
    assert torch.allclose(cost2, torch.stack([ref.expand(2, -1, -1, -1), a]).var(0, unbiased=False), atol=1e-5)
    # where no source sees a plane the reference is not a perfect match (variance 0) but one
    # against a zero feature; planes some source sees keep Eq. (6)
    part = yes.clone()
    part[1] = False
    cost3 = variance_cost(ref, [a, b], [part, part])
    assert torch.allclose(cost3[0], cost[0])
    assert torch.allclose(cost3[1], (0.25 * ref * ref)[0])
    assert float(cost3[1].min()) >= 0 and float(cost3[1].mean()) > 0.1


def test_regression_expectation_variance_confidence():
    heights = torch.linspace(100, 131, 32)[:, None, None].expand(32, 2, 2)
    logits = torch.full((32, 2, 2), -50.0)
    logits[10, 0, 0] = 50.0          # one-hot at plane 10
    logits[:, 1, 1] = 0.0            # uniform
    h, s, c = regress(logits, heights)
    assert abs(float(h[0, 0]) - 110.0) < 1e-4 and float(s[0, 0]) < 1e-3 and float(c[0, 0]) > 0.999
    assert abs(float(h[1, 1]) - 115.5) < 1e-3
    assert abs(float(s[1, 1]) - float(torch.linspace(100, 131, 32).std(unbiased=False))) < 1e-3
    assert abs(float(c[1, 1]) - 4 / 32) < 1e-4   # planes within 1.5 of index 15.5: 14 … 17
    _, _, c3 = regress(logits, heights, radius=3.0)
    assert abs(float(c3[1, 1]) - 6 / 32) < 1e-4  # within 3 of 15.5: 13 … 18


def test_local_expectation_keeps_the_stronger_of_two_modes():
    heights = torch.linspace(100, 115, 16)[:, None, None].expand(16, 1, 2)
    prob = torch.full((16, 1, 2), 1e-9)
    prob[2, 0, 0], prob[3, 0, 0], prob[12, 0, 0] = 0.45, 0.15, 0.4  # a roof edge: two surfaces
    prob[7, 0, 1] = 1.0                                               # one surface
    logits = prob.log()
    h, s, c = regress(logits, heights)
    assert 105.0 < float(h[0, 0]) < 108.0                  # Eq. (7): between the two, on neither
    hl, sl, cl = regress(logits, heights, local=1)
    assert abs(float(hl[0, 0]) - (102 * 0.45 + 103 * 0.15) / 0.6) < 1e-3   # the stronger mode, interpolated
    assert abs(float(hl[0, 1]) - 107.0) < 1e-4 and abs(float(h[0, 1]) - 107.0) < 1e-4
    assert torch.equal(sl, s) and torch.equal(cl, c)       # σ and confidence: the whole distribution
    h0, _, _ = regress(logits, heights, local=0)
    assert abs(float(h0[0, 0]) - 102.0) < 1e-4             # 0: the most probable plane
    with pytest.raises(ValueError, match="local"):
        regress(logits, heights, local=-1)


def test_upsample_strided_alignment():
    x = torch.arange(4.0).view(1, 1, 1, 4).expand(1, 1, 2, 4)
    up = upsample_strided(x, 4, (5, 16))
    assert torch.allclose(up[0, 0, 0, :13], torch.arange(13.0) / 4) and float(up[0, 0, 0, 15]) == 3.0


def test_stage2_range_is_eq9_per_cell_or_the_union_of_its_neighbours():
    h1 = torch.full((3, 3), 100.0)
    h1[1, 1] = 120.0                                  # one coarse cell caught a tall object
    sig1 = torch.full((3, 3), 1.0)
    c1, half1 = stage2_range(h1, sig1, 1.5, 1.0, 50.0, 1, 4, (12, 12))
    assert torch.allclose(half1, torch.full((12, 12), 1.5))           # λσ, every pixel
    assert abs(float(c1[4, 4]) - 120.0) < 1e-4 and abs(float(c1[0, 0]) - 100.0) < 1e-4
    c3, half3 = stage2_range(h1, sig1, 1.5, 1.0, 50.0, 3, 4, (12, 12))
    low, high = c3 - half3, c3 + half3
    # every pixel's search now spans its neighbours' ranges: the object's and the ground's
    assert float(low.max()) <= 98.5 + 1e-4 and float(high.min()) >= 121.5 - 1e-4
    _, floored = stage2_range(h1, torch.zeros(3, 3), 1.5, 2.0, 50.0, 1, 4, (12, 12))
    assert torch.allclose(floored, torch.full((12, 12), 2.0))         # the floor
    with pytest.raises(ValueError, match="range_window"):
        TCSatMVS(range_window=2)


def test_loss_weights_and_empty_mask():
    out = {"height": torch.zeros(4, 4), "stage1": {"height": torch.zeros(1, 1)}}
    height = {"full": torch.full((4, 4), 3.0), "stage1": torch.full((1, 1), 0.5)}
    mask = {"full": torch.ones(4, 4, dtype=torch.bool), "stage1": torch.ones(1, 1, dtype=torch.bool)}
    loss, parts = tcsatmvs_loss(out, height, mask)
    assert parts == {"stage1": 0.125, "stage2": 2.5}
    assert abs(float(loss) - (0.5 * 0.125 + 2 * 2.5)) < 1e-6
    mask = {k: torch.zeros_like(v) for k, v in mask.items()}
    assert float(tcsatmvs_loss(out, height, mask)[0]) == 0.0


def test_forward_backward_on_a_crop(whu):
    torch.manual_seed(0)
    item = WHUTLCDataset(str(whu), "train")[0]
    views, rpcs, hr, height, mask = prepare_sample(item, (64, 128), random.Random(3), "cpu")
    assert views[0].shape[-2:] == (64, 128) and height["stage1"].shape == (16, 32)
    m = TCSatMVS()
    out = m(views, rpcs, hr)
    assert out["height"].shape == (64, 128) and out["stage1"]["height"].shape == (16, 32)
    assert torch.isfinite(out["height"]).all()
    h1 = out["stage1"]["height"].detach()
    assert float(h1.min()) >= hr[0] - 1e-3 and float(h1.max()) <= hr[1] + 1e-3
    loss, _ = tcsatmvs_loss(out, height, mask)
    loss.backward()
    for name, mod in (("features", m.features), ("reg1", m.reg1), ("reg2", m.reg2)):
        assert any(p.grad is not None and p.grad.abs().sum() > 0 for p in mod.parameters()), name
    with pytest.raises(ValueError, match="2 views"):
        m(views[:1], rpcs[:1], hr)
    with torch.no_grad():  # more stage-2 planes at inference: same stage 1, finite heights
        dense = m(views, rpcs, hr, stage2_planes=16)
    assert torch.equal(dense["stage1"]["height"], out["stage1"]["height"].detach())
    assert dense["height"].shape == (64, 128) and torch.isfinite(dense["height"]).all()
    with pytest.raises(ValueError, match="stage2_planes"):
        m(views, rpcs, hr, stage2_planes=1)
    with torch.no_grad():  # the local expectation changes stage 2's height only, within its planes
        local = m(views, rpcs, hr, local_expectation=1)
    assert torch.equal(local["stage1"]["height"], out["stage1"]["height"].detach())
    assert torch.equal(local["sigma"], out["sigma"].detach())
    assert torch.isfinite(local["height"]).all() and not torch.equal(local["height"], out["height"].detach())


def test_a_proposal_centres_stage_2_on_it(whu):
    """Where a proposal is given stage 2 searches Eq. 9's floor around it, so its heights lie within
    that floor of the proposal; an all-NaN proposal is no proposal."""
    torch.manual_seed(0)
    item = WHUTLCDataset(str(whu), "train")[0]
    views, rpcs, hr, _, _ = prepare_sample(item, (64, 128), random.Random(3), "cpu")
    m = TCSatMVS().eval()
    lo, hi = hr
    floor = 0.5 * (8 - 1) * (hi - lo) / (32 - 1) * 1 / 4  # (planes[1] − 1) / 2 stage-1 intervals / 4
    c = lo + 0.7 * (hi - lo)
    with torch.no_grad():
        plain = m(views, rpcs, hr)
        none = m(views, rpcs, hr, proposal=torch.full((64, 128), float("nan")))
        given = m(views, rpcs, hr, proposal=torch.full((64, 128), c))
    assert torch.equal(none["height"], plain["height"])
    assert float((given["height"] - c).abs().max()) <= floor + 1e-3
    assert float((plain["height"] - c).abs().max()) > floor  # without it, stage 1 decides
    with pytest.raises(ValueError, match="proposal"):
        m(views, rpcs, hr, proposal=torch.zeros(10, 10))


def test_weights_round_trip_and_clear_errors(tmp_path):
    m = TCSatMVS()
    p = tmp_path / "w.pt"
    save_model(m, str(p), {"note": "x"})
    m2, meta = load_model(str(p))
    assert meta == {"note": "x"} and not m2.training
    for a, b in zip(m.state_dict().values(), m2.state_dict().values()):
        assert torch.equal(a, b)
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a torch file")
    with pytest.raises(ModelError, match="bad.pt: not a readable"):
        load_model(str(bad))
    with pytest.raises(ModelError, match="not found"):
        load_model(str(tmp_path / "none.pt"))
    payload = torch.load(p, weights_only=True)
    payload["version"] = 99
    torch.save(payload, tmp_path / "v.pt")
    with pytest.raises(ModelError, match="version 99"):
        load_model(str(tmp_path / "v.pt"))
    payload["version"] = TCSatMVS.VERSION
    key = next(iter(payload["state_dict"]))
    payload["state_dict"][key] = torch.zeros(3)
    torch.save(payload, tmp_path / "s.pt")
    with pytest.raises(ModelError, match="wrong shape"):
        load_model(str(tmp_path / "s.pt"))


def test_training_logs_checkpoints_resumes_and_cancels(whu, tmp_path):
    out = tmp_path / "run"
    cfg = TrainConfig(str(whu), str(out), epochs=1, iterations=2, crop_hw=(64, 128), val_samples=1)
    s = train(cfg)
    assert s["epochs_done"] == 1 and not s["canceled"]
    for f in ("best.pt", "last.pt", "checkpoint.pt", "log.csv", "log.json", "curves.png"):
        assert (out / f).is_file(), f
    log = json.loads((out / "log.json").read_text())
    assert {"train_loss", "val_mae", "val_rmse", "val_within_2_5m", "val_within_7_5m", "lr"} <= set(log[0])
    load_model(str(out / "best.pt"))
    # resume: a second epoch continues from the checkpoint
    cfg.epochs = 2
    s2 = train(cfg)
    assert [r["epoch"] for r in s2["log"]] == [1, 2]
    # cancel: stops at once, the checkpoint of the finished epochs stays
    cfg.epochs = 3
    s3 = train(cfg, is_canceled=lambda: True)
    assert s3["canceled"] and json.loads((out / "log.json").read_text())[-1]["epoch"] == 2
    with pytest.raises(Exception, match="no image/ folder"):
        train(TrainConfig(str(tmp_path / "empty"), str(tmp_path / "o")))


@pytest.mark.slow
def test_stage2_alone_trains_on_proposals(whu, tmp_path):
    """With a proposer only stage 2's regularizer changes (the features and stage 1, batch norms
    included, stay as they started); its proposals reach the forward pass; a proposer and
    ``TrainConfig.proposal`` go together."""
    from tcsatmvs.engine.errors import TrainingError
    from tcsatmvs.engine.pipeline.proposals import gccc_proposer

    start = tmp_path / "start.pt"
    torch.manual_seed(6)
    save_model(TCSatMVS(), str(start))
    calls = []
    gccc = gccc_proposer()

    def proposer(views, rpcs, hr):
        calls.append(tuple(views[0].shape[-2:]))
        return gccc(views, rpcs, hr)

    cfg = TrainConfig(str(whu), str(tmp_path / "p"), epochs=1, iterations=1, crop_hw=(64, 128), val_samples=1,
                      init_weights=str(start), proposal="gccc")
    s = train(cfg, proposer=proposer)
    assert s["epochs_done"] == 1 and calls[0] == (64, 128) and len(calls) == 2  # 1 step, 1 validation sample
    a, _ = load_model(str(start))
    b, meta = load_model(str(tmp_path / "p" / "last.pt"))
    assert meta["config"]["proposal"] == "gccc"
    sa, sb = a.state_dict(), b.state_dict()
    for name in sa:
        same = torch.equal(sa[name], sb[name])
        assert same if name.startswith(("features.", "reg1.")) else True, name
    assert any(not torch.equal(sa[n], sb[n]) for n in sa if n.startswith("reg2."))
    with pytest.raises(TrainingError, match="needs a proposer"):
        train(cfg)
    with pytest.raises(TrainingError, match="without TrainConfig.proposal"):
        train(TrainConfig(str(whu), str(tmp_path / "q"), epochs=1, iterations=1), proposer=proposer)


def test_training_can_start_from_weights(whu, tmp_path):
    from tcsatmvs.engine.errors import TrainingError

    start = tmp_path / "start.pt"
    torch.manual_seed(5)
    save_model(TCSatMVS(), str(start))
    cfg = TrainConfig(str(whu), str(tmp_path / "ft"), epochs=1, iterations=1, crop_hw=(64, 128),
                      val_samples=1, init_weights=str(start), lr=1e-9)
    train(cfg)
    a, _ = load_model(str(start))
    b, _ = load_model(str(tmp_path / "ft" / "last.pt"))
    conv = "features.enc1.0.0.weight"  # a learning rate of 1e-9: the start survives one step
    assert torch.allclose(a.state_dict()[conv], b.state_dict()[conv], atol=1e-6)
    with pytest.raises(TrainingError, match="initial weights"):
        train(TrainConfig(str(whu), str(tmp_path / "x"), epochs=1, init_weights=str(tmp_path / "none.pt")))


def test_shape_checks_name_the_argument():
    from tcsatmvs.engine.network.model import regress
    from tcsatmvs.engine.network.shapes import check_shape

    sizes = check_shape(torch.zeros(1, 1, 8, 16), "1 1 H W", "ref")
    assert sizes == {"H": 8, "W": 16}
    with pytest.raises(ValueError, match=r"ref must have shape \(1, 1, H, W\), got \(2, 1, 8, 16\)"):
        check_shape(torch.zeros(2, 1, 8, 16), "1 1 H W", "ref")
    with pytest.raises(ValueError, match="dimension 1 is 9, expected H = 8"):
        check_shape(torch.zeros(4, 9, 16), "D H W", "heights", sizes)
    with pytest.raises(ValueError, match="heights must have shape"):
        regress(torch.zeros(4, 8, 16), torch.zeros(4, 8, 15))
    model = TCSatMVS()
    with pytest.raises(ValueError, match=r"images\[1\] must have shape \(1, 1, H, W\)"):
        model([torch.zeros(1, 1, 32, 32), torch.zeros(32, 32)], [None, None], (0.0, 10.0))
