"""Unit tests of cgref.texture and cgref.uv (spec/texture.md). The shared vectors of
cases/texture and cases/uv run in-process in test_vectors.py."""

from __future__ import annotations

import math
import struct

import pytest
from hypothesis import given, settings, strategies as st

from cgref import texture, uv, vec3
from cgref.errors import CgError
from cgref.texture import Image

def bits(x: float) -> int:
    return struct.unpack("<q", struct.pack("<d", x))[0]


def code(fn, *args) -> str:
    with pytest.raises(CgError) as e:
        fn(*args)
    return e.value.code


# --- conversions -------------------------------------------------------------------------

def test_floor_int32():
    assert texture.floor_int32(-0.5) == -1
    assert texture.floor_int32(-0.0) == 0
    assert texture.floor_int32(2147483647.9) == 2147483647
    assert code(texture.floor_int32, -2147483648.5) == "out_of_range"
    assert code(texture.floor_int32, math.inf) == "out_of_range"
    assert code(texture.floor_int32, math.nan) == "invalid_argument"


# --- stripes and checks --------------------------------------------------------------------

def test_lecture_stripes_negative_side_is_all_red():
    # spec/texture.md#cross-zero: C's % of a negative int is <= 0 < 25.
    for x in range(-2000, 0):
        assert texture.stripes(float(x) - 0.5, "lecture") == "red"
    assert texture.stripes(24.999, "lecture") == "red"
    assert texture.stripes(25.0, "lecture") == "blue"


def test_periodic_stripes_are_seamless():
    for k in range(-40, 40):
        assert texture.stripes(50.0 * k, "periodic") == "red"
        assert texture.stripes(50.0 * k + 24.5, "periodic") == "red"
        assert texture.stripes(50.0 * k + 25.0, "periodic") == "blue"
        assert texture.stripes(50.0 * k - 0.5, "periodic") == "blue"


def test_stripes_errors():
    assert code(texture.stripes, math.nan, "lecture") == "invalid_argument"
    assert code(texture.stripes, math.inf, "periodic") == "out_of_range"
    assert code(texture.stripes, 2147483648.0, "lecture") == "out_of_range"
    assert code(texture.stripes, 1.0, "Lecture") == "invalid_argument"


def test_checks_quadrants_in_lecture_mode():
    assert texture.checks(-30.0, -30.0, "lecture") == "cyan"          # solid cyan
    assert texture.checks(-10.0, 30.0, "lecture") == "magenta"        # horizontal stripes
    assert texture.checks(-10.0, 60.0, "lecture") == "cyan"
    assert texture.checks(30.0, -10.0, "lecture") == "magenta"        # vertical stripes
    assert texture.checks(30.0, 30.0, "lecture") == "cyan"            # >= 25, not >= 235


def test_checks_periodic_across_origin():
    assert texture.checks(-0.5, -0.5, "periodic") == "cyan"
    assert texture.checks(-0.5, 0.5, "periodic") == "magenta"
    assert texture.checks(0.5, -0.5, "periodic") == "magenta"


# --- tile and stretch ----------------------------------------------------------------------

def test_tile_lecture_returns_c_negative_index():
    assert texture.tile(-7.0, 0.0, 30, 30, "lecture") == (-7, 0)
    assert texture.tile(-7.0, 0.0, 30, 30, "periodic") == (23, 0)
    assert texture.tile(2147483647.0, -2147483648.0, 2147483647, 2147483647, "lecture") == (0, -1)
    assert code(texture.tile, 1.0, 1.0, 0, 5, "lecture") == "invalid_argument"
    assert code(texture.tile, 1.0, 1.0, 2**31, 5, "lecture") == "invalid_argument"


@given(st.floats(-1e6, 1e6), st.floats(-1e6, 1e6), st.integers(1, 1000), st.integers(1, 1000))
def test_tile_periodic_in_range(x, y, w, h):
    i, j = texture.tile(x, y, w, h, "periodic")
    assert 0 <= i < w and 0 <= j < h
    li, lj = texture.tile(x, y, w, h, "lecture")
    assert -w < li < w and -h < lj < h
    if x >= 0:
        assert li == i


