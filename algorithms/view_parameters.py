"""The view parameters shared by reconstructdsm and estimateheightmaps."""
from qgis.core import (
    QgsProcessing, QgsProcessingException, QgsProcessingParameterEnum,
    QgsProcessingParameterMultipleLayers, QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
)

METHODS = ("GCCC (classical, no weights)",)


def add_view_parameters(alg) -> None:
    """INPUTS, REFERENCE, METHOD, HEIGHT_MIN, HEIGHT_MAX."""
    alg.addParameter(QgsProcessingParameterMultipleLayers(
        "INPUTS", alg.tr("Views (rasters with RPCs)"), QgsProcessing.TypeRaster))
    alg.addParameter(QgsProcessingParameterRasterLayer(
        "REFERENCE", alg.tr("Reference view (optional)"), optional=True))
    alg.addParameter(QgsProcessingParameterEnum(
        "METHOD", alg.tr("Matcher"), [alg.tr(m) for m in METHODS], defaultValue=0))
    for name, label in (("HEIGHT_MIN", "Minimum height (m)"), ("HEIGHT_MAX", "Maximum height (m)")):
        alg.addParameter(QgsProcessingParameterNumber(
            name, alg.tr(label), QgsProcessingParameterNumber.Double, optional=True))


def add_memory_parameter(alg) -> None:
    alg.addParameter(QgsProcessingParameterNumber(
        "MAX_MEMORY_GB", alg.tr("Maximum memory (GB)"), QgsProcessingParameterNumber.Double, 4.0,
        minValue=0.25))


def optional_number(alg, parameters, name, context):
    v = parameters.get(name)
    return None if v in (None, "") else alg.parameterAsDouble(parameters, name, context)


def read_view_parameters(alg, parameters, context):
    """(view paths, reference path or None, (height min, height max) with None for unset)."""
    paths = [layer.source().split("|")[0] for layer in alg.parameterAsLayerList(parameters, "INPUTS", context)]
    if len(paths) < 2:
        raise QgsProcessingException(alg.tr("At least two views are needed, got {}").format(len(paths)))
    ref = alg.parameterAsRasterLayer(parameters, "REFERENCE", context)
    heights = tuple(optional_number(alg, parameters, n, context) for n in ("HEIGHT_MIN", "HEIGHT_MAX"))
    return paths, (ref.source().split("|")[0] if ref else None), heights
