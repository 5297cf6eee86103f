"""Tests of the exact-rational clip oracle (cgspec.oracle.clip) itself.

- the IEEE binary64 emulation against the machine's own float arithmetic;
- the exact geometry on examples worked by hand, and its properties (hypothesis), with
  an independent segment-rectangle intersection test for accept/reject;
- the spec-pipeline emulation against the exact geometry: the closed-window guarantee,
  endpoint error bounds, and that every knife-edge sits within a few ulps of a flip.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction as F

import pytest
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from cgspec.oracle import clip as o
from cgspec.oracle.clip import Win
from cgspec.vectors import clip as gen

MAX = 1.7976931348623157e308
TINY = 5e-324
u = 2.0 ** -52


def same(a: float, b: float) -> bool:
    """Bit-level equality of doubles (any NaN equals any NaN)."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)


# =======================================================================================
# IEEE emulation
# =======================================================================================

SPECIAL = [0.0, -0.0, TINY, -TINY, 3 * TINY, 2.2250738585072014e-308, -2.2250738585072014e-308,
           2.225073858507201e-308, MAX, -MAX, 2.0 ** 1023, 2.0 ** 970, 1.0, -1.0, 0.5, 3.0, 1 + u,
           1 - u / 2, 1e300, -1e300, 1e-300, math.inf, -math.inf, math.nan]
operands = st.one_of(st.floats(width=64, allow_nan=True, allow_infinity=True, allow_subnormal=True),
                     st.sampled_from(SPECIAL))


def _hw_div(a: float, b: float) -> float:
    try:
        return a / b
    except ZeroDivisionError:       # Python raises where IEEE gives inf or NaN
        if math.isnan(a) or a == 0:
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)


@settings(max_examples=3000)
@given(operands, operands)
def test_add_sub_match_hardware(a, b):
    assert same(o.fadd(a, b), a + b)
    assert same(o.fsub(a, b), a - b)


@settings(max_examples=3000)
@given(operands, operands)
def test_mul_div_match_hardware(a, b):
    assert same(o.fmul(a, b), a * b)
    assert same(o.fdiv(a, b), _hw_div(a, b))


@given(operands)
def test_neg_flips_the_sign_bit(a):
    assert same(o.fneg(a), -a)


def test_random_bit_patterns_match_hardware():
    import struct
    rng = random.Random(20240613)
    for _ in range(20000):
        a, b = (struct.unpack("<d", struct.pack("<Q", rng.getrandbits(64)))[0] for _ in range(2))
        assert same(o.fadd(a, b), a + b) and same(o.fsub(a, b), a - b)
        assert same(o.fmul(a, b), a * b) and same(o.fdiv(a, b), _hw_div(a, b))


@pytest.mark.parametrize("f, a, b, want", [
    (o.fadd, 0.0, -0.0, 0.0), (o.fadd, -0.0, -0.0, -0.0), (o.fadd, -0.0, 0.0, 0.0),
    (o.fadd, 1.0, -1.0, 0.0), (o.fadd, -1.0, 1.0, 0.0),
    (o.fsub, -0.0, 0.0, -0.0), (o.fsub, 0.0, 0.0, 0.0), (o.fsub, -0.0, -0.0, 0.0), (o.fsub, 5.0, 5.0, 0.0),
    (o.fmul, -0.0, 2.0, -0.0), (o.fmul, -3.0, 0.0, -0.0), (o.fmul, -0.0, -0.0, 0.0),
    (o.fmul, -TINY, 0.5, -0.0),                   # underflow keeps the sign (a tie, to even 0)
    (o.fmul, TINY, 1.5, 2 * TINY),                # 1.5 d: tie between d and 2d, even is 2d
    (o.fdiv, 0.0, -2.0, -0.0), (o.fdiv, -0.0, -2.0, 0.0), (o.fdiv, TINY, -2.0, -0.0),
    (o.fdiv, 1.0, TINY, math.inf), (o.fdiv, -1.0, TINY, -math.inf), (o.fdiv, 1.0, -0.0, -math.inf),
    (o.fadd, MAX, 2.0 ** 970, math.inf),          # exactly the rounding midpoint: ties to even = overflow
    (o.fadd, MAX, 2.0 ** 969, MAX),
    (o.fsub, -MAX, 2.0 ** 970, -math.inf),
    (o.fadd, 1.0, 2.0 ** -53, 1.0),               # tie, to even
    (o.fadd, 1.0 + u, 2.0 ** -53, 1.0 + 2 * u),   # tie, to even (upwards)
    (o.fadd, math.inf, -math.inf, math.nan), (o.fmul, math.inf, 0.0, math.nan),
])
def test_worked_ieee_examples(f, a, b, want):
    assert same(f(a, b), want)


