"""Outputs are complete or absent: write to a temporary file beside the target, then rename."""
from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from typing import Iterator


def _read_umask() -> int:
    """The process umask, read once at import (setting it to read it is not thread-safe)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


_UMASK = _read_umask()


@contextlib.contextmanager
def atomic_output(path: str) -> Iterator[str]:
    """Yield a temporary path in ``path``'s folder; rename it onto ``path`` when the block succeeds.

    On any error (or cancellation) the temporary file — and a GDAL ``.aux.xml`` beside it — is
    removed and ``path`` is left as it was.  A GDAL ``.aux.xml`` written beside the temporary file
    moves with it.
    """
    folder = os.path.dirname(os.path.abspath(path))
    suffix = os.path.splitext(path)[1]
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=suffix)
    os.close(fd)
    try:
        yield tmp
        if os.path.exists(tmp):  # mkstemp makes 0600 files: give the output the usual permissions
            os.chmod(tmp, 0o666 & ~_UMASK)
        if os.path.exists(tmp + ".aux.xml"):
            os.replace(tmp + ".aux.xml", path + ".aux.xml")
        os.replace(tmp, path)
    except BaseException:
        for leftover in (tmp, tmp + ".aux.xml"):
            if os.path.exists(leftover):
                os.unlink(leftover)
        raise


@contextlib.contextmanager
def atomic_folder(path: str, prefix: str = ".tmp-") -> Iterator[str]:
    """Yield a temporary folder beside ``path``; when the block succeeds it replaces ``path`` (a
    folder there is removed first: the caller has checked that it may go). On any error (or
    cancellation) the temporary folder is removed and ``path`` is left as it was."""
    path = os.path.abspath(path)
    parent = os.path.dirname(path)
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(dir=parent, prefix=prefix)
    try:
        yield tmp
        if os.path.exists(path):
            shutil.rmtree(path)
        os.replace(tmp, path)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def atomic_write_text(path: str, text: str) -> None:
    """Write a UTF-8 text file atomically."""
    with atomic_output(path) as tmp:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)


def check_writable(path: str, what: str = "output", folder: bool = False) -> None:
    """Raise an :class:`..errors.EngineError` naming ``path`` unless the output can be written
    there: its folder (``path`` itself when ``folder``) is created where missing, then a file is
    made in it and removed again (permissions, read-only file systems and quotas alike; asking
    ``os.access`` answers yes to root everywhere). Called before any work starts."""
    from .errors import EngineError

    target = os.path.abspath(path if folder else os.path.dirname(os.path.abspath(path)))
    if os.path.exists(target) and not os.path.isdir(target):
        raise EngineError(f"the {what} {path} cannot be written: {target} is a file, not a folder")
    if not folder and os.path.isdir(path):
        raise EngineError(f"the {what} {path} is a folder; give a file name")
    try:
        os.makedirs(target, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=target, prefix=".tmp-probe-")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise EngineError(f"the {what} {path} cannot be written: {target} is not writable "
                          f"({exc.strerror or exc})") from None
