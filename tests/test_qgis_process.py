"""The plugin as qgis_process sees it: an isolated profile, the plugin enabled, a real run."""
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from helpers import synthetic_rpc, write_image

QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"
ROOT = Path(__file__).resolve().parent.parent

pytestmark = pytest.mark.skipif(not os.path.exists(QGIS_PROCESS), reason="qgis_process.bin not installed")


@pytest.fixture(scope="module")
def profile(tmp_path_factory):
    """QGIS_CUSTOM_CONFIG_PATH with the checkout linked as plugin 'tcsatmvs', enabled."""
    base = tmp_path_factory.mktemp("qgis-config")
    plugins = base / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    (plugins / "tcsatmvs").symlink_to(ROOT, target_is_directory=True)
    env = dict(os.environ, QGIS_CUSTOM_CONFIG_PATH=str(base), QT_QPA_PLATFORM="offscreen",
               XDG_RUNTIME_DIR=f"/tmp/runtime-{os.getuid()}")
    run([QGIS_PROCESS, "plugins", "enable", "tcsatmvs"], env)
    return env


def run(cmd, env):
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def parse_json(text):
    return json.loads(text[text.index("{"):])


def test_list_shows_the_provider(profile):
    out = run([QGIS_PROCESS, "list"], profile)
    assert "tcsatmvs:rpcfootprint" in out and "tcsatmvs:rpcproject" in out, out[-2000:]


def test_footprint_from_the_command_line(profile, tmp_path):
    cam, rpc = synthetic_rpc()
    img = write_image(tmp_path / "view.tif", rpc, 1200, 1000)
    out = tmp_path / "footprint.geojson"
    text = run([QGIS_PROCESS, "--json", "run", "tcsatmvs:rpcfootprint", "--",
                f"INPUT={img}", "HEIGHT=300", f"OUTPUT={out}"], profile)
    result = parse_json(text)
    assert Path(result["results"]["OUTPUT"]).exists()
    geo = json.loads(out.read_text())
    (feature,) = geo["features"]
    ring = np.array(feature["geometry"]["coordinates"][0])
    np.testing.assert_allclose(ring, rpc.footprint(300.0), atol=1e-6)
    assert feature["properties"]["file"] == "view.tif"


