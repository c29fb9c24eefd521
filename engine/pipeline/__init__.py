"""The views-to-DSM pipeline: set-up, tiles, height maps, consistency, fusion."""
from .reconstruct import METHODS, reconstruct_dsm
from .views import PipelineError, View, prepare

__all__ = ["reconstruct_dsm", "METHODS", "PipelineError", "View", "prepare"]
