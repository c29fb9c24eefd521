"""Readers of RPC files, each returning a plain record (:mod:`.keys`), from which
:meth:`.model.RPCModel.from_record` builds the model.

Formats:

* any image GDAL opens with an ``RPC`` metadata domain (GeoTIFF RPC tag,
  ``.RPB`` and ``_RPC.TXT`` sidecars next to the image, NITF RPC00B);
* DigitalGlobe ``.RPB`` given directly (``key = value;`` groups);
* ``KEY: value`` text: IKONOS-style ``_RPC.TXT`` / ``.rpc`` and the WHU-TLC
  ``.rpc`` (90 forward values, or 170 with the inverse ``LAT_*``/``LONG_*``
  polynomials; keyed or bare values in the SatMVS order);
* Pléiades / SPOT 6-7 DIMAP v2 ``RPC_*.XML`` (1-based pixels: 1 is subtracted
  from LINE_OFF and SAMP_OFF to get the RPC convention), and the product document
  ``DIM_*.XML`` (:mod:`.products`): the RPC file it names, its size the product's;
* a DigitalGlobe / Maxar ``.TIL`` product: through GDAL (its ``.RPB``), its tiles checked first.

WHU-TLC inverse polynomials take (L = line, P = sample), DIMAP's (L = sample,
P = line): the WHU-TLC coefficients are permuted (:data:`SWAP_LP`) on reading
(and by :mod:`.writers` on writing) so that a record has one convention.
"""
from __future__ import annotations

import os
import re
from typing import Optional

# only Element building from xml.etree: parsing is GDAL's (see parse_xml)
from xml.etree import ElementTree  # nosec B405

import numpy as np

from ..errors import RPCError
from .keys import COEF_KEYS, ERROR_KEYS, FLOAT_KEYS, IMAGE_SIZE, INVERSE_COEFF, INVERSE_KEYS, SOURCE, WHU_KEYS
from .polynomial import SWAP_LP
from .products import dimap_product, is_dimap_product, til_tiles

Record = dict


def read_record(path: str) -> Record:
    """The RPC record of an image or sidecar file (format chosen from the content)."""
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
            raise RPCError(f"{path}: cannot be read ({exc.strerror})") from exc
        if lower.endswith(".rpb") or re.search(r"\blineOffset\s*=", text):
            return parse_rpb(text, path)
        if lower.endswith(".xml"):
            root = parse_xml(text, path)
            if is_dimap_product(root):  # DIM_*.XML: the product document, not an RPC file
                return read_dimap_product(root, path)
            return parse_dimap(text, path)
        return parse_key_value(text, path)
    if lower.endswith(".til"):  # DigitalGlobe / Maxar: GDAL mosaics the tiles, the RPC from the .RPB
        til_tiles(path)
    return read_gdal(path)


def read_gdal(path: str) -> Record:
    """RPC of an image through GDAL's ``RPC`` metadata domain."""
    from osgeo import gdal

    gdal.UseExceptions()
    try:
        ds = gdal.Open(path)
    except RuntimeError as exc:
        raise RPCError(f"{path}: GDAL cannot open it ({str(exc).strip()})") from exc
    if ds is None:
        raise RPCError(f"{path}: GDAL cannot open it")
    md = ds.GetMetadata("RPC") or {}
    size = (ds.RasterXSize, ds.RasterYSize)
    ds = None
    if not md:
        sidecar = os.path.splitext(path)[0] + ".rpc"  # WHU-TLC full scenes: NAME.tif + NAME.rpc
        if os.path.exists(sidecar):
            return {**read_record(sidecar), IMAGE_SIZE: size}
        raise RPCError(
            f"{path}: no RPC found (GDAL's RPC metadata domain is empty: no GeoTIFF RPC tag, "
            "no .RPB or _RPC.TXT sidecar, no NITF RPC00B; no WHU-TLC .rpc beside it)"
        )
    return flat_dict_record(md, path, image_size=size)


def _floats(text: str, source: str, key: str) -> list[float]:
    try:
        return [float(v) for v in text.replace(",", " ").split()]
    except ValueError as exc:
        raise RPCError(f"{source}: {key} has a value that is not a number ({text[:60]!r})") from exc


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


