"""Preload of a dask worker: makes this plugin importable as ``tcsatmvs`` in the worker process.

``dask worker tcp://host:8786 --preload <plugin folder>/engine/pipeline/worker_setup.py``; the
local cluster of :mod:`.cluster` passes it itself, with the plugin folder in the environment
variable ``TCSATMVS_PLUGIN_ROOT`` (distributed runs a copy of this file from the worker's
scratch folder). A worker whose Python already imports ``tcsatmvs`` (the plugin folder's parent
on its path, as in QGIS) keeps that one. Only the standard library is used here: this file runs
before the plugin is importable (the plugin folder's ``checkout.py``).
"""
import importlib.util
import os
import runpy
import sys

ROOT = os.environ.get("TCSATMVS_PLUGIN_ROOT") or \
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

if "tcsatmvs" not in sys.modules and importlib.util.find_spec("tcsatmvs") is None:
    runpy.run_path(os.path.join(ROOT, "checkout.py"))["register"](ROOT)


def dask_setup(worker) -> None:  # noqa: ARG001 (the preload hook distributed calls)
    """Nothing more per worker: the matcher is built on the first task (tile_tasks.cached_matcher)."""
