"""Realistic synthetic scenes: each effect present, switchable on its own, deterministic, and the
planted pointing errors recoverable by the orientation."""
import dataclasses
import hashlib
import json

import numpy as np
import pytest
from helpers import triangulate, true_tie_observations
from osgeo import gdal

from tcsatmvs.engine.errors import SceneError
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.synthetic import make_scene
from tcsatmvs.engine.synthetic.realism import Realism, resolve

SMALL = dict(seed=21, size=(128, 128), terrain="mixed")
#: each effect's "off" value (multi_date is off by default: its own test)
OFF = {f.name: getattr(Realism.ideal(), f.name) for f in dataclasses.fields(Realism) if f.name != "multi_date"}


def _digest(folder) -> dict:
    """sha256 of every view's pixels and RPC, and of scene.json."""
    out = {}
    for i in range(3):
        ds = gdal.Open(str(folder / f"view_{i}.tif"))
        rpc = json.dumps(ds.GetMetadata("RPC"), sort_keys=True).encode()
        out[f"view_{i}"] = hashlib.sha256(ds.ReadAsArray().tobytes() + rpc).hexdigest()
    out["scene.json"] = hashlib.sha256((folder / "scene.json").read_bytes()).hexdigest()
    return out


@pytest.fixture(scope="module")
def real(tmp_path_factory):
    out = tmp_path_factory.mktemp("real") / "scene"
    make_scene(str(out), realism="real", **SMALL)
    return out


def test_realistic_scenes_are_deterministic_and_ideal_stays_the_default(real, tmp_path):
    make_scene(str(tmp_path / "again"), realism="real", **SMALL)
    assert _digest(tmp_path / "again") == _digest(real)
    make_scene(str(tmp_path / "default"), **SMALL)
    make_scene(str(tmp_path / "ideal"), realism=Realism.ideal(), **SMALL)
    assert _digest(tmp_path / "default") == _digest(tmp_path / "ideal") != _digest(real)
    meta = json.loads((tmp_path / "default" / "scene.json").read_text())
    assert "realism" not in meta and "true_rpc" not in meta["view"][0]


def test_the_delivered_rpcs_point_off_their_cameras_by_the_recorded_error(real):
    """Every view's file carries an RPC that projects ground points where its true camera's RPC
    (in scene.json) does, plus the recorded bias (Eq. 2.1: a shift and an affine part)."""
    from tcsatmvs.engine.rpc.bias import apply_correction

    meta = json.loads((real / "scene.json").read_text())
    assert meta["realism"] == Realism().as_dict()
    lo, hi = meta["height_range_m"]
    for v in meta["view"]:
        delivered = RPCModel.from_file(str(real / v["file"]))
        true = RPCModel.from_gdal_metadata(v["true_rpc"])
        col, row = np.meshgrid(np.linspace(0, 127, 7), np.linspace(0, 127, 7))
        h = np.full(col.size, (lo + hi) / 2)
        lon, lat = true.localize(col.ravel(), row.ravel(), h)
        dc, dr = delivered.project(lon, lat, h)
        tc, tr = true.project(lon, lat, h)
        ec, er = apply_correction("affine", v["pointing_error_px"], tc, tr, (128, 128))
        assert np.max(np.hypot(dc - tc - ec, dr - tr - er)) < 0.02, v["file"]
        assert 0.05 < np.hypot(v["pointing_error_px"]["a0"], v["pointing_error_px"]["b0"]) < 6.0
        assert abs(v["jpeg2000_bpp"] - 2.5) < 0.25 and len(v["attitude_jitter"]) == 4


