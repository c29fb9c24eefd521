"""The Processing algorithms, driven through processing.run in a headless QGIS."""
import json
import os

import numpy as np
import pytest
from helpers import synthetic_rpc, write_image


@pytest.fixture(scope="module")
def processing(qgis_app):
    import processing as proc

    return proc


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    cam, rpc = synthetic_rpc()
    path = tmp_path_factory.mktemp("img") / "view.tif"
    write_image(path, rpc, 1200, 1000)
    return str(path), cam, rpc


def features(layer):
    return list(layer.getFeatures())


def test_provider_lists_algorithms(qgis_app):
    from qgis.core import QgsApplication

    provider = QgsApplication.processingRegistry().providerById("tcsatmvs")
    assert provider is not None and provider.name() == "TC-SatMVS"
    ids = sorted(a.id() for a in provider.algorithms())
    assert ids == sorted(f"tcsatmvs:{name}" for name in (
        "rpcfootprint", "rpcproject", "adjustrpc", "syntheticscene", "dsmaccuracy", "reconstructdsm",
        "estimateheightmaps", "fuseheightmaps", "trainmodel", "orthorectify", "monoplot"))
    for alg in provider.algorithms():
        assert alg.shortHelpString() and alg.helpUrl().startswith("https://")


def test_help_and_defaults_are_the_engines(qgis_app):
    """Each default a parameter shows, and each value its help states, is the engine's (settings,
    tile size, the weights' card): changing one there changes it here, and a copy that drifted
    fails."""
    from qgis.core import QgsApplication

    from tcsatmvs.algorithms.view_parameters import ENGINE_METHODS
    from tcsatmvs.engine.fusion.rasterize import AGGREGATIONS
    from tcsatmvs.engine.fusion.settings import RESOLUTION_GSD, FusionSettings
    from tcsatmvs.engine.matching import GCCCParams
    from tcsatmvs.engine.pipeline.matchers import METHODS, shipped_card
    from tcsatmvs.engine.pipeline.settings import ADJUSTMENTS, MatcherSettings, OrientationSettings, RunSettings
    from tcsatmvs.engine.pipeline.tiled_matching import TILE_HW

    registry = QgsApplication.processingRegistry()
    fusion, run = FusionSettings(), RunSettings()
    for name in ("reconstructdsm", "estimateheightmaps", "fuseheightmaps"):
        alg = registry.algorithmById(f"tcsatmvs:{name}")
        memory = alg.parameterDefinition("MAX_MEMORY_GB")
        assert memory.defaultValue() == run.max_memory_gb == 4.0
        assert f"{TILE_HW[0]} x {TILE_HW[1]} pixels" in memory.help() and TILE_HW == (384, 768)
    rec = registry.algorithmById("tcsatmvs:reconstructdsm")
    assert RESOLUTION_GSD == 2.5 and "rasterized at 2.5 times the GSD" in rec.shortHelpString()
    assert "default 2.5 times" in rec.parameterDefinition("RESOLUTION").help()
    assert rec.parameterDefinition("FILL_HOLES").defaultValue() == fusion.fill_holes_cells == 0
    assert ENGINE_METHODS[rec.parameterDefinition("METHOD").defaultValue()] == MatcherSettings().method
    assert set(ENGINE_METHODS) == {*METHODS, "auto"}  # every matcher has a label
    assert rec.parameterDefinition("ORIENT").defaultValue() is True and OrientationSettings().adjust == "shift"
    assert ADJUSTMENTS[1 + rec.parameterDefinition("CORRECTION").defaultValue()] == "shift"
    card = shipped_card()
    if card is not None and card.refine_from_gsd_m is not None:
        text = rec.parameterDefinition("METHOD").help()
        assert f"TC-SatMVS refining GCCC from {card.refine_from_gsd_m:g} m GSD" in text
        assert f"adapted to the views from {card.adapted_default_from_gsd_m:g} m" in text
        assert f"{card.refine_proposal_weight:g} × GCCC's" in text
    fuse = registry.algorithmById("tcsatmvs:fuseheightmaps")
    assert AGGREGATIONS[fuse.parameterDefinition("AGGREGATION").defaultValue()] == fusion.aggregation
    assert fuse.parameterDefinition("MIN_VIEWS").defaultValue() == fusion.min_views
    assert "within 1 px, heights within 2 m" in fuse.parameterDefinition("MIN_VIEWS").help()
    assert (fusion.max_reprojection_px, fusion.max_height_diff_m) == (1.0, 2.0)
    assert "else GCCC's 0.35" in fuse.parameterDefinition("MIN_CONFIDENCE").help() and GCCCParams.min_score == 0.35
    from tcsatmvs.engine.accuracy.evaluate import RESAMPLING, EvaluationSettings
    from tcsatmvs.engine.ortho.orthorectify import RESAMPLINGS, OrthoSettings

    ortho, ev = registry.algorithmById("tcsatmvs:orthorectify"), registry.algorithmById("tcsatmvs:dsmaccuracy")
    assert ortho.parameterDefinition("MAX_MEMORY_GB").defaultValue() == OrthoSettings().max_memory_gb == 2.0
    assert RESAMPLINGS[ortho.parameterDefinition("RESAMPLING").defaultValue()] == OrthoSettings().resampling
    assert ortho.parameterDefinition("TRUE_ORTHO").defaultValue() is OrthoSettings().true_ortho is True
    assert ev.parameterDefinition("COREGISTER").defaultValue() is EvaluationSettings().coregister is True
    assert RESAMPLING[ev.parameterDefinition("REFERENCE_RESAMPLING").defaultValue()] == "bilinear"


