"""The views-to-DSM pipeline: stages with typed data between them, and the entry points that compose them.

:mod:`.stages` (orient → estimate → fuse), :mod:`.run` (``reconstruct_dsm``, ``estimate_height_maps``,
``fuse_height_maps``), :mod:`.settings` (one frozen object per concern), :mod:`.summary` (the run's
account), :mod:`.matchers` (the registry), :mod:`.tiled_matching` and :mod:`.tile_tasks` (matching tile
by tile, in-process or on dask). The fusion's stages live in :mod:`..fusion`.
"""
from ..views import View, prepare
from .matchers import METHODS, MatchResult, default_method, make_matcher
from .run import estimate_height_maps, fuse_height_maps, reconstruct_dsm
from .settings import (
                       Extent,
                       FusionSettings,
                       MatcherSettings,
                       NetworkSettings,
                       OrientationSettings,
                       Outputs,
                       RunSettings,
)
from .summary import RunSummary, ViewRecord

__all__ = ["reconstruct_dsm", "estimate_height_maps", "fuse_height_maps", "MatcherSettings", "FusionSettings",
           "NetworkSettings", "OrientationSettings", "RunSettings", "Outputs", "RunSummary", "ViewRecord",
           "MatchResult", "METHODS", "default_method", "make_matcher", "View", "prepare", "Extent"]
