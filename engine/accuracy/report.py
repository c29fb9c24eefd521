"""The accuracy report: a self-contained HTML page (plots embedded) and a JSON file.

Plots use matplotlib's object API (``Figure`` + Agg canvas), never pyplot, so
the report can be written inside QGIS without touching its GUI backend.
"""
from __future__ import annotations

import html
import json
from typing import Callable, Optional

import numpy as np

from ..atomic import atomic_write_text
from ..geotiff import gdal_cache_limit, geotiff_writer
from .evaluate import Evaluation
from .figures import hillshade as _hillshade
from .figures import png as _png

LABELS = {
    "mae": ("MAE", "m"), "rmse": ("RMSE", "m"), "within_2_5m": ("< 2.5 m", "%"),
    "within_7_5m": ("< 7.5 m", "%"), "completeness": ("Completeness", "%"), "bias": ("Mean (bias)", "m"),
    "median": ("Median", "m"), "std": ("Std. dev.", "m"), "nmad": ("NMAD", "m"), "le90": ("LE90", "m"),
    "max_abs_error": ("Max |d|", "m"), "share_below_2m": ("|d| < 2 m", "%"),
    "share_2_to_5m": ("2 m ≤ |d| ≤ 5 m", "%"), "share_above_5m": ("|d| > 5 m", "%"),
    "valid_cells": ("Cells valid in both", ""), "reference_cells": ("Reference cells", ""),
}


def write_json(evaluation: Evaluation, path: str) -> None:
    """Every figure as JSON (stable keys; shares as fractions; no NaN, ever)."""
    atomic_write_text(path, json.dumps(evaluation.summary, indent=2, allow_nan=False))


def write_difference(evaluation: Evaluation, path: str) -> None:
    """DSM − reference (co-registered when available) as a float32 GeoTIFF, nodata −9999, strip
    by strip from the staged grids."""
    from .evaluate import _Strips

    st = evaluation.staged
    strips = _Strips(st, evaluation.geotransform[5] < 0)
    with gdal_cache_limit(int(evaluation.max_memory_gb * 1024**3 / 8)), geotiff_writer(
            path, st.grid.width, st.grid.height, nodata=-9999.0, geotransform=evaluation.geotransform,
            wkt=evaluation.wkt, overviews=True, unit="metre") as write:
        for strip in strips(evaluation.shift):
            est = strip["coregistered"] if evaluation.shift is not None else strip["estimate"]
            write(est - strip["reference"], strip["r0"], 0)


def _fmt(key: str, value) -> str:
    if value is None:
        return "—"
    unit = LABELS.get(key, ("", ""))[1]
    if unit == "%":
        return f"{100 * value:.2f}"
    if unit == "":
        return f"{int(value):,}"
    return f"{value:.3f}"


def _plots(ev: Evaluation) -> dict:
    from matplotlib.colors import TwoSlopeNorm
    from matplotlib.figure import Figure

    pic = ev.pictures
    cell = abs(ev.geotransform[1]) * pic.step
    est = pic.coregistered if pic.coregistered is not None else pic.estimate
    d = est - pic.reference
    finite = np.isfinite(d)
    lim = max(float(np.quantile(np.abs(d[finite]), 0.99)) if finite.any() else 1.0, 0.1)
    plots = {}

    fig = Figure(figsize=(7.5, 6))
    ax = fig.add_subplot(111)
    im = ax.imshow(d, cmap="RdBu_r", norm=TwoSlopeNorm(0.0, -lim, lim), interpolation="nearest")
    ax.set_title("DSM − reference" + (" (co-registered)" if pic.coregistered is not None else ""))
    ax.set_xticks([]), ax.set_yticks([])
    fig.colorbar(im, ax=ax, label="metres (red: DSM higher)", shrink=0.85)
    plots["difference"] = _png(fig)

    fig = Figure(figsize=(7.5, 3.6))
    ax = fig.add_subplot(111)
    ax.stairs(pic.raw_counts, pic.bins, color="0.4", label="raw")
    if pic.coregistered_counts is not None:
        ax.stairs(pic.coregistered_counts, pic.bins, fill=True, alpha=0.6, color="tab:blue", label="co-registered")
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("DSM − reference (m)"), ax.set_ylabel("cells")
    ax.set_yscale("log")
    ax.legend()
    plots["histogram"] = _png(fig)

    fig = Figure(figsize=(10, 4.6))
    for k, (z, title) in enumerate(((est, "DSM"), (pic.reference, "Reference"))):
        ax = fig.add_subplot(1, 2, k + 1)
        ax.imshow(_hillshade(z, cell), cmap="gray", vmin=0, vmax=1, interpolation="nearest")
        ax.set_title(f"{title} (hillshade)"), ax.set_xticks([]), ax.set_yticks([])
    plots["hillshades"] = _png(fig)

    fig = Figure(figsize=(7.5, 3.6))
    ax = fig.add_subplot(111)
    bins_ = ev.summary.get("coregistered", ev.summary)["slope_bins"]
    centres = [0.5 * (b["slope_min_deg"] + b["slope_max_deg"]) for b in bins_]
    for key, style in (("rmse", "o-"), ("mae", "s-"), ("nmad", "^-")):
        vals = [b[key] if b[key] is not None else np.nan for b in bins_]
        ax.plot(centres, vals, style, label=LABELS[key][0])
    ax.set_xlabel("reference slope (degrees)"), ax.set_ylabel("metres")
    ax.set_title("Error against slope"), ax.grid(alpha=0.3), ax.legend()
    plots["slope"] = _png(fig)
    return plots


