"""tcsatmvs:orthorectify — an image with RPC onto the map, over a DSM, hidden cells nodata."""
from qgis.core import (
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
)

from ..engine.ortho.orthorectify import RESAMPLINGS, OrthoSettings
from .base import BaseAlgorithm
from .view_parameters import (
    add_extent_parameter,
    add_vertical_datum_parameter,
    optional_number,
    read_extent_parameter,
    read_vertical_datum,
)

RESAMPLING_LABELS = ("Bilinear", "Cubic (spline)", "Nearest neighbour")


class OrthorectifyAlgorithm(BaseAlgorithm):
    NAME = "orthorectify"
    LABEL = "Orthorectify image"
    GROUP = "Orthoimages and measuring"
    GROUP_ID = "ortho"
    HELP = (
        "Puts an image with an RPC camera model on the map: every cell of the output grid takes the "
        "DSM's height there, goes through the RPC into the image and is resampled (bilinear, cubic or "
        "nearest). All bands, their data type and nodata are kept. <b>True orthoimage</b> (default): "
        "cells the surface hides from the view, found along each cell's line of sight, are nodata, "
        "where a plain RPC warp shows the ghost of the building or tree that hides them. Without a "
        "DSM a constant height is used (default the RPC's HEIGHT_OFF). Defaults: the view's GSD, the "
        "DSM's CRS or the scene's UTM zone. Tiled, memory-bounded."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterRasterLayer("INPUT", self.tr("Image with RPC")), self.tr(
            "A raster whose RPC GDAL reads (GeoTIFF RPC tag, .RPB or _RPC.TXT beside it, NITF RPC00B); every "
            "band is orthorectified."))
        self.add(QgsProcessingParameterRasterLayer("DSM", self.tr("DSM"), optional=True), self.tr(
            "Heights in metres in a projected or geographic CRS, e.g. the output of Reconstruct DSM: above the "
            "WGS84 ellipsoid, or above the EGM96 or EGM2008 geoid where its CRS says so (converted). Empty: the "
            "constant height below."))
        add_extent_parameter(self, text=self.tr("The orthoimage covers this extent, within the image's footprint "
                                                "(and the DSM). "))
        self.add(QgsProcessingParameterNumber(
            "HEIGHT", self.tr("Constant height without a DSM (m); default HEIGHT_OFF"),
            QgsProcessingParameterNumber.Double, optional=True), self.tr(
            "Metres in the vertical datum, used only without a DSM; empty: the RPC's HEIGHT_OFF."))
        add_vertical_datum_parameter(self, self.tr("The constant height's (a geoid height is converted at the "
                                                   "image's centre)."))
        self.add(QgsProcessingParameterNumber(
            "RESOLUTION", self.tr("Cell size (m); default the view's GSD"), QgsProcessingParameterNumber.Double,
            optional=True, minValue=0.0), self.tr("Output cell size in metres; empty: the view's ground sampling "
                                                  "distance at the scene's height, to the centimetre."))
        self.add(QgsProcessingParameterCrs("CRS", self.tr("Output CRS; default the DSM's, else UTM"), optional=True),
                 self.tr("A projected CRS (metres); empty: the DSM's CRS if projected, else the UTM zone of the "
                         "image centre."))
        self.add(QgsProcessingParameterEnum(
            "RESAMPLING", self.tr("Resampling"), [self.tr(r) for r in RESAMPLING_LABELS],
            defaultValue=RESAMPLINGS.index(OrthoSettings().resampling)), self.tr(
            "Bilinear (default), cubic spline, or nearest neighbour (keeps the image's values, for classes)."))
        self.add(QgsProcessingParameterBoolean(
            "TRUE_ORTHO", self.tr("True orthoimage: hidden cells nodata"),
            defaultValue=OrthoSettings().true_ortho), self.tr(
            "With a DSM: cells the surface hides from the view (a visibility test along the line of sight) "
            "become nodata instead of a ghost image. Off: a plain RPC warp."))
        self.add(QgsProcessingParameterNumber(
            "MAX_MEMORY_GB", self.tr("Memory for a tile (GB)"), QgsProcessingParameterNumber.Double,
            OrthoSettings().max_memory_gb,
            minValue=0.01), self.tr("The output is computed tile by tile within this memory."), advanced=True)
        self.add_rpc_file()
        self.add(QgsProcessingParameterRasterDestination("OUTPUT", self.tr("Orthoimage")), self.tr(
            "A tiled GeoTIFF with overviews, every band of the input, its data type and nodata (0 for "
            "integer images without one)."))

    def process(self, parameters, context, feedback):
        from ..engine.ortho import orthorectify

        layer = self.parameterAsRasterLayer(parameters, "INPUT", context)
        rpc = self.load_rpc(layer, self.parameterAsFile(parameters, "RPC_FILE", context))
        dsm = self.parameterAsRasterLayer(parameters, "DSM", context)
        crs = self.parameterAsCrs(parameters, "CRS", context)
        out = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        summary = self.run_engine(lambda: orthorectify(
            layer.source().split("|")[0], out, dsm.source().split("|")[0] if dsm else None, OrthoSettings(
                height=optional_number(self, parameters, "HEIGHT", context),
                resolution=optional_number(self, parameters, "RESOLUTION", context),
                crs=crs.toWkt() if crs.isValid() else None,
                resampling=RESAMPLINGS[self.parameterAsEnum(parameters, "RESAMPLING", context)],
                true_ortho=self.parameterAsBool(parameters, "TRUE_ORTHO", context),
                max_memory_gb=self.parameterAsDouble(parameters, "MAX_MEMORY_GB", context),
                extent=read_extent_parameter(self, parameters, context, feedback),
                height_datum=read_vertical_datum(self, parameters, context)),
            rpc, self.engine_progress(feedback)), feedback, self.tr("Canceled: no orthoimage was written"))
        if summary is None:
            return {}
        feedback.pushInfo(self.tr("{} x {} cells at {:.2f} m in {}: {:.1f}% with a value, {:.1f}% hidden").format(
            *summary.size, summary.resolution_m, summary.crs, 100 * summary.valid_cells,
            100 * summary.hidden_cells))
        return {"OUTPUT": out}
