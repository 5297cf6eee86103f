"""Hand cases for spec/texture.md, as literal data.

Every expected value here is typed in, worked out by hand from the spec's pseudo-code;
the working is in each case's description or derivation. Floating-point results are
single correctly rounded operations whose rounding is stated (e.g. "10/255 rounds to
0.0392156862745098"), or exact. runner/tests/test_vectors_texture.py checks every one
against the independent oracle (cgspec.oracle.texture); none comes from an
implementation.

Non-finite arguments are written as the protocol's strings ("NaN", "Infinity").
"""

from __future__ import annotations

from typing import Any

from .common import hand

I32_MAX = 2147483647
I32_MIN = -2147483648


def H(id: str, description: str, args: dict[str, Any], expect: Any = None, *, error: str | None = None,
      flags: tuple[str, ...] = (), derivation: str | None = None, acceptable: list | None = None) -> dict[str, Any]:
    return hand(id, description, flags, args, expect=expect, error=error, derivation=derivation,
                acceptable=acceptable)


# =======================================================================================
# texture.stripes
# =======================================================================================

STRIPES_NOTES = {
    "cross-zero": "The slide's question: what happens when x crosses 0. In lecture mode (int)x truncates toward zero and C's % keeps the dividend's sign, so every x < 25 is red.",
    "periodic-seamless": "Periodic mode (floor, floor modulus) keeps 25-wide stripes across x = 0.",
    "stripe-edge": "x exactly on a stripe boundary (a multiple of 25) or a hair inside one.",
    "trunc-vs-floor": "The two modes convert differently: trunc toward zero (lecture) and floor (periodic) differ for negative non-integers, also at the int32 limit.",
    "int32-limit": "At or just beyond the int32 limits of the conversion: beyond is out_of_range.",
    "nan": "NaN is invalid_argument, checked before any conversion.",
    "infinity": "An infinite x is out_of_range: the int conversion's rule (spec/numerics.md).",
    "negative-zero": "-0.0 converts to the int 0 in both modes.",
    "bad-input": "A missing, mistyped or unknown argument: invalid_argument.",
    "precedence": "Several rules broken at once: invalid_argument comes before out_of_range.",
    "subnormal": "A tiny non-zero x: trunc gives 0, floor gives -1 for a negative one.",
}


def _st(x: Any, mode: str) -> dict[str, Any]:
    return {"x": x, "mode": mode}


STRIPES = [
    H("stripes/lecture-zero", "x = 0: (int)0 % 50 = 0 < 25, red.", _st(0.0, "lecture"), "red", flags=("stripe-edge",)),
    H("stripes/lecture-minus-zero", "x = -0.0: (int)-0.0 = 0, 0 % 50 = 0, red.", _st(-0.0, "lecture"), "red", flags=("negative-zero",)),
    H("stripes/lecture-24.999", "x = 24.999: trunc 24, 24 % 50 = 24 < 25, red.", _st(24.999, "lecture"), "red", flags=("stripe-edge",)),
    H("stripes/lecture-25", "x = 25: 25 % 50 = 25, not < 25: blue.", _st(25.0, "lecture"), "blue", flags=("stripe-edge",)),
    H("stripes/lecture-49.5", "x = 49.5: trunc 49, 49 % 50 = 49: blue.", _st(49.5, "lecture"), "blue"),
    H("stripes/lecture-50", "x = 50: 50 % 50 = 0: red again (period 50).", _st(50.0, "lecture"), "red", flags=("stripe-edge",)),
    H("stripes/lecture-75", "x = 75: 75 % 50 = 25: blue.", _st(75.0, "lecture"), "blue", flags=("stripe-edge",)),
    H("stripes/lecture-int-token", "x given as the JSON integer 30: read as 30.0, 30 % 50 = 30: blue.", _st(30, "lecture"), "blue"),
    H("stripes/lecture-minus-0.5", "x = -0.5: (int)-0.5 = 0 (toward zero), red: the origin's cell is (-1, 25), 26 wide.", _st(-0.5, "lecture"), "red", flags=("cross-zero", "trunc-vs-floor")),
    H("stripes/lecture-minus-1", "x = -1: -1 % 50 = -1 in C (sign of the dividend), -1 < 25: red.", _st(-1.0, "lecture"), "red", flags=("cross-zero",)),
    H("stripes/lecture-minus-25", "x = -25: -25 % 50 = -25 < 25: red (periodic would say blue).", _st(-25.0, "lecture"), "red", flags=("cross-zero",)),
    H("stripes/lecture-minus-26", "x = -26: -26 % 50 = -26 < 25: red.", _st(-26.0, "lecture"), "red", flags=("cross-zero",)),
    H("stripes/lecture-minus-49.9", "x = -49.9: trunc -49, -49 % 50 = -49 < 25: red.", _st(-49.9, "lecture"), "red", flags=("cross-zero",)),
    H("stripes/lecture-minus-50", "x = -50: -50 % 50 = 0: red.", _st(-50.0, "lecture"), "red", flags=("cross-zero",)),
    H("stripes/lecture-minus-75", "x = -75: -75 % 50 = -25 < 25: red; every negative x is red.", _st(-75.0, "lecture"), "red", flags=("cross-zero",)),
    H("stripes/lecture-minus-subnormal", "x = -5e-324: trunc 0: red.", _st(-5e-324, "lecture"), "red", flags=("subnormal",)),
    H("stripes/lecture-int32-max", "x = 2147483647: 2147483647 = 42949672*50 + 47, remainder 47: blue.", _st(2147483647.0, "lecture"), "blue", flags=("int32-limit",)),
    H("stripes/lecture-int32-max-plus-half", "x = 2147483647.5: trunc 2147483647 fits int32: remainder 47, blue.", _st(2147483647.5, "lecture"), "blue", flags=("int32-limit",)),
    H("stripes/lecture-2-pow-31", "x = 2147483648: outside int32.", _st(2147483648.0, "lecture"), error="out_of_range", flags=("int32-limit",)),
    H("stripes/lecture-int32-min", "x = -2147483648: C remainder -(2147483648 mod 50) = -48 < 25: red.", _st(-2147483648.0, "lecture"), "red", flags=("int32-limit",)),
    H("stripes/lecture-int32-min-minus-half", "x = -2147483648.5: trunc -2147483648 still fits int32 (floor would not): red.", _st(-2147483648.5, "lecture"), "red", flags=("int32-limit", "trunc-vs-floor")),
    H("stripes/lecture-below-int32-min", "x = -2147483649: outside int32.", _st(-2147483649.0, "lecture"), error="out_of_range", flags=("int32-limit",)),
    H("stripes/lecture-1e300", "x = 1e300: outside int32.", _st(1e300, "lecture"), error="out_of_range", flags=("int32-limit",)),
    H("stripes/lecture-nan", "x = NaN.", _st("NaN", "lecture"), error="invalid_argument", flags=("nan",)),
    H("stripes/lecture-infinity", "x = Infinity: the cast's out_of_range.", _st("Infinity", "lecture"), error="out_of_range", flags=("infinity",)),
    H("stripes/lecture-minus-infinity", "x = -Infinity: out_of_range.", _st("-Infinity", "lecture"), error="out_of_range", flags=("infinity",)),
    H("stripes/periodic-zero", "x = 0: floor 0, 0 mod 50 = 0: red.", _st(0.0, "periodic"), "red", flags=("stripe-edge",)),
    H("stripes/periodic-minus-zero", "x = -0.0: floor(-0.0) is the int 0: red.", _st(-0.0, "periodic"), "red", flags=("negative-zero",)),
    H("stripes/periodic-minus-0.5", "x = -0.5: floor -1, floor_mod(-1, 50) = 49: blue; the stripe [-25, 0) is blue.", _st(-0.5, "periodic"), "blue", flags=("periodic-seamless", "trunc-vs-floor")),
    H("stripes/periodic-minus-1", "x = -1: floor_mod(-1, 50) = 49: blue.", _st(-1.0, "periodic"), "blue", flags=("periodic-seamless",)),
    H("stripes/periodic-minus-25", "x = -25: floor_mod(-25, 50) = 25: blue.", _st(-25.0, "periodic"), "blue", flags=("periodic-seamless", "stripe-edge")),
    H("stripes/periodic-minus-25.5", "x = -25.5: floor -26, floor_mod 24: red.", _st(-25.5, "periodic"), "red", flags=("periodic-seamless",)),
    H("stripes/periodic-minus-50", "x = -50: floor_mod 0: red.", _st(-50.0, "periodic"), "red", flags=("periodic-seamless", "stripe-edge")),
    H("stripes/periodic-24.999", "x = 24.999: floor 24: red.", _st(24.999, "periodic"), "red", flags=("stripe-edge",)),
    H("stripes/periodic-25", "x = 25: 25: blue.", _st(25.0, "periodic"), "blue", flags=("stripe-edge",)),
    H("stripes/periodic-minus-subnormal", "x = -5e-324: floor -1, floor_mod 49: blue (lecture: red).", _st(-5e-324, "periodic"), "blue", flags=("subnormal", "trunc-vs-floor")),
    H("stripes/periodic-int32-max-plus-half", "x = 2147483647.5: floor 2147483647, mod 50 = 47: blue.", _st(2147483647.5, "periodic"), "blue", flags=("int32-limit",)),
    H("stripes/periodic-int32-min", "x = -2147483648: -2147483648 = -42949673*50 + 2, floor_mod 2: red.", _st(-2147483648.0, "periodic"), "red", flags=("int32-limit",)),
    H("stripes/periodic-int32-min-minus-half", "x = -2147483648.5: floor -2147483649 is outside int32 (lecture's trunc is not).", _st(-2147483648.5, "periodic"), error="out_of_range", flags=("int32-limit", "trunc-vs-floor")),
    H("stripes/periodic-nan", "x = NaN.", _st("NaN", "periodic"), error="invalid_argument", flags=("nan",)),
    H("stripes/periodic-infinity", "x = Infinity.", _st("Infinity", "periodic"), error="out_of_range", flags=("infinity",)),
    H("stripes/bad-mode", "mode 'Lecture' (capitalised) is not an enum value.", _st(1.0, "Lecture"), error="invalid_argument", flags=("bad-input",)),
    H("stripes/missing-mode", "mode missing.", {"x": 1.0}, error="invalid_argument", flags=("bad-input",)),
    H("stripes/missing-x", "x missing.", {"mode": "lecture"}, error="invalid_argument", flags=("bad-input",)),
    H("stripes/x-string", "x as the string '12'.", _st("12", "lecture"), error="invalid_argument", flags=("bad-input",)),
    H("stripes/x-bool", "x as true.", _st(True, "lecture"), error="invalid_argument", flags=("bad-input",)),
    H("stripes/x-null", "x as null.", _st(None, "lecture"), error="invalid_argument", flags=("bad-input",)),
    H("stripes/x-array", "x as [1].", _st([1.0], "lecture"), error="invalid_argument", flags=("bad-input",)),
    H("stripes/infinity-and-bad-mode", "x = Infinity (out_of_range) with an unknown mode (invalid_argument): invalid wins.", _st("Infinity", "both"), error="invalid_argument", flags=("precedence",)),
]


# =======================================================================================
# texture.checks
# =======================================================================================

CHECKS_NOTES = {
    "cross-zero": "The slide's question: lecture mode across x = 0 or y = 0 gives stripes (one coordinate negative) or solid cyan (both), not checks.",
    "periodic-seamless": "Periodic mode keeps true checks across the axes.",
    "erratum-235": "The OCR's '>= 235' is '>= 25' (erratum 1): with 235 this cell would be magenta.",
    "cell-edge": "On or a hair inside a cell boundary.",
    "int32-limit": "At or beyond the int32 limits of the conversion.",
    "nan": "NaN is invalid_argument.",
    "infinity": "An infinite coordinate is out_of_range.",
    "bad-input": "A missing, mistyped or unknown argument.",
    "precedence": "NaN in y (invalid) beats Infinity in x (out_of_range): every invalid_argument check comes before any conversion.",
    "trunc-vs-floor": "Negative non-integers convert differently in the two modes.",
}


def _ch(x: Any, y: Any, mode: str) -> dict[str, Any]:
    return {"x": x, "y": y, "mode": mode}


