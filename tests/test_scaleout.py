"""Scale-out and resumed runs: dask.distributed workers give the in-process result; a killed or
canceled run resumes from the tiles it finished; a changed run starts afresh."""
import json
import os

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.pipeline import MatcherSettings, OrientationSettings, RunSettings, reconstruct_dsm
from tcsatmvs.engine.pipeline.cluster import parse_scheduler
from tcsatmvs.engine.progress import Progress
from tcsatmvs.engine.synthetic import make_scene

#: 96 x 192 tiles: three a view, nine tasks for the three views of 192 x 192
SMALL_TILES_GB = 0.25


@pytest.fixture(scope="module")
def views(tmp_path_factory):
    out = tmp_path_factory.mktemp("scaleout") / "scene"
    make_scene(str(out), seed=44, size=(192, 192), terrain="hills")
    meta = json.loads((out / "scene.json").read_text())
    return [str(out / v["file"]) for v in meta["view"]]


def _dsm(path):
    return gdal.Open(str(path)).ReadAsArray()


@pytest.mark.slow
def test_a_local_cluster_of_two_workers_gives_the_in_process_result(views, tmp_path):
    pytest.importorskip("distributed")
    import torch

    net = MatcherSettings(method="tcsatmvs", device="cpu")
    # every tile runs on one torch thread, in-process and in a worker: the network's sums (oneDNN
    # splits them by the thread count) are the same whatever this process's thread count
    threads = torch.get_num_threads()
    torch.set_num_threads(3)
    try:
        here = reconstruct_dsm(views, str(tmp_path / "here.tif"), net, run=RunSettings(SMALL_TILES_GB))
    finally:
        torch.set_num_threads(threads)
    assert torch.get_num_threads() == threads
    messages = []
    there = reconstruct_dsm(views, str(tmp_path / "there.tif"), net, run=RunSettings(SMALL_TILES_GB, "local:2"),
                            progress=lambda f, m: messages.append(m))
    assert here.tile_size == [96, 192] and there.scheduler == "local:2"
    assert any("matching on the dask cluster" in m and "(2 workers)" in m for m in messages)
    assert any("9 of 9 tiles matched on the cluster" in m for m in messages)
    assert any("3 of 3 fusion blocks on the cluster" in m for m in messages)  # one block a view
    a, b = _dsm(tmp_path / "here.tif"), _dsm(tmp_path / "there.tif")
    assert here.points == there.points
    np.testing.assert_array_equal(a == -9999, b == -9999)  # the same cells
    np.testing.assert_array_equal(a, b)  # the same sums in the same order: the same bytes
    assert not (tmp_path / ".there.tif.work").exists()       # the work folder goes once the run succeeds


@pytest.mark.slow
def test_a_canceled_run_resumes_from_its_finished_tiles(views, tmp_path):
    gccc = MatcherSettings(method="gccc", device="cpu")
    whole = reconstruct_dsm(views, str(tmp_path / "whole.tif"), gccc, run=RunSettings(SMALL_TILES_GB))
    work = tmp_path / "work"
    state = {"n": 0}

    def count_tiles(fraction, message):
        state["n"] += "matched" in (message or "")

    with pytest.raises(InterruptedError):
        reconstruct_dsm(views, str(tmp_path / "dsm.tif"), gccc, run=RunSettings(SMALL_TILES_GB, work_folder=str(work)),
                        progress=Progress(count_tiles, lambda: state["n"] >= 4))
    finished = sorted(os.listdir(work / "tiles"))  # the four, and one that finished beside
    assert 4 <= len(finished) <= 5 and not (tmp_path / "dsm.tif").exists()
    messages = []
    resumed = reconstruct_dsm(views, str(tmp_path / "dsm.tif"), gccc,
                              run=RunSettings(SMALL_TILES_GB, work_folder=str(work)),
                              progress=lambda f, m: messages.append(m))
    assert any(m.startswith(f"{len(finished)} of 9 tiles reused") for m in messages)
    assert sum("matched (height map" in m for m in messages) == 9 - len(finished)  # only the others matched
    assert resumed.points == whole.points
    np.testing.assert_array_equal(_dsm(tmp_path / "dsm.tif"), _dsm(tmp_path / "whole.tif"))
    assert len(os.listdir(work / "tiles")) == 9  # a given work folder is the user's: kept
    # another height range (or matcher, weights, RPC...) decides other tiles: none is reused
    from tcsatmvs.engine.pipeline.tile_tasks import MatcherSpec, WorkFolder, run_key
    from tcsatmvs.engine.views import load_views

    loaded = load_views(views)
    spec = MatcherSpec("gccc")
    key = run_key(loaded, (0.0, 100.0), spec, (96, 192))
    assert key == run_key(loaded, (0.0, 100.0), spec, (96, 192))
    for other in (run_key(loaded, (0.0, 101.0), spec, (96, 192)), run_key(loaded, (0.0, 100.0), spec, (192, 384)),
                  run_key(loaded, (0.0, 100.0), MatcherSpec("tcsatmvs"), (96, 192)),
                  run_key(loaded[::-1], (0.0, 100.0), spec, (96, 192))):
        assert other != key
    assert WorkFolder(str(work), key).open() == 0 and os.listdir(work / "tiles") == []


