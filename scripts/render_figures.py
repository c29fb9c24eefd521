"""Render the README's pictures: a DSM as the plugin styles it, and the accuracy report's plots.

``python scripts/render_figures.py --dsm demo_output/dsm.tif --report
demo_output/accuracy_report.html --out docs`` (after ``make demo``): the DSM is loaded into a
headless QGIS project, styled by the plugin's post-processor (terrain ramp plus a grouped
hillshade) and rendered; the report's first plots are copied out of the HTML.
"""
from __future__ import annotations

import argparse
import base64
import os
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _package import import_package  # noqa: E402


def render_dsm(dsm: str, out_png: str, size: int = 640) -> None:
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from qgis.core import (
        QgsApplication,
        QgsMapRendererParallelJob,
        QgsMapSettings,
        QgsProcessingContext,
        QgsProcessingFeedback,
        QgsProject,
        QgsRasterLayer,
    )
    from qgis.PyQt.QtCore import QSize
    from qgis.PyQt.QtGui import QColor

    app = QgsApplication([], False)
    app.initQgis()
    import_package()
    from tcsatmvs.algorithms.styles import DsmStyle

    project = QgsProject()
    layer = QgsRasterLayer(dsm, "DSM")
    project.addMapLayer(layer)
    ctx = QgsProcessingContext()
    ctx.setProject(project)
    DsmStyle().postProcessLayer(layer, ctx, QgsProcessingFeedback())
    layers = [n.layer() for n in project.layerTreeRoot().findLayers()]  # hillshade first (on top)
    settings = QgsMapSettings()
    settings.setLayers(layers)
    settings.setDestinationCrs(layer.crs())
    settings.setExtent(layer.extent())
    ratio = layer.height() / max(layer.width(), 1)
    settings.setOutputSize(QSize(size, int(size * ratio)))
    settings.setBackgroundColor(QColor(255, 255, 255))
    job = QgsMapRendererParallelJob(settings)
    job.start()
    job.waitForFinished()
    job.renderedImage().save(out_png)
    app.exitQgis()


def report_plots(html: str, out_dir: str, count: int = 2) -> list[str]:
    text = Path(html).read_text(encoding="utf-8")
    out = []
    for k, b64 in enumerate(re.findall(r"data:image/png;base64,([A-Za-z0-9+/=]+)", text)[:count]):
        path = os.path.join(out_dir, f"accuracy_report_plot_{k + 1}.png")
        Path(path).write_bytes(base64.b64decode(b64))
        out.append(path)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dsm", required=True)
    ap.add_argument("--report")
    ap.add_argument("--out", default="docs")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.report:
        for p in report_plots(args.report, args.out):
            print(p)
    out = os.path.join(args.out, "dsm_styled.png")
    render_dsm(args.dsm, out)
    print(out)


if __name__ == "__main__":
    main()
