"""The WHU-TLC format: PFM, crops exported from a synthetic scene, the torch Dataset."""
import json

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.datasets import (
    INVALID,
    WHUTLCDataset,
    export_full_scene,
    export_whu_tlc,
    read_full_scene,
    read_pfm,
    rpc_from_vector,
    rpc_to_vector,
    write_pfm,
)
from tcsatmvs.engine.datasets.whu_tlc import folder_order
from tcsatmvs.engine.errors import DatasetError
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.rpc.windows import crop_windows


@pytest.fixture(scope="module")
def scene(whu):
    """The session's 800 x 420 px synthetic urban scene (the one conftest's ``whu`` set is cut from)."""
    return whu.parent / "scene"


def test_pfm_round_trip_bottom_up_little_endian(tmp_path):
    a = np.arange(12, dtype=np.float32).reshape(3, 4)
    write_pfm(str(tmp_path / "a.pfm"), a)
    raw = (tmp_path / "a.pfm").read_bytes()
    assert raw.startswith(b"Pf\n4 3\n-1.0\n")
    # first stored row is the bottom row, little-endian
    assert np.frombuffer(raw[len(b"Pf\n4 3\n-1.0\n"):][:16], "<f4").tolist() == [8, 9, 10, 11]
    np.testing.assert_array_equal(read_pfm(str(tmp_path / "a.pfm")), a)
    # a big-endian file (positive scale) reads the same
    big = b"Pf\n4 3\n1.0\n" + np.flipud(a).astype(">f4").tobytes()
    (tmp_path / "b.pfm").write_bytes(big)
    np.testing.assert_array_equal(read_pfm(str(tmp_path / "b.pfm")), a)
    (tmp_path / "c.pfm").write_bytes(b"P6\n1 1\n255\n\x00\x00\x00")
    with pytest.raises(DatasetError, match="not a PFM file"):
        read_pfm(str(tmp_path / "c.pfm"))
    (tmp_path / "d.pfm").write_bytes(b"Pf\n4 3\n-1.0\n" + b"\x00" * 8)
    with pytest.raises(DatasetError, match="expected 12 values"):
        read_pfm(str(tmp_path / "d.pfm"))


def test_crop_windows_cover_with_overlap():
    starts = crop_windows(5120, 768, 0.05)
    assert starts[0] == 0 and starts[-1] == 5120 - 768
    assert all(b - a <= 730 for a, b in zip(starts, starts[1:]))
    covered = np.zeros(5120, bool)
    for s in starts:
        covered[s:s + 768] = True
    assert covered.all()
    with pytest.raises(ValueError, match="smaller than the crop"):
        crop_windows(300, 384, 0.05)


def test_export_names_a_scene_smaller_than_the_crop(scene, tmp_path):
    with pytest.raises(DatasetError, match="800 x 420 px views are smaller than the crop"):
        export_whu_tlc(str(scene), str(tmp_path / "out"), crop_hw=(1000, 1000))


def test_folder_order_puts_nadir_in_folder_2():
    assert folder_order(3, 1) == [0, 2, 1]
    assert sorted(folder_order(3, 0)) == [0, 1, 2] and folder_order(3, 0)[0] == 2


