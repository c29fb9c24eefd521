"""tcsatmvs:estimateheightmaps — the estimate and orient stages of the pipeline: every view's height map."""
from qgis.core import (
    QgsProcessingOutputMultipleLayers,
    QgsProcessingParameterFolderDestination,
)

from .base import BaseAlgorithm, require_torch
from .view_parameters import (
    DSM_RENAMED,
    add_adaptation_parameters,
    add_adjust_parameter,
    add_height_maps_on_map_output,
    add_memory_parameter,
    add_scaleout_parameters,
    add_vertical_datum_parameter,
    add_view_parameters,
    check_view_parameters,
    read_height_maps_on_map_output,
    read_inputs_parameter,
    read_matcher_parameters,
    read_orientation_settings,
    read_run_settings,
)


class EstimateHeightMapsAlgorithm(BaseAlgorithm):
    NAME = "estimateheightmaps"
    LABEL = "Estimate height maps"
    GROUP = "DSM"
    GROUP_ID = "dsm"
    RENAMED = DSM_RENAMED
    HELP = (
        "The first half of 'Reconstruct DSM from views': every view serves as reference in turn and "
        "gets a height map (metres above the ellipsoid, image geometry, the view's RPC attached) and a "
        "confidence raster, and with TC-SatMVS a σ raster (the spread of its height estimate, metres). "
        "Inspect or edit them, then run 'Fuse height maps'; the folder's heightmaps.json records the "
        "matcher and its confidence threshold, which 'Fuse height maps' reads. Parameters as in "
        "'Reconstruct DSM from views'. Needs PyTorch."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        add_view_parameters(self, self.tr("Each height map is its view's window, with the RPC cropped to it. "))
        add_adjust_parameter(self)
        add_vertical_datum_parameter(self, self.tr("Those of the minimum and maximum heights typed here; the "
                                                   "height maps hold ellipsoidal heights, as their RPCs."))
        add_memory_parameter(self)
        add_adaptation_parameters(self)
        add_scaleout_parameters(self)
        self.add(QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", self.tr("Height maps folder")), self.tr(
            "A folder for each view's height, confidence and σ rasters and heightmaps.json."))
        add_height_maps_on_map_output(self)
        self.addOutput(QgsProcessingOutputMultipleLayers("HEIGHT_MAPS", self.tr("Height maps")))
        self.addOutput(QgsProcessingOutputMultipleLayers("CONFIDENCES", self.tr("Confidences")))
        self.addOutput(QgsProcessingOutputMultipleLayers("SIGMAS", self.tr("Height σ (TC-SatMVS)")))

    def check_parameters(self, parameters, context):
        return check_view_parameters(self, parameters, context)

    def process(self, parameters, context, feedback):
        require_torch(self.tr)
        from ..engine.pipeline import Outputs, estimate_height_maps

        paths = read_inputs_parameter(self, parameters, context)
        matcher, adapted = read_matcher_parameters(self, parameters, context)
        folder = self.parameterAsString(parameters, "OUTPUT_FOLDER", context)
        on_map = read_height_maps_on_map_output(self, parameters, context)
        s = self.run_engine(lambda: estimate_height_maps(
            paths, folder, matcher, read_orientation_settings(self, parameters, context),
            read_run_settings(self, parameters, context), Outputs(height_maps_ortho=on_map, adapted_model=adapted),
            self.engine_progress(feedback)), feedback, self.tr("Canceled: no height map was written"))
        if s is None:
            return {}
        result = {"OUTPUT_FOLDER": folder, "HEIGHT_MAPS": s.height_maps, "CONFIDENCES": s.confidences,
                  "SIGMAS": s.sigmas or []}
        if adapted and s.adaptation:
            result["OUTPUT_ADAPTED_MODEL"] = adapted
        if on_map:
            result["OUTPUT_HEIGHT_MAPS_ORTHO"] = on_map
        return result
