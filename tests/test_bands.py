"""The band that is matched: a chosen band, the mean of a multispectral view's bands, a clear error."""
import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.errors import PipelineError
from tcsatmvs.engine.pipeline.settings import OrientationSettings
from tcsatmvs.engine.views import load_views


def _three_bands(src_path, path):
    """A 3-band float copy of a view with its RPC: its pixels × 1, × 2 and + 100 in bands 1–3."""
    src = gdal.Open(src_path)
    pixels = src.ReadAsArray().astype(np.float32)
    ds = gdal.GetDriverByName("GTiff").Create(path, src.RasterXSize, src.RasterYSize, 3, gdal.GDT_Float32)
    for b, arr in enumerate((pixels, 2 * pixels, pixels + 100), 1):
        ds.GetRasterBand(b).WriteArray(arr)
    ds.SetMetadata(src.GetMetadata("RPC"), "RPC")
    ds = None
    return pixels


@pytest.fixture(scope="module")
def three_bands(real_images, tmp_path_factory):
    """(the pair's first view as a 3-band image, the second likewise, the first's original
    pixels, the second view as delivered: 1 band)."""
    folder = tmp_path_factory.mktemp("bands")
    ms, ms2 = str(folder / "ms.tif"), str(folder / "ms2.tif")
    pixels = _three_bands(str(real_images[0]), ms)
    _three_bands(str(real_images[1]), ms2)
    return ms, ms2, pixels, str(real_images[1])


def test_the_chosen_band_or_the_mean_is_read(three_bands):
    ms, other, pixels, _ = three_bands
    for band, expected in ((1, pixels), (2, 2 * pixels), (3, pixels + 100), (0, (4 * pixels + 100) / 3)):
        view = load_views([ms, other], band)[0]
        assert view.band == band
        np.testing.assert_allclose(view.read(10, 20, 30, 40), expected[20:60, 10:40], rtol=1e-6)


def test_a_band_the_view_lacks_is_named(three_bands):
    ms, other, _, single = three_bands
    with pytest.raises(PipelineError, match=r"img_02\.tif: band 2 asked for, but it has 1 band\(s\)"):
        load_views([ms, single], 2)
    assert load_views([ms, single], 0)[1].band == 0  # the mean of one band is that band
    with pytest.raises(PipelineError, match=r"ms\.tif: band 4 asked for, but it has 3 band\(s\) \(1–3, or 0"):
        load_views([ms, other], 4)
    for bad in (-1, 1.5, True, "1"):
        with pytest.raises(PipelineError, match="band must be a whole number"):
            OrientationSettings(band=bad)


def test_the_summary_says_which_band_ran(three_bands, tmp_path):
    from tcsatmvs.engine.pipeline.settings import RunSettings
    from tcsatmvs.engine.pipeline.stages import RunContext, orient
    from tcsatmvs.engine.progress import Progress

    ms, other, _, _ = three_bands
    lines = []
    ctx = RunContext(RunSettings(), str(tmp_path))
    oriented = orient([ms, other],
                      OrientationSettings(adjust="none", band=0, height_range=(2200.0, 2450.0)), ctx,
                      Progress(lambda f, m: lines.append(m)))
    assert ctx.summary.band == 0 and ctx.summary.to_dict()["band"] == 0
    assert "matching the mean of each view's bands" in lines
    assert {v.band for v in oriented.views} == {0}
