"""The WHU-TLC dataset format (ZY-3 tri-view), read and written exactly.

Crop layout (as the SatMVS code reads it)::

    ROOT/{train,test}/image/{0,1,2}/NAME.png     8-bit images, 384 x 768 (H x W)
    ROOT/{train,test}/rpc/{0,1,2}/NAME.rpc       170-value RPC text (forward + inverse)
    ROOT/{train,test}/height/{0,1,2}/NAME.pfm    float32 height maps (invalid = -999)

The SatMVS reader's default reference view is folder 2, and the exporter
writes the nadir view there.  Heights are ellipsoidal metres; pixel
convention RPC native ((0, 0) = centre of the top-left pixel).

Full scenes (the WHU-TLC test scenes: 5120 x 5120 images with ``.rpc`` and a
DSM) are written as ``NAME_{v}.tif`` + ``NAME_{v}.rpc`` + ``NAME_dsm.tif``.
"""
from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from ..atomic import atomic_output
from ..errors import DatasetError
from ..geotiff import write_png
from ..rpc import RPCModel, write_whu_tlc
from ..rpc.windows import crop_windows
from .pfm import read_pfm, write_pfm

CROP_HW = (384, 768)
INVALID = -999.0
IMAGE_EXT = ".png"




# ------------------------------------------------------------------ reading
def list_samples(root: str, split: str = "train", views: Sequence[int] = (0, 1, 2)) -> list[str]:
    """Names present in every view folder of ``root/split``, sorted."""
    base = Path(root) / split
    if not (base / "image").is_dir():
        raise DatasetError(f"{base}: no image/ folder (expected the WHU-TLC layout "
                           "image/{v}/NAME.png, rpc/{v}/NAME.rpc, height/{v}/NAME.pfm)")
    names = None
    for v in views:
        folder = base / "image" / str(v)
        if not folder.is_dir():
            raise DatasetError(f"{folder}: view folder missing")
        here = {p.stem for p in folder.glob(f"*{IMAGE_EXT}")}
        names = here if names is None else names & here
    return sorted(names or [])


def read_image(path: str) -> np.ndarray:
    """(rows, cols) float32 grey image (an RGB PNG is averaged)."""
    from osgeo import gdal

    gdal.UseExceptions()
    try:
        a = gdal.Open(str(path)).ReadAsArray().astype(np.float32)
    except RuntimeError as exc:
        raise DatasetError(f"{path}: cannot read image ({str(exc).strip()})") from exc
    return a.mean(axis=0) if a.ndim == 3 else a


def standardize(img: np.ndarray) -> np.ndarray:
    """Per-image standardisation (zero mean, unit variance), as MVSNet does."""
    return ((img - img.mean()) / (img.std() + 1e-8)).astype(np.float32)


def rpc_to_vector(rpc: RPCModel) -> np.ndarray:
    """(90,) float64: the ten offsets/scales then line/samp num/den (WHU-TLC order)."""
    head = [rpc.line_off, rpc.samp_off, rpc.lat_off, rpc.long_off, rpc.height_off,
            rpc.line_scale, rpc.samp_scale, rpc.lat_scale, rpc.long_scale, rpc.height_scale]
    return np.concatenate([head, rpc.line_num, rpc.line_den, rpc.samp_num, rpc.samp_den])


def rpc_from_vector(v: Sequence[float], source: str = "<vector>") -> RPCModel:
    v = np.asarray(v, dtype=np.float64)
    keys = ("line_off", "samp_off", "lat_off", "long_off", "height_off", "line_scale",
            "samp_scale", "lat_scale", "long_scale", "height_scale")
    return RPCModel(**dict(zip(keys, v[:10])), line_num=v[10:30], line_den=v[30:50],
                    samp_num=v[50:70], samp_den=v[70:90], source=source)


def downsample_nearest(a: np.ndarray, factor: int) -> np.ndarray:
    """Nearest-neighbour 1/factor: pixel i of the result takes pixel factor·i."""
    return a[::factor, ::factor]


def _torch_dataset_base():
    try:
        from torch.utils.data import Dataset
    except ImportError:  # the reader functions above work without torch
        return object
    return Dataset


