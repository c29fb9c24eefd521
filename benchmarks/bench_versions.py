"""This checkout's whole run on the real Pléiades triplet against an earlier commit's, in one run.

Run: ``.venv/bin/python benchmarks/bench_versions.py --peer-rev 6e664c6 --methods gccc,auto``
(reads ``../shared/data/pleiades_triplet`` or ``$TCSATMVS_SHARED_DATA``). For each method, the
three views through ``reconstruct_dsm`` with the defaults (orientation on, 0.5 m cells, heights
50–330 m) in a fresh process, once with this checkout and once with ``--peer-rev`` from ``git
archive``, the two alternating; prints each one's seconds (stage timings from its summary), the
ratio, and how far the two DSMs differ (cells valid in one only, median and largest |Δ|).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import checkout_revision, import_package  # noqa: E402

import_package()

RUN = textwrap.dedent("""
    import json, runpy, sys, time
    root, out, method, checkout = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    views = json.loads(sys.argv[5])
    runpy.run_path(checkout)["register"](root)
    from tcsatmvs.engine.pipeline import FusionSettings, MatcherSettings, OrientationSettings, reconstruct_dsm
    t = time.perf_counter()
    s = reconstruct_dsm(views, out, MatcherSettings(method), FusionSettings(resolution=0.5),
                        OrientationSettings(height_range=(50.0, 330.0)))
    print(json.dumps({"seconds": time.perf_counter() - t, "timings": s.timings_s, "method": s.method}))
""")


def main() -> None:
    from osgeo import gdal

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--peer-rev", required=True)
    ap.add_argument("--methods", default="gccc,auto")
    ap.add_argument("--data", default=os.environ.get("TCSATMVS_SHARED_DATA", str(ROOT.parent / "shared" / "data")))
    args = ap.parse_args()
    views = [str(Path(args.data) / "pleiades_triplet" / f"img_0{i}.tif") for i in (1, 2, 3)]
    with tempfile.TemporaryDirectory() as tmp:
        peer = checkout_revision(args.peer_rev, Path(tmp) / "peer")
        for method in args.methods.split(","):
            runs = {}
            for label, root in (("this checkout", str(ROOT)), (f"peer {args.peer_rev}", str(peer))):
                out = str(Path(tmp) / f"{method}_{len(runs)}.tif")
                proc = subprocess.run([sys.executable, "-c", RUN, root, out, method, str(ROOT / "checkout.py"),
                                       json.dumps(views)], capture_output=True, text=True)
                if proc.returncode != 0:
                    print(f"{method}, {label}: failed\n{proc.stderr[-2000:]}")
                    break
                r = json.loads(proc.stdout.strip().splitlines()[-1])
                a = gdal.Open(out).ReadAsArray().astype(np.float64)
                r["dsm"] = np.where(a == -9999, np.nan, a)
                runs[label] = r
                stages = ", ".join(f"{k} {v:.1f}" for k, v in r["timings"].items())
                print(f"{method} ({r['method']}), {label}: {r['seconds']:.1f} s ({stages})", flush=True)
            if len(runs) == 2:
                (_, a), (_, b) = runs.items()
                print(f"{method}: time ratio {a['seconds'] / b['seconds']:.2f}")
                if a["dsm"].shape == b["dsm"].shape:
                    va, vb = np.isfinite(a["dsm"]), np.isfinite(b["dsm"])
                    d = np.abs(a["dsm"] - b["dsm"])[va & vb]
                    print(f"{method}: DSMs: {int((va != vb).sum())} cells valid in one only; |Δ| median "
                          f"{np.median(d):.3f} m, 99th percentile {np.percentile(d, 99):.3f} m, "
                          f"largest {d.max():.2f} m")
                else:
                    print(f"{method}: DSMs of different sizes {a['dsm'].shape}, {b['dsm'].shape}")


if __name__ == "__main__":
    main()
