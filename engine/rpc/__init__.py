"""RPC camera models: read, project, localize, fit, crop and scale (numpy and torch)."""
from ..errors import RPCError
from .model import FitReport, InverseRPC, RPCModel, fit_inverse
from .readers import read_rpc, whu_tlc_text, write_whu_tlc

__all__ = ["RPCModel", "InverseRPC", "FitReport", "RPCError", "fit_inverse", "read_rpc",
           "whu_tlc_text", "write_whu_tlc"]
