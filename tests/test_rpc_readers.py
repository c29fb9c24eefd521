"""Readers: GDAL images and every sidecar format, into one model; clear errors."""
import os
import shutil

import numpy as np
import pytest
from helpers import dimap_xml, gdal_project, image_grid, synthetic_rpc, write_image
from osgeo import gdal

from tcsatmvs.engine.errors import RPCError
from tcsatmvs.engine.rpc import RPCModel, whu_tlc_text, write_whu_tlc


def same_projection(a, b, atol=1e-9):
    c, r, h = image_grid(a, n=11, heights=3)
    lon, lat = a.localize(c, r, h)
    ca, ra = a.project(lon, lat, h)
    cb, rb = b.project(lon, lat, h)
    np.testing.assert_allclose(cb, ca, rtol=0, atol=atol)
    np.testing.assert_allclose(rb, ra, rtol=0, atol=atol)


@pytest.fixture(scope="module")
def rpc():
    return synthetic_rpc()[1]


def test_gdal_metadata_round_trip(rpc):
    again = RPCModel.from_gdal_metadata(rpc.to_gdal_metadata())
    for key in ("line_off", "samp_scale", "lat_off", "height_scale"):
        assert getattr(again, key) == getattr(rpc, key)
    np.testing.assert_array_equal(again.line_num, rpc.line_num)
    same_projection(rpc, again, atol=0)


def test_real_geotiff_rpc_tag(real_images):
    rpc = RPCModel.from_file(str(real_images[0]))
    ds = gdal.Open(str(real_images[0]))
    assert rpc.image_size == (ds.RasterXSize, ds.RasterYSize)
    assert rpc.to_gdal_metadata()["LINE_OFF"] == repr(float(ds.GetMetadata("RPC")["LINE_OFF"]))


@pytest.mark.parametrize("option,sidecar", [("RPB=YES", ".RPB"), ("RPCTXT=YES", "_RPC.TXT")])
def test_gdal_written_sidecars_via_image_and_directly(tmp_path, rpc, option, sidecar):
    path = write_image(tmp_path / "img.tif", rpc, 1200, 1000, options=[option, "PROFILE=BASELINE"])
    side = tmp_path / ("img" + sidecar)
    assert side.exists()
    aux = tmp_path / "img.tif.aux.xml"
    if aux.exists():
        aux.unlink()  # make sure only the sidecar carries the RPC
    via_image = RPCModel.from_file(str(path))
    direct = RPCModel.from_file(str(side))
    assert via_image.image_size == (1200, 1000)
    same_projection(rpc, via_image, atol=1e-6)
    same_projection(rpc, direct, atol=1e-6)
    # and both agree with GDAL's own transformer on the image
    c, r, h = image_grid(rpc, n=7, heights=3)
    lon, lat = rpc.localize(c, r, h)
    gc, gr, ok = gdal_project(path, lon, lat, h)
    cc, rr = direct.project(lon, lat, h)
    assert ok.all() and np.max(np.abs(cc - gc)) < 1e-6 and np.max(np.abs(rr - gr)) < 1e-6


def test_nitf_rpc00b(tmp_path, rpc):
    path = write_image(tmp_path / "img.ntf", rpc, 1200, 1000, driver="NITF")
    model = RPCModel.from_file(str(path))
    assert model.image_size == (1200, 1000)
    # RPC00B stores rounded values: compare with GDAL reading the same TRE
    c, r, h = image_grid(rpc, n=7, heights=3)
    lon, lat = rpc.localize(c, r, h)
    gc, gr, ok = gdal_project(path, lon, lat, h)
    cc, rr = model.project(lon, lat, h)
    assert ok.all() and np.max(np.abs(cc - gc)) < 1e-6 and np.max(np.abs(rr - gr)) < 1e-6
    assert np.max(np.abs(cc - c)) < 0.5  # and the rounding keeps the geometry


