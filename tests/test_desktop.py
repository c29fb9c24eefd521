"""QGIS Desktop under Xvfb loads the plugin, lists it in the toolbox and shows its dialog."""
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
QGIS = shutil.which("qgis")
XVFB = shutil.which("xvfb-run")
QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"

pytestmark = pytest.mark.skipif(not (QGIS and XVFB), reason="qgis or xvfb-run not installed")


def test_desktop_loads_plugin_and_shows_dialog(tmp_path):
    base = tmp_path / "config"
    plugins = base / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    (plugins / "tcsatmvs").symlink_to(ROOT, target_is_directory=True)
    out = tmp_path / "out"
    out.mkdir()
    env = dict(os.environ, QGIS_CUSTOM_CONFIG_PATH=str(base), TCSATMVS_SMOKE_OUT=str(out),
               XDG_RUNTIME_DIR=f"/tmp/runtime-{os.getuid()}")
    env.pop("QT_QPA_PLATFORM", None)  # a real (virtual) X display this time
    subprocess.run([QGIS_PROCESS, "plugins", "enable", "tcsatmvs"], env=dict(env, QT_QPA_PLATFORM="offscreen"),
                   check=True, capture_output=True, timeout=300)
    proc = subprocess.run([XVFB, "-a", "-s", "-screen 0 1600x1000x24", QGIS, "--nologo", "--noversioncheck",
                           "--code", str(ROOT / "tests" / "desktop_smoke.py")],
                          env=env, capture_output=True, text=True, timeout=600)
    result_file = out / "result.json"
    assert result_file.exists(), proc.stdout[-3000:] + proc.stderr[-3000:]
    result = json.loads(result_file.read_text())
    assert result["ok"], result.get("error")
    assert result["plugin_loaded"] and result["provider"] == "TC-SatMVS"
    assert "tcsatmvs:reconstructdsm" in result["algorithms"]
    entries = result.get("toolbox_entries", [])
    assert "TC-SatMVS" in entries and "Reconstruct DSM from views" in entries, entries
    assert (out / "reconstructdsm_dialog.png").stat().st_size > 10_000
    shutil.copyfile(out / "reconstructdsm_dialog.png", tmp_path / "dialog.png")
    if os.environ.get("TCSATMVS_SCREENSHOT_DIR"):
        dest = Path(os.environ["TCSATMVS_SCREENSHOT_DIR"])
        dest.mkdir(parents=True, exist_ok=True)
        for png in out.glob("*.png"):
            shutil.copyfile(png, dest / png.name)
