"""The open pipelines we measure against, each in its own venv, and how their DSMs are compared.

- CARS 1.3.0 (CNES, Apache-2.0): ``.cars-venv`` (``make .cars-venv/.installed``, ``pip install
  cars``).
- s2p 1.0b25 (CMLA / Centre Borelli, AGPL-3.0): ``.s2p-venv`` (``make .s2p-venv/.installed``: its
  C and C++ matchers compile against Debian's libtiff, libpng, libjpeg, fftw3 and GDAL headers;
  pyproj is held below 3.7 because s2p still calls ``pyproj.transform``). Its code is run, never
  imported into ours.

Both run in a child process under ``/usr/bin/time -v`` (wall time and the peak memory of the
whole process tree). :func:`three_cornered_hat` turns the pairwise NMADs of three DSMs of the same
views into each one's own noise.
"""
from __future__ import annotations

import functools
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CARS = ROOT / ".cars-venv" / "bin" / "cars"
S2P = ROOT / ".s2p-venv" / "bin" / "s2p"


@functools.cache
def _engine() -> None:
    """Import the checkout as ``tcsatmvs`` (once: the helpers below call it on every use)."""
    sys.path.insert(0, str(ROOT / "scripts"))
    from _package import import_package

    import_package()


def timed(cmd: list[str], env=None, cwd=None) -> tuple[float, float, str]:
    """Run ``cmd`` under /usr/bin/time -v: (wall seconds, peak RSS GiB, output tail)."""
    proc = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True, env=env, cwd=cwd)
    err = proc.stderr
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", err)
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", err)
    seconds = float("nan")
    if wall:
        h, m, s = wall.groups()
        seconds = (int(h) if h else 0) * 3600 + int(m) * 60 + float(s)
    peak = int(rss.group(1)) / 1024**2 if rss else float("nan")
    if proc.returncode != 0:
        raise RuntimeError(f"{cmd[0]} failed ({proc.returncode}):\n{proc.stdout[-2000:]}\n{err[-3000:]}")
    return seconds, peak, proc.stdout[-500:]


def flat_dem(path: str, views: list[str], height: float) -> None:
    """A flat EPSG:4326 DEM covering the views at ``height`` (metres) for CARS' initial elevation."""
    from osgeo import gdal, osr

    _engine()
    from tcsatmvs.engine.rpc import RPCModel

    rings = [RPCModel.from_file(v).footprint(height) for v in views]
    lon = np.concatenate([r[:, 0] for r in rings])
    lat = np.concatenate([r[:, 1] for r in rings])
    pad = 0.02
    x0, x1, y0, y1 = lon.min() - pad, lon.max() + pad, lat.min() - pad, lat.max() + pad
    n = 64
    ds = gdal.GetDriverByName("GTiff").Create(path, n, n, 1, gdal.GDT_Float32)
    ds.SetGeoTransform((x0, (x1 - x0) / n, 0, y1, 0, -(y1 - y0) / n))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    ds.SetProjection(srs.ExportToWkt())
    ds.GetRasterBand(1).Fill(height)
    ds = None


def run_cars(views: list[str], out_dir: str, resolution: float, epsg: int, height: float) -> tuple[float, float, str]:
    """CARS on ``views`` (the first the reference, paired with every other), a flat initial
    elevation at ``height`` m, ellipsoidal heights, ``resolution`` m cells in EPSG ``epsg``,
    2 workers: (wall s, peak GiB, path of its dsm.tif)."""
    dem = os.path.join(out_dir, "flat_dem.tif")
    flat_dem(dem, views, height)
    names = [f"v{i}" for i in range(len(views))]
    config = {
        "input": {
            "sensors": {n: {"image": v} for n, v in zip(names, views)},
            "pairing": [[names[0], n] for n in names[1:]],
            "initial_elevation": {"dem": dem},
        },
        "orchestrator": {"mode": "multiprocessing", "nb_workers": 2},
        "output": {"directory": os.path.join(out_dir, "cars"), "resolution": resolution, "epsg": epsg,
                   "geoid": False},
    }
    cfg = os.path.join(out_dir, "cars.json")
    Path(cfg).write_text(json.dumps(config, indent=2))
    wall, peak, _ = timed([str(CARS), cfg])
    found = sorted(Path(out_dir, "cars").rglob("dsm.tif"))
    if not found:
        raise RuntimeError(f"CARS wrote no dsm.tif under {out_dir}/cars")
    return wall, peak, str(found[0])