class WHUTLCDataset(_torch_dataset_base()):
    """A torch ``Dataset`` over a WHU-TLC-format folder.

    Each item is a dict:
        ``images``: (V, 1, H, W) float32, standardised per image, reference first;
        ``rpcs``: (V, 90) float64 RPC vectors (:func:`rpc_from_vector`);
        ``height``: {"stage1": (H/4, W/4), "stage2": (H/2, W/2), "full": (H, W)} float32,
        ``mask``: the same keys, bool (valid and inside the height range);
        ``height_range``: (2,) float64, HEIGHT_OFF ± HEIGHT_SCALE of the reference RPC;
        ``name``: the sample name.
    """

    def __init__(self, root: str, split: str = "train", ref_view: int = 2,
                 src_views: Optional[Sequence[int]] = None, augment=None) -> None:
        self.root = Path(root)
        self.split = split
        self.ref_view = int(ref_view)
        image_root = self.root / split / "image"
        if not image_root.is_dir():
            raise DatasetError(f"{self.root / split}: no image/ folder (expected the WHU-TLC layout "
                               "image/{v}/NAME.png, rpc/{v}/NAME.rpc, height/{v}/NAME.pfm)")
        all_views = sorted(int(p.name) for p in image_root.glob("*") if p.is_dir() and p.name.isdigit())
        self.src_views = list(src_views) if src_views is not None else \
            [v for v in all_views if v != self.ref_view]
        self.views = [self.ref_view] + self.src_views
        if len(self.views) < 2:
            raise DatasetError(f"{self.root / split}: need a reference and at least one source view")
        self.names = list_samples(str(root), split, self.views)
        if not self.names:
            raise DatasetError(f"{self.root / split}: no sample present in every view folder")
        self.augment = augment

    def __len__(self) -> int:
        return len(self.names)

    def paths(self, name: str, view: int) -> tuple[Path, Path, Path]:
        base = self.root / self.split
        return (base / "image" / str(view) / f"{name}{IMAGE_EXT}",
                base / "rpc" / str(view) / f"{name}.rpc",
                base / "height" / str(view) / f"{name}.pfm")

    def __getitem__(self, index: int) -> dict:
        import torch

        name = self.names[index]
        images, rpcs = [], []
        height = None
        for k, v in enumerate(self.views):
            img_path, rpc_path, h_path = self.paths(name, v)
            img = read_image(str(img_path))
            if self.augment is not None:
                img = self.augment(img, k)
            images.append(standardize(img))
            rpcs.append(rpc_to_vector(RPCModel.from_file(str(rpc_path))))
            if k == 0:
                ref_rpc = RPCModel.from_file(str(rpc_path))
                if not h_path.exists():
                    raise DatasetError(f"{h_path}: reference height map missing")
                height = read_pfm(str(h_path))
        lo, hi = ref_rpc.height_range
        mask = np.isfinite(height) & (height != INVALID) & (height >= lo) & (height <= hi)
        heights = {"full": height, "stage2": downsample_nearest(height, 2),
                   "stage1": downsample_nearest(height, 4)}
        masks = {"full": mask, "stage2": downsample_nearest(mask, 2), "stage1": downsample_nearest(mask, 4)}
        return {
            "images": torch.from_numpy(np.stack(images)[:, None]),
            "rpcs": torch.from_numpy(np.stack(rpcs)),
            "height": {k: torch.from_numpy(np.ascontiguousarray(a)) for k, a in heights.items()},
            "mask": {k: torch.from_numpy(np.ascontiguousarray(a)) for k, a in masks.items()},
            "height_range": torch.tensor([lo, hi], dtype=torch.float64),
            "name": name,
        }


# ------------------------------------------------------------------ writing
def _to_8bit(img: np.ndarray, lo: float, hi: float) -> np.ndarray:
    return np.clip(np.round((img.astype(np.float64) - lo) / max(hi - lo, 1e-6) * 255), 0, 255).astype(np.uint8)


def _load_scene(scene_dir: str):
    from osgeo import gdal

    scene_dir = Path(scene_dir)
    meta_path = scene_dir / "scene.json"
    if not meta_path.exists():
        raise DatasetError(f"{scene_dir}: no scene.json (not a synthetic scene folder)")
    meta = json.loads(meta_path.read_text())
    views = []
    for v in meta["view"]:
        img = gdal.Open(str(scene_dir / v["file"])).ReadAsArray()
        hgt = gdal.Open(str(scene_dir / v["height_map"])).ReadAsArray()
        # a realistic scene's views carry RPCs that point off their cameras: the samples get the
        # true camera's, as WHU-TLC's RPCs are calibrated to sub-pixel reprojection (and as the
        # pipeline orients the views before matching)
        rpc = (RPCModel.from_gdal_metadata(v["true_rpc"], source=v["file"]) if "true_rpc" in v
               else RPCModel.from_file(str(scene_dir / v["file"])))
        views.append((img, hgt, rpc))
    return meta, views


def folder_order(n_views: int, nadir: int) -> list[int]:
    """WHU-TLC folder of each scene view: the nadir view goes to folder 2 (SatMVS's reference)."""
    if n_views != 3:
        return list(range(n_views))
    others = [v for v in range(3) if v != nadir]
    order = [0] * 3
    order[nadir] = 2
    order[others[0]], order[others[1]] = 0, 1
    return order


