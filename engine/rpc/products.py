"""Vendor products opened through their product document: DIMAP v2 ``DIM_*.XML``, DigitalGlobe
/ Maxar ``.TIL``.

A Pléiades, Pléiades Neo or SPOT 6/7 product is delivered as a folder holding ``DIM_<id>.XML``
(the product document: raster size, bands, tiling, the tiles' files, the RPC file), its image
tiles (``IMG_<id>_R1C1.JP2``, ``…_R2C1.JP2``: rows and columns of one mosaic) and
``RPC_<id>.XML``. GDAL's DIMAP driver opens the document as one image, its tiles mosaicked, so
the pixels are read through GDAL; the RPC is read here from the RPC file the document names
(:func:`.readers.parse_dimap`: 1-based pixels, so that the model is in the RPC convention
whatever GDAL's version does with the offsets). A DigitalGlobe product's ``.TIL`` lists its
tiles' files and offsets; GDAL's TIL driver mosaics them and reads the ``.RPB`` and ``.IMD`` of
the same name (both required): :func:`til_tiles` checks that every tile is there first, since
GDAL opens them only when their pixels are read. Shapes: sizes (cols, rows) in pixels.
"""
from __future__ import annotations

import dataclasses
import os
import re
from typing import Optional
from xml.etree import ElementTree  # nosec B405: building elements only; parsing is GDAL's

from ..errors import RPCError


@dataclasses.dataclass(frozen=True)
class DimapProduct:
    """What a DIMAP v2 product document says: its RPC file, raster size (cols, rows), band count
    and tile files (row, col) → path, each path resolved beside the document."""

    document: str
    rpc_path: str
    size: tuple[int, int]
    bands: int
    tiles: dict


def is_dimap_product(root: ElementTree.Element) -> bool:
    """True for a DIMAP v2 product document (``Dimap_Document`` with ``Raster_Data``), as
    opposed to an RPC file (``Rational_Function_Model``) or a volume document."""
    return root.tag in ("Dimap_Document", "PHR_DIMAP_Document") and root.find("Raster_Data") is not None


def _int(el: Optional[ElementTree.Element], what: str, source: str) -> int:
    try:
        value = int((el.text or "").strip()) if el is not None else None
    except ValueError:
        value = None
    if value is None or value <= 0:
        raise RPCError(f"{source}: {what} missing or not a positive whole number")
    return value


def _rpc_href(root: ElementTree.Element) -> Optional[str]:
    """The RPC file a product document names (its ``RPC Model`` component, else any
    Rational_Function_Model component)."""
    components = root.findall("Geoposition/Geoposition_Models/Rational_Function_Model/Component")
    for c in sorted(components, key=lambda c: (c.findtext("COMPONENT_TITLE") or "") != "RPC Model"):
        path = c.find("COMPONENT_PATH")
        if path is not None and path.get("href"):
            return path.get("href")
    return None


def dimap_product(root: ElementTree.Element, source: str) -> DimapProduct:
    """The product a DIMAP v2 document at ``source`` describes; RPCError naming the document and
    the missing part (the RPC file, a tile file) when it is incomplete."""
    folder = os.path.dirname(os.path.abspath(source))
    dims = root.find("Raster_Data/Raster_Dimensions")
    if dims is None:
        raise RPCError(f"{source}: no Raster_Data/Raster_Dimensions (not a DIMAP v2 product document)")
    size = (_int(dims.find("NCOLS"), "Raster_Dimensions/NCOLS", source),
            _int(dims.find("NROWS"), "Raster_Dimensions/NROWS", source))
    bands = _int(dims.find("NBANDS"), "Raster_Dimensions/NBANDS", source)
    href = _rpc_href(root)
    if href is None:
        raise RPCError(f"{source}: names no RPC file (Geoposition/Geoposition_Models/"
                       "Rational_Function_Model/Component/COMPONENT_PATH)")
    rpc_path = os.path.join(folder, href)
    if not os.path.isfile(rpc_path):
        raise RPCError(f"{source}: its RPC file {href} is missing (looked for {rpc_path})")
    tiles = {}
    for f in root.findall("Raster_Data/Data_Access/Data_Files/Data_File"):
        path = f.find("DATA_FILE_PATH")
        if path is None or not path.get("href"):
            continue
        try:
            index = (int(f.get("tile_R", "1")), int(f.get("tile_C", "1")))
        except ValueError:
            raise RPCError(f"{source}: Data_File of {path.get('href')} has tile_R / tile_C that are not whole "
                           f"numbers ({f.get('tile_R')!r}, {f.get('tile_C')!r})") from None
        tiles[index] = os.path.join(folder, path.get("href"))
    if not tiles:
        raise RPCError(f"{source}: names no image file (Raster_Data/Data_Access/Data_Files/Data_File)")
    for (r, c), path in sorted(tiles.items()):
        if not os.path.isfile(path):
            raise RPCError(f"{source}: tile R{r}C{c} {os.path.basename(path)} is missing (looked for {path})")
    return DimapProduct(source, rpc_path, size, bands, tiles)


def til_tiles(path: str) -> dict:
    """TILE_n → the tile file's path of a DigitalGlobe ``.TIL`` (resolved beside it); RPCError
    naming the .TIL and the missing file (a tile, the .IMD or the .RPB GDAL needs beside it)."""
    try:
        with open(path, "r", encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError as exc:
        raise RPCError(f"{path}: cannot be read ({exc.strerror})") from exc
    folder = os.path.dirname(os.path.abspath(path))
    tiles = {}
    for group, body in re.findall(r"BEGIN_GROUP\s*=\s*(TILE_\d+)(.*?)END_GROUP", text, flags=re.S):
        m = re.search(r'filename\s*=\s*"?([^";\n]+)"?\s*;', body)
        if m:
            tiles[group] = os.path.join(folder, m.group(1).strip())
    if not tiles:
        raise RPCError(f"{path}: lists no tile (no BEGIN_GROUP = TILE_n with a filename): not a .TIL product")
    for group, tile in sorted(tiles.items(), key=lambda kv: int(kv[0].split("_")[1])):
        if not os.path.isfile(tile):
            raise RPCError(f"{path}: {group} {os.path.basename(tile)} is missing (looked for {tile})")
    stem = os.path.splitext(path)[0]
    for ext in (".IMD", ".RPB"):
        if not any(os.path.isfile(stem + e) for e in (ext, ext.lower())):
            raise RPCError(f"{path}: its {ext[1:]} file {os.path.basename(stem)}{ext} is missing (GDAL's TIL "
                           "driver needs it beside the .TIL)")
    return tiles
