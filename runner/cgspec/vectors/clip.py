"""The clip area's vector files, cases/clip/*.json (`python -m cgspec.vectors clip`).

Each file holds the hand cases of hand_clip.py first (literal data), then oracle cases
drawn by fixed-seed `random.Random` generators, with expected values from
cgspec.oracle.clip: the spec pipeline emulated with exact rounding, and, for the two
clipping algorithms, the exact geometry for flags and knife-edge alternatives.
Deterministic: the same code writes the same bytes.
"""

from __future__ import annotations

import math
import random
from typing import Any, Callable, Iterator

from ..oracle import clip as oracle
from ..oracle.clip import ORACLE_NAME, Win
from . import hand_clip
from .common import CaseFile, used_notes, window

NOTES: dict[str, str] = {
    # regions and positions
    "region-inside": "A point inside the window: outcode 0.",
    "numbering-spec": "The numbering argument: spec (the default when absent) is TOP = 8, BOTTOM = 4, RIGHT = 2, LEFT = 1.",
    "numbering-lecture": "numbering lecture: the slide's diagram, bits above, left, below, right = 8, 4, 2, 1 (spec/clip.md#outcode-numbering).",
    "region-top": "Above the window only (y > ymax): TOP = 8.",
    "region-bottom": "Below the window only (y < ymin): BOTTOM = 4.",
    "region-left": "Left of the window only (x < xmin): LEFT = 1; the slide's numbering (numbering lecture) gives 4 here.",
    "region-right": "Right of the window only (x > xmax): RIGHT = 2; the slide's numbering (numbering lecture) gives 1 here.",
    "region-top-left": "The top-left outer region: TOP | LEFT = 9.",
    "region-top-right": "The top-right outer region: TOP | RIGHT = 10.",
    "region-bottom-left": "The bottom-left outer region: BOTTOM | LEFT = 5.",
    "region-bottom-right": "The bottom-right outer region: BOTTOM | RIGHT = 6.",
    "on-edge": "A point exactly on a border: the window is closed, so it is inside (strict comparisons).",
    "corner": "A point exactly on (or a segment through) a window corner.",
    "inside": "The whole segment is inside the window: accepted, returned unchanged.",
    "outside": "The segment misses the window (exactly): rejected.",
    "crossing": "The segment crosses the border: part of it is clipped off.",
    "crossing-one": "The segment crosses one boundary: one endpoint is replaced.",
    "crossing-two": "The segment crosses two boundaries: both endpoints are replaced.",
    "both-outside-crossing": "Both endpoints are outside, in regions sharing no outcode bit, and the segment crosses the window.",
    "outside-shared-bit": "Both endpoints outside, in different regions that share a bit: trivially rejected.",
    "outside-not-trivial": "Outcodes share no bit, yet the segment misses the window: rejected only after clipping.",
    "reversed": "The same segment as another case with p0 and p1 swapped: results follow the input orientation.",
    # touching (spec/clip.md#touching)
    "corner-touch": "The segment meets the window in one corner point only: accepted, p0 = p1 = the corner (closed window; Shapely, Skia, AGG drop it).",
    "edge-touch": "The segment meets the window in one point of an edge only: accepted as that point.",
    "along-edge": "The segment lies on a window edge line, wholly or partly: the part on the edge is accepted.",
    "zero-length": "p0 = p1: accepted if the point is in the closed window (inside, on an edge or corner), rejected outside.",
    # shapes of input
    "vertical": "A vertical segment (dx = 0): p = -dx is -0.0 for the left boundary.",
    "horizontal": "A horizontal segment (dy = 0).",
    "negative-window": "A window with negative and non-integer edges.",
    "zero-width-window": "A window of zero width (xmin = xmax), a valid segment-shaped window for clipping; degenerate to map from.",
    "zero-height-window": "A window of zero height (ymin = ymax).",
    "zero-size-viewport": "A zero-size viewport is valid: everything maps to one point.",
    "identity": "Window and viewport are the same rectangle.",
    "scaling": "The window-to-viewport map scales.",
    "translation": "The window-to-viewport map translates.",
    "huge": "Coordinates near 1e300 or the largest double, with finite clip-domain differences.",
    "overflow": "A pinned intermediate overflows binary64 (x1 - x0 for coordinates near +-1.7e308, q/p, a scale or a product): out_of_range, never an infinite or NaN result.",
    "subnormal": "Subnormal values (down to 5e-324): arithmetic on them must be IEEE, not flushed to zero.",
    "underflow": "A quotient underflows to zero and keeps its sign.",
    "negative-zero": "-0.0 in the input or the result: the sign of zero is part of the result (an unclipped -0.0 comes back as -0.0; -dx is -0.0 when dx = 0).",
    "integer-token": "JSON integer tokens where reals are expected are read as doubles.",
    "extra-key": "Keys beyond xmin, ymin, xmax, ymax in a window are ignored.",
    "ulp-inside": "A point or crossing one ulp inside an edge or corner (math.nextafter).",
    "ulp-outside": "A point or crossing one ulp (or a few) outside an edge or corner.",
    "tiny-offset": "An endpoint off an edge by far less than an ulp of the segment's extent (2^-60): differences involving it round, so t comes out exactly 0 or 1.",
    "ill-conditioned": "The segment is nearly parallel to a boundary it is clipped against: Cohen-Sutherland's endpoint, recomputed from already rounded endpoints, is far (more than 2^16 ulps of the largest input) from the exact endpoint though within a few ulps of the exact line; a correct implementation with another operation order lands visibly elsewhere, so at the tolerant level this case may fail it.",
    "rounding": "A value that is not exact in binary64; the rounding (to nearest, ties to even) is part of the expectation.",
    # lb_rule
    "table-row": "One of the lecture's six rows of the Liang-Barsky rules table (open intervals).",
    "entering": "p < 0: the boundary is entering, q/p is a lower bound on t.",
    "leaving": "p > 0: the boundary is leaving, q/p is an upper bound on t.",
    "parallel": "p = 0 (+-0.0): the segment is parallel to the boundary; q < 0 rejects, q >= 0 changes nothing, t is null.",
    "t-zero": "t exactly 0 (or -0.0): the extension of the lecture's table at the closed end t = 0.",
    "t-one": "t exactly 1: the extension of the lecture's table at the closed end t = 1.",
    # errors
    "nan": "A NaN coordinate or edge (\"NaN\"): invalid_argument.",
    "infinity": "An infinite coordinate or edge (\"Infinity\" / \"-Infinity\"): invalid_argument.",
    "inverted-window": "xmin > xmax or ymin > ymax (window or viewport): invalid_argument, checked before any arithmetic.",
    "missing-argument": "A required argument is missing: invalid_argument.",
    "mistyped-argument": "An argument of the wrong JSON shape: a point of 1 or 3 numbers, a string or boolean or null coordinate, a window without ymax or given as an array: invalid_argument.",
    "degenerate": "A zero-width or zero-height window has nothing to map from: degenerate.",
    "outside-window-point": "The point is outside the window; the map is affine and is applied as is.",
    # oracle families
    "random": "Oracle case: random segment in a random window, coordinates of varied magnitude (1e-320 to 1e300), some windows far from the origin.",
    "grid": "Oracle case: integer or half/quarter-integer grid segment: ties, edges, corners and zero-width windows are common.",
    "boundary-heavy": "Oracle case: endpoints exactly on edges and corners or a few ulps off them, segments through a corner +- 1 ulp, segments nearly along an edge.",
    "knife-edge": "The spec pipeline's discrete outcome (accept or reject) differs from the exact geometry's, on a single rounding: expect holds the pipeline's result, acceptable the exact one (rounded to nearest).",
    "worked-example": "A worked example of spec/clip.md's prose (#lb-endpoint, #knife-edges), as a vector, for both algorithms.",
    "lb-unclipped-clamped": "An endpoint Liang-Barsky leaves unclipped (t rounded to exactly 0 or 1) lies outside the window; spec/clip.md#lb-endpoint clamps it onto the border, so accepted results stay in the closed window.",
}

