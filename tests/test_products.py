"""Vendor products opened through their product document: a tiled DIMAP v2 product and a
DigitalGlobe .TIL product made from a real view (engine/rpc/products.py)."""
import os

import numpy as np
import pytest
from helpers import image_grid, write_dimap_product, write_til_product
from osgeo import gdal

from tcsatmvs.engine.errors import RPCError
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.views import load_views


@pytest.fixture(scope="module")
def product(real_images, tmp_path_factory):
    """(DIM_*.XML of a 2 x 1 tiled DIMAP product made from a real view, that GeoTIFF)."""
    tif = str(real_images[0])
    return write_dimap_product(str(tmp_path_factory.mktemp("dimap") / "PROD_SEN"), tif), tif


def test_a_tiled_dimap_product_reads_as_its_geotiff(product, real_images):
    """Through DIM_*.XML: the tiles' pixels mosaicked are the GeoTIFF's, the RPC (read from the
    product's 1-based RPC file) projects as the GeoTIFF's to 1e-7 px, the size is the product's;
    the engine's views read it as they read the GeoTIFF."""
    dim, tif = product
    assert sorted(f[-8:] for f in os.listdir(os.path.dirname(dim)) if f.startswith("IMG_")) == \
        ["R1C1.TIF", "R2C1.TIF"]
    a, b = RPCModel.from_file(tif), RPCModel.from_file(dim)
    assert b.image_size == a.image_size
    c, r, h = image_grid(a, n=11, heights=3)
    lon, lat = a.localize(c, r, h)
    ca, ra = a.project(lon, lat, h)
    cb, rb = b.project(lon, lat, h)
    assert np.max(np.abs(cb - ca)) < 1e-7 and np.max(np.abs(rb - ra)) < 1e-7
    ref = gdal.Open(tif).ReadAsArray()
    np.testing.assert_array_equal(gdal.Open(dim).ReadAsArray(), ref)
    view = load_views([dim, str(real_images[1])])[0]
    assert (view.path, view.width, view.height) == (dim, ref.shape[1], ref.shape[0])
    np.testing.assert_array_equal(view.read(100, 200, 300, 400), ref[200:600, 100:400].astype(np.float32))


def test_a_product_with_a_missing_part_is_named(product, tmp_path):
    """A tile or the RPC file missing: the error names the document and the file, before any work."""
    dim, tif = product
    for missing, message in (("R2C1.TIF", r"tile R2C1 IMG_\w+_R2C1\.TIF is missing"),
                             ("RPC_", r"its RPC file RPC_\w+\.XML is missing")):
        folder = tmp_path / missing[:3]
        folder.mkdir()
        for f in os.listdir(os.path.dirname(dim)):
            if not f.startswith(missing) and not f.endswith(missing):
                os.symlink(os.path.join(os.path.dirname(dim), f), folder / f)
        with pytest.raises(RPCError, match=rf"DIM_\w+\.XML: {message}"):
            RPCModel.from_file(str(folder / os.path.basename(dim)))
    text = open(dim, encoding="utf-8").read()
    bad = tmp_path / "DIM_BAD.XML"
    bad.write_text(text.replace("<NCOLS>", "<NCOLS>x"), encoding="utf-8")
    with pytest.raises(RPCError, match="Raster_Dimensions/NCOLS missing or not a positive whole number"):
        RPCModel.from_file(str(bad))


def test_a_tiled_til_product_reads_as_its_geotiff(real_images, tmp_path):
    """Through the .TIL (GDAL's TIL driver, its .RPB and .IMD beside it): the tiles' pixels are the
    GeoTIFF's, the RPC the same to 1e-7 px; a missing tile, .IMD or .RPB is named before any work."""
    tif = str(real_images[0])
    til = write_til_product(str(tmp_path / "DG"), tif)
    a, b = RPCModel.from_file(tif), RPCModel.from_file(til)
    assert b.image_size == a.image_size
    c, r, h = image_grid(a, n=11, heights=3)
    lon, lat = a.localize(c, r, h)
    (ca, ra), (cb, rb) = a.project(lon, lat, h), b.project(lon, lat, h)
    assert np.max(np.abs(cb - ca)) < 1e-7 and np.max(np.abs(rb - ra)) < 1e-7
    ref = gdal.Open(tif).ReadAsArray()
    np.testing.assert_array_equal(gdal.Open(til).ReadAsArray(), ref)
    view = load_views([til, str(real_images[1])])[0]
    np.testing.assert_array_equal(view.read(0, 400, 200, 300), ref[400:700, 0:200].astype(np.float32))
    folder = os.path.dirname(til)
    for suffix, message in (("_R2C1.TIF", r"TILE_2 \S+_R2C1\.TIF is missing"), (".RPB", r"its RPB file \S+ is missing"),
                            (".IMD", r"its IMD file \S+ is missing")):
        victim = os.path.join(folder, os.path.basename(til)[:-4] + suffix)
        os.rename(victim, victim + ".away")
        try:
            with pytest.raises(RPCError, match=rf"\.TIL: {message}"):
                RPCModel.from_file(til)
        finally:
            os.rename(victim + ".away", victim)
