"""Hypothesis strategies for every op's arguments, importable by graders for their own properties.

`args_for(op)` builds a strategy of the op's `args` object: from the argument types in the
op catalogue, with the edge-biased values each area needs (window boundaries and one ulp
either side, corners, ±0, subnormals, ±huge, integer grids, int32 limits, period
boundaries, sphere poles and seams). With `nonfinite=True` the doubles also include the
strings "NaN", "Infinity" and "-Infinity" of spec/numerics.md.

    from hypothesis import given
    from cgspec.strategies import args_for

    @given(args_for("clip.liang_barsky"))
    def test_my_property(args): ...
"""

from __future__ import annotations

import functools
import math
from typing import Any, Callable

from hypothesis import strategies as st

from .catalogue import catalogue
from .compare import NONFINITE as NONFINITE_VALUES, has_nonfinite, nonfinite_string

INT32_MIN, INT32_MAX = -2147483648, 2147483647
SUBNORMALS = [5e-324, -5e-324, 2.2250738585072009e-308, -1e-310]
HUGE = [1e300, -1e300, 1.7e308, -1.7e308, 1.7976931348623157e308, -1.7976931348623157e308]
NONFINITE = list(NONFINITE_VALUES)


def memo(factory: Callable[..., st.SearchStrategy]) -> Callable[..., st.SearchStrategy]:
    """Build each strategy of a pure factory once per distinct arguments (keyed by repr, so
    -0.0 and 0.0 differ): hypothesis validates a strategy on its first draw, which costs far
    more than drawing from it, and the composites below ask for the same ones again and again."""
    cache: dict[str, st.SearchStrategy] = {}

    @functools.wraps(factory)
    def cached(*args: Any, **kwargs: Any) -> st.SearchStrategy:
        key = repr((args, sorted(kwargs.items())))
        strategy = cache.get(key)
        if strategy is None:
            if len(cache) >= 4096:
                cache.clear()
            strategy = cache[key] = factory(*args, **kwargs)
        return strategy
    return cached


@memo
def nudge(x: float) -> st.SearchStrategy[float]:
    """x, or one or two ulps either side of it (never past the largest finite double)."""
    up = math.nextafter(x, math.inf)
    down = math.nextafter(x, -math.inf)
    near = [x, up, down, math.nextafter(up, math.inf), math.nextafter(down, -math.inf)]
    return st.sampled_from([v for v in near if math.isfinite(v)])


@memo
def special_doubles() -> st.SearchStrategy[float]:
    return st.sampled_from([0.0, -0.0, 1.0, -1.0, 0.5, -0.5] + SUBNORMALS + HUGE)


@memo
def doubles(nonfinite: bool = False, magnitude: float = 1e6) -> st.SearchStrategy[Any]:
    """Edge-biased doubles: specials, small integers, dyadics, moderate and any finite values."""
    parts = [
        special_doubles(),
        st.integers(-64, 64).map(float),
        st.integers(-4096, 4096).map(lambda i: i / 16.0),
        st.floats(-magnitude, magnitude, allow_nan=False, allow_infinity=False),
        st.floats(allow_nan=False, allow_infinity=False),
    ]
    if nonfinite:
        parts.append(st.sampled_from(NONFINITE))
    return st.one_of(*parts)


@memo
def int32s() -> st.SearchStrategy[int]:
    edges = [0, 1, -1, 24, 25, 26, -24, -25, -26, 49, 50, 51, -49, -50, -51, INT32_MIN, INT32_MAX,
             INT32_MIN + 1, INT32_MAX - 1]
    return st.one_of(st.sampled_from(edges), st.integers(-1000, 1000), st.integers(INT32_MIN, INT32_MAX))


# --- clipping ------------------------------------------------------------------------

