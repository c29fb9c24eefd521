"""The plugin as users install it: the zip, installed into a fresh profile, scanned by Bandit.

The packaged plugin does not see the checkout's .venv, so QGIS runs it without torch: the
provider must still load, the RPC tools must work and torch-bound algorithms must say what
to install.
"""
import importlib.util
import json
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from helpers import synthetic_rpc, write_image

ROOT = Path(__file__).resolve().parent.parent
QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"
BANDIT = ROOT / ".bandit-venv" / "bin" / "bandit"


def _package_module():
    spec = importlib.util.spec_from_file_location("tcsatmvs_package", ROOT / "scripts" / "package.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    out = tmp_path_factory.mktemp("dist")
    return _package_module().build(out)


def test_zip_layout(package):
    names = zipfile.ZipFile(package).namelist()
    assert package.name == f"tcsatmvs-{_package_module().version()}.zip"
    assert {n.split("/")[0] for n in names} == {"tcsatmvs"}
    for required in ("metadata.txt", "__init__.py", "plugin.py", "LICENSE", "icon.png",
                     "algorithms/provider.py", "engine/rpc/model.py", "engine/network/model.py"):
        assert f"tcsatmvs/{required}" in names, required
    if (ROOT / "models" / "tcsatmvs_synthetic.pt").exists():
        assert "tcsatmvs/models/tcsatmvs_synthetic.pt" in names
    for q in (ROOT / "i18n").glob("*.qm"):
        assert f"tcsatmvs/i18n/{q.name}" in names
    # the README reads whole inside the plugin: what it links to and shows travels with it
    links = re.findall(r"\]\(([^)\s#]+)", (ROOT / "README.md").read_text(encoding="utf-8"))
    local = [t for t in links if "://" not in t]
    assert local and [t for t in local if f"tcsatmvs/{t}" not in names] == []
    forbidden = ("tests/", "benchmarks/", "scripts/", ".venv", "__pycache__", ".pyc", ".git", "dist/",
                 "Makefile", ".ci/", "data/", "runs/")
    assert not [n for n in names if any(f in n for f in forbidden)]


def _run(cmd, env, ok=True):
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    if ok:
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


@pytest.mark.skipif(not os.path.exists(QGIS_PROCESS), reason="qgis_process.bin not installed")
def test_installed_zip_runs_in_a_fresh_profile_without_torch(package, tmp_path):
    base = tmp_path / "config"
    plugins = base / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    zipfile.ZipFile(package).extractall(plugins)
    env = dict(os.environ, QGIS_CUSTOM_CONFIG_PATH=str(base), QT_QPA_PLATFORM="offscreen",
               XDG_RUNTIME_DIR=f"/tmp/runtime-{os.getuid()}")
    env.pop("PYTHONPATH", None)
    _run([QGIS_PROCESS, "plugins", "enable", "tcsatmvs"], env)
    listing = _run([QGIS_PROCESS, "list"], env).stdout
    assert "tcsatmvs:reconstructdsm" in listing and "tcsatmvs:trainmodel" in listing
    cam, rpc = synthetic_rpc()
    img = write_image(tmp_path / "view.tif", rpc, 1200, 1000)
    out = tmp_path / "fp.geojson"
    res = _run([QGIS_PROCESS, "--json", "run", "tcsatmvs:rpcfootprint", "--", f"INPUT={img}",
                f"OUTPUT={out}"], env).stdout
    assert Path(json.loads(res[res.index("{"):])["results"]["OUTPUT"]).exists()
    has_torch = _run(["/usr/bin/python3", "-c", "import torch"], env, ok=False).returncode == 0
    if not has_torch:  # the QGIS Python here has no torch: the clear error, with the command
        proc = _run([QGIS_PROCESS, "run", "tcsatmvs:reconstructdsm", "--", f"INPUTS={img}", f"INPUTS={img}",
                     f"OUTPUT={tmp_path / 'dsm.tif'}"], env, ok=False)
        text = proc.stdout + proc.stderr
        # Debian's Python is EXTERNALLY-MANAGED (PEP 668): the command installs into the user's site
        assert proc.returncode != 0 and "needs PyTorch" in text, text
        assert "python3.11 -m pip install --user --break-system-packages torch" in text, text
        assert not (tmp_path / "dsm.tif").exists()


@pytest.mark.skipif(not BANDIT.exists(), reason="no .bandit-venv (make test creates it)")
def test_bandit_reports_no_medium_or_high_finding(package, tmp_path):
    zipfile.ZipFile(package).extractall(tmp_path)
    proc = subprocess.run([str(BANDIT), "-r", "-q", "-ll", "-f", "json", str(tmp_path / "tcsatmvs")],
                          capture_output=True, text=True, timeout=300)
    report = json.loads(proc.stdout)
    findings = [(r["filename"], r["line_number"], r["test_id"], r["issue_severity"]) for r in report["results"]
                if r["issue_severity"] in ("MEDIUM", "HIGH")]
    assert findings == [] and proc.returncode == 0, findings


def test_metadata_for_the_plugin_repository():
    import configparser

    cfg = configparser.ConfigParser()
    cfg.read(ROOT / "metadata.txt", encoding="utf-8")
    g = cfg["general"]
    for key in ("name", "qgisMinimumVersion", "description", "about", "version", "author", "email",
                "repository", "tracker", "homepage", "changelog", "tags", "category", "icon"):
        assert g.get(key, "").strip(), key
    assert g["category"] == "Raster" and (ROOT / g["icon"]).is_file()
    assert g["changelog"].strip().startswith(g["version"])
    assert all(g[k].startswith("https://") for k in ("repository", "tracker", "homepage"))
