"""Block adjustment of RPC views in image space (Grodecki & Dial 2003; SAT-PP's M_RPC1, M_RPC2).

Each view's RPC is corrected in image space (``..rpc.bias``), for its ground points X_t:

    col = RPC_col(X) + a0 + a1 c̃ + a2 r̃,    row = RPC_row(X) + b0 + b1 c̃ + b2 r̃      (SAT-PP Eq. 2.1)

with (c̃, r̃) the RPC's image coordinates normalised to [−1, 1] over the image: a shift (a0, b0:
"shift", M_RPC1) or an affine ("affine", M_RPC2). The unknowns are the corrections of the views
and the ground point of every tie track (east, north, up offsets in metres from its first
guess); the observations are the tie points' image coordinates and, where given, ground control
points (whose ground is known). Gauss–Newton on the normal equations reduced to the views'
parameters (the points' 3 x 3 blocks eliminated: the Schur complement); observations beyond
3 NMAD of the residuals (and more than ``min_reject_px``) are rejected and the adjustment
repeated.

Without control points the reference view is held fixed and the solution has a datum left
free: moving every ground point along the reference's rays by a common height (and, for the
affine model, a height tilt) changes no residual, the other views' corrections absorbing it.
That datum is fixed by keeping the tie points' mean height (and tilt) where the first
triangulation put it: the adjustment orients the views to each other, not to the ground.
With control points every view is corrected and the datum is theirs.

The datum "mean" corrects every view instead: the heights are held as with a reference view,
and the block is placed in plan where the views' constant corrections are smallest in total (a
minimum-norm datum in plan): where the views' average pointing puts it. With independent
pointing errors of equal spread σ, a view held fixed leaves the block off the ground by that
view's error (spread σ), the mean by the average error (spread σ/√n).

Pixel convention RPC native; ground WGS84 lon, lat (degrees), ellipsoidal height (metres).
"""
from __future__ import annotations

import dataclasses
from typing import Optional, Sequence

import numpy as np

from ..errors import PipelineError
from ..rpc.bias import apply_correction, normalised
from ..rpc.geodesy import WGS84_A
from ..views import View
from .tiepoints import TiePoints

MODELS = ("shift", "affine")
#: what holds the block without control points: the reference view fixed, or the corrections'
#: minimum total size (the views' mean pointing)
ANCHORS = ("reference", "mean")
#: parameters per view of each model
N_PARAMS = {"shift": 2, "affine": 6}
#: a priori spread of the corrections (pixels): a weak prior that keeps the normal equations
#: regular where the data leave a direction free
PRIOR_PX = 30.0
#: residuals are rejected beyond 3 NMAD, but never below this (pixels)
MIN_REJECT_PX = 0.3
ITERATIONS = 8
REJECTION_ROUNDS = 3


@dataclasses.dataclass(frozen=True)
class GroundControlPoint:
    """A control point: its ground (lon, lat degrees, ellipsoidal height m) seen at (col, row)
    (pixels, RPC convention) of the view ``view`` (its index); ``name`` for messages."""

    lon: float
    lat: float
    height: float
    view: int
    col: float
    row: float
    name: str = ""


@dataclasses.dataclass
class Adjustment:
    """The result: per view its correction parameters (pixels: a0, b0[, a1, a2, b1, b2]), the
    number of tie observations kept, and the RMS / max image residuals (pixels) before and after;
    the control points' residuals (metres on the ground, east and north, and pixels)."""

    model: str
    reference: Optional[int]
    parameters: list[dict]
    tie_points: list[int]
    rms_before_px: list[float]
    rms_after_px: list[float]
    max_after_px: list[float]
    rejected: int
    gcps: list[dict]
    #: "reference", "mean", or "gcps" (absolute: the control points hold the block)
    datum: str = "reference"
    #: (T,) metres: the heights of the tracks kept, triangulated with the corrected RPCs
    #: (ellipsoidal; None: not computed)
    tie_heights: Optional[np.ndarray] = None

    def correction(self, view: int, col, row, size: tuple[int, int]):
        """(dcol, drow) pixels the model adds at the view's RPC image coordinates (col, row)."""
        return apply_correction(self.model, self.parameters[view], col, row, size)


def _param_dict(model: str, theta: np.ndarray) -> dict:
    if model == "shift":
        return {"a0": float(theta[0]), "b0": float(theta[1])}
    return {"a0": float(theta[0]), "a1": float(theta[1]), "a2": float(theta[2]),
            "b0": float(theta[3]), "b1": float(theta[4]), "b2": float(theta[5])}