def run_s2p(views: list[str], out_dir: str, resolution: float, epsg: int) -> tuple[float, float, str]:
    """s2p on ``views`` (the first the reference, paired with every other; its pairs' heights
    fused by its ``average_if_close``), the whole images, its defaults otherwise (MGM, SIFT
    pointing correction, its disparity range from SIFT matches widened by the RPCs' altitudes),
    ``resolution`` m cells in EPSG ``epsg``, 2 processes: (wall s, peak GiB, dsm.tif)."""
    out = os.path.join(out_dir, "s2p")
    config = {"out_dir": out, "temporary_dir": os.path.join(out_dir, "s2p_tmp"),
              "images": [{"img": v} for v in views], "full_img": True, "dsm_resolution": resolution,
              "out_crs": f"epsg:{epsg}", "max_processes": 2}
    cfg = os.path.join(out_dir, "s2p.json")
    Path(cfg).write_text(json.dumps(config, indent=2))
    env = dict(os.environ, OMP_NUM_THREADS="1")
    wall, peak, _ = timed([str(S2P), cfg], env=env, cwd=out_dir)
    dsm = os.path.join(out, "dsm.tif")
    if not os.path.exists(dsm):
        raise RuntimeError(f"s2p wrote no dsm.tif in {out}")
    return wall, peak, dsm


def run_peer(name: str, views: list[str], out_dir: str, resolution: float, epsg: int,
             heights: tuple[float, float]) -> tuple[float, float, str]:
    """``run_cars`` (flat initial elevation at the middle of ``heights``, metres) or ``run_s2p``
    (its own range) by name."""
    os.makedirs(out_dir, exist_ok=True)
    if name == "cars":
        return run_cars(views, out_dir, resolution, epsg, 0.5 * (heights[0] + heights[1]))
    if name == "s2p":
        return run_s2p(views, out_dir, resolution, epsg)
    raise ValueError(f"unknown peer {name!r}: cars or s2p")


def peer_ready(name: str) -> bool:
    return (CARS if name == "cars" else S2P).exists()


def oriented_views(views: list[str], folder: str) -> list[str]:
    """The views oriented by our Adjust RPCs (shift, the first view held fixed): the VRTs, in order."""
    _engine()
    from tcsatmvs.engine.orientation.files import adjust_rpc_files

    summary = adjust_rpc_files(views, folder, reference=views[0])
    return [os.path.join(folder, v["vrt"]) for v in summary["views"]]


def on_grid_of(dsm: str, peer: str) -> tuple[np.ndarray, np.ndarray]:
    """(``dsm`` read onto ``peer``'s grid by nearest cell, ``peer``) as arrays, NaN = nodata."""
    _engine()
    from tcsatmvs.engine.accuracy.grids import open_raster, read_on_grid

    p = open_raster(peer)
    return read_on_grid(open_raster(dsm), p.grid, "near"), read_on_grid(p, p.grid)


def difference(a: str, b: str) -> tuple[float, float, int]:
    """(median, NMAD, cells) of DSM ``a`` − DSM ``b`` where both are valid, on ``b``'s grid."""
    mine, theirs = on_grid_of(a, b)
    ok = np.isfinite(mine - theirs)
    if not ok.any():
        return math.nan, math.nan, 0
    return float(np.median((mine - theirs)[ok])), nmad(mine, theirs, ok), int(ok.sum())


def on_one_grid(dsms: dict[str, str], grid_of: str) -> dict[str, np.ndarray]:
    """Each DSM of ``dsms`` (name → path) read onto ``grid_of``'s grid by nearest cell (NaN = nodata)."""
    return {k: on_grid_of(p, grid_of)[0] for k, p in dsms.items()}


def nmad(a: np.ndarray, b: np.ndarray, ok: np.ndarray) -> float:
    """NMAD (1.4826 × median |d − median d|, metres) of d = a − b over the cells ``ok``."""
    d = (a - b)[ok]
    d = d[np.isfinite(d)]
    if not d.size:
        return math.nan
    return float(1.4826 * np.median(np.abs(d - np.median(d))))


