"""The bump oracle checked against mathematics (spec/bump.md).

* The IEEE emulation rounds like the hardware and keeps IEEE's signed zeros.
* Every pattern's bu, bv are central differences of its own height b (high precision).
* Every frame's du, dv are the partial derivatives of its P(uu, vv), n its outward normal.
* bump.apply and the unit form of bump.blinn_normal give the finite-difference normal of
  the displaced surface P + eps*B*n on every surface frame: this proves the sign
  convention (the opposite sign misses by twice the perturbation).
* bump.exact_normal is the finite-difference normal of P + B*N with nothing dropped, and
  the lecture form is that of P + (B - B0)*N at the point.
"""

from __future__ import annotations

import json
import math
import random
import struct

import mpmath
import pytest

from cgspec.oracle import bump as O
from cgspec.paths import CASES
from cgspec.vectors import bump as G


def bits(x: float) -> bytes:
    return struct.pack("<d", x)


def load(name: str) -> list[dict]:
    return json.loads((CASES / "bump" / f"{name}.json").read_text(encoding="utf-8"))["cases"]


# ---- IEEE emulation ---------------------------------------------------------------------

def test_emulation_rounds_like_the_hardware():
    rng = random.Random(7)
    for _ in range(20000):
        a = rng.uniform(-1, 1) * 2.0 ** rng.randint(-1074, 1000)
        b = rng.uniform(-1, 1) * 2.0 ** rng.randint(-60, 60)
        for x, y in ((a, b), (b, a)):
            assert bits(O.f_add(x, y)) == bits(x + y)
            assert bits(O.f_mul(x, y)) == bits(x * y)
            if y != 0:
                assert bits(O.f_div(x, y)) == bits(x / y)
                assert bits(O.f_fmod(x, y)) == bits(math.fmod(x, y))
        assert bits(O.f_sqrt(abs(a))) == bits(math.sqrt(abs(a)))


@pytest.mark.parametrize("op,a,b,want", [
    (O.f_add, 0.0, -0.0, 0.0), (O.f_add, -0.0, -0.0, -0.0), (O.f_sub, 0.0, 0.0, 0.0),
    (O.f_sub, -0.0, 0.0, -0.0), (O.f_mul, -1.0, 0.0, -0.0), (O.f_mul, -1e-200, 1e-200, -0.0),
    (O.f_div, 0.0, -1.0, -0.0), (O.f_add, 1.5, -1.5, 0.0), (O.f_fmod, -64.0, 64.0, -0.0)])
def test_emulation_signed_zeros(op, a, b, want):
    assert bits(op(a, b)) == bits(want)


def test_emulation_overflow_and_sqrt_of_negative_zero():
    assert O.f_mul(1e200, 1e200) == math.inf
    assert bits(O.f_sqrt(-0.0)) == bits(-0.0)
    assert math.isnan(O.f_sqrt(-1.0))


def test_libm_values_are_correctly_rounded():
    with mpmath.workprec(300):
        for x in (0.6, 0.8, -0.3, 1e-9, 0.999999999999):
            exact = mpmath.acos(mpmath.mpf(x))
            got = O.acos_rn(x)
            assert abs(mpmath.mpf(got) - exact) <= mpmath.mpf(2) ** -53 * abs(exact)
        for x in (0.75, -1e10, 3.0, 1e-300):
            exact = mpmath.atan(mpmath.mpf(x))
            assert abs(mpmath.mpf(O.atan_rn(x)) - exact) <= mpmath.mpf(2) ** -53 * abs(exact)
    assert O.acos_rn(1.0) == 0.0 and O.acos_rn(-1.0) == math.pi and O.acos_rn(0.0) == math.pi / 2
    assert O.atan_rn(math.inf) == math.pi / 2 and bits(O.atan_rn(-0.0)) == bits(-0.0)


# ---- (1) patterns: bu, bv are the gradient of b -----------------------------------------

PATTERN_CASES = [c for c in load("pattern") if "expect" in c]


@pytest.mark.parametrize("case", PATTERN_CASES, ids=[c["id"] for c in PATTERN_CASES])
def test_pattern_gradient_is_central_difference_of_height(case):
    a = case["args"]
    uu, vv = float(a["uu"]), float(a["vv"])
    assert O.check_pattern(a["name"], uu, vv, case["expect"]) == []


def test_dimples_is_the_lecture_depression():
    # b = 10 - sqrt(r2): the lecture's Bu = iu/sqrt(r2) is its gradient, so a dimple.
    got = O.pattern("dimples", 24.0, 15.0)
    assert got == {"b": -2.0, "bu": 0.75, "bv": 0.0}
    with mpmath.workdps(50):
        f = O.mp_pattern_height("dimples")
        assert abs(O.fd_partial(f, mpmath.mpf(9), mpmath.mpf(0), 0) - mpmath.mpf(0.75)) < 1e-20


# ---- frames: du, dv are the partials, n the outward normal ------------------------------

FRAME_CASES = [c for c in load("frame") if "expect" in c and c["expect"]["hit"]
               and "dv" in c["expect"]]


