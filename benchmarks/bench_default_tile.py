"""The default matcher's tile: the plain network's first stage shared with the refining run, or apart.

Run: ``.venv/bin/python benchmarks/bench_default_tile.py [--gsd 2.1] [--repeats 3]``. A 384 x 768
tile of a synthetic tri-view scene (``--gsd`` metres) through the matcher the card picks from
0.75 m (GCCC proposes, the network refines, the plain network adds the third estimate): once with
the plain network taking the refining run's features and stage 1 (this checkout), once computing
its own (as 0.11 did), best of ``--repeats`` after a warm-up, in this one process; the heights
of the two compared bit for bit, and the seconds of GCCC's proposal and of one network run beside.
Then four such tiles, GCCC's and the default's: one after the other on the process's torch
threads, two at once on one thread each (``tiled_matching.match_tiles``, as the pipeline runs
them), and one after the other on one thread, the heights compared; and GCCC with its semi-global
aggregation's directions batched or one by one.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def best(fn, repeats: int) -> tuple[float, object]:
    out = fn()  # warm-up
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def main() -> None:
    import numpy as np
    import torch

    from tcsatmvs.engine.network.inference import network_height_map
    from tcsatmvs.engine.network.settings import NetworkSettings
    from tcsatmvs.engine.pipeline.matchers import MatcherSpec, RefiningMatcher
    from tcsatmvs.engine.pipeline.proposals import gccc_proposal
    from tcsatmvs.engine.synthetic import make_scene
    from tcsatmvs.engine.views import load_views

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gsd", type=float, default=2.1)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        make_scene(tmp, seed=5, size=(384, 768), terrain="mixed", gsd=args.gsd)
        meta = json.loads((Path(tmp) / "scene.json").read_text())
        views = load_views([str(Path(tmp) / v["file"]) for v in meta["view"]])
        k = meta["nadir_view"]
        ref, srcs = views[k], [v for i, v in enumerate(views) if i != k]
        imgs = (ref.read(), ref.rpc, [s.read() for s in srcs], [s.rpc for s in srcs], tuple(meta["height_range_m"]))
        m = RefiningMatcher(MatcherSpec("tcsatmvs+gccc", "cpu", network=NetworkSettings(
            proposal="gccc", proposal_weight=0.5, network_weight=0.25, network_from_gsd_m=0.0)))
        print(f"tile 384 x 768 at {args.gsd} m GSD, torch threads {torch.get_num_threads()}, "
              f"first stage shared: {m._plain_shares_first_stage()}", flush=True)
        t_shared, shared = best(lambda: m(*imgs), args.repeats)
        m._plain_shares = False
        t_apart, apart = best(lambda: m(*imgs), args.repeats)
        t_gccc, _ = best(lambda: gccc_proposal(*imgs), args.repeats)
        t_net, _ = best(lambda: network_height_map(m.model, *imgs), args.repeats)
        same = np.array_equal(shared.height, apart.height, equal_nan=True)
        print(f"shared {t_shared:.2f} s, apart {t_apart:.2f} s: {t_shared / t_apart:.2f} x; heights identical: {same}")
        print(f"beside: GCCC's proposal {t_gccc:.2f} s, one network run over the whole range {t_net:.2f} s")
        # GCCC's semi-global aggregation: the directions batched (this checkout) or one by one
        import tcsatmvs.engine.matching.sgm as sgm_module

        batched = sgm_module.sgm
        t_batched, h_batched = best(lambda: gccc_proposal(*imgs), args.repeats)
        sgm_module.sgm = sgm_module.sgm_by_direction
        try:
            t_single, h_single = best(lambda: gccc_proposal(*imgs), args.repeats)
        finally:
            sgm_module.sgm = batched
        print(f"GCCC with the SGM directions batched {t_batched:.2f} s, one by one {t_single:.2f} s "
              f"({t_batched / t_single:.2f} x); identical: {np.array_equal(h_batched, h_single, equal_nan=True)}")
        # four tiles one after the other on every core's torch threads, then two at once on one each
        from tcsatmvs.engine.pipeline.matchers import make_matcher
        from tcsatmvs.engine.progress import Progress

        class Task:  # match_tiles runs match_tile(task, matcher): here the same tile four times
            pass

        import tcsatmvs.engine.pipeline.tiled_matching as tm

        for name, matcher in (("GCCC", make_matcher("gccc", "cpu")), ("default", m)):
            m._plain_shares = True
            threads = torch.get_num_threads()
            t = time.perf_counter()
            seq = [matcher(*imgs) for _ in range(4)]
            t_seq = time.perf_counter() - t
            saved = tm.match_tile
            tm.match_tile = lambda task, mt: mt(*imgs)
            try:
                t = time.perf_counter()
                side = [a for _, a in tm.match_tiles([Task() for _ in range(4)], matcher, 2, Progress())]
                t_side = time.perf_counter() - t
                t = time.perf_counter()
                one = [a for _, a in tm.match_tiles([Task() for _ in range(4)], matcher, 1, Progress())]
                t_one = time.perf_counter() - t
            finally:
                tm.match_tile = saved
            same = all(np.array_equal(a.height, b.height, equal_nan=True) for a, b in zip(side, one))
            print(f"{name}, 4 tiles: one after the other on {threads} threads {t_seq:.1f} s, two at once on one "
                  f"thread each {t_side:.1f} s ({t_side / t_seq:.2f} x), one after the other on one thread "
                  f"{t_one:.1f} s; side by side = one by one: {same}; "
                  f"{'' if np.array_equal(seq[0].height, side[0].height, equal_nan=True) else 'not '}"
                  f"the same as on {threads} threads")


if __name__ == "__main__":
    main()
