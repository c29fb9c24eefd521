"""Dataset formats: WHU-TLC crops and full scenes, PFM height maps."""
from .pfm import read_pfm, write_pfm
from .whu_tlc import (
                      CROP_HW,
                      INVALID,
                      WHUTLCDataset,
                      export_full_scene,
                      export_whu_tlc,
                      list_samples,
                      read_full_scene,
                      rpc_from_vector,
                      rpc_to_vector,
)

__all__ = ["read_pfm", "write_pfm", "WHUTLCDataset", "export_whu_tlc", "export_full_scene", "read_full_scene",
           "list_samples", "rpc_to_vector", "rpc_from_vector", "CROP_HW", "INVALID"]
