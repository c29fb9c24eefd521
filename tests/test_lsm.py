"""GCCC's window means and its least-squares stage along the rays (engine/matching/box.py, lsm.py)."""
import json

import numpy as np
import pytest
import torch
import torch.nn.functional as F
from osgeo import gdal

from tcsatmvs.engine.matching import GCCCParams, gccc_height_map
from tcsatmvs.engine.matching.box import box_mean
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.synthetic import make_scene


def test_the_window_means_are_avg_pools():
    """Shifted sums give avg_pool2d's means (count_include_pad=False) to rounding, at the borders
    too, for odd windows from 1 to 15 px and shapes smaller than the window."""
    g = torch.Generator().manual_seed(5)
    for window in (1, 3, 5, 9, 15):
        for shape in ((3, 37, 53), (2, 6, 4)):
            x = torch.randn(*shape, generator=g) * 3 + 1
            want = F.avg_pool2d(x[:, None], window, 1, window // 2, count_include_pad=False)[:, 0]
            assert torch.allclose(box_mean(x, window), want, atol=5e-6), (window, shape)


@pytest.fixture(scope="module")
def realistic(tmp_path_factory):
    """A 256² realistic 0.5 m 'mixed' scene: the nadir view first, the true RPCs, its true heights."""
    d = tmp_path_factory.mktemp("lsm") / "scene"
    meta = make_scene(str(d), seed=6303, size=(256, 256), terrain="mixed", gsd=0.5, realism="real")
    k = meta["nadir_view"]
    order = [k] + [i for i in range(len(meta["view"])) if i != k]
    imgs = [gdal.Open(str(d / meta["view"][i]["file"])).ReadAsArray().astype(np.float32) for i in order]
    rpcs = [RPCModel.from_gdal_metadata(meta["view"][i]["true_rpc"]) for i in order]
    truth = gdal.Open(str(d / f"height_{k}.tif")).ReadAsArray().astype(np.float32)
    seen = gdal.Open(str(d / f"visibility_{k}.tif")).ReadAsArray() >= 2
    return imgs, rpcs, truth, seen, tuple(json.loads((d / "scene.json").read_text())["height_range_m"])


def test_the_least_squares_step_brings_the_heights_closer_to_the_truth(realistic):
    """One Gauss–Newton step along the rays after the sweep: the heights' NMAD against the truth
    falls (by 5 % or more on this scene: 0.261 → 0.244 m when written), the pixels with a height
    do not become fewer, and 0 steps change nothing. With the 9-px window it was measured with
    (docs/mpgc.md); on GCCC's own 5-px window a step does not pay (0.238 → 0.248 m here)."""
    imgs, rpcs, truth, seen, heights = realistic
    torch.set_num_threads(1)

    def nmad(h):
        e = (h - truth)[np.isfinite(h) & seen]
        return float(1.4826 * np.median(np.abs(e - np.median(e)))), float(np.isfinite(h).mean())

    plain = gccc_height_map(imgs[0], rpcs[0], imgs[1:], rpcs[1:], heights, GCCCParams(window=9))[0]
    off = gccc_height_map(imgs[0], rpcs[0], imgs[1:], rpcs[1:], heights, GCCCParams(window=9, lsm_iterations=0))[0]
    stepped = gccc_height_map(imgs[0], rpcs[0], imgs[1:], rpcs[1:], heights,
                              GCCCParams(window=9, lsm_iterations=1))[0]
    assert np.array_equal(plain, off, equal_nan=True)
    (n0, v0), (n1, v1) = nmad(plain), nmad(stepped)
    assert n1 < 0.95 * n0 and v1 >= v0 - 1e-3, (n0, n1, v0, v1)
