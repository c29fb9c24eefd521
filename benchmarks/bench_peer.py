"""The peer, side by side: CARS (CNES) and our GCCC pipeline on the same views.

Run: ``make bench-peer`` (it makes ``.cars-venv`` with ``pip install cars``, never touching the
plugin's venv).  On a synthetic scene both DSMs are scored against the ground truth (where all
views see the ground, the truth aggregated by maximum onto each DSM's grid, as for our
benchmark); on the real Pléiades triplet the two DSMs are compared with each other.  Wall time
and peak memory (of the whole process tree, from ``/usr/bin/time``) are printed for both.

CARS is configured as its 1.3 documentation and our earlier runs say: multiprocessing with 2
workers, the reference paired with every other view, a flat initial elevation at the scene's
mean height (CARS starts from sea level otherwise), ellipsoidal heights (``geoid: false``), the
same resolution and EPSG as ours, and no region of interest (with a resolution, 1.3.0 crashes).
"""
from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CARS = ROOT / ".cars-venv" / "bin" / "cars"


def timed(cmd: list[str], env=None) -> tuple[float, float, str]:
    """Run ``cmd`` under /usr/bin/time -v: (wall seconds, peak RSS GiB, output tail)."""
    proc = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True, env=env)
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

    sys.path.insert(0, str(ROOT / "scripts"))
    from _package import import_package

    import_package()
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


def run_ours(views: list[str], out: str, resolution: float) -> tuple[float, float]:
    code = ("import sys; sys.path.insert(0, %r); from _package import import_package; import_package(); "
            "from tcsatmvs.engine.pipeline import reconstruct_dsm; "
            "reconstruct_dsm(%r, %r, resolution=%r)") % (str(ROOT / "scripts"), views, out, resolution)
    wall, peak, _ = timed([str(ROOT / ".venv" / "bin" / "python"), "-c", code])
    return wall, peak


def score(dsm: str, truth: str, coverage: str, n_views: int) -> dict:
    sys.path.insert(0, str(ROOT / "scripts"))
    from _package import import_package

    import_package()
    from tcsatmvs.engine.accuracy import evaluate_dsm

    return evaluate_dsm(dsm, truth, coregister=False, reference_resampling="max", region=coverage,
                        region_min=n_views).summary


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--skip-real", action="store_true")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "scripts"))
    from _package import import_package

    import_package()
    from tcsatmvs.engine.synthetic import make_scene

    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "scene"
        make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain="mixed")
        meta = json.loads((scene / "scene.json").read_text())
        views = [str(scene / v["file"]) for v in meta["view"]]
        nadir = meta["nadir_view"]
        views = [views[nadir]] + [v for i, v in enumerate(views) if i != nadir]
        epsg = int(meta["crs"].split(":")[1])
        res = 2.5 * meta["gsd_m"]
        mean_h = float(np.mean(meta["height_range_m"]))
        ours = os.path.join(tmp, "ours.tif")
        t_ours, m_ours = run_ours(views, ours, res)
        t_cars, m_cars, cars_dsm = run_cars(views, tmp, res, epsg, mean_h)
        print(f"synthetic {args.size}² 'mixed' seed {args.seed}, {res:.2f} m cells, scored against the truth:")
        for name, path, t, m in (("ours (GCCC)", ours, t_ours, m_ours), ("CARS 1.3", cars_dsm, t_cars, m_cars)):
            s = score(path, str(scene / "dsm.tif"), str(scene / "coverage.tif"), len(views))
            print(f"  {name:12s} {t:7.1f} s {m:5.2f} GiB  MAE {s['mae']:.2f} m, RMSE {s['rmse']:.2f} m, "
                  f"< 2.5 m {100 * s['within_2_5m']:.1f}%, completeness {100 * s['completeness']:.1f}%")
    triplet = sorted((ROOT.parent / "shared" / "data" / "pleiades_triplet").glob("img_*.tif"))
    if args.skip_real or len(triplet) != 3:
        return
    with tempfile.TemporaryDirectory() as tmp:
        views = [str(triplet[1]), str(triplet[0]), str(triplet[2])]  # img_02 is the reference
        ours = os.path.join(tmp, "ours.tif")
        t_ours, m_ours = run_ours(views, ours, 0.5)
        summary = json.loads(Path(ours).with_suffix(".json").read_text())
        epsg = int(summary["crs"].split(":")[1])
        t_cars, m_cars, cars_dsm = run_cars(views, tmp, 0.5, epsg, 200.0)
        from tcsatmvs.engine.accuracy import evaluate_dsm

        s = evaluate_dsm(ours, cars_dsm, coregister=True).summary
        print("Pléiades triplet, 0.5 m cells, our DSM against CARS':")
        print(f"  ours {t_ours:.1f} s {m_ours:.2f} GiB; CARS {t_cars:.1f} s {m_cars:.2f} GiB; "
              f"median difference {s['median']:+.2f} m, NMAD {s['nmad']:.2f} m, "
              f"cells valid in both {s['valid_cells']}, co-registered shift "
              f"({s['shift']['dx']:.2f}, {s['shift']['dy']:.2f}, {s['shift']['dz']:.2f}) m")


if __name__ == "__main__":
    main()
