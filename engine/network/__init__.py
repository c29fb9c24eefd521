"""The TC-SatMVS network (paper section 2): model, loss, weights, training, adaptation, inference.

Importing this package needs no torch: the weights' location and card are read without it, and
the torch modules (``TCSatMVS`` and the rest) load when first used.
"""
from .card import ModelCard, read_card
from .weights import SHIPPED, load_model, save_model

__all__ = ["TCSatMVS", "ModelCard", "read_card", "load_model", "save_model", "SHIPPED"]


def __getattr__(name: str):
    if name == "TCSatMVS":  # PEP 562: the model (and torch) load on first use
        from .model import TCSatMVS

        return TCSatMVS
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