ORACLE_DESC = ("expect is the spec pipeline, every pinned binary64 operation evaluated exactly in "
               "fractions.Fraction and rounded once to nearest (cgspec.oracle.clip)")

NX = math.nextafter
INF = math.inf

# ---------------------------------------------------------------------------------------
# Segment families. Each yields (p0, p1, Win, description-of-the-draw).
# ---------------------------------------------------------------------------------------

SEEDS = {"random": 71001, "grid": 71002, "boundary": 71003, "huge": 71004}
COUNTS = {"random": 400, "grid": 400, "boundary": 400, "huge": 40}

_EXPONENTS = [-300, -100, -20, -6, -2, 0, 0, 0, 0, 1, 2, 3, 5, 8, 20, 100, 300]


def _ulps(x: float, k: int) -> float:
    for _ in range(abs(k)):
        x = NX(x, INF if k > 0 else -INF)
    return x


def random_segment(rng: random.Random):
    if rng.random() < 0.03:
        s, tag = 1e-320, "subnormal scale 1e-320"
    else:
        e = rng.choice(_EXPONENTS)
        s, tag = 10.0 ** e, f"scale 1e{e}"
    far = rng.random() < 0.15
    off = 1e4 if far else 1.0
    cx, cy = rng.uniform(-4, 4) * s * off, rng.uniform(-4, 4) * s * off
    hw = 0.0 if rng.random() < 0.04 else rng.uniform(0, 3) * s
    hh = 0.0 if rng.random() < 0.04 else rng.uniform(0, 3) * s
    w = Win(cx - hw, cy - hh, cx + hw, cy + hh)

    def coord(c: float, lo: float, hi: float) -> float:
        m = rng.random()
        if m < 0.25:
            return rng.uniform(lo, hi)
        if m < 0.9:
            return c + rng.uniform(-4, 4) * s
        return c + rng.uniform(-1, 1) * s * 1e3
    p0 = (coord(cx, w.xmin, w.xmax), coord(cy, w.ymin, w.ymax))
    p1 = (coord(cx, w.xmin, w.xmax), coord(cy, w.ymin, w.ymax))
    return p0, p1, w, tag + (", window far from the origin" if far else "")


