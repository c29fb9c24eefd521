"""The parameters the DSM algorithms share: views, matcher, adaptation, memory, output grid and files."""
import os

from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterExtent,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
    QgsProcessingParameterString,
)

from ..engine.dem import DEFAULT_MARGIN_M, VERTICALS, InitialDEM
from ..engine.extent import Extent
from ..engine.fusion.settings import RESOLUTION_GSD
from ..engine.orientation.adjustment import ANCHORS as ENGINE_ANCHORS
from ..engine.orientation.adjustment import MODELS as ENGINE_CORRECTIONS
from ..engine.pipeline.matchers import shipped_card
from ..engine.pipeline.settings import MatcherSettings, OrientationSettings, RunSettings
from ..engine.pipeline.tiled_matching import TILE_HW

#: enum order is stable: 0 = GCCC, 1 = TC-SatMVS, 2 = automatic, 3 = the network refining GCCC
#: (the engine's names below)
METHODS = ("GCCC (classical, no weights)", "TC-SatMVS (network)",
           "Automatic (the better matcher for the views' ground sampling distance)",
           "TC-SatMVS refining GCCC (the network searches around GCCC's heights; both averaged)")
ENGINE_METHODS = ("gccc", "tcsatmvs", "auto", "tcsatmvs+gccc")
DEVICES = ("auto", "cpu", "cuda")
#: the labels of the engine's correction models ("shift", "affine"), in its order: CORRECTION in
#: every algorithm that orients views
CORRECTIONS = ("Shift (2 parameters a view)", "Affine (6 parameters a view: translation, scale and shear, M_RPC2)")
#: the labels of the engine's ANCHORS ("reference", "mean"): what holds the oriented block without
#: control points
ANCHORS = ("The reference view, held fixed", "The views' mean pointing (corrections smallest in total)")
ANCHOR_HELP = (
    "Tie points fix the views relative to each other, not to the ground. Reference: the reference "
    "view keeps its delivered RPC and the block sits where it points. Mean: every view is corrected, "
    "the corrections as small as possible in total, so the block sits where the views' average "
    "pointing puts it: with independent pointing errors of like size, 1/√n as far off on average.")


def layer_paths(alg, parameters, name, context) -> list[str]:
    """The files of a multiple-layers parameter (a layer's source without its ``|`` options)."""
    return [layer.source().split("|")[0] for layer in alg.parameterAsLayerList(parameters, name, context)]


def add_inputs_parameter(alg) -> None:
    """INPUTS: the views."""
    alg.add(QgsProcessingParameterMultipleLayers(
        "INPUTS", alg.tr("Views (rasters with RPCs)"), QgsProcessing.TypeRaster), alg.tr(
        "Two or more images of the same ground, each with an RPC (on the command line, repeat INPUTS=)."))


def read_inputs_parameter(alg, parameters, context) -> list[str]:
    """The view paths of INPUTS; fewer than two is an error."""
    paths = layer_paths(alg, parameters, "INPUTS", context)
    if len(paths) < 2:
        raise QgsProcessingException(alg.tr("At least two views are needed, got {}").format(len(paths)))
    return paths


