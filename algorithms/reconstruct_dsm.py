"""tcsatmvs:reconstructdsm — views with RPCs to a DSM (GCCC matcher, fusion, rasterization)."""
from qgis.core import (
    QgsProcessingParameterCrs,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterFolderDestination,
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


class ReconstructDsmAlgorithm(BaseAlgorithm):
    NAME = "reconstructdsm"
    LABEL = "Reconstruct DSM from views"
    GROUP = "DSM"
    GROUP_ID = "dsm"
    ANCHOR = "reconstruct-dsm"
    HELP = (
        "Turns two or more satellite images with RPC camera models into a DSM. Every view serves as "
        "reference in turn and gets a height map, tile by tile (384 x 768 pixels, 5% overlap), from "
        "one of two matchers (by default the one the benchmarks found better for the views' ground "
        "sampling distance: TC-SatMVS from 1 m, GCCC below; see the README). "
        "<b>TC-SatMVS</b> (Zhao et al. 2024): a two-stage network — features with contextual attention, RPC warping of the "
        "source features onto 32 height planes over the whole range at 1/4 resolution, a variance "
        "cost volume (Eq. 6), recurrent GRU regularization, softmax and expectation (Eq. 7), then "
        "16 planes per pixel (the paper's 8 in training) within ±1.5 σ of that estimate (Eq. 8–9) at full resolution; its "
        "confidence is the probability mass near the estimate. <b>GCCC</b> (after SAT-PP, no "
        "weights): for every pixel and height hypothesis, projection into all other views through "
        "the RPCs, NCC averaged over views in windows spanning about 4.5 m on the ground (5 x 5 "
        "pixels at 2.1 m GSD, 9 x 9 at 0.5 m), coarse to fine over 3 pyramid levels, parabolic "
        "refinement. A median of the height maps over about 2.5 m of ground (none at 2.1 m, 5 x 5 at "
        "0.5 m) removes pixel noise; heights consistent between views (reprojection &lt; 1 px, height "
        "difference &lt; 2 m; with TC-SatMVS also a pixel no other view agrees with whose height σ is at "
        "most 4 GSD and that no other view's height contradicts beyond max(2 m, 1.5 σ), at its own "
        "height) become points in the output CRS, rasterized with the maximum per cell "
        "as the paper does (section 2.5); cells without points are nodata."
        "<br><br><b>Views</b>: rasters with RPCs (repeat INPUTS on the command line). "
        "<b>Reference</b>: default the most nadir view. <b>Matcher</b>: 0 GCCC, 1 TC-SatMVS, 2 automatic "
        "(the default: TC-SatMVS when the reference view's GSD is at least the one the shipped "
        "weights' card names, 1 m, or 0.45 m when the network is adapted to the views (below), and "
        "PyTorch and the weights are there; else GCCC). "
        "<b>Network weights</b>: a .pt file from 'Train TC-SatMVS network' (default: the shipped "
        "model, trained on synthetic scenes). <b>Device</b>: auto (CUDA when PyTorch sees a GPU), "
        "cpu, cuda. <b>Height min / max</b> (m, ellipsoidal): default HEIGHT_OFF ± HEIGHT_SCALE "
        "intersected over views. <b>Resolution</b> (m): default 2.5 x the reference's GSD. "
        "<b>CRS</b>: default the UTM zone of the scene centre. <b>Max memory</b> (GB, default 4) "
        "bounds the tile size. <b>Fill holes</b> (cells, default 0 = no interpolation). "
        "<b>Adapt the network</b> (iterations, default 0 = no; TC-SatMVS only): before matching, "
        "fine-tune the network on random windows of these views, self-supervised (each source warped "
        "onto the reference at the predicted heights must look like it; no reference heights needed); "
        "300 iterations take about 8 minutes on a 2-core CPU (100 about 3) and made the height maps "
        "more complete and more consistent across views on real and synthetic scenes (see the README; "
        "at 2 m GSD 100 did as well as 300); the adapted "
        "weights can be saved and given as <b>Network weights</b> for more of the same scene. Optional "
        "outputs: a LAS point cloud and a folder of per-view height, confidence and fused rasters "
        "(image geometry, RPC attached); a JSON summary is written beside the DSM. Both matchers "
        "need PyTorch."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        add_view_parameters(self)
        self.addParameter(QgsProcessingParameterNumber(
            "RESOLUTION", self.tr("DSM resolution (m)"), QgsProcessingParameterNumber.Double, optional=True))
        self.addParameter(QgsProcessingParameterCrs("CRS", self.tr("Output CRS (optional)"), optional=True))
        add_memory_parameter(self)
        self.addParameter(QgsProcessingParameterNumber(
            "FILL_HOLES", self.tr("Fill holes up to (cells; 0 = no interpolation)"),
            QgsProcessingParameterNumber.Integer, 0, minValue=0))
        add_adaptation_parameters(self)
        self.addParameter(QgsProcessingParameterRasterDestination("OUTPUT", self.tr("DSM")))
        self.addParameter(QgsProcessingParameterFileDestination(
            "OUTPUT_POINTS", self.tr("Point cloud (LAS)"), self.tr("LAS files (*.las)"), optional=True,
            createByDefault=False))
        self.addParameter(QgsProcessingParameterFolderDestination(
            "OUTPUT_HEIGHT_MAPS", self.tr("Height maps folder"), optional=True, createByDefault=False))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        require_torch(self.tr)
        from ..engine.pipeline import FusionSettings, reconstruct_dsm

        paths, reference, heights = read_view_parameters(self, parameters, context)
        matcher, adapted = read_matcher_parameters(self, parameters, context)

        crs = self.parameterAsCrs(parameters, "CRS", context)
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        points = self.parameterAsFileOutput(parameters, "OUTPUT_POINTS", context) \
            if parameters.get("OUTPUT_POINTS") else None
        maps = self.parameterAsString(parameters, "OUTPUT_HEIGHT_MAPS", context) \
            if parameters.get("OUTPUT_HEIGHT_MAPS") else None

        progress = self.reporter(feedback)

        fusion = FusionSettings(fill_holes_cells=self.parameterAsInt(parameters, "FILL_HOLES", context))
        summary = self.run_engine(lambda: reconstruct_dsm(
            paths, out, matcher, fusion, reference=reference, height_range=heights,
            resolution=optional_number(self, parameters, "RESOLUTION", context),
            crs=crs.authid() if crs.isValid() else None,
            max_memory_gb=self.parameterAsDouble(parameters, "MAX_MEMORY_GB", context),
            out_points=points, out_height_maps=maps, out_adapted_model=adapted, progress=progress,
            is_canceled=feedback.isCanceled), feedback, self.tr("Canceled: no DSM was written"))
        if summary is None:
            return {}
        feedback.pushInfo(self.tr("{} points, {:.1f}% of the DSM cells valid, {} at {:.2f} m").format(
            summary["points"], 100 * summary["dsm_valid_cells"], summary["crs"], summary["resolution_m"]))
        style_on_load(context, out, DsmStyle)
        result = {"OUTPUT": out}
        if points:
            result["OUTPUT_POINTS"] = points
        if maps:
            result["OUTPUT_HEIGHT_MAPS"] = maps
        if adapted and summary.get("adaptation"):
            result["OUTPUT_ADAPTED_MODEL"] = adapted
        return result