def test_footprint(processing, image, tmp_path):
    path, cam, rpc = image
    out = str(tmp_path / "fp.gpkg")
    res = processing.run("tcsatmvs:rpcfootprint", {"INPUT": path, "HEIGHT": 250.0, "OUTPUT": out})
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(res["OUTPUT"], "fp", "ogr")
    assert layer.isValid() and layer.crs().authid() == "EPSG:4326"
    (f,) = features(layer)
    assert f["file"] == "view.tif" and f["height"] == pytest.approx(250.0)
    assert 20.0 < f["zenith"] < 28.0
    ring = np.array([(p.x(), p.y()) for p in f.geometry().asPolygon()[0]])
    np.testing.assert_allclose(ring, rpc.footprint(250.0), atol=1e-9)
    lon, lat, _ = cam.localize(-0.5, -0.5, 250.0)
    assert ring[0] == pytest.approx([float(lon), float(lat)], abs=1e-7)


def test_footprint_default_height_is_height_off(processing, image):
    path, _, rpc = image
    res = processing.run("tcsatmvs:rpcfootprint", {"INPUT": path, "OUTPUT": "memory:"})
    (f,) = features(res["OUTPUT"])
    assert f["height"] == pytest.approx(rpc.height_off)


def test_footprint_from_rpc_sidecar(processing, image, tmp_path):
    from osgeo import gdal

    path, _, rpc = image
    plain = str(tmp_path / "plain.tif")
    gdal.GetDriverByName("GTiff").Create(plain, 1200, 1000, 1)
    from tcsatmvs.engine.rpc import write_whu_tlc

    side = str(tmp_path / "plain.rpc")
    write_whu_tlc(rpc, side)
    res = processing.run("tcsatmvs:rpcfootprint",
                         {"INPUT": plain, "RPC_FILE": side, "HEIGHT": 100.0, "OUTPUT": "memory:"})
    (f,) = features(res["OUTPUT"])
    ring = np.array([(p.x(), p.y()) for p in f.geometry().asPolygon()[0]])
    np.testing.assert_allclose(ring, rpc.footprint(100.0), atol=1e-7)


def test_footprint_without_rpc_names_the_layer(processing, tmp_path):
    from osgeo import gdal
    from qgis.core import QgsProcessingException

    plain = str(tmp_path / "norpc.tif")
    gdal.GetDriverByName("GTiff").Create(plain, 10, 10, 1)
    with pytest.raises(QgsProcessingException, match=r"norpc.*no RPC found"):
        processing.run("tcsatmvs:rpcfootprint", {"INPUT": plain, "OUTPUT": "memory:"})


def point_layer(points, heights, crs="EPSG:4326", extra=None):
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsPointXY, QgsVectorLayer
    from qgis.PyQt.QtCore import QVariant

    layer = QgsVectorLayer(f"Point?crs={crs}", "pts", "memory")
    pr = layer.dataProvider()
    fields = [QgsField("name", QVariant.String), QgsField("z", QVariant.Double)]
    for name in extra or ():
        fields.append(QgsField(name, QVariant.Double))
    pr.addAttributes(fields)
    layer.updateFields()
    feats = []
    for i, ((x, y), h) in enumerate(zip(points, heights)):
        f = QgsFeature(layer.fields())
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(float(x), float(y))))
        attrs = [f"p{i}", None if h is None else float(h)]
        if extra:
            attrs += [float(v) for v in extra_values(extra, i)]
        f.setAttributes(attrs)
        feats.append(f)
    pr.addFeatures(feats)
    return layer


_EXTRA = {}


def extra_values(names, i):
    return [_EXTRA[n][i] for n in names]


def test_ground_to_image(processing, image):
    path, cam, rpc = image
    c = np.array([10.0, 600.0, 1150.0, 5000.0])
    r = np.array([20.0, 500.0, 980.0, 10.0])
    h = np.array([0.0, 300.0, 1100.0, 50.0])
    lon, lat = rpc.localize(c, r, h)
    layer = point_layer(zip(lon, lat), h)
    res = processing.run("tcsatmvs:rpcproject", {
        "INPUT": layer, "IMAGE": path, "DIRECTION": 0, "HEIGHT_FIELD": "z", "OUTPUT": "memory:"})
    out = features(res["OUTPUT"])
    np.testing.assert_allclose([f["col"] for f in out], c, atol=1e-6)
    np.testing.assert_allclose([f["row"] for f in out], r, atol=1e-6)
    assert [f["in_image"] for f in out] == [True, True, True, False]
    # the corner convention adds half a pixel
    res = processing.run("tcsatmvs:rpcproject", {
        "INPUT": layer, "IMAGE": path, "DIRECTION": 0, "HEIGHT_FIELD": "z",
        "PIXEL_CONVENTION": 1, "OUTPUT": "memory:"})
    np.testing.assert_allclose([f["col"] for f in features(res["OUTPUT"])], c + 0.5, atol=1e-6)


