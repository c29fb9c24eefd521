"""The pipeline's matchers behind one interface: GCCC (no weights) and the TC-SatMVS network.

A matcher is called as ``matcher(ref_img, ref_rpc, src_imgs, src_rpcs, (h_lo, h_hi))`` on one
tile and returns a :class:`MatchResult`. It also says which confidence the fusion's
photometric filter keeps (``min_confidence``) and how much working memory a tile pixel costs
(``bytes_per_tile_pixel``, to size tiles). "auto" chooses between them from the shipped
weights' card (:mod:`..network.card`).

Shapes: images (rows, cols), any numeric type; heights metres (ellipsoidal); pixel convention
RPC native ((0, 0) = centre of the top-left pixel).
"""
from __future__ import annotations

import dataclasses
import importlib.util
import os
from typing import Optional, Protocol, Sequence

import numpy as np

from ..device import resolve_device
from ..errors import PipelineError
from ..matching import GCCCParams, gccc_height_map
from ..network.card import ModelCard, card_path, read_card
from ..network.weights import SHIPPED
from ..rpc import RPCModel

METHODS = ("gccc", "tcsatmvs")
#: peak working memory of a tile pixel, bytes, GCCC and the network alike on the CPU (measured on
#: a 384 x 768 tile, with margin): what sizes the tiles to the memory allowed
BYTES_PER_TILE_PIXEL = 2500


@dataclasses.dataclass
class MatchResult:
    """A matcher's heights of one reference window (or, assembled, of a whole view).

    Attributes (each (rows, cols) float32):
        height: metres, ellipsoidal; NaN where the matcher finds none.
        confidence: GCCC's best SNCC in [−1, 1], or the network's probability mass near the
            estimate in [0, 1].
        sigma: the network's height σ (Eq. 8, metres), None for GCCC.
    """

    height: np.ndarray
    confidence: np.ndarray
    sigma: Optional[np.ndarray] = None


class Matcher(Protocol):
    """What the pipeline asks of a matcher (:class:`GCCCMatcher`, :class:`NetworkMatcher`)."""

    name: str
    device: str
    min_confidence: float
    bytes_per_tile_pixel: int

    def __call__(self, ref_img: np.ndarray, ref_rpc: RPCModel, src_imgs: Sequence[np.ndarray],
                 src_rpcs: Sequence[RPCModel], heights: tuple[float, float]) -> MatchResult:
        """Heights of the reference window (rows, cols) from the source windows, searched over
        ``heights`` (m); RPCs cropped to the windows."""


def network_available(model_path: Optional[str] = None) -> bool:
    """True when torch can be imported and the weights file exists (without importing torch)."""
    return importlib.util.find_spec("torch") is not None and os.path.isfile(model_path or SHIPPED)


def shipped_card() -> Optional[ModelCard]:
    """The shipped weights' card (``models/tcsatmvs_synthetic.json``), None where it is absent."""
    path = card_path(SHIPPED)
    return read_card(path) if os.path.exists(path) else None


def default_method(gsd: Optional[float] = None, adapted: bool = False) -> str:
    """"tcsatmvs" where the shipped network can run and its card takes it for views of ground
    sampling distance ``gsd`` (m, the reference view's at its centre; None = unknown), for a
    network ``adapted`` to the views first or not (:meth:`ModelCard.network_is_default`);
    else "gccc": the better matcher is the default, whichever it is."""
    if not network_available():
        return "gccc"
    card = shipped_card()
    return "tcsatmvs" if card is not None and card.network_is_default(gsd, adapted) else "gccc"


class GCCCMatcher:
    name = "gccc"
    #: SNCC below which a pixel has no height: GCCC's own threshold (the instance's params')
    min_confidence = GCCCParams.min_score
    bytes_per_tile_pixel = BYTES_PER_TILE_PIXEL

    def __init__(self, params: Optional[GCCCParams] = None, device: str = "cpu") -> None:
        self.params = params or GCCCParams()
        self.min_confidence = self.params.min_score  # the photometric filter follows the given threshold
        self.device = resolve_device(device)

    def __call__(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights) -> MatchResult:
        h, c = gccc_height_map(ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.params, self.device)
        return MatchResult(h, c)


class NetworkMatcher:
    name = "tcsatmvs"
    #: probability mass near the estimate below which a pixel has no height (chosen on synthetic
    #: scenes of seeds no training or test uses; docs/network.md)
    min_confidence = 0.3
    bytes_per_tile_pixel = BYTES_PER_TILE_PIXEL
    #: planes sampling the stage-2 range at inference (trained with the paper's 8; None = the
    #: weights' configuration); chosen on the selection scene, seed 1910 (docs/network.md)
    stage2_planes: Optional[int] = 16
    #: stage-2 height from the planes within this many of the most probable one (None = Eq. 7,
    #: as trained; TCSatMVS.forward): off, it did not lower the selection scene's MAE
    local_expectation: Optional[int] = None
    #: search the heights a reduced-resolution GCCC finds in the tile instead of a much wider
    #: given range (height_probe.py: the network is trained on its scenes' ranges)
    probe_range: bool = True

    def __init__(self, model_path: Optional[str] = None, device: str = "auto") -> None:
        from ..network.weights import load_model

        self.device = resolve_device(device)
        self.model, self.meta = load_model(model_path, self.device)

    def _narrow(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights):
        from .height_probe import probe_height_range

        if not self.probe_range:
            return heights
        return probe_height_range(ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.device)

    def adapt(self, views, heights, iterations: int, progress=None) -> dict:
        """Fine-tune this matcher's network on ``views`` (:class:`..views.View`) before it matches
        them, self-supervised (:func:`..network.adapt.adapt_model`; each window's range narrowed
        by the probe as at inference); returns its summary."""
        from ..network.adapt import adapt_model

        return adapt_model(self.model, views, heights, iterations, self.device,
                           narrow=lambda imgs, rpcs, h: self._narrow(imgs[0], rpcs[0], imgs[1:], rpcs[1:], h),
                           progress=progress)

    def __call__(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights) -> MatchResult:
        from ..network.inference import network_height_map

        heights = self._narrow(ref_img, ref_rpc, src_imgs, src_rpcs, heights)
        h, c, s = network_height_map(self.model, ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.device,
                                     self.min_confidence, self.stage2_planes, self.local_expectation,
                                     with_sigma=True)
        return MatchResult(h, c, s)


def is_auto(method: Optional[str]) -> bool:
    """True for the method that is chosen from the views ("auto", "" or None)."""
    return method in (None, "", "auto")


def make_matcher(method: str = "auto", device: str = "cpu", model_path: Optional[str] = None,
                 params: Optional[GCCCParams] = None, gsd: Optional[float] = None,
                 adapted: bool = False) -> Matcher:
    """The matcher for ``method`` ("gccc", "tcsatmvs" or "auto": :func:`default_method` at the
    views' ``gsd``, metres, for a network ``adapted`` to the views or not)."""
    if is_auto(method):
        method = default_method(gsd, adapted)
    if method == "gccc":
        return GCCCMatcher(params, device)
    if method == "tcsatmvs":
        return NetworkMatcher(model_path, device)
    raise PipelineError(f"method must be one of {', '.join(METHODS)} or auto; got {method!r}")