def method_help(alg) -> str:
    """METHOD's help, with the GSDs from which the shipped weights' card takes each network."""
    card = shipped_card()
    if card is None or card.recommended_default:
        return alg.tr("Automatic: the matcher the shipped weights' card takes for the reference view's ground "
                      "sampling distance.")
    rules = []
    if card.refine_from_gsd_m is not None:
        rules.append(alg.tr("TC-SatMVS refining GCCC from {} m GSD").format(f"{card.refine_from_gsd_m:g}"))
    if card.default_from_gsd_m is not None and card.refine_from_gsd_m is None:
        rules.append(alg.tr("TC-SatMVS from {} m").format(f"{card.default_from_gsd_m:g}"))
    if card.adapted_default_from_gsd_m is not None:
        rules.append(alg.tr("TC-SatMVS adapted to the views from {} m when adaptation iterations are given").format(
            f"{card.adapted_default_from_gsd_m:g}"))
    text = alg.tr("Automatic, by the shipped weights' card for the reference view's ground sampling distance: "
                  "{}; else GCCC.").format("; ".join(rules) or alg.tr("no rule"))
    if card.refine_from_gsd_m is not None:
        text += alg.tr(" Refining: GCCC's height of each pixel is the centre of the network's fine search, and "
                       "the output height {:g} × GCCC's + {:g} × the refined + {:g} × the plain network's.").format(
            card.refine_proposal_weight, 1 - card.refine_proposal_weight - card.refine_network_weight,
            card.refine_network_weight)
        if card.refine_network_weight and card.refine_network_from_gsd_m:
            text += alg.tr(" The plain network's share from {:g} m GSD; below, the refined heights take it.").format(
                card.refine_network_from_gsd_m)
    return text


def add_band_parameter(alg) -> None:
    """BAND: the band of the views that is matched (the engine's OrientationSettings.band)."""
    alg.add(QgsProcessingParameterNumber(
        "BAND", alg.tr("Band to match (0 = the mean of all bands)"), QgsProcessingParameterNumber.Integer,
        OrientationSettings().band, minValue=0), alg.tr(
        "The band of every view that tie points and heights are matched on, from 1; 0 matches the mean "
        "of a view's bands (a multispectral image). A view without that band is named before any work."))


def add_masks_parameter(alg) -> None:
    """MASKS: one raster per view, in the views' order (the engine's OrientationSettings.masks)."""
    alg.add(QgsProcessingParameterMultipleLayers(
        "MASKS", alg.tr("Masks, one per view in the views' order"), QgsProcessing.TypeRaster,
        optional=True), alg.tr(
        "Rasters in each view's geometry, non-zero where the view must not be used (clouds, water, a "
        "product's black border): those pixels get no height. A view's nodata is never used either."),
        advanced=True)


def read_masks_parameter(alg, parameters, context):
    """The mask paths of MASKS, or None when none is given."""
    paths = layer_paths(alg, parameters, "MASKS", context) if parameters.get("MASKS") else []
    return tuple(paths) or None


def add_extent_parameter(alg, what: str = "", text: str = "") -> None:
    """EXTENT: the area of interest (the engine's :class:`..engine.extent.Extent`); ``what``: what
    it gives this algorithm, ``text``: the help in place of the views' reading one."""
    alg.add(QgsProcessingParameterExtent(
        "EXTENT", alg.tr("Area of interest"), optional=True), (text or alg.tr(
        "Only the part of each view that this extent reaches through its RPC over the height range is read "
        "and matched (as s2p's and CARS's roi), so a small area of a full scene costs about what the same "
        "area cut out beforehand costs. An extent that misses a view is named before any work. ")) + what + alg.tr(
        "Any CRS; on the command line xmin,xmax,ymin,ymax [EPSG:code] (without a CRS: degrees of longitude "
        "and latitude)."))


def read_extent_parameter(alg, parameters, context, feedback=None):
    """The engine's Extent of EXTENT (its CRS, else EPSG:4326), or None when none is given."""
    if not parameters.get("EXTENT"):
        return None
    rect = alg.parameterAsExtent(parameters, "EXTENT", context)
    crs = alg.parameterAsExtentCrs(parameters, "EXTENT", context)
    if rect is None or rect.isNull() or rect.isEmpty():
        raise QgsProcessingException(alg.tr("EXTENT: the area of interest is empty"))
    if crs.isValid():
        name = crs.authid() or crs.toWkt()
    else:
        name = "EPSG:4326"
        if feedback is not None:
            feedback.pushInfo(alg.tr("EXTENT has no CRS: read as degrees of longitude and latitude (EPSG:4326)"))
    return Extent(rect.xMinimum(), rect.yMinimum(), rect.xMaximum(), rect.yMaximum(), name)


