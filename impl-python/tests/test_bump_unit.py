"""Unit tests of cgref.bump (spec/bump.md): the pinned decisions, one by one.

The shared vectors (cases/bump/) are run by test_vectors.py; these tests name the rules
a port most easily gets wrong, so a failure says which rule broke."""

from __future__ import annotations

import math
import struct

import pytest

from cgref import bump
from cgref.errors import CgError
from cgref.texture import Image
from cgref.wire import call


def bits(x: float) -> bytes:
    return struct.pack("<d", x)


def same(a, b) -> bool:
    return len(a) == len(b) and all(bits(x) == bits(y) for x, y in zip(a, b))


def code(fn, *args) -> str:
    with pytest.raises(CgError) as e:
        fn(*args)
    return e.value.code


# ---- blinn_normal / exact_normal --------------------------------------------------------

def test_blinn_plane_is_the_height_field_normal():
    r = bump.blinn_normal((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.5, 0.25, "lecture")
    assert r.n == (0.0, 0.0, 1.0) and r.a == (-1.0, 0.0, 0.0) and r.b == (0.0, 1.0, 0.0)
    assert r.n_prime == (-0.5, -0.25, 1.0)


def test_unit_form_divides_d_by_n_length():
    lec = bump.blinn_normal((2.0, 0.0, 0.0), (0.0, 3.0, 0.0), 1.0, 1.0, "lecture")
    uni = bump.blinn_normal((2.0, 0.0, 0.0), (0.0, 3.0, 0.0), 1.0, 1.0, "unit")
    assert lec.n_prime == (-18.0, -12.0, 6.0)
    assert uni.d == (-3.0, -2.0, 0.0) and uni.n_prime == (-3.0, -2.0, 6.0) and uni.n_len == 6.0


def test_blinn_zero_sign_of_d():
    r = bump.blinn_normal((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.0, 0.0, "lecture")
    assert same(r.d, (-0.0, 0.0, 0.0)) and same(r.n_prime, (0.0, 0.0, 1.0))


def test_blinn_errors():
    assert code(bump.blinn_normal, (1.0, 2.0, 3.0), (2.0, 4.0, 6.0), 1.0, 1.0, "unit") == "degenerate"
    assert code(bump.blinn_normal, (1e100, 0.0, 0.0), (0.0, 1e100, 0.0), 0.0, 0.0, "lecture") == "out_of_range"
    assert code(bump.blinn_normal, (1e-100, 0.0, 0.0), (0.0, 1e-70, 0.0), 0.0, 0.0, "lecture") == "degenerate"
    assert code(bump.blinn_normal, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.0, 0.0, "Blinn") == "invalid_argument"
    assert code(bump.blinn_normal, (math.nan, 0.0, 0.0), (0.0, 1.0, 0.0), 0.0, 0.0, "unit") == "invalid_argument"


def test_exact_normal_keeps_the_b_terms():
    r = bump.exact_normal((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0),
                          0.5, 0.0, 0.0)
    assert r.pu_prime == (1.5, 0.0, 0.0) and r.n_prime == (0.0, 0.0, 2.25)


# ---- frames -----------------------------------------------------------------------------

def test_plane_keeps_the_lectures_du_separately():
    f = bump.frame("plane", 3.5, -2.0, {})
    assert f.du == (1.0, 0.0, 0.0) and f.lecture_du == (-1.0, 0.0, 0.0)
    assert f.uu == 3.5 and f.vv == -2.0


def test_sphere_default_radius_and_centre():
    f = bump.frame("sphere", 0.0, 0.0, {})
    assert f.point == (0.0, 0.0, 280.0) and f.n == (0.0, 0.0, 1.0)
    assert f.uu == 180.0 and f.vv == 180.0
    assert same(f.lecture_du, (-1.0, -0.0, 0.0)) and same(f.lecture_dv, (0.0, -1.0, 0.0))


def test_sphere_poles():
    north = bump.frame("sphere", 0.0, 280.0, {})
    assert north.uu == 180.0 and north.vv == 0.0
    assert north.lecture_du is None and north.lecture_dv is None
    assert north.dv == (0.0, 0.0, 280.0 * bump.K)
    south = bump.frame("sphere", 0.0, -280.0, {})
    assert south.vv == 360.0 and south.dv[2] < 0


def test_sphere_rim_takes_theta_half_pi():
    assert bump.frame("sphere", 280.0, 0.0, {}).uu == 360.0
    assert bump.frame("sphere", -280.0, 0.0, {}).uu == 0.0


def test_sphere_is_left_handed():
    f = bump.frame("sphere", 50.0, 60.0, {})
    c = bump.cross(f.du, f.dv)
    assert bump.dot(c, f.n) < 0
    # the lecture's Du, Dv are -unit(du) and +unit(dv)
    ldu = f.lecture_du
    assert all(abs(a + b / math.sqrt(bump.dot(f.du, f.du))) < 1e-15 for a, b in zip(ldu, f.du))


def test_miss_is_all_null():
    f = bump.frame("sphere", 200.0, 200.0, {})
    assert f == bump.Frame(False)
    assert call("bump.frame", {"surface": "cone", "x": 0.0, "y": -300.0, "params": {}}) == {
        "hit": False, "point": None, "n": None, "du": None, "dv": None, "uu": None,
        "vv": None, "lecture_du": None, "lecture_dv": None}


def test_cone_apex_takes_the_axis():
    f = bump.frame("cone", 0.0, 0.0, {})
    assert same(f.n, (-0.0, -0.0, 1.0)) and f.point == (0.0, 0.0, 280.0)


def test_params_range_and_precedence():
    assert code(bump.frame, "sphere", 0.0, 0.0, {"radius": 0.0}) == "out_of_range"
    assert code(bump.frame, "parabola", 0.0, 0.0, {"radius": 0.0, "height": math.nan}) == "invalid_argument"
    assert code(bump.frame, "torus", 0.0, 0.0, {}) == "invalid_argument"


# ---- patterns ---------------------------------------------------------------------------

def test_cell_canonical_zero_and_rounding_to_the_period():
    assert bits(bump.cell(-0.0)[0]) == bits(0.0)
    assert bump.cell(-1e-20) == (0.0, 0)
    assert bump.cell(-16.0) == (16.0, 1)
    assert bump.cell(32.0) == (0.0, 1)


def test_wave_shape():
    assert bump.wave(0.0) == (0.0, 0.5)
    assert bump.wave(8.0) == (2.0, 0.0)
    assert bump.wave(16.0) == (0.0, -0.5)
    assert bump.wave(24.0) == (-2.0, 0.0)


def test_dimples_use_c_semantics():
    assert bump.pattern("dimples", 24.0, 15.0) == bump.Bump(-2.0, 0.75, 0.0)
    assert bump.pattern("dimples", -6.0, 15.0) == bump.FLAT        # C: -6 % 30 = -6
    assert bump.pattern("dimples", 26.0, 17.0) == bump.FLAT        # r2 == 100 exactly
    assert code(bump.pattern, "dimples", 2147483648.0, 0.0) == "out_of_range"
    assert code(bump.pattern, "dimples", math.inf, 0.0) == "out_of_range"
    assert code(bump.pattern, "dimples", math.inf, math.nan) == "invalid_argument"
    assert code(bump.pattern, "spheres", math.inf, 0.0) == "invalid_argument"


def test_caps_and_dots():
    top = bump.pattern("spheres", 16.0, 16.0)
    assert top.b == 5.0 and same((top.bu, top.bv), (-0.0, -0.0))
    assert bump.pattern("dots_and_dimples", 48.0, 16.0) == bump.Bump(-5.0, 0.0, 0.0)


def test_ties_and_creases():
    assert bump.pattern("waffle", 26.0, 26.0) == bump.Bump(-1.0, 0.5, 0.0)
    assert bump.pattern("squares", 26.0, 16.0) == bump.Bump(2.0, -0.5, 0.0)
    assert bump.pattern("mesh", 0.0, 0.0) == bump.Bump(4.0, 0.0, 0.0)


# ---- apply ------------------------------------------------------------------------------

def test_apply_orients_by_n():
    right = bump.apply((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.75, 0.0)
    left = bump.apply((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, -1.0, 0.0), 0.75, 0.0)
    assert right == left == (-0.6, 0.0, 0.8)


def test_apply_uses_the_metric():
    r = bump.apply((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), 0.0, 1.0)
    assert r == (0.0, -0.7071067811865475, 0.7071067811865475)


def test_apply_errors():
    assert code(bump.apply, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.0, 0.0) == "degenerate"
    assert code(bump.apply, (1.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 0.0, 0.0) == "degenerate"
    assert code(bump.apply, (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1e308, 0.0) == "out_of_range"


# ---- image_gradient ---------------------------------------------------------------------

IMG = Image(3, 2, 1, 255, (0, 10, 20, 30, 40, 50))


def test_image_v_counts_up_from_the_bottom():
    g = bump.image_gradient(IMG, 1, 0, 1.0, "clamp")
    assert g.b == 40 / 255 and g.bu == 20 / 510 and g.bv == -30 / 510


def test_image_edges():
    assert bump.image_gradient(IMG, 0, 0, 1.0, "wrap").bu == -10 / 510
    assert bump.image_gradient(IMG, 0, 0, 1.0, "clamp").bu == 10 / 510
    assert bump.image_gradient(IMG, -5, 10, 1.0, "clamp") == bump.ImageGradient(0.0, 0.0, 0.0)


def test_image_scale_zero_keeps_the_sign():
    g = bump.image_gradient(IMG, 1, 0, 0.0, "clamp")
    assert bits(g.bv) == bits(-0.0)


def test_image_errors():
    assert code(bump.image_gradient, Image(0, 3, 1, 255, ()), 0, 0, 1.0, "clamp") == "degenerate"
    assert code(bump.image_gradient, IMG, 2 ** 31, 0, 1.0, "clamp") == "out_of_range"
    assert code(bump.image_gradient, IMG, 0, 0, 1.0, "mirror") == "invalid_argument"
    assert code(bump.image_gradient, Image(1, 1, 1, 15, (16,)), 0, 0, 1.0, "clamp") == "invalid_argument"
