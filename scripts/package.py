"""Build ``dist/tcsatmvs-<version>.zip`` as the QGIS plugin repository wants it.

One top folder ``tcsatmvs/`` with ``metadata.txt``, ``__init__.py``, ``plugin.py``, ``checkout.py`` (what
a dask worker registers the plugin with), ``LICENSE``,
``icon.png``, ``README.md``, ``requirements.txt``, the code (``algorithms/``, ``engine/``), the
weights (``models/``), the compiled translations (``i18n/*.qm``) and the files the README links
to or shows (``docs/*.md`` and its pictures), so that the README reads whole inside the plugin;
no tests, benchmarks, scripts, caches, virtual environments or build files.  Usage: ``python scripts/package.py``
(prints the zip's path); ``--out DIR`` for another folder.
"""
from __future__ import annotations

import argparse
import configparser
import os
import re
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TOP_FILES = ("metadata.txt", "__init__.py", "plugin.py", "checkout.py", "LICENSE", "icon.png", "README.md",
             "requirements.txt")
CODE_DIRS = ("algorithms", "engine", "models", "i18n")
#: what may travel inside the code folders
SUFFIXES = {"algorithms": {".py"}, "engine": {".py"}, "models": {".pt", ".md", ".json"}, "i18n": {".qm", ".md"}}


def version() -> str:
    cfg = configparser.ConfigParser()
    cfg.read(ROOT / "metadata.txt", encoding="utf-8")
    return cfg["general"]["version"]


def readme_links() -> list[Path]:
    """The files in this checkout that README.md links to or shows (relative Markdown links)."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    targets = {t.split("#")[0] for t in re.findall(r"\]\(([^)\s]+)\)", text)}
    return sorted(Path(t) for t in targets if t and "://" not in t and (ROOT / t).is_file())


def plugin_files() -> list[Path]:
    """Paths relative to the repository root, sorted."""
    out = [Path(f) for f in TOP_FILES if (ROOT / f).is_file()]
    out += [p for p in readme_links() if p not in out]
    for d in CODE_DIRS:
        for folder, dirs, files in os.walk(ROOT / d):
            dirs[:] = sorted(x for x in dirs if x != "__pycache__" and not x.startswith("."))
            for f in sorted(files):
                p = Path(folder) / f
                if p.suffix in SUFFIXES[d] and not f.startswith("."):
                    out.append(p.relative_to(ROOT))
    return sorted(set(out))


def build(out_dir: Path) -> Path:
    missing = [f for f in ("metadata.txt", "__init__.py", "LICENSE") if not (ROOT / f).is_file()]
    if missing:
        raise SystemExit(f"error: {', '.join(missing)} missing from {ROOT}")
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / f"tcsatmvs-{version()}.zip"
    tmp = target.with_suffix(".zip.part")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for rel in plugin_files():
            z.write(ROOT / rel, f"tcsatmvs/{rel.as_posix()}")
    os.replace(tmp, target)
    return target


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "dist"))
    args = ap.parse_args()
    print(build(Path(args.out)))


if __name__ == "__main__":
    sys.exit(main())
