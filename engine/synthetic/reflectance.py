"""View-dependent radiance of the world: Minnaert reflectance, specular lobes, a date's sun and albedo.

A Lambertian surface looks the same from every view (:mod:`.shading`); real ones do not.
Minnaert's law (Minnaert 1941; used for vegetation and soils in remote sensing)

    L = ρ · E · cos(i)^k · cos(e)^(k − 1)

with i the sun's incidence and e the view's emission angle to the surface normal, k ≤ 1
per class (k = 1 is Lambert), brightens rough surfaces seen obliquely. It describes a surface
at the scale of terrain and roofs, not of single leaves: the shading stays Lambert's on the
world grid's own normals, multiplied by Minnaert's departure from Lambert, (cos i · cos e)^(k − 1),
on the normals of the surface smoothed over ``MACRO_SCALE_M``. Water and roofs add a specular
lobe around the sun's mirror direction, (r · v)^p (Phong), on the same smoothed normals. Arrays
(rows, cols) on the world grid, float32; directions unit vectors in (east, north, up).
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from scipy import ndimage

from .shading import cast_shadows, sun_vector
from .world import BUILDING, GROUND, ROAD, TREE, WATER

#: Minnaert exponent k per class (1: Lambert); vegetation canopies 0.6–0.8, bare soils 0.8–0.9
MINNAERT_K = {TREE: 0.65, GROUND: 0.85, ROAD: 0.95, BUILDING: 1.0, WATER: 1.0}
#: specular lobe per class: (weight in radiance units, Phong exponent)
SPECULAR = {WATER: (0.6, 60.0), BUILDING: (0.15, 8.0)}
AMBIENT = 0.22
#: the scale (σ, metres) of the surface whose normals Minnaert's law and the specular lobes see
MACRO_SCALE_M = 2.0


def _normals(dsm: np.ndarray, cell: float):
    """Unit normals (east, north, up components) of a height grid, central differences."""
    dz_drow, dz_dcol = np.gradient(dsm.astype(np.float32), cell)
    de, dn = dz_dcol, -dz_drow
    norm = np.sqrt(de * de + dn * dn + 1.0)
    return -de / norm, -dn / norm, 1.0 / norm


def view_vector(zenith: float, azimuth: float) -> np.ndarray:
    """Unit vector from the ground towards the satellite in (east, north, up); degrees."""
    z, a = np.radians(zenith), np.radians(azimuth)
    return np.array([np.sin(a) * np.sin(z), np.cos(a) * np.sin(z), np.cos(z)])


def view_radiance(albedo: np.ndarray, classes: np.ndarray, dsm: np.ndarray, cell: float,
                  sun_azimuth: float, sun_elevation: float, view: np.ndarray, non_lambertian: bool,
                  shadow: Optional[np.ndarray] = None, chunk: int = 1024) -> np.ndarray:
    """Radiance of every world cell seen from direction ``view`` under the sun (degrees);
    ``shadow`` (0 lit – 1 shadowed) is computed when not given. Computed in row strips."""
    sun = sun_vector(sun_azimuth, sun_elevation)
    if shadow is None:
        shadow = cast_shadows(dsm, cell, sun_azimuth, sun_elevation)
    k_map = np.ones(len(MINNAERT_K) + 2, np.float32)
    spec_w = np.zeros_like(k_map)
    spec_p = np.ones_like(k_map)
    for c, k in MINNAERT_K.items():
        k_map[c] = k
    for c, (w, p) in SPECULAR.items():
        spec_w[c], spec_p[c] = w, p
    rows = dsm.shape[0]
    out = np.empty(dsm.shape, np.float32)
    halo = int(np.ceil(4 * MACRO_SCALE_M / cell)) + 1
    for r0 in range(0, rows, chunk):
        r1 = min(rows, r0 + chunk)
        a, b = max(0, r0 - halo), min(rows, r1 + halo)
        nx, ny, nz = (c[r0 - a:r1 - a] for c in _normals(dsm[a:b], cell))
        cos_i = np.clip(nx * sun[0] + ny * sun[1] + nz * sun[2], 0.0, 1.0)
        lit = 1.0 - shadow[r0:r1]
        if non_lambertian:
            cls = classes[r0:r1]
            k = k_map[cls]
            smooth = ndimage.gaussian_filter(dsm[a:b].astype(np.float32), MACRO_SCALE_M / cell)
            mx, my, mz = (c[r0 - a:r1 - a] for c in _normals(smooth, cell))
            ms = mx * sun[0] + my * sun[1] + mz * sun[2]
            cos_e = np.clip(mx * view[0] + my * view[1] + mz * view[2], 0.05, 1.0)
            diffuse = cos_i * np.power(np.clip(ms, 0.05, 1.0) * cos_e, k - 1.0)
            # r = 2 (m·s) m − s, the sun's mirror direction; the lobe (r·v)^p where lit
            rv = (2 * ms * mx - sun[0]) * view[0] + (2 * ms * my - sun[1]) * view[1] + (2 * ms * mz - sun[2]) * view[2]
            spec = spec_w[cls] * np.power(np.clip(rv, 0.0, 1.0), spec_p[cls])
        else:
            diffuse, spec = cos_i, 0.0
        out[r0:r1] = albedo[r0:r1] * (AMBIENT + (1.0 - AMBIENT) * lit * diffuse) + (1.0 - AMBIENT) * lit * spec
    return out


def date_albedo(albedo: np.ndarray, classes: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """The albedo on another date: vegetation greener or drier as a whole, fields (open ground)
    changed patch by patch (a smooth random field of ±20 %), water brighter or darker."""
    from .noise import fbm

    out = albedo.copy()
    tree = classes == TREE
    out[tree] *= np.float32(rng.uniform(0.75, 1.25))
    ground = classes == GROUND
    field = fbm(rng, albedo.shape, beta=2.5, cutoff=1.0)
    out[ground] *= np.clip(1.0 + 0.2 * field[ground], 0.5, 1.5).astype(np.float32)
    out[classes == WATER] *= np.float32(rng.uniform(0.6, 1.4))
    return np.clip(out, 0.0, 1.0)


def date_sun(sun_azimuth: float, sun_elevation: float, rng: np.random.Generator) -> tuple[float, float]:
    """(azimuth, elevation) degrees of the sun on another date at the same local time: weeks to
    months apart move it by up to ±25° in azimuth and −15° to +10° in elevation."""
    return (float((sun_azimuth + rng.uniform(-25.0, 25.0)) % 360.0),
            float(np.clip(sun_elevation + rng.uniform(-15.0, 10.0), 20.0, 70.0)))