#: the labels of the engine's VERTICALS ("auto", "egm96", "egm2008", "ellipsoid"), in its order
DEM_HEIGHTS = ("From its vertical CRS (without one: EGM96 geoid)", "Above the EGM96 geoid",
               "Above the EGM2008 geoid", "Above the WGS84 ellipsoid")


def add_initial_dem_parameters(alg) -> None:
    """INITIAL_DEM, INITIAL_DEM_HEIGHTS, INITIAL_DEM_MARGIN (the engine's InitialDEM)."""
    alg.add(QgsProcessingParameterRasterLayer(
        "INITIAL_DEM", alg.tr("Coarse DEM for the heights"), optional=True), alg.tr(
        "Any DEM of the area (Copernicus GLO-30, SRTM, a national DEM), in any CRS, as CARS's initial "
        "elevation: the run searches the DEM's heights over the area instead of the RPCs' kilometre-wide "
        "range, and each tile the DEM's heights over its own footprint, widened by the margin. A DEM "
        "that does not cover the area is named before any work."))
    alg.add(QgsProcessingParameterEnum(
        "INITIAL_DEM_HEIGHTS", alg.tr("The coarse DEM's heights"), [alg.tr(h) for h in DEM_HEIGHTS],
        defaultValue=VERTICALS.index(InitialDEM.__dataclass_fields__["heights"].default)), alg.tr(
        "Which heights the DEM holds; they are converted to ellipsoidal heights through PROJ's geoid "
        "grids. GLO-30 and SRTM hold geoid heights (EGM2008, EGM96), which files rarely say."),
        advanced=True)
    alg.add(QgsProcessingParameterNumber(
        "INITIAL_DEM_MARGIN", alg.tr("Margin around the coarse DEM's heights (m)"),
        QgsProcessingParameterNumber.Double, DEFAULT_MARGIN_M, minValue=0.0), alg.tr(
        "Metres searched below and above the DEM's heights over each footprint: the DEM's own error and "
        "what its cells average away (towers, tall trees, what was built since). Raise it for a city of "
        "towers."), advanced=True)


def read_initial_dem(alg, parameters, context):
    """The engine's InitialDEM of INITIAL_DEM (and its heights and margin), or None."""
    layer = alg.parameterAsRasterLayer(parameters, "INITIAL_DEM", context)
    if layer is None:
        return None
    return InitialDEM(layer.source().split("|")[0],
                      VERTICALS[alg.parameterAsEnum(parameters, "INITIAL_DEM_HEIGHTS", context)],
                      alg.parameterAsDouble(parameters, "INITIAL_DEM_MARGIN", context))


def add_view_parameters(alg, extent_help: str = "") -> None:
    """INPUTS, EXTENT (``extent_help``: what it gives this algorithm), REFERENCE_VIEW, BAND, MASKS,
    METHOD, WEIGHTS, DEVICE, HEIGHT_MIN, HEIGHT_MAX, INITIAL_DEM (and its heights and margin)."""
    add_inputs_parameter(alg)
    add_extent_parameter(alg, extent_help)
    alg.add(QgsProcessingParameterRasterLayer(
        "REFERENCE_VIEW", alg.tr("Reference view"), optional=True), alg.tr(
        "The view whose geometry leads; default the most nadir one. Every view serves as reference in "
        "turn for the height maps."))
    add_band_parameter(alg)
    add_masks_parameter(alg)
    alg.add(QgsProcessingParameterEnum(
        "METHOD", alg.tr("Matcher"), [alg.tr(m) for m in METHODS],
        defaultValue=ENGINE_METHODS.index(MatcherSettings().method)), method_help(alg))
    alg.add(QgsProcessingParameterFile(
        "WEIGHTS", alg.tr("Network weights (default the shipped ones)"),
        QgsProcessingParameterFile.File, extension="pt", optional=True), alg.tr(
        "A .pt file from 'Train TC-SatMVS network' or an adapted model; default the shipped weights."),
        advanced=True)
    alg.add(QgsProcessingParameterEnum(
        "DEVICE", alg.tr("Device"), [alg.tr(d) for d in DEVICES], defaultValue=0), alg.tr(
        "auto: a CUDA GPU when PyTorch sees one, else the CPU."), advanced=True)
    alg.add(QgsProcessingParameterNumber(
        "HEIGHT_MIN", alg.tr("Minimum height (m)"), QgsProcessingParameterNumber.Double, optional=True), alg.tr(
        "The lowest surface height to search, metres in the vertical datum; default the coarse DEM's, else the tie "
        "points' (their 1st percentile less half their spread, at least 100 m), within the RPCs' (HEIGHT_OFF − "
        "HEIGHT_SCALE, the highest over the views). A tight range is faster and safer."))
    alg.add(QgsProcessingParameterNumber(
        "HEIGHT_MAX", alg.tr("Maximum height (m)"), QgsProcessingParameterNumber.Double, optional=True), alg.tr(
        "The highest surface height to search, metres in the vertical datum; default the coarse DEM's, else the tie "
        "points' (their 99th percentile plus half their spread, at least 100 m), within the RPCs' (HEIGHT_OFF + "
        "HEIGHT_SCALE, the lowest over the views)."))
    add_initial_dem_parameters(alg)


