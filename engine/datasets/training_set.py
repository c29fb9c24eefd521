"""A synthetic WHU-TLC training set of any size, in one call.

Scenes with consecutive seeds cycle through the terrain types; each is cut
into 384 x 768 crops with 5% overlap and deleted unless asked to be kept.
"""
from __future__ import annotations

import os
import shutil
import tempfile
from typing import Callable, Optional, Sequence

from ..synthetic import TERRAINS, make_scene
from .whu_tlc import export_whu_tlc


def make_training_set(root: str, seeds: Sequence[int], split: str = "train",
                      terrains: Sequence[str] = TERRAINS, size: tuple[int, int] = (1536, 1152),
                      views: int = 3, gsd: float = 2.1, keep_scenes: bool = False,
                      progress: Optional[Callable[[float, str], None]] = None,
                      realism="ideal") -> list[str]:
    """Generate one scene per seed (``realism`` as :func:`..synthetic.make_scene`'s) and export
    its crops into ``root/split``.

    Returns the names of all crops written.
    """
    names: list[str] = []
    scenes = os.path.join(root, "scenes")
    for k, seed in enumerate(seeds):
        terrain = terrains[k % len(terrains)]
        if progress:
            progress(k / max(len(seeds), 1), f"scene {seed} ({terrain})")
        if keep_scenes:
            os.makedirs(scenes, exist_ok=True)
            folder = os.path.join(scenes, f"s{seed:05d}_{terrain}")
            make_scene(folder, seed=seed, size=size, terrain=terrain, views=views, gsd=gsd, realism=realism)
            names += export_whu_tlc(folder, root, split=split)
        else:
            with tempfile.TemporaryDirectory(dir=root if os.path.isdir(root) else None) as tmp:
                folder = os.path.join(tmp, "scene")
                make_scene(folder, seed=seed, size=size, terrain=terrain, views=views, gsd=gsd, realism=realism)
                names += export_whu_tlc(folder, root, split=split)
                shutil.rmtree(folder, ignore_errors=True)
    if progress:
        progress(1.0, f"{len(names)} crops")
    return names
