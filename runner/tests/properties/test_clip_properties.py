"""Clipping invariants (issue 5), proven against each implementation through the protocol.

Where a property holds only up to rounding, the bound comes from the exact-rational oracle
(cgspec.oracle.clip), never from an implementation.
"""

from __future__ import annotations

import math
from fractions import Fraction as F

from batched import given_batched
from hypothesis import strategies as st

from cgspec.oracle import clip as oracle
from cgspec.strategies import args_for


LINE_ULPS = 4  # the oracle's measured bound on distance from the exact line, in ulp(S)


def win(a):
    w = a["window"]
    return oracle.Win(w["xmin"], w["ymin"], w["xmax"], w["ymax"])


def inside(p, w) -> bool:
    return w.xmin <= p[0] <= w.xmax and w.ymin <= p[1] <= w.ymax


def scale(a) -> float:
    w = a["window"]
    return max(abs(v) for v in [*a["p0"], *a["p1"], *w.values()])


def near_line(q, a) -> bool:
    """q is within LINE_ULPS ulp(S) of the line through p0 and p1 (exactly computed)."""
    (x0, y0), (x1, y1) = [tuple(map(F, a[k])) for k in ("p0", "p1")]
    qx, qy = map(F, q)
    dx, dy = x1 - x0, y1 - y0
    tol = LINE_ULPS * F(math.ulp(scale(a)))
    if dx == 0 and dy == 0:
        return abs(qx - x0) <= tol and abs(qy - y0) <= tol
    cross = dx * (qy - y0) - dy * (qx - x0)
    return cross * cross <= tol * tol * (dx * dx + dy * dy)


def touching_or_knife_edge(a) -> bool:
    """The exact geometry is a one-point touch, or within a rounding of an outcome flip."""
    w = win(a)
    ex = oracle.exact_clip(tuple(a["p0"]), tuple(a["p1"]), w)
    if ex.accepted and ex.kind in ("single-point", "zero-length") and ex.where != "inside":
        return True
    return oracle.near_outcome_flip(tuple(a["p0"]), tuple(a["p1"]), w)


@given_batched(args_for("clip.liang_barsky"))
def test_accepted_segments_lie_inside_the_closed_window_exactly(impl, a):
    w = win(a)
    for op in ("clip.cohen_sutherland", "clip.liang_barsky"):
        r = impl.value(op, a)
        if r and r["accepted"]:
            assert inside(r["p0"], w) and inside(r["p1"], w), (op, r)


@given_batched(args_for("clip.liang_barsky"))
def test_clipped_part_is_a_sub_segment(impl, a):
    lb = impl.value("clip.liang_barsky", a)
    if lb and lb["accepted"]:
        assert 0 <= lb["t0"] <= lb["t1"] <= 1
        assert near_line(lb["p0"], a) and near_line(lb["p1"], a)
    cs = impl.value("clip.cohen_sutherland", a)
    if cs and cs["accepted"]:
        assert near_line(cs["p0"], a) and near_line(cs["p1"], a)
        for k in (0, 1):   # within the input's bounding box: cs_intersect clamps into it
            lo, hi = sorted([a["p0"][k], a["p1"][k]])
            assert lo <= cs["p0"][k] <= hi and lo <= cs["p1"][k] <= hi


@given_batched(args_for("clip.liang_barsky"))
def test_clipping_is_idempotent(impl, a):
    for op in ("clip.cohen_sutherland", "clip.liang_barsky"):
        r = impl.value(op, a)
        if r and r["accepted"]:
            again = impl.value(op, {"p0": r["p0"], "p1": r["p1"], "window": a["window"]})
            assert again["accepted"] and again["p0"] == r["p0"] and again["p1"] == r["p1"], (op, r, again)
            if op == "clip.cohen_sutherland":
                assert again["steps"] == []
            else:
                assert again["t0_boundary"] is None and again["t1_boundary"] is None


