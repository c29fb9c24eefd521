"""Make a synthetic WHU-TLC-format training set: one command, any size.

Example: ``python scripts/make_training_set.py --out data/synthetic --seeds 1000-1299 --split train``
(300 realistic scenes of 1536 x 1152 px, cycling hills / mountains / urban / mixed, 12 crops each;
``--realism ideal`` for the scenes the shipped weights were trained on).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _package import import_package  # noqa: E402


def parse_seeds(text: str) -> list[int]:
    seeds = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            seeds += list(range(int(a), int(b) + 1))
        elif part:
            seeds.append(int(part))
    return seeds


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="dataset root (ROOT/{split}/image/{v}/...)")
    ap.add_argument("--seeds", required=True, help="e.g. 1-100 or 1,5,9")
    ap.add_argument("--split", default="train")
    ap.add_argument("--size", default="1536x1152", help="scene size WIDTHxHEIGHT in pixels")
    ap.add_argument("--terrains", default="hills,mountains,urban,mixed")
    ap.add_argument("--gsd", type=float, default=2.1,
                    help="ground sampling distance of the views in metres (default 2.1, ZY-3-like)")
    ap.add_argument("--realism", default="real", choices=("ideal", "real"),
                    help="the scenes: real (default: pointing errors, reflectance, detector, jitter, JPEG 2000; "
                    "the crops carry the true cameras' RPCs) or ideal (the shipped weights' training scenes)")
    ap.add_argument("--multi-date", action="store_true", help="with --realism real: views on different dates")
    ap.add_argument("--keep-scenes", action="store_true", help="keep the full scenes in ROOT/scenes")
    args = ap.parse_args()
    import_package()
    from tcsatmvs.engine.datasets.training_set import make_training_set
    from tcsatmvs.engine.errors import SceneError

    w, h = (int(v) for v in args.size.lower().split("x"))
    created = not os.path.exists(args.out)
    os.makedirs(args.out, exist_ok=True)
    t = time.perf_counter()
    try:  # make_scene checks terrain, size and GSD (0.1-50 m) before it writes anything
        names = make_training_set(args.out, parse_seeds(args.seeds), split=args.split,
                                  terrains=args.terrains.split(","), size=(w, h), gsd=args.gsd,
                                  keep_scenes=args.keep_scenes,
                                  realism={"multi_date": True} if args.multi_date else args.realism,
                                  progress=lambda f, m: print(f"[{100 * f:5.1f}%] {m}", flush=True))
    except SceneError as e:
        if created:  # a rejected call leaves no empty folder behind (the checks run before any write)
            try:
                os.rmdir(args.out)
            except OSError:
                pass
        ap.error(str(e))
    print(f"{len(names)} crops in {args.out}/{args.split} ({time.perf_counter() - t:.0f} s)")


if __name__ == "__main__":
    main()