def test_stretch_edges_and_clamp():
    r = (0.0, 0.0, 100.0, 50.0)
    assert texture.stretch(0.0, 50.0, r, 10, 5) == (0, 0)
    assert texture.stretch(100.0, 0.0, r, 10, 5) == (9, 4)
    assert texture.stretch(-1e6, 1e6, r, 10, 5) == (0, 0)
    assert texture.stretch(-0.0, 50.0, r, 10, 5) == (0, 0)
    # divide first: the knife-edge of spec/texture.md#stretch
    assert texture.stretch(0.09999999999999999, 0.5, (0.0, 0.0, 0.3, 1.0), 3, 1) == (1, 0)
    assert code(texture.stretch, 0.5, 0.5, (1.0, 0.0, 1.0, 1.0), 3, 3) == "degenerate"
    assert code(texture.stretch, 0.5, 0.5, (1.0, 0.0, 0.0, 1.0), 3, 3) == "invalid_argument"
    assert code(texture.stretch, 0.0, 0.5, (-1e308, 0.0, 1e308, 1.0), 3, 3) == "out_of_range"


@given(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.integers(1, 2**31 - 1), st.integers(1, 64))
def test_stretch_always_in_image(x, y, w, h):
    i, j = texture.stretch(x, y, (-10.0, -5.0, 10.0, 5.0), w, h)
    assert 0 <= i < w and 0 <= j < h


# --- sample --------------------------------------------------------------------------------

IMG = Image(3, 2, 3, 255, (255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 128, 64, 32, 255, 255, 255))


def test_sample_indexes_column_then_row():
    assert texture.sample(IMG, 1, 0, 1.0) == (0.0, 1.0, 0.0)        # column 1, row 0
    assert texture.sample(IMG, 0, 1, 1.0) == (10 / 255, 20 / 255, 30 / 255)
    assert code(texture.sample, IMG, 1, 2, 1.0) == "out_of_range"


def test_sample_clip_never_negative_zero():
    r = texture.sample(IMG, 0, 0, -1.0)
    assert all(bits(c) == 0 for c in r)
    assert texture.sample(IMG, 1, 1, 2.0)[0] == 1.0


def test_sample_maxval_and_gray():
    img16 = Image(1, 1, 3, 65535, (65535, 32768, 0))
    assert texture.sample(img16, 0, 0, 1.0) == (1.0, 32768 / 65535, 0.0)
    gray = Image(2, 1, 1, 255, (0, 51))
    assert texture.sample(gray, 1, 0, 1.0) == (0.2, 0.2, 0.2)


def test_sample_bad_images():
    assert code(texture.sample, Image(1, 1, 3, 255, (256, 0, 0)), 0, 0, 1.0) == "invalid_argument"
    assert code(texture.sample, Image(1, 1, 2, 255, (0, 0)), 0, 0, 1.0) == "invalid_argument"
    assert code(texture.sample, Image(1, 1, 3, 255, (0, 0)), 0, 0, 1.0) == "invalid_argument"
    assert code(texture.sample, Image(0, 0, 3, 255, ()), 0, 0, 1.0) == "out_of_range"
    assert code(texture.sample, IMG, 2**63, 0, 1.0) == "invalid_argument"
    assert code(texture.sample, IMG, 2**63 - 1, 0, 1.0) == "out_of_range"


# --- plane basis and coordinates ------------------------------------------------------------

vecs = st.lists(st.floats(-100, 100), min_size=3, max_size=3).map(tuple)


@settings(max_examples=300)
@given(vecs, vecs, vecs)
def test_plane_basis_is_orthonormal_and_right_handed(n, p0, p1):
    try:
        b = uv.plane_basis(n, p0, p1)
    except CgError as e:
        assert e.code == "degenerate"
        return
    u, v, big_n = b["u"], b["v"], b["n"]
    for a in (u, v, big_n):
        assert abs(vec3.dot(a, a) - 1.0) < 1e-15
    # the double projection keeps u perpendicular to N to rounding at every angle
    assert abs(vec3.dot(u, v)) < 1e-15 and abs(vec3.dot(u, big_n)) < 1e-15 and abs(vec3.dot(v, big_n)) < 1e-15
    w = vec3.cross(u, v)
    assert all(abs(w[i] - big_n[i]) < 1e-15 for i in range(3))
    # and the basis it returns is accepted by plane_coords
    uv.plane_coords(p1, p0, u, v)


def test_plane_basis_projects_off_plane_point():
    b = uv.plane_basis((0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (3.0, 4.0, 12.0))
    assert b["u"] == (0.6, 0.8, 0.0) and b["v"] == (-0.8, 0.6, 0.0)


def test_plane_basis_degenerate():
    assert code(uv.plane_basis, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0)) == "degenerate"
    assert code(uv.plane_basis, (0.0, 0.0, 1.0), (1.0, 2.0, 3.0), (1.0, 2.0, 3.0)) == "degenerate"
    assert code(uv.plane_basis, (1.0, 1.0, 1.0), (0.0, 0.0, 0.0), (2.0, 2.0, 2.0)) == "degenerate"
    assert code(uv.plane_basis, (1e-160, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)) == "degenerate"
    assert code(uv.plane_basis, (0.0, 0.0, 0.0), (-1e308, 0.0, 0.0), (1e308, 0.0, 0.0)) == "out_of_range"


