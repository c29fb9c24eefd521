"""The TC-SatMVS network (paper section 2): model, loss, weights, training, inference."""
from .model import TCSatMVS
from .weights import SHIPPED, ModelError, load_model, save_model

__all__ = ["TCSatMVS", "ModelError", "load_model", "save_model", "SHIPPED"]
