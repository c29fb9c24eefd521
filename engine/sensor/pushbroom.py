"""A physical pushbroom line camera on a circular orbit (for fitting RPCs).

The satellite flies on a circular orbit of radius R + altitude (R = 6 371 km)
through the scene; each image row is one line time, each column one detector
of a linear array.  The line of sight of detector ``col`` at row ``row`` is
the nadir direction tilted by the along-track ``pitch`` (forward > 0) and the
cross-track ``roll + (col - centre) · ifov``; ``drift`` adds a linear attitude
drift (microradians per 1000 lines) to both.  Rays are intersected with the WGS84
ellipsoid inflated by the height (a + h, b + h), then converted to geodetic
coordinates exactly, so every (image, ground) pair this model produces is
exact for the model.

Pixel convention: RPC native, (0, 0) = centre of the top-left pixel.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from ..rpc.geodesy import WGS84_A, WGS84_F, geodetic_to_ecef

EARTH_RADIUS = 6_371_000.0


def ecef_to_geodetic(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, ...]:
    """lon, lat (degrees), ellipsoidal height (m) of ECEF points, with pyproj."""
    from pyproj import Transformer

    t = Transformer.from_crs("EPSG:4978", "EPSG:4979", always_xy=True)
    lon, lat, h = t.transform(x, y, z)
    return np.asarray(lon), np.asarray(lat), np.asarray(h)


@dataclasses.dataclass
class PushbroomCamera:
    """A line camera looking at (lon, lat) from a circular orbit.

    Attributes:
        lon, lat: scene centre, degrees.  heading: direction of flight on the
        ground, degrees clockwise from north.  width, height: image size, px.
        gsd: ground sampling distance at nadir, metres.  pitch, roll: look
        angles, degrees (pitch > 0 looks forward).  altitude: metres.
        drift: linear attitude drift of pitch and roll, microradians per 1000 lines.
        target_height: ellipsoidal height (m) at which the image centre sees (lon, lat).
    """

    lon: float
    lat: float
    width: int
    height: int
    gsd: float = 2.1
    pitch: float = 0.0
    roll: float = 0.0
    heading: float = 190.0
    altitude: float = 500_000.0
    drift: float = 0.0
    target_height: float = 0.0

    def __post_init__(self) -> None:
        rs = EARTH_RADIUS + self.altitude  # orbit radius
        self.ifov = self.gsd / self.altitude  # radians per detector (and per line)
        # orbit plane: through the Earth's centre, the scene's geocentric direction and heading
        lam = np.radians(self.lon)
        # geocentric direction of the scene centre: the orbit at s = 0 is right above it
        centre = np.array(geodetic_to_ecef(self.lon, self.lat, self.target_height))
        up = centre / np.linalg.norm(centre)
        east = np.array([-np.sin(lam), np.cos(lam), 0.0])
        north = np.cross(up, east)
        psi = np.radians(self.heading)
        along = np.cos(psi) * north + np.sin(psi) * east
        # central angles that bring the looked-at point onto the scene centre
        def central(angle_deg: float) -> float:
            a = np.radians(angle_deg)
            r = float(np.linalg.norm(centre))
            return float(np.arcsin(np.clip(rs / r * np.sin(a), -1, 1)) - a)

        cross = np.cross(up, along)  # a positive roll looks towards -cross: move the orbit to +cross
        g_roll = central(self.roll)
        # orbit plane rotated about the along-track axis by the cross-track central angle
        e1 = np.cos(g_roll) * up + np.sin(g_roll) * cross
        e2 = along
        self._e1, self._e2, self._rs = e1, e2, rs
        self._s_mid = -central(self.pitch)
        self._ds = self.gsd / EARTH_RADIUS  # orbit angle per line: one GSD on the ground

    def _rays(self, col: np.ndarray, row: np.ndarray):
        s = self._s_mid + (row - (self.height - 1) / 2.0) * self._ds
        pos = self._rs * (np.cos(s)[..., None] * self._e1 + np.sin(s)[..., None] * self._e2)
        nadir = -pos / self._rs
        vel = -np.sin(s)[..., None] * self._e1 + np.cos(s)[..., None] * self._e2
        side = np.cross(nadir, vel)
        drift = self.drift * 1e-9 * (row - (self.height - 1) / 2.0)
        pitch = np.radians(self.pitch) + drift
        roll = np.radians(self.roll) + (col - (self.width - 1) / 2.0) * self.ifov + drift
        d = nadir + np.tan(pitch)[..., None] * vel + np.tan(roll)[..., None] * side
        return pos, d / np.linalg.norm(d, axis=-1, keepdims=True)

    def localize(self, col: np.ndarray, row: np.ndarray, h: np.ndarray):
        """Ground point (lon, lat, height) seen by pixel (col, row) on the surface h.

        Returns the exact geodetic coordinates of the ray's intersection with the
        ellipsoid (a + h, b + h); its geodetic height equals h to within a few
        millimetres and is returned, not assumed.
        """
        col, row, h = (np.asarray(v, dtype=np.float64) for v in np.broadcast_arrays(col, row, h))
        pos, d = self._rays(col, row)
        a = WGS84_A + h
        b = WGS84_A * (1 - WGS84_F) + h
        w = np.stack([1 / a**2, 1 / a**2, 1 / b**2], axis=-1)
        qa = np.sum(d * d * w, axis=-1)
        qb = 2 * np.sum(pos * d * w, axis=-1)
        qc = np.sum(pos * pos * w, axis=-1) - 1
        t = (-qb - np.sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)
        p = pos + t[..., None] * d
        return ecef_to_geodetic(p[..., 0], p[..., 1], p[..., 2])

    def control_points(self, h_min: float, h_max: float, n_xy: int = 25, n_h: int = 7):
        """Virtual control points: (N, 3) lon, lat, h and (N, 2) col, row."""
        cols = np.linspace(-0.5, self.width - 0.5, n_xy)
        rows = np.linspace(-0.5, self.height - 0.5, n_xy)
        hs = np.linspace(h_min, h_max, n_h)
        c, r, z = (v.reshape(-1) for v in np.meshgrid(cols, rows, hs, indexing="ij"))
        lon, lat, hh = self.localize(c, r, z)
        return np.stack([lon, lat, hh], axis=1), np.stack([c, r], axis=1)

    def satellite_position(self, row: float) -> np.ndarray:
        """ECEF position (m) of the satellite at line ``row``."""
        pos, _ = self._rays(np.asarray([0.0]), np.asarray([float(row)]))
        return pos[0]


__all__ = ["PushbroomCamera", "ecef_to_geodetic", "geodetic_to_ecef"]
