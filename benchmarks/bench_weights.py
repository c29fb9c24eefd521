"""Score TC-SatMVS weights files against each other on tiles of one synthetic scene.

Run: ``.venv/bin/python benchmarks/bench_weights.py --scene-dir /tmp/s1910 --seed 1910
models/tcsatmvs_synthetic.pt runs/cpu7/last.pt`` (the scene is generated in ``--scene-dir`` first
when it holds none). Each view in turn is the reference: one tile (default 384 × 768 px) at the
centre of its image, the other views whole as sources, the heights searched over the views' common
RPC height range, the stage-2 range sampled as the pipeline does. Figures are the height-map
metrics (MAE, < 2.5 m, < 7.5 m) against the scene's true height maps, on the pixels its mask
marks valid; the ratio is against the first weights.
This is how the shipped epoch was chosen (models/README.md): on a scene no training or
benchmark figure uses, because the validation mean of training follows the mountain crops.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def _read(path: Path) -> np.ndarray:
    from osgeo import gdal
    ds = gdal.Open(str(path))
    if ds is None:
        raise SystemExit(f"{path}: not readable by GDAL")
    return ds.ReadAsArray().astype(np.float32)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("weights", nargs="+", help="weights files (.pt) to compare; the first is the peer")
    ap.add_argument("--scene-dir", required=True, help="synthetic scene folder (generated there if empty)")
    ap.add_argument("--seed", type=int, default=1910, help="seed of the scene when it is generated")
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--terrain", default="mixed")
    ap.add_argument("--gsd", type=float, default=None,
                    help="ground sampling distance of a generated scene in metres (default 2.1); with an "
                         "existing scene it must match the scene's")
    ap.add_argument("--tile", default="384x768", help="ROWSxCOLS of the reference tile")
    ap.add_argument("--threads", type=int, help="torch CPU threads (default torch's)")
    ap.add_argument("--stage2-planes", type=int, help="stage-2 planes at inference (default the "
                    "pipeline's, NetworkSettings.stage2_planes)")
    ap.add_argument("--local-expectation", default="pipeline", help="stage-2 height from the planes "
                    "within this many of the most probable one; 'none' = Eq. (7) over all (default the "
                    "pipeline's, NetworkSettings.local_expectation)")
    args = ap.parse_args()
    import torch

    from tcsatmvs.engine.accuracy.metrics import heightmap_metrics
    from tcsatmvs.engine.network import load_model
    from tcsatmvs.engine.network.inference import network_height_map
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.synthetic import make_scene
    from tcsatmvs.engine.views import height_range, load_views

    if args.threads:
        torch.set_num_threads(args.threads)
    scene = Path(args.scene_dir)
    if not (scene / "scene.json").exists():
        make_scene(str(scene), seed=args.seed, size=(args.size, args.size), terrain=args.terrain,
                   gsd=2.1 if args.gsd is None else args.gsd)
    meta = json.loads((scene / "scene.json").read_text())
    if args.gsd is not None and abs(meta["gsd_m"] - args.gsd) > 1e-9:
        ap.error(f"--gsd {args.gsd:g}: the existing scene {scene} is at {meta['gsd_m']:g} m")
    views = load_views([str(scene / v["file"]) for v in meta["view"]])
    imgs = [v.read() for v in views]
    lo, hi = height_range(views)
    rows, cols = (int(v) for v in args.tile.lower().split("x"))
    planes = args.stage2_planes or NetworkSettings.stage2_planes
    if args.local_expectation in ("pipeline", "none"):
        local = NetworkSettings.local_expectation if args.local_expectation == "pipeline" else None
    elif args.local_expectation.isdigit():
        local = int(args.local_expectation)
    else:
        ap.error(f"--local-expectation: a number of planes ≥ 0, 'none' or 'pipeline', got {args.local_expectation!r}")
    # one centred tile per reference view, and its truth on the valid pixels: the same for every weights file
    tiles = []
    for ref, v in enumerate(meta["view"]):
        th, tw = min(rows, views[ref].height), min(cols, views[ref].width)
        r0, c0 = (views[ref].height - th) // 2, (views[ref].width - tw) // 2
        gt = _read(scene / v["height_map"])[r0:r0 + th, c0:c0 + tw]
        valid = (_read(scene / v["mask"])[r0:r0 + th, c0:c0 + tw] > 0) & (gt > meta["nodata"])
        tiles.append((ref, r0, c0, th, tw, valid, gt[valid]))
    truth = np.concatenate([t[-1] for t in tiles])
    first = None
    print(f"scene {scene} (seed {meta['seed']}, {meta['terrain']}, {meta['gsd_m']:g} m GSD), {len(views)} views, "
          f"tile {rows} x {cols}, heights {lo:.1f}-{hi:.1f} m, {planes} stage-2 planes, "
          f"local expectation {local}")
    for path in args.weights:
        model, _ = load_model(path, "cpu")
        est = []
        t = time.perf_counter()
        for ref, r0, c0, th, tw, valid, _ in tiles:
            others = [i for i in range(len(views)) if i != ref]
            h, _ = network_height_map(model, imgs[ref][r0:r0 + th, c0:c0 + tw], views[ref].rpc.crop(c0, r0, tw, th),
                                      [imgs[i] for i in others], [views[i].rpc for i in others], (lo, hi),
                                      stage2_planes=planes, local_expectation=local)
            est.append(h[valid])
        m = heightmap_metrics(np.concatenate(est), truth)
        first = first or m
        print(f"  {path}: MAE {m['mae']:.3f} m, < 2.5 m {100 * m['within_2_5m']:.1f}%, < 7.5 m "
              f"{100 * m['within_7_5m']:.1f}%, MAE ratio to the first {m['mae'] / first['mae']:.3f}, "
              f"{time.perf_counter() - t:.1f} s", flush=True)

if __name__ == "__main__":
    main()