def test_ground_to_image_from_projected_crs(processing, image):
    from pyproj import Transformer

    path, _, rpc = image
    lon, lat = rpc.localize(np.array([100.0, 900.0]), np.array([50.0, 700.0]), 200.0)
    x, y = Transformer.from_crs("EPSG:4326", "EPSG:32650", always_xy=True).transform(lon, lat)
    layer = point_layer(zip(x, y), [None, None], crs="EPSG:32650")
    res = processing.run("tcsatmvs:rpcproject", {
        "INPUT": layer, "IMAGE": path, "DIRECTION": 0, "HEIGHT": 200.0, "OUTPUT": "memory:"})
    out = features(res["OUTPUT"])
    np.testing.assert_allclose([f["col"] for f in out], [100.0, 900.0], atol=1e-5)
    assert res["OUTPUT"].crs().authid() == "EPSG:32650"


def test_image_to_ground(processing, image):
    path, cam, rpc = image
    c = np.array([10.0, 600.0, 1150.0])
    r = np.array([20.0, 500.0, 980.0])
    h = np.array([0.0, 300.0, 1100.0])
    _EXTRA.update({"c": c, "r": r})
    layer = point_layer(zip(c * 0, r * 0), h, extra=["c", "r"])
    res = processing.run("tcsatmvs:rpcproject", {
        "INPUT": layer, "IMAGE": path, "DIRECTION": 1, "HEIGHT_FIELD": "z",
        "COL_FIELD": "c", "ROW_FIELD": "r", "OUTPUT": "memory:"})
    out = features(res["OUTPUT"])
    lon, lat = rpc.localize(c, r, h)
    np.testing.assert_allclose([f["lon"] for f in out], lon, atol=1e-10)
    np.testing.assert_allclose([f.geometry().asPoint().y() for f in out], lat, atol=1e-10)
    assert res["OUTPUT"].crs().authid() == "EPSG:4326"
    # geometry x / y as col / row when no fields are given
    layer = point_layer(zip(c, r), h)
    res = processing.run("tcsatmvs:rpcproject", {
        "INPUT": layer, "IMAGE": path, "DIRECTION": 1, "HEIGHT_FIELD": "z", "OUTPUT": "memory:"})
    np.testing.assert_allclose([f["lat"] for f in features(res["OUTPUT"])], lat, atol=1e-10)


def test_project_bad_field(processing, image):
    from qgis.core import QgsProcessingException

    path, _, _ = image
    layer = point_layer([(114.3, 30.5)], [1.0])
    with pytest.raises(QgsProcessingException):
        processing.run("tcsatmvs:rpcproject", {
            "INPUT": layer, "IMAGE": path, "HEIGHT_FIELD": "nosuchfield", "OUTPUT": "memory:"})


def test_synthetic_scene_algorithm(processing, tmp_path):
    import json

    out = tmp_path / "scene"
    res = processing.run("tcsatmvs:syntheticscene", {
        "SEED": 3, "WIDTH": 128, "HEIGHT": 96, "TERRAIN": 2, "VIEWS": 3, "GSD": 2.1,
        "OUTPUT_FOLDER": str(out)})
    meta = json.loads((out / "scene.json").read_text())
    assert meta["terrain"] == "urban" and meta["size"] == [128, 96] and meta["seed"] == 3
    assert res["DSM"].endswith("dsm.tif") and len(res["VIEW_LAYERS"]) == 3
    assert meta["realism"]["jpeg2000_bpp"] > 0 and "true_rpc" in meta["view"][0]  # Real by default
    processing.run("tcsatmvs:syntheticscene", {"SEED": 3, "WIDTH": 64, "HEIGHT": 64, "REALISM": 0,
                                               "OUTPUT_FOLDER": str(tmp_path / "ideal")})
    assert "realism" not in json.loads((tmp_path / "ideal" / "scene.json").read_text())
    processing.run("tcsatmvs:syntheticscene", {"SEED": 3, "WIDTH": 64, "HEIGHT": 64, "MULTI_DATE": True,
                                               "OUTPUT_FOLDER": str(tmp_path / "dates")})
    assert json.loads((tmp_path / "dates" / "scene.json").read_text())["realism"]["multi_date"] is True
    with pytest.raises(Exception, match="need the Real realism"):
        processing.run("tcsatmvs:syntheticscene", {"WIDTH": 64, "HEIGHT": 64, "REALISM": 0, "MULTI_DATE": True,
                                                   "OUTPUT_FOLDER": str(tmp_path / "bad")})


