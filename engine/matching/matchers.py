"""The pipeline's matchers behind one interface: GCCC (no weights) and the TC-SatMVS network.

A matcher is called as ``matcher(ref_img, ref_rpc, src_imgs, src_rpcs, (h_lo, h_hi))`` and
returns (height, confidence), (rows, cols) float32, height NaN where it finds none.  It also
says which confidence the fusion's photometric filter keeps (``min_confidence``) and how much
working memory a tile pixel costs (``bytes_per_tile_pixel``, to size tiles).
"""
from __future__ import annotations

import importlib.util
import os
from typing import Optional

from ..errors import EngineError
from .gccc import GCCCParams, gccc_height_map

METHODS = ("gccc", "tcsatmvs")
#: the weights shipped with the plugin (``models/`` at the plugin root)
SHIPPED_WEIGHTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                               "models", "tcsatmvs_synthetic.pt")


def network_available(model_path: Optional[str] = None) -> bool:
    """True when torch can be imported and the weights file exists (without importing torch)."""
    return importlib.util.find_spec("torch") is not None and os.path.isfile(model_path or SHIPPED_WEIGHTS)


def shipped_card() -> dict:
    """The shipped weights' card (``models/tcsatmvs_synthetic.json``): validation figures and
    whether the benchmarks found them better than GCCC (``recommended_default``); {} if absent."""
    import json

    path = os.path.splitext(SHIPPED_WEIGHTS)[0] + ".json"
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def default_method(gsd: Optional[float] = None, adapted: bool = False) -> str:
    """"tcsatmvs" when the shipped network can run and its card recommends it, else "gccc" (the
    better matcher is the default, whichever it is).

    The card recommends the network for every view (``recommended_default: true``) or for views
    whose ground sampling distance is at least ``default_from_gsd_m`` metres: ``gsd`` (m, the
    reference view's at the centre; None = unknown, then only the first rule applies). When the
    network is to be ``adapted`` to the views first (the pipeline's ``adapt_iterations``), the
    card's ``adapted_default_from_gsd_m`` replaces ``default_from_gsd_m`` where it is given."""
    if not network_available():
        return "gccc"
    card = shipped_card()
    if card.get("recommended_default") is True:
        return "tcsatmvs"
    from_gsd = card.get("default_from_gsd_m")
    if adapted and isinstance(card.get("adapted_default_from_gsd_m"), (int, float)):
        from_gsd = card["adapted_default_from_gsd_m"]
    if gsd is not None and isinstance(from_gsd, (int, float)) and gsd >= from_gsd:
        return "tcsatmvs"
    return "gccc"


class MatcherError(EngineError, ValueError):
    """An unknown method or device, or a network that cannot run (torch or weights missing)."""


def resolve_device(device: str) -> str:
    """"auto" → "cuda" when torch sees a GPU, else "cpu"; "cuda" without one is an error."""
    try:
        import torch
    except ImportError:
        raise MatcherError("torch is not installed (see the README, 'Installing torch')") from None
    if device in (None, "", "auto"):
        return "cuda" if torch.cuda.is_available() else "cpu"
    if device == "cuda" and not torch.cuda.is_available():
        raise MatcherError("device 'cuda' was asked for, but torch sees no CUDA GPU")
    if device not in ("cpu", "cuda") and not str(device).startswith("cuda:"):
        raise MatcherError(f"device must be auto, cpu or cuda; got {device!r}")
    return device


class GCCCMatcher:
    name = "gccc"
    min_confidence = 0.5         # SNCC
    bytes_per_tile_pixel = 2500  # measured, with margin

    def __init__(self, params: Optional[GCCCParams] = None, device: str = "cpu") -> None:
        self.params = params or GCCCParams()
        self.device = resolve_device(device)

    def __call__(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights):
        return gccc_height_map(ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.params, self.device)


class NetworkMatcher:
    name = "tcsatmvs"
    #: probability mass near the estimate below which a pixel has no height (tuned on
    #: synthetic scenes of seeds not used in training or testing)
    min_confidence = 0.3
    bytes_per_tile_pixel = 2500  # measured peak of a 384 x 768 tile on the CPU, with margin
    #: planes sampling the stage-2 range at inference (trained with the paper's 8; chosen on the
    #: selection scene, seed 1910, models/README.md; None = the weights' configuration)
    stage2_planes: Optional[int] = 16
    #: stage-2 height from the planes within this many (of the 16) of the most probable one
    #: instead of all of them (TCSatMVS.forward; None = Eq. 7, as trained): 1 did not lower the
    #: selection scene's DSM MAE with run 10's weights (1.28 → 1.30 m; models/README.md)
    local_expectation: Optional[int] = None
    #: search the heights a reduced-resolution GCCC finds in the tile (with margins) instead of a
    #: much wider given range (height_probe.py: the network is trained on its scenes' ranges)
    probe_range: bool = True

    def __init__(self, model_path: Optional[str] = None, device: str = "auto") -> None:
        from ..network import ModelError, load_model

        self.device = resolve_device(device)
        try:
            self.model, self.meta = load_model(model_path, self.device)
        except ModelError as exc:
            raise MatcherError(str(exc)) from None

    def _narrow(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights):
        from .height_probe import probe_height_range

        if not self.probe_range:
            return heights
        return probe_height_range(ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.device)

    def adapt(self, views, heights, iterations: int, progress=None, is_canceled=None) -> dict:
        """Fine-tune this matcher's network on ``views`` (``pipeline.views.View``) before it
        matches them, self-supervised (:func:`..network.adapt.adapt_model`; each window's range
        narrowed by the probe as at inference); returns its summary."""
        from ..network.adapt import adapt_model

        return adapt_model(self.model, views, heights, iterations, self.device,
                           narrow=lambda imgs, rpcs, h: self._narrow(imgs[0], rpcs[0], imgs[1:], rpcs[1:], h),
                           progress=progress, is_canceled=is_canceled)

    def __call__(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights):
        from ..network.inference import network_height_map

        heights = self._narrow(ref_img, ref_rpc, src_imgs, src_rpcs, heights)
        return network_height_map(self.model, ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.device,
                                  self.min_confidence, self.stage2_planes, self.local_expectation,
                                  with_sigma=True)


def make_matcher(method: str = "auto", device: str = "cpu", model_path: Optional[str] = None,
                 params: Optional[GCCCParams] = None, gsd: Optional[float] = None, adapted: bool = False):
    """The matcher for ``method`` ("gccc", "tcsatmvs" or "auto": :func:`default_method` at the
    views' ``gsd``, metres, for a network ``adapted`` to the views or not)."""
    if method in (None, "", "auto"):
        method = default_method(gsd, adapted)
    if method == "gccc":
        return GCCCMatcher(params, device)
    if method == "tcsatmvs":
        return NetworkMatcher(model_path, device)
    raise MatcherError(f"method must be one of {', '.join(METHODS)} or auto; got {method!r}")