@pytest.mark.parametrize("case", FRAME_CASES, ids=[c["id"] for c in FRAME_CASES])
def test_frame_is_the_parametrised_surface(case):
    a = case["args"]
    params = {k: float(v) for k, v in a["params"].items()}
    assert O.check_frame(a["surface"], float(a["x"]), float(a["y"]), params, case["expect"]) == []


def test_handedness_table():
    for surface, sign in O.HANDEDNESS.items():
        fr = O.frame(surface, 30.0, 40.0, {})
        c = O.v_cross(fr["du"], fr["dv"])
        assert math.copysign(1, O.v_dot(c, fr["n"])) == sign, surface


def test_misses_have_only_nulls():
    for c in load("frame"):
        if "expect" in c and not c["expect"]["hit"]:
            assert all(v is None for k, v in c["expect"].items() if k != "hit"), c["id"]


# ---- (2) the sign convention: apply and Blinn's unit form on every frame ----------------

SAMPLES = list(G.frame_samples(G.SEEDS["apply"], 60))


@pytest.mark.parametrize("s", SAMPLES, ids=[f"{s['surface']}-{s['pattern']}-{s['i']}" for s in SAMPLES])
def test_apply_and_unit_form_are_the_displaced_normal(s):
    r = O.check_apply(s["surface"], {}, s["pattern"], s["x"], s["y"])
    small, exact = r["small"], r["exact"]
    # eps = 2^-20, B not shifted: agreement to O(eps^2), far below the O(eps) change.
    assert small["apply"] <= 1e-12 + 1e-6 * small["change"]
    assert small["blinn_unit"] <= 1e-12 + 1e-6 * small["change"]
    # eps = 1, B - B(u0, v0): Blinn's unit form is exact at the point.
    assert exact["apply"] <= 1e-12
    assert exact["blinn_unit"] <= 1e-12
    if exact["change"] > 1e-6:
        # the opposite convention misses by about twice the change
        assert exact["flipped"] > 0.5 * exact["change"]
        assert small["flipped"] > 0.5 * small["change"]


def test_every_surface_is_sampled():
    assert {s["surface"] for s in SAMPLES} == set(O.SURFACES)


def _frame_derived(name: str) -> list[dict]:
    return [c for c in load(name) if "frame-derived" in c.get("flags", [])]


def _sample_of(case: dict, seed: int, count: int) -> dict:
    i = int(case["id"].rsplit("-", 1)[1])
    for s in G.frame_samples(seed, count):
        if s["i"] == i:
            return s
    raise AssertionError(case["id"])


def test_apply_vectors_are_displaced_normals():
    """Every frame-derived apply vector: its expected normal is the finite-difference
    normal of P + (B - B0) n at the pixel (eps = 1, exact at the point)."""
    samples = {s["i"]: s for s in G.frame_samples(G.SEEDS["apply"], 150)}
    cases = [c for c in _frame_derived("apply") if c["args"].get("form", "spec") == "spec"]
    assert len(cases) == 150
    with mpmath.workdps(O.MP_DPS):
        for c in cases:
            s = samples[int(c["id"].rsplit("-", 1)[1])]
            truth = O.displaced_unit_normal(s["surface"], {}, s["pattern"], s["frame"]["uu"],
                                            s["frame"]["vv"], 1.0, True)
            assert O.max_abs_diff(c["expect"], truth) <= 1e-12, c["id"]


def test_lecture_form_vectors_raise_along_n():
    """Form lecture on the plane and the big sphere: the slides' N + Bu Du - Bv Dv, whose tilt
    has the direction of the true normal's of P + eps B n along each pattern axis
    (spec/bump.md#convention), and whose value is that sum of the vectors given."""
    from fractions import Fraction as F
    cases = [c for c in load("apply") if c["args"].get("form") == "lecture" and "frame-derived" in c["flags"]]
    assert len(cases) == 30 and {c["id"].split("-")[1] for c in cases} == {"plane", "sphere"}
    samples = {s["i"]: s for s in G.frame_samples(G.SEEDS["apply"] + 2, 400)}
    for c in cases[:8]:
        s = samples[int(c["id"].rsplit("-", 1)[1])]
        cos = O.lecture_tilt_cosines(s["surface"], s["x"], s["y"])
        assert cos["cos_minus_u"] > 1 - 1e-9 and cos["cos_minus_v"] > 1 - 1e-9, c["id"]
        assert cos["cos_plus_v"] < -1 + 1e-9, c["id"]          # "+ Bv Dv" would dent along vv
        a = c["args"]
        exact = [F(a["n"][k]) + (F(a["bu"]) * F(a["du"][k]) - F(a["bv"]) * F(a["dv"][k])) for k in range(3)]
        assert all(abs(F(c["expect"][k]) - exact[k]) <= abs(exact[k]) * F(1, 2**50) + F(1, 2**1000)
                   for k in range(3)), c["id"]