def grid_segment(rng: random.Random):
    xmin = float(rng.randint(-4, 3))
    ymin = float(rng.randint(-4, 3))
    xmax = xmin + rng.choice([0, 1, 2, 2, 3, 4, 4, 6])
    ymax = ymin + rng.choice([0, 1, 2, 2, 3, 4, 4, 6])
    w = Win(xmin, ymin, xmax, ymax)
    den = rng.choice([1, 1, 1, 2, 4])

    def c(lo: float, hi: float) -> float:
        return rng.randint(int(lo - 3) * den, int(hi + 3) * den) / den
    p0 = (c(xmin, xmax), c(ymin, ymax))
    m = rng.random()
    if m < 0.25:        # exactly through a corner, t = k0/(k0 + k1): often not dyadic
        cx, cy = rng.choice([xmin, xmax]), rng.choice([ymin, ymax])
        a = b = 0
        while a == 0 and b == 0:
            a, b = rng.randint(-3, 3), rng.randint(-3, 3)
        k0, k1 = rng.randint(1, 3), rng.randint(1, 3)
        return (cx + k0 * a, cy + k0 * b), (cx - k1 * a, cy - k1 * b), w, "grid, through a corner"
    if m < 0.35:
        p1 = p0
    elif m < 0.45:      # along a horizontal edge line
        y = rng.choice([ymin, ymax])
        p0, p1 = (p0[0], y), (c(xmin, xmax), y)
    elif m < 0.55:      # along a vertical edge line
        x = rng.choice([xmin, xmax])
        p0, p1 = (x, p0[1]), (x, c(ymin, ymax))
    else:
        p1 = (c(xmin, xmax), c(ymin, ymax))
    return p0, p1, w, f"grid step 1/{den}"


