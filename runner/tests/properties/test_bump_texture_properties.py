"""Bump, texture, uv and PPM invariants (issue 5), proven against each implementation through
the protocol. Tolerances are stated with their reason; exact properties are compared exactly."""

from __future__ import annotations

import base64
import io
import math
import shutil
import subprocess

import pytest
from batched import given_batched
from hypothesis import assume, example, strategies as st

from cgspec.strategies import ORTHONORMAL_PAIRS, PATTERNS, args_for, ppm_bytes

moderate = st.one_of(st.integers(-64, 64).map(float),
                     st.floats(-1e3, 1e3, allow_nan=False).filter(lambda x: x == 0 or abs(x) > 1e-3))
vec = st.lists(moderate, min_size=3, max_size=3)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def cross(a, b):
    return [a[(i + 1) % 3] * b[(i + 2) % 3] - a[(i + 2) % 3] * b[(i + 1) % 3] for i in range(3)]


# --- bump ---------------------------------------------------------------------------------

@given_batched(vec, vec, moderate, moderate, st.sampled_from(["lecture", "unit"]))
def test_d_lies_in_the_tangent_plane(impl, pu, pv, bu, bv, form):
    r = impl.value("bump.blinn_normal", {"pu": pu, "pv": pv, "bu": bu, "bv": bv, "form": form})
    if r is None:
        return
    n, d = r["n"], r["d"]
    # D is a combination of N x Pv and N x Pu, both orthogonal to N: D.N is rounding only
    assert abs(dot(d, n)) <= 1e-12 * norm(d) * norm(n) + 1e-300


@given_batched(vec, vec, st.sampled_from(["lecture", "unit"]))
def test_no_bump_leaves_the_normal(impl, pu, pv, form):
    r = impl.value("bump.blinn_normal", {"pu": pu, "pv": pv, "bu": 0.0, "bv": 0.0, "form": form})
    if r is not None:
        assert r["n_prime"] == r["n"]      # == : 0.0 and -0.0 alike


@given_batched(vec, vec, moderate, moderate, st.integers(-4, 4), st.integers(-4, 4))
def test_unit_form_does_not_depend_on_the_parametrisation(impl, pu, pv, bu, bv, i, j):
    """Scaling Pu by s = 2^i (so u by 1/s, hence bu by s) and Pv by t = 2^j scales N' = N + D/|N|
    by exactly s*t: every product scales by a power of two and sqrt(4^k x) = 2^k sqrt(x)."""
    s, t = 2.0 ** i, 2.0 ** j
    base = impl.value("bump.blinn_normal", {"pu": pu, "pv": pv, "bu": bu, "bv": bv, "form": "unit"})
    assume(base is not None)
    assume(all(v == 0 or 1e-100 < abs(v) < 1e100 for v in base["n_prime"] + base["d"] + base["n"]))
    scaled = impl.value("bump.blinn_normal", {"pu": [s * c for c in pu], "pv": [t * c for c in pv],
                                              "bu": s * bu, "bv": t * bv, "form": "unit"})
    assert scaled["n_prime"] == [s * t * c for c in base["n_prime"]]


@given_batched(vec, vec, vec, moderate, moderate)
def test_apply_returns_unit_vectors(impl, n, du, dv, bu, bv):
    r = impl.value("bump.apply", {"n": n, "du": du, "dv": dv, "bu": bu, "bv": bv})
    if r is not None:
        assert abs(dot(r, r) - 1.0) <= 4e-16 * 8     # a normalised vector: a few roundings from 1


@given_batched(st.sampled_from([p for p in PATTERNS if p != "dimples"]),
       st.floats(-200, 200, allow_nan=False), st.floats(-200, 200, allow_nan=False))
