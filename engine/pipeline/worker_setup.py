"""Preload of a dask worker: makes this plugin importable as ``tcsatmvs`` in the worker process.

``dask worker tcp://host:8786 --preload <plugin folder>/engine/pipeline/worker_setup.py``; the
local cluster of :mod:`.cluster` passes it itself, with the plugin folder in the environment
variable ``TCSATMVS_PLUGIN_ROOT`` (distributed runs a copy of this file from the worker's
scratch folder). A worker whose Python already imports ``tcsatmvs`` (the plugin folder's parent
on its path, as in QGIS) keeps that one. Only the standard library is used here: this file runs
before the plugin is importable.
"""
import importlib.util
import os
import sys

ROOT = os.environ.get("TCSATMVS_PLUGIN_ROOT") or \
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _register() -> None:
    if "tcsatmvs" in sys.modules or importlib.util.find_spec("tcsatmvs") is not None:
        return
    spec = importlib.util.spec_from_file_location(
        "tcsatmvs", os.path.join(ROOT, "__init__.py"), submodule_search_locations=[ROOT])
    module = importlib.util.module_from_spec(spec)
    sys.modules["tcsatmvs"] = module
    spec.loader.exec_module(module)


_register()


def dask_setup(worker) -> None:  # noqa: ARG001 (the preload hook distributed calls)
    """Nothing more per worker: the matcher is built on the first task (tiles.cached_matcher)."""
