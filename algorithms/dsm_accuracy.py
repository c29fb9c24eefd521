"""tcsatmvs:dsmaccuracy — a DSM against a reference: metrics, co-registration, report."""
from qgis.core import (
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
)

from ..engine.accuracy.evaluate import RESAMPLING, VERTICAL, EvaluationSettings
from .base import BaseAlgorithm
from .styles import DifferenceStyle, style_on_load

#: the labels of the evaluation grids ("dsm", "reference"), of the engine's VERTICAL and RESAMPLING, in their order
GRIDS = ("DSM grid (resample the reference)", "Reference grid (resample the DSM)")
ENGINE_GRIDS = ("dsm", "reference")
VERTICAL_LABELS = ("Ellipsoidal heights", "EGM96 geoid heights", "EGM2008 geoid heights",
                   "As its CRS says (ellipsoidal without a vertical CRS)")
RESAMPLING_LABELS = ("Bilinear", "Average", "Maximum (matches a max-aggregated DSM)", "Median")
DEFAULTS = EvaluationSettings()
FIGURES = ("mae", "rmse", "within_2_5m", "within_7_5m", "completeness", "bias", "nmad", "le90")
FIGURE_LABELS = ("MAE (m)", "RMSE (m)", "Share within 2.5 m (0-1)", "Share within 7.5 m (0-1)",
                 "Completeness (0-1)", "Bias (m)", "NMAD (m)", "LE90 (m)")


