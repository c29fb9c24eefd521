"""PFM (portable float map) reading and writing, as WHU-TLC stores height maps.

Header ``Pf`` (one channel) or ``PF`` (three), then ``width height``, then the
scale: negative means little-endian.  Rows are stored bottom-up.
"""
from __future__ import annotations

import re

import numpy as np

from ..atomic import atomic_output
from ..errors import DatasetError


def read_pfm(path: str) -> np.ndarray:
    """(rows, cols) float32 (or (rows, cols, 3) for ``PF``), top row first."""
    with open(path, "rb") as f:
        header = f.readline().strip()
        if header not in (b"Pf", b"PF"):
            raise DatasetError(f"{path}: not a PFM file (header {header[:10]!r})")
        dims = f.readline()
        m = re.match(rb"^\s*(\d+)\s+(\d+)\s*$", dims)
        if not m:
            raise DatasetError(f"{path}: bad PFM size line {dims[:40]!r}")
        width, height = int(m.group(1)), int(m.group(2))
        try:
            scale = float(f.readline().strip())
        except ValueError as exc:
            raise DatasetError(f"{path}: bad PFM scale line") from exc
        channels = 3 if header == b"PF" else 1
        dtype = "<f4" if scale < 0 else ">f4"
        data = np.frombuffer(f.read(), dtype=dtype)
    if data.size != width * height * channels:
        raise DatasetError(f"{path}: expected {width * height * channels} values, found {data.size}")
    shape = (height, width, 3) if channels == 3 else (height, width)
    return np.flipud(data.reshape(shape)).astype(np.float32)


def write_pfm(path: str, array: np.ndarray) -> None:
    """Write a (rows, cols) float32 map as little-endian ``Pf``, atomically."""
    a = np.asarray(array, dtype="<f4")
    if a.ndim != 2:
        raise DatasetError(f"{path}: write_pfm takes a 2-D array, got shape {a.shape}")
    with atomic_output(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(b"Pf\n%d %d\n-1.0\n" % (a.shape[1], a.shape[0]))
            f.write(np.flipud(a).tobytes())
