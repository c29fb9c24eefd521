"""Quality layers of a DSM, on its grid: where it is measured, how well, by which views, and
where it is filled.

- ``points``: the number of fused points in each cell (uint32; 0 = none);
- ``spread``: the standard deviation (m) of their heights (float32; nodata −9999 where fewer
  than two points): the cell's roughness and noise together;
- ``views``: the views whose points fell in the cell, as a bit mask (uint32; bit i = the i-th
  view of the run's order, as in the summary; the first 32 views);
- ``filled``: 1 where ``FILL_HOLES`` interpolated the cell, 0 where the DSM holds a measured
  height or nothing (uint8): measured and filled cells are told apart cell by cell.

A cell's points are those falling inside it (the "gaussian" cell value also weighs its
neighbours' within one cell; the layers count only the cell's own). Grid convention
:class:`.rasterize.DSMGrid`.
"""
from __future__ import annotations

import dataclasses
import os
from typing import Optional

import numpy as np

#: the layers, in the order they are written
QUALITY_LAYERS = ("points", "spread", "views", "filled")
#: bits of the views mask
MAX_MASK_VIEWS = 32
SPREAD_NODATA = -9999.0


def quality_paths(folder: str, dsm: str) -> dict[str, str]:
    """{layer: ``<folder>/<DSM stem>_<layer>.tif``}."""
    stem = os.path.splitext(os.path.basename(dsm))[0]
    return {name: os.path.join(folder, f"{stem}_{name}.tif") for name in QUALITY_LAYERS}


class CellStats:
    """Per-cell point counts, height sums (about a reference height, for a stable variance) and
    views of one tile of ``rows`` x ``cols`` cells."""

    def __init__(self, rows: int, cols: int) -> None:
        n = rows * cols
        self.shape = (rows, cols)
        self.count = np.zeros(n, np.int64)
        self.s1, self.s2 = np.zeros(n), np.zeros(n)
        self.views = np.zeros(n, np.uint32)
        self.z_ref: Optional[float] = None

    def add(self, idx: np.ndarray, z: np.ndarray, view: int) -> None:
        """Points of view ``view`` in the cells of flat index ``idx``, heights ``z`` (m)."""
        if idx.size == 0:
            return
        if self.z_ref is None:
            self.z_ref = float(np.median(z))
        d = z - self.z_ref
        n = self.count.size
        here = np.bincount(idx, minlength=n)
        self.count += here
        self.s1 += np.bincount(idx, weights=d, minlength=n)
        self.s2 += np.bincount(idx, weights=d * d, minlength=n)
        if view < MAX_MASK_VIEWS:
            self.views[here > 0] |= np.uint32(1) << np.uint32(view)

    def layers(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(points uint32, spread float32 m (NaN below two points), views uint32), (rows, cols)."""
        c = self.count
        with np.errstate(invalid="ignore", divide="ignore"):
            mean = self.s1 / c
            var = np.maximum(self.s2 / c - mean * mean, 0.0)
        spread = np.where(c >= 2, np.sqrt(var), np.nan).astype(np.float32)
        return (c.astype(np.uint32).reshape(self.shape), spread.reshape(self.shape),
                self.views.reshape(self.shape))


@dataclasses.dataclass
class QualityWork:
    """The work rasters of the whole rasterization grid: points, spread, views."""

    points: str
    spread: str
    views: str

    @classmethod
    def in_folder(cls, work: str) -> "QualityWork":
        return cls(*(os.path.join(work, f"quality_{n}.tif") for n in QUALITY_LAYERS[:3]))


__all__ = ["QUALITY_LAYERS", "MAX_MASK_VIEWS", "SPREAD_NODATA", "quality_paths", "CellStats", "QualityWork"]
