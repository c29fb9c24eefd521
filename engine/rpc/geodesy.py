"""WGS84 geodesy helpers (numpy): geodetic to ECEF and local ENU vectors."""
from __future__ import annotations

import numpy as np

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)


def geodetic_to_ecef(lon: np.ndarray, lat: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, ...]:
    """ECEF x, y, z in metres of lon, lat (degrees) and ellipsoidal height h (metres)."""
    lam, phi = np.radians(lon), np.radians(lat)
    n = WGS84_A / np.sqrt(1.0 - WGS84_E2 * np.sin(phi) ** 2)
    x = (n + h) * np.cos(phi) * np.cos(lam)
    y = (n + h) * np.cos(phi) * np.sin(lam)
    z = (n * (1.0 - WGS84_E2) + h) * np.sin(phi)
    return x, y, z


def enu_vector(lon0, lat0, h0, lon1, lat1, h1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """East, north, up components (metres) of point 1 minus point 0, at point 0."""
    x0, y0, z0 = geodetic_to_ecef(lon0, lat0, h0)
    x1, y1, z1 = geodetic_to_ecef(lon1, lat1, h1)
    dx, dy, dz = x1 - x0, y1 - y0, z1 - z0
    lam, phi = np.radians(lon0), np.radians(lat0)
    sl, cl, sp, cp = np.sin(lam), np.cos(lam), np.sin(phi), np.cos(phi)
    e = -sl * dx + cl * dy
    n = -sp * cl * dx - sp * sl * dy + cp * dz
    u = cp * cl * dx + cp * sl * dy + sp * dz
    return e, n, u


def utm_epsg(lon: float, lat: float) -> int:
    """EPSG code of the WGS84 UTM zone containing (lon, lat) in degrees."""
    zone = int(np.floor((lon + 180.0) / 6.0)) % 60 + 1
    return (32600 if lat >= 0 else 32700) + zone


def odd_pixels_spanning(ground_m: float, gsd: float, minimum: int = 1) -> int:
    """The odd number of pixels (at ``gsd`` metres per pixel) nearest to spanning ``ground_m``
    metres, rounded down to odd, and at least ``minimum`` (odd): a window size that keeps its
    ground extent across sensors."""
    n = int(round(ground_m / max(gsd, 1e-6)))
    return max(minimum, n if n % 2 else n - 1)


def ground_sampling_distance(rpc, col: float, row: float, h: float) -> float:
    """Mean ground distance (m) from pixel (col, row) to its right and lower neighbours at
    ellipsoidal height h, through the RPC (chords in ECEF: exact to < 1e-9 at pixel scale)."""
    lon, lat = rpc.localize(np.array([col, col + 1.0, col]), np.array([row, row, row + 1.0]), np.full(3, h))
    x, y, z = geodetic_to_ecef(lon, lat, np.full(3, h))
    d1 = np.sqrt((x[1] - x[0]) ** 2 + (y[1] - y[0]) ** 2 + (z[1] - z[0]) ** 2)
    d2 = np.sqrt((x[2] - x[0]) ** 2 + (y[2] - y[0]) ** 2 + (z[2] - z[0]) ** 2)
    return float(0.5 * (d1 + d2))
