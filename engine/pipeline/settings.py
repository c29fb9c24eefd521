"""The pipeline's settings as typed, frozen objects: one per concern, each default once.

:class:`MatcherSettings` (which matcher, on what), :class:`OrientationSettings` (which view leads,
what heights are searched, how the RPCs are oriented), :class:`..fusion.settings.FusionSettings`
(how height maps become a DSM), :class:`RunSettings` (memory, scheduler, work folder) and
:class:`Outputs` (the optional products). The entry points of :mod:`.run` and the algorithms take
these objects; the algorithms' help texts are built from their defaults. Why each default is what
it is: ``docs/pipeline.md``.
"""
from __future__ import annotations

import dataclasses
import numbers
import warnings
from typing import Optional

from ..dem import InitialDEM
from ..errors import PipelineError
from ..extent import Extent
from ..fusion.settings import FusionSettings, whole_number
from ..matching import GCCCParams
from ..network.settings import NetworkSettings
from ..orientation.adjustment import ANCHORS, MODELS
from ..vertical import check_vertical_datum
from ..views import check_band

__all__ = ["MatcherSettings", "NetworkSettings", "OrientationSettings", "FusionSettings", "RunSettings",
           "Outputs", "ADJUSTMENTS", "Extent", "InitialDEM"]

#: what ``OrientationSettings.adjust`` takes: no orientation, or the block adjustment's correction model
ADJUSTMENTS = ("none", *MODELS)


@dataclasses.dataclass(frozen=True)
class MatcherSettings:
    """Which matcher makes the height maps, and on what.

    Attributes:
        method: a registered matcher (:data:`.matchers.METHODS`: "gccc", classical, no weights;
            "tcsatmvs", the network) or "auto" (the shipped weights' card decides from the
            reference view's GSD: :func:`.matchers.default_method`).
        device: "auto" (CUDA when torch sees a GPU), "cpu", "cuda" or "cuda:N".
        model_path: the network's weights (.pt); None = the shipped ones.
        gccc: GCCC's parameters; None = :class:`..matching.GCCCParams` defaults.
        network: the network's inference settings; None = :class:`..network.settings.NetworkSettings`
            defaults.
        adapt_iterations: fine-tune an adaptable matcher (the network) on the views,
            self-supervised, for this many iterations before matching (0 = none).
    """

    method: str = "auto"
    device: str = "auto"
    model_path: Optional[str] = None
    gccc: Optional[GCCCParams] = None
    adapt_iterations: int = 0
    network: Optional[NetworkSettings] = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "adapt_iterations", whole_number(self.adapt_iterations, "adapt_iterations", 0))


@dataclasses.dataclass(frozen=True)
class OrientationSettings:
    """Which view leads, which heights are searched, and how the views are oriented to each other.

    Attributes:
        adjust: "shift" (tie points and a block adjustment of the RPCs in image space, a shift per
            view, as s2p and CARS do), "affine" (an affine correction per view) or "none" (the RPCs
            as delivered).
        anchor: what holds the oriented block: "reference" (the reference view fixed) or "mean"
            (every view corrected, the corrections smallest in total: with independent pointing
            errors of like size, 1/√n as far off from the ground on average as one view held fixed).
        reference: the path of the view whose geometry leads (None = the most nadir); every view
            serves as reference in turn for the height maps.
        height_range: (min, max) metres in ``heights_datum``, either may be None (then the RPCs'
            intersection); None = both from the RPCs.
        heights_datum: the vertical datum of ``height_range`` (and of control points' heights):
            "ellipsoid" (WGS84), "egm96" or "egm2008" (geoid heights, converted through PROJ).
        band: the band of every view that is matched (tie points and heights), 1-based; 0 = the
            mean of a view's bands.
        masks: one raster per view, in the views' order, in the view's geometry (non-zero = do
            not use: clouds, water, a product's black border), or None for a view without; None
            = none. A view's nodata (GDAL's mask: nodata value, alpha, mask band) is never used
            either. Masked reference pixels get no height.
        extent: the area of interest (:class:`..extent.Extent`): each view is read, oriented and
            matched only in the window the extent reaches over the height range, and the DSM
            covers the extent; None = the views' whole overlap.
        initial_dem: a coarse DEM for the heights searched (:class:`..dem.InitialDEM`: its path,
            the heights it holds, the margin): the run's range is the DEM's over the area and
            each tile searches the DEM's heights over its footprint, widened by the margin
            (``height_range``'s bounds, where given, stay the run's); None = the range for every tile.
    """

    adjust: str = "shift"
    anchor: str = "reference"
    reference: Optional[str] = None
    height_range: Optional[tuple[Optional[float], Optional[float]]] = None
    band: int = 1
    masks: Optional[tuple[Optional[str], ...]] = None
    extent: Optional[Extent] = None
    initial_dem: Optional[InitialDEM] = None
    heights_datum: str = "ellipsoid"
    #: the 0.11 name of ``anchor``, accepted for this version only (a DeprecationWarning)
    datum: Optional[str] = None

    def __post_init__(self) -> None:
        if self.datum is not None:
            warnings.warn("OrientationSettings(datum=...) is deprecated and goes in the next version: use "
                          "anchor=...", DeprecationWarning, stacklevel=3)
            object.__setattr__(self, "anchor", self.datum)
            object.__setattr__(self, "datum", None)
        check_vertical_datum(self.heights_datum)
        if self.initial_dem is not None and not isinstance(self.initial_dem, InitialDEM):
            raise PipelineError(f"initial_dem must be an InitialDEM (path, heights, margin_m), "
                                f"got {self.initial_dem!r}")
        if self.extent is not None and not isinstance(self.extent, Extent):
            raise PipelineError(f"extent must be an Extent (xmin, ymin, xmax, ymax, crs), got {self.extent!r}")
        if self.adjust not in ADJUSTMENTS:
            raise PipelineError(f"adjust must be one of {', '.join(ADJUSTMENTS)}; got {self.adjust!r}")
        if self.anchor not in ANCHORS:
            raise PipelineError(f"the anchor must be one of {', '.join(ANCHORS)}; got {self.anchor!r}")
        check_band(self.band)
        if self.masks is not None:
            object.__setattr__(self, "masks", tuple(None if m in (None, "") else str(m) for m in self.masks))


