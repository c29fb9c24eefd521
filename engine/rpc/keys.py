"""The RPC00B key names (GDAL's ``RPC`` metadata domain, NITF), shared by the model and the files.

A *record* is the plain dictionary every reader returns and :meth:`.model.RPCModel.from_record`
builds a model from:

* :data:`FLOAT_KEYS`: offsets and scales, floats (LINE_OFF and SAMP_OFF in the RPC pixel
  convention: (0, 0) = centre of the top-left pixel);
* :data:`COEF_KEYS`: (20,) float64 arrays in RPC00B term order;
* ``ERR_BIAS``, ``ERR_RAND``: floats or None;
* ``INVERSE_COEFF``: None, or the image-to-ground polynomials as a (4, 20) float64 array, rows
  lon_num, lon_den, lat_num, lat_den, monomials of (L = normalised col, P = normalised row,
  H = normalised height) — the DIMAP convention — normalised by the record's own offsets and
  scales;
* ``IMAGE_SIZE``: (width, height) in pixels, or None;
* ``SOURCE``: the file (or description) the values were read from, for messages.
"""
from __future__ import annotations

FLOAT_KEYS = (
    "LINE_OFF", "SAMP_OFF", "LAT_OFF", "LONG_OFF", "HEIGHT_OFF",
    "LINE_SCALE", "SAMP_SCALE", "LAT_SCALE", "LONG_SCALE", "HEIGHT_SCALE",
)
COEF_KEYS = ("LINE_NUM_COEFF", "LINE_DEN_COEFF", "SAMP_NUM_COEFF", "SAMP_DEN_COEFF")
#: the inverse polynomials' keys in WHU-TLC and RPC text files, in :data:`INVERSE_COEFF` row order
INVERSE_KEYS = ("LONG_NUM_COEFF", "LONG_DEN_COEFF", "LAT_NUM_COEFF", "LAT_DEN_COEFF")
INVERSE_COEFF = "INVERSE_COEFF"
IMAGE_SIZE = "IMAGE_SIZE"
SOURCE = "SOURCE"
ERROR_KEYS = ("ERR_BIAS", "ERR_RAND")
#: units of the :data:`FLOAT_KEYS` as RPC text files state them
UNITS = ("pixels", "pixels", "degrees", "degrees", "meters",
         "pixels", "pixels", "degrees", "degrees", "meters")
#: WHU-TLC / SatMVS value order of the 170-value .rpc file
WHU_KEYS = list(FLOAT_KEYS) + [
    f"{name}_{i}"
    for name in COEF_KEYS + ("LAT_NUM_COEFF", "LAT_DEN_COEFF", "LONG_NUM_COEFF", "LONG_DEN_COEFF")
    for i in range(1, 21)
]