class _Problem:
    """The observations in flat arrays and the model's evaluation and Jacobians."""

    def __init__(self, views: Sequence[View], model: str, free: Sequence[int]) -> None:
        self.views, self.model = views, model
        self.np = N_PARAMS[model]
        self.free = list(free)                       # views whose parameters are estimated
        self.slot = {v: k for k, v in enumerate(self.free)}

    def predict(self, view: np.ndarray, lon, lat, h, theta: np.ndarray):
        """Predicted (col, row) of every observation, and the RPC's own (col, row)."""
        col = np.empty(view.size)
        row = np.empty(view.size)
        for v in np.unique(view):
            sel = view == v
            col[sel], row[sel] = self.views[v].rpc.project(lon[sel], lat[sel], h[sel])
        pc, pr = col.copy(), row.copy()
        for v in self.free:
            sel = view == v
            if sel.any():
                p = _param_dict(self.model, theta[self.slot[v]])
                dc, dr = apply_correction(self.model, p, col[sel], row[sel], self._size(v))
                pc[sel] += dc
                pr[sel] += dr
        return pc, pr, col, row

    def _size(self, v: int) -> tuple[int, int]:
        return (self.views[v].width, self.views[v].height)

    def param_jacobian(self, view: np.ndarray, col, row) -> np.ndarray:
        """(N, 2, np) d(col, row) / d(parameters of the observation's view)."""
        j = np.zeros((view.size, 2, self.np))
        if self.model == "shift":
            j[:, 0, 0] = 1.0
            j[:, 1, 1] = 1.0
            return j
        cn = np.empty(view.size)
        rn = np.empty(view.size)
        for v in np.unique(view):
            sel = view == v
            cn[sel], rn[sel] = normalised(col[sel], row[sel], self._size(v))
        j[:, 0, 0], j[:, 0, 1], j[:, 0, 2] = 1.0, cn, rn
        j[:, 1, 3], j[:, 1, 4], j[:, 1, 5] = 1.0, cn, rn
        return j


