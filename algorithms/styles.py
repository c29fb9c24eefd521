"""How outputs land in the project: layer post-processors (QGIS API, so not in the engine).

* DSM: a terrain colour ramp (inverted Spectral) over its 2–98 % heights, with a hillshade
  layer of the same file (azimuth 315°, altitude 45°, multiply blend) grouped with it;
* difference rasters: a diverging ramp (RdBu) centred on zero, symmetric to the larger of
  |2 %| and |98 %|;
* footprints: outlines only, no fill.
"""
from qgis.core import (
    QgsColorRampShader,
    QgsFillSymbol,
    QgsHillshadeRenderer,
    QgsProcessingLayerPostProcessorInterface,
    QgsRasterLayer,
    QgsRasterShader,
    QgsSingleBandPseudoColorRenderer,
    QgsSingleSymbolRenderer,
    QgsStyle,
)
from qgis.PyQt.QtGui import QPainter

# post-processors must outlive the algorithm's run (QGIS keeps only a raw pointer)
_KEEP = []


def _percentiles(layer, lo=2.0, hi=98.0):
    """(lo, hi) percentile values of band 1 from a sampled histogram."""
    import numpy as np
    from osgeo import gdal

    ds = gdal.Open(layer.source().split("|")[0])
    band = ds.GetRasterBand(1)
    step = max(1, int(max(ds.RasterXSize, ds.RasterYSize) / 1024))
    a = band.ReadAsArray(buf_xsize=max(1, ds.RasterXSize // step), buf_ysize=max(1, ds.RasterYSize // step))
    a = a.astype(float)
    nodata = band.GetNoDataValue()
    if nodata is not None:
        a = a[a != nodata]
    a = a[np.isfinite(a)]
    if a.size == 0:
        return 0.0, 1.0
    return float(np.percentile(a, lo)), float(np.percentile(a, hi))


def pseudocolor(layer, ramp_name: str, vmin: float, vmax: float, invert: bool = False) -> None:
    ramp = QgsStyle.defaultStyle().colorRamp(ramp_name)
    fn = QgsColorRampShader(vmin, vmax)
    if ramp is not None:
        if invert:
            ramp.invert()
        fn.setSourceColorRamp(ramp)
        fn.classifyColorRamp(11)
    shader = QgsRasterShader()
    shader.setRasterShaderFunction(fn)
    renderer = QgsSingleBandPseudoColorRenderer(layer.dataProvider(), 1, shader)
    renderer.setClassificationMin(vmin)
    renderer.setClassificationMax(vmax)
    layer.setRenderer(renderer)
    layer.triggerRepaint()


def hillshade_of(layer) -> QgsRasterLayer:
    """A second layer of the same raster drawn as a hillshade (multiply blend)."""
    hill = QgsRasterLayer(layer.source(), f"{layer.name()} hillshade")
    renderer = QgsHillshadeRenderer(hill.dataProvider(), 1, 315.0, 45.0)
    renderer.setZFactor(1.0)
    hill.setRenderer(renderer)
    hill.setBlendMode(QPainter.CompositionMode_Multiply)
    return hill


class _Style(QgsProcessingLayerPostProcessorInterface):
    """A post-processor that stays alive after the algorithm (see ``_KEEP``)."""

    @classmethod
    def create(cls):
        _KEEP.append(cls())
        return _KEEP[-1]


class DsmStyle(_Style):
    """Terrain ramp, and a hillshade grouped with the DSM in the layer tree."""

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (QGIS API name)
        lo, hi = _percentiles(layer)
        pseudocolor(layer, "Spectral", lo, hi if hi > lo else lo + 1.0, invert=True)
        project = context.project()
        if project is None:
            return
        root = project.layerTreeRoot()
        node = root.findLayer(layer.id())
        if node is None:
            return
        parent = node.parent()
        index = parent.children().index(node)
        group = parent.insertGroup(index, layer.name())
        hill = hillshade_of(layer)
        project.addMapLayer(hill, False)
        group.addLayer(hill)            # drawn above the colours, multiplied
        group.addChildNode(node.clone())
        parent.removeChildNode(node)


class DifferenceStyle(_Style):
    """Diverging ramp centred on zero."""

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802
        lo, hi = _percentiles(layer)
        m = max(abs(lo), abs(hi), 0.1)
        pseudocolor(layer, "RdBu", -m, m, invert=True)


class OutlineStyle(_Style):
    """Polygons drawn as outlines only."""

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802
        symbol = QgsFillSymbol.createSimple({"style": "no", "outline_color": "230,85,13",
                                             "outline_width": "0.6"})
        layer.setRenderer(QgsSingleSymbolRenderer(symbol))
        layer.triggerRepaint()


def style_on_load(context, output: str, style) -> None:
    """Attach ``style`` (a class above) to ``output`` if QGIS will load it on completion."""
    if context.willLoadLayerOnCompletion(output):
        context.layerToLoadOnCompletionDetails(output).setPostProcessor(style.create())


def load_outputs(context, outputs) -> None:
    """Load a DSM run's quality layers and point cloud into the project on completion: the
    rasters always, the point cloud where this QGIS reads point clouds (its PDAL provider)."""
    import os

    from qgis.core import QgsProcessingContext, QgsProcessingUtils, QgsProviderRegistry

    if context.project() is None:
        return
    if outputs.quality and os.path.isdir(outputs.quality):
        for name in sorted(os.listdir(outputs.quality)):
            if name.endswith(".tif"):
                path = os.path.join(outputs.quality, name)
                context.addLayerToLoadOnCompletion(path, QgsProcessingContext.LayerDetails(
                    os.path.splitext(name)[0], context.project(), "OUTPUT_QUALITY"))
    hint = getattr(QgsProcessingUtils.LayerHint, "PointCloud", None)
    if outputs.points and hint is not None and "pdal" in QgsProviderRegistry.instance().providerList():
        details = QgsProcessingContext.LayerDetails(os.path.splitext(os.path.basename(outputs.points))[0],
                                                    context.project(), "OUTPUT_POINTS", hint)
        context.addLayerToLoadOnCompletion(outputs.points, details)
