"""The matchers behind one interface, found by name in a registry, each saying what it can do.

A matcher is called as ``matcher(ref_img, ref_rpc, src_imgs, src_rpcs, (h_lo, h_hi))`` on one
tile and returns a :class:`MatchResult`. It says which confidence the fusion's photometric filter
keeps (``min_confidence``), how much working memory a tile pixel costs (``bytes_per_tile_pixel``,
to size tiles) and its ``capabilities``: :data:`ADAPT` (``adapt()`` fine-tunes it on the views),
:data:`WEIGHTS` (it has weights: ``model_path`` chooses them, ``save_weights()`` writes them) and
:data:`SIGMA` (its results carry a height σ). The pipeline asks the registry and the capabilities,
never a matcher's name. "auto" chooses from the shipped weights' card (:mod:`..network.card`).

Shapes: images (rows, cols), any numeric type; heights metres (ellipsoidal); pixel convention
RPC native ((0, 0) = centre of the top-left pixel).
"""
from __future__ import annotations

import dataclasses
import importlib.util
import os
import threading
from typing import Callable, ClassVar, Optional, Protocol, Sequence

import numpy as np

from ..device import resolve_device
from ..errors import PipelineError
from ..matching import GCCCParams, gccc_height_map
from ..network.card import ModelCard, card_path, read_card
from ..network.settings import NetworkSettings
from ..network.weights import SHIPPED
from ..rpc import RPCModel
from .proposals import gccc_proposal

#: capabilities a matcher may have beyond matching a tile
ADAPT, WEIGHTS, SIGMA = "adapt", "weights", "sigma"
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
        sigma: the height σ (Eq. 8, metres) of a matcher with :data:`SIGMA`, else None.
    """

    height: np.ndarray
    confidence: np.ndarray
    sigma: Optional[np.ndarray] = None


class Matcher(Protocol):
    """What the pipeline asks of a matcher. One with :data:`ADAPT` also has
    ``adapt(views, heights, iterations, progress) → dict`` (keys "iterations", "seconds",
    "loss_before", "loss_after", "canceled"); one with :data:`WEIGHTS` has
    ``save_weights(path, meta)``."""

    name: str
    device: str
    min_confidence: float
    bytes_per_tile_pixel: int
    capabilities: frozenset

    def __call__(self, ref_img: np.ndarray, ref_rpc: RPCModel, src_imgs: Sequence[np.ndarray],
                 src_rpcs: Sequence[RPCModel], heights: tuple[float, float]) -> MatchResult:
        """Heights of the reference window (rows, cols) from the source windows, searched over
        ``heights`` (m); RPCs cropped to the windows; NaN source pixels (nodata, masked) are
        never matched."""


@dataclasses.dataclass(frozen=True)
class MatcherSpec:
    """What builds a matcher, here or in a worker process: the resolved method (a name in
    :data:`METHODS`), the device ("auto": the process's GPU when it has one), the weights (None =
    shipped), GCCC's parameters and the network's settings (None = their defaults)."""

    method: str
    device: str = "cpu"
    model_path: Optional[str] = None
    gccc: Optional[GCCCParams] = None
    network: Optional[NetworkSettings] = None

    def build(self) -> Matcher:
        return build_matcher(self)


#: name → the matcher's class (its ``name``, ``capabilities`` and ``__init__(spec)``)
_REGISTRY: dict[str, Callable[[MatcherSpec], Matcher]] = {}


def register_matcher(cls):
    """Class decorator: make ``cls`` (with ``name``, ``capabilities``, ``__init__(spec)``) a method."""
    _REGISTRY[cls.name] = cls
    return cls


def capabilities(method: str) -> frozenset:
    """The capabilities of the registered ``method``."""
    return _entry(method).capabilities


def methods_with(capability: str) -> tuple[str, ...]:
    """The registered methods that have ``capability``."""
    return tuple(name for name, cls in _REGISTRY.items() if capability in cls.capabilities)


def _entry(method: str):
    try:
        return _REGISTRY[method]
    except KeyError:
        raise PipelineError(f"method must be one of {', '.join(_REGISTRY)} or auto; got {method!r}") from None


def build_matcher(spec: MatcherSpec) -> Matcher:
    """The matcher of ``spec`` (its method resolved: not "auto")."""
    return _entry(spec.method)(spec)


def network_available(model_path: Optional[str] = None) -> bool:
    """True when torch can be imported and the weights file exists (without importing torch)."""
    return importlib.util.find_spec("torch") is not None and os.path.isfile(model_path or SHIPPED)


def shipped_card() -> Optional[ModelCard]:
    """The shipped weights' card (``models/tcsatmvs_synthetic.json``), None where it is absent."""
    path = card_path(SHIPPED)
    return read_card(path) if os.path.exists(path) else None