CHECKS = [
    H("checks/lecture-origin", "(0, 0): rx = ry = 0, both < 25: cyan.", _ch(0.0, 0.0, "lecture"), "cyan", flags=("cell-edge",)),
    H("checks/lecture-10-10", "(10, 10): both < 25: cyan.", _ch(10.0, 10.0, "lecture"), "cyan"),
    H("checks/lecture-30-10", "(30, 10): rx 30 >= 25, ry 10 < 25: neither clause: magenta.", _ch(30.0, 10.0, "lecture"), "magenta"),
    H("checks/lecture-10-30", "(10, 30): magenta.", _ch(10.0, 30.0, "lecture"), "magenta"),
    H("checks/lecture-30-30", "(30, 30): both >= 25: cyan (the clause the OCR garbled to >= 235).", _ch(30.0, 30.0, "lecture"), "cyan", flags=("erratum-235",)),
    H("checks/erratum-235-squares", "(35, 5): rx = 35 >= 25, ry = 5 < 25: neither clause, magenta. Under the OCR's >= 235 the only cyan is rx < 25 and ry < 25 (isolated 25 x 25 squares), magenta here too; horizontal stripes (cyan where y % 50 < 25) would be cyan: so 235 does not make stripes (texture.md erratum 1).", _ch(35.0, 5.0, "lecture"), "magenta", flags=("erratum-235",)),
    H("checks/erratum-235-squares-transposed", "(5, 35): rx = 5 < 25, ry = 35 >= 25: magenta, under 25 and under 235 alike; vertical stripes (cyan where x % 50 < 25) would be cyan.", _ch(5.0, 35.0, "lecture"), "magenta", flags=("erratum-235",)),
    H("checks/lecture-49-49", "(49.9, 49.9): trunc 49, 49: both >= 25: cyan.", _ch(49.9, 49.9, "lecture"), "cyan", flags=("erratum-235",)),
    H("checks/lecture-24.9-24.9", "(24.9, 24.9): 24, 24: cyan.", _ch(24.9, 24.9, "lecture"), "cyan", flags=("cell-edge",)),
    H("checks/lecture-25-24.9", "(25, 24.9): 25 >= 25, 24 < 25: magenta.", _ch(25.0, 24.9, "lecture"), "magenta", flags=("cell-edge",)),
    H("checks/lecture-25-25", "(25, 25): cyan.", _ch(25.0, 25.0, "lecture"), "cyan", flags=("cell-edge", "erratum-235")),
    H("checks/lecture-minus-half", "(-0.5, -0.5): trunc 0, 0: cyan (same cell as the origin).", _ch(-0.5, -0.5, "lecture"), "cyan", flags=("cross-zero", "trunc-vs-floor")),
    H("checks/lecture-x-neg-y-30", "(-10, 30): rx = -10 < 25 always for x <= -1; ry 30: magenta (horizontal stripes left of x = -1).", _ch(-10.0, 30.0, "lecture"), "magenta", flags=("cross-zero",)),
    H("checks/lecture-x-neg-y-10", "(-10, 10): rx -10, ry 10: cyan.", _ch(-10.0, 10.0, "lecture"), "cyan", flags=("cross-zero",)),
    H("checks/lecture-x-minus-30-y-60", "(-30, 60): rx -30 < 25, ry 10: cyan.", _ch(-30.0, 60.0, "lecture"), "cyan", flags=("cross-zero",)),
    H("checks/lecture-x-minus-30-y-80", "(-30, 80): rx -30, ry 30: magenta.", _ch(-30.0, 80.0, "lecture"), "magenta", flags=("cross-zero",)),
    H("checks/lecture-x-30-y-neg", "(30, -10): rx 30 >= 25, ry -10 < 25: magenta (vertical stripes below y = -1).", _ch(30.0, -10.0, "lecture"), "magenta", flags=("cross-zero",)),
    H("checks/lecture-x-10-y-neg", "(10, -10): cyan.", _ch(10.0, -10.0, "lecture"), "cyan", flags=("cross-zero",)),
    H("checks/lecture-both-neg", "(-30, -30): rx, ry both -30 < 25: cyan; the quadrant x, y <= -1 is solid cyan.", _ch(-30.0, -30.0, "lecture"), "cyan", flags=("cross-zero",)),
    H("checks/lecture-both-minus-1", "(-1, -1): -1, -1: cyan.", _ch(-1.0, -1.0, "lecture"), "cyan", flags=("cross-zero",)),
    H("checks/lecture-minus-25-25", "(-25, 25): rx -25 < 25, ry 25: magenta (periodic: cyan).", _ch(-25.0, 25.0, "lecture"), "magenta", flags=("cross-zero",)),
    H("checks/lecture-minus-50", "(-50, -50): -50 % 50 = 0, 0: cyan.", _ch(-50.0, -50.0, "lecture"), "cyan", flags=("cross-zero", "cell-edge")),
    H("checks/lecture-minus-25-minus-25", "(-25, -25): -25, -25 both < 25: cyan (periodic: 25, 25, also cyan, but for the other clause).", _ch(-25.0, -25.0, "lecture"), "cyan", flags=("cross-zero",)),
    H("checks/lecture-int32-max-0", "(2147483647, 0): rx 47, ry 0: magenta.", _ch(2147483647.0, 0.0, "lecture"), "magenta", flags=("int32-limit",)),
    H("checks/lecture-int32-min-max", "(-2147483648, 2147483647): rx -48 < 25, ry 47: magenta.", _ch(-2147483648.0, 2147483647.0, "lecture"), "magenta", flags=("int32-limit",)),
    H("checks/lecture-x-2-pow-31", "x = 2147483648: out_of_range.", _ch(2147483648.0, 0.0, "lecture"), error="out_of_range", flags=("int32-limit",)),
    H("checks/lecture-y-below-int32", "y = -2147483649: out_of_range.", _ch(0.0, -2147483649.0, "lecture"), error="out_of_range", flags=("int32-limit",)),
    H("checks/lecture-y-nan", "y = NaN.", _ch(0.0, "NaN", "lecture"), error="invalid_argument", flags=("nan",)),
    H("checks/lecture-x-nan", "x = NaN.", _ch("NaN", 0.0, "lecture"), error="invalid_argument", flags=("nan",)),
    H("checks/lecture-x-infinity", "x = Infinity: out_of_range.", _ch("Infinity", 0.0, "lecture"), error="out_of_range", flags=("infinity",)),
    H("checks/lecture-y-minus-infinity", "y = -Infinity: out_of_range.", _ch(0.0, "-Infinity", "lecture"), error="out_of_range", flags=("infinity",)),
    H("checks/infinity-x-nan-y", "x = Infinity, y = NaN: invalid_argument (NaN is checked before either conversion).", _ch("Infinity", "NaN", "lecture"), error="invalid_argument", flags=("precedence",)),
    H("checks/periodic-origin", "(0, 0): cyan.", _ch(0.0, 0.0, "periodic"), "cyan"),
    H("checks/periodic-minus-half", "(-0.5, -0.5): floor -1, -1: 49, 49 both >= 25: cyan (the cell diagonally across the origin).", _ch(-0.5, -0.5, "periodic"), "cyan", flags=("periodic-seamless", "trunc-vs-floor")),
    H("checks/periodic-minus-half-half", "(-0.5, 0.5): 49, 0: magenta.", _ch(-0.5, 0.5, "periodic"), "magenta", flags=("periodic-seamless",)),
    H("checks/periodic-minus-25-25", "(-25, 25): floor_mod 25, 25: cyan.", _ch(-25.0, 25.0, "periodic"), "cyan", flags=("periodic-seamless",)),
    H("checks/periodic-minus-26-10", "(-26, 10): 24, 10: cyan.", _ch(-26.0, 10.0, "periodic"), "cyan", flags=("periodic-seamless",)),
    H("checks/periodic-minus-25-10", "(-25, 10): 25, 10: magenta.", _ch(-25.0, 10.0, "periodic"), "magenta", flags=("periodic-seamless",)),
    H("checks/periodic-minus-50", "(-50, -50): 0, 0: cyan.", _ch(-50.0, -50.0, "periodic"), "cyan", flags=("periodic-seamless",)),
    H("checks/periodic-30-30", "(30, 30): cyan.", _ch(30.0, 30.0, "periodic"), "cyan", flags=("erratum-235",)),
    H("checks/periodic-int32-limits", "(2147483647.5, -2147483648): floor 2147483647 -> 47, floor_mod(-2147483648, 50) = 2: magenta.", _ch(2147483647.5, -2147483648.0, "periodic"), "magenta", flags=("int32-limit",)),
    H("checks/periodic-x-below-int32", "x = -2147483648.5: floor outside int32.", _ch(-2147483648.5, 0.0, "periodic"), error="out_of_range", flags=("int32-limit", "trunc-vs-floor")),
    H("checks/periodic-y-nan", "y = NaN.", _ch(1.0, "NaN", "periodic"), error="invalid_argument", flags=("nan",)),
    H("checks/bad-mode", "mode 'checks'.", _ch(1.0, 1.0, "checks"), error="invalid_argument", flags=("bad-input",)),
    H("checks/missing-y", "y missing.", {"x": 1.0, "mode": "lecture"}, error="invalid_argument", flags=("bad-input",)),
    H("checks/y-string", "y as 'Nan' (not one of the three strings).", _ch(1.0, "Nan", "lecture"), error="invalid_argument", flags=("bad-input",)),
    H("checks/mode-number", "mode as 1.", _ch(1.0, 1.0, 1), error="invalid_argument", flags=("bad-input",)),
]


# =======================================================================================
# texture.tile
# =======================================================================================

TILE_NOTES = {
    "lecture-negative-index": "Lecture mode returns C's negative index for x <= -1 or y <= -1 (defined, not an error); texture.sample rejects it.",
    "periodic-wrap": "Periodic mode wraps negative coordinates into [0, width) and [0, height).",
    "tile-edge": "On a tile boundary (a multiple of width or height).",
    "int32-limit": "At the int32 limits of the coordinate or of the dimension.",
    "bad-dimension": "width or height not an integer in [1, 2147483647].",
    "nan": "NaN is invalid_argument.",
    "infinity": "An infinite coordinate is out_of_range.",
    "bad-input": "A missing, mistyped or unknown argument.",
    "precedence": "invalid_argument beats out_of_range.",
    "trunc-vs-floor": "Negative non-integers convert differently in the two modes.",
}


def _ti(x: Any, y: Any, w: Any, h: Any, mode: str) -> dict[str, Any]:
    return {"x": x, "y": y, "width": w, "height": h, "mode": mode}


TILE = [
    H("tile/lecture-origin", "(0, 0) on a 30 x 20 image: [0 % 30, 0 % 20] = [0, 0].", _ti(0.0, 0.0, 30, 20, "lecture"), [0, 0], flags=("tile-edge",)),
    H("tile/lecture-45.7-25.2", "(45.7, 25.2), 30 x 20: trunc 45, 25; 45 % 30 = 15, 25 % 20 = 5.", _ti(45.7, 25.2, 30, 20, "lecture"), [15, 5]),
    H("tile/lecture-last-texel", "(29.999, 19.999): trunc 29, 19: the last column and row.", _ti(29.999, 19.999, 30, 20, "lecture"), [29, 19], flags=("tile-edge",)),
    H("tile/lecture-30-20", "(30, 20): 30 % 30 = 0, 20 % 20 = 0: the next tile starts.", _ti(30.0, 20.0, 30, 20, "lecture"), [0, 0], flags=("tile-edge",)),
    H("tile/lecture-minus-7", "(-7, 0), 30 x 30: C's -7 % 30 = -7: a negative column index.", _ti(-7.0, 0.0, 30, 30, "lecture"), [-7, 0], flags=("lecture-negative-index",)),
    H("tile/lecture-minus-half", "(-0.5, -0.5): trunc 0, 0: [0, 0] (the first tile reaches back to -1).", _ti(-0.5, -0.5, 30, 20, "lecture"), [0, 0], flags=("trunc-vs-floor",)),
    H("tile/lecture-minus-width", "(-30, -20), 30 x 20: -30 % 30 = 0, -20 % 20 = 0.", _ti(-30.0, -20.0, 30, 20, "lecture"), [0, 0], flags=("tile-edge", "lecture-negative-index")),
    H("tile/lecture-minus-31-minus-45", "(-31, -45), 30 x 20: -31 % 30 = -1, -45 % 20 = -5.", _ti(-31.0, -45.0, 30, 20, "lecture"), [-1, -5], flags=("lecture-negative-index",)),
    H("tile/lecture-minus-1-minus-1", "(-1, -1), 30 x 20: [-1, -1].", _ti(-1.0, -1.0, 30, 20, "lecture"), [-1, -1], flags=("lecture-negative-index",)),
    H("tile/lecture-minus-25-minus-50", "(-25, -50), 30 x 20: C gives -25 % 30 = -25 and -50 % 20 = -10.", _ti(-25.0, -50.0, 30, 20, "lecture"), [-25, -10], flags=("lecture-negative-index",)),
    H("tile/periodic-minus-25-minus-50", "(-25, -50), 30 x 20: floor_mod(-25, 30) = 5, floor_mod(-50, 20) = 10.", _ti(-25.0, -50.0, 30, 20, "periodic"), [5, 10], flags=("periodic-wrap",)),
    H("tile/lecture-1x1", "(12345.6, -9.9) on a 1 x 1 image: 12345 % 1 = 0, -9 % 1 = 0 (C gives 0, not -0).", _ti(12345.6, -9.9, 1, 1, "lecture"), [0, 0]),
    H("tile/lecture-int32-extremes", "(2147483647, -2147483648), 2147483647 x 2147483647: 2147483647 % 2147483647 = 0; -2147483648 = -1*2147483647 - 1, so C gives -1.", _ti(2147483647.0, -2147483648.0, I32_MAX, I32_MAX, "lecture"), [0, -1], flags=("int32-limit", "lecture-negative-index")),
    H("tile/lecture-x-2-pow-31", "x = 2147483648: outside int32.", _ti(2147483648.0, 0.0, 30, 20, "lecture"), error="out_of_range", flags=("int32-limit",)),
    H("tile/lecture-y-infinity", "y = -Infinity.", _ti(0.0, "-Infinity", 30, 20, "lecture"), error="out_of_range", flags=("infinity",)),
    H("tile/lecture-x-nan", "x = NaN.", _ti("NaN", 0.0, 30, 20, "lecture"), error="invalid_argument", flags=("nan",)),
    H("tile/periodic-minus-7", "(-7, 0), 30 x 30: floor_mod(-7, 30) = 23.", _ti(-7.0, 0.0, 30, 30, "periodic"), [23, 0], flags=("periodic-wrap",)),
    H("tile/periodic-minus-half", "(-0.5, -0.5), 30 x 20: floor -1, -1: [29, 19].", _ti(-0.5, -0.5, 30, 20, "periodic"), [29, 19], flags=("periodic-wrap", "trunc-vs-floor")),
    H("tile/periodic-minus-width", "(-30, -20), 30 x 20: [0, 0].", _ti(-30.0, -20.0, 30, 20, "periodic"), [0, 0], flags=("periodic-wrap", "tile-edge")),
    H("tile/periodic-minus-31-minus-45", "(-31, -45), 30 x 20: floor_mod(-31, 30) = 29, floor_mod(-45, 20) = 15.", _ti(-31.0, -45.0, 30, 20, "periodic"), [29, 15], flags=("periodic-wrap",)),
    H("tile/periodic-45.7-25.2", "(45.7, 25.2), 30 x 20: floor 45, 25: [15, 5], as in lecture mode for x >= 0.", _ti(45.7, 25.2, 30, 20, "periodic"), [15, 5]),
    H("tile/periodic-minus-subnormal", "(-5e-324, 0), 7 x 7: floor -1: floor_mod 6.", _ti(-5e-324, 0.0, 7, 7, "periodic"), [6, 0], flags=("periodic-wrap", "trunc-vs-floor")),
    H("tile/periodic-int32-extremes", "(2147483647, -2147483648), 2147483647 x 2147483647: 0; floor_mod(-2147483648, 2147483647) = 2147483646.", _ti(2147483647.0, -2147483648.0, I32_MAX, I32_MAX, "periodic"), [0, 2147483646], flags=("int32-limit", "periodic-wrap")),
    H("tile/periodic-x-below-int32", "x = -2147483648.5: floor -2147483649 outside int32.", _ti(-2147483648.5, 0.0, 10, 10, "periodic"), error="out_of_range", flags=("int32-limit", "trunc-vs-floor")),
    H("tile/periodic-y-nan", "y = NaN.", _ti(0.0, "NaN", 10, 10, "periodic"), error="invalid_argument", flags=("nan",)),
    H("tile/width-zero", "width 0 (C: division by zero).", _ti(1.0, 1.0, 0, 10, "lecture"), error="invalid_argument", flags=("bad-dimension",)),
    H("tile/width-negative", "width -3.", _ti(1.0, 1.0, -3, 10, "periodic"), error="invalid_argument", flags=("bad-dimension",)),
    H("tile/width-2-pow-31", "width 2147483648: beyond int32.", _ti(1.0, 1.0, 2147483648, 10, "lecture"), error="invalid_argument", flags=("bad-dimension", "int32-limit")),
    H("tile/width-float-token", "width 5.0: not a JSON integer token.", _ti(1.0, 1.0, 5.0, 10, "lecture"), error="invalid_argument", flags=("bad-dimension",)),
    H("tile/height-bool", "height true.", _ti(1.0, 1.0, 5, True, "lecture"), error="invalid_argument", flags=("bad-dimension",)),
    H("tile/height-string", "height '20'.", _ti(1.0, 1.0, 5, "20", "lecture"), error="invalid_argument", flags=("bad-dimension",)),
    H("tile/bad-mode", "mode 'wrap'.", _ti(1.0, 1.0, 5, 5, "wrap"), error="invalid_argument", flags=("bad-input",)),
    H("tile/missing-height", "height missing.", {"x": 1.0, "y": 1.0, "width": 5, "mode": "lecture"}, error="invalid_argument", flags=("bad-input",)),
    H("tile/infinity-and-zero-width", "x = Infinity (out_of_range) with width 0 (invalid): invalid_argument.", _ti("Infinity", 0.0, 0, 5, "lecture"), error="invalid_argument", flags=("precedence",)),
]


# =======================================================================================
# texture.stretch
# =======================================================================================

STRETCH_NOTES = {
    "corner": "A corner of the region: the right and bottom edges belong to the last texel (t = n is clamped).",
    "outside-clamped": "Outside the region: clamped to the edge texels.",
    "upright": "Row 0 is at ymax (the image is stretched upright on a y-up plane).",
    "orientation-tile": "orientation tile: row 0 along ymin and rows growing with y, as texture.tile lays them (the slide's formula scaled); the picture is upside down on a y-up plane.",
    "cell-edge": "Exactly on a texel boundary in exact arithmetic.",
    "knife-edge": "The pinned order (divide, then multiply) and exact arithmetic pick different texels; acceptable holds the exact one.",
    "negative-zero": "-0.0 gives the same texel as 0.0.",
    "int32-limit": "A dimension at the int32 limit.",
    "degenerate": "A zero-width or zero-height region has nothing to stretch over.",
    "overflow": "A pinned intermediate overflows binary64: out_of_range, not a clamp.",
    "bad-region": "A region with a non-finite, missing or inverted bound: invalid_argument.",
    "bad-dimension": "width or height not an integer in [1, 2147483647].",
    "bad-input": "A missing, mistyped or non-finite argument.",
}

R100x50 = {"xmin": 0.0, "ymin": 0.0, "xmax": 100.0, "ymax": 50.0}
R_CENTRED = {"xmin": -2.0, "ymin": -1.0, "xmax": 2.0, "ymax": 1.0}
R_UNIT = {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0, "ymax": 1.0}


def _sr(x: Any, y: Any, region: Any, w: Any = 10, h: Any = 5) -> dict[str, Any]:
    return {"x": x, "y": y, "region": region, "width": w, "height": h}


def _st(x: Any, y: Any, region: Any, w: Any = 10, h: Any = 5) -> dict[str, Any]:
    return dict(_sr(x, y, region, w, h), orientation="tile")


