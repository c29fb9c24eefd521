"""TC-SatMVS (Zhao et al., Remote Sensing 2024, section 2): two-stage coarse-to-fine heights.

Stage 1 sweeps ``planes[0]`` fronto-parallel height planes over the whole
height range on the 1/4 grid with 32-channel features; stage 2 sweeps
``planes[1]`` per-pixel planes over [h̃ − λσ, h̃ + λσ] (Eq. 9) at full
resolution with 8-channel features.  Each stage: RPC warping (2.2.1),
variance cost (Eq. 6), recurrent GRU regularization (2.3), softmax over
height, expectation (Eq. 7) and variance (Eq. 8) of the height.

Shapes: images (1, 1, H_v, W_v) standardised, reference first; heights in
metres (ellipsoidal); outputs (H, W) on the reference grid (stage 1: the 1/4
grid, pixel i = full pixel 4i).  Batch size 1, as the paper trains.
"""
from __future__ import annotations

from typing import Optional, Sequence

import torch
from torch import nn
from torch.nn import functional as F

from ..rpc import RPCModel
from .features import FeatureNet
from .regularization import RecurrentRegularizer
from .shapes import check_shape
from .warping import PairWarp, plane_heights, strided_shape, upsample_strided, variance_cost

STRIDES = (4, 1)
#: planes either side of the expected index whose probability mass is the confidence (MVSNet's)
CONFIDENCE_RADIUS = 1.5


