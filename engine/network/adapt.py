"""Self-supervised adaptation of the network to the views it is about to match.

The shipped weights are trained on synthetic scenes (and one real Pléiades pair,
self-supervised): a new sensor, season or landscape differs from all of them.  Before the
height maps are estimated, the network can be fine-tuned for a few hundred iterations on random
windows of the very views it will match, with the photometric loss of :mod:`.selfsup` (each
source warped through the RPCs at the predicted heights must look like the reference; no
reference heights are needed) — test-time adaptation, as self-supervised MVS does per scene
(Khot et al. 2019). Our choices, where the paper (which trains with ground truth only) is silent:

* RMSprop as in training (Eq. 10–11's recipe), at :data:`LEARNING_RATE` = 5e-5, 1/20 of the
  paper's starting rate: enough to move the features in 300 iterations, not enough to unlearn
  the synthetic heights (no labelled sample anchors them here, unlike ``train --real``);
* 128 x 256 windows (the CPU training crops), any view as reference;
* each window's height range narrowed by the caller (the pipeline's GCCC probe) as at
  inference, so that a kilometre-wide RPC range does not train the network on ranges it never
  searches.

What it buys, measured on real and synthetic views: docs/network.md, "Adapting the network to
the views".

Shapes: images (1, 1, H, W) standardised per window; heights metres; pixel convention RPC native.
"""
from __future__ import annotations

import random
import time
from typing import Callable, Optional, Sequence

from ..errors import TrainingError
from ..progress import Progress
from .selfsup import UnlabelledScene, mean_sample_loss, sample_loss
from .train import TrainConfig

#: RMSprop learning rate of the adaptation (see the module docstring)
LEARNING_RATE = 5e-5
#: reference window (rows, cols) of each iteration
CROP = (128, 256)
#: weight of the photometric loss and of its smoothness term, as in training
SELFSUP_WEIGHT = TrainConfig.selfsup_weight
SMOOTH_WEIGHT = TrainConfig.smooth_weight
#: fixed windows on which the loss is reported before and after
CHECK_WINDOWS = 4
#: iterations the adaptation accepts at most
MAX_ITERATIONS = 100_000




def _windows(scene: UnlabelledScene, n: int, rng: random.Random, device: str, narrow):
    """``n`` samples (views, rpcs, height_range), the range narrowed by ``narrow`` when given."""
    out = []
    for _ in range(n):
        v, r, h = scene.sample(CROP, rng, device)
        if narrow is not None:
            h = narrow([t[0, 0].cpu().numpy() for t in v], r, h)
        out.append((v, r, h))
    return out


def adapt_model(model, views: Sequence, height_range: tuple[float, float], iterations: int,
                device: str = "cpu",
                narrow: Optional[Callable[[list, list, tuple], tuple]] = None,
                lr: float = LEARNING_RATE, seed: int = 0,
                progress: "Optional[Progress | Callable[[float, str], None]]" = None,
                is_canceled: Optional[Callable[[], bool]] = None, check_windows: int = CHECK_WINDOWS) -> dict:
    """Fine-tune ``model`` (a :class:`.TCSatMVS`, in place; left in eval mode) on ``views``.

    Args:
        views: two or more :class:`..views.View` (RPCs attached), each at least 64 x 64 px.
        height_range: (min, max) metres of the scene's surface.
        iterations: optimiser steps (≥ 1), one random window each.
        narrow: ``narrow(images, rpcs, (lo, hi)) → (lo, hi)`` for each window (the probe), optional.
        seed: windows are drawn from ``random.Random(seed)``: the same call adapts the same way.
        progress, is_canceled: a :class:`..progress.Progress`, or the two callbacks; a
            cancellation stops between iterations (the summary says ``canceled``).
        check_windows: how many fixed windows the loss before and after is reported on.
    Returns:
        {"iterations": steps done, "seconds", "loss_before", "loss_after" (mean photometric loss
        of ``check_windows`` fixed windows), "canceled", "learning_rate"}.
    """
    import torch

    progress = Progress.of(progress, is_canceled)
    if not isinstance(iterations, int) or not 1 <= iterations <= MAX_ITERATIONS:
        raise TrainingError(f"adaptation iterations must be an integer in 1..{MAX_ITERATIONS}, "
                              f"got {iterations!r}")
    try:
        scene = UnlabelledScene.of_views(views, height_range)
    except TrainingError as exc:
        raise TrainingError(f"cannot adapt the network to these views: {exc}") from exc
    t0 = time.perf_counter()
    check = _windows(scene, int(check_windows), random.Random(seed + 1), device, narrow)
    before = mean_sample_loss(model, check, SMOOTH_WEIGHT)
    rng = random.Random(seed)
    opt = torch.optim.RMSprop(model.parameters(), lr=lr)
    model.train()
    done, canceled = 0, False
    try:
        for k in range(iterations):
            if progress.canceled():
                canceled = True
                break
            (sample,) = _windows(scene, 1, rng, device, narrow)
            loss = sample_loss(model, sample, SMOOTH_WEIGHT)[0]
            opt.zero_grad()
            (SELFSUP_WEIGHT * loss).backward()
            opt.step()
            done += 1
            progress(done / iterations, f"adapting to the views: iteration {done}/{iterations}, "
                                        f"photometric loss {float(loss.detach()):.3f}")
    finally:
        model.eval()
    after = mean_sample_loss(model, check, SMOOTH_WEIGHT) if done else before
    return {"iterations": done, "seconds": round(time.perf_counter() - t0, 2), "loss_before": round(before, 4),
            "loss_after": round(after, 4), "canceled": canceled, "learning_rate": lr}
