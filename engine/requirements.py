"""Optional packages (PyTorch, laspy): found before any work starts, with the command that installs them.

The command is for the Python that runs the engine: inside QGIS ``sys.executable`` is the QGIS
binary, so the interpreter is found from its prefix. Where that Python is a distribution's own
(Debian 12 and Ubuntu mark it EXTERNALLY-MANAGED, PEP 668, and a plain ``pip install`` is
refused), the command installs into the user's site-packages, which that Python reads, and
leaves the distribution's packages alone.
"""
from __future__ import annotations

import importlib.util
import os
import sys
import sysconfig
from typing import Optional

from .errors import EngineError

#: module → (the PyPI name pip installs, what the engine needs it for by default)
PACKAGES = {
    "torch": ("torch", "the matchers (GCCC and TC-SatMVS)"),
    "laspy": ("laspy", "point clouds (LAS, and LAZ with lazrs)"),
    "distributed": ("dask distributed", "matching on a dask cluster"),
}


class MissingPackageError(EngineError, ImportError):
    """An optional package the asked-for work needs cannot be imported (the message says how to
    install it)."""


def _same_path(a: str, b: str) -> bool:
    return os.path.normcase(os.path.realpath(a)) == os.path.normcase(os.path.realpath(b))


def python_executable() -> str:
    """The Python interpreter of this process: ``sys.executable`` when it is a Python of this
    installation (its folder, or that folder's parent, is ``sys.prefix`` or ``sys.base_prefix``),
    else ``<base prefix>/python.exe`` on Windows, ``<base prefix>/bin/python3.X`` elsewhere.
    Embedded in QGIS, ``sys.executable`` is the QGIS binary, or a guess from ``PATH`` that can
    be another Python altogether (a pyenv shim, seen in qgis_process)."""
    exe = sys.executable or ""
    if os.path.basename(exe).lower().startswith("python"):
        real = os.path.realpath(exe)
        homes = (os.path.dirname(real), os.path.dirname(os.path.dirname(real)),
                 os.path.dirname(exe), os.path.dirname(os.path.dirname(exe)))
        if any(_same_path(h, p) for h in homes for p in (sys.prefix, sys.base_prefix)):
            return exe
    prefix = sys.base_prefix
    if os.name == "nt":
        return os.path.join(prefix, "python.exe")
    return os.path.join(prefix, "bin", f"python{sys.version_info.major}.{sys.version_info.minor}")


def externally_managed() -> bool:
    """True where this Python is a distribution's (PEP 668: an EXTERNALLY-MANAGED file in its
    standard library) and no virtual environment is active."""
    if sys.prefix != sys.base_prefix:
        return False
    return os.path.exists(os.path.join(sysconfig.get_path("stdlib"), "EXTERNALLY-MANAGED"))


def install_command(pip_name: str, managed: Optional[bool] = None) -> str:
    """The shell command that installs ``pip_name`` for this Python (``managed``: override the
    PEP 668 detection, for tests)."""
    exe = python_executable()
    exe = f'"{exe}"' if " " in exe or os.name == "nt" else exe
    managed = externally_managed() if managed is None else managed
    flags = " --user --break-system-packages" if managed else ""
    return f"{exe} -m pip install{flags} {pip_name}"


def require(module: str, purpose: Optional[str] = None) -> None:
    """Raise :class:`MissingPackageError` naming ``module``, what needs it (``purpose``, default
    :data:`PACKAGES`'s) and the install command, unless it can be imported (it is not imported)."""
    if importlib.util.find_spec(module) is not None:
        return
    pip_name, default_purpose = PACKAGES.get(module, (module, None))
    what = purpose or default_purpose or "this work"
    raise MissingPackageError(
        f"the Python package {module} is needed for {what}, and {python_executable()} cannot import "
        f"it; install it with: {install_command(pip_name)} (then restart QGIS where it runs in QGIS)")
