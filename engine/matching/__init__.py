"""Matchers: per-reference-view height maps from multi-view images with RPCs."""
from .gccc import GCCCParams, gccc_height_map
from .matchers import (METHODS, SHIPPED_WEIGHTS, MatcherError, default_method, make_matcher, network_available,
                       resolve_device, shipped_card)
from .warp import QuadraticWarp

__all__ = ["gccc_height_map", "GCCCParams", "QuadraticWarp", "METHODS", "MatcherError", "make_matcher",
           "resolve_device", "network_available", "SHIPPED_WEIGHTS", "default_method", "shipped_card"]
