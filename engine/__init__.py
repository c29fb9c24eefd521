"""TC-SatMVS engine: pure Python (numpy, GDAL, pyproj, torch), never imports qgis.

Layers, each importing only those below it (``tests/test_layers.py`` checks it):
base (``errors``, ``atomic``, ``geotiff``, ``device``, ``progress``) → ``rpc`` → ``sensor``,
``views``, ``fusion``, ``accuracy`` → ``synthetic`` → ``datasets`` → ``matching`` (GCCC),
``network``, ``orientation`` → ``pipeline`` (the matcher registry, tiles, consistency, the DSM).
"""
from .errors import EngineError, RPCError

__all__ = ["EngineError", "RPCError"]