def test_export_and_dataset(scene, tmp_path):
    root = tmp_path / "whu"
    names = export_whu_tlc(str(scene), str(root), split="train")
    assert len(names) == 4  # 800 x 420 px: two 768-px windows across, two 384-px windows down
    meta = json.loads((scene / "scene.json").read_text())
    for v in (0, 1, 2):
        img = gdal.Open(str(root / "train" / "image" / str(v) / f"{names[0]}.png"))
        assert (img.RasterXSize, img.RasterYSize) == (768, 384)
        assert img.GetRasterBand(1).DataType == gdal.GDT_Byte
        lines = (root / "train" / "rpc" / str(v) / f"{names[0]}.rpc").read_text().splitlines()
        assert len(lines) == 170
        h = read_pfm(str(root / "train" / "height" / str(v) / f"{names[0]}.pfm"))
        assert h.shape == (384, 768) and h.dtype == np.float32
    # the crops' RPCs and heights are consistent with the scene's: nadir crop at (0, 0)
    nadir = meta["nadir_view"]
    full_rpc = RPCModel.from_file(str(scene / meta["view"][nadir]["file"]))
    crop_rpc = RPCModel.from_file(str(root / "train" / "rpc" / "2" / f"{names[0]}.rpc"))
    lon, lat = full_rpc.localize(100.0, 50.0, 300.0)
    c, r = crop_rpc.project(lon, lat, 300.0)
    assert (float(c), float(r)) == pytest.approx((100.0, 50.0), abs=1e-6)
    full_h = gdal.Open(str(scene / meta["view"][nadir]["height_map"])).ReadAsArray()
    crop_h = read_pfm(str(root / "train" / "height" / "2" / f"{names[0]}.pfm"))
    expect = np.where(full_h[:384, :768] > -9999, full_h[:384, :768], INVALID)
    np.testing.assert_array_equal(crop_h, expect)

    ds = WHUTLCDataset(str(root), "train", ref_view=2)
    assert len(ds) == 4 and ds.views == [2, 0, 1]
    item = ds[0]
    assert tuple(item["images"].shape) == (3, 1, 384, 768)
    assert abs(float(item["images"][0].mean())) < 1e-4 and abs(float(item["images"][0].std()) - 1) < 1e-3
    assert tuple(item["rpcs"].shape) == (3, 90)
    assert tuple(item["height"]["stage1"].shape) == (96, 192)
    assert tuple(item["height"]["stage2"].shape) == (192, 384)
    assert tuple(item["height"]["full"].shape) == (384, 768)
    lo, hi = item["height_range"].tolist()
    assert (lo, hi) == pytest.approx(crop_rpc.height_range)
    m = item["mask"]["full"].numpy()
    assert m.mean() > 0.8 and np.all(item["height"]["full"].numpy()[m] >= lo)
    np.testing.assert_array_equal(item["height"]["stage1"].numpy(), item["height"]["full"].numpy()[::4, ::4])
    again = rpc_from_vector(item["rpcs"][0].numpy())
    assert again.line_off == crop_rpc.line_off
    np.testing.assert_array_equal(rpc_to_vector(again), item["rpcs"][0].numpy())


def test_dataset_errors(tmp_path):
    with pytest.raises(DatasetError, match="no image/ folder"):
        WHUTLCDataset(str(tmp_path), "train")


def test_full_scene_round_trip(scene, tmp_path):
    written = export_full_scene(str(scene), str(tmp_path / "full"), name="scene01")
    assert any(p.endswith("scene01_dsm.tif") for p in written)
    views, dsm = read_full_scene(str(tmp_path / "full"), "scene01")
    assert len(views) == 3 and dsm.endswith("scene01_dsm.tif")
    meta = json.loads((scene / "scene.json").read_text())
    original = RPCModel.from_file(str(scene / meta["view"][1]["file"]))
    path, rpc = views[2]  # the nadir view is written as folder / index 2
    assert rpc.image_size == (800, 420)
    lon, lat = original.localize(400.0, 200.0, 350.0)
    c, r = rpc.project(lon, lat, 350.0)
    assert (float(c), float(r)) == pytest.approx((400.0, 200.0), abs=1e-6)
    # the image itself finds its sidecar .rpc (GDAL does not know that format)
    via_image = RPCModel.from_file(path)
    assert via_image.image_size == (800, 420)


@pytest.mark.slow
def test_make_training_set_one_call(tmp_path):
    from tcsatmvs.engine.datasets.training_set import make_training_set

    names = make_training_set(str(tmp_path), seeds=[1, 2], size=(768, 384),
                              terrains=("urban", "hills"))
    assert len(names) == 2 and names[0].startswith("s00001_urb") and names[1].startswith("s00002_hil")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["train"]  # no scene left behind
    assert len(WHUTLCDataset(str(tmp_path), "train")) == 2
