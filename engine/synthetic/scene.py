"""``make_scene``: a multi-view satellite scene with exact ground truth.

Pipeline: pushbroom cameras (ZY-3-like look angles) → world bounds from their
footprints → world (terrain, water, roads, buildings, trees, albedo) → sun
radiance with cast shadows → ray casting of every view (true occlusion) →
point-spread blur, photon and read noise, per-view gain and offset → RPCs
fitted to each camera → ground truth (DSM, per-view seen heights, visibility)
→ GeoTIFFs, ``scene.json`` and ``preview.png``, written into a temporary folder
that is renamed into place at the end (complete or absent).
"""
from __future__ import annotations

import dataclasses
import json
import os
import time
from typing import Callable, Optional, Sequence

import numpy as np
from pyproj import Transformer
from scipy import ndimage

from ..atomic import atomic_folder
from ..errors import SceneError
from ..geotiff import write_geotiff
from ..progress import Progress
from ..rpc import RPCModel
from ..rpc.geodesy import utm_epsg
from ..sensor import PushbroomCamera
from .pointing import attitude_jitter, delivered_rpc, pointing_error
from .preview import write_preview
from .product import DN_MAX_12BIT, detector_prefilter, facade_psf, jpeg2000_roundtrip, sensor
from .realism import Realism, resolve
from .reflectance import date_albedo, date_sun, view_radiance, view_vector
from .render import RayCaster
from .shading import cast_shadows, lambert, sun_vector
from .shading import radiance as sun_radiance
from .world import CLASS_NAMES, STYLES, effective_relief, make_world, nominal_height_range

TERRAINS = ("hills", "mountains", "urban", "mixed")
NODATA = -9999.0
GENERATOR_VERSION = 2  # 2: terrain without sub-200 m relief (world.TERRAIN_MIN_WAVELENGTH)
#: 3-D distance (in GSDs) within which another view's hit counts as the same surface point
VISIBILITY_TOLERANCE = 1.5
#: codes of mask_<i>.tif
MASK_NONE, MASK_STEEP, MASK_SMOOTH = 0, 1, 2




