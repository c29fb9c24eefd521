"""SHA-256 of every output of a fixed set of pipeline runs on a generated scene, to check that a
redesign leaves them byte for byte the same (docs/pipeline-design.md).

Runs (a 256 x 256 'mixed' synthetic scene, seed 41, 2.1 m GSD, three views):
  gccc        reconstruct_dsm with GCCC, tie-point orientation, LAS, height maps, maps on the map
  network     reconstruct_dsm with the shipped network (σ rescue), LAS
  halves      estimate_height_maps then fuse_height_maps with GCCC
  pair        reconstruct_dsm of two views, max aggregation, holes filled, no orientation

Usage: .venv/bin/python scripts/output_hashes.py OUT.json [--work DIR]
The JSON summaries are hashed without their timings (the only field that changes between runs).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _package import import_package  # noqa: E402

import_package()


def _digest(path: str) -> str:
    if path.endswith(".json"):
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        doc.pop("timings_s", None)
        data = json.dumps(doc, sort_keys=True).encode()
    else:
        with open(path, "rb") as f:
            data = f.read()
    return hashlib.sha256(data).hexdigest()


def _hash_tree(folder: str) -> dict[str, str]:
    out = {}
    for dirpath, _, files in os.walk(folder):
        for name in sorted(files):
            p = os.path.join(dirpath, name)
            if name.endswith(".aux.xml"):
                continue
            out[os.path.relpath(p, folder)] = _digest(p)
    return dict(sorted(out.items()))


def runs(scene: str, out: str) -> None:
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

    with open(os.path.join(scene, "scene.json"), encoding="utf-8") as f:
        views = [os.path.join(scene, v["file"]) for v in json.load(f)["view"]]
    gccc, net = MatcherSettings("gccc", "cpu"), MatcherSettings("tcsatmvs", "cpu")
    d = os.path.join(out, "gccc")
    reconstruct_dsm(views, os.path.join(d, "dsm.tif"), gccc, run=RunSettings(max_memory_gb=0.05),
                    outputs=Outputs(points=os.path.join(d, "points.las"), height_maps=os.path.join(d, "maps"),
                                    height_maps_ortho=os.path.join(d, "on_map")))
    d = os.path.join(out, "network")
    reconstruct_dsm(views, os.path.join(d, "dsm.tif"), net, outputs=Outputs(points=os.path.join(d, "points.las")))
    d = os.path.join(out, "halves")
    s = estimate_height_maps(views, os.path.join(d, "maps"), gccc, OrientationSettings(height_range=(None, 400.0)))
    fuse_height_maps(s.height_maps, os.path.join(d, "dsm.tif"), s.confidences,
                     fusion=FusionSettings(min_views=2, resolution=6.0))
    d = os.path.join(out, "pair")
    reconstruct_dsm(views[:2], os.path.join(d, "dsm.tif"), gccc,
                    FusionSettings(aggregation="max", fill_holes_cells=3, crs="EPSG:32650"),
                    OrientationSettings(adjust="none", reference=views[0]))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="JSON file of {run/file: sha256}")
    ap.add_argument("--work", help="keep the outputs in this folder (default a temporary one)")
    args = ap.parse_args()
    from tcsatmvs.engine.synthetic import make_scene

    with tempfile.TemporaryDirectory() as tmp:
        work = args.work or tmp
        scene = os.path.join(work, "scene")
        make_scene(scene, seed=41, size=(256, 256), terrain="mixed")
        out = os.path.join(work, "runs")
        runs(scene, out)
        hashes = _hash_tree(out)
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(hashes, f, indent=1)
    print(f"{len(hashes)} files hashed into {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
