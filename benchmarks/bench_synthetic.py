"""Scene generator speed and memory: wall time and peak RSS of make_scene.

Run: ``.venv/bin/python benchmarks/bench_synthetic.py --size 1024`` (target: a 1024 x 1024
tri-view scene in under a minute on a 2-core machine) and ``--size 5120`` (WHU-TLC scene
size; target: within 8 GB).  Each size runs in a fresh process so peak memory is its own.
"""
from __future__ import annotations

import argparse
import resource
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--terrain", default="mixed")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--gsd", type=float, default=2.1)
    ap.add_argument("--realism", default="ideal", help="ideal (default) or real")
    ap.add_argument("--multi-date", action="store_true", help="with --realism real: views on different dates")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "scripts"))
    from _package import import_package

    import_package()
    from tcsatmvs.engine.synthetic import make_scene

    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        info = make_scene(f"{tmp}/scene", seed=args.seed, size=(args.size, args.size),
                          terrain=args.terrain, gsd=args.gsd,
                          realism={"multi_date": True} if args.multi_date else args.realism)
        wall = time.perf_counter() - t
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 / 1024
    stages = ", ".join(f"{k} {v:.1f} s" for k, v in info["timings_s"].items())
    print(f"{args.size} x {args.size} tri-view '{args.terrain}' seed {args.seed}, {args.realism}"
          f"{' multi-date' if args.multi_date else ''}: {wall:.1f} s, "
          f"peak RSS {peak:.2f} GiB ({stages})")
    print(f"  valid ground truth per view: {[v['valid_ground_truth'] for v in info['view']]}")
    print(f"  RPC fit max residual per view (px): {[v['rpc_fit_px']['max'] for v in info['view']]}")


if __name__ == "__main__":
    main()
