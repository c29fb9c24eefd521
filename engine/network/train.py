"""Training TC-SatMVS on WHU-TLC-format folders (the paper's recipe, section 3.1).

RMSprop, learning rate 1e-3, 25 epochs, halved after epochs 6, 8 and 12 (the
scheduler steps once per epoch), batch 1, loss Eq. (10–11).  Every epoch is
validated on the ``test`` split with the height-map metrics (MAE, RMSE,
< 2.5 m, < 7.5 m), logged to ``log.csv`` / ``log.json`` with ``curves.png``,
and checkpointed (``checkpoint.pt``, resumable; ``best.pt`` and ``last.pt``
are plain weights files for :func:`load_model`).

For CPUs the reference can be cut into random ``crop_hw`` windows of each
sample (its RPC cropped with it; each source keeps the window its rays reach)
and an epoch can be limited to ``iterations`` samples.
"""
from __future__ import annotations

import csv
import dataclasses
import json
import math
import os
import random
import time
from typing import Callable, Optional, Sequence

import numpy as np

from ..accuracy.metrics import heightmap_metrics
from ..atomic import atomic_output, atomic_write_text
from ..datasets.whu_tlc import CROP_HW, WHUTLCDataset, rpc_from_vector
from ..device import resolve_device
from ..errors import EngineError, ModelError, TrainingError
from ..progress import Progress
from ..rpc.windows import reach_window
from .augment import Photometric
from .loss import STAGE_WEIGHTS, tcsatmvs_loss
from .model import TCSatMVS
from .selfsup import mean_sample_loss, parse_scenes, sample_loss
from .weights import load_model, save_model

#: proposer(views, rpcs, (lo, hi)) → (H, W) heights (metres, NaN = none) of the reference of one
#: sample: views as :func:`prepare_sample` gives them ((1, 1, H_v, W_v) tensors, reference first),
#: their RPCs cropped to them
Proposer = Callable[[Sequence, Sequence, tuple], np.ndarray]
#: Eq. (11)'s stage weights when stage 2 alone trains on proposals
STAGE2_ONLY = (0.0, 2.0)


@dataclasses.dataclass
class TrainConfig:
    data_root: str                      # WHU-TLC-format folder with train/ (and test/ for validation)
    out_dir: str                        # logs, checkpoints, weights
    epochs: int = 25
    lr: float = 1e-3
    milestones: tuple = (6, 8, 12)      # epochs after which the learning rate is halved
    lr_gamma: float = 0.5
    iterations: Optional[int] = None    # samples per epoch (None: the whole train split)
    crop_hw: Optional[tuple] = None     # random reference window (rows, cols); None: whole sample
    val_samples: Optional[int] = None   # validation samples per epoch (None: the whole test split)
    seed: int = 0
    device: str = "auto"
    augment: bool = True
    resume: bool = True
    planes: tuple = (32, 8)
    #: the regularizers' GRU width at their finest scale, stage 1 and 2 (the paper leaves it open:
    #: 8/8, 369,614 parameters, is the shipped model; 12/12 has 603,310, the paper's 624,546 nearest)
    reg_base: tuple = (8, 8)
    init_weights: Optional[str] = None  # start from these weights (fine-tuning); ignored on resume
    # unlabelled real scenes for self-supervised fine-tuning (selfsup.py): ((paths…), (min, max) m) each;
    # every iteration then adds one real window (crop_hw, or 384 x 768) to the labelled sample
    real_scenes: tuple = ()
    selfsup_weight: float = 5.0         # weight of the photometric loss beside Eq. (11)
    smooth_weight: float = 0.02         # edge-aware smoothness inside the photometric loss
    #: the proposals stage 2 learns to refine (issue 35's "the classical matcher proposes, the
    #: network refines"): None = the paper's two stages; a name ("gccc") = the proposer that
    #: :func:`train` is given; then only stage 2's regularizer trains (the features and stage 1
    #: frozen, in eval mode) and only stage 2's loss counts
    proposal: Optional[str] = None

    @property
    def real_window(self) -> tuple:
        """(rows, cols) of the real views' windows: ``crop_hw``, or a whole WHU-TLC sample's size."""
        return self.crop_hw or CROP_HW