def test_bad_input_fails_cleanly(profile, tmp_path):
    from osgeo import gdal

    plain = tmp_path / "norpc.tif"
    gdal.GetDriverByName("GTiff").Create(str(plain), 8, 8, 1)
    out = tmp_path / "never.geojson"
    proc = subprocess.run([QGIS_PROCESS, "run", "tcsatmvs:rpcfootprint", "--",
                           f"INPUT={plain}", f"OUTPUT={out}"], env=profile, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode != 0
    assert "no RPC found" in proc.stdout + proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    assert not out.exists()


@pytest.mark.slow
def test_reconstructdsm_with_repeated_inputs(profile, tmp_path):
    """qgis_process.bin run tcsatmvs:reconstructdsm -- INPUTS=a INPUTS=b INPUTS=c OUTPUT=dsm.tif,
    the views given as the quick start says: tiled DIMAP products through their DIM_*.XML, on an
    EXTENT (xmin,xmax,ymin,ymax [CRS]) that the DSM then covers."""
    from helpers import write_dimap_product
    from osgeo import gdal

    from tcsatmvs.engine.synthetic import make_scene

    scene = tmp_path / "scene"
    make_scene(str(scene), seed=43, size=(160, 160), terrain="hills")
    dims = [write_dimap_product(str(tmp_path / f"PROD_{i}"), scene / f"view_{i}.tif",
                                product_id=f"PHR1A_P_20130417103655{i}_SEN_TEST") for i in range(3)]
    meta = json.loads((scene / "scene.json").read_text())
    x0, y0, x1, y1 = meta["world_bounds"]
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    extent = f"{cx - 90:.3f},{cx + 90:.3f},{cy - 60:.3f},{cy + 60:.3f} [{meta['crs']}]"
    dsm = tmp_path / "dsm.tif"
    text = run([QGIS_PROCESS, "--json", "run", "tcsatmvs:reconstructdsm", "--",
                *(f"INPUTS={d}" for d in dims), f"EXTENT={extent}", f"OUTPUT={dsm}", "VERTICAL_DATUM=1",
                f"OUTPUT_POINTS={tmp_path / 'p.laz'}", f"OUTPUT_QUALITY={tmp_path / 'q'}",
                f"OUTPUT_REPORT={tmp_path / 'run.html'}"], profile)
    result = parse_json(text)["results"]
    assert Path(result["OUTPUT"]) == dsm and dsm.exists()
    assert Path(result["OUTPUT_SUMMARY"]) == tmp_path / "dsm.json"
    assert Path(result["OUTPUT_REPORT"]) == tmp_path / "run.html"
    assert sorted(os.listdir(tmp_path / "q")) == ["dsm_filled.tif", "dsm_points.tif", "dsm_spread.tif", "dsm_views.tif"]
    page = (tmp_path / "run.html").read_text()
    assert "qgis_process run tcsatmvs:reconstructdsm --" in page and "VERTICAL_DATUM=1" in page
    assert "tile 1 of" in (tmp_path / "run.log").read_text()
    import laspy

    assert len(laspy.read(str(tmp_path / "p.laz")).points) == json.loads((tmp_path / "dsm.json").read_text())["points"]
    assert "EGM96" in gdal.Open(str(dsm)).GetSpatialRef().GetName()
    summary = json.loads((tmp_path / "dsm.json").read_text())
    assert sorted(v["path"] for v in summary["views"]) == sorted(dims)
    assert {v["acquired_from"] for v in summary["views"]} == {"DIMAP IMAGING_DATE IMAGING_TIME"}
    ds = gdal.Open(str(dsm))
    gt = ds.GetGeoTransform()
    assert gt[0] <= cx - 90 < gt[0] + gt[1] and abs(ds.RasterXSize * gt[1] - 180) <= 2 * gt[1]
    assert (ds.ReadAsArray() > -9999).mean() > 0.9


def test_a_missing_input_file_is_named(profile, tmp_path):
    """QGIS alone would say "Incorrect parameter value for INPUTS"; the algorithm names the file."""
    from tcsatmvs.engine.synthetic import make_scene

    scene = tmp_path / "scene"
    make_scene(str(scene), seed=43, size=(96, 96), terrain="hills")
    missing = tmp_path / "view_9.tif"
    dsm = tmp_path / "dsm.tif"
    proc = subprocess.run([QGIS_PROCESS, "run", "tcsatmvs:reconstructdsm", "--", f"INPUTS={scene / 'view_0.tif'}",
                           f"INPUTS={missing}", f"OUTPUT={dsm}"], env=profile, capture_output=True, text=True,
                          timeout=300)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0 and f"INPUTS: file not found: {missing}" in text, text[-2000:]
    assert "Traceback" not in text and not dsm.exists()


@pytest.mark.slow
def test_reconstructdsm_on_a_local_dask_cluster(profile, tmp_path):
    """Inside QGIS sys.executable is QGIS itself: the local cluster must start real Python workers."""
    pytest.importorskip("distributed")
    from osgeo import gdal

    from tcsatmvs.engine.synthetic import make_scene

    scene = tmp_path / "scene"
    make_scene(str(scene), seed=43, size=(160, 160), terrain="hills")
    dsm = tmp_path / "dsm.tif"
    text = run([QGIS_PROCESS, "--json", "run", "tcsatmvs:reconstructdsm", "--",
                *(f"INPUTS={scene / f'view_{i}.tif'}" for i in range(3)), "METHOD=0", "SCHEDULER=local:2",
                f"OUTPUT={dsm}"], profile)
    result = parse_json(text)
    assert Path(result["results"]["OUTPUT"]) == dsm and (gdal.Open(str(dsm)).ReadAsArray() > -9999).mean() > 0.3
    assert json.loads((tmp_path / "dsm.json").read_text())["scheduler"] == "local:2"
    assert not (tmp_path / ".dsm.tif.work").exists()


def test_a_dimap_product_through_its_dim_file(profile, real_images, tmp_path):
    """A real view laid out as a 2 x 1 tiled DIMAP product and given as its DIM_*.XML, as the
    README says: QGIS opens it and the footprint is the GeoTIFF's RPC's (pixels and RPC through
    the product)."""
    from helpers import write_dimap_product

    from tcsatmvs.engine.rpc import RPCModel

    tif = str(real_images[0])
    dim = write_dimap_product(str(tmp_path / "PROD"), tif)
    out = tmp_path / "dim.geojson"
    run([QGIS_PROCESS, "--json", "run", "tcsatmvs:rpcfootprint", "--", f"INPUT={dim}", "HEIGHT=2300",
         f"OUTPUT={out}"], profile)
    (feature,) = json.loads(out.read_text())["features"]
    ring = np.array(feature["geometry"]["coordinates"][0])
    np.testing.assert_allclose(ring, RPCModel.from_file(tif).footprint(2300.0), atol=1e-9)
    assert feature["properties"]["file"] == os.path.basename(dim)