STRETCH = [
    H("stretch/tile-top-left", "orientation tile, (0, 50) in [0,100]x[0,50], 10 x 5: oy = 50 - 0 = 50, sy = 1, ty = 5 >= 5 -> row 4: [0, 4], the image's bottom row at the region's top (upright gives [0, 0], stretch/top-left).", _st(0.0, 50.0, R100x50), [0, 4], flags=("corner", "orientation-tile")),
    H("stretch/tile-bottom-left", "orientation tile, (0, 0): oy = 0 - 0 = 0, sy = 0: row 0, as tile(0, 0) is row 0: [0, 0] (upright: [0, 4]).", _st(0.0, 0.0, R100x50), [0, 0], flags=("corner", "orientation-tile")),
    H("stretch/tile-centre", "orientation tile, (50, 12.5): sx = 0.5 -> 5; oy = 12.5, sy = 0.25, ty = 1.25 -> 1: [5, 1] (upright: oy = 37.5, ty = 3.75 -> 3).", _st(50.0, 12.5, R100x50), [5, 1], flags=("orientation-tile",)),
    H("stretch/tile-matches-tile", "orientation tile agrees with texture.tile scaled: a 100 x 50 region over a 100 x 50 image, (30.5, 20.5): tx = 30.5/100*100 = 30.5 -> 30, ty = 20.5/50*50 = 20.5 -> 20: [30, 20], and tile(30.5, 20.5, 100, 50) is [30, 20] too.", _st(30.5, 20.5, R100x50, 100, 50), [30, 20], flags=("orientation-tile",)),
    H("stretch/orientation-upright-explicit", "orientation upright is the default: the same as stretch/top-left.", dict(_sr(0.0, 50.0, R100x50), orientation="upright"), [0, 0], flags=("corner", "upright")),
    H("stretch/orientation-unknown", "orientation is an enum: upright or tile.", dict(_sr(0.0, 50.0, R100x50), orientation="down"), error="invalid_argument", flags=("bad-input",)),
    H("stretch/top-left", "(0, 50) in [0,100]x[0,50], 10 x 5: sx = 0/100 = 0, sy = (50-50)/50 = 0: [0, 0], the image's top-left texel at the region's top-left.", _sr(0.0, 50.0, R100x50), [0, 0], flags=("corner", "upright")),
    H("stretch/bottom-right", "(100, 0): sx = 1, tx = 10 >= 10 -> 9; sy = 50/50 = 1, ty = 5 >= 5 -> 4: [9, 4].", _sr(100.0, 0.0, R100x50), [9, 4], flags=("corner",)),
    H("stretch/top-right", "(100, 50): [9, 0].", _sr(100.0, 50.0, R100x50), [9, 0], flags=("corner", "upright")),
    H("stretch/bottom-left", "(0, 0): sy = 1 -> row 4: [0, 4].", _sr(0.0, 0.0, R100x50), [0, 4], flags=("corner", "upright")),
    H("stretch/centre", "(50, 25): sx = 0.5, tx = 5.0 -> 5; sy = 0.5, ty = 2.5 -> 2: [5, 2].", _sr(50.0, 25.0, R100x50), [5, 2]),
    H("stretch/x-10-y-40", "(10, 40): sx = 10/100 rounds to 0.1 (0.1000000000000000055...), tx = 0.1*10 = 1.0000000000000000555 rounds to 1.0 -> 1; sy = 10/50 rounds to 0.2, ty = 0.2*5 rounds to 1.0 -> 1: [1, 1], the exact cell too.", _sr(10.0, 40.0, R100x50), [1, 1], flags=("cell-edge",)),
    H("stretch/near-top", "(50, 49.99999999999999): oy = 50 - 49.99999999999999 = 7.105427357601002e-15 (exact), sy tiny, ty < 1: row 0: [5, 0].", _sr(50.0, 49.99999999999999, R100x50), [5, 0], flags=("upright",)),
    H("stretch/left-outside", "(-5, 25): sx = -0.05, tx = -0.5 < 0 -> 0: [0, 2].", _sr(-5.0, 25.0, R100x50), [0, 2], flags=("outside-clamped",)),
    H("stretch/far-top-left", "(-1e6, 1e6): tx = -1e5 -> 0; oy = 50 - 1e6 < 0 -> row 0: [0, 0].", _sr(-1e6, 1e6, R100x50), [0, 0], flags=("outside-clamped",)),
    H("stretch/far-bottom-right", "(1e6, -1e6): tx = 1e5 >= 10 -> 9, ty > 5 -> 4: [9, 4].", _sr(1e6, -1e6, R100x50), [9, 4], flags=("outside-clamped",)),
    H("stretch/minus-zero", "(-0.0, 50): ox = -0.0 - 0.0 = -0.0, sx = -0.0, tx = -0.0: not < 0, floor(-0.0) is the int 0: [0, 0].", _sr(-0.0, 50.0, R100x50), [0, 0], flags=("negative-zero",)),
    H("stretch/one-texel", "Any point on a 1 x 1 image: [0, 0].", _sr(73.0, 12.0, R100x50, 1, 1), [0, 0]),
    H("stretch/centred-region-a", "(-1.5, 0.5) in [-2,2]x[-1,1], 4 x 2: ox = 0.5, sx = 0.125, tx = 0.5 -> 0; oy = 1 - 0.5 = 0.5, sy = 0.25, ty = 0.5 -> 0: [0, 0].", _sr(-1.5, 0.5, R_CENTRED, 4, 2), [0, 0]),
    H("stretch/centred-region-b", "(1, -0.5) in [-2,2]x[-1,1], 4 x 2: ox = 3, sx = 0.75, tx = 3 -> 3; oy = 1.5, sy = 0.75, ty = 1.5 -> 1: [3, 1].", _sr(1.0, -0.5, R_CENTRED, 4, 2), [3, 1]),
    H("stretch/centred-region-origin", "(0, 0) in [-2,2]x[-1,1], 4 x 2: sx = 0.5, tx = 2 -> 2; sy = 0.5, ty = 1 -> 1: [2, 1].", _sr(0.0, 0.0, R_CENTRED, 4, 2), [2, 1], flags=("cell-edge",)),
    H("stretch/minus-25-minus-50", "(-25, -50) in [-50,50]^2, 4 x 4: ox = 25, sx = 0.25, tx = 1 -> 1; oy = 50 - (-50) = 100, sy = 1, ty = 4 >= 4 -> 3: [1, 3].", _sr(-25.0, -50.0, {"xmin": -50.0, "ymin": -50.0, "xmax": 50.0, "ymax": 50.0}, 4, 4), [1, 3], flags=("cell-edge", "corner")),
    H("stretch/minus-1-zero", "(-1, 0) in [-50,50]^2, 4 x 4: ox = 49, sx = 49/100 rounds to 0.49, tx = 1.96 -> 1; oy = 50, sy = 0.5, ty = 2 -> 2: [1, 2].", _sr(-1.0, 0.0, {"xmin": -50.0, "ymin": -50.0, "xmax": 50.0, "ymax": 50.0}, 4, 4), [1, 2]),
    H("stretch/int32-width-middle", "(0.5, 0.5) in the unit square, 2147483647 x 1: tx = 0.5*2147483647 = 1073741823.5 (exact) -> 1073741823; ty = 0.5 -> 0.", _sr(0.5, 0.5, R_UNIT, I32_MAX, 1), [1073741823, 0], flags=("int32-limit",)),
    H("stretch/int32-width-right-edge", "(1, 0.5), 2147483647 x 1: tx = 2147483647 >= n -> 2147483646.", _sr(1.0, 0.5, R_UNIT, I32_MAX, 1), [2147483646, 0], flags=("int32-limit", "corner")),
    H("stretch/knife-edge-third", "(0.09999999999999999, 0.5) in [0,0.3]x[0,1], 3 x 1. The exact x/0.3 (both as doubles) is below 1/3, so the exact texel is 0. The pipeline: sx = x/0.3 rounds to 0.3333333333333333 (0.33333333333333331483, the double below 1/3), tx = 3*sx = 0.99999999999999994449 = 1 - 2^-54 exactly, a tie between 1 - 2^-53 and 1.0, rounds to even 1.0 -> texel 1.",
      _sr(0.09999999999999999, 0.5, {"xmin": 0.0, "ymin": 0.0, "xmax": 0.3, "ymax": 1.0}, 3, 1), [1, 0], flags=("knife-edge",), acceptable=[[0, 0]]),
    H("stretch/zero-width-region", "xmin = xmax = 3: rw = 0.", _sr(3.0, 0.5, {"xmin": 3.0, "ymin": 0.0, "xmax": 3.0, "ymax": 1.0}), error="degenerate", flags=("degenerate",)),
    H("stretch/zero-height-region", "ymin = ymax = 0: rh = 0.", _sr(0.5, 0.0, {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0, "ymax": 0.0}), error="degenerate", flags=("degenerate",)),
    H("stretch/inverted-region", "xmin > xmax.", _sr(0.5, 0.5, {"xmin": 1.0, "ymin": 0.0, "xmax": 0.0, "ymax": 1.0}), error="invalid_argument", flags=("bad-region",)),
    H("stretch/inverted-region-y", "ymin > ymax (x in order).", _sr(0.5, 0.5, {"xmin": 0.0, "ymin": 1.0, "xmax": 1.0, "ymax": 0.0}), error="invalid_argument", flags=("bad-region",)),
    H("stretch/region-nan", "ymax NaN.", _sr(0.5, 0.5, {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0, "ymax": "NaN"}), error="invalid_argument", flags=("bad-region",)),
    H("stretch/region-missing-ymax", "region without ymax.", _sr(0.5, 0.5, {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0}), error="invalid_argument", flags=("bad-region",)),
    H("stretch/region-infinite", "xmin -Infinity.", _sr(0.5, 0.5, {"xmin": "-Infinity", "ymin": 0.0, "xmax": 1.0, "ymax": 1.0}), error="invalid_argument", flags=("bad-region",)),
    H("stretch/x-nan", "x NaN.", _sr("NaN", 0.5, R_UNIT), error="invalid_argument", flags=("bad-input",)),
    H("stretch/y-infinity", "y Infinity: stretch needs finite coordinates (not a cast: invalid, not out_of_range).", _sr(0.5, "Infinity", R_UNIT), error="invalid_argument", flags=("bad-input",)),
    H("stretch/width-zero", "width 0.", _sr(0.5, 0.5, R_UNIT, 0, 5), error="invalid_argument", flags=("bad-dimension",)),
    H("stretch/height-2-pow-31", "height 2147483648.", _sr(0.5, 0.5, R_UNIT, 5, 2147483648), error="invalid_argument", flags=("bad-dimension", "int32-limit")),
    H("stretch/width-float-token", "width 2.0.", _sr(0.5, 0.5, R_UNIT, 2.0, 5), error="invalid_argument", flags=("bad-dimension",)),
    H("stretch/region-extent-overflow", "region [-1e308, 1e308]: rw = 2e308 overflows.", _sr(0.0, 0.5, {"xmin": -1e308, "ymin": 0.0, "xmax": 1e308, "ymax": 1.0}), error="out_of_range", flags=("overflow",)),
    H("stretch/offset-overflow", "region [-1e308, 0], x = 1e308: ox = 1e308 - (-1e308) overflows.", _sr(1e308, 0.5, {"xmin": -1e308, "ymin": 0.0, "xmax": 0.0, "ymax": 1.0}), error="out_of_range", flags=("overflow",)),
    H("stretch/ratio-overflow", "region [0, 1e-300], x = 1e10: sx = 1e10/1e-300 = 1e310 overflows.", _sr(1e10, 0.5, {"xmin": 0.0, "ymin": 0.0, "xmax": 1e-300, "ymax": 1.0}), error="out_of_range", flags=("overflow",)),
    H("stretch/scale-overflow", "region [0, 1e-300], x = 1e8: sx = 1e308 (finite), tx = 1e308*10 overflows.", _sr(1e8, 0.5, {"xmin": 0.0, "ymin": 0.0, "xmax": 1e-300, "ymax": 1.0}), error="out_of_range", flags=("overflow",)),
    H("stretch/missing-region", "region missing.", {"x": 0.5, "y": 0.5, "width": 5, "height": 5}, error="invalid_argument", flags=("bad-input",)),
]


# =======================================================================================
# texture.sample
# =======================================================================================

SAMPLE_NOTES = {
    "column-row": "myImage[h][v]: h is the column, v the row from the top; a transposed reading picks another texel (or goes out of range).",
    "scale": "full_factor * (sample / maxval), one division then one product.",
    "clip": "The clip to [0, 1]: above 1 becomes 1.0, at or below 0 becomes +0.0.",
    "negative-zero": "A negative full_factor on a zero sample gives -0.0 before the clip, +0.0 after.",
    "gray": "A 1-channel image: the one sample is r, g and b.",
    "maxval": "maxval other than 255: the spec divides by maxval (the lecture's /255 is the maxval-255 case).",
    "out-of-range": "An index outside the image: out_of_range (the access C would make is undefined).",
    "int64": "An index beyond int64 is not a valid int argument: invalid_argument.",
    "bad-image": "An image object breaking a structural rule: invalid_argument.",
    "bad-input": "A missing, mistyped or non-finite argument.",
    "precedence": "invalid_argument beats out_of_range.",
}

IMG3x2 = {"width": 3, "height": 2, "channels": 3, "maxval": 255,
          "pixels": [255, 0, 0, 0, 255, 0, 0, 0, 255,
                     10, 20, 30, 128, 64, 32, 255, 255, 255]}
GRAY2x1 = {"width": 2, "height": 1, "channels": 1, "maxval": 255, "pixels": [0, 51]}


def _sa(img: Any, h: Any, v: Any, f: Any = 1.0) -> dict[str, Any]:
    return {"image": img, "h": h, "v": v, "full_factor": f}


def _img(**kw: Any) -> dict[str, Any]:
    d = dict(IMG3x2)
    d.update(kw)
    return d


