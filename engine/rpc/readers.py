"""Readers and writers of RPC files, all into one :class:`RPCModel`.

Formats:

* any image GDAL opens with an ``RPC`` metadata domain (GeoTIFF RPC tag,
  ``.RPB`` and ``_RPC.TXT`` sidecars next to the image, NITF RPC00B);
* DigitalGlobe ``.RPB`` given directly (``key = value;`` groups);
* ``KEY: value`` text: IKONOS-style ``_RPC.TXT`` / ``.rpc`` and the WHU-TLC
  ``.rpc`` (90 forward values, or 170 with the inverse ``LAT_*``/``LONG_*``
  polynomials; keyed or bare values in the SatMVS order);
* Pléiades / SPOT 6-7 DIMAP v2 ``RPC_*.XML`` (1-based pixels: 1 is subtracted
  from LINE_OFF and SAMP_OFF to get the RPC convention).

WHU-TLC inverse polynomials take (L = line, P = sample), DIMAP's (L = sample,
P = line): the WHU-TLC coefficients are permuted (:data:`SWAP_LP`) on reading
and writing so that :class:`InverseRPC` has one convention.
"""
from __future__ import annotations

import os
import re
from typing import Optional
# only Element building from xml.etree: parsing is GDAL's (see parse_xml)
from xml.etree import ElementTree  # nosec B405

import numpy as np

from ..atomic import atomic_write_text
from ..errors import RPCError
from .model import _COEF_KEYS, _FLOAT_KEYS, InverseRPC, RPCModel
from .polynomial import SWAP_LP

#: WHU-TLC / SatMVS value order of the 170-value .rpc file
WHU_KEYS = list(_FLOAT_KEYS) + [
    f"{name}_{i}"
    for name in _COEF_KEYS + ("LAT_NUM_COEFF", "LAT_DEN_COEFF", "LONG_NUM_COEFF", "LONG_DEN_COEFF")
    for i in range(1, 21)
]
_UNITS = ("pixels", "pixels", "degrees", "degrees", "meters",
          "pixels", "pixels", "degrees", "degrees", "meters")


def read_rpc(path: str) -> RPCModel:
    """Read an RPC from an image or sidecar file (format chosen from the content)."""
    path = os.fspath(path)
    if not os.path.exists(path):
        raise RPCError(f"{path}: file not found")
    if os.path.isdir(path):
        raise RPCError(f"{path}: is a folder, not an image or RPC file")
    lower = path.lower()
    if lower.endswith((".rpb", ".txt", ".rpc", ".xml")):
        try:
            with open(path, "r", encoding="utf-8", errors="replace") as f:
                text = f.read()
        except OSError as exc:
            raise RPCError(f"{path}: cannot be read ({exc.strerror})") from None
        if lower.endswith(".rpb") or re.search(r"\blineOffset\s*=", text):
            return parse_rpb(text, path)
        if lower.endswith(".xml"):
            return parse_dimap(text, path)
        return parse_key_value(text, path)
    return read_gdal(path)


def read_gdal(path: str) -> RPCModel:
    """RPC of an image through GDAL's ``RPC`` metadata domain."""
    from osgeo import gdal

    gdal.UseExceptions()
    try:
        ds = gdal.Open(path)
    except RuntimeError as exc:
        raise RPCError(f"{path}: GDAL cannot open it ({str(exc).strip()})") from None
    if ds is None:
        raise RPCError(f"{path}: GDAL cannot open it")
    md = ds.GetMetadata("RPC") or {}
    size = (ds.RasterXSize, ds.RasterYSize)
    ds = None
    if not md:
        sidecar = os.path.splitext(path)[0] + ".rpc"  # WHU-TLC full scenes: NAME.tif + NAME.rpc
        if os.path.exists(sidecar):
            model = read_rpc(sidecar)
            model.image_size = size
            return model
        raise RPCError(
            f"{path}: no RPC found (GDAL's RPC metadata domain is empty: no GeoTIFF RPC tag, "
            "no .RPB or _RPC.TXT sidecar, no NITF RPC00B; no WHU-TLC .rpc beside it)"
        )
    return model_from_flat_dict(md, path, image_size=size)