def add_adjust_parameter(alg) -> None:
    """ORIENT, CORRECTION, ANCHOR: orient the views to each other before matching."""
    alg.add(QgsProcessingParameterBoolean(
        "ORIENT", alg.tr("Orient the views first"), defaultValue=OrientationSettings().adjust != "none"), alg.tr(
        "Tie points between the views and a block adjustment of their RPCs before matching, as s2p and "
        "CARS do: delivered RPCs point a few tenths of a pixel to pixels apart, which costs correlation "
        "and puts each view's heights at another level. Off: the RPCs as delivered."))
    add_correction_parameters(alg, advanced=True)


def add_correction_parameters(alg, advanced: bool = False) -> None:
    """CORRECTION (the correction model) and ANCHOR (what holds the block): the same names and
    numbers in every algorithm that orients views."""
    default = OrientationSettings().adjust
    alg.add(QgsProcessingParameterEnum(
        "CORRECTION", alg.tr("Correction of each view's RPC"), [alg.tr(c) for c in CORRECTIONS],
        defaultValue=ENGINE_CORRECTIONS.index(default if default in ENGINE_CORRECTIONS else "shift")), alg.tr(
        "Shift: a translation in image space per view (RPC bias compensation, as s2p and CARS); affine: "
        "translation, scale and shear per view, for drifts across a long image."), advanced=advanced)
    alg.add(QgsProcessingParameterEnum(
        "ANCHOR", alg.tr("What holds the oriented views"), [alg.tr(a) for a in ANCHORS],
        defaultValue=ENGINE_ANCHORS.index(OrientationSettings().anchor)), alg.tr(ANCHOR_HELP), advanced=True)


def adjust_of(alg, parameters, context) -> str:
    """The engine's ``OrientationSettings.adjust`` of ORIENT and CORRECTION."""
    if not alg.parameterAsBool(parameters, "ORIENT", context):
        return "none"
    return ENGINE_CORRECTIONS[alg.parameterAsEnum(parameters, "CORRECTION", context)]


def read_orientation_settings(alg, parameters, context) -> OrientationSettings:
    """The engine's :class:`OrientationSettings` from ORIENT, CORRECTION, ANCHOR, REFERENCE_VIEW,
    HEIGHT_MIN, HEIGHT_MAX, BAND, MASKS, EXTENT, INITIAL_DEM and VERTICAL_DATUM."""
    ref = alg.parameterAsRasterLayer(parameters, "REFERENCE_VIEW", context)
    heights = tuple(optional_number(alg, parameters, n, context) for n in ("HEIGHT_MIN", "HEIGHT_MAX"))
    return OrientationSettings(adjust=adjust_of(alg, parameters, context),
                               anchor=ENGINE_ANCHORS[alg.parameterAsEnum(parameters, "ANCHOR", context)],
                               reference=ref.source().split("|")[0] if ref else None, height_range=heights,
                               band=alg.parameterAsInt(parameters, "BAND", context),
                               masks=read_masks_parameter(alg, parameters, context),
                               extent=read_extent_parameter(alg, parameters, context),
                               initial_dem=read_initial_dem(alg, parameters, context),
                               heights_datum=read_vertical_datum(alg, parameters, context))