@register_matcher
class GCCCMatcher:
    """Multi-image object-space correlation (SAT-PP, :mod:`..matching.gccc`): no weights."""

    name: ClassVar[str] = "gccc"
    capabilities: ClassVar[frozenset] = frozenset()
    bytes_per_tile_pixel = BYTES_PER_TILE_PIXEL

    def __init__(self, spec: MatcherSpec = MatcherSpec("gccc")) -> None:
        self.params = spec.gccc or GCCCParams()
        #: SNCC below which a pixel has no height: GCCC's own threshold, followed by the photometric filter
        self.min_confidence = self.params.min_score
        self.device = resolve_device(spec.device)

    def __call__(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights) -> MatchResult:
        h, c = gccc_height_map(ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.params, self.device)
        return MatchResult(h, c)


@register_matcher
class NetworkMatcher:
    """The TC-SatMVS network (:mod:`..network`), with its inference settings
    (:class:`..network.settings.NetworkSettings`)."""

    name: ClassVar[str] = "tcsatmvs"
    capabilities: ClassVar[frozenset] = frozenset({ADAPT, WEIGHTS, SIGMA})
    bytes_per_tile_pixel = BYTES_PER_TILE_PIXEL

    def __init__(self, spec: MatcherSpec = MatcherSpec("tcsatmvs")) -> None:
        from ..network.weights import load_model

        self.settings = spec.network or NetworkSettings()
        self.gccc_params = spec.gccc  # GCCC's, where it proposes (None: its defaults)
        self.min_confidence = self.settings.min_confidence
        self.device = resolve_device(spec.device)
        self.model, self.meta = load_model(spec.model_path, self.device)
        self._plain = None  # the plain network of ``network_weight``, loaded on first use
        self._plain_shares = False  # … and whether its first stage is this model's
        self._plain_lock = threading.Lock()

    def _narrow(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights):
        from .height_probe import probe_height_range

        if not self.settings.probe_range:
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

    def save_weights(self, path: str, meta: Optional[dict] = None) -> None:
        """Write the network's weights (as adapted) to ``path`` (.pt) with ``meta``."""
        from ..network.weights import save_model

        save_model(self.model, path, meta)

    def __call__(self, ref_img, ref_rpc, src_imgs, src_rpcs, heights) -> MatchResult:
        from ..network.inference import network_height_map, refined_and_plain_height_maps

        s = self.settings
        proposal = None
        if s.proposal == "gccc":  # the classical matcher proposes over the given range, the network refines
            proposal = gccc_proposal(ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.device, self.gccc_params)
        if proposal is not None and s.probe_range:  # GCCC searched the given range already, at full resolution
            from .height_probe import PROBE_FACTOR, surface_range

            heights = surface_range(proposal[::PROBE_FACTOR, ::PROBE_FACTOR], heights)  # on the probe's grid
        else:
            heights = self._narrow(ref_img, ref_rpc, src_imgs, src_rpcs, heights)
        w_n = s.network_weight if s.network_weight and _gsd_at_least(ref_rpc, ref_img.shape, heights,
                                                                       s.network_from_gsd_m) else 0.0
        plain = None
        if proposal is not None and w_n and self._plain_shares_first_stage():
            # the plain network's own heights over the same range, its features and stage 1 the
            # refining run's (the refining weights froze them): one first stage for both
            (h, c, sigma), plain = refined_and_plain_height_maps(
                self.model, self._plain_model(), ref_img, ref_rpc, src_imgs, src_rpcs, heights, proposal,
                self.device, self.min_confidence, s.stage2_planes, s.local_expectation)
        else:
            h, c, sigma = network_height_map(self.model, ref_img, ref_rpc, src_imgs, src_rpcs, heights, self.device,
                                             self.min_confidence, s.stage2_planes, s.local_expectation,
                                             with_sigma=True, proposal=proposal)
            if proposal is not None and w_n:
                plain = network_height_map(self._plain_model(), ref_img, ref_rpc, src_imgs, src_rpcs, heights,
                                           self.device, self.min_confidence, s.stage2_planes, s.local_expectation)[0]
        if proposal is None or not (s.proposal_weight or w_n):
            return MatchResult(h, c, sigma)
        others = [(s.proposal_weight, proposal)] + ([(w_n, plain)] if plain is not None else [])
        return MatchResult(weighted_heights(h, 1.0 - s.proposal_weight - w_n, others), c, sigma)  # below the
        # threshold the refined heights take the plain network's share

    def _plain_model(self):
        """The shipped two-stage weights (loaded once, whichever tile thread asks first): the third
        estimate of ``network_weight``."""
        with self._plain_lock:
            if self._plain is None:
                from ..network.weights import load_model

                plain = load_model(SHIPPED, self.device)[0]
                self._plain_shares = plain.shares_first_stage(self.model)
                self._plain = plain
        return self._plain

    def _plain_shares_first_stage(self) -> bool:
        """Whether the plain network's features and stage 1 are this model's (then computed once)."""
        self._plain_model()
        return self._plain_shares


def _gsd_at_least(rpc, shape, heights, threshold: Optional[float]) -> bool:
    """True when the window's ground sampling distance (m, at its centre and mid-range) is at
    least ``threshold`` (None: always)."""
    if threshold is None:
        return True
    from ..rpc.geodesy import ground_sampling_distance

    rows, cols = shape
    return ground_sampling_distance(rpc, (cols - 1) / 2, (rows - 1) / 2, 0.5 * (heights[0] + heights[1])) >= threshold


