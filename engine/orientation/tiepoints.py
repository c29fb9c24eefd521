"""Tie points between views, by correlation guided by the RPCs (SAT-PP's "Sensor models").

For an interest point p of a master view, the RPCs say where it can lie in a slave view: on the
epipolar curve q(h) = P_s(L_m(p, h), h) over the height range, up to the views' relative
pointing error (a few pixels across the curve). The master patch is warped into the slave's
geometry through the local image-to-image Jacobian of the RPCs (the "geometrically constrained"
part), and its normalised cross-correlation is computed over the slave window that holds the
curve; only positions within ``band_px`` of the curve count. A match must be distinct (Lowe's
ratio on 1 − NCC against the best score farther than ``exclusion_px`` away) and strong; its
position is refined to sub-pixel by a parabola through the score on each axis. The cross-curve
offsets of one pair are a pointing error, near constant over the image: matches beyond 3 NMAD
of their median are dropped as blunders (the adjustment rejects the rest).

Pixel convention RPC native ((0, 0) = centre of the top-left pixel); heights metres.
"""
from __future__ import annotations

import dataclasses
from typing import Optional, Sequence

import numpy as np
from scipy import ndimage, signal

from ..errors import PipelineError
from ..progress import Progress
from ..views import View


@dataclasses.dataclass(frozen=True)
class TiePointParams:
    """Settings of the tie-point search (pixels of the images unless said otherwise)."""

    cell: int = 48              # one interest point (the strongest corner) per cell x cell block, at
    #                              most; smaller on a small image, to have about ``points`` of them
    points: int = 400
    radius: int = 7             # the correlation patch is (2 radius + 1)² pixels
    band_px: float = 4.0        # how far across the epipolar curve a match may lie (pointing error)
    min_ncc: float = 0.7        # weaker matches are dropped
    ratio: float = 0.8          # (1 − best) < ratio · (1 − second best farther than exclusion_px)
    exclusion_px: float = 3.0
    min_texture: float = 0.02   # corners weaker than this (structure-tensor minimum eigenvalue of
    #                              the image scaled to unit robust spread) are left out


@dataclasses.dataclass
class TiePoints:
    """Tie observations of several views: track t is one ground point seen by its observations.

    Attributes (N observations, T tracks):
        track, view: (N,) int; col, row: (N,) float64 pixels (RPC convention);
        height: (T,) float64 first guess of each track's height (m, ellipsoidal).
    """

    track: np.ndarray
    view: np.ndarray
    col: np.ndarray
    row: np.ndarray
    height: np.ndarray

    @property
    def tracks(self) -> int:
        return int(self.height.size)

    def pair_counts(self, n_views: int) -> np.ndarray:
        """(n_views, n_views) number of tracks seen by both views of each pair."""
        counts = np.zeros((n_views, n_views), int)
        by_track = [set() for _ in range(self.tracks)]
        for t, v in zip(self.track, self.view):
            by_track[t].add(int(v))
        for views in by_track:
            for i in views:
                for j in views:
                    if i != j:
                        counts[i, j] += 1
        return counts


def interest_points(img: np.ndarray, cell: int, margin: int, min_texture: float) -> tuple[np.ndarray, np.ndarray]:
    """(cols, rows) int: the strongest corner (Shi–Tomasi: the structure tensor's smaller
    eigenvalue) of every cell x cell block, at least ``margin`` pixels from the border."""
    a = np.asarray(img, dtype=np.float64)
    med = np.median(a)
    spread = 1.4826 * np.median(np.abs(a - med)) or (a.std() or 1.0)
    a = (a - med) / spread
    gy, gx = np.gradient(ndimage.gaussian_filter(a, 0.7))
    sxx = ndimage.gaussian_filter(gx * gx, 1.5)
    syy = ndimage.gaussian_filter(gy * gy, 1.5)
    sxy = ndimage.gaussian_filter(gx * gy, 1.5)
    lam = 0.5 * (sxx + syy) - np.sqrt(0.25 * (sxx - syy) ** 2 + sxy ** 2)
    rows, cols = a.shape
    out_c, out_r = [], []
    for r0 in range(margin, rows - margin, cell):
        for c0 in range(margin, cols - margin, cell):
            block = lam[r0:min(r0 + cell, rows - margin), c0:min(c0 + cell, cols - margin)]
            if block.size == 0:
                continue
            k = int(np.argmax(block))
            dr, dc = divmod(k, block.shape[1])
            if block[dr, dc] >= min_texture:
                out_r.append(r0 + dr)
                out_c.append(c0 + dc)
    return np.asarray(out_c, int), np.asarray(out_r, int)