def _adjust_0_11(value) -> dict:
    """ADJUST of 0.11 (0 none, 1 shift, 2 affine) as ORIENT and CORRECTION."""
    v = int(float(value))
    return {"ORIENT": v != 0, **({"CORRECTION": v - 1} if v in (1, 2) else {})}


#: the 0.11 names of the DSM algorithms' parameters (BaseAlgorithm.RENAMED)
DSM_RENAMED = {"MODEL": ("WEIGHTS", None), "REFERENCE": ("REFERENCE_VIEW", None),
               "ADJUST": ("ORIENT and CORRECTION", _adjust_0_11), "ADJUST_DATUM": ("ANCHOR", None)}
#: the 0.11 names of Adjust RPCs' parameters
ADJUST_RENAMED = {"MODEL": ("CORRECTION", None), "REFERENCE": ("REFERENCE_VIEW", None),
                  "DATUM": ("ANCHOR", None)}


def add_adaptation_parameters(alg) -> None:
    """ADAPT_ITERATIONS and OUTPUT_ADAPTED_MODEL (self-supervised fine-tuning on the views; the
    engine checks the upper bound, engine.network.adapt.MAX_ITERATIONS, which needs torch)."""
    alg.add(QgsProcessingParameterNumber(
        "ADAPT_ITERATIONS", alg.tr("Adapt the network to these views first (iterations; 0 = no)"),
        QgsProcessingParameterNumber.Integer, 0, minValue=0), alg.tr(
        "Fine-tune TC-SatMVS on random windows of these views before matching, self-supervised (no "
        "reference heights): 100 iterations take about 3 minutes on a 2-core CPU. 0: no adaptation."),
        advanced=True)
    alg.add(QgsProcessingParameterFileDestination(
        "OUTPUT_ADAPTED_MODEL", alg.tr("Adapted network weights"), alg.tr("Network weights (*.pt)"),
        optional=True, createByDefault=False), alg.tr(
        "Save the adapted weights, to give as network weights for more of the same scene."), advanced=True)


def add_memory_parameter(alg) -> None:
    """MAX_MEMORY_GB (advanced): the run's memory bound (RunSettings.max_memory_gb)."""
    alg.add(QgsProcessingParameterNumber(
        "MAX_MEMORY_GB", alg.tr("Maximum memory (GB)"), QgsProcessingParameterNumber.Double,
        RunSettings().max_memory_gb, minValue=0.25), alg.tr(
        "Bounds the matching tiles ({} x {} pixels, halved until their matching fits in half of this) "
        "and the blocks the fusion reads the height maps in.").format(*TILE_HW), advanced=True)


SCHEDULER_HELP = (
    "Where the tiles are matched. Empty: here, one after the other. local: a dask cluster of worker "
    "processes on this machine, one a core (local:4 for four). An address such as tcp://host:8786: a "
    "running dask scheduler (its workers need this plugin, see the README, 'Scale-out'). The result "
    "is the same.")
WORK_FOLDER_HELP = (
    "Where finished tiles are kept, on storage every worker sees. A run stopped midway (canceled, "
    "killed, a crash) and started again with the same folder, or the same output without one, reuses "
    "them. Default: a hidden folder beside the output, removed once the run succeeds.")


