"""Train TC-SatMVS on a WHU-TLC-format folder (the paper's recipe; CPU-sized options).

GPU (the paper's set-up): ``python scripts/train_model.py --data data/synthetic --out runs/gpu``
2-core CPU (the shipped weights' command is in models/README.md):
``python scripts/train_model.py --data data/synthetic --out runs/cpu --crop 128x256 --iterations 200
--val-samples 4`` and then ``--export models/tcsatmvs_synthetic.pt`` copies the best weights.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _package import import_package  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="WHU-TLC-format root with train/ and test/")
    ap.add_argument("--out", required=True, help="run folder (logs, checkpoints, weights)")
    ap.add_argument("--epochs", type=int, default=25)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--iterations", type=int, help="samples per epoch (default: the whole split)")
    ap.add_argument("--crop", help="random reference window ROWSxCOLS (default: whole 384x768 sample)")
    ap.add_argument("--val-samples", type=int, help="validation samples per epoch (default: all)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--device", default="auto", choices=("auto", "cpu", "cuda"))
    ap.add_argument("--no-augment", action="store_true")
    ap.add_argument("--fresh", action="store_true", help="ignore an existing checkpoint")
    ap.add_argument("--init", help="start from these weights (fine-tuning; ignored when resuming)")
    ap.add_argument("--export", help="copy the best weights here when training ends")
    ap.add_argument("--real", action="append", default=[], metavar="IMG,IMG[,IMG…]",
                    help="unlabelled real views of one scene (GeoTIFFs with RPCs) for self-supervised "
                         "fine-tuning; repeat for more scenes, each with its --real-heights")
    ap.add_argument("--real-heights", action="append", default=[], metavar="MIN,MAX",
                    help="height range (m, ellipsoidal) of the matching --real scene")
    ap.add_argument("--selfsup-weight", type=float, default=5.0,
                    help="weight of the photometric loss of the real scenes (default 5)")
    ap.add_argument("--proposal", choices=("gccc",), help="train stage 2 alone to refine these proposals "
                    "(gccc: GCCC's heights of each sample; the features and stage 1 frozen)")
    ap.add_argument("--gru-width", default="8,8", metavar="S1,S2",
                    help="the regularizers' GRU width at their finest scale, stage 1 and 2 (default 8,8, the "
                    "shipped model's 369,614 parameters; 12,12 gives 603,310, nearest the paper's 624,546)")
    args = ap.parse_args()
    try:
        gru = tuple(int(v) for v in args.gru_width.split(","))
        if len(gru) != 2 or min(gru) < 2 or any(g % 2 for g in gru):
            raise ValueError
    except ValueError:  # even: the decoder's grouped convolutions split the channels in two
        ap.error(f"--gru-width {args.gru_width!r}: two even widths of at least 2, S1,S2, expected")
    if len(args.real) != len(args.real_heights):
        ap.error(f"{len(args.real)} --real scenes but {len(args.real_heights)} --real-heights: one range per scene")
    scenes = []
    for paths, rng in zip(args.real, args.real_heights):
        try:
            lo, hi = (float(v) for v in rng.split(","))
        except ValueError:
            ap.error(f"--real-heights {rng!r}: MIN,MAX in metres expected")
        scenes.append((tuple(p for p in paths.split(",") if p), (lo, hi)))
    import_package()
    from tcsatmvs.engine.network.train import TrainConfig, train

    crop = tuple(int(v) for v in args.crop.lower().split("x")) if args.crop else None
    cfg = TrainConfig(data_root=args.data, out_dir=args.out, epochs=args.epochs, lr=args.lr,
                      iterations=args.iterations, crop_hw=crop, val_samples=args.val_samples,
                      seed=args.seed, device=args.device, augment=not args.no_augment,
                      resume=not args.fresh, init_weights=args.init, real_scenes=tuple(scenes),
                      selfsup_weight=args.selfsup_weight, reg_base=gru, proposal=args.proposal)
    proposer = None
    if args.proposal:
        from tcsatmvs.engine.device import resolve_device
        from tcsatmvs.engine.pipeline.proposals import gccc_proposer

        proposer = gccc_proposer(device=resolve_device(args.device))
    from tcsatmvs.engine.network import TCSatMVS

    print("parameters: " + ", ".join(f"{k} {v:,}" for k, v in TCSatMVS(planes=cfg.planes, reg_base=cfg.reg_base)
                                                    .parameter_counts().items())
          + " (paper: 624,546)", flush=True)
    t = time.perf_counter()
    last = [0.0]

    def progress(f: float, msg: str) -> None:
        if time.perf_counter() - last[0] > 20:
            last[0] = time.perf_counter()
            print(f"[{100 * f:5.1f}% {time.perf_counter() - t:6.0f} s] {msg}", flush=True)
    s = train(cfg, progress, proposer=proposer)
    for row in s["log"]:
        print(json.dumps(row))
    print(f"{s['epochs_done']} epochs, {s['iterations_per_second']:.2f} it/s on {s['device']} this run, "
          f"{time.perf_counter() - t:.0f} s; best validation score {s['best_score']:.3f}")
    if args.export:
        shutil.copyfile(s["files"]["best"], args.export)
        card = os.path.splitext(args.export)[0] + ".json"
        best = min(s["log"], key=lambda r: r.get("val_mae", r["train_loss"]))
        import torch

        info = {"weights": os.path.basename(args.export), "command": " ".join(sys.argv),
                "device": s["device"], "torch": torch.__version__, "epochs": s["epochs_done"],
                "seconds": round(sum(r["seconds"] for r in s["log"])),
                "iterations": sum(r["iterations"] for r in s["log"]),
                "best_epoch": best["epoch"], "validation": {k[4:]: v for k, v in best.items()
                                                             if k.startswith("val_")},
                "data": args.data, "recommended_default": False}
        if os.path.exists(card):  # keep what the benchmarks wrote (recommended_default, figures)
            old = json.loads(open(card).read())
            info = {**info, **{k: v for k, v in old.items() if k in ("recommended_default", "default_from_gsd_m",
                                                                    "default_rule", "benchmarks")}}
        with open(card, "w") as f:
            json.dump(info, f, indent=1)
        print(f"best weights copied to {args.export}, card {card}")


if __name__ == "__main__":
    main()
