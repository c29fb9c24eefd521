"""How per-view height maps become one DSM: the fusion's settings as one typed, frozen object.

Each default lives here once; the pipeline, *Fuse height maps* and the algorithms' help take it
from here. Why each default is what it is: ``docs/pipeline.md``.
"""
from __future__ import annotations

import dataclasses
import numbers
from typing import Optional

from ..errors import PipelineError
from .rasterize import AGGREGATIONS

#: the DSM cell when none is given, in reference GSDs (5.25 m for ZY-3's 2.1 m)
RESOLUTION_GSD = 2.5
#: ground extent (m) of the height maps' median before the consistency filter: 1 (none) at
#: ZY-3's 2.1 m, 5 x 5 at Pléiades' 0.5 m (docs/pipeline.md)
MEDIAN_GROUND_M = 2.5


def median_for_gsd(gsd: float) -> int:
    """The height maps' median size: an odd number of pixels spanning about MEDIAN_GROUND_M on
    the ground (1 = none at ZY-3's 2.1 m; 5 at Pléiades' 0.5 m)."""
    from ..rpc.geodesy import odd_pixels_spanning

    return odd_pixels_spanning(MEDIAN_GROUND_M, gsd)


def whole_number(value, name: str, minimum: int) -> int:
    """``value`` as an int when it is a whole number ≥ ``minimum`` (numpy integers too)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < minimum:
        raise PipelineError(f"{name} must be a whole number ≥ {minimum}, got {value!r}")
    return int(value)


@dataclasses.dataclass(frozen=True)
class FusionSettings:
    """How per-view height maps become one DSM (paper section 2.5, MVSNet's fusion).

    Attributes:
        aggregation: "gaussian" (the points within a cell of the cell's centre, weighted by their
            distance to it: the surface at the centre, unbiased on slopes), "max" (as the paper),
            "median" or "mean" of the points in a cell (docs/pipeline.md, "Cell values").
        min_views: how many other views a pixel must agree with.
        median_size: a NaN-aware k x k median of the height maps before the consistency filter
            (odd; 1 = none; None = spanning :data:`MEDIAN_GROUND_M` at the reference's GSD).
        fill_holes_cells: interpolate nodata cells up to this many cells from valid ones
            (0 = none: a DSM is not interpolated unless asked).
        min_confidence: the photometric filter's threshold; None = the matcher's.
        max_reprojection_px: round trip through the other view within this many pixels …
        max_height_diff_m: … and its height within this many metres: the pixel agrees with it.
        rescue_max_sigma_gsd: with the network's σ maps, a pixel no other view agrees with is
            kept at its own height when its σ is at most this many GSDs (0 = never) …
        rescue_sigma_factor: … and no other view's height h_j lies beyond
            max(max_height_diff_m, rescue_sigma_factor · σ_j) of it (both chosen on the
            selection scene, seed 1910; docs/pipeline.md).
        resolution: the DSM cell (metres); None = :data:`RESOLUTION_GSD` x the reference view's
            GSD at its RPC's height offset.
        crs: the DSM's CRS ("EPSG:32650", WKT, ...); None = the UTM zone of the scene centre.
        vertical_datum: the heights of the DSM and the point cloud (:data:`..vertical.VERTICAL_DATUMS`):
            "ellipsoid" (WGS84 ellipsoidal heights, the RPCs'), "egm96" or "egm2008" (geoid
            heights); the products' CRS says which (:func:`..vertical.product_crs`).
    """

    aggregation: str = "gaussian"
    min_views: int = 1
    median_size: Optional[int] = None
    fill_holes_cells: int = 0
    min_confidence: Optional[float] = None
    max_reprojection_px: float = 1.0
    max_height_diff_m: float = 2.0
    rescue_max_sigma_gsd: float = 4.0
    rescue_sigma_factor: float = 1.5
    resolution: Optional[float] = None
    crs: Optional[str] = None
    vertical_datum: str = "ellipsoid"

    def __post_init__(self) -> None:
        from ..vertical import check_vertical_datum, horizontal_part

        check_vertical_datum(self.vertical_datum)
        if self.aggregation not in AGGREGATIONS:
            raise PipelineError(f"aggregation must be one of {', '.join(AGGREGATIONS)}; got {self.aggregation!r}")
        object.__setattr__(self, "min_views", whole_number(self.min_views, "min_views", 1))
        object.__setattr__(self, "fill_holes_cells", whole_number(self.fill_holes_cells, "fill_holes_cells", 0))
        if self.median_size is not None:
            size = whole_number(self.median_size, "median_size", 1)
            if size % 2 == 0:
                raise PipelineError(f"median_size must be odd, got {size}")
            object.__setattr__(self, "median_size", size)
        for name in ("max_reprojection_px", "max_height_diff_m"):
            if not getattr(self, name) > 0:
                raise PipelineError(f"{name} must be positive, got {getattr(self, name)!r}")
        if not self.rescue_max_sigma_gsd >= 0 or not self.rescue_sigma_factor >= 0:
            raise PipelineError(f"rescue_max_sigma_gsd and rescue_sigma_factor must be ≥ 0, got "
                                f"{self.rescue_max_sigma_gsd!r}, {self.rescue_sigma_factor!r}")
        if self.resolution is not None and not (isinstance(self.resolution, numbers.Real) and self.resolution > 0):
            raise PipelineError(f"the DSM resolution must be a positive number of metres, got {self.resolution!r}")
        if self.crs is not None:
            from pyproj import CRS

            try:
                crs = CRS.from_user_input(self.crs)
            except Exception as exc:  # pyproj raises CRSError, and TypeError on a non-string
                raise PipelineError(f"unknown CRS {self.crs!r}") from exc
            horizontal_part(crs, self.vertical_datum)

    def cell(self, gsd: float) -> float:
        """The DSM cell (m): :attr:`resolution`, or :data:`RESOLUTION_GSD` x ``gsd`` (m)."""
        return float(self.resolution) if self.resolution else RESOLUTION_GSD * gsd
