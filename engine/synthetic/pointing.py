"""Where a view really points: the delivered RPC's bias and the attitude jitter.

A delivered RPC is fitted to the camera as the ground segment knows it; the true line of sight
differs by a bias in image space (Grodecki & Dial 2003: an offset and, over long images, a drift)
and by attitude jitter no RPC follows. Pixel convention RPC native; the bias as in
:mod:`..rpc.bias` (Eq. 2.1), delivered (col, row) = true (col, row) + the bias.
"""
from __future__ import annotations

import numpy as np

from ..rpc import RPCModel
from ..rpc.bias import apply_correction
from .realism import Realism

#: jitter components per view and their periods (rows): micro-vibrations of tens to hundreds of rows
JITTER_COMPONENTS = 2
JITTER_PERIODS = (40.0, 400.0)


def pointing_error(rng: np.random.Generator, realism: Realism) -> dict:
    """The image-space bias of a delivered RPC (pixels): a0, b0 the shift; a1, a2, b1, b2 the
    affine terms, their size at the image's edges."""
    s, a = realism.pointing_shift_px, realism.pointing_affine_px
    draw = rng.normal(0.0, 1.0, 6)
    return {"a0": float(s * draw[0]), "a1": float(a * draw[1]), "a2": float(a * draw[2]),
            "b0": float(s * draw[3]), "b1": float(a * draw[4]), "b2": float(a * draw[5])}


def delivered_rpc(ground: np.ndarray, image: np.ndarray, error: dict, size: tuple[int, int],
                  source: str) -> RPCModel:
    """The RPC fitted to the camera's control points (``ground`` (N, 3) lon, lat, h; ``image``
    (N, 2) col, row) with the bias ``error`` added to their image coordinates."""
    dc, dr = apply_correction("affine", error, image[:, 0], image[:, 1], size)
    return RPCModel.fit(ground, np.stack([image[:, 0] + dc, image[:, 1] + dr], axis=1), image_size=size,
                        source=source)


def attitude_jitter(rng: np.random.Generator, realism: Realism, rows: int) -> tuple[tuple[np.ndarray, np.ndarray],
                                                                                     list[dict]]:
    """Per row (dcol, drow) pixels: a sum of sinusoids per axis, each of amplitude between half
    and the whole of ``jitter_px`` and a period drawn in JITTER_PERIODS; and their description."""
    r = np.arange(rows, dtype=np.float64)
    out, parts = [], []
    for axis in ("col", "row"):
        total = np.zeros(rows)
        for _ in range(JITTER_COMPONENTS):
            amp = realism.jitter_px * float(rng.uniform(0.5, 1.0))
            period = float(np.exp(rng.uniform(*np.log(JITTER_PERIODS))))
            phase = float(rng.uniform(0.0, 2 * np.pi))
            total += amp * np.sin(2 * np.pi * r / period + phase)
            parts.append({"axis": axis, "amplitude_px": round(amp, 6), "period_rows": round(period, 4),
                          "phase_rad": round(phase, 6)})
        out.append(total)
    return (out[0], out[1]), parts
