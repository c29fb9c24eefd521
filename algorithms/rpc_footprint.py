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
    QgsProcessingParameterFile,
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
    ANCHOR = "rpc-footprint"
    HELP = (
        "Outline of an image on the ground, intersected with the ellipsoid-height surface "
        "HEIGHT through the image's RPC camera model.<br><br>"
        "<b>Input image</b>: a raster with an RPC (GeoTIFF RPC tag, .RPB or _RPC.TXT sidecar, "
        "NITF RPC00B).<br>"
        "<b>RPC file</b> (optional): read the RPC from this file instead (.RPB, _RPC.TXT, "
        "WHU-TLC .rpc, Pléiades/SPOT DIMAP RPC .XML).<br>"
        "<b>Height</b> (metres above the WGS84 ellipsoid, optional): default HEIGHT_OFF of the RPC.<br>"
        "<b>Output</b>: one polygon in EPSG:4326 along the outer pixel corners, with the file, the "
        "height and the viewing angles at the image centre (zenith 0° = nadir; azimuth of the "
        "direction towards the satellite, degrees clockwise from north)."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.addParameter(QgsProcessingParameterRasterLayer("INPUT", self.tr("Input image with RPC")))
        self.addParameter(QgsProcessingParameterFile(
            "RPC_FILE", self.tr("RPC file (overrides the image's RPC)"), optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            "HEIGHT", self.tr("Height above the ellipsoid (m); default HEIGHT_OFF"),
            QgsProcessingParameterNumber.Double, optional=True))
        self.addParameter(QgsProcessingParameterFeatureSink(
            "OUTPUT", self.tr("Footprint"), QgsProcessing.TypeVectorPolygon))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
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