SAMPLE = [
    H("sample/red-top-left", "Texel (h=0, v=0) of the 3 x 2 image is (255, 0, 0): 255/255 = 1.0, 0/255 = 0.0, times 1: [1, 0, 0].", _sa(IMG3x2, 0, 0), [1.0, 0.0, 0.0], flags=("column-row",)),
    H("sample/blue-top-right", "(h=2, v=0): pixels[6..8] = (0, 0, 255): [0, 0, 1].", _sa(IMG3x2, 2, 0), [0.0, 0.0, 1.0], flags=("column-row",)),
    H("sample/green-column-1-row-0", "(h=1, v=0): column 1 of row 0 is pixels[3..5] = (0, 255, 0). Reading [h][v] as row h, column v would give row 1, column 0 = (10, 20, 30).", _sa(IMG3x2, 1, 0), [0.0, 1.0, 0.0], flags=("column-row",)),
    H("sample/column-0-row-1", "(h=0, v=1): pixels[(1*3+0)*3..] = (10, 20, 30): 10/255 rounds to 0.0392156862745098, 20/255 to 0.0784313725490196, 30/255 to 0.11764705882352941; times 1.0 exact.", _sa(IMG3x2, 0, 1), [0.0392156862745098, 0.0784313725490196, 0.11764705882352941], flags=("column-row", "scale")),
    H("sample/column-1-row-1", "(h=1, v=1): (128, 64, 32): 128/255 rounds to 0.5019607843137255, 64/255 to 0.25098039215686274, 32/255 to 0.12549019607843137.", _sa(IMG3x2, 1, 1), [0.5019607843137255, 0.25098039215686274, 0.12549019607843137], flags=("scale",)),
    H("sample/white-bottom-right", "(h=2, v=1): (255, 255, 255): [1, 1, 1].", _sa(IMG3x2, 2, 1), [1.0, 1.0, 1.0]),
    H("sample/transposed-out-of-range", "(h=1, v=2): v = 2 is not < height 2 (a transposed index for column 2, row 1).", _sa(IMG3x2, 1, 2), error="out_of_range", flags=("column-row", "out-of-range")),
    H("sample/factor-2-clips", "(1, 1) with full_factor 2: 2*(128/255) = 1.003921... > 1 -> 1.0; 2*0.25098039215686274 = 0.5019607843137255 and 2*0.12549019607843137 = 0.25098039215686274 (doubling is exact).", _sa(IMG3x2, 1, 1, 2.0), [1.0, 0.5019607843137255, 0.25098039215686274], flags=("clip", "scale")),
    H("sample/factor-half", "(0, 0) with 0.5: 0.5*1.0 = 0.5, 0.5*0.0 = 0.0: [0.5, 0, 0].", _sa(IMG3x2, 0, 0, 0.5), [0.5, 0.0, 0.0], flags=("scale",)),
    H("sample/factor-1.5-tie", "(h=0, v=0) of a 1 x 1 image (170, 85, 0) with 1.5: 170/255 rounds to 0.6666666666666666 (0.66666666666666662966), times 1.5 = 1 - 2^-54 exactly, a tie rounding to even 1.0 (not > 1, kept); 85/255 rounds to 0.3333333333333333, times 1.5 = 0.49999999999999997224, rounds to 0.5 (1/2 - 2^-55 is a tie between 0.5 - 2^-54 and 0.5; even is 0.5); 0.",
      _sa({"width": 1, "height": 1, "channels": 3, "maxval": 255, "pixels": [170, 85, 0]}, 0, 0, 1.5), [1.0, 0.5, 0.0], flags=("scale", "clip")),
    H("sample/factor-zero", "full_factor 0: 0*x = 0.0 for every channel.", _sa(IMG3x2, 2, 1, 0.0), [0.0, 0.0, 0.0], flags=("clip",)),
    H("sample/factor-negative", "full_factor -1 on (255, 0, 0): -1*1.0 = -1 <= 0 -> 0.0; -1*0.0 = -0.0 <= 0 -> +0.0: [0, 0, 0], no -0.0.", _sa(IMG3x2, 0, 0, -1.0), [0.0, 0.0, 0.0], flags=("negative-zero", "clip")),
    H("sample/factor-minus-zero", "full_factor -0.0 on white: -0.0*1.0 = -0.0 -> +0.0.", _sa(IMG3x2, 2, 1, -0.0), [0.0, 0.0, 0.0], flags=("negative-zero", "clip")),
    H("sample/gray", "1-channel 2 x 1 image [0, 51], (h=1, v=0): 51/255 = 1/5 rounds to 0.2: [0.2, 0.2, 0.2].", _sa(GRAY2x1, 1, 0), [0.2, 0.2, 0.2], flags=("gray",)),
    H("sample/gray-black", "1-channel (h=0): 0: [0, 0, 0].", _sa(GRAY2x1, 0, 0), [0.0, 0.0, 0.0], flags=("gray",)),
    H("sample/maxval-65535", "16-bit 1 x 1 RGB (65535, 32768, 0): 65535/65535 = 1.0, 32768/65535 rounds to 0.5000076295109483, 0.", _sa({"width": 1, "height": 1, "channels": 3, "maxval": 65535, "pixels": [65535, 32768, 0]}, 0, 0), [1.0, 0.5000076295109483, 0.0], flags=("maxval",)),
    H("sample/maxval-1", "maxval 1, gray [1], full_factor 0.75: 1/1 = 1, 0.75*1 = 0.75.", _sa({"width": 1, "height": 1, "channels": 1, "maxval": 1, "pixels": [1]}, 0, 0, 0.75), [0.75, 0.75, 0.75], flags=("maxval", "gray")),
    H("sample/maxval-1000", "maxval 1000, (500, 1000, 1): 0.5, 1.0, 1/1000 rounds to 0.001.", _sa({"width": 1, "height": 1, "channels": 3, "maxval": 1000, "pixels": [500, 1000, 1]}, 0, 0), [0.5, 1.0, 0.001], flags=("maxval",)),
    H("sample/h-minus-1", "h = -1 (what texture.tile's lecture mode returns for x = -1).", _sa(IMG3x2, -1, 0), error="out_of_range", flags=("out-of-range",)),
    H("sample/v-minus-1", "v = -1.", _sa(IMG3x2, 0, -1), error="out_of_range", flags=("out-of-range",)),
    H("sample/h-width", "h = 3 = width.", _sa(IMG3x2, 3, 0), error="out_of_range", flags=("out-of-range",)),
    H("sample/v-height", "v = 2 = height: one row past the bottom.", _sa(IMG3x2, 0, 2), error="out_of_range", flags=("out-of-range",)),
    H("sample/v-past-height", "v = 5, past the bottom by more than one row (a `v != height` test would let it through).", _sa(IMG3x2, 0, 5), error="out_of_range", flags=("out-of-range",)),
    H("sample/h-2-pow-31", "h = 2147483648: a valid int64, outside the image.", _sa(IMG3x2, 2147483648, 0), error="out_of_range", flags=("out-of-range",)),
    H("sample/h-int32-max", "h = 2147483647: outside the 3-wide image.", _sa(IMG3x2, 2147483647, 0), error="out_of_range", flags=("out-of-range",)),
    H("sample/v-int32-min", "v = -2147483648.", _sa(IMG3x2, 0, -2147483648), error="out_of_range", flags=("out-of-range",)),
    H("sample/h-int64-max", "h = 9223372036854775807: a valid int64, outside the image.", _sa(IMG3x2, 9223372036854775807, 0), error="out_of_range", flags=("out-of-range", "int64")),
    H("sample/h-beyond-int64", "h = 9223372036854775808: not an int64.", _sa(IMG3x2, 9223372036854775808, 0), error="invalid_argument", flags=("int64",)),
    H("sample/v-below-int64", "v = -9223372036854775809: not an int64.", _sa(IMG3x2, 0, -9223372036854775809), error="invalid_argument", flags=("int64",)),
    H("sample/empty-image", "A 0 x 0 image is valid; every index is out of range.", _sa({"width": 0, "height": 0, "channels": 3, "maxval": 255, "pixels": []}, 0, 0), error="out_of_range", flags=("out-of-range",)),
    H("sample/h-float-token", "h = 1.0: not an integer token.", _sa(IMG3x2, 1.0, 0), error="invalid_argument", flags=("bad-input",)),
    H("sample/v-string", "v = '0'.", _sa(IMG3x2, 0, "0"), error="invalid_argument", flags=("bad-input",)),
    H("sample/factor-nan", "full_factor NaN.", _sa(IMG3x2, 0, 0, "NaN"), error="invalid_argument", flags=("bad-input",)),
    H("sample/factor-infinity", "full_factor Infinity.", _sa(IMG3x2, 0, 0, "Infinity"), error="invalid_argument", flags=("bad-input",)),
    H("sample/missing-factor", "full_factor missing.", {"image": IMG3x2, "h": 0, "v": 0}, error="invalid_argument", flags=("bad-input",)),
    H("sample/sample-above-maxval", "A sample 256 in a maxval-255 image.", _sa(_img(pixels=[256] + IMG3x2["pixels"][1:]), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/negative-sample", "A sample -1.", _sa(_img(pixels=[-1] + IMG3x2["pixels"][1:]), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/float-sample", "A sample 1.5.", _sa(_img(pixels=[1.5] + IMG3x2["pixels"][1:]), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/short-pixels", "17 samples for a 3 x 2 x 3 image.", _sa(_img(pixels=IMG3x2["pixels"][:-1]), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/long-pixels", "19 samples for a 3 x 2 x 3 image: the count must be exact, not just enough.", _sa(_img(pixels=IMG3x2["pixels"] + [0]), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/negative-height", "width 0, height -1, no pixels: the count (0) matches, but a height must be in [0, 2^31 - 1].", _sa({"width": 0, "height": -1, "channels": 3, "maxval": 255, "pixels": []}, 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/image-10x10", "A 10 x 10 RGB image (300 samples), all 0 but texel (h=3, v=7) = (51, 102, 204): 51/255 = 0.2, 102/255 = 0.4, 204/255 = 0.8 (each 1/5, 2/5, 4/5 rounded once), times 1.", _sa({"width": 10, "height": 10, "channels": 3, "maxval": 255, "pixels": [0] * 219 + [51, 102, 204] + [0] * 78}, 3, 7), [0.2, 0.4, 0.8], flags=("column-row",),
      derivation="(v*width + h)*channels = (7*10 + 3)*3 = 219: pixels[219..221]."),
    H("sample/negative-width", "width -1, height 0, no pixels: the count (0) matches, but a width must be in [0, 2^31 - 1].", _sa({"width": -1, "height": 0, "channels": 3, "maxval": 255, "pixels": []}, 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/channels-2", "channels 2.", _sa(_img(channels=2, pixels=[0] * 12), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/maxval-zero", "maxval 0.", _sa(_img(maxval=0, pixels=[0] * 18), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/maxval-65536", "maxval 65536.", _sa(_img(maxval=65536), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/width-negative", "width -1.", _sa(_img(width=-1), 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/missing-maxval", "image without maxval.", _sa({k: v for k, v in IMG3x2.items() if k != "maxval"}, 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/image-not-object", "image as an array.", _sa([1, 2, 3], 0, 0), error="invalid_argument", flags=("bad-image",)),
    H("sample/bad-image-and-bad-index", "A bad image (maxval 0) and h = -1: invalid_argument first.", _sa(_img(maxval=0, pixels=[0] * 18), -1, 0), error="invalid_argument", flags=("precedence",)),
]


# =======================================================================================
# uv.plane_basis
# =======================================================================================

PLANE_BASIS_NOTES = {
    "axis": "Normal along an axis: every operation exact.",
    "off-plane-p1": "P1 - P0 has a component along N; it is projected onto the plane first.",
    "diagonal": "A diagonal direction: one rounding (1/sqrt(2)) worked out.",
    "negative-zero": "A -0.0 component is carried through sub, the projection and div; cross may produce or drop it.",
    "degenerate": "A zero normal, P1 = P0, or P1 - P0 parallel to N.",
    "near-parallel": "P1 - P0 within or just outside 1e-6 rad of N (squared sine 1e-12).",
    "overflow": "n.n, P1 - P0 or its square overflows: out_of_range.",
    "underflow": "n.n underflows to 0: a zero normal.",
    "bad-input": "A non-finite, missing or mistyped argument.",
    "precedence": "out_of_range checks come before the degenerate ones.",
    "min-normal": "A squared length exactly 2^-1022 (MIN_NORMAL) is accepted, a subnormal one is degenerate: the test is strict.",
}

S = 0.7071067811865475   # 1/sqrt(2): sqrt(2) rounds to 1.4142135623730951, 1/that to 0.7071067811865475


def _pb(n: Any, p0: Any, p1: Any) -> dict[str, Any]:
    return {"n": n, "p0": p0, "p1": p1}


PLANE_BASIS = [
    H("plane-basis/xy-plane-3-4-5", "n = (0,0,2), P0 = (1,1,0), P1 = (4,5,0).",
      _pb([0.0, 0.0, 2.0], [1.0, 1.0, 0.0], [4.0, 5.0, 0.0]),
      {"u": [0.6, 0.8, 0.0], "v": [-0.8, 0.6, 0.0], "n": [0.0, 0.0, 1.0]}, flags=("axis",),
      derivation="nn = 4, N = (0/2, 0/2, 2/2) = (0, 0, 1). d = (3, 4, 0), dd = 25. k = (3*0 + 4*0) + 0*1 = 0. w = (3 - 0*0, 4 - 0*0, 0 - 0*1) = (3, 4, 0), ww = 25, sqrt = 5, u = (3/5, 4/5, 0/5) = (0.6, 0.8, 0.0) (3/5 and 4/5 round to the doubles printed 0.6 and 0.8). v = N x u = (0*0 - 1*0.8, 1*0.6 - 0*0, 0*0.8 - 0*0.6) = (-0.8, 0.6, 0.0)."),
    H("plane-basis/off-plane-p1", "n = (0,0,1), P0 = 0, P1 = (3,4,12): not in the plane z = 0.",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [3.0, 4.0, 12.0]),
      {"u": [0.6, 0.8, 0.0], "v": [-0.8, 0.6, 0.0], "n": [0.0, 0.0, 1.0]}, flags=("off-plane-p1", "axis"),
      derivation="d = (3,4,12), dd = 169. k = (0 + 0) + 12*1 = 12. w = (3 - 12*0, 4 - 12*0, 12 - 12*1) = (3, 4, 0): the projection. ww = 25 > 1e-12*169, u = (0.6, 0.8, 0.0), v as in xy-plane-3-4-5."),
    H("plane-basis/normal-length-min-normal", "n = (2^-511, 0, 0): n.n = 2^-1022 exactly, MIN_NORMAL, which the strict test `nn < MIN_NORMAL` accepts.",
      _pb([1.4916681462400413e-154, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
      {"u": [0.0, 1.0, 0.0], "v": [0.0, 0.0, 1.0], "n": [1.0, 0.0, 0.0]}, flags=("min-normal", "axis"),
      derivation="nn = (2^-1022 + 0) + 0 = 2^-1022 (exact). d = (0,1,0), dd = 1. N = n / sqrt(2^-1022) = (2^-511/2^-511, 0, 0) = (1, 0, 0). "
      "k = (0*1 + 1*0) + 0*0 = 0; w = (0 - 0*1, 1 - 0*0, 0 - 0*0) = (0, 1, 0); k2 = 0, w unchanged; ww = 1. u = (0, 1, 0). "
      "v = N x u = (0*0 - 0*1, 0*0 - 1*0, 1*1 - 0*0) = (0 - 0, 0 - 0, 1 - 0) = (0, 0, 1)."),
    H("plane-basis/separation-min-normal", "P1 - P0 = (2^-511, 0, 0): |P1 - P0|^2 = 2^-1022 exactly, accepted (the test is strict); so is ww = 2^-1022.",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.4916681462400413e-154, 0.0, 0.0]),
      {"u": [1.0, 0.0, 0.0], "v": [0.0, 1.0, 0.0], "n": [0.0, 0.0, 1.0]}, flags=("min-normal", "axis"),
      derivation="nn = 1, N = (0,0,1). d = (2^-511, 0, 0), dd = 2^-1022. k = (2^-511*0 + 0*0) + 0*1 = 0; w = (2^-511 - 0*0, 0 - 0*0, 0 - 0*1) = (2^-511, 0, 0); "
      "k2 = 0; ww = 2^-1022: not <= 1e-12 * 2^-1022 and not < MIN_NORMAL. u = w / 2^-511 = (1, 0, 0). "
      "v = N x u = (0*0 - 1*0, 1*1 - 0*0, 0*0 - 0*1) = (0 - 0, 1 - 0, 0 - 0) = (0, 1, 0)."),
    H("plane-basis/separation-subnormal", "P1 - P0 = (2^-520, 0, 0): |P1 - P0|^2 = 2^-1040 exactly, subnormal: degenerate (a unit vector cannot be made from it).",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [2.913414348125081e-157, 0.0, 0.0]),
      error="degenerate", flags=("min-normal", "degenerate"),
      derivation="dd = (2^-520)^2 = 2^-1040 < 2^-1022 = MIN_NORMAL."),
    H("plane-basis/xz-plane", "n = (0,3,0), P0 = 0, P1 = (2,0,0): N = (0,1,0), u = (1,0,0), v = N x u.",
      _pb([0.0, 3.0, 0.0], [0.0, 0.0, 0.0], [2.0, 0.0, 0.0]),
      {"u": [1.0, 0.0, 0.0], "v": [0.0, 0.0, -1.0], "n": [0.0, 1.0, 0.0]}, flags=("axis",),
      derivation="nn = 9, sqrt 3, N = (0/3, 3/3, 0/3) = (0, 1, 0). d = (2,0,0), k = (2*0 + 0*1) + 0*0 = 0, w = (2, 0, 0), u = (1, 0, 0). v = (1*0 - 0*0, 0*1 - 0*0, 0*0 - 1*1) = (0.0, 0.0, -1.0)."),
    H("plane-basis/yz-plane", "n = (1,0,0), P0 = (5,5,5), P1 = (5,5,7): u = (0,0,1), v = N x u = (0,-1,0).",
      _pb([1.0, 0.0, 0.0], [5.0, 5.0, 5.0], [5.0, 5.0, 7.0]),
      {"u": [0.0, 0.0, 1.0], "v": [0.0, -1.0, 0.0], "n": [1.0, 0.0, 0.0]}, flags=("axis",),
      derivation="N = (1,0,0). d = (0,0,2), k = 0, w = (0 - 0*1, 0 - 0*0, 2 - 0*0) = (0,0,2), u = (0,0,1). v = (0*1 - 0*0, 0*0 - 1*1, 1*0 - 0*0) = (0.0, -1.0, 0.0)."),
    H("plane-basis/diagonal-u", "n = (0,0,1), P0 = 0, P1 = (1,1,0): u = (1,1,0)/sqrt(2).",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 1.0, 0.0]),
      {"u": [S, S, 0.0], "v": [-S, S, 0.0], "n": [0.0, 0.0, 1.0]}, flags=("diagonal",),
      derivation="w = (1,1,0), ww = 2, sqrt(2) rounds to 1.4142135623730951, 1/1.4142135623730951 rounds to 0.7071067811865475. v = (0*0 - 1*s, 1*s - 0*0, 0*s - 0*s) = (-s, s, 0.0)."),
    H("plane-basis/diagonal-normal", "n = (1,1,0), P0 = 0, P1 = (0,0,1): N = (s, s, 0), u = (0,0,1), v = N x u = (s, -s, 0).",
      _pb([1.0, 1.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
      {"u": [0.0, 0.0, 1.0], "v": [S, -S, 0.0], "n": [S, S, 0.0]}, flags=("diagonal",),
      derivation="nn = 2, N = (1/1.4142135623730951, same, 0) = (s, s, 0) with s = 0.7071067811865475. d = (0,0,1), k = (0*s + 0*s) + 1*0 = 0, w = (0 - 0*s, 0 - 0*s, 1 - 0*0) = (0, 0, 1), u = (0,0,1). v = (s*1 - 0*0, 0*0 - s*1, s*0 - s*0) = (s, -s, 0.0)."),
    H("plane-basis/negative-zero-z", "P1 = (3,4,-0.0): the -0.0 survives into u.",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [3.0, 4.0, -0.0]),
      {"u": [0.6, 0.8, -0.0], "v": [-0.8, 0.6, 0.0], "n": [0.0, 0.0, 1.0]}, flags=("negative-zero", "axis"),
      derivation="d.z = -0.0 - 0.0 = -0.0. k = (3*0 + 4*0) + (-0.0)*1 = 0 + (-0) = +0. w.z = -0.0 - 0*1 = -0 - 0 = -0.0; u.z = -0.0/5 = -0.0. v = (0*(-0.0) - 1*0.8, 1*0.6 - 0*(-0.0), 0*0.8 - 0*0.6) = (-0 - 0.8, 0.6 - (-0), 0 - 0) = (-0.8, 0.6, 0.0)."),
    H("plane-basis/negative-normal", "n = (0,0,-1): N = (0,0,-1), so v = N x u flips: (0.8, -0.6, 0).",
      _pb([0.0, 0.0, -1.0], [0.0, 0.0, 0.0], [3.0, 4.0, 0.0]),
      {"u": [0.6, 0.8, 0.0], "v": [0.8, -0.6, 0.0], "n": [0.0, 0.0, -1.0]}, flags=("axis",),
      derivation="N = (0/1, 0/1, -1/1) = (0, 0, -1). k = (3*0 + 4*0) + 0*(-1) = 0 + (-0) = 0. w = (3 - 0*0, 4 - 0*0, 0 - 0*(-1)) = (3, 4, 0 - (-0)) = (3, 4, 0). u = (0.6, 0.8, 0). v = (0*0 - (-1)*0.8, (-1)*0.6 - 0*0, 0*0.8 - 0*0.6) = (0 - (-0.8), -0.6 - 0, 0 - 0) = (0.8, -0.6, 0.0)."),
    H("plane-basis/near-parallel-ok", "n = (0,0,1), P1 - P0 = (1e-5, 0, 1): squared sine 1e-10 > 1e-12, so not degenerate: u = (1,0,0).",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1e-05, 0.0, 1.0]),
      {"u": [1.0, 0.0, 0.0], "v": [0.0, 1.0, 0.0], "n": [0.0, 0.0, 1.0]}, flags=("near-parallel",),
      derivation="k = (1e-5*0 + 0*0) + 1*1 = 1; w = (1e-5 - 1*0, 0 - 1*0, 1 - 1*1) = (1e-5, 0, 0). ww = 1e-5*1e-5, which rounds to 1.0000000000000002e-10; dd = (1e-10 + 0) + 1 rounds to 1.0000000001; 1e-12*dd ~ 1e-12 < ww. sqrt(1.0000000000000002e-10) rounds to 1e-05 (the same double as the input 1e-05: its square's rounding is undone), so u.x = 1e-5/1e-5 = 1.0; u = (1, 0, 0). v = (0*0 - 1*0, 1*1 - 0*0, 0*0 - 0*1) = (0.0, 1.0, 0.0)."),
    H("plane-basis/near-parallel-degenerate", "P1 - P0 = (1e-7, 0, 1): squared sine 1e-14 <= 1e-12: degenerate.",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1e-07, 0.0, 1.0]), error="degenerate", flags=("near-parallel", "degenerate"),
      derivation="w = (1e-7, 0, 0), ww ~ 1e-14; dd ~ 1 + 1e-14, 1e-12*dd ~ 1e-12 >= ww."),
    H("plane-basis/near-parallel-at-threshold", "P1 - P0 = (a, 0, 5) with a = 5.0000000000025e-06 chosen so that ww = 1e-12 * dd exactly: the test is <=, so degenerate.",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [5.0000000000025e-06, 0.0, 5.0]), error="degenerate", flags=("near-parallel", "degenerate"),
      derivation="N = (0,0,1); k = (a*0 + 0*0) + 5*1 = 5; w = (a - 5*0, 0 - 5*0, 5 - 5*1) = (a, 0, 0); k2 = 0, w unchanged. ww = fl(a*a) = 2.5000000000025e-11; dd = fl(fl(a*a) + 25) = 25.000000000025; fl(1e-12 * dd) = 2.5000000000025e-11 = ww, and ww <= that."),
    H("plane-basis/projection-subnormal", "P1 - P0 = (2^-512, 0, 2^-511): dd = 1.25 * 2^-1022 is normal and the angle to N is wide, but the projection has ww = 2^-1024, subnormal: degenerate.",
      _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [7.458340731200207e-155, 0.0, 1.4916681462400413e-154]), error="degenerate", flags=("min-normal", "degenerate"),
      derivation="dd = (2^-1024 + 0) + 2^-1022 = 1.25 * 2^-1022 >= MIN_NORMAL (every term exact); k = 2^-511, w = (2^-512, 0, 0) exactly; ww = 2^-1024 > 1e-12 * dd but < MIN_NORMAL."),
    H("plane-basis/parallel", "P1 - P0 = (0,0,5) along N = (0,0,1): w = (0,0,0).", _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 5.0]), error="degenerate", flags=("degenerate",)),
    H("plane-basis/parallel-diagonal", "n = (1,1,1), P1 - P0 = (2,2,2): parallel up to rounding; ww is a rounding residue far below 1e-12*dd.", _pb([1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [2.0, 2.0, 2.0]), error="degenerate", flags=("degenerate",)),
    H("plane-basis/antiparallel", "P1 - P0 = (0,0,-3) against N: degenerate too.", _pb([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, -2.0]), error="degenerate", flags=("degenerate",)),
    H("plane-basis/zero-normal", "n = (0,0,0).", _pb([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]), error="degenerate", flags=("degenerate",)),
    H("plane-basis/p1-equals-p0", "P1 = P0.", _pb([0.0, 0.0, 1.0], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0]), error="degenerate", flags=("degenerate",)),
    H("plane-basis/p1-minus-zero-p0", "P1 = (-0.0, 0, 0), P0 = (0, 0, 0): equal points (dd = 0) whatever the zero signs.", _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [-0.0, 0.0, 0.0]), error="degenerate", flags=("degenerate", "negative-zero")),
    H("plane-basis/normal-underflow", "n = (1e-170, 0, 0): n.n = 1e-340 underflows to 0: a zero normal.", _pb([1e-170, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]), error="degenerate", flags=("underflow", "degenerate")),
    H("plane-basis/normal-subnormal-square", "n = (1e-160, 0, 0): n.n = 1e-320 is subnormal (about 11 significant bits), below MIN_NORMAL: too short to normalise.", _pb([1e-160, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]), error="degenerate", flags=("underflow", "degenerate")),
    H("plane-basis/tiny-difference", "P1 - P0 = (0, 1e-160, 0): dd = 1e-320 < MIN_NORMAL: degenerate (as P1 = P0).", _pb([1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1e-160, 0.0]), error="degenerate", flags=("underflow", "degenerate")),
    H("plane-basis/small-normal-ok", "n = (1e-150, 0, 0): n.n = 1e-150*1e-150 rounds to a normal double, and sqrt of a rounded square of a double gives the double back, so N = (1e-150/1e-150, 0, 0) = (1, 0, 0).",
      _pb([1e-150, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
      {"u": [0.0, 1.0, 0.0], "v": [0.0, 0.0, 1.0], "n": [1.0, 0.0, 0.0]}, flags=("underflow", "axis"),
      derivation="nn = fl(1e-150^2) (about 1e-300, normal) + 0 + 0; sqrt(nn) = 1e-150 (sqrt(fl(x*x)) = |x| without underflow); N = (1.0, 0/1e-150, 0/1e-150) = (1, 0, 0). d = (0,1,0), k = (0*1 + 1*0) + 0*0 = 0, w = (0 - 0*1, 1 - 0*0, 0 - 0*0) = (0, 1, 0), u = (0, 1, 0). v = N x u = (0*0 - 0*1, 0*0 - 1*0, 1*1 - 0*0) = (0.0, 0.0, 1.0)."),
    H("plane-basis/normal-overflow", "n = (1e200, 0, 0): n.n overflows.", _pb([1e200, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]), error="out_of_range", flags=("overflow",)),
    H("plane-basis/difference-overflow", "P1 - P0 = 1e308 - (-1e308) overflows.", _pb([0.0, 0.0, 1.0], [-1e308, 0.0, 0.0], [1e308, 0.0, 0.0]), error="out_of_range", flags=("overflow",)),
    H("plane-basis/square-overflow", "P1 - P0 = (1e200, 0, 0): finite, its square overflows.", _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1e200, 0.0, 0.0]), error="out_of_range", flags=("overflow",)),
    H("plane-basis/zero-normal-and-overflow", "A zero normal and an overflowing P1 - P0: out_of_range is checked first.", _pb([0.0, 0.0, 0.0], [-1e308, 0.0, 0.0], [1e308, 0.0, 0.0]), error="out_of_range", flags=("precedence",)),
    H("plane-basis/n-nan", "n has a NaN.", _pb([0.0, "NaN", 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("plane-basis/p0-infinity", "P0 has an Infinity.", _pb([0.0, 0.0, 1.0], ["Infinity", 0.0, 0.0], [1.0, 0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("plane-basis/n-two-components", "n = [0, 1].", _pb([0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("plane-basis/p1-missing", "P1 missing.", {"n": [0.0, 0.0, 1.0], "p0": [0.0, 0.0, 0.0]}, error="invalid_argument", flags=("bad-input",)),
    H("plane-basis/p1-string-component", "P1 = [1, 'x', 0].", _pb([0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, "x", 0.0]), error="invalid_argument", flags=("bad-input",)),
]


# =======================================================================================
# uv.plane_coords
# =======================================================================================

PLANE_COORDS_NOTES = {
    "axis-basis": "u, v along the axes: the coordinates are differences, exact.",
    "off-plane": "P off the plane: the component along N is dropped (the projection's coordinates).",
    "rotated-basis": "A rotated orthonormal basis: the roundings are worked out.",
    "negative-zero": "Zero signs through sub and dot.",
    "not-orthonormal": "u, v zero, not unit or not perpendicular within 1e-9: degenerate.",
    "tolerance": "Just inside or just outside the orthonormality tolerance 1e-9.",
    "overflow": "P - P0 or a coordinate overflows: out_of_range; an overflowing u.u is a bad basis (degenerate).",
    "bad-input": "A non-finite, missing or mistyped argument.",
}

UX, UY = [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]


def _pc(p: Any, p0: Any, u: Any = UX, v: Any = UY) -> dict[str, Any]:
    return {"p": p, "p0": p0, "u": u, "v": v}


PLANE_COORDS = [
    H("plane-coords/axis", "P = (4,6,3), P0 = (1,2,3), u = x, v = y: d = (3,4,0), a = (3*1 + 4*0) + 0*0 = 3, b = (3*0 + 4*1) + 0*0 = 4.", _pc([4.0, 6.0, 3.0], [1.0, 2.0, 3.0]), [3.0, 4.0], flags=("axis-basis",)),
    H("plane-coords/off-plane", "P = (4,6,100): 97 units off the plane z = 3; the coordinates are those of its projection: [3, 4].", _pc([4.0, 6.0, 100.0], [1.0, 2.0, 3.0]), [3.0, 4.0], flags=("off-plane", "axis-basis")),
    H("plane-coords/u-too-long", "u = (1.000000002, 0, 0): u.u = 1.0000000039999999, |u.u - 1| = 4e-9 > 1e-9: not orthonormal.", _pc([1.0, 2.0, 3.0], [0.0, 0.0, 0.0], [1.000000002, 0.0, 0.0], UY), error="degenerate", flags=("not-orthonormal", "tolerance")),
    H("plane-coords/v-too-long", "v = (0, 1.000000002, 0): v.v = fl(1.000000002^2) = 1.0000000039999999, |v.v - 1| = 4e-9 > 1e-9: not orthonormal.", _pc([1.0, 2.0, 3.0], [0.0, 0.0, 0.0], UX, [0.0, 1.000000002, 0.0]), error="degenerate", flags=("not-orthonormal", "tolerance")),
    H("plane-coords/dot-at-tolerance", "u = (1,0,0), v = (1e-9, 1, 0): u.v = fl(1e-9) exactly, the tolerance itself, accepted (the test is <=); v.v = 1 + 1e-18 rounds to 1.", _pc([3.0, 4.0, 0.0], [0.0, 0.0, 0.0], UX, [1e-9, 1.0, 0.0]), [3.0, 4.000000003], flags=("tolerance",),
      derivation="d = (3, 4, 0). uu = 1, vv = (1e-18 + 1) + 0 = 1.0, uv = (1*1e-9 + 0*1) + 0*0 = 1e-9 = ORTHO_TOL: all three within. "
      "a = (3*1 + 4*0) + 0*0 = 3. b = (3*1e-9 + 4*1) + 0*0 = fl(3e-9 + 4) = 4.000000003 (+ 0 exact)."),
    H("plane-coords/origin", "P = P0: d = 0, [0, 0].", _pc([1.0, 2.0, 3.0], [1.0, 2.0, 3.0]), [0.0, 0.0], flags=("axis-basis",)),
    H("plane-coords/negative", "P = (-1,-2,3), P0 = (1,2,3): d = (-2,-4,0); a = (-2*1 + -4*0) + 0*0 = (-2 + -0) + 0 = -2; b = (-2*0 + -4*1) + 0*0 = (-0 + -4) + 0 = -4.", _pc([-1.0, -2.0, 3.0], [1.0, 2.0, 3.0]), [-2.0, -4.0], flags=("axis-basis",)),
    H("plane-coords/negative-zero", "P = (-0.0,-0.0,-0.0), P0 = 0: d = (-0,-0,-0) (-0 - +0 = -0); a = (-0*1 + -0*0) + -0*0 = -0.0; b likewise -0.0.", _pc([-0.0, -0.0, -0.0], [0.0, 0.0, 0.0]), [-0.0, -0.0], flags=("negative-zero",)),
    H("plane-coords/positive-zero", "P = P0 = (-0.0, 0, 0): d.x = -0 - (-0) = -0 + +0 = +0: a = b = +0.0.", _pc([-0.0, 0.0, 0.0], [-0.0, 0.0, 0.0]), [0.0, 0.0], flags=("negative-zero",)),
    H("plane-coords/swapped-basis", "u = y, v = x: the coordinates swap: P - P0 = (3, 4, 0) -> [4, 3].", _pc([4.0, 6.0, 3.0], [1.0, 2.0, 3.0], UY, UX), [4.0, 3.0], flags=("axis-basis",)),
    H("plane-coords/yz-basis", "u = (0,0,1), v = (0,-1,0) (plane-basis/yz-plane's basis), P - P0 = (9, 2, 5): a = (0 + 0) + 5 = 5, b = (9*0 + 2*(-1)) + 5*0 = -2.", _pc([14.0, 7.0, 10.0], [5.0, 5.0, 5.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]), [5.0, -2.0], flags=("axis-basis", "off-plane")),
    H("plane-coords/rotated-3-4-5", "u = (0.6,0.8,0), v = (-0.8,0.6,0), d = (5,10,0): a = 11, b = 2 after rounding.", _pc([5.0, 10.0, 0.0], [0.0, 0.0, 0.0], [0.6, 0.8, 0.0], [-0.8, 0.6, 0.0]), [11.0, 2.0], flags=("rotated-basis",),
      derivation="Basis check: 0.6*0.6 + 0.8*0.8 is within 1e-16 of 1, 0.6*(-0.8) + 0.8*0.6 = 0. a: 5*0.6 = 2.99999999999999988898 (0.6 is 0.59999999999999997780) rounds to 3.0; 10*0.8 = 8.000000000000000444 rounds to 8.0; 0*0 = 0; (3 + 8) + 0 = 11. b: 5*(-0.8) = -4.000000000000000222 rounds to -4.0; 10*0.6 = 5.9999999999999997780 rounds to 6.0; (-4 + 6) + 0 = 2."),
    H("plane-coords/diagonal-basis", "u = (s,s,0), v = (-s,s,0) with s = 0.7071067811865475, d = (1,1,0): a = s + s = 1.414213562373095, b = -s + s = 0.", _pc([1.0, 1.0, 0.0], [0.0, 0.0, 0.0], [S, S, 0.0], [-S, S, 0.0]), [1.414213562373095, 0.0], flags=("rotated-basis",),
      derivation="u.u = 2*(s*s): s*s = 0.49999999999999994449 rounds to 0.4999999999999999 (0.49999999999999994449 is representable), sum 0.9999999999999999: |uu - 1| = 1.1e-16 <= 1e-9. a = (1*s + 1*s) + 0*0 = 2s = 1.414213562373095 (exact doubling; one ulp below sqrt(2)'s double 1.4142135623730951). b = (1*(-s) + 1*s) + 0 = 0.0."),
    H("plane-coords/tolerance-inside", "u = (1.0000000004, 0, 0): u.u - 1 ~ 8.0e-10 <= 1e-9: accepted; a = 3*1.0000000004 rounds to 3.0000000012.", _pc([4.0, 6.0, 3.0], [1.0, 2.0, 3.0], [1.0000000004, 0.0, 0.0], UY), [3.0000000012, 4.0], flags=("tolerance",),
      derivation="1.0000000004^2 = 1.00000000080000000016 -> |uu - 1| = 8.0000000e-10 <= 1e-9. a = (3*1.0000000004 + 4*0) + 0*0: 3*1.0000000004 (the double 1.000000000399999999...) rounds to the double printed 3.0000000012."),
    H("plane-coords/tolerance-outside", "u = (1.0000000006, 0, 0): u.u - 1 ~ 1.2e-9 > 1e-9: degenerate.", _pc([4.0, 6.0, 3.0], [1.0, 2.0, 3.0], [1.0000000006, 0.0, 0.0], UY), error="degenerate", flags=("tolerance", "not-orthonormal")),
    H("plane-coords/skew-inside", "v = (1e-10, 1, 0): u.v = 1e-10 <= 1e-9, v.v = 1 + 1e-20 rounds to 1: accepted; b = (3*1e-10 + 4*1) + 0 rounds to 4.0000000003.", _pc([4.0, 6.0, 3.0], [1.0, 2.0, 3.0], UX, [1e-10, 1.0, 0.0]), [3.0, 4.0000000003], flags=("tolerance",),
      derivation="d = (3,4,0). b = (3*1e-10 + 4*1) + 0*0: 3*1e-10 rounds to 3e-10, + 4 rounds to the double printed 4.0000000003 (the ulp of 4 is 8.9e-16)."),
    H("plane-coords/skew-outside", "v = (1e-8, 1, 0): u.v = 1e-8 > 1e-9: degenerate.", _pc([4.0, 6.0, 3.0], [1.0, 2.0, 3.0], UX, [1e-08, 1.0, 0.0]), error="degenerate", flags=("tolerance", "not-orthonormal")),
    H("plane-coords/zero-u", "u = 0.", _pc([1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], UY), error="degenerate", flags=("not-orthonormal",)),
    H("plane-coords/long-u", "u = (2,0,0): not unit.", _pc([1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [2.0, 0.0, 0.0], UY), error="degenerate", flags=("not-orthonormal",)),
    H("plane-coords/u-equals-v", "u = v = x: u.v = 1.", _pc([1.0, 1.0, 1.0], [0.0, 0.0, 0.0], UX, UX), error="degenerate", flags=("not-orthonormal",)),
    H("plane-coords/u-overflow", "u = (1e200,0,0): u.u overflows to Infinity, which fails the tolerance test: degenerate, not out_of_range.", _pc([1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [1e200, 0.0, 0.0], UY), error="degenerate", flags=("overflow", "not-orthonormal")),
    H("plane-coords/difference-overflow", "P - P0 = 1e308 - (-1e308) overflows.", _pc([1e308, 0.0, 0.0], [-1e308, 0.0, 0.0]), error="out_of_range", flags=("overflow",)),
    H("plane-coords/coordinate-overflow", "d = (1.7e308, 1.7e308, 0), u = (s', s', 0) with s' = 0.7071067811865476, v = (-s', s', 0): a = 1.7e308*s' + 1.7e308*s' ~ 2.4e308 overflows.", _pc([1.7e308, 1.7e308, 0.0], [0.0, 0.0, 0.0], [0.7071067811865476, 0.7071067811865476, 0.0], [-0.7071067811865476, 0.7071067811865476, 0.0]), error="out_of_range", flags=("overflow",),
      derivation="s' = 0.7071067811865476, s'*s' rounds to 0.5000000000000001, u.u = 1.0000000000000002, within 1e-9; u.v = -0.5000000000000001 + 0.5000000000000001 = 0. d passes (finite). a = (1.7e308*s' + 1.7e308*s') + 0: each product ~1.2e308, their sum ~2.4e308 > max double: Infinity."),
    H("plane-coords/overflow-and-bad-basis", "P - P0 overflows and u = 0: out_of_range (d is checked before the basis).", _pc([1e308, 0.0, 0.0], [-1e308, 0.0, 0.0], [0.0, 0.0, 0.0], UY), error="out_of_range", flags=("overflow",)),
    H("plane-coords/p-nan", "P has a NaN.", _pc(["NaN", 0.0, 0.0], [0.0, 0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("plane-coords/v-infinity", "v has an Infinity.", _pc([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], UX, [0.0, "Infinity", 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("plane-coords/u-four-components", "u has four components.", _pc([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], UY), error="invalid_argument", flags=("bad-input",)),
    H("plane-coords/missing-v", "v missing.", {"p": [0.0, 0.0, 0.0], "p0": [0.0, 0.0, 0.0], "u": UX}, error="invalid_argument", flags=("bad-input",)),
    H("plane-coords/p0-bool", "p0 = [true, 0, 0].", _pc([0.0, 0.0, 0.0], [True, 0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
]


# =======================================================================================
# uv.triangle
# =======================================================================================

TRIANGLE_NOTES = {
    "vertex": "P at a vertex: the weights are exactly 1, 0, 0 in some order.",
    "edge": "P on an edge: a weight is exactly 0 (exact arithmetic) and the closed triangle counts it inside.",
    "interior": "P strictly inside.",
    "outside": "P outside: a negative weight; uv is extrapolated.",
    "off-plane": "P off the triangle's plane: the weights of its orthogonal projection.",
    "slanted": "A triangle not in a coordinate plane.",
    "knife-edge": "P within a rounding of an edge: the pipeline's inside test and the exact one differ; acceptable holds the exact outcome.",
    "texel-uv": "Texture coordinates in pixels, as the lecture's image-to-triangle slides use them.",
    "degenerate": "Collinear or coincident vertices: zero area.",
    "thin": "A thin but valid triangle (squared sine at A about 1e-10).",
    "overflow": "An intermediate overflows: out_of_range.",
    "bad-input": "A non-finite, missing or mistyped argument.",
    "negative-zero": "Zero signs in weights and uv.",
}

TA, TB, TC = [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]
A0, B4, C4 = [0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [0.0, 4.0, 0.0]
T4 = ("Triangle A=(0,0,0), B=(4,0,0), C=(0,4,0), texture (0,0), (1,0), (0,1): v0 = (4,0,0), v1 = (0,4,0), "
      "d00 = 16, d01 = 0, d11 = 16, m = 256, q = 0, denom = 256. For P = (x,y,z): d20 = 4x, d21 = 4y, "
      "beta = (16*4x - 0*4y)/256 = x/4, gamma = (16*4y - 0*4x)/256 = y/4, all exact for these x, y.")


def _tr(p: Any, a: Any = A0, b: Any = B4, c: Any = C4, ta: Any = TA, tb: Any = TB, tc: Any = TC) -> dict[str, Any]:
    return {"a": a, "b": b, "c": c, "p": p, "ta": ta, "tb": tb, "tc": tc}


def _res(alpha: float, beta: float, gamma: float, s: float, t: float, inside: bool) -> dict[str, Any]:
    return {"bary": [alpha, beta, gamma], "uv": [s, t], "inside": inside}


TRIANGLE = [
    H("triangle/vertex-a", "P = A: beta = (16*0 - 0*0)/256 = 0, gamma = 0, alpha = (1 - 0) - 0 = 1; uv = (1*0 + 0*1) + 0*0, (1*0 + 0*0) + 0*1 = (0, 0).", _tr([0.0, 0.0, 0.0]), _res(1.0, 0.0, 0.0, 0.0, 0.0, True), flags=("vertex",), derivation=T4),
    H("triangle/vertex-b", "P = B: beta = 64/256*4 = 1 (beta's numerator repeats denom's operations), gamma = (16*0 - 0*16)/256 = 0, alpha = 0; uv = (0*0 + 1*1) + 0*0 = 1, (0*0 + 1*0) + 0*1 = 0.", _tr([4.0, 0.0, 0.0]), _res(0.0, 1.0, 0.0, 1.0, 0.0, True), flags=("vertex",), derivation=T4),
    H("triangle/vertex-c", "P = C: [0, 0, 1], uv (0, 1).", _tr([0.0, 4.0, 0.0]), _res(0.0, 0.0, 1.0, 0.0, 1.0, True), flags=("vertex",), derivation=T4),
    H("triangle/edge-ab-mid", "P = (2,0,0) on AB: beta = 0.5, gamma = (16*0 - 0*8)/256 = 0, alpha = 0.5: on the edge, inside.", _tr([2.0, 0.0, 0.0]), _res(0.5, 0.5, 0.0, 0.5, 0.0, True), flags=("edge",), derivation=T4),
    H("triangle/edge-bc-mid", "P = (2,2,0) on BC: beta = gamma = 0.5, alpha = (1 - 0.5) - 0.5 = 0: inside.", _tr([2.0, 2.0, 0.0]), _res(0.0, 0.5, 0.5, 0.5, 0.5, True), flags=("edge",), derivation=T4),
    H("triangle/edge-ca-mid", "P = (0,2,0) on CA: beta = 0, gamma = 0.5, alpha = 0.5.", _tr([0.0, 2.0, 0.0]), _res(0.5, 0.0, 0.5, 0.0, 0.5, True), flags=("edge",), derivation=T4),
    H("triangle/edge-ab-quarter", "P = (1,0,0): [0.75, 0.25, 0], uv (0.25, 0).", _tr([1.0, 0.0, 0.0]), _res(0.75, 0.25, 0.0, 0.25, 0.0, True), flags=("edge",), derivation=T4),
    H("triangle/edge-bc-3-1", "P = (3,1,0) on BC: beta 0.75, gamma 0.25, alpha (1 - 0.75) - 0.25 = 0.", _tr([3.0, 1.0, 0.0]), _res(0.0, 0.75, 0.25, 0.75, 0.25, True), flags=("edge",), derivation=T4),
    H("triangle/interior", "P = (1,1,0): [0.5, 0.25, 0.25], uv (0.25, 0.25).", _tr([1.0, 1.0, 0.0]), _res(0.5, 0.25, 0.25, 0.25, 0.25, True), flags=("interior",), derivation=T4),
    H("triangle/outside-beyond-bc", "P = (3,3,0): beta = gamma = 0.75, alpha = 0.25 - 0.75 = -0.5: outside; uv extrapolated (0.75, 0.75).", _tr([3.0, 3.0, 0.0]), _res(-0.5, 0.75, 0.75, 0.75, 0.75, False), flags=("outside",), derivation=T4),
    H("triangle/outside-left", "P = (-1,1,0): d20 = (-1*4 + 1*0) + 0 = -4, d21 = (-1*0 + 1*4) + 0 = 4; beta = (-64 - 0)/256 = -0.25, gamma = (64 - 0*(-4))/256 = (64 - (-0))/256 = 0.25, alpha = (1 + 0.25) - 0.25 = 1. s = (1*0 + (-0.25)*1) + 0.25*0 = -0.25; t = (1*0 + (-0.25)*0) + 0.25*1 = (0 + -0) + 0.25 = 0.25.", _tr([-1.0, 1.0, 0.0]), _res(1.0, -0.25, 0.25, -0.25, 0.25, False), flags=("outside",), derivation=T4),
    H("triangle/outside-below-a", "P = (-1,-1,0): beta = gamma = -0.25, alpha = 1.5; s = (1.5*0 + -0.25*1) + -0.25*0 = (0 + -0.25) + -0 = -0.25; t = (0 + -0.25*0) + -0.25*1 = (0 + -0) + -0.25 = -0.25.", _tr([-1.0, -1.0, 0.0]), _res(1.5, -0.25, -0.25, -0.25, -0.25, False), flags=("outside",), derivation=T4),
    H("triangle/off-plane", "P = (1,1,5): 5 above the plane; d20 = 4, d21 = 4 as for (1,1,0): same weights, inside (of the projection).", _tr([1.0, 1.0, 5.0]), _res(0.5, 0.25, 0.25, 0.25, 0.25, True), flags=("off-plane",), derivation=T4),
    H("triangle/texel-uv", "P = (1,1,0) with texture coordinates A (0,0), B (256,0), C (0,128): s = (0.5*0 + 0.25*256) + 0.25*0 = 64, t = (0.5*0 + 0.25*0) + 0.25*128 = 32.", _tr([1.0, 1.0, 0.0], tb=[256.0, 0.0], tc=[0.0, 128.0]), _res(0.5, 0.25, 0.25, 64.0, 32.0, True), flags=("texel-uv", "interior"), derivation=T4),
    H("triangle/slanted-edge-bc", "A = (1,0,0), B = (0,1,0), C = (0,0,1), P = (0,0.5,0.5), the midpoint of BC.", _tr([0.0, 0.5, 0.5], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]), _res(0.0, 0.5, 0.5, 0.5, 0.5, True), flags=("slanted", "edge"),
      derivation="v0 = (-1,1,0), v1 = (-1,0,1), v2 = (-1,0.5,0.5). d00 = 2, d01 = (1 + 0) + 0 = 1, d11 = 2, d20 = (1 + 0.5) + 0 = 1.5, d21 = (1 + 0) + 0.5 = 1.5. m = 4, q = 1, denom = 3. beta = (2*1.5 - 1*1.5)/3 = 1.5/3 = 0.5, gamma = (2*1.5 - 1*1.5)/3 = 0.5, alpha = (1 - 0.5) - 0.5 = 0. uv = (0*0 + 0.5*1) + 0.5*0 = 0.5, (0*0 + 0.5*0) + 0.5*1 = 0.5."),
    H("triangle/slanted-edge-ab", "Same slanted triangle, P = (0.5,0.5,0), the midpoint of AB: gamma = (2*0.5 - 1*1)/3 = 0/3 = 0.", _tr([0.5, 0.5, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]), _res(0.5, 0.5, 0.0, 0.5, 0.0, True), flags=("slanted", "edge"),
      derivation="v2 = (-0.5,0.5,0): d20 = (0.5 + 0.5) + 0 = 1, d21 = (0.5 + 0) + 0 = 0.5. beta = (2*1 - 1*0.5)/3 = 1.5/3 = 0.5, gamma = (2*0.5 - 1*1)/3 = (1 - 1)/3 = 0.0, alpha = (1 - 0.5) - 0 = 0.5. uv = (0.5*0 + 0.5*1) + 0*0 = 0.5, (0.5*0 + 0.5*0) + 0*1 = 0."),
    H("triangle/slanted-vertex-c", "Slanted triangle, P = C.", _tr([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]), _res(0.0, 0.0, 1.0, 0.0, 1.0, True), flags=("slanted", "vertex"),
      derivation="v2 = v1 = (-1,0,1): d20 = d01 = 1, d21 = d11 = 2. beta = (2*1 - 1*2)/3 = 0/3 = 0, gamma = (2*2 - 1*1)/3 = 3/3 = 1, alpha = (1 - 0) - 1 = 0."),
    H("triangle/knife-edge-inside", "Slanted triangle, P = (0, 0.9, 0.1): as doubles 0.9 + 0.1 exceeds 1 by 2^-55, so P lies a hair off the plane x + y + z = 1 and its projection a hair outside edge BC (exact alpha = -9.25e-18); the pipeline rounds alpha to 0 and calls it inside.",
      _tr([0.0, 0.9, 0.1], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]), _res(0.0, 0.8999999999999999, 0.10000000000000009, 0.8999999999999999, 0.10000000000000009, True), flags=("knife-edge", "slanted"),
      acceptable=[_res(0.0, 0.8999999999999999, 0.10000000000000009, 0.8999999999999999, 0.10000000000000009, False)],
      derivation="v2 = (-1, 0.9, 0.1). d20 = (1 + 0.9) + 0 = 1.9 (1 + 0.9 rounds to 1.9), d21 = (1 + 0) + 0.1 = 1.1 (rounds to 1.1). denom = 3. beta = (2*1.9 - 1*1.1)/3 = (3.8 - 1.1)/3: 3.8 - 1.1 rounds to 2.6999999999999997, /3 rounds to 0.8999999999999999. gamma = (2*1.1 - 1*1.9)/3 = (2.2 - 1.9)/3: 2.2 - 1.9 = 0.30000000000000027 (exact, Sterbenz), /3 rounds to 0.10000000000000009. alpha = (1 - 0.8999999999999999) - 0.10000000000000009 = 0.10000000000000009 - 0.10000000000000009 = 0.0. uv = (0*0 + beta*1) + gamma*0 = beta, (0*0 + beta*0) + gamma*1 = gamma. Exactly, alpha = 1 - 0.9 - 0.1 (the doubles) < 0: the exact answer is outside, listed in acceptable."),
    H("triangle/knife-edge-outside", "A = (0.1,0.2,0), B = (1.3,0.4,0), C = (0.5,1.7,0), P = (1.22,0.53,0), a hair inside edge BC exactly (alpha = +4.5e-17); the pipeline gets alpha = -2^-54 and calls it outside.",
      _tr([1.22, 0.53, 0.0], [0.1, 0.2, 0.0], [1.3, 0.4, 0.0], [0.5, 1.7, 0.0]), _res(-5.551115123125783e-17, 0.9, 0.10000000000000003, 0.9, 0.10000000000000003, False), flags=("knife-edge",),
      acceptable=[_res(-5.551115123125783e-17, 0.9, 0.10000000000000003, 0.9, 0.10000000000000003, True)],
      derivation="Each value one rounding, printed as its shortest repr: v0 = (1.3 - 0.1, 0.4 - 0.2, 0) = (1.2, 0.2, 0), v1 = (0.4, 1.5, 0), v2 = (1.22 - 0.1, 0.53 - 0.2, 0) = (1.1199999999999999, 0.33, 0). d00 = 1.48, d01 = 0.78, d11 = 2.41, d20 = 1.41, d21 = 0.943. m = 1.48*2.41 = 3.5668, q = 0.78*0.78 = 0.6084, denom = 2.9584. beta = (2.41*1.41 - 0.78*0.943)/denom = 2.66256/2.9584 = 0.9; gamma = (1.48*0.943 - 0.78*1.41)/denom = 0.2958400000000001/2.9584 = 0.10000000000000003. alpha = (1 - 0.9) - 0.10000000000000003 = 0.09999999999999998 - 0.10000000000000003 = -5.551115123125783e-17 < 0: outside. uv = (alpha*0 + beta*1) + gamma*0 = 0.9 and (alpha*0 + beta*0) + gamma*1 = 0.10000000000000003. The exact barycentric alpha of this P is +4.5e-17 (inside), listed in acceptable."),
    H("triangle/thin-vertex-b", "A thin triangle A = 0, B = (1,0,0), C = (1,1e-5,0) (squared sine at A ~ 1e-10 > 1e-12), P = B: beta = (d11*1 - 1*1)/denom with denom = 1*d11 - 1*1: the same operations, beta = 1 exactly; gamma = (1*1 - 1*1)/denom = 0.", _tr([1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1e-05, 0.0]), _res(0.0, 1.0, 0.0, 1.0, 0.0, True), flags=("thin", "vertex")),
    H("triangle/negative-zero-a", "A = (-0.0,-0.0,-0.0), B = (4,0,0), C = (0,4,0), P = A: v2 = (-0 - -0, ...) = (+0, +0, +0): the same as vertex-a.", _tr([-0.0, -0.0, -0.0], [-0.0, -0.0, -0.0]), _res(1.0, 0.0, 0.0, 0.0, 0.0, True), flags=("negative-zero", "vertex"), derivation=T4),
    H("triangle/collinear", "A = 0, B = (1,1,1), C = (2,2,2): d00 = 3, d01 = 6, d11 = 12, m = 36, q = 36, denom = 0 <= 1e-12*36.", _tr([0.5, 0.5, 0.5], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]), error="degenerate", flags=("degenerate",)),
    H("triangle/coincident-ab", "A = B: d00 = 0, m = 0, denom = 0 - 0 = 0 <= 0.", _tr([0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [0.0, 4.0, 0.0]), error="degenerate", flags=("degenerate",)),
    H("triangle/all-coincident", "A = B = C.", _tr([1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]), error="degenerate", flags=("degenerate",)),
    H("triangle/nearly-collinear", "A = 0, B = (1,0,0), C = (2,1e-7,0): squared sine at A ~ 2.5e-15 <= 1e-12: degenerate.", _tr([1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 1e-07, 0.0]), error="degenerate", flags=("degenerate",),
      derivation="d00 = 1, d01 = 2, d11 = 4 + 1e-14 (rounds to 4.00000000000001), m = d11, q = 4, denom = d11 - 4 ~ 1e-14, 1e-12*m ~ 4e-12 >= denom."),
    H("triangle/tiny-area", "A = 0, B = (1e-80,0,0), C = (0,1e-80,0): d00 = d11 = 1e-160 (rounded), m = d00*d11 ~ 1e-320 is subnormal, q = 0, denom ~ 1e-320 < MIN_NORMAL: degenerate.", _tr([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1e-80, 0.0, 0.0], [0.0, 1e-80, 0.0]), error="degenerate", flags=("degenerate",)),
    H("triangle/small-vertex-b", "A = 0, B = (1e-70,0,0), C = (0,1e-70,0) (denom ~ 1e-280, normal), P = B: beta = (d11*d00 - d01*d01)/denom with d01 = 0 is denom/denom = 1, gamma = (d00*0 - 0*d00)/denom = 0, alpha = 0.", _tr([1e-70, 0.0, 0.0], [0.0, 0.0, 0.0], [1e-70, 0.0, 0.0], [0.0, 1e-70, 0.0]), _res(0.0, 1.0, 0.0, 1.0, 0.0, True), flags=("vertex",)),
    H("triangle/vertex-overflow", "B - A = 1e308 - (-1e308) overflows.", _tr([0.0, 0.0, 0.0], [-1e308, 0.0, 0.0], [1e308, 0.0, 0.0], [0.0, 1.0, 0.0]), error="out_of_range", flags=("overflow",)),
    H("triangle/dot-overflow", "B = (1e200,0,0): d00 = 1e400 overflows.", _tr([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1e200, 0.0, 0.0], [0.0, 1e200, 0.0]), error="out_of_range", flags=("overflow",)),
    H("triangle/weight-overflow", "P = (1e307,0,0) in the 4-triangle: d20 = 4e307, 16*d20 = 6.4e308 overflows, beta is Infinity.", _tr([1e307, 0.0, 0.0]), error="out_of_range", flags=("overflow",)),
    H("triangle/p-nan", "P has a NaN.", _tr([0.0, "NaN", 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("triangle/ta-infinity", "ta has an Infinity.", _tr([1.0, 1.0, 0.0], ta=["Infinity", 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("triangle/tb-three-components", "tb = [1, 0, 0] (a point has two).", _tr([1.0, 1.0, 0.0], tb=[1.0, 0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("triangle/a-two-components", "a = [0, 0].", _tr([1.0, 1.0, 0.0], a=[0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("triangle/missing-tc", "tc missing.", {"a": A0, "b": B4, "c": C4, "p": [1.0, 1.0, 0.0], "ta": TA, "tb": TB}, error="invalid_argument", flags=("bad-input",)),
    H("triangle/denominator-min-normal", "A = 0, B = (2^-255, 0, 0), C = (0, 2^-256, 0): denom = d00*d11 - d01^2 = 2^-510 * 2^-512 = 2^-1022 exactly, MIN_NORMAL, accepted (the test is strict). P = A: [1, 0, 0].",
      _tr([0.0, 0.0, 0.0], b=[1.727233711018889e-77, 0.0, 0.0], c=[0.0, 8.636168555094445e-78, 0.0], ta=[0.25, 0.75]), _res(1.0, 0.0, 0.0, 0.25, 0.75, True), flags=("degenerate",),
      derivation="v0 = (2^-255, 0, 0), v1 = (0, 2^-256, 0), v2 = 0. d00 = 2^-510, d01 = 0, d11 = 2^-512, d20 = d21 = 0. m = d00*d11 = 2^-1022, q = 0, "
      "denom = 2^-1022: not <= 1e-12*m, not < MIN_NORMAL. beta = (d11*0 - 0*0)/denom = 0, gamma = 0, alpha = (1 - 0) - 0 = 1. "
      "s = (1*0.25 + 0*1) + 0*0 = 0.25, t = (1*0.75 + 0*0) + 0*1 = 0.75; all weights >= 0: inside."),
    H("triangle/degenerate-and-nan", "A zero-area triangle and a NaN in P: invalid_argument first.", _tr(["NaN", 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]), error="invalid_argument", flags=("bad-input", "degenerate")),
]


# =======================================================================================
# uv.sphere
# =======================================================================================

SPHERE_NOTES = {
    "pole": "At a pole: acos(+-1); the longitude is undefined (theta = 0) and the clamps make the row libm-robust.",
    "seam-z0": "On the circle z = 0 (the lecture's `else phi = 0` bug, erratum 3): theta is the pinned +-pi/2, no libm call.",
    "seam-atan2": "On the atan2 variant's seam, the back meridian x = 0, z < 0: atan2(+0, z) = +pi, column 0 after the flip.",
    "negative-zero": "A -0.0 coordinate: z = -0.0 is z = 0; x = -0.0 is replaced by +0.0 before atan2.",
    "back-copy": "The lecture variant paints the back hemisphere as the front turned half a turn about y: (x, y, z) and (-x, y, -z) share a pixel; the planar mirror (x, y, -z) does not.",
    "erratum-z0": "The lecture's code would set phi = 0 here (the top row) and leave theta undefined.",
    "equator": "On the equator (y = 0), an odd height keeps vr = height/2 off an integer.",
    "generic": "A generic point, its cell far from any boundary.",
    "ratio-clamp": "|y|/R just above 1 (within the tolerance): clamped to 1 before acos.",
    "tiny-z": "z a tiny non-zero: atan(x/z) sees +-Infinity or a huge value and returns +-pi/2.",
    "knife-edge": "The exact hr is an integer: the pinned pipeline is libm-robust here (atan(+0) = +0), but another operation order may land in the neighbouring cell; acceptable holds it.",
    "int32-limit": "Dimensions at the int32 limit, or just beyond (invalid).",
    "off-sphere": "|P - C| differs from R by more than 1e-9 R: degenerate.",
    "radius": "radius <= 0: degenerate; non-finite: invalid_argument.",
    "overflow": "P - C or its square overflows: out_of_range, checked before the degenerate tests.",
    "bad-input": "A non-finite, missing or mistyped argument; a bad dimension; an unknown variant.",
    "one-pixel": "A 1 x 1 image: every point maps to [0, 0].",
    "clamp": "A 64 x 64 image (even sides, powers of two so the pinned arithmetic is exact): vr = 64 or hr = 64 reaches the clamp to 63.",
    "min-normal": "|P - C|^2 exactly 2^-1022 is accepted, a subnormal one is degenerate: the test is strict.",
    "tolerance": "|P - C| differs from R by less than 1e-9 R: on the sphere.",
}

O3 = [0.0, 0.0, 0.0]
W101H51 = ("Unit sphere at the origin, a 101 x 51 image. The flips give h = 100 - trunc(hr) and v = 50 - trunc(vr) "
           "after the clamps to [0, 100] and [0, 50].")


def _sp(point: Any, variant: str = "lecture", center: Any = O3, radius: Any = 1.0, w: Any = 101, h: Any = 51) -> dict[str, Any]:
    return {"center": center, "radius": radius, "point": point, "width": w, "height": h, "variant": variant}


SPHERE = [
    H("sphere/lecture-north-pole", "(0,1,0): ratio 1, acos(1) = +0, vr = 0 -> v = 50 - 0 = 50 (the bottom row: the flip). z = 0 and x = 0: theta = 0, hr = (0 + pi/2)*101/pi = 50.5 (+- a rounding) -> 50 -> h = 50.", _sp([0.0, 1.0, 0.0]), [50, 50], flags=("pole",), derivation=W101H51),
    H("sphere/lecture-south-pole", "(0,-1,0): acos(-1) ~ pi, vr = 51 or a hair below: either way v = 50 before the flip -> 0. h = 50.", _sp([0.0, -1.0, 0.0]), [50, 0], flags=("pole",), derivation=W101H51),
    H("sphere/lecture-front", "(0,0,1): acos(0) ~ pi/2, vr ~ 25.5 -> 25 -> v = 25. theta = atan(0/1) = atan(+0) = +0, hr ~ 50.5 -> 50 -> h = 50.", _sp([0.0, 0.0, 1.0]), [50, 25], flags=("equator",), derivation=W101H51),
    H("sphere/lecture-back", "(0,0,-1): theta = atan(0/-1) = atan(-0) = -0, -0 + pi/2 = pi/2: the same pixel as the front centre [50, 25].", _sp([0.0, 0.0, -1.0]), [50, 25], flags=("back-copy", "equator"), derivation=W101H51),
    H("sphere/lecture-seam-plus-x", "(1,0,0): z = 0, x > 0: theta = pi/2 (pinned), hr = (pi*101)/pi ~ 101 -> clamp 100 -> h = 0. v = 25.", _sp([1.0, 0.0, 0.0]), [0, 25], flags=("seam-z0",), derivation=W101H51),
    H("sphere/lecture-seam-minus-x", "(-1,0,0): theta = -pi/2: hr = 0*101/pi = 0 -> h = 100.", _sp([-1.0, 0.0, 0.0]), [100, 25], flags=("seam-z0",), derivation=W101H51),
    H("sphere/lecture-seam-minus-zero-z", "(1,0,-0.0): dz = -0.0 - 0.0 = -0.0, and -0.0 != 0 is false: the z = 0 rule, theta = pi/2: [0, 25].", _sp([1.0, 0.0, -0.0]), [0, 25], flags=("seam-z0", "negative-zero"), derivation=W101H51),
    H("sphere/lecture-seam-minus-x-minus-zero-z", "(-1,0,-0.0): theta = -pi/2: [100, 25].", _sp([-1.0, 0.0, -0.0]), [100, 25], flags=("seam-z0", "negative-zero"), derivation=W101H51),
    H("sphere/lecture-z0-not-pole", "(0.6,0.8,0): z = 0. The lecture's `else phi = 0` would put it on the top row; fixed: phi = acos(0.8) = 0.6435..., vr = 10.446 -> 10 -> v = 40; theta = pi/2 -> h = 0.", _sp([0.6, 0.8, 0.0]), [0, 40], flags=("seam-z0", "erratum-z0"), derivation=W101H51),
    H("sphere/lecture-generic-front", "(0.6,0,0.8): theta = atan(0.75) = 0.6435..., hr = (0.6435 + 1.5708)*101/pi = 71.188 -> 71 -> h = 29; v = 25.", _sp([0.6, 0.0, 0.8]), [29, 25], flags=("generic",), derivation=W101H51),
    H("sphere/lecture-back-copy", "(-0.6,0,-0.8), the half-turn of (0.6,0,0.8) about y: x/z = 0.75 again: the same pixel [29, 25].", _sp([-0.6, 0.0, -0.8]), [29, 25], flags=("back-copy",), derivation=W101H51),
    H("sphere/lecture-planar-mirror", "(0.6,0,-0.8), the mirror image of (0.6,0,0.8) in z = 0: x/z = -0.75, hr = (-0.6435 + 1.5708)*101/pi = 29.81 -> 29 -> h = 71: not the front point's pixel (the back is not a mirror image).", _sp([0.6, 0.0, -0.8]), [71, 25], flags=("back-copy",), derivation=W101H51),
    H("sphere/lecture-latitude", "(0,0.6,0.8): phi = acos(0.6) = 0.9273, vr = 15.05 -> 15 -> v = 35; theta = atan(0) = 0, h = 50.", _sp([0.0, 0.6, 0.8]), [50, 35], flags=("generic",), derivation=W101H51),
    H("sphere/lecture-ratio-clamp", "(0, 1 + 1e-12, 0): |P - C| - R = 1e-12 <= 1e-9, accepted; y/R = 1.000000000001 clamped to 1 (acos would be NaN): the north pole [50, 50].", _sp([0.0, 1.000000000001, 0.0]), [50, 50], flags=("ratio-clamp", "pole"), derivation=W101H51),
    H("sphere/lecture-ratio-clamp-south", "(0, -1 - 1e-12, 0): y/R = -1.000000000001 clamped to -1: the south pole [50, 0].", _sp([0.0, -1.000000000001, 0.0]), [50, 0], flags=("ratio-clamp", "pole"), derivation=W101H51),
    H("sphere/lecture-ratio-rounding", "Centre (0,0.1,0), R = 0.2, P = (0, 0.1 + 0.2, 0) = (0, 0.30000000000000004, 0), as a ray tracer computes C + R n: dy = 0.30000000000000004 - 0.1 rounds to 0.20000000000000004, |dy - R| ~ 4e-17 is within the tolerance, dy/R = 1.0000000000000002 > 1 by rounding alone, clamped to 1 (unclamped, acos would be NaN): the north pole [50, 50].", _sp([0.0, 0.30000000000000004, 0.0], center=[0.0, 0.1, 0.0], radius=0.2), [50, 50], flags=("ratio-clamp", "pole"), derivation=W101H51),
    H("sphere/lecture-tiny-z", "(1,0,5e-324): x/z = 1/5e-324 overflows to +Infinity (allowed: an IEEE input of atan), atan = pi/2: [0, 25].", _sp([1.0, 0.0, 5e-324]), [0, 25], flags=("tiny-z",), derivation=W101H51),
    H("sphere/lecture-tiny-negative-z", "(1,0,-5e-324): x/z = -Infinity, theta = -pi/2: [100, 25] (the other side of the seam).", _sp([1.0, 0.0, -5e-324]), [100, 25], flags=("tiny-z",), derivation=W101H51),
    H("sphere/lecture-translated", "Centre (10,20,30), R = 5, P = (10,25,30): the north pole: [50, 50].", _sp([10.0, 25.0, 30.0], center=[10.0, 20.0, 30.0], radius=5.0), [50, 50], flags=("pole",), derivation=W101H51),
    H("sphere/lecture-one-pixel", "Any point on a 1 x 1 image: [0, 0].", _sp([0.6, 0.0, 0.8], w=1, h=1), [0, 0], flags=("one-pixel",)),
    H("sphere/lecture-int32-dims", "North pole on a 2147483647 x 2147483647 image: vr = 0 -> v = 2147483646; hr = (pi/2*2147483647)/pi = 1073741823.5 (+- a rounding) -> 1073741823 -> h = 2147483647 - 1073741823 - 1 = 1073741823.", _sp([0.0, 1.0, 0.0], w=I32_MAX, h=I32_MAX), [1073741823, 2147483646], flags=("int32-limit", "pole")),
    H("sphere/lecture-even-width-knife-edge", "(0,0,1) on a 100 x 51 image: theta = atan(+0) = +0 exactly, hr = (pi/2*100)/pi: pi/2*100 rounds to 157.07963267948966, /pi rounds to exactly 50.0 -> 50 -> h = 100 - 50 - 1 = 49. The exact hr is 50 too; a pipeline that lands a hair below gets 49 -> h = 50 (acceptable).", _sp([0.0, 0.0, 1.0], w=100), [49, 25], flags=("knife-edge", "equator"), acceptable=[[50, 25]]),
    H("sphere/atan2-front", "(0,0,1): theta = atan2(0,1) = 0, hr = (0 + pi)*101/(2pi) = 50.5 -> 50 -> h = 50; v = 25. The front gets the middle of the image.", _sp([0.0, 0.0, 1.0], "atan2"), [50, 25], flags=("equator",), derivation=W101H51),
    H("sphere/atan2-back", "(0,0,-1): x = +0, atan2(+0, -1) = +pi, hr = 2pi*101/2pi ~ 101 -> clamp 100 -> h = 0: column 0, the seam.", _sp([0.0, 0.0, -1.0], "atan2"), [0, 25], flags=("seam-atan2",), derivation=W101H51),
    H("sphere/atan2-back-minus-zero-x", "(-0.0,0,-1): dx = -0.0 - 0.0 = -0.0 would give atan2(-0, -1) = -pi (column 100); the spec makes dx +0.0 first: [0, 25].", _sp([-0.0, 0.0, -1.0], "atan2"), [0, 25], flags=("seam-atan2", "negative-zero"), derivation=W101H51),
    H("sphere/atan2-back-just-left", "(-1e-300,0,-1): atan2(-1e-300, -1) rounds to -pi: hr = (-pi + pi)*101/2pi = 0 -> h = 100 (the other side of the seam).", _sp([-1e-300, 0.0, -1.0], "atan2"), [100, 25], flags=("seam-atan2",), derivation=W101H51),
    H("sphere/atan2-plus-x", "(1,0,0): atan2(1, 0) = pi/2, hr = (pi/2 + pi)*101/2pi = 75.75 -> 75 -> h = 25.", _sp([1.0, 0.0, 0.0], "atan2"), [25, 25], flags=("generic",), derivation=W101H51),
    H("sphere/atan2-minus-x", "(-1,0,0): atan2(-1, 0) = -pi/2, hr = 25.25 -> 25 -> h = 75.", _sp([-1.0, 0.0, 0.0], "atan2"), [75, 25], flags=("generic",), derivation=W101H51),
    H("sphere/atan2-plus-x-minus-zero-z", "(1,0,-0.0): atan2(1, -0.0) = pi/2 as for +0: [25, 25].", _sp([1.0, 0.0, -0.0], "atan2"), [25, 25], flags=("negative-zero",), derivation=W101H51),
    H("sphere/atan2-back-left", "(-0.6,0,-0.8): atan2(-0.6,-0.8) = -2.4981, + pi = 0.6435, *101/2pi = 10.34 -> 10 -> h = 90.", _sp([-0.6, 0.0, -0.8], "atan2"), [90, 25], flags=("generic",), derivation=W101H51),
    H("sphere/atan2-back-right", "(0.6,0,-0.8): atan2(0.6,-0.8) = 2.4981, + pi = 5.6397, *101/2pi = 90.66 -> 90 -> h = 10: no duplicate of the front.", _sp([0.6, 0.0, -0.8], "atan2"), [10, 25], flags=("generic",), derivation=W101H51),
    H("sphere/atan2-north-pole", "(0,1,0): x = z = 0: theta = 0 (pinned), hr = pi*101/2pi = 50.5 -> h = 50; v = 50.", _sp([0.0, 1.0, 0.0], "atan2"), [50, 50], flags=("pole",), derivation=W101H51),
    H("sphere/atan2-south-pole", "(0,-1,0): [50, 0].", _sp([0.0, -1.0, 0.0], "atan2"), [50, 0], flags=("pole",), derivation=W101H51),
    H("sphere/off-sphere", "(0, 1.00001, 0): |P - C| - R = 1e-5 > 1e-9.", _sp([0.0, 1.00001, 0.0]), error="degenerate", flags=("off-sphere",)),
    H("sphere/just-off-sphere", "(0, 1.000000002, 0): 2e-9 > 1e-9.", _sp([0.0, 1.000000002, 0.0], "atan2"), error="degenerate", flags=("off-sphere",)),
    H("sphere/centre-point", "P = C: |P - C| = 0.", _sp([0.0, 0.0, 0.0]), error="degenerate", flags=("off-sphere",)),
    H("sphere/radius-zero", "radius 0.", _sp([0.0, 0.0, 0.0], radius=0.0), error="degenerate", flags=("radius",)),
    H("sphere/radius-negative", "radius -1 with P on the unit sphere.", _sp([0.0, 1.0, 0.0], radius=-1.0), error="degenerate", flags=("radius",)),
    H("sphere/radius-nan", "radius NaN.", _sp([0.0, 1.0, 0.0], radius="NaN"), error="invalid_argument", flags=("radius", "bad-input")),
    H("sphere/radius-infinity", "radius Infinity.", _sp([0.0, 1.0, 0.0], radius="Infinity"), error="invalid_argument", flags=("radius", "bad-input")),
    H("sphere/tiny-radius", "R = 1e-160, P = (0, 1e-160, 0): |P - C|^2 = 1e-320 is subnormal (below MIN_NORMAL): degenerate.", _sp([0.0, 1e-160, 0.0], radius=1e-160), error="degenerate", flags=("off-sphere", "radius")),
    H("sphere/small-radius-ok", "R = 1e-100, P = (0, 1e-100, 0): s = fl(1e-100^2) is normal, sqrt gives 1e-100 back, |dist - R| = 0: the north pole [50, 50].", _sp([0.0, 1e-100, 0.0], radius=1e-100), [50, 50], flags=("pole",), derivation=W101H51),
    H("sphere/distance-min-normal", "R = 2^-511, P = (2^-511, 0, 0): s = 2^-1022 exactly, MIN_NORMAL, accepted (the test is strict); on the equator at +x, z = 0: [0, 25].", _sp([1.4916681462400413e-154, 0.0, 0.0], radius=1.4916681462400413e-154), [0, 25], flags=("min-normal", "seam-z0"),
      derivation="s = 2^-1022, dist = 2^-511 = R, gap 0. ratio = 0 / R = 0, phi = acos(0) ~ pi/2, vr = (phi*51)/PI ~ 25.5 -> 25 -> v = 50 - 25 = 25. "
      "z = 0, x > 0: theta = PI_2, hr = ((PI_2 + PI_2)*101)/PI = (PI*101)/PI = 101 -> clamped to 100 -> h = 100 - 100 = 0."),
    H("sphere/distance-subnormal", "R = 2^-520, P = (0, 2^-520, 0): exactly on the sphere, but s = 2^-1040 is subnormal: degenerate.", _sp([0.0, 2.913414348125081e-157, 0.0], radius=2.913414348125081e-157), error="degenerate", flags=("min-normal", "radius"),
      derivation="s = (0 + 2^-1040) + 0 = 2^-1040 < MIN_NORMAL (checked before the tolerance test, so exactness does not rescue it)."),
    H("sphere/tolerance-r280", "R = 280, P = (0, 0, 280.00000001): |P - C| - R ~ 1e-8, well inside 1e-9 * 280 = 2.8e-7: on the sphere, the front point [50, 25].", _sp([0.0, 0.0, 280.00000001], radius=280.0), [50, 25], flags=("tolerance", "equator"),
      derivation="dist = 280.00000001 (sqrt of its square), gap ~ 1e-8 <= 2.8e-7. ratio = 0/280 = 0, phi ~ pi/2, vr ~ 25.5 -> v = 25. "
      "theta = atan(0/280.00000001) = atan(+0) = +0, hr = (PI_2*101)/PI ~ 50.5 -> 50 -> h = 50."),
    H("sphere/lecture-south-pole-64", "(0,-1,0) on a 64 x 64 image: vr = (acos(-1)*64)/PI = 64 (63.99... if libm is an ulp below pi): v is 63 either way, by the clamp or not, then flipped to 0. theta = 0: hr = (PI_2*64)/PI = 32 exactly -> h = 64 - 32 - 1 = 31.", _sp([0.0, -1.0, 0.0], w=64, h=64), [31, 0], flags=("pole", "clamp")),
    H("sphere/lecture-z0-clamp-64", "(0.6, 0.8, 0) on a 64 x 64 image: z = 0, x > 0: theta = PI_2, hr = ((PI_2 + PI_2)*64)/PI = (PI*64)/PI = 64 exactly: clamped to 63, flipped to 0. phi = acos(0.8) = 0.6435..., vr = 13.109... -> v = 64 - 13 - 1 = 50.", _sp([0.6, 0.8, 0.0], w=64, h=64), [0, 50], flags=("seam-z0", "clamp"),
      derivation="|P|^2 = (0.36 + 0.6400000000000001) + 0 = 1.0000000000000002 (within the tolerance of R = 1). vr = (0.6435011087932844*64)/PI = 13.1093 (0.1 from any cell boundary)."),
    H("sphere/lecture-south-pole-512", "(0,-1,0) on a 512 x 512 image: vr = (acos(-1)*512)/PI = 512 (or 511.99... if libm is an ulp below pi): v = 511 by the clamp or not, flipped to 0. theta = 0: hr = (PI_2*512)/PI = 256 exactly -> h = 512 - 256 - 1 = 255.", _sp([0.0, -1.0, 0.0], w=512, h=512), [255, 0], flags=("pole", "clamp")),
    H("sphere/lecture-z0-clamp-512", "(0.6, 0.8, 0) on a 512 x 512 image: hr = (PI*512)/PI = 512 exactly, clamped to 511, flipped to 0; vr = (0.6435011087932844*512)/PI = 104.87... -> v = 512 - 104 - 1 = 407.", _sp([0.6, 0.8, 0.0], w=512, h=512), [0, 407], flags=("seam-z0", "clamp")),
    H("sphere/atan2-pole-minus-zero-z", "atan2 variant, (0, 1, -0.0): dx = 0 and dz = -0.0 = 0: the pole branch, theta = 0 (not atan2(+0, -0) = pi): hr = (PI*64)/TWO_PI = 32 -> h = 31; acos(1) = 0 -> v = 63.", _sp([0.0, 1.0, -0.0], variant="atan2", w=64, h=64), [31, 63], flags=("pole", "negative-zero")),
    H("sphere/difference-overflow", "C = (-1e308,0,0), P = (1e308,0,0): P - C overflows.", _sp([1e308, 0.0, 0.0], center=[-1e308, 0.0, 0.0], radius=1e308), error="out_of_range", flags=("overflow",)),
    H("sphere/square-overflow", "R = 1e200, P = (1e200,0,0): on the sphere, but |P - C|^2 overflows.", _sp([1e200, 0.0, 0.0], radius=1e200), error="out_of_range", flags=("overflow",)),
    H("sphere/overflow-and-bad-radius", "P - C overflows and radius -1: out_of_range first.", _sp([1e308, 0.0, 0.0], center=[-1e308, 0.0, 0.0], radius=-1.0), error="out_of_range", flags=("overflow", "radius")),
    H("sphere/width-2-pow-31", "width 2147483648.", _sp([0.0, 1.0, 0.0], w=2147483648), error="invalid_argument", flags=("int32-limit", "bad-input")),
    H("sphere/height-zero", "height 0.", _sp([0.0, 1.0, 0.0], h=0), error="invalid_argument", flags=("bad-input",)),
    H("sphere/width-float-token", "width 101.0.", _sp([0.0, 1.0, 0.0], w=101.0), error="invalid_argument", flags=("bad-input",)),
    H("sphere/bad-variant", "variant 'Atan2'.", _sp([0.0, 1.0, 0.0], "Atan2"), error="invalid_argument", flags=("bad-input",)),
    H("sphere/point-nan", "point has a NaN.", _sp([0.0, "NaN", 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("sphere/center-two-components", "center = [0, 0].", _sp([0.0, 1.0, 0.0], center=[0.0, 0.0]), error="invalid_argument", flags=("bad-input",)),
    H("sphere/missing-variant", "variant missing.", {"center": O3, "radius": 1.0, "point": [0.0, 1.0, 0.0], "width": 3, "height": 3}, error="invalid_argument", flags=("bad-input",)),
]


ALL = {
    "texture/stripes.json": ("texture.stripes", "spec/texture.md#stripes", STRIPES_NOTES, STRIPES),
    "texture/checks.json": ("texture.checks", "spec/texture.md#checks", CHECKS_NOTES, CHECKS),
    "texture/tile.json": ("texture.tile", "spec/texture.md#tile", TILE_NOTES, TILE),
    "texture/stretch.json": ("texture.stretch", "spec/texture.md#stretch", STRETCH_NOTES, STRETCH),
    "texture/sample.json": ("texture.sample", "spec/texture.md#sample", SAMPLE_NOTES, SAMPLE),
    "uv/plane_basis.json": ("uv.plane_basis", "spec/texture.md#plane-basis", PLANE_BASIS_NOTES, PLANE_BASIS),
    "uv/plane_coords.json": ("uv.plane_coords", "spec/texture.md#plane-coords", PLANE_COORDS_NOTES, PLANE_COORDS),
    "uv/triangle.json": ("uv.triangle", "spec/texture.md#triangle", TRIANGLE_NOTES, TRIANGLE),
    "uv/sphere.json": ("uv.sphere", "spec/texture.md#sphere", SPHERE_NOTES, SPHERE),
}
