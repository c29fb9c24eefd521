"""The network's heights at an off-nadir view's border, where for some planes no source sees the
ground (engine/network/warping.py variance_cost: such a plane must not be a perfect match)."""
import json

import numpy as np
import pytest
from osgeo import gdal

torch = pytest.importorskip("torch")

from tcsatmvs.engine.pipeline.matchers import MatcherSpec, NetworkMatcher, network_available  # noqa: E402
from tcsatmvs.engine.pipeline.tiled_matching import estimate_height_map  # noqa: E402
from tcsatmvs.engine.views import height_range, load_views  # noqa: E402


@pytest.mark.skipif(not network_available(), reason="the shipped weights are missing")
def test_off_nadir_border_heights_are_as_good_as_the_interior(mixed512):
    meta = json.loads((mixed512 / "scene.json").read_text())
    views = load_views([str(mixed512 / v["file"]) for v in meta["view"]])
    k = max(range(len(views)), key=lambda i: abs(meta["view"][i]["pitch_deg"]))  # off nadir
    assert abs(meta["view"][k]["pitch_deg"]) > 10
    h = estimate_height_map(views[k], [v for i, v in enumerate(views) if i != k],
                            height_range(views), NetworkMatcher(MatcherSpec("tcsatmvs", "cpu")))[0].height
    truth = gdal.Open(str(mixed512 / meta["view"][k]["height_map"])).ReadAsArray().astype(np.float64)
    err = np.abs(h - np.where(truth == meta["nodata"], np.nan, truth))
    interior = np.nanmean(err[32:-32, 32:-32])
    bands = {"top": err[:16], "bottom": err[-16:], "left": err[:, :16], "right": err[:, -16:]}
    # the interior is about 1.5 m; with the reference alone at variance 0 the band along which
    # the sources run out of image was about 58 m off (the others 2-3 m)
    for name, band in bands.items():
        assert np.isfinite(band).mean() > 0.9, name
        assert np.nanmean(band) < interior + 1.5, (name, np.nanmean(band), interior)
