"""Unit tests of cgref.clip and cgref.numerics, each worked out by hand from spec/clip.md."""

from __future__ import annotations

import math

import pytest

from cgref.clip import (Window, cohen_sutherland, cs_classify, cs_intersect, lb_pq, lb_rule, liang_barsky,
                        outcode, window_to_viewport)
from cgref.errors import CgError
from cgref.numerics import c_rem, clamp_between, floor_mod, trunc_int32

W = Window(0.0, 0.0, 10.0, 10.0)


def code(e):
    return e.value.code


def test_trunc_int32_limits_and_signs():
    assert trunc_int32(-0.5) == 0 and trunc_int32(-1.5) == -1 and trunc_int32(2.9) == 2
    assert trunc_int32(2147483647.9) == 2147483647
    assert trunc_int32(-2147483648.9) == -2147483648
    with pytest.raises(CgError) as e:
        trunc_int32(2147483648.0)
    assert code(e) == "out_of_range"
    with pytest.raises(CgError) as e:
        trunc_int32(math.nan)
    assert code(e) == "invalid_argument"


def test_c_rem_takes_the_sign_of_the_dividend_and_floor_mod_does_not():
    assert c_rem(-7, 30) == -7 and c_rem(7, -30) == 7 and c_rem(-30, 30) == 0
    assert floor_mod(-7, 30) == 23 and floor_mod(-30, 30) == 0 and floor_mod(29, 30) == 29


def test_clamp_between_keeps_the_pinned_zero():
    # clamp(-0.0, -0.0, 0.0): neither -0.0 < -0.0 nor -0.0 > 0.0, so v itself comes back
    assert math.copysign(1, clamp_between(-0.0, 0.0, -0.0)) == -1
    assert clamp_between(11.0, 10.0, 0.0) == 10.0


def test_outcode_regions():
    assert [outcode(p, W) for p in [(-1, 11), (5, 11), (11, 11), (-1, 5), (5, 5), (11, 5), (-1, -1), (5, -1), (11, -1)]] \
        == [9, 8, 10, 1, 0, 2, 5, 4, 6]
    assert outcode((10.0, 0.0), W) == 0  # the border is inside


def test_cs_classify():
    assert cs_classify((1, 1), (9, 9), W) == "accept"
    assert cs_classify((-1, 11), (-5, 20), W) == "reject"
    assert cs_classify((-1, 5), (11, 5), W) == "clip"


def test_cs_intersect_top_sets_y_exactly():
    # r = (5, 20), o = (5, 0): t = (10 - 20)/(0 - 20) = 0.5, x = 5 + 0.5*0 = 5
    assert cs_intersect((5.0, 20.0), (5.0, 0.0), "top", W) == (5.0, 10.0)


def test_cohen_sutherland_crossing_two_boundaries():
    # (-5,5)->(15,5): top, no change; left replaces p0: t = (0+5)/(15+5) = 0.25, y = 5 + 0.25*0 = 5
    # bottom: no change; right replaces p1: t = (10-15)/(-5-15) = 0.25, y = 5
    r = cohen_sutherland((-5.0, 5.0), (15.0, 5.0), W)
    assert r.accepted and r.p0 == (0.0, 5.0) and r.p1 == (10.0, 5.0)
    assert [(s.boundary, s.endpoint) for s in r.steps] == [("left", "p0"), ("right", "p1")]


def test_cohen_sutherland_corner_touch_is_accepted():
    # (-1,9)->(1,11) passes through (0,10) only. top: p1 -> t = (10-11)/(9-11) = 0.5, x = 1 + 0.5*(-2) = 0
    # left: p0 -> t = (0+1)/(0+1) = 1, y = 9 + 1*1 = 10
    r = cohen_sutherland((-1.0, 9.0), (1.0, 11.0), W)
    assert r.accepted and r.p0 == (0.0, 10.0) and r.p1 == (0.0, 10.0)


def test_lb_pq_signs_of_zero():
    pq = lb_pq((5.0, 5.0), (5.0, 8.0), W)
    assert math.copysign(1, pq[0][0]) == -1 and pq[1][0] == 0.0 and math.copysign(1, pq[1][0]) == 1
    assert pq == [(-0.0, 5.0), (0.0, 5.0), (-3.0, 5.0), (3.0, 5.0)]


