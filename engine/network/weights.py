"""Saving and loading TC-SatMVS weights with a format version and a shape check.

File: a torch pickle-free dict {"format": "tcsatmvs-weights", "version", "config",
"state_dict", "meta"} loaded with ``weights_only=True``.
"""
from __future__ import annotations

import os
from typing import TYPE_CHECKING, Optional

from ..atomic import atomic_output
from ..errors import ModelError

if TYPE_CHECKING:  # the model imports torch; loading it is deferred to load_model
    from .model import TCSatMVS

FORMAT = "tcsatmvs-weights"
#: the weights shipped with the plugin (``models/`` at the plugin root) and their card beside them
SHIPPED = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                       "models", "tcsatmvs_synthetic.pt")


def save_model(model: "TCSatMVS", path: str, meta: Optional[dict] = None) -> None:
    """Write the weights atomically (float32 state dict, configuration, free-form metadata)."""
    import torch

    payload = {"format": FORMAT, "version": model.VERSION, "config": model.config,
               "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
               "meta": meta or {}}
    with atomic_output(path) as tmp:
        torch.save(payload, tmp)


def load_model(path: Optional[str] = None, device: str = "cpu") -> tuple["TCSatMVS", dict]:
    """(model in eval mode on ``device``, metadata) from ``path`` (default: the shipped weights)."""
    import torch

    from .model import TCSatMVS

    path = path or SHIPPED
    if not os.path.isfile(path):
        raise ModelError(f"{path}: weights file not found")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many kinds on a corrupt file
        raise ModelError(f"{path}: not a readable TC-SatMVS weights file ({type(exc).__name__}: "
                         f"{str(exc).splitlines()[0] if str(exc) else ''})") from exc
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise ModelError(f"{path}: not a TC-SatMVS weights file (no '{FORMAT}' header)")
    if payload.get("version") != TCSatMVS.VERSION:
        raise ModelError(f"{path}: weights version {payload.get('version')}, this plugin reads "
                         f"version {TCSatMVS.VERSION}")
    try:
        model = TCSatMVS(**payload["config"])
    except (TypeError, KeyError) as exc:
        raise ModelError(f"{path}: bad configuration in the weights file ({exc})") from exc
    state = payload.get("state_dict", {})
    own = model.state_dict()
    missing = sorted(set(own) - set(state))
    extra = sorted(set(state) - set(own))
    wrong = [k for k in own if k in state and tuple(state[k].shape) != tuple(own[k].shape)]
    if missing or extra or wrong:
        detail = "; ".join(f"{label}: {', '.join(keys[:3])}{' …' if len(keys) > 3 else ''}"
                           for label, keys in (("missing", missing), ("unexpected", extra),
                                               ("wrong shape", wrong)) if keys)
        raise ModelError(f"{path}: weights do not fit the network ({detail})")
    model.load_state_dict(state)
    model.to(device).eval()
    return model, dict(payload.get("meta", {}))