def add_scaleout_parameters(alg) -> None:
    """SCHEDULER and WORK_FOLDER (advanced): dask scale-out and resumable runs."""
    alg.add(QgsProcessingParameterString(
        "SCHEDULER", alg.tr("Dask scheduler (empty = in this process)"), defaultValue="", optional=True),
        alg.tr(SCHEDULER_HELP), advanced=True)
    alg.add(QgsProcessingParameterFolderDestination(
        "WORK_FOLDER", alg.tr("Work folder (finished tiles, for resumed runs)"), optional=True,
        createByDefault=False), alg.tr(WORK_FOLDER_HELP), advanced=True)


def read_run_settings(alg, parameters, context) -> RunSettings:
    """The engine's :class:`RunSettings` from MAX_MEMORY_GB, and SCHEDULER and WORK_FOLDER where
    the algorithm has them; the command is the ``qgis_process`` line of these parameters."""
    scheduler = alg.parameterAsString(parameters, "SCHEDULER", context).strip() or None \
        if "SCHEDULER" in parameters else None
    work = alg.parameterAsString(parameters, "WORK_FOLDER", context) if parameters.get("WORK_FOLDER") else None
    return RunSettings(alg.parameterAsDouble(parameters, "MAX_MEMORY_GB", context), scheduler, work or None,
                       alg.qgis_process_command(parameters, context))


def add_output_grid_parameters(alg) -> None:
    """RESOLUTION and CRS of the DSM."""
    alg.add(QgsProcessingParameterNumber(
        "RESOLUTION", alg.tr("DSM resolution (m)"), QgsProcessingParameterNumber.Double, optional=True), alg.tr(
        "The DSM's cell in metres; default {} times the reference view's ground sampling distance.").format(
        f"{RESOLUTION_GSD:g}"))
    alg.add(QgsProcessingParameterCrs("CRS", alg.tr("Output CRS"), optional=True), alg.tr(
        "The DSM's map CRS; default the UTM zone of the scene centre. Its heights: the vertical datum."))
    add_vertical_datum_parameter(alg, alg.tr(
        "The DSM's and the point cloud's heights, and the minimum and maximum heights typed here; the outputs' "
        "CRS says which (compound with EGM96 or EGM2008 heights, or 3-D with ellipsoidal heights)."))


def add_dsm_outputs(alg) -> None:
    """OUTPUT (the DSM), OUTPUT_POINTS (LAS/LAZ), OUTPUT_QUALITY (folder), OUTPUT_SUMMARY (JSON)
    and OUTPUT_REPORT (HTML)."""
    alg.add(QgsProcessingParameterRasterDestination("OUTPUT", alg.tr("DSM")), alg.tr(
        "The DSM GeoTIFF (float32, metres, nodata −9999, overviews), its CRS saying which heights it holds."))
    alg.add(QgsProcessingParameterFileDestination(
        "OUTPUT_POINTS", alg.tr("Point cloud (LAZ or LAS)"), alg.tr("LAZ files (*.laz);;LAS files (*.las)"),
        optional=True, createByDefault=False), alg.tr(
        "The fused points, LAS 1.4 or compressed LAZ by the file's name: each with its view's colour and "
        "intensity, its view's index (point source id and the extra dimension 'view') and, with the network, "
        "its height σ (extra dimension 'sigma', m); the CRS with its heights in the header."))
    alg.add(QgsProcessingParameterFolderDestination(
        "OUTPUT_QUALITY", alg.tr("Quality layers folder"), optional=True, createByDefault=False), alg.tr(
        "A folder for four rasters on the DSM's grid: the points in each cell (_points), the spread of their "
        "heights in metres (_spread), the views that contributed as a bit mask (_views: bit i = view i of the "
        "summary) and the cells FILL_HOLES filled (_filled = 1)."))
    alg.add(QgsProcessingParameterFileDestination(
        "OUTPUT_SUMMARY", alg.tr("Run summary (JSON)"), alg.tr("JSON files (*.json)"), optional=True), alg.tr(
        "Everything the run did and made, field by field; default beside the DSM."), advanced=True)
    alg.add(QgsProcessingParameterFileDestination(
        "OUTPUT_REPORT", alg.tr("Run report (HTML)"), alg.tr("HTML files (*.html)"), optional=True), alg.tr(
        "A page that opens offline: the views' footprints, angles and base-to-height ratios, the orientation, "
        "the matcher and why, coverage per view, the DSM and its quality layers, timings, memory and the "
        "qgis_process command that reproduces the run; its log beside it (.log)."))


