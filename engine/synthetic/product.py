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
#: 12-bit products (Pléiades, SPOT 6/7, WorldView): the largest digital number
DN_MAX_12BIT = 4095
#: optics PSF of a realistic detector (σ, pixels) applied on the world grid with the pixel's
#: footprint before sampling: MTF about 0.2 at Nyquist, with aliasing left in
OPTICS_SIGMA_PX = 0.3
#: the σ (pixels) of the low-pass the MTF restoration subtracts (an unsharp mask)
MTFC_SIGMA_PX = 1.0


def detector_prefilter(radiance: np.ndarray, cells_per_pixel: float) -> np.ndarray:
    """The world-grid radiance integrated over a pixel's footprint (a box of one pixel, two cells,
    as [¼, ½, ¼]) and blurred by the optics, before the views sample it (float32)."""
    out = ndimage.gaussian_filter(radiance, OPTICS_SIGMA_PX * cells_per_pixel)
    box = np.array([0.25, 0.5, 0.25], np.float32)
    out = ndimage.convolve1d(out, box, axis=0, mode="nearest")
    return ndimage.convolve1d(out, box, axis=1, mode="nearest")


def sensor(radiance: np.ndarray, rng: np.random.Generator, realism: Realism) -> np.ndarray:
    """Digital numbers (uint16) of a view: PSF, photon and read noise, gain and offset; with the
    realistic effects the PSF is the detector's (applied before sampling, so none here), the
    product's MTF restoration, a gain and offset per detector column, 12-bit saturation."""
    blurred = radiance if realism.detector_mtf else ndimage.gaussian_filter(radiance, 0.5)
    full_well = FULL_WELL * float(rng.uniform(0.93, 1.07))  # electrons at radiance 1, per view
    electrons = np.clip(blurred, 0, None) * full_well
    noisy = electrons + rng.normal(0.0, 1.0, radiance.shape) * np.sqrt(electrons + READ_NOISE**2)
    offset = float(rng.uniform(80.0, 140.0))
    dn = noisy / E_PER_DN + offset
    if realism.is_ideal:
        return np.clip(np.round(dn), 0, 65535).astype(np.uint16)
    effects = np.random.default_rng(rng.integers(0, 2**63))  # the noise above stays as version 2's
    if realism.mtfc_gain > 0:  # restoration: amplifies the noise with the detail
        dn = dn + realism.mtfc_gain * (dn - ndimage.gaussian_filter(dn, MTFC_SIGMA_PX))
    if realism.stripes_percent > 0:  # per column: what the radiometric calibration leaves
        cols = dn.shape[1]
        gain = 1.0 + effects.normal(0.0, realism.stripes_percent / 100.0, cols)
        dn = (dn - offset) * gain[None, :] + offset + effects.normal(0.0, 0.5, cols)[None, :]
    top = DN_MAX_12BIT if realism.saturation else 65535
    return np.clip(np.round(dn), 0, top).astype(np.uint16)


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
