"""The engine's exceptions, in one place: each message names the file, key or range at fault.

Every error the engine raises on bad input derives from :class:`EngineError` (the algorithms
turn it into a ``QgsProcessingException`` with its message); a subclass exists where a caller
catches that kind alone. A cancellation is ``InterruptedError``, never an ``EngineError``.
"""


class EngineError(Exception):
    """Bad input to the engine: a file, key, parameter or range that cannot be used."""


class RPCError(EngineError, ValueError):
    """A malformed or missing RPC model (the message names the file and the key)."""


class SceneError(EngineError, ValueError):
    """Bad parameters for the synthetic scene generator."""


class DatasetError(EngineError, ValueError):
    """A WHU-TLC folder or PFM file that does not have the expected layout."""


class MetricsError(EngineError, ValueError):
    """Rasters that cannot be compared (no overlap, unknown vertical datum, empty grids)."""


class ModelError(EngineError, ValueError):
    """A weights file that is missing, corrupt, of another format or version, or of other shapes."""


class TrainingError(EngineError, ValueError):
    """Bad training, self-supervision or adaptation set-up (data, views, parameters)."""


class PipelineError(EngineError, ValueError):
    """Bad input to the views-to-DSM pipeline: views, matcher, device, fusion settings."""
