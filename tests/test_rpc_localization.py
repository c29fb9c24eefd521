"""Localization: Newton round trips over the whole image and height range."""
import warnings

import numpy as np
import pytest
from helpers import image_grid, synthetic_rpc

from tcsatmvs.engine.rpc import RPCModel


def roundtrip_error(rpc, c, r, h):
    lon, lat = rpc.localize(c, r, h)
    assert not np.isnan(lon).any() and not np.isnan(lat).any()
    cc, rr = rpc.project(lon, lat, h)
    return np.max(np.hypot(cc - c, rr - r))


def test_roundtrip_real_images_whole_image_and_height_range(real_images):
    for path in real_images:
        rpc = RPCModel.from_file(str(path))
        assert rpc.inverse is None  # the fitted inverse only seeds Newton
        c, r, h = image_grid(rpc, n=61, heights=9)
        assert roundtrip_error(rpc, c, r, h) < 1e-6, path


def test_roundtrip_without_any_inverse_start(real_images):
    """Newton from the scene centre alone still converges (far-from-zero crops)."""
    rpc = RPCModel.from_file(str(real_images[0]))
    rpc._fitted_inverse_done = True  # no inverse: start at normalised (0, 0)
    c, r, h = image_grid(rpc, n=21, heights=5)
    assert roundtrip_error(rpc, c, r, h) < 1e-6


def test_roundtrip_synthetic_views_with_margin():
    for pitch in (22.0, 0.0, -22.0):
        _, rpc = synthetic_rpc(pitch=pitch)
        c, r, h = image_grid(rpc, n=41, margin=100)
        assert roundtrip_error(rpc, c, r, h) < 1e-6


def test_localization_agrees_with_the_physical_camera():
    cam, rpc = synthetic_rpc()
    rng = np.random.default_rng(3)
    c, r = rng.uniform(0, 1199, 500), rng.uniform(0, 999, 500)
    lon, lat, h = cam.localize(c, r, rng.uniform(0, 1200, 500))
    rl, ra = rpc.localize(c, r, h)
    metres = np.hypot((rl - lon) * np.cos(np.radians(lat)), ra - lat) * 111_319.5
    assert metres.max() < 1e-3


def test_non_convergence_gives_nan_and_warning():
    _, rpc = synthetic_rpc()
    # a tolerance no float64 arithmetic reaches: nothing may be returned as converged
    with pytest.warns(RuntimeWarning, match="did not converge"):
        lon, lat = rpc.localize(np.array([10.0, 20.0]), np.array([10.0, 20.0]), 0.0,
                                tolerance_px=0.0)
    assert np.isnan(lon).all() and np.isnan(lat).all()


def test_nan_input_is_nan_output_without_warning():
    _, rpc = synthetic_rpc()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        lon, lat = rpc.localize(np.array([np.nan, 5.0]), np.array([1.0, 5.0]), 0.0)
    assert np.isnan(lon[0]) and np.isfinite(lon[1])


def test_file_inverse_is_used_as_start_and_refined():
    cam, rpc = synthetic_rpc()
    assert rpc.inverse is not None
    c, r, h = image_grid(rpc, n=21)
    assert roundtrip_error(rpc, c, r, h) < 1e-6
    # a deliberately poor inverse (shifted by ~ 10 px) is still refined to the exact answer
    bad = rpc.copy()
    bad.inverse = bad.inverse.shifted(10.0, -10.0)
    assert roundtrip_error(bad, c, r, h) < 1e-6
