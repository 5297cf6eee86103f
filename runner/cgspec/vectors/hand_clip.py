"""Hand-worked vectors for spec/clip.md: literal data, expected values typed in.

Every expected value below was worked out by hand from the pseudo-code of spec/clip.md,
with inputs chosen so that each binary64 operation is exact (integers, halves, quarters,
powers of two) or its rounding is worked out in the derivation. Nothing here is computed:
the helpers only assemble dicts. runner/tests/test_vectors_clip.py cross-checks every
value against the oracle's emulation of the spec pipeline (cgspec.oracle.clip).

Notation in derivations: u = 2^-52 (so 1 + u = 1.0000000000000002), d = 2^-1074 = 5e-324
(the least subnormal), fl(x) = x rounded to nearest (ties to even), A = fl(1e300).
"""

from __future__ import annotations

from typing import Any

from .common import hand

# ---- windows used throughout (literal data) -------------------------------------------
W = {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0, "ymax": 6.0}          # the main window, 8 x 4
W10 = {"xmin": 0.0, "ymin": 0.0, "xmax": 10.0, "ymax": 10.0}      # the worked examples' [0, 10]^2
B = {"xmin": -2.5, "ymin": -1.5, "xmax": -0.5, "ymax": 0.5}       # negative, non-integer
U = {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0, "ymax": 1.0}          # unit square
C4 = {"xmin": 0.0, "ymin": 0.0, "xmax": 4.0, "ymax": 4.0}         # corner at the origin
Q = {"xmin": -1.0, "ymin": -1.0, "xmax": 1.0, "ymax": 1.0}        # around the origin
ZW = {"xmin": 3.0, "ymin": 0.0, "xmax": 3.0, "ymax": 4.0}         # zero width
ZH = {"xmin": 0.0, "ymin": 2.0, "xmax": 4.0, "ymax": 2.0}         # zero height
HUGE = {"xmin": -1e300, "ymin": -1e300, "xmax": 1e300, "ymax": 1e300}
SUB = {"xmin": 0.0, "ymin": 0.0, "xmax": 1e-323, "ymax": 1e-323}  # 2d x 2d, d = 5e-324
WIDE = {"xmin": -1.7e308, "ymin": 0.0, "xmax": 1.7e308, "ymax": 1.0}
MAXW = {"xmin": 0.0, "ymin": 0.0, "xmax": 1.7976931348623157e308, "ymax": 1.0}




def seg(p0, p1, window) -> dict[str, Any]:
    return {"p0": p0, "p1": p1, "window": window}


def step(boundary: str, endpoint: str, point: list[float]) -> dict[str, Any]:
    return {"boundary": boundary, "endpoint": endpoint, "point": point}


def cs(accepted: bool, p0, p1, steps) -> dict[str, Any]:
    return {"accepted": accepted, "p0": p0, "p1": p1, "steps": steps}


def lb(t0, t1, b0, b1, p0, p1) -> dict[str, Any]:
    return {"accepted": True, "t0": t0, "t1": t1, "t0_boundary": b0, "t1_boundary": b1,
            "p0": p0, "p1": p1, "reject_boundary": None}


def lb_reject(boundary: str) -> dict[str, Any]:
    return {"accepted": False, "t0": None, "t1": None, "t0_boundary": None,
            "t1_boundary": None, "p0": None, "p1": None, "reject_boundary": boundary}


NO = "no change"


# =======================================================================================
# clip.outcode
# =======================================================================================

def _oc(name, desc, flags, point, window, expect=None, error=None):
    return hand(f"outcode/{name}", desc, flags, {"point": point, "window": window},
                expect=expect, error=error)


OUTCODE = [
    _oc("inside", "(5, 4) in W = [1,9]x[2,6]: 2 <= 4 <= 6 and 1 <= 5 <= 9, no bit: 0.",
        ["region-inside"], [5.0, 4.0], W, 0),
    _oc("top", "(5, 7): y = 7 > ymax = 6 sets TOP; x in range: 8.", ["region-top"], [5.0, 7.0], W, 8),
    _oc("bottom", "(5, 1): y = 1 < ymin = 2 sets BOTTOM; x in range: 4.", ["region-bottom"], [5.0, 1.0], W, 4),
    _oc("right", "(10, 4): x = 10 > xmax = 9 sets RIGHT; y in range: 2.", ["region-right"], [10.0, 4.0], W, 2),
    _oc("left", "(0, 4): x = 0 < xmin = 1 sets LEFT; y in range: 1. The slide's numbering gives 4 (outcode/lecture-left).",
        ["region-left"], [0.0, 4.0], W, 1),
    _oc("top-left", "(0, 7): TOP (7 > 6) | LEFT (0 < 1) = 8 | 1 = 9.", ["region-top-left"], [0.0, 7.0], W, 9),
    _oc("top-right", "(10, 7): TOP | RIGHT = 8 | 2 = 10.", ["region-top-right"], [10.0, 7.0], W, 10),
    _oc("bottom-left", "(0, 1): BOTTOM | LEFT = 4 | 1 = 5.", ["region-bottom-left"], [0.0, 1.0], W, 5),
    _oc("bottom-right", "(10, 1): BOTTOM | RIGHT = 4 | 2 = 6.", ["region-bottom-right"], [10.0, 1.0], W, 6),
    _oc("on-left-edge", "(1, 4): x = xmin; x < xmin is false (closed window): 0.", ["on-edge"], [1.0, 4.0], W, 0),
    _oc("on-right-edge", "(9, 4): x = xmax; x > xmax is false: 0.", ["on-edge"], [9.0, 4.0], W, 0),
    _oc("on-top-edge", "(5, 6): y = ymax; y > ymax is false: 0.", ["on-edge"], [5.0, 6.0], W, 0),
    _oc("on-bottom-edge", "(5, 2): y = ymin; y < ymin is false: 0.", ["on-edge"], [5.0, 2.0], W, 0),
    _oc("corner-bottom-left", "(1, 2) = (xmin, ymin): all four comparisons false: 0.", ["corner"], [1.0, 2.0], W, 0),
    _oc("corner-top-right", "(9, 6) = (xmax, ymax): 0.", ["corner"], [9.0, 6.0], W, 0),
    _oc("corner-top-left", "(1, 6) = (xmin, ymax): 0.", ["corner"], [1.0, 6.0], W, 0),
    _oc("corner-bottom-right", "(9, 2) = (xmax, ymin): 0.", ["corner"], [9.0, 2.0], W, 0),
    _oc("ulp-above-top", "y = 6.000000000000001 = 6 + 2^-50, one ulp above ymax = 6: TOP = 8.",
        ["ulp-outside"], [5.0, 6.000000000000001], W, 8),
    _oc("ulp-below-top", "y = 5.999999999999999 = 6 - 2^-50, one ulp below ymax: inside, 0.",
        ["ulp-inside"], [5.0, 5.999999999999999], W, 0),
    _oc("ulp-left-of-left", "x = 0.9999999999999999 = 1 - 2^-53, one ulp below xmin = 1: LEFT = 1.",
        ["ulp-outside"], [0.9999999999999999, 4.0], W, 1),
    _oc("ulp-right-of-left", "x = 1.0000000000000002 = 1 + 2^-52, one ulp above xmin: inside, 0.",
        ["ulp-inside"], [1.0000000000000002, 4.0], W, 0),
    _oc("ulp-outside-corner", "(9.000000000000002, 1.9999999999999998): one ulp right of xmax = 9 "
        "(9 + 2^-49) and one ulp below ymin = 2 (2 - 2^-52): BOTTOM | RIGHT = 6.",
        ["ulp-outside", "corner"], [9.000000000000002, 1.9999999999999998], W, 6),
    _oc("negative-zero-point", "(-0.0, -0.0) in U = [0,1]^2: -0.0 < 0.0 is false (they compare equal): 0.",
        ["negative-zero"], [-0.0, -0.0], U, 0),
    _oc("negative-zero-window", "(0.0, 0.0) in the point window {-0.0, -0.0, -0.0, -0.0}: "
        "0.0 > -0.0 and 0.0 < -0.0 are both false: 0.",
        ["negative-zero", "zero-width-window"], [0.0, 0.0],
        {"xmin": -0.0, "ymin": -0.0, "xmax": -0.0, "ymax": -0.0}, 0),
    _oc("negative-window-top-left", "(-3, 1) in B = [-2.5,-0.5]x[-1.5,0.5]: 1 > 0.5 TOP, -3 < -2.5 LEFT: 9.",
        ["negative-window", "region-top-left"], [-3.0, 1.0], B, 9),
    _oc("negative-window-inside", "(-1.25, -0.75) in B: inside, 0.", ["negative-window", "region-inside"],
        [-1.25, -0.75], B, 0),
    _oc("negative-window-bottom-right", "(0, -2) in B: -2 < -1.5 BOTTOM, 0 > -0.5 RIGHT: 6.",
        ["negative-window", "region-bottom-right"], [0.0, -2.0], B, 6),
    _oc("zero-width-on", "(3, 2) in ZW = [3,3]x[0,4]: x = xmin = xmax: 0.", ["zero-width-window"], [3.0, 2.0], ZW, 0),
    _oc("zero-width-right", "(3.5, 2) in ZW: 3.5 > 3 RIGHT: 2.", ["zero-width-window", "region-right"],
        [3.5, 2.0], ZW, 2),
    _oc("zero-width-top-left", "(2.5, 5) in ZW: 5 > 4 TOP, 2.5 < 3 LEFT: 9.", ["zero-width-window", "region-top-left"],
        [2.5, 5.0], ZW, 9),
    _oc("zero-height-below", "(2, 1) in ZH = [0,4]x[2,2]: 1 < 2 BOTTOM: 4.", ["zero-height-window", "region-bottom"],
        [2.0, 1.0], ZH, 4),
    _oc("huge", "(1.7e308, -1.7e308) in HUGE = [-1e300,1e300]^2: BOTTOM | RIGHT = 6 (no arithmetic, no overflow).",
        ["huge", "region-bottom-right"], [1.7e308, -1.7e308], HUGE, 6),
    _oc("subnormal-right", "(1e-323, 0) in [0,5e-324]^2: 2d > d RIGHT: 2.", ["subnormal", "region-right"],
        [1e-323, 0.0], {"xmin": 0.0, "ymin": 0.0, "xmax": 5e-324, "ymax": 5e-324}, 2),
    _oc("subnormal-corner", "(5e-324, 5e-324) in [0,5e-324]^2: the corner (xmax, ymax): 0.", ["subnormal", "corner"],
        [5e-324, 5e-324], {"xmin": 0.0, "ymin": 0.0, "xmax": 5e-324, "ymax": 5e-324}, 0),
    _oc("subnormal-left", "(-5e-324, 0) in [0,5e-324]^2: -d < 0 LEFT: 1.", ["subnormal", "region-left"],
        [-5e-324, 0.0], {"xmin": 0.0, "ymin": 0.0, "xmax": 5e-324, "ymax": 5e-324}, 1),
    _oc("integer-tokens", "JSON integers where reals belong are read as doubles: (10, 7) in "
        "{1, 2, 9, 6} is TOP | RIGHT = 10.", ["integer-token", "region-top-right"], [10, 7],
        {"xmin": 1, "ymin": 2, "xmax": 9, "ymax": 6}, 10),
    _oc("extra-window-key", "Keys beyond the four are ignored: (0, 1) in W plus \"label\": 5.",
        ["extra-key", "region-bottom-left"], [0.0, 1.0],
        {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0, "ymax": 6.0, "label": "W"}, 5),
    # --- errors
    _oc("nan-x", "point.x NaN: validate_point requires finite.", ["nan"], ["NaN", 4.0], W, error="invalid_argument"),
    _oc("nan-y", "point.y NaN.", ["nan"], [5.0, "NaN"], W, error="invalid_argument"),
    _oc("infinity-x", "point.x +Infinity.", ["infinity"], ["Infinity", 4.0], W, error="invalid_argument"),
    _oc("negative-infinity-y", "point.y -Infinity.", ["infinity"], [5.0, "-Infinity"], W, error="invalid_argument"),
    _oc("nan-window-xmin", "window.xmin NaN: validate_window requires finite.", ["nan"], [5.0, 4.0],
        {"xmin": "NaN", "ymin": 2.0, "xmax": 9.0, "ymax": 6.0}, error="invalid_argument"),
    _oc("infinity-window-xmax", "window.xmax +Infinity (an unbounded window is not a window).", ["infinity"],
        [5.0, 4.0], {"xmin": 1.0, "ymin": 2.0, "xmax": "Infinity", "ymax": 6.0}, error="invalid_argument"),
    _oc("negative-infinity-window-ymin", "window.ymin -Infinity.", ["infinity"], [5.0, 4.0],
        {"xmin": 1.0, "ymin": "-Infinity", "xmax": 9.0, "ymax": 6.0}, error="invalid_argument"),
    _oc("nan-window-ymax", "window.ymax NaN.", ["nan"], [5.0, 4.0],
        {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0, "ymax": "NaN"}, error="invalid_argument"),
    _oc("inverted-window-x", "xmin = 9 > xmax = 1: inverted window.", ["inverted-window"], [5.0, 4.0],
        {"xmin": 9.0, "ymin": 2.0, "xmax": 1.0, "ymax": 6.0}, error="invalid_argument"),
    _oc("inverted-window-y", "ymin = 6 > ymax = 2: inverted window.", ["inverted-window"], [5.0, 4.0],
        {"xmin": 1.0, "ymin": 6.0, "xmax": 9.0, "ymax": 2.0}, error="invalid_argument"),
    _oc("point-three-numbers", "A point is exactly two numbers; [5, 4, 0] is mistyped.", ["mistyped-argument"],
        [5.0, 4.0, 0.0], W, error="invalid_argument"),
    _oc("point-one-number", "[5] is not a point.", ["mistyped-argument"], [5.0], W, error="invalid_argument"),
    _oc("string-coordinate", "\"abc\" is none of the three non-finite strings: mistyped.", ["mistyped-argument"],
        ["abc", 4.0], W, error="invalid_argument"),
    _oc("boolean-coordinate", "true is not a number (even where a language treats it as 1).", ["mistyped-argument"],
        [True, 4.0], W, error="invalid_argument"),
    _oc("null-coordinate", "null is not a number.", ["mistyped-argument"], [None, 4.0], W, error="invalid_argument"),
    _oc("window-missing-ymax", "A window without ymax.", ["mistyped-argument"], [5.0, 4.0],
        {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0}, error="invalid_argument"),
    _oc("window-as-array", "A window is an object, not [xmin, ymin, xmax, ymax].", ["mistyped-argument"],
        [5.0, 4.0], [1.0, 2.0, 9.0, 6.0], error="invalid_argument"),
    hand("outcode/missing-point", "No point argument.", ["missing-argument"], {"window": W},
         error="invalid_argument"),
    hand("outcode/missing-window", "No window argument.", ["missing-argument"], {"point": [5.0, 4.0]},
         error="invalid_argument"),
    hand("outcode/lecture-inside", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (5, 4) in W is inside = 0 (spec numbering: 0).",
         ["numbering-lecture", "region-inside"], {"point": [5.0, 4.0], "window": W, "numbering": "lecture"}, expect=0),
    hand("outcode/lecture-top", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (5, 7) in W is above: 1000 = 8 (spec numbering: 8).",
         ["numbering-lecture", "region-top"], {"point": [5.0, 7.0], "window": W, "numbering": "lecture"}, expect=8),
    hand("outcode/lecture-bottom", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (5, 1) in W is below: 0010 = 2 (spec numbering: 4).",
         ["numbering-lecture", "region-bottom"], {"point": [5.0, 1.0], "window": W, "numbering": "lecture"}, expect=2),
    hand("outcode/lecture-left", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (0, 4) in W is left: 0100 = 4 (spec numbering: 1).",
         ["numbering-lecture", "region-left"], {"point": [0.0, 4.0], "window": W, "numbering": "lecture"}, expect=4),
    hand("outcode/lecture-right", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (10, 4) in W is right: 0001 = 1 (spec numbering: 2).",
         ["numbering-lecture", "region-right"], {"point": [10.0, 4.0], "window": W, "numbering": "lecture"}, expect=1),
    hand("outcode/lecture-top-left", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (0, 7) in W is above and left: 1100 = 12 (spec numbering: 9).",
         ["numbering-lecture", "region-top-left"], {"point": [0.0, 7.0], "window": W, "numbering": "lecture"}, expect=12),
    hand("outcode/lecture-top-right", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (10, 7) in W is above and right: 1001 = 9 (spec numbering: 10).",
         ["numbering-lecture", "region-top-right"], {"point": [10.0, 7.0], "window": W, "numbering": "lecture"}, expect=9),
    hand("outcode/lecture-bottom-left", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (0, 1) in W is below and left: 0110 = 6 (spec numbering: 5).",
         ["numbering-lecture", "region-bottom-left"], {"point": [0.0, 1.0], "window": W, "numbering": "lecture"}, expect=6),
    hand("outcode/lecture-bottom-right", "numbering lecture, the slide's diagram (above 8, left 4, below 2, right 1): (10, 1) in W is below and right: 0011 = 3 (spec numbering: 6).",
         ["numbering-lecture", "region-bottom-right"], {"point": [10.0, 1.0], "window": W, "numbering": "lecture"}, expect=3),
    hand("outcode/numbering-spec-explicit", "numbering spec is the default: (0, 7) is TOP | LEFT = 9.",
         ["numbering-spec", "region-top-left"], {"point": [0.0, 7.0], "window": W, "numbering": "spec"}, expect=9),
    hand("outcode/lecture-on-edge", "numbering lecture keeps the closed window: (1, 6), the top-left corner, is 0.",
         ["numbering-lecture", "corner", "on-edge"], {"point": [1.0, 6.0], "window": W, "numbering": "lecture"},
         expect=0),
    hand("outcode/unknown-numbering", "numbering is an enum: spec or lecture.", ["numbering-spec", "mistyped-argument"],
         {"point": [5.0, 4.0], "window": W, "numbering": "fvd"}, error="invalid_argument"),
    hand("outcode/numbering-not-a-string", "numbering 1 is not one of the strings.", ["numbering-spec", "mistyped-argument"],
         {"point": [5.0, 4.0], "window": W, "numbering": 1}, error="invalid_argument"),
]


# =======================================================================================
# clip.cs_classify
# =======================================================================================

def _cc(name, desc, flags, p0, p1, window, expect=None, error=None):
    return hand(f"cs-classify/{name}", desc, flags, seg(p0, p1, window), expect=expect, error=error)


