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

from .base import BaseAlgorithm
from .styles import DifferenceStyle, style_on_load

GRIDS = ("DSM grid (resample the reference)", "Reference grid (resample the DSM)")
VERTICAL = ("ellipsoid", "egm96", "egm2008")
VERTICAL_LABELS = ("Ellipsoidal heights", "EGM96 geoid heights", "EGM2008 geoid heights")
RESAMPLING = ("bilinear", "average", "max", "med")
RESAMPLING_LABELS = ("Bilinear", "Average", "Maximum (matches a max-aggregated DSM)", "Median")
FIGURES = ("mae", "rmse", "within_2_5m", "within_7_5m", "completeness", "bias", "nmad", "le90")
FIGURE_LABELS = ("MAE (m)", "RMSE (m)", "Share within 2.5 m (0-1)", "Share within 7.5 m (0-1)",
                 "Completeness (0-1)", "Bias (m)", "NMAD (m)", "LE90 (m)")


class DsmAccuracyAlgorithm(BaseAlgorithm):
    NAME = "dsmaccuracy"
    LABEL = "DSM accuracy report"
    GROUP = "Accuracy"
    GROUP_ID = "accuracy"
    ANCHOR = "dsm-accuracy"
    HELP = (
        "Compares a DSM with a reference (LiDAR, a national DEM, another pipeline's DSM) on cells "
        "valid in both; differences are DSM minus reference, in metres.<br><br>"
        "<b>Figures</b>: MAE, RMSE, share within 2.5 m and 7.5 m, completeness (valid DSM cells "
        "over valid reference cells) after Zhao et al. 2024, Eq. 12-15; mean (bias), median, "
        "standard deviation, NMAD (1.4826 · median |d − median d|), LE90, max |d|, shares &lt; 2 m, "
        "2-5 m, > 5 m; per class (optional class raster, integers > 0) and per slope bin of the "
        "reference.<br>"
        "<b>Co-registration</b> (default on): the horizontal and vertical shift by Nuth & Kääb "
        "(2011), iterated to convergence, is reported in metres (the translation that moves the "
        "DSM onto the reference) and applied before the co-registered figures; raw figures are "
        "always reported too.<br>"
        "<b>Evaluation grid</b>: the DSM's (the reference is resampled bilinearly, nodata-aware, or "
        "by average, maximum or median when it is much finer) or the reference's.<br>"
        "<b>Region</b> (optional raster): only cells whose value is at least REGION_MIN are evaluated "
        "(an area of interest; a synthetic scene's coverage.tif with 3 = the tri-view overlap).<br>"
        "<b>Vertical datum</b>: ellipsoidal unless flagged as EGM96 / EGM2008 (PROJ's geoid grids; "
        "a clear error when missing).<br>"
        "<b>Outputs</b>: a self-contained HTML report (difference map, histogram, hillshades, error "
        "against slope, provenance), a JSON file with every figure (shares as fractions 0-1), an "
        "optional difference raster, and the main figures as algorithm outputs."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.addParameter(QgsProcessingParameterRasterLayer("DSM", self.tr("DSM to evaluate")))
        self.addParameter(QgsProcessingParameterRasterLayer("REFERENCE", self.tr("Reference DSM")))
        self.addParameter(QgsProcessingParameterRasterLayer(
            "CLASSES", self.tr("Class raster (optional)"), optional=True))
        self.addParameter(QgsProcessingParameterRasterLayer(
            "REGION", self.tr("Region raster (optional: evaluate where value ≥ REGION_MIN)"),
            optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            "REGION_MIN", self.tr("Region minimum value"), QgsProcessingParameterNumber.Double, 1.0))
        self.addParameter(QgsProcessingParameterBoolean(
            "COREGISTER", self.tr("Co-register (Nuth & Kääb)"), defaultValue=True))
        self.addParameter(QgsProcessingParameterEnum(
            "EVALUATION_GRID", self.tr("Evaluation grid"), [self.tr(g) for g in GRIDS], defaultValue=0))
        self.addParameter(QgsProcessingParameterEnum(
            "REFERENCE_RESAMPLING", self.tr("Reference resampling onto the DSM grid"),
            [self.tr(r) for r in RESAMPLING_LABELS], defaultValue=0))
        self.addParameter(QgsProcessingParameterEnum(
            "DSM_VERTICAL", self.tr("DSM heights"), [self.tr(v) for v in VERTICAL_LABELS], defaultValue=0))
        self.addParameter(QgsProcessingParameterEnum(
            "REFERENCE_VERTICAL", self.tr("Reference heights"), [self.tr(v) for v in VERTICAL_LABELS],
            defaultValue=0))
        self.addParameter(QgsProcessingParameterFileDestination(
            "OUTPUT_HTML", self.tr("HTML report"), self.tr("HTML files (*.html)")))
        self.addParameter(QgsProcessingParameterFileDestination(
            "OUTPUT_JSON", self.tr("JSON figures"), self.tr("JSON files (*.json)")))
        self.addParameter(QgsProcessingParameterRasterDestination(
            "OUTPUT_DIFFERENCE", self.tr("Difference raster (DSM − reference)"), optional=True,
            createByDefault=False))
        for key, label in zip(FIGURES, FIGURE_LABELS):
            self.addOutput(QgsProcessingOutputNumber(key.upper(), self.tr(label)))
            self.addOutput(QgsProcessingOutputNumber(
                f"COREGISTERED_{key.upper()}", self.tr("{}, co-registered").format(self.tr(label))))
        for key in ("DX", "DY", "DZ"):
            self.addOutput(QgsProcessingOutputNumber(f"SHIFT_{key}", self.tr("Shift {} (m)").format(key.lower())))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        from ..engine.accuracy import evaluate_dsm, write_report

        def source(name):
            layer = self.parameterAsRasterLayer(parameters, name, context)
            return None if layer is None else layer.source().split("|")[0]

        dsm, ref = source("DSM"), source("REFERENCE")
        if dsm is None or ref is None:
            raise QgsProcessingException(self.tr("Both a DSM and a reference raster are needed"))
        html_path = self.parameterAsFileOutput(parameters, "OUTPUT_HTML", context)
        json_path = self.parameterAsFileOutput(parameters, "OUTPUT_JSON", context)
        diff_path = None
        if parameters.get("OUTPUT_DIFFERENCE"):
            diff_path = self.parameterAsOutputLayer(parameters, "OUTPUT_DIFFERENCE", context)

        progress = self.reporter(feedback, 90.0)

        ev = self.run_engine(lambda: evaluate_dsm(
            dsm, ref, classes=source("CLASSES"),
            coregister=self.parameterAsBool(parameters, "COREGISTER", context),
            grid=("dsm", "reference")[self.parameterAsEnum(parameters, "EVALUATION_GRID", context)],
            dsm_vertical=VERTICAL[self.parameterAsEnum(parameters, "DSM_VERTICAL", context)],
            reference_vertical=VERTICAL[self.parameterAsEnum(parameters, "REFERENCE_VERTICAL", context)],
            reference_resampling=RESAMPLING[self.parameterAsEnum(parameters, "REFERENCE_RESAMPLING", context)],
            region=source("REGION"), region_min=self.parameterAsDouble(parameters, "REGION_MIN", context),
            progress=progress))
        if feedback.isCanceled():
            return {}
        self.run_engine(lambda: write_report(ev, html_path, json_path, diff_path))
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
