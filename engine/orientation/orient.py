"""Orient views to each other (and to control points): tie points, block adjustment, RPCs corrected."""
from __future__ import annotations

import dataclasses
from typing import Optional, Sequence

from ..errors import PipelineError
from ..progress import Progress
from ..views import View
from .adjustment import ANCHORS, MODELS, Adjustment, GroundControlPoint, adjust
from .correction import corrected_rpc
from .tiepoints import TiePointParams, TiePoints, find_tie_points


@dataclasses.dataclass
class Orientation:
    """The views with their corrected RPCs, the adjustment's report and the tie points used."""

    views: list[View]
    adjustment: Adjustment
    tie_points: TiePoints

    def summary(self) -> dict:
        """The JSON-ready report: model, anchor ("reference", "mean" or "gcps"; also under its
        0.11 name "datum", for this version only), reference, and
        per view (in the views' order) its file, parameters, tie observations and residuals;
        control points' residuals."""
        a = self.adjustment
        reference = None if a.reference is None else self.views[a.reference].path
        return {"model": a.model, "anchor": a.datum, "datum": a.datum, "reference": reference,
                "tracks": self.tie_points.tracks, "rejected_observations": a.rejected,
                "views": [{"file": v.path, "model": a.model, "parameters": p, "tie_points": n,
                           "rms_before_px": round(rb, 4), "rms_after_px": round(ra, 4), "max_after_px": round(mx, 4)}
                          for v, p, n, rb, ra, mx in zip(self.views, a.parameters, a.tie_points, a.rms_before_px,
                                                         a.rms_after_px, a.max_after_px)],
                "gcps": a.gcps}


def orient_views(views: Sequence[View], heights: tuple[float, float], model: str = "shift", reference: int = 0,
                 gcps: Sequence[GroundControlPoint] = (), params: TiePointParams = TiePointParams(),
                 progress: Optional[Progress] = None, anchor: str = "reference") -> Orientation:
    """Tie points between every pair of ``views`` over the height range ``heights`` (m), the block
    adjustment (``model`` "shift" or "affine"; the view ``reference`` held fixed without control
    points, ``anchor`` "reference"; "mean": every view corrected, the corrections smallest in
    total), and each view's RPC corrected (:func:`.correction.corrected_rpc`)."""
    if model not in MODELS:  # before the tie points' search
        raise PipelineError(f"the correction model must be one of {', '.join(MODELS)}; got {model!r}")
    if anchor not in ANCHORS:
        raise PipelineError(f"the anchor must be one of {', '.join(ANCHORS)}; got {anchor!r}")
    progress = progress or Progress()
    tp = find_tie_points(views, heights, params, progress.sub(0.0, 0.9))
    progress(0.9, f"block adjustment ({model}) of {tp.tracks} tie points")
    a = adjust(views, tp, model, reference, gcps, anchor)
    out = [dataclasses.replace(v, rpc=corrected_rpc(v.rpc, a.model, p, (v.width, v.height), heights))
           for v, p in zip(views, a.parameters)]
    progress(1.0, "views oriented: tie residuals " + ", ".join(
        f"{b:.2f} → {r:.2f} px" for b, r in zip(a.rms_before_px, a.rms_after_px)))
    return Orientation(out, a, tp)
