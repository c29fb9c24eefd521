"""DSM accuracy figures: the paper's Eq. 12-15 plus SAT-PP's and xdem's statistics.

Differences are d = DSM − reference (metres; positive: the DSM is higher), on
cells valid in both.  Shares are fractions 0-1.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

#: the stable keys of a metrics block (JSON and algorithm outputs)
KEYS = ("mae", "rmse", "within_2_5m", "within_7_5m", "completeness", "bias", "median", "std",
        "nmad", "le90", "max_abs_error", "valid_cells", "reference_cells")
SLOPE_BINS = (0.0, 5.0, 10.0, 20.0, 30.0, 45.0, 90.0)




def height_metrics(estimate: np.ndarray, reference: np.ndarray,
                   region: Optional[np.ndarray] = None) -> dict:
    """Every figure of one comparison.

    Args:
        estimate, reference: same-shape arrays of heights (metres), NaN where invalid.
        region: optional bool mask restricting the comparison (a class, a slope bin).
    Returns:
        dict with :data:`KEYS` and ``estimated_cells``, ``share_below_2m``,
        ``share_2_to_5m``, ``share_above_5m``.  The figures of an empty
        comparison are None (never NaN), with ``valid_cells`` 0.
    """
    ref_ok = np.isfinite(reference)
    est_ok = np.isfinite(estimate)
    if region is not None:
        ref_ok &= region
        est_ok &= region
    both = ref_ok & est_ok
    n_ref = int(np.count_nonzero(ref_ok))
    n = int(np.count_nonzero(both))
    out = {"valid_cells": n, "reference_cells": n_ref, "estimated_cells": int(np.count_nonzero(est_ok)),
           "completeness": (n / n_ref) if n_ref else None}  # Eq. 15
    if n == 0:
        for k in KEYS + ("share_below_2m", "share_2_to_5m", "share_above_5m"):
            out.setdefault(k, None)
        return out
    d = (estimate[both] - reference[both]).astype(np.float32)
    a = np.abs(d)
    med = float(np.median(d))
    mean = float(d.mean(dtype=np.float64))
    out.update({
        "mae": float(a.mean(dtype=np.float64)),                              # Eq. 12
        "rmse": float(np.sqrt(np.mean(np.square(d, dtype=np.float64)))),     # Eq. 13
        "within_2_5m": float(np.count_nonzero(a < 2.5) / n),                 # Eq. 14, α = 2.5
        "within_7_5m": float(np.count_nonzero(a < 7.5) / n),                 # Eq. 14, α = 7.5
        "bias": mean,
        "median": med,
        "std": float(d.std(dtype=np.float64)),
        "nmad": float(1.4826 * np.median(np.abs(d - np.float32(med)))),      # normalised MAD
        "le90": float(np.quantile(a, 0.9)),                                  # linear error at 90%
        "max_abs_error": float(a.max()),
        "share_below_2m": float(np.count_nonzero(a < 2.0) / n),
        "share_2_to_5m": float(np.count_nonzero((a >= 2.0) & (a <= 5.0)) / n),
        "share_above_5m": float(np.count_nonzero(a > 5.0) / n),
    })
    return out


def by_slope(estimate: np.ndarray, reference: np.ndarray, slope: np.ndarray) -> list[dict]:
    """Metrics per slope bin of the reference (degrees, :data:`SLOPE_BINS`)."""
    rows = []
    for lo, hi in zip(SLOPE_BINS[:-1], SLOPE_BINS[1:]):
        region = (slope >= lo) & (slope < hi)
        m = height_metrics(estimate, reference, region)
        m.update({"slope_min_deg": lo, "slope_max_deg": hi})
        rows.append(m)
    return rows


def by_class(estimate: np.ndarray, reference: np.ndarray, classes: np.ndarray,
             names: Optional[dict] = None) -> dict:
    """Metrics per class value (0 and negative values are ignored)."""
    out = {}
    for value in np.unique(classes[np.isfinite(classes)] if classes.dtype.kind == "f" else classes):
        if value <= 0:
            continue
        key = (names or {}).get(int(value), str(int(value)))
        out[key] = height_metrics(estimate, reference, classes == value)
    return out


def heightmap_metrics(predicted: np.ndarray, truth: np.ndarray,
                      valid: Optional[np.ndarray] = None) -> dict:
    """The paper's Table 2 figures for height maps in image geometry.

    Args:
        predicted, truth: (rows, cols) heights in metres (NaN invalid);
        valid: optional ground-truth mask.
    """
    truth = np.where(valid, truth, np.nan) if valid is not None else truth
    m = height_metrics(predicted, truth)
    return {k: m[k] for k in ("mae", "rmse", "within_2_5m", "within_7_5m", "completeness",
                              "valid_cells", "reference_cells")}