def test_plane_coords_drops_normal_component():
    ux, uy = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
    assert uv.plane_coords((4.0, 6.0, 100.0), (1.0, 2.0, 3.0), ux, uy) == (3.0, 4.0)
    a, b = uv.plane_coords((-0.0, -0.0, -0.0), (0.0, 0.0, 0.0), ux, uy)
    assert bits(a) == bits(-0.0) and bits(b) == bits(-0.0)
    assert code(uv.plane_coords, (0.0,) * 3, (0.0,) * 3, (1e200, 0.0, 0.0), uy) == "degenerate"


# --- triangle ------------------------------------------------------------------------------

def test_triangle_vertices_and_edges_exact():
    a, b, c = (0.0, 0.0, 0.0), (4.0, 0.0, 0.0), (0.0, 4.0, 0.0)
    t = ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))
    for p, want in (((0.0, 0.0, 0.0), (1.0, 0.0, 0.0)), ((4.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
                    ((0.0, 4.0, 0.0), (0.0, 0.0, 1.0)), ((2.0, 2.0, 0.0), (0.0, 0.5, 0.5))):
        r = uv.triangle(a, b, c, p, *t)
        assert r["bary"] == want and r["inside"] is True


@settings(max_examples=300)
@given(vecs, vecs, vecs)
def test_triangle_vertex_b_is_exact_for_any_triangle(a, b, c):
    try:
        r = uv.triangle(a, b, c, b, (0.0, 0.0), (1.0, 0.0), (0.0, 1.0))
    except CgError as e:
        assert e.code == "degenerate"
        return
    assert r["bary"][1] == 1.0 and r["bary"][2] == 0.0 and r["inside"]


def test_triangle_degenerate():
    t = ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))
    assert code(uv.triangle, (0.0,) * 3, (1.0, 1.0, 1.0), (2.0, 2.0, 2.0), (0.5,) * 3, *t) == "degenerate"
    assert code(uv.triangle, (0.0,) * 3, (1e-80, 0.0, 0.0), (0.0, 1e-80, 0.0), (0.0,) * 3, *t) == "degenerate"


# --- sphere --------------------------------------------------------------------------------

def test_sphere_poles_and_seams():
    o = (0.0, 0.0, 0.0)
    assert uv.sphere(o, 1.0, (0.0, 1.0, 0.0), 101, 51, "lecture") == (50, 50)
    assert uv.sphere(o, 1.0, (0.0, -1.0, 0.0), 101, 51, "lecture") == (50, 0)
    assert uv.sphere(o, 1.0, (1.0, 0.0, 0.0), 101, 51, "lecture") == (0, 25)
    assert uv.sphere(o, 1.0, (1.0, 0.0, -0.0), 101, 51, "lecture") == (0, 25)
    assert uv.sphere(o, 1.0, (0.6, 0.8, 0.0), 101, 51, "lecture") == (0, 40)   # not the top row
    assert uv.sphere(o, 1.0, (0.0, 0.0, -1.0), 101, 51, "atan2") == (0, 25)
    assert uv.sphere(o, 1.0, (-0.0, 0.0, -1.0), 101, 51, "atan2") == (0, 25)


@settings(max_examples=300)
@given(st.floats(-1, 1), st.floats(-1, 1), st.floats(0.01, 1))
def test_sphere_lecture_back_is_half_turn_of_front(x, y, z):
    n = math.sqrt(x * x + y * y + z * z)
    p = (x / n, y / n, z / n)
    q = (-p[0], p[1], -p[2])
    # same exact x/z and y, so the same pixel, bit for bit
    o = (0.0, 0.0, 0.0)
    assert uv.sphere(o, 1.0, p, 97, 61, "lecture") == uv.sphere(o, 1.0, q, 97, 61, "lecture")


def test_sphere_errors():
    o = (0.0, 0.0, 0.0)
    assert code(uv.sphere, o, 1.0, (0.0, 1.00001, 0.0), 3, 3, "lecture") == "degenerate"
    assert code(uv.sphere, o, -1.0, (0.0, 1.0, 0.0), 3, 3, "lecture") == "degenerate"
    assert code(uv.sphere, (-1e308, 0.0, 0.0), -1.0, (1e308, 0.0, 0.0), 3, 3, "lecture") == "out_of_range"
    assert code(uv.sphere, o, 1.0, (0.0, 1.0, 0.0), 0, 3, "lecture") == "invalid_argument"
    assert code(uv.sphere, o, 1.0, (0.0, 1.0, 0.0), 3, 3, "mercator") == "invalid_argument"
