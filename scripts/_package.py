"""Import this checkout as the package ``tcsatmvs`` (the repository root is the plugin)."""
import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def import_package():
    """Register the checkout under the name ``tcsatmvs`` wherever it lies; return the module."""
    if "tcsatmvs" in sys.modules:
        return sys.modules["tcsatmvs"]
    spec = importlib.util.spec_from_file_location(
        "tcsatmvs", ROOT / "__init__.py", submodule_search_locations=[str(ROOT)])
    module = importlib.util.module_from_spec(spec)
    sys.modules["tcsatmvs"] = module
    spec.loader.exec_module(module)
    return module
