"""Shared test data: RPCs fitted to a physical pushbroom camera, images with RPCs."""
import numpy as np
from osgeo import gdal

from tcsatmvs.engine.rpc import RPCModel
from tcsatmvs.engine.sensor import PushbroomCamera

gdal.UseExceptions()


def synthetic_camera(pitch=22.0, roll=2.0, width=1200, height=1000, lon=114.35, lat=30.52):
    return PushbroomCamera(lon=lon, lat=lat, width=width, height=height, pitch=pitch, roll=roll,
                           drift=20.0)


def synthetic_rpc(pitch=22.0, roll=2.0, width=1200, height=1000, h_range=(0.0, 1200.0)):
    """(camera, RPC fitted to it with inverse) over ``h_range`` metres."""
    cam = synthetic_camera(pitch, roll, width, height)
    g, i = cam.control_points(*h_range)
    return cam, RPCModel.fit(g, i, image_size=(width, height))


def write_image(path, rpc, width, height, driver="GTiff", options=(), value=100):
    """A uint16 image carrying ``rpc`` in GDAL's RPC domain."""
    drv = gdal.GetDriverByName(driver)
    if driver == "GTiff":
        ds = drv.Create(str(path), width, height, 1, gdal.GDT_UInt16, list(options))
        ds.GetRasterBand(1).Fill(value)
        ds.SetMetadata(rpc.to_gdal_metadata(), "RPC")
        ds = None
        return path
    mem = gdal.GetDriverByName("MEM").Create("", width, height, 1, gdal.GDT_UInt16)
    mem.GetRasterBand(1).Fill(value)
    mem.SetMetadata(rpc.to_gdal_metadata(), "RPC")
    drv.CreateCopy(str(path), mem, options=list(options))
    return path


def gdal_project(path, lon, lat, h, threshold=1e-9):
    """GDAL's RPC transformer: ground to pixel, converted to the RPC convention (−0.5)."""
    ds = gdal.Open(str(path))
    tr = gdal.Transformer(ds, None, ["METHOD=RPC", f"RPC_PIXEL_ERROR_THRESHOLD={threshold}"])
    pts = np.stack([lon, lat, h], axis=1).tolist()
    out, ok = tr.TransformPoints(1, pts)
    out = np.asarray(out)
    return out[:, 0] - 0.5, out[:, 1] - 0.5, np.asarray(ok, dtype=bool)


def image_grid(rpc, n=41, margin=0.0, heights=7):
    """Pixel grid over the whole image (corners included) and height range."""
    c0, c1, r0, r1 = rpc.image_domain()
    c0, c1, r0, r1 = c0 - 0.5 - margin, c1 + 0.5 + margin, r0 - 0.5 - margin, r1 + 0.5 + margin
    cols, rows, hs = np.meshgrid(np.linspace(c0, c1, n), np.linspace(r0, r1, n),
                                 np.linspace(*rpc.height_range, heights), indexing="ij")
    return cols.ravel(), rows.ravel(), hs.ravel()


def true_tie_observations(rpcs, height, nodata, n, seed, ref=0):
    """Perfect tie observations: ``n`` random valid pixels of view ``ref``'s ground-truth
    ``height`` map (2-D array, ``nodata`` invalid) localized through ``rpcs[ref]`` and projected
    through every true RPC in ``rpcs``. Returns (TiePoints, lon, lat, h)."""
    from tcsatmvs.engine.orientation.tiepoints import TiePoints

    rng = np.random.default_rng(seed)
    rows, cols = np.nonzero(height > nodata)
    pick = rng.choice(rows.size, n, replace=False)
    r, c = rows[pick].astype(float), cols[pick].astype(float)
    h = height[rows[pick], cols[pick]]
    lon, lat = rpcs[ref].localize(c, r, h)
    cols_, rows_ = zip(*(rpc.project(lon, lat, h) for rpc in rpcs))
    tp = TiePoints(np.tile(np.arange(n), len(rpcs)), np.repeat(np.arange(len(rpcs)), n),
                   np.concatenate(cols_), np.concatenate(rows_), h.copy())
    return tp, lon, lat, h


def triangulate(views, tp):
    """Residual RMS (px) and heights of ``tp`` triangulated with the views' RPCs as they are."""
    from tcsatmvs.engine.orientation.adjustment import _first_ground, _Problem, _residuals, _solve

    prob = _Problem(views, "shift", [])
    obs = {"track": tp.track, "view": tp.view, "col": tp.col, "row": tp.row}
    ground, _ = _solve(prob, obs, {}, _first_ground(views, tp), np.zeros((0, 2)), estimate_params=False)
    return float(np.sqrt(np.mean(_residuals(prob, obs, ground, np.zeros((0, 2))) ** 2))), ground[:, 2]