class DsmAccuracyAlgorithm(BaseAlgorithm):
    NAME = "dsmaccuracy"
    #: the 0.11 name of the reference DSM (BaseAlgorithm.RENAMED)
    RENAMED = {"REFERENCE": ("REFERENCE_DSM", None)}
    LABEL = "DSM accuracy report"
    GROUP = "Accuracy"
    GROUP_ID = "accuracy"
    HELP = (
        "Compares a DSM with a reference surface (LiDAR, a national DEM, another pipeline's DSM) on "
        "the cells valid in both; differences are DSM minus reference, in metres. Figures: MAE, RMSE, "
        "shares within 2.5 and 7.5 m, completeness (as Zhao et al. 2024), bias, median, NMAD, LE90, "
        "per class and per slope. By default the DSM is first co-registered to the reference (Nuth "
        "& Kääb 2011); the shift is reported and the raw figures are kept. <b>Outputs</b>: an HTML "
        "report with plots, a JSON file, an optional difference raster, and the main figures as "
        "outputs for models. Heights are ellipsoidal unless flagged EGM96 or EGM2008."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterRasterLayer("DSM", self.tr("DSM to evaluate")), self.tr(
            "The DSM to judge, in any CRS and cell size."))
        self.add(QgsProcessingParameterRasterLayer("REFERENCE_DSM", self.tr("Reference DSM")), self.tr(
            "The surface taken as true, in any CRS and cell size."))
        self.add(QgsProcessingParameterRasterLayer(
            "CLASSES", self.tr("Class raster"), optional=True), self.tr(
            "Integer classes (> 0) reported separately: a land-cover raster, or a synthetic scene's classes.tif."))
        self.add(QgsProcessingParameterRasterLayer(
            "REGION", self.tr("Region raster (evaluate where value ≥ REGION_MIN)"),
            optional=True), self.tr(
            "Evaluate only where this raster is at least the region minimum: an area of interest, or a "
            "synthetic scene's coverage.tif (3 = seen by all three views)."))
        self.add(QgsProcessingParameterNumber(
            "REGION_MIN", self.tr("Region minimum value"), QgsProcessingParameterNumber.Double,
            DEFAULTS.region_min), self.tr(
            "Cells of the region raster below this value are left out."), advanced=True)
        self.add(QgsProcessingParameterBoolean(
            "COREGISTER", self.tr("Co-register (Nuth & Kääb)"), defaultValue=DEFAULTS.coregister), self.tr(
            "Shift the DSM onto the reference (Nuth & Kääb 2011) before the co-registered figures; the raw "
            "figures are always reported."))
        self.add(QgsProcessingParameterEnum(
            "EVALUATION_GRID", self.tr("Evaluation grid"), [self.tr(g) for g in GRIDS],
            defaultValue=ENGINE_GRIDS.index(DEFAULTS.grid)), self.tr(
            "Resample the reference onto the DSM's grid (the default) or the DSM onto the reference's."),
            advanced=True)
        self.add(QgsProcessingParameterEnum(
            "REFERENCE_RESAMPLING", self.tr("Reference resampling onto the DSM grid"),
            [self.tr(r) for r in RESAMPLING_LABELS], defaultValue=RESAMPLING.index(DEFAULTS.reference_resampling)),
            self.tr(
            "Bilinear for a reference of a similar cell size; average, maximum or median for a much finer "
            "one (maximum matches a DSM rasterized with the maximum per cell)."), advanced=True)
        vertical_help = self.tr(
            "Ellipsoidal heights, or geoid heights (EGM96, EGM2008) converted with PROJ's geoid grid; by default "
            "what the raster's CRS says (a DSM of this plugin says which), ellipsoidal where it says nothing.")
        self.add(QgsProcessingParameterEnum(
            "DSM_VERTICAL", self.tr("DSM heights"), [self.tr(v) for v in VERTICAL_LABELS],
            defaultValue=VERTICAL.index(DEFAULTS.dsm_vertical)), vertical_help, advanced=True)
        self.add(QgsProcessingParameterEnum(
            "REFERENCE_VERTICAL", self.tr("Reference heights"), [self.tr(v) for v in VERTICAL_LABELS],
            defaultValue=VERTICAL.index(DEFAULTS.reference_vertical)), vertical_help, advanced=True)
        self.add(QgsProcessingParameterNumber(
            "MAX_MEMORY_GB", self.tr("Maximum memory (GB)"), QgsProcessingParameterNumber.Double,
            DEFAULTS.max_memory_gb, minValue=0.01), self.tr(
            "The DSM and the reference are compared in strips of rows within this memory, whatever their size "
            "(a full scene's 16,000² cells included); the figures are those of the whole grids."), advanced=True)
        self.add(QgsProcessingParameterFileDestination(
            "OUTPUT_HTML", self.tr("HTML report"), self.tr("HTML files (*.html)")), self.tr(
            "A self-contained page: the figures raw and co-registered, per class and slope, a difference "
            "map, a histogram, hillshades and the error against slope."))
        self.add(QgsProcessingParameterFileDestination(
            "OUTPUT_JSON", self.tr("JSON figures"), self.tr("JSON files (*.json)")), self.tr(
            "Every figure under stable keys (shares as fractions 0–1; null where nothing was compared)."))
        self.add(QgsProcessingParameterRasterDestination(
            "OUTPUT_DIFFERENCE", self.tr("Difference raster (DSM − reference)"), optional=True,
            createByDefault=False), self.tr("DSM minus reference on the evaluation grid (float32, nodata −9999)."))
        for key, label in zip(FIGURES, FIGURE_LABELS):
            self.addOutput(QgsProcessingOutputNumber(key.upper(), self.tr(label)))
            self.addOutput(QgsProcessingOutputNumber(
                f"COREGISTERED_{key.upper()}", self.tr("{}, co-registered").format(self.tr(label))))
        for key in ("DX", "DY", "DZ"):
            self.addOutput(QgsProcessingOutputNumber(f"SHIFT_{key}", self.tr("Shift {} (m)").format(key.lower())))

    def process(self, parameters, context, feedback):
        from ..engine.accuracy import evaluate_dsm, write_report
        from ..engine.pipeline.preflight import preflight
        from ..engine.progress import Progress

        def source(name):
            layer = self.parameterAsRasterLayer(parameters, name, context)
            return None if layer is None else layer.source().split("|")[0]

        dsm, ref = source("DSM"), source("REFERENCE_DSM")
        if dsm is None or ref is None:
            raise QgsProcessingException(self.tr("Both a DSM and a reference raster are needed"))
        html_path = self.parameterAsFileOutput(parameters, "OUTPUT_HTML", context)
        json_path = self.parameterAsFileOutput(parameters, "OUTPUT_JSON", context)
        diff_path = None
        if parameters.get("OUTPUT_DIFFERENCE"):
            diff_path = self.parameterAsOutputLayer(parameters, "OUTPUT_DIFFERENCE", context)

        progress = self.reporter(feedback, 90.0)
        self.run_engine(lambda: preflight([("HTML report", html_path), ("JSON figures", json_path),
                                           ("difference raster", diff_path)], torch=False))

        settings = EvaluationSettings(
            classes=source("CLASSES"), coregister=self.parameterAsBool(parameters, "COREGISTER", context),
            grid=ENGINE_GRIDS[self.parameterAsEnum(parameters, "EVALUATION_GRID", context)],
            dsm_vertical=VERTICAL[self.parameterAsEnum(parameters, "DSM_VERTICAL", context)],
            reference_vertical=VERTICAL[self.parameterAsEnum(parameters, "REFERENCE_VERTICAL", context)],
            reference_resampling=RESAMPLING[self.parameterAsEnum(parameters, "REFERENCE_RESAMPLING", context)],
            region=source("REGION"), region_min=self.parameterAsDouble(parameters, "REGION_MIN", context),
            max_memory_gb=self.parameterAsDouble(parameters, "MAX_MEMORY_GB", context))
        ev = self.run_engine(lambda: evaluate_dsm(dsm, ref, settings, Progress(progress, feedback.isCanceled)),
                             feedback, self.tr("Canceled: no report was written"))
        if ev is None:
            return {}
        if self.run_engine(lambda: write_report(ev, html_path, json_path, diff_path, feedback.isCanceled) or True,
                           feedback, self.tr("Canceled: no report was written")) is None:
            return {}
        s = ev.summary
        feedback.pushInfo(self.tr("MAE {:.3f} m, RMSE {:.3f} m, completeness {:.1f}%").format(
            s["mae"], s["rmse"], 100 * s["completeness"]))
        out = {"OUTPUT_HTML": html_path, "OUTPUT_JSON": json_path}
        if diff_path:
            out["OUTPUT_DIFFERENCE"] = diff_path
            style_on_load(context, diff_path, DifferenceStyle)
        for key in FIGURES:
            out[key.upper()] = s[key]
            if "coregistered" in s:
                out[f"COREGISTERED_{key.upper()}"] = s["coregistered"][key]
        if "shift" in s:
            for key in ("dx", "dy", "dz"):
                out[f"SHIFT_{key.upper()}"] = s["shift"][key]
        feedback.setProgress(100)
        return out
