"""The view parameters shared by reconstructdsm and estimateheightmaps."""
from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
)

from ..engine.pipeline.matchers import METHODS as MATCHERS

#: enum order is stable: 0 = GCCC, 1 = TC-SatMVS, 2 = automatic (the engine's names below)
METHODS = ("GCCC (classical, no weights)", "TC-SatMVS (network)",
           "Automatic (the better matcher for the views' ground sampling distance)")
ENGINE_METHODS = (*MATCHERS, "auto")
DEVICES = ("auto", "cpu", "cuda")


def add_view_parameters(alg) -> None:
    """INPUTS, REFERENCE, METHOD, MODEL, DEVICE, HEIGHT_MIN, HEIGHT_MAX."""
    alg.addParameter(QgsProcessingParameterMultipleLayers(
        "INPUTS", alg.tr("Views (rasters with RPCs)"), QgsProcessing.TypeRaster))
    alg.addParameter(QgsProcessingParameterRasterLayer(
        "REFERENCE", alg.tr("Reference view (optional)"), optional=True))
    alg.addParameter(QgsProcessingParameterEnum(
        "METHOD", alg.tr("Matcher"), [alg.tr(m) for m in METHODS], defaultValue=2))
    alg.addParameter(QgsProcessingParameterFile(
        "MODEL", alg.tr("Network weights (optional; default the shipped model)"),
        QgsProcessingParameterFile.File, extension="pt", optional=True))
    alg.addParameter(QgsProcessingParameterEnum(
        "DEVICE", alg.tr("Device"), [alg.tr(d) for d in DEVICES], defaultValue=0))
    for name, label in (("HEIGHT_MIN", alg.tr("Minimum height (m)")),
                        ("HEIGHT_MAX", alg.tr("Maximum height (m)"))):
        alg.addParameter(QgsProcessingParameterNumber(
            name, label, QgsProcessingParameterNumber.Double, optional=True))


def add_adaptation_parameters(alg) -> None:
    """ADAPT_ITERATIONS and OUTPUT_ADAPTED_MODEL (self-supervised fine-tuning on the views; the
    engine checks the upper bound, engine.network.adapt.MAX_ITERATIONS, which needs torch)."""
    alg.addParameter(QgsProcessingParameterNumber(
        "ADAPT_ITERATIONS", alg.tr("Adapt the network to these views first (iterations; 0 = no)"),
        QgsProcessingParameterNumber.Integer, 0, minValue=0))
    alg.addParameter(QgsProcessingParameterFileDestination(
        "OUTPUT_ADAPTED_MODEL", alg.tr("Adapted network weights"), alg.tr("Network weights (*.pt)"),
        optional=True, createByDefault=False))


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


def read_matcher_parameters(alg, parameters, context):
    """(the engine's MatcherSettings, adapted weights path or None) from METHOD, MODEL, DEVICE,
    ADAPT_ITERATIONS and OUTPUT_ADAPTED_MODEL."""
    from ..engine.pipeline.settings import MatcherSettings

    adapted = alg.parameterAsFileOutput(parameters, "OUTPUT_ADAPTED_MODEL", context) \
        if parameters.get("OUTPUT_ADAPTED_MODEL") else None
    settings = MatcherSettings(
        method=ENGINE_METHODS[alg.parameterAsEnum(parameters, "METHOD", context)],
        device=DEVICES[alg.parameterAsEnum(parameters, "DEVICE", context)],
        model_path=alg.parameterAsFile(parameters, "MODEL", context) or None,
        adapt_iterations=alg.parameterAsInt(parameters, "ADAPT_ITERATIONS", context))
    return settings, adapted or None