@dataclasses.dataclass(frozen=True)
class RunSettings:
    """Where and within what a run works.

    Attributes:
        max_memory_gb: the bound on working memory (GiB): it sizes the matching tiles, the fusion's
            blocks and GDAL's block cache (an eighth of it).
        scheduler: where the tiles are matched: None in-process; "local" or "local:N" a
            ``dask.distributed`` LocalCluster of a worker process per core or of N; else the address
            of a running scheduler ("tcp://host:8786") (:mod:`.cluster`).
        work_folder: where finished tiles are kept (on storage every worker sees); a run killed
            midway and started again with the same folder reuses them. None = a folder beside the
            output, removed once the run succeeds.
        command: the command that started the run (a ``qgis_process`` line), for its report.
    """

    max_memory_gb: float = 4.0
    scheduler: Optional[str] = None
    work_folder: Optional[str] = None
    command: Optional[str] = None

    def __post_init__(self) -> None:
        if not (isinstance(self.max_memory_gb, numbers.Real) and self.max_memory_gb > 0):
            raise PipelineError(f"max_memory_gb must be positive, got {self.max_memory_gb}")

    @property
    def cache_bytes(self) -> int:
        """GDAL's block cache while the run works: an eighth of :attr:`max_memory_gb`."""
        return int(self.max_memory_gb * 1024**3 / 8)


@dataclasses.dataclass(frozen=True)
class Outputs:
    """The optional products of a run (None = not written); each is written atomically at the end.

    Attributes:
        points: a point cloud of the fused points: LAS (".las") or LAZ (".laz"), with colours,
            view index and σ (:mod:`..fusion.las`).
        summary: the run's JSON summary (None = ``<DSM stem>.json`` beside the DSM).
        report: the run's HTML report (:mod:`.run_report`; None = ``<DSM stem>_report.html``
            beside the DSM), its log beside it (``.log``).
        quality: a folder for the DSM's quality layers on its grid (``<DSM stem>_points.tif``,
            ``_spread.tif``, ``_views.tif``, ``_filled.tif``: :mod:`..fusion.quality`).
        height_maps: a folder for each view's height, confidence, σ (the network's) and fused rasters
            (image geometry, the view's RPC attached).
        height_maps_ortho: a folder for each view's height map on the DSM's grid
            (``<stem>_height_ortho.tif``: its pixels at their own heights).
        adapted_model: with ``MatcherSettings.adapt_iterations`` > 0, the adapted weights (.pt), to
            match more of the same scene with them (``model_path``).
    """

    points: Optional[str] = None
    quality: Optional[str] = None
    summary: Optional[str] = None
    report: Optional[str] = None
    height_maps: Optional[str] = None
    height_maps_ortho: Optional[str] = None
    adapted_model: Optional[str] = None
