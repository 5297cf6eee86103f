"""Hand-worked vectors for spec/bump.md: literal data, expected values typed in.

Every expected value below was worked out by hand from the pseudo-code of spec/bump.md,
with inputs chosen so that each binary64 operation is exact (small integers, halves,
quarters, Pythagorean triples) or its single rounding is stated in the derivation
("fl(2/51)" is 2/51 rounded to nearest). Nothing here is computed: the helpers only
assemble dicts. runner/tests/test_vectors_bump.py cross-checks every value against the
oracle (cgspec.oracle.bump).

Notation: cross(a, b) = (a1*b2 - a2*b1, a2*b0 - a0*b2, a0*b1 - a1*b0) and
dot(a, b) = (a0*b0 + a1*b1) + a2*b2, as pinned in spec/bump.md#vectors; signs of zero are
tracked through every product (sign = xor of the signs) and sum (+0 unless both -0).
K = fl(PI/360) = 0.008726646259971648, H = PI/2 = 1.5707963267948966 (exact halving).
"""

from __future__ import annotations

from typing import Any

from .common import hand

NAN, INF, NINF = "NaN", "Infinity", "-Infinity"

X = [1.0, 0.0, 0.0]
Y = [0.0, 1.0, 0.0]
Z = [0.0, 0.0, 1.0]
O3 = [0.0, 0.0, 0.0]
K280 = 2.443460952792061          # fl(280 * K)




def bl(pu, pv, bu, bv, form) -> dict[str, Any]:
    return {"pu": pu, "pv": pv, "bu": bu, "bv": bv, "form": form}


def blr(n, a, b, d, n_prime, n_len) -> dict[str, Any]:
    return {"n": n, "a": a, "b": b, "d": d, "n_prime": n_prime, "n_len": n_len}


# =======================================================================================
# bump.blinn_normal
# =======================================================================================

PLANE_N = "n = cross((1,0,0), (0,1,0)) = (0*0 - 0*1, 0*0 - 1*0, 1*1 - 0*0) = (0, 0, 1); " \
          "|N| = sqrt((0 + 0) + 1) = 1; a = cross(n, pv) = (0*0 - 1*1, 1*0 - 0*0, 0*1 - 0*0) " \
          "= (-1, 0, 0); b = cross(n, pu) = (0*0 - 1*0, 1*1 - 0*0, 0*0 - 0*1) = (0, 1, 0)."

BLINN = [
    hand("blinn/plane-lecture", "The lecture's plane frame Pu = (1,0,0), Pv = (0,1,0): N' = "
         "(-bu, -bv, 1), the normal of the height field z = B.", ["plane", "lecture-form"],
         bl(X, Y, 0.5, 0.25, "lecture"),
         expect=blr(Z, [-1.0, 0.0, 0.0], Y, [-0.5, -0.25, 0.0], [-0.5, -0.25, 1.0], 1.0),
         derivation=PLANE_N + " d = (0.5*-1 - 0.25*0, 0.5*0 - 0.25*1, 0.5*0 - 0.25*0) = "
         "(-0.5, -0.25, 0 - 0 = +0); n' = n + d = (-0.5, -0.25, 1)."),
    hand("blinn/plane-unit", "The same in Blinn's unit form: |N| = 1, so D/|N| = D.",
         ["plane", "unit-form"], bl(X, Y, 0.5, 0.25, "unit"),
         expect=blr(Z, [-1.0, 0.0, 0.0], Y, [-0.5, -0.25, 0.0], [-0.5, -0.25, 1.0], 1.0),
         derivation=PLANE_N + " d = (-0.5, -0.25, 0) / 1; n' = (-0.5, -0.25, 1)."),
    hand("blinn/flat", "bu = bv = 0: N' = N, and D's first component is -0.0 (0*-1 - 0*0).",
         ["plane", "zero-sign", "lecture-form"], bl(X, Y, 0.0, 0.0, "lecture"),
         expect=blr(Z, [-1.0, 0.0, 0.0], Y, [-0.0, 0.0, 0.0], Z, 1.0),
         derivation=PLANE_N + " d0 = 0*-1 - 0*0 = -0 - +0 = -0; d1 = 0*0 - 0*1 = +0 - +0 = "
         "+0; d2 = +0; n' = (0 + -0, 0 + 0, 1 + 0) = (+0, +0, 1)."),
    hand("blinn/flat-unit", "bu = bv = 0 in the unit form: -0/1 keeps the sign.",
         ["plane", "zero-sign", "unit-form"], bl(X, Y, 0.0, 0.0, "unit"),
         expect=blr(Z, [-1.0, 0.0, 0.0], Y, [-0.0, 0.0, 0.0], Z, 1.0),
         derivation="As blinn/flat; d/1 = (-0, 0, 0); n' = (0, 0, 1)."),
    hand("blinn/scaled-plane-lecture", "Pu = (2,0,0), Pv = (0,3,0), B = uu + vv: the lecture "
         "form is 6 = |N| times too steep.", ["lecture-vs-unit", "lecture-form"],
         bl([2.0, 0.0, 0.0], [0.0, 3.0, 0.0], 1.0, 1.0, "lecture"),
         expect=blr([0.0, 0.0, 6.0], [-18.0, 0.0, 0.0], [0.0, 12.0, 0.0], [-18.0, -12.0, 0.0],
                    [-18.0, -12.0, 6.0], 6.0),
         derivation="n = (0*0 - 0*3, 0*0 - 2*0, 2*3 - 0*0) = (0, 0, 6), |N| = sqrt(36) = 6; "
         "a = cross((0,0,6), (0,3,0)) = (0*0 - 6*3, 6*0 - 0*0, 0*3 - 0*0) = (-18, 0, 0); "
         "b = cross((0,0,6), (2,0,0)) = (0*0 - 6*0, 6*2 - 0*0, 0*0 - 0*2) = (0, 12, 0); "
         "d = (1*-18 - 1*0, 1*0 - 1*12, 0 - 0) = (-18, -12, 0); n' = (-18, -12, 6), which "
         "is proportional to (-3, -2, 1): slope 3 in x, but B = x/2 + y/3 has slope 1/2."),
    hand("blinn/scaled-plane-unit", "The unit form on the same frame: N' = (-3, -2, 6), "
         "proportional to (-1/2, -1/3, 1), the true normal of z = x/2 + y/3.",
         ["lecture-vs-unit", "unit-form"],
         bl([2.0, 0.0, 0.0], [0.0, 3.0, 0.0], 1.0, 1.0, "unit"),
         expect=blr([0.0, 0.0, 6.0], [-18.0, 0.0, 0.0], [0.0, 12.0, 0.0], [-3.0, -2.0, 0.0],
                    [-3.0, -2.0, 6.0], 6.0),
         derivation="As blinn/scaled-plane-lecture up to D = (-18, -12, 0); d = D/6 = "
         "(-3, -2, 0/6 = +0); n' = (0 + -3, 0 + -2, 6 + 0) = (-3, -2, 6)."),
    hand("blinn/rotated-lecture", "A frame turned 45 degrees and scaled by sqrt 2: "
         "Pu = (1,1,0), Pv = (-1,1,0), bu = 1, bv = 0.5; N has a -0.0.",
         ["zero-sign", "lecture-form"], bl([1.0, 1.0, 0.0], [-1.0, 1.0, 0.0], 1.0, 0.5, "lecture"),
         expect=blr([0.0, -0.0, 2.0], [-2.0, -2.0, 0.0], [-2.0, 2.0, 0.0], [-1.0, -3.0, 0.0],
                    [-1.0, -3.0, 2.0], 2.0),
         derivation="n = (1*0 - 0*1, 0*-1 - 1*0, 1*1 - 1*-1) = (0 - 0, -0 - 0, 1 + 1) = "
         "(+0, -0, 2); |N| = 2. a = cross(n, (-1,1,0)) = (-0*0 - 2*1, 2*-1 - 0*0, 0*1 - "
         "-0*-1) = (-0 - 2, -2 - 0, 0 - 0) = (-2, -2, +0); b = cross(n, (1,1,0)) = (-0*0 - "
         "2*1, 2*1 - 0*0, 0*1 - -0*1) = (-2, 2, 0 - -0 = +0). d = (1*-2 - 0.5*-2, 1*-2 - "
         "0.5*2, 1*0 - 0.5*0) = (-1, -3, 0); n' = (0 + -1, -0 + -3, 2 + 0) = (-1, -3, 2)."),
    hand("blinn/rotated-unit", "The rotated frame in the unit form: N' = (-0.5, -1.5, 2), "
         "proportional to the true normal of B = x/4 + 3y/4.", ["unit-form"],
         bl([1.0, 1.0, 0.0], [-1.0, 1.0, 0.0], 1.0, 0.5, "unit"),
         expect=blr([0.0, -0.0, 2.0], [-2.0, -2.0, 0.0], [-2.0, 2.0, 0.0], [-0.5, -1.5, 0.0],
                    [-0.5, -1.5, 2.0], 2.0),
         derivation="As blinn/rotated-lecture; d = (-1, -3, 0)/2 = (-0.5, -1.5, 0); "
         "n' = (-0.5, -0 + -1.5, 2) = (-0.5, -1.5, 2). With x = u - v, y = u + v, "
         "B = u + v/2 = x/4 + 3y/4: normal (-1/4, -3/4, 1) = (-0.5, -1.5, 2)/2."),
    hand("blinn/left-handed", "Pu = (1,0,0), Pv = (0,-1,0) (the lecture's sphere frame at "
         "its front point, unscaled): N = Pu x Pv = (0,0,-1) points away from the viewer, "
         "and Blinn's formula raises B along that N.", ["left-handed", "zero-sign", "lecture-form"],
         bl(X, [0.0, -1.0, 0.0], 0.5, 0.0, "lecture"),
         expect=blr([0.0, 0.0, -1.0], [-1.0, -0.0, -0.0], [0.0, -1.0, 0.0], [-0.5, 0.0, -0.0],
                    [-0.5, 0.0, -1.0], 1.0),
         derivation="n = (0*0 - 0*-1, 0*0 - 1*0, 1*-1 - 0*0) = (0 - -0, 0 - 0, -1 - 0) = "
         "(+0, +0, -1); |N| = 1. a = cross((0,0,-1), (0,-1,0)) = (0*0 - -1*-1, -1*0 - 0*0, "
         "0*-1 - 0*0) = (0 - 1, -0 - 0, -0 - 0) = (-1, -0, -0); b = cross((0,0,-1), (1,0,0)) "
         "= (0*0 - -1*0, -1*1 - 0*0, 0*0 - 0*1) = (0 - -0, -1, 0) = (+0, -1, +0). d = "
         "(0.5*-1 - 0*0, 0.5*-0 - 0*-1, 0.5*-0 - 0*0) = (-0.5, -0 - -0 = +0, -0 - 0 = -0); "
         "n' = (-0.5, 0, -1 + -0 = -1). Seen from the outward side +z this tilts to +x: "
         "a dent, where bump.apply raises (apply/left-handed-bu)."),
    hand("blinn/left-handed-swapped", "The recipe for a left-handed frame: pass Pu = dv, "
         "Pv = du and swap bu, bv. N = (-0,0,1) is outward and N' tilts to -x as it "
         "should for B rising along +x.", ["left-handed", "zero-sign", "lecture-form"],
         bl([0.0, -1.0, 0.0], X, 0.0, 0.5, "lecture"),
         expect=blr([-0.0, 0.0, 1.0], [0.0, 1.0, -0.0], [1.0, 0.0, 0.0], [-0.5, 0.0, -0.0],
                    [-0.5, 0.0, 1.0], 1.0),
         derivation="n = cross((0,-1,0), (1,0,0)) = (-1*0 - 0*0, 0*1 - 0*0, 0*0 - -1*1) = "
         "(-0 - 0, 0 - 0, 0 + 1) = (-0, 0, 1). a = cross(n, (1,0,0)) = (0*0 - 1*0, 1*1 - "
         "-0*0, -0*0 - 0*1) = (0, 1 - -0 = 1, -0 - 0 = -0); b = cross(n, (0,-1,0)) = (0*0 - "
         "1*-1, 1*0 - -0*0, -0*-1 - 0*0) = (1, 0 - -0 = +0, 0 - 0 = 0). d (bu = 0, bv = "
         "0.5) = (0*0 - 0.5*1, 0*1 - 0.5*0, 0*-0 - 0.5*0) = (-0.5, 0, -0 - 0 = -0); n' = "
         "(-0 + -0.5, 0, 1 + -0) = (-0.5, 0, 1)."),
    hand("blinn/tilted-lecture", "Pu = (0,0,2), Pv = (0,2,0): N = (-4,0,0) along -x; "
         "bu = 0.25, bv = -0.5.", ["zero-sign", "lecture-form"],
         bl([0.0, 0.0, 2.0], [0.0, 2.0, 0.0], 0.25, -0.5, "lecture"),
         expect=blr([-4.0, 0.0, 0.0], [0.0, 0.0, -8.0], [0.0, 8.0, -0.0], [0.0, 4.0, -2.0],
                    [-4.0, 4.0, -2.0], 4.0),
         derivation="n = (0*0 - 2*2, 2*0 - 0*0, 0*2 - 0*0) = (-4, 0, 0), |N| = 4; a = "
         "cross((-4,0,0), (0,2,0)) = (0*0 - 0*2, 0*0 - -4*0, -4*2 - 0*0) = (0, 0 - -0 = 0, "
         "-8); b = cross((-4,0,0), (0,0,2)) = (0*2 - 0*0, 0*0 - -4*2, -4*0 - 0*0) = (0, 8, "
         "-0 - 0 = -0). d = (0.25*0 - -0.5*0, 0.25*0 - -0.5*8, 0.25*-8 - -0.5*-0) = (0 - -0 "
         "= 0, 0 + 4 = 4, -2 - 0 = -2); n' = (-4, 4, -2)."),
    hand("blinn/tilted-unit", "The tilted frame in the unit form: d = D/4.", ["unit-form"],
         bl([0.0, 0.0, 2.0], [0.0, 2.0, 0.0], 0.25, -0.5, "unit"),
         expect=blr([-4.0, 0.0, 0.0], [0.0, 0.0, -8.0], [0.0, 8.0, -0.0], [0.0, 1.0, -0.5],
                    [-4.0, 1.0, -0.5], 4.0),
         derivation="As blinn/tilted-lecture; d = (0/4, 4/4, -2/4) = (0, 1, -0.5); n' = "
         "(-4, 1, -0.5)."),
    hand("blinn/sqrt2-unit", "Pu = (1,0,0), Pv = (0,1,1): |N| = sqrt 2, so D/|N| rounds.",
         ["rounding", "unit-form"], bl(X, [0.0, 1.0, 1.0], 1.0, 0.0, "unit"),
         expect=blr([0.0, -1.0, 1.0], [-2.0, 0.0, 0.0], [-0.0, 1.0, 1.0],
                    [-1.414213562373095, 0.0, 0.0], [-1.414213562373095, -1.0, 1.0],
                    1.4142135623730951),
         derivation="n = (0*1 - 0*1, 0*0 - 1*1, 1*1 - 0*0) = (0, -1, 1); |N| = sqrt((0 + 1) "
         "+ 1) = fl(sqrt 2) = 1.4142135623730951. a = cross((0,-1,1), (0,1,1)) = (-1*1 - "
         "1*1, 1*0 - 0*1, 0*1 - -1*0) = (-2, 0, 0 - -0 = 0); b = cross((0,-1,1), (1,0,0)) = "
         "(-1*0 - 1*0, 1*1 - 0*0, 0*0 - -1*1) = (-0 - 0 = -0, 1, 1). D = (1*-2 - 0*-0, 1*0 - "
         "0*1, 1*0 - 0*1) = (-2 - -0 = -2, 0, 0); d = (fl(-2/1.4142135623730951), 0, 0) = "
         "(-1.414213562373095, 0, 0) (one ulp below sqrt 2 in magnitude); n' = (-1.414213562373095, -1, 1)."),
    hand("blinn/sqrt2-lecture", "The same frame in the lecture form: D is added as is.",
         ["lecture-form"], bl(X, [0.0, 1.0, 1.0], 1.0, 0.0, "lecture"),
         expect=blr([0.0, -1.0, 1.0], [-2.0, 0.0, 0.0], [-0.0, 1.0, 1.0], [-2.0, 0.0, 0.0],
                    [-2.0, -1.0, 1.0], 1.4142135623730951),
         derivation="As blinn/sqrt2-unit; d = D = (-2, 0, 0); n' = (0 + -2, -1 + 0, 1 + 0)."),
    hand("blinn/json-integers", "JSON integer tokens where reals are expected are read as "
         "doubles (spec/numerics.md): the same as blinn/plane-lecture.", ["plane", "lecture-form"],
         {"pu": [1, 0, 0], "pv": [0, 1, 0], "bu": 2, "bv": 0, "form": "lecture"},
         expect=blr(Z, [-1.0, 0.0, 0.0], Y, [-2.0, 0.0, 0.0], [-2.0, 0.0, 1.0], 1.0),
         derivation=PLANE_N + " d = (2*-1 - 0*0, 2*0 - 0*1, 2*0 - 0*0) = (-2, 0 - 0, 0); "
         "n' = (-2, 0, 1)."),
    hand("blinn/degenerate-parallel", "Pu and Pv parallel: N = 0, no tangent plane.",
         ["degenerate"], bl([1.0, 2.0, 3.0], [2.0, 4.0, 6.0], 1.0, 1.0, "lecture"),
         error="degenerate",
         derivation="n = (2*6 - 3*4, 3*2 - 1*6, 1*4 - 2*2) = (0, 0, 0); |N| = 0."),
    hand("blinn/degenerate-zero-pu", "Pu = 0.", ["degenerate"], bl(O3, Y, 1.0, 1.0, "unit"),
         error="degenerate", derivation="n = cross(0, Pv) = 0, |N| = 0."),
    hand("blinn/degenerate-underflow", "Pu = (1e-170,0,0), Pv = (0,1e-170,0): the product "
         "1e-340 underflows to 0, so N = 0.", ["degenerate", "underflow"],
         bl([1e-170, 0.0, 0.0], [0.0, 1e-170, 0.0], 1.0, 1.0, "lecture"), error="degenerate",
         derivation="n2 = fl(1e-170*1e-170) = fl(1e-340) = 0 (below half the least "
         "subnormal 4.9e-324); n = 0; |N| = 0."),
    hand("blinn/degenerate-length-underflow", "N = (0,0,1e-170) is not zero, but |N|^2 = "
         "1e-340 underflows to 0: degenerate in both forms (one rule for both).",
         ["degenerate", "underflow"], bl([1e-100, 0.0, 0.0], [0.0, 1e-70, 0.0], 1.0, 1.0, "lecture"),
         error="degenerate",
         derivation="n = (0, 0, fl(1e-100*1e-70) = 1e-170); dot(n, n) = fl(1e-340) = 0; "
         "|N| = 0."),
    hand("blinn/overflow-n", "Pu = (1e200,0,0), Pv = (0,1e200,0): N's third component "
         "overflows.", ["overflow"], bl([1e200, 0.0, 0.0], [0.0, 1e200, 0.0], 1.0, 1.0, "lecture"),
         error="out_of_range", derivation="n2 = fl(1e400) = +inf: N is not finite."),
    hand("blinn/overflow-length", "N = (0,0,1e200) is finite but |N|^2 = 1e400 overflows.",
         ["overflow"], bl([1e100, 0.0, 0.0], [0.0, 1e100, 0.0], 1.0, 1.0, "lecture"),
         error="out_of_range", derivation="n = (0, 0, 1e200); dot(n, n) = +inf."),
    hand("blinn/overflow-d", "bu = 1e308 on the plane: A's -1 times 1e308 is fine, but "
         "Pv = (0,4,0) makes A = (-4,0,0) and bu*A overflows.", ["overflow"],
         bl(X, [0.0, 4.0, 0.0], 1e308, 0.0, "unit"), error="out_of_range",
         derivation="n = (0, 0, 4); a = cross((0,0,4), (0,4,0)) = (-16, 0, 0); "
         "D0 = fl(1e308*-16) - 0 = -inf."),
    hand("blinn/nan-pu", "A NaN component.", ["bad-input"],
         bl([NAN, 0.0, 0.0], Y, 1.0, 1.0, "lecture"), error="invalid_argument",
         derivation="pu must be finite."),
    hand("blinn/infinite-bu", "An infinite bu.", ["bad-input"], bl(X, Y, INF, 0.0, "unit"),
         error="invalid_argument", derivation="bu must be finite."),
    hand("blinn/unknown-form", "form must be lecture or unit.", ["bad-input"],
         bl(X, Y, 1.0, 1.0, "blinn"), error="invalid_argument", derivation="Unknown enum value."),
    hand("blinn/missing-bv", "A missing argument.", ["bad-input"],
         {"pu": X, "pv": Y, "bu": 1.0, "form": "unit"}, error="invalid_argument",
         derivation="bv is missing."),
    hand("blinn/short-vector", "A vec3 of two numbers.", ["bad-input"],
         bl([1.0, 0.0], Y, 1.0, 1.0, "unit"), error="invalid_argument",
         derivation="pu must have three components."),
    hand("blinn/string-bu", "A string that is not one of the non-finite spellings.",
         ["bad-input"], bl(X, Y, "0.5", 1.0, "unit"), error="invalid_argument",
         derivation="\"0.5\" is not a number."),
]


