"""Extract the plugin's user-visible strings with pylupdate5 and compile them with lrelease.

Every string goes through one translation context, ``TCSatMVS`` (``BaseAlgorithm.tr``).  The
strings are collected from the source (``tr("...")`` calls and the algorithms' ``LABEL``,
``GROUP``, ``HELP`` and module-level ``*_HELP`` texts) and from the option tuples the enums show; they are written as
``QCoreApplication.translate("TCSatMVS", "...")`` calls into ``build/i18n/strings.py``, which
``pylupdate5`` turns into (or merges with) ``i18n/tcsatmvs_<locale>.ts`` — translations already
there are kept — and ``lrelease`` compiles to ``.qm``.  Usage: ``python scripts/translations.py``
(``make translations``); ``--list`` prints the source strings.
"""
from __future__ import annotations

import argparse
import ast
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CONTEXT = "TCSatMVS"
LOCALES = ("fr", "zh_CN")
#: module-level tuples whose items are enum options passed through tr()
OPTION_TUPLES = {"ADJUSTMENTS", "AGGREGATIONS", "ANCHORS", "CONVENTIONS", "CORRECTIONS", "DEM_HEIGHTS", "DEVICES",
                 "DIRECTIONS",
                 "FIGURE_LABELS", "GRIDS", "METHODS", "MODELS", "REALISMS", "RESAMPLING_LABELS", "TERRAINS",
                 "VERTICAL_DATUMS", "VERTICAL_LABELS"}


def _literal(node) -> str | None:
    """The text of a string literal node, else None (f-strings cannot be translated)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    return None


#: engine modules whose option tuples the algorithms show as they are (the engine's own names)
ENGINE_OPTION_MODULES = ("engine/fusion/rasterize.py",)


def source_strings() -> list[str]:
    """Every user-visible string of ``algorithms/`` (and the plugin), in first-seen order."""
    found: dict[str, None] = {}
    for path in sorted((ROOT / "algorithms").glob("*.py")) + [ROOT / m for m in ENGINE_OPTION_MODULES]:
        engine = path.parent.name != "algorithms"
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if engine and not isinstance(node, ast.Assign):
                continue
            if isinstance(node, ast.Call):
                f = node.func
                name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
                if name == "tr" and node.args and (s := _literal(node.args[0])) is not None:
                    found[s] = None
                if name == "translate" and len(node.args) == 2 and (s := _literal(node.args[1])):
                    found[s] = None
            elif isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
                target = node.targets[0].id
                if engine and target not in OPTION_TUPLES:
                    continue
                if (target in ("LABEL", "GROUP", "HELP") or target.endswith("_HELP")) and (s := _literal(node.value)):
                    found[s] = None
                elif target in OPTION_TUPLES and isinstance(node.value, ast.Tuple):
                    for el in node.value.elts:
                        if (s := _literal(el)) is not None:
                            found[s] = None
    return [s for s in found if s.strip()]


def run_tools() -> list[Path]:
    build = ROOT / "build" / "i18n"
    build.mkdir(parents=True, exist_ok=True)
    strings = build / "strings.py"
    lines = ["from qgis.PyQt.QtCore import QCoreApplication", ""]
    lines += [f"QCoreApplication.translate({CONTEXT!r}, {s!r})" for s in source_strings()]
    strings.write_text("\n".join(lines) + "\n", encoding="utf-8")
    ts = [ROOT / "i18n" / f"tcsatmvs_{loc}.ts" for loc in LOCALES]
    for tool in ("pylupdate5", "lrelease"):
        if shutil.which(tool) is None:
            raise SystemExit(f"error: {tool} not found (Debian: apt install pyqt5-dev-tools qttools5-dev-tools)")
    subprocess.run(["pylupdate5", "-noobsolete", str(strings), "-ts", *map(str, ts)], check=True)
    subprocess.run(["lrelease", "-silent", *map(str, ts)], check=True)
    return [p.with_suffix(".qm") for p in ts]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--list", action="store_true", help="print the source strings and stop")
    args = ap.parse_args()
    if args.list:
        for s in source_strings():
            print(repr(s))
        return
    for qm in run_tools():
        print(qm)


if __name__ == "__main__":
    sys.exit(main())
