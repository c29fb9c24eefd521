"""tcsatmvs:reconstructdsm — views with RPCs to a DSM (a matcher per view, consistency, rasterization)."""
from qgis.core import QgsProcessingParameterFolderDestination, QgsProcessingParameterNumber

from ..engine.fusion.settings import RESOLUTION_GSD, FusionSettings
from .base import BaseAlgorithm, require_torch
from .styles import DsmStyle, load_outputs, style_on_load
from .view_parameters import (
    DSM_RENAMED,
    add_adaptation_parameters,
    add_adjust_parameter,
    add_dsm_outputs,
    add_height_maps_on_map_output,
    add_memory_parameter,
    add_output_grid_parameters,
    add_scaleout_parameters,
    add_view_parameters,
    check_grid_parameters,
    check_view_parameters,
    dsm_results,
    read_dsm_outputs,
    read_grid_parameters,
    read_height_maps_on_map_output,
    read_inputs_parameter,
    read_matcher_parameters,
    read_orientation_settings,
    read_run_settings,
)


class ReconstructDsmAlgorithm(BaseAlgorithm):
    NAME = "reconstructdsm"
    LABEL = "Reconstruct DSM from views"
    GROUP = "DSM"
    GROUP_ID = "dsm"
    RENAMED = DSM_RENAMED
    HELP = (
        "Turns two or more satellite images with RPC camera models into a DSM. The views are first "
        "oriented to each other (tie points, RPC bias compensation); then every view serves as "
        "reference in turn and gets a height map, tile by tile, from a matcher: <b>TC-SatMVS</b> (the "
        "network of Zhao et al. 2024), <b>GCCC</b> (multi-image correlation after SAT-PP) or, by "
        "default, GCCC refined by the network. Heights consistent between views become points in the "
        "output CRS (default the scene's UTM zone), rasterized at {} times the GSD, in ellipsoidal or "
        "geoid heights. Every run writes an HTML report and a JSON summary. Optional: a LAZ/LAS point "
        "cloud, quality layers and each view's height maps. Needs PyTorch."
    )

    def help_values(self):
        return (f"{RESOLUTION_GSD:g}",)

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        add_view_parameters(self, self.tr("The DSM covers the extent. "))
        add_adjust_parameter(self)
        add_output_grid_parameters(self)
        add_memory_parameter(self)
        self.add(QgsProcessingParameterNumber(
            "FILL_HOLES", self.tr("Fill holes up to (cells; 0 = no interpolation)"),
            QgsProcessingParameterNumber.Integer, FusionSettings().fill_holes_cells, minValue=0), self.tr(
            "Interpolate nodata cells up to this many cells from valid ones; 0 leaves them empty."))
        add_adaptation_parameters(self)
        add_scaleout_parameters(self)
        add_dsm_outputs(self)
        self.add(QgsProcessingParameterFolderDestination(
            "OUTPUT_HEIGHT_MAPS", self.tr("Height maps folder"), optional=True, createByDefault=False), self.tr(
            "A folder for each view's height, confidence, σ and fused rasters (image geometry, the view's RPC "
            "attached)."))
        add_height_maps_on_map_output(self)

    def check_parameters(self, parameters, context):
        ok, message = check_view_parameters(self, parameters, context)
        return (ok, message) if not ok else check_grid_parameters(self, parameters, context)

    def process(self, parameters, context, feedback):
        require_torch(self.tr)
        from ..engine.pipeline import Outputs, reconstruct_dsm

        paths = read_inputs_parameter(self, parameters, context)
        matcher, adapted = read_matcher_parameters(self, parameters, context)
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        maps = self.parameterAsString(parameters, "OUTPUT_HEIGHT_MAPS", context) \
            if parameters.get("OUTPUT_HEIGHT_MAPS") else None
        on_map = read_height_maps_on_map_output(self, parameters, context)
        outputs = Outputs(height_maps=maps, height_maps_ortho=on_map, adapted_model=adapted,
                          **read_dsm_outputs(self, parameters, context))
        fusion = FusionSettings(fill_holes_cells=self.parameterAsInt(parameters, "FILL_HOLES", context),
                                **read_grid_parameters(self, parameters, context))
        summary = self.run_engine(lambda: reconstruct_dsm(
            paths, out, matcher, fusion, read_orientation_settings(self, parameters, context),
            read_run_settings(self, parameters, context), outputs, self.engine_progress(feedback)),
            feedback, self.tr("Canceled: no DSM was written"))
        if summary is None:
            return {}
        feedback.pushInfo(self.tr("{} points, {:.1f}% of the DSM cells valid, {} at {:.2f} m").format(
            summary.points, 100 * summary.dsm_valid_cells, summary.crs, summary.resolution_m))
        style_on_load(context, out, DsmStyle)
        result = dsm_results(outputs, out)
        load_outputs(context, outputs)
        if maps:
            result["OUTPUT_HEIGHT_MAPS"] = maps
        if on_map:
            result["OUTPUT_HEIGHT_MAPS_ORTHO"] = on_map
        if adapted and summary.adaptation:
            result["OUTPUT_ADAPTED_MODEL"] = adapted
        return result