@pytest.mark.parametrize("p,q,action,t", [
    (-2.0, 1.0, "no_change", -0.5), (-2.0, 0.0, "no_change", -0.0), (-2.0, -1.0, "replace_v0", 0.5),
    (-2.0, -2.0, "replace_v0", 1.0), (-2.0, -4.0, "reject", 2.0),
    (2.0, -1.0, "reject", -0.5), (2.0, 0.0, "replace_v1", 0.0), (2.0, 1.0, "replace_v1", 0.5),
    (2.0, 2.0, "no_change", 1.0), (2.0, 4.0, "no_change", 2.0),
    (0.0, -1.0, "reject", None), (0.0, 0.0, "no_change", None), (-0.0, 3.0, "no_change", None)])
def test_lb_rule_table(p, q, action, t):
    r = lb_rule(p, q)
    assert r.action == action
    assert (r.t is None and t is None) or math.copysign(1, r.t) == math.copysign(1, t) and r.t == t


def test_lb_rule_overflow_is_out_of_range():
    with pytest.raises(CgError) as e:
        lb_rule(5e-324, 1.0)
    assert code(e) == "out_of_range"


def test_liang_barsky_crossing_and_unclipped_negative_zero():
    r = liang_barsky((-5.0, 5.0), (15.0, 5.0), W)
    assert (r.t0, r.t1, r.p0, r.p1) == (0.25, 0.75, (0.0, 5.0), (10.0, 5.0))
    assert (r.t0_boundary, r.t1_boundary) == ("left", "right")
    r = liang_barsky((-0.0, 5.0), (5.0, 5.0), W)
    assert r.accepted and math.copysign(1, r.p0[0]) == -1


def test_liang_barsky_reject_boundary():
    # (-5,11)->(-1,20): left p = -4, q = -5, t = 1.25 > 1: reject at left
    r = liang_barsky((-5.0, 11.0), (-1.0, 20.0), W)
    assert not r.accepted and r.reject_boundary == "left" and r.p0 is None


def test_clip_domain_overflow():
    with pytest.raises(CgError) as e:
        liang_barsky((-1.7e308, 0.0), (1.7e308, 0.0), W)
    assert code(e) == "out_of_range"
    with pytest.raises(CgError) as e:
        cohen_sutherland((-1.7e308, 0.0), (1.7e308, 0.0), W)
    assert code(e) == "out_of_range"


def test_invalid_windows_and_points():
    for args in [((math.nan, 0.0), W), ((0.0, math.inf), W), ((0.0, 0.0), Window(1.0, 0.0, 0.0, 1.0))]:
        with pytest.raises(CgError) as e:
            outcode(*args)
        assert code(e) == "invalid_argument"


def test_window_to_viewport():
    # sx = (200-100)/(10-0) = 10; x = (5-0)*10 + 100 = 150; sy = (50-0)/(10-0) = 5, y = (2-0)*5 + 0 = 10
    assert window_to_viewport((5.0, 2.0), W, Window(100.0, 0.0, 200.0, 50.0)) == (150.0, 10.0)
    with pytest.raises(CgError) as e:
        window_to_viewport((0.0, 0.0), Window(1.0, 0.0, 1.0, 1.0), W)
    assert code(e) == "degenerate"


def test_liang_barsky_clamps_an_endpoint_that_rounding_left_outside():
    # right boundary: p = fl(15 + 1e17) = 1e17, q = fl(10 + 1e17) = 1e17, t = 1: "no change",
    # but p1 = (15, 5) is outside; the clamp gives (10, 5), the exact endpoint
    r = liang_barsky((-1e17, 5.0), (15.0, 5.0), W)
    assert r.accepted and r.t1 == 1.0 and r.t1_boundary is None and r.p1 == (10.0, 5.0)
    # left boundary: t = fl(-5e-324 / 20) = -0.0, so t1 = -0.0 (a knife-edge accept); both clamp to (0, 5)
    r = liang_barsky((-5e-324, 5.0), (-20.0, 5.0), W)
    assert r.accepted and r.t1_boundary == "left" and math.copysign(1, r.t1) == -1
    assert r.p0 == (0.0, 5.0) and r.p1 == (0.0, 5.0)