@pytest.mark.parametrize("effect", sorted(OFF))
def test_every_effect_switches_off_on_its_own(real, tmp_path, effect):
    """All effects but one: the views (pixels or RPC) differ from the full realistic scene (each
    effect does something) and scene.json records the one left off."""
    out = tmp_path / "scene"
    make_scene(str(out), realism={effect: OFF[effect]}, **SMALL)
    meta = json.loads((out / "scene.json").read_text())
    assert meta["realism"][effect] == OFF[effect]
    mine, full = _digest(out), _digest(real)
    clipped = sum(v["saturated_share"] for v in json.loads((real / "scene.json").read_text())["view"])
    if effect == "saturation" and clipped == 0.0:  # nothing bright enough to clip: test_saturation
        return
    assert any(mine[f"view_{i}"] != full[f"view_{i}"] for i in range(3)), effect
    if effect.startswith("pointing"):
        assert all(v["pointing_error_px"][k] == 0.0 for v in meta["view"]
                   for k in (("a0", "b0") if effect == "pointing_shift_px" else ("a1", "a2", "b1", "b2")))
    if effect == "jpeg2000_bpp":
        assert "jpeg2000_bpp" not in meta["view"][0]


def test_saturation_clips_12_bit_products():
    """Radiance beyond the 12-bit range clips at 4095 with saturation, not without."""
    from tcsatmvs.engine.synthetic.product import DN_MAX_12BIT, sensor

    radiance = np.linspace(0.0, 1.0, 64 * 64, dtype=np.float32).reshape(64, 64)
    on = sensor(radiance, np.random.default_rng(1), Realism())
    off = sensor(radiance, np.random.default_rng(1), Realism(saturation=False))
    assert on.max() == DN_MAX_12BIT and off.max() > DN_MAX_12BIT
    assert np.array_equal(on, np.minimum(off, DN_MAX_12BIT))


def test_multi_date_views_have_their_own_sun(tmp_path):
    out = tmp_path / "dates"
    make_scene(str(out), realism={"multi_date": True}, **SMALL)
    suns = {(v["sun"]["azimuth_deg"], v["sun"]["elevation_deg"]) for v in
            json.loads((out / "scene.json").read_text())["view"]}
    assert len(suns) == 3


def test_bad_realism_is_named(tmp_path):
    with pytest.raises(SceneError, match="realism must be one of ideal, real"):
        make_scene(str(tmp_path / "a"), realism="hard", **SMALL)
    with pytest.raises(SceneError, match="pointing_shift_px must be between 0 and 20; got -1"):
        make_scene(str(tmp_path / "b"), realism={"pointing_shift_px": -1.0}, **SMALL)
    with pytest.raises(SceneError, match="unknown effect fog"):
        resolve({"fog": 1.0})
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_the_planted_pointing_errors_are_recovered_by_the_orientation(tmp_path):
    """From tie points matched in the realistic images (jitter, stripes, JPEG 2000 and all), the
    block adjustment makes the views consistent again: true tie observations triangulate with
    the adjusted RPCs within 0.1 px (with the delivered ones, well beyond)."""
    from tcsatmvs.engine.orientation import orient_views
    from tcsatmvs.engine.views import load_views

    out = tmp_path / "scene"
    make_scene(str(out), seed=5, size=(384, 384), terrain="mixed", realism="real")
    meta = json.loads((out / "scene.json").read_text())
    views = load_views([str(out / v["file"]) for v in meta["view"]])
    true = [RPCModel.from_gdal_metadata(v["true_rpc"]) for v in meta["view"]]
    height = gdal.Open(str(out / "height_1.tif")).ReadAsArray().astype(float)
    perfect = true_tie_observations(true, height, meta["nodata"], 300, 0, ref=1)[0]
    lo, hi = meta["height_range_m"]
    before = triangulate(views, perfect)[0]
    o = orient_views(views, (lo - 20, hi + 20), "affine", reference=meta["nadir_view"])
    after = triangulate(o.views, perfect)[0]
    assert before > 0.3 and after < 0.1, (before, after)


def test_make_training_set_script_names_bad_input(tmp_path):
    """The training-set command rejects a bad GSD with make_scene's message and leaves no folder."""
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "scripts" / "make_training_set.py"
    out = tmp_path / "set"
    proc = subprocess.run([sys.executable, str(script), "--out", str(out), "--seeds", "1", "--gsd", "90"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "gsd must be between 0.1 and 50 m" in proc.stderr, proc.stderr
    assert not out.exists()
