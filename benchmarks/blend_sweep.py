"""The blend weight offline: w · GCCC's DSM + (1 − w) · the refining network's, scored by the hat.

Run after ``bench_real_gsd.py --methods gccc,tcsatmvs+gccc --keep DIR --peer-cache CACHE``::

    .venv/bin/python benchmarks/blend_sweep.py '{"case": [GCCC_DSM, REFINED_DSM, CARS_DSM, S2P_DSM]}'

prints, per case, each weight's own noise (m) and its ratio to GCCC's (w = 1), by the
three-cornered hat with the two peers' DSMs. The mean is taken cell by cell of the two fused DSMs;
the pipeline blends the height maps before fusion (``NetworkSettings.proposal_weight``), and on the
triplet at 0.5 m the two agree to 0.001 m of own noise (0.278 against 0.279 m at w = 0.5).
"""
from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_real_gsd import noise_table  # noqa: E402
from ensemble_sweep import weighted  # noqa: E402

WEIGHTS = (0.0, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)


def blended(gccc: str, refined: str, w: float, out: str) -> str:
    """``out``: w · ``gccc`` + (1 − w) · ``refined`` (DSM paths) on ``gccc``'s grid, NaN = none."""
    return weighted({"g": gccc, "r": refined}, {"g": w, "r": 1 - w}, out)


def sweep(gccc: str, refined: str, peers: dict, folder: str, weights=WEIGHTS) -> dict:
    """weight → (own noise m, ratio to GCCC's) over the cells every DSM of the case covers."""
    dsms = {f"w{w:.1f}": blended(gccc, refined, w, f"{folder}/w{w:.1f}.tif") for w in weights}
    table = noise_table(dsms, peers, peers["cars"])
    base = table["methods"]["w1.0"]["sigma"]
    return {m: (round(h["sigma"], 4), round(h["sigma"] / base, 3)) for m, h in table["methods"].items()}


def main() -> None:
    cases = json.loads(sys.argv[1])
    for name, (gccc, refined, cars, s2p) in cases.items():
        with tempfile.TemporaryDirectory() as tmp:
            print(name, sweep(gccc, refined, {"cars": cars, "s2p": s2p}, tmp), flush=True)


if __name__ == "__main__":
    main()
