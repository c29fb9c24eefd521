"""The engine's layers, read from its imports: each part imports only those below it.

base (errors, atomic, geotiff, device, progress, requirements) → rpc → extent (an area of interest)
and geoid → vertical (the products' vertical datums) and dem (a coarse DEM) → sensor, views, accuracy → fusion
(every fusion stage) → synthetic → datasets → matching (GCCC), network, orientation → pipeline (the
stages and their orchestration); ortho (orthoimages, mono-plotting) sits on rpc, acquisition (the
views' times) on base; the front door
(``engine/__init__.py``) above them all. A new import that breaks the order,
an import cycle between modules, or an engine module importing qgis fails here with the file
and line of the arrow.
"""
import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
ENGINE = ROOT / "engine"

BASE = {"errors", "atomic", "geotiff", "device", "progress", "requirements"}
#: what each part of the engine may import, besides itself
ALLOWED = {
    #: the front door (``tcsatmvs.engine``): above every part, each loaded on first use
    "__init__": {"errors", "rpc", "pipeline", "accuracy", "ortho", "orientation", "progress"},
    "errors": set(),
    "atomic": {"errors"},
    "requirements": {"errors"},
    "progress": set(),
    "geotiff": {"atomic", "errors"},
    "device": {"errors"},
    "rpc": {"errors", "atomic"},
    "sensor": BASE | {"rpc"},
    "extent": BASE | {"rpc"},
    "views": BASE | {"rpc", "extent", "dem", "vertical"},
    "acquisition": BASE,
    "fusion": BASE | {"rpc", "views", "vertical"},
    "accuracy": BASE | {"geoid", "vertical"},
    "synthetic": BASE | {"rpc", "sensor"},
    "datasets": BASE | {"rpc", "synthetic"},
    "matching": BASE | {"rpc"},
    "network": BASE | {"rpc", "views", "datasets", "accuracy"},
    "orientation": BASE | {"rpc", "views", "vertical"},
    "ortho": BASE | {"rpc", "extent", "geoid", "vertical"},
    "geoid": BASE,
    "dem": BASE | {"geoid"},
    "vertical": BASE | {"geoid"},
    "pipeline": BASE | {"rpc", "extent", "dem", "vertical", "views", "acquisition", "fusion", "accuracy", "matching",
                        "network", "orientation"},
}


def _module_name(path: Path) -> str:
    """``rpc.model`` for engine/rpc/model.py, ``rpc`` for engine/rpc/__init__.py."""
    parts = list(path.relative_to(ENGINE).with_suffix("").parts)
    if parts[-1] == "__init__" and len(parts) > 1:
        parts = parts[:-1]
    return ".".join(parts)


def _imports(path: Path):
    """(line, imported engine module) of every import in the file, at any depth (lazy imports in
    functions count: they are arrows too)."""
    name = _module_name(path)
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - (node.level - 1)] if node.level > 1 else package
                target = base + (node.module.split(".") if node.module else [])
            elif node.module and node.module.startswith("tcsatmvs.engine"):
                target = node.module.split(".")[2:]
            else:
                continue
            for alias in node.names:  # "from . import fit" names a module
                candidate = target + [alias.name]
                if (ENGINE.joinpath(*candidate).with_suffix(".py").exists()
                        or (ENGINE.joinpath(*candidate) / "__init__.py").exists()):
                    yield node.lineno, ".".join(candidate)
                else:
                    yield node.lineno, ".".join(target) or "__init__"
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("tcsatmvs.engine"):
                    yield node.lineno, ".".join(alias.name.split(".")[2:]) or "__init__"


def _files():
    return sorted(ENGINE.rglob("*.py"))


def _part(module: str) -> str:
    return module.split(".")[0]


def test_every_part_of_the_engine_is_in_the_layer_table():
    parts = {_part(_module_name(p)) for p in _files()}
    assert parts == set(ALLOWED), parts ^ set(ALLOWED)


def test_each_part_imports_only_the_parts_below_it():
    wrong = []
    for path in _files():
        here = _part(_module_name(path))
        for line, target in _imports(path):
            there = _part(target)
            if there != here and there not in ALLOWED[here]:
                wrong.append(f"{path.relative_to(ROOT)}:{line} imports {target} ({here} → {there})")
    assert wrong == []


def test_the_layer_table_itself_has_no_cycle():
    done, active = set(), set()

    def visit(part, trail):
        assert part not in active, " → ".join(trail + [part])
        if part in done:
            return
        active.add(part)
        for below in ALLOWED[part]:
            visit(below, trail + [part])
        active.discard(part)
        done.add(part)

    for part in ALLOWED:
        visit(part, [])


def test_no_two_engine_modules_import_each_other():
    """No cycle between modules at all (rpc/model.py and rpc/readers.py once imported each other)."""
    graph = {}
    for path in _files():
        graph.setdefault(_module_name(path), set()).update(t for _, t in _imports(path))
    state = {}

    def visit(module, trail):
        if state.get(module) == "active":
            pytest.fail("import cycle: " + " → ".join(trail[trail.index(module):] + [module]))
        if state.get(module) == "done":
            return
        state[module] = "active"
        for target in sorted(graph.get(module, ())):
            if target != module and not module.startswith(target + "."):  # a package's own __init__
                visit(target, trail + [module])
        state[module] = "done"

    for module in sorted(graph):
        visit(module, [])


def test_the_engine_never_imports_qgis():
    found = []
    for path in _files():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            found += [f"{path.relative_to(ROOT)}:{node.lineno}" for n in names if n.split(".")[0] == "qgis"]
    assert found == []


def _loaded_after(statement: str) -> set:
    """The top-level modules and engine parts loaded by ``statement`` in a fresh interpreter."""
    from helpers import package_preamble

    code = (
        "import sys\n" + package_preamble() +
        f"{statement}\n"
        "print(' '.join(sorted({n.split('.')[2] if n.startswith('tcsatmvs.engine.') else n.split('.')[0] "
        "for n in sys.modules})))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


def test_training_loads_no_matcher_and_no_pipeline():
    loaded = _loaded_after("import tcsatmvs.engine.network.train")
    assert not loaded & {"pipeline", "matching", "fusion", "synthetic"}, loaded


def test_the_pipeline_and_the_card_load_without_torch():
    """The provider loads where torch is missing: nothing of the pipeline imports torch until it
    matches (the automatic matcher reads the weights' card without it)."""
    loaded = _loaded_after("import tcsatmvs.engine.pipeline; from tcsatmvs.engine.pipeline.matchers import "
                           "default_method; default_method(2.1)")
    assert "torch" not in loaded
