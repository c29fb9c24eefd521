"""The classical matcher: GCCC, multi-image correlation guided from object space (SAT-PP)."""
from .gccc import GCCCParams, gccc_height_map, window_for_gsd

__all__ = ["gccc_height_map", "GCCCParams", "window_for_gsd"]
