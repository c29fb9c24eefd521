"""The CUDA checks and timings, for the day a GPU is lent (``benchmarks/gpu_check.sh`` runs both steps).

``--prepare FOLDER`` (here, with GDAL): a 384 x 768 tri-view tile of a synthetic scene at 0.5 m
(the images, their RPCs as GDAL metadata, the height range and the true heights) into
``FOLDER/tile.npz``, so that the device machine, which has PyTorch but neither GDAL nor pyproj,
needs only numpy and torch. ``--run FOLDER`` (there): on CPU and on CUDA,

- the RPC engine: 1e6 points localized and projected back on torch tensors, CUDA against CPU;
- GCCC, the network alone and the default matcher (GCCC proposes, the network refines, the plain
  network's third estimate) on the tile: seconds (best of 3 after a warm-up), the tile's MAE
  against the truth, and CUDA's heights against CPU's (median and 99th percentile |Δ|);

printed and written to ``FOLDER/gpu_check.json``.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def register() -> None:
    import runpy

    runpy.run_path(str(ROOT / "checkout.py"))["register"]()


def prepare(folder: Path) -> None:
    import tempfile

    import numpy as np

    from tcsatmvs.engine.synthetic import make_scene
    from tcsatmvs.engine.views import load_views

    folder.mkdir(parents=True, exist_ok=True)
    tmp = tempfile.TemporaryDirectory()
    scene = Path(tmp.name)
    make_scene(str(scene), seed=5, size=(384, 768), terrain="mixed", gsd=0.5)
    meta = json.loads((scene / "scene.json").read_text())
    views = load_views([str(scene / v["file"]) for v in meta["view"]])
    k = meta["nadir_view"]
    order = [k] + [i for i in range(len(views)) if i != k]
    from osgeo import gdal

    truth = gdal.Open(str(scene / meta["view"][k]["height_map"])).ReadAsArray().astype(np.float32)
    truth[truth == meta["nodata"]] = np.nan
    np.savez_compressed(folder / "tile.npz", images=np.stack([views[i].read() for i in order]), truth=truth,
                        heights=np.array(meta["height_range_m"], np.float64),
                        rpcs=np.array([json.dumps(views[i].rpc.to_gdal_metadata()) for i in order]))
    tmp.cleanup()
    print(f"{folder / 'tile.npz'}: {len(order)} views of {views[k].width} x {views[k].height}")


def best(fn, repeats: int = 3):
    import torch

    out = fn()
    times = []
    for _ in range(repeats):
        if torch.cuda.is_available():
            torch.cuda.synchronize()
        t = time.perf_counter()
        out = fn()
        if torch.cuda.is_available():
            torch.cuda.synchronize()
        times.append(time.perf_counter() - t)
    return min(times), out


def run(folder: Path) -> None:
    import numpy as np
    import torch

    from tcsatmvs.engine.matching import GCCCParams, gccc_height_map
    from tcsatmvs.engine.network.inference import network_height_map
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.network.weights import SHIPPED, load_model
    from tcsatmvs.engine.pipeline.matchers import MatcherSpec, RefiningMatcher
    from tcsatmvs.engine.rpc import RPCModel

    data = np.load(folder / "tile.npz")
    rpcs = [RPCModel.from_gdal_metadata(json.loads(str(r))) for r in data["rpcs"]]
    imgs = [a.astype(np.float32) for a in data["images"]]
    heights = tuple(float(h) for h in data["heights"])
    truth = data["truth"]
    devices = ["cpu"] + (["cuda"] if torch.cuda.is_available() else [])
    report = {"torch": torch.__version__, "cuda": torch.cuda.get_device_name(0) if len(devices) > 1 else None,
              "cpu_threads": torch.get_num_threads()}
    print(f"torch {report['torch']}, CUDA device: {report['cuda'] or 'none'}", flush=True)

    rng = np.random.default_rng(0)
    rpc = rpcs[0]
    c = rng.uniform(0, imgs[0].shape[1], 1_000_000)
    r = rng.uniform(0, imgs[0].shape[0], 1_000_000)
    h = rng.uniform(*heights, 1_000_000)
    rpc_out = {}
    for dev in devices:
        args = [torch.as_tensor(a, dtype=torch.float64, device=dev) for a in (c, r, h)]
        t_loc, (lon, lat) = best(lambda: rpc.localize(*args))
        t_proj, (cc, rr) = best(lambda: rpc.project(lon, lat, args[2]))
        err = float(torch.max(torch.hypot(cc - args[0], rr - args[1])))
        rpc_out[dev] = {"localize_s": round(t_loc, 4), "project_s": round(t_proj, 4), "round_trip_max_px": err}
        print(f"RPC on {dev}: 1e6 points localized in {t_loc:.3f} s, projected in {t_proj:.3f} s, round trip "
              f"within {err:.1e} px", flush=True)
    report["rpc"] = rpc_out

    tiles = {}
    for dev in devices:
        model = load_model(SHIPPED, dev)[0]
        default = RefiningMatcher(MatcherSpec("tcsatmvs+gccc", dev, network=NetworkSettings(
            proposal="gccc", proposal_weight=0.5, network_weight=0.25, network_from_gsd_m=0.0)))
        runs = {
            "GCCC": lambda: gccc_height_map(imgs[0], rpcs[0], imgs[1:], rpcs[1:], heights, GCCCParams(), dev)[0],
            "network": lambda: network_height_map(model, imgs[0], rpcs[0], imgs[1:], rpcs[1:], heights, dev)[0],
            "default matcher": lambda: default(imgs[0], rpcs[0], imgs[1:], rpcs[1:], heights).height,
        }
        for name, fn in runs.items():
            t, hm = best(fn)
            ok = np.isfinite(hm) & np.isfinite(truth)
            mae = float(np.mean(np.abs(hm[ok] - truth[ok]))) if ok.any() else None
            tiles.setdefault(name, {})[dev] = {"seconds": round(t, 3), "mae_m": mae, "valid": float(ok.mean())}
            tiles[name].setdefault("_heights", {})[dev] = hm
            print(f"{name} on {dev}: {t:.2f} s, MAE {mae:.3f} m against the truth, {100 * ok.mean():.1f} % valid",
                  flush=True)
    for name, r in tiles.items():
        hs = r.pop("_heights")
        if "cuda" in hs:
            both = np.isfinite(hs["cpu"]) & np.isfinite(hs["cuda"])
            d = np.abs(hs["cpu"] - hs["cuda"])[both]
            r["cuda_vs_cpu"] = {"median_m": float(np.median(d)), "p99_m": float(np.percentile(d, 99))}
            r["speedup"] = r["cpu"]["seconds"] / r["cuda"]["seconds"]
            print(f"{name}: CUDA {r['speedup']:.1f} x CPU's speed; |Δ| median {np.median(d):.4f} m, "
                  f"99th percentile {np.percentile(d, 99):.4f} m", flush=True)
    report["tiles"] = tiles
    (folder / "gpu_check.json").write_text(json.dumps(report, indent=1))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--prepare", type=Path)
    ap.add_argument("--run", type=Path)
    args = ap.parse_args()
    register()
    if args.prepare:
        prepare(args.prepare)
    if args.run:
        run(args.run)
    if not (args.prepare or args.run):
        sys.exit("give --prepare FOLDER (here) and/or --run FOLDER (on the GPU machine)")


if __name__ == "__main__":
    main()
