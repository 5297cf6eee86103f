"""Hand-worked vectors for spec/numerics.md#numbers-in-json: number tokens in arguments.

The runner sends each case's args exactly as written in the file, so these cases can hold
tokens a re-serialising runner would lose: the integer token `-0` (the integer zero, so
+0.0 where a real is expected), integer tokens for reals, and reals where an `int` is
declared. Expected values are worked out by hand from spec/numerics.md and the op's
section (the working is in each description); runner/tests/test_vectors_numbers.py checks
each against the independent oracle on the args as the spec reads them.
"""

from __future__ import annotations

from typing import Any

from .common import hand, token, window

# Each file's `spec` is its op's section; every description cites spec/numerics.md#numbers-in-json.

NOTES = {
    "int-token": "A JSON integer token where a real is expected: it means the nearest double.",
    "int-minus-zero": "The integer token -0 where a real is expected: the integer zero, so +0.0 "
                      "(an implementation that reads it as -0.0 keeps a negative zero and fails at strict).",
    "float-minus-zero": "The real token -0.0: a negative zero that keeps its sign (the control case of int-minus-zero).",
    "real-for-int": "A real token (with a fraction or an exponent) where an int is declared: invalid_argument.",
}

BIG = window(-10.0, -10.0, 10.0, 10.0)


def lb_inside(p0: list[Any], p1: list[Any], q0: list[float], q1: list[float]) -> dict[str, Any]:
    """Liang-Barsky of a segment wholly inside the window: accepted with t0 = 0, t1 = 1 and the
    endpoints unchanged (spec/clip.md#liang-barsky: no p_k < 0 or > 0 boundary is crossed)."""
    return {"accepted": True, "t0": 0.0, "t1": 1.0, "t0_boundary": None, "t1_boundary": None,
            "p0": q0, "p1": q1, "reject_boundary": None}


LIANG_BARSKY = [
    hand("numbers/lb-int-minus-zero",
         "spec/numerics.md#numbers-in-json: p0 = [-0, 5] with the integer token -0 is the integer zero, so x0 = +0.0. The segment to (3, 4) lies "
         "inside [-10, 10]^2, so it is accepted unchanged and p0 comes back as [0.0, 5.0] with a positive zero.",
         ["int-minus-zero"], {"p0": [token("-0"), 5.0], "p1": [3.0, 4.0], "window": BIG},
         expect=lb_inside([0, 5.0], [3.0, 4.0], [0.0, 5.0], [3.0, 4.0])),
    hand("numbers/lb-float-minus-zero",
         "spec/numerics.md#numbers-in-json: the same segment with p0 = [-0.0, 5]; the real token -0.0 is a negative zero, kept through the "
         "unclipped endpoint, so p0 comes back as [-0.0, 5.0].",
         ["float-minus-zero"], {"p0": [token("-0.0"), 5.0], "p1": [3.0, 4.0], "window": BIG},
         expect=lb_inside([-0.0, 5.0], [3.0, 4.0], [-0.0, 5.0], [3.0, 4.0])),
    hand("numbers/lb-integer-tokens",
         "spec/numerics.md#numbers-in-json: every coordinate an integer token (the nearest double). Window 0..10, (-5, 5) to (15, 5). dx = 20; the left edge gives "
         "t = (0 - -5)/20 = 0.25, the right edge t = (10 - -5)/20 = 0.75: accepted from (0, 5) to (10, 5).",
         ["int-token"],
         {"p0": [token("-5"), token("5")], "p1": [token("15"), token("5")],
          "window": {"xmin": token("0"), "ymin": token("0"), "xmax": token("10"), "ymax": token("10")}},
         expect={"accepted": True, "t0": 0.25, "t1": 0.75, "t0_boundary": "left", "t1_boundary": "right",
                 "p0": [0.0, 5.0], "p1": [10.0, 5.0], "reject_boundary": None}),
]

TILE = [
    hand("numbers/tile-real-width",
         "spec/numerics.md#numbers-in-json: width = 4.0, a real token where texture.tile declares an int: invalid_argument "
         "(an int argument is an integer token: no fraction, no exponent).",
         ["real-for-int"], {"x": 1.0, "y": 1.0, "width": token("4.0"), "height": 4, "mode": "lecture"},
         error="invalid_argument"),
    hand("numbers/tile-exponent-height",
         "spec/numerics.md#numbers-in-json: height = 4e0, an exponent token where an int is declared: invalid_argument, although its value is "
         "an integer.",
         ["real-for-int"], {"x": 1.0, "y": 1.0, "width": 4, "height": token("4e0"), "mode": "lecture"},
         error="invalid_argument"),
]

CASE_FILES = [
    ("numbers/liang_barsky.json", "clip.liang_barsky", LIANG_BARSKY),
    ("numbers/tile.json", "texture.tile", TILE),
]