CS_CLASSIFY = [
    _cc("inside", "(2,3), (8,5) in W: outcodes 0 | 0 = 0: accept.", ["inside"], [2.0, 3.0], [8.0, 5.0], W, "accept"),
    _cc("region-top", "(2,7), (8,8): outcodes 8 & 8 = 8 != 0: reject.", ["region-top"], [2.0, 7.0], [8.0, 8.0], W, "reject"),
    _cc("region-bottom", "(2,1), (8,0): 4 & 4 = 4: reject.", ["region-bottom"], [2.0, 1.0], [8.0, 0.0], W, "reject"),
    _cc("region-left", "(0,3), (-1,5): 1 & 1 = 1: reject.", ["region-left"], [0.0, 3.0], [-1.0, 5.0], W, "reject"),
    _cc("region-right", "(10,3), (12,5): 2 & 2: reject.", ["region-right"], [10.0, 3.0], [12.0, 5.0], W, "reject"),
    _cc("region-top-left", "(0,7), (-2,8): 9 & 9: reject.", ["region-top-left"], [0.0, 7.0], [-2.0, 8.0], W, "reject"),
    _cc("region-top-right", "(10,7), (11,9): 10 & 10: reject.", ["region-top-right"], [10.0, 7.0], [11.0, 9.0], W, "reject"),
    _cc("region-bottom-left", "(0,1), (-1,0): 5 & 5: reject.", ["region-bottom-left"], [0.0, 1.0], [-1.0, 0.0], W, "reject"),
    _cc("region-bottom-right", "(10,1), (12,-1): 6 & 6: reject.", ["region-bottom-right"], [10.0, 1.0], [12.0, -1.0], W, "reject"),
    _cc("top-left-to-top-right", "(0,7), (10,7): 9 & 10 = 8 (both above): reject, although they lie in different regions.",
        ["outside-shared-bit"], [0.0, 7.0], [10.0, 7.0], W, "reject"),
    _cc("top-left-to-bottom-left", "(0,7), (0,1): 9 & 5 = 1 (both left): reject.", ["outside-shared-bit"],
        [0.0, 7.0], [0.0, 1.0], W, "reject"),
    _cc("bottom-left-to-top-right", "(0,1), (10,7): 5 & 10 = 0 and 5 | 10 != 0: clip.", ["both-outside-crossing"],
        [0.0, 1.0], [10.0, 7.0], W, "clip"),
    _cc("crossing-one", "(-1,3), (3,5): 1 | 0 != 0, 1 & 0 = 0: clip.", ["crossing-one"], [-1.0, 3.0], [3.0, 5.0], W, "clip"),
    _cc("crossing-left-right", "(-15,3), (17,5): 1 & 2 = 0: clip.", ["crossing-two"], [-15.0, 3.0], [17.0, 5.0], W, "clip"),
    _cc("misses-but-clip", "(0,5), (1.5,7): outcodes 1 and 8 share no bit, so the trivial test says clip, though "
        "the segment passes above the corner (1,6) (at x = 1 it is at y = 5 + 4/3 > 6).",
        ["outside-not-trivial"], [0.0, 5.0], [1.5, 7.0], W, "clip"),
    _cc("corner-touch", "(0,5), (2,7) passes through the corner (1,6) only: outcodes 1, 8: clip.", ["corner-touch"],
        [0.0, 5.0], [2.0, 7.0], W, "clip"),
    _cc("edge-touch", "(5,6) on the top edge, (7,8) above: 0 | 8 != 0, 0 & 8 = 0: clip.", ["edge-touch"],
        [5.0, 6.0], [7.0, 8.0], W, "clip"),
    _cc("along-left-edge", "(1,3), (1,5) on x = xmin: both outcodes 0: accept.", ["along-edge"],
        [1.0, 3.0], [1.0, 5.0], W, "accept"),
    _cc("along-top-edge-line-outside", "(10,6), (12,6) on the line y = ymax but right of the window: 2 & 2: reject.",
        ["along-edge", "region-right"], [10.0, 6.0], [12.0, 6.0], W, "reject"),
    _cc("corner-to-corner", "(1,2), (9,6): opposite corners, both 0: accept.", ["corner"], [1.0, 2.0], [9.0, 6.0], W, "accept"),
    _cc("zero-length-inside", "(4,4), (4,4): accept.", ["zero-length"], [4.0, 4.0], [4.0, 4.0], W, "accept"),
    _cc("zero-length-outside", "(10,7), (10,7): 10 & 10: reject.", ["zero-length"], [10.0, 7.0], [10.0, 7.0], W, "reject"),
    _cc("zero-length-on-edge", "(5,2), (5,2) on the bottom edge: accept.", ["zero-length", "on-edge"],
        [5.0, 2.0], [5.0, 2.0], W, "accept"),
    _cc("zero-length-on-corner", "(9,6), (9,6): accept.", ["zero-length", "corner"], [9.0, 6.0], [9.0, 6.0], W, "accept"),
    _cc("vertical-crossing", "(5,0), (5,8): 4 | 8, 4 & 8 = 0: clip.", ["vertical", "crossing-two"],
        [5.0, 0.0], [5.0, 8.0], W, "clip"),
    _cc("ulp-above-both", "(5, 6+2^-50), (5, 7): both TOP (6.000000000000001 > 6): reject.", ["ulp-outside"],
        [5.0, 6.000000000000001], [5.0, 7.0], W, "reject"),
    _cc("ulp-straddling-top", "(5, 6-2^-50), (5, 6+2^-50): outcodes 0 and 8: clip.", ["ulp-inside", "ulp-outside"],
        [5.0, 5.999999999999999], [5.0, 6.000000000000001], W, "clip"),
    _cc("ulp-outside-left-and-right", "(1-2^-53, 4), (9+2^-49, 4): one ulp outside each side: 1, 2: clip.",
        ["ulp-outside", "horizontal"], [0.9999999999999999, 4.0], [9.000000000000002, 4.0], W, "clip"),
    _cc("huge-no-overflow-check", "(-1.7e308, 4), (1.7e308, 4) in W: outcodes 1, 2: clip. cs_classify only "
        "compares, so it does not check the clip domain (x1 - x0 would overflow).", ["huge"],
        [-1.7e308, 4.0], [1.7e308, 4.0], W, "clip"),
    _cc("subnormal", "(-d, d), (3d, d) in [0,2d]^2, d = 5e-324: LEFT, RIGHT: clip.", ["subnormal"],
        [-5e-324, 5e-324], [1.5e-323, 5e-324], SUB, "clip"),
    _cc("negative-zero", "(-0.0, -0.0), (1, 1) in U: -0.0 compares equal to xmin = 0.0: accept.", ["negative-zero"],
        [-0.0, -0.0], [1.0, 1.0], U, "accept"),
    _cc("negative-window", "(-6.5,-1.5), (1.5,0.5) in B: outcodes 1 (y = ymin is inside) and 2 (y = ymax): clip.",
        ["negative-window"], [-6.5, -1.5], [1.5, 0.5], B, "clip"),
    _cc("zero-width-window-crossing", "(1,1), (5,3) in ZW = [3,3]x[0,4]: LEFT, RIGHT: clip.", ["zero-width-window"],
        [1.0, 1.0], [5.0, 3.0], ZW, "clip"),
    _cc("zero-width-window-along", "(3,1), (3,3) in ZW: both on the window: accept.", ["zero-width-window", "along-edge"],
        [3.0, 1.0], [3.0, 3.0], ZW, "accept"),
    _cc("integer-tokens", "Integer JSON tokens: (0,1), (10,7) in {1,2,9,6}: 5, 10: clip.", ["integer-token"],
        [0, 1], [10, 7], {"xmin": 1, "ymin": 2, "xmax": 9, "ymax": 6}, "clip"),
    # --- errors
    _cc("nan-p0-x", "p0.x NaN.", ["nan"], ["NaN", 3.0], [8.0, 5.0], W, error="invalid_argument"),
    _cc("infinity-p0-y", "p0.y +Infinity.", ["infinity"], [2.0, "Infinity"], [8.0, 5.0], W, error="invalid_argument"),
    _cc("negative-infinity-p1-x", "p1.x -Infinity: not trivially rejected, an error.", ["infinity"], [2.0, 3.0],
        ["-Infinity", 5.0], W, error="invalid_argument"),
    _cc("nan-p1-y", "p1.y NaN.", ["nan"], [2.0, 3.0], [8.0, "NaN"], W, error="invalid_argument"),
    _cc("nan-window-xmin", "window.xmin NaN.", ["nan"], [2.0, 3.0], [8.0, 5.0],
        {"xmin": "NaN", "ymin": 2.0, "xmax": 9.0, "ymax": 6.0}, error="invalid_argument"),
    _cc("infinity-window-ymax", "window.ymax +Infinity.", ["infinity"], [2.0, 3.0], [8.0, 5.0],
        {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0, "ymax": "Infinity"}, error="invalid_argument"),
    _cc("inverted-window", "xmin 9 > xmax 1.", ["inverted-window"], [2.0, 3.0], [8.0, 5.0],
        {"xmin": 9.0, "ymin": 2.0, "xmax": 1.0, "ymax": 6.0}, error="invalid_argument"),
    _cc("point-three-numbers", "p1 = [8, 5, 1].", ["mistyped-argument"], [2.0, 3.0], [8.0, 5.0, 1.0], W,
        error="invalid_argument"),
    _cc("string-coordinate", "p1.x \"abc\".", ["mistyped-argument"], [2.0, 3.0], ["abc", 5.0], W, error="invalid_argument"),
    _cc("boolean-coordinate", "p0.y false.", ["mistyped-argument"], [2.0, False], [8.0, 5.0], W, error="invalid_argument"),
    _cc("window-missing-ymax", "window without ymax.", ["mistyped-argument"], [2.0, 3.0], [8.0, 5.0],
        {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0}, error="invalid_argument"),
    hand("cs-classify/missing-p1", "No p1.", ["missing-argument"], {"p0": [2.0, 3.0], "window": W},
         error="invalid_argument"),
]


# =======================================================================================
# clip.cohen_sutherland
# =======================================================================================

def _cs(name, desc, flags, p0, p1, window, expect=None, error=None, derivation=None, acceptable=None):
    return hand(f"cs/{name}", desc, flags, seg(p0, p1, window), expect=expect, error=error,
                derivation=derivation, acceptable=acceptable)


def _trivial_reject(name, flag, p0, p1, c):
    return _cs(name, f"Both endpoints in one outer region (outcodes {c} and {c}): trivially rejected at "
               "the first (top) iteration, no steps.", [flag], p0, p1, W, cs(False, None, None, []))


