"""The pipeline on the real Pléiades triplet of ../shared/data (skipped where absent)."""
import numpy as np
import pytest
from osgeo import gdal

from tcsatmvs.engine.pipeline import FusionSettings, OrientationSettings, reconstruct_dsm
from tcsatmvs.engine.rpc import RPCModel

gdal.UseExceptions()


def crop_views(paths, out, size=256, margin=96):
    """Centre crops: the reference (img_02) and the others around its centre's projection."""
    ref = RPCModel.from_file(str(paths[1]))
    w, h = ref.image_size
    c0, r0 = (w - size) // 2, (h - size) // 2
    lon, lat = ref.localize(c0 + size / 2, r0 + size / 2, 200.0)
    crops = []
    for k, p in enumerate(paths):
        rpc = RPCModel.from_file(str(p))
        if k == 1:
            win = [c0, r0, size, size]
        else:
            c, r = rpc.project(lon, lat, 200.0)
            s = size + 2 * margin
            win = [int(c - s / 2), int(r - s / 2), s, s]
        dest = str(out / f"crop_{k}.tif")
        gdal.Translate(dest, str(p), srcWin=win)  # GDAL shifts the RPC offsets for the window
        crops.append(dest)
    return crops


@pytest.mark.slow
def test_views_agree_on_the_real_triplet(real_images, tmp_path):
    triplet = [p for p in real_images if p.parent.name == "pleiades_triplet"]
    if len(triplet) != 3:
        pytest.skip("the Pléiades triplet is not in ../shared/data")
    views = crop_views(sorted(triplet), tmp_path)
    s = reconstruct_dsm(views, str(tmp_path / "dsm.tif"), fusion=FusionSettings(resolution=1.0),
                        orientation=OrientationSettings(height_range=(50.0, 330.0)))
    assert s.reference.endswith("crop_1.tif")  # img_02 is the most nadir view
    # after fusion, most pixels of the reference pass the cross-view consistency check
    assert s.views[0].consistent > 0.6
    dsm = gdal.Open(str(tmp_path / "dsm.tif")).ReadAsArray()
    valid = dsm > -9999
    assert valid.mean() > 0.5
    assert 60.0 < np.median(dsm[valid]) < 320.0
