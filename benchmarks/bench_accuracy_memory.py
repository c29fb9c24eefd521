"""Peak memory and time of the DSM accuracy report in strips, against the peer that held the grids whole.

Run: ``.venv/bin/python benchmarks/bench_accuracy_memory.py --size 8000 --max-memory-gb 0.5``.
A synthetic landscape of ``--size``² cells at 2 m and a shifted, noisy, holed copy (a building
raised) are written first (not timed); ``evaluate_dsm`` with co-registration and the JSON and
difference outputs then run in fresh processes, once with this checkout (strips within
``--max-memory-gb``) and once with the peer (``--peer-rev``, the version before the strips, whose
evaluation read both grids whole), from ``git archive``. Each prints its peak RSS (``ru_maxrss``)
and seconds; the figures of the two are compared key by key (largest relative difference).
"""
from __future__ import annotations

import argparse
import json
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
    import json, resource, runpy, sys, time, inspect
    root, dsm, ref, out, gb, checkout = sys.argv[1:7]
    runpy.run_path(checkout)["register"](root)
    from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm, write_report
    kw = {"max_memory_gb": float(gb)} if "max_memory_gb" in EvaluationSettings.__dataclass_fields__ else {}
    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t = time.perf_counter()
    ev = evaluate_dsm(dsm, ref, EvaluationSettings(coregister=True, **kw))
    write_report(ev, json_path=out + ".json", difference_path=out + "_diff.tif")
    print(json.dumps({"seconds": time.perf_counter() - t, "summary": ev.summary,
                      "peak_gib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2,
                      "before_gib": base / 1024**2}))
""")


def surface(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return 200.0 + 30.0 * np.sin(x / 180.0) * np.cos(y / 140.0) + 12.0 * np.cos((x + y) / 75.0) + 0.002 * x


def _write(path: str, size: int, cell: float, fn) -> None:
    """A float32 GeoTIFF of ``fn(x, y)`` written in strips (the inputs need not fit in memory)."""
    from tcsatmvs.engine.geotiff import geotiff_writer

    with geotiff_writer(path, size, size, nodata=-9999.0, geotransform=(500000.0, cell, 0, 3380000.0, 0, -cell),
                        wkt="EPSG:32650") as write:
        for r0 in range(0, size, 512):
            r1 = min(size, r0 + 512)
            x, y = np.meshgrid(500000.0 + (np.arange(size) + 0.5) * cell, 3380000.0 - (np.arange(r0, r1) + 0.5) * cell)
            write(fn(x, y, r0).astype(np.float32), r0, 0)


def _flatten(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        elif isinstance(v, list):
            for i, x in enumerate(v):
                if isinstance(x, dict):
                    out.update(_flatten(x, f"{prefix}{k}[{i}]."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[prefix + k] = float(v)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=8000)
    ap.add_argument("--max-memory-gb", type=float, default=0.5)
    ap.add_argument("--peer-rev", default="d6a7317", help="the commit of the whole-grid evaluation ('' = none)")
    args = ap.parse_args()
    cell = 2.0
    with tempfile.TemporaryDirectory() as tmp:
        ref, dsm = str(Path(tmp) / "ref.tif"), str(Path(tmp) / "dsm.tif")
        _write(ref, args.size, cell, lambda x, y, r0: surface(x, y))

        def shifted(x, y, r0):
            rng = np.random.default_rng(r0)
            z = surface(x - 1.3, y + 0.7) + 0.4 + rng.normal(0, 0.5, x.shape)
            z[rng.random(x.shape) < 0.05] = np.nan
            return z

        _write(dsm, args.size, cell, shifted)
        print(f"{args.size}² cells ({args.size ** 2 * 4 / 1024**3:.2f} GiB a float32 grid), "
              f"MAX_MEMORY_GB {args.max_memory_gb}", flush=True)
        runs = [("this checkout (strips)", str(ROOT))]
        if args.peer_rev:
            peer = checkout_revision(args.peer_rev, Path(tmp) / "peer")
            runs.append((f"peer {args.peer_rev} (whole grids)", str(peer)))
        results = []
        for label, root in runs:
            out = str(Path(tmp) / f"eval_{len(results)}")
            proc = subprocess.run([sys.executable, "-c", RUN, root, dsm, ref, out, str(args.max_memory_gb),
                                   str(ROOT / "checkout.py")], capture_output=True, text=True)
            if proc.returncode != 0:
                print(f"{label}: failed\n{proc.stderr[-2000:]}")
                continue
            r = json.loads(proc.stdout.strip().splitlines()[-1])
            results.append((label, r))
            s = r["summary"]
            print(f"{label}: peak RSS {r['peak_gib']:.2f} GiB ({r['before_gib']:.2f} before), {r['seconds']:.0f} s; "
                  f"MAE {s['mae']:.4f} m, NMAD {s['nmad']:.4f} m, "
                  f"co-registered NMAD {s['coregistered']['nmad']:.4f} m, "
                  f"shift {s['shift']['dx']:.3f} / {s['shift']['dy']:.3f} / {s['shift']['dz']:.3f} m", flush=True)
        if len(results) == 2:
            (_, a), (_, b) = results
            fa, fb = _flatten(a["summary"]), _flatten(b["summary"])
            keys = [k for k in fa if k in fb and not k.startswith("provenance")]
            worst = max(keys, key=lambda k: abs(fa[k] - fb[k]))
            big = [k for k in keys if abs(fb[k]) > 0.01]
            rel = max(abs(fa[k] - fb[k]) / abs(fb[k]) for k in big)
            print(f"peak ratio {a['peak_gib'] / b['peak_gib']:.2f}, time ratio {a['seconds'] / b['seconds']:.2f}; "
                  f"{len(keys)} figures compared: largest difference {abs(fa[worst] - fb[worst]):.1e} ({worst}: "
                  f"{fa[worst]!r} against {fb[worst]!r}), largest relative one {rel:.1e} among those above 0.01")


if __name__ == "__main__":
    main()