def three_cornered_hat(n_ab: float, n_ac: float, n_bc: float) -> float:
    """Own noise of DSM a from the pairwise NMADs of three DSMs with independent errors:
    σ_a = √((N²_ab + N²_ac − N²_bc) / 2) (NaN where the estimate of σ²_a is negative)."""
    v = 0.5 * (n_ab ** 2 + n_ac ** 2 - n_bc ** 2)
    return math.sqrt(v) if v >= 0 else math.nan


def noise_table(ours: dict[str, str], peers: dict[str, str], grid_of: str) -> dict:
    """Pairwise NMADs and three-cornered-hat noise of each of ``ours`` (method → DSM) with the two
    ``peers`` (name → DSM), over the cells where every DSM has a height, on ``grid_of``'s grid;
    with the share of the peers' common cells each of ours covers."""
    grids = on_one_grid({**ours, **peers}, grid_of)
    ok = np.logical_and.reduce([np.isfinite(v) for v in grids.values()])
    both = np.logical_and.reduce([np.isfinite(grids[k]) for k in peers])
    pa, pb = peers
    n_peers = nmad(grids[pa], grids[pb], ok)
    out = {"cells": int(ok.sum()), f"nmad_{pa}_{pb}": n_peers, "methods": {}}
    for m in ours:
        na, nb = nmad(grids[m], grids[pa], ok), nmad(grids[m], grids[pb], ok)
        out["methods"][m] = {f"nmad_{pa}": na, f"nmad_{pb}": nb, "sigma": three_cornered_hat(na, nb, n_peers),
                             f"sigma_{pa}": three_cornered_hat(na, n_peers, nb),
                             f"sigma_{pb}": three_cornered_hat(nb, n_peers, na),
                             "covers_peers": float(np.isfinite(grids[m][both]).mean()) if both.any() else float("nan")}
    return out


def coarse_dem(dsm: str, out: str, cell_deg: float = 1.0 / 3600) -> str:
    """A stand-in for Copernicus GLO-30 made from a peer's DSM ``dsm`` (ellipsoidal heights): the
    mean over cells of ``cell_deg`` degrees (1″, GLO-30's grid), in EPSG:4326, as EGM96 geoid
    heights without a vertical CRS (how GLO-30 and SRTM files come; the pipeline reads them as
    EGM96), ten cells wider than the peer's DSM on every side and its holes filled by GDAL's
    inverse-distance fill (GLO-30 has none). Where no DEM can be downloaded, this is the coarse
    DEM of ``bench_peer.py --initial-dem peer``."""
    _engine()
    from osgeo import gdal
    from pyproj import Transformer

    from tcsatmvs.engine.geoid import undulation
    from tcsatmvs.engine.geotiff import write_geotiff

    src = gdal.Open(dsm)
    g = src.GetGeoTransform()
    xs = [g[0], g[0] + src.RasterXSize * g[1]]
    ys = [g[3], g[3] + src.RasterYSize * g[5]]
    lon, lat = Transformer.from_crs(src.GetProjection(), "EPSG:4326", always_xy=True).transform(
        [xs[0], xs[1], xs[0], xs[1]], [ys[0], ys[0], ys[1], ys[1]])
    pad = 10 * cell_deg
    bounds = (min(lon) - pad, min(lat) - pad, max(lon) + pad, max(lat) + pad)
    ds = gdal.Warp("", dsm, format="MEM", dstSRS="EPSG:4326", xRes=cell_deg, yRes=cell_deg, outputBounds=bounds,
                   resampleAlg="average", dstNodata=-9999)
    gdal.FillNodata(ds.GetRasterBand(1), None, maxSearchDist=1000, smoothingIterations=0)
    a = ds.GetRasterBand(1).ReadAsArray().astype(np.float64)
    gt = ds.GetGeoTransform()
    rows, cols = a.shape
    lon, lat = np.meshgrid(gt[0] + (np.arange(cols) + 0.5) * gt[1], gt[3] + (np.arange(rows) + 0.5) * gt[5])
    a = np.where(a == -9999, a, a - undulation(lon, lat, "egm96"))
    write_geotiff(out, a.astype(np.float32), gt, nodata=-9999, wkt=ds.GetProjection())
    return out
