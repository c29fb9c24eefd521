"""The machine-readable card of a weights file: format, version and the default-matcher rules.

A card is the JSON file beside the weights (``NAME.json`` for ``NAME.pt``)::

    {"format": "tcsatmvs-card", "version": 1, "weights": "NAME.pt",
     "default": {"recommended": false, "from_gsd_m": 2.0, "adapted_from_gsd_m": 0.45}, ...}

The rules say where the pipeline's automatic matcher takes the network: everywhere when
``recommended``, else for views whose ground sampling distance is at least ``from_gsd_m``
metres, or ``adapted_from_gsd_m`` when the network is adapted to the views first. An optional
``"refine": {"from_gsd_m": 0.0, "proposal_weight": 0.5, "weights": "NAME_refine.pt"}`` says
from which GSD the automatic matcher (not adapted) takes the network refining GCCC's heights
instead (the ``tcsatmvs+gccc`` matcher: stage 2 searching around GCCC's proposals, the output
``proposal_weight`` · GCCC's height + (1 − ``proposal_weight``) · the network's; with
``network_weight``, that share of the plain network's heights too, from ``network_from_gsd_m``
metres of GSD), with which
weights (a file beside the card; absent: the card's own). The card's
other keys (training time, validation figures) are information; the prose that explains the
rules lives in ``models/README.md``. Reading a card needs no torch.
"""
from __future__ import annotations

import dataclasses
import json
import os
from typing import Optional

from ..errors import ModelError

FORMAT = "tcsatmvs-card"
VERSION = 1


@dataclasses.dataclass(frozen=True)
class ModelCard:
    """The rules of a card (GSDs in metres; None = no such rule)."""

    weights: str
    recommended_default: bool = False
    default_from_gsd_m: Optional[float] = None
    adapted_default_from_gsd_m: Optional[float] = None
    refine_from_gsd_m: Optional[float] = None
    refine_proposal_weight: float = 0.0
    refine_weights: Optional[str] = None
    refine_network_weight: float = 0.0
    refine_network_from_gsd_m: Optional[float] = None

    def refinement_is_default(self, gsd: Optional[float], adapted: bool = False) -> bool:
        """True when the automatic matcher should take the network refining GCCC's heights for
        views of ground sampling distance ``gsd`` (m; None = unknown: never) not adapted first
        (adaptation fine-tunes the paper's two stages, not the refinement)."""
        return (not adapted and gsd is not None and self.refine_from_gsd_m is not None
                and gsd >= self.refine_from_gsd_m)

    def network_is_default(self, gsd: Optional[float], adapted: bool = False) -> bool:
        """True when the automatic matcher should take the network for views of ground sampling
        distance ``gsd`` (m; None = unknown: only ``recommended_default`` applies)."""
        if self.recommended_default:
            return True
        threshold = self.default_from_gsd_m
        if adapted and self.adapted_default_from_gsd_m is not None:
            threshold = self.adapted_default_from_gsd_m
        return gsd is not None and threshold is not None and gsd >= threshold


def _gsd(rules: dict, key: str, path: str, prefix: str = "default", lowest_ok: bool = False) -> Optional[float]:
    value = rules.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (value >= 0 if lowest_ok else value > 0):
        kind = "a number of metres ≥ 0" if lowest_ok else "a positive number of metres"
        raise ModelError(f"{path}: {prefix}.{key} must be {kind}, got {value!r}")
    return float(value)


def _refine(rules: dict, path: str) -> dict:
    """The ModelCard fields of ``default.refine`` (none when it is absent)."""
    refine = rules.get("refine")
    if refine is None:
        return {}
    if not isinstance(refine, dict):
        raise ModelError(f"{path}: default.refine must be an object")
    start = _gsd(refine, "from_gsd_m", path, "default.refine", lowest_ok=True)
    if start is None:
        raise ModelError(f"{path}: default.refine.from_gsd_m is missing")
    weight = refine.get("proposal_weight", 0.0)
    if isinstance(weight, bool) or not isinstance(weight, (int, float)) or not 0.0 <= weight <= 1.0:
        raise ModelError(f"{path}: default.refine.proposal_weight must lie in [0, 1], got {weight!r}")
    plain = refine.get("network_weight", 0.0)
    if isinstance(plain, bool) or not isinstance(plain, (int, float)) or not 0.0 <= plain <= 1.0 - weight + 1e-9:
        raise ModelError(f"{path}: default.refine.network_weight must lie in [0, 1 − proposal_weight], got {plain!r}")
    weights = refine.get("weights")
    if weights is not None and (not isinstance(weights, str) or not weights.endswith(".pt")
                                or os.path.basename(weights) != weights):
        raise ModelError(f"{path}: default.refine.weights must be a .pt file name beside the card, got {weights!r}")
    return {"refine_from_gsd_m": start, "refine_proposal_weight": float(weight), "refine_weights": weights,
            "refine_network_weight": float(plain),
            "refine_network_from_gsd_m": _gsd(refine, "network_from_gsd_m", path, "default.refine", lowest_ok=True)}


def read_card(path: str) -> ModelCard:
    """The card at ``path``; ModelError naming the file and the key when it is malformed."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as exc:
        raise ModelError(f"{path}: cannot read the model card ({exc.strerror})") from exc
    except ValueError as exc:
        raise ModelError(f"{path}: the model card is not valid JSON ({exc})") from exc
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ModelError(f"{path}: not a model card (no \"format\": \"{FORMAT}\")")
    if data.get("version") != VERSION:
        raise ModelError(f"{path}: model card version {data.get('version')!r}, this plugin reads {VERSION}")
    rules = data.get("default", {})
    if not isinstance(rules, dict):
        raise ModelError(f"{path}: \"default\" must be an object")
    recommended = rules.get("recommended", False)
    if not isinstance(recommended, bool):
        raise ModelError(f"{path}: default.recommended must be true or false, got {recommended!r}")
    return ModelCard(weights=str(data.get("weights", "")), recommended_default=recommended,
                     default_from_gsd_m=_gsd(rules, "from_gsd_m", path),
                     adapted_default_from_gsd_m=_gsd(rules, "adapted_from_gsd_m", path), **_refine(rules, path))


def card_path(weights_path: str) -> str:
    """The card beside a weights file: ``NAME.json`` for ``NAME.pt``."""
    return os.path.splitext(weights_path)[0] + ".json"