@example(name="ripples", uu=0.0, vv=16.0625)     # long profile: a shallow crease at a cell border
def test_pattern_gradient_matches_finite_differences(impl, name, uu, vv):
    """Where the height is smooth (the forward and backward differences agree: no crease, rim or
    cell border between them), the central difference converges to the analytic gradient.
    Creases are skipped by that test, never by widening the tolerance."""
    def b(u, v):
        return impl.value("bump.pattern", {"name": name, "uu": u, "vv": v})["b"]
    g = impl.value("bump.pattern", {"name": name, "uu": uu, "vv": vv})
    h = 1e-6
    b0 = g["b"]
    for axis, want in ((0, g["bu"]), (1, g["bv"])):
        du, dv = (h, 0.0) if axis == 0 else (0.0, h)
        forward = (b(uu + du, vv + dv) - b0) / h
        backward = (b0 - b(uu - du, vv - dv)) / h
        # smooth: the one-sided slopes differ by about h * |b''| (|b''| <= 0.25 for ripples:
        # 2.5e-7) plus rounding (~1e-9); a crease differs by its full slope change. A crease
        # shallower than the 1e-5 threshold passes as smooth, and then its central difference
        # is within half of it (5e-6) of either side: inside the tolerance below.
        if abs(forward - backward) <= 1e-5:
            central = (forward + backward) / 2
            assert abs(central - want) <= 1e-5 * (1 + abs(want)), (name, uu, vv, axis, forward, backward, want)


@given_batched(st.integers(-3, 3), st.integers(-3, 3), st.sampled_from([(0.5, 0.5), (0.0, 0.0), (1.0, 1.0), (0.25, 0.75)]))
def test_dimples_gradient_is_the_lecture_formula(impl, ku, kv, frac):
    """The lecture's Bu = iu / sqrt(r2) on the integer lattice, C's int cast and remainder
    (spec/bump.md): only non-negative cells have dimples; within a unit cell the result is constant."""
    uu, vv = 30 * ku + 15 + frac[0], 30 * kv + 15 + frac[1]
    r = impl.value("bump.pattern", {"name": "dimples", "uu": uu, "vv": vv})
    same = impl.value("bump.pattern", {"name": "dimples", "uu": math.floor(uu) + 0.5, "vv": math.floor(vv) + 0.5})
    assert r == same
    if uu >= 0 and vv >= 0:
        iu, iv = int(uu) % 30 - 15, int(vv) % 30 - 15
        r2 = 225.0 - iu * iu - iv * iv
        if r2 > 100:
            assert r["bu"] == (0.0 if iu == 0 else iu / math.sqrt(r2))
            assert r["bv"] == (0.0 if iv == 0 else iv / math.sqrt(r2))


# --- texture and uv -----------------------------------------------------------------------

period_x = st.one_of(st.integers(-10**6, 10**6).map(float), st.integers(-10**6, 10**6).map(lambda i: i / 8.0),
                     st.sampled_from([-50.0, -25.0, -1.0, -0.5, -0.0, 0.0, 24.999999, 25.0, 49.99]))


@given_batched(period_x, st.integers(-3, 3))
def test_periodic_stripes_have_period_50_across_zero(impl, x, k):
    a = impl.value("texture.stripes", {"x": x, "mode": "periodic"})
    b = impl.value("texture.stripes", {"x": x + 50.0 * k, "mode": "periodic"})
    assert a == b


@given_batched(period_x, period_x, st.integers(-3, 3), st.integers(-3, 3))
def test_periodic_checks_have_period_50_across_zero(impl, x, y, i, j):
    a = impl.value("texture.checks", {"x": x, "y": y, "mode": "periodic"})
    b = impl.value("texture.checks", {"x": x + 50.0 * i, "y": y + 50.0 * j, "mode": "periodic"})
    assert a == b


@given_batched(st.sampled_from(ORTHONORMAL_PAIRS), vec, moderate, moderate)
def test_plane_coords_inverts_the_plane_equation(impl, uv, p0, a, b):
    u, v = uv
    p = [p0[i] + a * u[i] + b * v[i] for i in range(3)]
    got = impl.value("uv.plane_coords", {"p": p, "p0": p0, "u": u, "v": v})
    scale = max(1.0, *map(abs, p0), abs(a), abs(b))
    assert abs(got[0] - a) <= 1e-13 * scale and abs(got[1] - b) <= 1e-13 * scale


@given_batched(args_for("uv.triangle"))
# long profile: a sliver (the Gram system's error), and a P off the plane by 9.9e-9
@example(args={"a": [1.0, 0.0, 0.0], "b": [-1.0, 0.0, 0.0], "c": [0.0, 1e-05, 0.0], "p": [0.0, 1.0, 0.0],
               "ta": [0.0, 0.0], "tb": [0.0, 0.0], "tc": [0.0, 0.0]})
