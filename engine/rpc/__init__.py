"""RPC camera models: read, project, localize, fit, crop and scale (numpy and torch)."""
from .model import FitReport, InverseRPC, RPCModel, fit_inverse, read_rpc
from .writers import whu_tlc_text, write_whu_tlc

__all__ = ["RPCModel", "InverseRPC", "FitReport", "fit_inverse", "read_rpc", "whu_tlc_text", "write_whu_tlc"]
