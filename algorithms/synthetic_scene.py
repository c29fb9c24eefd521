"""tcsatmvs:syntheticscene — a multi-view satellite scene with exact ground truth."""
from qgis.core import (
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingOutputMultipleLayers,
    QgsProcessingOutputRasterLayer,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterNumber,
)

from .base import BaseAlgorithm

TERRAINS = ("hills", "mountains", "urban", "mixed")
REALISMS = ("Ideal (exact RPCs, one sun, Lambertian, Gaussian blur)",
            "Real (pointing errors, reflectance, detector, jitter, JPEG 2000)")
ENGINE_REALISMS = ("ideal", "real")


class SyntheticSceneAlgorithm(BaseAlgorithm):
    NAME = "syntheticscene"
    LABEL = "Synthetic multi-view scene"
    GROUP = "Data"
    GROUP_ID = "data"
    HELP = (
        "Generates a multi-view satellite scene with exact ground truth, to try the plugin without "
        "imagery and to train the network: terrain, water, roads, buildings and trees on a UTM grid, "
        "seen by pushbroom views from a 500 km orbit (forward +22°, nadir, backward −22° as ZY-3, then "
        "cross-track views), ray-cast with true occlusion, sun shading, shadows, blur and noise. "
        "<b>Realism</b> Real adds what makes real views hard: RPCs that point off their camera, "
        "view-dependent reflectance, a detector's MTF, stripes, jitter, saturation, JPEG 2000. "
        "<b>Output folder</b> (new or empty): view_i.tif, "
        "the height each pixel sees (height_i.tif), masks, visibility, dsm.tif, classes.tif, "
        "coverage.tif, scene.json and preview.png. The same seed gives byte-identical files."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterNumber(
            "SEED", self.tr("Seed"), QgsProcessingParameterNumber.Integer, 1, minValue=0), self.tr(
            "The same seed and parameters give byte-identical files."))
        self.add(QgsProcessingParameterNumber(
            "WIDTH", self.tr("Width (pixels)"), QgsProcessingParameterNumber.Integer, 1024,
            minValue=64, maxValue=20000), self.tr("Width of every view in pixels."))
        self.add(QgsProcessingParameterNumber(
            "HEIGHT", self.tr("Height (pixels)"), QgsProcessingParameterNumber.Integer, 1024,
            minValue=64, maxValue=20000), self.tr("Height of every view in pixels."))
        self.add(QgsProcessingParameterEnum(
            "TERRAIN", self.tr("Terrain"), [self.tr(t) for t in TERRAINS], defaultValue=3), self.tr(
            "Hills, mountains, urban blocks, or a mix of fields, villages, a town and woods."))
        self.add(QgsProcessingParameterNumber(
            "VIEWS", self.tr("Views"), QgsProcessingParameterNumber.Integer, 3, minValue=2, maxValue=12), self.tr(
            "Forward, nadir and backward along track (two views: forward and backward), then cross-track views."))
        self.add(QgsProcessingParameterNumber(
            "GSD", self.tr("Ground sampling distance at nadir (m)"), QgsProcessingParameterNumber.Double,
            2.1, minValue=0.1, maxValue=50.0), self.tr(
            "Metres per pixel of the nadir view: 2.1 as ZY-3, 0.5 as Pléiades."))
        self.add(QgsProcessingParameterEnum(
            "REALISM", self.tr("Realism"), [self.tr(r) for r in REALISMS], defaultValue=1), self.tr(
            "Ideal: every RPC is its camera's, one instant, a Lambertian world, a Gaussian PSF, 16-bit. Real: "
            "each RPC off its true camera by about a pixel (scene.json keeps the truth), Minnaert and "
            "specular reflectance, the detector's footprint and optics before sampling (aliasing), MTF "
            "restoration, column stripes, attitude jitter, 12-bit saturation, JPEG 2000 at 2.5 bits a pixel."))
        self.add(QgsProcessingParameterBoolean(
            "MULTI_DATE", self.tr("Views from different dates"), defaultValue=False), self.tr(
            "With Real: every view on another date, weeks to months apart: the sun moves (shadows too), "
            "vegetation, fields and water change brightness. Off: a same-pass set, seconds apart."),
            advanced=True)
        self.add(QgsProcessingParameterFolderDestination(
            "OUTPUT_FOLDER", self.tr("Output folder")), self.tr("A new or empty folder for the scene's files."))
        self.addOutput(QgsProcessingOutputRasterLayer("DSM", self.tr("Ground-truth DSM")))
        self.addOutput(QgsProcessingOutputMultipleLayers("VIEW_LAYERS", self.tr("Views")))

    def process(self, parameters, context, feedback):
        from ..engine.synthetic import make_scene

        folder = self.parameterAsString(parameters, "OUTPUT_FOLDER", context)
        terrain = TERRAINS[self.parameterAsEnum(parameters, "TERRAIN", context)]
        size = (self.parameterAsInt(parameters, "WIDTH", context),
                self.parameterAsInt(parameters, "HEIGHT", context))

        progress = self.reporter(feedback)
        realism = ENGINE_REALISMS[self.parameterAsEnum(parameters, "REALISM", context)]
        if self.parameterAsBool(parameters, "MULTI_DATE", context):
            if realism == "ideal":
                raise QgsProcessingException(self.tr("Views from different dates need the Real realism"))
            realism = {"multi_date": True}

        info = self.run_engine(lambda: make_scene(
            folder, seed=self.parameterAsInt(parameters, "SEED", context), size=size,
            terrain=terrain, views=self.parameterAsInt(parameters, "VIEWS", context),
            gsd=self.parameterAsDouble(parameters, "GSD", context), realism=realism, progress=progress,
            is_canceled=feedback.isCanceled), feedback, self.tr("Canceled: no scene was written"))
        if info is None:
            return {}
        for v in info["view"]:
            fit = v["rpc_fit_px"]
            feedback.pushInfo(self.tr("{}: pitch {:+.1f}°, roll {:+.1f}°, RPC fit RMS {:.1e} px, max {:.1e} px")
                              .format(v["file"], v["pitch_deg"], v["roll_deg"], fit["rms"], fit["max"]))
            if "pointing_error_px" in v:
                e = v["pointing_error_px"]
                feedback.pushInfo(self.tr("{}: its RPC points ({:+.2f}, {:+.2f}) px off its camera").format(
                    v["file"], e["a0"], e["b0"]))
        dsm = f"{folder}/dsm.tif"
        if context.project() is not None:
            context.addLayerToLoadOnCompletion(
                dsm, QgsProcessingContext.LayerDetails(self.tr("Synthetic DSM"), context.project(), "DSM"))
        return {"OUTPUT_FOLDER": folder, "DSM": dsm,
                "VIEW_LAYERS": [f"{folder}/{v['file']}" for v in info["view"]]}