def weighted_heights(h: np.ndarray, w: float, others) -> np.ndarray:
    """w · ``h`` + Σ w_k · h_k over ``others`` ((w_k, h_k) pairs, arrays like ``h``), the weights
    renormalized over the estimates each pixel has; NaN where ``h`` is (its pattern is the
    output's), float32."""
    num = w * np.nan_to_num(h, nan=0.0)
    den = np.full(h.shape, w, np.float64)
    for wk, hk in others:
        ok = np.isfinite(hk)
        num = num + np.where(ok, wk * np.nan_to_num(hk, nan=0.0), 0.0)
        den = den + np.where(ok, wk, 0.0)
    out = np.where(np.isfinite(h) & (den > 0), num / np.where(den > 0, den, 1.0), np.nan)
    return out.astype(np.float32)


def refine_weights(card: Optional[ModelCard] = None) -> str:
    """The weights the network refining GCCC runs by default: the shipped card's
    ``default.refine.weights`` beside it, else the shipped weights."""
    card = card if card is not None else shipped_card()
    if card is not None and card.refine_weights:
        return os.path.join(os.path.dirname(SHIPPED), card.refine_weights)
    return SHIPPED


@register_matcher
class RefiningMatcher(NetworkMatcher):
    """The network refining the classical matcher's heights (issue 35's "the classical matcher
    proposes, the network refines"): GCCC's height of each pixel is stage 2's centre, searched
    within the narrowest range stage 2 is trained on, and the output height is
    ``proposal_weight`` · GCCC's + (1 − ``proposal_weight``) · the network's
    (:class:`..network.settings.NetworkSettings`). Defaults from the shipped card's
    ``default.refine``: its weights (stage 2 trained on GCCC's proposals) and its weight. Not
    adaptable: adaptation fine-tunes the paper's two stages."""

    name: ClassVar[str] = "tcsatmvs+gccc"
    capabilities: ClassVar[frozenset] = frozenset({WEIGHTS, SIGMA})

    def __init__(self, spec: MatcherSpec = MatcherSpec("tcsatmvs+gccc")) -> None:
        card = shipped_card()
        given = spec.network or NetworkSettings()
        if given.proposal == "gccc":  # the caller's weights
            weight, plain, from_gsd = given.proposal_weight, given.network_weight, given.network_from_gsd_m
        elif card is not None:  # the card's
            weight, plain = card.refine_proposal_weight, card.refine_network_weight
            from_gsd = card.refine_network_from_gsd_m
        else:
            weight, plain, from_gsd = 0.0, 0.0, None
        network = dataclasses.replace(given, proposal="gccc", proposal_weight=weight, network_weight=plain,
                                      network_from_gsd_m=from_gsd)
        super().__init__(dataclasses.replace(spec, model_path=spec.model_path or refine_weights(card),
                                             network=network))


def default_weights(method: str) -> str:
    """The weights file a method with :data:`WEIGHTS` runs when none is given."""
    return refine_weights() if method == RefiningMatcher.name else SHIPPED


#: the registered methods, in the order they were registered
METHODS = tuple(_REGISTRY)
#: the photometric threshold of height maps whose matcher is not known: the classical matcher's
DEFAULT_MIN_CONFIDENCE = GCCCParams.min_score


def default_method(gsd: Optional[float] = None, adapted: bool = False) -> str:
    """The network refining GCCC where it can run and the shipped card takes it for views of
    ground sampling distance ``gsd`` (m, the reference view's at its centre; None = unknown)
    (:meth:`ModelCard.refinement_is_default`: never for a matcher ``adapted`` to the views first),
    else the network where the card takes it (:meth:`ModelCard.network_is_default`), else GCCC:
    the better matcher is the default, whichever it is."""
    if not network_available():
        return GCCCMatcher.name
    card = shipped_card()
    if card is None:
        return GCCCMatcher.name
    if card.refinement_is_default(gsd, adapted) and network_available(refine_weights(card)):
        return RefiningMatcher.name
    return NetworkMatcher.name if card.network_is_default(gsd, adapted) else GCCCMatcher.name


def is_auto(method: Optional[str]) -> bool:
    """True for the method that is chosen from the views ("auto", "" or None)."""
    return method in (None, "", "auto")


def resolve_method(method: Optional[str], gsd: Optional[float] = None, adapted: bool = False) -> str:
    """``method`` itself (checked against the registry), or for "auto" :func:`default_method` at
    the views' ``gsd`` (m) for a matcher ``adapted`` to the views or not."""
    if is_auto(method):
        return default_method(gsd, adapted)
    _entry(method)
    return method


def make_matcher(method: str = "auto", device: str = "cpu", model_path: Optional[str] = None,
                 params: Optional[GCCCParams] = None, gsd: Optional[float] = None, adapted: bool = False,
                 network: Optional[NetworkSettings] = None) -> Matcher:
    """The matcher for ``method`` (a name in :data:`METHODS`, or "auto": :func:`default_method` at
    the views' ``gsd``, metres, for a matcher ``adapted`` to the views or not)."""
    return build_matcher(MatcherSpec(resolve_method(method, gsd, adapted), device, model_path, params, network))