def boundary_segment(rng: random.Random):
    kind = rng.randrange(6)
    if kind <= 1:
        e = rng.choice([0, 0, 2, -2, 5, 8, -10, 100, -100])
        s = 10.0 ** e
        xmin, ymin = rng.uniform(-5, 5) * s, rng.uniform(-5, 5) * s
        xmax = xmin + (0.0 if rng.random() < 0.08 else rng.uniform(0.1, 4) * s)
        ymax = ymin + (0.0 if rng.random() < 0.08 else rng.uniform(0.1, 4) * s)
        w = Win(xmin, ymin, xmax, ymax)

        def val(lo: float, hi: float) -> float:
            k = rng.randrange(9)
            if k == 0:
                return lo
            if k == 1:
                return hi
            if k in (2, 3):
                return _ulps(rng.choice([lo, hi]), rng.choice([-2, -1, 1, 2]))
            if k == 4:
                return rng.uniform(lo, hi)
            if k == 5:
                return lo - rng.uniform(0, 3) * s
            if k == 6:
                return hi + rng.uniform(0, 3) * s
            return _ulps(rng.choice([lo, hi]), rng.choice([-4, -3, 3, 4]))
        p0 = (val(xmin, xmax), val(ymin, ymax))
        p1 = p0 if rng.random() < 0.1 else (val(xmin, xmax), val(ymin, ymax))
        return p0, p1, w, f"edge values +- ulps, scale 1e{e}"
    if kind == 2:
        # exactly through a corner (dyadic numbers), then maybe nudged by one ulp
        xmin, ymin = rng.randint(-16, 16) / 8, rng.randint(-16, 16) / 8
        w = Win(xmin, ymin, xmin + rng.randint(1, 24) / 8, ymin + rng.randint(1, 24) / 8)
        cx, cy = rng.choice([w.xmin, w.xmax]), rng.choice([w.ymin, w.ymax])
        a, b = 0, 0
        while a == 0 or b == 0:
            a, b = rng.randint(-12, 12) / 4, rng.randint(-12, 12) / 4
        l0, l1 = rng.choice([0.25, 0.5, 1.0, 2.0, 3.0]), rng.choice([0.25, 0.5, 1.0, 2.0, 3.0])
        P = [cx + l0 * a, cy + l0 * b]
        Qp = [cx - l1 * a, cy - l1 * b]
        nudge = rng.randrange(3)
        if nudge:
            pt = rng.choice([P, Qp])
            i = rng.randrange(2)
            pt[i] = _ulps(pt[i], rng.choice([-1, 1]))
        return tuple(P), tuple(Qp), w, "through a corner" + (" nudged by 1 ulp" if nudge else " exactly")
    if kind == 3:
        # through a corner of a random float window, coordinates nudged by 0-2 ulps
        s = 10.0 ** rng.choice([0, 0, 3, -3, 7])
        xmin, ymin = rng.uniform(-5, 5) * s, rng.uniform(-5, 5) * s
        w = Win(xmin, ymin, xmin + rng.uniform(0.1, 4) * s, ymin + rng.uniform(0.1, 4) * s)
        cx, cy = rng.choice([w.xmin, w.xmax]), rng.choice([w.ymin, w.ymax])
        ang = rng.uniform(0, 2 * math.pi)
        a, b = math.cos(ang) * s, math.sin(ang) * s
        l0, l1 = rng.uniform(0.1, 3), rng.uniform(0.1, 3)
        P = [_ulps(cx + l0 * a, rng.randint(-2, 2)), _ulps(cy + l0 * b, rng.randint(-2, 2))]
        Qp = [_ulps(cx - l1 * a, rng.randint(-2, 2)), _ulps(cy - l1 * b, rng.randint(-2, 2))]
        return tuple(P), tuple(Qp), w, "near a corner (float direction, +- 2 ulps)"
    if kind == 4:
        # nearly along an edge: both ends within a few ulps of an edge line (ill-conditioned)
        s = 10.0 ** rng.choice([0, 3, 6, 9])
        e0 = rng.uniform(1, 2) * s
        w = Win(e0, 0.0, e0 + rng.uniform(0, 1) * s, 1.0)
        edge = rng.choice([w.xmin, w.xmax])
        p0 = (_ulps(edge, rng.randint(-20, 20)), rng.uniform(-2, 3))
        p1 = (_ulps(edge, rng.randint(-20, 20)), rng.uniform(-2, 3))
        if rng.random() < 0.5:      # the same along a horizontal edge
            w = Win(0.0, w.xmin, 1.0, w.xmax)
            p0, p1 = (p0[1], p0[0]), (p1[1], p1[0])
        return p0, p1, w, "nearly along an edge (ill-conditioned intersection)"
    # zero-length or tiny segments at a corner or an edge, +- ulps
    s = 10.0 ** rng.choice([0, 0, -5, 5])
    xmin, ymin = rng.uniform(-5, 5) * s, rng.uniform(-5, 5) * s
    w = Win(xmin, ymin, xmin + rng.uniform(0.1, 4) * s, ymin + rng.uniform(0.1, 4) * s)
    x = rng.choice([w.xmin, w.xmax, rng.uniform(w.xmin, w.xmax)])
    y = rng.choice([w.ymin, w.ymax, rng.uniform(w.ymin, w.ymax)])
    p0 = (_ulps(x, rng.randint(-1, 1)), _ulps(y, rng.randint(-1, 1)))
    p1 = p0 if rng.random() < 0.5 else (_ulps(p0[0], rng.randint(-3, 3)), _ulps(p0[1], rng.randint(-3, 3)))
    return p0, p1, w, "zero-length or a few ulps long, at an edge or corner"


