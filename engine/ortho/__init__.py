"""Orthoimages and measuring in the images: a view onto a map grid through its RPC and a DSM, with
the cells the surface hides found along the lines of sight; image points to ground points on the DSM."""
from .monoplot import STATUS, GroundPoints, monoplot
from .orthorectify import RESAMPLINGS, Orthoimage, OrthoSettings, orthorectify
from .surface import Surface

__all__ = ["RESAMPLINGS", "STATUS", "Surface", "monoplot", "orthorectify", "OrthoSettings", "Orthoimage",
           "GroundPoints"]
