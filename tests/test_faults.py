"""Faults and bad input: each a clear error naming the problem, found before the work starts,
and nothing left at an output path — on an error, a cancellation in any stage, or SIGKILL."""
import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap

import pytest
from osgeo import gdal

from tcsatmvs.engine.errors import EngineError, PipelineError, RPCError
from tcsatmvs.engine.pipeline import (
    FusionSettings,
    MatcherSettings,
    OrientationSettings,
    Outputs,
    prepare,
    reconstruct_dsm,
)
from tcsatmvs.engine.progress import Progress
from tcsatmvs.engine.requirements import MissingPackageError, install_command
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.synthetic import make_scene

GCCC = MatcherSettings(method="gccc", device="cpu")


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("faults") / "scene"
    make_scene(str(out), seed=43, size=(256, 256), terrain="hills")
    meta = json.loads((out / "scene.json").read_text())
    return out, [str(out / v["file"]) for v in meta["view"]]


@pytest.fixture(scope="module")
def maps(scene, tmp_path_factory):
    """Height maps of the scene (GCCC), from Estimate height maps."""
    from tcsatmvs.engine.pipeline import estimate_height_maps

    folder = tmp_path_factory.mktemp("faults_maps") / "maps"
    return estimate_height_maps(scene[1], str(folder), GCCC)


def _copy_with_rpc(src, dst, rpc):
    gdal.Translate(str(dst), str(src))
    ds = gdal.Open(str(dst), gdal.GA_Update)
    ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
    ds = None
    return str(dst)


def _outputs(folder):
    """The files in ``folder``, a run's work folder (kept for a resumed run) left out."""
    return sorted(p.name for p in folder.iterdir() if not p.name.endswith(".work")) if folder.exists() else []


# ---------------------------------------------------------------- degenerate RPCs
def test_a_malformed_coefficient_list_is_named(scene, tmp_path):
    """GDAL reads a coefficient list of the wrong length as 20 zeros: named, not "no overlap"."""
    views = scene[1]
    bad = str(tmp_path / "bad.tif")
    gdal.Translate(bad, views[0])
    md = gdal.Open(views[0]).GetMetadata("RPC")
    md["SAMP_NUM_COEFF"] = " ".join(md["SAMP_NUM_COEFF"].split()[:19])  # 19 coefficients
    ds = gdal.Open(bad, gdal.GA_Update)
    ds.SetMetadata(md, "RPC")
    ds = None
    assert set(gdal.Open(bad).GetMetadata("RPC")["SAMP_NUM_COEFF"].split()) == {"0"}
    with pytest.raises(RPCError, match=r"bad.tif: SAMP_NUM_COEFF is identically zero"):
        reconstruct_dsm([bad, *views[1:]], str(tmp_path / "dsm.tif"), GCCC)
    assert _outputs(tmp_path) == ["bad.tif"]


def test_a_denominator_without_its_constant_term_is_named(scene):
    rpc = RPCModel.from_file(scene[1][0])
    md = rpc.to_gdal_metadata()
    md["LINE_DEN_COEFF"] = " ".join(["0"] + md["LINE_DEN_COEFF"].split()[1:])
    with pytest.raises(RPCError, match=r"x.tif: LINE_DEN_COEFF has a zero constant term"):
        RPCModel.from_gdal_metadata(md, "x.tif")


# ---------------------------------------------------------------- views
def test_the_same_image_twice_is_named(scene, tmp_path):
    views = scene[1]
    with pytest.raises(PipelineError, match=r"view_0.tif is given twice"):
        prepare([views[0], views[1], views[0]])
    copy = str(tmp_path / "copy.tif")
    shutil.copy(views[0], copy)
    with pytest.raises(PipelineError, match=r"view_0.tif and .*copy.tif have the same size and the same RPC"):
        prepare([views[0], copy])