def package_preamble() -> str:
    """Python source that imports this checkout as the package ``tcsatmvs`` (as conftest.py does),
    for a script run in a subprocess."""
    import runpy
    from pathlib import Path

    return runpy.run_path(str(Path(__file__).resolve().parent.parent / "checkout.py"))["preamble"]()


def dimap_xml(rpc, size=(1200, 1000)):
    """A DIMAP v2 RPC file (1-based pixels) for ``rpc``, with its inverse, valid over ``size``
    (cols, rows)."""
    m = rpc.with_inverse(True)
    def block(prefix, coefs):
        return "".join(f"<{prefix}_{i + 1}>{float(v)!r}</{prefix}_{i + 1}>" for i, v in enumerate(coefs))
    inv = m.inverse.coefs
    direct = (block("SAMP_NUM_COEFF", inv[0]) + block("SAMP_DEN_COEFF", inv[1])
              + block("LINE_NUM_COEFF", inv[2]) + block("LINE_DEN_COEFF", inv[3]))
    inverse = (block("SAMP_NUM_COEFF", m.samp_num) + block("SAMP_DEN_COEFF", m.samp_den)
               + block("LINE_NUM_COEFF", m.line_num) + block("LINE_DEN_COEFF", m.line_den))
    v = (f"<LONG_SCALE>{m.long_scale!r}</LONG_SCALE><LONG_OFF>{m.long_off!r}</LONG_OFF>"
         f"<LAT_SCALE>{m.lat_scale!r}</LAT_SCALE><LAT_OFF>{m.lat_off!r}</LAT_OFF>"
         f"<HEIGHT_SCALE>{m.height_scale!r}</HEIGHT_SCALE><HEIGHT_OFF>{m.height_off!r}</HEIGHT_OFF>"
         f"<SAMP_SCALE>{m.samp_scale!r}</SAMP_SCALE><SAMP_OFF>{m.samp_off + 1!r}</SAMP_OFF>"
         f"<LINE_SCALE>{m.line_scale!r}</LINE_SCALE><LINE_OFF>{m.line_off + 1!r}</LINE_OFF>")
    return (
        '<?xml version="1.0" encoding="UTF-8"?><Dimap_Document><Metadata_Identification>'
        "<METADATA_PROFILE>PHR_SENSOR</METADATA_PROFILE></Metadata_Identification>"
        "<Rational_Function_Model><Global_RFM>"
        f"<Direct_Model>{direct}</Direct_Model><Inverse_Model>{inverse}</Inverse_Model>"
        "<RFM_Validity><Direct_Model_Validity_Domain><FIRST_ROW>1</FIRST_ROW><FIRST_COL>1</FIRST_COL>"
        f"<LAST_ROW>{size[1]}</LAST_ROW><LAST_COL>{size[0]}</LAST_COL></Direct_Model_Validity_Domain>"
        f"{v}</RFM_Validity></Global_RFM></Rational_Function_Model></Dimap_Document>"
    )



