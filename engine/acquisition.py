"""When each view was acquired, where its product carries it.

Read through GDAL, first source first: the ``IMAGERY`` metadata domain GDAL's vendor readers fill
(``ACQUISITIONDATETIME``: DigitalGlobe/Maxar ``.IMD``, and the other products GDAL's metadata
readers know), DIMAP v2's ``IMAGING_DATE`` + ``IMAGING_TIME`` (a ``DIM_*.XML``'s strip source),
then the TIFF ``DateTime`` tag (which some producers set to the acquisition, others to the
file's creation: the summary says which source gave the time). Times are UTC.
"""
from __future__ import annotations

import datetime
import re
from typing import Optional, Sequence

#: views acquired further apart than this are a multi-date set: the ground may change between them
MAX_SPAN = datetime.timedelta(days=1)

_PATTERN = re.compile(r"(\d{4})[-:](\d{2})[-:](\d{2})[T ]?(\d{2})?:?(\d{2})?:?(\d{2}(?:\.\d+)?)?")


def parse_time(text: str) -> Optional[datetime.datetime]:
    """A UTC datetime from "YYYY-MM-DD[ T]HH:MM:SS[.ffffff][Z]" or the TIFF "YYYY:MM:DD HH:MM:SS"
    (missing time parts are 0); None when ``text`` is not one."""
    m = _PATTERN.match(text.strip().strip('"'))
    if not m:
        return None
    y, mo, d, h, mi, s = m.groups()
    try:
        sec = float(s or 0)
        return datetime.datetime(int(y), int(mo), int(d), int(h or 0), int(mi or 0), int(sec),
                                 int(round((sec % 1) * 1e6)) % 1000000, tzinfo=datetime.timezone.utc)
    except ValueError:
        return None


def acquisition_time(path: str) -> tuple[Optional[datetime.datetime], Optional[str]]:
    """(UTC acquisition time, the metadata item it came from) of the image or product at
    ``path``; (None, None) where it carries none."""
    from osgeo import gdal

    try:
        ds = gdal.Open(path)
    except RuntimeError:
        return None, None
    if ds is None:
        return None, None
    imagery, md = ds.GetMetadata("IMAGERY") or {}, ds.GetMetadata() or {}
    candidates = [("IMAGERY ACQUISITIONDATETIME", imagery.get("ACQUISITIONDATETIME")),
                  ("DIMAP IMAGING_DATE IMAGING_TIME",
                   f"{md['IMAGING_DATE']} {md.get('IMAGING_TIME', '')}" if md.get("IMAGING_DATE") else None),
                  ("TIFFTAG_DATETIME", md.get("TIFFTAG_DATETIME"))]
    for source, text in candidates:
        t = parse_time(text) if text else None
        if t is not None:
            return t, source
    return None, None


def time_span(times: Sequence[Optional[datetime.datetime]]) -> Optional[datetime.timedelta]:
    """The span between the earliest and latest of the known ``times`` (None with fewer than two)."""
    known = [t for t in times if t is not None]
    return max(known) - min(known) if len(known) >= 2 else None