def huge_segment(rng: random.Random):
    M = 1.7976931348623157e308

    def v() -> float:
        m = rng.random()
        if m < 0.15:
            return rng.choice([M, -M, 1.7e308, -1.7e308, 1e308, -1e308])
        return rng.uniform(-0.5, 0.5) * M
    a, b, c, d = sorted([v(), v()]) + sorted([v(), v()])
    w = Win(a, c, b, d)
    return (v(), v()), (v(), v()), w, "coordinates up to the largest double"


FAMILIES: dict[str, Callable[[random.Random], Any]] = {
    "random": random_segment, "grid": grid_segment, "boundary": boundary_segment, "huge": huge_segment,
}
FAMILY_FLAG = {"random": "random", "grid": "grid", "boundary": "boundary-heavy", "huge": "huge"}


def draws(family: str, seed: int, count: int) -> Iterator[tuple[int, tuple, tuple, Win, str]]:
    rng = random.Random(seed)
    gen = FAMILIES[family]
    for i in range(1, count + 1):
        p0, p1, w, tag = gen(rng)
        yield i, (float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1])), w, tag


# ---------------------------------------------------------------------------------------
# Case assembly
# ---------------------------------------------------------------------------------------

def _r(x) -> str:
    return repr(oracle.round_fraction(x))


def _exact_summary(ex: oracle.ExactClip) -> str:
    if not ex.accepted:
        return "rejected (the segment misses the closed window)"
    s = (f"accepted, t in [{_r(ex.t0)}, {_r(ex.t1)}] (rounded), endpoints "
         f"({_r(ex.p0[0])}, {_r(ex.p0[1])}) and ({_r(ex.p1[0])}, {_r(ex.p1[1])}) (rounded)")
    return s + f"; kind {ex.kind}" + (f" at a {ex.where}" if ex.where else "")


def geometry_flags(ex: oracle.ExactClip, w: Win, p0, p1) -> list[str]:
    f: list[str] = []
    if ex.kind == "zero-length":
        f.append("zero-length")
    elif not ex.accepted:
        f.append("outside")
    elif ex.kind == "single-point":
        f.append("corner-touch" if ex.where == "corner" else "edge-touch")
    elif ex.kind == "along-edge":
        f.append("along-edge")
    elif ex.t0 == 0 and ex.t1 == 1:
        f.append("inside")
    else:
        f.append("crossing")
    if w.xmin == w.xmax:
        f.append("zero-width-window")
    if w.ymin == w.ymax:
        f.append("zero-height-window")
    vals = (p0[0], p0[1], p1[0], p1[1], w.xmin, w.ymin, w.xmax, w.ymax)
    if any(v != 0 and abs(v) < 2.2250738585072014e-308 for v in vals):
        f.append("subnormal")
    if any(v == 0 and math.copysign(1.0, v) < 0 for v in vals):
        f.append("negative-zero")
    return f


def _args(p0, p1, w: Win) -> dict[str, Any]:
    return {"p0": [p0[0], p0[1]], "p1": [p1[0], p1[1]], "window": window(w.xmin, w.ymin, w.xmax, w.ymax)}


