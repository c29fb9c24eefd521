"""tcsatmvs:monoplot — points measured in an image to ground points on a DSM."""
import numpy as np
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPoint,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterRasterLayer,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QVariant

from .base import BaseAlgorithm
from .rpc_project import RpcProjectAlgorithm


class MonoplotAlgorithm(BaseAlgorithm):
    NAME = "monoplot"
    LABEL = "Monoplot image points"
    GROUP = "Orthoimages and measuring"
    GROUP_ID = "ortho"
    HELP = (
        "Measures in a single image: each image point (pixel coordinates of a view, from the point "
        "geometry's x = column and y = row, or from two fields) becomes the ground point where its line "
        "of sight through the RPC meets the DSM first, seen from the satellite, not a point at a "
        "constant height: a point on a roof lands on the roof. Output: 3-D points in the DSM's CRS with "
        "the input's fields, height (m above the ellipsoid), col, row and status: hit, outside the DSM, "
        "no intersection (the line of sight crosses only DSM holes) or outside the image."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterFeatureSource(
            "INPUT", self.tr("Image points"), [QgsProcessing.TypeVectorPoint]), self.tr(
            "Points in pixel coordinates of the image: x = column, y = row (or the two fields below)."))
        self.add(QgsProcessingParameterRasterLayer("IMAGE", self.tr("Image with RPC")), self.tr(
            "The view the points were measured in: a raster whose RPC GDAL reads."))
        self.add(QgsProcessingParameterRasterLayer("DSM", self.tr("DSM")), self.tr(
            "Heights above the WGS84 ellipsoid (metres), e.g. the output of Reconstruct DSM."))
        self.add(QgsProcessingParameterField(
            "COL_FIELD", self.tr("Column field (default geometry x)"), parentLayerParameterName="INPUT",
            type=QgsProcessingParameterField.Numeric, optional=True), self.tr(
            "The field with each point's column in pixels; empty: the geometry's x."))
        self.add(QgsProcessingParameterField(
            "ROW_FIELD", self.tr("Row field (default geometry y)"), parentLayerParameterName="INPUT",
            type=QgsProcessingParameterField.Numeric, optional=True), self.tr(
            "The field with each point's row in pixels; empty: the geometry's y."))
        self.add_pixel_convention()
        self.add_rpc_file()
        self.add(QgsProcessingParameterFeatureSink("OUTPUT", self.tr("Ground points")), self.tr(
            "3-D points (x, y, height) in the DSM's CRS with the input's fields, height, col, row and status."))

    def process(self, parameters, context, feedback):
        from ..engine.ortho import STATUS, monoplot

        source = self.parameterAsSource(parameters, "INPUT", context)
        if source is None:
            raise QgsProcessingException(self.invalidSourceError(parameters, "INPUT"))
        layer = self.parameterAsRasterLayer(parameters, "IMAGE", context)
        rpc = self.load_rpc(layer, self.parameterAsFile(parameters, "RPC_FILE", context), "IMAGE")
        dsm = self.parameterAsRasterLayer(parameters, "DSM", context)
        if dsm is None:
            raise QgsProcessingException(self.tr("No raster layer given for DSM"))
        shift = self.pixel_shift(parameters, context)
        col_field = self.parameterAsString(parameters, "COL_FIELD", context)
        row_field = self.parameterAsString(parameters, "ROW_FIELD", context)
        for name, field in (("COL_FIELD", col_field), ("ROW_FIELD", row_field)):
            if field and source.fields().indexOf(field) < 0:
                raise QgsProcessingException(self.tr("{}: the input has no field '{}'").format(name, field))
        features = list(source.getFeatures())
        cols, rows = np.full(len(features), np.nan), np.full(len(features), np.nan)
        for i, f in enumerate(features):
            try:
                if col_field and row_field:
                    cols[i], rows[i] = float(f[col_field]), float(f[row_field])
                else:
                    pt = RpcProjectAlgorithm._point(f)
                    if pt is not None:
                        cols[i], rows[i] = pt.x(), pt.y()
            except (TypeError, ValueError):
                pass
        from osgeo import gdal

        image = gdal.OpenEx(layer.source().split("|")[0], gdal.OF_RASTER)
        size = (image.RasterXSize, image.RasterYSize) if image is not None else None
        res = self.run_engine(lambda: monoplot(
            rpc, dsm.source().split("|")[0], cols - shift, rows - shift, size, self.engine_progress(feedback)),
            feedback, self.tr("Canceled: no points were written"))
        if res is None:
            return {}
        fields = QgsFields(source.fields())
        for name, kind in (("height", QVariant.Double), ("col", QVariant.Double), ("row", QVariant.Double),
                           ("status", QVariant.String)):
            unique, k = name, 2
            while fields.indexOf(unique) >= 0:
                unique, k = f"{name}_{k}", k + 1
            fields.append(QgsField(unique, kind))
        crs = QgsCoordinateReferenceSystem.fromWkt(res.crs.to_wkt())
        sink, dest = self.parameterAsSink(parameters, "OUTPUT", context, fields, QgsWkbTypes.PointZ, crs)
        if sink is None:
            raise QgsProcessingException(self.invalidSinkError(parameters, "OUTPUT"))
        for i, f in enumerate(features):
            out = QgsFeature(fields)
            hit = res.status[i] == 0
            if hit:
                out.setGeometry(QgsGeometry(QgsPoint(float(res.x[i]), float(res.y[i]), float(res.height[i]))))
            out.setAttributes(f.attributes() + [
                float(res.height[i]) if hit else None,
                float(cols[i]) if np.isfinite(cols[i]) else None, float(rows[i]) if np.isfinite(rows[i]) else None,
                STATUS[int(res.status[i])]])
            sink.addFeature(out, QgsFeatureSink.FastInsert)
        counts = np.bincount(res.status, minlength=len(STATUS))
        feedback.pushInfo(", ".join(f"{int(n)} {STATUS[k]}" for k, n in enumerate(counts) if n))
        return {"OUTPUT": dest}
