"""Writers of RPC files: the 170-value WHU-TLC ``.rpc`` (forward and inverse polynomials)."""
from __future__ import annotations

from ..atomic import atomic_write_text
from .keys import FLOAT_KEYS, UNITS, WHU_KEYS
from .model import RPCModel
from .polynomial import SWAP_LP


def whu_tlc_text(model: RPCModel) -> str:
    """The 170-value WHU-TLC ``.rpc`` text (inverse fitted if absent)."""
    m = model.with_inverse(same_normalization=True)
    values = [getattr(m, k.lower()) for k in FLOAT_KEYS]
    lines = [f"{k}: {v!r} {u}" for k, v, u in zip(FLOAT_KEYS, values, UNITS)]
    inv = m.inverse.coefs[:, SWAP_LP]  # back to WHU-TLC's (L = line, P = sample)
    blocks = [m.line_num, m.line_den, m.samp_num, m.samp_den, inv[2], inv[3], inv[0], inv[1]]
    keys = iter(WHU_KEYS[10:])
    for block in blocks:
        lines += [f"{next(keys)}: {float(v)!r}" for v in block]
    return "\n".join(lines) + "\n"


def write_whu_tlc(model: RPCModel, path: str) -> None:
    """Write the WHU-TLC ``.rpc`` file atomically (temporary file, then rename)."""
    atomic_write_text(path, whu_tlc_text(model))