def clipping_oracle_cases(prefix: str, op: str) -> list[dict[str, Any]]:
    """Oracle cases for clip.cohen_sutherland (prefix cs) or clip.liang_barsky (prefix lb):
    the same segments for both, from the four families."""
    out = []
    for family in ("random", "grid", "boundary", "huge"):
        seed = SEEDS[family]
        for i, p0, p1, w, tag in draws(family, seed, COUNTS[family]):
            args = _args(p0, p1, w)
            where = f"random.Random({seed}), {family} family, draw {i} ({tag})"
            case: dict[str, Any] = {"id": f"{prefix}/{family}-{i:04d}"}
            kind, val = oracle.spec_call(op, args)
            if kind == "error":
                case.update(description=f"Oracle case, {family} family: a clip-domain difference overflows.",
                            flags=[FAMILY_FLAG[family], "overflow"], provenance="oracle", oracle=ORACLE_NAME,
                            derivation=f"Drawn by {where}. clip_domain: one of x1 - x0, y1 - y0 and the "
                                       f"endpoints' distances to the edges (x0 - xmin, ..., ymax - y1) "
                                       f"rounds to infinity.",
                            args=args, expect_error=val)
                out.append(case)
                continue
            chk = oracle.check_segment(p0, p1, w)
            pc = chk.cs if prefix == "cs" else chk.lb
            flags = [FAMILY_FLAG[family]] + geometry_flags(chk.exact, w, p0, p1)
            extra = ""
            if pc.knife_edge:
                flags.append("knife-edge")
                extra = (f" Knife-edge: the pipeline {'accepts' if val['accepted'] else 'rejects'} while "
                         f"the exact segment is {'accepted' if chk.exact.accepted else 'rejected'}; "
                         f"acceptable holds the exact outcome.")
            if prefix == "cs" and pc.accepted and chk.exact.accepted and pc.err_ulps > 2 ** 16:
                flags.append("ill-conditioned")
                extra += (f" Ill-conditioned: the endpoints are up to {float(pc.err_ulps):.3g} ulp(S) from the exact "
                          f"ones but within {float(pc.line_err_ulps):.3g} ulp(S) of the exact line "
                          f"(S = {chk.scale!r}, the largest input magnitude).")
            if prefix == "lb" and val["accepted"] and (
                    (val["t0_boundary"] is None and val["p0"] != list(p0)) or
                    (val["t1_boundary"] is None and val["p1"] != list(p1))):
                flags.append("lb-unclipped-clamped")
                extra += (" An unclipped endpoint lay outside the window (t rounded to exactly 0 or 1) and is "
                          "clamped onto the border.")
            case.update(description=f"Oracle case, {family} family ({tag}); exact geometry: "
                                    f"{flags[1] if len(flags) > 1 else flags[0]}.",
                        flags=flags, provenance="oracle", oracle=ORACLE_NAME,
                        derivation=f"Drawn by {where}; {ORACLE_DESC}. Exact geometry (Fraction): "
                                   f"{_exact_summary(chk.exact)}.{extra}",
                        args=args, expect=val)
            if pc.knife_edge:
                case["acceptable"] = [pc.acceptable]
            out.append(case)
    return out


def lb_pq_oracle_cases() -> list[dict[str, Any]]:
    out = []
    seed = 72001
    rng = random.Random(seed)
    plan = ["random"] * 100 + ["grid"] * 100 + ["boundary"] * 100 + ["huge"] * 20
    for i, family in enumerate(plan, 1):
        p0, p1, w, tag = FAMILIES[family](rng)
        p0, p1 = (float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1]))
        args = _args(p0, p1, w)
        kind, val = oracle.spec_call("clip.lb_pq", args)
        flags = [FAMILY_FLAG[family]]
        case: dict[str, Any] = {"id": f"lb-pq/oracle-{i:04d}"}
        common = dict(provenance="oracle", oracle=ORACLE_NAME,
                      derivation=f"Drawn by random.Random({seed}), draw {i}, {family} family ({tag}); {ORACLE_DESC}.")
        if kind == "error":
            case.update(description=f"Oracle case, {family} family: a difference overflows.",
                        flags=flags + ["overflow"], **common, args=args, expect_error=val)
        else:
            if any(v == 0 and math.copysign(1.0, v) < 0 for pair in val for v in pair):
                flags.append("negative-zero")
            case.update(description=f"Oracle case, {family} family ({tag}): the four (p, q) pairs.",
                        flags=flags, **common, args=args, expect=val)
        out.append(case)
    return out


