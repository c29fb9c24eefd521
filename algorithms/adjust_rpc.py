"""tcsatmvs:adjustrpc — orient views to each other (and to control points): adjusted RPCs as VRTs."""
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingOutputFile,
    QgsProcessingOutputMultipleLayers,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterRasterLayer,
)

from .base import BaseAlgorithm
from .view_parameters import (
    ADJUST_RENAMED,
    ENGINE_ANCHORS,
    ENGINE_CORRECTIONS,
    add_band_parameter,
    add_correction_parameters,
    add_extent_parameter,
    add_initial_dem_parameters,
    add_inputs_parameter,
    add_vertical_datum_parameter,
    read_extent_parameter,
    read_initial_dem,
    read_inputs_parameter,
    read_vertical_datum,
)

#: the fields a control point layer must have
GCP_FIELDS = ("height", "image", "col", "row")


class AdjustRpcAlgorithm(BaseAlgorithm):
    NAME = "adjustrpc"
    LABEL = "Adjust RPCs (tie points, bias compensation)"
    RENAMED = ADJUST_RENAMED
    HELP = (
        "Orients two or more views with RPCs to each other: tie points are matched between every "
        "pair of views by correlation guided by the RPCs, and a block adjustment corrects each view's "
        "RPC in image space — a shift or an affine (Grodecki & Dial 2003) — with the reference view "
        "held fixed (or, with ANCHOR, every view corrected as little as possible in total). With ground "
        "control points the orientation is absolute and every view is corrected. <b>Output "
        "folder</b>: one VRT per view over the untouched image, carrying the adjusted RPC (open it "
        "as the image), and adjustment.json with each view's parameters and its tie-point residuals "
        "before and after."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        add_inputs_parameter(self)
        add_extent_parameter(self, self.tr("The tie points are sought there; the corrections go into each whole "
                                           "view's RPC. "))
        self.add(QgsProcessingParameterRasterLayer(
            "REFERENCE_VIEW", self.tr("Reference view"), optional=True), self.tr(
            "The view held fixed when there are no control points; default the most nadir one."))
        add_band_parameter(self)
        add_correction_parameters(self)
        self.add(QgsProcessingParameterFeatureSource(
            "GCPS", self.tr("Ground control points"), [QgsProcessing.TypeVectorPoint],
            optional=True), self.tr(
            "Points whose geometry is the ground point (any CRS), with the fields height (m, in the vertical "
            "datum), image (the view's file name), col and row (pixels, RPC convention)."))
        add_vertical_datum_parameter(self, self.tr("The control points' heights."))
        add_initial_dem_parameters(self)
        self.add(QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", self.tr("Output folder")), self.tr(
            "A new or empty folder for one VRT per view and adjustment.json."))
        self.addOutput(QgsProcessingOutputMultipleLayers("VIEWS", self.tr("Adjusted views")))
        self.addOutput(QgsProcessingOutputFile("REPORT", self.tr("Adjustment report (JSON)")))

    def _control_points(self, parameters, context, feedback):
        """The control points of GCPS as the engine's records (lon, lat in EPSG:4326)."""
        if not parameters.get("GCPS"):
            return []
        source = self.parameterAsSource(parameters, "GCPS", context)
        if source is None:
            raise QgsProcessingException(self.invalidSourceError(parameters, "GCPS"))
        names = [f.name() for f in source.fields()]
        missing = [f for f in GCP_FIELDS if f not in names]
        if missing:
            raise QgsProcessingException(self.tr("Ground control points: the layer has no field {}").format(
                ", ".join(missing)))
        wgs84 = QgsCoordinateReferenceSystem("EPSG:4326")
        transform = QgsCoordinateTransform(source.sourceCrs(), wgs84, context.transformContext())
        out = []
        for f in source.getFeatures():
            label = self.tr("Ground control point {}").format(f.id())
            geom = f.geometry()
            if geom is None or geom.isEmpty():
                raise QgsProcessingException(self.tr("{}: no geometry").format(label))
            pt = transform.transform(geom.asPoint() if not geom.isMultipart() else geom.asMultiPoint()[0])
            try:
                out.append({"lon": pt.x(), "lat": pt.y(), "height": float(f["height"]), "image": str(f["image"]),
                            "col": float(f["col"]), "row": float(f["row"]), "name": label})
            except (TypeError, ValueError):
                raise QgsProcessingException(self.tr("{}: height, col and row must be numbers").format(label)) \
                    from None
        feedback.pushInfo(self.tr("{} ground control points").format(len(out)))
        return out

    def process(self, parameters, context, feedback):
        from ..engine.orientation.files import adjust_rpc_files

        paths = read_inputs_parameter(self, parameters, context)
        ref = self.parameterAsRasterLayer(parameters, "REFERENCE_VIEW", context)
        gcps = self._control_points(parameters, context, feedback)
        folder = self.parameterAsString(parameters, "OUTPUT_FOLDER", context)
        report = self.run_engine(lambda: adjust_rpc_files(
            paths, folder, ENGINE_CORRECTIONS[self.parameterAsEnum(parameters, "CORRECTION", context)],
            ref.source().split("|")[0] if ref else None, gcps, progress=self.reporter(feedback),
            anchor=ENGINE_ANCHORS[self.parameterAsEnum(parameters, "ANCHOR", context)],
            is_canceled=feedback.isCanceled, band=self.parameterAsInt(parameters, "BAND", context),
            extent=read_extent_parameter(self, parameters, context, feedback),
            dem=read_initial_dem(self, parameters, context),
            heights_datum=read_vertical_datum(self, parameters, context)),
            feedback, self.tr("Canceled: nothing was written"))
        if report is None:
            return {}
        for v in report["views"]:
            feedback.pushInfo(self.tr("{}: tie residual RMS {:.3f} px → {:.3f} px ({} observations)").format(
                v["file"], v["rms_before_px"], v["rms_after_px"], v["tie_points"]))
        return {"OUTPUT_FOLDER": folder, "VIEWS": [f"{folder}/{v['vrt']}" for v in report["views"]],
                "REPORT": f"{folder}/adjustment.json"}
