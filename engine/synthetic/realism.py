"""What makes real satellite views hard, as options of a synthetic scene.

``Realism`` switches every effect on its own (a zero or False turns it off); ``"ideal"`` is all
off (the scenes of generator version 2, byte for byte), ``"real"`` the defaults below, each a
size taken from what is published for Pléiades and ZY-3 products, or stated as our choice
(README, "Synthetic scenes"; docs/synthetic-scenes.md):

- pointing errors: the RPC delivered with a view differs from its true camera by a bias in image
  space, a shift (σ ``pointing_shift_px`` per axis) and an affine part (σ ``pointing_affine_px``
  at the image's edges), as Grodecki & Dial (2003) model delivered RPCs;
- time between views: a same-pass set (seconds apart, one sun) or ``multi_date`` (the sun's
  azimuth and elevation differ per view, shadows move, vegetation and fields change albedo,
  water its brightness);
- a non-Lambertian surface (``non_lambertian``): Minnaert's law per class (vegetation and soil
  brighten towards the limb) and a specular lobe on water and roofs, so a surface point's
  brightness depends on the view;
- the detector (``detector_mtf``): the radiance integrated over the detector's footprint and an
  optics PSF before sampling (MTF about 0.2 at the detector's Nyquist, aliasing left in), then
  the product's MTF restoration (``mtfc_gain``, a sharpening that amplifies noise);
- the product's resampling (``native_gsd_ratio``): Pléiades delivers 0.5 m pixels from a 0.7 m
  detector, so the footprint, the PSF and the noise's correlation span 1.4 product pixels (1: the
  product keeps the detector's sampling, as ZY-3's);
- detector non-uniformity (``stripes_percent``): a gain and offset per column (pushbroom
  detectors), after radiometric calibration;
- attitude jitter (``jitter_px``): the line of sight oscillates with the row (periods of tens to
  hundreds of rows), which no RPC follows;
- saturation (``saturation``): 12-bit digital numbers (Pléiades'), bright roofs and glints clip
  at 4095;
- compression (``jpeg2000_bpp``): the view is encoded in JPEG 2000 at that rate (bits per
  pixel) through GDAL's JP2OpenJPEG driver and decoded again, as a delivered product is.
"""
from __future__ import annotations

import dataclasses
from typing import Union

from ..errors import SceneError

#: what ``realism`` accepts by name
REALISMS = ("ideal", "real")
#: the largest sizes accepted (beyond them the views are no longer satellite-like)
LIMITS = {"pointing_shift_px": (0.0, 20.0), "pointing_affine_px": (0.0, 5.0), "mtfc_gain": (0.0, 3.0),
          "native_gsd_ratio": (1.0, 4.0), "stripes_percent": (0.0, 10.0), "jitter_px": (0.0, 5.0),
          "jpeg2000_bpp": (0.0, 16.0)}


@dataclasses.dataclass(frozen=True)
class Realism:
    """Which effects a scene has and how strong (see the module's docstring); pixels, percent,
    bits per pixel."""

    pointing_shift_px: float = 1.0
    pointing_affine_px: float = 0.1
    multi_date: bool = False
    non_lambertian: bool = True
    detector_mtf: bool = True
    mtfc_gain: float = 0.6
    native_gsd_ratio: float = 1.4
    stripes_percent: float = 0.3
    jitter_px: float = 0.15
    saturation: bool = True
    jpeg2000_bpp: float = 2.5

    def __post_init__(self) -> None:
        for name, (low, top) in LIMITS.items():
            value = getattr(self, name)
            if not (low <= float(value) <= top):
                raise SceneError(f"realism: {name} must be between {low:g} and {top:g}; got {value!r}")
        if 0.0 < self.jpeg2000_bpp < 0.1:
            raise SceneError(f"realism: jpeg2000_bpp must be 0 (no compression) or at least 0.1; "
                             f"got {self.jpeg2000_bpp!r}")

    @classmethod
    def ideal(cls) -> "Realism":
        """Every effect off: exact RPCs, one sun, Lambertian, a Gaussian PSF, no compression."""
        return cls(0.0, 0.0, False, False, False, 0.0, 1.0, 0.0, 0.0, False, 0.0)

    @property
    def is_ideal(self) -> bool:
        return self == Realism.ideal()

    @property
    def view_dependent(self) -> bool:
        """Whether each view needs its own radiance (its sun or its viewing direction)."""
        return self.multi_date or self.non_lambertian

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def resolve(realism: Union[str, Realism, dict, None]) -> Realism:
    """``"ideal"``, ``"real"``, a :class:`Realism`, or a dict of its fields (the others default to
    "real")."""
    if realism is None or realism == "ideal":
        return Realism.ideal()
    if realism == "real":
        return Realism()
    if isinstance(realism, Realism):
        return realism
    if isinstance(realism, dict):
        unknown = sorted(set(realism) - {f.name for f in dataclasses.fields(Realism)})
        if unknown:
            raise SceneError(f"realism: unknown effect {', '.join(unknown)}")
        return Realism(**realism)
    raise SceneError(f"realism must be one of {', '.join(REALISMS)} (or a Realism); got {realism!r}")