@st.composite
def windows(draw, nonfinite: bool = False) -> dict[str, Any]:
    """Valid windows mostly (zero width and height included), inverted or non-finite now and then."""
    kind = draw(st.sampled_from(["unit", "grid", "any", "any", "zero-width", "zero-height", "inverted"]
                                + (["nonfinite"] if nonfinite else [])))
    if kind == "unit":
        return {"xmin": 0.0, "ymin": 0.0, "xmax": 10.0, "ymax": 10.0}
    if kind == "nonfinite":
        w = draw(windows())
        w[draw(st.sampled_from(["xmin", "ymin", "xmax", "ymax"]))] = draw(st.sampled_from(NONFINITE))
        return w
    coord = st.integers(-20, 20).map(float) if kind == "grid" else doubles(magnitude=1e4)
    xs = sorted([draw(coord), draw(coord)])
    ys = sorted([draw(coord), draw(coord)])
    if kind == "zero-width":
        xs[1] = xs[0]
    if kind == "zero-height":
        ys[1] = ys[0]
    if kind == "inverted":
        xs.reverse()
        if xs[0] == xs[1]:
            xs[0] = math.nextafter(xs[0], math.inf)
    return {"xmin": xs[0], "ymin": ys[0], "xmax": xs[1], "ymax": ys[1]}


def _finite_window(w: dict[str, Any]) -> bool:
    return all(isinstance(v, float) and math.isfinite(v) for v in w.values())


@memo
def _axis(lo: float, hi: float, span: float) -> st.SearchStrategy[float]:
    """A coordinate placed with respect to [lo, hi] (see near_window)."""
    return st.one_of(
        st.sampled_from([lo, hi]).flatmap(nudge),
        st.floats(lo, hi, allow_nan=False) if lo < hi else st.just(lo),
        st.floats(lo - 2 * span, hi + 2 * span, allow_nan=False, allow_infinity=False),
        st.integers(-3, 3).map(lambda k: lo + k * span / 2),
    )


@st.composite
def near_window(draw, w: dict[str, Any], nonfinite: bool = False) -> list[Any]:
    """A point placed with respect to w: on an edge or corner, one ulp either side, inside, outside."""
    if not _finite_window(w):
        return [draw(doubles(nonfinite)), draw(doubles(nonfinite))]
    xs = sorted([w["xmin"], w["xmax"]])   # sorted: inverted windows are generated too
    ys = sorted([w["ymin"], w["ymax"]])
    span = max(xs[1] - xs[0], ys[1] - ys[0], 1.0)
    if not math.isfinite(span):
        span = 1.0

    p = [draw(_axis(*xs, span)), draw(_axis(*ys, span))]
    if nonfinite and draw(st.integers(0, 9)) == 0:
        p[draw(st.integers(0, 1))] = draw(st.sampled_from(NONFINITE))
    return p


@st.composite
def segment_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    w = draw(windows(nonfinite))
    style = draw(st.sampled_from(["near", "near", "near", "any", "corner-line", "huge"]))
    if style == "any":
        p0 = [draw(doubles(nonfinite)), draw(doubles(nonfinite))]
        p1 = [draw(doubles(nonfinite)), draw(doubles(nonfinite))]
    elif style == "huge":
        p0 = [draw(st.sampled_from(HUGE)), draw(doubles())]
        p1 = [draw(st.sampled_from(HUGE)), draw(doubles())]
    elif style == "corner-line" and _finite_window(w):
        # a line through a corner (or one ulp off it), extended both ways
        cx = draw(st.sampled_from([w["xmin"], w["xmax"]]).flatmap(nudge))
        cy = draw(st.sampled_from([w["ymin"], w["ymax"]]).flatmap(nudge))
        dx = draw(st.integers(-4, 4).map(float))
        dy = draw(st.integers(-4, 4).map(float))
        a = draw(st.sampled_from([0.5, 1.0, 2.0, 3.0]))
        p0 = [cx - a * dx, cy - a * dy]
        p1 = [cx + a * dx, cy + a * dy]
    else:
        p0 = draw(near_window(w, nonfinite))
        p1 = draw(st.one_of(near_window(w, nonfinite), st.just(list(p0))))
    if draw(st.booleans()):
        p0, p1 = p1, p0
    return {"p0": p0, "p1": p1, "window": w}


