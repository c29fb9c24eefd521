"""Crop and scale: the RPCs of sub-windows and resampled images."""
import numpy as np
import pytest
from helpers import image_grid, synthetic_rpc
from osgeo import gdal

from tcsatmvs.engine.errors import RPCError
from tcsatmvs.engine.rpc import RPCModel


def test_crop_shifts_pixels_exactly():
    _, rpc = synthetic_rpc()
    c, r, h = image_grid(rpc, n=15)
    lon, lat = rpc.localize(c, r, h)
    sub = rpc.crop(300, 200, 384, 768)
    assert sub.image_size == (384, 768)
    cc, rr = sub.project(lon, lat, h)
    np.testing.assert_allclose(cc, c - 300, atol=1e-8, rtol=0)
    np.testing.assert_allclose(rr, r - 200, atol=1e-8, rtol=0)
    l2, a2 = sub.localize(c - 300, r - 200, h)
    np.testing.assert_allclose(l2, lon, atol=1e-12, rtol=0)
    np.testing.assert_allclose(a2, lat, atol=1e-12, rtol=0)
    assert rpc.samp_off != sub.samp_off  # the original is untouched


def test_crop_matches_gdal_translate_srcwin(tmp_path, real_images):
    out = tmp_path / "win.tif"
    gdal.Translate(str(out), str(real_images[0]), srcWin=[100, 200, 300, 300])
    ours = RPCModel.from_file(str(real_images[0])).crop(100, 200, 300, 300)
    theirs = RPCModel.from_file(str(out))
    assert theirs.image_size == ours.image_size == (300, 300)
    c, r, h = image_grid(ours, n=9)
    lon, lat = ours.localize(c, r, h)
    for m in (ours, theirs):
        cc, rr = m.project(lon, lat, h)
        assert np.max(np.hypot(cc - c, rr - r)) < 1e-6


@pytest.mark.parametrize("f", [0.25, 0.5, 2.0])
def test_scale_half_pixel_convention(f):
    """Pixel corners scale by f: the centre of new pixel (0, 0) is old (0.5/f − 0.5)."""
    _, rpc = synthetic_rpc()
    small = rpc.scale(f)
    assert small.image_size == (round(1200 * f), round(1000 * f))
    old = np.array([0.5 / f - 0.5, 10.0, 611.3])
    lon, lat = rpc.localize(old, old[::-1], np.array([0.0, 500.0, 1000.0]))
    cc, rr = small.project(lon, lat, np.array([0.0, 500.0, 1000.0]))
    np.testing.assert_allclose(cc, (old + 0.5) * f - 0.5, atol=1e-8, rtol=0)
    np.testing.assert_allclose(rr, (old[::-1] + 0.5) * f - 0.5, atol=1e-8, rtol=0)
    assert cc[0] == pytest.approx(0.0, abs=1e-8)


def test_scale_matches_block_average_of_real_image(real_images):
    """A 4 x 4 block mean is the 1/4 image: its RPC puts features where they are."""
    ds = gdal.Open(str(real_images[0]))
    img = ds.ReadAsArray().astype(float)
    h4, w4 = img.shape[0] // 4, img.shape[1] // 4
    small = img[: h4 * 4, : w4 * 4].reshape(h4, 4, w4, 4).mean(axis=(1, 3))
    rpc = RPCModel.from_file(str(real_images[0]))
    quarter = rpc.scale(0.25)
    # a ground point seen at full-resolution pixel (c, r): in the small image at the RPC's guess
    c, r = np.array([402.3, 611.8]), np.array([333.1, 702.4])
    lon, lat = rpc.localize(c, r, 300.0)
    cs, rs = quarter.project(lon, lat, 300.0)
    np.testing.assert_allclose(cs, (c + 0.5) / 4 - 0.5, atol=1e-8)
    # the intensity centroid of a full-resolution block equals its small-image pixel
    assert small[int(round(rs[0])), int(round(cs[0]))] == pytest.approx(
        img[int(round(rs[0])) * 4: int(round(rs[0])) * 4 + 4,
            int(round(cs[0])) * 4: int(round(cs[0])) * 4 + 4].mean())


def test_scale_rejects_bad_factor():
    _, rpc = synthetic_rpc()
    with pytest.raises(RPCError, match="scale factor must be positive"):
        rpc.scale(0.0)
