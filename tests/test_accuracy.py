"""DSM accuracy: known answers for every metric, the recovered shift, and clean errors."""
import json
import math

import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.accuracy import EvaluationSettings, evaluate_dsm, height_metrics, heightmap_metrics, write_report
from tcsatmvs.engine.errors import MetricsError
from tcsatmvs.engine.geotiff import write_geotiff

gdal.UseExceptions()
EPSG = 32650
X0, Y0 = 500_000.0, 3_380_000.0


def surface(x, y):
    """A smooth analytic landscape (m) with slopes in every direction."""
    return (200.0 + 30.0 * np.sin(x / 180.0) * np.cos(y / 140.0) + 12.0 * np.cos((x + y) / 75.0)
            + 0.02 * (x - X0))


def grid_xy(cell, size, x0=X0, y0=Y0):
    c = np.arange(size[1]) + 0.5
    r = np.arange(size[0]) + 0.5
    return np.meshgrid(x0 + c * cell, y0 - r * cell)


def write(path, z, cell, x0=X0, y0=Y0, epsg=EPSG, nodata=-9999.0):
    z = np.where(np.isfinite(z), z, nodata).astype(np.float32)
    write_geotiff(str(path), z, geotransform=(x0, cell, 0, y0, 0, -cell), epsg=epsg, nodata=nodata)
    return str(path)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    d = tmp_path_factory.mktemp("acc")
    x, y = grid_xy(2.0, (500, 500))
    return d, write(d / "ref.tif", surface(x, y), 2.0)


def test_metrics_of_planted_noise_and_holes(reference):
    folder, ref = reference
    x, y = grid_xy(2.0, (500, 500))
    rng = np.random.default_rng(0)
    bias, sigma = 0.3, 0.8
    z = surface(x, y) + rng.normal(bias, sigma, x.shape)
    holes = rng.random(x.shape) < 0.1
    z[holes] = np.nan
    dsm = write(folder / "noisy.tif", z, 2.0)
    ev = evaluate_dsm(dsm, ref, EvaluationSettings(coregister=False))
    s = ev.summary
    n = x.size
    assert s["reference_cells"] == n and s["valid_cells"] == np.count_nonzero(~holes)
    assert s["completeness"] == pytest.approx(1 - holes.mean(), abs=1e-12)
    assert s["bias"] == pytest.approx(bias, abs=0.01)
    assert s["median"] == pytest.approx(bias, abs=0.01)
    assert s["std"] == pytest.approx(sigma, rel=0.01)
    assert s["nmad"] == pytest.approx(sigma, rel=0.02)
    assert s["rmse"] == pytest.approx(math.hypot(bias, sigma), rel=0.01)
    # E|N(b, σ)| and the shares below 2.5 / 7.5 m for a normal distribution
    def phi(t):
        return 0.5 * (1 + math.erf(t / math.sqrt(2)))
    mae = sigma * math.sqrt(2 / math.pi) * math.exp(-bias**2 / (2 * sigma**2)) + bias * (1 - 2 * phi(-bias / sigma))
    assert s["mae"] == pytest.approx(mae, rel=0.01)
    def within(a):
        return phi((a - bias) / sigma) - phi((-a - bias) / sigma)
    assert s["within_2_5m"] == pytest.approx(within(2.5), abs=0.002)
    assert s["within_7_5m"] == pytest.approx(1.0, abs=1e-6)
    assert s["share_below_2m"] == pytest.approx(within(2.0), abs=0.003)
    assert s["le90"] == pytest.approx(np.quantile(np.abs(rng.normal(bias, sigma, 10**6)), 0.9), rel=0.02)
    assert s["max_abs_error"] > 3 * sigma


