"""The texture oracle checked against things it does not share code with: the host's IEEE
arithmetic (which it emulates), exact rational geometry, mpmath, numpy, and the C
semantics it claims to reproduce."""

from __future__ import annotations

import math
import random
from fractions import Fraction

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from cgspec.oracle import texture as O


def same_bits(a: float, b: float) -> bool:
    """Equal doubles with equal signs (so -0.0 != 0.0); any NaN equals any NaN (a NaN's
    sign and payload are not part of any result)."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)


finite = st.floats(allow_nan=False, allow_infinity=False)
anyf = st.floats()


@settings(max_examples=2000)
@given(anyf, anyf)
def test_emulated_ops_match_hardware(a, b):
    assert same_bits(O.fadd(a, b), a + b)
    assert same_bits(O.fsub(a, b), a - b)
    assert same_bits(O.fmul(a, b), a * b)
    if b != 0 or math.isnan(b):
        assert same_bits(O.fdiv(a, b), a / b)
    else:
        assert math.isnan(O.fdiv(a, b)) if (a == 0 or math.isnan(a)) else math.isinf(O.fdiv(a, b))


@settings(max_examples=2000)
@given(st.floats(min_value=0.0, allow_infinity=True, allow_nan=False))
def test_emulated_sqrt_matches_hardware(a):
    assert same_bits(O.fsqrt(a), math.sqrt(a))


def test_sqrt_ties_and_subnormals():
    for x in (5e-324, 1e-320, 2.0, 1.0000000000000002, 4.0, 1.7976931348623157e308):
        assert O.fsqrt(x) == math.sqrt(x)
    r = random.Random(7)
    for _ in range(2000):
        x = r.random() * 2.0 ** r.randint(-1074, 1023)
        if x > 0:
            assert O.fsqrt(x) == math.sqrt(x)


def test_signed_zero_rules():
    assert same_bits(O.fsub(-0.0, 0.0), -0.0)
    assert same_bits(O.fsub(0.0, 0.0), 0.0)
    assert same_bits(O.fadd(-0.0, -0.0), -0.0)
    assert same_bits(O.fmul(-1.0, 0.0), -0.0)
    assert same_bits(O.fdiv(0.0, -3.0), -0.0)


@given(st.integers(-2**31, 2**31 - 1), st.integers(1, 2**31 - 1))
def test_c_remainder_is_c99(a, b):
    r = O.c_remainder(a, b)
    # C99 6.5.5: (a/b)*b + a%b == a with a/b truncated toward zero
    q = int(Fraction(a, b))                 # Fraction.__int__ truncates toward zero
    assert q * b + r == a
    assert abs(r) < b and (r == 0 or (r < 0) == (a < 0))
    m = O.euclid_mod(a, b)
    assert 0 <= m < b and (a - m) % b == 0


def test_c_examples():
    assert O.c_remainder(-7, 30) == -7 and O.c_remainder(7, -30) == 7 and O.c_remainder(-50, 50) == 0
    assert O.euclid_mod(-7, 30) == 23 and O.euclid_mod(-2147483648, 50) == 2
    assert O.exact_trunc(-0.5) == 0 and O.exact_floor(-0.5) == -1 and O.exact_floor(-0.0) == 0
    assert O.cast_trunc_int32(-2147483648.5) == -2147483648
    with pytest.raises(O.SpecError):
        O.cast_floor_int32(-2147483648.5)


@settings(max_examples=300)
@given(st.floats(-1.0, 1.0))
def test_correctly_rounded_acos_within_an_ulp_of_libm(x):
    got = O.cr_acos(x)
    lib = math.acos(x)
    assert abs(got - lib) <= 2 * math.ulp(lib)
    assert abs(mpmath.mpf(got) - mpmath.acos(x)) <= mpmath.mpf(math.ulp(got)) / 2


@settings(max_examples=300)
@given(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6))
def test_correctly_rounded_atan_atan2(y, x):
    if x != 0:
        assert abs(O.cr_atan(y / x) - math.atan(y / x)) <= 2 * math.ulp(math.atan(y / x))
    if y != 0 or x != 0:
        y = 0.0 if y == 0 else y
        assert abs(O.cr_atan2(y, x) - math.atan2(y, x)) <= 2 * math.ulp(math.atan2(y, x))


def test_pinned_constants():
    assert O.PI == math.pi and O.PI_2 == math.pi / 2 and O.TWO_PI == 2 * math.pi
    assert O.MIN_NORMAL == 2.2250738585072014e-308
    assert O.cr_atan(math.inf) == O.PI_2 and O.cr_atan2(0.0, -1.0) == O.PI


# --- exact geometry against the pipeline ---------------------------------------------------

def _rand3(r, s=1.0):
    return tuple(r.gauss(0.0, s) for _ in range(3))


def test_barycentric_pipeline_close_to_exact():
    r = random.Random(11)
    for _ in range(500):
        a, b, c, p = _rand3(r), _rand3(r), _rand3(r), _rand3(r)
        try:
            got = O.op_triangle(a, b, c, p, (0.0, 0.0), (1.0, 0.0), (0.0, 1.0))
        except O.SpecError as e:
            assert e.code == "degenerate"
            continue
        ex = O.exact_bary(a, b, c, p)
        for g, e in zip(got["bary"], ex):
            assert abs(Fraction(g) - e) <= Fraction(1, 10**6) * (1 + abs(e))
        # the interpolated uv with this texture is (beta, gamma) up to rounding
        assert abs(got["uv"][0] - got["bary"][1]) < 1e-12 and abs(got["uv"][1] - got["bary"][2]) < 1e-12


def test_barycentric_reconstructs_point():
    """alpha A + beta B + gamma C is P (projected) in exact arithmetic."""
    r = random.Random(12)
    for _ in range(200):
        a, b, c = _rand3(r), _rand3(r), _rand3(r)
        w = [Fraction(r.randint(-5, 10), 7) for _ in range(2)]
        p = tuple(float(Fraction(a[i]) + w[0] * (Fraction(b[i]) - Fraction(a[i]))
                        + w[1] * (Fraction(c[i]) - Fraction(a[i]))) for i in range(3))
        ex = O.exact_bary(a, b, c, p)
        if ex is None:
            continue
        q = [ex[0] * Fraction(a[i]) + ex[1] * Fraction(b[i]) + ex[2] * Fraction(c[i]) for i in range(3)]
        assert all(abs(q[i] - Fraction(p[i])) < Fraction(1, 10**9) for i in range(3))


def test_plane_coords_pipeline_close_to_exact_and_basis_orthonormal():
    r = random.Random(13)
    for _ in range(300):
        try:
            bas = O.op_plane_basis(_rand3(r), _rand3(r), _rand3(r))
        except O.SpecError:
            continue
        u, v, n = bas["u"], bas["v"], bas["n"]
        for x, y, want in ((u, u, 1), (v, v, 1), (n, n, 1), (u, v, 0), (u, n, 0), (v, n, 0)):
            assert abs(sum(Fraction(x[i]) * Fraction(y[i]) for i in range(3)) - want) < Fraction(1, 10**14)
        p, p0 = _rand3(r, 10.0), _rand3(r, 10.0)
        a, b = O.op_plane_coords(p, p0, u, v)
        ea, eb = O.exact_plane_coords(p, p0, u, v)
        assert abs(Fraction(a) - ea) < Fraction(1, 10**12) and abs(Fraction(b) - eb) < Fraction(1, 10**12)


# --- sphere: mpmath pipeline, numpy recomputation, robustness ------------------------------

def test_sphere_numpy_agrees_on_robust_points():
    r = random.Random(14)
    checked = 0
    for _ in range(400):
        c = _rand3(r, 5.0)
        R = r.uniform(0.1, 10.0)
        d = _rand3(r)
        nrm = math.sqrt(sum(x * x for x in d))
        p = tuple(c[i] + R * d[i] / nrm for i in range(3))
        w, h = r.randint(1, 700), r.randint(1, 700)
        var = r.choice(("lecture", "atan2"))
        args = (c, R, p, w, h, var)
        if O.sphere_robust(*args) and O.sphere_margin_ok(*args):
            assert O.op_sphere(*args) == O.numpy_sphere(*args)
            vr, hr = O.exact_sphere_cells(*args)
            hh, vv = O.op_sphere(*args)
            # the exact cell, flipped and clamped as the spec does
            assert vv == h - min(max(int(mpmath.floor(vr)), 0), h - 1) - 1
            assert hh == w - min(max(int(mpmath.floor(hr)), 0), w - 1) - 1
            checked += 1
    assert checked > 300


def test_sphere_robustness_detects_knife_edge():
    # equator with an even height: vr = height/2 exactly in real arithmetic; acos(0) one
    # ulp low or high moves it across the integer
    args = ((0.0, 0.0, 0.0), 1.0, (0.0, 0.0, 1.0), 101, 50, "lecture")
    assert not O.sphere_robust(*args)
    assert not O.sphere_margin_ok(*args)
    args = ((0.0, 0.0, 0.0), 1.0, (0.0, 0.0, 1.0), 101, 51, "lecture")
    assert O.sphere_robust(*args) and O.sphere_margin_ok(*args)


def test_sphere_uses_numpy_libm_not_math():
    assert O.numpy_sphere((0.0, 0.0, 0.0), 1.0, (0.6, 0.0, 0.8), 101, 51, "lecture") == [29, 25]
    assert np.arccos(np.float64(0.6)) == pytest.approx(math.acos(0.6), rel=1e-15)


def test_outcome_codes():
    assert O.outcome("texture.stripes", {"x": "NaN", "mode": "lecture"}) == ("error", "invalid_argument")
    assert O.outcome("texture.stripes", {"x": "Infinity", "mode": "lecture"}) == ("error", "out_of_range")
    assert O.outcome("texture.tile", {"x": 1.0, "y": 1.0, "width": 0, "height": 1, "mode": "lecture"}) == \
        ("error", "invalid_argument")
    assert O.outcome("uv.sphere", {"center": [0, 0, 0], "radius": 1, "point": [0, 2, 0], "width": 3,
                                   "height": 3, "variant": "atan2"}) == ("error", "degenerate")