def _floats(text: str, source: str, key: str) -> list[float]:
    try:
        return [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise RPCError(f"{source}: {key} has a value that is not a number ({text[:60]!r})") from None


def _coefficients(d: dict, key: str, source: str, required: bool = True) -> Optional[np.ndarray]:
    """20 coefficients from ``KEY`` (space separated) or ``KEY_1`` .. ``KEY_20``."""
    if key in d:
        vals = _floats(str(d[key]), source, key)
    elif f"{key}_1" in d:
        vals = []
        for i in range(1, 21):
            k = f"{key}_{i}"
            if k not in d:
                raise RPCError(f"{source}: missing key {k}")
            vals += _floats(str(d[k]), source, k)
    elif required:
        raise RPCError(f"{source}: missing key {key}")
    else:
        return None
    if len(vals) != 20:
        raise RPCError(f"{source}: {key} has {len(vals)} coefficients, expected 20")
    return np.asarray(vals)


def _number(d: dict, key: str, source: str) -> float:
    if key not in d:
        raise RPCError(f"{source}: missing key {key}")
    vals = _floats(str(d[key]).split()[0] if str(d[key]).split() else "", source, key)
    if not vals:
        raise RPCError(f"{source}: {key} has no value")
    return vals[0]


def model_from_flat_dict(d: dict, source: str, image_size=None, inverse_swap: bool = True,
                         pixel_base: float = 0.0) -> RPCModel:
    """Model from a dict with the GDAL / RPC00B key names.

    Inverse polynomials are taken from ``LAT_NUM_COEFF`` ... ``LONG_DEN_COEFF``
    when present (WHU-TLC convention, L = line, P = sample, unless
    ``inverse_swap`` is False). ``pixel_base`` is subtracted from the image
    offsets (1 for 1-based formats).
    """
    d = {str(k).strip().upper(): v for k, v in d.items()}
    num = {k: _number(d, k, source) for k in _FLOAT_KEYS}
    num["LINE_OFF"] -= pixel_base
    num["SAMP_OFF"] -= pixel_base
    coefs = {k: _coefficients(d, k, source) for k in _COEF_KEYS}
    model = RPCModel(
        **{k.lower(): v for k, v in num.items()},
        line_num=coefs["LINE_NUM_COEFF"], line_den=coefs["LINE_DEN_COEFF"],
        samp_num=coefs["SAMP_NUM_COEFF"], samp_den=coefs["SAMP_DEN_COEFF"],
        err_bias=_optional(d, "ERR_BIAS"), err_rand=_optional(d, "ERR_RAND"),
        image_size=image_size, source=source,
    )
    inv = [_coefficients(d, k, source, required=False)
           for k in ("LONG_NUM_COEFF", "LONG_DEN_COEFF", "LAT_NUM_COEFF", "LAT_DEN_COEFF")]
    if any(v is not None for v in inv):
        names = ("LONG_NUM_COEFF", "LONG_DEN_COEFF", "LAT_NUM_COEFF", "LAT_DEN_COEFF")
        for name, v in zip(names, inv):
            if v is None:
                raise RPCError(f"{source}: inverse polynomials incomplete, missing key {name}")
            if not np.all(np.isfinite(v)):
                raise RPCError(f"{source}: {name} has a non-finite coefficient")
        c = np.stack(inv)
        if inverse_swap:
            c = c[:, SWAP_LP]
        model.inverse = InverseRPC(
            coefs=c, samp_off=model.samp_off, samp_scale=model.samp_scale,
            line_off=model.line_off, line_scale=model.line_scale,
            height_off=model.height_off, height_scale=model.height_scale,
            long_off=model.long_off, long_scale=model.long_scale,
            lat_off=model.lat_off, lat_scale=model.lat_scale,
        )
    return model


def _optional(d: dict, key: str) -> Optional[float]:
    try:
        return float(str(d[key]).split()[0])
    except (KeyError, ValueError, IndexError):
        return None


# ------------------------------------------------------------------ KEY: value
def parse_key_value(text: str, source: str) -> RPCModel:
    """IKONOS ``_RPC.TXT`` style or WHU-TLC ``.rpc`` (keyed or bare values)."""
    d: dict[str, str] = {}
    bare: list[str] = []
    for line in text.splitlines():
        if "RFM_CORRECTION_PARAMETERS" in line.upper():
            break  # SatMVS appends bias-correction terms after the 170 values
        tokens = line.replace(":", " : ", 1).split() if ":" in line else line.split()
        if not tokens:
            continue
        if len(tokens) >= 3 and tokens[1] == ":":
            d[re.sub(r"[^A-Za-z0-9_]", "", tokens[0]).upper()] = tokens[2]
        elif len(tokens) == 1:
            bare.append(tokens[0])
        elif len(tokens) >= 2 and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", tokens[0]):
            d[tokens[0].upper()] = tokens[1]
    if not d and len(bare) in (90, 170):
        d = dict(zip(WHU_KEYS, bare))
    if not d:
        raise RPCError(f"{source}: not an RPC text file (no 'KEY: value' lines and not 90 or "
                       f"170 bare values; found {len(bare)})")
    return model_from_flat_dict(d, source)


# ------------------------------------------------------------------------ RPB
def parse_rpb(text: str, source: str) -> RPCModel:
    """DigitalGlobe ``.RPB``: ``lineOffset = 4683;`` and ``lineNumCoef = ( ... );``."""
    names = {
        "lineoffset": "LINE_OFF", "sampoffset": "SAMP_OFF", "latoffset": "LAT_OFF",
        "longoffset": "LONG_OFF", "heightoffset": "HEIGHT_OFF", "linescale": "LINE_SCALE",
        "sampscale": "SAMP_SCALE", "latscale": "LAT_SCALE", "longscale": "LONG_SCALE",
        "heightscale": "HEIGHT_SCALE", "linenumcoef": "LINE_NUM_COEFF",
        "linedencoef": "LINE_DEN_COEFF", "sampnumcoef": "SAMP_NUM_COEFF",
        "sampdencoef": "SAMP_DEN_COEFF", "errbias": "ERR_BIAS", "errrand": "ERR_RAND",
    }
    d: dict[str, str] = {}
    for key, value in re.findall(r"(\w+)\s*=\s*(\([^)]*\)|[^;]*);", text):
        k = names.get(key.lower())
        if k:
            d[k] = value.strip().strip("()").replace("\n", " ")
    if not d:
        raise RPCError(f"{source}: not a DigitalGlobe RPB file (no 'key = value;' entries)")
    return model_from_flat_dict(d, source)


# ---------------------------------------------------------------------- DIMAP
def _cpl_element(node: list) -> ElementTree.Element:
    """An ElementTree element from GDAL's CPL XML tree ``[type, name, children...]``
    (namespace prefixes dropped: ``dim:Tag`` → ``Tag``)."""
    el = ElementTree.Element(node[1].split(":", 1)[-1])
    texts = []
    for child in node[2:]:
        if child[0] == 0:      # element
            el.append(_cpl_element(child))
        elif child[0] == 1:    # text
            texts.append(child[1])
        elif child[0] == 2:    # attribute: [2, name, [1, value]]
            el.set(child[1], child[2][1] if len(child) > 2 else "")
    el.text = "".join(texts) or None
    return el


def parse_xml(text: str, source: str) -> ElementTree.Element:
    """Parse XML with GDAL's CPL parser (it expands no external entities, unlike the
    standard library's parsers on untrusted input) into an ElementTree element."""
    from osgeo import gdal

    try:
        tree = gdal.ParseXMLString(text)
    except RuntimeError as exc:  # with gdal.UseExceptions()
        raise RPCError(f"{source}: not valid XML ({str(exc).strip()})") from None
    if tree is None:
        raise RPCError(f"{source}: not valid XML ({gdal.GetLastErrorMsg().strip() or 'parse error'})")
    # a document with a <?xml ...?> declaration comes as an unnamed node holding it and the root
    nodes = tree[2:] if tree[1] == "" else [tree]
    elements = [n for n in nodes if n[0] == 0 and not n[1].startswith("?")]
    if not elements:
        raise RPCError(f"{source}: not valid XML (no root element)")
    return _cpl_element(elements[0])


def parse_dimap(text: str, source: str) -> RPCModel:
    """Pléiades / SPOT 6-7 DIMAP v2 RPC XML (``Rational_Function_Model``)."""
    root = parse_xml(text, source)
    rfm = root.find(".//Global_RFM")
    if rfm is None:
        raise RPCError(f"{source}: no Rational_Function_Model/Global_RFM element (not a DIMAP "
                       "RPC file)")

    def section(name: str) -> ElementTree.Element:
        el = rfm.find(name)
        if el is None:
            raise RPCError(f"{source}: missing element {name}")
        return el

    inverse_model, validity = section("Inverse_Model"), section("RFM_Validity")
    d = {el.tag.upper(): (el.text or "").strip() for el in inverse_model}
    d.update({el.tag.upper(): (el.text or "").strip() for el in validity if len(el) == 0})
    size = None
    dom = validity.find("Direct_Model_Validity_Domain")
    if dom is not None:
        try:
            size = (int(float(dom.findtext("LAST_COL")) - float(dom.findtext("FIRST_COL")) + 1),
                    int(float(dom.findtext("LAST_ROW")) - float(dom.findtext("FIRST_ROW")) + 1))
        except (TypeError, ValueError):
            size = None
    model = model_from_flat_dict(d, source, image_size=size, pixel_base=1.0)
    direct = rfm.find("Direct_Model")
    if direct is not None:
        dd = {el.tag.upper(): (el.text or "").strip() for el in direct}
        lon_key = "LON" if "LON_NUM_COEFF_1" in dd else "SAMP"
        lat_key = "LAT" if "LAT_NUM_COEFF_1" in dd else "LINE"
        rows = [_coefficients(dd, f"{lon_key}_NUM_COEFF", source),
                _coefficients(dd, f"{lon_key}_DEN_COEFF", source),
                _coefficients(dd, f"{lat_key}_NUM_COEFF", source),
                _coefficients(dd, f"{lat_key}_DEN_COEFF", source)]
        model.inverse = InverseRPC(
            coefs=np.stack(rows), samp_off=model.samp_off, samp_scale=model.samp_scale,
            line_off=model.line_off, line_scale=model.line_scale,
            height_off=model.height_off, height_scale=model.height_scale,
            long_off=model.long_off, long_scale=model.long_scale,
            lat_off=model.lat_off, lat_scale=model.lat_scale,
        )
    return model


# --------------------------------------------------------------------- writers
def whu_tlc_text(model: RPCModel) -> str:
    """The 170-value WHU-TLC ``.rpc`` text (inverse fitted if absent)."""
    m = model.with_inverse(same_normalization=True)
    values = [getattr(m, k.lower()) for k in _FLOAT_KEYS]
    lines = [f"{k}: {v!r} {u}" for k, v, u in zip(_FLOAT_KEYS, values, _UNITS)]
    inv = m.inverse.coefs[:, SWAP_LP]  # back to WHU-TLC's (L = line, P = sample)
    blocks = [m.line_num, m.line_den, m.samp_num, m.samp_den, inv[2], inv[3], inv[0], inv[1]]
    keys = iter(WHU_KEYS[10:])
    for block in blocks:
        lines += [f"{next(keys)}: {float(v)!r}" for v in block]
    return "\n".join(lines) + "\n"


def write_whu_tlc(model: RPCModel, path: str) -> None:
    """Write the WHU-TLC ``.rpc`` file atomically (temporary file, then rename)."""
    atomic_write_text(path, whu_tlc_text(model))