def test_bad_schedulers_are_named(views, tmp_path, monkeypatch):
    assert parse_scheduler(None) is None and parse_scheduler("") is None
    assert parse_scheduler("local") == ("local", None) and parse_scheduler("local:3") == ("local", 3)
    for bad in ("local:0", "local:x", "cluster"):
        with pytest.raises(PipelineError, match="scheduler"):
            reconstruct_dsm(views, str(tmp_path / "dsm.tif"), run=RunSettings(scheduler=bad))
    pytest.importorskip("distributed")
    import tcsatmvs.engine.pipeline.cluster as cluster

    monkeypatch.setattr(cluster, "CONNECT_TIMEOUT_S", 2)
    with pytest.raises(PipelineError, match=r"cannot reach the dask scheduler at tcp://127.0.0.1:9"):
        reconstruct_dsm(views, str(tmp_path / "dsm.tif"), MatcherSettings(method="gccc", device="cpu"),
                        orientation=OrientationSettings(adjust="none"), run=RunSettings(scheduler="tcp://127.0.0.1:9"))
    assert not (tmp_path / "dsm.tif").exists()


def test_fusion_block_by_block_equals_fusion_of_whole_maps(views, tmp_path):
    """Median, consistency and points through 64-pixel blocks of rasters: the in-memory result."""
    from pyproj import CRS

    from tcsatmvs.engine.fusion.consistency import consistent_heights
    from tcsatmvs.engine.fusion.fuse_maps import fuse_rasters
    from tcsatmvs.engine.fusion.median import nan_median_filter
    from tcsatmvs.engine.fusion.settings import FusionSettings
    from tcsatmvs.engine.geotiff import read_window
    from tcsatmvs.engine.pipeline import estimate_height_maps
    from tcsatmvs.engine.pipeline.saved_maps import read_height_maps

    s = estimate_height_maps(views, str(tmp_path / "maps"), MatcherSettings(method="tcsatmvs", device="cpu"))
    maps = read_height_maps(s.height_maps, s.confidences, s.sigmas).maps
    fusion = FusionSettings(median_size=3)
    crs = CRS.from_epsg(32650)
    small = fuse_rasters(maps, str(tmp_path / "small.tif"), 5.0, crs, s.min_confidence, str(tmp_path / "w1"),
                         fusion, side=64)
    large = fuse_rasters(maps, str(tmp_path / "large.tif"), 5.0, crs, s.min_confidence, str(tmp_path / "w2"),
                         fusion, side=4096)
    assert small.uncertainty_rescue is not None and small.points == large.points > 1000
    np.testing.assert_array_equal(_dsm(tmp_path / "small.tif"), _dsm(tmp_path / "large.tif"))
    whole = [read_window(p, 0, 10**6) for p in s.height_maps]
    conf = [read_window(p, 0, 10**6) for p in s.confidences]
    sig = [read_window(p, 0, 10**6) for p in s.sigmas]
    from tcsatmvs.engine.views import ground_sampling_distance

    gsd = ground_sampling_distance(maps[0].view, maps[0].view.rpc.height_off)
    fused, _ = consistent_heights([m.view for m in maps], [nan_median_filter(h, 3) for h in whole], conf,
                                  s.min_confidence, fusion, sigmas=sig, gsd=gsd)
    for path, f in zip(small.fused, fused):
        np.testing.assert_array_equal(read_window(path, 0, 10**6), f)


@pytest.mark.slow
def test_gcccs_dsm_is_the_same_whatever_the_threads_and_workers(views, tmp_path):
    """GCCC (tie points, matching, fusion) gives the same DSM, byte for byte, in-process with 1, 2
    and 3 torch threads and on a local cluster of two one-thread workers: no sum rounds by the
    number of threads (the images' standardization is numpy's float64)."""
    pytest.importorskip("distributed")
    import torch

    gccc = MatcherSettings(method="gccc", device="cpu")
    threads = torch.get_num_threads()
    dsms = {}
    try:
        for n in (1, 2, 3):
            torch.set_num_threads(n)
            reconstruct_dsm(views, str(tmp_path / f"t{n}.tif"), gccc, run=RunSettings(SMALL_TILES_GB))
            dsms[n] = _dsm(tmp_path / f"t{n}.tif")
    finally:
        torch.set_num_threads(threads)
    reconstruct_dsm(views, str(tmp_path / "local2.tif"), gccc, run=RunSettings(SMALL_TILES_GB, "local:2"))
    dsms["local:2"] = _dsm(tmp_path / "local2.tif")
    assert (dsms[1] > -9999).mean() > 0.6
    for k in (2, 3, "local:2"):
        np.testing.assert_array_equal(dsms[1], dsms[k], err_msg=str(k))


def _worker_environment():
    import os

    return os.environ.get("MALLOC_TRIM_THRESHOLD_"), os.environ.get("OMP_NUM_THREADS")


@pytest.mark.slow
def test_local_workers_allocate_as_any_process():
    """distributed's MALLOC_TRIM_THRESHOLD_ (which fixed glibc's mmap threshold and made a tile's
    numpy arithmetic 5–10 × slower in a worker) is not set in our local workers; one OpenMP thread."""
    pytest.importorskip("distributed")
    from tcsatmvs.engine.pipeline.cluster import open_client

    with open_client("local:1") as client:
        assert client.submit(_worker_environment, pure=False).result() == (None, "1")