# =======================================================================================
# bump.exact_normal
# =======================================================================================

def ex(pu, pv, nu, nv, b, bu, bv) -> dict[str, Any]:
    return {"pu": pu, "pv": pv, "nu": nu, "nv": nv, "b": b, "bu": bu, "bv": bv}


def exr(n, pu_prime, pv_prime, n_prime) -> dict[str, Any]:
    return {"n": n, "pu_prime": pu_prime, "pv_prime": pv_prime, "n_prime": n_prime}


EXACT = [
    hand("exact-normal/plane", "The plane: Nu = Nv = 0, so nothing is dropped and N' equals "
         "Blinn's lecture form (blinn/plane-lecture), whatever B is.", ["plane"],
         ex(X, Y, O3, O3, 3.0, 0.5, 0.25),
         expect=exr(Z, [1.0, 0.0, 0.5], [0.0, 1.0, 0.25], [-0.5, -0.25, 1.0]),
         derivation="n = (0, 0, 1). P'u = ((1 + 0.5*0) + 3*0, (0 + 0.5*0) + 3*0, (0 + 0.5*1) "
         "+ 3*0) = (1, 0, 0.5); P'v = ((0 + 0.25*0) + 0, (1 + 0) + 0, (0 + 0.25) + 0) = (0, "
         "1, 0.25). N' = (0*0.25 - 0.5*1, 0.5*0 - 1*0.25, 1*1 - 0*0) = (-0.5, -0.25, 1)."),
    hand("exact-normal/plane-flat", "The plane with b only: N' = N.", ["plane"],
         ex(X, Y, O3, O3, 7.0, 0.0, 0.0),
         expect=exr(Z, X, Y, Z),
         derivation="P'u = ((1 + 0*0) + 7*0, (0 + 0*0) + 7*0, (0 + 0*1) + 7*0) = (1, 0, 0); "
         "P'v = (0, 1, 0); N' = cross((1,0,0), (0,1,0)) = (0, 0, 1)."),
    hand("exact-normal/sphere-grows", "A unit sphere seen at (0,0,1): N = P, so Nu = Pu, "
         "Nv = Pv. Displacing by b = 0.5 along N grows the sphere to radius 1.5 and N' to "
         "(1.5)^2 N; Blinn drops exactly this (B*Nu, B*Nv).", ["dropped-terms"],
         ex(X, Y, X, Y, 0.5, 0.0, 0.0),
         expect=exr(Z, [1.5, 0.0, 0.0], [0.0, 1.5, 0.0], [0.0, 0.0, 2.25]),
         derivation="n = (0, 0, 1). P'u = ((1 + 0*0) + 0.5*1, (0 + 0*0) + 0.5*0, (0 + 0*1) + "
         "0.5*0) = (1.5, 0, 0); P'v = ((0 + 0*0) + 0.5*0, (1 + 0) + 0.5*1, (0 + 0) + 0) = (0, "
         "1.5, 0). N' = (0*0 - 0*1.5, 0*0 - 1.5*0, 1.5*1.5 - 0*0) = (0, 0, 2.25); Blinn's "
         "N' would be (0, 0, 1)."),
    hand("exact-normal/sphere-grows-sloped", "As exact-normal/sphere-grows with bu = 0.5: "
         "P'u gains Bu*N.", ["dropped-terms"], ex(X, Y, X, Y, 0.5, 0.5, 0.0),
         expect=exr(Z, [1.5, 0.0, 0.5], [0.0, 1.5, 0.0], [-0.75, 0.0, 2.25]),
         derivation="P'u = ((1 + 0.5*0) + 0.5*1, (0 + 0.5*0) + 0, (0 + 0.5*1) + 0.5*0) = "
         "(1.5, 0, 0.5); P'v = (0, 1.5, 0); N' = (0*0 - 0.5*1.5, 0.5*0 - 1.5*0, 1.5*1.5 - "
         "0*0) = (0 - 0.75, 0 - 0, 2.25) = (-0.75, 0, 2.25)."),
    hand("exact-normal/cylinder-shrinks", "A unit cylinder P = (cos u, v, sin u) at u = 0: "
         "Pu = (0,0,1), Pv = (0,1,0), N = Pu x Pv = (-1,0,0) points inward, Nu = (0,0,-1). "
         "b = 0.5 along that N shrinks the radius to 0.5.", ["dropped-terms", "zero-sign"],
         ex(Z, Y, [0.0, 0.0, -1.0], O3, 0.5, 0.0, 0.0),
         expect=exr([-1.0, 0.0, 0.0], [0.0, 0.0, 0.5], [0.0, 1.0, 0.0], [-0.5, 0.0, 0.0]),
         derivation="n = cross((0,0,1), (0,1,0)) = (0*0 - 1*1, 1*0 - 0*0, 0*1 - 0*0) = (-1, "
         "0, 0). P'u = ((0 + 0*-1) + 0.5*0, (0 + 0*0) + 0.5*0, (1 + 0*0) + 0.5*-1) = ((0 + "
         "-0) + 0 = 0, 0, 0.5); P'v = ((0 + 0*-1) + 0.5*0, (1 + 0) + 0, (0 + 0) + 0) = (0, 1, "
         "0). N' = (0*0 - 0.5*1, 0.5*0 - 0*0, 0*1 - 0*0) = (-0.5, 0, 0)."),
    hand("exact-normal/b-zero-is-lecture", "b = 0: the B*Nu, B*Nv terms vanish and N' is "
         "Blinn's lecture form (blinn/scaled-plane-lecture), whatever nu, nv are.",
         ["zero-sign"], ex([2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [7.0, 8.0, 9.0], [-1.0, 2.0, -3.0],
                           0.0, 1.0, 1.0),
         expect=exr([0.0, 0.0, 6.0], [2.0, 0.0, 6.0], [0.0, 3.0, 6.0], [-18.0, -12.0, 6.0]),
         derivation="n = (0, 0, 6). P'u = ((2 + 1*0) + 0*7, (0 + 1*0) + 0*8, (0 + 1*6) + 0*9) "
         "= (2, 0, 6); P'v = ((0 + 1*0) + 0*-1, (3 + 0) + 0*2, (0 + 6) + 0*-3) = (0 + -0 = 0, "
         "3, 6 + -0 = 6). N' = (0*6 - 6*3, 6*0 - 2*6, 2*3 - 0*0) = (-18, -12, 6)."),
    hand("exact-normal/negative-b", "A negative b on the unit sphere: radius 0.75.",
         ["dropped-terms"], ex(X, Y, X, Y, -0.25, 0.0, 0.0),
         expect=exr(Z, [0.75, 0.0, 0.0], [0.0, 0.75, 0.0], [0.0, 0.0, 0.5625]),
         derivation="P'u = ((1 + 0) + -0.25*1, (0 + 0) + -0.25*0, (0 + 0) + -0.25*0) = (0.75, "
         "0 + -0 = 0, 0 + -0 = 0); P'v = (0 + -0 = 0, 0.75, 0); N' = (0*0 - 0*0.75, 0*0 - "
         "0.75*0, 0.75*0.75) = (0, 0, 0.5625)."),
    hand("exact-normal/both-slopes", "The plane with bu = 1, bv = -1 and b = 2 (no effect "
         "on a plane).", ["plane"], ex(X, Y, O3, O3, 2.0, 1.0, -1.0),
         expect=exr(Z, [1.0, 0.0, 1.0], [0.0, 1.0, -1.0], [-1.0, 1.0, 1.0]),
         derivation="P'u = (1, 0, (0 + 1*1) + 2*0) = (1, 0, 1); P'v = ((0 + -1*0) + 2*0, (1 + "
         "-1*0) + 0, (0 + -1*1) + 0) = ((0 + -0) + 0 = 0, 1, -1); N' = (0*-1 - 1*1, 1*0 - "
         "1*-1, 1*1 - 0*0) = (-0 - 1, 0 + 1, 1) = (-1, 1, 1)."),
    hand("exact-normal/rounding", "b*nu rounds: 3*0.1 = 0.30000000000000004, and 1 + that "
         "rounds again to 1.3.", ["rounding"], ex(X, Y, [0.1, 0.0, 0.0], O3, 3.0, 0.0, 0.0),
         expect=exr(Z, [1.3, 0.0, 0.0], Y, [0.0, 0.0, 1.3]),
         derivation="P'u0 = (1 + 0*0) + fl(3*0.1) = 1 + 0.30000000000000004 = fl(1.30000000000000004) "
         "= 1.3 (the double 1.3000000000000000444); P'u = (1.3, 0, 0); P'v = (0, 1, 0); "
         "N' = (0*0 - 0*1, 0*0 - 1.3*0, 1.3*1 - 0*0) = (0, 0, 1.3)."),
    hand("exact-normal/pv-only", "Only nv non-zero: the sphere grows along v only.",
         ["dropped-terms"], ex(X, Y, O3, Y, 1.0, 0.0, 0.0),
         expect=exr(Z, X, [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]),
         derivation="P'u = (1, 0, 0); P'v = ((0 + 0) + 1*0, (1 + 0) + 1*1, (0 + 0) + 0) = (0, "
         "2, 0); N' = (0*0 - 0*2, 0*0 - 1*0, 1*2 - 0*0) = (0, 0, 2)."),
    hand("exact-normal/json-integers", "JSON integers read as doubles.", ["plane"],
         {"pu": [1, 0, 0], "pv": [0, 1, 0], "nu": [0, 0, 0], "nv": [0, 0, 0], "b": 1, "bu": 1,
          "bv": 0},
         expect=exr(Z, [1.0, 0.0, 1.0], Y, [-1.0, 0.0, 1.0]),
         derivation="P'u = (1, 0, 1); P'v = (0, 1, 0); N' = (0*0 - 1*1, 1*0 - 1*0, 1*1 - "
         "0*0) = (-1, 0, 1)."),
    hand("exact-normal/scaled", "Pu = (2,0,0), Pv = (0,2,0), N = (0,0,4), Nu = (2,0,0), "
         "Nv = (0,2,0) (a sphere of radius 2 under the lecture's unnormalised N = Pu x Pv "
         "= 2P), b = 0.25.", ["dropped-terms"],
         ex([2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], 0.25, 0.0, 0.0),
         expect=exr([0.0, 0.0, 4.0], [2.5, 0.0, 0.0], [0.0, 2.5, 0.0], [0.0, 0.0, 6.25]),
         derivation="n = (0, 0, 4). P'u = ((2 + 0*0) + 0.25*2, 0, (0 + 0*4) + 0.25*0) = "
         "(2.5, 0, 0); P'v = (0, 2.5, 0); N' = (0, 0, 6.25)."),
    hand("exact-normal/left-handed", "The left-handed frame of blinn/left-handed with b = 1 "
         "and flat N (nu = nv = 0): the same N' as Blinn's lecture form there.",
         ["left-handed", "zero-sign"], ex(X, [0.0, -1.0, 0.0], O3, O3, 1.0, 0.5, 0.0),
         expect=exr([0.0, 0.0, -1.0], [1.0, 0.0, -0.5], [0.0, -1.0, 0.0], [-0.5, -0.0, -1.0]),
         derivation="n = (+0, +0, -1) (as blinn/left-handed). P'u = ((1 + 0.5*0) + 1*0, (0 + "
         "0.5*0) + 1*0, (0 + 0.5*-1) + 1*0) = (1, 0, -0.5); P'v = ((0 + 0*0) + 1*0, (-1 + 0*0) "
         "+ 1*0, (0 + 0*-1) + 1*0) = (0, -1, (0 + -0) + 0 = 0). N' = (0*0 - -0.5*-1, -0.5*0 - "
         "1*0, 1*-1 - 0*0) = (0 - 0.5, -0 - 0, -1 - 0) = (-0.5, -0, -1)."),
    hand("exact-normal/scaled-plane", "Pu = (2,0,0), Pv = (0,2,0), N = (0,0,4), flat: b "
         "has no effect, bu*N and bv*N tilt the tangents.", ["plane"],
         ex([2.0, 0.0, 0.0], [0.0, 2.0, 0.0], O3, O3, 5.0, 0.25, 0.5),
         expect=exr([0.0, 0.0, 4.0], [2.0, 0.0, 1.0], [0.0, 2.0, 2.0], [-2.0, -4.0, 4.0]),
         derivation="n = (0, 0, 4). P'u = ((2 + 0.25*0) + 5*0, (0 + 0) + 0, (0 + 0.25*4) + 5*0) "
         "= (2, 0, 1); P'v = ((0 + 0.5*0) + 0, (2 + 0) + 0, (0 + 0.5*4) + 0) = (0, 2, 2). N' = "
         "(0*2 - 1*2, 1*0 - 2*2, 2*2 - 0*0) = (-2, -4, 4)."),
    hand("exact-normal/sphere-all-terms", "The unit sphere at (0,0,1) with b = bu = bv = 1: "
         "every term of P'u and P'v is non-zero.", ["dropped-terms"],
         ex(X, Y, X, Y, 1.0, 1.0, 1.0),
         expect=exr(Z, [2.0, 0.0, 1.0], [0.0, 2.0, 1.0], [-2.0, -2.0, 4.0]),
         derivation="P'u = ((1 + 1*0) + 1*1, (0 + 1*0) + 1*0, (0 + 1*1) + 1*0) = (2, 0, 1); "
         "P'v = ((0 + 1*0) + 1*0, (1 + 1*0) + 1*1, (0 + 1*1) + 1*0) = (0, 2, 1). N' = (0*1 - "
         "1*2, 1*0 - 2*1, 2*2 - 0*0) = (-2, -2, 4); Blinn's lecture form gives (-1, -1, 1)."),
    hand("exact-normal/string-pu", "A string where a vec3 belongs.", ["bad-input"],
         ex("x", Y, O3, O3, 0.0, 0.0, 0.0), error="invalid_argument",
         derivation="pu must be a 3-vector."),
    hand("exact-normal/degenerate", "Pu parallel to Pv: N = 0 (the same domain as "
         "bump.blinn_normal).", ["degenerate"],
         ex([1.0, 2.0, 3.0], [2.0, 4.0, 6.0], X, Y, 1.0, 0.0, 0.0), error="degenerate",
         derivation="n = (2*6 - 3*4, 3*2 - 1*6, 1*4 - 2*2) = 0."),
    hand("exact-normal/degenerate-zero", "Pv = 0.", ["degenerate"],
         ex(X, O3, X, Y, 1.0, 0.0, 0.0), error="degenerate", derivation="n = 0."),
    hand("exact-normal/degenerate-length-underflow", "|N|^2 underflows to 0.",
         ["degenerate", "underflow"],
         ex([1e-100, 0.0, 0.0], [0.0, 1e-70, 0.0], X, Y, 1.0, 0.0, 0.0), error="degenerate",
         derivation="n = (0, 0, 1e-170); dot(n, n) = fl(1e-340) = 0."),
    hand("exact-normal/overflow-pu-prime", "b*nu overflows.", ["overflow"],
         ex(X, Y, [1e300, 0.0, 0.0], O3, 1e10, 0.0, 0.0), error="out_of_range",
         derivation="P'u0 = (1 + 0) + fl(1e10*1e300) = 1 + inf = inf."),
    hand("exact-normal/overflow-n-prime", "P'u = (1e200,0,0), P'v = (0,1e200,0): the cross "
         "product overflows.", ["overflow"],
         ex(X, Y, [1e200, 0.0, 0.0], [0.0, 1e200, 0.0], 1.0, 0.0, 0.0), error="out_of_range",
         derivation="P'u = (fl(1 + 1e200) = 1e200, 0, 0); P'v = (0, 1e200, 0); N'2 = "
         "fl(1e400) = inf."),
    hand("exact-normal/overflow-length", "|N|^2 overflows.", ["overflow"],
         ex([1e100, 0.0, 0.0], [0.0, 1e100, 0.0], O3, O3, 0.0, 0.0, 0.0), error="out_of_range",
         derivation="n = (0, 0, 1e200); dot(n, n) = inf."),
    hand("exact-normal/nan-nu", "NaN in nu.", ["bad-input"],
         ex(X, Y, [0.0, NAN, 0.0], O3, 0.0, 0.0, 0.0), error="invalid_argument",
         derivation="nu must be finite."),
    hand("exact-normal/infinite-b", "An infinite b.", ["bad-input"],
         ex(X, Y, O3, O3, NINF, 0.0, 0.0), error="invalid_argument", derivation="b must be finite."),
    hand("exact-normal/missing-nv", "A missing argument.", ["bad-input"],
         {"pu": X, "pv": Y, "nu": O3, "b": 0.0, "bu": 0.0, "bv": 0.0}, error="invalid_argument",
         derivation="nv is missing."),
    hand("exact-normal/long-vector", "A vec3 of four numbers.", ["bad-input"],
         ex(X, Y, [0.0, 0.0, 0.0, 0.0], O3, 0.0, 0.0, 0.0), error="invalid_argument",
         derivation="nu must have three components."),
    hand("exact-normal/bool-b", "A boolean is not a number.", ["bad-input"],
         ex(X, Y, O3, O3, True, 0.0, 0.0), error="invalid_argument", derivation="b is true."),
    hand("exact-normal/nan-bv", "NaN bv.", ["bad-input"], ex(X, Y, O3, O3, 0.0, 0.0, NAN),
         error="invalid_argument", derivation="bv must be finite."),
    hand("exact-normal/inf-pu", "An infinite pu component.", ["bad-input"],
         ex([INF, 0.0, 0.0], Y, O3, O3, 0.0, 0.0, 0.0), error="invalid_argument",
         derivation="pu must be finite."),
]


# =======================================================================================
# bump.frame
# =======================================================================================

def fr(surface, x, y, params=None) -> dict[str, Any]:
    return {"surface": surface, "x": x, "y": y, "params": {} if params is None else params}


MISS = {"hit": False, "point": None, "n": None, "du": None, "dv": None, "uu": None, "vv": None,
        "lecture_du": None, "lecture_dv": None}


def frr(point, n, du, dv, uu, vv, ldu=None, ldv=None) -> dict[str, Any]:
    return {"hit": True, "point": point, "n": n, "du": du, "dv": dv, "uu": uu, "vv": vv,
            "lecture_du": ldu, "lecture_dv": ldv}


PLANE_DERIV = "The plane: point (x, y, 0), n = (0,0,1), du = dP/duu = (1,0,0), dv = (0,1,0), " \
              "uu = x, vv = y bit for bit; lecture_du = (-1,0,0), lecture_dv = (0,1,0) as on the slide."

FRAME = [
    hand("frame/plane-origin", "The lecture's plane at the origin.", ["plane", "lecture-frame"],
         fr("plane", 0.0, 0.0),
         expect=frr([0.0, 0.0, 0.0], Z, X, Y, 0.0, 0.0, [-1.0, 0.0, 0.0], Y), derivation=PLANE_DERIV),
    hand("frame/plane-point", "The plane at (3.5, -2): uu = x, vv = y.", ["plane", "negative"],
         fr("plane", 3.5, -2.0),
         expect=frr([3.5, -2.0, 0.0], Z, X, Y, 3.5, -2.0, [-1.0, 0.0, 0.0], Y), derivation=PLANE_DERIV),
    hand("frame/plane-negative-zero", "x = -0.0 is kept bit for bit in point and uu.",
         ["plane", "zero-sign"], fr("plane", -0.0, 0.0),
         expect=frr([-0.0, 0.0, 0.0], Z, X, Y, -0.0, 0.0, [-1.0, 0.0, 0.0], Y), derivation=PLANE_DERIV),
    hand("frame/plane-huge", "The plane needs no arithmetic: any finite pixel hits.",
         ["plane"], fr("plane", 1e300, -1e300),
         expect=frr([1e300, -1e300, 0.0], Z, X, Y, 1e300, -1e300, [-1.0, 0.0, 0.0], Y),
         derivation=PLANE_DERIV),
    hand("frame/sphere-centre", "The big sphere (radius 280) at its centre pixel: z = 280, "
         "n = (0,0,1), uu = vv = 180.", ["sphere", "lecture-frame", "zero-sign"],
         fr("sphere", 0.0, 0.0),
         expect=frr([0.0, 0.0, 280.0], Z, [K280, 0.0, -0.0], [0.0, -K280, 0.0], 180.0, 180.0,
                    [-1.0, -0.0, 0.0], [0.0, -1.0, 0.0]),
         derivation="d = (280*280 - 0*0) - 0*0 = 78400; z = 280. |(0,0,280)| = sqrt((0 + 0) + "
         "78400) = 280, n = (0/280, 0/280, 280/280) = (0, 0, 1). du = (280*K, 0, (-0)*K) = "
         "(2.443460952792061, 0, -0). s = sqrt(0*0 + 280*280) = 280; dv = ((0*0)/280*K, "
         "(-280)*K, (0*280)/280*K) = (0, -2.443460952792061, 0). c = 0/280 = 0, acos(0) = "
         "H, vv = fl(fl(H*360)/PI) = fl(565.4866776461628/PI) = 180. z != 0: theta = "
         "atan(0/280) = atan(0) = 0, uu = fl(fl((H + 0)*360)/PI) = 180. lecture_du = "
         "-norm((280, 0, -0)) = -(1, 0, -0) = (-1, -0, 0); lecture_dv = -norm((-(0*0), 0*0 + "
         "280*280, -(0*280))) = -norm((-0, 78400, -0)) = -(-0, 1, -0) = (0, -1, 0)."),
    hand("frame/sphere-centre-negative-zero", "x = -0.0 at the centre: atan(-0/280) = -0, "
         "and the zero signs of n, du, dv and the lecture's tangents follow.",
         ["sphere", "zero-sign"], fr("sphere", -0.0, 0.0),
         expect=frr([-0.0, 0.0, 280.0], [-0.0, 0.0, 1.0], [K280, 0.0, 0.0], [-0.0, -K280, 0.0],
                    180.0, 180.0, [-1.0, -0.0, -0.0], [-0.0, -1.0, 0.0]),
         derivation="d = 78400 - 0 - (-0*-0 = +0) = 78400; z = 280; n = (-0/280, 0, 1) = (-0, "
         "0, 1). du = (280*K, 0, (-(-0))*K = +0). s = 280; dv = ((-0*0)/280*K = -0, -280*K, "
         "(0*280)/280*K = 0). theta = atan(-0/280) = atan(-0) = -0; H + -0 = H: uu = 180. "
         "lecture_du = -norm((280, 0, -(-0) = +0)) = (-1, -0, -0); lecture_dv = "
         "-norm((-(-0*0) = +0, (-0*-0) + 78400, -(0*280) = -0)) = -(0, 1, -0) = (-0, -1, 0)."),
    hand("frame/sphere-north-pole", "The north pole (0, 280): z = 0, theta taken as 0 "
         "(the lecture's atan(0/0) is NaN), du = 0, dv = (0,0,280K), the lecture's Du and "
         "Dv are zero vectors (null).", ["sphere", "pole", "zero-sign"], fr("sphere", 0.0, 280.0),
         expect=frr([0.0, 280.0, 0.0], Y, [0.0, 0.0, -0.0], [0.0, 0.0, K280], 180.0, 0.0),
         derivation="d = (78400 - 78400) - 0 = 0; z = sqrt(0) = 0. |(0,280,0)| = 280, n = (0, "
         "1, 0). du = (0*K, 0, (-0)*K) = (0, 0, -0). s = sqrt(0 + 0) = 0: the pole branch, "
         "dv = (0, 0, 280*K). c = 280/280 = 1, acos(1) = 0, vv = (0*360)/PI = 0. z == 0 and "
         "x == 0: theta = 0, uu = 180. lecture vectors (0, 0, -0) and (-0, 0, -0) have "
         "length 0: null."),
    hand("frame/sphere-south-pole", "The south pole (0, -280): vv = 360, dv = (0,0,-280K).",
         ["sphere", "pole", "zero-sign"], fr("sphere", 0.0, -280.0),
         expect=frr([0.0, -280.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -0.0], [0.0, 0.0, -K280],
                    180.0, 360.0),
         derivation="d = (78400 - 78400) - 0 = 0, z = 0; n = (0, -280/280, 0) = (0, -1, 0); "
         "du = (0, 0, -0); s = 0: dv = (0, 0, -280*K) = (0, 0, -2.443460952792061). c = -1, "
         "acos(-1) = PI, vv = fl(fl(PI*360)/PI) = fl(1130.9733552923256/PI) = 360. "
         "theta = 0, uu = 180. lecture vectors null."),
    hand("frame/sphere-east-rim", "The equator's right end (280, 0): z = +0, x/z would be "
         "+inf; the spec takes theta = H, so uu = 360.", ["sphere", "rim", "zero-sign"],
         fr("sphere", 280.0, 0.0),
         expect=frr([280.0, 0.0, 0.0], X, [0.0, 0.0, -K280], [0.0, -K280, 0.0], 360.0, 180.0,
                    [-0.0, -0.0, 1.0], [0.0, -1.0, 0.0]),
         derivation="d = (78400 - 0) - 78400 = 0, z = 0; n = (1, 0, 0). du = (0*K, 0, "
         "(-280)*K) = (0, 0, -2.443460952792061). s = sqrt(78400 + 0) = 280; dv = ((280*0)/280*K, "
         "-280*K, (0*0)/280*K) = (0, -2.443460952792061, 0). c = 0, vv = 180. z == 0, x > 0: "
         "theta = H; uu = fl(fl((H + H)*360)/PI) = fl(fl(PI*360)/PI) = 360. lecture_du = "
         "-norm((0, 0, -280)) = -(0, 0, -1) = (-0, -0, 1); lecture_dv = -norm((-(280*0), "
         "78400 + 0, -(0*0))) = -(-0, 1, -0) = (0, -1, 0)."),
    hand("frame/sphere-west-rim", "The equator's left end (-280, 0): theta = -H, uu = 0.",
         ["sphere", "rim", "zero-sign", "negative"], fr("sphere", -280.0, 0.0),
         expect=frr([-280.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, K280], [-0.0, -K280, 0.0],
                    0.0, 180.0, [-0.0, -0.0, -1.0], [-0.0, -1.0, 0.0]),
         derivation="z = 0; n = (-1, 0, 0); du = (0*K, 0, 280*K); s = 280; dv = ((-280*0)/280*K "
         "= -0, -280*K, (0*0)/280*K = 0). theta = -H; uu = fl((H - H)*360)/PI = 0/PI = 0. "
         "lecture_du = -norm((0, 0, 280)) = (-0, -0, -1); lecture_dv = -norm((-(-280*0) = +0, "
         "78400, -(0*0) = -0)) = -(0, 1, -0) = (-0, -1, 0)."),
    hand("frame/sphere-168-0", "A Pythagorean point on the equator: (168, 0), z = 224 "
         "(280 = 5*56, 168 = 3*56, 224 = 4*56); uu = fl(fl((H + atan(0.75))*360)/PI).",
         ["sphere"], fr("sphere", 168.0, 0.0),
         expect=frr([168.0, 0.0, 224.0], [0.6, 0.0, 0.8], [1.9547687622336491, 0.0, -1.4660765716752369],
                    [0.0, -K280, 0.0], 253.73979529168804, 180.0, [-0.8, -0.0, 0.6], [0.0, -1.0, 0.0]),
         derivation="d = (78400 - 0) - 28224 = 50176, z = 224. |P| = sqrt((28224 + 0) + 50176) "
         "= 280; n = (fl(168/280), 0, fl(224/280)) = (0.6, 0, 0.8). du = (fl(224*K), 0, "
         "fl(-168*K)) = (1.9547687622336491, 0, -1.4660765716752369). s = sqrt(28224 + "
         "50176) = 280, dv = ((168*0)/280*K, -280*K, (0*224)/280*K) = (0, -2.443460952792061, "
         "0). vv = 180 (c = 0). theta = atan(168/224) = atan(0.75) = fl(0.64350110879328438..) "
         "= 0.6435011087932844; H + theta = 2.214297435588181; *360 = 797.1470768117451; "
         "/PI = 253.73979529168804. lecture_du = -norm((224, 0, -168)) = -(0.8, 0, -0.6) = "
         "(-0.8, -0, 0.6); lecture_dv = -norm((-(168*0), 28224 + 50176, -(0*224))) = "
         "-(-0, 1, -0) = (0, -1, 0)."),
    hand("frame/sphere-0-168", "A Pythagorean point on the meridian: (0, 168), z = 224; "
         "vv = fl(fl(acos(0.6)*360)/PI).", ["sphere"], fr("sphere", 0.0, 168.0),
         expect=frr([0.0, 168.0, 224.0], [0.0, 0.6, 0.8], [1.9547687622336491, 0.0, -0.0],
                    [0.0, -1.9547687622336491, 1.4660765716752369], 180.0, 106.26020470831196,
                    [-1.0, -0.0, 0.0], [0.0, -0.8, 0.6]),
         derivation="d = (78400 - 28224) - 0 = 50176, z = 224; n = (0, 0.6, 0.8). du = "
         "(224*K, 0, (-0)*K) = (1.9547687622336491, 0, -0). s = sqrt(0 + 50176) = 224; dv = "
         "((0*168)/224*K, -224*K, (168*224)/224*K) = (0, -1.9547687622336491, 168*K = "
         "1.4660765716752369). c = 168/280 = 0.6; acos(0.6) = 0.9272952180016123 (correctly "
         "rounded), *360 = 333.8262784805804, /PI = 106.26020470831196. theta = atan(0) = 0, "
         "uu = 180. lecture_du = -norm((224, 0, -0)) = (-1, -0, 0); lecture_dv: w = (-(0*168) "
         "= -0, 0 + 50176, -(168*224) = -37632), |w| = sqrt((0 + 50176^2) + 37632^2) = 62720 "
         "(= 224*280), w/|w| = (-0, 0.8, -0.6), negated (0, -0.8, 0.6)."),
    hand("frame/sphere-80-120", "The point (80, 120), z = 240 (80^2 + 120^2 + 240^2 = "
         "280^2): n = (2/7, 3/7, 6/7) rounded, du = (240K, 0, -80K).", ["sphere"],
         fr("sphere", 80.0, 120.0),
         expect={"hit": True, "point": [80.0, 120.0, 240.0],
                 "n": [0.2857142857142857, 0.42857142857142855, 0.8571428571428571],
                 "du": [2.0943951023931953, 0.0, -0.6981317007977318]},
         derivation="d = (78400 - 14400) - 6400 = 57600, z = 240; |P| = sqrt((6400 + 14400) "
         "+ 57600) = 280; n = (fl(80/280), fl(120/280), fl(240/280)). du = (fl(240*K), 0, "
         "fl(-80*K)). (Subset: dv, uu, vv not given.)"),
    hand("frame/sphere-radius5-rim", "Radius 5 at (3, 4): on the rim exactly (25 - 16 - 9 "
         "= 0), x > 0 so uu = 360; vv = fl(fl(acos(0.8)*360)/PI).", ["sphere", "rim", "params"],
         fr("sphere", 3.0, 4.0, {"radius": 5.0}),
         expect=frr([3.0, 4.0, 0.0], [0.6, 0.8, 0.0], [0.0, 0.0, -0.026179938779914945],
                    [0.03490658503988659, -0.026179938779914945, 0.0], 360.0, 73.73979529168803,
                    [-0.0, -0.0, 1.0], [0.8, -0.6, 0.0]),
         derivation="d = (25 - 16) - 9 = 0, z = 0; |P| = sqrt((9 + 16) + 0) = 5, n = (0.6, 0.8, "
         "0). du = (0*K, 0, -3*K = -0.026179938779914945). s = sqrt(9 + 0) = 3, dv = "
         "((3*4)/3*K, -3*K, (4*0)/3*K) = (4K = 0.03490658503988659, -0.026179938779914945, 0). "
         "c = 4/5 = 0.8, acos(0.8) = 0.6435011087932843, *360 = 231.66039916558233, /PI = "
         "73.73979529168803. z == 0, x > 0: uu = 360. lecture_du = -norm((0, 0, -3)) = (-0, "
         "-0, 1); lecture_dv = -norm((-(12), 9 + 0, -(4*0))) = -norm((-12, 9, -0)) = -(-0.8, "
         "0.6, -0) = (0.8, -0.6, 0)."),
    hand("frame/sphere-radius5-meridian", "Radius 5 at (0, 3), z = 4.", ["sphere", "params"],
         fr("sphere", 0.0, 3.0, {"radius": 5.0}),
         expect=frr([0.0, 3.0, 4.0], [0.0, 0.6, 0.8], [0.03490658503988659, 0.0, -0.0],
                    [0.0, -0.03490658503988659, 0.026179938779914945], 180.0, 106.26020470831196,
                    [-1.0, -0.0, 0.0], [0.0, -0.8, 0.6]),
         derivation="d = (25 - 9) - 0 = 16, z = 4; n = (0, 0.6, 0.8); du = (4K, 0, -0*K = -0); "
         "s = sqrt(0 + 16) = 4, dv = ((0*3)/4*K, -4K, (3*4)/4*K = 3K). c = 3/5 = 0.6: vv as "
         "frame/sphere-0-168 = 106.26020470831196; uu = 180. lecture_dv: w = (-0, 16, -12), "
         "|w| = 20, -(w/20) = (0, -0.8, 0.6)."),
    hand("frame/sphere-miss", "(200, 200) is outside the radius-280 disc: hit false, the "
         "other fields null.", ["sphere", "miss"], fr("sphere", 200.0, 200.0), expect=MISS,
         derivation="d = (78400 - 40000) - 40000 = -1600 < 0."),
    hand("frame/sphere-miss-by-one-ulp", "x one ulp beyond the rim (280 + 2^-44): x*x "
         "rounds to 78400 + 2 ulp, d < 0.", ["sphere", "miss", "rim"],
         fr("sphere", 280.00000000000006, 0.0), expect=MISS,
         derivation="x = 280 + 5.68e-14; x*x = 78400 + 3.18e-11 rounds to 78400 + 2*1.455e-11; "
         "d = 78400 - that < 0."),
    hand("frame/sphere-decimal-rim", "Radius 1 at (0.6, 0.8): the decimals are not on the "
         "unit circle in binary (0.8 is a little above 4/5), and d = -1.1e-16: a miss, which "
         "is also the exact answer.", ["sphere", "miss", "rim", "params"],
         fr("sphere", 0.6, 0.8, {"radius": 1.0}), expect=MISS,
         derivation="r*r = 1; y*y = fl(0.8^2) = 0.6400000000000001; 1 - that = "
         "0.3599999999999999; x*x = 0.36; d = -1.1102230246251565e-16 < 0."),
    hand("frame/parabola-centre", "The parabola's top: z = height = 140, n = (0,0,1); "
         "hx = -(c*0) = -0.", ["parabola", "zero-sign"], fr("parabola", 0.0, 0.0),
         expect=frr([0.0, 0.0, 140.0], Z, [1.0, 0.0, -0.0], [0.0, 1.0, -0.0], 0.0, 0.0),
         derivation="rr = 78400, d2 = 0 <= rr; q = 0/78400 = 0, z = 140*(1 - 0) = 140; c = "
         "(2*140)/78400 = fl(1/280); hx = -(c*0) = -0, hy = -0; n = unit((-(-0), -(-0), 1)) "
         "= (0, 0, 1); du = (1, 0, -0), dv = (0, 1, -0); uu = 0, vv = 0; lecture fields null."),
    hand("frame/parabola-140-0", "Halfway out: z = 105, slope 1/2: n = unit((0.5, 0, 1)).",
         ["parabola"], fr("parabola", 140.0, 0.0),
         expect=frr([140.0, 0.0, 105.0], [0.4472135954999579, 0.0, 0.8944271909999159],
                    [1.0, 0.0, -0.5], [0.0, 1.0, -0.0], 140.0, 0.0),
         derivation="d2 = 19600 + 0; q = 19600/78400 = 0.25; z = 140*0.75 = 105. c = "
         "fl(280/78400) = 0.0035714285714285713; c*140 = fl(0.49999999999999998..) = 0.5; "
         "hx = -0.5, hy = -(c*0) = -0. n = unit((0.5, 0, 1)): |.|^2 = (0.25 + 0) + 1 = 1.25, "
         "sqrt = 1.118033988749895; n = (fl(0.5/1.118033988749895), 0/.., fl(1/1.118..)) = "
         "(0.4472135954999579, 0, 0.8944271909999159)."),
    hand("frame/parabola-rim", "On the rim (280, 0): d2 = rr hits, z = 0.", ["parabola", "rim"],
         fr("parabola", 280.0, 0.0),
         expect={"hit": True, "point": [280.0, 0.0, 0.0], "du": [1.0, 0.0, -1.0]},
         derivation="d2 = 78400 <= 78400; q = 1, z = 140*0 = 0; c*280 = fl(0.0035714285714285713*280) "
         "= 1 (280/280 rounded: the product 0.99999999999999996 rounds to 1); hx = -1. (Subset.)"),
    hand("frame/parabola-miss", "Outside the rim.", ["parabola", "miss"],
         fr("parabola", 281.0, 0.0), expect=MISS, derivation="d2 = 78961 > 78400."),
    hand("frame/parabola-bowl", "height -140 turns the cap into a bowl: z = -105 and the "
         "normal tilts the other way.", ["parabola", "params"],
         fr("parabola", 140.0, 0.0, {"height": -140.0}),
         expect={"hit": True, "point": [140.0, 0.0, -105.0],
                 "n": [-0.4472135954999579, -0.0, 0.8944271909999159], "du": [1.0, 0.0, 0.5]},
         derivation="z = -140*0.75 = -105; c = -280/78400 = -0.0035714285714285713; hx = "
         "-(c*140) = 0.5; c*0 = -0 (a negative times +0), so hy = -(-0) = +0 and -hy = -0; "
         "n = unit((-0.5, -0, 1)) = (fl(-0.5/1.118033988749895), -0, 0.8944271909999159). "
         "(Subset: dv, uu, vv not given.)"),
    hand("frame/cone-apex", "The cone's apex: rho = 0, the spec takes the axis (hx = hy = "
         "0): n = (-0,-0,1).", ["cone", "apex", "zero-sign"], fr("cone", 0.0, 0.0),
         expect=frr([0.0, 0.0, 280.0], [-0.0, -0.0, 1.0], X, Y, 0.0, 0.0),
         derivation="d2 = 0, rho = 0; m = 280/280 = 1; z = 280 - 1*0 = 280. Apex: hx = hy = "
         "+0; n = unit((-0, -0, 1)) = (-0/1, -0/1, 1) = (-0, -0, 1); du = (1, 0, 0), dv = (0, "
         "1, 0)."),
    hand("frame/cone-30-40", "rho = 50: z = 230, hx = -0.6, hy = -0.8, n = unit((0.6, 0.8, 1)).",
         ["cone"], fr("cone", 30.0, 40.0),
         expect=frr([30.0, 40.0, 230.0], [0.42426406871192845, 0.565685424949238, 0.7071067811865475],
                    [1.0, 0.0, -0.6], [0.0, 1.0, -0.8], 30.0, 40.0),
         derivation="d2 = 900 + 1600 = 2500, rho = 50, m = 1, z = 280 - 50 = 230; hx = -((1*30)/50) "
         "= -0.6, hy = -0.8. |(0.6, 0.8, 1)|^2 = (fl(0.36) + fl(0.64)) + 1: 0.6*0.6 = 0.36, "
         "0.8*0.8 = 0.6400000000000001, sum 1.0000000000000001 rounds to 1, + 1 = 2; sqrt = "
         "1.4142135623730951; n = (fl(0.6/1.414..), fl(0.8/1.414..), fl(1/1.414..)) = "
         "(0.42426406871192845, 0.565685424949238, 0.7071067811865475)."),
    hand("frame/cone-miss", "Outside the cone's base.", ["cone", "miss"],
         fr("cone", 0.0, -300.0), expect=MISS, derivation="d2 = 90000 > 78400."),
    hand("frame/wave-zero-crossing", "The wave surface at x = 0: z = 0, the steepest "
         "slope hx = 20*0.5*0.25/2 = 1.25.", ["wave"], fr("wave", 0.0, 5.0),
         expect=frr([0.0, 5.0, 0.0], [-0.7808688094430304, -0.0, 0.6246950475544243],
                    [1.0, 0.0, 1.25], Y, 0.0, 5.0),
         derivation="k = 32/128 = 0.25; a = 0*0.25 = 0; cell(0): m = 0 -> W = (0*16)/32 = 0, "
         "W' = 8/16 = 0.5. z = (20*0)/2 = 0; hx = ((20*0.5)*0.25)/2 = 1.25; hy = 0. n = "
         "unit((-1.25, -0, 1)): |.|^2 = (1.5625 + 0) + 1 = 2.5625, sqrt = 1.6007810593582121; "
         "n = (-0.7808688094430304, -0, 0.6246950475544243)."),
    hand("frame/wave-crest", "The crest at x = 32 (a = 8): z = 20, flat.", ["wave", "zero-sign"],
         fr("wave", 32.0, 0.0),
         expect=frr([32.0, 0.0, 20.0], [-0.0, -0.0, 1.0], X, Y, 32.0, 0.0),
         derivation="a = 8; m = 8: W = (8*8)/32 = 2, W' = (8 - 8)/16 = 0. z = (20*2)/2 = 20; "
         "hx = ((20*0)*0.25)/2 = 0; n = unit((-0, -0, 1)) = (-0, -0, 1); du = (1, 0, 0)."),
    hand("frame/wave-trough-negative", "x = -32 (a = -8): cell(-8) = 56 - 32 = 24, the "
         "trough: z = -20.", ["wave", "negative", "zero-sign"], fr("wave", -32.0, 7.0),
         expect=frr([-32.0, 7.0, -20.0], [-0.0, -0.0, 1.0], X, Y, -32.0, 7.0),
         derivation="a = -8; fmod(-8, 64) = -8 -> +64 = 56 >= 32: m = 24, odd. m >= 16: n = 8, "
         "W = 0 - (8*8)/32 = -2, W' = (8 - 8)/16 = 0. z = (20*-2)/2 = -20; hx = ((20*0)*0.25)/2 "
         "= 0; n = (-0, -0, 1)."),
    hand("frame/wave-params", "amplitude 4, wavelength 32 (k = 1): at x = 4, W = 1.5, "
         "W' = 0.25: z = 3, hx = 0.5.", ["wave", "params"],
         fr("wave", 4.0, 0.0, {"amplitude": 4.0, "wavelength": 32.0}),
         expect={"hit": True, "point": [4.0, 0.0, 3.0],
                 "n": [-0.4472135954999579, -0.0, 0.8944271909999159], "du": [1.0, 0.0, 0.5]},
         derivation="k = 32/32 = 1; a = 4; W = (4*12)/32 = 1.5, W' = (8 - 4)/16 = 0.25. z = "
         "(4*1.5)/2 = 3; hx = ((4*0.25)*1)/2 = 0.5; n = unit((-0.5, -0, 1)) = "
         "(-0.4472135954999579, -0, 0.8944271909999159) (as frame/parabola-140-0)."),
    hand("frame/radius-zero", "radius 0 is outside [2^-60, 2^60].", ["params", "bad-input"],
         fr("sphere", 0.0, 0.0, {"radius": 0.0}), error="out_of_range",
         derivation="0 < 2^-60."),
    hand("frame/radius-negative", "A negative radius.", ["params", "bad-input"],
         fr("parabola", 0.0, 0.0, {"radius": -280.0}), error="out_of_range",
         derivation="-280 < 2^-60."),
    hand("frame/radius-too-large", "radius 2^61.", ["params", "bad-input"],
         fr("sphere", 0.0, 0.0, {"radius": 2305843009213693952.0}), error="out_of_range",
         derivation="2^61 > 2^60."),
    hand("frame/wavelength-zero", "wavelength 0.", ["params", "bad-input"],
         fr("wave", 0.0, 0.0, {"wavelength": 0.0}), error="out_of_range",
         derivation="0 < 2^-60."),
    hand("frame/height-too-large", "|height| > 2^60.", ["params", "bad-input"],
         fr("cone", 0.0, 0.0, {"height": -1e19}), error="out_of_range",
         derivation="1e19 > 2^60 = 1.15e18."),
    hand("frame/radius-nan", "A NaN parameter is invalid, and invalid_argument wins over "
         "the out_of_range of the other parameter.", ["params", "bad-input"],
         fr("parabola", 0.0, 0.0, {"radius": 0.0, "height": NAN}), error="invalid_argument",
         derivation="height is NaN: invalid_argument, checked before ranges."),
    hand("frame/amplitude-infinite", "An infinite amplitude.", ["params", "bad-input"],
         fr("wave", 0.0, 0.0, {"amplitude": INF}), error="invalid_argument",
         derivation="amplitude must be finite."),
    hand("frame/x-nan", "NaN x.", ["bad-input"], fr("sphere", NAN, 0.0), error="invalid_argument",
         derivation="x must be finite."),
    hand("frame/y-infinite", "An infinite y, even on the plane.", ["bad-input"],
         fr("plane", 0.0, NINF), error="invalid_argument", derivation="y must be finite."),
    hand("frame/unknown-surface", "surface must be one of the five.", ["bad-input"],
         fr("torus", 0.0, 0.0), error="invalid_argument", derivation="Unknown enum value."),
    hand("frame/params-not-object", "params must be an object.", ["bad-input"],
         {"surface": "sphere", "x": 0.0, "y": 0.0, "params": [280.0]}, error="invalid_argument",
         derivation="params is an array."),
    hand("frame/missing-params", "params is required (it may be {}).", ["bad-input"],
         {"surface": "plane", "x": 0.0, "y": 0.0}, error="invalid_argument",
         derivation="params is missing."),
    hand("frame/wave-overflow", "x*k overflows on the wave surface.", ["overflow"],
         fr("wave", 1e308, 0.0, {"wavelength": 1.0}), error="out_of_range",
         derivation="k = 32; a = fl(1e308*32) = inf."),
    # ---- the size range's four ends and the rims of small and cone surfaces (mutation run)
    hand("frame/sphere-radius-size-min", "radius = 2^-60, the smallest size accepted: the "
         "centre pixel hits at z = 2^-60.", ["params", "size-range"],
         fr("sphere", 0.0, 0.0, {"radius": 8.673617379884035e-19}),
         expect={"hit": True, "point": [0.0, 0.0, 8.673617379884035e-19], "n": [0.0, 0.0, 1.0]},
         derivation="2^-60 <= r <= 2^60. d = (2^-120 - 0) - 0 = 2^-120 (normal), z = 2^-60; "
         "|P| = sqrt(2^-120) = 2^-60, n = (0, 0, 1). (Subset.)"),
    hand("frame/sphere-radius-below-size-min", "radius one ulp below 2^-60 is out of range.",
         ["params", "size-range", "bad-input"],
         fr("sphere", 0.0, 0.0, {"radius": 8.6736173798840345e-19}), error="out_of_range",
         derivation="r = 2^-60 (1 - 2^-53) < 2^-60."),
    hand("frame/sphere-radius-size-max", "radius = 2^60, the largest size accepted.",
         ["params", "size-range"], fr("sphere", 0.0, 0.0, {"radius": 1.152921504606847e18}),
         expect={"hit": True, "point": [0.0, 0.0, 1.152921504606847e18], "n": [0.0, 0.0, 1.0]},
         derivation="d = 2^120, z = 2^60; n = (0, 0, 2^60 / 2^60). (Subset.)"),
    hand("frame/parabola-height-minus-size-max", "height = -2^60 is accepted (|height| <= "
         "2^60): the bowl's bottom is at z = -2^60.", ["params", "size-range", "parabola"],
         fr("parabola", 0.0, 0.0, {"height": -1.152921504606847e18}),
         expect={"hit": True, "point": [0.0, 0.0, -1.152921504606847e18]},
         derivation="d2 = 0 <= rr; q = 0/78400 = 0; z = -2^60 * (1 - 0) = -2^60. (Subset.)"),
    hand("frame/cone-height-size-max", "height = 2^60 is accepted: the apex is at z = 2^60.",
         ["params", "size-range", "cone"], fr("cone", 0.0, 0.0, {"height": 1.152921504606847e18}),
         expect={"hit": True, "point": [0.0, 0.0, 1.152921504606847e18]},
         derivation="rho = 0; m = 2^60/280; z = 2^60 - m*0 = 2^60. (Subset.)"),
    hand("frame/parabola-height-above-size-max", "height one ulp above 2^60.",
         ["params", "size-range", "bad-input"],
         fr("parabola", 0.0, 0.0, {"height": 1.1529215046068472e18}), error="out_of_range",
         derivation="2^60 (1 + 2^-52) > 2^60."),
    hand("frame/sphere-unit-east-rim", "Radius 1 at (1, 0): the rim with x in (0, 1], so a "
         "test like x > 1 in place of x > 0 is caught: theta = +pi/2, uu = 360.",
         ["sphere", "rim", "params"], fr("sphere", 1.0, 0.0, {"radius": 1.0}),
         expect={"hit": True, "point": [1.0, 0.0, 0.0], "n": [1.0, 0.0, 0.0], "uu": 360.0},
         derivation="d = (1 - 0) - 1 = 0, z = +0; n = (1/1, 0/1, 0/1). z == 0 and x > 0: theta "
         "= H; uu = ((H + H)*360)/PI = (PI*360)/PI = 360 (as frame/sphere-radius5-rim)."),
    hand("frame/sphere-unit-west-rim", "Radius 1 at (-1, 0): theta = -pi/2, uu = 0.",
         ["sphere", "rim", "params", "negative"], fr("sphere", -1.0, 0.0, {"radius": 1.0}),
         expect={"hit": True, "point": [-1.0, 0.0, 0.0], "n": [-1.0, 0.0, 0.0], "uu": 0.0},
         derivation="d = 0, z = +0; z == 0, x < 0: theta = -H; uu = ((H - H)*360)/PI = 0."),
    hand("frame/cone-rim", "Radius 5, height 10 at (3, 4): d2 = rr exactly, on the rim "
         "(closed disc): a hit at z = 0.", ["cone", "rim", "params"],
         fr("cone", 3.0, 4.0, {"radius": 5.0, "height": 10.0}),
         expect={"hit": True, "point": [3.0, 4.0, 0.0]},
         derivation="rr = 25, d2 = 9 + 16 = 25 <= 25; rho = 5, m = 10/5 = 2, z = 10 - 2*5 = 0. "
         "(Subset.)"),
]


# =======================================================================================
# bump.pattern
# =======================================================================================

def pa(name, uu, vv) -> dict[str, Any]:
    return {"name": name, "uu": uu, "vv": vv}


def bb(b, bu, bv) -> dict[str, Any]:
    return {"b": b, "bu": bu, "bv": bv}


FLAT = bb(0.0, 0.0, 0.0)
DIMPLE = "iu = c_rem(trunc_int32(uu), 30) - 15, iv likewise; r2 = (225 - iu*iu) - iv*iv; " \
         "r2 > 100: root = sqrt(r2), b = 10 - root, bu = iu/root, bv = iv/root. "

PATTERN = [
    # ---- dimples: the lecture's code ----------------------------------------------------
    hand("pattern/dimples-centre", "The bottom of a dimple: iu = iv = 0, r2 = 225, depth 5.",
         ["dimples", "cell-centre"], pa("dimples", 15.5, 15.5), expect=bb(-5.0, 0.0, 0.0),
         derivation=DIMPLE + "trunc(15.5) = 15, 15 % 30 = 15, iu = 0; iv = 0; r2 = 225, root = "
         "15; b = -5, bu = 0/15 = 0, bv = 0."),
    hand("pattern/dimples-iu-9", "iu = 9: r2 = 144, root 12: bu = 0.75, b = -2.",
         ["dimples"], pa("dimples", 24.0, 15.0), expect=bb(-2.0, 0.75, 0.0),
         derivation=DIMPLE + "iu = 24 - 15 = 9, iv = 0; r2 = 225 - 81 = 144; root 12; b = 10 - "
         "12 = -2; bu = 9/12 = 0.75; bv = 0/12 = 0."),
    hand("pattern/dimples-iu-minus-9", "iu = -9 (uu = 6.9 truncates to 6): bu = -0.75.",
         ["dimples"], pa("dimples", 6.9, 15.99), expect=bb(-2.0, -0.75, 0.0),
         derivation=DIMPLE + "trunc(6.9) = 6, iu = -9; trunc(15.99) = 15, iv = 0; r2 = 144; b "
         "= -2, bu = -9/12 = -0.75, bv = 0."),
    hand("pattern/dimples-10-2", "(iu, iv) = (10, 2): r2 = 121, root 11.", ["dimples", "rounding"],
         pa("dimples", 25.0, 17.0), expect=bb(-1.0, 0.9090909090909091, 0.18181818181818182),
         derivation=DIMPLE + "r2 = 225 - 100 - 4 = 121, root = 11; b = -1; bu = fl(10/11) = "
         "0.9090909090909091; bv = fl(2/11) = 0.18181818181818182."),
    hand("pattern/dimples-5-2", "(iu, iv) = (5, 2): r2 = 196, root 14.", ["dimples", "rounding"],
         pa("dimples", 20.0, 17.0), expect=bb(-4.0, 0.35714285714285715, 0.14285714285714285),
         derivation=DIMPLE + "r2 = 225 - 25 - 4 = 196, root = 14; b = -4; bu = fl(5/14); bv = "
         "fl(2/14)."),
    hand("pattern/dimples-10-4", "(10, 4): r2 = 109, just inside the rim; root irrational.",
         ["dimples", "rounding"], pa("dimples", 25.0, 19.0),
         expect=bb(-0.4403065089105507, 0.9578262852211513, 0.38313051408846055),
         derivation=DIMPLE + "r2 = 225 - 100 - 16 = 109; root = fl(sqrt 109) = "
         "10.44030650891055; b = 10 - root = -0.4403065089105507 (exact, Sterbenz); bu = "
         "fl(10/root) = 0.9578262852211513; bv = fl(4/root) = 0.38313051408846055."),
    hand("pattern/dimples-rim-11-2", "The rim exactly: (11, 2) gives r2 = 100, and the "
         "test is r2 > 100: flat.", ["dimples", "rim"], pa("dimples", 26.0, 17.0), expect=FLAT,
         derivation=DIMPLE + "r2 = 225 - 121 - 4 = 100, not > 100: b = bu = bv = 0."),
    hand("pattern/dimples-rim-10-5", "The rim exactly at (10, 5).", ["dimples", "rim"],
         pa("dimples", 25.5, 20.5), expect=FLAT,
         derivation=DIMPLE + "trunc 25, 20: iu = 10, iv = 5; r2 = 225 - 100 - 25 = 100: flat."),
    hand("pattern/dimples-period-start", "uu = 30: 30 % 30 = 0, iu = -15: r2 <= 0, flat.",
         ["dimples", "period-boundary"], pa("dimples", 30.0, 15.0), expect=FLAT,
         derivation=DIMPLE + "iu = 0 - 15 = -15; r2 = 225 - 225 - 0 = 0: flat."),
    hand("pattern/dimples-period-end", "uu = 29.999: trunc 29, iu = 14, r2 = 29: flat.",
         ["dimples", "period-boundary"], pa("dimples", 29.999, 15.0), expect=FLAT,
         derivation=DIMPLE + "iu = 14; r2 = 225 - 196 - 0 = 29: flat."),
    hand("pattern/dimples-second-period", "uu = 54, vv = 45: the same as (24, 15), one "
         "period on.", ["dimples", "period-boundary"], pa("dimples", 54.0, 45.0),
         expect=bb(-2.0, 0.75, 0.0), derivation=DIMPLE + "54 % 30 = 24, iu = 9; 45 % 30 = 15, "
         "iv = 0: as pattern/dimples-iu-9."),
    hand("pattern/dimples-negative-uu", "uu = -6: C's -6 % 30 = -6, iu = -21: no dimple. "
         "(Python's -6 % 30 = 24 would give the dimple of pattern/dimples-iu-9.)",
         ["dimples", "negative", "c-remainder"], pa("dimples", -6.0, 15.0), expect=FLAT,
         derivation=DIMPLE + "trunc(-6) = -6, c_rem(-6, 30) = -6, iu = -21; r2 = 225 - 441 - 0 "
         "= -216: flat."),
    hand("pattern/dimples-minus-half", "uu = -0.5 truncates toward zero to 0: iu = -15.",
         ["dimples", "negative", "trunc"], pa("dimples", -0.5, 15.0), expect=FLAT,
         derivation=DIMPLE + "trunc(-0.5) = 0 (not floor's -1), iu = -15; r2 = 0: flat."),
    hand("pattern/dimples-negative-vv", "vv = -24: iv = -39 in C (Python would give -9).",
         ["dimples", "negative", "c-remainder"], pa("dimples", 24.0, -24.0), expect=FLAT,
         derivation=DIMPLE + "iu = 9; c_rem(-24, 30) = -24, iv = -39; r2 = 225 - 81 - 1521 < 0."),
    hand("pattern/dimples-int32-max", "uu = 2147483647.5: trunc gives INT32_MAX, "
         "2147483647 % 30 = 7, iu = -8.", ["dimples", "int32", "rounding"],
         pa("dimples", 2147483647.5, 15.0),
         expect=bb(-2.6885775404495202, -0.6304883249912805, 0.0),
         derivation=DIMPLE + "iu = 7 - 15 = -8, iv = 0; r2 = 225 - 64 = 161; root = "
         "fl(sqrt 161) = 12.68857754044952; b = 10 - root = -2.6885775404495202 (exact); bu = "
         "fl(-8/root) = -0.6304883249912805; bv = 0/root = 0."),
    hand("pattern/dimples-int32-overflow", "uu = 2^31 is outside int32.", ["dimples", "int32"],
         pa("dimples", 2147483648.0, 15.0), error="out_of_range",
         derivation="trunc(2147483648) = 2^31 > INT32_MAX."),
    hand("pattern/dimples-int32-min", "uu = -2147483648.5 truncates to INT32_MIN, which is "
         "in range: -2147483648 % 30 = -8, iu = -23, flat.", ["dimples", "int32", "negative"],
         pa("dimples", -2147483648.5, 15.0), expect=FLAT,
         derivation=DIMPLE + "trunc = -2^31; c_rem(-2147483648, 30) = -8; iu = -23; r2 < 0."),
    hand("pattern/dimples-int32-underflow", "uu = -2147483649 is below int32.",
         ["dimples", "int32", "negative"], pa("dimples", -2147483649.0, 15.0), error="out_of_range",
         derivation="trunc(-2147483649) < INT32_MIN."),
    hand("pattern/dimples-infinite", "An infinite vv is outside int32 where the lecture "
         "casts: out_of_range (not invalid_argument).", ["dimples", "int32", "bad-input"],
         pa("dimples", 15.0, INF), error="out_of_range",
         derivation="trunc_int32(+inf): out_of_range (spec/numerics.md)."),
    hand("pattern/dimples-nan", "NaN is invalid_argument, and is checked before the other "
         "coordinate's out_of_range.", ["dimples", "bad-input"], pa("dimples", NINF, NAN),
         error="invalid_argument", derivation="vv is NaN: invalid_argument first."),
    # ---- spheres ------------------------------------------------------------------------
    hand("pattern/spheres-centre", "The top of a cap: s = t = 0, b = 5; bu = (-0)/15 = -0.",
         ["spheres", "cell-centre", "zero-sign"], pa("spheres", 16.0, 16.0),
         expect=bb(5.0, -0.0, -0.0),
         derivation="cell(16) = (16, even), s = 16 - 16 = 0, t = 0; q = (225 - 0) - 0 = 225 > "
         "100; r = 15; b = 15 - 10 = 5; bu = (-0)/15 = -0; bv = -0."),
    hand("pattern/spheres-9-0", "s = 9: q = 144, r = 12: b = 2, bu = -0.75.", ["spheres"],
         pa("spheres", 25.0, 16.0), expect=bb(2.0, -0.75, -0.0),
         derivation="s = 25 - 16 = 9, t = 0; q = 225 - 81 - 0 = 144; r = 12; b = 2; bu = -9/12 "
         "= -0.75; bv = (-0)/12 = -0."),
    hand("pattern/spheres-rim", "The rim exactly: (s, t) = (11, 2), q = 100: flat.",
         ["spheres", "rim"], pa("spheres", 27.0, 18.0), expect=FLAT,
         derivation="s = 11, t = 2; q = 225 - 121 - 4 = 100, not > 100: flat."),
    hand("pattern/spheres-negative-cell", "uu = 48, vv = -16: the next cell right and the "
         "cell below zero have caps too (periodic across 0).", ["spheres", "negative", "cell-centre", "zero-sign"],
         pa("spheres", 48.0, -16.0), expect=bb(5.0, -0.0, -0.0),
         derivation="cell(48): 48 >= 32 -> m = 16; cell(-16): fmod(-16, 64) = -16, +64 = 48, "
         "m = 16; s = t = 0: as pattern/spheres-centre."),
    hand("pattern/spheres-border", "The cell border uu = 0 (s = -16): flat.",
         ["spheres", "period-boundary"], pa("spheres", 0.0, 16.0), expect=FLAT,
         derivation="cell(0) = (0, even), s = -16; q = 225 - 256 - 0 = -31: flat."),
    # ---- dots_and_dimples ---------------------------------------------------------------
    hand("pattern/dots-and-dimples-dot", "An even cell (both indices even): a dot, as "
         "pattern/spheres-centre.", ["dots_and_dimples", "cell-centre", "zero-sign"],
         pa("dots_and_dimples", 16.0, 16.0), expect=bb(5.0, -0.0, -0.0),
         derivation="cell(16) = (16, 0) twice: same parity: the cap; s = t = 0: (5, -0, -0)."),
    hand("pattern/dots-and-dimples-dimple", "uu in an odd cell, vv in an even one: a "
         "dimple: b = 10 - 15 = -5, bu = 0/15 = +0.", ["dots_and_dimples", "cell-centre"],
         pa("dots_and_dimples", 48.0, 16.0), expect=bb(-5.0, 0.0, 0.0),
         derivation="cell(48) = (16, 1), cell(16) = (16, 0): parities differ: the cup; q = "
         "225, r = 15; b = 10 - 15 = -5; bu = 0/15 = 0; bv = 0."),
    hand("pattern/dots-and-dimples-dimple-slope", "In the dimple, s = 9: bu = 9/12 = 0.75 "
         "(the dimple's wall rises with s).", ["dots_and_dimples"],
         pa("dots_and_dimples", 57.0, 16.0), expect=bb(-2.0, 0.75, 0.0),
         derivation="cell(57): m2 = 57 >= 32 -> (25, 1); s = 9; cell(16) = (16, 0); cup: q = "
         "144, r = 12; b = 10 - 12 = -2; bu = 9/12 = 0.75; bv = 0/12 = 0."),
    hand("pattern/dots-and-dimples-odd-odd", "Both indices odd: same parity, a dot.",
         ["dots_and_dimples", "cell-centre", "zero-sign"], pa("dots_and_dimples", 48.0, 48.0),
         expect=bb(5.0, -0.0, -0.0), derivation="cell(48) = (16, 1) twice: the cap."),
    hand("pattern/dots-and-dimples-negative", "uu = -16 is in cell -1 (odd): a dimple.",
         ["dots_and_dimples", "negative", "cell-centre"], pa("dots_and_dimples", -16.0, 16.0),
         expect=bb(-5.0, 0.0, 0.0),
         derivation="cell(-16): fmod = -16, +64 = 48 >= 32: (16, 1); cell(16) = (16, 0): the "
         "cup at s = t = 0: (-5, 0, 0)."),
    # ---- horizontal_wave ----------------------------------------------------------------
    hand("pattern/horizontal-wave-zero", "vv = 0: W = 0, W' = 0.5 (the steepest point).",
         ["horizontal_wave", "period-boundary"], pa("horizontal_wave", 3.0, 0.0),
         expect=bb(0.0, 0.0, 0.5),
         derivation="cell(0) = (0, 0); m < 16: W = (0*16)/32 = 0, W' = (8 - 0)/16 = 0.5; b = 0, "
         "bu = 0, bv = 0.5."),
    hand("pattern/horizontal-wave-crest", "vv = 8: the crest, W = 2.", ["horizontal_wave", "cell-centre"],
         pa("horizontal_wave", 3.0, 8.0), expect=bb(2.0, 0.0, 0.0),
         derivation="m = 8: W = (8*8)/32 = 2, W' = 0/16 = 0."),
    hand("pattern/horizontal-wave-trough", "vv = 24: the trough, W = -2.", ["horizontal_wave"],
         pa("horizontal_wave", 3.0, 24.0), expect=bb(-2.0, 0.0, 0.0),
         derivation="m = 24 >= 16: n = 8, W = 0 - (8*8)/32 = -2, W' = (8 - 8)/16 = 0."),
    hand("pattern/horizontal-wave-half", "vv = 16: the downward zero crossing, W' = -0.5.",
         ["horizontal_wave", "period-boundary"], pa("horizontal_wave", 3.0, 16.0),
         expect=bb(0.0, 0.0, -0.5),
         derivation="m = 16: n = 0, W = 0 - (0*16)/32 = 0 - 0 = +0, W' = (0 - 8)/16 = -0.5."),
    hand("pattern/horizontal-wave-quarter", "vv = 4: W = 1.5, W' = 0.25; uu plays no part.",
         ["horizontal_wave"], pa("horizontal_wave", 123.0, 4.0), expect=bb(1.5, 0.0, 0.25),
         derivation="m = 4: W = (4*12)/32 = 1.5, W' = (8 - 4)/16 = 0.25."),
    hand("pattern/horizontal-wave-negative", "vv = -8: W(-8) = -2 (the wave is odd, "
         "periodic across 0).", ["horizontal_wave", "negative"], pa("horizontal_wave", 0.0, -8.0),
         expect=bb(-2.0, 0.0, 0.0),
         derivation="cell(-8): fmod(-8, 64) = -8, +64 = 56 >= 32: m = 24; W = -2, W' = 0."),
    hand("pattern/horizontal-wave-period", "vv = 32: the second period starts, as vv = 0.",
         ["horizontal_wave", "period-boundary"], pa("horizontal_wave", 0.0, 32.0),
         expect=bb(0.0, 0.0, 0.5),
         derivation="cell(32): m2 = 32 >= 32 -> (32 - 32 = 0, odd); W = 0, W' = 0.5."),
    hand("pattern/horizontal-wave-negative-zero", "vv = -0.0: fmod gives -0, which cell() "
         "turns into +0, so b is +0.", ["horizontal_wave", "zero-sign"],
         pa("horizontal_wave", 0.0, -0.0), expect=bb(0.0, 0.0, 0.5),
         derivation="fmod(-0, 64) = -0; not < 0, not 64, < 32, == 0: m2 = +0; W = (0*16)/32 = "
         "+0 (with -0 it would be -0)."),
    hand("pattern/horizontal-wave-rounds-to-period", "vv = -1e-20: fmod = -1e-20, and "
         "-1e-20 + 64 rounds to 64, which cell() maps to 0.", ["horizontal_wave", "negative", "period-boundary"],
         pa("horizontal_wave", 0.0, -1e-20), expect=bb(0.0, 0.0, 0.5),
         derivation="m2 = fl(64 - 1e-20) = 64 == 64 -> 0: W = 0, W' = 0.5 (the exact values "
         "differ by ~1e-20)."),
    # ---- vertical_wave -------------------------------------------------------------------
    hand("pattern/vertical-wave-quarter", "uu = 4: W = 1.5, W' = 0.25 along uu.",
         ["vertical_wave"], pa("vertical_wave", 4.0, 99.0), expect=bb(1.5, 0.25, 0.0),
         derivation="m = 4: W = 1.5, W' = 0.25; bv = 0."),
    hand("pattern/vertical-wave-12", "uu = 12: W = 1.5, falling: W' = -0.25.",
         ["vertical_wave"], pa("vertical_wave", 12.0, 0.0), expect=bb(1.5, -0.25, 0.0),
         derivation="m = 12: W = (12*4)/32 = 1.5, W' = (8 - 12)/16 = -0.25."),
    hand("pattern/vertical-wave-20", "uu = 20: W = -1.5, W' = -0.25.", ["vertical_wave"],
         pa("vertical_wave", 20.0, 0.0), expect=bb(-1.5, -0.25, 0.0),
         derivation="m = 20: n = 4, W = 0 - (4*12)/32 = -1.5, W' = (4 - 8)/16 = -0.25."),
    hand("pattern/vertical-wave-28", "uu = 28: W = -1.5, rising: W' = 0.25.", ["vertical_wave"],
         pa("vertical_wave", 28.0, 0.0), expect=bb(-1.5, 0.25, 0.0),
         derivation="m = 28: n = 12, W = 0 - (12*4)/32 = -1.5, W' = (12 - 8)/16 = 0.25."),
    hand("pattern/vertical-wave-infinite", "Only dimples cast to int: an infinite uu is "
         "invalid_argument for every other pattern.", ["vertical_wave", "bad-input"],
         pa("vertical_wave", INF, 0.0), error="invalid_argument", derivation="uu must be finite."),
    # ---- ripple --------------------------------------------------------------------------
    hand("pattern/ripple-centre", "The centre of the rings is a crest: W(0 + 8) = 2; the "
         "gradient is 0 there by rule (and by smoothness: W'(8) = 0).",
         ["ripple", "cell-centre"], pa("ripple", 0.0, 0.0), expect=bb(2.0, 0.0, 0.0),
         derivation="r2 = 0, rho = 0; x = 0 + 8 = 8: W = (8*8)/32 = 2, W' = 0; rho == 0: "
         "bu = bv = 0."),
    hand("pattern/ripple-3-4", "(3, 4): rho = 5, phase 13: W = 39/32, W' = -5/16.",
         ["ripple"], pa("ripple", 3.0, 4.0), expect=bb(1.21875, -0.1875, -0.25),
         derivation="r2 = 9 + 16 = 25, rho = 5; x = 13: W = (13*3)/32 = 1.21875; W' = (8 - "
         "13)/16 = -0.3125; bu = (-0.3125*3)/5 = -0.9375/5 = -0.1875; bv = (-0.3125*4)/5 = "
         "-1.25/5 = -0.25 (all exact)."),
    hand("pattern/ripple-negative", "(-6, 8): rho = 10, phase 18, in the falling half.",
         ["ripple", "negative", "rounding"], pa("ripple", -6.0, 8.0), expect=bb(-0.875, 0.225, -0.3),
         derivation="r2 = 36 + 64 = 100, rho = 10; x = 18: m = 18 >= 16, n = 2, W = 0 - "
         "(2*14)/32 = -0.875; W' = (2 - 8)/16 = -0.375; bu = (-0.375*-6)/10 = fl(2.25/10) = "
         "0.225; bv = (-0.375*8)/10 = fl(-3/10) = -0.3."),
    hand("pattern/ripple-trough", "rho = 16, phase 24: the trough, W = -2, gradient 0.",
         ["ripple"], pa("ripple", 0.0, 16.0), expect=bb(-2.0, 0.0, 0.0),
         derivation="rho = 16; x = 24: n = 8, W = -2, W' = 0; bu = (0*0)/16 = 0, bv = "
         "(0*16)/16 = 0."),
    hand("pattern/ripple-8", "rho = 8, phase 16: bu = (-0.5*0)/8 = -0.", ["ripple", "zero-sign"],
         pa("ripple", 0.0, 8.0), expect=bb(0.0, -0.0, -0.5),
         derivation="x = 16: n = 0, W = 0 - 0 = +0, W' = -0.5; bu = (-0.5*0)/8 = -0/8 = -0; "
         "bv = (-0.5*8)/8 = -0.5."),
    hand("pattern/ripple-overflow", "uu*uu overflows.", ["ripple", "overflow"],
         pa("ripple", 1e200, 0.0), error="out_of_range", derivation="r2 = 1e400 = inf."),
    # ---- ripples -------------------------------------------------------------------------
    hand("pattern/ripples-centre", "The centre of a cell's rings: a crest, W(8)/4 = 0.5.",
         ["ripples", "cell-centre"], pa("ripples", 16.0, 16.0), expect=bb(0.5, 0.0, 0.0),
         derivation="s = t = 0; rho = 0; x = 4*0 + 8 = 8: W = 2, W' = 0; b = 2/4 = 0.5; "
         "rho == 0: bu = bv = 0."),
    hand("pattern/ripples-1-25", "(s, t) = (0.75, 1): rho = 1.25, phase 4*1.25 + 8 = 13.",
         ["ripples"], pa("ripples", 16.75, 17.0), expect=bb(0.3046875, -0.1875, -0.25),
         derivation="s = 0.75, t = 1; rho = sqrt(0.5625 + 1) = 1.25; x = 5 + 8 = 13: W = "
         "1.21875, W' = -0.3125; b = 1.21875/4 = 0.3046875; bu = (-0.3125*0.75)/1.25 = "
         "-0.234375/1.25 = -0.1875; bv = (-0.3125*1)/1.25 = -0.25 (exact)."),
    hand("pattern/ripples-3-4", "(s, t) = (3, 4): rho = 5, phase 28, rising again.",
         ["ripples", "rounding"], pa("ripples", 19.0, 20.0), expect=bb(-0.375, 0.15, 0.2),
         derivation="rho = 5, x = 20 + 8 = 28: m = 28, n = 12, W = 0 - (12*4)/32 = -1.5, W' = "
         "(12 - 8)/16 = 0.25; b = -1.5/4 = -0.375; bu = (0.25*3)/5 = fl(0.75/5) = 0.15; bv = "
         "(0.25*4)/5 = fl(1/5) = 0.2."),
    hand("pattern/ripples-border", "On a cell border (s = -16, t = 0): rho = 16, phase 72 "
         "= 8 + 64, a crest; the border belongs to the cell on its right (s = -16).",
         ["ripples", "period-boundary", "zero-sign"], pa("ripples", 0.0, 16.0),
         expect=bb(0.5, -0.0, 0.0),
         derivation="s = -16, t = 0; rho = 16; x = 64 + 8 = 72: cell(72) = (8, even); W = 2, "
         "W' = 0; b = 0.5; bu = (0*-16)/16 = -0/16 = -0; bv = (0*0)/16 = 0."),
    # ---- mesh ----------------------------------------------------------------------------
    hand("pattern/mesh-centre", "A cell centre: no ridge.", ["mesh", "cell-centre"],
         pa("mesh", 16.0, 16.0), expect=FLAT,
         derivation="s = t = 0: d = 16 - 0 = 16 >= 4: both ridges 0; b = 0 + 0 = 0."),
    hand("pattern/mesh-line", "On a grid line (uu = 0): the ridge top, b = 2, slope 0.",
         ["mesh", "period-boundary"], pa("mesh", 0.0, 16.0), expect=bb(2.0, 0.0, 0.0),
         derivation="s = -16: d = 16 - 16 = 0 < 4: h = (16 - 0)/8 = 2; s > 0 is false: g = "
         "(0 - 0)/4 = +0. t = 0: flat. b = 2 + 0 = 2."),
    hand("pattern/mesh-crossing", "Where two ridges cross they add: b = 4.",
         ["mesh", "period-boundary"], pa("mesh", 0.0, 0.0), expect=bb(4.0, 0.0, 0.0),
         derivation="s = t = -16: both ridges (2, +0); b = 2 + 2 = 4."),
    hand("pattern/mesh-slope-right", "s = 14 (uu = 30): d = 2, rising toward the line at 32.",
         ["mesh"], pa("mesh", 30.0, 16.0), expect=bb(1.5, 0.5, 0.0),
         derivation="s = 14, d = 2: h = (16 - 4)/8 = 1.5, s > 0: g = 2/4 = 0.5."),
    hand("pattern/mesh-slope-left", "s = -14 (uu = 2): falling away from the line at 0.",
         ["mesh"], pa("mesh", 2.0, 16.0), expect=bb(1.5, -0.5, 0.0),
         derivation="s = -14, d = 2: h = 1.5, g = (0 - 2)/4 = -0.5."),
    hand("pattern/mesh-foot", "d = 4 exactly (s = 12): the foot, flat.", ["mesh"],
         pa("mesh", 28.0, 16.0), expect=FLAT, derivation="d = 4, not < 4: (0, 0)."),
    hand("pattern/mesh-negative", "uu = -2 is s = 14 of cell -1: rising toward the line at 0.",
         ["mesh", "negative"], pa("mesh", -2.0, 16.0), expect=bb(1.5, 0.5, 0.0),
         derivation="cell(-2): fmod = -2, +64 = 62 >= 32: m = 30; s = 14: as pattern/mesh-slope-right."),
    # ---- waffle --------------------------------------------------------------------------
    hand("pattern/waffle-floor", "A pocket's flat floor.", ["waffle", "cell-centre"],
         pa("waffle", 16.0, 16.0), expect=bb(-2.0, 0.0, 0.0),
         derivation="c = max(|0|, |0|) = 0 < 8: b = -2."),
    hand("pattern/waffle-wall-u", "The wall at s = 10: b = (10 - 12)/2 = -1, rising outward.",
         ["waffle"], pa("waffle", 26.0, 16.0), expect=bb(-1.0, 0.5, 0.0),
         derivation="|s| = 10 >= |t| = 0: c = 10 along u; 8 <= c < 12: b = (10 - 12)/2 = -1; "
         "s > 0: bu = 0.5, bv = 0."),
    hand("pattern/waffle-wall-v-negative", "The wall at t = -10: along v, bv = -0.5.",
         ["waffle"], pa("waffle", 16.0, 6.0), expect=bb(-1.0, 0.0, -0.5),
         derivation="|s| = 0 < |t| = 10: c = 10 along v; b = -1; t < 0: bv = -0.5."),
    hand("pattern/waffle-diagonal-tie", "|s| = |t| = 10: a tie goes to u.", ["waffle", "tie"],
         pa("waffle", 26.0, 26.0), expect=bb(-1.0, 0.5, 0.0),
         derivation="|s| >= |t|: along u; b = -1, bu = 0.5, bv = 0."),
    hand("pattern/waffle-grid", "The grid top (s = -16): flat at 0.", ["waffle", "period-boundary"],
         pa("waffle", 0.0, 16.0), expect=FLAT, derivation="c = 16 >= 12: b = 0."),
    hand("pattern/waffle-floor-edge", "c = 8 exactly belongs to the wall: b = -2, bu = 0.5.",
         ["waffle", "crease"], pa("waffle", 24.0, 16.0), expect=bb(-2.0, 0.5, 0.0),
         derivation="c = 8: not < 8, < 12: b = (8 - 12)/2 = -2; bu = 0.5."),
    hand("pattern/waffle-wall-top", "c = 12 exactly belongs to the grid: flat.",
         ["waffle", "crease"], pa("waffle", 28.0, 16.0), expect=FLAT,
         derivation="c = 12: not < 12: b = 0."),
    # ---- squares -------------------------------------------------------------------------
    hand("pattern/squares-top", "A tile's top.", ["squares", "cell-centre"],
         pa("squares", 16.0, 16.0), expect=bb(2.0, 0.0, 0.0), derivation="c = 0 < 10: b = 2."),
    hand("pattern/squares-bevel", "The bevel at s = 12: b = 1, falling outward.",
         ["squares"], pa("squares", 28.0, 16.0), expect=bb(1.0, -0.5, 0.0),
         derivation="c = 12 along u; 10 <= c < 14: b = (14 - 12)/2 = 1; s > 0: bu = -0.5."),
    hand("pattern/squares-bevel-left", "The bevel at s = -12: bu = +0.5.", ["squares"],
         pa("squares", 4.0, 16.0), expect=bb(1.0, 0.5, 0.0),
         derivation="s = -12; c = 12; b = 1; s < 0: bu = 0.5."),
    hand("pattern/squares-grout", "The grout between tiles (s = 15).", ["squares"],
         pa("squares", 31.0, 16.0), expect=FLAT, derivation="c = 15 >= 14: b = 0."),
    hand("pattern/squares-top-edge", "c = 10 exactly belongs to the bevel: b = 2, bu = -0.5.",
         ["squares", "crease"], pa("squares", 26.0, 16.0), expect=bb(2.0, -0.5, 0.0),
         derivation="c = 10: not < 10, < 14: b = (14 - 10)/2 = 2; bu = -0.5."),
    hand("pattern/squares-grout-edge", "c = 14 exactly belongs to the grout: flat.",
         ["squares", "crease"], pa("squares", 30.0, 16.0), expect=FLAT,
         derivation="s = 14, t = 0; c = 14: not < 10, not < 14: flat."),
    hand("pattern/squares-corner-tie", "s = t = -12: a tie goes to u.", ["squares", "tie"],
         pa("squares", 4.0, 4.0), expect=bb(1.0, 0.5, 0.0),
         derivation="|s| = |t| = 12: along u; b = 1; s < 0: bu = 0.5, bv = 0."),
    # ---- bad input -----------------------------------------------------------------------
    hand("pattern/unknown-name", "name must be one of the ten.", ["bad-input"],
         pa("bumps", 0.0, 0.0), error="invalid_argument", derivation="Unknown enum value."),
    hand("pattern/nan-uu", "NaN uu.", ["bad-input"], pa("spheres", NAN, 0.0),
         error="invalid_argument", derivation="uu is NaN."),
    hand("pattern/missing-vv", "A missing argument.", ["bad-input"],
         {"name": "mesh", "uu": 0.0}, error="invalid_argument", derivation="vv is missing."),
    # ---- cell borders and rims the mutation run found untested ---------------------------
    hand("pattern/ripples-border-tiny-negative", "uu = -2^-60 is in cell -1, but fmod(uu, "
         "64) + 64 rounds to 64, which cell() folds to m = 0 of an even cell: s = -16, not +16, "
         "so bu keeps the sign of the cell to the right.", ["ripples", "period-boundary", "rounding",
                                                             "negative"],
         pa("ripples", -8.673617379884035e-19, 21.0),
         expect=bb(0.4272184569608403, 0.18208008785988117, -0.056900027456212865),
         derivation="cell(-2^-60): m2 = -2^-60 < 0, m2 + 64 = 64 (rounded), == 64 -> 0: (0, 0), "
         "s = -16; cell(21) = (21, 0), t = 5. rho = sqrt(256 + 25) = 16.76305461424021; wave(4 "
         "rho + 8 = 75.05221845696084): m = 11.052218456960844 < 16, W = (m(16 - m))/32 = "
         "1.7088738278433613, W' = (8 - m)/16 = -0.19076365356005276. b = W/4 = "
         "0.4272184569608403; bu = (W' * -16)/rho = 0.18208008785988117; bv = (W' * 5)/rho = "
         "-0.056900027456212865."),
    hand("pattern/ripples-border-32", "uu = 32 starts an odd cell: m = 0, s = -16 (m2 >= "
         "32 takes the odd branch), the same values as pattern/ripples-border-tiny-negative.",
         ["ripples", "period-boundary"], pa("ripples", 32.0, 21.0),
         expect=bb(0.4272184569608403, 0.18208008785988117, -0.056900027456212865),
         derivation="fmod(32, 64) = 32 >= 32: (0, 1), s = -16; then as "
         "pattern/ripples-border-tiny-negative."),
    hand("pattern/spheres-just-inside-rim", "q = 100.9375, just inside the cap's rim q > 100.",
         ["spheres", "near-rim", "rounding"], pa("spheres", 27.0, 17.75),
         expect=bb(0.04676564870506006, -1.0948797239455668, -0.17418541062770382),
         derivation="s = 27 - 16 = 11, t = 17.75 - 16 = 1.75; q = (225 - 121) - 3.0625 = "
         "100.9375 > 100; r = sqrt(q) = 10.04676564870506; b = r - 10 = 0.04676564870506006 "
         "(exact); bu = -11/r = -1.0948797239455668; bv = -1.75/r = -0.17418541062770382."),
    hand("pattern/dots-and-dimples-cup-just-inside-rim", "An even u cell and an odd v cell "
         "give a dimple; q = 100.9375 just inside its rim.", ["dots_and_dimples", "near-rim",
                                                              "rounding"],
         pa("dots_and_dimples", 27.0, 49.75),
         expect=bb(-0.04676564870506006, 1.0948797239455668, 0.17418541062770382),
         derivation="cell(27) = (27, 0), s = 11; cell(49.75) = (17.75, 1), t = 1.75: parities "
         "differ, cup. q = 100.9375, r = 10.04676564870506; b = 10 - r; bu = 11/r; bv = 1.75/r."),
    hand("pattern/dots-and-dimples-cup-rim-exact", "The dimple's rim exactly: q = 100 is "
         "not > 100, flat.", ["dots_and_dimples", "rim"], pa("dots_and_dimples", 27.0, 50.0),
         expect=FLAT,
         derivation="s = 11; cell(50) = (18, 1), t = 2; q = (225 - 121) - 4 = 100, not > 100."),
    hand("pattern/waffle-floor-near-wall", "c = 7.5: still the pocket's flat floor (c < 8).",
         ["waffle"], pa("waffle", 23.5, 16.0), expect=bb(-2.0, 0.0, 0.0),
         derivation="s = 7.5, t = 0; c = max(7.5, 0) = 7.5 < 8: floor, b = -2."),
]


# =======================================================================================
# bump.apply
# =======================================================================================

def ap(n, du, dv, bu, bv) -> dict[str, Any]:
    return {"n": n, "du": du, "dv": dv, "bu": bu, "bv": bv}


APPLY_PLANE = "m = unit((0,0,1)) = (0, 0, 1); c = cross(du, dv) = (0*0 - 0*1, 0*0 - 1*0, " \
              "1*1 - 0*0) = (0, 0, 1); t = dot(m, c) = 1; a = cross(m, dv) = (-1, 0, 0); " \
              "b = cross(m, du) = (0, 1, 0). "

APPLY = [
    hand("apply/plane-flat", "No bump on the plane: n comes back.", ["plane", "zero-sign"],
         ap(Z, X, Y, 0.0, 0.0), expect=[0.0, 0.0, 1.0],
         derivation=APPLY_PLANE + "d = ((0*-1 - 0*0)/1, (0*0 - 0*1)/1, (0*0 - 0*0)/1) = "
         "(-0, 0, 0); p = (0 + -0, 0, 1) = (0, 0, 1); unit(p) = (0, 0, 1)."),
    hand("apply/plane-bu", "bu = 0.75 on the plane: (-0.75, 0, 1)/1.25.", ["plane"],
         ap(Z, X, Y, 0.75, 0.0), expect=[-0.6, 0.0, 0.8],
         derivation=APPLY_PLANE + "d = ((0.75*-1 - 0*0)/1, (0.75*0 - 0*1)/1, 0/1) = (-0.75, 0, "
         "0); p = (-0.75, 0, 1); |p|^2 = (0.5625 + 0) + 1 = 1.5625, |p| = 1.25; unit = "
         "(fl(-0.75/1.25), 0/1.25, fl(1/1.25)) = (-0.6, 0, 0.8)."),
    hand("apply/plane-bv", "bv = 0.75 on the plane.", ["plane"], ap(Z, X, Y, 0.0, 0.75),
         expect=[0.0, -0.6, 0.8],
         derivation=APPLY_PLANE + "d = ((0*-1 - 0.75*0)/1, (0*0 - 0.75*1)/1, (0 - 0)/1) = "
         "((-0 - 0) = -0, -0.75, 0); p = (0 + -0 = 0, -0.75, 1); unit = (0, -0.6, 0.8)."),
    hand("apply/plane-negative-bu", "A falling slope tilts the normal the other way.",
         ["plane", "zero-sign"], ap(Z, X, Y, -0.75, 0.0), expect=[0.6, 0.0, 0.8],
         derivation=APPLY_PLANE + "d = ((-0.75*-1 - 0*0)/1, (-0.75*0 - 0*1)/1, (-0.75*0 - "
         "0*0)/1) = (0.75, (-0 - 0) = -0, -0); p = (0.75, 0 + -0 = 0, 1 + -0 = 1); unit = "
         "(0.6, 0, 0.8)."),
    hand("apply/plane-both", "bu = bv = 2: p = (-2,-2,1), |p| = 3.", ["plane", "rounding"],
         ap(Z, X, Y, 2.0, 2.0), expect=[-0.6666666666666666, -0.6666666666666666, 0.3333333333333333],
         derivation=APPLY_PLANE + "d = ((2*-1 - 2*0)/1, (2*0 - 2*1)/1, (0 - 0)/1) = (-2, -2, "
         "0); p = (-2, -2, 1); |p|^2 = (4 + 4) + 1 = 9, |p| = 3; unit = (fl(-2/3), fl(-2/3), "
         "fl(1/3))."),
    hand("apply/n-not-unit", "n = (0,0,5) is normalised first: the same as apply/plane-bu.",
         ["plane"], ap([0.0, 0.0, 5.0], X, Y, 0.75, 0.0), expect=[-0.6, 0.0, 0.8],
         derivation="m = (0/5, 0/5, 5/5) = (0, 0, 1); then as apply/plane-bu."),
    hand("apply/scaled-du", "du = (2,0,0): B per unit uu with x = 2uu, so bu = 1.5 is a "
         "slope of 0.75 in x: the same normal as apply/plane-bu.", ["plane", "metric"],
         ap(Z, [2.0, 0.0, 0.0], Y, 1.5, 0.0), expect=[-0.6, 0.0, 0.8],
         derivation="m = (0,0,1); c = cross((2,0,0), (0,1,0)) = (0, 0, 2); t = 2; a = "
         "cross(m, dv) = (-1, 0, 0); b = cross(m, (2,0,0)) = (0*0 - 1*0, 1*2 - 0*0, 0*0 - "
         "0*2) = (0, 2, 0); d = ((1.5*-1 - 0*0)/2, (1.5*0 - 0*2)/2, (1.5*0 - 0*0)/2) = (-0.75, "
         "0, 0); p = (-0.75, 0, 1): (-0.6, 0, 0.8)."),
    hand("apply/skewed-frame", "A skewed frame du = (1,0,0), dv = (1,1,0): B = vv is B = y, "
         "so the normal is (0,-1,1)/sqrt 2. Adding bu*du + bv*dv naively would give "
         "(-1,-1,1).", ["metric", "rounding"], ap(Z, X, [1.0, 1.0, 0.0], 0.0, 1.0),
         expect=[0.0, -0.7071067811865475, 0.7071067811865475],
         derivation="m = (0,0,1); c = cross((1,0,0), (1,1,0)) = (0*0 - 0*1, 0*1 - 1*0, 1*1 - "
         "0*1) = (0, 0, 1); t = 1; a = cross(m, (1,1,0)) = (0*0 - 1*1, 1*1 - 0*0, 0*1 - 0*1) = "
         "(-1, 1, 0); b = (0, 1, 0); d = ((0*-1 - 1*0)/1, (0*1 - 1*1)/1, (0*0 - 1*0)/1) = "
         "((-0 - 0) = -0, -1, 0); p = (0 + -0 = 0, -1, 1); |p| = sqrt 2 = 1.4142135623730951; "
         "unit = (0, fl(-1/1.414..) = -0.7071067811865475, 0.7071067811865475)."),
    hand("apply/left-handed-bu", "The lecture's sphere frame is left-handed: du = (1,0,0), "
         "dv = (0,-1,0), n = (0,0,1), t = -1. B rising along +x still tilts n toward -x, as "
         "on the plane; Blinn's formula on (du, dv) would dent (blinn/left-handed).",
         ["left-handed", "zero-sign"], ap(Z, X, [0.0, -1.0, 0.0], 0.75, 0.0),
         expect=[-0.6, 0.0, 0.8],
         derivation="m = (0,0,1); c = cross((1,0,0), (0,-1,0)) = (0 - -0, 0 - 0, -1 - 0) = (0, "
         "0, -1); t = (0*0 + 0*0) + 1*-1 = -1. a = cross(m, (0,-1,0)) = (0*0 - 1*-1, 1*0 - 0*0, "
         "0*-1 - 0*0) = (1, 0, -0); b = cross(m, (1,0,0)) = (0, 1, 0). d = ((0.75*1 - 0*0)/-1, "
         "(0.75*0 - 0*1)/-1, (0.75*-0 - 0*0)/-1) = (-0.75, 0/-1 = -0, (-0 - 0)/-1 = -0/-1 = "
         "+0); p = (-0.75, 0 + -0 = 0, 1 + 0 = 1); unit = (-0.6, 0, 0.8)."),
    hand("apply/left-handed-bv", "On the left-handed frame dv points to -y: B rising along "
         "dv tilts n toward +y.", ["left-handed", "zero-sign"], ap(Z, X, [0.0, -1.0, 0.0], 0.0, 0.75),
         expect=[0.0, 0.6, 0.8],
         derivation="As apply/left-handed-bu up to a, b; d = ((0*1 - 0.75*0)/-1, (0*0 - "
         "0.75*1)/-1, (0*-0 - 0.75*0)/-1) = ((0 - 0)/-1 = -0, -0.75/-1 = 0.75, (-0 - 0)/-1 = "
         "+0); p = (0 + -0 = 0, 0.75, 1); unit = (0, 0.6, 0.8)."),
    hand("apply/left-handed-flat", "No bump on a left-handed frame: n comes back.",
         ["left-handed", "zero-sign"], ap(Z, X, [0.0, -1.0, 0.0], 0.0, 0.0), expect=[0.0, 0.0, 1.0],
         derivation="d = ((0*1 - 0*0)/-1, (0*0 - 0*1)/-1, (0*-0 - 0*0)/-1) = (0/-1 = -0, "
         "0/-1 = -0, (-0 - 0)/-1 = +0); p = (0 + -0, 0 + -0, 1 + 0) = (0, 0, 1)."),
    hand("apply/left-handed-both", "Both slopes on the left-handed frame: p = (-2, 2, 1).",
         ["left-handed", "rounding"], ap(Z, X, [0.0, -1.0, 0.0], 2.0, 2.0),
         expect=[-0.6666666666666666, 0.6666666666666666, 0.3333333333333333],
         derivation="t = -1, a = (1, 0, -0), b = (0, 1, 0) (apply/left-handed-bu); d = ((2*1 - "
         "2*0)/-1, (2*0 - 2*1)/-1, (2*-0 - 2*0)/-1) = (-2, 2, (-0 - 0)/-1 = +0); p = (-2, 2, "
         "1), |p| = 3; unit = (fl(-2/3), fl(2/3), fl(1/3))."),
    hand("apply/facing-minus-y", "A plane facing -y: n = (0,-1,0), du = (1,0,0), "
         "dv = (0,0,1) (right-handed: du x dv = (0,-1,0)).", ["zero-sign"],
         ap([0.0, -1.0, 0.0], X, Z, 0.75, 0.0), expect=[-0.6, -0.8, 0.0],
         derivation="m = (0, -1, 0); c = cross((1,0,0), (0,0,1)) = (0*1 - 0*0, 0*0 - 1*1, 1*0 - "
         "0*0) = (0, -1, 0); t = (0*0 + -1*-1) + 0*0 = 1. a = cross(m, (0,0,1)) = (-1*1 - 0*0, "
         "0*0 - 0*1, 0*0 - -1*0) = (-1, 0, 0 - -0 = 0); b = cross(m, (1,0,0)) = (-1*0 - 0*0, "
         "0*1 - 0*0, 0*0 - -1*1) = (-0 - 0 = -0, 0, 1). d = ((0.75*-1 - 0*-0)/1, (0.75*0 - "
         "0*0)/1, (0.75*0 - 0*1)/1) = (-0.75 - -0 = -0.75, 0, 0); p = (-0.75, -1, 0); |p| = "
         "1.25; unit = (-0.6, -0.8, 0)."),
    hand("apply/flat-scaled-frame", "No bump on a scaled frame: du = (3,0,0), dv = (0,5,0), "
         "n = (0,0,2).", ["zero-sign"], ap([0.0, 0.0, 2.0], [3.0, 0.0, 0.0], [0.0, 5.0, 0.0], 0.0, 0.0),
         expect=[0.0, 0.0, 1.0],
         derivation="m = (0, 0, 1); c = (0, 0, 15), t = 15; a = (0*0 - 1*5, 1*0 - 0*0, 0*5 - "
         "0*0) = (-5, 0, 0); b = (0*0 - 1*0, 1*3 - 0*0, 0*0 - 0*3) = (0, 3, 0); d = ((0*-5 - "
         "0*0)/15, (0*0 - 0*3)/15, 0/15) = (-0/15 = -0, 0, 0); p = (0 + -0, 0, 1) = (0, 0, 1)."),
    hand("apply/string-bu", "A string that is not a non-finite spelling.", ["bad-input"],
         ap(Z, X, Y, "1", 0.0), error="invalid_argument", derivation="\"1\" is not a number."),
    hand("apply/json-integers", "JSON integers read as doubles.", ["plane"],
         {"n": [0, 0, 1], "du": [1, 0, 0], "dv": [0, 1, 0], "bu": 0, "bv": 0},
         expect=[0.0, 0.0, 1.0], derivation="As apply/plane-flat."),
    hand("apply/large-slope", "bu = 1e150: p = (-1e150, 0, 1), the normal lies almost in "
         "the plane; |p|^2 = 1e300 stays finite.", ["plane", "rounding"],
         ap(Z, X, Y, 1e150, 0.0), expect=[-1.0, 0.0, 1e-150],
         derivation=APPLY_PLANE + "d = (-1e150, 0, 0); p = (-1e150, 0, 1); |p|^2 = "
         "(fl(1e150*1e150) + 0) + 1 = 9.999999999999999e299 (1 is lost), sqrt = 1e150 (the "
         "double 1e150 again); unit = (-1e150/1e150 = -1, 0, fl(1/1e150) = 1e-150)."),
    hand("apply/overflow-length", "bu = 1e308: p is finite but |p|^2 overflows.",
         ["overflow"], ap(Z, X, Y, 1e308, 0.0), error="out_of_range",
         derivation="p = (-1e308, 0, 1); dot(p, p) = inf."),
    hand("apply/overflow-d", "bu*(n x dv) overflows.", ["overflow"],
         ap(Z, X, [0.0, 4.0, 0.0], 1e308, 0.0), error="out_of_range",
         derivation="a = cross((0,0,1), (0,4,0)) = (-4, 0, 0); fl(1e308*-4) = -inf: D not finite."),
    hand("apply/overflow-n", "|n|^2 overflows.", ["overflow"],
         ap([1e200, 0.0, 0.0], X, Y, 0.0, 0.0), error="out_of_range",
         derivation="dot(n, n) = inf."),
    hand("apply/degenerate-n", "n = 0.", ["degenerate"], ap(O3, X, Y, 0.0, 0.0),
         error="degenerate", derivation="|n| = 0."),
    hand("apply/degenerate-tiny-n", "n = (0,0,1e-200) is not zero but |n|^2 underflows.",
         ["degenerate", "underflow"], ap([0.0, 0.0, 1e-200], X, Y, 0.0, 0.0), error="degenerate",
         derivation="dot(n, n) = fl(1e-400) = 0, |n| = 0."),
    hand("apply/degenerate-parallel", "du parallel to dv: no area.", ["degenerate"],
         ap(Z, X, [2.0, 0.0, 0.0], 0.0, 0.0), error="degenerate",
         derivation="c = cross((1,0,0), (2,0,0)) = 0; t = 0."),
    hand("apply/degenerate-zero-du", "du = 0.", ["degenerate"], ap(Z, O3, Y, 1.0, 0.0),
         error="degenerate", derivation="c = 0, t = 0."),
    hand("apply/degenerate-n-tangent", "n lies in the tangent plane: n.(du x dv) = 0.",
         ["degenerate"], ap(X, X, Y, 0.0, 0.0), error="degenerate",
         derivation="m = (1,0,0), c = (0,0,1), t = (1*0 + 0*0) + 0*1 = 0."),
    hand("apply/nan-bu", "NaN bu.", ["bad-input"], ap(Z, X, Y, NAN, 0.0), error="invalid_argument",
         derivation="bu must be finite."),
    hand("apply/infinite-dv", "An infinite dv component.", ["bad-input"],
         ap(Z, X, [0.0, INF, 0.0], 0.0, 0.0), error="invalid_argument", derivation="dv must be finite."),
    hand("apply/missing-n", "A missing argument.", ["bad-input"],
         {"du": X, "dv": Y, "bu": 0.0, "bv": 0.0}, error="invalid_argument", derivation="n is missing."),
    hand("apply/string-n", "n is not an array.", ["bad-input"], ap("up", X, Y, 0.0, 0.0),
         error="invalid_argument", derivation="n must be a 3-vector."),
    # form "lecture": the slides' N' = N + Bu Du - Bv Dv (spec/bump.md#apply-lecture)
    hand("apply/form-spec-explicit", "form \"spec\" is the default: the same as apply/plane-bu.",
         ["plane", "form"], dict(ap(Z, X, Y, 0.75, 0.0), form="spec"), expect=[-0.6, 0.0, 0.8],
         derivation="As apply/plane-bu: p = (-0.75, 0, 1), |p| = 1.25, unit = (-0.6, 0, 0.8)."),
    hand("apply/lecture-plane", "The slides' plane code: N = (0,0,1), Du = (-1,0,0), Dv = (0,1,0) "
         "and N' = N + Bu Du - Bv Dv = (-Bu, -Bv, 1), the normal of z = Bu x + Bv y: a raise in "
         "both directions.", ["plane", "lecture", "form"],
         dict(ap(Z, [-1.0, 0.0, 0.0], Y, 0.75, 0.5), form="lecture"), expect=[-0.75, -0.5, 1.0],
         derivation="d = (0.75*-1 - 0.5*0, 0.75*0 - 0.5*1, 0.75*0 - 0.5*0) = (-0.75 - 0, 0 - 0.5, "
         "0 - 0) = (-0.75, -0.5, 0); N' = (0 + -0.75, 0 + -0.5, 1 + 0) = (-0.75, -0.5, 1). Not "
         "normalised: the slides add D and stop."),
    hand("apply/lecture-plane-flat", "No bump, form lecture: N comes back, zero signs by IEEE.",
         ["plane", "lecture", "zero-sign", "form"],
         dict(ap(Z, [-1.0, 0.0, 0.0], Y, 0.0, 0.0), form="lecture"), expect=[0.0, 0.0, 1.0],
         derivation="d = (0*-1 - 0*0, 0*0 - 0*1, 0*0 - 0*0) = (-0 - 0, 0 - 0, 0 - 0) = (-0, 0, 0); "
         "N' = (0 + -0, 0 + 0, 1 + 0) = (0, 0, 1): 0.0 + -0.0 is +0.0."),
    hand("apply/lecture-not-normalised", "Form lecture adds D to N as given: n = (0,0,2) stays "
         "length 2, and du, dv are not orthonormalised.", ["lecture", "form"],
         dict(ap([0.0, 0.0, 2.0], [2.0, 0.0, 0.0], [1.0, 1.0, 0.0], 0.5, 0.25), form="lecture"),
         expect=[0.75, -0.25, 2.0],
         derivation="d = (0.5*2 - 0.25*1, 0.5*0 - 0.25*1, 0.5*0 - 0.25*0) = (1 - 0.25, 0 - 0.25, "
         "0 - 0) = (0.75, -0.25, 0); N' = (0 + 0.75, 0 + -0.25, 2 + 0) = (0.75, -0.25, 2)."),
    hand("apply/lecture-degenerate-frame-ok", "Form lecture divides by nothing: a zero n and "
         "parallel du, dv (degenerate for form spec) are added as given.", ["lecture", "form"],
         dict(ap(O3, X, X, 1.0, 1.0), form="lecture"), expect=[0.0, 0.0, 0.0],
         derivation="d = (1*1 - 1*1, 1*0 - 1*0, 1*0 - 1*0) = (0, 0, 0); N' = (0 + 0, 0 + 0, 0 + 0)."),
    hand("apply/lecture-overflow", "Form lecture: N + D overflows.", ["lecture", "overflow", "form"],
         dict(ap([1e308, 0.0, 1.0], [1e308, 0.0, 0.0], Y, 1.0, 0.0), form="lecture"),
         error="out_of_range", derivation="d.x = 1e308*1 - 0*0 = 1e308; N'.x = 1e308 + 1e308 = inf."),
    hand("apply/lecture-nan-bv", "Form lecture validates like form spec.", ["lecture", "bad-input", "form"],
         dict(ap(Z, X, Y, 0.0, NAN), form="lecture"), error="invalid_argument",
         derivation="bv must be finite."),
    hand("apply/unknown-form", "form is an enum: spec or lecture.", ["bad-input", "form"],
         dict(ap(Z, X, Y, 0.0, 0.0), form="blinn"), error="invalid_argument",
         derivation="'blinn' is not a form."),
    hand("apply/bad-input-before-form", "Arguments are checked in order: a NaN bu (argument 4) "
         "before an unknown form (argument 6).", ["bad-input", "form"],
         dict(ap(Z, X, Y, NAN, 0.0), form="blinn"), error="invalid_argument",
         derivation="Both are invalid_argument; the order matters only for the message."),
]


# =======================================================================================
# bump.image_gradient
# =======================================================================================

IMG = {"width": 3, "height": 2, "channels": 1, "maxval": 255,
       "pixels": [0, 10, 20,
                  30, 40, 50]}
RGB = {"width": 2, "height": 1, "channels": 3, "maxval": 255, "pixels": [255, 0, 0, 0, 255, 255]}


def ig(image, u, v, scale=1.0, edge="clamp") -> dict[str, Any]:
    return {"image": image, "u": u, "v": v, "scale": scale, "edge": edge}


IMG_NOTE = "IMG is 3 x 2, gray, maxval 255: row 0 (top) 0 10 20, row 1 (bottom) 30 40 50. " \
           "v counts rows up from the bottom: v = 0 is row 1, v = 1 is row 0. G = 1*255; " \
           "b = (g(u,v)/G)*scale, bu = ((g(u+1,v) - g(u-1,v))/(2G))*scale, likewise bv. "

IMAGE = [
    hand("image-gradient/interior-bottom", "The middle of the bottom row: lighter to the "
         "right (bu > 0) and darker upward (bv < 0, because the top row is darker).",
         ["v-up", "clamp"], ig(IMG, 1, 0),
         expect={"b": 0.1568627450980392, "bu": 0.0392156862745098, "bv": -0.058823529411764705},
         derivation=IMG_NOTE + "g(1,0) = 40: b = fl(40/255) = 0.1568627450980392; bu = (50 - "
         "30)/510 = fl(2/51) = 0.0392156862745098; v + 1 = 1 is row 0: g = 10; v - 1 = -1 "
         "clamps to 0: g = 40; bv = (10 - 40)/510 = fl(-1/17) = -0.058823529411764705."),
    hand("image-gradient/interior-top", "The middle of the top row (v = 1).", ["v-up", "clamp"],
         ig(IMG, 1, 1),
         expect={"b": 0.0392156862745098, "bu": 0.0392156862745098, "bv": -0.058823529411764705},
         derivation=IMG_NOTE + "g(1,1) = 10: b = fl(10/255) = fl(2/51); bu = (20 - 0)/510 = "
         "fl(2/51); v + 1 = 2 clamps to 1: g = 10; v - 1 = 0: g = 40; bv = -30/510 = fl(-1/17)."),
    hand("image-gradient/corner-clamp", "The bottom-left corner with clamp: the missing "
         "neighbours repeat the edge, the divisor stays 2.", ["clamp", "v-up"], ig(IMG, 0, 0),
         expect={"b": 0.11764705882352941, "bu": 0.0196078431372549, "bv": -0.058823529411764705},
         derivation=IMG_NOTE + "g(0,0) = 30: b = fl(30/255) = fl(2/17); u - 1 = -1 -> 0: bu = "
         "(40 - 30)/510 = fl(1/51); bv = (g(0,1) - g(0,-1 -> 0)) = (0 - 30)/510 = fl(-1/17)."),
    hand("image-gradient/corner-wrap", "The same corner with wrap: the left neighbour is "
         "the right column, the lower neighbour the top row.", ["wrap", "v-up"],
         ig(IMG, 0, 0, edge="wrap"),
         expect={"b": 0.11764705882352941, "bu": -0.0196078431372549, "bv": 0.0},
         derivation=IMG_NOTE + "u - 1 = -1 -> floor_mod(-1, 3) = 2: g = 50; bu = (40 - 50)/510 "
         "= fl(-1/51); v - 1 = -1 -> floor_mod(-1, 2) = 1 (row 0): g = 0; v + 1 = 1 (row 0): "
         "g = 0; bv = (0 - 0)/510 = 0, times 1 = 0."),
    hand("image-gradient/right-edge-wrap", "The bottom-right pixel with wrap: the right "
         "neighbour is column 0.", ["wrap"], ig(IMG, 2, 0, edge="wrap"),
         expect={"b": 0.19607843137254902, "bu": -0.0196078431372549},
         derivation=IMG_NOTE + "g(2,0) = 50: b = fl(50/255) = fl(10/51) = 0.19607843137254902; "
         "u + 1 = 3 -> 0: g = 30; u - 1 = 1: g = 40; bu = (30 - 40)/510 = fl(-1/51)."),
    hand("image-gradient/right-edge-clamp", "The bottom-right pixel with clamp.", ["clamp"],
         ig(IMG, 2, 0), expect={"b": 0.19607843137254902, "bu": 0.0196078431372549},
         derivation=IMG_NOTE + "u + 1 = 3 -> 2: g = 50; u - 1 = 1: g = 40; bu = 10/510 = fl(1/51)."),
    hand("image-gradient/scale-255", "scale = maxval gives b back in sample units: "
         "fl(fl(40/255)*255) = 40.", ["scale", "rounding"], ig(IMG, 1, 0, 255.0),
         expect={"b": 40.0, "bu": 10.0, "bv": -15.0},
         derivation=IMG_NOTE + "b = fl(0.1568627450980392*255) = 40 (the rounding error "
         "cancels); bu = fl(fl(2/51)*255) = 10; bv = fl(fl(-1/17)*255) = -15."),
    hand("image-gradient/scale-negative", "A negative scale makes light areas depressions.",
         ["scale"], ig(IMG, 1, 0, -2.0),
         expect={"b": -0.3137254901960784, "bu": -0.0784313725490196, "bv": 0.11764705882352941},
         derivation=IMG_NOTE + "each value times -2 (exact): b = -0.3137254901960784, bu = "
         "-0.0784313725490196, bv = 0.11764705882352941."),
    hand("image-gradient/scale-zero", "scale 0: a negative slope times +0 is -0.",
         ["scale", "zero-sign"], ig(IMG, 1, 0, 0.0), expect={"b": 0.0, "bu": 0.0, "bv": -0.0},
         derivation=IMG_NOTE + "b = fl(40/255)*0 = +0; bu = fl(2/51)*0 = +0; bv = "
         "fl(-1/17)*0 = -0."),
    hand("image-gradient/outside-clamp", "(u, v) = (-5, 10) outside the image with clamp: "
         "every sample is the top-left pixel, 0.", ["clamp", "outside-image"], ig(IMG, -5, 10),
         expect={"b": 0.0, "bu": 0.0, "bv": 0.0},
         derivation=IMG_NOTE + "columns -6, -5, -4 -> 0; v = 9, 10, 11 -> 1 (row 0); all g = 0: "
         "b = 0/255 = 0; bu = 0/510 = 0; bv = 0."),
    hand("image-gradient/outside-wrap", "(4, 3) with wrap is pixel (1, 1).", ["wrap", "outside-image"],
         ig(IMG, 4, 3, edge="wrap"),
         expect={"b": 0.0392156862745098, "bu": 0.0392156862745098, "bv": 0.0},
         derivation=IMG_NOTE + "col floor_mod(4, 3) = 1, v floor_mod(3, 2) = 1 (row 0): g = 10, "
         "b = fl(2/51); u + 1 = 5 -> 2: 20; u - 1 = 3 -> 0: 0; bu = 20/510 = fl(2/51); v + 1 = "
         "4 -> 0 (row 1): 40; v - 1 = 2 -> 0: 40; bv = 0."),
    hand("image-gradient/negative-wrap", "(-1, -1) with wrap is pixel (2, 1), the top-right.",
         ["wrap", "outside-image", "negative"], ig(IMG, -1, -1, edge="wrap"),
         expect={"b": 0.0784313725490196, "bu": -0.0196078431372549, "bv": 0.0},
         derivation=IMG_NOTE + "col 2, v 1 (row 0): g = 20, b = fl(20/255) = fl(4/51); u + 1 = "
         "0: g(row 0) = 0; u - 1 = -2 -> 1: 10; bu = (0 - 10)/510 = fl(-1/51); v + 1 = 0 "
         "-> row 1: 50; v - 1 = -2 -> 0 -> row 1: 50; bv = 0."),
    hand("image-gradient/rgb", "An RGB image: the gray value is r + g + b over 3*maxval. "
         "Red (255,0,0) next to cyan (0,255,255).", ["rgb", "clamp"], ig(RGB, 0, 0),
         expect={"b": 0.3333333333333333, "bu": 0.16666666666666666, "bv": 0.0},
         derivation="G = 3*255 = 765. g(0,0) = 255 + 0 + 0 = 255, g(1,0) = 0 + 255 + 255 = "
         "510; b = fl(255/765) = fl(1/3); bu = (510 - 255)/1530 = fl(1/6); the one row clamps "
         "onto itself: bv = 0."),
    hand("image-gradient/one-pixel", "A 1x1 image: every neighbour is the pixel itself.",
         ["clamp"], ig({"width": 1, "height": 1, "channels": 1, "maxval": 7, "pixels": [7]},
                       0, 0, 2.5),
         expect={"b": 2.5, "bu": 0.0, "bv": 0.0},
         derivation="G = 7; b = (7/7)*2.5 = 2.5; bu = (7 - 7)/14*2.5 = 0; bv = 0."),
    hand("image-gradient/sixteen-bit", "maxval 65535.", ["clamp"],
         ig({"width": 2, "height": 1, "channels": 1, "maxval": 65535, "pixels": [0, 65535]}, 0, 0),
         expect={"b": 0.0, "bu": 0.5, "bv": 0.0},
         derivation="G = 65535; b = 0/65535 = 0; bu = (65535 - 0)/131070 = 0.5; bv = 0."),
    hand("image-gradient/binary", "maxval 1: a white pixel between black ones.", ["clamp"],
         ig({"width": 3, "height": 1, "channels": 1, "maxval": 1, "pixels": [0, 1, 0]}, 0, 0),
         expect={"b": 0.0, "bu": 0.5, "bv": 0.0},
         derivation="G = 1; u + 1 = 1: g = 1; u - 1 -> 0: g = 0; bu = (1 - 0)/2 = 0.5."),
    hand("image-gradient/int32-max-wrap", "u = INT32_MAX is accepted; u + 1 = 2^31 is "
         "computed in wider integers: floor_mod(2147483648, 3) = 2.", ["wrap", "int32"],
         ig(IMG, 2147483647, 0, edge="wrap"),
         expect={"b": 0.1568627450980392, "bu": 0.0392156862745098},
         derivation=IMG_NOTE + "floor_mod(2147483647, 3) = 1: g = 40; u + 1 -> 2: 50; u - 1 = "
         "2147483646 -> 0: 30; bu = 20/510 = fl(2/51)."),
    hand("image-gradient/u-outside-int32", "u = 2^31 is outside int32.", ["int32"],
         ig(IMG, 2147483648, 0), error="out_of_range", derivation="u > INT32_MAX."),
    hand("image-gradient/v-outside-int32", "v = -2^31 - 1.", ["int32", "negative"],
         ig(IMG, 0, -2147483649), error="out_of_range", derivation="v < INT32_MIN."),
    hand("image-gradient/empty", "A 0 x 3 image has no height to sample.", ["degenerate"],
         ig({"width": 0, "height": 3, "channels": 1, "maxval": 255, "pixels": []}, 0, 0),
         error="degenerate", derivation="width = 0."),
    hand("image-gradient/empty-out-of-range", "out_of_range (u) is checked before "
         "degenerate (empty image).", ["degenerate", "int32"],
         ig({"width": 0, "height": 0, "channels": 1, "maxval": 255, "pixels": []}, 2147483648, 0),
         error="out_of_range", derivation="u > INT32_MAX, then the emptiness."),
    hand("image-gradient/sample-over-maxval", "A sample above maxval.", ["bad-input"],
         ig({"width": 1, "height": 1, "channels": 1, "maxval": 15, "pixels": [16]}, 0, 0),
         error="invalid_argument", derivation="16 > 15."),
    hand("image-gradient/bad-channels", "channels must be 1 or 3.", ["bad-input"],
         ig({"width": 1, "height": 1, "channels": 2, "maxval": 255, "pixels": [0, 0]}, 0, 0),
         error="invalid_argument", derivation="channels = 2."),
    hand("image-gradient/wrong-length", "pixels must have width*height*channels samples.",
         ["bad-input"], ig({"width": 2, "height": 2, "channels": 1, "maxval": 255, "pixels": [0, 0, 0]}, 0, 0),
         error="invalid_argument", derivation="3 != 4."),
    hand("image-gradient/fractional-u", "u must be a JSON integer token.", ["bad-input"],
         ig(IMG, 1.5, 0), error="invalid_argument", derivation="1.5 is not an int."),
    hand("image-gradient/float-token-u", "1.0 is not an integer token either.", ["bad-input"],
         ig(IMG, 1.0, 0), error="invalid_argument", derivation="u = 1.0 (a real token)."),
    hand("image-gradient/u-beyond-int64", "u = 2^70 is not an int argument at all "
         "(spec/numerics.md: within int64): invalid_argument, not out_of_range.",
         ["bad-input", "int32"], ig(IMG, 1180591620717411303424, 0), error="invalid_argument",
         derivation="2^70 > INT64_MAX."),
    hand("image-gradient/nan-scale", "NaN scale.", ["bad-input"], ig(IMG, 1, 0, NAN),
         error="invalid_argument", derivation="scale must be finite."),
    hand("image-gradient/unknown-edge", "edge must be clamp or wrap.", ["bad-input"],
         ig(IMG, 1, 0, edge="mirror"), error="invalid_argument", derivation="Unknown enum value."),
    hand("image-gradient/invalid-before-range", "A bad image wins over an out-of-range u.",
         ["bad-input", "int32"],
         ig({"width": 1, "height": 1, "channels": 1, "maxval": 0, "pixels": [0]}, 2147483648, 0),
         error="invalid_argument", derivation="maxval 0 is invalid; invalid_argument first."),
    hand("image-gradient/missing-edge", "A missing argument.", ["bad-input"],
         {"image": IMG, "u": 0, "v": 0, "scale": 1.0}, error="invalid_argument",
         derivation="edge is missing."),
    hand("image-gradient/clamp-second-last-column", "A 4 x 1 ramp at u = 1: u + 1 = 2 is "
         "the second-last column, read as is (not clamped).", ["clamp"],
         ig({"width": 4, "height": 1, "channels": 1, "maxval": 255, "pixels": [0, 10, 20, 70]},
            1, 0),
         expect={"b": 0.0392156862745098, "bu": 0.0392156862745098, "bv": 0.0},
         derivation="G = 255. g(2) - g(0) = 20 - 0 = 20; rows clamp to 0: g(1, 1) - g(1, -1) = "
         "10 - 10 = 0. b = (10/255)*1 = fl(2/51); bu = (20/510)*1 = fl(2/51); bv = (0/510)*1 = 0."),
    hand("image-gradient/int32-min-wrap", "u = INT32_MIN is accepted; u - 1 is computed in "
         "wider integers.", ["wrap", "int32", "negative"],
         ig({"width": 4, "height": 1, "channels": 1, "maxval": 255, "pixels": [0, 10, 20, 70]},
            -2147483648, 0, edge="wrap"),
         expect={"b": 0.0, "bu": -0.11764705882352941, "bv": 0.0},
         derivation="floor_mod(-2^31, 4) = 0: g = 0, b = 0; u + 1 -> 1: 10; u - 1 = -2^31 - 1 "
         "-> 3: 70; bu = (-60/510)*1 = fl(-2/17); one row: bv = (0/510)*1 = 0."),
    hand("image-gradient/no-rows", "A 3 x 0 image has no height to sample either.",
         ["degenerate"],
         ig({"width": 3, "height": 0, "channels": 1, "maxval": 255, "pixels": []}, 0, 0),
         error="degenerate", derivation="height = 0."),
]


# =======================================================================================
# notes: flag -> why cases with it exist, per file
# =======================================================================================

COMMON = {
    "bad-input": "Malformed, missing, non-finite or unknown arguments: invalid_argument "
                 "(spec/bump.md#errors).",
    "degenerate": "Zero-length vectors or no tangent plane: degenerate.",
    "overflow": "A finite input whose pinned intermediate overflows binary64: out_of_range.",
    "underflow": "A square that underflows to zero makes a non-zero vector degenerate: the "
                 "rule is on the computed length, not on the components.",
    "zero-sign": "The sign of a zero is part of the result (spec/numerics.md): this case "
                 "pins one that a reordered formula would flip.",
    "rounding": "A result that is rounded: the operation order of the spec decides its bits.",
    "plane": "The lecture's plane frame (slide 'Bump Map - Plane').",
    "negative": "Negative coordinates.",
    "int32": "The int32 range of the lecture's (int) cast, or of an image index.",
}

NOTES = {
    "blinn_normal": {
        **COMMON,
        "lecture-form": "The lecture's N' = N + D (slide 'Tweaking the Normal Vector').",
        "unit-form": "Blinn 1978: the displacement is along N/|N|, so N' = N + D/|N|.",
        "lecture-vs-unit": "A frame with |N| != 1, where the lecture form and the unit form "
                           "point different ways; only the unit form is the normal of the "
                           "displaced surface.",
        "left-handed": "A frame whose Pu x Pv points away from the outward side: Blinn's "
                       "formula measures B along Pu x Pv, so pass (dv, du) and swap (bu, bv), "
                       "or use bump.apply.",
    },
    "exact_normal": {
        **COMMON,
        "dropped-terms": "A surface with Nu, Nv != 0 and b != 0: the terms Blinn drops "
                         "(B Nu, B Nv) change N'.",
    },
    "frame": {
        **COMMON,
        "lecture-frame": "The lecture's own code (slides 'Bump Map - Plane', 'Bump Map Code - "
                         "Big Sphere'): lecture_du and lecture_dv are its literal Du, Dv.",
        "pole": "A pole of the big sphere: x = z = 0, atan(x/z) is 0/0 in the lecture; the "
                "spec takes theta = 0 and the lecture's tangents are null.",
        "rim": "The sphere's silhouette or a disc's edge: z = +0, or one ulp outside.",
        "miss": "The pixel misses the surface: hit false, every other field null.",
        "params": "Non-default surface parameters.",
        "apex": "The cone's apex, which has no tangent plane: the spec takes the axis.",
        "size-range": "A size parameter at an end of [2^-60, 2^60] (|height| <= 2^60), or one "
                      "ulp beyond it.",
    },
    "pattern": {
        **COMMON,
        "cell-centre": "The centre of a pattern cell (or the pattern's centre).",
        "rim": "Exactly on a cap's rim: the test is strict (r2 > 100), so the rim is flat.",
        "near-rim": "Just inside a cap's rim (100 < q <= 101): still raised.",
        "period-boundary": "On a cell or period border: which side the border belongs to.",
        "c-remainder": "C's % keeps the dividend's sign; Python's % does not.",
        "trunc": "C's (int) truncates toward zero; floor does not.",
        "tie": "|s| = |t|: the tie goes to u.",
        "crease": "Exactly on a crease of the height (the gradient jumps): the spec pins the side.",
        **{p: f"The {p} pattern." for p in ("dimples", "spheres", "horizontal_wave",
                                            "vertical_wave", "ripple", "ripples", "mesh",
                                            "waffle", "squares", "dots_and_dimples")},
    },
    "apply": {
        **COMMON,
        "left-handed": "The lecture's sphere frame is left-handed (du x dv points inward): "
                       "apply orients by n, so bumps still rise along n.",
        "metric": "du, dv not orthonormal: the gradient needs the frame's metric, not "
                  "bu*du + bv*dv.",
        "form": "The optional form argument: spec (the default) or lecture.",
        "lecture": "Form lecture: the slides' own N' = N + Bu Du - Bv Dv on the vectors as given "
                   "(the code's outward N and its Du, Dv), not normalised.",
    },
    "image_gradient": {
        **COMMON,
        "v-up": "v counts rows up from the bottom (row 0 is at the top of the image), so bv "
                "is positive where the image gets lighter upward.",
        "clamp": "Edge rule clamp: the border pixels repeat outward.",
        "wrap": "Edge rule wrap: the image tiles the plane.",
        "outside-image": "(u, v) outside the image: the edge rule extends it.",
        "scale": "The scale factor, including its sign and zero.",
        "rgb": "An RGB image: its gray value is the channel sum.",
    },
}
