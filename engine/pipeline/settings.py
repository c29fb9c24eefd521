"""The pipeline's settings as typed objects: which matcher, and how height maps are fused.

Each default lives here once; :func:`.reconstruct.reconstruct_dsm`, the two halves and the
algorithms take these objects. Why each default is what it is: ``docs/pipeline.md``.
"""
from __future__ import annotations

import dataclasses
import numbers
from typing import Optional

from ..errors import PipelineError
from ..fusion import AGGREGATIONS
from ..matching import GCCCParams

#: ground extent (m) of the height maps' median before the consistency filter: 1 (none) at
#: ZY-3's 2.1 m, 5 x 5 at Pléiades' 0.5 m (docs/pipeline.md)
MEDIAN_GROUND_M = 2.5


def median_for_gsd(gsd: float) -> int:
    """The height maps' median size: an odd number of pixels spanning about MEDIAN_GROUND_M on
    the ground (1 = none at ZY-3's 2.1 m; 5 at Pléiades' 0.5 m)."""
    from ..rpc.geodesy import odd_pixels_spanning

    return odd_pixels_spanning(MEDIAN_GROUND_M, gsd)


def _whole(value, name: str, minimum: int) -> int:
    """``value`` as an int when it is a whole number ≥ ``minimum`` (numpy integers too)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < minimum:
        raise PipelineError(f"{name} must be a whole number ≥ {minimum}, got {value!r}")
    return int(value)


@dataclasses.dataclass(frozen=True)
class MatcherSettings:
    """Which matcher makes the height maps, and on what.

    Attributes:
        method: "gccc" (classical, no weights), "tcsatmvs" (the network) or "auto" (the shipped
            weights' card decides from the reference view's GSD: :func:`.matchers.default_method`).
        device: "auto" (CUDA when torch sees a GPU), "cpu", "cuda" or "cuda:N".
        model_path: the network's weights (.pt); None = the shipped ones.
        gccc: GCCC's parameters; None = :class:`..matching.GCCCParams` defaults.
        adapt_iterations: fine-tune the network on the views, self-supervised, for this many
            iterations before matching (0 = none; the network only).
    """

    method: str = "auto"
    device: str = "auto"
    model_path: Optional[str] = None
    gccc: Optional[GCCCParams] = None
    adapt_iterations: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "adapt_iterations", _whole(self.adapt_iterations, "adapt_iterations", 0))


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

    def __post_init__(self) -> None:
        if self.aggregation not in AGGREGATIONS:
            raise PipelineError(f"aggregation must be one of {', '.join(AGGREGATIONS)}; got {self.aggregation!r}")
        object.__setattr__(self, "min_views", _whole(self.min_views, "min_views", 1))
        object.__setattr__(self, "fill_holes_cells", _whole(self.fill_holes_cells, "fill_holes_cells", 0))
        if self.median_size is not None:
            size = _whole(self.median_size, "median_size", 1)
            if size % 2 == 0:
                raise PipelineError(f"median_size must be odd, got {size}")
            object.__setattr__(self, "median_size", size)
        for name in ("max_reprojection_px", "max_height_diff_m"):
            if not getattr(self, name) > 0:
                raise PipelineError(f"{name} must be positive, got {getattr(self, name)!r}")
        if not self.rescue_max_sigma_gsd >= 0 or not self.rescue_sigma_factor >= 0:
            raise PipelineError(f"rescue_max_sigma_gsd and rescue_sigma_factor must be ≥ 0, got "
                                f"{self.rescue_max_sigma_gsd!r}, {self.rescue_sigma_factor!r}")