def lb_rule_oracle_cases() -> list[dict[str, Any]]:
    out = []
    seed = 73001
    rng = random.Random(seed)

    def mag() -> float:
        return rng.uniform(0.5, 10) * 10.0 ** rng.randint(-20, 20)
    for i in range(1, 301):
        k = rng.randrange(6)
        sgn = lambda: rng.choice([-1.0, 1.0])  # noqa: E731
        if k <= 1:
            p, q, tag = sgn() * mag(), sgn() * mag(), "random magnitudes"
        elif k == 2:        # t near 1: q = p nudged by a few ulps
            p = sgn() * mag()
            q, tag = _ulps(p, rng.randint(-3, 3)), "t within a few ulps of 1"
        elif k == 3:        # t near 0
            p = sgn() * mag()
            q = rng.choice([0.0, -0.0, 5e-324, -5e-324, sgn() * mag() * 1e-30])
            tag = "t near 0"
        elif k == 4:        # p zero or tiny
            p = rng.choice([0.0, -0.0, 5e-324, -5e-324, 1e-310, -1e-310, sgn() * 2.2250738585072014e-308])
            q, tag = rng.choice([0.0, -0.0, sgn() * mag(), sgn() * 5e-324, sgn() * 1e-310]), "p zero or subnormal"
        else:               # huge
            p = sgn() * rng.uniform(1e300, 1.7976931348623157e308) * rng.choice([1.0, 1e-10, 1e-300, 1e-308])
            q, tag = sgn() * rng.uniform(1e300, 1.7976931348623157e308) * rng.choice([1.0, 1e-5, 1e-300]), "huge or tiny ratio"
        args = {"p": p, "q": q}
        kind, val = oracle.spec_call("clip.lb_rule", args)
        flags = ["random"]
        if p == 0:
            flags.append("parallel")
        elif p < 0:
            flags.append("entering")
        else:
            flags.append("leaving")
        if any(v != 0 and abs(v) < 2.2250738585072014e-308 for v in (p, q)):
            flags.append("subnormal")
        if any(v == 0 and math.copysign(1.0, v) < 0 for v in (p, q)):
            flags.append("negative-zero")
        case: dict[str, Any] = {"id": f"lb-rule/oracle-{i:04d}"}
        common = dict(provenance="oracle", oracle=ORACLE_NAME,
                      derivation=f"Drawn by random.Random({seed}), draw {i} ({tag}); {ORACLE_DESC}.")
        if kind == "error":
            case.update(description=f"Oracle case ({tag}): q/p overflows.", flags=flags + ["overflow"],
                        **common, args=args, expect_error=val)
        else:
            case.update(description=f"Oracle case ({tag}).", flags=flags, **common, args=args, expect=val)
        out.append(case)
    return out


def outcode_oracle_cases() -> list[dict[str, Any]]:
    out = []
    seed = 74001
    rng = random.Random(seed)
    for i in range(1, 201):
        family = rng.choice(["random", "grid", "boundary"])
        p0, p1, w, tag = FAMILIES[family](rng)
        pt = [float(p0[0]), float(p0[1])]
        args = {"point": pt, "window": window(w.xmin, w.ymin, w.xmax, w.ymax)}
        kind, val = oracle.spec_call("clip.outcode", args)
        out.append({"id": f"outcode/oracle-{i:04d}",
                    "description": f"Oracle case, {family} family ({tag}).",
                    "flags": [FAMILY_FLAG[family]], "provenance": "oracle", "oracle": ORACLE_NAME,
                    "derivation": f"Drawn by random.Random({seed}), draw {i}; the outcode by exact comparisons "
                                  f"(exact outcode {oracle.exact_outcode(pt, w)}).",
                    "args": args, "expect": val})
    return out


def cs_classify_oracle_cases() -> list[dict[str, Any]]:
    out = []
    seed = 74002
    rng = random.Random(seed)
    for i in range(1, 201):
        family = rng.choice(["random", "grid", "boundary"])
        p0, p1, w, tag = FAMILIES[family](rng)
        args = _args((float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1])), w)
        kind, val = oracle.spec_call("clip.cs_classify", args)
        out.append({"id": f"cs-classify/oracle-{i:04d}",
                    "description": f"Oracle case, {family} family ({tag}).",
                    "flags": [FAMILY_FLAG[family]], "provenance": "oracle", "oracle": ORACLE_NAME,
                    "derivation": f"Drawn by random.Random({seed}), draw {i}; outcodes by exact comparisons.",
                    "args": args, "expect": val})
    return out