COHEN_SUTHERLAND = [
    _cs("inside", "(2,3)-(8,5) in W: both outcodes 0, accepted at the first trivial test; "
        "endpoints returned bit for bit, no steps.", ["inside"], [2.0, 3.0], [8.0, 5.0], W,
        cs(True, [2.0, 3.0], [8.0, 5.0], [])),
    _trivial_reject("region-top", "region-top", [2.0, 7.0], [8.0, 8.0], 8),
    _trivial_reject("region-bottom", "region-bottom", [2.0, 1.0], [8.0, 0.0], 4),
    _trivial_reject("region-left", "region-left", [0.0, 3.0], [-1.0, 5.0], 1),
    _trivial_reject("region-right", "region-right", [10.0, 3.0], [12.0, 5.0], 2),
    _trivial_reject("region-top-left", "region-top-left", [0.0, 7.0], [-2.0, 8.0], 9),
    _trivial_reject("region-top-right", "region-top-right", [10.0, 7.0], [11.0, 9.0], 10),
    _trivial_reject("region-bottom-left", "region-bottom-left", [0.0, 1.0], [-1.0, 0.0], 5),
    _trivial_reject("region-bottom-right", "region-bottom-right", [10.0, 1.0], [12.0, -1.0], 6),
    _cs("crossing-left", "(-1,3)-(3,5) crosses x = xmin: p0 replaced by the left step.", ["crossing-one"],
        [-1.0, 3.0], [3.0, 5.0], W, cs(True, [1.0, 4.0], [3.0, 5.0], [step("left", "p0", [1.0, 4.0])]),
        derivation="outcodes 1, 0. top: no TOP bit. left: c0 & LEFT, r = (-1,3), o = (3,5): "
        "t = (1 - -1)/(3 - -1) = 2/4 = 0.5; y = 3 + 0.5*(5 - 3) = 4; clamp_between(4, 3, 5) = 4 -> p0 = [1, 4]. "
        "bottom: outcodes 0, 0: accept."),
    _cs("crossing-left-reversed", "(3,5)-(-1,3): the same segment reversed; now p1 is replaced.",
        ["crossing-one", "reversed"], [3.0, 5.0], [-1.0, 3.0], W,
        cs(True, [3.0, 5.0], [1.0, 4.0], [step("left", "p1", [1.0, 4.0])]),
        derivation="outcodes 0, 1. left: c1 & LEFT, r = (-1,3), o = (3,5): t = 0.5, y = 4 -> p1 = [1, 4]. "
        "bottom: accept."),
    _cs("crossing-top", "(5,4)-(7,8) crosses y = ymax.", ["crossing-one"], [5.0, 4.0], [7.0, 8.0], W,
        cs(True, [5.0, 4.0], [6.0, 6.0], [step("top", "p1", [6.0, 6.0])]),
        derivation="outcodes 0, 8. top: r = (7,8), o = (5,4): t = (6 - 8)/(4 - 8) = 0.5; "
        "x = 7 + 0.5*(5 - 7) = 6; clamp_between(6, 7, 5) = clamp(6, 5, 7) = 6 -> p1 = [6, 6]. left: accept."),
    _cs("crossing-bottom", "(3,0)-(5,4) crosses y = ymin.", ["crossing-one"], [3.0, 0.0], [5.0, 4.0], W,
        cs(True, [4.0, 2.0], [5.0, 4.0], [step("bottom", "p0", [4.0, 2.0])]),
        derivation="outcodes 4, 0. top, left: no bit. bottom: r = (3,0), o = (5,4): t = (2 - 0)/(4 - 0) = 0.5; "
        "x = 3 + 0.5*2 = 4 -> p0 = [4, 2]. right: accept."),
    _cs("crossing-right", "(7,3)-(11,5) crosses x = xmax; the last boundary, so the loop ends in accept.",
        ["crossing-one"], [7.0, 3.0], [11.0, 5.0], W,
        cs(True, [7.0, 3.0], [9.0, 4.0], [step("right", "p1", [9.0, 4.0])]),
        derivation="outcodes 0, 2. top, left, bottom: no bit, no step. right: r = (11,5), o = (7,3): "
        "t = (9 - 11)/(7 - 11) = 0.5; y = 5 + 0.5*(3 - 5) = 4; clamp_between(4, 5, 3) = 4 -> p1 = [9, 4]. "
        "Loop ends: accepted (the lemma)."),
    _cs("crossing-left-and-right", "(-15,3)-(17,5): both endpoints outside, crossing left and right.",
        ["crossing-two"], [-15.0, 3.0], [17.0, 5.0], W,
        cs(True, [1.0, 4.0], [9.0, 4.5], [step("left", "p0", [1.0, 4.0]), step("right", "p1", [9.0, 4.5])]),
        derivation="outcodes 1, 2. top: none. left: r = (-15,3), o = (17,5): t = 16/32 = 0.5, y = 3 + 0.5*2 = 4 "
        "-> p0 = [1, 4]. bottom: none. right: r = (17,5), o = current p0 = (1,4): t = (9 - 17)/(1 - 17) = 0.5; "
        "y = 5 + 0.5*(4 - 5) = 4.5; clamp_between(4.5, 5, 4) = 4.5 -> p1 = [9, 4.5]. Loop ends: accepted."),
    _cs("crossing-top-and-bottom", "(4,14)-(6,-2): crossing top then bottom; the bottom step uses the "
        "already replaced p0.", ["crossing-two"], [4.0, 14.0], [6.0, -2.0], W,
        cs(True, [5.0, 6.0], [5.5, 2.0], [step("top", "p0", [5.0, 6.0]), step("bottom", "p1", [5.5, 2.0])]),
        derivation="outcodes 8, 4. top: r = (4,14), o = (6,-2): t = (6 - 14)/(-2 - 14) = 0.5; x = 4 + 0.5*2 = 5 "
        "-> p0 = [5, 6]. left: none. bottom: r = (6,-2), o = (5,6): t = (2 - -2)/(6 - -2) = 0.5; "
        "x = 6 + 0.5*(5 - 6) = 5.5; clamp_between(5.5, 6, 5) = 5.5 -> p1 = [5.5, 2]. right: accept."),
    _cs("both-outside-corner-regions", "(-5,-6) (bottom-left) to (11,18) (top-right): outcodes 5 and 10 share no "
        "bit; the segment crosses the window from the left edge to the top edge.",
        ["both-outside-crossing", "crossing-two"], [-5.0, -6.0], [11.0, 18.0], W,
        cs(True, [1.0, 3.0], [3.0, 6.0], [step("top", "p1", [3.0, 6.0]), step("left", "p0", [1.0, 3.0])]),
        derivation="top: c1 & TOP, r = (11,18), o = (-5,-6): t = (6 - 18)/(-6 - 18) = 0.5; x = 11 + 0.5*(-16) = 3; "
        "clamp_between(3, 11, -5) = 3 -> p1 = [3, 6] (outcode 0). left: c0 = 5 & LEFT: r = (-5,-6), o = (3,6): "
        "t = (1 - -5)/(3 - -5) = 6/8 = 0.75; y = -6 + 0.75*12 = 3 -> p0 = [1, 3]. bottom: both 0: accept. "
        "The BOTTOM bit of p0 was cured by the left step, so no bottom step."),
    _cs("both-outside-corner-regions-reversed", "(11,18)-(-5,-6): the reverse; top replaces p0, left replaces p1.",
        ["both-outside-crossing", "reversed"], [11.0, 18.0], [-5.0, -6.0], W,
        cs(True, [3.0, 6.0], [1.0, 3.0], [step("top", "p0", [3.0, 6.0]), step("left", "p1", [1.0, 3.0])]),
        derivation="top: c0 = 10 & TOP: r = (11,18), o = (-5,-6): t = 0.5, x = 3 -> p0 = [3, 6]. "
        "left: c1 = 5 & LEFT: r = (-5,-6), o = (3,6): t = 0.75, y = 3 -> p1 = [1, 3]. bottom: accept."),
    _cs("outside-rejected-after-step", "(0,5)-(1.5,7) passes above the corner (1,6): not trivially rejected "
        "(outcodes 1, 8); rejected after the top step, which stays in the steps list.",
        ["outside-not-trivial"], [0.0, 5.0], [1.5, 7.0], W,
        cs(False, None, None, [step("top", "p1", [0.75, 6.0])]),
        derivation="top: c1 & TOP, r = (1.5,7), o = (0,5): t = (6 - 7)/(5 - 7) = 0.5; x = 1.5 + 0.5*(0 - 1.5) = 0.75; "
        "clamp_between(0.75, 1.5, 0) = 0.75 -> p1 = [0.75, 6], outcode 1 (y = 6 is not above). "
        "left: outcodes 1 & 1 != 0: reject."),
    _cs("corner-touch", "(0,5)-(2,7) passes through the corner (1,6) only: accepted as one point "
        "(closed window).", ["corner-touch"], [0.0, 5.0], [2.0, 7.0], W,
        cs(True, [1.0, 6.0], [1.0, 6.0], [step("top", "p1", [1.0, 6.0]), step("left", "p0", [1.0, 6.0])]),
        derivation="top: r = (2,7), o = (0,5): t = (6 - 7)/(5 - 7) = 0.5; x = 2 + 0.5*(0 - 2) = 1 -> p1 = [1, 6] "
        "(outcode 0: on the corner). left: c0 = 1: r = (0,5), o = (1,6): t = (1 - 0)/(1 - 0) = 1; "
        "y = 5 + 1*(6 - 5) = 6; clamp_between(6, 5, 6) = 6 -> p0 = [1, 6]. bottom: accept."),
    _cs("edge-touch-endpoint", "(5,6) on the top edge, (7,8) above: the segment meets the window in its "
        "endpoint p0 only: accepted as one point.", ["edge-touch"], [5.0, 6.0], [7.0, 8.0], W,
        cs(True, [5.0, 6.0], [5.0, 6.0], [step("top", "p1", [5.0, 6.0])]),
        derivation="outcodes 0, 8. top: r = (7,8), o = (5,6): t = (6 - 8)/(6 - 8) = 1; x = 7 + 1*(5 - 7) = 5; "
        "clamp_between(5, 7, 5) = 5 -> p1 = [5, 6]. left: accept."),
    _cs("edge-touch-bottom", "(3,0) below, (4,2) on the bottom edge: one-point touch from outside.",
        ["edge-touch", "reversed"], [3.0, 0.0], [4.0, 2.0], W,
        cs(True, [4.0, 2.0], [4.0, 2.0], [step("bottom", "p0", [4.0, 2.0])]),
        derivation="outcodes 4, 0. bottom: r = (3,0), o = (4,2): t = (2 - 0)/(2 - 0) = 1; x = 3 + 1*1 = 4; "
        "clamp_between(4, 3, 4) = 4 -> p0 = [4, 2]. right: accept."),
    _cs("along-top-edge", "(-3,6)-(5,6) lies on y = ymax, partly outside on the left: accepted, the part on "
        "the edge.", ["along-edge", "horizontal"], [-3.0, 6.0], [5.0, 6.0], W,
        cs(True, [1.0, 6.0], [5.0, 6.0], [step("left", "p0", [1.0, 6.0])]),
        derivation="outcodes 1 (y = 6 is not above), 0. top: none. left: r = (-3,6), o = (5,6): t = 4/8 = 0.5; "
        "y = 6 + 0.5*0 = 6 -> p0 = [1, 6]. bottom: accept."),
    _cs("along-left-edge", "(1,3)-(1,5) on x = xmin, wholly on the edge: accepted unchanged.",
        ["along-edge", "vertical"], [1.0, 3.0], [1.0, 5.0], W, cs(True, [1.0, 3.0], [1.0, 5.0], []),
        derivation="outcodes 0, 0 (x = xmin is inside): trivially accepted."),
    _cs("along-bottom-edge-both-sides", "(-3,2)-(13,2) on y = ymin, sticking out on both sides.",
        ["along-edge", "horizontal"], [-3.0, 2.0], [13.0, 2.0], W,
        cs(True, [1.0, 2.0], [9.0, 2.0], [step("left", "p0", [1.0, 2.0]), step("right", "p1", [9.0, 2.0])]),
        derivation="outcodes 1, 2. left: r = (-3,2), o = (13,2): t = 4/16 = 0.25, y = 2 + 0.25*0 = 2 -> p0 = [1, 2]. "
        "bottom: none (y = ymin is inside). right: r = (13,2), o = (1,2): t = (9 - 13)/(1 - 13) = fl(1/3) > 0; "
        "y = 2 + t*0.0 = 2 + 0.0 = 2 (t's rounding cannot matter) -> p1 = [9, 2]. Loop ends: accepted."),
    _cs("along-right-edge-down", "(9,4)-(9,0) on x = xmax, leaving through the bottom.",
        ["along-edge", "vertical"], [9.0, 4.0], [9.0, 0.0], W,
        cs(True, [9.0, 4.0], [9.0, 2.0], [step("bottom", "p1", [9.0, 2.0])]),
        derivation="outcodes 0, 4. bottom: r = (9,0), o = (9,4): t = 2/4 = 0.5; x = 9 + 0.5*(9 - 9) = 9 -> "
        "p1 = [9, 2]. right: outcodes 0 (x = xmax): accept."),
    _cs("along-edge-line-outside", "(10,6)-(12,6) on the line y = ymax but right of the window: rejected.",
        ["along-edge", "region-right"], [10.0, 6.0], [12.0, 6.0], W, cs(False, None, None, []),
        derivation="outcodes 2, 2 (y = 6 is not above): trivially rejected."),
    _cs("zero-length-inside", "(4,4)-(4,4): accepted, the point itself.", ["zero-length"], [4.0, 4.0], [4.0, 4.0], W,
        cs(True, [4.0, 4.0], [4.0, 4.0], [])),
    _cs("zero-length-outside", "(10,7)-(10,7): outcodes 10, 10: rejected.", ["zero-length"], [10.0, 7.0], [10.0, 7.0], W,
        cs(False, None, None, [])),
    _cs("zero-length-on-edge", "(5,2)-(5,2) on the bottom edge: accepted.", ["zero-length", "on-edge"],
        [5.0, 2.0], [5.0, 2.0], W, cs(True, [5.0, 2.0], [5.0, 2.0], [])),
    _cs("zero-length-on-corner", "(9,6)-(9,6) on the top-right corner: accepted.", ["zero-length", "corner"],
        [9.0, 6.0], [9.0, 6.0], W, cs(True, [9.0, 6.0], [9.0, 6.0], [])),
    _cs("vertical-through", "(5,0)-(5,8) crosses bottom and top.", ["vertical", "crossing-two"],
        [5.0, 0.0], [5.0, 8.0], W,
        cs(True, [5.0, 2.0], [5.0, 6.0], [step("top", "p1", [5.0, 6.0]), step("bottom", "p0", [5.0, 2.0])]),
        derivation="outcodes 4, 8. top: r = (5,8), o = (5,0): t = (6 - 8)/(0 - 8) = 0.25; x = 5 + 0.25*0 = 5 -> p1 = [5, 6]. "
        "bottom: r = (5,0), o = (5,6): t = fl(2/6) > 0; x = 5 + t*0.0 = 5 -> p0 = [5, 2]. right: accept."),
    _cs("horizontal-through", "(-7,3)-(25,3) crosses left and right.", ["horizontal", "crossing-two"],
        [-7.0, 3.0], [25.0, 3.0], W,
        cs(True, [1.0, 3.0], [9.0, 3.0], [step("left", "p0", [1.0, 3.0]), step("right", "p1", [9.0, 3.0])]),
        derivation="left: r = (-7,3), o = (25,3): t = 8/32 = 0.25, y = 3 + 0.25*0 = 3 -> p0 = [1, 3]. "
        "right: r = (25,3), o = (1,3): t = fl(16/24) > 0, y = 3 + t*0.0 = 3 -> p1 = [9, 3]."),
    _cs("negative-window", "(-6.5,-1.5)-(1.5,0.5) in B = [-2.5,-0.5]x[-1.5,0.5]: endpoints on the lines "
        "y = ymin and y = ymax but outside in x.", ["negative-window", "crossing-two"],
        [-6.5, -1.5], [1.5, 0.5], B,
        cs(True, [-2.5, -0.5], [-0.5, 0.0], [step("left", "p0", [-2.5, -0.5]), step("right", "p1", [-0.5, 0.0])]),
        derivation="outcodes 1, 2. left: r = (-6.5,-1.5), o = (1.5,0.5): t = (-2.5 + 6.5)/(1.5 + 6.5) = 4/8 = 0.5; "
        "y = -1.5 + 0.5*2 = -0.5 -> p0 = [-2.5, -0.5]. right: r = (1.5,0.5), o = (-2.5,-0.5): "
        "t = (-0.5 - 1.5)/(-2.5 - 1.5) = 0.5; y = 0.5 + 0.5*(-1) = 0.0 -> p1 = [-0.5, 0.0]."),
    _cs("zero-width-window", "(1,1)-(5,3) crossing ZW = [3,3]x[0,4]: the window is a segment; the result is "
        "the one crossing point.", ["zero-width-window"], [1.0, 1.0], [5.0, 3.0], ZW,
        cs(True, [3.0, 2.0], [3.0, 2.0], [step("left", "p0", [3.0, 2.0]), step("right", "p1", [3.0, 2.0])]),
        derivation="outcodes 1, 2. left: r = (1,1), o = (5,3): t = 2/4 = 0.5, y = 1 + 0.5*2 = 2 -> p0 = [3, 2]. "
        "right: r = (5,3), o = (3,2): t = (3 - 5)/(3 - 5) = 1; y = 3 + 1*(2 - 3) = 2 -> p1 = [3, 2]."),
    _cs("zero-height-window-along", "(-2,2)-(6,2) along ZH = [0,4]x[2,2].", ["zero-height-window", "along-edge"],
        [-2.0, 2.0], [6.0, 2.0], ZH,
        cs(True, [0.0, 2.0], [4.0, 2.0], [step("left", "p0", [0.0, 2.0]), step("right", "p1", [4.0, 2.0])]),
        derivation="outcodes 1, 2. left: t = (0 + 2)/(6 + 2) = 0.25, y = 2 + 0.25*0 = 2 -> p0 = [0, 2]. "
        "right: r = (6,2), o = (0,2): t = fl(2/6), y = 2 + t*0.0 = 2 -> p1 = [4, 2]."),
    _cs("zero-height-window-crossing", "(1,0)-(3,4) crossing ZH: one point.", ["zero-height-window"],
        [1.0, 0.0], [3.0, 4.0], ZH,
        cs(True, [2.0, 2.0], [2.0, 2.0], [step("top", "p1", [2.0, 2.0]), step("bottom", "p0", [2.0, 2.0])]),
        derivation="outcodes 4, 8. top: r = (3,4), o = (1,0): t = (2 - 4)/(0 - 4) = 0.5; x = 3 + 0.5*(1 - 3) = 2 -> "
        "p1 = [2, 2]. bottom: r = (1,0), o = (2,2): t = 2/2 = 1; x = 1 + 1*1 = 2 -> p0 = [2, 2]."),
    _cs("huge-crossing", "(-2e300,-1e300)-(0,1e300) in HUGE = [-1e300,1e300]^2: differences of 1e300-sized "
        "values stay finite.", ["huge", "crossing-one"], [-2e300, -1e300], [0.0, 1e300], HUGE,
        cs(True, [-1e300, 0.0], [0.0, 1e300], [step("left", "p0", [-1e300, 0.0])]),
        derivation="A = fl(1e300); 2e300 is 2A exactly (doubling maps the nearest double to the nearest double). "
        "outcodes 1, 0. left: r = (-2A,-A), o = (0,A): t = (-A + 2A)/(0 + 2A) = A/2A = 0.5; "
        "y = -A + 0.5*(A + A) = -A + A = 0.0 -> p0 = [-1e300, 0.0]. bottom: accept."),
    _cs("huge-near-max-no-overflow", "(max, 0)-(1e308, 0) in [0, max]x[0,1], max = 1.7976931348623157e308: "
        "every clip-domain difference is finite, so no error.", ["huge"],
        [1.7976931348623157e308, 0.0], [1e308, 0.0], MAXW, cs(True, [1.7976931348623157e308, 0.0], [1e308, 0.0], []),
        derivation="clip_domain: 1e308 - max ~ -8e307, 0 - 0, max - 0 = max, max - max = 0, 0, 1: all finite. "
        "outcodes 0 (x = xmax), 0: accept."),
    _cs("overflow-dx", "(-1.7e308,4)-(1.7e308,4): x1 - x0 = 3.4e308 overflows: out_of_range, although the segment crosses the window.", ["overflow"],
        [-1.7e308, 4.0], [1.7e308, 4.0], W, error="out_of_range"),
    _cs("overflow-dy", "(5,1.7e308)-(5,-1.7e308): y1 - y0 overflows.", ["overflow"],
        [5.0, 1.7e308], [5.0, -1.7e308], W, error="out_of_range"),
    _cs("overflow-q-on-edge", "(1.7e308,0.5) twice in [-1.7e308,1.7e308]x[0,1]: geometrically a point on the "
        "right edge, but x0 - xmin = 3.4e308 overflows: out_of_range (the shared clip domain).",
        ["overflow", "zero-length"], [1.7e308, 0.5], [1.7e308, 0.5], WIDE, error="out_of_range"),
    _cs("overflow-xmax-minus-x0", "(-1.7e308,0.5)-(0,0.5) in [-1.7e308,1.7e308]x[0,1]: xmax - x0 overflows.",
        ["overflow"], [-1.7e308, 0.5], [0.0, 0.5], WIDE, error="out_of_range"),
    _cs("subnormal", "(-d,d)-(3d,d) in [0,2d]^2, d = 5e-324: subnormal arithmetic is exact here.", ["subnormal"],
        [-5e-324, 5e-324], [1.5e-323, 5e-324], SUB,
        cs(True, [0.0, 5e-324], [1e-323, 5e-324], [step("left", "p0", [0.0, 5e-324]), step("right", "p1", [1e-323, 5e-324])]),
        derivation="outcodes 1, 2. left: r = (-d,d), o = (3d,d): t = (0 + d)/(3d + d) = d/4d = 0.25; "
        "y = d + 0.25*(d - d) = d -> p0 = [0.0, 5e-324]. right: r = (3d,d), o = (0,d): t = (2d - 3d)/(0 - 3d) = fl(1/3); "
        "y = d + t*0.0 = d -> p1 = [1e-323, 5e-324]."),
    _cs("negative-zero-kept", "(-0.0,-0.0)-(2,0.5) in Q = [-1,1]^2: p0 is never replaced, so it comes back "
        "as -0.0 bit for bit.", ["negative-zero", "crossing-one"], [-0.0, -0.0], [2.0, 0.5], Q,
        cs(True, [-0.0, -0.0], [1.0, 0.25], [step("right", "p1", [1.0, 0.25])]),
        derivation="outcodes 0, 2. right: r = (2,0.5), o = (-0.0,-0.0): t = (1 - 2)/(-0.0 - 2) = 0.5; "
        "y = 0.5 + 0.5*(-0.0 - 0.5) = 0.5 - 0.25 = 0.25; clamp_between(0.25, 0.5, -0.0) = 0.25 -> p1 = [1, 0.25]."),
    _cs("negative-zero-on-edge", "(-0.0,0)-(-0.0,1) in U: on the left edge x = 0.0 (-0.0 compares equal): "
        "accepted, -0.0 kept.", ["negative-zero", "along-edge"], [-0.0, 0.0], [-0.0, 1.0], U,
        cs(True, [-0.0, 0.0], [-0.0, 1.0], [])),
    _cs("negative-zero-touch", "(-0.0,0.5)-(-1,0.5) in U: touches the left edge at p0 only; p1 is replaced by "
        "the edge point with x = xmin = 0.0 while p0 keeps -0.0.", ["negative-zero", "edge-touch"],
        [-0.0, 0.5], [-1.0, 0.5], U,
        cs(True, [-0.0, 0.5], [0.0, 0.5], [step("left", "p1", [0.0, 0.5])]),
        derivation="outcodes 0, 1. left: r = (-1,0.5), o = (-0.0,0.5): t = (0.0 + 1)/(-0.0 + 1) = 1; "
        "y = 0.5 + 1*(0.5 - 0.5) = 0.5 -> p1 = [0.0, 0.5] (xmin itself). bottom: accept."),
    _cs("ulp-inside-corner", "(-1+u, 1)-(1+u, -1) in C4 = [0,4]^2, u = 2^-52: the line x + y = u passes one "
        "ulp inside the corner (0,0); accepted, the tiny piece (0,u)-(u,0), which is also the exact answer.",
        ["ulp-inside", "corner"], [-0.9999999999999998, 1.0], [1.0000000000000002, -1.0], C4,
        cs(True, [0.0, 2.220446049250313e-16], [2.220446049250313e-16, 0.0],
           [step("left", "p0", [0.0, 2.220446049250313e-16]), step("bottom", "p1", [2.220446049250313e-16, 0.0])]),
        derivation="outcodes 1, 4. left: r = (-1+u, 1), o = (1+u, -1): t = (0 - (-1+u))/((1+u) - (-1+u)) = (1-u)/2 "
        "= 0.4999999999999999 (exact); y = 1 + t*(-2) = 1 - (1-u) = u -> p0 = [0, u]. bottom: r = (1+u, -1), "
        "o = (0, u): t = (0 + 1)/(u + 1) = fl(1/(1+u)) = 1 - u (the error u^2 is far below half an ulp 2^-54); "
        "x = (1+u) + (1-u)*(0 - (1+u)): the product -(1 - u^2) rounds to -1.0, so x = (1+u) - 1 = u -> p1 = [u, 0]. "
        "right: accept. u = 2.220446049250313e-16."),
    _cs("ulp-outside-corner", "(-1-u, 1)-(1, -1-u) in C4: the line x + y = -u passes one ulp outside the "
        "corner (0,0): rejected after the left step, as exactly.", ["ulp-outside", "corner"],
        [-1.0000000000000002, 1.0], [1.0, -1.0000000000000002], C4,
        cs(False, None, None, [step("left", "p0", [0.0, -2.220446049250313e-16])]),
        derivation="outcodes 1, 4. left: r = (-1-u, 1), o = (1, -1-u): o.x - r.x = 2 + u is a tie between 2 and "
        "2 + 2u and rounds to even, 2.0; t = (1+u)/2 = 0.5000000000000001 (exact); o.y - r.y = -2 - u rounds to -2.0; "
        "y = 1 + t*(-2) = 1 - (1+u) = -u -> p0 = [0, -u], outcode BOTTOM. bottom: outcodes 4 & 4: reject."),
    _cs("ulp-straddling-top-edge", "(5, 6-2^-50)-(5, 6+2^-50): p0 one ulp inside the top edge, p1 one ulp "
        "outside.", ["ulp-inside", "ulp-outside", "vertical"], [5.0, 5.999999999999999], [5.0, 6.000000000000001], W,
        cs(True, [5.0, 5.999999999999999], [5.0, 6.0], [step("top", "p1", [5.0, 6.0])]),
        derivation="outcodes 0, 8. top: r = (5, 6+2^-50), o = (5, 6-2^-50): t = (-2^-50)/(-2^-49) = 0.5; "
        "x = 5 + 0.5*0 = 5 -> p1 = [5, 6]. left: accept."),
    _cs("ulp-above-top-edge", "(5, 6+2^-50)-(5, 7): entirely above by one ulp: rejected.", ["ulp-outside", "vertical"],
        [5.0, 6.000000000000001], [5.0, 7.0], W, cs(False, None, None, []),
        derivation="outcodes 8, 8: trivially rejected."),
    _cs("tiny-below-bottom", "(0.5,1)-(0.5,-2^-60) in U: p1 lies 2^-60 below the bottom edge; CS moves it "
        "onto the edge.", ["tiny-offset", "vertical"], [0.5, 1.0], [0.5, -8.673617379884035e-19], U,
        cs(True, [0.5, 1.0], [0.5, 0.0], [step("bottom", "p1", [0.5, 0.0])]),
        derivation="outcodes 0 (y = ymax), 4. bottom: r = (0.5, -2^-60), o = (0.5, 1): "
        "t = (0 + 2^-60)/(1 + 2^-60) = 2^-60/1.0 (1 + 2^-60 rounds to 1) = 2^-60; x = 0.5 + t*0.0 = 0.5 -> "
        "p1 = [0.5, 0.0]. right: accept."),
    _cs("integer-tokens", "Integer JSON tokens (2,3)-(8,5) in {1,2,9,6}: read as doubles; accepted unchanged.",
        ["integer-token", "inside"], [2, 3], [8, 5], {"xmin": 1, "ymin": 2, "xmax": 9, "ymax": 6},
        cs(True, [2.0, 3.0], [8.0, 5.0], [])),
    _cs("extra-window-key", "A window with an extra key (ignored): the crossing-top case.", ["extra-key", "crossing-one"],
        [5.0, 4.0], [7.0, 8.0], {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0, "ymax": 6.0, "note": 1},
        cs(True, [5.0, 4.0], [6.0, 6.0], [step("top", "p1", [6.0, 6.0])])),
    # the worked examples of spec/clip.md#lb-endpoint and #knife-edges, for both algorithms
    _cs("worked-huge-right", "spec/clip.md#lb-endpoint, example 1, (-1e17, 5)-(15, 5) in [0,10]^2: "
        "Cohen-Sutherland has no t = 1 problem, it computes each endpoint from the boundary.",
        ["worked-example", "huge", "horizontal", "crossing-two"], [-1e17, 5.0], [15.0, 5.0], W10,
        cs(True, [0.0, 5.0], [10.0, 5.0], [step("left", "p0", [0.0, 5.0]), step("right", "p1", [10.0, 5.0])]),
        derivation="Outcodes 1, 2. top: neither. left: p0 has LEFT: r = (-1e17, 5), o = (15, 5): "
        "t = (0 + 1e17)/(15 + 1e17) = 1e17/1.0000000000000002e17 (15 + 1e17 rounds up to 1e17 + 16), "
        "y = 5 + t*0 = 5: [0, 5]. bottom: neither. right: p1 has RIGHT: t = (10 - 15)/(0 - 15), y = 5 + t*0 = 5: "
        "[10, 5]. Loop ends: accepted."),
    _cs("worked-subnormal-left", "spec/clip.md#lb-endpoint, example 2, (-5e-324, 5)-(-20, 5) in [0,10]^2: "
        "both endpoints are left of the window, so Cohen-Sutherland rejects trivially, exactly as the "
        "exact geometry says; Liang-Barsky accepts (0, 5) (lb/worked-subnormal-left).",
        ["worked-example", "subnormal", "outside"], [-5e-324, 5.0], [-20.0, 5.0], W10,
        cs(False, None, None, []),
        derivation="x0 = -5e-324 < 0 and x1 = -20 < 0: both outcodes LEFT = 1; c0 & c1 = 1 at the first (top) "
        "iteration: rejected, no steps."),
    _cs("worked-corner-third", "spec/clip.md#knife-edges: (1.5, 1.5)-(-3, 0) in [-2, 0] x [1, 2] touches the "
        "corner (0, 1) at t = 1/3; the left step rounds y, the bottom step lands 4.4e-16 right of the corner, "
        "and the right test rejects. The exact touch is acceptable.",
        ["worked-example", "corner-touch", "knife-edge", "rounding"], [1.5, 1.5], [-3.0, 0.0],
        {"xmin": -2.0, "ymin": 1.0, "xmax": 0.0, "ymax": 2.0},
        cs(False, None, None, [step("left", "p1", [-2.0, 0.3333333333333333]),
                               step("bottom", "p1", [4.440892098500626e-16, 1.0])]),
        derivation="Outcodes: p0 = (1.5, 1.5) RIGHT = 2, p1 = (-3, 0) BOTTOM | LEFT = 5. top: neither. left: p1: "
        "r = (-3, 0), o = (1.5, 1.5): t = (-2 + 3)/(1.5 + 3) = 1/4.5 = 0.2222222222222222, y = 0 + t*1.5 = "
        "0.3333333333333333 (in [0, 1.5]): [-2, 0.3333333333333333]. bottom: p1 is BOTTOM: r = (-2, "
        "0.3333333333333333): t = (1 - 0.3333333333333333)/(1.5 - 0.3333333333333333) = 0.6666666666666667/"
        "1.1666666666666667 = 0.5714285714285715, x = -2 + t*3.5 = -2 + 2.0000000000000004 = "
        "4.440892098500626e-16: [4.440892098500626e-16, 1]. right: both endpoints have x > 0: RIGHT & RIGHT: "
        "rejected. Exactly, the bottom step gives (0, 1), the corner: accepted as that point.",
        acceptable=[{"accepted": True, "p0": [0.0, 1.0], "p1": [0.0, 1.0]}]),
    _cs("worked-huge-left-miss", "spec/clip.md#knife-edges, (-1e17, 5)-(-1, 5), 1 unit left of [0,10]^2: "
        "Cohen-Sutherland rejects trivially (both LEFT), the exact answer; Liang-Barsky accepts the single "
        "point (0, 5) (lb/worked-huge-left-miss).",
        ["worked-example", "huge", "outside"], [-1e17, 5.0], [-1.0, 5.0], W10, cs(False, None, None, []),
        derivation="x0 = -1e17 < 0, x1 = -1 < 0: both LEFT: c0 & c1 = 1 at the top iteration: rejected, no steps."),
]


