"""Exact-rational oracle for spec/clip.md.

Two layers, sharing no code with any reference implementation:

* **Exact geometry** (the truth): the closed window clipped against the parametric
  segment p0 + t (p1 - p0), t in [0, 1], in `fractions.Fraction`; exact outcodes; the
  kind of contact (`interior`, `single-point`, `along-edge`, `zero-length`, `outside`).
* **Spec-pipeline emulation**: the spec's pseudo-code evaluated with every pinned IEEE
  binary64 operation done exactly in Fraction and rounded once to the nearest double
  (`F64` below: round-to-nearest-even, overflow to infinity, IEEE signed-zero rules
  written out, since a Fraction has no signed zero). What any conforming implementation
  must return, bit for bit, error codes included.

`check_segment` ties the two together for one segment: the pipelines' accept/reject
against the exact answer (a *knife-edge* is where they differ), endpoint errors, and
the closed-window guarantee.

Measured (runner/tests/test_oracle_clip.py asserts the bounds; 120,000 family draws
plus every vector), with S the largest input magnitude and errors per coordinate:

* Liang-Barsky: accepted endpoints within 3.1 ulp(S) of the exact ones (bound used: 4),
  within 2.5 ulp(S) of the exact line.
* Cohen-Sutherland: within 2.7 ulp(S) of the exact *line* (bound 4), but its forward
  error is only bounded by 2.7 * kappa ulp(S), kappa = max(|dx|,|dy|) / min(|dx|,|dy|):
  each step recomputes the line through already rounded endpoints, so a segment nearly
  parallel to the boundary it is clipped against can be off by 1e15 ulp(S) along it.
* Knife-edges: every one found sits within 4 ulp(S) of a flip (moving the window edges
  by 4 ulp(S) flips the exact outcome). About 1 in 30 boundary-heavy draws for
  Cohen-Sutherland, 1 in 60 for Liang-Barsky; Cohen-Sutherland also has them on exact
  corner touches with non-dyadic t (integers, t = 1/3).
* Closed window: both pipelines' accepted endpoints are always in the window exactly.
  For Liang-Barsky that needs the clamp of an unclipped endpoint (spec/clip.md#lb-endpoint):
  t rounded to exactly 0 or 1 leaves the input endpoint outside, by up to 2 ulp(S) seen
  (about 0.6% of boundary-heavy draws) — see the `lb-unclipped-clamped` vectors.

Doubles are carried as Python floats (a float *is* a binary64 value); Python's float
arithmetic is never used to produce a result, only comparisons (which are exact) and
`math.copysign`/`math.isnan`/`math.isinf` to inspect values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Optional

from . import SpecError
from . import args as A
from .binary64 import fadd, fdiv, fmul, fneg, fsub, isfinite, round_fraction

ORACLE_NAME = "cgspec.oracle.clip (fractions.Fraction)"

TOP, BOTTOM, RIGHT, LEFT = 8, 4, 2, 1
BIT = {"top": TOP, "left": LEFT, "bottom": BOTTOM, "right": RIGHT}
CS_ORDER = ("top", "left", "bottom", "right")
LB_ORDER = ("left", "right", "bottom", "top")

NAN = float("nan")
INF = float("inf")


# ---------------------------------------------------------------------------------------
# Argument decoding (spec/numerics.md#numbers-in-json): JSON values -> doubles.
# ---------------------------------------------------------------------------------------

def _number(v: Any, what: str) -> float:
    return A.number(v, what)


def _get(args: Any, name: str) -> Any:
    return A.get(args, name)


def _finite(x: float, what: str) -> float:
    if not isfinite(x):
        raise SpecError("invalid_argument", f"{what} is not finite")
    return x


def decode_point(args: Any, name: str) -> tuple[float, float]:
    v = _get(args, name)
    if not isinstance(v, list) or len(v) != 2:
        raise SpecError("invalid_argument", f"{name}: a point is exactly two numbers")
    x, y = (_number(c, name) for c in v)
    return (_finite(x, name), _finite(y, name))        # validate_point


@dataclass(frozen=True)
class Win:
    xmin: float
    ymin: float
    xmax: float
    ymax: float


def decode_window(args: Any, name: str) -> Win:
    v = _get(args, name)
    if not isinstance(v, dict):
        raise SpecError("invalid_argument", f"{name}: a window is an object")
    vals = [_finite(_number(_get(v, k), f"{name}.{k}"), f"{name}.{k}")
            for k in ("xmin", "ymin", "xmax", "ymax")]
    w = Win(*vals)
    if not (w.xmin <= w.xmax and w.ymin <= w.ymax):
        raise SpecError("invalid_argument", f"{name} is inverted")
    return w


def decode_number(args: Any, name: str) -> float:
    return _finite(_number(_get(args, name), name), name)


# ---------------------------------------------------------------------------------------
# Spec-pipeline emulation (spec/clip.md), one pinned operation at a time.
# ---------------------------------------------------------------------------------------

def clamp(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else (hi if v > hi else v)


def clamp_between(v: float, a: float, b: float) -> float:
    return clamp(v, a, b) if a <= b else clamp(v, b, a)


def outcode_f(p: tuple[float, float], w: Win) -> int:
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


def clip_domain(p0, p1, w: Win) -> None:
    (x0, y0), (x1, y1) = p0, p1
    for v in (fsub(x1, x0), fsub(y1, y0), fsub(x0, w.xmin), fsub(w.xmax, x0),
              fsub(y0, w.ymin), fsub(w.ymax, y0), fsub(x1, w.xmin), fsub(w.xmax, x1),
              fsub(y1, w.ymin), fsub(w.ymax, y1)):
        if math.isinf(v):
            raise SpecError("out_of_range", "a clip-domain difference overflows")


# the slide's diagram, read directly (not by renumbering the spec's bits)
LECTURE_BITS = {"above": 8, "left": 4, "below": 2, "right": 1}


def lecture_outcode_f(p: tuple[float, float], w: Win) -> int:
    x, y = p
    return ((LECTURE_BITS["above"] if y > w.ymax else 0) | (LECTURE_BITS["below"] if y < w.ymin else 0)
            | (LECTURE_BITS["right"] if x > w.xmax else 0) | (LECTURE_BITS["left"] if x < w.xmin else 0))


def spec_outcode(args: Any) -> int:
    p = decode_point(args, "point")
    w = decode_window(args, "window")
    numbering = args.get("numbering", "spec") if isinstance(args, dict) else "spec"
    if numbering == "spec":
        return outcode_f(p, w)
    if numbering == "lecture":
        return lecture_outcode_f(p, w)
    raise SpecError("invalid_argument", "numbering")


def spec_cs_classify(args: Any) -> str:
    p0 = decode_point(args, "p0")
    p1 = decode_point(args, "p1")
    w = decode_window(args, "window")
    c0, c1 = outcode_f(p0, w), outcode_f(p1, w)
    if (c0 | c1) == 0:
        return "accept"
    if (c0 & c1) != 0:
        return "reject"
    return "clip"


def cs_intersect(r, o, boundary: str, w: Win) -> list[float]:
    (rx, ry), (ox, oy) = r, o
    if boundary in ("top", "bottom"):
        e = w.ymax if boundary == "top" else w.ymin
        t = fdiv(fsub(e, ry), fsub(oy, ry))
        x = fadd(rx, fmul(t, fsub(ox, rx)))
        return [clamp_between(x, rx, ox), e]
    e = w.xmin if boundary == "left" else w.xmax
    t = fdiv(fsub(e, rx), fsub(ox, rx))
    y = fadd(ry, fmul(t, fsub(oy, ry)))
    return [e, clamp_between(y, ry, oy)]


def cohen_sutherland_f(p0, p1, w: Win) -> dict:
    p0, p1 = list(p0), list(p1)
    steps: list[dict] = []
    for boundary in CS_ORDER:
        c0, c1 = outcode_f(p0, w), outcode_f(p1, w)
        if (c0 | c1) == 0:
            return {"accepted": True, "p0": p0, "p1": p1, "steps": steps}
        if (c0 & c1) != 0:
            return {"accepted": False, "p0": None, "p1": None, "steps": steps}
        bit = BIT[boundary]
        if c0 & bit:
            p0 = cs_intersect(p0, p1, boundary, w)
            steps.append({"boundary": boundary, "endpoint": "p0", "point": list(p0)})
        elif c1 & bit:
            p1 = cs_intersect(p1, p0, boundary, w)
            steps.append({"boundary": boundary, "endpoint": "p1", "point": list(p1)})
    return {"accepted": True, "p0": p0, "p1": p1, "steps": steps}


def spec_cohen_sutherland(args: Any) -> dict:
    p0 = decode_point(args, "p0")
    p1 = decode_point(args, "p1")
    w = decode_window(args, "window")
    clip_domain(p0, p1, w)
    return cohen_sutherland_f(p0, p1, w)


def lb_pq_f(p0, p1, w: Win) -> list[list[float]]:
    (x0, y0), (x1, y1) = p0, p1
    dx = fsub(x1, x0)
    dy = fsub(y1, y0)
    return [[fneg(dx), fsub(x0, w.xmin)],
            [dx, fsub(w.xmax, x0)],
            [fneg(dy), fsub(y0, w.ymin)],
            [dy, fsub(w.ymax, y0)]]


def spec_lb_pq(args: Any) -> list[list[float]]:
    p0 = decode_point(args, "p0")
    p1 = decode_point(args, "p1")
    w = decode_window(args, "window")
    clip_domain(p0, p1, w)
    return lb_pq_f(p0, p1, w)


def lb_rule_step(p: float, q: float, t0: float, t1: float) -> tuple[str, Optional[float]]:
    if p == 0:
        return ("reject", None) if q < 0 else ("no_change", None)
    t = fdiv(q, p)
    if p < 0:
        if t > t1:
            return ("reject", t)
        if t > t0:
            return ("replace_v0", t)
        return ("no_change", t)
    if t < t0:
        return ("reject", t)
    if t < t1:
        return ("replace_v1", t)
    return ("no_change", t)


def spec_lb_rule(args: Any) -> dict:
    p = decode_number(args, "p")
    q = decode_number(args, "q")
    action, t = lb_rule_step(p, q, 0.0, 1.0)
    if t is not None and math.isinf(t):
        raise SpecError("out_of_range", "q/p overflows")
    return {"action": action, "t": t}


def _lb_endpoint(original, boundary, t, x0, y0, dx, dy, w: Win) -> list[float]:
    if boundary is None:  # unclipped: the input, clamped (outside only when t rounded to 0 or 1)
        return [clamp(original[0], w.xmin, w.xmax), clamp(original[1], w.ymin, w.ymax)]
    if boundary in ("left", "right"):
        e = w.xmin if boundary == "left" else w.xmax
        return [e, clamp(fadd(y0, fmul(t, dy)), w.ymin, w.ymax)]
    e = w.ymin if boundary == "bottom" else w.ymax
    return [clamp(fadd(x0, fmul(t, dx)), w.xmin, w.xmax), e]


def liang_barsky_f(p0, p1, w: Win) -> dict:
    (x0, y0), (x1, y1) = p0, p1
    dx = fsub(x1, x0)
    dy = fsub(y1, y0)
    t0, t1, b0, b1 = 0.0, 1.0, None, None
    for boundary, (p, q) in zip(LB_ORDER, lb_pq_f(p0, p1, w)):
        action, t = lb_rule_step(p, q, t0, t1)
        if action == "reject":
            return {"accepted": False, "t0": None, "t1": None, "t0_boundary": None,
                    "t1_boundary": None, "p0": None, "p1": None, "reject_boundary": boundary}
        if action == "replace_v0":
            t0, b0 = t, boundary
        elif action == "replace_v1":
            t1, b1 = t, boundary
    return {"accepted": True, "t0": t0, "t1": t1, "t0_boundary": b0, "t1_boundary": b1,
            "p0": _lb_endpoint(p0, b0, t0, x0, y0, dx, dy, w),
            "p1": _lb_endpoint(p1, b1, t1, x0, y0, dx, dy, w),
            "reject_boundary": None}


def spec_liang_barsky(args: Any) -> dict:
    p0 = decode_point(args, "p0")
    p1 = decode_point(args, "p1")
    w = decode_window(args, "window")
    clip_domain(p0, p1, w)
    return liang_barsky_f(p0, p1, w)


def spec_window_to_viewport(args: Any) -> list[float]:
    p = decode_point(args, "point")
    w = decode_window(args, "window")
    v = decode_window(args, "viewport")
    ww, wh = fsub(w.xmax, w.xmin), fsub(w.ymax, w.ymin)
    vw, vh = fsub(v.xmax, v.xmin), fsub(v.ymax, v.ymin)
    if any(math.isinf(d) for d in (ww, wh, vw, vh)):
        raise SpecError("out_of_range", "a window or viewport size overflows")
    if ww == 0 or wh == 0:
        raise SpecError("degenerate", "zero-width or zero-height window")
    sx = fdiv(vw, ww)
    sy = fdiv(vh, wh)
    ux = fsub(p[0], w.xmin)
    mx = fmul(ux, sx)
    x = fadd(mx, v.xmin)
    uy = fsub(p[1], w.ymin)
    my = fmul(uy, sy)
    y = fadd(my, v.ymin)
    if not all(isfinite(i) for i in (sx, sy, ux, mx, x, uy, my, y)):
        raise SpecError("out_of_range", "an intermediate overflows")
    return [x, y]


SPEC_OPS = {
    "clip.outcode": spec_outcode,
    "clip.cs_classify": spec_cs_classify,
    "clip.cohen_sutherland": spec_cohen_sutherland,
    "clip.lb_pq": spec_lb_pq,
    "clip.lb_rule": spec_lb_rule,
    "clip.liang_barsky": spec_liang_barsky,
    "clip.window_to_viewport": spec_window_to_viewport,
}


def spec_call(op: str, args: Any) -> tuple[str, Any]:
    """("result", value) or ("error", code): what a conforming implementation replies."""
    try:
        return ("result", SPEC_OPS[op](args))
    except SpecError as e:
        return ("error", e.code)


# ---------------------------------------------------------------------------------------
# Exact geometry: the truth the pipelines approximate.
# ---------------------------------------------------------------------------------------

FPoint = tuple[Fraction, Fraction]


def _fr(p) -> FPoint:
    return (Fraction(p[0]), Fraction(p[1]))


def exact_outcode(p, w: Win) -> int:
    x, y = _fr(p)
    code = 0
    if y > Fraction(w.ymax):
        code |= TOP
    elif y < Fraction(w.ymin):
        code |= BOTTOM
    if x > Fraction(w.xmax):
        code |= RIGHT
    elif x < Fraction(w.xmin):
        code |= LEFT
    return code


@dataclass(frozen=True)
class ExactClip:
    """The exact clipped segment: P(t0), P(t1) with 0 <= t0 <= t1 <= 1, or rejected."""
    accepted: bool
    t0: Optional[Fraction] = None
    t1: Optional[Fraction] = None
    p0: Optional[FPoint] = None
    p1: Optional[FPoint] = None
    kind: str = "outside"      # outside | zero-length | single-point | along-edge | interior
    where: str = ""            # zero-length / single-point: inside | edge | corner | outside


def exact_clip_rect(p0, p1, xmin, ymin, xmax, ymax) -> Optional[tuple[Fraction, Fraction]]:
    """[t0, t1] = {t in [0,1] : p0 + t (p1 - p0) in the closed rectangle}, or None."""
    (x0, y0), (x1, y1) = _fr(p0), _fr(p1)
    xmin, ymin, xmax, ymax = (Fraction(v) for v in (xmin, ymin, xmax, ymax))
    if xmin > xmax or ymin > ymax:
        return None
    lo, hi = Fraction(0), Fraction(1)
    for p, q in ((x0 - x1, x0 - xmin), (x1 - x0, xmax - x0),
                 (y0 - y1, y0 - ymin), (y1 - y0, ymax - y0)):
        # t * p <= q
        if p == 0:
            if q < 0:
                return None
            continue
        t = q / p
        if p < 0:
            lo = max(lo, t)
        else:
            hi = min(hi, t)
    if lo > hi:
        return None
    return lo, hi


def _point_at(p0, p1, t: Fraction) -> FPoint:
    (x0, y0), (x1, y1) = _fr(p0), _fr(p1)
    return (x0 + t * (x1 - x0), y0 + t * (y1 - y0))


def _position(pt: FPoint, w: Win) -> str:
    x, y = pt
    xmin, ymin, xmax, ymax = (Fraction(v) for v in (w.xmin, w.ymin, w.xmax, w.ymax))
    if not (xmin <= x <= xmax and ymin <= y <= ymax):
        return "outside"
    on_x = x in (xmin, xmax)
    on_y = y in (ymin, ymax)
    if on_x and on_y:
        return "corner"
    if on_x or on_y:
        return "edge"
    return "inside"


def exact_clip(p0, p1, w: Win) -> ExactClip:
    r = exact_clip_rect(p0, p1, w.xmin, w.ymin, w.xmax, w.ymax)
    if _fr(p0) == _fr(p1):
        where = _position(_fr(p0), w)
        if r is None:
            return ExactClip(False, kind="zero-length", where="outside")
        P = _fr(p0)
        return ExactClip(True, r[0], r[1], P, P, kind="zero-length", where=where)
    if r is None:
        return ExactClip(False)
    t0, t1 = r
    P0, P1 = _point_at(p0, p1, t0), _point_at(p0, p1, t1)
    if t0 == t1:
        return ExactClip(True, t0, t1, P0, P1, kind="single-point", where=_position(P0, w))
    xs = {Fraction(w.xmin), Fraction(w.xmax)}
    ys = {Fraction(w.ymin), Fraction(w.ymax)}
    along = (P0[0] == P1[0] and P0[0] in xs) or (P0[1] == P1[1] and P0[1] in ys)
    return ExactClip(True, t0, t1, P0, P1, kind="along-edge" if along else "interior")


def round_point(P: FPoint) -> list[float]:
    return [round_fraction(P[0]), round_fraction(P[1])]


# ---------------------------------------------------------------------------------------
# Pipeline versus exact geometry, per segment.
# ---------------------------------------------------------------------------------------

def scale_of(p0, p1, w: Win) -> float:
    """The magnitude S against which endpoint errors are measured: the largest |value|
    among the inputs (coordinates and window edges)."""
    return max(abs(v) for v in (p0[0], p0[1], p1[0], p1[1], w.xmin, w.ymin, w.xmax, w.ymax))


def _ulp(s: float) -> Fraction:
    return Fraction(math.ulp(s)) if s != 0 else Fraction(math.ulp(0.0))


def _in_window_exact(pt, w: Win) -> bool:
    return (w.xmin <= pt[0] <= w.xmax) and (w.ymin <= pt[1] <= w.ymax)


KNIFE_SLACK_ULPS = 4


@dataclass
class PipelineCheck:
    op: str
    accepted: bool
    knife_edge: bool
    in_window: bool                 # accepted endpoints lie in the closed window, exactly
    err_ulps: Fraction              # max |pipeline - exact| coordinate error, in ulp(S)
    line_err_ulps: Fraction         # max distance (per axis) of endpoints from the exact line, in ulp(S)
    near_flip: bool                 # the exact outcome flips when the window moves by a few ulp(S)
    acceptable: Optional[dict]      # the exact outcome, for knife-edges


@dataclass
class SegmentCheck:
    exact: ExactClip
    scale: float
    cs: PipelineCheck
    lb: PipelineCheck


def _outcome_flips(p0, p1, w: Win, exact: ExactClip, slack: Fraction) -> bool:
    """Whether moving every window edge by `slack` (outwards for an exact reject,
    inwards for an exact accept) flips the exact outcome."""
    xmin, ymin, xmax, ymax = (Fraction(v) for v in (w.xmin, w.ymin, w.xmax, w.ymax))
    if exact.accepted:
        r = exact_clip_rect(p0, p1, xmin + slack, ymin + slack, xmax - slack, ymax - slack)
        return r is None
    r = exact_clip_rect(p0, p1, xmin - slack, ymin - slack, xmax + slack, ymax + slack)
    return r is not None


def _line_distance(pt: FPoint, p0, p1) -> Fraction:
    """Distance from pt to the exact line through p0, p1, measured along the axis the
    line is least parallel to (|cross| / max(|dx|, |dy|)): within sqrt(2) of the
    Euclidean distance, and exact."""
    (x0, y0), (x1, y1) = _fr(p0), _fr(p1)
    dx, dy = x1 - x0, y1 - y0
    m = max(abs(dx), abs(dy))
    if m == 0:
        return max(abs(pt[0] - x0), abs(pt[1] - y0))
    return abs((pt[0] - x0) * dy - (pt[1] - y0) * dx) / m


def _pipeline_check(op: str, res: dict, p0, p1, w: Win, exact: ExactClip,
                    scale: float) -> PipelineCheck:
    u = _ulp(scale)
    accepted = res["accepted"]
    knife = accepted != exact.accepted
    in_window = True
    err = Fraction(0)
    line_err = Fraction(0)
    if accepted:
        for key in ("p0", "p1"):
            pt = _fr(res[key])
            in_window = in_window and _in_window_exact(res[key], w)
            line_err = max(line_err, _line_distance(pt, p0, p1) / u)
            if exact.accepted:
                E = exact.p0 if key == "p0" else exact.p1
                err = max(err, abs(pt[0] - E[0]) / u, abs(pt[1] - E[1]) / u)
    near = _outcome_flips(p0, p1, w, exact, KNIFE_SLACK_ULPS * u) if knife else False
    acceptable = None
    if knife:
        if exact.accepted:
            acceptable = {"accepted": True, "p0": round_point(exact.p0), "p1": round_point(exact.p1)}
        else:
            acceptable = {"accepted": False}
    return PipelineCheck(op, accepted, knife, in_window, err, line_err, near, acceptable)


def near_outcome_flip(p0, p1, w: Win) -> bool:
    """Whether the exact accept/reject flips when the window's edges move by a few ulp(S):
    the inputs where one rounding may decide, whichever pipeline or direction is used."""
    p0 = (float(p0[0]), float(p0[1]))
    p1 = (float(p1[0]), float(p1[1]))
    exact = exact_clip(p0, p1, w)
    return _outcome_flips(p0, p1, w, exact, KNIFE_SLACK_ULPS * _ulp(scale_of(p0, p1, w)))


def check_segment(p0, p1, w: Win) -> SegmentCheck:
    """Run both clipping pipelines on finite inputs and compare them with the exact
    geometry. Raises SpecError("out_of_range") outside the clip domain."""
    p0 = (float(p0[0]), float(p0[1]))
    p1 = (float(p1[0]), float(p1[1]))
    clip_domain(p0, p1, w)
    exact = exact_clip(p0, p1, w)
    s = scale_of(p0, p1, w)
    cs = cohen_sutherland_f(p0, p1, w)
    lb = liang_barsky_f(p0, p1, w)
    return SegmentCheck(exact, s,
                        _pipeline_check("clip.cohen_sutherland", cs, p0, p1, w, exact, s),
                        _pipeline_check("clip.liang_barsky", lb, p0, p1, w, exact, s))
