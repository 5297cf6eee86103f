"""Argument handling shared by the clipping adapters: the segment and window of a
clip.cohen_sutherland / clip.liang_barsky call, and the {accepted, p0, p1} every one answers."""

from __future__ import annotations

import math

from protocol import PeerError, Unsupported, point, window

CLIP_OPS = ("clip.cohen_sutherland", "clip.liang_barsky")


def segment(args: dict):
    for k in ("p0", "p1", "window"):
        if k not in args:
            raise PeerError("invalid_argument", f"missing {k}")
    return point(args["p0"]), point(args["p1"]), window(args["window"])


def integers(*values: float) -> list[int]:
    """For integer APIs: finite integral values as ints; a fraction is not a question the
    library can be asked (unsupported); non-finite values go to the library as they are."""
    out = []
    for v in values:
        if math.isfinite(v) and v != int(v):
            raise Unsupported("the library takes integer coordinates only")
        out.append(int(v) if math.isfinite(v) else v)
    return out


def result(p0=None, p1=None) -> dict:
    if p0 is None:
        return {"accepted": False, "p0": None, "p1": None}
    return {"accepted": True, "p0": [float(p0[0]), float(p0[1])], "p1": [float(p1[0]), float(p1[1])]}