def _table(blocks: dict, keys=tuple(LABELS)) -> str:
    head = "".join(f"<th>{html.escape(name)}</th>" for name in blocks)
    rows = []
    for k in keys:
        label, unit = LABELS[k]
        cells = "".join(f"<td>{_fmt(k, b.get(k))}</td>" for b in blocks.values())
        rows.append(f"<tr><th>{html.escape(label)}{' (' + unit + ')' if unit else ''}</th>{cells}</tr>")
    return f"<table><tr><th></th>{head}</tr>{''.join(rows)}</table>"


def _rows_table(rows: dict, keys=("mae", "rmse", "within_2_5m", "within_7_5m", "completeness",
                                  "bias", "nmad", "valid_cells")) -> str:
    head = "".join(f"<th>{html.escape(LABELS[k][0])}</th>" for k in keys)
    body = "".join(f"<tr><th>{html.escape(name)}</th>" + "".join(f"<td>{_fmt(k, m.get(k))}</td>" for k in keys)
                   + "</tr>" for name, m in rows.items())
    return f"<table><tr><th></th>{head}</tr>{body}</table>"


def write_html(ev: Evaluation, path: str, title: str = "DSM accuracy report") -> None:
    """Write :func:`html_page` atomically."""
    atomic_write_text(path, html_page(ev, title))


def html_page(ev: Evaluation, title: str = "DSM accuracy report") -> str:
    """A self-contained HTML page (images embedded as data URIs)."""
    s = ev.summary
    blocks = {"raw": s}
    if "coregistered" in s:
        blocks["co-registered"] = s["coregistered"]
    plots = _plots(ev)
    parts = [f"<h1>{html.escape(title)}</h1>"]
    prov = s["provenance"]
    parts.append("<h2>Summary</h2>" + _table(blocks))
    if "shift" in s:
        sh = s["shift"]
        parts.append(f"<p>Nuth &amp; Kääb co-registration: the DSM moves onto the reference by "
                     f"dx = {sh['dx']:.3f} m (east), dy = {sh['dy']:.3f} m (north), dz = {sh['dz']:.3f} m "
                     f"({sh['iterations']} iterations{'' if sh['converged'] else ', not converged'}).</p>")
    parts.append(f'<h2>Differences</h2><img src="{plots["difference"]}"><img src="{plots["histogram"]}">')
    parts.append(f'<h2>Surfaces</h2><img src="{plots["hillshades"]}">')
    for name, block in blocks.items():
        if "classes" in block:
            parts.append(f"<h2>Per class ({name})</h2>" + _rows_table(block["classes"]))
    slope_rows = {f"{b['slope_min_deg']:.0f}–{b['slope_max_deg']:.0f}°": b
                  for b in blocks[list(blocks)[-1]]["slope_bins"]}
    parts.append(f'<h2>By slope ({list(blocks)[-1]})</h2><img src="{plots["slope"]}">' + _rows_table(slope_rows))
    items = []
    for role in ("dsm", "reference"):
        p = prov[role]
        items.append(f"<li><b>{role}</b>: {html.escape(p['path'])} — {html.escape(p['crs'])}, cell "
                     f"{p['cell_m'][0]:.3f} × {p['cell_m'][1]:.3f} m, {p['size'][0]} × {p['size'][1]}, "
                     f"heights {html.escape(p['vertical'])}</li>")
    if prov.get("classes"):
        items.append(f"<li><b>classes</b>: {html.escape(prov['classes'])}</li>")
    if prov.get("region"):
        items.append(f"<li><b>region</b>: {html.escape(prov['region']['path'])}, cells ≥ "
                     f"{prov['region']['min_value']:g}</li>")
    if prov.get("reference_resampling"):
        items.append(f"<li>reference resampled onto the DSM grid by {prov['reference_resampling']}</li>")
    items.append(f"<li>evaluation grid: the {prov['evaluation_grid']}'s, cell "
                 f"{prov['evaluation_cell_m'][0]:.3f} m; differences are {html.escape(prov['difference'])}</li>")
    items.append(f"<li>date: {prov['date']}; metrics after Zhao et al. 2024 (Eq. 12–15), SAT-PP and "
                 "xdem (NMAD, LE90); co-registration after Nuth &amp; Kääb (2011)</li>")
    parts.append("<h2>Provenance</h2><ul>" + "".join(items) + "</ul>")
    style = ("body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
             "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
             "text-align:right}th{background:#f0f0f0}img{max-width:100%;display:block;margin:0.5em 0}")
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
            f"<style>{style}</style></head><body>{''.join(parts)}</body></html>")


def write_report(ev: Evaluation, html_path: Optional[str] = None, json_path: Optional[str] = None,
                 difference_path: Optional[str] = None,
                 is_canceled: Optional[Callable[[], bool]] = None) -> None:
    """Write the asked-for outputs. The page (its plots: the slow part) is rendered first and
    cancellation asked before anything is written, so a canceled report leaves none of them."""
    def check():
        if is_canceled is not None and is_canceled():
            raise InterruptedError("canceled")

    check()
    page = html_page(ev) if html_path else None
    check()
    if json_path:
        write_json(ev, json_path)
    if difference_path:
        write_difference(ev, difference_path)
    if page is not None:
        atomic_write_text(html_path, page)
