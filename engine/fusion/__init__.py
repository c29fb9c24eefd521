"""Fusion: height maps to points, points to DSM grids."""
from .points import heightmap_to_points, iter_points
from .rasterize import AGGREGATIONS, DSMGrid, Rasterizer, fill_holes, rasterize

__all__ = ["heightmap_to_points", "iter_points", "rasterize", "fill_holes", "DSMGrid", "Rasterizer", "AGGREGATIONS"]
