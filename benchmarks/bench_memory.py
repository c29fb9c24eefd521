"""Peak memory of the fusion against MAX_MEMORY_GB, on views of 10,240² pixels, beside the peer.

Run: ``.venv/bin/python benchmarks/bench_memory.py --factor 10 --max-memory-gb 2``.
A 1024² synthetic tri-view scene's true height maps are resampled ``--factor`` times finer
(nearest) with their RPCs scaled alike (``RPCModel.scale``): a consistent set of 10,240² height
maps, as a large scene's matching would leave them, without the hour its matching would take.
*Fuse height maps* (``fuse_height_maps``) fuses them in a fresh process, once with this checkout
(block by block) and once with the peer, the version whose fusion held whole maps in memory
(``--peer-rev``, 0.7.0 before the streamed fusion), from ``git archive``. Each prints its peak RSS
(``ru_maxrss``) and time; the two DSMs are compared. Target: this checkout's peak ≤ MAX_MEMORY_GB.
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import checkout_revision, import_package  # noqa: E402

import_package()

RUN = textwrap.dedent("""
    import json, resource, runpy, sys, time
    root, maps, out, checkout = sys.argv[1], json.loads(sys.argv[2]), sys.argv[3], sys.argv[6]
    gb, median = float(sys.argv[4]), int(sys.argv[5])
    runpy.run_path(checkout)["register"](root)  # this checkout's helper registers the run's (a peer's) root
    from tcsatmvs.engine.pipeline import FusionSettings, fuse_height_maps
    import inspect
    params = inspect.signature(fuse_height_maps).parameters
    if "run" in params:  # settings objects
        from tcsatmvs.engine.pipeline import RunSettings
        kw = {"run": RunSettings(gb)}
    else:  # an older revision: keyword arguments
        kw = {"max_memory_gb": gb} if "max_memory_gb" in params else {}
    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t = time.perf_counter()
    s = fuse_height_maps(maps, out, fusion=FusionSettings(median_size=median), **kw)
    points = s.points if hasattr(s, "points") else s["points"]
    print(json.dumps({"seconds": time.perf_counter() - t, "points": points,
                      "peak_gib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2,
                      "before_gib": base / 1024**2}))
""")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--factor", type=int, default=10)
    ap.add_argument("--seed", type=int, default=101)
    ap.add_argument("--max-memory-gb", type=float, default=2.0)
    ap.add_argument("--median", type=int, default=5,
                    help="the height maps' median (odd; 5 as at Pléiades' 0.5 m: the resampled maps' own GSD "
                         "would ask for 13 x 13)")
    ap.add_argument("--peer-rev", default="af6c963", help="the commit of the in-memory fusion ('' = none)")
    args = ap.parse_args()

    import numpy as np
    from osgeo import gdal

    from tcsatmvs.engine.rpc import RPCModel
    from tcsatmvs.engine.synthetic import make_scene

    gdal.UseExceptions()
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "scene"
        make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain="mixed")
        meta = json.loads((scene / "scene.json").read_text())
        maps = []
        for v in meta["view"]:
            src = str(scene / v["height_map"])
            dst = str(Path(tmp) / f"big_{Path(v['file']).stem}_height.tif")
            ds = gdal.Open(src)
            gdal.Translate(dst, ds, width=ds.RasterXSize * args.factor, height=ds.RasterYSize * args.factor,
                           resampleAlg="near", creationOptions=["TILED=YES", "COMPRESS=DEFLATE", "BIGTIFF=YES"])
            out = gdal.Open(dst, gdal.GA_Update)
            out.SetMetadata(RPCModel.from_file(str(scene / v["file"])).scale(args.factor).to_gdal_metadata(), "RPC")
            out.GetRasterBand(1).SetNoDataValue(float(meta["nodata"]))
            out = None
            maps.append(dst)
        w = gdal.Open(maps[0]).RasterXSize
        print(f"{len(maps)} height maps of {w}² pixels ({args.size}² scene x {args.factor}), "
              f"MAX_MEMORY_GB {args.max_memory_gb}, median {args.median} x {args.median}", flush=True)
        runs = [("this checkout (block by block)", str(ROOT))]
        if args.peer_rev:
            peer = checkout_revision(args.peer_rev, Path(tmp) / "peer")
            runs.append((f"peer {args.peer_rev} (whole maps in memory)", str(peer)))
        results = []
        for label, root in runs:
            dsm = str(Path(tmp) / f"dsm_{len(results)}.tif")
            proc = subprocess.run([sys.executable, "-c", RUN, root, json.dumps(maps), dsm, str(args.max_memory_gb),
                                   str(args.median), str(ROOT / "checkout.py")], capture_output=True, text=True)
            if proc.returncode != 0:
                print(f"{label}: failed\n{proc.stderr[-2000:]}")
                continue
            r = json.loads(proc.stdout.strip().splitlines()[-1])
            r["dsm"] = gdal.Open(dsm).ReadAsArray()
            results.append((label, r))
            verdict = "within" if r["peak_gib"] <= args.max_memory_gb else "ABOVE"
            print(f"{label}: peak RSS {r['peak_gib']:.2f} GiB ({verdict} {args.max_memory_gb} GB; "
                  f"{r['before_gib']:.2f} GiB before the fusion), {r['seconds']:.0f} s, {r['points']} points",
                  flush=True)
        if len(results) == 2:
            (_, a), (_, b) = results
            print(f"peak ratio {a['peak_gib'] / b['peak_gib']:.2f}, time ratio {a['seconds'] / b['seconds']:.2f}")
            if a["dsm"].shape == b["dsm"].shape:
                va, vb = a["dsm"] > -9999, b["dsm"] > -9999
                both = va & vb
                diff = float(np.abs(a["dsm"] - b["dsm"])[both].max()) if both.any() else 0.0
                print(f"DSMs: {int((va != vb).sum())} cells valid in one only; largest difference {diff:.2e} m")
            else:
                print(f"DSMs of different sizes: {a['dsm'].shape} and {b['dsm'].shape}")


if __name__ == "__main__":
    main()
