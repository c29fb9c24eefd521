"""The views' acquisition times: from the products' metadata into the summary, a warning for a multi-date set."""
import datetime

from helpers import write_dimap_product, write_til_product
from osgeo import gdal

from tcsatmvs.engine.acquisition import MAX_SPAN, acquisition_time, parse_time, time_span

UTC = datetime.timezone.utc


def test_times_parse_in_the_vendors_forms():
    assert parse_time("2013-06-29T06:51:03.250000Z") == datetime.datetime(2013, 6, 29, 6, 51, 3, 250000, UTC)
    assert parse_time("2013-04-17 10:36:55.4") == datetime.datetime(2013, 4, 17, 10, 36, 55, 400000, UTC)
    assert parse_time("2013:04:17 10:36:55") == datetime.datetime(2013, 4, 17, 10, 36, 55, tzinfo=UTC)  # TIFF
    assert parse_time("2013-04-17") == datetime.datetime(2013, 4, 17, tzinfo=UTC)
    assert parse_time("yesterday") is None and parse_time("2013-13-40") is None
    t = datetime.datetime(2020, 1, 1, tzinfo=UTC)
    assert time_span([t, None, t + MAX_SPAN]) == MAX_SPAN and time_span([t, None]) is None


def test_each_product_type_gives_its_time(real_images, tmp_path):
    """DIMAP's strip source, the .IMD through GDAL's IMAGERY domain, the TIFF DateTime tag; none
    from a GeoTIFF that carries no time."""
    tif = str(real_images[0])
    dim = write_dimap_product(str(tmp_path / "dimap"), tif)
    til = write_til_product(str(tmp_path / "dg"), tif)
    assert acquisition_time(dim) == (datetime.datetime(2013, 4, 17, 10, 36, 55, 400000, UTC),
                                     "DIMAP IMAGING_DATE IMAGING_TIME")
    assert acquisition_time(til) == (datetime.datetime(2013, 6, 29, 6, 51, 3, tzinfo=UTC),
                                     "IMAGERY ACQUISITIONDATETIME")
    assert acquisition_time(tif) == (None, None)
    tagged = str(tmp_path / "tagged.tif")
    gdal.Translate(tagged, tif, metadataOptions=["TIFFTAG_DATETIME=2013:06:29 06:37:14"])
    assert acquisition_time(tagged) == (datetime.datetime(2013, 6, 29, 6, 37, 14, tzinfo=UTC), "TIFFTAG_DATETIME")
    assert acquisition_time(str(tmp_path / "absent.tif")) == (None, None)


def test_the_summary_has_the_times_and_a_multi_date_set_is_warned(real_images, tmp_path):
    """The orientation stage records each view's time; views 73 days apart are warned, one pass is not."""
    from tcsatmvs.engine.pipeline.settings import OrientationSettings, RunSettings
    from tcsatmvs.engine.pipeline.stages import RunContext, orient
    from tcsatmvs.engine.progress import Progress

    a, b = (str(p) for p in real_images[:2])

    def run(second):  # each product in a folder of its own (GDAL deletes a product's files on overwriting one)
        lines = []
        ctx = RunContext(RunSettings(), str(tmp_path / "work"))
        first = write_dimap_product(str(tmp_path / f"p1_{len(list(tmp_path.iterdir()))}"), a)
        # the pair's heights given: the tie-point search for a range (tens of seconds here) is not this test's
        orient([first, second], OrientationSettings(adjust="none", height_range=(2200.0, 2450.0)), ctx,
               Progress(lambda f, m: lines.append(m)))
        return ctx.summary, [m for m in lines if m]

    s, lines = run(write_til_product(str(tmp_path / "p2"), b))
    times = sorted(v.acquired for v in s.views)
    assert times == ["2013-04-17T10:36:55.400000Z", "2013-06-29T06:51:03Z"]
    assert {v.acquired_from for v in s.views} == {"DIMAP IMAGING_DATE IMAGING_TIME", "IMAGERY ACQUISITIONDATETIME"}
    assert any(m.startswith("acquired: ") for m in lines)
    (warning,) = [m for m in lines if m.startswith("warning: ")]
    assert "72.8 days apart" in warning
    s, lines = run(write_til_product(str(tmp_path / "p3"), b, acquired="2013-04-17T10:37:40.0Z"))
    assert not [m for m in lines if m.startswith("warning: ")]
    assert s.to_dict()["views"][0]["acquired"].startswith("2013-04-17T10:3")


