"""Physical sensor models (used to fit RPCs to known geometry)."""
from .pushbroom import PushbroomCamera

__all__ = ["PushbroomCamera"]
