"""tcsatmvs:syntheticscene — a multi-view satellite scene with exact ground truth."""
from qgis.core import (
    QgsProcessingContext,
    QgsProcessingOutputMultipleLayers,
    QgsProcessingOutputRasterLayer,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterNumber,
)

from .base import BaseAlgorithm

TERRAINS = ("hills", "mountains", "urban", "mixed")


class SyntheticSceneAlgorithm(BaseAlgorithm):
    NAME = "syntheticscene"
    LABEL = "Synthetic multi-view scene"
    GROUP = "Data"
    GROUP_ID = "data"
    ANCHOR = "synthetic-scenes"
    HELP = (
        "Generates a multi-view satellite scene with exact ground truth: a world on a UTM grid "
        "of GSD/2 (fractal terrain with ridges and valleys, water, roads, buildings 5-80 m tall "
        "with flat and gabled roofs and courtyards, trees), pushbroom views from a 500 km orbit "
        "(forward +22°, nadir, backward −22° as ZY-3, then cross-track views) rendered by ray "
        "casting with true occlusion, sun shading and cast shadows, blur and noise, 16-bit; an RPC "
        "fitted to each view's physical camera (residuals in scene.json).<br><br>"
        "<b>Seed</b>: the same seed and parameters give byte-identical files.<br>"
        "<b>Width / Height</b>: size of every view in pixels.<br>"
        "<b>Terrain</b>: hills, mountains, urban or mixed.<br>"
        "<b>Views</b>: number of views (2 or more).<br>"
        "<b>GSD</b>: ground sampling distance at nadir, metres (2.1 m as ZY-3).<br>"
        "<b>Output folder</b> (new or empty): view_i.tif, height_i.tif (height seen by each pixel, "
        "image geometry, nodata where no other view sees it), mask_i.tif (0 none, 1 steep, "
        "2 smooth), visibility_i.tif (how many other views see the point), dsm.tif, classes.tif, "
        "scene.json, preview.png."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.addParameter(QgsProcessingParameterNumber(
            "SEED", self.tr("Seed"), QgsProcessingParameterNumber.Integer, 1, minValue=0))
        self.addParameter(QgsProcessingParameterNumber(
            "WIDTH", self.tr("Width (pixels)"), QgsProcessingParameterNumber.Integer, 1024,
            minValue=64, maxValue=20000))
        self.addParameter(QgsProcessingParameterNumber(
            "HEIGHT", self.tr("Height (pixels)"), QgsProcessingParameterNumber.Integer, 1024,
            minValue=64, maxValue=20000))
        self.addParameter(QgsProcessingParameterEnum(
            "TERRAIN", self.tr("Terrain"), [self.tr(t) for t in TERRAINS], defaultValue=3))
        self.addParameter(QgsProcessingParameterNumber(
            "VIEWS", self.tr("Views"), QgsProcessingParameterNumber.Integer, 3, minValue=2, maxValue=12))
        self.addParameter(QgsProcessingParameterNumber(
            "GSD", self.tr("Ground sampling distance at nadir (m)"), QgsProcessingParameterNumber.Double,
            2.1, minValue=0.1, maxValue=50.0))
        self.addParameter(QgsProcessingParameterFolderDestination(
            "OUTPUT_FOLDER", self.tr("Output folder")))
        self.addOutput(QgsProcessingOutputRasterLayer("DSM", self.tr("Ground-truth DSM")))
        self.addOutput(QgsProcessingOutputMultipleLayers("VIEW_LAYERS", self.tr("Views")))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        from ..engine.synthetic import make_scene

        folder = self.parameterAsString(parameters, "OUTPUT_FOLDER", context)
        terrain = TERRAINS[self.parameterAsEnum(parameters, "TERRAIN", context)]
        size = (self.parameterAsInt(parameters, "WIDTH", context),
                self.parameterAsInt(parameters, "HEIGHT", context))

        progress = self.reporter(feedback)

        info = self.run_engine(lambda: make_scene(
            folder, seed=self.parameterAsInt(parameters, "SEED", context), size=size,
            terrain=terrain, views=self.parameterAsInt(parameters, "VIEWS", context),
            gsd=self.parameterAsDouble(parameters, "GSD", context), progress=progress,
            is_canceled=feedback.isCanceled), feedback, self.tr("Canceled: no scene was written"))
        if info is None:
            return {}
        for v in info["view"]:
            fit = v["rpc_fit_px"]
            feedback.pushInfo(self.tr("{}: pitch {:+.1f}°, roll {:+.1f}°, RPC fit RMS {:.1e} px, max {:.1e} px")
                              .format(v["file"], v["pitch_deg"], v["roll_deg"], fit["rms"], fit["max"]))
        dsm = f"{folder}/dsm.tif"
        if context.project() is not None:
            context.addLayerToLoadOnCompletion(
                dsm, QgsProcessingContext.LayerDetails(self.tr("Synthetic DSM"), context.project(), "DSM"))
        return {"OUTPUT_FOLDER": folder, "DSM": dsm,
                "VIEW_LAYERS": [f"{folder}/{v['file']}" for v in info["view"]]}
