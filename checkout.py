"""Register a folder holding this plugin as the package ``tcsatmvs``, wherever it lies.

QGIS imports the plugin folder as ``tcsatmvs``; a checkout (or a CI clone) lies in a folder of
another name. Tests, scripts, benchmarks, dask workers and subprocesses all load this one file by
path, with the standard library only, before the plugin is importable:

    runpy.run_path("<plugin folder>/checkout.py")["register"]()

:func:`preamble` is that line as source, for a script run in a fresh interpreter.
"""
import importlib.util
import os
import sys

#: the plugin folder this file lies in
ROOT = os.path.dirname(os.path.abspath(__file__))
NAME = "tcsatmvs"


def register(root: str = ROOT):
    """The module ``tcsatmvs``: the one already imported, or ``root`` (a plugin folder; default
    this file's) registered under that name. Returns the module."""
    if NAME in sys.modules:
        return sys.modules[NAME]
    spec = importlib.util.spec_from_file_location(NAME, os.path.join(str(root), "__init__.py"),
                                                  submodule_search_locations=[str(root)])
    module = importlib.util.module_from_spec(spec)
    sys.modules[NAME] = module
    spec.loader.exec_module(module)
    return module


def preamble(root: str = ROOT) -> str:
    """Python source, one line, that registers ``root`` as ``tcsatmvs`` in a fresh interpreter."""
    return f"import runpy; runpy.run_path({os.path.join(ROOT, 'checkout.py')!r})['register']({str(root)!r})\n"
