"""The engine's design, read from its code: a small front door, typed results, short signatures,
a pipeline that asks the matcher registry instead of naming matchers, one checkout helper."""
import ast
import dataclasses
import inspect
import re
from pathlib import Path

import tcsatmvs.engine as engine
from tcsatmvs.engine.pipeline import stages

ROOT = Path(__file__).resolve().parent.parent
#: "no public entry point with more than about eight parameters"
MAX_PARAMETERS = 8
#: the entry points the README shows: each returns a typed result, never a dict
README_ENTRY_POINTS = ("reconstruct_dsm", "estimate_height_maps", "fuse_height_maps", "evaluate_dsm",
                       "orthorectify", "monoplot")


def test_the_front_door_exports_what_the_readme_imports():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = readme[readme.index("## Python API"):]
    block = block[:block.index("```", block.index("```python") + 3)]
    imported = set()
    for names in re.findall(r"from tcsatmvs\.engine import \(?([^)\n]+)", block):
        imported |= {n.strip() for n in names.split(",") if n.strip()}
    assert imported and imported <= set(engine.__all__), imported - set(engine.__all__)
    for name in engine.__all__:
        assert getattr(engine, name) is not None, name
    assert sorted(dir(engine)) == sorted(set(dir(engine)))  # __dir__ lists the lazy names


def test_no_public_entry_point_takes_more_than_eight_parameters():
    functions = [getattr(engine, n) for n in engine.__all__ if inspect.isfunction(getattr(engine, n))]
    functions += [getattr(stages, n) for n in stages.__all__ if inspect.isfunction(getattr(stages, n))]
    assert len(functions) > 10
    long = {f.__qualname__: len(inspect.signature(f).parameters) for f in functions
            if len(inspect.signature(f).parameters) > MAX_PARAMETERS}
    assert long == {}


def test_the_readme_entry_points_return_typed_results():
    for name in README_ENTRY_POINTS:
        ret = inspect.signature(getattr(engine, name)).return_annotation
        assert ret not in ("dict", dict, inspect.Signature.empty) and "dict" not in str(ret), (name, ret)
    # the summary a run returns is a dataclass that writes its own JSON
    assert dataclasses.is_dataclass(engine.RunSummary) and callable(engine.RunSummary.to_json)


def _matcher_branches(path: Path, methods) -> list[str]:
    """Where a module compares something with a matcher's name ("gccc" == …, matcher.name != …)
    or names a matcher class: "line: source"."""
    src = path.read_text(encoding="utf-8")
    out = []
    for node in ast.walk(ast.parse(src)):
        hit = False
        if isinstance(node, ast.Compare):
            operands = [node.left, *node.comparators]
            hit = any(isinstance(o, ast.Constant) and o.value in methods for o in operands) or any(
                isinstance(o, ast.Attribute) and o.attr == "name" for o in operands)
        elif isinstance(node, (ast.Name, ast.alias)):
            hit = (node.id if isinstance(node, ast.Name) else node.name) in (
                "GCCCMatcher", "NetworkMatcher", "RefiningMatcher")
        if hit:
            out.append(f"{node.lineno}: {ast.get_source_segment(src, node) or ''}")
    return out


def test_the_pipeline_never_names_a_matcher():
    """Only the registry (matchers.py) knows the matchers; the stages ask it and the matchers'
    capabilities. The network's height probe is GCCC by design (a reduced-resolution GCCC narrows
    the network's range); the dask worker's preload compares the package's name, ``tcsatmvs``."""
    from tcsatmvs.engine.pipeline.matchers import METHODS

    assert set(METHODS) == {"gccc", "tcsatmvs", "tcsatmvs+gccc"}
    found = {}
    for path in sorted((ROOT / "engine" / "pipeline").glob("*.py")):
        if path.name in ("matchers.py", "height_probe.py", "worker_setup.py"):
            continue
        hits = _matcher_branches(path, METHODS)
        if hits:
            found[path.name] = hits
    assert found == {}
    # the check finds what it looks for: the branch the stages once had
    probe = ROOT / "build" / "probe_branch.py"
    probe.parent.mkdir(exist_ok=True)
    probe.write_text('if matcher.name != "tcsatmvs":\n    pass\nm = GCCCMatcher()\n', encoding="utf-8")
    try:
        assert len(_matcher_branches(probe, METHODS)) == 2
    finally:
        probe.unlink()


def test_fusion_stages_live_in_the_fusion_package():
    pipeline = {p.name for p in (ROOT / "engine" / "pipeline").glob("*.py")}
    fusion = {p.name for p in (ROOT / "engine" / "fusion").glob("*.py")}
    assert {"consistency.py", "dsm_raster.py", "fuse_maps.py", "settings.py"} <= fusion
    assert not pipeline & {"consistency.py", "dsm_tiles.py", "streamed.py", "halves.py", "reconstruct.py"}


def test_the_checkout_is_registered_by_one_helper():
    """``spec_from_file_location("tcsatmvs", ...)`` is written once, in checkout.py."""
    needle = "submodule_search" + "_locations"  # spelt apart, so that this file does not hold it
    found = []
    for path in sorted(ROOT.rglob("*.py")):
        if any(part.startswith(".") or part in ("build", "dist") for part in path.relative_to(ROOT).parts):
            continue
        text = path.read_text(encoding="utf-8")
        if needle in text:
            found.append(str(path.relative_to(ROOT)))
    assert found == ["checkout.py"]


def test_network_settings_are_frozen_and_checked():
    import pytest

    from tcsatmvs.engine.errors import PipelineError

    s = engine.NetworkSettings()
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.stage2_planes = 8
    with pytest.raises(PipelineError, match="stage2_planes"):
        engine.NetworkSettings(stage2_planes=1)
    with pytest.raises(PipelineError, match="min_confidence"):
        engine.NetworkSettings(min_confidence=1.5)
    with pytest.raises(PipelineError, match="proposal_weight must lie"):
        engine.NetworkSettings(proposal="gccc", proposal_weight=1.5)
    with pytest.raises(PipelineError, match="needs a proposal"):
        engine.NetworkSettings(proposal_weight=0.5)
    from tcsatmvs.engine.pipeline.matchers import ADAPT, SIGMA, WEIGHTS, capabilities, methods_with

    assert capabilities("tcsatmvs") == {ADAPT, WEIGHTS, SIGMA} and capabilities("gccc") == frozenset()
    assert methods_with(ADAPT) == ("tcsatmvs",)
