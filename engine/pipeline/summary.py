"""The account of a run: one :class:`RunSummary` that every stage adds its part to.

:func:`.stages.orient` records the views, the reference, the height range and the orientation;
:func:`.stages.estimate` the matcher, its adaptation and the height maps; :func:`.stages.fuse`
the consistency per view, the points and the DSM. An entry point returns the summary and writes
it as JSON (:meth:`RunSummary.to_json`): beside the DSM (``<dsm>.json``) or, for height maps alone,
as ``heightmaps.json`` in their folder, which *Fuse height maps* reads back. A field that does not
apply to a run (a σ the matcher does not give, an orientation that did not run) is None and is
left out of the JSON.
"""
from __future__ import annotations

import dataclasses
import json
from typing import Any, Optional


@dataclasses.dataclass
class ViewRecord:
    """One view in a run: its path, viewing zenith at the scene centre (degrees), size (width,
    height, pixels), the shares (0–1) of its pixels with a height, kept by the consistency
    filter, and kept by the uncertainty rescue alone, and its acquisition time (ISO 8601, UTC)
    with the metadata item it came from (:mod:`..acquisition`), its mask (a raster path),
    where an extent cut it, the window of the file that ran (col0, row0, width, height, pixels),
    its viewing azimuth (degrees from north) and its outline on the ground ([lon, lat] degrees)
    at the middle of the height range."""

    path: str
    zenith_deg: Optional[float] = None
    size: Optional[list[int]] = None
    height_map_valid: Optional[float] = None
    consistent: Optional[float] = None
    rescued: Optional[float] = None
    acquired: Optional[str] = None
    acquired_from: Optional[str] = None
    mask: Optional[str] = None
    window: Optional[list[int]] = None
    azimuth_deg: Optional[float] = None
    footprint: Optional[list[list[float]]] = None


@dataclasses.dataclass
class RunSummary:
    """What a run did and made (paths, metres, seconds), field by field; None = does not apply.

    The orientation (:func:`.stages.orient`): ``views``, ``reference``, ``height_range_m``
    (and ``height_range_from``),
    ``band`` (the band matched, 0 = each view's mean), ``extent`` (the area of interest),
    ``initial_dem`` (its path, the geoid its heights were converted from, the margin, the tiles'
    ranges),
    ``orientation`` (tie points, residuals,
    corrections). The matching (:func:`.stages.estimate`):
    ``method``, ``method_automatic``, ``method_reason`` (the line naming the matcher and why),
    ``reference_gsd_m``, ``device``, ``min_confidence``,
    ``adaptation``, ``tile_size`` (rows, cols: the bound; each view's tiles are of one size within
    it, :func:`..rpc.windows.make_tiles`), ``tiles_at_once`` (in-process), ``scheduler``,
    ``height_maps``, ``confidences``,
    ``sigmas``, ``height_maps_ortho``. The fusion (:func:`.stages.fuse`): ``points``, ``crs``,
    ``resolution_m``, ``aggregation``, ``median_size``, ``uncertainty_rescue``, ``dsm``,
    ``dsm_size`` (cols, rows), ``dsm_valid_cells`` (share 0–1), ``dsm_filled_cells`` (share
    filled by FILL_HOLES), ``vertical_datum``, ``crs_name`` (the products' CRS, vertical part
    included), ``point_cloud``, ``quality`` ({layer: path}). ``timings_s``: seconds per stage;
    ``peak_memory_mb``: the largest resident memory of the run's process (and of its workers').
    """

    views: list[ViewRecord] = dataclasses.field(default_factory=list)
    reference: Optional[str] = None
    method: Optional[str] = None
    method_automatic: Optional[bool] = None
    method_reason: Optional[str] = None
    reference_gsd_m: Optional[float] = None
    band: Optional[int] = None
    extent: Optional[dict] = None
    initial_dem: Optional[dict] = None
    device: Optional[str] = None
    min_confidence: Optional[float] = None
    height_range_m: Optional[list[float]] = None
    #: where ``height_range_m`` came from: "given", "RPCs", "tie points" (their heights with a
    #: margin, :func:`..orientation.height_range.tie_point_range`) or "initial DEM"
    height_range_from: Optional[str] = None
    adaptation: Optional[dict] = None
    orientation: Optional[dict] = None
    tile_size: Optional[list[int]] = None
    tiles_at_once: Optional[int] = None
    scheduler: Optional[str] = None
    height_maps: Optional[list[str]] = None
    confidences: Optional[list[str]] = None
    sigmas: Optional[list[str]] = None
    height_maps_ortho: Optional[list[str]] = None
    points: Optional[int] = None
    crs: Optional[str] = None
    resolution_m: Optional[float] = None
    aggregation: Optional[str] = None
    median_size: Optional[int] = None
    uncertainty_rescue: Optional[dict] = None
    dsm: Optional[str] = None
    dsm_size: Optional[list[int]] = None
    dsm_valid_cells: Optional[float] = None
    dsm_filled_cells: Optional[float] = None
    vertical_datum: Optional[str] = None
    crs_name: Optional[str] = None
    point_cloud: Optional[str] = None
    quality: Optional[dict] = None
    timings_s: dict[str, float] = dataclasses.field(default_factory=dict)
    peak_memory_mb: Optional[dict] = None

    def record_views(self, views, windows: bool = False, height: Optional[float] = None) -> None:
        """One :class:`ViewRecord` per view (:class:`..views.View`, in run order), reference first;
        ``windows``: with the window of each file that ran; ``height`` (m): with its outline there."""
        def outline(v):
            if height is None:
                return None
            return [[round(float(lon), 6), round(float(lat), 6)] for lon, lat in v.rpc.footprint(height, 4)]

        self.views = [ViewRecord(v.path, round(v.zenith, 4), [v.width, v.height], mask=v.mask,
                                 window=[v.col0, v.row0, v.width, v.height] if windows else None,
                                 azimuth_deg=round(v.azimuth, 4), footprint=outline(v)) for v in views]

    def to_dict(self) -> dict[str, Any]:
        """The JSON-ready content: every field that applies (not None), views likewise."""
        def drop_none(d: dict) -> dict:
            return {k: v for k, v in d.items() if v is not None}

        out = drop_none({f.name: getattr(self, f.name) for f in dataclasses.fields(self)})
        out["views"] = [drop_none(dataclasses.asdict(v)) for v in self.views]
        return out

    def to_json(self) -> str:
        """:meth:`to_dict` as indented JSON."""
        return json.dumps(self.to_dict(), indent=2)

    @classmethod
    def from_dict(cls, doc: dict) -> "RunSummary":
        """The summary a :meth:`to_dict` made (unknown keys ignored; views given as bare paths,
        as older ``heightmaps.json`` files list them, are accepted)."""
        names = {f.name for f in dataclasses.fields(cls)}
        kw = {k: v for k, v in doc.items() if k in names and k != "views"}
        views = []
        for v in doc.get("views") or []:
            if isinstance(v, str):
                views.append(ViewRecord(v))
            elif isinstance(v, dict) and isinstance(v.get("path"), str):
                views.append(ViewRecord(**{k: x for k, x in v.items() if k in ViewRecord.__dataclass_fields__}))
        return cls(views=views, **kw)
