"""Writing rasters atomically: GeoTIFFs (tiled, DEFLATE, nodata, overviews) and PNGs."""
from __future__ import annotations

import os
from typing import Optional

import numpy as np

from .atomic import atomic_output

_GDAL_TYPES = {
    np.dtype(np.uint8): 1, np.dtype(np.uint16): 2, np.dtype(np.int16): 3,
    np.dtype(np.int32): 5, np.dtype(np.float32): 6, np.dtype(np.float64): 7,
}


def write_geotiff(
    path: str,
    array: np.ndarray,
    geotransform: Optional[tuple] = None,
    epsg: Optional[int] = None,
    rpc: Optional[dict] = None,
    nodata: Optional[float] = None,
    overviews: bool = False,
    predictor: Optional[int] = None,
    wkt: Optional[str] = None,
) -> None:
    """Write a single-band GeoTIFF to ``path`` through a temporary file and a rename.

    Args:
        array: (rows, cols) of uint8, uint16, int16, int32, float32 or float64.
        geotransform: GDAL geotransform (map geometry) or None (image geometry).
        epsg: CRS of the geotransform (or ``wkt``, its WKT).
        rpc: GDAL ``RPC`` metadata dictionary to store in the TIFF RPC tag.
        nodata: nodata value; overviews: build internal overviews (average).
    """
    from osgeo import gdal, osr

    gdal.UseExceptions()
    array = np.asarray(array)
    if array.dtype not in _GDAL_TYPES:
        raise TypeError(f"unsupported raster dtype {array.dtype}")
    with atomic_output(path) as tmp:
        pred = predictor or (3 if array.dtype.kind == "f" else 2)
        opts = ["TILED=YES", "COMPRESS=DEFLATE", f"PREDICTOR={pred}", "BIGTIFF=IF_SAFER"]
        ds = gdal.GetDriverByName("GTiff").Create(tmp, array.shape[1], array.shape[0], 1,
                                                  _GDAL_TYPES[array.dtype], opts)
        if geotransform is not None:
            ds.SetGeoTransform(tuple(float(v) for v in geotransform))
        if epsg is not None:
            srs = osr.SpatialReference()
            srs.ImportFromEPSG(int(epsg))
            ds.SetProjection(srs.ExportToWkt())
        elif wkt:
            ds.SetProjection(wkt)
        if rpc is not None:
            ds.SetMetadata(rpc, "RPC")
        band = ds.GetRasterBand(1)
        if nodata is not None:
            band.SetNoDataValue(float(nodata))
        band.WriteArray(array)
        if overviews:
            factors = [f for f in (2, 4, 8, 16, 32) if min(array.shape) // f >= 64]
            if factors:
                ds.BuildOverviews("AVERAGE", factors)
        ds.FlushCache()
        ds = None

def write_png(path: str, array: np.ndarray) -> None:
    """Write a (rows, cols) or (rows, cols, 3) uint8 array as PNG, atomically."""
    from osgeo import gdal

    gdal.UseExceptions()
    a = np.asarray(array, dtype=np.uint8)
    bands = 1 if a.ndim == 2 else a.shape[2]
    mem = gdal.GetDriverByName("MEM").Create("", a.shape[1], a.shape[0], bands, gdal.GDT_Byte)
    for b in range(bands):
        mem.GetRasterBand(b + 1).WriteArray(a if a.ndim == 2 else a[:, :, b])
    with atomic_output(path) as tmp:
        gdal.GetDriverByName("PNG").CreateCopy(tmp, mem)
        mem = None
    if os.path.exists(path + ".aux.xml"):
        os.unlink(path + ".aux.xml")  # PNGs carry no metadata worth keeping