def test_synthetic_scene_refuses_a_full_folder(processing, tmp_path):
    from qgis.core import QgsProcessingException

    (tmp_path / "keep.txt").write_text("x")
    with pytest.raises(QgsProcessingException, match="not empty"):
        processing.run("tcsatmvs:syntheticscene", {"WIDTH": 64, "HEIGHT": 64,
                                                   "OUTPUT_FOLDER": str(tmp_path)})


def test_canceled_algorithm_says_so_and_writes_nothing(processing, tmp_path):
    from qgis.core import QgsProcessingFeedback

    class Feedback(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.infos = []

        def pushInfo(self, info):  # noqa: N802
            self.infos.append(info)

    fb = Feedback()
    fb.cancel()
    out = tmp_path / "scene"
    res = processing.run("tcsatmvs:syntheticscene", {"WIDTH": 64, "HEIGHT": 64, "OUTPUT_FOLDER": str(out)},
                         feedback=fb)
    assert res == {}
    assert "Canceled: no scene was written" in fb.infos
    assert not out.exists() or not any(out.iterdir())


def test_run_engine_maps_engine_errors_and_cancellation(qgis_app):
    from qgis.core import QgsProcessingException

    from tcsatmvs.algorithms.base import BaseAlgorithm
    from tcsatmvs.engine.errors import EngineError

    class Feedback:
        def __init__(self):
            self.infos = []

        def pushInfo(self, info):  # noqa: N802
            self.infos.append(info)

    def fail(exc):
        raise exc

    assert BaseAlgorithm.run_engine(lambda: 7) == 7
    fb = Feedback()
    assert BaseAlgorithm.run_engine(lambda: fail(InterruptedError()), fb, "stopped") is None
    assert fb.infos == ["stopped"]
    with pytest.raises(QgsProcessingException, match="^view_2.tif: no RPC$"):
        BaseAlgorithm.run_engine(lambda: fail(EngineError("view_2.tif: no RPC")))
    with pytest.raises(ZeroDivisionError):  # a bug is not dressed up as a user error
        BaseAlgorithm.run_engine(lambda: 1 / 0)


def test_dsm_accuracy_algorithm(processing, tmp_path):
    import json

    from test_accuracy import grid_xy, surface, write

    x, y = grid_xy(2.0, (200, 200))
    ref = write(tmp_path / "ref.tif", surface(x, y), 2.0)
    dsm = write(tmp_path / "dsm.tif", surface(x - 2.0, y) + 0.5, 2.0)
    res = processing.run("tcsatmvs:dsmaccuracy", {
        "DSM": dsm, "REFERENCE_DSM": ref, "COREGISTER": True, "EVALUATION_GRID": 0,
        "OUTPUT_HTML": str(tmp_path / "r.html"), "OUTPUT_JSON": str(tmp_path / "r.json"),
        "OUTPUT_DIFFERENCE": str(tmp_path / "diff.tif")})
    data = json.loads((tmp_path / "r.json").read_text())
    assert res["MAE"] == pytest.approx(data["mae"]) and res["SHIFT_DX"] == pytest.approx(-2.0, abs=0.2)
    assert res["COREGISTERED_RMSE"] < 0.1 < res["RMSE"]
    assert (tmp_path / "r.html").exists() and (tmp_path / "diff.tif").exists()


def test_dsm_accuracy_no_overlap_is_a_clear_error(processing, tmp_path):
    from qgis.core import QgsProcessingException
    from test_accuracy import X0, grid_xy, surface, write

    x, y = grid_xy(2.0, (50, 50))
    ref = write(tmp_path / "ref.tif", surface(x, y), 2.0)
    x2, y2 = grid_xy(2.0, (50, 50), x0=X0 + 10_000)
    far = write(tmp_path / "far.tif", surface(x2, y2), 2.0, x0=X0 + 10_000)
    with pytest.raises(QgsProcessingException, match="do not overlap|no valid cell"):
        processing.run("tcsatmvs:dsmaccuracy", {
            "DSM": far, "REFERENCE": ref, "OUTPUT_HTML": str(tmp_path / "r.html"),
            "OUTPUT_JSON": str(tmp_path / "r.json")})
    assert not (tmp_path / "r.html").exists() and not (tmp_path / "r.json").exists()


def test_reconstruct_dsm_algorithm(processing, tmp_path):
    from tcsatmvs.engine.synthetic import make_scene

    make_scene(str(tmp_path / "s"), seed=44, size=(160, 160), terrain="urban")
    views = [str(tmp_path / "s" / f"view_{i}.tif") for i in range(3)]
    res = processing.run("tcsatmvs:reconstructdsm", {
        "INPUTS": views, "METHOD": 0, "RESOLUTION": 6.0, "MAX_MEMORY_GB": 2,
        "OUTPUT": str(tmp_path / "dsm.tif"), "OUTPUT_HEIGHT_MAPS": str(tmp_path / "maps")})
    from osgeo import gdal

    ds = gdal.Open(res["OUTPUT"])
    gt = ds.GetGeoTransform()
    assert gt[1] == pytest.approx(6.0)
    assert (tmp_path / "maps" / "view_1_fused.tif").exists()
    # EXTENT as qgis_process takes it (xmin,xmax,ymin,ymax [CRS]): the DSM covers that extent
    epsg = json.loads((tmp_path / "dsm.json").read_text())["crs"]
    xmin, ymax = gt[0] + 60, gt[3] - 60
    extent = f"{xmin},{xmin + 120},{ymax - 90},{ymax} [{epsg}]"
    res = processing.run("tcsatmvs:reconstructdsm", {
        "INPUTS": views, "METHOD": 0, "RESOLUTION": 6.0, "EXTENT": extent, "OUTPUT": str(tmp_path / "part.tif")})
    part = gdal.Open(res["OUTPUT"])
    assert (part.RasterXSize, part.RasterYSize) == (20, 15)
    assert part.GetGeoTransform()[0] == pytest.approx(xmin) and part.GetGeoTransform()[3] == pytest.approx(ymax)
    assert json.loads((tmp_path / "part.json").read_text())["extent"]["crs"] == epsg


def test_reconstruct_dsm_default_matcher_is_automatic(processing, tmp_path):
    """METHOD defaults to 2 (automatic): at 2.1 m GSD the network refining GCCC (the shipped card's
    refine rule), when torch and the weights are there; option 3 names that matcher."""
    import json

    from qgis.core import QgsApplication

    from tcsatmvs.engine.pipeline.matchers import network_available
    from tcsatmvs.engine.synthetic import make_scene

    alg = QgsApplication.processingRegistry().algorithmById("tcsatmvs:reconstructdsm")
    method = alg.parameterDefinition("METHOD")
    assert len(method.options()) == 4 and method.defaultValue() == 2 and "refining GCCC" in method.options()[3]
    make_scene(str(tmp_path / "s"), seed=45, size=(160, 160), terrain="mixed")
    views = [str(tmp_path / "s" / f"view_{i}.tif") for i in range(3)]
    processing.run("tcsatmvs:reconstructdsm", {"INPUTS": views, "RESOLUTION": 6.0, "DEVICE": 1,
                                               "OUTPUT": str(tmp_path / "dsm.tif")})
    summary = json.loads((tmp_path / "dsm.json").read_text())
    assert summary["method_automatic"] and summary["reference_gsd_m"] == pytest.approx(2.1, abs=0.05)
    assert summary["method"] == ("tcsatmvs+gccc" if network_available() else "gccc")


def test_reconstruct_dsm_needs_two_views(processing, tmp_path):
    from qgis.core import QgsProcessingException

    from tcsatmvs.engine.synthetic import make_scene

    make_scene(str(tmp_path / "s"), seed=45, size=(64, 64), terrain="urban")
    with pytest.raises(QgsProcessingException, match="At least two views"):
        processing.run("tcsatmvs:reconstructdsm", {"INPUTS": [str(tmp_path / "s" / "view_0.tif")],
                                                   "OUTPUT": str(tmp_path / "dsm.tif")})


def test_estimate_then_fuse_height_maps(processing, tmp_path):
    from tcsatmvs.engine.synthetic import make_scene

    make_scene(str(tmp_path / "s"), seed=46, size=(160, 160), terrain="hills")
    views = [str(tmp_path / "s" / f"view_{i}.tif") for i in range(3)]
    est = processing.run("tcsatmvs:estimateheightmaps", {"INPUTS": views,
                                                         "OUTPUT_FOLDER": str(tmp_path / "maps")})
    assert len(est["HEIGHT_MAPS"]) == 3 and len(est["CONFIDENCES"]) == 3
    assert len(est["SIGMAS"]) == 3  # the automatic matcher at 2.1 m is the network: its σ maps
    res = processing.run("tcsatmvs:fuseheightmaps", {
        "HEIGHT_MAPS": est["HEIGHT_MAPS"], "CONFIDENCES": est["CONFIDENCES"], "AGGREGATION": 1,
        "OUTPUT": str(tmp_path / "dsm.tif"), "OUTPUT_POINTS": str(tmp_path / "p.las")})
    from osgeo import gdal

    assert (gdal.Open(res["OUTPUT"]).ReadAsArray() > -9999).mean() > 0.3
    assert (tmp_path / "p.las").exists()
    # the σ maps heightmaps.json lists are found; given explicitly they give the same DSM
    explicit = processing.run("tcsatmvs:fuseheightmaps", {
        "HEIGHT_MAPS": est["HEIGHT_MAPS"], "CONFIDENCES": est["CONFIDENCES"], "SIGMAS": est["SIGMAS"],
        "AGGREGATION": 1, "OUTPUT": str(tmp_path / "dsm2.tif")})
    assert (gdal.Open(explicit["OUTPUT"]).ReadAsArray() == gdal.Open(res["OUTPUT"]).ReadAsArray()).all()
    assert json.loads((tmp_path / "dsm2.json").read_text())["uncertainty_rescue"]["sigma_factor"] == 1.5
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match="2 sigma rasters for 3 height maps"):
        processing.run("tcsatmvs:fuseheightmaps", {
            "HEIGHT_MAPS": est["HEIGHT_MAPS"], "SIGMAS": est["SIGMAS"][:2], "OUTPUT": str(tmp_path / "dsm3.tif")})


