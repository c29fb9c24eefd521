"""The benchmarks' names for our matchers: METHOD[@WEIGHTS] → :class:`MatcherSettings`.

``auto`` (the pipeline's default), ``gccc``, ``tcsatmvs``, ``tcsatmvs+adapt`` (the network
adapted to the views first), ``tcsatmvs+gccc`` (the matcher of that name, the network refining GCCC's heights, with the
refined heights alone: ``proposal_weight=0``) and ``tcsatmvs+gccc+blend`` (the mean of GCCC's
and the network's heights, ``proposal_weight=0.5``) and ``tcsatmvs+gccc+three`` (half GCCC's
height, a quarter each the refined and the plain network's: ``network_weight=0.25``, the matcher
as the shipped card runs it);
a network's ``METHOD@WEIGHTS`` runs that weights file (without it, each matcher's default
weights: ``models/tcsatmvs_refine.pt`` for the refining ones). Import after ``import_package()``.
"""
from __future__ import annotations

import dataclasses
import sys
from typing import Optional

from tcsatmvs.engine.pipeline import MatcherSettings, NetworkSettings

METHODS = ("auto", "gccc", "tcsatmvs", "tcsatmvs+adapt", "tcsatmvs+gccc", "tcsatmvs+gccc+blend",
           "tcsatmvs+gccc+three")


def parse_methods(text: str, prog: str, allowed: tuple = METHODS) -> list[str]:
    """The comma-separated methods of ``text``; exits naming ``prog`` and the allowed ones when
    one is unknown, GCCC is given weights, or none is given."""
    methods = [m for m in text.split(",") if m]
    if not methods or any(m.partition("@")[0] not in allowed or m.startswith("gccc@") for m in methods):
        sys.exit(f"{prog}: --methods {text!r}: {', '.join(allowed)} expected (a network's METHOD@WEIGHTS too)")
    return methods


def weights_of(method: str, model: Optional[str] = None) -> Optional[str]:
    """The weights file ``method`` runs: its @WEIGHTS, else ``model`` (None: the shipped ones);
    None for GCCC."""
    base, _, weights = method.partition("@")
    return None if base == "gccc" else (weights or model)


def matcher_settings(method: str, model: Optional[str] = None, network: Optional[NetworkSettings] = None,
                     adapt: int = 0, gccc=None) -> MatcherSettings:
    """The settings of ``method`` (``model``: the weights without @WEIGHTS; ``network``: the
    network's inference settings, its proposal set by the method; ``adapt``: iterations of
    ``tcsatmvs+adapt``; ``gccc``: GCCC's parameters, its own and its proposals' (None: defaults))."""
    base = method.partition("@")[0]
    parts = base.split("+")
    refine = "gccc" in parts[1:]
    weights = {"blend": (0.5, 0.0), "three": (0.5, 0.25)}.get(parts[-1], (0.0, 0.0))
    network = dataclasses.replace(network or NetworkSettings(), proposal="gccc" if refine else None,
                                  proposal_weight=weights[0], network_weight=weights[1])
    return MatcherSettings("tcsatmvs+gccc" if refine else parts[0], model_path=weights_of(method, model),
                           adapt_iterations=adapt if base.endswith("+adapt") else 0, network=network, gccc=gccc)
