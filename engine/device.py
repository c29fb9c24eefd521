"""The torch device a computation runs on, chosen once from the user's word."""
from __future__ import annotations

from typing import Optional

from .errors import EngineError

DEVICES = ("auto", "cpu", "cuda")


def resolve_device(device: Optional[str]) -> str:
    """"auto" (or None, "") → "cuda" when torch sees a GPU, else "cpu"; "cpu", "cuda" and
    "cuda:N" as given. "cuda" without a GPU, an unknown name or a missing torch: EngineError."""
    try:
        import torch
    except ImportError as exc:
        raise EngineError("torch is not installed (see the README, 'Installing PyTorch')") from exc
    if device in (None, "", "auto"):
        return "cuda" if torch.cuda.is_available() else "cpu"
    if device == "cuda" and not torch.cuda.is_available():
        raise EngineError("device 'cuda' was asked for, but torch sees no CUDA GPU")
    if device not in ("cpu", "cuda") and not str(device).startswith("cuda:"):
        raise EngineError(f"device must be auto, cpu or cuda; got {device!r}")
    return device
