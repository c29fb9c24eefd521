"""Run inside QGIS Desktop: ``xvfb-run qgis --nologo --code tests/desktop_smoke.py``.

Checks that the plugin is loaded, that the Processing toolbox lists its algorithms under
"TC-SatMVS", saves a screenshot of the reconstruct-DSM dialog, writes what it found as JSON
to $TCSATMVS_SMOKE_OUT/result.json and leaves QGIS.  (Not collected by pytest: the test that
drives it is tests/test_desktop.py.)
"""
import json
import os
import traceback

from qgis.PyQt.QtCore import QTimer

OUT = os.environ.get("TCSATMVS_SMOKE_OUT", "/tmp")


def _finish(result):
    with open(os.path.join(OUT, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    os._exit(0)  # leave without quit dialogs


def _check():
    result = {"ok": False}
    try:
        import qgis.utils
        from qgis.core import QgsApplication

        result["plugin_loaded"] = "tcsatmvs" in qgis.utils.plugins
        provider = QgsApplication.processingRegistry().providerById("tcsatmvs")
        result["provider"] = provider.name() if provider else None
        result["algorithms"] = sorted(a.id() for a in provider.algorithms()) if provider else []
        # the toolbox tree: find the provider's node and its algorithms
        from qgis.PyQt.QtWidgets import QDockWidget
        from qgis.utils import iface

        toolbox = iface.mainWindow().findChild(QDockWidget, "ProcessingToolbox")
        result["toolbox_found"] = toolbox is not None
        if toolbox is not None:
            toolbox.setVisible(True)
            toolbox.searchBox.setText("TC-SatMVS")
            model = toolbox.algorithmTree.model()
            names = []

            def walk(parent):
                for r in range(model.rowCount(parent)):
                    idx = model.index(r, 0, parent)
                    names.append(model.data(idx))
                    walk(idx)
            walk(toolbox.algorithmTree.rootIndex())
            result["toolbox_entries"] = names
            toolbox.grab().save(os.path.join(OUT, "toolbox.png"))
        import processing

        dlg = processing.createAlgorithmDialog("tcsatmvs:reconstructdsm")
        dlg.resize(900, 720)
        dlg.show()

        def shoot():
            try:
                dlg.grab().save(os.path.join(OUT, "reconstructdsm_dialog.png"))
                result["dialog_title"] = dlg.windowTitle()
                result["ok"] = True
            except Exception:
                result["error"] = traceback.format_exc()
            _finish(result)
        QTimer.singleShot(1500, shoot)
    except Exception:
        result["error"] = traceback.format_exc()
        _finish(result)


QTimer.singleShot(2000, _check)