def pick_device(name: str) -> str:
    """auto, cpu or cuda (:func:`..device.resolve_device`; a GPU index is not taken here)."""
    if name not in ("auto", "cpu", "cuda"):
        raise TrainingError(f"device must be auto, cpu or cuda, got {name!r}")
    return resolve_device(name)


def seed_everything(seed: int) -> None:
    import torch

    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def prepare_sample(item: dict, crop_hw: Optional[tuple], rng: random.Random, device: str):
    """Tensors for one forward pass: (images, rpcs, height_range, height, mask) on ``device``.

    With ``crop_hw`` the reference is cut to a random window (a multiple of 4 from the
    origin, so that the 1/4 truth stays aligned) and each source to what that window reaches.
    """
    imgs = item["images"]
    rpcs = [rpc_from_vector(r.numpy()) for r in item["rpcs"]]
    lo, hi = (float(v) for v in item["height_range"])
    H, W = imgs.shape[-2:]
    height = {k: v for k, v in item["height"].items()}
    mask = {k: v for k, v in item["mask"].items()}
    views = [imgs[v:v + 1] for v in range(imgs.shape[0])]
    if crop_hw is not None and (crop_hw[0] < H or crop_hw[1] < W):
        h, w = min(crop_hw[0], H), min(crop_hw[1], W)
        r0 = 4 * rng.randrange(0, (H - h) // 4 + 1)
        c0 = 4 * rng.randrange(0, (W - w) // 4 + 1)
        new_views, new_rpcs = [views[0][..., r0:r0 + h, c0:c0 + w]], [rpcs[0].crop(c0, r0, w, h)]
        for img, rpc in zip(views[1:], rpcs[1:]):
            a, c, ww, hh = reach_window(rpcs[0], rpc, r0, c0, h, w, (lo, hi), (H, W))
            new_views.append(img[..., c:c + hh, a:a + ww])
            new_rpcs.append(rpc.crop(a, c, ww, hh))
        views, rpcs = new_views, new_rpcs
        height = {"full": height["full"][r0:r0 + h, c0:c0 + w],
                  "stage1": height["stage1"][r0 // 4:(r0 + h + 3) // 4, c0 // 4:(c0 + w + 3) // 4]}
        mask = {"full": mask["full"][r0:r0 + h, c0:c0 + w],
                "stage1": mask["stage1"][r0 // 4:(r0 + h + 3) // 4, c0 // 4:(c0 + w + 3) // 4]}
    views = [v.to(device) for v in views]
    height = {k: height[k].to(device) for k in ("full", "stage1")}
    mask = {k: mask[k].to(device) for k in ("full", "stage1")}
    return views, rpcs, (lo, hi), height, mask


def proposal_of(proposer: Optional[Proposer], views, rpcs, hr, device: str):
    """The (H, W) float32 tensor of ``proposer``'s heights for a sample, or None without one."""
    import torch

    if proposer is None:
        return None
    return torch.as_tensor(np.asarray(proposer(views, rpcs, hr), np.float32), device=device)


def training_mode(model: TCSatMVS, proposer: Optional[Proposer]) -> None:
    """``model.train()``, with the features and stage 1 kept frozen when stage 2 alone trains."""
    model.train()
    if proposer is not None:
        frozen_for_proposals(model)


def frozen_for_proposals(model: TCSatMVS) -> list:
    """Freeze the features and stage 1 (no gradients; eval mode, so their batch norms keep their
    statistics) and return the parameters left to train: stage 2's regularizer's."""
    for part in (model.features, model.reg1):
        part.requires_grad_(False)
        part.eval()
    return [p for p in model.parameters() if p.requires_grad]


def validate(model: TCSatMVS, dataset, n: Optional[int], device: str, proposer: Optional[Proposer] = None) -> dict:
    """Mean height-map metrics (stage 2, full resolution) over ``n`` samples spread evenly
    through the split (all when ``n`` is None), with ``proposer``'s proposals when given."""
    import torch

    model.eval()
    rows = []
    with torch.no_grad():
        count = len(dataset) if n is None else min(n, len(dataset))
        for i in sorted({int(round(v)) for v in np.linspace(0, len(dataset) - 1, count)}):
            views, rpcs, hr, height, mask = prepare_sample(dataset[i], None, random.Random(0), device)
            out = model(views, rpcs, hr, proposal=proposal_of(proposer, views, rpcs, hr, device))
            truth = height["full"].cpu().numpy()
            rows.append(heightmap_metrics(out["height"].cpu().numpy(), truth, mask["full"].cpu().numpy()))
    training_mode(model, proposer)
    keys = ("mae", "rmse", "within_2_5m", "within_7_5m")
    return {k: float(np.mean([r[k] for r in rows])) for k in keys} if rows else {}


def validate_real(model: TCSatMVS, scenes, crop_hw: tuple, device: str, n: int = 4,
                  smooth_weight: float = 0.02, proposer: Optional[Proposer] = None) -> float:
    """Mean photometric loss (selfsup.py) of ``n`` fixed windows of each real scene (the same
    windows every epoch: a seeded generator of its own); with ``proposer``, stage 2's alone,
    refining its proposals."""
    rng = random.Random(12345)
    samples = [scene.sample(crop_hw, rng, device) for scene in scenes for _ in range(n)]
    if proposer is None:
        return mean_sample_loss(model, samples, smooth_weight)
    proposals = [proposal_of(proposer, v, r, h, device) for v, r, h in samples]
    return mean_sample_loss(model, samples, smooth_weight, proposals, STAGE2_ONLY)


def plot_curves(log: list[dict], path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ep = [r["epoch"] for r in log]
    real = any("train_selfsup" in r for r in log)
    fig, ax = plt.subplots(1, 4 if real else 3, figsize=(16 if real else 12, 3.4))
    ax[0].plot(ep, [r["train_loss"] for r in log], "o-")
    ax[0].set(title="training loss (Eq. 11)", xlabel="epoch")
    for k, lab in (("val_mae", "MAE"), ("val_rmse", "RMSE")):
        ax[1].plot(ep, [r.get(k, math.nan) for r in log], "o-", label=lab)
    ax[1].set(title="validation (m)", xlabel="epoch")
    ax[1].legend()
    for k, lab in (("val_within_2_5m", "< 2.5 m"), ("val_within_7_5m", "< 7.5 m")):
        ax[2].plot(ep, [100 * r.get(k, math.nan) for r in log], "o-", label=lab)
    ax[2].set(title="validation share (%)", xlabel="epoch")
    ax[2].legend()
    if real:  # self-supervised runs: the photometric loss of the real views (selfsup.py)
        for k, lab in (("train_selfsup", "training"), ("val_photometric", "fixed windows")):
            ax[3].plot(ep, [r.get(k, math.nan) for r in log], "o-", label=lab)
        ax[3].set(title="real views: photometric loss", xlabel="epoch")
        ax[3].legend()
    fig.tight_layout()
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=90, format="png")
    plt.close(fig)


def _write_logs(out_dir: str, log: list[dict]) -> None:
    atomic_write_text(os.path.join(out_dir, "log.json"), json.dumps(log, indent=1))
    keys = list(dict.fromkeys(k for r in log for k in r))
    with atomic_output(os.path.join(out_dir, "log.csv")) as tmp:
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, keys)
            w.writeheader()
            w.writerows(log)
    plot_curves(log, os.path.join(out_dir, "curves.png"))


def _datasets(cfg: TrainConfig):
    """(train split, test split or None, real scenes) of the configuration, checked."""
    try:
        train_set = WHUTLCDataset(cfg.data_root, "train",
                                  augment=Photometric(cfg.seed) if cfg.augment else None)
    except EngineError as exc:
        raise TrainingError(f"training data: {exc}") from exc
    try:
        val_set = WHUTLCDataset(cfg.data_root, "test")
    except EngineError:
        val_set = None  # no test split: no validation, the training loss picks best.pt
    if cfg.epochs < 1:
        raise TrainingError(f"epochs must be ≥ 1, got {cfg.epochs}")
    real = parse_scenes([list(p) for p, _ in cfg.real_scenes], [r for _, r in cfg.real_scenes])
    if real and not cfg.selfsup_weight > 0:
        raise TrainingError(f"selfsup_weight must be > 0 with real scenes, got {cfg.selfsup_weight}")
    return train_set, val_set, real


def _initial_weights(model: TCSatMVS, path: str, device: str) -> None:
    """Load ``path`` into ``model`` (fine-tuning), which must have the same configuration."""
    try:
        init, _ = load_model(path, device)
    except ModelError as exc:
        raise TrainingError(f"initial weights: {exc}") from exc
    if init.config != model.config:
        raise TrainingError(f"{path}: weights of another configuration ({init.config})")
    model.load_state_dict(init.state_dict())
    model.train()


@dataclasses.dataclass
class _State:
    """What a checkpoint holds besides the weights: the log, the epochs done, the best score and
    the two generators (labelled samples and crops; real scenes and their windows)."""

    log: list
    start_epoch: int
    best: float
    rng: random.Random
    real_rng: random.Random


def _resume(ckpt_path: str, model, opt, sched, state: _State, device: str) -> None:
    import torch

    ck = torch.load(ckpt_path, map_location=device, weights_only=True)
    model.load_state_dict(ck["model"])
    opt.load_state_dict(ck["optimizer"])
    sched.load_state_dict(ck["scheduler"])
    state.log, state.start_epoch, state.best = ck["log"], ck["epoch"], ck["best"]
    state.rng.setstate(ck["py_rng"])
    if "real_rng" in ck:
        state.real_rng.setstate(ck["real_rng"])
    torch.set_rng_state(ck["torch_rng"])


def _save_epoch(cfg: TrainConfig, model, opt, sched, state: _State, row: dict, device: str) -> None:
    """Weights (last.pt, best.pt when better), the resumable checkpoint and the logs of an epoch."""
    import torch

    state.log.append(row)
    score = row.get("val_mae", row["train_loss"])
    meta = {"epoch": row["epoch"], "config": {k: (list(v) if isinstance(v, tuple) else v)
                                              for k, v in dataclasses.asdict(cfg).items()},
            "device": device, "validation": {k: v for k, v in row.items() if k.startswith("val_")}}
    save_model(model, os.path.join(cfg.out_dir, "last.pt"), meta)
    if score < state.best:
        state.best = score
        save_model(model, os.path.join(cfg.out_dir, "best.pt"), meta)
    with atomic_output(os.path.join(cfg.out_dir, "checkpoint.pt")) as tmp:
        torch.save({"model": model.state_dict(), "optimizer": opt.state_dict(),
                    "scheduler": sched.state_dict(), "log": state.log, "epoch": row["epoch"], "best": state.best,
                    "py_rng": state.rng.getstate(), "real_rng": state.real_rng.getstate(),
                    "torch_rng": torch.get_rng_state()}, tmp)
    _write_logs(cfg.out_dir, state.log)


def _run_epoch(cfg: TrainConfig, model, opt, train_set, real, state: _State, epoch: int, n_iter: int,
               device: str, progress: Progress, proposer: Optional[Proposer] = None) -> tuple[list, list, bool]:
    """One epoch's optimiser steps: (labelled losses, real-view losses, canceled). ``progress``
    covers the epoch; a cancellation stops between steps."""
    training_mode(model, proposer)
    if cfg.augment:  # per-epoch seed: a resumed run draws what an uninterrupted one would
        train_set.augment = Photometric(cfg.seed + 1000 * (epoch + 1))
    order = list(range(len(train_set)))
    state.rng.shuffle(order)
    order = (order * (n_iter // max(len(order), 1) + 1))[:n_iter]
    losses, real_losses = [], []
    for idx in order:
        if progress.canceled():
            return losses, real_losses, True
        views, rpcs, hr, height, mask = prepare_sample(train_set[idx], cfg.crop_hw, state.rng, device)
        out = model(views, rpcs, hr, proposal=proposal_of(proposer, views, rpcs, hr, device))
        loss, _ = tcsatmvs_loss(out, height, mask, STAGE2_ONLY if proposer is not None else STAGE_WEIGHTS)
        opt.zero_grad()
        loss.backward()
        if real:  # gradients of the two samples add up; one graph in memory at a time
            scene = state.real_rng.choice(real)
            v, r, h = sample = scene.sample(cfg.real_window, state.real_rng, device)
            ss, _ = sample_loss(model, sample, cfg.smooth_weight, proposal_of(proposer, v, r, h, device),
                                STAGE2_ONLY if proposer is not None else STAGE_WEIGHTS)
            (cfg.selfsup_weight * ss).backward()
            real_losses.append(float(ss.detach()))
        opt.step()
        losses.append(float(loss.detach()))
        progress(len(losses) / n_iter, f"epoch {epoch + 1}/{cfg.epochs} iteration {len(losses)}/{n_iter} "
                                       f"loss {losses[-1]:.3f}")
    return losses, real_losses, False


def train(cfg: TrainConfig, progress: "Optional[Progress | Callable[[float, str], None]]" = None,
          is_canceled: Optional[Callable[[], bool]] = None, proposer: Optional[Proposer] = None) -> dict:
    """Train (or resume) and return a summary (epochs done, best validation, files, timings).

    Cancellation stops between iterations; the checkpoint of the last finished epoch is kept.
    ``proposer`` (:data:`Proposer`, needed exactly when ``cfg.proposal`` names one): stage 2
    alone trains, refining its proposals.
    """
    import torch

    if (cfg.proposal is None) != (proposer is None):
        raise TrainingError(f"proposal {cfg.proposal!r} needs a proposer, and a proposer a proposal name"
                            if cfg.proposal else "a proposer was given without TrainConfig.proposal")
    progress = Progress.of(progress, is_canceled)
    device = pick_device(cfg.device)
    train_set, val_set, real = _datasets(cfg)
    os.makedirs(cfg.out_dir, exist_ok=True)
    seed_everything(cfg.seed)
    model = TCSatMVS(planes=cfg.planes, reg_base=cfg.reg_base).to(device)
    if cfg.init_weights:
        _initial_weights(model, cfg.init_weights, device)
    params = frozen_for_proposals(model) if proposer is not None else list(model.parameters())
    opt = torch.optim.RMSprop(params, lr=cfg.lr)
    sched = torch.optim.lr_scheduler.MultiStepLR(opt, milestones=list(cfg.milestones), gamma=cfg.lr_gamma)
    ckpt_path = os.path.join(cfg.out_dir, "checkpoint.pt")
    # sample order and crop windows; real scenes and their windows
    state = _State([], 0, math.inf, random.Random(cfg.seed), random.Random(cfg.seed + 7))
    if cfg.resume and os.path.exists(ckpt_path):
        _resume(ckpt_path, model, opt, sched, state, device)
    n_iter = len(train_set) if cfg.iterations is None else int(cfg.iterations)
    total = max(1, (cfg.epochs - state.start_epoch) * n_iter)
    done = 0
    t_start = time.perf_counter()
    canceled = False
    for epoch in range(state.start_epoch, cfg.epochs):
        t_ep = time.perf_counter()
        stage = progress.sub(done / total, (done + n_iter) / total)
        losses, real_losses, canceled = _run_epoch(cfg, model, opt, train_set, real, state, epoch, n_iter,
                                                   device, stage, proposer)
        done += len(losses)
        if canceled:
            break
        sched.step()
        row = {"epoch": epoch + 1, "lr": opt.param_groups[0]["lr"] / 1.0,
               "train_loss": float(np.mean(losses)), "seconds": time.perf_counter() - t_ep,
               "iterations": len(losses)}
        if real:
            row["train_selfsup"] = float(np.mean(real_losses))
            row["val_photometric"] = validate_real(model, real, cfg.real_window, device,
                                                   smooth_weight=cfg.smooth_weight, proposer=proposer)
        if val_set is not None:
            row.update({f"val_{k}": v for k, v in validate(model, val_set, cfg.val_samples, device,
                                                            proposer).items()})
        _save_epoch(cfg, model, opt, sched, state, row, device)
    wall = time.perf_counter() - t_start
    return {"epochs_done": len(state.log), "canceled": canceled, "best_score": state.best, "log": state.log,
            "device": device, "seconds": wall,
            "iterations_per_second": done / wall if wall > 0 else 0.0,
            "files": {k: os.path.join(cfg.out_dir, f) for k, f in
                      (("best", "best.pt"), ("last", "last.pt"), ("checkpoint", "checkpoint.pt"),
                       ("log_csv", "log.csv"), ("log_json", "log.json"), ("curves", "curves.png"))}}
