"""tcsatmvs:rpcfootprint — the ground outline of an RPC image at a height."""
import os

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPointXY,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QVariant

from .base import BaseAlgorithm
from .styles import OutlineStyle, style_on_load


class RpcFootprintAlgorithm(BaseAlgorithm):
    NAME = "rpcfootprint"
    LABEL = "RPC footprint"
    HELP = (
        "The outline of an image on the ground: its outer pixel corners localized through the "
        "image's RPC camera model at one height above the WGS84 ellipsoid (default the RPC's "
        "HEIGHT_OFF; a warning says when the height lies outside the RPC's validity range). "
        "<b>Input</b>: a raster with an RPC, or another RPC file that overrides it. <b>Output</b>: "
        "one polygon in EPSG:4326 with the file name, the height and the viewing angles at the "
        "image centre (zenith 0° = nadir; azimuth towards the satellite, clockwise from north)."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterRasterLayer("INPUT", self.tr("Input image with RPC")), self.tr(
            "A raster whose RPC GDAL reads (GeoTIFF RPC tag, .RPB or _RPC.TXT beside it, NITF RPC00B), "
            "or an image with a WHU-TLC .rpc of the same name beside it."))
        self.add_rpc_file()
        self.add(QgsProcessingParameterNumber(
            "HEIGHT", self.tr("Height above the ellipsoid (m); default HEIGHT_OFF"),
            QgsProcessingParameterNumber.Double, optional=True), self.tr(
            "Metres above the WGS84 ellipsoid; empty: the RPC's HEIGHT_OFF."))
        self.add(QgsProcessingParameterFeatureSink(
            "OUTPUT", self.tr("Footprint"), QgsProcessing.TypeVectorPolygon), self.tr(
            "One polygon in EPSG:4326 with the fields file, height, zenith and azimuth (degrees)."))

    def process(self, parameters, context, feedback):
        layer = self.parameterAsRasterLayer(parameters, "INPUT", context)
        rpc_file = self.parameterAsFile(parameters, "RPC_FILE", context)
        rpc = self.load_rpc(layer, rpc_file)
        if parameters.get("HEIGHT") is None or parameters.get("HEIGHT") == "":
            height = rpc.height_off
        else:
            height = self.parameterAsDouble(parameters, "HEIGHT", context)
        lo, hi = rpc.height_range
        if not lo <= height <= hi:
            feedback.pushWarning(self.tr(
                "Height {:.1f} m lies outside the RPC's validity range [{:.1f}, {:.1f}] m"
            ).format(height, lo, hi))
        feedback.setProgress(10)
        ring = rpc.footprint(height)
        if not (ring == ring).all():
            raise QgsProcessingException(self.tr(
                "Layer '{}': the RPC could not be inverted along the image border at {:.1f} m"
            ).format(layer.name(), height))
        c0, c1, r0, r1 = rpc.image_domain()
        lon, lat = rpc.localize((c0 + c1) / 2, (r0 + r1) / 2, height)
        zenith, azimuth = rpc.incidence_angles(lon, lat, height)
        if feedback.isCanceled():
            return {}
        fields = QgsFields()
        for name, kind in (("file", QVariant.String), ("height", QVariant.Double),
                           ("zenith", QVariant.Double), ("azimuth", QVariant.Double)):
            fields.append(QgsField(name, kind))
        sink, dest = self.parameterAsSink(
            parameters, "OUTPUT", context, fields, QgsWkbTypes.Polygon,
            QgsCoordinateReferenceSystem("EPSG:4326"))
        if sink is None:
            raise QgsProcessingException(self.invalidSinkError(parameters, "OUTPUT"))
        feature = QgsFeature(fields)
        feature.setGeometry(QgsGeometry.fromPolygonXY([[QgsPointXY(x, y) for x, y in ring]]))
        feature.setAttributes([os.path.basename(rpc_file or layer.source().split("|")[0]),
                               float(height), float(zenith), float(azimuth)])
        sink.addFeature(feature, QgsFeatureSink.FastInsert)
        feedback.setProgress(100)
        style_on_load(context, dest, OutlineStyle)
        return {"OUTPUT": dest}