def test_whu_tlc_170_values_round_trip(tmp_path, rpc):
    path = tmp_path / "0001.rpc"
    write_whu_tlc(rpc, str(path))
    lines = path.read_text().splitlines()
    assert len(lines) == 170 and lines[0].startswith("LINE_OFF: ")
    assert lines[90].startswith("LAT_NUM_COEFF_1: ") and lines[169].startswith("LONG_DEN_COEFF_20: ")
    model = RPCModel.from_file(str(path))
    same_projection(rpc, model, atol=1e-8)
    assert model.inverse is not None
    # the inverse read back (with WHU-TLC's L = line, P = sample order) localizes directly
    c, r, h = image_grid(rpc, n=9, heights=3)
    lon, lat = rpc.localize(c, r, h)
    ilon, ilat = model.inverse.evaluate_normalized(c, r, h)
    assert np.max(np.abs(ilon - lon)) < 1e-7 and np.max(np.abs(ilat - lat)) < 1e-7


def test_whu_tlc_satmvs_order_by_hand(tmp_path, rpc):
    """A file written the way the SatMVS code does: inverse in (L = line, P = samp)."""
    from tcsatmvs.engine.rpc.keys import WHU_KEYS
    m = rpc.with_inverse(True)
    inv = m.inverse
    x = (np.array([100.0, 700.0]) - inv.samp_off) / inv.samp_scale
    y = (np.array([50.0, 900.0]) - inv.line_off) / inv.line_scale
    z = (np.array([10.0, 900.0]) - inv.height_off) / inv.height_scale
    from tcsatmvs.engine.rpc.polynomial import SWAP_LP, monomials
    whu = inv.coefs[:, SWAP_LP]
    mono = monomials(y, x, z)  # SatMVS: RPC_PLH_COEF(P=samp, L=line, H)
    lat_n = (whu[2] @ mono) / (whu[3] @ mono)
    ours_lon, ours_lat = inv.evaluate_normalized(np.array([100.0, 700.0]), np.array([50.0, 900.0]),
                                                 np.array([10.0, 900.0]))
    np.testing.assert_allclose(lat_n * inv.lat_scale + inv.lat_off, ours_lat, atol=1e-12)
    # bare-value file (no keys) in the same order is read too
    values = [line.split()[1] for line in whu_tlc_text(rpc).splitlines()]
    assert len(values) == len(WHU_KEYS) == 170
    path = tmp_path / "bare.rpc"
    path.write_text("\n".join(values) + "\n")
    same_projection(rpc, RPCModel.from_file(str(path)), atol=1e-8)


def test_whu_tlc_90_values(tmp_path, rpc):
    text = "\n".join(whu_tlc_text(rpc).splitlines()[:90]) + "\n"
    path = tmp_path / "fwd.rpc"
    path.write_text(text)
    model = RPCModel.from_file(str(path))
    assert model.inverse is None
    same_projection(rpc, model, atol=1e-8)


def test_ikonos_text(tmp_path, rpc):
    md = rpc.to_gdal_metadata()
    lines = [f"{k}: {md[k]} pixels" for k in ("LINE_OFF", "SAMP_OFF")]
    lines += [f"{k}: {md[k]} degrees" for k in ("LAT_OFF", "LONG_OFF")]
    lines += [f"HEIGHT_OFF: {md['HEIGHT_OFF']} meters"]
    lines += [f"{k}: {md[k]}" for k in ("LINE_SCALE", "SAMP_SCALE", "LAT_SCALE", "LONG_SCALE",
                                         "HEIGHT_SCALE")]
    for key in ("LINE_NUM_COEFF", "LINE_DEN_COEFF", "SAMP_NUM_COEFF", "SAMP_DEN_COEFF"):
        lines += [f"{key}_{i + 1}: {float(v):+.15E}" for i, v in enumerate(md[key].split())]
    path = tmp_path / "po_123_pan_rpc.txt"
    path.write_text("\n".join(lines) + "\n")
    same_projection(rpc, RPCModel.from_file(str(path)), atol=1e-8)


def test_dimap_xml_one_based_convention(tmp_path, rpc):
    path = tmp_path / "RPC_PHR1A_P_201304171036554_SEN_1.XML"
    path.write_text(dimap_xml(rpc))
    model = RPCModel.from_file(str(path))
    assert model.image_size == (1200, 1000)
    same_projection(rpc, model, atol=1e-8)  # 1 subtracted from the offsets
    c, r, h = image_grid(rpc, n=9, heights=3)
    lon, lat = rpc.localize(c, r, h)
    ilon, ilat = model.inverse.evaluate_normalized(c, r, h)
    assert np.max(np.abs(ilon - lon)) < 1e-7 and np.max(np.abs(ilat - lat)) < 1e-7


