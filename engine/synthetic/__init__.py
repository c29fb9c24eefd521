"""Synthetic multi-view satellite scenes with exact ground truth."""
from .scene import TERRAINS, make_scene

__all__ = ["make_scene", "TERRAINS"]
