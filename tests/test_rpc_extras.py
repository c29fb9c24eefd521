"""Footprint, incidence angles and height range."""
import numpy as np
import pytest
from helpers import synthetic_rpc

from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.rpc.geodesy import geodetic_to_ecef


def test_height_range():
    _, rpc = synthetic_rpc(h_range=(100.0, 900.0))
    assert rpc.height_range == pytest.approx((100.0, 900.0), abs=0.01)


def test_footprint_runs_along_the_outer_pixel_corners():
    cam, rpc = synthetic_rpc()
    ring = rpc.footprint(500.0, points_per_edge=8)
    assert ring.shape == (33, 2)
    np.testing.assert_array_equal(ring[0], ring[-1])
    corners = [(-0.5, -0.5), (1199.5, -0.5), (1199.5, 999.5), (-0.5, 999.5)]
    for k, (c, r) in enumerate(corners):
        lon, lat, _ = cam.localize(c, r, 500.0)
        metres = np.hypot((ring[8 * k, 0] - lon) * np.cos(np.radians(lat)), ring[8 * k, 1] - lat) * 111_319.5
        assert metres < 0.01


def test_footprint_area_matches_gsd():
    _, rpc = synthetic_rpc(pitch=0.0, roll=0.0)
    ring = rpc.footprint(0.0)
    x, y, _ = geodetic_to_ecef(ring[:, 0], ring[:, 1], np.zeros(len(ring)))
    # shoelace on a local tangent plane
    lat0 = np.radians(ring[:, 1].mean())
    e = np.radians(ring[:, 0] - ring[0, 0]) * 6378137.0 * np.cos(lat0)
    n = np.radians(ring[:, 1] - ring[0, 1]) * 6378137.0
    area = 0.5 * abs(np.dot(e[:-1], n[1:]) - np.dot(e[1:], n[:-1]))
    assert area == pytest.approx(1200 * 1000 * 2.1**2, rel=0.02)


def test_incidence_angles_follow_the_look_angles():
    for pitch, heading_az in ((22.0, 10.0), (-22.0, 190.0)):
        cam, rpc = synthetic_rpc(pitch=pitch, roll=0.0)
        lon, lat, h = cam.localize(599.5, 499.5, 300.0)
        zenith, azimuth = rpc.incidence_angles(lon, lat, h)
        # on a sphere: sin(zenith) = (R + H) / R · sin(look angle)
        expected = np.degrees(np.arcsin((6371e3 + 500e3) / 6371e3 * np.sin(np.radians(abs(pitch)))))
        assert zenith == pytest.approx(expected, abs=0.3)
        # forward view: satellite behind (towards heading + 180°); backward: ahead
        assert (azimuth - heading_az + 180) % 360 - 180 == pytest.approx(0.0, abs=2.0)


def test_incidence_angles_of_real_images(real_images):
    for path in real_images:
        rpc = RPCModel.from_file(str(path))
        lon, lat = rpc.localize(500.0, 500.0, rpc.height_off)
        zenith, azimuth = rpc.incidence_angles(lon, lat, rpc.height_off)
        assert 0.0 <= zenith < 45.0 and 0.0 <= azimuth < 360.0
