"""Exceptions of the engine: each names the file, key or range at fault."""


class EngineError(Exception):
    """Base class of every error the engine raises on bad input."""


class RPCError(EngineError, ValueError):
    """A malformed or missing RPC model (message names the file and the key)."""