def _ncc_map(window: np.ndarray, template: np.ndarray) -> np.ndarray:
    """NCC of ``template`` (k, k) centred at every valid position of ``window``: (H−k+1, W−k+1)."""
    k = template.shape[0]
    t = template - template.mean()
    tn = np.sqrt((t * t).sum())
    if tn == 0:
        return np.full((window.shape[0] - k + 1, window.shape[1] - k + 1), -1.0)
    num = signal.correlate(window, t, mode="valid", method="fft")
    ones = np.ones((k, k))
    s1 = signal.correlate(window, ones, mode="valid", method="fft")
    s2 = signal.correlate(window * window, ones, mode="valid", method="fft")
    var = np.clip(s2 - s1 * s1 / (k * k), 1e-9, None)
    return num / (np.sqrt(var) * tn)


def _parabola(sm: float, s0: float, sp: float) -> float:
    """Sub-sample offset of the peak of the parabola through three scores (−0.5 … 0.5)."""
    d = sm - 2 * s0 + sp
    return float(np.clip(0.5 * (sm - sp) / d, -0.5, 0.5)) if d < 0 else 0.0


def _curve(master: View, slave: View, c: float, r: float, heights: Sequence[float]) -> np.ndarray:
    """(len(heights), 2) slave (col, row) of the master pixel (c, r) localized at each height."""
    h = np.asarray(heights, dtype=np.float64)
    lon, lat = master.rpc.localize(np.full_like(h, c), np.full_like(h, r), h)
    sc, sr = slave.rpc.project(lon, lat, h)
    return np.stack([sc, sr], axis=1)


def match_point(master_img: np.ndarray, slave_img: np.ndarray, master: View, slave: View, c: int, r: int,
                heights: tuple[float, float], params: TiePointParams,
                prior: Optional[np.ndarray] = None) -> Optional[tuple[float, float, float, float]]:
    """(slave col, slave row, first-guess height, NCC) of master pixel (c, r), or None.

    ``prior``: (2,) expected pointing offset in the slave (pixels), added to the curve."""
    lo, hi = heights
    rad = params.radius
    hs = np.array([lo, 0.5 * (lo + hi), hi])
    q = _curve(master, slave, c, r, hs)
    if not np.all(np.isfinite(q)):
        return None
    if prior is not None:
        q = q + prior
    # local master→slave Jacobian at mid height: the template is the master patch in slave geometry
    lon, lat = master.rpc.localize(np.array([c, c + 1.0, c]), np.array([r, r, r + 1.0]), np.full(3, hs[1]))
    pc, pr = slave.rpc.project(lon, lat, np.full(3, hs[1]))
    jac = np.array([[pc[1] - pc[0], pc[2] - pc[0]], [pr[1] - pr[0], pr[2] - pr[0]]])
    if not np.all(np.isfinite(jac)) or abs(np.linalg.det(jac)) < 1e-6:
        return None
    inv = np.linalg.inv(jac)
    u = np.arange(-rad, rad + 1, dtype=np.float64)
    uu, vv = np.meshgrid(u, u)  # slave offsets (col, row) of the template's pixels
    dc = inv[0, 0] * uu + inv[0, 1] * vv
    dr = inv[1, 0] * uu + inv[1, 1] * vv
    template = ndimage.map_coordinates(master_img, [r + dr, c + dc], order=1, mode="nearest")
    # the slave window that holds the curve, ± band, + the template
    pad = int(np.ceil(params.band_px)) + rad + 2
    c0 = int(np.floor(q[:, 0].min())) - pad
    r0 = int(np.floor(q[:, 1].min())) - pad
    c1 = int(np.ceil(q[:, 0].max())) + pad + 1
    r1 = int(np.ceil(q[:, 1].max())) + pad + 1
    rows, cols = slave_img.shape
    c0, r0, c1, r1 = max(c0, 0), max(r0, 0), min(c1, cols), min(r1, rows)
    if c1 - c0 < 2 * rad + 3 or r1 - r0 < 2 * rad + 3:
        return None
    score = _ncc_map(slave_img[r0:r1, c0:c1].astype(np.float64), template)
    # distance of every template centre to the curve (a straight segment at this range), and
    # its position along it (0 at the lowest height, 1 at the highest)
    yy, xx = np.mgrid[0:score.shape[0], 0:score.shape[1]]
    px, py = xx + c0 + rad, yy + r0 + rad
    e = q[2] - q[0]
    length = float(np.hypot(*e))
    e = e / length if length > 1e-9 else np.array([1.0, 0.0])
    n = np.array([-e[1], e[0]])
    across = (px - q[0, 0]) * n[0] + (py - q[0, 1]) * n[1]
    along = (px - q[0, 0]) * e[0] + (py - q[0, 1]) * e[1]
    ok = (np.abs(across) <= params.band_px) & (along >= -params.band_px) & (along <= length + params.band_px)
    if not ok.any():
        return None
    s = np.where(ok, score, -2.0)
    k = int(np.argmax(s))
    y, x = divmod(k, s.shape[1])
    best = float(s[y, x])
    if best < params.min_ncc:
        return None
    far = ok & (np.hypot(xx - x, yy - y) > params.exclusion_px)
    second = float(score[far].max()) if far.any() else -1.0
    if (1.0 - best) >= params.ratio * (1.0 - second):
        return None
    if not (0 < x < s.shape[1] - 1 and 0 < y < s.shape[0] - 1):
        return None
    ox = _parabola(score[y, x - 1], score[y, x], score[y, x + 1])
    oy = _parabola(score[y - 1, x], score[y, x], score[y + 1, x])
    sc_, sr_ = x + ox + c0 + rad, y + oy + r0 + rad
    t = ((sc_ - q[0, 0]) * e[0] + (sr_ - q[0, 1]) * e[1]) / max(length, 1e-9)
    return float(sc_), float(sr_), float(lo + np.clip(t, 0.0, 1.0) * (hi - lo)), best


