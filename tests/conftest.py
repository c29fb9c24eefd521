"""Test set-up: import the checkout as the package ``tcsatmvs`` wherever it lies (checkout.py)."""
import os
import runpy
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
runpy.run_path(str(ROOT / "checkout.py"))["register"]()
sys.path.insert(0, str(Path(__file__).resolve().parent))

#: modules whose every test runs QGIS (qgis_process.bin, Desktop under Xvfb, the packaged plugin)
QGIS_MODULES = {"test_qgis_process", "test_desktop", "test_package"}


def pytest_collection_modifyitems(config, items):
    """Mark each test by what it uses (pyproject.toml's markers): ``qgis`` where it runs QGIS,
    ``real_data`` where it reads ../shared/data; ``slow`` is set on the tests themselves."""
    for item in items:
        fixtures = set(getattr(item, "fixturenames", ()))
        module = item.module.__name__.rsplit(".", 1)[-1] if item.module else ""
        if fixtures & {"qgis_app", "processing"} or module in QGIS_MODULES:
            item.add_marker(pytest.mark.qgis)
        if "real_images" in fixtures or module == "test_real_data" or "SHARED_DATA" in vars(item.module):
            item.add_marker(pytest.mark.real_data)


SHARED_DATA = Path(os.environ.get("TCSATMVS_SHARED_DATA", ROOT.parent / "shared" / "data"))
REAL_IMAGES = sorted(SHARED_DATA.glob("pleiades_*/img_*.tif")) if SHARED_DATA.is_dir() else []


@pytest.fixture(scope="session")
def real_images():
    """The real Pléiades crops of ../shared/data (skips where absent)."""
    if not REAL_IMAGES:
        pytest.skip(f"real Pléiades data not found under {SHARED_DATA}")
    return REAL_IMAGES


@pytest.fixture(scope="session")
def qgis_app():
    """A headless QGIS application with Processing and the provider registered."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    os.environ.setdefault("XDG_RUNTIME_DIR", f"/tmp/runtime-{os.getuid()}")
    qgis_core = pytest.importorskip("qgis.core", reason="QGIS Python bindings not installed")
    sys.path.append("/usr/share/qgis/python/plugins")
    from qgis.testing import start_app

    app = start_app()
    from processing.core.Processing import Processing

    Processing.initialize()
    from tcsatmvs.algorithms.provider import TCSatMVSProvider

    registry = qgis_core.QgsApplication.processingRegistry()
    if registry.providerById("tcsatmvs") is None:
        _KEEP.append(TCSatMVSProvider())  # the registry does not own the Python object
        registry.addProvider(_KEEP[-1])
    return app


_KEEP: list = []


@pytest.fixture(scope="session")
def mixed512(tmp_path_factory):
    """The folder of a 512 x 512 synthetic 'mixed' scene at 2.1 m GSD (seed 47; views 0 and 2
    22 degrees off nadir, view 1 nadir)."""
    from tcsatmvs.engine.synthetic import make_scene

    out = tmp_path_factory.mktemp("mixed512") / "scene"
    make_scene(str(out), seed=47, size=(512, 512), terrain="mixed")
    return out


@pytest.fixture(scope="session")
def whu(tmp_path_factory):
    """A WHU-TLC-format folder (train and test) cut from one synthetic urban scene, 800 x 420 px;
    the scene itself is ``whu.parent / "scene"``."""
    from tcsatmvs.engine.datasets import export_whu_tlc
    from tcsatmvs.engine.synthetic import make_scene

    base = tmp_path_factory.mktemp("net")
    make_scene(str(base / "scene"), seed=31, size=(800, 420), terrain="urban")
    root = base / "whu"
    export_whu_tlc(str(base / "scene"), str(root), split="train")
    export_whu_tlc(str(base / "scene"), str(root), split="test")
    return root
