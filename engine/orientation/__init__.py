"""Orientation of the views to each other: tie points, RPC bias compensation, corrected RPCs."""
from .adjustment import MODELS, Adjustment, GroundControlPoint, adjust
from .correction import corrected_rpc, write_vrt
from .orient import Orientation, orient_views
from .tiepoints import TiePointParams, TiePoints, find_tie_points

__all__ = ["orient_views", "Orientation", "adjust", "Adjustment", "GroundControlPoint", "MODELS",
           "find_tie_points", "TiePoints", "TiePointParams", "corrected_rpc", "write_vrt"]