def test_round_fraction_ties_and_limits():
    assert same(o.round_fraction(F(1, 2 ** 1075)), 0.0)            # half of d: tie to even 0
    assert same(o.round_fraction(-F(1, 2 ** 1075)), -0.0)
    assert same(o.round_fraction(F(3, 2 ** 1075)), 2 * TINY)
    assert same(o.round_fraction(F(MAX) + F(2 ** 970)), math.inf)
    assert same(o.round_fraction(F(MAX) + F(2 ** 970) - F(1, 10 ** 30)), MAX)
    assert same(o.round_fraction(F(1, 3)), 1 / 3)


# =======================================================================================
# Exact geometry: examples worked by hand
# =======================================================================================

W = Win(1.0, 2.0, 9.0, 6.0)
C4 = Win(0.0, 0.0, 4.0, 4.0)


@pytest.mark.parametrize("p0, p1, w, t0, t1, P0, P1, kind, where", [
    # crosses left (t = 6/16) and top (t = 12/24): P(3/8) = (1, 3), P(1/2) = (3, 6)
    ((-5, -6), (11, 18), W, F(3, 8), F(1, 2), (1, 3), (3, 6), "interior", ""),
    # through the corner (1, 6) only, at t = 1/2
    ((0, 5), (2, 7), W, F(1, 2), F(1, 2), (1, 6), (1, 6), "single-point", "corner"),
    # endpoint on the top edge, the rest above: t = 0 only
    ((5, 6), (7, 8), W, F(0), F(0), (5, 6), (5, 6), "single-point", "edge"),
    # along the top edge from x = -3 to 5: enters at t = 4/8
    ((-3, 6), (5, 6), W, F(1, 2), F(1), (1, 6), (5, 6), "along-edge", ""),
    # along the bottom edge sticking out both sides: t in [4/16, 12/16]
    ((-3, 2), (13, 2), W, F(1, 4), F(3, 4), (1, 2), (9, 2), "along-edge", ""),
    ((9, 6), (9, 6), W, F(0), F(1), (9, 6), (9, 6), "zero-length", "corner"),
    ((5, 2), (5, 2), W, F(0), F(1), (5, 2), (5, 2), "zero-length", "edge"),
    ((4, 4), (4, 4), W, F(0), F(1), (4, 4), (4, 4), "zero-length", "inside"),
    # inside: t in [0, 1]
    ((2, 3), (8, 5), W, F(0), F(1), (2, 3), (8, 5), "interior", ""),
    # x + y = u one ulp inside the corner (0,0) of [0,4]^2: (0,u) to (u,0), t = (1-u)/2 .. 1/2
    ((-1 + u, 1.0), (1 + u, -1.0), C4, (1 - F(u)) / 2, F(1, 2), (0, F(u)), (F(u), 0), "interior", ""),
    # the grid knife-edge: (1.5,1.5)-(-3,0) meets [-2,0]x[1,2] in its corner (0,1) at t = 1/3
    ((1.5, 1.5), (-3.0, 0.0), Win(-2.0, 1.0, 0.0, 2.0), F(1, 3), F(1, 3), (0, 1), (0, 1), "single-point", "corner"),
])
def test_exact_clip_worked_examples(p0, p1, w, t0, t1, P0, P1, kind, where):
    ex = o.exact_clip(p0, p1, w)
    assert ex.accepted
    assert (ex.t0, ex.t1) == (t0, t1)
    assert ex.p0 == (F(P0[0]), F(P0[1])) and ex.p1 == (F(P1[0]), F(P1[1]))
    assert (ex.kind, ex.where) == (kind, where)


@pytest.mark.parametrize("p0, p1, w", [
    ((0, 5), (1.5, 7), W),                          # above the corner (1,6): at x = 1, y = 5 + 4/3
    ((10, 7), (10, 7), W),                          # zero length outside
    ((10, 6), (12, 6), W),                          # on the top edge line, right of the window
    ((-1 - u, 1.0), (1.0, -1 - u), C4),             # x + y = -u, one ulp outside the corner
    ((0.5, -1.0), (0.5, -2.0 ** -60), Win(0.0, 0.0, 1.0, 1.0)),   # below by 2^-60
])
def test_exact_clip_rejects(p0, p1, w):
    assert not o.exact_clip(p0, p1, w).accepted


