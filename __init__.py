"""TC-SatMVS for QGIS: multi-view satellite DSMs from RPC images.

QGIS calls :func:`classFactory`; nothing here imports ``qgis`` at import time,
so ``tcsatmvs.engine`` stays importable headless.
"""


import glob
import os
import sys


def _use_checkout_venv() -> None:
    """Make the packages of a ``.venv`` made by ``make setup`` in this folder importable.

    QGIS runs its own Python; torch and laspy live in the checkout's venv (made with
    --system-site-packages, so it holds only what QGIS lacks).  Nothing happens where the
    folder has no venv (an installed zip): the algorithms then say what to install.
    """
    here = os.path.dirname(os.path.abspath(__file__))
    for site in glob.glob(os.path.join(here, ".venv", "lib", "python3*", "site-packages")):
        if site not in sys.path and os.path.basename(os.path.dirname(site)) == (
                f"python{sys.version_info.major}.{sys.version_info.minor}"):
            sys.path.append(site)


def classFactory(iface):  # noqa: N802 (QGIS API name)
    """QGIS entry point: return the plugin instance."""
    _use_checkout_venv()
    from .plugin import TCSatMVSPlugin

    return TCSatMVSPlugin(iface)
