"""Geoid undulations through PROJ (pyproj), for heights given above a geoid (EGM96, EGM2008).

h = H + N: an ellipsoidal height (WGS84, EPSG:4979) is the geoid height H plus the geoid's
undulation N at that place. N comes from PROJ's transformation between the compound CRS
"EPSG:4326 + the geoid's vertical CRS" and EPSG:4979, which needs the geoid's grid: where the
grid is missing PROJ would fall back to a "ballpark" transformation (N = 0, tens of metres
off), so a missing grid is an error that names it and where to get it.
"""
from __future__ import annotations

import functools

import numpy as np

from .errors import PipelineError

#: geoid model → (vertical CRS EPSG code, where PROJ's grid comes from)
GEOIDS = {
    "egm96": (5773, "egm96_15.gtx, in Debian's proj-data package (apt install proj-data)"),
    "egm2008": (3855, "us_nga_egm08_25.tif, from PROJ-data (projsync --file us_nga_egm08_25, or "
                      "https://cdn.proj.org/us_nga_egm08_25.tif into PROJ's data folder)"),
}


@functools.lru_cache(maxsize=None)
def _transformer(model: str):
    from pyproj.transformer import TransformerGroup

    if model not in GEOIDS:
        raise PipelineError(f"unknown geoid {model!r}: one of {', '.join(GEOIDS)}")
    code, grid = GEOIDS[model]
    group = TransformerGroup(f"EPSG:4326+{code}", "EPSG:4979", always_xy=True)
    if not group.best_available or not group.transformers:
        raise PipelineError(f"the {model.upper()} geoid's grid is not installed, so PROJ cannot convert its "
                            f"heights (it would be tens of metres off): install {grid}")
    return group.transformers[0]


def undulation(lon, lat, model: str = "egm96") -> np.ndarray:
    """N (m) of the geoid ``model`` ("egm96", "egm2008") at (lon, lat) degrees (arrays alike):
    the ellipsoidal height of a point on the geoid."""
    lon, lat = np.broadcast_arrays(np.asarray(lon, np.float64), np.asarray(lat, np.float64))
    _, _, h = _transformer(model).transform(lon.ravel(), lat.ravel(), np.zeros(lon.size))
    n = np.asarray(h, np.float64).reshape(lon.shape)
    if not np.isfinite(n).all():
        raise PipelineError(f"the {model.upper()} geoid gives no undulation at some of these points "
                            f"(longitude {lon.min():.4f}–{lon.max():.4f}, latitude {lat.min():.4f}–{lat.max():.4f})")
    return n


def geoid_of_crs(crs) -> str | None:
    """The geoid model ("egm96", "egm2008") of a pyproj CRS's vertical part, "ellipsoid" for a
    3-D CRS with ellipsoidal heights, None when the CRS says nothing about heights."""
    if crs is None:
        return None
    parts = crs.sub_crs_list if crs.is_compound else [crs]
    for part in parts:
        if part.is_vertical:
            name = (part.datum.name if part.datum else part.name).upper()
            if "EGM96" in name:
                return "egm96"
            if "EGM2008" in name or "EGM08" in name:
                return "egm2008"
            axis = part.axis_info[0].name.lower() if part.axis_info else ""
            if "ellipsoidal" in axis or "ellipsoidal" in part.name.lower():
                return "ellipsoid"  # a vertical CRS of ellipsoidal heights, as CARS writes its DSMs'
            raise PipelineError(f"the vertical CRS {part.name!r} is none this plugin converts (EGM96, EGM2008 "
                                "geoid heights or WGS84 ellipsoidal heights): say which heights the DEM holds")
    if len(crs.axis_info) == 3 and "ellipsoidal" in crs.axis_info[2].name.lower():
        return "ellipsoid"  # a 3-D geographic or projected CRS: EPSG:4979, or a map CRS made 3-D
    return None


__all__ = ["GEOIDS", "undulation", "geoid_of_crs"]