def test_nuth_kaab_recovers_a_known_shift(reference):
    folder, ref = reference
    tx, ty, tz = 3.0, -2.0, 1.5  # the DSM is the reference moved 1.5 cells east, 1 cell south, 1.5 m up
    x, y = grid_xy(2.0, (500, 500))
    z = surface(x - tx, y - ty) + tz + np.random.default_rng(1).normal(0, 0.3, x.shape)
    dsm = write(folder / "shifted.tif", z, 2.0)
    ev = evaluate_dsm(dsm, ref, EvaluationSettings(coregister=True))
    sh = ev.summary["shift"]
    assert sh["converged"]
    assert sh["dx"] == pytest.approx(-tx, abs=0.2)   # within 0.1 cell
    assert sh["dy"] == pytest.approx(-ty, abs=0.2)
    assert sh["dz"] == pytest.approx(-tz, abs=0.1)
    raw, co = ev.summary, ev.summary["coregistered"]
    assert co["rmse"] < 0.45 < raw["rmse"]
    assert abs(co["bias"]) < 0.05 and abs(raw["bias"] - tz) < 0.3


def test_other_cell_size_and_crs(reference, tmp_path):
    folder, ref = reference
    # the DSM in geographic coordinates at about 2.5 m, heights from the same surface
    from pyproj import Transformer

    to_geo = Transformer.from_crs(f"EPSG:{EPSG}", "EPSG:4326", always_xy=True)
    to_utm = Transformer.from_crs("EPSG:4326", f"EPSG:{EPSG}", always_xy=True)
    lon0, lat0 = to_geo.transform(X0 + 100, Y0 - 100)
    lon1, lat1 = to_geo.transform(X0 + 900, Y0 - 900)
    cell = 2.5 / 111_000
    cols, rows = int((lon1 - lon0) / cell), int((lat0 - lat1) / cell)
    lon, lat = np.meshgrid(lon0 + (np.arange(cols) + 0.5) * cell, lat0 - (np.arange(rows) + 0.5) * cell)
    e, n = to_utm.transform(lon, lat)
    dsm = str(tmp_path / "geo.tif")
    write_geotiff(dsm, surface(e, n).astype(np.float32), geotransform=(lon0, cell, 0, lat0, 0, -cell),
                  epsg=4326, nodata=-9999.0)
    ev = evaluate_dsm(dsm, ref, EvaluationSettings(coregister=False))  # the reference resampled onto the DSM's grid
    assert ev.summary["valid_cells"] > 0.9 * rows * cols
    assert abs(ev.summary["bias"]) < 0.05 and ev.summary["rmse"] < 0.1
    ev2 = evaluate_dsm(dsm, ref, EvaluationSettings(coregister=False, grid="reference"))
    assert ev2.summary["provenance"]["evaluation_cell_m"] == [2.0, 2.0]
    assert ev2.summary["rmse"] < 0.1
    # completeness on the reference grid: the DSM covers only part of the reference
    assert ev2.summary["completeness"] == pytest.approx((800 / 1000) ** 2, abs=0.03)


def test_per_class_and_slope_blocks(reference, tmp_path):
    folder, ref = reference
    x, y = grid_xy(2.0, (500, 500))
    classes = np.where(x < X0 + 500, 1, 2).astype(np.uint8)
    rng = np.random.default_rng(2)
    z = surface(x, y) + np.where(classes == 1, rng.normal(0, 0.5, x.shape), rng.normal(2.0, 1.5, x.shape))
    dsm = write(tmp_path / "cls_dsm.tif", z, 2.0)
    cls = str(tmp_path / "classes.tif")
    write_geotiff(cls, classes, geotransform=(X0, 2.0, 0, Y0, 0, -2.0), epsg=EPSG, nodata=0)
    ev = evaluate_dsm(dsm, ref, EvaluationSettings(classes=cls, class_names={1: "open", 2: "trees"}, coregister=False))
    c = ev.summary["classes"]
    assert set(c) == {"open", "trees"}
    assert c["open"]["rmse"] == pytest.approx(0.5, rel=0.03)
    assert c["trees"]["bias"] == pytest.approx(2.0, abs=0.03)
    assert c["trees"]["std"] == pytest.approx(1.5, rel=0.03)
    bins = ev.summary["slope_bins"]
    assert sum(b["valid_cells"] for b in bins) == ev.summary["valid_cells"]


