"""Orthoimages and mono-plotting on a synthetic scene with its true DSM; GDAL's RPC warp on a real
view; bad input named."""
import json
import subprocess

import numpy as np
import pytest
from osgeo import gdal
from pyproj import Transformer
from scipy import ndimage

from tcsatmvs.engine.errors import EngineError
from tcsatmvs.engine.geotiff import write_geotiff
from tcsatmvs.engine.ortho import STATUS, OrthoSettings, Surface, monoplot, orthorectify
from tcsatmvs.engine.progress import Progress
from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.synthetic import make_scene

RES = 2.0  # the orthoimages' cell (m); the scene's GSD is 2.1 m


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    out = tmp_path_factory.mktemp("ortho") / "scene"
    make_scene(str(out), seed=5, size=(256, 256), terrain="mixed")
    meta = json.loads((out / "scene.json").read_text())
    return out, meta


@pytest.fixture(scope="module")
def orthos(scene, tmp_path_factory):
    out, meta = scene
    folder = tmp_path_factory.mktemp("orthos")
    paths = []
    for i, v in enumerate(meta["view"]):
        p = str(folder / f"ortho_{i}.tif")
        orthorectify(str(out / v["file"]), p, str(out / "dsm.tif"), OrthoSettings(resolution=RES))
        paths.append(p)
    return paths


def _read(path):
    ds = gdal.Open(path)
    a = ds.ReadAsArray().astype(np.float64)
    a[a == ds.GetRasterBand(1).GetNoDataValue()] = np.nan
    return a, ds.GetGeoTransform()


def _on_grid_of(a, gt, ref_gt, shape):
    """``a`` (geotransform ``gt``) placed on the grid ``ref_gt`` of ``shape`` (same cell, aligned)."""
    out = np.full(shape, np.nan)
    dc, dr = int(round((gt[0] - ref_gt[0]) / RES)), int(round((ref_gt[3] - gt[3]) / RES))
    r0, c0 = max(0, dr), max(0, dc)
    r1, c1 = min(shape[0], dr + a.shape[0]), min(shape[1], dc + a.shape[1])
    out[r0:r1, c0:c1] = a[r0 - dr:r1 - dr, c0 - dc:c1 - dc]
    return out