def view_angles(views: int, roll: float = 0.0) -> list[tuple[float, float]]:
    """(pitch, roll) in degrees: forward, nadir, backward as ZY-3, then cross-track views."""
    base = [(22.0, roll), (0.0, roll), (-22.0, roll)]
    if views == 2:
        return [(22.0, roll), (-22.0, roll)]
    extra = []
    k = 0
    while len(base) + len(extra) < views:
        sign = 1.0 if k % 2 == 0 else -1.0
        extra.append((sign * 11.0, roll + sign * (10.0 + 4.0 * (k // 2))))
        k += 1
    return (base + extra)[:views]


def make_scene(
    out_dir: str,
    seed: int,
    size: Sequence[int] = (1024, 1024),
    terrain: str = "mixed",
    views: int = 3,
    gsd: float = 2.1,
    center: tuple[float, float] = (114.35, 30.52),
    roll: float = 0.0,
    realism="ideal",
    overwrite: bool = False,
    progress: Optional[Callable[[float, str], None]] = None,
    is_canceled: Optional[Callable[[], bool]] = None,
) -> dict:
    """Generate a scene into ``out_dir`` and return its ``scene.json`` content.

    Args:
        out_dir: output folder (must not exist, or be empty, unless ``overwrite``).
        seed: random seed; the same seed and parameters give byte-identical files.
        size: (width, height) of every view, pixels.
        terrain: "hills", "mountains", "urban" or "mixed".
        views: number of views (≥ 2): forward +22°, nadir, backward −22°, then
            cross-track views.
        gsd: ground sampling distance at nadir, metres; the world grid is gsd / 2.
        center: (lon, lat) of the scene centre, degrees.
        roll: cross-track roll added to every view, degrees.
        realism: "ideal" (exact RPCs, one sun, Lambertian, a Gaussian PSF: generator version
            2's scenes), "real" (pointing errors, a non-Lambertian surface, a detector MTF with
            aliasing, MTF restoration, column stripes, attitude jitter, 12-bit saturation,
            JPEG 2000; :mod:`.realism`), or a :class:`.realism.Realism` / dict of its fields.
        progress: callback(fraction 0-1, message); is_canceled: callback → bool.
    """
    width, height = (int(v) for v in size)
    realism = resolve(realism)
    if terrain not in TERRAINS:
        raise SceneError(f"terrain must be one of {', '.join(TERRAINS)}; got {terrain!r}")
    if views < 2:
        raise SceneError(f"a multi-view scene needs at least 2 views; got {views}")
    if not (64 <= width <= 20000 and 64 <= height <= 20000):
        raise SceneError(f"size must be between 64 and 20000 pixels per side; got {width} x {height}")
    if not (0.1 <= gsd <= 50.0):
        raise SceneError(f"gsd must be between 0.1 and 50 m; got {gsd}")
    out_dir = os.path.abspath(out_dir)
    if os.path.exists(out_dir) and os.listdir(out_dir) and not overwrite:
        raise SceneError(f"{out_dir}: folder exists and is not empty")
    progress = Progress.of(progress, is_canceled)
    timings: dict[str, float] = {}
    with atomic_folder(out_dir, ".tmp-scene-") as tmp:
        info = _generate(tmp, seed, width, height, terrain, views, gsd, center, roll, progress, timings, realism)
    info["timings_s"] = timings  # returned, not stored: the files stay byte-identical
    return info


@dataclasses.dataclass
class _Setup:
    """What the seed draws before the world: heights (m), sun (degrees) and cameras."""

    base: float
    relief: float
    h_lo: float
    h_hi: float
    sun_az: float
    sun_el: float
    cams: list


def _setup(rng: np.random.Generator, width: int, height: int, terrain: str, views: int, gsd: float,
           center, roll: float) -> _Setup:
    style = STYLES[terrain]
    base = float(rng.uniform(*style.base))
    relief = effective_relief(style, max(width, height) * gsd)
    h_lo, h_hi = nominal_height_range(relief, base)
    heading = float(rng.uniform(185.0, 195.0))
    sun_az, sun_el = float(rng.uniform(120.0, 165.0)), float(rng.uniform(38.0, 62.0))
    cams = [PushbroomCamera(lon=center[0], lat=center[1], width=width, height=height, gsd=gsd,
                            pitch=p, roll=r, heading=heading, drift=float(rng.normal(0, 20)),
                            target_height=base + relief / 2) for p, r in view_angles(views, roll)]
    return _Setup(base, relief, h_lo, h_hi, sun_az, sun_el, cams)


def _world_bounds(setup: _Setup, to_utm, width: int, height: int, cell: float) -> tuple[float, ...]:
    """(x0, y0, x1, y1) of the world grid: the union of the footprints at the lowest and highest
    heights, plus a margin of 20 cells, on multiples of the cell."""
    border = _border(width, height)
    es, ns = [], []
    for cam in setup.cams:
        for h in (setup.h_lo, setup.h_hi):
            lon, lat, _ = cam.localize(border[0], border[1], np.full(border.shape[1], h))
            e, n = to_utm.transform(lon, lat)
            es.append(e)
            ns.append(n)
    es, ns = np.concatenate(es), np.concatenate(ns)
    margin = 20 * cell
    return (np.floor((es.min() - margin) / cell) * cell, np.floor((ns.min() - margin) / cell) * cell,
            np.ceil((es.max() + margin) / cell) * cell, np.ceil((ns.max() + margin) / cell) * cell)


def _render_views(caster, world, cams, width: int, height: int, progress: Progress, setup: _Setup, seed: int,
                  realism: Realism, albedo: Optional[np.ndarray], gsd: float):
    """(renders, RPCs fitted to the true cameras, the RPCs delivered with the views, the fit
    reports, ray lattices, per view what realism planted) of every view."""
    renders, rpcs, delivered, fits, lattices, planted = [], [], [], [], [], []
    base_shadow = None
    for i, cam in enumerate(cams):
        ground, image = cam.control_points(world.height_range[0] - 10.0,
                                           world.height_range[1] + 10.0, n_xy=25, n_h=7)
        rpc = RPCModel.fit(ground, image, image_size=(width, height), source=f"view_{i}")
        rng = np.random.default_rng([int(seed), 8, i])  # realism's own stream: "ideal" draws nothing
        extra, jitter = {}, None
        if realism.is_ideal:
            delivered.append(rpc)
        else:
            error = pointing_error(rng, realism)
            delivered.append(delivered_rpc(ground, image, error, (width, height), f"view_{i}")
                             if any(error.values()) else rpc)
            extra["pointing_error_px"] = {k: round(v, 6) for k, v in error.items()}
            if realism.jitter_px > 0:
                jitter, extra["attitude_jitter"] = attitude_jitter(rng, realism, height)
        if realism.view_dependent:
            sun, alb = (setup.sun_az, setup.sun_el), albedo
            if realism.multi_date and i > 0:
                sun, alb = date_sun(*sun, rng), date_albedo(albedo, world.classes, rng)
            extra["sun"] = {"azimuth_deg": round(sun[0], 6), "elevation_deg": round(sun[1], 6)}
            if sun != (setup.sun_az, setup.sun_el):
                shadow = cast_shadows(world.dsm, world.cell, *sun)
            else:
                base_shadow = cast_shadows(world.dsm, world.cell, *sun) if base_shadow is None else base_shadow
                shadow = base_shadow
            caster.radiance = _view_radiance(world, setup, rpc, realism, alb, sun, shadow, gsd, (width, height))
            del shadow
        lattices.append(caster.ray_lattice(cam))
        stage = progress.sub(i / len(cams), (i + 1) / len(cams), f"rendering view {i}")
        renders.append(caster.render(cam, lattice=lattices[-1], progress=stage, is_canceled=progress.canceled,
                                     jitter=jitter))
        rpcs.append(rpc)
        fits.append(rpc.fit_report.as_dict())
        planted.append(extra)
    return renders, rpcs, delivered, fits, lattices, planted


def _view_radiance(world, setup: _Setup, rpc: RPCModel, realism: Realism, albedo: np.ndarray,
                   sun: tuple[float, float], shadow: np.ndarray, gsd: float, size: tuple[int, int]) -> np.ndarray:
    """The world-grid radiance one view sees (its direction at the scene's centre, its sun and
    albedo), integrated at the grid's scale and, with ``detector_mtf``, over the detector's footprint."""
    mid = setup.base + setup.relief / 2
    lon, lat = rpc.localize((size[0] - 1) / 2, (size[1] - 1) / 2, mid)
    zen, az = rpc.incidence_angles(lon, lat, mid)
    rad = view_radiance(albedo, world.classes, world.dsm, world.cell, sun[0], sun[1],
                        view_vector(float(zen), float(az)), realism.non_lambertian, shadow)
    ndimage.gaussian_filter(rad, 0.5, output=rad)  # pixel integration at the world-grid scale
    return detector_prefilter(rad, gsd / world.cell, realism.native_gsd_ratio) if realism.detector_mtf else rad


def _write_view(tmp: str, i: int, cam, r, rpc, vis, fit: dict, seed: int, setup: _Setup,
                width: int, height: int, realism: Realism, true_rpc, planted: dict) -> dict:
    """Write view ``i``'s image, ground-truth heights, mask and visibility (all carrying the
    delivered RPC ``rpc``); its scene.json entry (with the true camera's RPC where they differ)."""
    radiance = facade_psf(r.radiance, r.wall, realism.native_gsd_ratio) if realism.detector_mtf else r.radiance
    img = sensor(radiance, np.random.default_rng([int(seed), 7, i]), realism)
    if realism.jpeg2000_bpp > 0:
        img, bpp = jpeg2000_roundtrip(img, realism.jpeg2000_bpp, DN_MAX_12BIT if realism.saturation else 65535)
        planted = {**planted, "jpeg2000_bpp": round(bpp, 4)}
    md = rpc.to_gdal_metadata()
    write_geotiff(os.path.join(tmp, f"view_{i}.tif"), img, rpc=md)
    valid = np.isfinite(r.height) & (vis > 0)
    gt = np.where(valid, r.height, NODATA).astype(np.float32)
    mask = np.where(valid, np.where(r.wall, MASK_STEEP, MASK_SMOOTH), MASK_NONE).astype(np.uint8)
    write_geotiff(os.path.join(tmp, f"height_{i}.tif"), gt, rpc=md, nodata=NODATA)
    write_geotiff(os.path.join(tmp, f"mask_{i}.tif"), mask, rpc=md)
    write_geotiff(os.path.join(tmp, f"visibility_{i}.tif"), vis, rpc=md)
    mid = setup.base + setup.relief / 2
    lon, lat = true_rpc.localize((width - 1) / 2, (height - 1) / 2, mid)
    zen, az = true_rpc.incidence_angles(lon, lat, mid)
    entry = {
        "file": f"view_{i}.tif", "height_map": f"height_{i}.tif",
        "visibility": f"visibility_{i}.tif", "mask": f"mask_{i}.tif", "pitch_deg": cam.pitch, "roll_deg": cam.roll,
        "heading_deg": round(cam.heading, 6), "zenith_deg": round(float(zen), 4),
        "azimuth_deg": round(float(az), 4), "drift_urad_per_1000_lines": round(cam.drift, 6),
        "rpc_fit_px": {k: (round(v, 12) if isinstance(v, float) else v) for k, v in fit.items()},
        "valid_ground_truth": round(float(valid.mean()), 6),
        "steep_ground_truth": round(float((valid & r.wall).mean()), 6),
    }
    if not realism.is_ideal:
        entry.update(planted)
        entry["true_rpc"] = true_rpc.to_gdal_metadata()
        entry["saturated_share"] = round(float(np.mean(img >= DN_MAX_12BIT)), 6) if realism.saturation else 0.0
    return entry


def _scene_info(seed: int, terrain: str, width: int, height: int, gsd: float, cell: float, center, epsg: int,
                bounds, setup: _Setup, world, view_info: list, realism: Realism) -> dict:
    """The content of ``scene.json`` (no timings: the files stay byte-identical)."""
    cams = setup.cams
    nadir = int(np.argmin([abs(v["zenith_deg"]) for v in view_info]))
    positions = [cam.satellite_position((height - 1) / 2) for cam in cams]
    b_over_h = {f"{i}-{j}": round(float(np.linalg.norm(positions[i] - positions[j]) / cams[0].altitude), 6)
                for i in range(len(cams)) for j in range(i + 1, len(cams))}
    info = {
        "generator": "tcsatmvs.engine.synthetic", "version": GENERATOR_VERSION,
        "seed": int(seed), "terrain": terrain, "size": [width, height], "views": len(cams),
        "gsd_m": gsd, "world_cell_m": cell, "center_lonlat": [float(center[0]), float(center[1])],
        "crs": f"EPSG:{epsg}", "world_bounds": [float(b) for b in bounds],
        "terrain_relief_m": round(setup.relief, 4),
        "height_range_m": [round(world.height_range[0], 4), round(world.height_range[1], 4)],
        "sun": {"azimuth_deg": round(setup.sun_az, 6), "elevation_deg": round(setup.sun_el, 6)},
        "orbit_altitude_m": cams[0].altitude, "nadir_view": nadir,
        "base_to_height": b_over_h, "view": view_info,
        "classes": {str(k): v for k, v in CLASS_NAMES.items()},
        "nodata": NODATA,
        "mask_codes": {str(MASK_NONE): "no ground truth (occluded in every other view, or no hit)",
                       str(MASK_STEEP): "ground truth on a steep or vertical surface (|grad z| > 3)",
                       str(MASK_SMOOTH): "ground truth on a smooth surface"},
        "files": {"dsm": "dsm.tif", "classes": "classes.tif", "coverage": "coverage.tif",
                  "preview": "preview.png"},
    }
    if not realism.is_ideal:  # an ideal scene's file stays as version 2 wrote it
        info["realism"] = realism.as_dict()
    return info


def _generate(tmp: str, seed: int, width: int, height: int, terrain: str, views: int, gsd: float, center,
              roll: float, progress: Progress, timings: dict, realism: Realism) -> dict:
    """Generate the scene's files into ``tmp``; returns the scene.json content."""
    t0 = time.perf_counter()
    rng = np.random.default_rng([int(seed), 20241])
    setup = _setup(rng, width, height, terrain, views, gsd, center, roll)
    epsg = utm_epsg(*center)
    to_utm = Transformer.from_crs("EPSG:4326", f"EPSG:{epsg}", always_xy=True)
    cell = gsd / 2.0
    bounds = _world_bounds(setup, to_utm, width, height, cell)
    progress(0.02, "world")
    world = make_world(rng, terrain, bounds, cell, epsg, setup.base, setup.relief,
                       progress=progress.sub(0.02, 0.22))
    progress.check("scene generation canceled")
    timings["world"] = time.perf_counter() - t0

    t1 = time.perf_counter()
    progress(0.22, "sun and shadows")
    albedo = world.albedo if realism.view_dependent else None  # each view shades its own
    if realism.view_dependent:  # only the slope here: every view's radiance comes in _render_views
        rad, slope = None, lambert(world.dsm, cell, sun_vector(setup.sun_az, setup.sun_el))[1]
    else:
        rad, slope = sun_radiance(world.albedo, world.dsm, cell, setup.sun_az, setup.sun_el)
        ndimage.gaussian_filter(rad, 0.5, output=rad)  # pixel integration at the world-grid scale
        if realism.detector_mtf:
            rad = detector_prefilter(rad, gsd / cell, realism.native_gsd_ratio)
    world.albedo = None  # not needed past this point otherwise: keep memory bounded
    caster = RayCaster(world, rad, slope)
    del rad, slope
    timings["shading"] = time.perf_counter() - t1
    progress.check("scene generation canceled")

    t2 = time.perf_counter()
    renders, rpcs, delivered, fits, lattices, planted = _render_views(
        caster, world, setup.cams, width, height, progress.sub(0.25, 0.75), setup, seed, realism, albedo, gsd)
    del albedo
    timings["render"] = time.perf_counter() - t2
    caster.radiance = caster.slope = None

    t3 = time.perf_counter()
    progress(0.78, "visibility")
    to_geo = Transformer.from_crs(f"EPSG:{epsg}", "EPSG:4326", always_xy=True)
    visibility = [_visibility(i, renders, rpcs, lattices, caster, world, to_geo, gsd)
                  for i in range(len(setup.cams))]
    timings["visibility"] = time.perf_counter() - t3
    progress.check("scene generation canceled")

    progress(0.85, "writing")
    t4 = time.perf_counter()
    view_info = [_write_view(tmp, i, cam, r, out_rpc, vis, fit, seed, setup, width, height, realism, rpc, extra)
                 for i, (cam, r, out_rpc, vis, fit, rpc, extra)
                 in enumerate(zip(setup.cams, renders, delivered, visibility, fits, rpcs, planted))]
    write_geotiff(os.path.join(tmp, "dsm.tif"), world.dsm, geotransform=world.geotransform(),
                  epsg=epsg, nodata=NODATA, overviews=True)
    write_geotiff(os.path.join(tmp, "coverage.tif"), _coverage(world, rpcs, to_geo, width, height),
                  geotransform=world.geotransform(), epsg=epsg, nodata=255)
    write_geotiff(os.path.join(tmp, "classes.tif"), world.classes, geotransform=world.geotransform(),
                  epsg=epsg, nodata=0)
    info = _scene_info(seed, terrain, width, height, gsd, cell, center, epsg, bounds, setup, world, view_info,
                       realism)
    with open(os.path.join(tmp, "scene.json"), "w", encoding="utf-8") as f:
        json.dump(info, f, indent=2, sort_keys=True)
    write_preview(os.path.join(tmp, "preview.png"), [os.path.join(tmp, v["file"]) for v in view_info],
                  world.dsm, cell)
    timings["write"] = time.perf_counter() - t4
    progress(1.0, "done")
    return info


def _border(width: int, height: int, n: int = 32) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n)
    c = np.concatenate([t * width, np.full(n, width), (1 - t) * width, np.zeros(n)]) - 0.5
    r = np.concatenate([np.zeros(n), t * height, np.full(n, height), (1 - t) * height]) - 0.5
    return np.stack([c, r])


def _coverage(world, rpcs, to_geo, width, height, chunk: int = 1 << 21) -> np.ndarray:
    """Number of views whose image contains each world cell's surface point (uint8).

    Cells covered by every view are the area a multi-view DSM can be judged on (the
    equivalent of a real reference DSM clipped to the views' overlap).
    """
    rows, cols = world.shape
    out = np.zeros(rows * cols, dtype=np.uint8)
    dsm = world.dsm.reshape(-1)
    for s0 in range(0, out.size, chunk):
        idx = np.arange(s0, min(out.size, s0 + chunk))
        r, c = np.divmod(idx, cols)
        lon, lat = to_geo.transform(world.x0 + (c + 0.5) * world.cell, world.y0 - (r + 0.5) * world.cell)
        h = dsm[idx].astype(np.float64)
        for rpc in rpcs:
            col, row = rpc.project(np.asarray(lon), np.asarray(lat), h)
            out[idx] += ((col >= -0.5) & (col <= width - 0.5) & (row >= -0.5) & (row <= height - 0.5)
                         ).astype(np.uint8)
    return out.reshape(rows, cols)


def _visibility(i, renders, rpcs, lattices, caster, world, to_geo, gsd,
                chunk: int = 1 << 21) -> np.ndarray:
    """Number of other views that see the surface point of each pixel of view ``i`` (uint8).

    The point is projected into view j through j's RPC.  j sees it when the
    point that j's rays hit there (bilinear between j's pixels) lies within
    ``VISIBILITY_TOLERANCE`` · GSD of it in 3-D; where that quick test fails
    (occlusion, or interpolation across an occlusion edge), a ray is cast from
    the point towards j's sensor: j sees it when the surface does not block it.
    Pixels are processed in chunks (bounded memory).
    """
    r = renders[i]
    count = np.zeros(r.height.shape, dtype=np.uint8)
    flat_count = count.reshape(-1)
    heights = r.height.reshape(-1)
    limit2 = (VISIBILITY_TOLERANCE * gsd) ** 2
    for s0 in range(0, heights.size, chunk):
        idx = s0 + np.flatnonzero(np.isfinite(heights[s0:s0 + chunk]))
        gr = r.grid_row.reshape(-1)[idx].astype(np.float64)
        gc = r.grid_col.reshape(-1)[idx].astype(np.float64)
        h = heights[idx].astype(np.float64)
        lon, lat = to_geo.transform(world.x0 + (gc + 0.5) * world.cell,
                                    world.y0 - (gr + 0.5) * world.cell)
        lon, lat = np.asarray(lon), np.asarray(lat)
        seen_by = np.zeros(idx.size, dtype=np.uint8)
        for j, other in enumerate(renders):
            if j == i:
                continue
            col, row = rpcs[j].project(lon, lat, h)
            rows_j, cols_j = other.height.shape
            inside = (col >= -0.5) & (col <= cols_j - 0.5) & (row >= -0.5) & (row <= rows_j - 0.5)
            coords = [row, col]
            hj = ndimage.map_coordinates(other.height, coords, order=1, mode="nearest", cval=np.nan)
            rj = ndimage.map_coordinates(other.grid_row, coords, order=1, mode="nearest")
            cj = ndimage.map_coordinates(other.grid_col, coords, order=1, mode="nearest")
            seen = ((rj - gr) ** 2 + (cj - gc) ** 2) * world.cell**2 + (hj - h) ** 2 < limit2
            doubt = np.flatnonzero(inside & ~seen)
            if doubt.size:
                d = caster.directions(lattices[j], row[doubt], col[doubt])
                start = np.stack([gr[doubt], gc[doubt]])
                seen[doubt] = ~caster.occluded(start, h[doubt], d)
            seen_by += (inside & seen).astype(np.uint8)
        flat_count[idx] = seen_by
    return count
