"""The evaluation grid's rasters, staged strip by strip: the DSM and the reference resampled onto
one grid, in ellipsoidal heights, outside the region set to nodata, the classes beside them —
each a float32 work raster in a temporary folder, read back in strips of rows.

A strip holds ``strip_rows`` rows of every column: its working memory (the heights, slopes,
aspects, differences and masks of its cells) stays within the memory asked for, whatever the
scene's size.
"""
from __future__ import annotations

import dataclasses
import os
import shutil
import tempfile
import weakref
from typing import Iterator, Optional

import numpy as np

from ..geotiff import geotiff_writer, read_window
from .grids import Grid, GridUndulation, Raster, read_on_grid, strip_grid

#: working bytes of an evaluation cell in a strip: heights, slope and aspect with their
#: temporaries, the shift's resampling (float64 coordinates), the comparisons' masks and differences
BYTES_PER_CELL = 256


#: the share of the memory bound a strip's cells take (the rest: the co-registration's samples,
#: the order statistics' candidate sets, the imports)
STRIP_SHARE = 0.5


def strip_rows(grid: Grid, max_memory_gb: float) -> int:
    """Rows of a strip of ``grid`` whose cells take :data:`STRIP_SHARE` of ``max_memory_gb`` (at
    least 16)."""
    return max(16, int(STRIP_SHARE * max_memory_gb * 1024**3 / (BYTES_PER_CELL * max(1, grid.width))))


@dataclasses.dataclass
class Staged:
    """Work rasters ``estimate``, ``reference`` and ``classes`` (None: none) on ``grid``."""

    grid: Grid
    folder: str
    estimate: str
    reference: str
    classes: Optional[str]
    rows_per_strip: int
    class_values: tuple[int, ...]
    #: the co-registered DSM once a pass has written it (:meth:`writer`), else None
    coregistered: Optional[str] = None

    def strips(self) -> Iterator[tuple[int, int]]:
        for r0 in range(0, self.grid.height, self.rows_per_strip):
            yield r0, min(self.grid.height, r0 + self.rows_per_strip)

    def writer(self, name: str):
        """A strip writer of a new work raster ``name`` on the grid (a context manager)."""
        return geotiff_writer(os.path.join(self.folder, f"{name}.tif"), self.grid.width, self.grid.height,
                              atomic=False, compress=False)

    def read(self, name: str, r0: int, r1: int) -> np.ndarray:
        """Rows [r0, r1) (clipped to the grid) of a work raster, NaN = none."""
        return read_window(getattr(self, name), max(0, r0), min(self.grid.height, r1))


def stage(est: Raster, ref: Raster, grid: Grid, max_memory_gb: float, reference_resampling: str,
          dsm_vertical: str, reference_vertical: str, region: Optional[Raster] = None, region_min: float = 1.0,
          classes: Optional[Raster] = None, progress=None) -> Staged:
    """The rasters on ``grid`` in work rasters (removed with the returned object)."""
    folder = tempfile.mkdtemp(prefix="tcsatmvs-eval-")
    staged = Staged(grid, folder, os.path.join(folder, "estimate.tif"), os.path.join(folder, "reference.tif"),
                    os.path.join(folder, "classes.tif") if classes is not None else None,
                    strip_rows(grid, max_memory_gb), ())
    weakref.finalize(staged, shutil.rmtree, folder, True)
    n_est = GridUndulation(grid, dsm_vertical) if dsm_vertical != "ellipsoid" else None
    n_ref = GridUndulation(grid, reference_vertical) if reference_vertical != "ellipsoid" else None
    values: set[int] = set()
    with staged.writer("estimate") as w_est, staged.writer("reference") as w_ref:
        w_cls = None
        if classes is not None:
            ctx = staged.writer("classes")
            w_cls = ctx.__enter__()
        try:
            for r0, r1 in staged.strips():
                if progress is not None:
                    progress.check()
                e = read_on_grid(est, grid, rows=(r0, r1))
                r = read_on_grid(ref, grid, resampling=reference_resampling, rows=(r0, r1))
                if region is not None:
                    reg = read_on_grid(region, grid, resampling="near", rows=(r0, r1))
                    outside = ~(np.isfinite(reg) & (reg >= region_min))
                    e[outside], r[outside] = np.nan, np.nan
                if n_est is not None:
                    e += n_est.rows(r0, r1)
                if n_ref is not None:
                    r += n_ref.rows(r0, r1)
                w_est(e, r0, 0)
                w_ref(r, r0, 0)
                if w_cls is not None:
                    c = read_on_grid(classes, grid, resampling="near", rows=(r0, r1))
                    c = np.where(np.isfinite(c), c, 0).astype(np.int32)
                    values |= {int(v) for v in np.unique(c) if v > 0}
                    w_cls(c.astype(np.float32), r0, 0)
        finally:
            if w_cls is not None:
                ctx.__exit__(None, None, None)
    staged.class_values = tuple(sorted(values))
    return staged


__all__ = ["Staged", "stage", "strip_rows", "strip_grid", "BYTES_PER_CELL"]