def read_dsm_outputs(alg, parameters, context) -> dict:
    """The Outputs fields of OUTPUT_POINTS, OUTPUT_QUALITY, OUTPUT_SUMMARY and OUTPUT_REPORT
    (None where not asked; the summary and report default beside the DSM)."""
    def given(name, folder=False):
        if not parameters.get(name):
            return None
        value = alg.parameterAsString(parameters, name, context) if folder else \
            alg.parameterAsFileOutput(parameters, name, context)
        return value or None

    return {"points": given("OUTPUT_POINTS"), "quality": given("OUTPUT_QUALITY", folder=True),
            "summary": given("OUTPUT_SUMMARY"), "report": given("OUTPUT_REPORT")}


def dsm_results(outputs, out: str) -> dict:
    """The algorithm's results for the DSM outputs that were written."""
    from ..engine.pipeline.run import report_path, summary_path

    result = {"OUTPUT": out, "OUTPUT_SUMMARY": summary_path(out, outputs), "OUTPUT_REPORT": report_path(out, outputs)}
    if outputs.points:
        result["OUTPUT_POINTS"] = outputs.points
    if outputs.quality:
        result["OUTPUT_QUALITY"] = outputs.quality
    return result


#: the labels of the engine's VERTICAL_DATUMS ("ellipsoid", "egm96", "egm2008"), in its order
VERTICAL_DATUMS = ("WGS84 ellipsoidal heights (as the RPCs)", "EGM96 geoid heights",
                   "EGM2008 geoid heights (needs PROJ's us_nga_egm08_25 grid)")


def add_vertical_datum_parameter(alg, what: str) -> None:
    """VERTICAL_DATUM (the engine's :data:`..engine.vertical.VERTICAL_DATUMS`); ``what``: which heights
    it applies to in this algorithm."""
    alg.add(QgsProcessingParameterEnum(
        "VERTICAL_DATUM", alg.tr("Vertical datum"), [alg.tr(d) for d in VERTICAL_DATUMS], defaultValue=0), alg.tr(
        "Which heights: above the WGS84 ellipsoid (the RPCs' own, the default) or above the EGM96 or EGM2008 "
        "geoid (as national DEMs, GLO-30 and SRTM; in France about 50 m below the ellipsoidal), converted through "
        "PROJ's geoid grids. ") + what)


def read_vertical_datum(alg, parameters, context) -> str:
    """The engine's vertical datum of VERTICAL_DATUM ("ellipsoid" where the algorithm has none)."""
    from ..engine.vertical import VERTICAL_DATUMS as ENGINE_VERTICAL

    if alg.parameterDefinition("VERTICAL_DATUM") is None:
        return "ellipsoid"
    return ENGINE_VERTICAL[alg.parameterAsEnum(parameters, "VERTICAL_DATUM", context)]


def add_height_maps_on_map_output(alg) -> None:
    """OUTPUT_HEIGHT_MAPS_ORTHO: each view's height map on the map, to inspect it over the DSM."""
    alg.add(QgsProcessingParameterFolderDestination(
        "OUTPUT_HEIGHT_MAPS_ORTHO", alg.tr("Height maps on the map folder"), optional=True,
        createByDefault=False), alg.tr(
        "A folder for each view's height map on the DSM's grid (one _height_ortho.tif a view): its pixels placed "
        "at their own heights, so that each view's heights can be compared with the DSM on the map."))


