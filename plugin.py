"""QGIS plugin class: it only registers the Processing provider."""
from qgis.core import QgsApplication

from .algorithms.provider import TCSatMVSProvider


class TCSatMVSPlugin:
    """Registered by :func:`tcsatmvs.classFactory`."""

    def __init__(self, iface):
        self.iface = iface
        self.provider = None

    def initProcessing(self):  # noqa: N802 (QGIS API name)
        """Add the provider (called by qgis_process and by initGui)."""
        if self.provider is None:
            self.provider = TCSatMVSProvider()
            QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):  # noqa: N802
        self.initProcessing()

    def unload(self):
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
