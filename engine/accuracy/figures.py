"""Figures shared by the HTML reports: PNG data URIs of matplotlib figures (object API, no pyplot,
so that a report can be made inside QGIS), thinning, hillshade."""
from __future__ import annotations

import base64
import io

import numpy as np


def png(fig) -> str:
    """A matplotlib Figure as a PNG data URI (the page opens offline). A figure with a layout
    engine (``layout="constrained"``) is saved as laid out; another is cropped to its content
    (``bbox_inches="tight"``, which draws the figure twice: a quarter of a report's figure time)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    tight = {} if fig.get_layout_engine() is not None else {"bbox_inches": "tight"}
    fig.savefig(buf, format="png", dpi=100, **tight)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def thin(a: np.ndarray, size: int = 900) -> np.ndarray:
    """Every k-th row and column, k such that the longer side is at most ``size``."""
    step = max(1, int(np.ceil(max(a.shape) / size)))
    return a[::step, ::step]


def hillshade(z: np.ndarray, cell: float) -> np.ndarray:
    """Shading 0–1 of heights ``z`` (m) on cells of ``cell`` m, light from the north-west at 45°."""
    dz_dr, dz_dc = np.gradient(np.nan_to_num(z, nan=float(np.nanmedian(z))), cell)
    slope = np.arctan(np.hypot(dz_dc, dz_dr))
    aspect = np.arctan2(-dz_dc, dz_dr)
    az, alt = np.radians(360.0 - 315.0 + 90.0), np.radians(45.0)
    shade = np.sin(alt) * np.cos(slope) + np.cos(alt) * np.sin(slope) * np.cos(az - aspect)
    return np.where(np.isfinite(z), np.clip(shade, 0, 1), np.nan)
