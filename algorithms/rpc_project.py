"""tcsatmvs:rpcproject — ground points to image coordinates, and back."""
import numpy as np
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPointXY,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QVariant

from .base import BaseAlgorithm

BATCH = 10000


class RpcProjectAlgorithm(BaseAlgorithm):
    NAME = "rpcproject"
    LABEL = "RPC project points"
    DIRECTIONS = ("Ground to image (adds col, row, in_image)", "Image to ground (adds lon, lat, height)")
    HELP = (
        "Projects points through an image's RPC camera model. <b>Ground to image</b>: points in any "
        "CRS, at a height from a field or a constant (metres above the WGS84 ellipsoid; default the "
        "RPC's HEIGHT_OFF), get the pixel coordinates col (to the right), row (down) and in_image. "
        "<b>Image to ground</b>: pixel coordinates from two fields, or the point geometry's x and y, "
        "at that height become points in EPSG:4326 with lon, lat and height. Pixels follow the RPC "
        "convention, (0, 0) the centre of the top-left pixel, unless GDAL's corner convention "
        "(+0.5 px) is chosen. A field name the input already has gets a suffix (col_2)."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterFeatureSource(
            "INPUT", self.tr("Points"), [QgsProcessing.TypeVectorPoint]), self.tr(
            "Ground points in any CRS, or image points: x = column, y = row, or the two fields below."))
        self.add(QgsProcessingParameterRasterLayer("IMAGE", self.tr("Image with RPC")), self.tr(
            "A raster whose RPC GDAL reads (GeoTIFF RPC tag, .RPB or _RPC.TXT beside it, NITF RPC00B), "
            "or an image with a WHU-TLC .rpc of the same name beside it."))
        self.add_rpc_file()
        self.add(QgsProcessingParameterEnum(
            "DIRECTION", self.tr("Direction"), [self.tr(d) for d in self.DIRECTIONS], defaultValue=0), self.tr(
            "Ground to image adds col, row and in_image; image to ground makes points with lon, lat and height."))
        self.add(QgsProcessingParameterField(
            "HEIGHT_FIELD", self.tr("Height field (m above the ellipsoid)"), parentLayerParameterName="INPUT",
            type=QgsProcessingParameterField.Numeric, optional=True), self.tr(
            "Each point's height in metres above the WGS84 ellipsoid; empty: the constant height."))
        self.add(QgsProcessingParameterNumber(
            "HEIGHT", self.tr("Constant height (m); default HEIGHT_OFF"),
            QgsProcessingParameterNumber.Double, optional=True), self.tr(
            "Metres above the WGS84 ellipsoid, for every point when no height field is given; empty: "
            "the RPC's HEIGHT_OFF."))
        self.add(QgsProcessingParameterField(
            "COL_FIELD", self.tr("Column field (image to ground; default geometry x)"),
            parentLayerParameterName="INPUT", type=QgsProcessingParameterField.Numeric, optional=True), self.tr(
            "Image to ground: the field with each point's column in pixels; empty: the geometry's x."))
        self.add(QgsProcessingParameterField(
            "ROW_FIELD", self.tr("Row field (image to ground; default geometry y)"),
            parentLayerParameterName="INPUT", type=QgsProcessingParameterField.Numeric, optional=True), self.tr(
            "Image to ground: the field with each point's row in pixels; empty: the geometry's y."))
        self.add_pixel_convention()
        self.add(QgsProcessingParameterFeatureSink("OUTPUT", self.tr("Projected points")), self.tr(
            "Ground to image: the input points in their CRS with the new fields; image to ground: new "
            "points in EPSG:4326."))

    # ------------------------------------------------------------------ helpers
    @staticmethod
    def _point(feature):
        geom = feature.geometry()
        if geom is None or geom.isEmpty():
            return None
        if geom.isMultipart():
            parts = geom.asMultiPoint()
            if len(parts) != 1:
                raise QgsProcessingException(
                    "Feature {}: multipoint with {} parts; split it first".format(feature.id(), len(parts)))
            return parts[0]
        return geom.asPoint()

    def _height(self, feature, field, constant):
        if not field:
            return constant
        value = feature[field]
        try:
            return float(value)
        except (TypeError, ValueError):
            return float("nan")

    def process(self, parameters, context, feedback):
        source = self.parameterAsSource(parameters, "INPUT", context)
        if source is None:
            raise QgsProcessingException(self.invalidSourceError(parameters, "INPUT"))
        layer = self.parameterAsRasterLayer(parameters, "IMAGE", context)
        rpc = self.load_rpc(layer, self.parameterAsFile(parameters, "RPC_FILE", context), "IMAGE")
        to_image = self.parameterAsEnum(parameters, "DIRECTION", context) == 0
        shift = self.pixel_shift(parameters, context)
        height_field = self.parameterAsString(parameters, "HEIGHT_FIELD", context)
        col_field = self.parameterAsString(parameters, "COL_FIELD", context)
        row_field = self.parameterAsString(parameters, "ROW_FIELD", context)
        if parameters.get("HEIGHT") in (None, ""):
            constant = rpc.height_off
        else:
            constant = self.parameterAsDouble(parameters, "HEIGHT", context)
        for name, field in (("HEIGHT_FIELD", height_field), ("COL_FIELD", col_field),
                            ("ROW_FIELD", row_field)):
            if field and source.fields().indexOf(field) < 0:
                raise QgsProcessingException(
                    self.tr("{}: the input has no field '{}'").format(name, field))

        fields = QgsFields(source.fields())
        new = ("col", "row", "in_image") if to_image else ("lon", "lat", "height")
        for name in new:
            unique, k = name, 2
            while fields.indexOf(unique) >= 0:  # keep input fields; suffix ours, as QGIS does
                unique, k = f"{name}_{k}", k + 1
            if unique != name:
                feedback.pushInfo(self.tr("Field '{}' exists in the input: writing '{}'").format(name, unique))
            fields.append(QgsField(unique, QVariant.Bool if name == "in_image" else QVariant.Double))
        wgs84 = QgsCoordinateReferenceSystem("EPSG:4326")
        out_crs = source.sourceCrs() if to_image else wgs84
        sink, dest = self.parameterAsSink(parameters, "OUTPUT", context, fields,
                                          QgsWkbTypes.Point, out_crs)
        if sink is None:
            raise QgsProcessingException(self.invalidSinkError(parameters, "OUTPUT"))
        transform = None
        if to_image and source.sourceCrs().isValid() and source.sourceCrs() != wgs84:
            transform = QgsCoordinateTransform(source.sourceCrs(), wgs84, context.transformContext())

        total = max(source.featureCount(), 1)
        done = 0
        features = source.getFeatures()
        while True:
            batch = []
            for feature in features:
                batch.append(feature)
                if len(batch) == BATCH:
                    break
            if not batch:
                break
            if feedback.isCanceled():
                return {}
            self._process_batch(batch, rpc, to_image, shift, height_field, col_field, row_field,
                                constant, transform, fields, sink, feedback)
            done += len(batch)
            feedback.setProgress(100.0 * done / total)
        return {"OUTPUT": dest}

    def _process_batch(self, batch, rpc, to_image, shift, height_field, col_field, row_field,
                       constant, transform, fields, sink, feedback):
        n = len(batch)
        a = np.full(n, np.nan)
        b = np.full(n, np.nan)
        h = np.array([self._height(f, height_field, constant) for f in batch], dtype=float)
        for i, f in enumerate(batch):
            if not to_image and col_field and row_field:
                try:
                    a[i], b[i] = float(f[col_field]), float(f[row_field])
                except (TypeError, ValueError):
                    pass
                continue
            pt = self._point(f)
            if pt is None:
                continue
            if transform is not None:
                pt = transform.transform(pt)
            a[i], b[i] = pt.x(), pt.y()
        if to_image:
            col, row = rpc.project(a, b, h)
            c0, c1, r0, r1 = rpc.image_domain()
            inside = (col >= c0 - 0.5) & (col <= c1 + 0.5) & (row >= r0 - 0.5) & (row <= r1 + 0.5)
            for i, f in enumerate(batch):
                out = QgsFeature(fields)
                out.setGeometry(f.geometry())
                ok = np.isfinite(col[i])
                out.setAttributes(f.attributes() + [
                    float(col[i] + shift) if ok else None, float(row[i] + shift) if ok else None,
                    bool(inside[i]) if ok else False])
                sink.addFeature(out, QgsFeatureSink.FastInsert)
            return
        lon, lat = rpc.localize(a - shift, b - shift, h)
        missing = 0
        for i, f in enumerate(batch):
            out = QgsFeature(fields)
            ok = np.isfinite(lon[i]) and np.isfinite(lat[i])
            if ok:
                out.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(float(lon[i]), float(lat[i]))))
            else:
                missing += 1
            out.setAttributes(f.attributes() + [
                float(lon[i]) if ok else None, float(lat[i]) if ok else None,
                float(h[i]) if np.isfinite(h[i]) else None])
            sink.addFeature(out, QgsFeatureSink.FastInsert)
        if missing:
            feedback.pushWarning(self.tr(
                "{} point(s) had no valid image coordinates or height and have no geometry").format(missing))