@given_batched(args_for("clip.liang_barsky"))
def test_reversing_the_segment_reverses_the_result(impl, a):
    rev = {"p0": a["p1"], "p1": a["p0"], "window": a["window"]}
    # Cohen-Sutherland replaces the same physical endpoint at each boundary either way: exact
    cs, cs_rev = impl.value("clip.cohen_sutherland", a), impl.value("clip.cohen_sutherland", rev)
    if cs is not None:
        assert cs_rev["accepted"] == cs["accepted"]
        if cs["accepted"]:
            assert (cs_rev["p0"], cs_rev["p1"]) == (cs["p1"], cs["p0"])
        swap = {"p0": "p1", "p1": "p0"}
        assert [(s["boundary"], swap[s["endpoint"]], s["point"]) for s in cs["steps"]] == \
               [(s["boundary"], s["endpoint"], s["point"]) for s in cs_rev["steps"]]
    # Liang-Barsky computes t from the other end: equal up to rounding, and knife-edges aside
    lb, lb_rev = impl.value("clip.liang_barsky", a), impl.value("clip.liang_barsky", rev)
    if lb is not None and lb["accepted"] != lb_rev["accepted"]:
        assert touching_or_knife_edge(a)
    elif lb is not None and lb["accepted"]:
        assert near_line(lb_rev["p0"], a) and near_line(lb_rev["p1"], a)


@given_batched(args_for("clip.liang_barsky"))
def test_cohen_sutherland_and_liang_barsky_agree_on_accept(impl, a):
    cs = impl.value("clip.cohen_sutherland", a)
    lb = impl.value("clip.liang_barsky", a)
    assert (cs is None) == (lb is None), "both answer, or both raise (they share the clip domain)"
    if cs is not None and cs["accepted"] != lb["accepted"]:
        assert touching_or_knife_edge(a), (cs, lb)


@given_batched(args_for("clip.outcode"))
def test_outcode_bits_match_the_four_comparisons(impl, a):
    code = impl.value("clip.outcode", a)
    if code is None:
        return
    (x, y), w = a["point"], a["window"]
    # (top, bottom, right, left): the spec's numbering, or the slide's (spec/clip.md#outcode-numbering)
    top, bottom, right, left = (8, 2, 1, 4) if a.get("numbering") == "lecture" else (8, 4, 2, 1)
    assert bool(code & top) == (y > w["ymax"]) and bool(code & bottom) == (y < w["ymin"])
    assert bool(code & right) == (x > w["xmax"]) and bool(code & left) == (x < w["xmin"])


@given_batched(args_for("clip.liang_barsky"))
def test_cs_classify_is_the_first_trivial_test(impl, a):
    kind = impl.value("clip.cs_classify", a)
    cs = impl.value("clip.cohen_sutherland", a)
    if kind is None or cs is None:
        return
    if kind == "accept":
        assert cs["accepted"] and cs["steps"] == [] and cs["p0"] == a["p0"] and cs["p1"] == a["p1"]
    elif kind == "reject":
        assert not cs["accepted"] and cs["steps"] == []
    else:
        assert cs["steps"] != []


@given_batched(args_for("clip.liang_barsky"), st.integers(0, 3))
def test_lb_rule_agrees_with_the_full_algorithm(impl, a, k):
    pq = impl.value("clip.lb_pq", a)
    lb = impl.value("clip.liang_barsky", a)
    if pq is None:
        return
    boundary = ("left", "right", "bottom", "top")[k]
    p, q = pq[k]
    rule = impl.value("clip.lb_rule", {"p": p, "q": q})
    if rule is None:       # q/p overflowed: lb_rule declines, the full algorithm only compares
        return
    if k == 0:             # the first boundary sees the whole [0, 1]: its rule is the algorithm's step
        if rule["action"] == "reject":
            assert not lb["accepted"] and lb["reject_boundary"] == "left"
        elif lb["accepted"] and rule["action"] == "replace_v0":
            assert lb["t0"] >= rule["t"]
        elif lb["accepted"] and rule["action"] == "replace_v1":
            assert lb["t1"] <= rule["t"]
    elif rule["action"] == "reject" and lb["accepted"]:
        raise AssertionError(f"{boundary} alone rejects {a} but the algorithm accepts")
