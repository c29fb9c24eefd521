"""Fusion: height maps to points, points to DSM grids."""
from .points import heightmap_to_points
from .rasterize import AGGREGATIONS, DSMGrid, Rasterizer, RasterizeError, rasterize

__all__ = ["heightmap_to_points", "rasterize", "DSMGrid", "Rasterizer", "AGGREGATIONS", "RasterizeError"]