@pytest.mark.parametrize("pt, code", [((5, 4), 0), ((5, 7), 8), ((5, 1), 4), ((10, 4), 2), ((0, 4), 1),
                                      ((0, 7), 9), ((10, 7), 10), ((0, 1), 5), ((10, 1), 6), ((1, 2), 0),
                                      ((9, 6), 0), ((5, 6.000000000000001), 8), ((0.9999999999999999, 4), 1)])
def test_exact_outcode(pt, code):
    assert o.exact_outcode(pt, W) == code


# =======================================================================================
# Exact geometry: properties
# =======================================================================================

def _orient(a, b, c) -> int:
    v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (v > 0) - (v < 0)


def _on_segment(a, b, c) -> bool:   # c collinear with a-b: within the bounding box
    return min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(a[1], b[1])


def _segments_meet(a, b, c, d) -> bool:
    o1, o2, o3, o4 = _orient(a, b, c), _orient(a, b, d), _orient(c, d, a), _orient(c, d, b)
    if o1 != o2 and o3 != o4:
        return True
    return ((o1 == 0 and _on_segment(a, b, c)) or (o2 == 0 and _on_segment(a, b, d))
            or (o3 == 0 and _on_segment(c, d, a)) or (o4 == 0 and _on_segment(c, d, b)))


def independent_meets(p0, p1, w: Win) -> bool:
    """Segment vs closed rectangle by orientation predicates (not by the p/q/t method)."""
    a, b = (F(p0[0]), F(p0[1])), (F(p1[0]), F(p1[1]))
    x0, y0, x1, y1 = (F(v) for v in (w.xmin, w.ymin, w.xmax, w.ymax))

    def inside(p):
        return x0 <= p[0] <= x1 and y0 <= p[1] <= y1
    if inside(a) or inside(b):
        return True
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return any(_segments_meet(a, b, corners[i], corners[(i + 1) % 4]) for i in range(4))


def _in(P, w: Win) -> bool:
    return F(w.xmin) <= P[0] <= F(w.xmax) and F(w.ymin) <= P[1] <= F(w.ymax)


def _at(p0, p1, t):
    return (F(p0[0]) + t * (F(p1[0]) - F(p0[0])), F(p0[1]) + t * (F(p1[1]) - F(p0[1])))


small = st.one_of(st.integers(-12, 12).map(float), st.integers(-48, 48).map(lambda k: k / 4),
                  st.floats(-20, 20, allow_nan=False, allow_infinity=False))


@st.composite
def segments(draw):
    xs = sorted([draw(small), draw(small)])
    ys = sorted([draw(small), draw(small)])
    w = Win(xs[0], ys[0], xs[1], ys[1])
    edge = st.sampled_from([w.xmin, w.xmax, w.ymin, w.ymax])
    coord = st.one_of(small, edge, edge.map(lambda v: math.nextafter(v, math.inf)),
                      edge.map(lambda v: math.nextafter(v, -math.inf)))
    p0 = (draw(coord), draw(coord))
    p1 = draw(st.one_of(st.just(p0), st.tuples(coord, coord)))
    return p0, p1, w


@settings(max_examples=1500, suppress_health_check=[HealthCheck.too_slow])
@given(segments())
@example(((0.0, 5.0), (2.0, 7.0), W))
@example(((0.0, 5.0), (1.5, 7.0), W))
def test_exact_clip_properties(s):
    p0, p1, w = s
    ex = o.exact_clip(p0, p1, w)
    assert ex.accepted == independent_meets(p0, p1, w)
    if not ex.accepted:
        for k in range(17):
            assert not _in(_at(p0, p1, F(k, 16)), w)
        return
    assert 0 <= ex.t0 <= ex.t1 <= 1
    # the result lies in the window and on the segment
    for t, P in ((ex.t0, ex.p0), (ex.t1, ex.p1)):
        assert _in(P, w)
        assert P == _at(p0, p1, t)
    assert _in(_at(p0, p1, (ex.t0 + ex.t1) / 2), w)
    # ... and is maximal: the parts before t0 and after t1 are outside
    if ex.kind != "zero-length":
        if ex.t0 > 0:
            assert not _in(_at(p0, p1, ex.t0 / 2), w)
        if ex.t1 < 1:
            assert not _in(_at(p0, p1, (ex.t1 + 1) / 2), w)
    # idempotent: clipping the clipped part returns it whole
    again = o.exact_clip(ex.p0, ex.p1, w)
    assert again.accepted and again.p0 == ex.p0 and again.p1 == ex.p1
    if ex.p0 != ex.p1:
        assert (again.t0, again.t1) == (0, 1)
    # reversing the segment reverses the result
    rev = o.exact_clip(p1, p0, w)
    assert rev.accepted and rev.p0 == ex.p1 and rev.p1 == ex.p0 and rev.kind == ex.kind
    if ex.kind != "zero-length":
        assert (rev.t0, rev.t1) == (1 - ex.t1, 1 - ex.t0)


