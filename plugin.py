"""QGIS plugin class: it installs the translator and registers the Processing provider."""
import os

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication, QLocale, QSettings, QTranslator

from .algorithms.provider import TCSatMVSProvider

I18N = os.path.join(os.path.dirname(os.path.abspath(__file__)), "i18n")


def translation_file(locale: str):
    """``i18n/tcsatmvs_<locale>.qm`` for a QGIS locale ("zh_CN", "fr_FR", "fr"), or None."""
    for name in (locale, locale.split("_")[0]):
        path = os.path.join(I18N, f"tcsatmvs_{name}.qm")
        if name and os.path.isfile(path):
            return path
    return None


def install_translator():
    """Install the translator for QGIS's locale (``locale/userLocale``; the system's when unset)."""
    locale = str(QSettings().value("locale/userLocale", "") or QLocale.system().name())
    path = translation_file(locale)
    if path is None:
        return None
    translator = QTranslator()
    if not translator.load(path):
        return None
    QCoreApplication.installTranslator(translator)
    return translator


class TCSatMVSPlugin:
    """Registered by :func:`tcsatmvs.classFactory`."""

    def __init__(self, iface):
        self.iface = iface
        self.provider = None
        self.translator = install_translator()  # kept: Qt does not own it

    def initProcessing(self):  # noqa: N802 (QGIS API name)
        """Add the provider (called by qgis_process and by initGui)."""
        if self.provider is None:
            self.provider = TCSatMVSProvider()
            QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):  # noqa: N802
        self.initProcessing()

    def unload(self):
        if self.translator is not None:
            QCoreApplication.removeTranslator(self.translator)
            self.translator = None
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