def _pair_matches(master_img, slave_img, master: View, slave: View, pts, heights, params: TiePointParams,
                  progress: Progress):
    """Matches of the master points in the slave: arrays (master index, slave col, row, height,
    cross-curve offset), blunders beyond 3 NMAD of the pair's median offset dropped."""
    out = []
    for k, (c, r) in enumerate(zip(*pts)):
        if k % 32 == 0:
            progress.check()
            progress(k / max(len(pts[0]), 1))
        m = match_point(master_img, slave_img, master, slave, int(c), int(r), heights, params)
        if m is not None:
            q = _curve(master, slave, float(c), float(r), (m[2],))[0]
            out.append((k, m[0], m[1], m[2], m[0] - q[0], m[1] - q[1]))
    if not out:
        return None
    a = np.array(out)
    off = a[:, 4:6]
    med = np.median(off, axis=0)
    dist = np.hypot(*(off - med).T)
    nmad = 1.4826 * np.median(dist)
    keep = dist <= max(3.0 * nmad, 0.25)
    return a[keep]


def find_tie_points(views: Sequence[View], heights: tuple[float, float],
                    params: TiePointParams = TiePointParams(), progress: Optional[Progress] = None,
                    min_per_pair: int = 8) -> TiePoints:
    """Tie points of every pair of overlapping views: each view in turn is the master of the
    pairs it forms with the views after it; a master point matched in several slaves is one
    track seen by all of them. A pair with fewer than ``min_per_pair`` matches is an error
    naming both files (textureless, or not overlapping)."""
    progress = progress or Progress()
    images = [v.read() for v in views]
    track, view, col, row, height = [], [], [], [], []
    pairs = [(i, j) for i in range(len(views)) for j in range(i + 1, len(views))]
    done = 0
    for i in range(len(views) - 1):
        cell = int(np.clip(np.sqrt(images[i].size / params.points), 2 * params.radius + 2, params.cell))
        pts = interest_points(images[i], cell, params.radius + 2, params.min_texture)
        matched: dict[int, list] = {}
        for j in range(i + 1, len(views)):
            stage = progress.sub(done / len(pairs), (done + 1) / len(pairs),
                                 f"tie points {views[i].path} – {views[j].path}")
            a = _pair_matches(images[i], images[j], views[i], views[j], pts, heights, params, stage)
            done += 1
            if a is None or len(a) < min_per_pair:
                raise PipelineError(
                    f"{views[i].path} and {views[j].path}: {0 if a is None else len(a)} tie points found "
                    f"(at least {min_per_pair} are needed): the images are textureless where they overlap, "
                    "or they do not overlap within the height range")
            for k, sc, sr, h, *_ in a:
                matched.setdefault(int(k), []).append((j, sc, sr, h))
        for k, obs in matched.items():
            t = len(height)
            height.append(float(np.median([o[3] for o in obs])))
            track.append(t), view.append(i), col.append(float(pts[0][k])), row.append(float(pts[1][k]))
            for j, sc, sr, _ in obs:
                track.append(t), view.append(j), col.append(sc), row.append(sr)
    progress(1.0, f"{len(height)} tie points")
    return TiePoints(np.asarray(track, int), np.asarray(view, int), np.asarray(col, float),
                     np.asarray(row, float), np.asarray(height, float))