@st.composite
def point_window_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    w = draw(windows(nonfinite))
    args = {"point": draw(near_window(w, nonfinite)), "window": w}
    numbering = draw(st.sampled_from([None, "spec", "lecture"]))    # optional: absent is "spec"
    if numbering is not None:
        args["numbering"] = numbering
    return args


@st.composite
def lb_rule_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    p = draw(st.one_of(st.sampled_from([0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 5e-324, -5e-324]), doubles(nonfinite)))
    if isinstance(p, float) and p != 0 and math.isfinite(p) and draw(st.booleans()):
        q = p * draw(st.sampled_from([0.0, -0.0, 0.5, 1.0, -0.5, 2.0, -1.0]))  # t = 0, 1/2, 1, ...
    else:
        q = draw(doubles(nonfinite))
    return {"p": p, "q": q}


@st.composite
def viewport_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    a = draw(point_window_args(nonfinite))
    a["viewport"] = draw(windows(nonfinite))
    return a


# --- PPM ------------------------------------------------------------------------------

WHITESPACE = [b" ", b"\t", b"\n", b"\r", b"\x0b", b"\x0c"]


@st.composite
def ppm_bytes(draw) -> bytes:
    """Netpbm files of every magic, well formed or broken in one of the ways spec/ppm.md lists:
    header layouts with comments and all six whitespace bytes, samples at and past maxval,
    truncations, flipped and inserted bytes, sizes at the limit."""
    magic = draw(st.sampled_from([b"P6", b"P3", b"P5", b"P2"] * 3 + [b"P1", b"P4", b"P7", b"p6", b"P"]))
    w = draw(st.one_of(st.integers(1, 4), st.integers(1, 4), st.sampled_from([0, 4096, 16777216, 16777217, 2**32])))
    h = draw(st.one_of(st.integers(1, 4), st.integers(1, 4), st.sampled_from([0, 4096, 2**31])))
    maxval = draw(st.sampled_from([255, 1, 2, 15, 255, 256, 65535, 65535, 0, 65536]))
    def sep() -> bytes:   # whitespace first (a comment may not touch the token before it), then more
        first = draw(st.sampled_from(WHITESPACE))
        rest = draw(st.lists(st.sampled_from(WHITESPACE + [b"#c\n", b"# x\r"]), max_size=2))
        return first + b"".join(rest)

    def number(v: int) -> bytes:
        kind = draw(st.integers(0, 19))   # hypothesis leans to small draws: 0 is the plain number
        return (str(v).encode() if kind < 17 else
                b"0" + str(v).encode() if kind == 17 else b"+" + str(v).encode() if kind == 18 else str(v).encode() + b"x")
    out = magic
    for v in (w, h, maxval):
        out += sep() + number(v)
    out += draw(st.sampled_from(WHITESPACE + [b"#c\n"]))
    channels = 1 if magic in (b"P5", b"P2") else 3
    n = min(w * h, 64) * channels
    top = max(min(maxval, 65535), 1)
    over = draw(st.integers(0, 9)) == 9            # now and then one sample above maxval
    samples = draw(st.lists(st.integers(0, top), min_size=n, max_size=n))
    if over and samples:
        samples[-1] = top + 1
    if magic in (b"P3", b"P2"):
        out += b" ".join(str(v).encode() for v in samples) + draw(st.sampled_from([b"\n", b"", b" "]))
    else:
        width = 2 if maxval > 255 else 1
        out += b"".join(min(v, 256 ** width - 1).to_bytes(width, "big") for v in samples)
    edit = draw(st.sampled_from(["none", "none", "none", "truncate", "flip", "insert", "append"]))
    if edit == "truncate" and out:
        out = out[:draw(st.integers(0, len(out) - 1))]
    elif edit == "flip" and out:
        i = draw(st.integers(0, len(out) - 1))
        out = out[:i] + bytes([out[i] ^ draw(st.integers(1, 255))]) + out[i + 1:]
    elif edit == "insert":
        i = draw(st.integers(0, len(out)))
        out = out[:i] + draw(st.binary(min_size=1, max_size=3)) + out[i:]
    elif edit == "append":
        out += draw(st.binary(max_size=8))
    return out


