"""Projection: against GDAL's RPC transformer and against exact term-by-term arithmetic."""
import numpy as np
import pytest
from helpers import gdal_project, image_grid, synthetic_rpc, write_image

from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.rpc.polynomial import TERMS


def reference_project(rpc, lon, lat, h):
    """Term-by-term evaluation in extended precision (np.longdouble)."""
    ld = np.longdouble
    l = (lon.astype(ld) - ld(rpc.long_off)) / ld(rpc.long_scale)
    p = (lat.astype(ld) - ld(rpc.lat_off)) / ld(rpc.lat_scale)
    z = (h.astype(ld) - ld(rpc.height_off)) / ld(rpc.height_scale)

    def poly(c):
        return sum(ld(ci) * l**e[0] * p**e[1] * z**e[2] for ci, e in zip(c, TERMS))

    col = poly(rpc.samp_num) / poly(rpc.samp_den) * ld(rpc.samp_scale) + ld(rpc.samp_off)
    row = poly(rpc.line_num) / poly(rpc.line_den) * ld(rpc.line_scale) + ld(rpc.line_off)
    return col, row


def ground_samples(rpc, n=20000, seed=0):
    c, r, h = image_grid(rpc, n=30, margin=20)
    lon, lat = rpc.localize(c, r, h)
    rng = np.random.default_rng(seed)
    k = rng.integers(0, lon.size, n)
    return lon[k] + rng.normal(0, 1e-5, n), lat[k] + rng.normal(0, 1e-5, n), h[k]


def test_projection_matches_gdal_on_real_images(real_images):
    for path in real_images:
        rpc = RPCModel.from_file(str(path))
        lon, lat, h = ground_samples(rpc)
        col, row = rpc.project(lon, lat, h)
        gc, gr, ok = gdal_project(path, lon, lat, h)
        assert ok.all()
        assert np.max(np.abs(col - gc)) < 1e-6, path
        assert np.max(np.abs(row - gr)) < 1e-6, path


def test_projection_exact_arithmetic(real_images):
    for path in real_images:
        rpc = RPCModel.from_file(str(path))
        lon, lat, h = ground_samples(rpc, n=3000)
        col, row = rpc.project(lon, lat, h)
        rc, rr = reference_project(rpc, lon, lat, h)
        assert np.max(np.abs(col - rc.astype(float))) < 1e-6
        assert np.max(np.abs(row - rr.astype(float))) < 1e-6


def test_projection_matches_gdal_on_synthetic_rpc(tmp_path):
    _, rpc = synthetic_rpc()
    path = write_image(tmp_path / "syn.tif", rpc, 1200, 1000)
    lon, lat, h = ground_samples(rpc, n=5000)
    col, row = rpc.project(lon, lat, h)
    gc, gr, ok = gdal_project(path, lon, lat, h)
    assert ok.all()
    np.testing.assert_allclose(col, gc, atol=1e-6, rtol=0)
    np.testing.assert_allclose(row, gr, atol=1e-6, rtol=0)


def test_projection_broadcasts_and_keeps_shape():
    _, rpc = synthetic_rpc()
    lon = np.full((3, 4), rpc.long_off)
    col, row = rpc.project(lon, rpc.lat_off, np.array([0.0, 100.0, 200.0, 300.0]))
    assert col.shape == row.shape == (3, 4)
    assert np.all(np.isfinite(col))
    c0, r0 = rpc.project(rpc.long_off, rpc.lat_off, 0.0)
    assert np.shape(c0) == ()
    assert c0 == pytest.approx(col[0, 0], abs=1e-12)