def flat_dict_record(d: dict, source: str, image_size=None, inverse_swap: bool = True,
                     pixel_base: float = 0.0) -> Record:
    """Record of a dict with the GDAL / RPC00B key names (strings or numbers).

    Inverse polynomials are taken from ``LAT_NUM_COEFF`` ... ``LONG_DEN_COEFF``
    when present (WHU-TLC convention, L = line, P = sample, unless
    ``inverse_swap`` is False). ``pixel_base`` is subtracted from the image
    offsets (1 for 1-based formats).
    """
    d = {str(k).strip().upper(): v for k, v in d.items()}
    record: Record = {k: _number(d, k, source) for k in FLOAT_KEYS}
    record["LINE_OFF"] -= pixel_base
    record["SAMP_OFF"] -= pixel_base
    record.update({k: _coefficients(d, k, source) for k in COEF_KEYS})
    record.update({k: _optional(d, k) for k in ERROR_KEYS})
    record[IMAGE_SIZE] = image_size
    record[SOURCE] = source
    record[INVERSE_COEFF] = None
    inv = [_coefficients(d, k, source, required=False) for k in INVERSE_KEYS]
    if any(v is not None for v in inv):
        for name, v in zip(INVERSE_KEYS, inv):
            if v is None:
                raise RPCError(f"{source}: inverse polynomials incomplete, missing key {name}")
            if not np.all(np.isfinite(v)):
                raise RPCError(f"{source}: {name} has a non-finite coefficient")
        c = np.stack(inv)
        record[INVERSE_COEFF] = c[:, SWAP_LP] if inverse_swap else c
    return record


def _optional(d: dict, key: str) -> Optional[float]:
    try:
        return float(str(d[key]).split()[0])
    except (KeyError, ValueError, IndexError):
        return None


# ------------------------------------------------------------------ KEY: value
def parse_key_value(text: str, source: str) -> Record:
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
    return flat_dict_record(d, source)


# ------------------------------------------------------------------------ RPB
def parse_rpb(text: str, source: str) -> Record:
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
    return flat_dict_record(d, source)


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
        raise RPCError(f"{source}: not valid XML ({str(exc).strip()})") from exc
    if tree is None:
        raise RPCError(f"{source}: not valid XML ({gdal.GetLastErrorMsg().strip() or 'parse error'})")
    # a document with a <?xml ...?> declaration comes as an unnamed node holding it and the root
    nodes = tree[2:] if tree[1] == "" else [tree]
    elements = [n for n in nodes if n[0] == 0 and not n[1].startswith("?")]
    if not elements:
        raise RPCError(f"{source}: not valid XML (no root element)")
    return _cpl_element(elements[0])


def parse_dimap(text: str, source: str) -> Record:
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
    record = flat_dict_record(d, source, image_size=size, pixel_base=1.0)
    direct = rfm.find("Direct_Model")
    if direct is not None:
        dd = {el.tag.upper(): (el.text or "").strip() for el in direct}
        lon_key = "LON" if "LON_NUM_COEFF_1" in dd else "SAMP"
        lat_key = "LAT" if "LAT_NUM_COEFF_1" in dd else "LINE"
        record[INVERSE_COEFF] = np.stack([_coefficients(dd, f"{lon_key}_NUM_COEFF", source),
                                          _coefficients(dd, f"{lon_key}_DEN_COEFF", source),
                                          _coefficients(dd, f"{lat_key}_NUM_COEFF", source),
                                          _coefficients(dd, f"{lat_key}_DEN_COEFF", source)])
    return record


def read_dimap_product(root: ElementTree.Element, source: str) -> Record:
    """The RPC of a DIMAP v2 product document (``DIM_*.XML``): the RPC file it names, with the
    product's raster size; RPCError naming a missing RPC or tile file (:func:`.products.dimap_product`)."""
    product = dimap_product(root, source)
    try:
        with open(product.rpc_path, "r", encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError as exc:
        raise RPCError(f"{product.rpc_path}: cannot be read ({exc.strerror})") from exc
    record = parse_dimap(text, product.rpc_path)
    record[IMAGE_SIZE] = product.size
    return record