def read_height_maps_on_map_output(alg, parameters, context):
    """The OUTPUT_HEIGHT_MAPS_ORTHO folder, or None."""
    if not parameters.get("OUTPUT_HEIGHT_MAPS_ORTHO"):
        return None
    return alg.parameterAsString(parameters, "OUTPUT_HEIGHT_MAPS_ORTHO", context) or None


def missing_files(parameters, name, context) -> list[str]:
    """The entries of a layer-list parameter that are neither a layer QGIS knows nor a file that
    exists (GDAL virtual paths, /vsi..., are left to GDAL)."""
    from qgis.core import QgsMapLayer, QgsProcessingUtils

    value = parameters.get(name)
    entries = value if isinstance(value, (list, tuple)) else ([] if value in (None, "") else [value])
    missing = []
    for entry in entries:
        if isinstance(entry, QgsMapLayer) or not isinstance(entry, str):
            continue
        path = entry.split("|")[0]
        if path.startswith("/vsi") or os.path.exists(path):
            continue
        if QgsProcessingUtils.mapLayerFromString(entry, context) is None:
            missing.append(entry)
    return missing


def check_files_parameter(alg, parameters, name, context) -> tuple[bool, str]:
    """(False, message naming each file) when a layer-list parameter names files that do not exist."""
    missing = missing_files(parameters, name, context)
    if missing:
        return False, alg.tr("{}: file not found: {}").format(name, ", ".join(missing))
    return True, ""


def check_grid_parameters(alg, parameters, context) -> tuple[bool, str]:
    """RESOLUTION, when given, positive."""
    res = optional_number(alg, parameters, "RESOLUTION", context)
    if res is not None and not res > 0:
        return False, alg.tr("RESOLUTION must be a positive number of metres, got {}").format(res)
    return True, ""


def check_view_parameters(alg, parameters, context) -> tuple[bool, str]:
    """INPUTS' files exist; HEIGHT_MIN below HEIGHT_MAX when both are given."""
    ok, msg = check_files_parameter(alg, parameters, "INPUTS", context)
    if not ok:
        return ok, msg
    lo, hi = (optional_number(alg, parameters, n, context) for n in ("HEIGHT_MIN", "HEIGHT_MAX"))
    if lo is not None and hi is not None and not lo < hi:
        return False, alg.tr("HEIGHT_MIN ({} m) must be below HEIGHT_MAX ({} m)").format(lo, hi)
    return True, ""


def optional_number(alg, parameters, name, context):
    v = parameters.get(name)
    return None if v in (None, "") else alg.parameterAsDouble(parameters, name, context)


def read_grid_parameters(alg, parameters, context) -> dict:
    """The FusionSettings fields of RESOLUTION, CRS and VERTICAL_DATUM: {"resolution": m or None,
    "crs": authid or None, "vertical_datum": the engine's name}."""
    crs = alg.parameterAsCrs(parameters, "CRS", context)
    return {"resolution": optional_number(alg, parameters, "RESOLUTION", context),
            "crs": (crs.authid() or crs.toWkt()) if crs.isValid() else None,
            "vertical_datum": read_vertical_datum(alg, parameters, context)}


def read_matcher_parameters(alg, parameters, context):
    """(the engine's MatcherSettings, adapted weights path or None) from METHOD, WEIGHTS, DEVICE,
    ADAPT_ITERATIONS and OUTPUT_ADAPTED_MODEL."""
    from ..engine.pipeline.settings import MatcherSettings

    adapted = alg.parameterAsFileOutput(parameters, "OUTPUT_ADAPTED_MODEL", context) \
        if parameters.get("OUTPUT_ADAPTED_MODEL") else None
    settings = MatcherSettings(
        method=ENGINE_METHODS[alg.parameterAsEnum(parameters, "METHOD", context)],
        device=DEVICES[alg.parameterAsEnum(parameters, "DEVICE", context)],
        model_path=alg.parameterAsFile(parameters, "WEIGHTS", context) or None,
        adapt_iterations=alg.parameterAsInt(parameters, "ADAPT_ITERATIONS", context))
    return settings, adapted or None