def test_views_without_a_stereo_base_are_named(scene, tmp_path):
    """A second image seen from the same direction (the RPC moved by a pixel) has no parallax."""
    views = scene[1]
    rpc = RPCModel.from_file(views[1])
    twin = _copy_with_rpc(views[1], tmp_path / "twin.tif", rpc.crop(1, 0, rpc.image_size[0], rpc.image_size[1]))
    with pytest.raises(PipelineError, match=r"no stereo base .* within 0.0\d° of every other view's"):
        prepare([views[1], twin])
    assert len(prepare([views[1], twin, views[0]])[0]) == 3  # a third view gives both a base


# ---------------------------------------------------------------- parameters and outputs, before any work
def test_bad_numbers_and_unwritable_outputs_are_named_before_any_work(scene, tmp_path):
    views = scene[1]
    seen = []

    def progress(fraction, message):
        seen.append(message)

    with pytest.raises(PipelineError, match=r"resolution must be a positive number of metres, got -1"):
        reconstruct_dsm(views, str(tmp_path / "dsm.tif"), GCCC, FusionSettings(resolution=-1.0), progress=progress)
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    with pytest.raises(EngineError, match=r"the DSM .*a_file/dsm.tif cannot be written: .*a_file is a file"):
        reconstruct_dsm(views, str(blocker / "dsm.tif"), GCCC, progress=progress)
    with pytest.raises(EngineError, match=r"the height maps folder .*a_file/maps cannot be written"):
        reconstruct_dsm(views, str(tmp_path / "dsm.tif"), GCCC, outputs=Outputs(height_maps=str(blocker / "maps")),
                        progress=progress)
    with pytest.raises(PipelineError, match=r"the minimum height \(900 m\) must be below the maximum"):
        reconstruct_dsm(views, str(tmp_path / "dsm.tif"), GCCC,
                        orientation=OrientationSettings(height_range=(900.0, 100.0)), progress=progress)
    assert seen == [] and _outputs(tmp_path) == ["a_file"]
    if os.geteuid() != 0:  # root writes everywhere
        locked = tmp_path / "locked"
        locked.mkdir()
        locked.chmod(0o555)
        try:
            with pytest.raises(EngineError, match=r"locked is not writable"):
                reconstruct_dsm(views, str(locked / "dsm.tif"), GCCC)
        finally:
            locked.chmod(0o755)


def test_a_missing_package_is_named_with_its_install_command(scene, tmp_path, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "laspy" else real(name, *a))
    with pytest.raises(MissingPackageError, match=r"laspy is needed for the point cloud .*p.las.* -m pip install"):
        reconstruct_dsm(scene[1], str(tmp_path / "dsm.tif"), GCCC, outputs=Outputs(points=str(tmp_path / "p.las")))
    assert _outputs(tmp_path) == []
    # Debian 12's Python is EXTERNALLY-MANAGED (PEP 668): a plain pip install is refused there
    assert install_command("torch", managed=True).endswith(" -m pip install --user --break-system-packages torch")
    assert install_command("torch", managed=False).endswith(" -m pip install torch")


