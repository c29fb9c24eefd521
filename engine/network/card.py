"""The machine-readable card of a weights file: format, version and the default-matcher rules.

A card is the JSON file beside the weights (``NAME.json`` for ``NAME.pt``)::

    {"format": "tcsatmvs-card", "version": 1, "weights": "NAME.pt",
     "default": {"recommended": false, "from_gsd_m": 2.0, "adapted_from_gsd_m": 0.45}, ...}

The rules say where the pipeline's automatic matcher takes the network: everywhere when
``recommended``, else for views whose ground sampling distance is at least ``from_gsd_m``
metres, or ``adapted_from_gsd_m`` when the network is adapted to the views first. The card's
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

    def network_is_default(self, gsd: Optional[float], adapted: bool = False) -> bool:
        """True when the automatic matcher should take the network for views of ground sampling
        distance ``gsd`` (m; None = unknown: only ``recommended_default`` applies)."""
        if self.recommended_default:
            return True
        threshold = self.default_from_gsd_m
        if adapted and self.adapted_default_from_gsd_m is not None:
            threshold = self.adapted_default_from_gsd_m
        return gsd is not None and threshold is not None and gsd >= threshold


def _gsd(rules: dict, key: str, path: str) -> Optional[float]:
    value = rules.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
        raise ModelError(f"{path}: default.{key} must be a positive number of metres, got {value!r}")
    return float(value)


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
                     adapted_default_from_gsd_m=_gsd(rules, "adapted_from_gsd_m", path))


def card_path(weights_path: str) -> str:
    """The card beside a weights file: ``NAME.json`` for ``NAME.pt``."""
    return os.path.splitext(weights_path)[0] + ".json"