def test_blinn_vectors_are_displaced_normals():
    """Frame-derived Blinn vectors: the unit form's N' has the direction of the normal of
    P + (B - B0) N/|N|; the lecture form's N' is exactly Q_u x Q_v of P + (B - B0) N."""
    samples = {s["i"]: s for s in G.frame_samples(G.SEEDS["blinn_normal"], 120)}
    cases = _frame_derived("blinn_normal")
    assert len(cases) == 120
    with mpmath.workdps(O.MP_DPS):
        for c in cases:
            s = samples[int(c["id"].rsplit("-", 1)[1])]
            P = O.mp_surface(s["surface"], {})
            B = O.mp_pattern_height(s["pattern"])
            u0, v0 = mpmath.mpf(s["frame"]["uu"]), mpmath.mpf(s["frame"]["vv"])
            sign = O.HANDEDNESS[s["surface"]]
            if c["args"]["form"] == "unit":
                # Blinn's N = Pu x Pv of the (possibly swapped) frame is the outward side
                truth = O.displaced_unit_normal(s["surface"], {}, s["pattern"], u0, v0, 1.0, True)
                got = O.mp_unit(tuple(mpmath.mpf(x) for x in c["expect"]["n_prime"]))
                assert O.max_abs_diff(got, truth) <= 1e-12, c["id"]
            else:
                # the lecture's displacement along the unnormalised N of the frame passed
                if sign < 0:   # (Pu, Pv) = (dv, du): parameters (vv, uu)
                    Pf = lambda a, b: P(b, a)               # noqa: E731
                    Bf = lambda a, b: B(b, a)               # noqa: E731
                    a0, b0 = v0, u0
                else:
                    Pf, Bf, a0, b0 = P, B, u0, v0
                q = O.displaced_normal(Pf, Bf, O.mp_lecture_normal(Pf), a0, b0, True, 1)
                size = max(abs(x) for x in q)
                err = max(abs(mpmath.mpf(g) - w) for g, w in zip(c["expect"]["n_prime"], q))
                assert err <= 1e-12 * (1 + size), c["id"]


# ---- (3) exact_normal: nothing dropped --------------------------------------------------

def test_exact_normal_vectors_are_displaced_normals():
    samples = {s["i"]: s for s in G.frame_samples(G.SEEDS["exact_normal"], 130)}
    cases = _frame_derived("exact_normal")
    assert len(cases) == 130
    for c in cases:
        s = samples[int(c["id"].rsplit("-", 1)[1])]
        err = O.check_exact_normal(s["surface"], {}, s["pattern"], s["frame"]["uu"],
                                   s["frame"]["vv"], c["expect"]["n_prime"], c["args"])
        assert err <= 1e-9, (c["id"], err)


def test_dropped_terms_matter():
    """On the big sphere with a raised cap, exact and Blinn differ by the B Nu terms."""
    s = next(s for s in G.frame_samples(G.SEEDS["exact_normal"], 130)
             if s["surface"] == "sphere" and s["pat"]["b"] != 0)
    fr, pt = s["frame"], s["pat"]
    nu, nv = O.lecture_normal_partials("sphere", {}, fr["uu"], fr["vv"])
    ex = O.exact_normal(fr["du"], fr["dv"], nu, nv, pt["b"], pt["bu"], pt["bv"])["n_prime"]
    bl = O.blinn_normal(fr["du"], fr["dv"], pt["bu"], pt["bv"], "lecture")["n_prime"]
    assert O.max_abs_diff(ex, bl) > 1e-3


# ---- the JSON front end agrees with the pipeline ----------------------------------------

def test_call_decodes_like_the_spec():
    assert O.call("bump.pattern", {"name": "dimples", "uu": 24, "vv": 15}) == \
        {"b": -2.0, "bu": 0.75, "bv": 0.0}
    with pytest.raises(O.SpecError) as e:
        O.call("bump.pattern", {"name": "dimples", "uu": "NaN", "vv": 0.0})
    assert e.value.code == "invalid_argument"
    with pytest.raises(O.SpecError) as e:
        O.call("bump.image_gradient", {"image": {"width": 1, "height": 1, "channels": 1,
                                                 "maxval": 1, "pixels": [0]},
                                       "u": 1.0, "v": 0, "scale": 1.0, "edge": "clamp"})
    assert e.value.code == "invalid_argument"


def test_pattern_check_near_a_cell_border():
    # uu = -2^-60: the exact gradient (s = 16 - 2^-60) and cell()'s rounding to the border
    # (s = -16) are both accepted; anything else is not.
    uu, vv = -(2.0 ** -60), 21.0
    b, bu, bv = 0.4272184569608403, 0.18208008785988117, -0.056900027456212865
    assert O.check_pattern("ripples", uu, vv, {"b": b, "bu": bu, "bv": bv}) == []
    assert O.check_pattern("ripples", uu, vv, {"b": b, "bu": -bu, "bv": bv}) == []
    assert O.check_pattern("ripples", uu, vv, {"b": b, "bu": 0.0, "bv": bv}) != []
    # far from a border the rounding allowance does not apply
    assert O.check_pattern("ripples", 1.0 - 2.0 ** -60, vv, {"b": b, "bu": bu, "bv": bv}) != []