def write_dimap_product(folder, geotiff, tile_rows=None, product_id="PHR1A_P_201304171036554_SEN_TEST",
                        acquired=("2013-04-17", "10:36:55.4")):
    """A DIMAP v2 product in ``folder`` laid out as Airbus delivers one, from a GeoTIFF with an
    RPC: ``DIM_<id>.XML``, ``RPC_<id>.XML`` (1-based pixels) and the image cut into tiles of
    ``tile_rows`` rows (default half the image: R1C1 and R2C1), GeoTIFFs without RPC. Returns
    the DIM file's path; ``acquired`` (date, time) is the strip source's IMAGING_DATE / _TIME."""
    import os

    os.makedirs(folder, exist_ok=True)
    ds = gdal.Open(str(geotiff))
    cols, rows, bands = ds.RasterXSize, ds.RasterYSize, ds.RasterCount
    tile_rows = tile_rows or -(-rows // 2)
    rpc = RPCModel.from_file(str(geotiff))
    rpc_name = f"RPC_{product_id}.XML"
    with open(os.path.join(folder, rpc_name), "w", encoding="utf-8") as f:
        f.write(dimap_xml(rpc, (cols, rows)))
    files = []
    for r, row0 in enumerate(range(0, rows, tile_rows), 1):
        name = f"IMG_{product_id}_R{r}C1.TIF"
        h = min(tile_rows, rows - row0)
        tile = gdal.GetDriverByName("GTiff").Create(os.path.join(folder, name), cols, h, bands,
                                                    ds.GetRasterBand(1).DataType)
        for b in range(1, bands + 1):  # the pixels alone: a vendor's tile carries no RPC
            tile.GetRasterBand(b).WriteArray(ds.GetRasterBand(b).ReadAsArray(0, row0, cols, h))
        tile = None
        files.append(f'<Data_File tile_R="{r}" tile_C="1"><DATA_FILE_PATH href="{name}"/></Data_File>')
    dim = (
        '<?xml version="1.0" encoding="UTF-8"?><Dimap_Document>'
        '<Metadata_Identification><METADATA_FORMAT version="2.0">DIMAP</METADATA_FORMAT>'
        "<METADATA_PROFILE>PHR_SENSOR</METADATA_PROFILE></Metadata_Identification>"
        "<Dataset_Sources><Source_Identification><SOURCE_ID>DS_TEST</SOURCE_ID><Strip_Source>"
        f"<MISSION>PLEIADES</MISSION><IMAGING_DATE>{acquired[0]}</IMAGING_DATE>"
        f"<IMAGING_TIME>{acquired[1]}</IMAGING_TIME></Strip_Source></Source_Identification></Dataset_Sources>"
        f"<Raster_Data><Data_Access><DATA_FILE_FORMAT>image/tiff</DATA_FILE_FORMAT><Data_Files>{''.join(files)}"
        f"</Data_Files></Data_Access><Raster_Dimensions><NROWS>{rows}</NROWS><NCOLS>{cols}</NCOLS>"
        f"<NBANDS>{bands}</NBANDS><Tile_Set><NTILES>{len(files)}</NTILES><Regular_Tiling>"
        f'<NTILES_SIZE nrows="{tile_rows}" ncols="{cols}"/><NTILES_COUNT ntiles_R="{len(files)}" ntiles_C="1"/>'
        "<OVERLAP_ROW>0</OVERLAP_ROW><OVERLAP_COL>0</OVERLAP_COL></Regular_Tiling></Tile_Set></Raster_Dimensions>"
        "<Raster_Encoding><NBITS>12</NBITS></Raster_Encoding></Raster_Data>"
        "<Geoposition><Geoposition_Models><Rational_Function_Model><Component>"
        f'<COMPONENT_TITLE>RPC Model</COMPONENT_TITLE><COMPONENT_PATH href="{rpc_name}"/>'
        "</Component></Rational_Function_Model></Geoposition_Models></Geoposition></Dimap_Document>"
    )
    path = os.path.join(folder, f"DIM_{product_id}.XML")
    with open(path, "w", encoding="utf-8") as f:
        f.write(dim)
    return path


def write_til_product(folder, geotiff, tile_rows=None, name="13JUN29065103-P1BS-TEST",
                      acquired="2013-06-29T06:51:03.000000Z"):
    """A DigitalGlobe / Maxar product in ``folder`` laid out as delivered, from a GeoTIFF with an
    RPC: ``<name>.TIL`` listing tiles of ``tile_rows`` rows (default half the image, GeoTIFFs
    without RPC), ``<name>.IMD`` (``acquired`` its firstLineTime) and ``<name>.RPB``. Returns the
    .TIL file's path."""
    import os

    os.makedirs(folder, exist_ok=True)
    ds = gdal.Open(str(geotiff))
    cols, rows, bands = ds.RasterXSize, ds.RasterYSize, ds.RasterCount
    tile_rows = tile_rows or -(-rows // 2)
    groups = []
    for t, row0 in enumerate(range(0, rows, tile_rows), 1):
        h = min(tile_rows, rows - row0)
        tile_name = f"{name}_R{t}C1.TIF"
        tile = gdal.GetDriverByName("GTiff").Create(os.path.join(folder, tile_name), cols, h, bands,
                                                    ds.GetRasterBand(1).DataType)
        for b in range(1, bands + 1):
            tile.GetRasterBand(b).WriteArray(ds.GetRasterBand(b).ReadAsArray(0, row0, cols, h))
        tile = None
        groups.append(f'BEGIN_GROUP = TILE_{t}\n\tfilename = "{tile_name}";\n\tULColOffset = 0;\n'
                      f"\tULRowOffset = {row0};\n\tLRColOffset = {cols - 1};\n\tLRRowOffset = {row0 + h - 1};\n"
                      f"END_GROUP = TILE_{t}\n")
    with open(os.path.join(folder, f"{name}.TIL"), "w", encoding="utf-8") as f:
        f.write(f'bandId = "P";\nnumTiles = {len(groups)};\n' + "".join(groups) + "END;\n")
    with open(os.path.join(folder, f"{name}.IMD"), "w", encoding="utf-8") as f:
        f.write(f'version = "28.4";\nbandId = "P";\nnumRows = {rows};\nnumColumns = {cols};\n'
                f"bitsPerPixel = 16;\nBEGIN_GROUP = IMAGE_1\n\tfirstLineTime = {acquired};\n"
                "END_GROUP = IMAGE_1\nEND;\n")
    tmp = os.path.join(folder, "rpb_source.tif")  # GDAL writes the RPC as an .RPB sidecar
    gdal.Translate(tmp, ds, srcWin=[0, 0, 1, 1], creationOptions=["RPB=YES", "PROFILE=BASELINE"])
    os.replace(os.path.join(folder, "rpb_source.RPB"), os.path.join(folder, f"{name}.RPB"))
    gdal.GetDriverByName("GTiff").Delete(tmp)
    return os.path.join(folder, f"{name}.TIL")