def w2v_oracle_cases() -> list[dict[str, Any]]:
    out = []
    seed = 75001
    rng = random.Random(seed)

    def rect(s: float, zero_ok: bool) -> Win:
        x, y = rng.uniform(-5, 5) * s, rng.uniform(-5, 5) * s
        wd = 0.0 if (zero_ok and rng.random() < 0.05) else rng.uniform(0.01, 4) * s
        ht = 0.0 if (zero_ok and rng.random() < 0.05) else rng.uniform(0.01, 4) * s
        return Win(x, y, x + wd, y + ht)
    for i in range(1, 201):
        e1, e2 = rng.choice(_EXPONENTS), rng.choice(_EXPONENTS)
        if rng.random() < 0.05:
            e1, e2 = -320, 300
        if rng.random() < 0.05:
            e1, e2 = 0, 308
        w, v = rect(10.0 ** e1, True), rect(min(10.0 ** e2, 1e307), True)
        s1 = 10.0 ** e1
        pt = [w.xmin + rng.uniform(-0.5, 1.5) * (w.xmax - w.xmin) + rng.uniform(-1, 1) * s1 * rng.choice([0, 0, 1, 1e3]),
              w.ymin + rng.uniform(-0.5, 1.5) * (w.ymax - w.ymin)]
        args = {"point": pt, "window": window(w.xmin, w.ymin, w.xmax, w.ymax),
                "viewport": window(v.xmin, v.ymin, v.xmax, v.ymax)}
        kind, val = oracle.spec_call("clip.window_to_viewport", args)
        flags = ["random"]
        if v.xmin == v.xmax or v.ymin == v.ymax:
            flags.append("zero-size-viewport")
        case: dict[str, Any] = {"id": f"w2v/oracle-{i:04d}"}
        common = dict(provenance="oracle", oracle=ORACLE_NAME,
                      derivation=f"Drawn by random.Random({seed}), draw {i} (window scale 1e{e1}, viewport "
                                 f"scale 1e{e2}); {ORACLE_DESC}.")
        if kind == "error":
            flags.append({"degenerate": "degenerate", "out_of_range": "overflow"}[val])
            case.update(description=f"Oracle case: {val}.", flags=flags, **common, args=args, expect_error=val)
        else:
            case.update(description="Oracle case: a random point mapped between random rectangles.",
                        flags=flags, **common, args=args, expect=val)
        out.append(case)
    return out


FILES = [
    ("outcode.json", "clip.outcode", "spec/clip.md#outcode"),
    ("cs_classify.json", "clip.cs_classify", "spec/clip.md#cs-classify"),
    ("cohen_sutherland.json", "clip.cohen_sutherland", "spec/clip.md#cohen-sutherland"),
    ("lb_pq.json", "clip.lb_pq", "spec/clip.md#lb-pq"),
    ("lb_rule.json", "clip.lb_rule", "spec/clip.md#lb-rule"),
    ("liang_barsky.json", "clip.liang_barsky", "spec/clip.md#liang-barsky"),
    ("window_to_viewport.json", "clip.window_to_viewport", "spec/clip.md#window-to-viewport"),
]

ORACLE_CASES: dict[str, Callable[[], list[dict[str, Any]]]] = {
    "clip.outcode": outcode_oracle_cases,
    "clip.cs_classify": cs_classify_oracle_cases,
    "clip.cohen_sutherland": lambda: clipping_oracle_cases("cs", "clip.cohen_sutherland"),
    "clip.lb_pq": lb_pq_oracle_cases,
    "clip.lb_rule": lb_rule_oracle_cases,
    "clip.liang_barsky": lambda: clipping_oracle_cases("lb", "clip.liang_barsky"),
    "clip.window_to_viewport": w2v_oracle_cases,
}


# cases whose rule lives in another section than their op's (spec/cases.md#case): id prefix -> anchor
CASE_ANCHORS = {
    "outcode/lecture-": "outcode-numbering", "outcode/numbering-": "outcode-numbering",
    "outcode/unknown-numbering": "outcode-numbering",
    "cs/worked-corner-third": "knife-edges", "cs/worked-huge-left-miss": "knife-edges",
    "cs/worked-": "lb-endpoint",
    "lb/worked-corner-third": "knife-edges", "lb/worked-huge-left-miss": "knife-edges",
    "lb/worked-": "lb-endpoint",
}


def _anchored(c: dict[str, Any]) -> dict[str, Any]:
    for prefix, anchor in CASE_ANCHORS.items():      # the first (most specific) match wins
        if c["id"].startswith(prefix):
            return {**c, "spec": f"spec/clip.md#{anchor}"}
    return c


def case_files() -> list[CaseFile]:
    """Every clip file, hand cases first."""
    files = []
    for name, op, spec in FILES:
        cases = [_anchored(c) for c in hand_clip.HAND[op]] + ORACLE_CASES[op]()
        files.append(CaseFile(f"clip/{name}", op, spec, used_notes(NOTES, cases), cases))
    return files