@settings(max_examples=500)
@given(segments())
def test_exact_outcode_agrees_with_the_float_one(s):
    p0, _, w = s
    assert o.exact_outcode(p0, w) == o.outcode_f(p0, w)


# =======================================================================================
# Pipeline emulation versus exact geometry
# =======================================================================================

ERR_ULPS = 4          # documented bound: endpoint errors in ulp(S), S the largest input magnitude


def _kappa(p0, p1) -> F:
    dx, dy = abs(F(p1[0]) - F(p0[0])), abs(F(p1[1]) - F(p0[1]))
    if min(dx, dy) == 0:
        return F(1)
    return max(F(1), max(dx, dy) / min(dx, dy))


def _check_pipelines(p0, p1, w: Win):
    try:
        c = o.check_segment(p0, p1, w)
    except o.SpecError as e:
        assert e.code == "out_of_range"
        return None
    # both pipelines: accepted endpoints lie in the closed window, exactly (the CS lemma;
    # for LB the clamp of spec/clip.md#lb-endpoint, unclipped endpoints included)
    assert c.cs.in_window
    assert c.lb.in_window
    for pc in (c.cs, c.lb):
        if pc.knife_edge:
            assert pc.near_flip, "a knife-edge must sit within a few ulps of an outcome flip"
            assert pc.acceptable["accepted"] == c.exact.accepted
        else:
            assert pc.accepted == c.exact.accepted
    if c.lb.accepted and c.exact.accepted:
        assert c.lb.err_ulps <= ERR_ULPS
        assert c.lb.line_err_ulps <= ERR_ULPS
    if c.cs.accepted and c.exact.accepted:
        assert c.cs.line_err_ulps <= ERR_ULPS
        assert c.cs.err_ulps <= ERR_ULPS * _kappa(p0, p1)
    if not (c.cs.knife_edge or c.lb.knife_edge):
        assert c.cs.accepted == c.lb.accepted
    return c


@settings(max_examples=1500, suppress_health_check=[HealthCheck.too_slow])
@given(segments())
def test_pipelines_against_exact_geometry_hypothesis(s):
    _check_pipelines(*s)


@pytest.mark.parametrize("family", ["random", "grid", "boundary", "huge"])
def test_pipelines_against_exact_geometry_families(family):
    rng = random.Random(5150)
    knives = 0
    for _ in range(2500):
        p0, p1, w, _tag = gen.FAMILIES[family](rng)
        c = _check_pipelines((float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1])), w)
        if c is not None:
            knives += c.cs.knife_edge + c.lb.knife_edge
    if family == "boundary":
        assert knives > 0           # the family does reach the knife-edges