def test_reconstruct_dsm_network_method_and_bad_weights(processing, tmp_path):
    from qgis.core import QgsProcessingException

    from tcsatmvs.engine.network.weights import SHIPPED as SHIPPED_WEIGHTS
    from tcsatmvs.engine.synthetic import make_scene

    make_scene(str(tmp_path / "s"), seed=47, size=(200, 200), terrain="urban")
    views = [str(tmp_path / "s" / f"view_{i}.tif") for i in range(3)]
    bad = tmp_path / "broken.pt"
    bad.write_bytes(b"\x00" * 100)
    with pytest.raises(QgsProcessingException, match="broken.pt"):
        processing.run("tcsatmvs:reconstructdsm", {"INPUTS": views, "METHOD": 1, "WEIGHTS": str(bad),
                                                   "OUTPUT": str(tmp_path / "x.tif")})
    assert not (tmp_path / "x.tif").exists()
    res = processing.run("tcsatmvs:reconstructdsm", {
        "INPUTS": views, "METHOD": 1, "WEIGHTS": SHIPPED_WEIGHTS, "DEVICE": 1, "RESOLUTION": 5.0,
        "ADAPT_ITERATIONS": 2, "OUTPUT_ADAPTED_MODEL": str(tmp_path / "adapted.pt"),
        "OUTPUT": str(tmp_path / "dsm.tif")})
    summary = json.loads((tmp_path / "dsm.json").read_text())
    assert summary["method"] == "tcsatmvs" and summary["device"] == "cpu"
    # adapted to the views first (self-supervised), the adapted weights saved and loadable
    assert summary["adaptation"]["iterations"] == 2 and res["OUTPUT_ADAPTED_MODEL"] == str(tmp_path / "adapted.pt")
    from tcsatmvs.engine.network import load_model

    assert load_model(res["OUTPUT_ADAPTED_MODEL"])[1]["iterations"] == 2
    from osgeo import gdal

    assert (gdal.Open(res["OUTPUT"]).ReadAsArray() > -9999).mean() > 0.5


