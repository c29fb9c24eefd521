"""Where GCCC fattens buildings: its nadir height map against the scene's true one, in image space.

Run: ``.venv/bin/python benchmarks/bench_building_edge.py [--seed 6101] [--sharp] [--window 5]``.
A realistic mixed scene (``realism="real"``, 1024², 0.5 m; ``--sharp``: without the detector's MTF
and with the product's own sampling, so that no blur spreads a roof's edge) is made; GCCC matches
its nadir view against the two side views with the RPCs as delivered (no orientation, no fusion:
only the matcher). Each nadir pixel is labelled building or not by the truth's land cover at the
ground point of its true height; for the rings of pixels 1, 2, … px outside a building it prints
the share of GCCC's heights more than 3 m above the truth, and, for those fattened pixels, each
side view's window NCC at the true height and at GCCC's (the SNCC GCCC maximizes is their mean).

Heights metres, pixels of the nadir view (RPC native convention).
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from _package import import_package  # noqa: E402

import_package()


def building_pixels(scene: Path, meta: dict, view, truth):
    """(rows, cols) bool: the nadir pixels whose true ground point is a building in classes.tif."""
    import numpy as np
    from pyproj import Transformer
    from scipy import ndimage

    from tcsatmvs.engine.accuracy.grids import open_raster
    from tcsatmvs.engine.geotiff import read_window

    path = str(scene / "classes.tif")
    classes, gt = read_window(path, 0, 1 << 30), open_raster(path).grid.geotransform
    code = next(int(k) for k, v in meta["classes"].items() if v == "building")
    rows, cols = np.mgrid[0:truth.shape[0], 0:truth.shape[1]]
    lon, lat = view.rpc.localize(cols.ravel().astype(float), rows.ravel().astype(float),
                                 np.nan_to_num(truth, nan=float(np.nanmedian(truth))).ravel())
    x, y = Transformer.from_crs("EPSG:4326", meta["crs"], always_xy=True).transform(lon, lat)
    cls = ndimage.map_coordinates(np.nan_to_num(classes), [np.floor((y - gt[3]) / gt[5]),
                                                           np.floor((x - gt[0]) / gt[1])], order=0)
    return cls.reshape(truth.shape) == code


def side_ncc(views, ref: int, sides: list, heights, window: int, height_range):
    """Each side view's window NCC with the reference at every plane of ``heights`` (P, rows, cols),
    as GCCC's sweep scores it with that view alone (−1 where the view does not see)."""
    import numpy as np
    import torch

    from tcsatmvs.engine.matching.sweep import sweep
    from tcsatmvs.engine.rpc.warp import QuadraticWarp

    def standard(a):
        return torch.as_tensor(((a - a.mean()) / a.std()).astype(np.float32))

    ref_t = standard(views[ref].read().astype(np.float64))
    h = torch.as_tensor(heights.astype(np.float32))
    return [sweep(ref_t, [standard(views[s].read().astype(np.float64))],
                  [QuadraticWarp(views[ref].rpc, views[s].rpc, tuple(ref_t.shape), height_range[0] - 5,
                                 height_range[1] + 5)], h, window).numpy() for s in sides]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=6101, help="the mixed scene's seed (default 6101, a tuning seed)")
    ap.add_argument("--sharp", action="store_true", help="no detector MTF, the product's own sampling")
    ap.add_argument("--window", type=int, help="GCCC's window (odd pixels; default: from the GSD)")
    args = ap.parse_args()

    import numpy as np
    from scipy import ndimage

    from tcsatmvs.engine.geotiff import read_window
    from tcsatmvs.engine.matching import GCCCParams, gccc_height_map
    from tcsatmvs.engine.matching.gccc import window_for_gsd
    from tcsatmvs.engine.rpc.geodesy import ground_sampling_distance
    from tcsatmvs.engine.synthetic import make_scene
    from tcsatmvs.engine.synthetic.realism import Realism
    from tcsatmvs.engine.views import load_views

    realism = Realism(detector_mtf=False, native_gsd_ratio=1.0) if args.sharp else "real"
    with tempfile.TemporaryDirectory(prefix="tcsatmvs_edge_") as tmp:
        scene = Path(tmp) / "scene"
        make_scene(str(scene), seed=args.seed, size=(1024, 1024), terrain="mixed", gsd=0.5, realism=realism)
        meta = json.loads((scene / "scene.json").read_text())
        views = load_views([str(scene / v["file"]) for v in meta["view"]])
        ref = int(meta["nadir_view"])
        sides = [i for i in range(len(views)) if i != ref]
        truth = read_window(str(scene / meta["view"][ref]["height_map"]), 0, 1 << 30, dtype=np.float64)
        lo, hi = meta["height_range_m"]
        params = GCCCParams(window=args.window) if args.window else GCCCParams()
        height, _ = gccc_height_map(views[ref].read(), views[ref].rpc, [views[i].read() for i in sides],
                                    [views[i].rpc for i in sides], (lo, hi), params)
        building = building_pixels(scene, meta, views[ref], truth)
        rows, cols = truth.shape  # the window GCCC took: from the GSD at the view's centre, as gccc_height_map
        window = args.window or window_for_gsd(ground_sampling_distance(views[ref].rpc, (cols - 1) / 2,
                                                                        (rows - 1) / 2, 0.5 * (lo + hi)))
        fill = np.where(np.isfinite(truth), truth, np.nanmedian(truth))
        scores = side_ncc(views, ref, sides, np.stack([fill, np.where(np.isfinite(height), height, fill)]),
                          window, (lo, hi))
    out = ndimage.distance_transform_edt(~building)
    err = height - truth
    print(f"mixed {args.seed}{' sharp' if args.sharp else ''}: GCCC on the nadir view {ref}, window "
          f"{args.window or 'from the GSD'}; NCC with a {window}-px window")
    for k in (1, 2, 3, 4, 6, 8):
        ring = (out > k - 1) & (out <= k) & np.isfinite(height) & np.isfinite(truth)
        fat = ring & (err > 3)
        line = f"  {k} px out: {ring.sum():6d} px, {100 * fat.sum() / max(ring.sum(), 1):4.1f} % > 3 m high"
        if fat.any():
            views_ncc = " | ".join(f"view {s}: {np.median(sc[0][fat]):.2f} at the truth, "
                                   f"{np.median(sc[1][fat]):.2f} at GCCC's" for s, sc in zip(sides, scores))
            sncc = [np.median(np.mean([sc[p][fat] for sc in scores], 0)) for p in (0, 1)]
            line += f"; their NCC {views_ncc}; SNCC {sncc[0]:.2f} at the truth, {sncc[1]:.2f} at GCCC's"
        print(line)


if __name__ == "__main__":
    main()
