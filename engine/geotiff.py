"""Writing rasters atomically: GeoTIFFs (tiled, DEFLATE, nodata, overviews) and PNGs; GeoTIFFs
written and read window by window, for rasters larger than memory."""
from __future__ import annotations

import contextlib
import os
from typing import Callable, Iterator, Optional

import numpy as np

from .atomic import atomic_output
from .errors import EngineError

_GDAL_TYPES = {
    np.dtype(np.uint8): 1, np.dtype(np.uint16): 2, np.dtype(np.int16): 3,
    np.dtype(np.uint32): 4, np.dtype(np.int32): 5, np.dtype(np.float32): 6, np.dtype(np.float64): 7,
}


def open_dataset(path: str, error: type = EngineError, label: str = ""):
    """GDAL's dataset of ``path``, or ``error`` (an :class:`..errors.EngineError` class) whose
    message names the file (after ``label``, e.g. "DSM"): not found, or what GDAL says of it."""
    from osgeo import gdal

    gdal.UseExceptions()
    name = f"{label} {path}" if label else str(path)
    if not os.path.exists(path) and not str(path).startswith("/vsi"):
        raise error(f"{name}: file not found")
    try:
        return gdal.Open(str(path))
    except RuntimeError as exc:
        raise error(f"{name}: GDAL cannot open it ({str(exc).strip()})") from None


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

@contextlib.contextmanager
def geotiff_writer(path: str, width: int, height: int, rpc: Optional[dict] = None, nodata: Optional[float] = None,
                   geotransform: Optional[tuple] = None, wkt: Optional[str] = None,
                   atomic: bool = True, overviews: bool = False, bands: int = 1,
                   dtype=np.float32, unit: Optional[str] = None, description: Optional[str] = None,
                   compress: bool = True) -> Iterator[Callable[[np.ndarray, int, int], None]]:
    """A float32 single-band GeoTIFF (tiled, DEFLATE) written window by window: yields
    ``write(block, row0, col0)``; NaN in a block becomes ``nodata`` where one is given (else NaN is
    the nodata value). Complete or absent at ``path`` (``atomic``; a work file may be written in
    place). Windows never written read as nodata. ``overviews``: internal overviews (average)
    built once every window is written (GDAL reads the raster for them block by block).
    ``bands`` > 1: blocks are (bands, rows, cols); ``dtype``: any of :func:`write_geotiff`'s;
    ``unit`` ("metre") and ``description``: every band's unit type and description; ``compress``
    False: no DEFLATE (a work raster read many times)."""
    from osgeo import gdal

    gdal.UseExceptions()
    ctx = atomic_output(path) if atomic else contextlib.nullcontext(path)
    with ctx as target:
        dtype = np.dtype(dtype)
        opts = ["TILED=YES", "BIGTIFF=IF_SAFER"] + (
            ["COMPRESS=DEFLATE", f"PREDICTOR={3 if dtype.kind == 'f' else 2}"] if compress else [])
        if bands > 1:
            opts.append("INTERLEAVE=PIXEL" if dtype.itemsize == 1 else "INTERLEAVE=BAND")
        ds = gdal.GetDriverByName("GTiff").Create(target, int(width), int(height), int(bands), _GDAL_TYPES[dtype],
                                                  opts)
        if geotransform is not None:
            ds.SetGeoTransform(tuple(float(v) for v in geotransform))
        if wkt:
            ds.SetProjection(wkt)
        if rpc is not None:
            ds.SetMetadata(rpc, "RPC")
        targets = [ds.GetRasterBand(b + 1) for b in range(int(bands))]
        for band in targets:
            if unit:
                band.SetUnitType(unit)
            if description:
                band.SetDescription(description)
            # unwritten (sparse) blocks read as the nodata value: NaN for a float work raster
            if nodata is not None or dtype.kind == "f":
                band.SetNoDataValue(float("nan") if nodata is None else float(nodata))

        def write(block: np.ndarray, row0: int, col0: int = 0) -> None:
            block = np.asarray(block)
            if dtype.kind == "f":
                block = block.astype(dtype, copy=False)
                if nodata is not None:
                    block = np.where(np.isfinite(block), block, dtype.type(nodata))
            layers = block[None] if block.ndim == 2 else block
            for band, layer in zip(targets, layers):
                band.WriteArray(layer.astype(dtype, copy=False), int(col0), int(row0))

        try:
            yield write
            if overviews:
                factors = [f for f in (2, 4, 8, 16, 32) if min(int(width), int(height)) // f >= 64]
                if factors:
                    ds.BuildOverviews("AVERAGE", factors)
            ds.FlushCache()
        finally:
            targets = band = None
            ds = None


@contextlib.contextmanager
def gdal_cache_limit(max_bytes: int) -> Iterator[None]:
    """GDAL's raster block cache held to at most ``max_bytes`` inside the block (its default is 5 %
    of the machine's memory, which a memory bound must count), then restored."""
    from osgeo import gdal

    before = gdal.GetCacheMax()
    gdal.SetCacheMax(int(min(before, max(16 * 1024**2, max_bytes))))
    try:
        yield
    finally:
        gdal.SetCacheMax(before)


def blocks(rows: int, cols: int, side: int) -> Iterator[tuple[int, int, int, int]]:
    """(r0, r1, c0, c1) of the square blocks (windows) covering a rows x cols raster, row by row."""
    for r0 in range(0, rows, side):
        for c0 in range(0, cols, side):
            yield r0, min(rows, r0 + side), c0, min(cols, c0 + side)


def read_window(path: str, row0: int, row1: int, col0: int = 0, col1: Optional[int] = None,
                dtype=np.float32) -> np.ndarray:
    """Rows [row0, row1) and columns [col0, col1) of band 1 as ``dtype`` (float32 by default),
    nodata as NaN for a float ``dtype`` (the window clipped to the raster)."""
    from osgeo import gdal

    gdal.UseExceptions()
    ds = gdal.Open(path)
    band = ds.GetRasterBand(1)
    col1 = ds.RasterXSize if col1 is None else min(int(col1), ds.RasterXSize)
    row0, col0, row1 = max(0, int(row0)), max(0, int(col0)), min(int(row1), ds.RasterYSize)
    a = band.ReadAsArray(col0, row0, col1 - col0, row1 - row0).astype(dtype)
    nodata = band.GetNoDataValue()
    if np.dtype(dtype).kind == "f" and nodata is not None and not np.isnan(nodata):
        a[a == np.asarray(nodata, dtype)] = np.nan
    return a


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
