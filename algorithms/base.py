"""Shared pieces of the algorithms: translation, RPC loading, error mapping."""
import os
import re

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
)
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from ..engine.errors import EngineError
from ..engine.requirements import install_command
from ..engine.rpc import RPCModel

#: the long form of every algorithm's help: docs/algorithms.md, one section per algorithm
DOCS_URL = "https://github.com/tcsatmvs/tcsatmvs-qgis/blob/main/docs/algorithms.md#"
ICON = os.path.join(os.path.dirname(os.path.dirname(__file__)), "icon.png")


def anchor(heading: str) -> str:
    """The anchor GitHub gives a Markdown heading: lower case, spaces to hyphens, punctuation dropped."""
    return re.sub(r"[^a-z0-9 -]", "", heading.lower()).replace(" ", "-")


class BaseAlgorithm(QgsProcessingAlgorithm):
    """Common identity and helpers; subclasses set ``NAME``, ``LABEL``, ``GROUP``, ``HELP`` (about
    100 words: what it does, inputs, outputs, the defaults that matter); the long form is the
    section of docs/algorithms.md headed by ``LABEL`` (:meth:`helpUrl`)."""

    NAME = ""
    LABEL = ""
    #: the pixel conventions of image points (PIXEL_CONVENTION), by enum value
    CONVENTIONS = ("Pixel centre: (0, 0) is the centre of the top-left pixel (RPC)",
                   "Pixel corner: (0, 0) is the top-left corner of the image (GDAL)")
    GROUP = "RPC geometry"
    GROUP_ID = "rpc"
    HELP = ""

    def tr(self, text):
        return QCoreApplication.translate("TCSatMVS", text)

    def createInstance(self):  # noqa: N802 (QGIS API name)
        return type(self)()

    def name(self):
        return self.NAME

    def displayName(self):  # noqa: N802
        return self.tr(self.LABEL)

    def group(self):
        return self.tr(self.GROUP)

    def groupId(self):  # noqa: N802
        return self.GROUP_ID

    def help_values(self) -> tuple:
        """The values of the ``{}`` placeholders in ``HELP``, taken from the engine's defaults so
        that the help cannot drift from them; none by default."""
        return ()

    def shortHelpString(self):  # noqa: N802
        values = self.help_values()
        return self.tr(self.HELP).format(*values) if values else self.tr(self.HELP)

    def helpUrl(self):  # noqa: N802
        return DOCS_URL + anchor(self.LABEL)

    def icon(self):
        return QIcon(ICON)

    #: {0.11 name: (its name now, None or ``convert(value) → {name: value}``)}: old parameter
    #: names that keep working for this version, with a deprecation warning (docs/algorithms.md)
    RENAMED: dict = {}

    def upgrade_parameters(self, parameters, feedback=None) -> dict:
        """``parameters`` with every 0.11 name of :attr:`RENAMED` given as its name now (a name
        now given too wins), each old one named in a warning on ``feedback``."""
        parameters = dict(parameters)
        for old, (new, convert) in self.RENAMED.items():
            if old not in parameters:
                continue
            value = parameters.pop(old)
            if value is None or value == "":
                continue
            for name, v in (convert(value) if convert else {new: value}).items():
                if parameters.get(name) in (None, ""):
                    parameters[name] = v
            if feedback is not None:
                feedback.pushWarning(self.tr("{} is deprecated and goes in the next version: use {}").format(old, new))
        return parameters

    def checkParameterValues(self, parameters, context):  # noqa: N802
        """:meth:`check_parameters` first, so that a bad value is named (a missing file, a range
        the wrong way round) rather than QGIS's "Incorrect parameter value"; then QGIS's checks
        (old parameter names read as their names now, :meth:`upgrade_parameters`)."""
        parameters = self.upgrade_parameters(parameters)
        ok, message = self.check_parameters(parameters, context)
        if not ok:
            return ok, message
        return super().checkParameterValues(parameters, context)

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS API name)
        """:meth:`process` with the parameters under their names now (:meth:`upgrade_parameters`)."""
        return self.process(self.upgrade_parameters(parameters, feedback), context, feedback)

    def process(self, parameters, context, feedback) -> dict:
        """The algorithm's work: parameters in, one engine call, outputs out (subclasses)."""
        raise NotImplementedError

    def check_parameters(self, parameters, context) -> tuple[bool, str]:
        """(ok, message naming the parameter and the value at fault); the default accepts."""
        return True, ""

    # --------------------------------------------------------------- helpers
    def add(self, parameter, help_text: str, advanced: bool = False):
        """Add ``parameter`` with its help (QGIS shows it as the tooltip); ``advanced`` puts an
        expert setting (model, device, adaptation, memory, thresholds) under Advanced parameters."""
        parameter.setHelp(help_text)
        if advanced:
            parameter.setFlags(parameter.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
        self.addParameter(parameter)
        return parameter

    def add_rpc_file(self):
        """The advanced ``RPC_FILE`` parameter: an RPC file read instead of the image's own
        (:meth:`load_rpc` takes it)."""
        return self.add(QgsProcessingParameterFile(
            "RPC_FILE", self.tr("RPC file (overrides the image's RPC)"), optional=True), self.tr(
            "Read the RPC from this file instead: .RPB, _RPC.TXT, WHU-TLC .rpc, Pléiades / SPOT DIMAP "
            "RPC .XML."), advanced=True)

    def add_pixel_convention(self):
        """The advanced ``PIXEL_CONVENTION`` parameter of image points (:data:`CONVENTIONS`;
        :meth:`pixel_shift` reads it)."""
        return self.add(QgsProcessingParameterEnum(
            "PIXEL_CONVENTION", self.tr("Pixel convention"), [self.tr(c) for c in self.CONVENTIONS],
            defaultValue=0), self.tr(
            "Centre: (0, 0) is the centre of the top-left pixel, the RPC standard's convention. Corner: "
            "GDAL's, the centre convention + 0.5 px on both axes."), advanced=True)

    def pixel_shift(self, parameters, context) -> float:
        """Pixels to subtract from image points given in the chosen convention to have the RPC's:
        0.5 for GDAL's corner convention, else 0."""
        return 0.5 if self.parameterAsEnum(parameters, "PIXEL_CONVENTION", context) == 1 else 0.0

    @staticmethod
    def reporter(feedback, percent: float = 100.0):
        """The engine's ``progress(fraction, message)`` callback onto ``feedback`` (fraction
        0–1 shown as 0–``percent`` %; a message starting "warning: " pushed as a warning)."""
        def progress(fraction, message):
            feedback.setProgress(percent * fraction)
            if message and message.startswith("warning: "):
                feedback.pushWarning(message[len("warning: "):])
            elif message:
                feedback.setProgressText(message)
        return progress

    @classmethod
    def engine_progress(cls, feedback, percent: float = 100.0):
        """The engine's :class:`..engine.progress.Progress` onto ``feedback``: its reports (see
        :meth:`reporter`) and its cancellation."""
        from ..engine.progress import Progress

        return Progress(cls.reporter(feedback, percent), feedback.isCanceled)

    def qgis_process_command(self, parameters, context) -> str:
        """The ``qgis_process`` line that runs this algorithm with ``parameters`` again (files and
        outputs as resolved paths, enums as numbers, a layer list as repeated KEY=)."""
        import shlex

        from qgis.core import (
            QgsProcessingParameterCrs,
            QgsProcessingParameterFolderDestination,
            QgsProcessingParameterMultipleLayers,
            QgsProcessingParameterNumber,
            QgsProcessingParameterRasterDestination,
            QgsProcessingParameterRasterLayer,
        )

        words = ["qgis_process", "run", f"tcsatmvs:{self.name()}", "--"]
        for p in self.parameterDefinitions():
            name, value = p.name(), parameters.get(p.name())
            if value is None or value == "" or value == []:
                continue
            if isinstance(p, QgsProcessingParameterMultipleLayers):
                layers = self.parameterAsLayerList(parameters, name, context)
                values = [layer.source().split("|")[0] for layer in layers]
            elif isinstance(p, QgsProcessingParameterRasterDestination):
                values = [self.parameterAsOutputLayer(parameters, name, context)]
            elif isinstance(p, QgsProcessingParameterFolderDestination):
                values = [self.parameterAsString(parameters, name, context)]
            elif p.isDestination():
                values = [self.parameterAsFileOutput(parameters, name, context)]
            elif isinstance(p, QgsProcessingParameterRasterLayer):
                layer = self.parameterAsRasterLayer(parameters, name, context)
                values = [layer.source().split("|")[0]] if layer else []
            elif isinstance(p, QgsProcessingParameterEnum):
                values = [self.parameterAsEnum(parameters, name, context)]
            elif isinstance(p, QgsProcessingParameterNumber):
                values = [self.parameterAsDouble(parameters, name, context)]
            elif isinstance(p, QgsProcessingParameterCrs):
                crs = self.parameterAsCrs(parameters, name, context)
                values = [crs.authid() or crs.toWkt()] if crs.isValid() else []
            else:
                values = [self.parameterAsString(parameters, name, context)]
            words += [f"{name}={shlex.quote(f'{v:g}' if isinstance(v, float) else str(v))}" for v in values]
        return " ".join(words)

    @staticmethod
    def run_engine(call, feedback=None, canceled=None):
        """``call()``, the one engine call of an algorithm: an engine error becomes a
        QgsProcessingException with the engine's message (no traceback); a cancellation
        (``InterruptedError``) returns None after showing ``canceled`` on ``feedback``."""
        try:
            return call()
        except InterruptedError:
            if feedback is not None and canceled:
                feedback.pushInfo(canceled)
            return None
        except EngineError as exc:
            raise QgsProcessingException(str(exc)) from None

    def load_rpc(self, layer, rpc_file, name="INPUT"):
        """RPC of a raster layer (read with GDAL from its source), or of ``rpc_file``."""
        if layer is None:
            raise QgsProcessingException(self.tr("No raster layer given for {}").format(name))
        source = layer.source().split("|")[0]
        path = rpc_file or source
        try:
            rpc = RPCModel.from_file(path)
        except EngineError as exc:
            raise QgsProcessingException(
                self.tr("Layer '{}': {}").format(layer.name(), str(exc))) from None
        if rpc_file:
            # the layer may be a warped VRT: take the image size from the file itself
            from osgeo import gdal

            ds = gdal.OpenEx(source, gdal.OF_RASTER)
            if ds is not None:
                rpc.image_size = (ds.RasterXSize, ds.RasterYSize)
        return rpc


def torch_install_hint() -> str:
    """The command that installs PyTorch for the running QGIS (PEP 668-aware: the engine's)."""
    return install_command("torch")


def require_torch(tr) -> None:
    """Raise a QgsProcessingException that says how to install PyTorch for this QGIS."""
    import importlib.util
    import sys

    if importlib.util.find_spec("torch") is not None:
        return
    raise QgsProcessingException(tr(
        "This algorithm needs PyTorch, which the Python of this QGIS ({}) cannot import. Install it "
        "with: {} (or run 'make setup' in the plugin's checkout; see the README, 'Installing "
        "PyTorch').").format(sys.base_prefix, torch_install_hint()))