def export_whu_tlc(scene_dir: str, out_root: str, split: str = "train", crop_hw=CROP_HW,
                   overlap: float = 0.05, prefix: Optional[str] = None) -> list[str]:
    """Cut a synthetic scene into WHU-TLC crops (5% overlap) and return the names written.

    The crop windows tile the nadir view; in each other view the window of the
    same size is centred on the projection of the window's centre at its
    median ground-truth height (kept inside the image).  Every crop carries
    its own cropped 170-value RPC and its height map (invalid = -999); a realistic scene's
    crops carry their true cameras' RPCs (``scene.json``'s ``true_rpc``), not the biased ones.
    """
    meta, views = _load_scene(scene_dir)
    nadir = int(meta["nadir_view"])
    order = folder_order(len(views), nadir)
    prefix = prefix if prefix is not None else f"s{meta['seed']:05d}_{meta['terrain'][:3]}"
    ch, cw = crop_hw
    base = Path(out_root) / split
    for kind in ("image", "rpc", "height"):
        for f in order:
            (base / kind / str(f)).mkdir(parents=True, exist_ok=True)
    stretch = [np.percentile(img, (0.1, 99.9)) for img, _, _ in views]
    ref_img, ref_h, ref_rpc = views[nadir]
    H, W = ref_img.shape
    if H < ch or W < cw:
        raise DatasetError(f"{scene_dir}: the {W} x {H} px views are smaller than the crop ({cw} x {ch} px)")
    names = []
    for bi, r0 in enumerate(crop_windows(H, ch, overlap)):
        for bj, c0 in enumerate(crop_windows(W, cw, overlap)):
            window_h = ref_h[r0:r0 + ch, c0:c0 + cw]
            valid = window_h > meta["nodata"]
            h_mid = float(np.median(window_h[valid])) if valid.any() else ref_rpc.height_off
            lon, lat = ref_rpc.localize(c0 + (cw - 1) / 2, r0 + (ch - 1) / 2, h_mid)
            name = f"{prefix}_{bi:03d}_{bj:03d}"
            for v, (img, hgt, rpc) in enumerate(views):
                if v == nadir:
                    vr0, vc0 = r0, c0
                else:
                    cc, rr = rpc.project(lon, lat, h_mid)
                    vh, vw = img.shape
                    vc0 = int(np.clip(round(float(cc) - (cw - 1) / 2), 0, vw - cw))
                    vr0 = int(np.clip(round(float(rr) - (ch - 1) / 2), 0, vh - ch))
                f = order[v]
                crop = img[vr0:vr0 + ch, vc0:vc0 + cw]
                write_png(str(base / "image" / str(f) / f"{name}{IMAGE_EXT}"), _to_8bit(crop, *stretch[v]))
                write_whu_tlc(rpc.crop(vc0, vr0, cw, ch), str(base / "rpc" / str(f) / f"{name}.rpc"))
                hcrop = hgt[vr0:vr0 + ch, vc0:vc0 + cw]
                write_pfm(str(base / "height" / str(f) / f"{name}.pfm"),
                          np.where(hcrop > meta["nodata"], hcrop, INVALID).astype(np.float32))
            names.append(name)
    return names


def export_full_scene(scene_dir: str, out_dir: str, name: Optional[str] = None) -> list[str]:
    """A synthetic scene as a WHU-TLC full scene: ``NAME_{v}.tif`` + ``.rpc`` + ``NAME_dsm.tif``."""
    meta, views = _load_scene(scene_dir)
    order = folder_order(len(views), int(meta["nadir_view"]))
    name = name or f"s{meta['seed']:05d}"
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for v, info in enumerate(meta["view"]):
        f = order[v]
        tif = out / f"{name}_{f}.tif"
        with atomic_output(str(tif)) as tmp:
            shutil.copyfile(Path(scene_dir) / info["file"], tmp)
        write_whu_tlc(views[v][2], str(out / f"{name}_{f}.rpc"))
        written += [str(tif), str(out / f"{name}_{f}.rpc")]
    dsm = out / f"{name}_dsm.tif"
    with atomic_output(str(dsm)) as tmp:
        shutil.copyfile(Path(scene_dir) / meta["files"]["dsm"], tmp)
    return written + [str(dsm)]


def read_full_scene(folder: str, name: str) -> tuple[list[tuple[str, RPCModel]], Optional[str]]:
    """Views (image path, RPC from its ``.rpc``) and the DSM path of a WHU-TLC full scene."""
    folder = Path(folder)
    views = []
    for tif in sorted(folder.glob(f"{name}_[0-9]*.tif")):
        rpc_path = tif.with_suffix(".rpc")
        if not rpc_path.exists():
            raise DatasetError(f"{tif}: no RPC file {rpc_path.name} beside it")
        rpc = RPCModel.from_file(str(rpc_path))
        from osgeo import gdal

        ds = gdal.Open(str(tif))
        rpc.image_size = (ds.RasterXSize, ds.RasterYSize)
        views.append((str(tif), rpc))
    if not views:
        raise DatasetError(f"{folder}: no {name}_<v>.tif views")
    dsm = folder / f"{name}_dsm.tif"
    return views, (str(dsm) if dsm.exists() else None)
