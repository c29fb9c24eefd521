"""TC-SatMVS for QGIS: multi-view satellite DSMs from RPC images.

QGIS calls :func:`classFactory`; nothing here imports ``qgis`` at import time,
so ``tcsatmvs.engine`` stays importable headless.
"""


def classFactory(iface):  # noqa: N802 (QGIS API name)
    """QGIS entry point: return the plugin instance."""
    from .plugin import TCSatMVSPlugin

    return TCSatMVSPlugin(iface)
