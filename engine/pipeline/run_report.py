"""The run report: one self-contained HTML page (pictures embedded as PNG, no script, no link
out: it opens offline) of what a DSM run did, from its :class:`.summary.RunSummary`.

Sections: the product (grid, CRS and heights, coverage, time, memory); the views (a map of
their footprints and the DSM, viewing angles, acquisition times, coverage and consistency of
each); every pair's convergence and base-to-height ratio; the orientation (tie points,
residuals before and after, corrections); the matcher and why; the DSM's hillshade and height
histogram; the quality layers' pictures; timings; the command that reproduces the run; the log.
Pictures through matplotlib's object API (:mod:`..accuracy.figures`), never pyplot.
"""
from __future__ import annotations

import html
import itertools
import os
from typing import Optional, Sequence

import numpy as np

from ..accuracy.figures import hillshade, png
from ..atomic import atomic_write_text
from .summary import RunSummary

#: the longer side (pixels) the rasters are read at for the pictures
PICTURE_PX = 700


def _e(v) -> str:
    return html.escape(str(v))


def _pct(v: Optional[float]) -> str:
    return "—" if v is None else f"{100 * v:.1f} %"


def _num(v, fmt: str = "{:.2f}") -> str:
    return "—" if v is None else fmt.format(v)


def _table(head: Optional[Sequence[str]], rows: Sequence[Sequence]) -> str:
    """A table of already escaped cells; ``head`` None: the first column as row headings."""
    h = "<tr>" + "".join(f"<th>{_e(c)}</th>" for c in head) + "</tr>" if head else ""
    cell = "<td>{}</td>" if head else "<th>{}</th>"
    body = "".join("<tr>" + cell.format(r[0]) + "".join(f"<td>{c}</td>" for c in r[1:]) + "</tr>" for r in rows)
    return f"<table>{h}{body}</table>"


def _parameters(p) -> str:
    """A view's correction: {name: value} or a list of values, numbers to 3 decimals."""
    def f(x):
        return f"{x:.3f}" if isinstance(x, (int, float)) else str(x)

    if isinstance(p, dict):
        return ", ".join(f"{k} {f(x)}" for k, x in p.items())
    return ", ".join(f(x) for x in p or [])


def line_of_sight(zenith_deg: float, azimuth_deg: float) -> np.ndarray:
    """The unit vector (east, north, up) from the ground towards the satellite."""
    z, a = np.radians(zenith_deg), np.radians(azimuth_deg)
    return np.array([np.sin(z) * np.sin(a), np.sin(z) * np.cos(a), np.cos(z)])


def pair_geometry(summary: RunSummary) -> list[tuple[int, int, float, float]]:
    """(i, j, convergence angle in degrees, base-to-height ratio 2·tan(γ/2)) of every pair of
    views with known angles."""
    out = []
    for (i, a), (j, b) in itertools.combinations(enumerate(summary.views), 2):
        if None in (a.zenith_deg, a.azimuth_deg, b.zenith_deg, b.azimuth_deg):
            continue
        cos = float(np.clip(line_of_sight(a.zenith_deg, a.azimuth_deg) @ line_of_sight(b.zenith_deg, b.azimuth_deg),
                            -1, 1))
        gamma = float(np.degrees(np.arccos(cos)))
        out.append((i, j, gamma, 2 * np.tan(np.radians(gamma) / 2)))
    return out


def _read_small(path: str) -> tuple[Optional[np.ndarray], Optional[tuple]]:
    """(band 1 read at most PICTURE_PX on its longer side (overviews used), NaN = nodata, the
    geotransform of that read), or (None, None) when it cannot be read."""
    from osgeo import gdal

    try:
        ds = gdal.Open(path)
    except RuntimeError:
        return None, None
    if ds is None:
        return None, None
    w, h = ds.RasterXSize, ds.RasterYSize
    k = max(1.0, max(w, h) / PICTURE_PX)
    bw, bh = max(1, int(round(w / k))), max(1, int(round(h / k)))
    band = ds.GetRasterBand(1)
    a = band.ReadAsArray(0, 0, w, h, buf_xsize=bw, buf_ysize=bh).astype(np.float64)
    nd = band.GetNoDataValue()
    if nd is not None and np.isfinite(nd):
        a[a == nd] = np.nan
    gt = ds.GetGeoTransform()
    return a, (gt[0], gt[1] * w / bw, 0.0, gt[3], 0.0, gt[5] * h / bh)