def test_report_files(reference, tmp_path):
    folder, ref = reference
    x, y = grid_xy(2.0, (500, 500))
    z = surface(x - 2.0, y) + np.random.default_rng(3).normal(0, 0.4, x.shape)
    z[:50, :50] = np.nan
    dsm = write(tmp_path / "d.tif", z, 2.0)
    ev = evaluate_dsm(dsm, ref)
    paths = {k: str(tmp_path / f"report.{k}") for k in ("html", "json")}
    diff = str(tmp_path / "diff.tif")
    write_report(ev, paths["html"], paths["json"], diff)
    data = json.loads(open(paths["json"]).read())
    for key in ("mae", "rmse", "within_2_5m", "within_7_5m", "completeness", "bias", "median", "std",
                "nmad", "le90", "max_abs_error", "valid_cells", "reference_cells"):
        assert key in data and key in data["coregistered"], key
    assert set(data["shift"]) >= {"dx", "dy", "dz"}
    assert 0 <= data["within_2_5m"] <= 1 and 0 <= data["completeness"] <= 1
    page = open(paths["html"]).read()
    assert page.count("data:image/png;base64,") == 4 and "Nuth &amp; Kääb" in page
    import re

    text = re.sub(r'data:image/png;base64,[A-Za-z0-9+/=]+', "", page)
    assert not re.search(r"\bnan\b", text, re.IGNORECASE)
    d = gdal.Open(diff)
    assert d.GetRasterBand(1).GetNoDataValue() == -9999.0
    arr = d.ReadAsArray()
    assert (arr[:50, :50] == -9999.0).all()


def test_errors_are_clear(reference, tmp_path):
    folder, ref = reference
    x, y = grid_xy(2.0, (50, 50), x0=X0 + 50_000)
    far = write(tmp_path / "far.tif", surface(x, y), 2.0, x0=X0 + 50_000)
    with pytest.raises(MetricsError, match="do not overlap|no valid cell"):
        evaluate_dsm(far, ref)
    nocrs = str(tmp_path / "nocrs.tif")
    ds = gdal.GetDriverByName("GTiff").Create(nocrs, 10, 10, 1, gdal.GDT_Float32)
    ds.SetGeoTransform((X0, 2, 0, Y0, 0, -2))
    ds = None
    with pytest.raises(MetricsError, match="nocrs.tif: the raster has no CRS"):
        evaluate_dsm(nocrs, ref)
    empty = write(tmp_path / "empty.tif", np.full((100, 100), np.nan), 2.0)
    with pytest.raises(MetricsError, match="empty.tif: no valid cell"):
        evaluate_dsm(empty, ref)
    with pytest.raises(MetricsError, match="missing.tif: file not found"):
        evaluate_dsm(str(tmp_path / "missing.tif"), ref)


def test_empty_comparison_gives_none_not_nan():
    m = height_metrics(np.full((3, 3), np.nan), np.ones((3, 3)))
    assert m["valid_cells"] == 0 and m["mae"] is None and m["completeness"] == 0.0
    json.dumps(m, allow_nan=False)


def test_heightmap_metrics():
    truth = np.full((10, 10), 100.0)
    pred = truth + np.linspace(-4, 4, 100).reshape(10, 10)
    valid = np.ones((10, 10), bool)
    valid[0] = False
    m = heightmap_metrics(pred, truth, valid)
    d = (pred - truth)[valid]
    assert m["mae"] == pytest.approx(np.abs(d).mean()) and m["valid_cells"] == 90
    assert m["within_2_5m"] == pytest.approx(np.mean(np.abs(d) < 2.5))


def test_geoid_heights(reference, tmp_path):
    folder, ref = reference
    x, y = grid_xy(2.0, (500, 500))
    dsm = write(tmp_path / "same.tif", surface(x, y), 2.0)
    try:
        ev = evaluate_dsm(dsm, ref, EvaluationSettings(coregister=False, reference_vertical="egm96"))
    except MetricsError as exc:
        assert "EGM96 geoid grid is not available" in str(exc)
        pytest.skip("EGM96 grid not installed")
    # ellipsoidal = geoid height + N; near 30.5 N 117 E the EGM96 undulation N is negative, so
    # the (ellipsoidal) DSM lies above the converted reference by −N, the same everywhere
    assert 0 < ev.summary["bias"] < 20
    assert ev.summary["std"] < 0.05


