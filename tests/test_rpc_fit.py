"""RPC fitting (Tao & Hu 2001, terrain independent, Tikhonov regularized)."""
import numpy as np
import pytest
from helpers import image_grid, synthetic_camera

from tcsatmvs.engine.errors import RPCError
from tcsatmvs.engine.rpc import RPCModel


@pytest.mark.parametrize("pitch,roll", [(22.0, 0.0), (0.0, 5.0), (-22.0, -3.0)])
def test_fit_to_physical_pushbroom_camera(pitch, roll):
    cam = synthetic_camera(pitch=pitch, roll=roll)
    g, i = cam.control_points(-100.0, 1500.0)
    rpc = RPCModel.fit(g, i, image_size=(1200, 1000))
    assert rpc.fit_report.n_points == len(g)
    assert rpc.fit_report.max < 1e-3  # far below the 0.01 px target of the scene generator
    # independent check points, between the grid nodes and layers
    rng = np.random.default_rng(7)
    c, r, h = rng.uniform(0, 1199, 3000), rng.uniform(0, 999, 3000), rng.uniform(-100, 1500, 3000)
    lon, lat, hh = cam.localize(c, r, h)
    cc, rr = rpc.project(lon, lat, hh)
    assert np.max(np.hypot(cc - c, rr - r)) < 1e-3
    assert rpc.fit_report.inverse_rms_m < 1e-3


def test_refit_of_a_real_rpc_reproduces_it(real_images):
    rpc = RPCModel.from_file(str(real_images[0]))
    c, r, h = image_grid(rpc, n=25, heights=7)
    lon, lat = rpc.localize(c, r, h)
    refit = RPCModel.fit(np.stack([lon, lat, h], 1), np.stack([c, r], 1))
    assert refit.fit_report.max < 1e-4
    c2, r2, h2 = image_grid(rpc, n=17, heights=5)
    l2, a2 = rpc.localize(c2 + 0.37, r2 + 0.61, h2)
    cc, rr = refit.project(l2, a2, h2)
    assert np.max(np.hypot(cc - c2 - 0.37, rr - r2 - 0.61)) < 1e-4


def test_residuals_are_reported_for_noisy_points():
    cam = synthetic_camera()
    g, i = cam.control_points(0.0, 1000.0)
    noisy = i + np.random.default_rng(0).normal(0, 0.5, i.shape)
    rpc = RPCModel.fit(g, noisy)
    # least squares of 39 unknowns on 4375 points: residual close to the noise level
    assert 0.4 < rpc.fit_report.rms_col < 0.6 and 0.4 < rpc.fit_report.rms_row < 0.6
    assert rpc.fit_report.max > 1.0


def test_regularization_damps_coefficients():
    cam = synthetic_camera()
    g, i = cam.control_points(0.0, 1000.0, n_xy=9, n_h=3)
    weak = RPCModel.fit(g, i, regularization=1e-8)
    strong = RPCModel.fit(g, i, regularization=1e-1)
    def norm(m):  # the Tikhonov term: the norm of all unknowns (a_1..a_20, b_2..b_20)
        return np.linalg.norm(np.concatenate([m.samp_num, m.samp_den[1:]]))

    assert norm(strong) < norm(weak)
    assert strong.fit_report.rms > weak.fit_report.rms


def test_fit_errors():
    cam = synthetic_camera()
    g, i = cam.control_points(0.0, 1000.0, n_xy=9, n_h=3)
    with pytest.raises(RPCError, match="at least 39 points"):
        RPCModel.fit(g[:20], i[:20])
    flat = g.copy()
    flat[:, 2] = 100.0
    with pytest.raises(RPCError, match="do not vary in height .use several height layers"):
        RPCModel.fit(flat, i)
    with pytest.raises(RPCError, match=r"image_points must be \(N, 2\)"):
        RPCModel.fit(g, i[:, :1])
    bad = g.copy()
    bad[3, 0] = np.nan
    with pytest.raises(RPCError, match="non-finite"):
        RPCModel.fit(bad, i)