def test_train_model_algorithm(processing, whu, tmp_path):
    scene = whu.parent / "scene"  # the session's WHU-TLC folder and the scene it was cut from
    views = [str(scene / f"view_{i}.tif") for i in range(3)]
    lo, hi = json.loads((scene / "scene.json").read_text())["height_range_m"]
    params = {"DATA": str(whu), "EPOCHS": 1, "ITERATIONS": 1, "CROP_ROWS": 64, "CROP_COLS": 128,
              "VAL_SAMPLES": 1, "DEVICE": 1, "OUTPUT_FOLDER": str(tmp_path / "run"),
              "REAL_VIEWS": views, "REAL_HEIGHT_MIN": lo, "REAL_HEIGHT_MAX": hi}
    res = processing.run("tcsatmvs:trainmodel", params)
    assert os.path.isfile(res["WEIGHTS"]) and os.path.isfile(res["LOG"])
    assert "train_selfsup" in open(res["LOG"]).readline()  # the real views' loss is logged
    with pytest.raises(Exception, match="height range"):
        processing.run("tcsatmvs:trainmodel", {**params, "REAL_HEIGHT_MAX": None,
                                               "OUTPUT_FOLDER": str(tmp_path / "run2")})


def test_output_styles(processing, tmp_path):
    from qgis.core import (
        QgsFeedback,
        QgsProcessingContext,
        QgsProcessingFeedback,
        QgsProject,
        QgsRasterLayer,
        QgsVectorLayer,
    )

    from tcsatmvs.algorithms.styles import DifferenceStyle, DsmStyle, OutlineStyle
    from tcsatmvs.engine.geotiff import write_geotiff

    assert QgsFeedback  # the QGIS API is importable here
    a = np.linspace(-3, 5, 64 * 64, dtype=np.float32).reshape(64, 64)
    write_geotiff(str(tmp_path / "d.tif"), a, geotransform=(500000, 5, 0, 3000000, 0, -5), epsg=32650,
                  nodata=-9999.0)
    project = QgsProject()
    context = QgsProcessingContext()
    context.setProject(project)
    dsm = QgsRasterLayer(str(tmp_path / "d.tif"), "dsm")
    project.addMapLayer(dsm)
    DsmStyle().postProcessLayer(dsm, context, QgsProcessingFeedback())
    assert dsm.renderer().type() == "singlebandpseudocolor"
    (group,) = project.layerTreeRoot().findGroups()
    kinds = sorted(n.layer().renderer().type() for n in group.findLayers())
    assert group.name() == "dsm" and kinds == ["hillshade", "singlebandpseudocolor"]
    diff = QgsRasterLayer(str(tmp_path / "d.tif"), "diff")
    DifferenceStyle().postProcessLayer(diff, context, QgsProcessingFeedback())
    r = diff.renderer()
    assert r.classificationMin() == pytest.approx(-r.classificationMax()) and r.classificationMax() > 4
    poly = QgsVectorLayer("Polygon?crs=EPSG:4326", "fp", "memory")
    OutlineStyle().postProcessLayer(poly, context, QgsProcessingFeedback())
    props = poly.renderer().symbol().symbolLayer(0).properties()
    assert props["style"] == "no"


