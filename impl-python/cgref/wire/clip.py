"""Protocol bindings of the clip ops (spec/ops/clip.json)."""

from __future__ import annotations

from .. import clip
from .codec import number, optional_enum, point, window


def _outcode(p, w, a):
    """`numbering` is optional and checked after point and window (spec/clip.md#outcode-numbering)."""
    numbering = optional_enum(a, "numbering", clip.NUMBERINGS, "spec")
    return clip.renumber_outcode(clip.outcode(p, w), numbering)

OPS = {
    "clip.outcode": lambda a: _outcode(point(a, "point"), window(a, "window"), a),
    "clip.cs_classify": lambda a: clip.cs_classify(point(a, "p0"), point(a, "p1"), window(a, "window")),
    "clip.cohen_sutherland": lambda a: clip.cohen_sutherland(point(a, "p0"), point(a, "p1"), window(a, "window")),
    "clip.lb_pq": lambda a: clip.lb_pq(point(a, "p0"), point(a, "p1"), window(a, "window")),
    "clip.lb_rule": lambda a: clip.lb_rule(number(a, "p"), number(a, "q")),
    "clip.liang_barsky": lambda a: clip.liang_barsky(point(a, "p0"), point(a, "p1"), window(a, "window")),
    "clip.window_to_viewport": lambda a: clip.window_to_viewport(
        point(a, "point"), window(a, "window"), window(a, "viewport")),
}