def test_known_knife_edges():
    # Cohen-Sutherland on integers and halves: the exact segment touches the corner (0,1)
    # at t = 1/3, the left step's y = fl(1/3) makes the bottom step miss by 4.4e-16.
    c = o.check_segment((1.5, 1.5), (-3.0, 0.0), Win(-2.0, 1.0, 0.0, 2.0))
    assert c.exact.accepted and c.cs.knife_edge and not c.cs.accepted and c.cs.near_flip
    assert c.cs.acceptable == {"accepted": True, "p0": [0.0, 1.0], "p1": [0.0, 1.0]}
    assert not c.lb.knife_edge
    # Liang-Barsky: (0.5,-1)-(0.5,-2^-60) is below the unit square, but dy rounds to 1
    c = o.check_segment((0.5, -1.0), (0.5, -2.0 ** -60), Win(0.0, 0.0, 1.0, 1.0))
    assert not c.exact.accepted and c.lb.knife_edge and c.lb.accepted and c.lb.in_window
    assert c.lb.acceptable == {"accepted": False}
    assert not c.cs.knife_edge
    # Liang-Barsky far from any corner: (-1e17,5)-(-1,5) is 1 unit left of [0,10]^2, but
    # dx = fl(1e17 - 1) = 1e17 = -q, so t = 1 at the left edge: a one-point accept at (0,5).
    # 1 unit is within ulp(1e17) = 16 of the edge: a knife-edge at the scale of the input.
    c = o.check_segment((-1e17, 5.0), (-1.0, 5.0), Win(0.0, 0.0, 10.0, 10.0))
    assert not c.exact.accepted and c.lb.knife_edge and c.lb.accepted and c.lb.in_window and c.lb.near_flip
    assert not c.cs.knife_edge and not c.cs.accepted


def test_lb_unclipped_endpoint_outside_is_clamped():
    # t rounds to exactly 1 at the bottom edge; p1 = (0.5, -2^-60) is clamped to (0.5, 0)
    c = o.check_segment((0.5, 1.0), (0.5, -2.0 ** -60), Win(0.0, 0.0, 1.0, 1.0))
    assert c.exact.accepted and c.lb.accepted and not c.lb.knife_edge
    assert c.lb.in_window and c.cs.in_window
    assert o.liang_barsky_f((0.5, 1.0), (0.5, -2.0 ** -60), Win(0.0, 0.0, 1.0, 1.0))["p1"] == [0.5, 0.0]


# =======================================================================================
# Spec-pipeline details and argument decoding
# =======================================================================================

def test_spec_call_worked_details():
    U = {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0, "ymax": 1.0}
    kind, pq = o.spec_call("clip.lb_pq", {"p0": [0.5, 0.0], "p1": [0.5, 1.0], "window": U})
    assert kind == "result" and same(pq[0][0], -0.0) and same(pq[1][0], 0.0)
    assert o.spec_call("clip.lb_rule", {"p": -2.0, "q": 0.0}) == ("result", {"action": "no_change", "t": -0.0})
    assert same(o.spec_call("clip.lb_rule", {"p": -2.0, "q": 0.0})[1]["t"], -0.0)
    assert o.spec_call("clip.lb_rule", {"p": TINY, "q": 1.0}) == ("error", "out_of_range")
    kind, r = o.spec_call("clip.liang_barsky", {"p0": [-0.0, 0.5], "p1": [-1.0, 0.5], "window": U})
    assert same(r["t1"], -0.0) and same(r["p0"][0], -0.0) and same(r["p1"][0], 0.0)
    kind, r = o.spec_call("clip.window_to_viewport", {"point": [-3.0, 4.0], "window": {"xmin": 1.0, "ymin": 2.0,
                          "xmax": 9.0, "ymax": 6.0}, "viewport": {"xmin": -0.0, "ymin": -0.0, "xmax": -0.0, "ymax": -0.0}})
    assert same(r[0], -0.0) and same(r[1], 0.0)


@pytest.mark.parametrize("args, code", [
    ({"point": [True, 0.0], "window": {"xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1}}, "invalid_argument"),
    ({"point": [0.0, 0.0, 0.0], "window": {"xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1}}, "invalid_argument"),
    ({"point": ["abc", 0.0], "window": {"xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1}}, "invalid_argument"),
    ({"point": [0.0, 0.0], "window": {"xmin": 0, "ymin": 0, "xmax": 1}}, "invalid_argument"),
    ({"point": [0.0, 0.0], "window": {"xmin": 1, "ymin": 0, "xmax": 0, "ymax": 1}}, "invalid_argument"),
    ({"point": [0.0, "Infinity"], "window": {"xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1}}, "invalid_argument"),
    ({"window": {"xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1}}, "invalid_argument"),
])
def test_decoding_errors(args, code):
    assert o.spec_call("clip.outcode", args) == ("error", code)


def test_decoding_accepts_integers_and_ignores_extra_keys():
    args = {"point": [10, 7], "window": {"xmin": 1, "ymin": 2, "xmax": 9, "ymax": 6, "label": "x"}, "extra": 1}
    assert o.spec_call("clip.outcode", args) == ("result", 10)