def _footprint_map(summary: RunSummary, dsm_gt: Optional[tuple]) -> str:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.5, 4.6), layout="constrained")
    ax = fig.add_subplot(111)
    for i, v in enumerate(summary.views):
        if v.footprint:
            ring = np.array(v.footprint + v.footprint[:1])
            ax.plot(ring[:, 0], ring[:, 1], lw=1.5, label=f"{i}: {os.path.basename(v.path)}")
    if dsm_gt is not None and summary.dsm_size and summary.crs:
        from pyproj import CRS, Transformer

        cols, rows = summary.dsm_size
        gt = dsm_gt
        x = [gt[0], gt[0] + cols * gt[1], gt[0] + cols * gt[1], gt[0], gt[0]]
        y = [gt[3], gt[3], gt[3] + rows * gt[5], gt[3] + rows * gt[5], gt[3]]
        lon, lat = Transformer.from_crs(CRS.from_user_input(summary.crs), "EPSG:4326", always_xy=True).transform(x, y)
        ax.fill(lon, lat, color="0.3", alpha=0.25, label="DSM")
    ax.set_xlabel("longitude (°)")
    ax.set_ylabel("latitude (°)")
    ax.set_aspect(1 / max(0.05, np.cos(np.radians(np.mean(ax.get_ylim())))))
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    ax.set_title("Footprints at mid height")
    return png(fig)


def _dsm_pictures(summary: RunSummary) -> tuple[list[str], Optional[tuple]]:
    """(picture data URIs: hillshade, histogram, quality layers; the DSM's full geotransform)."""
    from matplotlib.figure import Figure
    from osgeo import gdal

    pics: list[str] = []
    if not summary.dsm or not os.path.exists(summary.dsm):
        return pics, None
    full_gt = gdal.Open(summary.dsm).GetGeoTransform()
    z, gt = _read_small(summary.dsm)
    if z is None or not np.isfinite(z).any():
        return pics, full_gt
    fig = Figure(figsize=(10, 4.2), layout="constrained")
    ax = fig.add_subplot(121)
    ax.imshow(hillshade(z, abs(gt[1])), cmap="gray", vmin=0, vmax=1)
    im = ax.imshow(z, cmap="terrain", alpha=0.45)
    fig.colorbar(im, ax=ax, shrink=0.8, label="height (m)")
    ax.set_title("DSM (hillshade, heights)")
    ax.set_axis_off()
    ax2 = fig.add_subplot(122)
    ax2.hist(z[np.isfinite(z)], bins=80, color="#4a7")
    ax2.set_xlabel(f"height (m, {summary.vertical_datum or 'ellipsoid'})")
    ax2.set_ylabel("cells (as pictured)")
    ax2.set_title("Height histogram")
    pics.append(png(fig))
    if summary.quality:
        fig = Figure(figsize=(12, 3.4), layout="constrained")
        specs = [("points", "points per cell", "viridis"), ("spread", "spread of heights (m)", "magma"),
                 ("views", "views contributing", "cividis"), ("filled", "filled cells", "Reds")]
        for k, (name, title, cmap) in enumerate(specs):
            a, _ = _read_small(summary.quality.get(name, ""))
            ax = fig.add_subplot(1, 4, k + 1)
            ax.set_axis_off()
            ax.set_title(title, fontsize=9)
            if a is None:
                continue
            if name == "views":
                a = np.vectorize(lambda b: bin(int(b)).count("1"))(np.nan_to_num(a).astype(np.int64)).astype(float)
            if name == "spread":
                hi = np.nanpercentile(a, 98) if np.isfinite(a).any() else 1.0
                im = ax.imshow(a, cmap=cmap, vmin=0, vmax=hi)
            elif name == "filled":
                im = ax.imshow(a, cmap=cmap, vmin=0, vmax=1)
                ax.set_title(f"{title}: {100 * np.nanmean(a):.1f} %", fontsize=9)
            else:
                im = ax.imshow(a, cmap=cmap, vmin=0)
            fig.colorbar(im, ax=ax, shrink=0.7)
        pics.append(png(fig))
    return pics, full_gt


CSS = ("body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:0.6em 0}td,th{border:1px solid #bbb;padding:3px 7px;"
       "font-size:13px;text-align:left}th{background:#eee}h2{border-bottom:1px solid #ccc;margin-top:1.6em}"
       "pre{background:#f4f4f4;padding:8px;white-space:pre-wrap;font-size:12px}img{max-width:100%}")