#: expert settings: under "Advanced parameters" wherever an algorithm has them
EXPERT = {"WEIGHTS", "CORRECTION", "ANCHOR", "DEVICE", "ADAPT_ITERATIONS", "OUTPUT_ADAPTED_MODEL", "MAX_MEMORY_GB",
          "MIN_CONFIDENCE",
          "MIN_VIEWS", "SIGMAS", "LEARNING_RATE", "VAL_SAMPLES", "SELFSUP_WEIGHT", "PIXEL_CONVENTION",
          "EVALUATION_GRID", "REFERENCE_RESAMPLING", "REGION_MIN", "RPC_FILE"}
#: expert elsewhere, the point of one algorithm: Adjust RPCs is about its correction
NOT_EXPERT_IN = {"tcsatmvs:adjustrpc": {"CORRECTION"}}
#: what every user sets: never hidden
ESSENTIAL = {"INPUT", "INPUTS", "IMAGE", "DSM", "REFERENCE_DSM", "DATA", "OUTPUT", "OUTPUT_FOLDER", "HEIGHT_MAPS"}


def test_help_is_short_rich_text_with_a_help_per_parameter(qgis_app):
    """About 100 words of help an algorithm (the long form in docs/algorithms.md, under the
    heading helpUrl points to), a help (tooltip) for every parameter, expert ones advanced."""
    import re
    from pathlib import Path

    from qgis.core import QgsApplication, QgsProcessingParameterDefinition

    from tcsatmvs.algorithms.base import anchor

    docs = (Path(__file__).resolve().parent.parent / "docs" / "algorithms.md").read_text(encoding="utf-8")
    anchors = {anchor(h) for h in re.findall(r"^## (.+)$", docs, flags=re.M)}
    provider = QgsApplication.processingRegistry().providerById("tcsatmvs")
    for alg in provider.algorithms():
        text = alg.shortHelpString()
        words = len(re.sub(r"<[^>]+>", " ", text).split())
        assert 50 <= words <= 120, (alg.id(), words)
        # a bare '<' starts a tag in Qt's rich text and swallows the rest of the help
        assert not re.search(r"<(?!/?(b|br|i|code|p)\b)", text), alg.id()
        url = alg.helpUrl()
        assert url.startswith("https://") and "/docs/algorithms.md#" in url, alg.id()
        assert url.split("#")[1] in anchors, (alg.id(), url)
        for p in alg.parameterDefinitions():
            assert p.description() and len(p.help()) > 20, (alg.id(), p.name())
            advanced = bool(p.flags() & QgsProcessingParameterDefinition.FlagAdvanced)
            expert = EXPERT - NOT_EXPERT_IN.get(alg.id(), set())
            assert advanced == (p.name() in expert) or p.name() not in expert | ESSENTIAL, (alg.id(), p.name())


def _gcp_layer(rows, fields=("height", "image", "col", "row")):
    """A memory point layer in EPSG:4326: rows of (lon, lat, height, image, col, row)."""
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsPointXY, QgsVectorLayer
    from qgis.PyQt.QtCore import QVariant

    layer = QgsVectorLayer("Point?crs=EPSG:4326", "gcps", "memory")
    kinds = {"height": QVariant.Double, "image": QVariant.String, "col": QVariant.Double, "row": QVariant.Double}
    layer.dataProvider().addAttributes([QgsField(f, kinds[f]) for f in fields])
    layer.updateFields()
    feats = []
    for lon, lat, h, img, c, r in rows:
        f = QgsFeature(layer.fields())
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(lon, lat)))
        values = {"height": h, "image": img, "col": c, "row": r}
        f.setAttributes([values[k] for k in fields])
        feats.append(f)
    layer.dataProvider().addFeatures(feats)
    return layer