def _enu_steps(lat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Degrees of longitude and latitude per metre east and north at latitude ``lat``."""
    dlat = np.degrees(1.0 / WGS84_A) * np.ones_like(lat)
    dlon = dlat / np.cos(np.radians(lat))
    return dlon, dlat


def _ground_jacobian(prob: _Problem, view, lon, lat, h, theta, step: float = 1.0) -> np.ndarray:
    """(N, 2, 3) d(predicted col, row) / d(east, north, up) metres, by central differences."""
    dlon, dlat = _enu_steps(lat)
    out = np.empty((view.size, 2, 3))
    for k, (a, b, c) in enumerate(((dlon * step, 0, 0), (0, dlat * step, 0), (0, 0, step))):
        p1 = prob.predict(view, lon + a, lat + b, h + c, theta)
        p0 = prob.predict(view, lon - a, lat - b, h - c, theta)
        out[:, 0, k] = (p1[0] - p0[0]) / (2 * step)
        out[:, 1, k] = (p1[1] - p0[1]) / (2 * step)
    return out


def _solve(prob: _Problem, obs: dict, gcp: dict, ground: np.ndarray, theta: np.ndarray,
           estimate_params: bool) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Newton iterations; returns (ground (T, 3) lon, lat, h; theta (F, np))."""
    n_free, npar = len(prob.free), prob.np
    T = ground.shape[0]
    prior = 1.0 / PRIOR_PX ** 2
    for _ in range(ITERATIONS):
        t, v = obs["track"], obs["view"]
        lon, lat, h = ground[t, 0], ground[t, 1], ground[t, 2]
        pc, pr, col, row = prob.predict(v, lon, lat, h, theta)
        res = np.stack([obs["col"] - pc, obs["row"] - pr], axis=1)               # (N, 2)
        jx = _ground_jacobian(prob, v, lon, lat, h, theta)                        # (N, 2, 3)
        # the points' blocks
        hpp = np.zeros((T, 3, 3))
        bp = np.zeros((T, 3))
        np.add.at(hpp, t, np.einsum("nki,nkj->nij", jx, jx))
        np.add.at(bp, t, np.einsum("nki,nk->ni", jx, res))
        dtheta = np.zeros_like(theta)
        if estimate_params and n_free:
            jt = prob.param_jacobian(v, col, row)                                # (N, 2, np)
            slot = np.array([prob.slot.get(int(x), -1) for x in v])
            on = slot >= 0
            P = n_free * npar
            hcc = np.eye(P) * prior
            bc = -prior * theta.reshape(-1)
            hpc = np.zeros((T, 3, P))
            for s in range(n_free):
                sel = on & (slot == s)
                cols = slice(s * npar, (s + 1) * npar)
                hcc[cols, cols] += np.einsum("nki,nkj->ij", jt[sel], jt[sel])
                bc[cols] += np.einsum("nki,nk->i", jt[sel], res[sel])
                block = np.zeros((T, 3, npar))
                np.add.at(block, t[sel], np.einsum("nki,nkj->nij", jx[sel], jt[sel]))
                hpc[:, :, cols] += block
            if gcp:
                gres, gjt, gslot = _gcp_terms(prob, gcp, theta)
                for s in range(n_free):
                    sel = gslot == s
                    cols = slice(s * npar, (s + 1) * npar)
                    hcc[cols, cols] += np.einsum("nki,nkj->ij", gjt[sel], gjt[sel])
                    bc[cols] += np.einsum("nki,nk->i", gjt[sel], gres[sel])
            hinv = np.linalg.inv(hpp + 1e-9 * np.eye(3))
            s_mat = hcc - np.einsum("tip,tij,tjq->pq", hpc, hinv, hpc)
            rhs = bc - np.einsum("tip,tij,tj->p", hpc, hinv, bp)
            try:
                step = np.linalg.solve(s_mat, rhs)
            except np.linalg.LinAlgError as exc:
                raise PipelineError("the block adjustment is singular: too few tie points or control "
                                    "points for the correction model") from exc
            dtheta = step.reshape(n_free, npar)
            dx = np.einsum("tij,tj->ti", hinv, bp - np.einsum("tip,p->ti", hpc, step))
        else:
            dx = np.einsum("tij,tj->ti", np.linalg.inv(hpp + 1e-9 * np.eye(3)), bp)
        theta = theta + dtheta
        dlon, dlat = _enu_steps(ground[:, 1])
        ground = ground + np.stack([dx[:, 0] * dlon, dx[:, 1] * dlat, dx[:, 2]], axis=1)
        if np.max(np.abs(dx)) < 1e-4 and np.max(np.abs(dtheta), initial=0.0) < 1e-5:
            break
    return ground, theta


def _gcp_terms(prob: _Problem, gcp: dict, theta: np.ndarray):
    """Residuals (G, 2), parameter Jacobians (G, 2, np) and parameter slots of the control points."""
    pc, pr, col, row = prob.predict(gcp["view"], gcp["lon"], gcp["lat"], gcp["h"], theta)
    res = np.stack([gcp["col"] - pc, gcp["row"] - pr], axis=1)
    return res, prob.param_jacobian(gcp["view"], col, row), np.array([prob.slot.get(int(v), -1) for v in gcp["view"]])


def _residuals(prob: _Problem, obs: dict, ground: np.ndarray, theta: np.ndarray) -> np.ndarray:
    t = obs["track"]
    pc, pr, _, _ = prob.predict(obs["view"], ground[t, 0], ground[t, 1], ground[t, 2], theta)
    return np.hypot(obs["col"] - pc, obs["row"] - pr)


def _first_ground(views: Sequence[View], tp: TiePoints) -> np.ndarray:
    """(T, 3) lon, lat, h: each track's first observation localized at its first-guess height."""
    first = np.unique(tp.track, return_index=True)[1]
    t = tp.track[first]
    ground = np.zeros((tp.tracks, 3))
    for v in np.unique(tp.view[first]):
        sel = tp.view[first] == v
        lon, lat = views[v].rpc.localize(tp.col[first][sel], tp.row[first][sel], tp.height[t[sel]])
        ground[t[sel], 0], ground[t[sel], 1] = lon, lat
    ground[:, 2] = tp.height
    return ground


def _fix_datum(prob: _Problem, obs: dict, ground: np.ndarray, theta: np.ndarray, start: np.ndarray,
               reference: int) -> tuple[np.ndarray, np.ndarray]:
    """Move the ground points the reference sees along its rays so that their height changes
    from ``start`` have no mean (and, for the affine model, no tilt), re-estimate the other views'
    corrections from those points, and triangulate every point again with the corrections held:
    the residuals stay as they were (a datum of the problem)."""
    fit = _height_datum(prob, ground, start)
    ref = prob.views[reference]
    first = obs["view"] == reference
    moved = ground.copy()
    t = obs["track"][first]
    new_h = ground[t, 2] - fit[t]
    lon, lat = ref.rpc.localize(obs["col"][first], obs["row"][first], new_h)
    moved[t, 0], moved[t, 1], moved[t, 2] = lon, lat, new_h
    seen = np.isin(obs["track"], t)
    theta = _fit_params(prob, {k: a[seen] for k, a in obs.items()}, moved, theta)
    moved, _ = _solve(prob, obs, {}, moved, theta, estimate_params=False)
    return moved, theta


def _height_datum(prob: _Problem, ground: np.ndarray, start: np.ndarray) -> np.ndarray:
    """(T,) the common part of the ground points' height changes from ``start``: their mean
    (and, for the affine model, their tilt), which the data leave free."""
    dh = ground[:, 2] - start[:, 2]
    if prob.model == "affine":
        e = (ground[:, 0] - ground[:, 0].mean()) * np.cos(np.radians(ground[:, 1].mean()))
        n = ground[:, 1] - ground[:, 1].mean()
        a = np.stack([np.ones_like(e), e, n], axis=1)
    else:
        a = np.ones((dh.size, 1))
    return a @ np.linalg.lstsq(a, dh, rcond=None)[0]


def _moved(prob: _Problem, obs: dict, ground: np.ndarray, theta: np.ndarray, moved: np.ndarray):
    """The free views' corrections re-estimated for the ground points moved to ``moved``, and
    every point triangulated again with them held: the residuals stay as they were."""
    theta = _fit_params(prob, obs, moved, theta)
    moved, _ = _solve(prob, obs, {}, moved, theta, estimate_params=False)
    return moved, theta


def _mean_datum(prob: _Problem, obs: dict, ground: np.ndarray, theta: np.ndarray, start: np.ndarray):
    """Every view corrected: the tie points' heights moved back (vertically) to their mean (and
    tilt) of the first triangulation, as with a reference view held; then the block moved in
    plan so that the views' constant corrections are smallest in total, Σ_v |t_v − J_v Δ|² over
    the ground shift Δ (east, north metres), J_v the view's d(col, row)/d(east, north)."""
    moved = ground.copy()
    moved[:, 2] -= _height_datum(prob, ground, start)
    ground, theta = _moved(prob, obs, ground, theta, moved)
    t, v = obs["track"], obs["view"]
    jac = _ground_jacobian(prob, v, ground[t, 0], ground[t, 1], ground[t, 2], theta)[:, :, :2]
    const = [0, 1] if prob.model == "shift" else [0, 3]
    jtj, jtt = np.zeros((2, 2)), np.zeros(2)
    for s, view in enumerate(prob.free):
        j = jac[v == view].mean(axis=0)                                   # (2, 2) px per metre
        jtj += j.T @ j
        jtt += j.T @ theta[s, const]
    shift = np.linalg.solve(jtj, jtt)
    dlon, dlat = _enu_steps(ground[:, 1])
    moved = ground.copy()
    moved[:, 0] += shift[0] * dlon
    moved[:, 1] += shift[1] * dlat
    return _moved(prob, obs, ground, theta, moved)


def _fit_params(prob: _Problem, obs: dict, ground: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Each free view's parameters by linear least squares, the ground points held."""
    t, v = obs["track"], obs["view"]
    zero = np.zeros_like(theta)
    _, _, col, row = prob.predict(v, ground[t, 0], ground[t, 1], ground[t, 2], zero)
    jt = prob.param_jacobian(v, col, row)
    out = theta.copy()
    for s, view in enumerate(prob.free):
        sel = v == view
        if not sel.any():
            continue
        a = jt[sel].reshape(-1, prob.np)
        b = np.stack([obs["col"][sel] - col[sel], obs["row"][sel] - row[sel]], axis=1).reshape(-1)
        out[s] = np.linalg.lstsq(a, b, rcond=None)[0]
    return out


def adjust(views: Sequence[View], tp: TiePoints, model: str = "shift", reference: int = 0,
           gcps: Sequence[GroundControlPoint] = (), datum: str = "reference") -> Adjustment:
    """Estimate each view's image-space correction from tie points (and control points).

    Args:
        views: the views (their RPCs as delivered).
        tp: tie observations (:func:`.tiepoints.find_tie_points`).
        model: "shift" (2 parameters a view) or "affine" (6).
        reference: the view held fixed when there are no control points and ``datum`` is
            "reference".
        gcps: control points; with them every view is corrected (absolute orientation).
        datum: without control points, "reference" (the reference view fixed) or "mean" (every
            view corrected, the corrections smallest in total); ignored with control points.
    """
    if model not in MODELS:
        raise PipelineError(f"the correction model must be one of {', '.join(MODELS)}; got {model!r}")
    if datum not in ANCHORS:
        raise PipelineError(f"the anchor must be one of {', '.join(ANCHORS)}; got {datum!r}")
    if len(views) < 2:
        raise PipelineError(f"orienting views needs at least two, got {len(views)}")
    if gcps:
        datum = "gcps"
    all_free = datum != "reference"
    free = list(range(len(views))) if all_free else [v for v in range(len(views)) if v != reference]
    prob = _Problem(views, model, free)
    obs = {"track": tp.track.copy(), "view": tp.view.copy(), "col": tp.col.copy(), "row": tp.row.copy()}
    gcp = {}
    if gcps:
        gcp = {"lon": np.array([g.lon for g in gcps]), "lat": np.array([g.lat for g in gcps]),
               "h": np.array([g.height for g in gcps]), "view": np.array([g.view for g in gcps], int),
               "col": np.array([g.col for g in gcps]), "row": np.array([g.row for g in gcps])}
    theta0 = np.zeros((len(free), prob.np))
    # before: the tie points triangulated with the RPCs as delivered (also the datum kept)
    start, _ = _solve(prob, obs, {}, _first_ground(views, tp), theta0, estimate_params=False)
    ground0 = start
    before = _residuals(prob, obs, ground0, theta0)
    ground, theta, rejected = ground0, theta0, 0
    for _ in range(REJECTION_ROUNDS):
        ground, theta = _solve(prob, obs, gcp, ground, theta, estimate_params=True)
        res = _residuals(prob, obs, ground, theta)
        limit = max(3.0 * 1.4826 * np.median(res), MIN_REJECT_PX)
        bad = res > limit
        if not bad.any():
            break
        rejected += int(bad.sum())
        keep = ~bad
        before = before[keep]
        obs = {k: a[keep] for k, a in obs.items()}
        obs, ground, start, before = _drop_single(obs, ground, start, before)
    if datum == "reference":
        ground, theta = _fix_datum(prob, obs, ground, theta, start, reference)
    elif datum == "mean":
        ground, theta = _mean_datum(prob, obs, ground, theta, start)
    after = _residuals(prob, obs, ground, theta)
    params, counts, rb, ra, mx = [], [], [], [], []
    for v in range(len(views)):
        sel = obs["view"] == v
        p = _param_dict(model, theta[prob.slot[v]]) if v in prob.slot else _param_dict(model, np.zeros(prob.np))
        params.append(p)
        counts.append(int(sel.sum()))
        rb.append(float(np.sqrt(np.mean(before[sel] ** 2))) if sel.any() else float("nan"))
        ra.append(float(np.sqrt(np.mean(after[sel] ** 2))) if sel.any() else float("nan"))
        mx.append(float(after[sel].max()) if sel.any() else float("nan"))
    gcp_res = _gcp_report(prob, gcps, gcp, theta) if gcps else []
    return Adjustment(model, None if all_free else reference, params, counts, rb, ra, mx, rejected, gcp_res,
                      datum, ground[:, 2].copy())


def _drop_single(obs: dict, ground: np.ndarray, start: np.ndarray, before: np.ndarray):
    """Remove the tracks left with fewer than two observations; renumber the tracks."""
    count = np.bincount(obs["track"], minlength=ground.shape[0])
    keep_track = count >= 2
    keep = keep_track[obs["track"]]
    new_index = np.cumsum(keep_track) - 1
    obs = {k: a[keep] for k, a in obs.items()}
    obs["track"] = new_index[obs["track"]]
    return obs, ground[keep_track], start[keep_track], before[keep]


def _gcp_report(prob: _Problem, gcps: Sequence[GroundControlPoint], gcp: dict, theta: np.ndarray) -> list[dict]:
    """Per control point: its image residual (pixels) and that residual on the ground (metres
    east and north, through the view's RPC at the point's height)."""
    pc, pr, _, _ = prob.predict(gcp["view"], gcp["lon"], gcp["lat"], gcp["h"], theta)
    out = []
    for k, g in enumerate(gcps):
        v = prob.views[g.view]
        dc, dr = g.col - pc[k], g.row - pr[k]
        # the ground point the observation points to, with the correction removed
        p = _param_dict(prob.model, theta[prob.slot[g.view]])
        cc, rc = apply_correction(prob.model, p, g.col, g.row, (v.width, v.height))
        lon, lat = v.rpc.localize(np.array([g.col - float(cc)]), np.array([g.row - float(rc)]), np.array([g.height]))
        de = (float(lon[0]) - g.lon) * np.radians(1.0) * WGS84_A * np.cos(np.radians(g.lat))
        dn = (float(lat[0]) - g.lat) * np.radians(1.0) * WGS84_A
        out.append({"name": g.name, "view": g.view, "residual_px": [float(dc), float(dr)],
                    "residual_m": [round(de, 4), round(dn, 4)]})
    return out
