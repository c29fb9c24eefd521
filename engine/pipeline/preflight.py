"""What a run checks before any work starts: its outputs can be written, the packages it needs
import, its numbers are in range. A long run should not fail at its end on what was wrong at its
start; each error names the file, folder, package or parameter."""
from __future__ import annotations

from typing import Optional, Sequence

from ..atomic import check_writable
from ..errors import PipelineError
from ..requirements import require


def preflight(files: Sequence[tuple[str, Optional[str]]] = (), folders: Sequence[tuple[str, Optional[str]]] = (),
              torch: bool = True, resolution: Optional[float] = None) -> None:
    """Check a run before it starts.

    Args:
        files: (what, path) of every output file (None = not asked for); the "point cloud"
            among them needs laspy, a name ending in .las or .laz, and lazrs for LAZ.
        folders: (what, path) of every output folder.
        torch: the run matches or median-filters height maps (PyTorch).
        resolution: the DSM cell (m), None = the default; else it must be positive.
    """
    if resolution is not None and not resolution > 0:
        raise PipelineError(f"the DSM resolution must be a positive number of metres, got {resolution!r}")
    if torch:
        require("torch")
    for what, path in files:
        if path and what == "point cloud":
            require("laspy", f"the {what} ({path})")
            from ..fusion.las import check_points_path

            check_points_path(path, what)
    for what, path in files:
        if path:
            check_writable(path, what)
    for what, path in folders:
        if path:
            check_writable(path, what, folder=True)