def test_adjust_rpcs_writes_vrts_and_a_report(processing, mixed512, tmp_path):
    """The views as VRTs with adjusted RPCs (opened as images with RPCs), the report in INPUTS
    order; the mean datum holds no view; control points are used (absolute: no reference); bad
    control points are named."""
    from qgis.core import QgsProcessingException

    from tcsatmvs.engine.rpc import RPCModel

    meta = json.loads((mixed512 / "scene.json").read_text())
    views = [str(mixed512 / v["file"]) for v in meta["view"]]
    out = tmp_path / "oriented"
    res = processing.run("tcsatmvs:adjustrpc", {"INPUTS": views, "CORRECTION": 0, "OUTPUT_FOLDER": str(out)})
    report = json.loads((out / "adjustment.json").read_text())
    assert [v["file"] for v in report["views"]] == [os.path.basename(v) for v in views]
    assert report["reference"] == meta["view"][meta["nadir_view"]]["file"] and report["anchor"] == "reference"
    assert sorted(os.path.basename(p) for p in res["VIEWS"]) == ["view_0.vrt", "view_1.vrt", "view_2.vrt"]
    for v, src in zip(report["views"], views):
        assert v["rms_after_px"] < 0.15 and v["tie_points"] > 100
        vrt = RPCModel.from_file(str(out / v["vrt"]))
        assert abs(vrt.samp_off - RPCModel.from_file(src).samp_off - v["parameters"]["a0"]) < 1e-9
    # the mean anchor: no view held, every one corrected, the relative orientation the same; given
    # by its 0.11 name DATUM, which still works (with a warning) for this version
    from qgis.core import QgsProcessingFeedback

    class Feedback(QgsProcessingFeedback):
        warnings = []

        def pushWarning(self, text):  # noqa: N802
            self.warnings.append(text)

    fb = Feedback()
    res = processing.run("tcsatmvs:adjustrpc", {"INPUTS": views, "DATUM": 1, "OUTPUT_FOLDER": str(tmp_path / "mean")},
                         feedback=fb)
    mean = json.loads((tmp_path / "mean" / "adjustment.json").read_text())
    assert mean["anchor"] == "mean" and mean["reference"] is None
    assert fb.warnings == ["DATUM is deprecated and goes in the next version: use ANCHOR"]
    for m, r in zip(mean["views"], report["views"]):
        assert m["rms_after_px"] == pytest.approx(r["rms_after_px"], abs=0.01)
    # a control point: the nadir view's centre at its true height
    nadir = views[meta["nadir_view"]]
    rpc = RPCModel.from_file(nadir)
    h = float(np.mean(meta["height_range_m"]))
    lon, lat = rpc.localize(255.0, 255.0, h)
    good = (float(lon), float(lat), h, os.path.basename(nadir), 255.0, 255.0)
    res = processing.run("tcsatmvs:adjustrpc", {"INPUTS": views, "GCPS": _gcp_layer([good]),
                                                "OUTPUT_FOLDER": str(tmp_path / "gcp")})
    report = json.loads((tmp_path / "gcp" / "adjustment.json").read_text())
    assert report["reference"] is None and len(report["gcps"]) == 1
    assert np.hypot(*report["gcps"][0]["residual_m"]) < 0.5
    bad = [({"fields": ("height", "col", "row")}, [good], "no field image"),
           ({}, [good[:3] + ("other.tif",) + good[4:]], "'other.tif' is none of the views"),
           ({}, [good[:4] + (900.0, 255.0)], r"\(900, 255\) lies outside view_")]
    for k, (kw, rows, message) in enumerate(bad):
        with pytest.raises(QgsProcessingException, match=message):
            processing.run("tcsatmvs:adjustrpc", {"INPUTS": views, "GCPS": _gcp_layer(rows, **kw),
                                                  "OUTPUT_FOLDER": str(tmp_path / f"bad{k}")})
    with pytest.raises(QgsProcessingException, match="not empty"):
        processing.run("tcsatmvs:adjustrpc", {"INPUTS": views, "OUTPUT_FOLDER": str(out)})


def test_dsm_parameters_out_of_range_are_named_before_running(processing, tmp_path):
    from qgis.core import QgsProcessingException

    from tcsatmvs.engine.synthetic import make_scene

    make_scene(str(tmp_path / "s"), seed=43, size=(96, 96), terrain="hills")
    views = [str(tmp_path / "s" / f"view_{i}.tif") for i in range(3)]
    base = {"INPUTS": views, "OUTPUT": str(tmp_path / "dsm.tif")}
    for extra, message in (({"HEIGHT_MIN": 500, "HEIGHT_MAX": 100}, r"HEIGHT_MIN \(500.0 m\) must be below HEIGHT_MAX"),
                           ({"RESOLUTION": -2}, r"RESOLUTION must be a positive number of metres, got -2"),
                           ({"BAND": 2}, r"view_\d\.tif: band 2 asked for, but it has 1 band\(s\)"),
                           ({"MASKS": [views[0]]}, r"1 mask\(s\) for 3 views"),
                           ({"EXTENT": "2,2.01,40,40.01 [EPSG:4326]"}, r"lies outside every view: \d+\.\d\d km")):
        with pytest.raises(QgsProcessingException, match=message):
            processing.run("tcsatmvs:reconstructdsm", {**base, **extra})
    with pytest.raises(QgsProcessingException, match=r"band 3 asked for"):
        processing.run("tcsatmvs:adjustrpc", {"INPUTS": views, "BAND": 3, "OUTPUT_FOLDER": str(tmp_path / "adj")})
    assert not (tmp_path / "adj").exists() or not list((tmp_path / "adj").iterdir())
    with pytest.raises(QgsProcessingException, match=r"HEIGHT_MAPS: file not found: .*nowhere.tif"):
        processing.run("tcsatmvs:fuseheightmaps", {"HEIGHT_MAPS": [views[0], str(tmp_path / "nowhere.tif")],
                                                   "OUTPUT": str(tmp_path / "f.tif")})
    assert not (tmp_path / "dsm.tif").exists() and not (tmp_path / "f.tif").exists()