@st.composite
def ppm_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    import base64
    data = draw(st.one_of(ppm_bytes(), ppm_bytes(), st.binary(max_size=64)))
    text = base64.b64encode(data).decode()
    if nonfinite and draw(st.integers(0, 4)) == 0:   # the "non-finite" pass: broken base64
        text = draw(st.sampled_from([text + "=", text.replace("A", "-"), " " + text, text[:-1], "QR=="]))
    return {"data": text}


# --- images, textures, uv --------------------------------------------------------------

@st.composite
def images(draw, valid_only: bool = False) -> dict[str, Any]:
    """Small images, mostly valid (every channel count and a range of maxvals), now and then
    malformed: a sample above maxval, a wrong pixel count, a bad maxval or channel count."""
    w = draw(st.integers(1, 5) if valid_only or draw(st.integers(0, 9)) < 9 else st.just(0))
    h = draw(st.integers(1, 4) if valid_only or draw(st.integers(0, 9)) < 9 else st.just(0))
    channels = draw(st.sampled_from([1, 3]))
    maxval = draw(st.sampled_from([1, 15, 255, 255, 256, 65535]))
    pixels = draw(st.lists(st.one_of(st.integers(0, maxval), st.sampled_from([0, maxval])),
                           min_size=w * h * channels, max_size=w * h * channels))
    img = {"width": w, "height": h, "channels": channels, "maxval": maxval, "pixels": pixels}
    if not valid_only and draw(st.integers(0, 9)) == 9:
        flaw = draw(st.sampled_from(["sample", "count", "maxval", "channels"]))
        if flaw == "sample" and pixels:
            img["pixels"] = pixels[:-1] + [maxval + 1]
        elif flaw == "count":
            img["pixels"] = pixels + [0]
        elif flaw == "maxval":
            img["maxval"] = draw(st.sampled_from([0, 65536, -1]))
        else:
            img["channels"] = draw(st.sampled_from([2, 4, 0]))
    return img


@memo
def index_near(n: int) -> st.SearchStrategy[int]:
    """Indices of [0, n) mostly, and around it: on both ends, one past, the int64 extremes."""
    inside = st.integers(0, n - 1) if n > 0 else st.just(0)
    return st.one_of(inside, inside, inside, st.integers(-2, n + 1),
                     st.sampled_from([-(2**63), 2**63 - 1, INT32_MIN, INT32_MAX]))


@st.composite
def sample_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    img = draw(images())
    return {"image": img, "h": draw(index_near(img["width"])), "v": draw(index_near(img["height"])),
            "full_factor": draw(st.one_of(st.sampled_from([0.0, -0.0, 0.5, 1.0, 2.0, -1.0]), doubles(nonfinite)))}


@st.composite
def image_gradient_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    img = draw(images())
    return {"image": img, "u": draw(index_near(img["width"])), "v": draw(index_near(img["height"])),
            "scale": draw(st.one_of(st.sampled_from([1.0, -1.0, 0.0, 0.5, 1e300]), doubles(nonfinite))),
            "edge": draw(st.sampled_from(["clamp", "wrap", "mirror"]))}


@memo
def periodic_doubles(periods: list[float], nonfinite: bool = False) -> st.SearchStrategy[Any]:
    """Values on the period boundaries (k * p, k * p / 2, one or two ulps either side), the
    int32 limits, and ordinary doubles."""
    edges = st.builds(lambda k, p, half: k * p / (2.0 if half else 1.0),
                      st.integers(-6, 6), st.sampled_from(periods), st.booleans()).flatmap(nudge)
    limits = st.sampled_from([float(INT32_MIN), float(INT32_MAX), INT32_MIN - 1.0, INT32_MAX + 1.0,
                              INT32_MIN - 0.5, INT32_MAX + 0.5]).flatmap(nudge)
    return st.one_of(edges, edges, limits, doubles(nonfinite, magnitude=1e3))


