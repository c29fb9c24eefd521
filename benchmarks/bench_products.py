"""What each standard product costs on the real Pléiades triplet, and a run report to look at.

Run: ``.venv/bin/python benchmarks/bench_products.py --out /tmp/products`` (reads
``../shared/data/pleiades_triplet`` or ``$TCSATMVS_SHARED_DATA``). One GCCC estimate of the
height maps (heights 50–330 m), then the fusion at 0.5 m timed alone with each product: the DSM
only, a LAS, a LAZ, the quality layers, EGM96 heights, and all of them; the points and the point
clouds' sizes printed. Last, a whole *Reconstruct DSM* run with LAZ, quality layers and EGM96
heights typed and written, whose ``triplet_report.html`` is the one pictured in docs/products.md.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def main() -> None:
    from tcsatmvs.engine.pipeline import (
        FusionSettings,
        MatcherSettings,
        OrientationSettings,
        Outputs,
        RunSettings,
        estimate_height_maps,
        fuse_height_maps,
        reconstruct_dsm,
    )

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="a new folder for everything written")
    ap.add_argument("--data", default=os.environ.get("TCSATMVS_SHARED_DATA", str(ROOT.parent / "shared" / "data")))
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=False)
    views = [str(Path(args.data) / "pleiades_triplet" / f"img_0{i}.tif") for i in (1, 2, 3)]
    t = time.perf_counter()
    s = estimate_height_maps(views, str(out / "maps"), MatcherSettings("gccc"),
                             OrientationSettings(height_range=(50.0, 330.0)))
    print(f"height maps (GCCC): {time.perf_counter() - t:.1f} s", flush=True)
    cases = [("the DSM only", {}, "ellipsoid"), ("+ LAS", {"points": "p.las"}, "ellipsoid"),
             ("+ LAZ", {"points": "p.laz"}, "ellipsoid"), ("+ quality layers", {"quality": "q"}, "ellipsoid"),
             ("in EGM96 heights", {}, "egm96"), ("LAZ, quality layers, EGM96", {"points": "all.laz", "quality": "qa"},
                                                 "egm96")]
    results = {}
    for k, (label, products, datum) in enumerate(cases):
        kw = {name: str(out / path) for name, path in products.items()}
        t = time.perf_counter()
        r = fuse_height_maps(s.height_maps, str(out / f"dsm_{k}.tif"), s.confidences, s.sigmas,
                             FusionSettings(resolution=0.5, vertical_datum=datum), outputs=Outputs(**kw))
        seconds = time.perf_counter() - t
        size = os.path.getsize(kw["points"]) / 1e6 if "points" in kw else None
        results[label] = {"seconds": round(seconds, 2), "points": r.points, "point_cloud_mb": size}
        print(f"{label}: {seconds:.2f} s, {r.points} points" + (f", {size:.1f} MB" if size else ""), flush=True)
    (out / "fusions.json").write_text(json.dumps(results, indent=1))
    t = time.perf_counter()
    command = ("qgis_process run tcsatmvs:reconstructdsm -- INPUTS=img_01.tif INPUTS=img_02.tif INPUTS=img_03.tif "
               "METHOD=0 HEIGHT_MIN=0 HEIGHT_MAX=300 VERTICAL_DATUM=1 RESOLUTION=0.5 OUTPUT=triplet.tif "
               "OUTPUT_POINTS=triplet.laz OUTPUT_QUALITY=q OUTPUT_REPORT=triplet_report.html")
    r = reconstruct_dsm(views, str(out / "triplet.tif"), MatcherSettings("gccc"),
                        FusionSettings(resolution=0.5, vertical_datum="egm96"),
                        OrientationSettings(height_range=(0.0, 300.0), heights_datum="egm96"),
                        RunSettings(command=command),
                        Outputs(points=str(out / "triplet.laz"), quality=str(out / "tq"),
                                report=str(out / "triplet_report.html")))
    print(f"reconstruct: {time.perf_counter() - t:.1f} s, heights searched {r.height_range_m[0]:.1f}–"
          f"{r.height_range_m[1]:.1f} m ellipsoidal, {r.crs_name}; report {out / 'triplet_report.html'}")


if __name__ == "__main__":
    main()
