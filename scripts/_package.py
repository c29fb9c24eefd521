"""Import this checkout as the package ``tcsatmvs`` (the repository root is the plugin): the
scripts' and benchmarks' door to the one helper, ``checkout.py``."""
import runpy
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
_CHECKOUT = runpy.run_path(str(ROOT / "checkout.py"))


def import_package():
    """Register the checkout under the name ``tcsatmvs`` wherever it lies; return the module."""
    return _CHECKOUT["register"]()


def preamble(root=ROOT) -> str:
    """Python source that registers ``root`` (a plugin folder) as ``tcsatmvs`` in a fresh interpreter."""
    return _CHECKOUT["preamble"](str(root))


def checkout_revision(rev: str, dest: Path) -> Path:
    """The files of commit ``rev`` of this repository written into the new folder ``dest`` (``git
    archive``): an earlier version to run beside this checkout as a benchmark's peer."""
    import subprocess

    dest.mkdir()
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev], capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive, check=True)
    return dest
