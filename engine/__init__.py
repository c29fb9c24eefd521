"""TC-SatMVS engine: pure Python (numpy, GDAL, pyproj, torch), never imports qgis."""
from .errors import EngineError, RPCError

__all__ = ["EngineError", "RPCError"]
