"""tcsatmvs:estimateheightmaps and tcsatmvs:fuseheightmaps — the pipeline's two halves."""
from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputMultipleLayers,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
)

from .base import BaseAlgorithm, require_torch
from .styles import DsmStyle, style_on_load
from .view_parameters import (
    add_adaptation_parameters,
    add_memory_parameter,
    add_view_parameters,
    optional_number,
    read_matcher_parameters,
    read_view_parameters,
)

AGGREGATIONS = ("max", "median", "mean")


def _paths(alg, parameters, name, context):
    return [layer.source().split("|")[0] for layer in alg.parameterAsLayerList(parameters, name, context)]


class EstimateHeightMapsAlgorithm(BaseAlgorithm):
    NAME = "estimateheightmaps"
    LABEL = "Estimate height maps"
    GROUP = "DSM"
    GROUP_ID = "dsm"
    ANCHOR = "reconstruct-dsm"
    HELP = (
        "The first half of 'Reconstruct DSM from views': every view serves as reference in turn and "
        "gets a height map (metres above the ellipsoid, image geometry, the view's RPC attached) and "
        "a confidence raster (TC-SatMVS: probability mass near the estimate, 0 to 1; GCCC: best "
        "SNCC, −1 to 1), and with TC-SatMVS a σ raster (the spread of the height probabilities, "
        "metres, Eq. 8). Inspect or edit them, then run 'Fuse height maps' (its minimum confidence "
        "defaults to the matcher's, read from heightmaps.json). Parameters as in 'Reconstruct DSM "
        "from views'. Needs PyTorch."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        add_view_parameters(self)
        add_memory_parameter(self)
        add_adaptation_parameters(self)
        self.addParameter(QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", self.tr("Height maps folder")))
        self.addOutput(QgsProcessingOutputMultipleLayers("HEIGHT_MAPS", self.tr("Height maps")))
        self.addOutput(QgsProcessingOutputMultipleLayers("CONFIDENCES", self.tr("Confidences")))
        self.addOutput(QgsProcessingOutputMultipleLayers("SIGMAS", self.tr("Height σ (TC-SatMVS)")))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        require_torch(self.tr)
        from ..engine.pipeline import estimate_height_maps

        paths, reference, heights = read_view_parameters(self, parameters, context)
        matcher, adapted = read_matcher_parameters(self, parameters, context)
        folder = self.parameterAsString(parameters, "OUTPUT_FOLDER", context)
        s = self.run_engine(lambda: estimate_height_maps(
            paths, folder, matcher, reference=reference, height_range=heights, out_adapted_model=adapted,
            max_memory_gb=self.parameterAsDouble(parameters, "MAX_MEMORY_GB", context),
            progress=self.reporter(feedback),
            is_canceled=feedback.isCanceled), feedback, self.tr("Canceled: no height map was written"))
        if s is None:
            return {}
        result = {"OUTPUT_FOLDER": folder, "HEIGHT_MAPS": s["height_maps"], "CONFIDENCES": s["confidences"],
                  "SIGMAS": s["sigmas"] or []}
        if adapted and s.get("adaptation"):
            result["OUTPUT_ADAPTED_MODEL"] = adapted
        return result


class FuseHeightMapsAlgorithm(BaseAlgorithm):
    NAME = "fuseheightmaps"
    LABEL = "Fuse height maps"
    GROUP = "DSM"
    GROUP_ID = "dsm"
    ANCHOR = "reconstruct-dsm"
    HELP = (
        "The second half of 'Reconstruct DSM from views': height maps in image geometry (each with its "
        "view's RPC, as 'Estimate height maps' writes them) are checked for geometric consistency "
        "(reprojection &lt; 1 px, height difference &lt; 2 m, with MIN_VIEWS other maps), turned into points "
        "and rasterized (maximum per cell by default, as Zhao et al. 2024; median or mean). Confidence "
        "rasters are optional (pixels below MIN_CONFIDENCE are dropped; default the matcher's "
        "threshold recorded in heightmaps.json beside the maps, else 0.5). With TC-SatMVS's σ rasters "
        "(SIGMAS, optional) the filter is uncertainty-aware, as in 'Reconstruct DSM from views': a "
        "pixel no other map agrees with is kept at its own height when its σ is at most 4 GSD and "
        "no other map's height lies beyond max(2 m, 1.5 σ) of it."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.addParameter(QgsProcessingParameterMultipleLayers(
            "HEIGHT_MAPS", self.tr("Height maps (with RPCs)"), QgsProcessing.TypeRaster))
        self.addParameter(QgsProcessingParameterMultipleLayers(
            "CONFIDENCES", self.tr("Confidences (same order, optional)"), QgsProcessing.TypeRaster,
            optional=True))
        self.addParameter(QgsProcessingParameterMultipleLayers(
            "SIGMAS", self.tr("Height σ rasters (same order, optional)"), QgsProcessing.TypeRaster,
            optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            "RESOLUTION", self.tr("DSM resolution (m)"), QgsProcessingParameterNumber.Double, optional=True))
        self.addParameter(QgsProcessingParameterCrs("CRS", self.tr("Output CRS (optional)"), optional=True))
        self.addParameter(QgsProcessingParameterEnum(
            "AGGREGATION", self.tr("Aggregation"), [self.tr(a) for a in AGGREGATIONS], defaultValue=0))
        self.addParameter(QgsProcessingParameterNumber(
            "MIN_VIEWS", self.tr("Consistent with at least (other views)"), QgsProcessingParameterNumber.Integer,
            1, minValue=1))
        self.addParameter(QgsProcessingParameterNumber(
            "MIN_CONFIDENCE", self.tr("Minimum confidence (optional; default the matcher's)"),
            QgsProcessingParameterNumber.Double, optional=True))
        self.addParameter(QgsProcessingParameterRasterDestination("OUTPUT", self.tr("DSM")))
        self.addParameter(QgsProcessingParameterFileDestination(
            "OUTPUT_POINTS", self.tr("Point cloud (LAS)"), self.tr("LAS files (*.las)"), optional=True,
            createByDefault=False))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        from ..engine.pipeline import FusionSettings, fuse_height_maps

        maps = _paths(self, parameters, "HEIGHT_MAPS", context)
        confs = _paths(self, parameters, "CONFIDENCES", context) if parameters.get("CONFIDENCES") else None
        sigmas = _paths(self, parameters, "SIGMAS", context) if parameters.get("SIGMAS") else None
        crs = self.parameterAsCrs(parameters, "CRS", context)
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        points = self.parameterAsFileOutput(parameters, "OUTPUT_POINTS", context) \
            if parameters.get("OUTPUT_POINTS") else None
        res = optional_number(self, parameters, "RESOLUTION", context)
        fusion = FusionSettings(
            aggregation=AGGREGATIONS[self.parameterAsEnum(parameters, "AGGREGATION", context)],
            min_views=self.parameterAsInt(parameters, "MIN_VIEWS", context),
            min_confidence=optional_number(self, parameters, "MIN_CONFIDENCE", context))
        self.run_engine(lambda: fuse_height_maps(
            maps, out, confs, sigmas, fusion, resolution=res, crs=crs.authid() if crs.isValid() else None,
            out_points=points, progress=self.reporter(feedback)))
        style_on_load(context, out, DsmStyle)
        result = {"OUTPUT": out}
        if points:
            result["OUTPUT_POINTS"] = points
        return result