# --------------------------------------------------------------------- errors
def test_missing_file():
    with pytest.raises(RPCError, match="nope.tif: file not found"):
        RPCModel.from_file("/no/such/nope.tif")


def test_image_without_rpc(tmp_path):
    path = tmp_path / "plain.tif"
    gdal.GetDriverByName("GTiff").Create(str(path), 10, 10, 1)
    with pytest.raises(RPCError, match=r"plain\.tif: no RPC found"):
        RPCModel.from_file(str(path))


def test_unreadable_image(tmp_path):
    path = tmp_path / "junk.tif"
    path.write_bytes(b"not a tiff at all")
    with pytest.raises(RPCError, match=r"junk\.tif: GDAL cannot open it"):
        RPCModel.from_file(str(path))


def _rpc_file(tmp_path, rpc, edit):
    lines = whu_tlc_text(rpc).splitlines()[:90]
    lines = edit(lines)
    path = tmp_path / "bad.rpc"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


@pytest.mark.parametrize("edit,message", [
    (lambda ls: [l for l in ls if not l.startswith("LINE_NUM_COEFF_7:")], "missing key LINE_NUM_COEFF_7"),
    (lambda ls: [l for l in ls if not l.startswith("HEIGHT_SCALE")], "missing key HEIGHT_SCALE"),
    (lambda ls: [("SAMP_SCALE: 0 pixels" if l.startswith("SAMP_SCALE") else l) for l in ls],
     "SAMP_SCALE is zero"),
    (lambda ls: [("LAT_OFF: nan degrees" if l.startswith("LAT_OFF") else l) for l in ls],
     "LAT_OFF is not finite"),
    (lambda ls: [("LINE_DEN_COEFF_3: inf" if l.startswith("LINE_DEN_COEFF_3:") else l) for l in ls],
     "LINE_DEN_COEFF has a non-finite coefficient"),
    (lambda ls: [("LONG_OFF: east degrees" if l.startswith("LONG_OFF") else l) for l in ls],
     "LONG_OFF has a value that is not a number"),
])
def test_malformed_text_names_file_and_key(tmp_path, rpc, edit, message):
    path = _rpc_file(tmp_path, rpc, edit)
    with pytest.raises(RPCError, match=message) as err:
        RPCModel.from_file(path)
    assert "bad.rpc" in str(err.value)


def test_wrong_coefficient_count_in_gdal_metadata(rpc):
    md = rpc.to_gdal_metadata()
    md["SAMP_NUM_COEFF"] = " ".join(md["SAMP_NUM_COEFF"].split()[:19])
    with pytest.raises(RPCError, match="SAMP_NUM_COEFF has 19 coefficients, expected 20"):
        RPCModel.from_gdal_metadata(md, source="scene.tif")


def test_incomplete_inverse(tmp_path, rpc):
    lines = [l for l in whu_tlc_text(rpc).splitlines() if not l.startswith("LONG_DEN")]
    path = tmp_path / "half.rpc"
    path.write_text("\n".join(lines))
    with pytest.raises(RPCError, match="missing key LONG_DEN_COEFF"):
        RPCModel.from_file(str(path))


def test_not_rpc_files(tmp_path):
    (tmp_path / "a.xml").write_text("<root><x/></root>")
    with pytest.raises(RPCError, match="a.xml: no Rational_Function_Model"):
        RPCModel.from_file(str(tmp_path / "a.xml"))
    (tmp_path / "b.xml").write_text("<root")
    with pytest.raises(RPCError, match="b.xml: not valid XML"):
        RPCModel.from_file(str(tmp_path / "b.xml"))
    (tmp_path / "c.txt").write_text("hello\n")
    with pytest.raises(RPCError, match="c.txt: not an RPC text file"):
        RPCModel.from_file(str(tmp_path / "c.txt"))


def test_inputs_are_not_modified(tmp_path, real_images):
    copy = tmp_path / "img.tif"
    shutil.copy(real_images[0], copy)
    before = copy.read_bytes()
    RPCModel.from_file(str(copy)).localize(10.0, 10.0, 300.0)
    assert copy.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["img.tif"]