@example(args={"a": [0.0, 0.0, 1.0], "b": [-1.0, 0.0, 0.0], "c": [0.0, 5.960464477539063e-08, -11.0],
               "p": [1.0, 0.0, 0.0], "ta": [0.0, 0.0], "tb": [0.0, 0.0], "tc": [0.0, 0.0]})
def test_barycentric_weights_sum_to_one_and_reproduce_p(impl, args):
    assume(all(isinstance(c, float) for k in ("a", "b", "c", "p") for c in args[k]))
    r = impl.value("uv.triangle", args)
    if r is None:
        return
    w = r["bary"]
    assert abs(w[0] + w[1] + w[2] - 1.0) <= 1e-12 * (1 + sum(map(abs, w)))
    scale = max(1.0, *(abs(c) for k in ("a", "b", "c") for c in args[k]))
    v0, v1, v2 = ([args[k][i] - args["a"][i] for i in range(3)] for k in ("b", "c", "p"))
    plane_n = cross(v0, v1)
    off_plane = abs(dot(plane_n, v2)) / max(norm(plane_n), 1e-300)
    if off_plane <= 1e-9 * scale:      # P in the plane: the weights rebuild it
        rebuilt = [w[0] * args["a"][i] + w[1] * args["b"][i] + w[2] * args["c"][i] for i in range(3)]
        cond = scale * scale / max(norm(plane_n), 1e-300)   # ill-conditioned for slivers
        # The Gram system's denominator m - q carries an error of a few ulps of m
        # (spec/texture.md#triangle), so beta and gamma have relative error about
        # eps * m / denom = eps / sin^2(angle at A): the square of the sliver's condition.
        m = dot(v0, v0) * dot(v1, v1)
        rel = 4 * 2.0 ** -52 * m / (m - dot(v0, v1) ** 2)
        gram = 2 * rel * (abs(w[1]) * norm(v0) + abs(w[2]) * norm(v1))
        # the weights rebuild P's projection onto the plane, off_plane away from P
        assert all(abs(rebuilt[i] - args["p"][i]) <= 1e-12 * scale * max(1.0, cond) + gram + off_plane
                   for i in range(3))


@given_batched(args_for("uv.sphere"))
def test_sphere_mapping_indices_are_in_range(impl, args):
    r = impl.value("uv.sphere", args)
    if r is not None:
        h, v = r
        assert 0 <= h < args["width"] and 0 <= v < args["height"]


# --- PPM ------------------------------------------------------------------------------------

@given_batched(st.one_of(ppm_bytes(), st.binary(max_size=200)), recombinable=False)
def test_ppm_decode_never_crashes(impl, data):
    a = impl.call("ppm.decode", {"data": base64.b64encode(data).decode()})
    assert a.kind in ("result", "error"), (a.kind, a.note)
    if a.kind == "error":
        assert a.code == "malformed" and a.detail in (
            "bad_magic", "bad_header", "maxval_out_of_range", "sample_exceeds_maxval", "truncated", "too_large")
    else:
        img = a.value
        assert len(img["pixels"]) == img["width"] * img["height"] * img["channels"]
        assert all(0 <= s <= img["maxval"] for s in img["pixels"])


@st.composite
def small_rgb(draw):
    w, h = draw(st.integers(1, 6)), draw(st.integers(1, 5))
    return w, h, draw(st.binary(min_size=3 * w * h, max_size=3 * w * h))


@given_batched(small_rgb(), recombinable=False)
def test_ppm_round_trips_what_encoders_write(impl, img):
    """Pillow writes P6; netpbm's pnmtoplainpnm turns it into P3 (installed by make apt-deps)."""
    from PIL import Image
    w, h, raw = img
    buf = io.BytesIO()
    Image.frombytes("RGB", (w, h), raw).save(buf, format="PPM")
    want = {"width": w, "height": h, "channels": 3, "maxval": 255, "pixels": list(raw)}
    assert impl.value("ppm.decode", {"data": base64.b64encode(buf.getvalue()).decode()}) == want
    if shutil.which("pnmtoplainpnm"):
        plain = subprocess.run(["pnmtoplainpnm"], input=buf.getvalue(), capture_output=True, check=True).stdout
        assert plain.startswith(b"P3")
        assert impl.value("ppm.decode", {"data": base64.b64encode(plain).decode()}) == want


def test_netpbm_is_there_for_the_p3_round_trip():
    if not shutil.which("pnmtoplainpnm"):
        pytest.skip("netpbm not installed (make apt-deps installs it)")
