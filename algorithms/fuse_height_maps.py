"""tcsatmvs:fuseheightmaps — the fuse stage of the pipeline: height maps (edited or not) to a DSM."""
from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterEnum,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
)

from ..engine.fusion.rasterize import AGGREGATIONS
from ..engine.fusion.settings import FusionSettings
from ..engine.pipeline.matchers import DEFAULT_MIN_CONFIDENCE
from .base import BaseAlgorithm
from .styles import DsmStyle, load_outputs, style_on_load
from .view_parameters import (
    add_dsm_outputs,
    add_memory_parameter,
    add_output_grid_parameters,
    check_files_parameter,
    check_grid_parameters,
    dsm_results,
    layer_paths,
    optional_number,
    read_dsm_outputs,
    read_grid_parameters,
    read_run_settings,
)


class FuseHeightMapsAlgorithm(BaseAlgorithm):
    NAME = "fuseheightmaps"
    LABEL = "Fuse height maps"
    GROUP = "DSM"
    GROUP_ID = "dsm"
    HELP = (
        "The second half of 'Reconstruct DSM from views': height maps in image geometry, each with its "
        "view's RPC (as 'Estimate height maps' writes them, edited or not), are checked for consistency "
        "between views, turned into points and rasterized into a DSM (by default each cell a Gaussian-weighted "
        "mean of the points near its centre). "
        "Pixels below the minimum confidence are dropped; with TC-SatMVS's σ rasters, a pixel no other "
        "map agrees with is kept where the network is certain of it and no other map contradicts it. "
        "For unedited maps the DSM equals that of 'Reconstruct DSM from views'."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterMultipleLayers(
            "HEIGHT_MAPS", self.tr("Height maps (with RPCs)"), QgsProcessing.TypeRaster), self.tr(
            "Each view's height raster in image geometry, carrying its view's RPC."))
        self.add(QgsProcessingParameterMultipleLayers(
            "CONFIDENCES", self.tr("Confidences (same order)"), QgsProcessing.TypeRaster,
            optional=True), self.tr(
            "The matcher's confidence rasters in the order of the height maps; without them every pixel "
            "has confidence 1."))
        self.add(QgsProcessingParameterMultipleLayers(
            "SIGMAS", self.tr("Height σ rasters (same order)"), QgsProcessing.TypeRaster,
            optional=True), self.tr(
            "TC-SatMVS's σ rasters in the order of the height maps; default those heightmaps.json lists "
            "for these very maps."), advanced=True)
        add_output_grid_parameters(self)
        add_memory_parameter(self)
        self.add(QgsProcessingParameterEnum(
            "AGGREGATION", self.tr("Aggregation"), [self.tr(a) for a in AGGREGATIONS],
            defaultValue=AGGREGATIONS.index(FusionSettings().aggregation)), self.tr(
            "How the points make a cell's height: gaussian (default: the points within a cell of its centre, "
            "weighted by distance, so the surface at the centre, unbiased on slopes), the maximum in the cell "
            "(as the paper; it lies above the surface on slopes), the median or the mean."))
        defaults = FusionSettings()
        self.add(QgsProcessingParameterNumber(
            "MIN_VIEWS", self.tr("Consistent with at least (other views)"), QgsProcessingParameterNumber.Integer,
            defaults.min_views, minValue=1), self.tr(
            "How many other views a pixel's height must agree with (round trip within {} px, heights within "
            "{} m).").format(f"{defaults.max_reprojection_px:g}", f"{defaults.max_height_diff_m:g}"),
            advanced=True)
        self.add(QgsProcessingParameterNumber(
            "MIN_CONFIDENCE", self.tr("Minimum confidence (default the matcher's)"),
            QgsProcessingParameterNumber.Double, optional=True), self.tr(
            "Pixels of lower confidence are dropped; default the matcher's threshold from heightmaps.json, "
            "else GCCC's {}.").format(f"{DEFAULT_MIN_CONFIDENCE:g}"), advanced=True)
        add_dsm_outputs(self)

    def check_parameters(self, parameters, context):
        for name in ("HEIGHT_MAPS", "CONFIDENCES", "SIGMAS"):
            ok, message = check_files_parameter(self, parameters, name, context)
            if not ok:
                return ok, message
        return check_grid_parameters(self, parameters, context)

    def process(self, parameters, context, feedback):
        from ..engine.pipeline import Outputs, fuse_height_maps

        maps = layer_paths(self, parameters, "HEIGHT_MAPS", context)
        confs = layer_paths(self, parameters, "CONFIDENCES", context) if parameters.get("CONFIDENCES") else None
        sigmas = layer_paths(self, parameters, "SIGMAS", context) if parameters.get("SIGMAS") else None
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        outputs = Outputs(**read_dsm_outputs(self, parameters, context))
        fusion = FusionSettings(
            aggregation=AGGREGATIONS[self.parameterAsEnum(parameters, "AGGREGATION", context)],
            min_views=self.parameterAsInt(parameters, "MIN_VIEWS", context),
            min_confidence=optional_number(self, parameters, "MIN_CONFIDENCE", context),
            **read_grid_parameters(self, parameters, context))
        summary = self.run_engine(lambda: fuse_height_maps(
            maps, out, confs, sigmas, fusion, read_run_settings(self, parameters, context), outputs,
            self.engine_progress(feedback)), feedback, self.tr("Canceled: no DSM was written"))
        if summary is None:
            return {}
        style_on_load(context, out, DsmStyle)
        load_outputs(context, outputs)
        return dsm_results(outputs, out)
