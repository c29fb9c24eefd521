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

The master view is searched block by block (``BLOCK_PX`` a side, whole interest-point cells), each
block read with a halo and the slave windows its points' curves need, so memory does not grow
with the image; the points and matches are those of the whole image (the cells, the filters'
support and the windows are the same).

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


BLOCK_PX = 1024        # master pixels a side of a block (its arrays: about 0.1 GB)
SAMPLE_PX = 2048       # the master's robust scale from at most this many pixels a side (decimated)
_FILTER_HALO = 10      # pixels the corner strength depends on around a pixel (σ 0.7 and 1.5, gradient)


@dataclasses.dataclass(frozen=True)
class ImageWindow:
    """Pixels [row0:row0 + rows, col0:col0 + cols] of band 1 of an image of ``size`` (width,
    height), float32; the window is clipped to the image."""

    data: np.ndarray
    col0: int
    row0: int
    size: tuple[int, int]

    @classmethod
    def read(cls, view: View, c0: int, r0: int, c1: int, r1: int) -> "ImageWindow":
        """Pixels [r0:r1, c0:c1] of ``view``, clipped to it."""
        c0, r0, c1, r1 = max(c0, 0), max(r0, 0), min(c1, view.width), min(r1, view.height)
        return cls(view.read(c0, r0, max(c1 - c0, 0), max(r1 - r0, 0)), c0, r0, (view.width, view.height))

    def holds(self, cols: np.ndarray, rows: np.ndarray) -> bool:
        """Whether bilinear samples at image pixels (cols, rows) read only this window's pixels, or
        clamp at the image's own edges, as they would in the whole image."""
        c1, r1 = self.col0 + self.data.shape[1], self.row0 + self.data.shape[0]
        return bool((self.col0 == 0 or cols.min() >= self.col0) and (self.row0 == 0 or rows.min() >= self.row0)
                    and (c1 == self.size[0] or cols.max() <= c1 - 1)
                    and (r1 == self.size[1] or rows.max() <= r1 - 1))

    def crop(self, c0: int, r0: int, c1: int, r1: int) -> Optional[np.ndarray]:
        """Image pixels [r0:r1, c0:c1] (within the image), or None where the window lacks some."""
        rows, cols = self.data.shape
        if c0 < self.col0 or r0 < self.row0 or c1 > self.col0 + cols or r1 > self.row0 + rows:
            return None
        return self.data[r0 - self.row0:r1 - self.row0, c0 - self.col0:c1 - self.col0]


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


def robust_scale(view: View) -> tuple[float, float]:
    """(median, 1.4826 MAD) of ``view``'s matched band (band 1 for a mean of bands) in its
    window, from a nearest-neighbour decimation to at most
    ``SAMPLE_PX`` a side (the whole image when it is smaller): the interest points' scale."""
    from osgeo import gdal

    bw, bh = min(view.width, SAMPLE_PX), min(view.height, SAMPLE_PX)
    ds = gdal.Open(view.path)  # held while its band is read
    a = ds.GetRasterBand(max(1, view.band)).ReadAsArray(view.col0, view.row0, view.width, view.height, bw, bh)
    a = a.astype(np.float32).astype(np.float64)
    med = float(np.median(a))
    return med, float(1.4826 * np.median(np.abs(a - med)) or (a.std() or 1.0))


def corner_strength(img: np.ndarray, scale: tuple[float, float]) -> np.ndarray:
    """(H, W) float64 Shi–Tomasi strength: the smaller eigenvalue of the structure tensor of the
    image scaled to unit robust spread (``scale`` = (median, spread)). A pixel depends on
    ``_FILTER_HALO`` pixels around it."""
    med, spread = scale
    a = (np.asarray(img, dtype=np.float64) - med) / spread
    gy, gx = np.gradient(ndimage.gaussian_filter(a, 0.7))
    sxx = ndimage.gaussian_filter(gx * gx, 1.5)
    syy = ndimage.gaussian_filter(gy * gy, 1.5)
    sxy = ndimage.gaussian_filter(gx * gy, 1.5)
    return 0.5 * (sxx + syy) - np.sqrt(0.25 * (sxx - syy) ** 2 + sxy ** 2)


def interest_points(window: ImageWindow, block: tuple[int, int, int, int], cell: int,
                    scale: tuple[float, float], min_texture: float) -> tuple[np.ndarray, np.ndarray]:
    """(cols, rows) int image pixels: the strongest corner of every cell x cell block of the image
    rows [r0, r1) and columns [c0, c1) (``block``, whole cells from the image's cell grid, the
    last one cut at the margin) whose strength reaches ``min_texture``; ``window`` holds the block
    and ``_FILTER_HALO`` pixels around it (or the image's edge)."""
    r0, r1, c0, c1 = block
    lam = corner_strength(window.data, scale)
    out_c, out_r = [], []
    for rr in range(r0, r1, cell):
        for cc in range(c0, c1, cell):
            sub = lam[rr - window.row0:min(rr + cell, r1) - window.row0,
                      cc - window.col0:min(cc + cell, c1) - window.col0]
            if sub.size == 0:
                continue
            k = int(np.argmax(sub))
            dr, dc = divmod(k, sub.shape[1])
            if sub[dr, dc] >= min_texture:
                out_r.append(rr + dr)
                out_c.append(cc + dc)
    return np.asarray(out_c, int), np.asarray(out_r, int)