def render(summary: RunSummary, command: Optional[str] = None, log: str = "",
           log_path: Optional[str] = None) -> str:
    """The report's HTML."""
    s = summary
    pictures, dsm_gt = _dsm_pictures(s)
    total = sum(v for k, v in s.timings_s.items())
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>TC-SatMVS run: "
             f"{_e(os.path.basename(s.dsm or 'DSM'))}</title><style>{CSS}</style></head><body>",
             f"<h1>DSM run report: {_e(os.path.basename(s.dsm or ''))}</h1>"]
    cols, rows = s.dsm_size or (None, None)
    facts = [("DSM", _e(s.dsm)), ("Size", f"{cols} × {rows} cells of {_num(s.resolution_m)} m"),
             ("CRS", _e(s.crs_name or s.crs)), ("Heights", _e(s.vertical_datum or "ellipsoid")),
             ("Cells with a height", _pct(s.dsm_valid_cells)), ("Of which filled", _pct(s.dsm_filled_cells)),
             ("Points", f"{s.points:,}" if s.points is not None else "—"),
             ("Point cloud", _e(s.point_cloud or "—")), ("Time", f"{total:.1f} s"),
             ("Peak memory", ", ".join(f"{k} {v:.0f} MB" for k, v in (s.peak_memory_mb or {}).items()) or "—")]
    parts.append(_table(None, facts))
    parts.append("<h2>Views</h2>")
    parts.append(f"<img src='{_footprint_map(s, dsm_gt)}' alt='footprints'>")
    rows_v = []
    for i, v in enumerate(s.views):
        size = f"{v.window[2]} × {v.window[3]} at ({v.window[0]}, {v.window[1]})" if v.window else (
            f"{v.size[0]} × {v.size[1]}" if v.size else "—")
        rows_v.append([str(i) + (" (reference)" if v.path == s.reference else ""), _e(os.path.basename(v.path)),
                       size, _num(v.zenith_deg, "{:.1f}°"), _num(v.azimuth_deg, "{:.1f}°"), _e(v.acquired or "—"),
                       _pct(v.height_map_valid), _pct(v.consistent), _pct(v.rescued)])
    parts.append(_table(["#", "file", "pixels (window)", "zenith", "azimuth", "acquired", "height map",
                         "consistent", "rescued by σ"], rows_v))
    pairs = pair_geometry(s)
    if pairs:
        parts.append("<h3>Pairs</h3>" + _table(["pair", "convergence", "base-to-height"], [
            [f"{i} – {j}", f"{g:.2f}°", f"{bh:.3f}"] for i, j, g, bh in pairs]))
    parts.append("<h2>Orientation</h2>")
    o = s.orientation
    if o:
        parts.append(f"<p>Model <b>{_e(o.get('model'))}</b>, held by {_e(o.get('anchor', o.get('datum')))}, "
                     f"{_e(o.get('tracks'))} tie-point tracks, {_e(o.get('rejected_observations'))} observations "
                     "rejected.</p>")
        parts.append(_table(["view", "tie points", "RMS before (px)", "RMS after (px)", "max after (px)",
                             "correction"], [
            [_e(os.path.basename(v.get("file", ""))), _e(v.get("tie_points")), _num(v.get("rms_before_px"), "{:.3f}"),
             _num(v.get("rms_after_px"), "{:.3f}"), _num(v.get("max_after_px"), "{:.3f}"),
             _e(_parameters(v.get("parameters")))] for v in o.get("views", [])]))
    else:
        parts.append("<p>The RPCs were used as delivered (no orientation).</p>")
    parts.append("<h2>Matching</h2>")
    hr = s.height_range_m
    match = [("Matcher", _e(s.method)), ("Chosen", _e(s.method_reason or ("given" if not s.method_automatic else ""))),
             ("Reference GSD", _num(s.reference_gsd_m, "{:.3f} m")), ("Device", _e(s.device)),
             ("Heights searched", f"{hr[0]:.1f} – {hr[1]:.1f} m (ellipsoidal)" + (
                 f", from the {_e(s.height_range_from)}" if s.height_range_from else "") if hr else "—"),
             ("Initial DEM", _e((s.initial_dem or {}).get("path", "—"))),
             ("Extent", _e((s.extent or {}).get("crs", "—"))), ("Tile", _e(s.tile_size or "—")),
             ("Scheduler", _e(s.scheduler or "in-process")), ("Adaptation", _e(s.adaptation or "—")),
             ("Fusion", _e(f"{s.aggregation} cells, median {s.median_size}, min. confidence {s.min_confidence}"))]
    parts.append(_table(None, match))
    parts.append("<h2>DSM</h2>")
    parts.extend(f"<img src='{p}' alt='DSM'>" for p in pictures)
    parts.append("<h2>Timings</h2>" + _table(["stage", "seconds"], [
        [_e(k), f"{v:.1f}"] for k, v in s.timings_s.items()] + [["total", f"{total:.1f}"]]))
    parts.append("<h2>Reproduce</h2><pre>" + _e(command or "(run through the engine: no command recorded)") + "</pre>")
    if log:
        where = f" (also in {_e(log_path)})" if log_path else ""
        parts.append(f"<h2>Log</h2><details><summary>{len(log.splitlines())} lines{where}</summary>"
                     f"<pre>{_e(log)}</pre></details>")
    parts.append("</body></html>")
    return "\n".join(parts)


def write_run_report(summary: RunSummary, path: str, command: Optional[str] = None, log: str = "") -> str:
    """The report at ``path`` and the log beside it (``<stem>.log``), each atomically; returns ``path``."""
    log_path = os.path.splitext(path)[0] + ".log"
    if log:
        atomic_write_text(log_path, log)
    atomic_write_text(path, render(summary, command, log, log_path if log else None))
    return path


__all__ = ["write_run_report", "render", "pair_geometry", "line_of_sight"]
