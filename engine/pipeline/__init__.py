"""The views-to-DSM pipeline: matchers, tiles, height maps, consistency, fusion."""
from ..views import View, prepare
from .halves import estimate_height_maps, fuse_height_maps
from .matchers import METHODS, MatchResult, default_method, make_matcher
from .reconstruct import reconstruct_dsm
from .settings import FusionSettings, MatcherSettings

__all__ = ["reconstruct_dsm", "estimate_height_maps", "fuse_height_maps", "MatcherSettings", "FusionSettings",
           "MatchResult", "METHODS", "default_method", "make_matcher", "View", "prepare"]
