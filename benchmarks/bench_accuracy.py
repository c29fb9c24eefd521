"""Accuracy assessment speed and memory: a 5000 x 5000 cell comparison with co-registration.

Run: ``.venv/bin/python benchmarks/bench_accuracy.py`` (target: under 15 s and 2 GB on a
2-core machine).  The inputs (a synthetic landscape and a shifted, noisy copy with holes)
are written first and not timed; the timed part is ``evaluate_dsm`` plus the HTML and JSON report.
"""
from __future__ import annotations

import argparse
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()
from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm, write_report  # noqa: E402
from tcsatmvs.engine.geotiff import write_geotiff  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=5000)
    args = ap.parse_args()
    n = args.size
    cell = 2.0
    x = np.arange(n, dtype=np.float32) * cell
    y = -np.arange(n, dtype=np.float32)[:, None] * cell
    ref = (200 + 30 * np.sin(x / 180.0) * np.cos(y / 140.0) + 12 * np.cos((x + y) / 75.0)).astype(np.float32)
    rng = np.random.default_rng(0)
    dsm = (200 + 30 * np.sin((x - 3.0) / 180.0) * np.cos((y + 2.0) / 140.0)
           + 12 * np.cos((x - 3.0 + y + 2.0) / 75.0) + 1.5).astype(np.float32)
    dsm += rng.standard_normal(dsm.shape, dtype=np.float32) * np.float32(0.5)
    dsm[rng.random(dsm.shape, dtype=np.float32) < 0.1] = -9999.0
    gt = (500000.0, cell, 0, 3380000.0, 0, -cell)
    with tempfile.TemporaryDirectory() as tmp:
        write_geotiff(f"{tmp}/ref.tif", ref, geotransform=gt, epsg=32650, nodata=-9999.0)
        write_geotiff(f"{tmp}/dsm.tif", dsm, geotransform=gt, epsg=32650, nodata=-9999.0)
        del ref, dsm
        base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        t = time.perf_counter()
        ev = evaluate_dsm(f"{tmp}/dsm.tif", f"{tmp}/ref.tif", EvaluationSettings(coregister=True))
        t_eval = time.perf_counter() - t
        write_report(ev, f"{tmp}/r.html", f"{tmp}/r.json")
        wall = time.perf_counter() - t
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 / 1024
    s = ev.summary
    print(f"{n} x {n} cells: evaluate {t_eval:.1f} s, with report {wall:.1f} s, peak RSS {peak:.2f} GiB "
          f"(before the timed part {base / 1024 / 1024:.2f} GiB)")
    print(f"  raw RMSE {s['rmse']:.3f} m, co-registered RMSE {s['coregistered']['rmse']:.3f} m, "
          f"shift {s['shift']['dx']:.3f}, {s['shift']['dy']:.3f}, {s['shift']['dz']:.3f} m "
          "(planted: DSM moved +3 m east, −2 m north, +1.5 m: expect −3, +2, −1.5)")


if __name__ == "__main__":
    main()