def test_the_debian_system_python_is_detected_as_externally_managed():
    """Run by Debian's own Python (not this venv's), the hint installs into the user's site."""
    from helpers import package_preamble

    probe = ("import sysconfig, os; "
             "print(os.path.exists(os.path.join(sysconfig.get_path('stdlib'), 'EXTERNALLY-MANAGED')))")
    if not os.path.exists("/usr/bin/python3") or subprocess.run(
            ["/usr/bin/python3", "-I", "-c", probe], capture_output=True, text=True).stdout.strip() != "True":
        pytest.skip("no EXTERNALLY-MANAGED system Python here")
    code = package_preamble() + ("from tcsatmvs.engine.requirements import install_command\n"
                                 "print(install_command('torch'))")
    out = subprocess.run(["/usr/bin/python3", "-I", "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "/usr/bin/python3 -m pip install --user --break-system-packages torch"


# ---------------------------------------------------------------- cancellation in every stage
def _cancel_at(word):
    """(progress, is_canceled): canceled from the first message containing ``word`` on."""
    state = {"hit": False}

    def progress(fraction, message):
        state["hit"] = state["hit"] or (word in (message or ""))

    return progress, lambda: state["hit"]


@pytest.mark.parametrize("stage", ["block adjustment", "(height map 2 of"])
def test_canceling_the_matching_writes_nothing(scene, tmp_path, stage):
    progress, canceled = _cancel_at(stage)
    out = tmp_path / "out"
    with pytest.raises(InterruptedError):
        reconstruct_dsm(scene[1], str(out / "dsm.tif"), GCCC,
                        outputs=Outputs(points=str(out / "p.las"), height_maps=str(out / "maps")),
                        progress=Progress(progress, canceled))
    assert canceled() and _outputs(out) in ([], ["maps"]) and _outputs(out / "maps") == []


@pytest.mark.parametrize("stage", ["median", "consistency", "rasterizing"])
def test_canceling_the_fusion_writes_nothing(maps, tmp_path, stage):
    from tcsatmvs.engine.pipeline import fuse_height_maps

    progress, canceled = _cancel_at(stage)
    with pytest.raises(InterruptedError):
        fuse_height_maps(maps.height_maps, str(tmp_path / "dsm.tif"), maps.confidences,
                         fusion=FusionSettings(median_size=3), outputs=Outputs(points=str(tmp_path / "p.las")),
                         progress=Progress(progress, canceled))
    assert canceled() and _outputs(tmp_path) == []


def test_canceling_the_accuracy_report_writes_nothing(maps, scene, tmp_path):
    from tcsatmvs.engine.accuracy import evaluate_dsm, write_report
    from tcsatmvs.engine.pipeline import fuse_height_maps

    dsm = str(tmp_path / "dsm.tif")
    fuse_height_maps(maps.height_maps, dsm, maps.confidences)
    truth = str(scene[0] / "dsm.tif")
    for stage in ("resampling", "metrics", "co-registration"):
        progress, canceled = _cancel_at(stage)
        with pytest.raises(InterruptedError):
            evaluate_dsm(dsm, truth, progress=Progress(progress, canceled))
    ev = evaluate_dsm(dsm, truth)
    report = tmp_path / "report"
    report.mkdir()
    with pytest.raises(InterruptedError):
        write_report(ev, str(report / "r.html"), str(report / "r.json"), str(report / "d.tif"), lambda: True)
    assert _outputs(report) == []


# ---------------------------------------------------------------- SIGKILL
KILLED_RUN = textwrap.dedent("""
    import sys
    from tcsatmvs.engine.pipeline import MatcherSettings, Outputs, reconstruct_dsm

    def progress(fraction, message):
        print(message, flush=True)

    reconstruct_dsm(sys.argv[1:-1], sys.argv[-1], MatcherSettings(method="gccc", device="cpu"),
                    outputs=Outputs(points=sys.argv[-1][:-4] + ".las"), progress=progress)
""")


@pytest.mark.parametrize("stage", ["(height map 3 of", "rasterizing"])
def test_a_killed_run_leaves_no_file_at_the_output_paths(scene, tmp_path, stage):
    out = tmp_path / "out"
    out.mkdir()
    from helpers import package_preamble

    proc = subprocess.Popen([sys.executable, "-c", package_preamble() + KILLED_RUN, *scene[1], str(out / "dsm.tif")],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        for line in proc.stdout:
            if stage in line:
                proc.send_signal(signal.SIGKILL)
                break
        else:
            pytest.fail(f"the run ended before {stage!r}")
    finally:
        proc.kill()
        proc.wait(60)
    assert proc.returncode == -signal.SIGKILL
    assert not any(os.path.exists(out / name) for name in ("dsm.tif", "dsm.json", "dsm.las"))
    assert all(name.startswith(".tmp-") for name in _outputs(out))  # only a temporary file, if any
    assert (out / ".dsm.tif.work" / "run.json").exists()  # the tiles it finished, for a resumed run
