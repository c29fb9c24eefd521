"""The ground-truth world: a surface on a UTM grid finer than the GSD.

Fractal terrain (fBm plus ridges and valleys), flat water, roads, buildings
(prisms 5-80 m tall with flat or gabled roofs and courtyards, sharp walls),
trees (rounded crowns on a jittered lattice), and an albedo per class with
procedural texture.  Grid convention: row 0 is the northern edge, column 0
the western edge; cell (r, c) has its centre at
(x0 + (c + 0.5)·cell, y0 − (r + 0.5)·cell) in the UTM CRS ``epsg``.
"""
from __future__ import annotations

import dataclasses
from typing import Callable, Optional

import numpy as np
from scipy import ndimage

from .noise import fbm, ridged, texture, upsample

GROUND, BUILDING, TREE, WATER, ROAD = 1, 2, 3, 4, 5
CLASS_NAMES = {GROUND: "open ground", BUILDING: "building", TREE: "tree", WATER: "water", ROAD: "road"}


@dataclasses.dataclass(frozen=True)
class TerrainStyle:
    """What a terrain type contains (heights in metres, densities 0-1)."""

    relief: float          # terrain relief (max - min), metres
    ridge: float           # weight of the ridged component
    urban: float           # share of the area that is built-up district
    village: float         # density of scattered village houses
    forest: float          # share of the area under forest
    water: float           # share of the area under water
    base: tuple[float, float]  # range of the lowest terrain height (ellipsoidal), metres


STYLES = {
    "hills": TerrainStyle(relief=140.0, ridge=0.25, urban=0.0, village=0.5, forest=0.3, water=0.04,
                          base=(20.0, 400.0)),
    "mountains": TerrainStyle(relief=450.0, ridge=0.4, urban=0.0, village=0.15, forest=0.55,
                              water=0.01, base=(300.0, 1500.0)),
    "urban": TerrainStyle(relief=25.0, ridge=0.05, urban=1.0, village=0.0, forest=0.05, water=0.03,
                          base=(5.0, 200.0)),
    "mixed": TerrainStyle(relief=120.0, ridge=0.3, urban=0.4, village=0.3, forest=0.25, water=0.05,
                          base=(10.0, 300.0)),
}
MAX_OBJECT_HEIGHT = 85.0  # tallest building (80 m) plus margin
#: shortest terrain wavelength (m): finer relief comes from objects, not from the ground. With it
#: the open ground (3 cells from any object) of a 1.6 km scene has median / 90th-percentile slopes
#: of about 37° / 58° (mountains) and 12° / 23° (hills) (tests/test_synthetic.py); without it
#: (generator version 1, 750 m of mountain relief) the bare terrain had 76° / 84° and 29° / 47°,
#: an egg-crate surface no real terrain has.
TERRAIN_MIN_WAVELENGTH = 200.0