def subpixel_shift(a, b):
    """(dx, dy) cells by which ``b`` is shifted against ``a`` (NaN = hidden, left out): phase
    correlation for the whole cells, then a least-squares gradient step for the fraction."""
    fill = [np.where(np.isfinite(t), t, np.nanmean(t)) for t in (a, b)]
    fa, fb = (np.fft.fft2(t - t.mean()) for t in fill)
    cross = fb * np.conj(fa)
    peak = np.unravel_index(np.argmax(np.abs(np.fft.ifft2(cross / np.maximum(np.abs(cross), 1e-12)))), a.shape)
    dy, dx = [p if p <= n // 2 else p - n for p, n in zip(peak, a.shape)]
    b = np.roll(b, (-dy, -dx), axis=(0, 1))
    gy, gx = np.gradient(a)
    ok = np.isfinite(a) & np.isfinite(gx) & np.isfinite(gy) & np.isfinite(b)
    ok[: abs(dy) + 3], ok[a.shape[0] - abs(dy) - 3:] = False, False
    ok[:, : abs(dx) + 3], ok[:, a.shape[1] - abs(dx) - 3:] = False, False
    jac = np.stack([gx[ok], gy[ok]], 1)
    fx = fy = 0.0
    for _ in range(4):  # Gauss-Newton: b moved back by the fraction found so far
        moved = ndimage.shift(np.where(np.isfinite(b), b, 0), (-fy, -fx), order=1, mode="nearest")
        # moved − a ≈ −(residual shift) · ∇a
        step = np.linalg.lstsq(jac, (a - moved)[ok], rcond=None)[0]
        fx, fy = fx + step[0], fy + step[1]
    return dx + fx, dy + fy


def test_orthoimages_of_all_views_agree_to_a_tenth_of_a_pixel(orthos):
    ref, ref_gt = _read(orthos[0])
    shifts = []
    for p in orthos[1:]:
        a, gt = _read(p)
        b = _on_grid_of(a, gt, ref_gt, ref.shape)
        for r0 in range(0, ref.shape[0] - 64, 32):
            for c0 in range(0, ref.shape[1] - 64, 32):
                ta, tb = ref[r0:r0 + 64, c0:c0 + 64], b[r0:r0 + 64, c0:c0 + 64]
                if np.isfinite(ta).mean() > 0.8 and np.isfinite(tb).mean() > 0.8:  # overlap; hidden cells left out
                    shifts.append(subpixel_shift(ta, tb))
    shifts = np.abs(np.array(shifts))
    assert len(shifts) >= 40
    # a 64-cell tile's estimate carries a few hundredths of noise (walls and trees differ between views)
    assert np.percentile(shifts, 90, axis=0).max() <= 0.1 and np.median(shifts, axis=0).max() <= 0.06, shifts


def _truth(scene, i, ortho):
    """(visible, hidden) cells of ``ortho`` by the scene: the height view ``i`` sees at a cell's
    pixel, and around it, is the cell's own height (visible) or metres above it (hidden)."""
    out, meta = scene
    v = meta["view"][i]
    a, gt = _read(ortho)
    surface = Surface(str(out / "dsm.tif"))
    cc, rr = np.meshgrid(np.arange(a.shape[1]) + 0.5, np.arange(a.shape[0]) + 0.5)
    x, y = gt[0] + cc * RES, gt[3] - rr * RES
    z = surface.sample(x, y)
    lon, lat = Transformer.from_crs(surface.crs, "EPSG:4326", always_xy=True).transform(x, y)
    col, row = RPCModel.from_file(str(out / v["file"])).project(np.asarray(lon), np.asarray(lat), z)
    seen = gdal.Open(str(out / v["height_map"])).ReadAsArray().astype(np.float64)
    seen[seen == meta["nodata"]] = np.nan
    lo = ndimage.map_coordinates(ndimage.minimum_filter(seen, 3), [row, col], order=0, mode="nearest")
    hi = ndimage.map_coordinates(ndimage.maximum_filter(seen, 3), [row, col], order=0, mode="nearest")
    inside = (col >= 1) & (col <= seen.shape[1] - 2) & (row >= 1) & (row <= seen.shape[0] - 2) & np.isfinite(z)
    return a, inside & (hi - z < 0.5) & (z - lo < 0.5), inside & (lo - z > 2.0)


def test_hidden_cells_are_nodata_where_the_scene_says_the_view_cannot_see_them(scene, orthos):
    oblique = 0
    for i, p in enumerate(orthos):
        a, visible, hidden = _truth(scene, i, p)
        assert np.isnan(a[visible]).mean() <= 0.005        # what the view sees is there
        if hidden.sum() > 100:                              # the oblique views (the nadir one hides ~nothing)
            oblique += 1
            assert np.isnan(a[hidden]).mean() >= 0.95       # what it cannot see is nodata, not a ghost
    assert oblique >= 2


def test_a_plain_warp_leaves_ghosts_where_a_true_ortho_leaves_nodata(scene, orthos, tmp_path):
    out, meta = scene
    i = next(i for i in range(len(orthos)) if _truth(scene, i, orthos[i])[2].sum() > 100)
    plain = str(tmp_path / "plain.tif")
    s = orthorectify(str(out / meta["view"][i]["file"]), plain, str(out / "dsm.tif"),
                     OrthoSettings(resolution=RES, true_ortho=False))
    a, _, hidden = _truth(scene, i, plain)
    assert s.hidden_cells == 0 and np.isfinite(a[hidden]).mean() >= 0.95


def test_small_tiles_give_the_orthoimage_of_one_tile(scene, orthos, tmp_path):
    out, meta = scene
    tiled = str(tmp_path / "tiled.tif")
    orthorectify(str(out / meta["view"][0]["file"]), tiled, str(out / "dsm.tif"),
                 OrthoSettings(resolution=RES / 2, max_memory_gb=0.01))  # 256-cell tiles over 500 x 500 cells
    whole = str(tmp_path / "whole.tif")
    orthorectify(str(out / meta["view"][0]["file"]), whole, str(out / "dsm.tif"), OrthoSettings(resolution=RES / 2))
    a, b = _read(tiled)[0], _read(whole)[0]
    assert a.shape[0] > 256 and a.shape[1] > 256
    assert (np.isnan(a) == np.isnan(b)).mean() >= 0.999    # the lines of sight differ by µrad between tilings
    both = np.isfinite(a) & np.isfinite(b)
    np.testing.assert_array_equal(a[both], b[both])


def test_an_extent_gives_that_part_of_the_orthoimage(scene, orthos, tmp_path):
    """EXTENT (here in degrees, the orthoimage in UTM): the grid covers the extent's bounds and its
    cells are the whole orthoimage's; one outside the footprint is named with its distance."""
    from tcsatmvs.engine.extent import Extent

    out, meta = scene
    whole = gdal.Open(orthos[0])
    x0, _, _, y1, _, _ = whole.GetGeoTransform()
    wkt = whole.GetProjection()
    to_geo = Transformer.from_crs(wkt, "EPSG:4326", always_xy=True)
    lon, lat = to_geo.transform([x0 + 100, x0 + 300], [y1 - 300, y1 - 100])
    e = Extent(lon[0], lat[0], lon[1], lat[1])
    part = str(tmp_path / "part.tif")
    orthorectify(str(out / meta["view"][0]["file"]), part, str(out / "dsm.tif"),
                 OrthoSettings(resolution=RES, extent=e))
    ds = gdal.Open(part)
    gt = ds.GetGeoTransform()
    bx0, by0, bx1, by1 = e.bounds_in(wkt)
    assert gt[0] <= bx0 < gt[0] + RES and gt[3] >= by1 > gt[3] - RES
    assert gt[0] + ds.RasterXSize * RES >= bx1 - 1e-6 and gt[3] - ds.RasterYSize * RES <= by0 + 1e-6
    c, r = round((gt[0] - x0) / RES), round((y1 - gt[3]) / RES)
    a, b = _read(part)[0], _read(orthos[0])[0][r:r + ds.RasterYSize, c:c + ds.RasterXSize]
    both = np.isfinite(a) & np.isfinite(b)
    assert both.mean() > 0.9 and np.abs(a[both] - b[both]).max() < 1e-3
    far = Extent(lon[0] + 0.1, lat[0], lon[1] + 0.1, lat[1])
    with pytest.raises(EngineError, match=r"lies outside the image's footprint within the DSM \(\d+ m from it\)"):
        orthorectify(str(out / meta["view"][0]["file"]), str(tmp_path / "far.tif"), str(out / "dsm.tif"),
                     OrthoSettings(resolution=RES, extent=far))
    assert not (tmp_path / "far.tif").exists()


def test_a_geographic_dsm_gives_an_orthoimage_in_the_utm_zone(scene, orthos, tmp_path):
    out, meta = scene
    geo = str(tmp_path / "dsm_4326.tif")
    gdal.Warp(geo, str(out / "dsm.tif"), dstSRS="EPSG:4326", resampleAlg="bilinear")
    p = str(tmp_path / "ortho.tif")
    orthorectify(str(out / meta["view"][0]["file"]), p, geo, OrthoSettings(resolution=RES))
    got, want = (gdal.Open(f) for f in (p, orthos[0]))
    crs = got.GetSpatialRef()
    assert crs.IsProjected() and crs.IsSame(want.GetSpatialRef())  # the scene's DSM is in its UTM zone
    a, b = _read(p)[0], _read(orthos[0])[0]
    assert abs(np.isfinite(a).mean() - np.isfinite(b).mean()) < 0.02


def test_monoplotted_pixels_land_on_their_true_ground_point(scene):
    out, meta = scene
    rng = np.random.default_rng(3)
    for v in meta["view"]:
        rpc = RPCModel.from_file(str(out / v["file"]))
        seen = gdal.Open(str(out / v["height_map"])).ReadAsArray().astype(np.float64)
        seen[seen == meta["nodata"]] = np.nan
        rows, cols = np.nonzero(np.isfinite(seen))
        k = rng.choice(rows.size, 1500, replace=False)
        rows, cols = rows[k].astype(float), cols[k].astype(float)
        res = monoplot(rpc, str(out / "dsm.tif"), cols, rows)
        h = seen[rows.astype(int), cols.astype(int)]
        lon, lat = rpc.localize(cols, rows, h)
        x, y = Transformer.from_crs("EPSG:4326", res.crs, always_xy=True).transform(lon, lat)
        err = np.sqrt((res.x - x) ** 2 + (res.y - y) ** 2 + (res.height - h) ** 2)
        smooth = (ndimage.maximum_filter(seen, 5) - ndimage.minimum_filter(seen, 5))[rows.astype(int),
                                                                                    cols.astype(int)] < 0.5
        assert (res.status == 0).all()
        assert err[smooth].max() <= 0.3                     # away from walls and roof edges: all of them
        assert (err <= 0.3).mean() >= 0.95                  # with the edges, where a DSM cell straddles two surfaces


def test_monoplot_says_which_points_miss(scene, tmp_path):
    out, meta = scene
    v = meta["view"][0]
    rpc = RPCModel.from_file(str(out / v["file"]))
    ds = gdal.Open(str(out / "dsm.tif"))
    a, gt, wkt = ds.ReadAsArray(), ds.GetGeoTransform(), ds.GetProjection()
    lon, lat = rpc.localize(128.0, 128.0, float(a.mean()))   # the image's centre on the ground
    x, y = Transformer.from_crs("EPSG:4326", wkt, always_xy=True).transform(lon, lat)
    r, c = int((y - gt[3]) / gt[5]), int((x - gt[0]) / gt[1])
    holed = a.copy()
    holed[r - 30:r + 30, c - 30:c + 30] = -9999.0             # a hole of nodata under it
    write_geotiff(str(tmp_path / "holed.tif"), holed, geotransform=gt, wkt=wkt, nodata=-9999.0)
    write_geotiff(str(tmp_path / "corner.tif"), a[:10, :10], geotransform=gt, wkt=wkt, nodata=-9999.0)
    res = monoplot(rpc, str(tmp_path / "holed.tif"), np.r_[128.0, -5.0], np.r_[128.0, 10.0], (256, 256))
    corner = monoplot(rpc, str(tmp_path / "corner.tif"), np.r_[128.0], np.r_[128.0], (256, 256))
    status = np.r_[res.status[:1], corner.status, res.status[1:]]
    assert [STATUS[s] for s in status] == ["no intersection", "outside the DSM", "outside the image"]
    assert np.isnan(res.height).all() and np.isnan(corner.height).all()


def test_every_band_its_type_and_its_nodata_are_kept(scene, tmp_path):
    out, meta = scene
    src = gdal.Open(str(out / meta["view"][1]["file"]))
    img = src.ReadAsArray()
    multi = str(tmp_path / "rgb.tif")
    ds = gdal.GetDriverByName("GTiff").Create(multi, img.shape[1], img.shape[0], 3, gdal.GDT_UInt16)
    for b in range(3):
        band = img.copy()
        band[:40, :] = 65535  # the image's nodata
        ds.GetRasterBand(b + 1).WriteArray(band // (b + 1) if b else band)
        ds.GetRasterBand(b + 1).SetNoDataValue(65535)
    ds.SetMetadata(src.GetMetadata("RPC"), "RPC")
    ds = None
    s = orthorectify(multi, str(tmp_path / "rgb_ortho.tif"),
                     settings=OrthoSettings(height=float(meta["height_range_m"][0]), crs=32650, resampling="nearest"))
    o = gdal.Open(str(tmp_path / "rgb_ortho.tif"))
    assert o.RasterCount == 3 and o.GetRasterBand(1).DataType == gdal.GDT_UInt16
    assert o.GetRasterBand(3).GetNoDataValue() == 65535 and s.bands == 3
    a = o.ReadAsArray()
    assert (a == 65535).any() and set(np.unique(a[0][a[0] != 65535])) <= set(np.unique(img))  # nearest: source values
    assert s.surface.startswith("constant") and s.hidden_cells == 0


def test_bad_input_is_named(scene, tmp_path):
    out, meta = scene
    view = str(out / meta["view"][0]["file"])
    ds = gdal.Open(str(out / "dsm.tif"))
    far = str(tmp_path / "far.tif")  # a DSM 100 km away
    gt = list(ds.GetGeoTransform())
    gt[0] += 1e5
    write_geotiff(far, ds.ReadAsArray(), geotransform=gt, wkt=ds.GetProjection(), nodata=-9999.0)
    with pytest.raises(EngineError, match="does not cover the view"):
        orthorectify(view, str(tmp_path / "a.tif"), dsm=far)
    bare = str(tmp_path / "bare.tif")  # a DSM without a CRS
    write_geotiff(bare, ds.ReadAsArray(), geotransform=ds.GetGeoTransform())
    with pytest.raises(EngineError, match="bare.tif: it has no CRS"):
        orthorectify(view, str(tmp_path / "b.tif"), dsm=bare)
    local = str(tmp_path / "local.tif")  # a DSM in a CRS no datum ties to the Earth
    write_geotiff(local, ds.ReadAsArray(), geotransform=ds.GetGeoTransform(),
                  wkt='LOCAL_CS["site grid",UNIT["metre",1]]')
    with pytest.raises(EngineError, match="local.tif: its CRS 'site grid' has no datum"):
        orthorectify(view, str(tmp_path / "f.tif"), dsm=local)
    plain = str(tmp_path / "plain.tif")  # a view without RPC
    write_geotiff(plain, np.zeros((10, 10), np.uint16))
    with pytest.raises(EngineError, match="plain.tif"):
        orthorectify(plain, str(tmp_path / "c.tif"))
    with pytest.raises(EngineError, match="CRS 'EPSG:999999' is unknown"):
        orthorectify(view, str(tmp_path / "d.tif"), settings=OrthoSettings(crs="EPSG:999999"))
    with pytest.raises(EngineError, match="projected CRS"):
        orthorectify(view, str(tmp_path / "e.tif"), settings=OrthoSettings(crs=4326))
    assert not list(tmp_path.glob("[a-f].tif*"))


def test_the_geolocation_of_gdals_rpc_warp_on_a_real_view(real_images, tmp_path):
    """GDAL's warp (-rpc -to RPC_DEM) and ours on the same grid and DSM: GDAL reports pixels with
    (0, 0) at the top-left corner, the RPC convention at the top-left pixel's centre; both
    sample the same ground point, so the two orthoimages coincide."""
    from tcsatmvs.engine.rpc.geodesy import utm_epsg

    img = str(real_images[0])
    rpc = RPCModel.from_file(img)
    ring = rpc.footprint(rpc.height_off)
    epsg = utm_epsg(float(ring[:, 0].mean()), float(ring[:, 1].mean()))
    x, y = Transformer.from_crs("EPSG:4326", f"EPSG:{epsg}", always_xy=True).transform(ring[:, 0], ring[:, 1])
    x0, y1 = np.floor(np.min(x) - 100), np.ceil(np.max(y) + 100)
    cols, rows = int((np.max(x) + 100 - x0) / 2), int((y1 - np.min(y) + 100) / 2)
    cc, rr = np.meshgrid(np.arange(cols) + 0.5, np.arange(rows) + 0.5)
    gx, gy = 2 * cc - cols, rows - 2 * rr  # metres from the grid's centre
    relief = rpc.height_off + 40 * np.sin(gx / 150) + 30 * np.cos(gy / 110) + 0.05 * gx  # smooth: nothing hidden
    dsm = str(tmp_path / "dsm.tif")
    write_geotiff(dsm, relief.astype(np.float32), geotransform=(x0, 2.0, 0, y1, 0, -2.0), epsg=epsg, nodata=-9999.0)
    s = orthorectify(img, str(tmp_path / "ours.tif"), dsm, OrthoSettings(resolution=0.5))
    gt, (w, h) = s.geotransform, s.size
    subprocess.run(["gdalwarp", "-q", "-rpc", "-to", f"RPC_DEM={dsm}", "-t_srs", f"EPSG:{epsg}", "-te", str(gt[0]),
                    str(gt[3] - h * 0.5), str(gt[0] + w * 0.5), str(gt[3]), "-ts", str(w), str(h), "-r", "bilinear",
                    "-dstnodata", "0", img, str(tmp_path / "gdal.tif")], check=True)
    a = gdal.Open(str(tmp_path / "ours.tif")).ReadAsArray().astype(np.float64)
    b = gdal.Open(str(tmp_path / "gdal.tif")).ReadAsArray().astype(np.float64)
    assert s.hidden_cells == 0 and ((a > 0) == (b > 0)).mean() >= 0.999
    ok = (a > 0) & (b > 0)
    ok = ndimage.binary_erosion(ok, iterations=3)
    gy_, gx_ = np.gradient(a)
    jac = np.stack([gx_[ok], gy_[ok]], 1)
    shift = np.linalg.lstsq(jac, (b - a)[ok], rcond=None)[0]
    assert np.abs(shift).max() <= 0.1, shift


def test_a_canceled_orthorectification_leaves_nothing(scene, tmp_path):
    out, meta = scene
    calls = []

    def canceled():
        calls.append(1)
        return len(calls) > 1  # after the first tile's check

    with pytest.raises(InterruptedError):
        orthorectify(str(out / meta["view"][0]["file"]), str(tmp_path / "o.tif"), str(out / "dsm.tif"),
                     OrthoSettings(resolution=RES / 4, max_memory_gb=0.01), progress=Progress(is_canceled=canceled))
    assert len(calls) > 1 and not list(tmp_path.iterdir())