def master_blocks(view: View, cell: int, margin: int) -> list[tuple[int, int, int, int]]:
    """(r0, r1, c0, c1) of the master's blocks: whole cells of the grid that starts ``margin``
    pixels in, about ``BLOCK_PX`` a side, together the cells of the whole image."""
    step = max(1, BLOCK_PX // cell) * cell
    return [(r, min(r + step, view.height - margin), c, min(c + step, view.width - margin))
            for r in range(margin, view.height - margin, step) for c in range(margin, view.width - margin, step)]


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


def _search_curve(master: View, slave: View, c: float, r: float, heights: tuple[float, float]) -> np.ndarray:
    """(3, 2) slave (col, row) of the master pixel (c, r) at the lowest, middle and highest height."""
    lo, hi = heights
    return _curve(master, slave, c, r, np.array([lo, 0.5 * (lo + hi), hi]))


def search_window(q: np.ndarray, params: TiePointParams) -> tuple[int, int, int, int]:
    """(c0, r0, c1, r1) slave pixels, not clipped: the window that holds the curve ``q`` ((n, 2)
    col, row), ± the band, + the template."""
    pad = int(np.ceil(params.band_px)) + params.radius + 2
    return (int(np.floor(q[:, 0].min())) - pad, int(np.floor(q[:, 1].min())) - pad,
            int(np.ceil(q[:, 0].max())) + pad + 1, int(np.ceil(q[:, 1].max())) + pad + 1)


def match_point(master_img: ImageWindow, slave_img: ImageWindow, master: View, slave: View, c: int, r: int,
                heights: tuple[float, float], params: TiePointParams,
                prior: Optional[np.ndarray] = None,
                curve: Optional[np.ndarray] = None) -> Optional[tuple[float, float, float, float]]:
    """(slave col, slave row, first-guess height, NCC) of master pixel (c, r), or None (also where
    a window lacks the pixels the template or the search needs).

    ``prior``: (2,) expected pointing offset in the slave (pixels), added to the curve;
    ``curve``: the point's :func:`_search_curve`, when already computed."""
    lo, hi = heights
    rad = params.radius
    mid = 0.5 * (lo + hi)
    q = _search_curve(master, slave, c, r, heights) if curve is None else curve
    if not np.all(np.isfinite(q)):
        return None
    if prior is not None:
        q = q + prior
    # local master→slave Jacobian at mid height: the template is the master patch in slave geometry
    lon, lat = master.rpc.localize(np.array([c, c + 1.0, c]), np.array([r, r, r + 1.0]), np.full(3, mid))
    pc, pr = slave.rpc.project(lon, lat, np.full(3, mid))
    jac = np.array([[pc[1] - pc[0], pc[2] - pc[0]], [pr[1] - pr[0], pr[2] - pr[0]]])
    if not np.all(np.isfinite(jac)) or abs(np.linalg.det(jac)) < 1e-6:
        return None
    inv = np.linalg.inv(jac)
    u = np.arange(-rad, rad + 1, dtype=np.float64)
    uu, vv = np.meshgrid(u, u)  # slave offsets (col, row) of the template's pixels
    dc = inv[0, 0] * uu + inv[0, 1] * vv
    dr = inv[1, 0] * uu + inv[1, 1] * vv
    if not master_img.holds(c + dc, r + dr):
        return None
    template = ndimage.map_coordinates(master_img.data, [(r - master_img.row0) + dr, (c - master_img.col0) + dc],
                                       order=1, mode="nearest")
    c0, r0, c1, r1 = search_window(q, params)
    cols, rows = slave_img.size
    c0, r0, c1, r1 = max(c0, 0), max(r0, 0), min(c1, cols), min(r1, rows)
    if c1 - c0 < 2 * rad + 3 or r1 - r0 < 2 * rad + 3:
        return None
    window = slave_img.crop(c0, r0, c1, r1)
    if window is None:
        return None
    score = _ncc_map(window.astype(np.float64), template)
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


def _block_matches(master_img: ImageWindow, slave_img: ImageWindow, master: View, slave: View, pts, ids,
                   curves, heights, params: TiePointParams, progress: Progress) -> list[tuple]:
    """Matches of the master points ``pts`` (cols, rows; their ids ``ids``, their search curves
    ``curves``) in the slave: rows (id, slave col, row, height, cross-curve offset col, row)."""
    out = []
    for k, c, r, q in zip(ids, *pts, curves):
        if k % 32 == 0:
            progress.check()
        m = match_point(master_img, slave_img, master, slave, int(c), int(r), heights, params, curve=q)
        if m is not None:
            q = _curve(master, slave, float(c), float(r), (m[2],))[0]
            out.append((k, m[0], m[1], m[2], m[0] - q[0], m[1] - q[1]))
    return out


def _on_valid(rows: list[tuple], slave: View, window: ImageWindow) -> list[tuple]:
    """The matches ``rows`` (id, slave col, row, …) that land on the slave's valid pixels
    (:meth:`..views.View.read_valid`: not nodata, not masked) within ``window``."""
    if not rows:
        return rows
    h, w = window.data.shape
    valid = slave.read_valid(window.col0, window.row0, w, h)
    if valid.all():
        return rows
    out = []
    for row in rows:
        c, r = int(round(row[1])) - window.col0, int(round(row[2])) - window.row0
        if 0 <= r < h and 0 <= c < w and valid[r, c]:
            out.append(row)
    return out


def _drop_blunders(rows: list[tuple]) -> Optional[np.ndarray]:
    """The matches of one pair (rows of :func:`_block_matches`, by id) without those beyond 3
    NMAD of the pair's median cross-curve offset (a pointing error, near constant); None if none."""
    if not rows:
        return None
    a = np.array(sorted(rows, key=lambda row: row[0]))
    off = a[:, 4:6]
    med = np.median(off, axis=0)
    dist = np.hypot(*(off - med).T)
    nmad = 1.4826 * np.median(dist)
    keep = dist <= max(3.0 * nmad, 0.25)
    return a[keep]


def _slave_window(slave: View, curves: Sequence[np.ndarray], params: TiePointParams) -> Optional[ImageWindow]:
    """The slave pixels the search along ``curves`` (those of a master block's points,
    :func:`_search_curve`) needs (the union of their search windows), read; None where no curve
    falls in the slave."""
    boxes = [search_window(q, params) for q in curves if np.all(np.isfinite(q))]
    if not boxes:
        return None
    b = np.array(boxes)
    c0, r0 = max(int(b[:, 0].min()), 0), max(int(b[:, 1].min()), 0)
    c1, r1 = min(int(b[:, 2].max()), slave.width), min(int(b[:, 3].max()), slave.height)
    return ImageWindow.read(slave, c0, r0, c1, r1) if c1 > c0 and r1 > r0 else None


def find_tie_points(views: Sequence[View], heights: tuple[float, float],
                    params: TiePointParams = TiePointParams(), progress: Optional[Progress] = None,
                    min_per_pair: int = 8) -> TiePoints:
    """Tie points of every pair of overlapping views: each view in turn is the master of the
    pairs it forms with the views after it; a master point matched in several slaves is one
    track seen by all of them. A pair with fewer than ``min_per_pair`` matches is an error
    naming both files (textureless, or not overlapping). The master is read block by block
    (``BLOCK_PX``), each slave in the window a block's search needs."""
    progress = progress or Progress()
    track, view, col, row, height = [], [], [], [], []
    n_pairs = len(views) * (len(views) - 1) // 2
    margin = params.radius + 2
    halo = _FILTER_HALO + 4 * (params.radius + 1)  # filters, and the template of a view up to 4 x finer
    done = 0
    for i in range(len(views) - 1):
        master, slaves = views[i], range(i + 1, len(views))
        cell = int(np.clip(np.sqrt(master.width * master.height / params.points), 2 * params.radius + 2,
                           params.cell))
        scale = robust_scale(master)
        blocks = master_blocks(master, cell, margin)
        stage = progress.sub(done / n_pairs, (done + len(slaves)) / n_pairs,
                             f"tie points {master.path} – " + ", ".join(views[j].path for j in slaves))
        cols, rows, raw = [], [], {j: [] for j in slaves}
        for b, (r0, r1, c0, c1) in enumerate(blocks):
            stage.check()
            stage(b / len(blocks))
            win = ImageWindow.read(master, c0 - halo, r0 - halo, c1 + halo, r1 + halo)
            pts = interest_points(win, (r0, r1, c0, c1), cell, scale, params.min_texture)
            valid = master.read_valid(c0, r0, c1 - c0, r1 - r0)  # no tie point on nodata or masked pixels
            if not valid.all():
                keep = valid[pts[1] - r0, pts[0] - c0]
                pts = (pts[0][keep], pts[1][keep])
            ids = range(len(cols), len(cols) + len(pts[0]))
            for j in slaves:
                curves = [_search_curve(master, views[j], int(c), int(r), heights) for c, r in zip(*pts)]
                slave_win = _slave_window(views[j], curves, params)
                if slave_win is not None:
                    found = _block_matches(win, slave_win, master, views[j], pts, ids, curves, heights, params,
                                           stage)
                    raw[j] += _on_valid(found, views[j], slave_win)
            cols += pts[0].tolist()
            rows += pts[1].tolist()
        # ids in the order of the image's cells, row by row, as one search of the whole image
        cols, rows = np.asarray(cols, int), np.asarray(rows, int)
        order = np.lexsort(((cols - margin) // cell, (rows - margin) // cell))
        rank = np.empty_like(order)
        rank[order] = np.arange(order.size)
        pts = (cols[order], rows[order])
        matched: dict[int, list] = {}
        for j in slaves:
            a = _drop_blunders([(int(rank[k]), *rest) for k, *rest in raw[j]])
            done += 1
            if a is None or len(a) < min_per_pair:
                raise PipelineError(
                    f"{master.path} and {views[j].path}: {0 if a is None else len(a)} tie points found "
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