# ---- shared argument errors of the three segment ops (expected: invalid_argument) ------

SEGMENT_ERRORS = [
    # (slug, description, flags, args)
    ("nan-p0-x", "p0.x NaN: validate_point requires finite coordinates.", ["nan"],
     seg(["NaN", 3.0], [8.0, 5.0], W)),
    ("infinity-p0-y", "p0.y +Infinity.", ["infinity"], seg([2.0, "Infinity"], [8.0, 5.0], W)),
    ("negative-infinity-p1-x", "p1.x -Infinity.", ["infinity"], seg([2.0, 3.0], ["-Infinity", 5.0], W)),
    ("nan-p1-y", "p1.y NaN.", ["nan"], seg([2.0, 3.0], [8.0, "NaN"], W)),
    ("nan-window-xmin", "window.xmin NaN.", ["nan"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": "NaN", "ymin": 2.0, "xmax": 9.0, "ymax": 6.0})),
    ("negative-infinity-window-ymin", "window.ymin -Infinity.", ["infinity"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": 1.0, "ymin": "-Infinity", "xmax": 9.0, "ymax": 6.0})),
    ("infinity-window-xmax", "window.xmax +Infinity.", ["infinity"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": 1.0, "ymin": 2.0, "xmax": "Infinity", "ymax": 6.0})),
    ("nan-window-ymax", "window.ymax NaN.", ["nan"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0, "ymax": "NaN"})),
    ("inverted-window-x", "xmin = 9 > xmax = 1: inverted.", ["inverted-window"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": 9.0, "ymin": 2.0, "xmax": 1.0, "ymax": 6.0})),
    ("inverted-window-y", "ymin = 6 > ymax = 2: inverted.", ["inverted-window"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": 1.0, "ymin": 6.0, "xmax": 9.0, "ymax": 2.0})),
    ("inverted-window-before-overflow", "Inverted window and an overflowing x1 - x0: validation comes before "
     "the clip domain, so invalid_argument, not out_of_range.", ["inverted-window", "overflow"],
     seg([-1.7e308, 0.0], [1.7e308, 0.0], {"xmin": 1.0, "ymin": 0.0, "xmax": 0.0, "ymax": 1.0})),
    ("point-three-numbers", "p0 = [2, 3, 4]: a point is exactly two numbers.", ["mistyped-argument"],
     seg([2.0, 3.0, 4.0], [8.0, 5.0], W)),
    ("string-coordinate", "p1.x \"abc\".", ["mistyped-argument"], seg([2.0, 3.0], ["abc", 5.0], W)),
    ("boolean-coordinate", "p0.x true.", ["mistyped-argument"], seg([True, 3.0], [8.0, 5.0], W)),
    ("window-missing-ymax", "A window without ymax.", ["mistyped-argument"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": 1.0, "ymin": 2.0, "xmax": 9.0})),
    ("window-string-edge", "window.xmax \"9\" (a string, not a number).", ["mistyped-argument"],
     seg([2.0, 3.0], [8.0, 5.0], {"xmin": 1.0, "ymin": 2.0, "xmax": "9", "ymax": 6.0})),
    ("point-as-object", "p0 = {\"x\": 2, \"y\": 3}: a point is an array.", ["mistyped-argument"],
     seg({"x": 2.0, "y": 3.0}, [8.0, 5.0], W)),
    ("missing-p0", "No p0.", ["missing-argument"], {"p1": [8.0, 5.0], "window": W}),
    ("missing-window", "No window.", ["missing-argument"], {"p0": [2.0, 3.0], "p1": [8.0, 5.0]}),
]


def segment_errors(prefix: str) -> list[dict[str, Any]]:
    return [hand(f"{prefix}/{slug}", desc, flags, args, error="invalid_argument")
            for slug, desc, flags, args in SEGMENT_ERRORS]


def reversed_domain(prefix: str) -> dict[str, Any]:
    """The clip domain checks both endpoints' distances to the edges (spec/clip.md#clip-domain)."""
    return hand(f"{prefix}/domain-from-the-far-end",
                "(0,0)-(0,-1e308) in [0,0]x[0,1e308]: every difference measured from p0 is finite "
                "(dy = -1e308, ymax - y0 = 1e308), but ymax - y1 = 1e308 + 1e308 = 2e308 overflows; the domain "
                "checks both ends so that the reversed segment is answered the same way: out_of_range.",
                ["overflow"], seg([0.0, 0.0], [0.0, -1e308], {"xmin": 0.0, "ymin": 0.0, "xmax": 0.0, "ymax": 1e308}),
                error="out_of_range",
                derivation="x1 - x0 = 0, y1 - y0 = -1e308, x0 - xmin = 0, xmax - x0 = 0, y0 - ymin = 0, "
                "ymax - y0 = 1e308, x1 - xmin = 0, xmax - x1 = 0, y1 - ymin = -1e308, ymax - y1 = 2e308 > "
                "1.7976931348623157e308: infinite.")


COHEN_SUTHERLAND += segment_errors("cs") + [reversed_domain("cs")]


# =======================================================================================
# clip.liang_barsky
# =======================================================================================

def _lb(name, desc, flags, p0, p1, window, expect=None, error=None, derivation=None, acceptable=None):
    return hand(f"lb/{name}", desc, flags, seg(p0, p1, window), expect=expect, error=error,
                derivation=derivation, acceptable=acceptable)


LIANG_BARSKY = [
    _lb("inside", "(2,3)-(8,5) in W: no rule changes anything; t0 = 0, t1 = 1, the input points bit for bit.",
        ["inside"], [2.0, 3.0], [8.0, 5.0], W, lb(0.0, 1.0, None, None, [2.0, 3.0], [8.0, 5.0]),
        derivation="dx = 6, dy = 2. left p=-6 q=1: t<0, no change. right p=6 q=7: t>1, no change. "
        "bottom p=-2 q=1: t=-0.5, no change. top p=2 q=3: t=1.5, no change."),
    _lb("region-top", "(2,7)-(8,8), above the window: rejected by the top rule.", ["region-top"],
        [2.0, 7.0], [8.0, 8.0], W, lb_reject("top"),
        derivation="dx = 6, dy = 1. left p=-6 q=1 and right p=6 q=7: no change. bottom p=-1 q=5: t=-5, no change. "
        "top p=1 q=6-7=-1: leaving, t = -1 < t0 = 0: reject."),
    _lb("region-bottom", "(2,1)-(8,0), below: rejected by the bottom rule.", ["region-bottom"],
        [2.0, 1.0], [8.0, 0.0], W, lb_reject("bottom"),
        derivation="dx = 6, dy = -1. left, right: no change. bottom p=-dy=1 q=1-2=-1: t = -1 < 0: reject."),
    _lb("region-left", "(0,3)-(-1,5), left: rejected by the left rule.", ["region-left"],
        [0.0, 3.0], [-1.0, 5.0], W, lb_reject("left"),
        derivation="dx = -1. left p=-dx=1 q=0-1=-1: leaving, t = -1 < 0: reject."),
    _lb("region-right", "(10,3)-(12,5), right: rejected by the right rule.", ["region-right"],
        [10.0, 3.0], [12.0, 5.0], W, lb_reject("right"),
        derivation="dx = 2. left p=-2 q=9: t=-4.5, no change. right p=2 q=9-10=-1: t=-0.5 < 0: reject."),
    _lb("region-top-left", "(0,7)-(-2,8): the left rule (first in order) rejects.", ["region-top-left"],
        [0.0, 7.0], [-2.0, 8.0], W, lb_reject("left"),
        derivation="dx = -2. left p=2 q=-1: t = -0.5 < 0: reject."),
    _lb("region-top-right", "(10,7)-(11,9): rejected by the right rule.", ["region-top-right"],
        [10.0, 7.0], [11.0, 9.0], W, lb_reject("right"),
        derivation="dx = 1. left p=-1 q=9: t=-9, no change. right p=1 q=-1: t=-1 < 0: reject."),
    _lb("region-bottom-left", "(0,1)-(-1,0): rejected by the left rule.", ["region-bottom-left"],
        [0.0, 1.0], [-1.0, 0.0], W, lb_reject("left"),
        derivation="dx = -1. left p=1 q=-1: t=-1: reject."),
    _lb("region-bottom-right", "(10,1)-(12,-1): rejected by the right rule.", ["region-bottom-right"],
        [10.0, 1.0], [12.0, -1.0], W, lb_reject("right"),
        derivation="dx = 2. left p=-2 q=9: no change. right p=2 q=-1: t=-0.5: reject."),
    _lb("crossing-left", "(-1,3)-(3,5): entering through the left edge sets t0.", ["crossing-one"],
        [-1.0, 3.0], [3.0, 5.0], W, lb(0.5, 1.0, "left", None, [1.0, 4.0], [3.0, 5.0]),
        derivation="dx = 4, dy = 2. left p=-4 q=-2: t = 0.5 > t0: replace_v0, t0 = 0.5. right p=4 q=10: t=2.5, "
        "no change. bottom p=-2 q=1: t=-0.5. top p=2 q=3: t=1.5. p0 = [xmin, clamp(3 + 0.5*2)] = [1, 4]; "
        "p1 unclipped: the input."),
    _lb("crossing-left-reversed", "(3,5)-(-1,3): the reverse; the left boundary is now a leaving one and sets t1.",
        ["crossing-one", "reversed"], [3.0, 5.0], [-1.0, 3.0], W, lb(0.0, 0.5, None, "left", [3.0, 5.0], [1.0, 4.0]),
        derivation="dx = -4, dy = -2. left p=4 q=3-1=2: t = 0.5 < t1: replace_v1, t1 = 0.5. right p=-4 q=6: t=-1.5, "
        "no change. bottom p=2 q=3: t=1.5 >= t1, no change. top p=-2 q=1: t=-0.5, no change. "
        "p1 = [1, clamp(5 + 0.5*-2)] = [1, 4]."),
    _lb("crossing-top", "(5,4)-(7,8): leaving through the top sets t1.", ["crossing-one"],
        [5.0, 4.0], [7.0, 8.0], W, lb(0.0, 0.5, None, "top", [5.0, 4.0], [6.0, 6.0]),
        derivation="dx = 2, dy = 4. left p=-2 q=4, right p=2 q=4, bottom p=-4 q=2: no change. "
        "top p=4 q=2: t = 0.5: replace_v1. p1 = [clamp(5 + 0.5*2), ymax] = [6, 6]."),
    _lb("crossing-bottom", "(3,0)-(5,4): entering through the bottom.", ["crossing-one"],
        [3.0, 0.0], [5.0, 4.0], W, lb(0.5, 1.0, "bottom", None, [4.0, 2.0], [5.0, 4.0]),
        derivation="dx = 2, dy = 4. left p=-2 q=2: t=-1. right p=2 q=6: t=3. bottom p=-4 q=-2: t = 0.5: "
        "replace_v0. top p=4 q=6: t=1.5. p0 = [clamp(3 + 0.5*2), ymin] = [4, 2]."),
    _lb("crossing-right", "(7,3)-(11,5): leaving through the right edge.", ["crossing-one"],
        [7.0, 3.0], [11.0, 5.0], W, lb(0.0, 0.5, None, "right", [7.0, 3.0], [9.0, 4.0]),
        derivation="dx = 4, dy = 2. left p=-4 q=6: t=-1.5. right p=4 q=2: t = 0.5: replace_v1. bottom p=-2 q=1. "
        "top p=2 q=3: t = 1.5 >= t1 = 0.5, no change. p1 = [xmax, clamp(3 + 0.5*2)] = [9, 4]."),
    _lb("crossing-left-and-right", "(-15,3)-(17,5): t0 from the left, t1 from the right.", ["crossing-two"],
        [-15.0, 3.0], [17.0, 5.0], W, lb(0.5, 0.75, "left", "right", [1.0, 4.0], [9.0, 4.5]),
        derivation="dx = 32, dy = 2. left p=-32 q=-16: t = 0.5: replace_v0. right p=32 q=24: t = 0.75: replace_v1. "
        "bottom p=-2 q=1, top p=2 q=3: no change. p0 = [1, 3 + 0.5*2] = [1, 4]; p1 = [9, 3 + 0.75*2] = [9, 4.5]."),
    _lb("crossing-top-and-bottom", "(4,14)-(6,-2), going down: the bottom is leaving, the top entering.",
        ["crossing-two"], [4.0, 14.0], [6.0, -2.0], W, lb(0.5, 0.75, "top", "bottom", [5.0, 6.0], [5.5, 2.0]),
        derivation="dx = 2, dy = -16. left p=-2 q=3, right p=2 q=5: no change. bottom p=16 q=12: t = 0.75: "
        "replace_v1. top p=-16 q=-8: t = 0.5 > t0: replace_v0. p0 = [clamp(4 + 0.5*2), 6] = [5, 6]; "
        "p1 = [clamp(4 + 0.75*2), 2] = [5.5, 2]."),
    _lb("both-outside-corner-regions", "(-5,-6)-(11,18): from the bottom-left region to the top-right one; "
        "t1 is first lowered by the right rule, then again by the top rule.", ["both-outside-crossing", "crossing-two"],
        [-5.0, -6.0], [11.0, 18.0], W, lb(0.375, 0.5, "left", "top", [1.0, 3.0], [3.0, 6.0]),
        derivation="dx = 16, dy = 24. left p=-16 q=-6: t = 0.375: replace_v0. right p=16 q=14: t = 0.875: replace_v1. "
        "bottom p=-24 q=-8: t = fl(1/3) < t0, no change. top p=24 q=12: t = 0.5 < 0.875: replace_v1. "
        "p0 = [1, clamp(-6 + 0.375*24)] = [1, 3]; p1 = [clamp(-5 + 0.5*16), 6] = [3, 6]."),
    _lb("both-outside-corner-regions-reversed", "(11,18)-(-5,-6): the reverse; t0 from the right rule then the "
        "top rule, t1 from the left rule.", ["both-outside-crossing", "reversed"],
        [11.0, 18.0], [-5.0, -6.0], W, lb(0.5, 0.625, "top", "left", [3.0, 6.0], [1.0, 3.0]),
        derivation="dx = -16, dy = -24. left p=16 q=10: t = 0.625: replace_v1. right p=-16 q=-2: t = 0.125: "
        "replace_v0. bottom p=24 q=16: t = fl(2/3) >= t1, no change. top p=-24 q=-12: t = 0.5 > 0.125: replace_v0. "
        "p0 = [clamp(11 + 0.5*-16), 6] = [3, 6]; p1 = [1, clamp(18 + 0.625*-24)] = [1, 3]."),
    _lb("outside-not-trivial", "(0,5)-(1.5,7) passes above the corner (1,6): the top rule finds t < t0.",
        ["outside-not-trivial"], [0.0, 5.0], [1.5, 7.0], W, lb_reject("top"),
        derivation="dx = 1.5, dy = 2. left p=-1.5 q=-1: t = fl(2/3): replace_v0. right p=1.5 q=9: t = 6, no change. "
        "bottom p=-2 q=3: no change. top p=2 q=1: t = 0.5 < t0 ~ 0.667: reject."),
    _lb("corner-touch", "(0,5)-(2,7) through the corner (1,6) only: t0 = t1 = 0.5, both endpoints the corner.",
        ["corner-touch"], [0.0, 5.0], [2.0, 7.0], W, lb(0.5, 0.5, "left", "top", [1.0, 6.0], [1.0, 6.0]),
        derivation="dx = 2, dy = 2. left p=-2 q=-1: t = 0.5: replace_v0. right p=2 q=9: no change. bottom p=-2 q=3: "
        "no change. top p=2 q=1: t = 0.5, not < t0 (0.5), < t1: replace_v1. "
        "p0 = [1, clamp(5 + 0.5*2)] = [1, 6]; p1 = [clamp(0 + 0.5*2), 6] = [1, 6]."),
    _lb("edge-touch-t-zero", "(5,6)-(7,8): p0 on the top edge, the rest above: the top rule meets t = 0 "
        "exactly (p > 0), replace_v1, and the segment shrinks to p0.", ["edge-touch", "t-zero"],
        [5.0, 6.0], [7.0, 8.0], W, lb(0.0, 0.0, None, "top", [5.0, 6.0], [5.0, 6.0]),
        derivation="dx = 2, dy = 2. left p=-2 q=4, right p=2 q=4, bottom p=-2 q=4: no change. top p=2 q=6-6=0.0: "
        "t = 0.0, not < t0 = 0.0, < t1: replace_v1, t1 = 0.0. p1 = [clamp(5 + 0.0*2), 6] = [5, 6]."),
    _lb("edge-touch-t-one", "(3,0)-(4,2): p1 on the bottom edge, the rest below: the bottom rule meets t = 1 "
        "exactly (p < 0), replace_v0.", ["edge-touch", "t-one"], [3.0, 0.0], [4.0, 2.0], W,
        lb(1.0, 1.0, "bottom", None, [4.0, 2.0], [4.0, 2.0]),
        derivation="dx = 1, dy = 2. left p=-1 q=2: t=-2. right p=1 q=6. bottom p=-2 q=-2: t = 1.0, not > t1, > t0: "
        "replace_v0. top p=2 q=6: t = 3. p0 = [clamp(3 + 1*1), 2] = [4, 2]; p1 unclipped."),
    _lb("along-top-edge", "(-3,6)-(5,6) on y = ymax: p = 0 for bottom and top (q >= 0: no change).",
        ["along-edge", "horizontal"], [-3.0, 6.0], [5.0, 6.0], W, lb(0.5, 1.0, "left", None, [1.0, 6.0], [5.0, 6.0]),
        derivation="dx = 8, dy = 0.0. left p=-8 q=-4: t = 0.5: replace_v0. right p=8 q=12: no change. bottom p=-0.0 "
        "q=4: p == 0, q >= 0: no change. top p=0.0 q=0.0: no change (q < 0 is false). p0 = [1, clamp(6 + 0.5*0)] = [1, 6]."),
    _lb("along-left-edge", "(1,3)-(1,5) on x = xmin: left p = -0.0, q = 0.0; accepted unchanged.",
        ["along-edge", "vertical"], [1.0, 3.0], [1.0, 5.0], W, lb(0.0, 1.0, None, None, [1.0, 3.0], [1.0, 5.0]),
        derivation="dx = 0.0, dy = 2. left p=-0.0 q=0.0: no change. right p=0.0 q=8: no change. bottom p=-2 q=1: t=-0.5. "
        "top p=2 q=3: t=1.5."),
    _lb("along-bottom-edge-both-sides", "(-3,2)-(13,2) on y = ymin, sticking out both sides.",
        ["along-edge", "horizontal"], [-3.0, 2.0], [13.0, 2.0], W, lb(0.25, 0.75, "left", "right", [1.0, 2.0], [9.0, 2.0]),
        derivation="dx = 16, dy = 0.0. left p=-16 q=-4: t = 0.25. right p=16 q=12: t = 0.75. bottom p=-0.0 q=0.0, "
        "top p=0.0 q=4: no change. p0 = [1, 2 + 0.25*0] = [1, 2]; p1 = [9, 2]."),
    _lb("along-right-edge-down", "(9,4)-(9,0) on x = xmax: right p = 0.0, q = 0.0.", ["along-edge", "vertical"],
        [9.0, 4.0], [9.0, 0.0], W, lb(0.0, 0.5, None, "bottom", [9.0, 4.0], [9.0, 2.0]),
        derivation="dx = 0.0, dy = -4. left p=-0.0 q=8, right p=0.0 q=0.0: no change. bottom p=4 q=2: t = 0.5: "
        "replace_v1. top p=-4 q=2: t=-0.5. p1 = [clamp(9 + 0.5*0.0), 2] = [9, 2]."),
    _lb("parallel-outside", "(2,7)-(8,7), horizontal above the window: the top rule has p = 0, q < 0: reject.",
        ["region-top", "horizontal"], [2.0, 7.0], [8.0, 7.0], W, lb_reject("top"),
        derivation="dx = 6, dy = 0.0. left p=-6 q=1, right p=6 q=7: no change. bottom p=-0.0 q=5: no change. "
        "top p=0.0 q=-1: parallel and outside: reject."),
    _lb("along-edge-line-outside", "(10,6)-(12,6) on the line y = ymax, right of the window.",
        ["along-edge", "region-right"], [10.0, 6.0], [12.0, 6.0], W, lb_reject("right"),
        derivation="dx = 2. left p=-2 q=9: no change. right p=2 q=-1: t = -0.5 < 0: reject."),
    _lb("zero-length-inside", "(4,4)-(4,4): every p is +-0.0 with q >= 0: accepted, the point itself.",
        ["zero-length"], [4.0, 4.0], [4.0, 4.0], W, lb(0.0, 1.0, None, None, [4.0, 4.0], [4.0, 4.0]),
        derivation="dx = dy = 0.0: left p=-0.0 q=3, right p=0.0 q=5, bottom p=-0.0 q=2, top p=0.0 q=2: no change."),
    _lb("zero-length-outside", "(10,7)-(10,7): the right rule has p = 0, q = -1: reject.", ["zero-length"],
        [10.0, 7.0], [10.0, 7.0], W, lb_reject("right"),
        derivation="left p=-0.0 q=9: no change. right p=0.0 q=9-10=-1: reject."),
    _lb("zero-length-on-edge", "(5,2)-(5,2) on the bottom edge: bottom q = 0.0: no change.", ["zero-length", "on-edge"],
        [5.0, 2.0], [5.0, 2.0], W, lb(0.0, 1.0, None, None, [5.0, 2.0], [5.0, 2.0]),
        derivation="left q=4, right q=4, bottom q=0.0, top q=4, every p +-0.0: no change."),
    _lb("zero-length-on-corner", "(9,6)-(9,6) on the top-right corner: right and top q = 0.0.",
        ["zero-length", "corner"], [9.0, 6.0], [9.0, 6.0], W, lb(0.0, 1.0, None, None, [9.0, 6.0], [9.0, 6.0]),
        derivation="left q=8, right q=0.0, bottom q=4, top q=0.0, every p +-0.0: no change."),
    _lb("vertical-through", "(5,0)-(5,8): bottom entering, top leaving.", ["vertical", "crossing-two"],
        [5.0, 0.0], [5.0, 8.0], W, lb(0.25, 0.75, "bottom", "top", [5.0, 2.0], [5.0, 6.0]),
        derivation="dx = 0.0, dy = 8. left p=-0.0 q=4, right p=0.0 q=4: no change. bottom p=-8 q=-2: t = 0.25. "
        "top p=8 q=6: t = 0.75. p0 = [clamp(5 + 0.25*0.0), 2] = [5, 2]; p1 = [5, 6]."),
    _lb("horizontal-through", "(-7,3)-(25,3): left entering, right leaving.", ["horizontal", "crossing-two"],
        [-7.0, 3.0], [25.0, 3.0], W, lb(0.25, 0.5, "left", "right", [1.0, 3.0], [9.0, 3.0]),
        derivation="dx = 32, dy = 0.0. left p=-32 q=-8: t = 0.25. right p=32 q=16: t = 0.5. bottom p=-0.0 q=1, "
        "top p=0.0 q=3: no change. p0 = [1, 3 + 0.25*0.0] = [1, 3]; p1 = [9, 3]."),
    _lb("negative-window", "(-6.5,-1.5)-(1.5,0.5) in B = [-2.5,-0.5]x[-1.5,0.5]; bottom q = 0.0 gives t = -0.0 "
        "(no change) and top gives t = 1.0 (no change).", ["negative-window", "crossing-two"],
        [-6.5, -1.5], [1.5, 0.5], B, lb(0.5, 0.75, "left", "right", [-2.5, -0.5], [-0.5, 0.0]),
        derivation="dx = 8, dy = 2. left p=-8 q=-6.5+2.5=-4: t = 0.5. right p=8 q=-0.5+6.5=6: t = 0.75. bottom p=-2 "
        "q=0.0: t = -0.0, not > t0: no change. top p=2 q=2: t = 1.0, not < t0 or t1: no change. "
        "p0 = [-2.5, clamp(-1.5 + 0.5*2)] = [-2.5, -0.5]; p1 = [-0.5, clamp(-1.5 + 0.75*2)] = [-0.5, 0.0]."),
    _lb("zero-width-window", "(1,1)-(5,3) through ZW = [3,3]x[0,4]: left and right give the same t = 0.5.",
        ["zero-width-window"], [1.0, 1.0], [5.0, 3.0], ZW, lb(0.5, 0.5, "left", "right", [3.0, 2.0], [3.0, 2.0]),
        derivation="dx = 4, dy = 2. left p=-4 q=1-3=-2: t = 0.5: replace_v0. right p=4 q=3-1=2: t = 0.5, not < t0, "
        "< t1: replace_v1. bottom p=-2 q=1, top p=2 q=3: no change. p0 = p1 = [3, clamp(1 + 0.5*2, 0, 4)] = [3, 2]."),
    _lb("zero-height-window-along", "(-2,2)-(6,2) along ZH = [0,4]x[2,2].", ["zero-height-window", "along-edge"],
        [-2.0, 2.0], [6.0, 2.0], ZH, lb(0.25, 0.75, "left", "right", [0.0, 2.0], [4.0, 2.0]),
        derivation="dx = 8, dy = 0.0. left p=-8 q=-2: t = 0.25. right p=8 q=6: t = 0.75. bottom p=-0.0 q=0.0, "
        "top p=0.0 q=0.0: no change. p0 = [0, clamp(2 + 0.25*0, 2, 2)] = [0, 2]; p1 = [4, 2]."),
    _lb("zero-height-window-crossing", "(1,0)-(3,4) through ZH: bottom and top give t = 0.5.",
        ["zero-height-window"], [1.0, 0.0], [3.0, 4.0], ZH, lb(0.5, 0.5, "bottom", "top", [2.0, 2.0], [2.0, 2.0]),
        derivation="dx = 2, dy = 4. left p=-2 q=1, right p=2 q=3: no change. bottom p=-4 q=-2: t = 0.5. "
        "top p=4 q=2: t = 0.5: replace_v1. p0 = p1 = [clamp(1 + 0.5*2), 2] = [2, 2]."),
    _lb("huge-diagonal", "(-1e300,-1e300)-(1e300,1e300), corner to corner of HUGE: t = -0.0 (q = 0, p < 0) "
        "and t = 1 (q = p > 0) are both no change.", ["huge", "corner", "t-one"],
        [-1e300, -1e300], [1e300, 1e300], HUGE, lb(0.0, 1.0, None, None, [-1e300, -1e300], [1e300, 1e300]),
        derivation="A = fl(1e300); dx = dy = A + A = 2A exact. left p=-2A q=0.0: t = -0.0: no change. right p=2A q=2A: "
        "t = 1: no change. bottom, top likewise."),
    _lb("huge-crossing", "(-2e300,-1e300)-(0,1e300) in HUGE.", ["huge", "crossing-one"],
        [-2e300, -1e300], [0.0, 1e300], HUGE, lb(0.5, 1.0, "left", None, [-1e300, 0.0], [0.0, 1e300]),
        derivation="dx = 2A, dy = 2A. left p=-2A q=-2A+A=-A: t = 0.5: replace_v0. right p=2A q=fl(3A): t ~ 1.5, "
        "no change. bottom p=-2A q=0.0: t=-0.0, no change. top p=2A q=2A: t=1, no change. "
        "p0 = [-A, clamp(-A + 0.5*2A)] = [-1e300, 0.0]."),
    _lb("huge-near-max-no-overflow", "(max,0)-(1e308,0) in [0,max]x[0,1]: finite differences, accepted.", ["huge"],
        [1.7976931348623157e308, 0.0], [1e308, 0.0], MAXW,
        lb(0.0, 1.0, None, None, [1.7976931348623157e308, 0.0], [1e308, 0.0]),
        derivation="dx ~ -8e307 (finite). left p=-dx>0 q=max: t > 1, no change. right p=dx<0 q=max-max=0.0: "
        "t = -0.0, no change. bottom p=-0.0 q=0.0, top p=0.0 q=1: no change."),
    _lb("overflow-dx", "(-1.7e308,4)-(1.7e308,4): x1 - x0 overflows: out_of_range.", ["overflow"],
        [-1.7e308, 4.0], [1.7e308, 4.0], W, error="out_of_range"),
    _lb("overflow-dy", "(5,1.7e308)-(5,-1.7e308): y1 - y0 overflows.", ["overflow"],
        [5.0, 1.7e308], [5.0, -1.7e308], W, error="out_of_range"),
    _lb("overflow-q-on-edge", "(1.7e308,0.5) twice in [-1.7e308,1.7e308]x[0,1]: x0 - xmin overflows.",
        ["overflow", "zero-length"], [1.7e308, 0.5], [1.7e308, 0.5], WIDE, error="out_of_range"),
    _lb("overflow-xmax-minus-x0", "(-1.7e308,0.5)-(0,0.5): xmax - x0 overflows.", ["overflow"],
        [-1.7e308, 0.5], [0.0, 0.5], WIDE, error="out_of_range"),
    _lb("subnormal", "(-d,d)-(3d,d) in [0,2d]^2, d = 5e-324.", ["subnormal"],
        [-5e-324, 5e-324], [1.5e-323, 5e-324], SUB, lb(0.25, 0.75, "left", "right", [0.0, 5e-324], [1e-323, 5e-324]),
        derivation="dx = 3d + d = 4d, dy = 0.0. left p=-4d q=-d: t = 0.25. right p=4d q=2d+d=3d: t = 0.75. "
        "bottom p=-0.0 q=d, top p=0.0 q=d: no change. p0 = [0, clamp(d + 0.25*0.0)] = [0.0, 5e-324]; "
        "p1 = [1e-323, 5e-324]."),
    _lb("negative-zero-kept", "(-0.0,-0.0)-(2,0.5) in Q: p0 is unclipped, so -0.0 survives (x0 + 0*dx would "
        "give 0.0).", ["negative-zero", "crossing-one"], [-0.0, -0.0], [2.0, 0.5], Q,
        lb(0.0, 0.5, None, "right", [-0.0, -0.0], [1.0, 0.25]),
        derivation="dx = 2 - -0.0 = 2, dy = 0.5. left p=-2 q=-0.0+1=1: t=-0.5. right p=2 q=1-(-0.0)=1: t = 0.5: "
        "replace_v1. bottom p=-0.5 q=1: t=-2. top p=0.5 q=1: t=2. p1 = [1, clamp(-0.0 + 0.5*0.5)] = [1, 0.25]."),
    _lb("negative-zero-on-edge", "(-0.0,0)-(-0.0,1) in U: left p = -0.0, q = -0.0 - 0.0 = -0.0; q < 0 is false: "
        "no change; accepted with the input points.", ["negative-zero", "along-edge"], [-0.0, 0.0], [-0.0, 1.0], U,
        lb(0.0, 1.0, None, None, [-0.0, 0.0], [-0.0, 1.0]),
        derivation="dx = -0.0 - -0.0 = 0.0, dy = 1. left p=-0.0 q=-0.0: no change. right p=0.0 q=1: no change. "
        "bottom p=-1 q=0.0: t = -0.0: no change. top p=1 q=1: t = 1: no change."),
    _lb("negative-zero-t1", "(-0.0,0.5)-(-1,0.5) in U: the left rule is leaving with q = -0.0 - 0.0 = -0.0, so "
        "t = -0.0/1 = -0.0; -0.0 < t0 = 0.0 is false and -0.0 < 1, so replace_v1 with t1 = -0.0.",
        ["negative-zero", "edge-touch", "t-zero"], [-0.0, 0.5], [-1.0, 0.5], U,
        lb(0.0, -0.0, None, "left", [-0.0, 0.5], [0.0, 0.5]),
        derivation="dx = -1 - -0.0 = -1, dy = 0.0. left p=1 q=-0.0: t = -0.0: replace_v1, t1 = -0.0. right p=-1 q=1: "
        "t = -1, not > t1 = -0.0 nor > t0: no change. bottom p=-0.0 q=0.5, top p=0.0 q=0.5: no change. "
        "p1 = [xmin, clamp(0.5 + -0.0*0.0)] = [0.0, 0.5]; p0 unclipped: [-0.0, 0.5]."),
    _lb("negative-zero-on-xmax-zero", "(-0.0,-0.5)-(-0.5,-0.5) in [-1,0]x[-1,0]: p0 lies on the right edge "
        "x = xmax = +0.0 with x = -0.0; it is unclipped, and clamping it into [xmin, xmax] keeps -0.0 (-0.0 > 0.0 "
        "is false).", ["negative-zero", "edge-touch"], [-0.0, -0.5], [-0.5, -0.5],
        {"xmin": -1.0, "ymin": -1.0, "xmax": 0.0, "ymax": 0.0},
        lb(0.0, 1.0, None, None, [-0.0, -0.5], [-0.5, -0.5]),
        derivation="dx = -0.5 - -0.0 = -0.5, dy = 0.0. left p=0.5 q=-0.0+1=1: t=2, not < t1. right p=-0.5 "
        "q=0.0-(-0.0)=0.0: t = -0.0, not > t0 = 0.0. bottom p=-0.0 q=0.5, top p=0.0 q=0.5: no change. Both "
        "unclipped: p0 = [clamp(-0.0, -1, 0.0), clamp(-0.5, -1, 0)] = [-0.0, -0.5]; p1 = [-0.5, -0.5]."),
    _lb("ulp-inside-corner", "(-1+u,1)-(1+u,-1) in C4, u = 2^-52: one ulp inside the corner (0,0): accepted, "
        "(0,u)-(u,0), the exact answer.", ["ulp-inside", "corner"],
        [-0.9999999999999998, 1.0], [1.0000000000000002, -1.0], C4,
        lb(0.4999999999999999, 0.5, "left", "bottom", [0.0, 2.220446049250313e-16], [2.220446049250313e-16, 0.0]),
        derivation="dx = (1+u) - (-1+u) = 2, dy = -2 (exact). left p=-2 q=-1+u: t = (1-u)/2 = 0.4999999999999999: "
        "replace_v0. right p=2 q=4-(-1+u)=5-u, which rounds to 5: t=2.5, no change. bottom p=2 q=1: t = 0.5, "
        "not < t0, < t1: replace_v1. top p=-2 q=3: no change. p0 = [0, clamp(1 + t0*-2)] = [0, 1 - (1-u)] = [0, u]; "
        "p1 = [clamp(-1+u + 0.5*2), 0] = [u, 0]. u = 2.220446049250313e-16."),
    _lb("ulp-outside-corner", "(-1-u,1)-(1,-1-u) in C4: one ulp outside the corner: rejected by the bottom "
        "rule, as exactly.", ["ulp-outside", "corner"], [-1.0000000000000002, 1.0], [1.0, -1.0000000000000002], C4,
        lb_reject("bottom"),
        derivation="dx = 1 - (-1-u) = 2 + u: a tie between 2 and 2 + 2u, rounds to even 2.0; dy = -2 - u -> -2.0. "
        "left p=-2 q=-1-u: t = (1+u)/2 = 0.5000000000000001: replace_v0. right p=2 q=5+u -> 5: no change. "
        "bottom p=2 q=1: t = 0.5 < t0: reject."),
    _lb("ulp-straddling-top-edge", "(5,6-2^-50)-(5,6+2^-50): a two-ulp segment straddling the top edge: "
        "clipped at its midpoint.", ["ulp-inside", "ulp-outside", "vertical"],
        [5.0, 5.999999999999999], [5.0, 6.000000000000001], W,
        lb(0.0, 0.5, None, "top", [5.0, 5.999999999999999], [5.0, 6.0]),
        derivation="dx = 0.0, dy = 2^-49. left p=-0.0 q=4, right p=0.0 q=4: no change. bottom p=-2^-49 "
        "q=4-2^-50: t = -(2^51 - 2), no change. top p=2^-49 q=2^-50: t = 0.5: replace_v1. "
        "p1 = [clamp(5 + 0.5*0.0), 6] = [5, 6]."),
    _lb("ulp-above-top-edge", "(5,6+2^-50)-(5,7): above by one ulp: the top rule sees q = -2^-50 < 0 with p > 0.",
        ["ulp-outside", "vertical"], [5.0, 6.000000000000001], [5.0, 7.0], W, lb_reject("top"),
        derivation="dx = 0.0, dy = 7 - (6+2^-50) = 1 - 2^-50 (exact). left, right: p = +-0.0, q = 4: no change. "
        "bottom p<0 q=4+2^-50: t < 0, no change. top p=1-2^-50 q=-2^-50: t < 0 = t0: reject."),
    _lb("knife-edge-below-bottom", "(0.5,-1)-(0.5,-2^-60) in U lies wholly below the window (exactly: rejected), "
        "but dy = 1 - 2^-60 rounds to 1.0, so the bottom rule computes t = -1/-1 = 1.0, not > t1: replace_v0, "
        "and the pipeline accepts a one-point result; p1 is left unclipped, 2^-60 below the window, and is "
        "clamped onto the bottom edge.",
        ["knife-edge", "lb-unclipped-clamped", "tiny-offset", "vertical"], [0.5, -1.0], [0.5, -8.673617379884035e-19], U,
        lb(1.0, 1.0, "bottom", None, [0.5, 0.0], [0.5, 0.0]),
        derivation="dx = 0.0, dy = -2^-60 + 1 = fl(1 - 2^-60) = 1.0 (the doubles below 1 are 2^-53 apart). "
        "left p=-0.0 q=0.5, right p=0.0 q=0.5: no change. bottom p=-1.0 q=-1-0=-1: t = 1.0: replace_v0, t0 = 1. "
        "top p=1.0 q=1-(-1)=2: t = 2, no change. p0 = [clamp(0.5 + 1*0.0), ymin] = [0.5, 0.0]; p1 unclipped: "
        "[clamp(0.5, 0, 1), clamp(-2^-60, 0, 1)] = [0.5, 0.0]. "
        "Exact geometry: both endpoints have y < 0: rejected, hence acceptable.",
        acceptable=[{"accepted": False}]),
    _lb("unclipped-endpoint-outside", "(0.5,1)-(0.5,-2^-60) in U: the exact segment is clipped at y = 0, but "
        "p = -dy = fl(1 + 2^-60) = 1.0 = q, so the bottom rule gets t = 1 exactly (no change) and p1 is left "
        "unclipped, 2^-60 below the window; the clamp of spec/clip.md#lb-endpoint puts it at (0.5, 0), the exact "
        "endpoint, which Cohen-Sutherland also returns.",
        ["lb-unclipped-clamped", "tiny-offset", "vertical"], [0.5, 1.0], [0.5, -8.673617379884035e-19], U,
        lb(0.0, 1.0, None, None, [0.5, 1.0], [0.5, 0.0]),
        derivation="dx = 0.0, dy = -2^-60 - 1 -> -1.0. left p=-0.0 q=0.5, right p=0.0 q=0.5: no change. "
        "bottom p=1.0 q=1: t = 1.0, not < t1: no change. top p=-1.0 q=1-1=0.0: t = -0.0: no change. "
        "p1 unclipped: [clamp(0.5, 0, 1), clamp(-2^-60, 0, 1)] = [0.5, 0.0]."),
    _lb("integer-tokens", "Integer JSON tokens (2,3)-(8,5) in {1,2,9,6}: read as doubles.", ["integer-token", "inside"],
        [2, 3], [8, 5], {"xmin": 1, "ymin": 2, "xmax": 9, "ymax": 6},
        lb(0.0, 1.0, None, None, [2.0, 3.0], [8.0, 5.0])),
    # the worked examples of spec/clip.md#lb-endpoint and #knife-edges
    _lb("worked-huge-right", "spec/clip.md#lb-endpoint, example 1, (-1e17, 5)-(15, 5) in [0,10]^2: at the right "
        "boundary p = fl(15 + 1e17) and q = fl(10 + 1e17) are both 1.0000000000000002e17, so t = 1: no change, "
        "though p1 is 5 outside; the clamp gives (10, 5), the exact endpoint.",
        ["worked-example", "huge", "horizontal", "lb-unclipped-clamped"], [-1e17, 5.0], [15.0, 5.0], W10,
        lb(0.9999999999999999, 1.0, "left", None, [0.0, 5.0], [10.0, 5.0]),
        derivation="dx = 15 + 1e17 = 1.0000000000000002e17 (ulp(1e17) = 16: 1e17 + 15 rounds to 1e17 + 16), "
        "dy = 0. left: p = -1.0000000000000002e17, q = -1e17 - 0 = -1e17: t = 1e17/(1e17 + 16) = "
        "0.9999999999999999 (1 - 1.6e-16 lies nearer 1 - 2^-53 than 1 - 2^-52), in (0, 1]: replace_v0. right: "
        "p = 1.0000000000000002e17, q = 10 + 1e17 = 1.0000000000000002e17 (10 > 8 rounds up): t = 1, not < "
        "t1 = 1: no change. bottom p = -0.0, top p = 0.0, q = 5: no change. p0 = [0, clamp(5 + t*0)] = [0, 5]; "
        "p1 unclipped: [clamp(15, 0, 10), clamp(5, 0, 10)] = [10, 5], the exact endpoint. Not a knife-edge: "
        "the exact segment is accepted too (exactly, the right rule's t = (1e17 + 10)/(1e17 + 15) < 1 would "
        "set t1_boundary; rounded, t = 1 does not)."),
    _lb("worked-subnormal-left", "spec/clip.md#lb-endpoint, example 2, (-5e-324, 5)-(-20, 5) in [0,10]^2: "
        "t = fl(-5e-324/20) = -0.0, so t1 = -0.0 instead of a rejection (the exact segment misses by "
        "5e-324); both endpoints clamp to (0, 5). Cohen-Sutherland rejects it trivially "
        "(cs/worked-subnormal-left). A knife-edge: the exact rejection is acceptable.",
        ["worked-example", "subnormal", "underflow", "knife-edge", "negative-zero", "lb-unclipped-clamped"],
        [-5e-324, 5.0], [-20.0, 5.0], W10, lb(0.0, -0.0, None, "left", [0.0, 5.0], [0.0, 5.0]),
        derivation="dx = -20 + 5e-324 = -20, dy = 0. left: p = 20, q = -5e-324 - 0 = -5e-324: t = -5e-324/20 "
        "underflows to -0.0; p > 0: -0.0 < t0 = 0 is false, -0.0 < t1 = 1: replace_v1, t1 = -0.0. right: "
        "p = -20, q = 10 + 5e-324 = 10: t = -0.5, not > t1, not > t0: no change. bottom p = -0.0, top p = 0.0, "
        "q = 5: no change. p0 unclipped: [clamp(-5e-324, 0, 10), 5] = [0, 5]; p1 left: [0, clamp(5 + -0.0*0)] "
        "= [0, 5].", acceptable=[{"accepted": False}]),
    _lb("worked-corner-third", "spec/clip.md#knife-edges, (1.5, 1.5)-(-3, 0) in [-2, 0] x [1, 2]: Liang-Barsky "
        "gets the touch at the corner (0, 1), t0 = t1 = fl(1/3); Cohen-Sutherland rejects "
        "(cs/worked-corner-third).", ["worked-example", "corner-touch", "rounding"], [1.5, 1.5], [-3.0, 0.0],
        {"xmin": -2.0, "ymin": 1.0, "xmax": 0.0, "ymax": 2.0},
        lb(0.3333333333333333, 0.3333333333333333, "right", "bottom", [0.0, 1.0], [0.0, 1.0]),
        derivation="dx = -4.5, dy = -1.5. left: p = 4.5, q = 1.5 + 2 = 3.5: t = 0.7777777777777778 < 1: "
        "replace_v1, t1 = 0.7777777777777778. right: p = -4.5, q = 1.5 - 0 = 1.5: t = 1.5/4.5 = "
        "0.3333333333333333 > t0 = 0 and not > t1: replace_v0. bottom: p = 1.5, q = 1.5 - 1 = 0.5: t = "
        "0.3333333333333333, not < t0 (equal), < t1: replace_v1, t1 = 0.3333333333333333. top: p = -1.5, "
        "q = 1.5 - 2 = -0.5: t = 0.3333333333333333, not > t1, not > t0: no change. p0 (right) = [0, clamp(1.5 + "
        "t*-1.5)] = [0, clamp(1.5 - 0.5)] = [0, 1]; p1 (bottom) = [clamp(1.5 + t*-4.5), 1] = [clamp(1.5 - 1.5), 1] "
        "= [0, 1]."),
    _lb("worked-huge-left-miss", "spec/clip.md#knife-edges, (-1e17, 5)-(-1, 5), 1 unit left of [0,10]^2: "
        "dx = fl(1e17 - 1) = 1e17 = -q, so the left rule gets t = 1 and accepts the single point (0, 5); "
        "1 unit is within ulp(1e17) = 16 of the edge. A knife-edge: the exact rejection is acceptable; "
        "Cohen-Sutherland rejects trivially (cs/worked-huge-left-miss).",
        ["worked-example", "huge", "knife-edge", "t-one"], [-1e17, 5.0], [-1.0, 5.0], W10,
        lb(1.0, 1.0, "left", None, [0.0, 5.0], [0.0, 5.0]),
        derivation="dx = -1 + 1e17 = 1e17 (ulp 16), dy = 0. left: p = -1e17, q = -1e17 - 0 = -1e17: t = 1, "
        "> t0 = 0 and not > t1 = 1: replace_v0, t0 = 1. right: p = 1e17, q = 10 + 1e17 = 1.0000000000000002e17 "
        "(1e17 + 10 rounds to 1e17 + 16): t = 1.0000000000000002 is not < t0, not < t1: no change. bottom, top: "
        "p = -+0.0, q = 5: no change. p0 (left) = [0, clamp(5 + 1*0)] = [0, 5]; p1 unclipped = [clamp(-1, 0, 10), "
        "5] = [0, 5].", acceptable=[{"accepted": False}]),
] + segment_errors("lb") + [reversed_domain("lb")]


# =======================================================================================
# clip.lb_pq
# =======================================================================================

def _pq(name, desc, flags, p0, p1, window, expect=None, error=None, derivation=None):
    return hand(f"lb-pq/{name}", desc, flags, seg(p0, p1, window), expect=expect, error=error,
                derivation=derivation)


_PQ_FORM = "[[-dx, x0 - xmin], [dx, xmax - x0], [-dy, y0 - ymin], [dy, ymax - y0]]"

LB_PQ = [
    _pq("inside", f"(2,3)-(8,5) in W = [1,9]x[2,6]: dx = 6, dy = 2; {_PQ_FORM}.", ["inside"],
        [2.0, 3.0], [8.0, 5.0], W, [[-6.0, 1.0], [6.0, 7.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("region-top", "(2,7)-(8,8): dx 6, dy 1; q_top = 6 - 7 = -1.", ["region-top"],
        [2.0, 7.0], [8.0, 8.0], W, [[-6.0, 1.0], [6.0, 7.0], [-1.0, 5.0], [1.0, -1.0]]),
    _pq("region-bottom", "(2,1)-(8,0): dx 6, dy -1; q_bottom = 1 - 2 = -1.", ["region-bottom"],
        [2.0, 1.0], [8.0, 0.0], W, [[-6.0, 1.0], [6.0, 7.0], [1.0, -1.0], [-1.0, 5.0]]),
    _pq("region-left", "(0,3)-(-1,5): dx -1, dy 2; q_left = 0 - 1 = -1.", ["region-left"],
        [0.0, 3.0], [-1.0, 5.0], W, [[1.0, -1.0], [-1.0, 9.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("region-right", "(10,3)-(12,5): dx 2, dy 2; q_right = 9 - 10 = -1.", ["region-right"],
        [10.0, 3.0], [12.0, 5.0], W, [[-2.0, 9.0], [2.0, -1.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("region-top-left", "(0,7)-(-2,8): dx -2, dy 1.", ["region-top-left"],
        [0.0, 7.0], [-2.0, 8.0], W, [[2.0, -1.0], [-2.0, 9.0], [-1.0, 5.0], [1.0, -1.0]]),
    _pq("region-top-right", "(10,7)-(11,9): dx 1, dy 2.", ["region-top-right"],
        [10.0, 7.0], [11.0, 9.0], W, [[-1.0, 9.0], [1.0, -1.0], [-2.0, 5.0], [2.0, -1.0]]),
    _pq("region-bottom-left", "(0,1)-(-1,0): dx -1, dy -1.", ["region-bottom-left"],
        [0.0, 1.0], [-1.0, 0.0], W, [[1.0, -1.0], [-1.0, 9.0], [1.0, -1.0], [-1.0, 5.0]]),
    _pq("region-bottom-right", "(10,1)-(12,-1): dx 2, dy -2.", ["region-bottom-right"],
        [10.0, 1.0], [12.0, -1.0], W, [[-2.0, 9.0], [2.0, -1.0], [2.0, -1.0], [-2.0, 5.0]]),
    _pq("crossing-left", "(-1,3)-(3,5): dx 4, dy 2; q_left = -1 - 1 = -2.", ["crossing-one"],
        [-1.0, 3.0], [3.0, 5.0], W, [[-4.0, -2.0], [4.0, 10.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("crossing-top", "(5,4)-(7,8): dx 2, dy 4.", ["crossing-one"],
        [5.0, 4.0], [7.0, 8.0], W, [[-2.0, 4.0], [2.0, 4.0], [-4.0, 2.0], [4.0, 2.0]]),
    _pq("crossing-bottom", "(3,0)-(5,4): dx 2, dy 4; q_bottom = 0 - 2 = -2.", ["crossing-one"],
        [3.0, 0.0], [5.0, 4.0], W, [[-2.0, 2.0], [2.0, 6.0], [-4.0, -2.0], [4.0, 6.0]]),
    _pq("crossing-right", "(7,3)-(11,5): dx 4, dy 2.", ["crossing-one"],
        [7.0, 3.0], [11.0, 5.0], W, [[-4.0, 6.0], [4.0, 2.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("crossing-left-and-right", "(-15,3)-(17,5): dx 32, dy 2; q_right = 9 + 15 = 24.", ["crossing-two"],
        [-15.0, 3.0], [17.0, 5.0], W, [[-32.0, -16.0], [32.0, 24.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("crossing-top-and-bottom", "(4,14)-(6,-2): dx 2, dy -16; -dy = 16.", ["crossing-two"],
        [4.0, 14.0], [6.0, -2.0], W, [[-2.0, 3.0], [2.0, 5.0], [16.0, 12.0], [-16.0, -8.0]]),
    _pq("reversed", "(11,18)-(-5,-6): dx -16, dy -24, so -dx = 16, -dy = 24.", ["reversed", "both-outside-crossing"],
        [11.0, 18.0], [-5.0, -6.0], W, [[16.0, 10.0], [-16.0, -2.0], [24.0, 16.0], [-24.0, -12.0]]),
    _pq("non-integer", "(0,5)-(1.5,7): dx 1.5, dy 2.", ["outside-not-trivial"],
        [0.0, 5.0], [1.5, 7.0], W, [[-1.5, -1.0], [1.5, 9.0], [-2.0, 3.0], [2.0, 1.0]]),
    _pq("edge-touch", "(5,6)-(7,8): q_top = 6 - 6 = 0.0.", ["edge-touch"],
        [5.0, 6.0], [7.0, 8.0], W, [[-2.0, 4.0], [2.0, 4.0], [-2.0, 4.0], [2.0, 0.0]]),
    _pq("horizontal-negative-zero-p", "(-3,6)-(5,6): dy = 6 - 6 = 0.0, so the bottom p = -dy is -0.0 "
        "(x0 - x1 style code gives 0.0) and the top p is 0.0.", ["horizontal", "negative-zero", "along-edge"],
        [-3.0, 6.0], [5.0, 6.0], W, [[-8.0, -4.0], [8.0, 12.0], [-0.0, 4.0], [0.0, 0.0]]),
    _pq("vertical-negative-zero-p", "(1,3)-(1,5): dx = 0.0, so the left p = -dx = -0.0; q_left = 1 - 1 = 0.0.",
        ["vertical", "negative-zero", "along-edge"],
        [1.0, 3.0], [1.0, 5.0], W, [[-0.0, 0.0], [0.0, 8.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("vertical-down", "(9,4)-(9,0): dx 0.0, dy -4; q_right = 9 - 9 = 0.0.", ["vertical", "negative-zero"],
        [9.0, 4.0], [9.0, 0.0], W, [[-0.0, 8.0], [0.0, 0.0], [4.0, 2.0], [-4.0, 2.0]]),
    _pq("zero-length", "(4,4)-(4,4): dx = dy = 0.0: p = -0.0, 0.0, -0.0, 0.0.", ["zero-length", "negative-zero"],
        [4.0, 4.0], [4.0, 4.0], W, [[-0.0, 3.0], [0.0, 5.0], [-0.0, 2.0], [0.0, 2.0]]),
    _pq("zero-length-outside", "(10,7)-(10,7): q_right = -1, q_top = -1.", ["zero-length"],
        [10.0, 7.0], [10.0, 7.0], W, [[-0.0, 9.0], [0.0, -1.0], [-0.0, 5.0], [0.0, -1.0]]),
    _pq("negative-window", "(-6.5,-1.5)-(1.5,0.5) in B = [-2.5,-0.5]x[-1.5,0.5]: q_left = -6.5 + 2.5 = -4, "
        "q_right = -0.5 + 6.5 = 6, q_bottom = -1.5 + 1.5 = 0.0, q_top = 0.5 + 1.5 = 2.", ["negative-window"],
        [-6.5, -1.5], [1.5, 0.5], B, [[-8.0, -4.0], [8.0, 6.0], [-2.0, 0.0], [2.0, 2.0]]),
    _pq("zero-width-window", "(1,1)-(5,3) in ZW = [3,3]x[0,4].", ["zero-width-window"],
        [1.0, 1.0], [5.0, 3.0], ZW, [[-4.0, -2.0], [4.0, 2.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("huge", "(-1e300,-1e300)-(1e300,1e300) in HUGE: dx = dy = A + A = 2e300 exactly; q = 0.0 or 2e300.",
        ["huge"], [-1e300, -1e300], [1e300, 1e300], HUGE,
        [[-2e300, 0.0], [2e300, 2e300], [-2e300, 0.0], [2e300, 2e300]]),
    _pq("subnormal", "(-d,d)-(3d,d) in [0,2d]^2, d = 5e-324: dx = 4d = 2e-323, q_right = 2d + d = 1.5e-323; "
        "subnormal subtraction is exact.", ["subnormal", "negative-zero"],
        [-5e-324, 5e-324], [1.5e-323, 5e-324], SUB,
        [[-2e-323, -5e-324], [2e-323, 1.5e-323], [-0.0, 5e-324], [0.0, 5e-324]]),
    _pq("negative-zero-input", "(-0.0,-0.0)-(2,0.5) in Q = [-1,1]^2: dx = 2 - -0.0 = 2; q_left = -0.0 + 1 = 1.",
        ["negative-zero"], [-0.0, -0.0], [2.0, 0.5], Q,
        [[-2.0, 1.0], [2.0, 1.0], [-0.5, 1.0], [0.5, 1.0]]),
    _pq("negative-zero-q", "(-0.0,0)-(-0.0,1) in U: dx = -0.0 - -0.0 = 0.0 (x - x is +0), -dx = -0.0; "
        "q_left = -0.0 - 0.0 = -0.0; q_bottom = 0.0 - 0.0 = 0.0.", ["negative-zero"],
        [-0.0, 0.0], [-0.0, 1.0], U, [[-0.0, -0.0], [0.0, 1.0], [-1.0, 0.0], [1.0, 1.0]]),
    _pq("negative-zero-leaving", "(-0.0,0.5)-(-1,0.5) in U: dx = -1 - -0.0 = -1, so -dx = 1; dy = 0.0.",
        ["negative-zero"], [-0.0, 0.5], [-1.0, 0.5], U,
        [[1.0, -0.0], [-1.0, 1.0], [-0.0, 0.5], [0.0, 0.5]]),
    _pq("ulp-outside-corner", "(-1-u,1)-(1,-1-u) in C4, u = 2^-52: dx = 2 + u is a tie that rounds to even 2.0; "
        "q_right = 4 + 1 + u rounds to 5.0.", ["ulp-outside", "corner"],
        [-1.0000000000000002, 1.0], [1.0, -1.0000000000000002], C4,
        [[-2.0, -1.0000000000000002], [2.0, 5.0], [2.0, 1.0], [-2.0, 3.0]]),
    _pq("ulp-inside-corner", "(-1+u,1)-(1+u,-1) in C4: dx = 2 exactly; q_right = 5 - u rounds to 5.0 "
        "(u is a quarter of ulp(5)).", ["ulp-inside", "corner"],
        [-0.9999999999999998, 1.0], [1.0000000000000002, -1.0], C4,
        [[-2.0, -0.9999999999999998], [2.0, 5.0], [2.0, 1.0], [-2.0, 3.0]]),
    _pq("ulp-above-top-edge", "(5,6+2^-50)-(5,7): dy = 1 - 2^-50 = 0.9999999999999991 exactly; "
        "q_bottom = 4 + 2^-50 = 4.000000000000001; q_top = -2^-50.", ["ulp-outside", "vertical"],
        [5.0, 6.000000000000001], [5.0, 7.0], W,
        [[-0.0, 4.0], [0.0, 4.0], [-0.9999999999999991, 4.000000000000001], [0.9999999999999991, -8.881784197001252e-16]]),
    _pq("ulp-straddling-top-edge", "(5,6-2^-50)-(5,6+2^-50): dy = 2^-49; q_bottom = 4 - 2^-50 = "
        "3.999999999999999; q_top = 2^-50.", ["ulp-inside", "ulp-outside", "vertical"],
        [5.0, 5.999999999999999], [5.0, 6.000000000000001], W,
        [[-0.0, 4.0], [0.0, 4.0], [-1.7763568394002505e-15, 3.999999999999999],
         [1.7763568394002505e-15, 8.881784197001252e-16]]),
    _pq("rounded-dy", "(0.5,1)-(0.5,-2^-60) in U: dy = -2^-60 - 1 rounds to -1.0, so p_bottom = 1.0 = q_bottom.",
        ["vertical", "tiny-offset"], [0.5, 1.0], [0.5, -8.673617379884035e-19], U,
        [[-0.0, 0.5], [0.0, 0.5], [1.0, 1.0], [-1.0, 0.0]]),
    _pq("integer-tokens", "Integer JSON tokens (2,3)-(8,5) in {1,2,9,6}.", ["integer-token"],
        [2, 3], [8, 5], {"xmin": 1, "ymin": 2, "xmax": 9, "ymax": 6},
        [[-6.0, 1.0], [6.0, 7.0], [-2.0, 1.0], [2.0, 3.0]]),
    _pq("overflow-dx", "(-1.7e308,4)-(1.7e308,4): dx overflows: out_of_range (the clip domain).", ["overflow"],
        [-1.7e308, 4.0], [1.7e308, 4.0], W, error="out_of_range"),
    _pq("overflow-dy", "(5,1.7e308)-(5,-1.7e308): dy overflows.", ["overflow"],
        [5.0, 1.7e308], [5.0, -1.7e308], W, error="out_of_range"),
    _pq("overflow-x0-minus-xmin", "(1.7e308,0.5) twice in [-1.7e308,1.7e308]x[0,1]: q_left overflows.",
        ["overflow", "zero-length"], [1.7e308, 0.5], [1.7e308, 0.5], WIDE, error="out_of_range"),
    _pq("overflow-xmax-minus-x0", "(-1.7e308,0.5)-(0,0.5): q_right overflows.", ["overflow"],
        [-1.7e308, 0.5], [0.0, 0.5], WIDE, error="out_of_range"),
    _pq("overflow-y0-minus-ymin", "(0.5,1.7e308)-(0.5,0) in [0,1]x[-1.7e308,1.7e308]: q_bottom overflows.",
        ["overflow"], [0.5, 1.7e308], [0.5, 0.0], {"xmin": 0.0, "ymin": -1.7e308, "xmax": 1.0, "ymax": 1.7e308},
        error="out_of_range"),
    _pq("overflow-ymax-minus-y0", "(0.5,-1.7e308)-(0.5,0) in [0,1]x[-1.7e308,1.7e308]: q_top overflows.",
        ["overflow"], [0.5, -1.7e308], [0.5, 0.0], {"xmin": 0.0, "ymin": -1.7e308, "xmax": 1.0, "ymax": 1.7e308},
        error="out_of_range"),
    _pq("huge-near-max-no-overflow", "(max,0)-(max,1) in [0,max]x[0,1]: q_left = max - 0 = max, q_right = 0.0: "
        "finite, no error.", ["huge", "vertical"], [1.7976931348623157e308, 0.0], [1.7976931348623157e308, 1.0], MAXW,
        [[-0.0, 1.7976931348623157e308], [0.0, 0.0], [-1.0, 0.0], [1.0, 1.0]]),
] + segment_errors("lb-pq") + [reversed_domain("lb-pq")]


# =======================================================================================
# clip.lb_rule
# =======================================================================================

def _rule(name, desc, flags, p, q, expect=None, error=None):
    return hand(f"lb-rule/{name}", desc, flags, {"p": p, "q": q}, expect=expect, error=error)


def act(action: str, t) -> dict[str, Any]:
    return {"action": action, "t": t}


LB_RULE = [
    # p < 0, entering: a lower bound on t
    _rule("entering-t-negative", "p = -2, q = 1: t = -0.5 < 0: no change (lecture row).", ["entering", "table-row"],
          -2.0, 1.0, act("no_change", -0.5)),
    _rule("entering-t-zero-negative-zero", "p = -2, q = 0.0: t = 0.0/-2 = -0.0 (the sign of the quotient); "
          "-0.0 > 0.0 is false: no change, t = -0.0.", ["entering", "t-zero", "negative-zero"],
          -2.0, 0.0, act("no_change", -0.0)),
    _rule("entering-t-zero-positive-zero", "p = -2, q = -0.0: t = -0.0/-2 = +0.0: no change.",
          ["entering", "t-zero", "negative-zero"], -2.0, -0.0, act("no_change", 0.0)),
    _rule("entering-t-inside", "p = -4, q = -1: t = 0.25, 0 < t < 1: replace_v0 (lecture row).",
          ["entering", "table-row"], -4.0, -1.0, act("replace_v0", 0.25)),
    _rule("entering-t-one", "p = -2, q = -2: t = 1.0: not > t1 = 1, > t0 = 0: replace_v0 (the segment shrinks "
          "to V1, a touch).", ["entering", "t-one"], -2.0, -2.0, act("replace_v0", 1.0)),
    _rule("entering-t-above-one", "p = -2, q = -3: t = 1.5 > 1: reject (lecture row).", ["entering", "table-row"],
          -2.0, -3.0, act("reject", 1.5)),
    # p > 0, leaving: an upper bound on t
    _rule("leaving-t-negative", "p = 2, q = -1: t = -0.5 < 0: reject (lecture row).", ["leaving", "table-row"],
          2.0, -1.0, act("reject", -0.5)),
    _rule("leaving-t-zero", "p = 2, q = 0.0: t = 0.0, not < 0, < 1: replace_v1 (the segment shrinks to V0).",
          ["leaving", "t-zero"], 2.0, 0.0, act("replace_v1", 0.0)),
    _rule("leaving-t-negative-zero", "p = 2, q = -0.0: t = -0.0; -0.0 < 0.0 is false, so not a reject: "
          "replace_v1 with t = -0.0.", ["leaving", "t-zero", "negative-zero"], 2.0, -0.0, act("replace_v1", -0.0)),
    _rule("leaving-t-inside", "p = 4, q = 3: t = 0.75: replace_v1 (lecture row).", ["leaving", "table-row"],
          4.0, 3.0, act("replace_v1", 0.75)),
    _rule("leaving-t-one", "p = 2, q = 2: t = 1.0, not < 1: no change.", ["leaving", "t-one"],
          2.0, 2.0, act("no_change", 1.0)),
    _rule("leaving-t-above-one", "p = 2, q = 5: t = 2.5 > 1: no change (lecture row).", ["leaving", "table-row"],
          2.0, 5.0, act("no_change", 2.5)),
    # p = 0: parallel
    _rule("parallel-outside", "p = 0.0, q = -1 < 0: parallel and outside: reject, t null.", ["parallel"],
          0.0, -1.0, act("reject", None)),
    _rule("parallel-on-edge", "p = 0.0, q = 0.0: on the edge line: no change, t null.", ["parallel"],
          0.0, 0.0, act("no_change", None)),
    _rule("parallel-inside", "p = 0.0, q = 3: no change, t null.", ["parallel"], 0.0, 3.0, act("no_change", None)),
    _rule("parallel-negative-zero-p-outside", "p = -0.0 == 0, q = -1: reject.", ["parallel", "negative-zero"],
          -0.0, -1.0, act("reject", None)),
    _rule("parallel-negative-zero-both", "p = -0.0, q = -0.0: q < 0 is false: no change.",
          ["parallel", "negative-zero"], -0.0, -0.0, act("no_change", None)),
    _rule("parallel-negative-zero-q", "p = 0.0, q = -0.0: no change (q = -0.0 is on the edge, not outside).",
          ["parallel", "negative-zero"], 0.0, -0.0, act("no_change", None)),
    # rounding
    _rule("rounded-third", "p = 3, q = 1: t = fl(1/3) = 0.3333333333333333 (6004799503160661 * 2^-54): replace_v1.",
          ["leaving", "rounding"], 3.0, 1.0, act("replace_v1", 0.3333333333333333)),
    _rule("leaving-just-below-one", "p = 1 + 2^-52, q = 1: t = fl(1/(1+u)) = 1 - u = 0.9999999999999998 < 1: "
          "replace_v1.", ["leaving", "ulp-inside"], 1.0000000000000002, 1.0, act("replace_v1", 0.9999999999999998)),
    _rule("leaving-just-above-one", "p = 1, q = 1 + 2^-52: t = 1.0000000000000002 > 1: no change.",
          ["leaving", "ulp-outside"], 1.0, 1.0000000000000002, act("no_change", 1.0000000000000002)),
    _rule("entering-just-below-one", "p = -(1+u), q = -1: t = 1 - u = 0.9999999999999998: replace_v0.",
          ["entering", "ulp-inside"], -1.0000000000000002, -1.0, act("replace_v0", 0.9999999999999998)),
    _rule("entering-just-above-one", "p = -1, q = -(1+u): t = 1.0000000000000002 > 1: reject.",
          ["entering", "ulp-outside"], -1.0, -1.0000000000000002, act("reject", 1.0000000000000002)),
    # huge and subnormal
    _rule("huge", "p = 1e300, q = 5e299: fl(5e299) is fl(1e300)/2 exactly (halving maps nearest to nearest): "
          "t = 0.5: replace_v1.", ["huge", "leaving"], 1e300, 5e299, act("replace_v1", 0.5)),
    _rule("huge-max", "p = -max, q = max (max = 1.7976931348623157e308): t = -1: no change.", ["huge", "entering"],
          -1.7976931348623157e308, 1.7976931348623157e308, act("no_change", -1.0)),
    _rule("overflow-subnormal-p", "p = 5e-324 = 2^-1074, q = 1: q/p = 2^1074 overflows: out_of_range.",
          ["overflow", "subnormal"], 5e-324, 1.0, error="out_of_range"),
    _rule("overflow-subnormal-p-reject", "p = 5e-324, q = -1: q/p = -inf would be a reject, but an infinite t "
          "is out_of_range in clip.lb_rule.", ["overflow", "subnormal"], 5e-324, -1.0, error="out_of_range"),
    _rule("overflow-negative-subnormal-p", "p = -5e-324, q = 1: q/p = -inf: out_of_range.", ["overflow", "subnormal"],
          -5e-324, 1.0, error="out_of_range"),
    _rule("overflow-huge-q", "p = 0.5, q = max: 2 * max overflows: out_of_range.", ["overflow", "huge"],
          0.5, 1.7976931348623157e308, error="out_of_range"),
    _rule("subnormal-ratio-one", "p = q = 5e-324: t = 1: no change.", ["subnormal", "t-one", "leaving"],
          5e-324, 5e-324, act("no_change", 1.0)),
    _rule("subnormal-ratio-half", "p = 2d = 1e-323, q = d = 5e-324: t = 0.5: replace_v1.", ["subnormal", "leaving"],
          1e-323, 5e-324, act("replace_v1", 0.5)),
    _rule("subnormal-entering-reject", "p = -d, q = -2d: t = 2: reject.", ["subnormal", "entering"],
          -5e-324, -1e-323, act("reject", 2.0)),
    _rule("underflow-to-zero", "p = 2, q = d = 2^-1074: t = 2^-1075 is halfway between 0 and d; ties to even "
          "gives +0.0: replace_v1 with t = 0.0.", ["subnormal", "underflow", "leaving"],
          2.0, 5e-324, act("replace_v1", 0.0)),
    _rule("underflow-to-negative-zero", "p = -2, q = d: t = -2^-1075 rounds (ties to even) to -0.0, keeping "
          "the quotient's sign: no change, t = -0.0.", ["subnormal", "underflow", "negative-zero", "entering"],
          -2.0, 5e-324, act("no_change", -0.0)),
    _rule("subnormal-tie-to-even", "p = 2, q = 3d = 1.5e-323: t = 1.5d, a tie between d and 2d; the even "
          "one is 2d = 1e-323: replace_v1.", ["subnormal", "rounding", "leaving"],
          2.0, 1.5e-323, act("replace_v1", 1e-323)),
    _rule("subnormal-round-up", "p = 4, q = 3d: t = 0.75d rounds to d = 5e-324: replace_v1.",
          ["subnormal", "rounding", "leaving"], 4.0, 1.5e-323, act("replace_v1", 5e-324)),
    _rule("integer-tokens", "p = 4, q = 3 as JSON integers: read as doubles, t = 0.75.", ["integer-token", "leaving"],
          4, 3, act("replace_v1", 0.75)),
    # errors
    _rule("nan-p", "p NaN.", ["nan"], "NaN", 1.0, error="invalid_argument"),
    _rule("nan-q", "q NaN.", ["nan"], 1.0, "NaN", error="invalid_argument"),
    _rule("infinity-p", "p +Infinity (would give t = 0, but p must be finite).", ["infinity"], "Infinity", 1.0,
          error="invalid_argument"),
    _rule("negative-infinity-q", "q -Infinity.", ["infinity"], 1.0, "-Infinity", error="invalid_argument"),
    _rule("string-p", "p \"abc\".", ["mistyped-argument"], "abc", 1.0, error="invalid_argument"),
    _rule("boolean-q", "q true.", ["mistyped-argument"], 1.0, True, error="invalid_argument"),
    _rule("array-p", "p [1] (an array, not a number).", ["mistyped-argument"], [1.0], 1.0, error="invalid_argument"),
    _rule("null-q", "q null.", ["mistyped-argument"], 1.0, None, error="invalid_argument"),
    hand("lb-rule/missing-q", "No q.", ["missing-argument"], {"p": 1.0}, error="invalid_argument"),
    hand("lb-rule/missing-p", "No p.", ["missing-argument"], {"q": 1.0}, error="invalid_argument"),
]


# =======================================================================================
# clip.window_to_viewport
# =======================================================================================

def _wv(name, desc, flags, point, window, viewport, expect=None, error=None, derivation=None):
    return hand(f"w2v/{name}", desc, flags, {"point": point, "window": window, "viewport": viewport},
                expect=expect, error=error, derivation=derivation)


V21 = {"xmin": 0.0, "ymin": 0.0, "xmax": 2.0, "ymax": 1.0}

WINDOW_TO_VIEWPORT = [
    _wv("identity", "U to U: ww = wh = vw = vh = 1, sx = sy = 1: (0.25,0.75) -> (0.25*1 + 0, 0.75*1 + 0).",
        ["identity"], [0.25, 0.75], U, U, [0.25, 0.75]),
    _wv("scaling", "[0,2]x[0,4] to [0,8]^2: sx = 8/2 = 4, sy = 8/4 = 2; (1,3) -> (1*4 + 0, 3*2 + 0) = (4, 6).",
        ["scaling"], [1.0, 3.0], {"xmin": 0.0, "ymin": 0.0, "xmax": 2.0, "ymax": 4.0},
        {"xmin": 0.0, "ymin": 0.0, "xmax": 8.0, "ymax": 8.0}, [4.0, 6.0]),
    _wv("translation", "[0,2]^2 to [10,12]x[20,22]: sx = sy = 1; (0.5,1.5) -> (0.5 + 10, 1.5 + 20).",
        ["translation"], [0.5, 1.5], {"xmin": 0.0, "ymin": 0.0, "xmax": 2.0, "ymax": 2.0},
        {"xmin": 10.0, "ymin": 20.0, "xmax": 12.0, "ymax": 22.0}, [10.5, 21.5]),
    _wv("scale-and-translate", "W = [1,9]x[2,6] to [0,2]x[0,1]: sx = 2/8 = 0.25, sy = 1/4 = 0.25; "
        "(5,4) -> ((5-1)*0.25 + 0, (4-2)*0.25 + 0) = (1, 0.5).", ["scaling", "translation"],
        [5.0, 4.0], W, V21, [1.0, 0.5]),
    _wv("window-min-corner", "W to [0,2]x[0,1]: (xmin, ymin) = (1,2): (1-1)*0.25 + 0 = 0.0 exactly.",
        ["corner"], [1.0, 2.0], W, V21, [0.0, 0.0]),
    _wv("window-max-corner", "W to [0,2]x[0,1]: (9,6): (8*0.25, 4*0.25) = (2, 1).", ["corner"],
        [9.0, 6.0], W, V21, [2.0, 1.0]),
    _wv("negative-windows", "[-4,-2]x[-3,-1] to [-1,1]^2: ww = -2 - -4 = 2, wh = 2, vw = vh = 2, sx = sy = 1; "
        "(-3,-2) -> ((-3+4)*1 + -1, (-2+3)*1 + -1) = (0.0, 0.0).", ["negative-window"],
        [-3.0, -2.0], {"xmin": -4.0, "ymin": -3.0, "xmax": -2.0, "ymax": -1.0}, Q, [0.0, 0.0]),
    _wv("non-integer-windows", "B = [-2.5,-0.5]x[-1.5,0.5] to [0.5,1.5]x[-0.25,0.25]: sx = 1/2 = 0.5, "
        "sy = 0.5/2 = 0.25; (-1.5,0) -> ((-1.5+2.5)*0.5 + 0.5, (0+1.5)*0.25 + -0.25) = (1, 0.125).",
        ["negative-window"], [-1.5, 0.0], B, {"xmin": 0.5, "ymin": -0.25, "xmax": 1.5, "ymax": 0.25}, [1.0, 0.125]),
    _wv("point-outside-window", "The map is affine and applied as is: (-3,10) with W to [0,2]x[0,1] -> "
        "((-3-1)*0.25, (10-2)*0.25) = (-1, 2).", ["outside-window-point"], [-3.0, 10.0], W, V21, [-1.0, 2.0]),
    _wv("zero-size-viewport", "Viewport the point (5,7): vw = vh = 0, sx = sy = 0.0; (3,3) -> (2*0 + 5, 1*0 + 7).",
        ["zero-size-viewport"], [3.0, 3.0], W, {"xmin": 5.0, "ymin": 7.0, "xmax": 5.0, "ymax": 7.0}, [5.0, 7.0]),
    _wv("zero-size-viewport-negative-zero", "Viewport {-0.0,-0.0,-0.0,-0.0}: vw = -0.0 - -0.0 = 0.0, sx = 0.0. "
        "For p.x = -3: (-3-1)*0.0 = -0.0, -0.0 + -0.0 = -0.0; for p.y = 4: (4-2)*0.0 = 0.0, 0.0 + -0.0 = 0.0.",
        ["zero-size-viewport", "negative-zero"], [-3.0, 4.0], W,
        {"xmin": -0.0, "ymin": -0.0, "xmax": -0.0, "ymax": -0.0}, [-0.0, 0.0]),
    _wv("negative-zero-edges", "Window and viewport with -0.0 lower edges: ww = 1 - -0.0 = 1, vw = 2; "
        "(-0.0,-0.0): p.x - w.xmin = -0.0 - -0.0 = 0.0, 0.0*2 = 0.0, 0.0 + -0.0 = 0.0: -0.0 edges come out as 0.0.",
        ["negative-zero"], [-0.0, -0.0], {"xmin": -0.0, "ymin": -0.0, "xmax": 1.0, "ymax": 1.0},
        {"xmin": -0.0, "ymin": -0.0, "xmax": 2.0, "ymax": 2.0}, [0.0, 0.0]),
    _wv("huge", "HUGE = [-1e300,1e300]^2 to itself: ww = vw = A - -A = 2A exactly, sx = sy = 1; "
        "(0, -1e300) -> ((0 + A)*1 + -A, (-A + A)*1 + -A) = (0.0, -1e300).", ["huge", "identity"],
        [0.0, -1e300], HUGE, HUGE, [0.0, -1e300]),
    _wv("huge-viewport", "U to [0,1e300]^2: sx = A/1 = A; (0.5, 0.25) -> (0.5*A, 0.25*A) = (5e299, 2.5e299) "
        "(exact scalings by powers of two).", ["huge", "scaling"], [0.5, 0.25], U,
        {"xmin": 0.0, "ymin": 0.0, "xmax": 1e300, "ymax": 1e300}, [5e299, 2.5e299]),
    _wv("subnormal", "[0,4d]^2 to [0,2d]^2, d = 5e-324: sx = 2d/4d = 0.5; (2d, 4d) -> (d, 2d).", ["subnormal"],
        [1e-323, 2e-323], {"xmin": 0.0, "ymin": 0.0, "xmax": 2e-323, "ymax": 2e-323}, SUB, [5e-324, 1e-323]),
    _wv("zero-width-window", "Window [3,3]x[0,4]: ww = 0: nothing to map from: degenerate.", ["zero-width-window"],
        [3.0, 2.0], ZW, U, error="degenerate"),
    _wv("zero-height-window", "Window [0,4]x[2,2]: wh = 0: degenerate.", ["zero-height-window"],
        [1.0, 2.0], ZH, U, error="degenerate"),
    _wv("point-window", "Window {1,1,1,1}: both sizes 0: degenerate.", ["zero-width-window"],
        [1.0, 1.0], {"xmin": 1.0, "ymin": 1.0, "xmax": 1.0, "ymax": 1.0}, U, error="degenerate"),
    _wv("inverted-viewport", "Viewport xmin 1 > xmax 0: invalid_argument like an inverted window.",
        ["inverted-window"], [0.5, 0.5], U, {"xmin": 1.0, "ymin": 0.0, "xmax": 0.0, "ymax": 1.0},
        error="invalid_argument"),
    _wv("inverted-viewport-y", "Viewport ymin 1 > ymax 0 (a y-down viewport is not accepted).",
        ["inverted-window"], [0.5, 0.5], U, {"xmin": 0.0, "ymin": 1.0, "xmax": 1.0, "ymax": 0.0},
        error="invalid_argument"),
    _wv("inverted-window", "Window xmin 9 > xmax 1.", ["inverted-window"], [5.0, 4.0],
        {"xmin": 9.0, "ymin": 2.0, "xmax": 1.0, "ymax": 6.0}, U, error="invalid_argument"),
    _wv("inverted-before-degenerate", "Zero-width window and inverted viewport: invalid_argument comes first.",
        ["inverted-window", "zero-width-window"], [3.0, 2.0], ZW,
        {"xmin": 1.0, "ymin": 0.0, "xmax": 0.0, "ymax": 1.0}, error="invalid_argument"),
    _wv("overflow-window-width", "Window [-1.7e308,1.7e308]x[0,1]: ww overflows: out_of_range.", ["overflow"],
        [0.0, 0.5], WIDE, U, error="out_of_range"),
    _wv("overflow-viewport-width", "Viewport [-1.7e308,1.7e308]x[0,1]: vw overflows: out_of_range.", ["overflow"],
        [0.5, 0.5], U, WIDE, error="out_of_range"),
    _wv("overflow-before-degenerate", "Window [-1.7e308,1.7e308]x[0,0]: ww = inf and wh = 0; the size check "
        "comes first: out_of_range.", ["overflow", "zero-height-window"], [0.0, 0.0],
        {"xmin": -1.7e308, "ymin": 0.0, "xmax": 1.7e308, "ymax": 0.0}, U, error="out_of_range"),
    _wv("overflow-scale", "Window [0,d]x[0,1], viewport [0,1e300]x[0,1]: sx = 1e300/5e-324 overflows.",
        ["overflow", "subnormal"], [0.0, 0.0], {"xmin": 0.0, "ymin": 0.0, "xmax": 5e-324, "ymax": 1.0},
        {"xmin": 0.0, "ymin": 0.0, "xmax": 1e300, "ymax": 1.0}, error="out_of_range"),
    _wv("overflow-product", "U to [0,1e300]^2, point (1e10, 0.5): (1e10 - 0)*A ~ 1e310 overflows.", ["overflow"],
        [1e10, 0.5], U, {"xmin": 0.0, "ymin": 0.0, "xmax": 1e300, "ymax": 1e300}, error="out_of_range"),
    _wv("overflow-point-offset", "Window [-1e308,0]x[-1,1] (ww = 1e308 is finite), point.x = 1.7e308: "
        "point.x - w.xmin = 1.7e308 + 1e308 overflows.", ["overflow", "outside-window-point"], [1.7e308, 0.0],
        {"xmin": -1e308, "ymin": -1.0, "xmax": 0.0, "ymax": 1.0}, U,
        error="out_of_range"),
    _wv("overflow-sum", "U to [1e308,1.5e308]x[0,1]: vw = fl(1.5e308 - 1e308) ~ 5e307, point.x = 2: "
        "2*vw ~ 1e308 is finite, + 1e308 ~ 2e308 overflows.", ["overflow"], [2.0, 0.5], U,
        {"xmin": 1e308, "ymin": 0.0, "xmax": 1.5e308, "ymax": 1.0}, error="out_of_range"),
    _wv("integer-tokens", "Integer JSON tokens: (1,3), [0,2]x[0,4] to [0,8]^2 -> (4, 6).", ["integer-token"],
        [1, 3], {"xmin": 0, "ymin": 0, "xmax": 2, "ymax": 4}, {"xmin": 0, "ymin": 0, "xmax": 8, "ymax": 8},
        [4.0, 6.0]),
    # argument errors
    _wv("nan-point-x", "point.x NaN.", ["nan"], ["NaN", 0.5], U, U, error="invalid_argument"),
    _wv("infinity-point-y", "point.y +Infinity.", ["infinity"], [0.5, "Infinity"], U, U, error="invalid_argument"),
    _wv("negative-infinity-window-xmin", "window.xmin -Infinity.", ["infinity"], [0.5, 0.5],
        {"xmin": "-Infinity", "ymin": 0.0, "xmax": 1.0, "ymax": 1.0}, U, error="invalid_argument"),
    _wv("nan-window-ymax", "window.ymax NaN.", ["nan"], [0.5, 0.5],
        {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0, "ymax": "NaN"}, U, error="invalid_argument"),
    _wv("nan-viewport-xmax", "viewport.xmax NaN.", ["nan"], [0.5, 0.5], U,
        {"xmin": 0.0, "ymin": 0.0, "xmax": "NaN", "ymax": 1.0}, error="invalid_argument"),
    _wv("infinity-viewport-ymin", "viewport.ymin +Infinity (also inverted).", ["infinity"], [0.5, 0.5], U,
        {"xmin": 0.0, "ymin": "Infinity", "xmax": 1.0, "ymax": 1.0}, error="invalid_argument"),
    _wv("point-three-numbers", "point [0.5, 0.5, 0.5].", ["mistyped-argument"], [0.5, 0.5, 0.5], U, U,
        error="invalid_argument"),
    _wv("string-coordinate", "point.y \"abc\".", ["mistyped-argument"], [0.5, "abc"], U, U, error="invalid_argument"),
    _wv("boolean-coordinate", "viewport.xmin false.", ["mistyped-argument"], [0.5, 0.5], U,
        {"xmin": False, "ymin": 0.0, "xmax": 1.0, "ymax": 1.0}, error="invalid_argument"),
    _wv("viewport-missing-ymax", "A viewport without ymax.", ["mistyped-argument"], [0.5, 0.5], U,
        {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0}, error="invalid_argument"),
    hand("w2v/missing-viewport", "No viewport.", ["missing-argument"], {"point": [0.5, 0.5], "window": U},
         error="invalid_argument"),
    hand("w2v/missing-point", "No point.", ["missing-argument"], {"window": U, "viewport": U},
         error="invalid_argument"),
]


HAND = {
    "clip.outcode": OUTCODE,
    "clip.cs_classify": CS_CLASSIFY,
    "clip.cohen_sutherland": COHEN_SUTHERLAND,
    "clip.lb_pq": LB_PQ,
    "clip.lb_rule": LB_RULE,
    "clip.liang_barsky": LIANG_BARSKY,
    "clip.window_to_viewport": WINDOW_TO_VIEWPORT,
}
