"""TC-SatMVS network cost: one 384 x 768 tri-view tile, and training iterations per second.

Run: ``.venv/bin/python benchmarks/bench_network.py`` (targets: a tile, stage 1 + stage 2, one
reference, within 5 s on a 2-core CPU with peak memory under 2 GB; CUDA figures where a GPU is
present).  The tile is a crop of a synthetic scene in the WHU-TLC layout; inference is timed
best of 3 after one warm-up and its memory is the process's peak RSS growth during inference
(measured in a child process so that nothing else counts).  GCCC on the same tile is the peer.
Training: ``--train-iterations N`` iterations at the CPU crop (128 x 256) after 1 warm-up, with
labelled crops only and then with one unlabelled window of the scene's own views added to each
iteration (the self-supervised fine-tuning, ``engine/network/selfsup.py``), with their ratio.
"""
from __future__ import annotations

import argparse
import json
import random
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def _sample(folder: str):
    from tcsatmvs.engine.datasets import WHUTLCDataset, rpc_from_vector

    ds = WHUTLCDataset(folder, "train")
    item = ds[len(ds) // 2]
    return item, [rpc_from_vector(r.numpy()) for r in item["rpcs"]]


def tile_child(folder: str, method: str, device: str, model: str | None) -> None:
    """Runs in a child process: prints one JSON line with best time and peak RSS growth."""
    import torch

    from tcsatmvs.engine.pipeline import make_matcher

    item, rpcs = _sample(folder)
    imgs = [item["images"][v, 0].numpy() for v in range(item["images"].shape[0])]
    lo, hi = item["height_range"].tolist()
    matcher = make_matcher(method, device, model)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    times = []
    for _ in range(4):
        t = time.perf_counter()
        h = matcher(imgs[0], rpcs[0], imgs[1:], rpcs[1:], (lo, hi)).height
        if device.startswith("cuda"):
            torch.cuda.synchronize()
        times.append(time.perf_counter() - t)
    peak = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024 / 1024
    truth = item["height"]["full"].numpy()
    ok = item["mask"]["full"].numpy()
    import numpy as np

    err = np.abs(h - truth)[ok & np.isfinite(h)]
    print(json.dumps({"method": method, "device": device, "best_s": min(times[1:]), "first_s": times[0],
                      "peak_growth_gib": peak, "mae": float(err.mean()) if err.size else None,
                      "valid": float(np.isfinite(h)[ok].mean()),
                      "cuda_peak_gib": (torch.cuda.max_memory_allocated() / 1024**3
                                        if device.startswith("cuda") else None)}))


def train_speed(folder: str, iterations: int, device: str, real=None) -> float:
    """Iterations per second; ``real``: an UnlabelledScene whose window joins every iteration."""
    import torch

    from tcsatmvs.engine.datasets import WHUTLCDataset
    from tcsatmvs.engine.network import TCSatMVS
    from tcsatmvs.engine.network.loss import tcsatmvs_loss
    from tcsatmvs.engine.network.selfsup import selfsup_loss
    from tcsatmvs.engine.network.train import TrainConfig, prepare_sample

    ds = WHUTLCDataset(folder, "train")
    torch.manual_seed(0)
    model = TCSatMVS().to(device)
    opt = torch.optim.RMSprop(model.parameters(), lr=1e-3)
    rng = random.Random(0)
    t = None
    for k in range(iterations + 1):
        if k == 1:
            t = time.perf_counter()
        views, rpcs, hr, height, mask = prepare_sample(ds[k % len(ds)], (128, 256), rng, device)
        loss, _ = tcsatmvs_loss(model(views, rpcs, hr), height, mask)
        opt.zero_grad()
        loss.backward()
        if real is not None:  # as engine/network/train.py does with --real
            rv, rr, rh = real.sample((128, 256), rng, device)
            ss, _ = selfsup_loss(model(rv, rr, rh), rv, rr, rh, TrainConfig.smooth_weight)
            (TrainConfig.selfsup_weight * ss).backward()
        opt.step()
    if device.startswith("cuda"):
        torch.cuda.synchronize()
    return iterations / (time.perf_counter() - t)


#: the regularizers' GRU widths (finest scale, stage 1 and 2) the paper leaves open, and ours
GRU_WIDTHS = ((8, 8), (10, 10), (12, 12), (16, 8), (8, 16), (16, 16))


def print_width_counts() -> None:
    """Parameter counts at other GRU widths: the paper fixes the features' channels {32, 8}, the
    planes {32, 8} and the regularizer's kind (a convolutional GRU encoder–decoder, grouped
    convolutions, PixelShuffle), not its widths or scales (docs/network.md)."""
    from tcsatmvs.engine.network import TCSatMVS

    for widths in GRU_WIDTHS:
        c = TCSatMVS(reg_base=widths).parameter_counts()
        tag = " (shipped)" if widths == (8, 8) else ""
        print(f"  GRU width {widths[0]:2d}/{widths[1]:2d}{tag}: total {c['total']:,} "
              f"({c['total'] / 624546:.2f} × the paper's), regularizers {c['regularizer stage 1']:,} + "
              f"{c['regularizer stage 2']:,}, features {c['features']:,}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", help="weights (default the shipped model; random weights if absent)")
    ap.add_argument("--train-iterations", type=int, default=5)
    ap.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        folder, method, device, model = args.child
        tile_child(folder, method, device, None if model == "-" else model)
        return
    import torch

    from tcsatmvs.engine.datasets import export_whu_tlc
    from tcsatmvs.engine.network import TCSatMVS, save_model
    from tcsatmvs.engine.network.weights import SHIPPED as SHIPPED_WEIGHTS
    from tcsatmvs.engine.synthetic import make_scene

    devices = ["cpu"] + (["cuda"] if torch.cuda.is_available() else [])
    with tempfile.TemporaryDirectory() as tmp:
        make_scene(f"{tmp}/scene", seed=707, size=(800, 420), terrain="mixed")
        export_whu_tlc(f"{tmp}/scene", f"{tmp}/whu", split="train")
        model = args.model or (SHIPPED_WEIGHTS if Path(SHIPPED_WEIGHTS).exists() else None)
        if model is None:
            model = f"{tmp}/random.pt"
            save_model(TCSatMVS(), model)
            print("(no shipped weights: timing random weights)")
        counts = TCSatMVS().parameter_counts()
        size = Path(model).stat().st_size
        print("parameters: " + ", ".join(f"{k} {v:,}" for k, v in counts.items())
              + f" (paper: 624,546); weights file {size / 1e6:.2f} MB ({size / counts['total']:.2f} bytes a "
              "parameter; the paper's Table 3 sizes are 8.1 bytes a parameter, in MiB, for all four networks: "
              "checkpoints holding two float32 values a parameter)")
        print_width_counts()
        for device in devices:
            for method in ("tcsatmvs", "gccc"):
                out = subprocess.run([sys.executable, __file__, "--child", f"{tmp}/whu", method, device,
                                      model], capture_output=True, text=True, check=True).stdout
                r = json.loads(out.strip().splitlines()[-1])
                extra = f", CUDA peak {r['cuda_peak_gib']:.2f} GiB" if r["cuda_peak_gib"] else ""
                print(f"384 x 768 tri-view tile, {method} on {device}: best {r['best_s']:.2f} s "
                      f"(first {r['first_s']:.2f} s), peak RSS growth {r['peak_growth_gib']:.2f} GiB{extra}; "
                      f"tile MAE {r['mae']:.2f} m, valid {100 * r['valid']:.1f}%", flush=True)
            if args.train_iterations:
                ips = train_speed(f"{tmp}/whu", args.train_iterations, device)
                print(f"training on {device}, 128 x 256 crops: {ips:.3f} iterations/s "
                      f"({1 / ips:.2f} s per iteration)", flush=True)
                from tcsatmvs.engine.network.selfsup import UnlabelledScene

                meta = json.loads(Path(f"{tmp}/scene/scene.json").read_text())
                real = UnlabelledScene([f"{tmp}/scene/{v['file']}" for v in meta["view"]],
                                       tuple(meta["height_range_m"]))
                ips2 = train_speed(f"{tmp}/whu", args.train_iterations, device, real)
                print(f"training on {device}, with one unlabelled 128 x 256 window per iteration "
                      f"(self-supervised): {ips2:.3f} iterations/s, {ips2 / ips:.2f} x the labelled-only "
                      f"rate", flush=True)


if __name__ == "__main__":
    main()
