"""The views-to-DSM pipeline: set-up, tiles, height maps, consistency, fusion."""
from .halves import estimate_height_maps, fuse_height_maps
from ..matching import METHODS
from .reconstruct import reconstruct_dsm
from .views import PipelineError, View, prepare

__all__ = ["reconstruct_dsm", "estimate_height_maps", "fuse_height_maps", "METHODS", "PipelineError", "View", "prepare"]