def regress(logits: torch.Tensor, heights: torch.Tensor, radius: float = CONFIDENCE_RADIUS,
            local: Optional[int] = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Softmax over planes, Eq. (7) expectation, Eq. (8) variance, and a confidence.

    logits, heights: (D, H, W). Returns (height, sigma, confidence), each (H, W); the confidence
    is the probability mass of the planes within ``radius`` planes of the expected index (MVSNet's
    photometric confidence, over 4 planes when they exist), in [0, 1].

    ``local`` (inference only; None = Eq. 7 as trained): the height is the expectation over the
    planes within ``local`` planes of the most probable one, renormalised. Where the distribution
    has two modes (a roof edge, a tree crown over the ground) Eq. (7) returns a height between
    them that belongs to neither surface; the local expectation keeps the stronger one and still
    interpolates between planes. σ (Eq. 8) and the confidence stay those of the whole distribution.
    """
    check_shape(heights, "D H W", "heights", check_shape(logits, "D H W", "logits"))
    prob = torch.softmax(logits, dim=0)
    h = (prob * heights).sum(0)                                  # Eq. (7)
    var = (prob * (heights - h[None]) ** 2).sum(0)               # Eq. (8)
    index = torch.arange(prob.shape[0], dtype=prob.dtype, device=prob.device)[:, None, None]
    idx = (prob * index).sum(0)
    conf = (prob * ((index - idx[None]).abs() <= radius)).sum(0)
    if local is not None:  # after Eq. (8) and the confidence, which keep the whole distribution
        if local < 0:
            raise ValueError(f"local must be a number of planes ≥ 0, got {local}")
        w = prob * ((index - prob.argmax(0)[None]).abs() <= local)
        h = (w * heights).sum(0) / w.sum(0).clamp_min(torch.finfo(w.dtype).tiny)
    return h, var.clamp_min(0).sqrt(), conf


def stage2_range(h1: torch.Tensor, sig1: torch.Tensor, lam: float, floor: float, max_half: float,
                 window: int, stride: int, full_hw: tuple[int, int]) -> tuple[torch.Tensor, torch.Tensor]:
    """Centre and half-width (metres, full-resolution (H, W)) of the stage-2 search.

    Eq. (9) on the stage-1 grid: [h − λσ, h + λσ], the half-width clamped to [floor, max_half];
    then the union over ``window`` x ``window`` stage-1 cells (1 = none), and both bounds
    upsampled bilinearly to the full grid (:func:`upsample_strided`'s pixel alignment).
    h1, sig1: (h, w) on the 1/``stride`` grid.
    """
    half1 = (lam * sig1).clamp(min=floor, max=max_half)                          # Eq. (9)
    low, high = (h1 - half1)[None, None], (h1 + half1)[None, None]
    if window > 1:  # max_pool2d pads with −inf: border cells take the union of what exists
        low = -F.max_pool2d(-low, window, 1, window // 2)
        high = F.max_pool2d(high, window, 1, window // 2)
    low = upsample_strided(low, stride, full_hw)[0, 0]
    high = upsample_strided(high, stride, full_hw)[0, 0]
    return 0.5 * (low + high), (0.5 * (high - low)).clamp(min=floor, max=max_half)


class TCSatMVS(nn.Module):
    """The network; the default constructor is the paper's configuration.

    Args:
        planes: height planes per stage {32, 8}.
        interval_ratio: plane interval of each stage relative to the finest {4, 1}; it sets the
            smallest stage-2 search (where σ is tiny): (planes[1] − 1) planes of the stage-1
            interval divided by 4 (the paper is silent on a floor; without one a confident
            but wrong stage 1 could never be corrected).
        lam: λ of Eq. (9), 1.5.
        range_window: the stage-2 range of a full-resolution pixel is the union of the Eq. (9)
            ranges of the ``range_window`` x ``range_window`` stage-1 cells (1/4 grid) around
            it, then upsampled bilinearly; 1 = each cell's own range. The paper is silent on
            how the 1/4-grid range reaches full resolution; with 1 an object narrower than a
            coarse cell (a tree, a small roof) that only a neighbouring cell's estimate caught
            lies outside the search of its own pixels (3: chosen on the selection scene,
            docs/network.md).
        channels: feature channels per stage {32, 8}.
        reg_base: GRU channels at the finest scale of each stage's regularizer.
    """

    VERSION = 1

    def __init__(self, planes: Sequence[int] = (32, 8), interval_ratio: Sequence[float] = (4, 1),
                 lam: float = 1.5, channels: Sequence[int] = (32, 8), reg_base: Sequence[int] = (8, 8),
                 range_window: int = 3) -> None:
        super().__init__()
        if range_window < 1 or range_window % 2 == 0:
            raise ValueError(f"range_window must be a positive odd number of cells, got {range_window}")
        self.config = dict(planes=list(planes), interval_ratio=list(interval_ratio), lam=float(lam),
                           channels=list(channels), reg_base=list(reg_base), range_window=int(range_window))
        self.range_window = int(range_window)
        self.planes = tuple(int(p) for p in planes)
        self.ratio = tuple(float(r) for r in interval_ratio)
        self.lam = float(lam)
        self.features = FeatureNet(channels[0], channels[1])
        self.reg1 = RecurrentRegularizer(channels[0], reg_base[0])
        self.reg2 = RecurrentRegularizer(channels[1], reg_base[1])

    # ---------------------------------------------------------------- stages
    def _stage(self, reg, ref_feat, src_feats, warps, heights, stride, radius=CONFIDENCE_RADIUS, local=None):
        def planes():
            for d in range(heights.shape[0]):
                hd = heights[d:d + 1]
                warped, inside = zip(*(w.sample(f, hd, stride) for w, f in zip(warps, src_feats)))
                # channels-last, the regularizer's layout (:class:`.regularization.RecurrentRegularizer`)
                yield variance_cost(ref_feat, warped, inside).contiguous(memory_format=torch.channels_last)
        logits = reg(planes())[0]                                    # (D, H, W)
        return regress(logits, heights, radius, local)

    def forward(self, images: Sequence[torch.Tensor], rpcs: Sequence[RPCModel],
                height_range: tuple[float, float], stage2_planes: Optional[int] = None,
                local_expectation: Optional[int] = None, proposal: Optional[torch.Tensor] = None) -> dict:
        """Height map of ``images[0]`` (the reference) from all views.

        ``stage2_planes`` samples the stage-2 range (Eq. 9, its width and floor unchanged) with
        that many planes instead of the configured ``planes[1]``: the recurrent regularizer runs
        plane by plane, so more planes at inference cost time, not memory (R-MVSNet does the same
        with its depth samples); None = the configuration's. ``local_expectation``: stage 2's
        height is the expectation over that many planes (of its sampling) either side of the most
        probable one (:func:`regress`); None = Eq. (7), as trained. Stage 1 always uses Eq. (7),
        whose σ sets the stage-2 range.

        ``proposal`` (H, W), metres, NaN = none (not in the paper; issue 35's "the classical matcher
        proposes, the network refines"): where finite, stage 2 searches the narrowest range it is
        trained on (Eq. 9's floor) around this height instead of around stage 1's; elsewhere
        stage 1's range (Eq. 9) as usual.

        Returns a dict: ``height`` (H, W) final heights, ``sigma`` and ``confidence`` (H, W),
        ``stage1`` {height, sigma, confidence} on the 1/4 grid.
        """
        first = self.first_stage(images, rpcs, height_range)
        return self.second_stage(first, stage2_planes, local_expectation, proposal)

    def first_stage(self, images: Sequence[torch.Tensor], rpcs: Sequence[RPCModel],
                    height_range: tuple[float, float]) -> dict:
        """The features of every view and stage 1 (fronto-parallel planes over the whole range,
        1/4 grid): what :meth:`second_stage` refines. Two models with the same features and
        stage-1 weights (:meth:`shares_first_stage`) give the same result, which each one's stage 2
        can take (the refining weights froze both)."""
        if len(images) < 2 or len(images) != len(rpcs):
            raise ValueError(f"need ≥ 2 views with one RPC each, got {len(images)} images, {len(rpcs)} RPCs")
        for k, img in enumerate(images):  # each view its own size; batch 1, one band
            check_shape(img, "1 1 H W", f"images[{k}]")
        lo, hi = (float(v) for v in height_range)
        if not hi > lo:
            raise ValueError(f"empty height range [{lo}, {hi}]")
        dev = images[0].device
        full_hw = tuple(images[0].shape[-2:])
        feats = [self.features(img) for img in images]
        coarse = [f[0] for f in feats]
        fine = [f[1] for f in feats]
        # stage 1: fronto-parallel planes over the whole range, 1/4 grid
        s1 = STRIDES[0]
        hw1 = strided_shape(full_hw, s1)
        margin = 0.5 * (hi - lo)
        warps1 = [PairWarp(rpcs[0], r, hw1, s1, lo - margin, hi + margin, dev) for r in rpcs[1:]]
        h1_planes = plane_heights(lo, hi, self.planes[0], hw1, dev)
        h1, sig1, conf1 = self._stage(self.reg1, coarse[0], coarse[1:], warps1, h1_planes, s1)
        return {"fine": fine, "rpcs": list(rpcs), "range": (lo, hi), "full_hw": full_hw, "device": dev,
                "stage1": {"height": h1, "sigma": sig1, "confidence": conf1}}

    def second_stage(self, first: dict, stage2_planes: Optional[int] = None, local_expectation: Optional[int] = None,
                     proposal: Optional[torch.Tensor] = None) -> dict:
        """Stage 2 of :meth:`forward` on a :meth:`first_stage` result (its ``fine`` features, the
        RPCs, the range), with this model's stage-2 weights."""
        lo, hi = first["range"]
        full_hw, dev, rpcs, fine = first["full_hw"], first["device"], first["rpcs"], first["fine"]
        h1, sig1 = first["stage1"]["height"], first["stage1"]["sigma"]
        s1 = STRIDES[0]
        margin = 0.5 * (hi - lo)
        # stage 2: per-pixel planes over the union of neighbouring [h − λσ, h + λσ] (Eq. 9), full resolution
        step1 = (hi - lo) / max(self.planes[0] - 1, 1)
        floor = 0.5 * (self.planes[1] - 1) * step1 * self.ratio[1] / self.ratio[0]
        hu, half = stage2_range(h1.detach(), sig1.detach(), self.lam, floor, 0.5 * (hi - lo),
                                self.range_window, s1, full_hw)
        if proposal is not None:
            check_shape(proposal, "H W", "proposal", {"H": full_hw[0], "W": full_hw[1]})
            given = torch.isfinite(proposal)
            hu = torch.where(given, proposal.to(hu.dtype), hu)
            half = torch.where(given, torch.full_like(half, floor), half)
        n2 = self.planes[1] if stage2_planes is None else int(stage2_planes)
        if n2 < 2:
            raise ValueError(f"stage2_planes must be at least 2, got {n2}")
        t = torch.linspace(-1.0, 1.0, n2, device=dev, dtype=hu.dtype)[:, None, None]
        h2_planes = hu[None] + t * half[None]
        warps2 = [PairWarp(rpcs[0], r, full_hw, 1, lo - margin, hi + margin, dev) for r in rpcs[1:]]
        # the confidence over the same height span whatever the sampling, in trained intervals
        radius = CONFIDENCE_RADIUS * (n2 - 1) / max(self.planes[1] - 1, 1)
        h2, sig2, conf2 = self._stage(self.reg2, fine[0], fine[1:], warps2, h2_planes, 1, radius,
                                      local_expectation)
        return {"height": h2, "sigma": sig2, "confidence": conf2, "stage1": first["stage1"]}

    def shares_first_stage(self, other: "TCSatMVS") -> bool:
        """True when ``other`` has this model's configuration and features and stage-1 weights,
        so that one :meth:`first_stage` serves both."""
        if self.config != other.config:
            return False
        mine = {**self.features.state_dict(prefix="f."), **self.reg1.state_dict(prefix="r.")}
        theirs = {**other.features.state_dict(prefix="f."), **other.reg1.state_dict(prefix="r.")}
        return mine.keys() == theirs.keys() and all(torch.equal(mine[k], theirs[k]) for k in mine)

    # ------------------------------------------------------------ reporting
    def parameter_counts(self) -> dict[str, int]:
        """Trainable parameters per module and in total."""
        out = {name: sum(p.numel() for p in m.parameters()) for name, m in
               (("features", self.features), ("regularizer stage 1", self.reg1),
                ("regularizer stage 2", self.reg2))}
        out["total"] = sum(p.numel() for p in self.parameters())
        return out