@memo
def modes() -> st.SearchStrategy[str]:
    return st.sampled_from(["lecture", "periodic", "lecture", "periodic", "seamless"])


@memo
def dims() -> st.SearchStrategy[int]:
    return st.one_of(st.integers(1, 100), st.sampled_from([0, -1, 1, 2, 50, INT32_MAX, INT32_MAX + 1]))


@st.composite
def stripes_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    return {"x": draw(periodic_doubles([50.0], nonfinite)), "mode": draw(modes())}


@st.composite
def checks_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    return {"x": draw(periodic_doubles([50.0], nonfinite)), "y": draw(periodic_doubles([50.0], nonfinite)),
            "mode": draw(modes())}


@st.composite
def tile_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    w, h = draw(dims()), draw(dims())
    per = [float(max(w, 1)), float(max(h, 1))]
    return {"x": draw(periodic_doubles(per, nonfinite)), "y": draw(periodic_doubles(per, nonfinite)),
            "width": w, "height": h, "mode": draw(modes())}


@st.composite
def stretch_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    region = draw(windows(nonfinite))
    p = draw(near_window(region, nonfinite))
    return {"x": p[0], "y": p[1], "region": region, "width": draw(dims()), "height": draw(dims())}


@memo
def vectors3(nonfinite: bool = False, magnitude: float = 1e3) -> st.SearchStrategy[list[Any]]:
    axis = st.sampled_from([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0],
                            [0.0, -0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
    small = st.lists(st.integers(-8, 8).map(float), min_size=3, max_size=3)
    return st.one_of(axis, small, st.lists(doubles(nonfinite, magnitude), min_size=3, max_size=3))


@st.composite
def plane_basis_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    n = draw(vectors3(nonfinite))
    p0 = draw(vectors3(nonfinite))
    style = draw(st.sampled_from(["any", "same", "along-n", "near-parallel"]))
    if style == "same":
        p1 = list(p0)
    elif style == "along-n" and all(isinstance(v, float) for v in n + p0):
        k = draw(st.sampled_from([1.0, -2.0, 0.5]))
        p1 = [p0[i] + k * n[i] for i in range(3)]
    elif style == "near-parallel" and all(isinstance(v, float) for v in n + p0):
        eps = draw(st.sampled_from([1e-5, 1e-6, 1e-7, 1e-9]))
        p1 = [p0[0] + n[0] + eps, p0[1] + n[1], p0[2] + n[2]]
    else:
        p1 = draw(vectors3(nonfinite))
    return {"n": n, "p0": p0, "p1": p1}


ORTHONORMAL_PAIRS = [([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
                     ([0.6, 0.8, 0.0], [-0.8, 0.6, 0.0]), ([0.0, 0.6, -0.8], [0.0, 0.8, 0.6]),
                     ([1.0, 0.0, 0.0], [0.0, -0.0, -1.0])]


@st.composite
def plane_coords_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    u, v = draw(st.sampled_from(ORTHONORMAL_PAIRS))
    if draw(st.integers(0, 5)) == 0:
        u, v = draw(vectors3(nonfinite)), draw(vectors3(nonfinite))    # not orthonormal: degenerate
    p0 = draw(vectors3(nonfinite))
    a, b = draw(doubles(nonfinite, 1e3)), draw(doubles(nonfinite, 1e3))
    if all(isinstance(x, float) for x in [a, b, *p0, *u, *v]) and draw(st.booleans()):
        p = [p0[i] + a * u[i] + b * v[i] for i in range(3)]              # on the plane
    else:
        p = draw(vectors3(nonfinite))
    return {"p": p, "p0": p0, "u": u, "v": v}


@st.composite
def triangle_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    a, b, c = (draw(vectors3(nonfinite)) for _ in range(3))
    if draw(st.integers(0, 6)) == 0 and all(isinstance(x, float) for x in a + b):
        c = [a[i] + 2.0 * (b[i] - a[i]) for i in range(3)]               # collinear: zero area
    weights = st.sampled_from([(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (0.5, 0.5, 0.0),
                               (0.0, 0.5, 0.5), (0.25, 0.25, 0.5), (1.5, -0.5, 0.0), (-0.25, 0.5, 0.75)])
    if all(isinstance(x, float) for x in a + b + c) and draw(st.integers(0, 3)):
        wa, wb, wc = draw(weights)
        p = [wa * a[i] + wb * b[i] + wc * c[i] for i in range(3)]
    else:
        p = draw(vectors3(nonfinite))
    uvs = st.lists(st.sampled_from([0.0, 1.0, 0.5, -0.0]), min_size=2, max_size=2)
    return {"a": a, "b": b, "c": c, "p": p, "ta": draw(uvs), "tb": draw(uvs), "tc": draw(uvs)}


SPHERE_DIRECTIONS = [(0.0, 1.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, -1.0), (-0.0, 0.0, -1.0),
                     (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (1.0, 0.0, -0.0), (0.6, 0.0, -0.8), (0.0, 0.6, 0.8),
                     (0.48, 0.6, 0.64), (-0.48, -0.6, -0.64)]


@st.composite
def sphere_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    center = draw(st.one_of(st.just([0.0, 0.0, 0.0]), st.lists(st.integers(-10, 10).map(float), min_size=3,
                                                                max_size=3)))
    radius = draw(st.sampled_from([1.0, 2.0, 280.0, 0.5, 0.0, -1.0]))
    d = draw(st.one_of(st.sampled_from(SPHERE_DIRECTIONS),
                       st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3)
                       .filter(lambda t: 0.5 < t[0] ** 2 + t[1] ** 2 + t[2] ** 2)
                       .map(lambda t: tuple(c / math.sqrt(t[0] ** 2 + t[1] ** 2 + t[2] ** 2) for c in t))))
    point = [center[i] + radius * d[i] for i in range(3)]
    if draw(st.integers(0, 7)) == 0:
        point[draw(st.integers(0, 2))] += draw(st.sampled_from([1e-3, 1e-12, -1e-7]))   # off the sphere
    return {"center": center, "radius": radius, "point": point,
            "width": draw(st.one_of(st.integers(1, 640), st.sampled_from([0, 1, 2]))),
            "height": draw(st.one_of(st.integers(1, 480), st.sampled_from([0, 1, 2]))),
            "variant": draw(st.sampled_from(["lecture", "atan2", "lecture", "atan2", "mercator"]))}


# --- bump ---------------------------------------------------------------------------------

PATTERNS = ["dimples", "spheres", "horizontal_wave", "vertical_wave", "ripple", "ripples", "mesh", "waffle",
            "squares", "dots_and_dimples"]


@st.composite
def pattern_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    coord = periodic_doubles([30.0, 32.0, 16.0, 64.0], nonfinite)
    return {"name": draw(st.sampled_from(PATTERNS + ["bumps"])), "uu": draw(coord), "vv": draw(coord)}


@st.composite
def frame_args(draw, nonfinite: bool = False) -> dict[str, Any]:
    surface = draw(st.sampled_from(["plane", "sphere", "parabola", "cone", "wave", "torus"]))
    params: dict[str, Any] = {}
    r = 280.0
    if draw(st.integers(0, 3)) == 0:
        r = draw(st.sampled_from([1.0, 2.0 ** -60, 2.0 ** 60, 100.0, 2.0 ** -61, 0.0]))
        params = {"radius": r, "height": draw(st.sampled_from([140.0, -140.0, 0.0, 1.0])),
                  "amplitude": draw(st.sampled_from([20.0, -20.0, 0.0])),
                  "wavelength": draw(st.sampled_from([128.0, 1.0, 2.0 ** -60]))}
    if r <= 0 or not math.isfinite(r):
        r = 1.0
    rim = st.floats(0, 2 * math.pi, allow_nan=False).map(lambda a: (r * math.cos(a), r * math.sin(a)))
    special = st.sampled_from([(0.0, r), (0.0, -r), (r, 0.0), (-r, 0.0), (0.0, 0.0), (-0.0, 0.0), (5e-324, r)])
    xy = draw(st.one_of(special, rim, st.tuples(st.floats(-1.2 * r, 1.2 * r, allow_nan=False),
                                                 st.floats(-1.2 * r, 1.2 * r, allow_nan=False)),
                        st.tuples(doubles(nonfinite), doubles(nonfinite))))
    return {"surface": surface, "x": xy[0], "y": xy[1], "params": params}


# --- generic, from the catalogue -----------------------------------------------------

def from_type(node: dict[str, Any], nonfinite: bool = False) -> st.SearchStrategy[Any]:
    """A strategy for any catalogue argument type (used where no op-specific one exists)."""
    t = node.get("type")
    if "enum" in node:
        return st.sampled_from(list(node["enum"]))
    if t == "number":
        return doubles(nonfinite)
    if t == "int":
        return int32s()
    if t == "bool":
        return st.booleans()
    if t == "point":
        return st.lists(doubles(nonfinite), min_size=2, max_size=2)
    if t == "vec3":
        return st.lists(doubles(nonfinite, magnitude=1e3), min_size=3, max_size=3)
    if t == "window":
        return windows(nonfinite)
    if t == "image":
        return images()
    if t == "object":
        return st.fixed_dictionaries({k: from_type(v, nonfinite) for k, v in node.get("fields", {}).items()})
    if t == "array":
        return st.lists(from_type(node.get("items", {}), nonfinite), max_size=8)
    return st.none()


OP_STRATEGIES: dict[str, Callable[[bool], st.SearchStrategy[dict[str, Any]]]] = {
    "clip.outcode": point_window_args,
    "clip.cs_classify": segment_args,
    "clip.cohen_sutherland": segment_args,
    "clip.lb_pq": segment_args,
    "clip.lb_rule": lb_rule_args,
    "clip.liang_barsky": segment_args,
    "clip.window_to_viewport": viewport_args,
    "ppm.decode": ppm_args,
    "texture.stripes": stripes_args,
    "texture.checks": checks_args,
    "texture.tile": tile_args,
    "texture.stretch": stretch_args,
    "texture.sample": sample_args,
    "uv.plane_basis": plane_basis_args,
    "uv.plane_coords": plane_coords_args,
    "uv.triangle": triangle_args,
    "uv.sphere": sphere_args,
    "bump.pattern": pattern_args,
    "bump.frame": frame_args,
    "bump.image_gradient": image_gradient_args,
}


def register(op: str, strategy: Callable[[bool], st.SearchStrategy[dict[str, Any]]]) -> None:
    """Let an area module (or a grader) supply the edge-biased strategy of an op."""
    OP_STRATEGIES[op] = strategy


def _encode(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return nonfinite_string(v)
    if isinstance(v, list):
        return [_encode(x) for x in v]
    if isinstance(v, dict):
        return {k: _encode(x) for k, x in v.items()}
    return v


def args_for(op: str, nonfinite: bool = False) -> st.SearchStrategy[dict[str, Any]]:
    """The op's args; arithmetic inside a strategy that overflows becomes the JSON strings, which the
    finite profile then filters out."""
    if op in OP_STRATEGIES:
        s = OP_STRATEGIES[op](nonfinite)
    else:
        spec = catalogue().ops[op]
        s = st.fixed_dictionaries(
            {k: from_type(v, nonfinite) for k, v in spec.args.items() if not v.get("optional")},
            optional={k: from_type(v, nonfinite) for k, v in spec.args.items() if v.get("optional")})
    s = s.map(_encode)
    return s if nonfinite else s.filter(lambda a: not has_nonfinite(a))
