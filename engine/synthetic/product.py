"""The sensor and the delivered product: optics and detector, noise, stripes, saturation, JPEG 2000.

``sensor`` turns a view's radiance (rows, cols; 1 = the full well of the reference exposure) into
digital numbers (uint16), deterministic for a given generator. Without any realistic effect it is
the Gaussian-PSF sensor of generator version 2, operation for operation.
"""
from __future__ import annotations

import numpy as np
from scipy import ndimage

from ..errors import SceneError
from .realism import Realism

#: electrons at radiance 1 (per view ±7 %), electrons per DN, read noise (electrons)
FULL_WELL = 24000.0
E_PER_DN = 4.0
READ_NOISE = 12.0
#: 12-bit products (Pléiades): the largest digital number
DN_MAX_12BIT = 4095
#: optics PSF of a realistic detector (σ, detector pixels) applied on the world grid with the
#: detector's footprint before sampling: MTF about 0.2 at its Nyquist, with aliasing left in
OPTICS_SIGMA_PX = 0.3
#: the σ (detector pixels) of the low-pass the MTF restoration subtracts (an unsharp mask)
MTFC_SIGMA_PX = 1.0


def facade_psf(radiance: np.ndarray, wall: np.ndarray, native_ratio: float) -> np.ndarray:
    """The view's radiance with the detector's PSF applied in image space where it sees walls
    (and a pixel around them): their windows are textured after the ray cast, so the world-grid
    prefilter never blurred them (float32, (rows, cols))."""
    blurred = _detector_psf(radiance, native_ratio)
    near_wall = ndimage.binary_dilation(wall, iterations=1)
    return np.where(near_wall, blurred, radiance).astype(np.float32)


def box_kernel(width: float) -> np.ndarray:
    """A centred box ``width`` grid cells wide, sampled on the grid (each tap the overlap of its
    cell with the box; 2 cells → [¼, ½, ¼]), summing to 1 (float32)."""
    half = width / 2.0
    k = np.arange(-int(np.ceil(half + 0.5)) + 1, int(np.ceil(half + 0.5)))
    w = np.clip(np.minimum(k + 0.5, half) - np.maximum(k - 0.5, -half), 0.0, None)
    return (w / w.sum()).astype(np.float32)


def detector_prefilter(radiance: np.ndarray, cells_per_pixel: float, native_ratio: float = 1.0) -> np.ndarray:
    """The world-grid radiance integrated over a detector pixel's footprint (``native_ratio``
    product pixels wide, a box) and blurred by the optics, before the views sample it (float32)."""
    return _detector_psf(radiance, cells_per_pixel * native_ratio)  # grid cells per detector pixel


def _detector_psf(image: np.ndarray, samples: float) -> np.ndarray:
    """``image`` blurred by the optics (σ OPTICS_SIGMA_PX detector pixels) and integrated over a
    detector pixel's footprint (a box), a detector pixel being ``samples`` samples of ``image``."""
    out = ndimage.gaussian_filter(image, OPTICS_SIGMA_PX * samples)
    box = box_kernel(samples)
    out = ndimage.convolve1d(out, box, axis=0, mode="nearest")
    return ndimage.convolve1d(out, box, axis=1, mode="nearest")


def sensor(radiance: np.ndarray, rng: np.random.Generator, realism: Realism) -> np.ndarray:
    """Digital numbers (uint16) of a view: PSF, photon and read noise, gain and offset; with the
    realistic effects the PSF is the detector's (applied before sampling, so none here), the
    product's MTF restoration, a gain and offset per detector column, 12-bit saturation."""
    blurred = radiance if realism.detector_mtf else ndimage.gaussian_filter(radiance, 0.5)
    full_well = FULL_WELL * float(rng.uniform(0.93, 1.07))  # electrons at radiance 1, per view
    electrons = np.clip(blurred, 0, None) * full_well
    noisy = electrons + _unit_noise(rng, radiance.shape, realism.native_gsd_ratio) * np.sqrt(electrons + READ_NOISE**2)
    offset = float(rng.uniform(80.0, 140.0))
    dn = noisy / E_PER_DN + offset
    if realism.is_ideal:
        return np.clip(np.round(dn), 0, 65535).astype(np.uint16)
    effects = np.random.default_rng(rng.integers(0, 2**63))  # the noise above stays as version 2's
    if realism.mtfc_gain > 0:  # restoration: amplifies the noise with the detail
        dn = dn + realism.mtfc_gain * (dn - ndimage.gaussian_filter(dn, MTFC_SIGMA_PX * realism.native_gsd_ratio))
    if realism.stripes_percent > 0:  # per column: what the radiometric calibration leaves
        cols = dn.shape[1]
        gain = 1.0 + effects.normal(0.0, realism.stripes_percent / 100.0, cols)
        dn = (dn - offset) * gain[None, :] + offset + effects.normal(0.0, 0.5, cols)[None, :]
    top = DN_MAX_12BIT if realism.saturation else 65535
    return np.clip(np.round(dn), 0, top).astype(np.uint16)


def _unit_noise(rng: np.random.Generator, shape: tuple[int, int], native_ratio: float) -> np.ndarray:
    """Unit white noise per detector pixel on the product's grid: drawn per product pixel when the
    product keeps the detector's sampling, else drawn on the detector's coarser grid and
    interpolated (cubic spline) as the product's resampling does, which correlates neighbours."""
    if native_ratio <= 1.0:
        return rng.normal(0.0, 1.0, shape)
    coarse = tuple(max(2, int(np.ceil(n / native_ratio)) + 1) for n in shape)
    noise = rng.normal(0.0, 1.0, coarse)
    rows = np.arange(shape[0]) / native_ratio
    cols = np.arange(shape[1]) / native_ratio
    return ndimage.map_coordinates(noise, np.meshgrid(rows, cols, indexing="ij"), order=3, mode="nearest")


def jpeg2000_roundtrip(dn: np.ndarray, bpp: float, top: int = 65535) -> tuple[np.ndarray, float]:
    """``dn`` (uint16) encoded in JPEG 2000 at ``bpp`` bits per pixel with GDAL's JP2OpenJPEG
    driver (irreversible 9/7 wavelet, as delivered products) and decoded, clipped to [0, top]
    (the product's range): (decoded uint16, the rate reached in bits per pixel)."""
    from osgeo import gdal

    driver = gdal.GetDriverByName("JP2OpenJPEG")
    if driver is None:
        raise SceneError("realism: jpeg2000_bpp needs GDAL's JP2OpenJPEG driver, which this GDAL lacks; "
                         "set jpeg2000_bpp=0 to skip the compression")
    rows, cols = dn.shape
    mem = gdal.GetDriverByName("MEM").Create("", cols, rows, 1, gdal.GDT_UInt16)
    mem.GetRasterBand(1).WriteArray(dn)
    path = f"/vsimem/tcsatmvs_jp2_{id(dn)}.jp2"
    quality = 100.0 * bpp / 16.0  # GDAL's QUALITY: percent of the uncompressed size
    try:
        encoded = driver.CreateCopy(path, mem, options=[f"QUALITY={quality:.4f}", "REVERSIBLE=NO",
                                                        "RESOLUTIONS=5", "BLOCKXSIZE=1024", "BLOCKYSIZE=1024"])
        del encoded  # closed: written
        size = gdal.VSIStatL(path).size
        ds = gdal.Open(path)
        decoded = np.clip(ds.GetRasterBand(1).ReadAsArray(), 0, top).astype(np.uint16)
        ds = None
    finally:
        gdal.Unlink(path)
    return decoded, 8.0 * size / (rows * cols)
