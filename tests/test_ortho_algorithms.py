"""Orthorectify image and Monoplot image points through processing.run in a headless QGIS."""
import json

import numpy as np
import pytest
from osgeo import gdal
from pyproj import CRS, Transformer

from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.synthetic import make_scene


@pytest.fixture(scope="module")
def processing(qgis_app):
    import processing as proc

    return proc


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("ortho_alg") / "scene"
    make_scene(str(out), seed=9, size=(128, 128), terrain="mixed")
    return out, json.loads((out / "scene.json").read_text())


def test_orthorectify_over_the_dsm(processing, scene, tmp_path):
    out, meta = scene
    res = processing.run("tcsatmvs:orthorectify", {
        "INPUT": str(out / meta["view"][0]["file"]), "DSM": str(out / "dsm.tif"), "RESOLUTION": 2.5,
        "RESAMPLING": 1, "OUTPUT": str(tmp_path / "ortho.tif")})
    ds = gdal.Open(res["OUTPUT"])
    assert ds.GetGeoTransform()[1] == 2.5 and CRS.from_wkt(ds.GetProjection()).to_epsg() == 32650  # the DSM's
    assert ds.GetRasterBand(1).DataType == gdal.GDT_UInt16
    assert (ds.ReadAsArray() > 0).mean() > 0.4


def test_orthorectify_names_a_dsm_that_misses_the_view(processing, scene, tmp_path):
    from qgis.core import QgsProcessingException

    from tcsatmvs.engine.geotiff import write_geotiff

    out, meta = scene
    src = gdal.Open(str(out / "dsm.tif"))
    gt = list(src.GetGeoTransform())
    gt[3] += 5e4
    far = str(tmp_path / "far_dsm.tif")
    write_geotiff(far, src.ReadAsArray(), geotransform=gt, wkt=src.GetProjection(), nodata=-9999.0)
    with pytest.raises(QgsProcessingException, match="far_dsm.tif does not cover the view"):
        processing.run("tcsatmvs:orthorectify", {"INPUT": str(out / meta["view"][0]["file"]), "DSM": far,
                                                 "OUTPUT": str(tmp_path / "o.tif")})
    assert not list(tmp_path.glob("o.tif*"))


def test_monoplot_points_of_an_image(processing, scene, tmp_path):
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsPointXY, QgsVectorLayer
    from qgis.PyQt.QtCore import QVariant

    out, meta = scene
    view = str(out / meta["view"][1]["file"])
    layer = QgsVectorLayer("Point", "pixels", "memory")
    layer.dataProvider().addAttributes([QgsField("name", QVariant.String)])
    layer.updateFields()
    feats = []
    for name, (c, r) in (("a", (40.0, 50.0)), ("b", (90.5, 20.25)), ("out", (-30.0, 10.0))):
        f = QgsFeature(layer.fields())
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(c, r)))
        f.setAttributes([name])
        feats.append(f)
    layer.dataProvider().addFeatures(feats)
    res = processing.run("tcsatmvs:monoplot", {"INPUT": layer, "IMAGE": view, "DSM": str(out / "dsm.tif"),
                                               "OUTPUT": "memory:"})
    got = {f["name"]: f for f in res["OUTPUT"].getFeatures()}
    assert got["out"]["status"] == "outside the image" and got["out"].geometry().isNull()
    rpc = RPCModel.from_file(view)
    for name in ("a", "b"):
        f = got[name]
        assert f["status"] == "hit"
        p = f.geometry().constGet()
        assert p.z() == pytest.approx(f["height"])
        to_geo = Transformer.from_crs(res["OUTPUT"].crs().toWkt(), "EPSG:4326", always_xy=True)
        lon, lat = to_geo.transform(p.x(), p.y())
        col, row = rpc.project(np.array([lon]), np.array([lat]), np.array([p.z()]))
        assert (float(col[0]), float(row[0])) == pytest.approx((f["col"], f["row"]), abs=1e-3)  # back in its pixel
