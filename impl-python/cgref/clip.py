"""2D line clipping: spec/clip.md, one function per section, in the spec's operation order."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple, Optional

from .errors import invalid, out_of_range, degenerate
from .numerics import clamp, clamp_between

TOP, BOTTOM, RIGHT, LEFT = 8, 4, 2, 1

Point2 = tuple[float, float]


class Window(NamedTuple):
    """An axis-aligned rectangle, y up; also used for viewports."""

    xmin: float
    ymin: float
    xmax: float
    ymax: float


# spec/clip.md#validation

def validate_point(p: Point2, name: str = "point") -> None:
    if not (math.isfinite(p[0]) and math.isfinite(p[1])):
        raise invalid(f"{name} has a non-finite coordinate")


def validate_window(w: Window, name: str = "window") -> None:
    if not all(math.isfinite(v) for v in w):
        raise invalid(f"{name} has a non-finite bound")
    if w.xmin > w.xmax or w.ymin > w.ymax:
        raise invalid(f"{name} is inverted")


def clip_domain(p0: Point2, p1: Point2, w: Window) -> None:
    """The Liang-Barsky differences, from both ends, must be finite (spec/clip.md#clip-domain)."""
    x0, y0 = p0
    x1, y1 = p1
    for v in (x1 - x0, y1 - y0, x0 - w.xmin, w.xmax - x0, y0 - w.ymin, w.ymax - y0,
              x1 - w.xmin, w.xmax - x1, y1 - w.ymin, w.ymax - y1):
        if math.isinf(v):
            raise out_of_range("a coordinate difference overflows binary64")


def _validate_segment(p0: Point2, p1: Point2, w: Window) -> None:
    validate_point(p0, "p0")
    validate_point(p1, "p1")
    validate_window(w)


# spec/clip.md#outcode

def outcode(p: Point2, w: Window) -> int:
    validate_point(p)
    validate_window(w)
    x, y = p
    code = 0
    if y > w.ymax:
        code |= TOP
    elif y < w.ymin:
        code |= BOTTOM
    if x > w.xmax:
        code |= RIGHT
    elif x < w.xmin:
        code |= LEFT
    return code


# spec/clip.md#outcode-numbering

NUMBERINGS = ("spec", "lecture")


def renumber_outcode(code: int, numbering: str) -> int:
    """The spec's code in the slide's numbering (above 8, left 4, below 2, right 1) or as is."""
    if numbering == "spec":
        return code
    return ((code & TOP) | (2 if code & BOTTOM else 0) | (1 if code & RIGHT else 0)
            | (4 if code & LEFT else 0))


# spec/clip.md#cs-classify

def cs_classify(p0: Point2, p1: Point2, w: Window) -> str:
    c0 = outcode(p0, w)
    c1 = outcode(p1, w)
    if (c0 | c1) == 0:
        return "accept"
    if (c0 & c1) != 0:
        return "reject"
    return "clip"


# spec/clip.md#cohen-sutherland

@dataclass
class ClipStep:
    boundary: str
    endpoint: str
    point: Point2


@dataclass
class CohenSutherlandResult:
    accepted: bool
    p0: Optional[Point2]
    p1: Optional[Point2]
    steps: list[ClipStep] = field(default_factory=list)


CS_BOUNDARIES = (("top", TOP), ("left", LEFT), ("bottom", BOTTOM), ("right", RIGHT))


def cs_intersect(r: Point2, o: Point2, boundary: str, w: Window) -> Point2:
    """The intersection with a boundary line, from the endpoint r being replaced."""
    rx, ry = r
    ox, oy = o
    if boundary in ("top", "bottom"):
        yb = w.ymax if boundary == "top" else w.ymin
        t = (yb - ry) / (oy - ry)
        x = rx + t * (ox - rx)
        return (clamp_between(x, rx, ox), yb)
    xb = w.xmin if boundary == "left" else w.xmax
    t = (xb - rx) / (ox - rx)
    y = ry + t * (oy - ry)
    return (xb, clamp_between(y, ry, oy))


def cohen_sutherland(p0: Point2, p1: Point2, w: Window) -> CohenSutherlandResult:
    _validate_segment(p0, p1, w)
    clip_domain(p0, p1, w)
    steps: list[ClipStep] = []
    for boundary, bit in CS_BOUNDARIES:
        c0 = outcode(p0, w)
        c1 = outcode(p1, w)
        if (c0 | c1) == 0:
            return CohenSutherlandResult(True, p0, p1, steps)
        if (c0 & c1) != 0:
            return CohenSutherlandResult(False, None, None, steps)
        if c0 & bit:
            p0 = cs_intersect(p0, p1, boundary, w)
            steps.append(ClipStep(boundary, "p0", p0))
        elif c1 & bit:
            p1 = cs_intersect(p1, p0, boundary, w)
            steps.append(ClipStep(boundary, "p1", p1))
    # Both endpoints are inside now (spec/clip.md#cs-lemma).
    return CohenSutherlandResult(True, p0, p1, steps)


# spec/clip.md#lb-pq

LB_BOUNDARIES = ("left", "right", "bottom", "top")


def lb_pq(p0: Point2, p1: Point2, w: Window) -> list[tuple[float, float]]:
    _validate_segment(p0, p1, w)
    clip_domain(p0, p1, w)
    x0, y0 = p0
    x1, y1 = p1
    dx = x1 - x0
    dy = y1 - y0
    return [(-dx, x0 - w.xmin), (dx, w.xmax - x0), (-dy, y0 - w.ymin), (dy, w.ymax - y0)]


# spec/clip.md#lb-rule

@dataclass
class LbRuleResult:
    action: str
    t: Optional[float]


def lb_rule_step(p: float, q: float, t0: float, t1: float) -> LbRuleResult:
    """One boundary's rule against the current parameter interval [t0, t1]."""
    if p == 0:
        return LbRuleResult("reject" if q < 0 else "no_change", None)
    t = q / p
    if p < 0:
        if t > t1:
            return LbRuleResult("reject", t)
        if t > t0:
            return LbRuleResult("replace_v0", t)
        return LbRuleResult("no_change", t)
    if t < t0:
        return LbRuleResult("reject", t)
    if t < t1:
        return LbRuleResult("replace_v1", t)
    return LbRuleResult("no_change", t)


def lb_rule(p: float, q: float) -> LbRuleResult:
    if not (math.isfinite(p) and math.isfinite(q)):
        raise invalid("p and q must be finite")
    r = lb_rule_step(p, q, 0.0, 1.0)
    if r.t is not None and math.isinf(r.t):
        raise out_of_range("q/p overflows binary64")
    return r


# spec/clip.md#liang-barsky

@dataclass
class LiangBarskyResult:
    accepted: bool
    t0: Optional[float]
    t1: Optional[float]
    t0_boundary: Optional[str]
    t1_boundary: Optional[str]
    p0: Optional[Point2]
    p1: Optional[Point2]
    reject_boundary: Optional[str]


def lb_endpoint(original: Point2, boundary: Optional[str], t: float, p0: Point2, d: Point2,
                w: Window) -> Point2:
    """The clipped endpoint: the boundary coordinate exact, the other clamped into the window.

    An unclipped endpoint is clamped too: inside it comes back bit for bit, outside (t rounded
    to exactly 0 or 1) it lands on the border where the exact endpoint is."""
    if boundary is None:
        return (clamp(original[0], w.xmin, w.xmax), clamp(original[1], w.ymin, w.ymax))
    x0, y0 = p0
    dx, dy = d
    if boundary == "left":
        return (w.xmin, clamp(y0 + t * dy, w.ymin, w.ymax))
    if boundary == "right":
        return (w.xmax, clamp(y0 + t * dy, w.ymin, w.ymax))
    if boundary == "bottom":
        return (clamp(x0 + t * dx, w.xmin, w.xmax), w.ymin)
    return (clamp(x0 + t * dx, w.xmin, w.xmax), w.ymax)


def liang_barsky(p0: Point2, p1: Point2, w: Window) -> LiangBarskyResult:
    pq = lb_pq(p0, p1, w)  # validates and checks the clip domain
    d = (p1[0] - p0[0], p1[1] - p0[1])
    t0, t1 = 0.0, 1.0
    b0: Optional[str] = None
    b1: Optional[str] = None
    for boundary, (p, q) in zip(LB_BOUNDARIES, pq):
        r = lb_rule_step(p, q, t0, t1)
        if r.action == "reject":
            return LiangBarskyResult(False, None, None, None, None, None, None, boundary)
        if r.action == "replace_v0":
            t0, b0 = r.t, boundary
        elif r.action == "replace_v1":
            t1, b1 = r.t, boundary
    return LiangBarskyResult(True, t0, t1, b0, b1,
                             lb_endpoint(p0, b0, t0, p0, d, w),
                             lb_endpoint(p1, b1, t1, p0, d, w), None)


# spec/clip.md#window-to-viewport

def window_to_viewport(p: Point2, w: Window, v: Window) -> Point2:
    validate_point(p)
    validate_window(w)
    validate_window(v, "viewport")
    ww = w.xmax - w.xmin
    wh = w.ymax - w.ymin
    vw = v.xmax - v.xmin
    vh = v.ymax - v.ymin
    if any(math.isinf(s) for s in (ww, wh, vw, vh)):
        raise out_of_range("a window or viewport extent overflows binary64")
    if ww == 0 or wh == 0:
        raise degenerate("the window has zero width or height")
    sx = vw / ww
    sy = vh / wh
    ex = p[0] - w.xmin
    ey = p[1] - w.ymin
    mx = ex * sx
    my = ey * sy
    x = mx + v.xmin
    y = my + v.ymin
    if not all(math.isfinite(s) for s in (sx, sy, ex, ey, mx, my, x, y)):
        raise out_of_range("the mapped point overflows binary64")
    return (x, y)