def test_region_restricts_the_evaluation(reference, tmp_path):
    folder, ref = reference
    x, y = grid_xy(2.0, (500, 500))
    z = surface(x, y) + np.where(x < X0 + 500, 0.0, 5.0)  # the east half is 5 m off
    dsm = write(tmp_path / "half.tif", z, 2.0)
    region = str(tmp_path / "region.tif")
    write_geotiff(region, np.where(x < X0 + 500, 3, 1).astype(np.uint8),
                  geotransform=(X0, 2.0, 0, Y0, 0, -2.0), epsg=EPSG, nodata=255)
    ev = evaluate_dsm(dsm, ref, EvaluationSettings(coregister=False, region=region, region_min=3))
    assert ev.summary["rmse"] < 1e-4 and ev.summary["reference_cells"] == 250 * 500
    assert evaluate_dsm(dsm, ref, EvaluationSettings(coregister=False)).summary["rmse"] > 3


def test_strips_give_the_whole_grids_figures(reference, tmp_path, monkeypatch):
    """Read in strips of 16 rows, with the order statistics refined over several passes, the
    figures (raw, per class, per slope bin, co-registered) are those of the same formulas on the
    whole grids in memory, and the difference raster is the whole one."""
    from tcsatmvs.engine.accuracy import apply_shift, nuth_kaab, streamed
    from tcsatmvs.engine.accuracy.coregister import gradients
    from tcsatmvs.engine.accuracy.metrics import by_class, by_slope
    from tcsatmvs.engine.accuracy.staged import BYTES_PER_CELL, STRIP_SHARE

    monkeypatch.setattr(streamed, "MIN_COLLECT", 500)
    folder, ref = reference
    x, y = grid_xy(2.0, (500, 500))
    rng = np.random.default_rng(5)
    z = surface(x - 1.3, y + 0.7) + 0.4 + rng.normal(0, 0.5, x.shape)   # shifted, biased, noisy
    z[rng.random(x.shape) < 0.05] = np.nan
    z[100:140, 200:260] += 8.0                                          # a building
    dsm = write(tmp_path / "dsm.tif", z, 2.0)
    cls = np.where(x < X0 + 500, 1, 2).astype(np.float32)
    classes = write(tmp_path / "cls.tif", cls, 2.0, nodata=0)
    gb = 16 * 500 * BYTES_PER_CELL / STRIP_SHARE / 1024**3  # strips of 16 rows
    settings = EvaluationSettings(classes=classes, class_names={1: "west"}, max_memory_gb=gb)
    ev = evaluate_dsm(dsm, ref, settings)
    assert ev.staged.rows_per_strip == 16
    est = gdal.Open(dsm).ReadAsArray().astype(np.float32)
    est[est == -9999] = np.nan
    r = gdal.Open(ref).ReadAsArray().astype(np.float32)
    tan_slope, aspect = gradients(r, (2.0, 2.0))
    slope = np.degrees(np.arctan(tan_slope)).astype(np.float32)
    c = cls.astype(np.int32)
    shift = nuth_kaab(est, r, (2.0, 2.0), tan_slope=tan_slope, aspect=aspect)
    moved = apply_shift(est, shift, (2.0, 2.0))
    s = ev.summary
    assert s["shift"] == pytest.approx(shift.as_dict(), rel=1e-9, abs=1e-9)

    def same(got, want):
        for k, v in want.items():
            if isinstance(v, float):
                assert got[k] == pytest.approx(v, rel=1e-6, abs=1e-7), k
            else:
                assert got[k] == v, k

    for block, e in ((s, est), (s["coregistered"], moved)):
        same(block, height_metrics(e, r))
        for got, want in zip(block["slope_bins"], by_slope(e, r, slope)):
            same(got, want)
        want = by_class(e, r, c, {1: "west"})
        assert set(block["classes"]) == set(want) == {"west", "2"}
        for name in want:
            same(block["classes"][name], want[name])
    write_report(ev, difference_path=str(tmp_path / "diff.tif"))
    diff = gdal.Open(str(tmp_path / "diff.tif")).ReadAsArray()
    want = np.where(np.isfinite(moved - r), moved - r, -9999.0).astype(np.float32)
    np.testing.assert_allclose(diff, want, atol=1e-5)