@dataclasses.dataclass
class World:
    """Rasters of the world (rows, cols), float32 heights in metres (ellipsoidal)."""

    dsm: np.ndarray
    albedo: np.ndarray
    classes: np.ndarray
    x0: float
    y0: float
    cell: float
    epsg: int
    height_range: tuple[float, float]

    @property
    def shape(self) -> tuple[int, int]:
        return self.dsm.shape

    def geotransform(self) -> tuple[float, ...]:
        return (self.x0, self.cell, 0.0, self.y0, 0.0, -self.cell)

    def to_grid(self, e: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Fractional (row, col) of UTM points, cell-centre convention."""
        return (self.y0 - n) / self.cell - 0.5, (e - self.x0) / self.cell - 0.5


#: scene extent (m) at which a style's relief applies; relief scales as extent^0.7 (fBm)
REFERENCE_EXTENT = 2500.0


def effective_relief(style: TerrainStyle, extent: float) -> float:
    """Terrain relief (m) of a scene ``extent`` metres wide.

    Height differences of fractal terrain grow with distance (∝ distance^H, H ≈ 0.7), so a
    small scene gets less relief than a large one and slopes stay realistic at every size.
    """
    return float(style.relief * np.clip((extent / REFERENCE_EXTENT) ** 0.7, 0.1, 3.0))


def nominal_height_range(relief: float, base: float) -> tuple[float, float]:
    """Heights the world can take: terrain base to top plus the tallest object."""
    return base, base + relief + MAX_OBJECT_HEIGHT


def _coarse_cell(extent: float) -> float:
    return max(8.0, extent / 1024.0)


def _rotated(e: np.ndarray, n: np.ndarray, angle: float) -> tuple[np.ndarray, np.ndarray]:
    ca, sa = np.cos(angle), np.sin(angle)
    return ca * e + sa * n, -sa * e + ca * n


def make_world(
    rng: np.random.Generator,
    terrain: str,
    bounds: tuple[float, float, float, float],
    cell: float,
    epsg: int,
    base: float,
    relief: float,
    progress: Optional[Callable[[float, str], None]] = None,
) -> World:
    """Build the world over UTM ``bounds`` (xmin, ymin, xmax, ymax) at ``cell`` metres.

    ``base`` is the lowest terrain height and ``relief`` the terrain's height range (m).
    """
    style = STYLES[terrain]
    report = progress or (lambda f, m: None)
    xmin, ymin, xmax, ymax = bounds
    cols = int(np.ceil((xmax - xmin) / cell))
    rows = int(np.ceil((ymax - ymin) / cell))
    x0, y0 = xmin, ymin + rows * cell
    shape = (rows, cols)

    # ---- terrain: fBm + ridges on a coarse grid, cubic upsampling -------------
    report(0.02, "terrain")
    extent = max(xmax - xmin, ymax - ymin)
    cc = _coarse_cell(extent)
    cshape = (max(8, int(rows * cell / cc) + 2), max(8, int(cols * cell / cc) + 2))
    smallest = TERRAIN_MIN_WAVELENGTH / cc
    base_noise = fbm(rng, cshape, beta=3.3, smallest=smallest)
    ridge = ridged(fbm(rng, cshape, beta=2.8, smallest=smallest))
    t = base_noise + style.ridge * 3.0 * ridge
    t = (t - t.min()) / max(float(t.max() - t.min()), 1e-6)
    # built-up districts sit on gentle ground: flatten terrain where the city is
    city = _district_mask(rng, cshape, style.urban)
    city_smooth = ndimage.gaussian_filter(city.astype(np.float32), 6)
    t = t * (1.0 - 0.85 * city_smooth) + 0.85 * city_smooth * float(np.median(t))
    terrain_h = upsample(t * relief, shape) + np.float32(base)
    city_f = upsample(city_smooth, shape) > 0.5
    del t

    # cell-centre coordinates (float32 metres from the west / north edges): 1-D vectors,
    # broadcast per window or row chunk so that no full-size coordinate grid is held
    e = (np.arange(cols, dtype=np.float32) + 0.5) * np.float32(cell)
    n = -(np.arange(rows, dtype=np.float32) + 0.5) * np.float32(cell)

    classes = np.full(shape, GROUND, dtype=np.uint8)
    albedo = _ground_albedo(rng, shape, cell, e, n)

    # ---- water: the lowest, flattest ground ------------------------------------
    report(0.15, "water")
    if style.water > 0:
        smooth = ndimage.gaussian_filter(terrain_h, 30.0 / cell)
        level = float(np.quantile(smooth[::4, ::4], style.water))
        water = ndimage.binary_opening(smooth <= level, iterations=2)
        del smooth
        if style.urban < 1:
            water &= ~city_f  # lakes lie outside the built-up district
        terrain_h[water] = np.float32(level)
        # banks rise from the water level rather than diving under it
        np.maximum(terrain_h, np.float32(level), out=terrain_h)
        classes[water] = WATER
        albedo[water] = 0.045 + 0.004 * texture(rng, shape, (3, 9), (0.5, 0.5))[water]
    else:
        water = np.zeros(shape, dtype=bool)

    # ---- roads and buildings ---------------------------------------------------
    report(0.3, "roads and buildings")
    dsm = terrain_h.copy()
    angle = float(rng.uniform(0, np.pi / 2))
    if city_f.any():
        _city(rng, dsm, terrain_h, classes, albedo, e, n, city_f & ~water, cell, angle)
    if style.village > 0:
        _villages(rng, dsm, terrain_h, classes, albedo, e, n, ~city_f & ~water, cell, style.village)
    del terrain_h

    # ---- trees -----------------------------------------------------------------
    report(0.6, "trees")
    forest = upsample(fbm(rng, cshape, beta=2.5), shape)
    threshold = np.quantile(forest[::4, ::4], 1.0 - style.forest) if style.forest > 0 else np.inf
    canopy_zone = (forest > threshold) & (classes == GROUND)
    if style.urban > 0:  # parks and street trees
        canopy_zone |= (classes == GROUND) & city_f & (rng.random(shape, dtype=np.float32) < 0.002)
    del forest
    _trees(rng, dsm, classes, albedo, e, n, canopy_zone, cell, tall=terrain == "mountains")

    report(0.9, "world done")
    lo, hi = float(dsm.min()), float(dsm.max())
    np.clip(albedo, 0.01, 1.0, out=albedo)
    return World(dsm=dsm, albedo=albedo,
                 classes=classes, x0=float(x0), y0=float(y0), cell=float(cell), epsg=int(epsg),
                 height_range=(lo, hi))


def _district_mask(rng: np.random.Generator, shape: tuple[int, int], share: float) -> np.ndarray:
    if share >= 1.0:
        return np.ones(shape, dtype=bool)
    if share <= 0.0:
        return np.zeros(shape, dtype=bool)
    blob = fbm(rng, shape, beta=4.0, cutoff=1.0)
    return blob > np.quantile(blob, 1.0 - share)


ROW_CHUNK = 1024


def _ground_albedo(rng, shape, cell, e, n) -> np.ndarray:
    """Fields and meadows: parcels of different brightness with fine texture (float32)."""
    angle = float(rng.uniform(0, np.pi))
    size = float(rng.uniform(60, 140))
    aspect = float(rng.uniform(0.4, 0.9))
    # grass, soil and crop rows: most of the variance at 1-3 m, the scale of a pixel
    albedo = texture(rng, shape, (1, 2.5 / cell, 8 / cell, 30 / cell), (0.35, 0.45, 0.15, 0.05))
    albedo *= np.float32(0.075)
    for r0 in range(0, shape[0], ROW_CHUNK):
        r1 = min(shape[0], r0 + ROW_CHUNK)
        u, v = _rotated(e[None, :], n[r0:r1, None], angle)
        pu = np.floor(u / size).astype(np.int32)
        pv = np.floor(v / (size * aspect)).astype(np.int32)
        parcel = ((pu * 7919 + pv * 104729) % 1000).astype(np.float32) / 1000.0  # a value per parcel
        albedo[r0:r1] += 0.17 + 0.08 * parcel
    # clutter: bushes, rocks, vehicles — sparse dark and bright spots of 1-3 m
    spots = ndimage.grey_dilation(rng.standard_normal(shape, dtype=np.float32), size=(2, 2))
    albedo[spots > 2.6] -= 0.07
    albedo[spots < -2.9] += 0.06
    return albedo


def _window(e, n, angle, r_lo, r_hi, c_lo, c_hi):
    """Rotated coordinates (u, v) of a window of cells."""
    return _rotated(e[None, c_lo:c_hi], n[r_lo:r_hi, None], angle)


def _city(rng, dsm, terrain, classes, albedo, e, n, zone, cell, angle) -> None:
    """Road grid and blocks of buildings inside ``zone``."""
    su, sv = float(rng.uniform(90, 150)), float(rng.uniform(70, 130))
    width = float(rng.uniform(9, 15))
    ou, ov = float(rng.uniform(0, su)), float(rng.uniform(0, sv))
    rows, cols = dsm.shape
    road_noise = texture(rng, dsm.shape, (1, 3), (0.5, 0.5))
    for r0 in range(0, rows, ROW_CHUNK):
        r1 = min(rows, r0 + ROW_CHUNK)
        u, v = _window(e, n, angle, r0, r1, 0, cols)
        road = zone[r0:r1] & ((np.mod(u - ou, su) < width) | (np.mod(v - ov, sv) < width))
        classes[r0:r1][road] = ROAD
        albedo[r0:r1][road] = 0.11 + 0.012 * road_noise[r0:r1][road]
    del road_noise
    # extent of the grid in (u, v): from the corners of the world
    cu_, cv_ = _rotated(np.array([e[0], e[-1], e[0], e[-1]]), np.array([n[0], n[0], n[-1], n[-1]]), angle)
    umin, umax, vmin, vmax = float(cu_.min()), float(cu_.max()), float(cv_.min()), float(cv_.max())
    for bu in np.arange(np.floor((umin - ou) / su), np.ceil((umax - ou) / su)):
        for bv in np.arange(np.floor((vmin - ov) / sv), np.ceil((vmax - ov) / sv)):
            u0, v0 = ou + bu * su + width, ov + bv * sv + width
            bw, bh = su - width, sv - width
            nu, nv = int(rng.integers(1, 4)), int(rng.integers(1, 3))
            for i in range(nu):
                for j in range(nv):
                    if rng.random() < 0.15:
                        continue  # an empty lot (square, parking)
                    lu, lv = bw / nu, bh / nv
                    setback = float(rng.uniform(2, 6))
                    fu = float(rng.uniform(0.55, 1.0)) * (lu - 2 * setback)
                    fv = float(rng.uniform(0.55, 1.0)) * (lv - 2 * setback)
                    if fu < 8 or fv < 8:
                        continue
                    cu = u0 + (i + 0.5) * lu
                    cv = v0 + (j + 0.5) * lv
                    tall = rng.lognormal(np.log(14.0), 0.6)
                    height = float(np.clip(tall, 5.0, 80.0))
                    roof = rng.choice(["flat", "gabled", "courtyard"], p=[0.6, 0.22, 0.18])
                    if roof == "gabled":
                        height = min(height, 25.0)
                    if roof == "courtyard" and min(fu, fv) < 30:
                        roof = "flat"
                    _building(rng, dsm, terrain, classes, albedo, e, n, zone, cell,
                              (cu, cv, fu, fv), height, str(roof), angle)


def _villages(rng, dsm, terrain, classes, albedo, e, n, zone, cell, density) -> None:
    """Clusters of small gabled houses, with a per-village orientation."""
    area = dsm.size * cell * cell
    n_villages = int(rng.poisson(density * area / 1.5e6))
    h_extent = dsm.shape[1] * cell
    v_extent = dsm.shape[0] * cell
    for _ in range(n_villages):
        ce, cn = float(rng.uniform(0, h_extent)), -float(rng.uniform(0, v_extent))
        angle = float(rng.uniform(0, np.pi / 2))
        cu, cv = _rotated(np.float64(ce), np.float64(cn), angle)
        for _ in range(int(rng.integers(5, 30))):
            hu = float(cu + rng.normal(0, 70))
            hv = float(cv + rng.normal(0, 70))
            fu, fv = float(rng.uniform(8, 16)), float(rng.uniform(8, 13))
            height = float(rng.uniform(5.0, 11.0))
            roof = "gabled" if rng.random() < 0.75 else "flat"
            _building(rng, dsm, terrain, classes, albedo, e, n, zone, cell, (hu, hv, fu, fv),
                      height, roof, angle)


def _building(rng, dsm, terrain, classes, albedo, e, n, zone, cell, rect, height, roof,
              angle) -> None:
    """Rasterize one building (rotated rectangle in (u, v)) on a flattened platform."""
    cu, cv, fu, fv = rect
    rows, cols = dsm.shape
    r_lo, r_hi, c_lo, c_hi = _bbox(cu, cv, fu, fv, cell, rows, cols, angle)
    if r_lo >= r_hi or c_lo >= c_hi:
        return
    u, v = _window(e, n, angle, r_lo, r_hi, c_lo, c_hi)
    su, sv = u - cu, v - cv
    inside = (np.abs(su) <= fu / 2) & (np.abs(sv) <= fv / 2)
    win = (slice(r_lo, r_hi), slice(c_lo, c_hi))
    if not inside.any() or not zone[win][inside].all():
        return  # only where the whole footprint is in the zone (no buildings in water or roads)
    if (classes[win][inside] == BUILDING).any():
        return  # no overlaps
    platform = float(terrain[win][inside].min())
    if roof == "gabled":
        # ridge along the longer axis; eaves at 70% of the height
        across = np.abs(sv) / (fv / 2) if fu >= fv else np.abs(su) / (fu / 2)
        top = platform + height * (0.7 + 0.3 * (1.0 - np.clip(across, 0, 1)))
    else:
        top = np.full(su.shape, platform + height, dtype=np.float32)
    block = dsm[win]
    if roof == "courtyard":
        wing = float(rng.uniform(8, 14))
        yard = (np.abs(su) <= fu / 2 - wing) & (np.abs(sv) <= fv / 2 - wing)
        inside = inside & ~yard
        block[yard] = platform  # the courtyard floor
    block[inside] = top[inside].astype(np.float32)
    terrain[win][inside] = platform
    classes[win][inside] = BUILDING
    tone = float(rng.choice([0.55, 0.42, 0.32, 0.22, 0.62]))
    noise = rng.normal(0.0, 0.02, int(inside.sum())).astype(np.float32)
    albedo[win][inside] = tone + noise


def _bbox(cu, cv, fu, fv, cell, rows, cols, angle):
    """Grid index window (r_lo, r_hi, c_lo, c_hi) containing a rotated rectangle."""
    ca, sa = np.cos(angle), np.sin(angle)
    du = np.array([-1, 1, 1, -1]) * fu / 2 + cu
    dv = np.array([-1, -1, 1, 1]) * fv / 2 + cv
    e = ca * du - sa * dv  # inverse of _rotated
    n = sa * du + ca * dv
    c_lo, c_hi = int(np.floor(e.min() / cell)) - 1, int(np.ceil(e.max() / cell)) + 2
    r_lo, r_hi = int(np.floor(-n.max() / cell)) - 1, int(np.ceil(-n.min() / cell)) + 2
    return max(0, r_lo), min(rows, r_hi), max(0, c_lo), min(cols, c_hi)


def _trees(rng, dsm, classes, albedo, e, n, zone, cell, tall: bool) -> None:
    """Rounded crowns on a jittered lattice (one candidate tree per lattice cell)."""
    spacing = np.float32(7.0)
    rows, cols = dsm.shape
    lr = int(np.ceil(rows * cell / spacing)) + 2
    lc = int(np.ceil(cols * cell / spacing)) + 2
    jitter_e = rng.uniform(0.2, 0.8, (lr, lc)).astype(np.float32) * spacing
    jitter_n = rng.uniform(0.2, 0.8, (lr, lc)).astype(np.float32) * spacing
    radius = rng.uniform(3.0, 5.0, (lr, lc)).astype(np.float32)
    top = rng.uniform(6.0, 22.0 if tall else 15.0, (lr, lc)).astype(np.float32)
    # a tree stands where its lattice cell's centre lies in the zone
    zr = np.clip(((np.arange(lr) + 0.5) * spacing / cell).astype(np.int64), 0, rows - 1)
    zc = np.clip(((np.arange(lc) + 0.5) * spacing / cell).astype(np.int64), 0, cols - 1)
    zone_lattice = zone[np.ix_(zr, zc)]
    near_lattice = ndimage.binary_dilation(zone_lattice, iterations=1)
    lj_all = np.clip((e / spacing).astype(np.int32), 0, lc - 1)
    leaves = texture(rng, dsm.shape, (1, 1.5 / cell, 4 / cell), (0.4, 0.35, 0.25))
    for r0 in range(0, rows, ROW_CHUNK):
        r1 = min(rows, r0 + ROW_CHUNK)
        li_rows = np.clip((-n[r0:r1] / spacing).astype(np.int32), 0, lr - 1)
        near = near_lattice[li_rows[:, None], lj_all[None, :]]
        rr, cc = np.nonzero(near)
        if rr.size == 0:
            continue
        e_k, n_k = e[cc], n[r0 + rr]
        li_k, lj_k = li_rows[rr], lj_all[cc]
        canopy = np.zeros(rr.size, dtype=np.float32)
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                ti = np.clip(li_k + di, 0, lr - 1)
                tj = np.clip(lj_k + dj, 0, lc - 1)
                te = tj.astype(np.float32) * spacing + jitter_e[ti, tj]
                tn = -(ti.astype(np.float32) * spacing + jitter_n[ti, tj])
                d2 = (e_k - te) ** 2 + (n_k - tn) ** 2
                rad = radius[ti, tj]
                crown = top[ti, tj] * np.sqrt(np.clip(1.0 - d2 / (rad * rad), 0.0, 1.0))
                crown *= zone_lattice[ti, tj]
                np.maximum(canopy, crown, out=canopy)
        cls = classes[r0 + rr, cc]
        ok = (canopy > 0.3) & (cls != BUILDING) & (cls != WATER)
        rk, ck = r0 + rr[ok], cc[ok]
        dsm[rk, ck] += canopy[ok]
        classes[rk, ck] = TREE
        albedo[rk, ck] = 0.085 + 0.03 * leaves[rk, ck] + 0.004 * canopy[ok]
