"""TC-SatMVS engine: pure Python (numpy, GDAL, pyproj, torch), never imports qgis.

The front door: what the README shows is importable from here,

    from tcsatmvs.engine import RPCModel, reconstruct_dsm, MatcherSettings, evaluate_dsm, orthorectify

each name loaded on first use (PEP 562), so that importing one part of the engine loads no other.
A run is three stages with typed data between them (``engine.pipeline.stages``):
``orient(views) → OrientedViews``, ``estimate(OrientedViews, matcher) → HeightMaps``,
``fuse(HeightMaps, fusion) → FusedDSM``; ``reconstruct_dsm`` is fuse ∘ estimate ∘ orient and returns a
:class:`RunSummary`.

Layers, each importing only those below it (``tests/test_layers.py`` checks it):
base (``errors``, ``atomic``, ``geotiff``, ``device``, ``progress``) → ``rpc`` → ``sensor``,
``views``, ``fusion``, ``accuracy`` → ``synthetic`` → ``datasets`` → ``matching`` (GCCC),
``network``, ``orientation`` → ``pipeline`` (the stages, the matcher registry, tiled matching);
this front door sits above them all.
"""
from .errors import EngineError, PipelineError, RPCError

#: the public API, by the part of the engine that defines it
PUBLIC = {
    "rpc": ("RPCModel",),
    "pipeline": ("reconstruct_dsm", "estimate_height_maps", "fuse_height_maps", "MatcherSettings",
                 "NetworkSettings", "OrientationSettings", "FusionSettings", "RunSettings", "Outputs",
                 "RunSummary", "ViewRecord", "METHODS"),
    "accuracy": ("evaluate_dsm", "EvaluationSettings", "Evaluation", "write_report"),
    "ortho": ("orthorectify", "OrthoSettings", "Orthoimage", "monoplot", "GroundPoints"),
    "orientation": ("orient_views",),
    "progress": ("Progress",),
}

__all__ = ["EngineError", "PipelineError", "RPCError", *(n for names in PUBLIC.values() for n in names)]


def __getattr__(name: str):
    if name in PUBLIC["rpc"]:
        from . import rpc as part
    elif name in PUBLIC["pipeline"]:
        from . import pipeline as part
    elif name in PUBLIC["accuracy"]:
        from . import accuracy as part
    elif name in PUBLIC["ortho"]:
        from . import ortho as part
    elif name in PUBLIC["orientation"]:
        from . import orientation as part
    elif name in PUBLIC["progress"]:
        from . import progress as part
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(part, name)


def __dir__():
    return sorted(set(globals()) | set(__all__))
