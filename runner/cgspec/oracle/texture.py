"""Independent oracle for spec/texture.md (the nine texture and uv ops).

Shares no code with any reference implementation (nor with the other oracles). Three
layers:

* **Spec-pipeline emulation** (`evaluate`): the chapter's pseudo-code with every pinned
  IEEE binary64 operation (+, -, *, /, sqrt) done exactly in `fractions.Fraction` and
  rounded once to the nearest double (`F` below: ties to even, overflow to infinity,
  signed-zero rules written out). Integer semantics (C's truncating cast and remainder,
  the floor modulus) are written from their definitions on exact rationals, never with
  Python's `%` on a negative operand. The libm calls of `uv.sphere` are computed with
  mpmath at 200 bits and rounded once: the correctly rounded value.
* **Libm robustness** (`sphere_robust`): the sphere pipeline re-run with every libm
  result moved by -8 ... +8 ulps; a case is robust when all give the same pixel.
* **Exact geometry** (`exact_*`): barycentric and plane coordinates solved exactly in
  Fraction (no rounding at all), exact inside tests, and the sphere's real-valued cell
  coordinates with the true pi (mpmath), to check the pipeline's answers and to name
  knife-edges.

Doubles are carried as Python floats (a float *is* a binary64 value); Python float
arithmetic is never used to produce an expected value, only to compare and to inspect
(`math.copysign`, `math.isnan`, `math.isinf`, `math.nextafter`).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Callable

import mpmath

from . import SpecError
from . import args as A
from .binary64 import (c_remainder, fadd, fdiv, fmul, fsqrt, fsub, next_down, next_up, round_fraction as to_double,
                       signed_inf as _inf, signed_zero as _zero)

ORACLE_FRACTIONS = "cgspec.oracle.texture (fractions)"
ORACLE_NUMPY = "cgspec.oracle.texture (numpy)"
ORACLE_MPMATH = "cgspec.oracle.texture (mpmath)"

INT32_MIN, INT32_MAX = -(2**31), 2**31 - 1
INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1
PERIOD, HALF = 50, 25
LIBM_ULPS = 8
INF = float("inf")
NAN = float("nan")

# The spec's decimal constants, read by Python's correctly rounded parser.
SIN2_MIN = float("1e-12")
ORTHO_TOL = float("1e-9")
SPHERE_TOL = float("1e-9")
MIN_NORMAL = float.fromhex("0x1p-1022")
PI = float.fromhex("0x1.921fb54442d18p+1")
PI_2 = float.fromhex("0x1.921fb54442d18p+0")
TWO_PI = float.fromhex("0x1.921fb54442d18p+2")


def _inv(msg: str) -> SpecError:
    return SpecError("invalid_argument", msg)


def _oor(msg: str) -> SpecError:
    return SpecError("out_of_range", msg)


def _deg(msg: str) -> SpecError:
    return SpecError("degenerate", msg)


# ---------------------------------------------------------------------------------------
# IEEE binary64 by exact rationals, one rounding per operation
# ---------------------------------------------------------------------------------------

# 3-vectors in the pinned order of spec/texture.md#vec3
def vsub(a, b):
    return (fsub(a[0], b[0]), fsub(a[1], b[1]), fsub(a[2], b[2]))


def vdot(a, b):
    return fadd(fadd(fmul(a[0], b[0]), fmul(a[1], b[1])), fmul(a[2], b[2]))


def vcross(a, b):
    return (fsub(fmul(a[1], b[2]), fmul(a[2], b[1])),
            fsub(fmul(a[2], b[0]), fmul(a[0], b[2])),
            fsub(fmul(a[0], b[1]), fmul(a[1], b[0])))


def vdiv(a, s):
    return (fdiv(a[0], s), fdiv(a[1], s), fdiv(a[2], s))


def all_finite(*xs: float) -> bool:
    return not any(math.isnan(x) or math.isinf(x) for x in xs)


# ---------------------------------------------------------------------------------------
# Integer semantics from their definitions
# ---------------------------------------------------------------------------------------

def exact_trunc(x: float) -> int:
    """Rounding toward zero of the exact value of x."""
    r = Fraction(x)
    q = abs(r.numerator) // r.denominator
    return q if r >= 0 else -q


def exact_floor(x: float) -> int:
    r = Fraction(x)
    return r.numerator // r.denominator        # floor division of integers (denominator > 0)


def cast_trunc_int32(x: float) -> int:
    if math.isnan(x):
        raise _inv("NaN cast")
    if math.isinf(x):
        raise _oor("infinite cast")
    i = exact_trunc(x)
    if not INT32_MIN <= i <= INT32_MAX:
        raise _oor("outside int32")
    return i


def cast_floor_int32(x: float) -> int:
    if math.isnan(x):
        raise _inv("NaN cast")
    if math.isinf(x):
        raise _oor("infinite cast")
    i = exact_floor(x)
    if not INT32_MIN <= i <= INT32_MAX:
        raise _oor("outside int32")
    return i


def euclid_mod(a: int, b: int) -> int:
    """The r in [0, b) with a - r a multiple of b (b > 0)."""
    q = a // b if a >= 0 else -((-a + b - 1) // b)
    r = a - q * b
    assert 0 <= r < b
    return r


# ---------------------------------------------------------------------------------------
# JSON argument decoding (an independent reading of spec/numerics.md)
# ---------------------------------------------------------------------------------------

def _get(args: Any, name: str) -> Any:
    return A.get(args, name)


def j_number(v: Any) -> float:
    return A.number(v)


def j_int(v: Any) -> int:
    return A.integer(v)


def j_vec(v: Any, n: int) -> tuple[float, ...]:
    return A.numbers(v, n)


def j_enum(v: Any, allowed: tuple[str, ...]) -> str:
    return A.enum(v, allowed)


def j_dim(v: Any) -> int:
    i = j_int(v)
    if not 1 <= i <= INT32_MAX:
        raise _inv("dimension outside [1, 2^31-1]")
    return i


def j_window(v: Any) -> tuple[float, float, float, float]:
    if not isinstance(v, dict):
        raise _inv("window not an object")
    return tuple(j_number(_get(v, k)) for k in ("xmin", "ymin", "xmax", "ymax"))


def j_image(v: Any) -> dict[str, Any]:
    if not isinstance(v, dict):
        raise _inv("image not an object")
    img = {k: j_int(_get(v, k)) for k in ("width", "height", "channels", "maxval")}
    px = _get(v, "pixels")
    if not isinstance(px, list):
        raise _inv("pixels not an array")
    img["pixels"] = [j_int(s) for s in px]
    return img


# ---------------------------------------------------------------------------------------
# The nine ops, as the spec's pseudo-code
# ---------------------------------------------------------------------------------------

MODES = ("lecture", "periodic")


def _index(x: float, n: int, mode: str) -> int:
    if mode == "lecture":
        return c_remainder(cast_trunc_int32(x), n)
    return euclid_mod(cast_floor_int32(x), n)


def op_stripes(x: float, mode: str) -> str:
    return "red" if _index(x, PERIOD, mode) < HALF else "blue"


def op_checks(x: float, y: float, mode: str) -> str:
    rx = _index(x, PERIOD, mode)
    ry = _index(y, PERIOD, mode)
    return "cyan" if (rx < HALF and ry < HALF) or (rx >= HALF and ry >= HALF) else "magenta"


def op_tile(x: float, y: float, width: int, height: int, mode: str) -> list[int]:
    return [_index(x, width, mode), _index(y, height, mode)]


def _stretch_cell(t: float, n: int) -> int:
    if t < 0:
        return 0
    if Fraction(t) >= n:
        return n - 1
    return exact_floor(t)


def op_stretch(x, y, region, width, height, orientation: str = "upright") -> list[int]:
    xmin, ymin, xmax, ymax = region
    rw = fsub(xmax, xmin)
    rh = fsub(ymax, ymin)
    if not all_finite(rw, rh):
        raise _oor("region extent")
    if rw == 0 or rh == 0:
        raise _deg("flat region")
    ox = fsub(x, xmin)
    oy = fsub(ymax, y) if orientation == "upright" else fsub(y, ymin)
    sx = fdiv(ox, rw)
    sy = fdiv(oy, rh)
    tx = fmul(sx, to_double(Fraction(width)))
    ty = fmul(sy, to_double(Fraction(height)))
    if not all_finite(ox, oy, sx, sy, tx, ty):
        raise _oor("stretch intermediate")
    return [_stretch_cell(tx, width), _stretch_cell(ty, height)]


def _clip01(r: float) -> float:
    if r <= 0:
        return 0.0
    if r > 1:
        return 1.0
    return r


def op_sample(img: dict[str, Any], h: int, v: int, full_factor: float) -> list[float]:
    w, hh, ch, mx, px = img["width"], img["height"], img["channels"], img["maxval"], img["pixels"]
    if not (0 <= w <= INT32_MAX and 0 <= hh <= INT32_MAX) or ch not in (1, 3) or not 1 <= mx <= 65535:
        raise _inv("bad image header")
    if len(px) != w * hh * ch or any(not 0 <= s <= mx for s in px):
        raise _inv("bad image pixels")
    if not (0 <= h < w and 0 <= v < hh):
        raise _oor("texel outside the image")
    base = (v * w + h) * ch
    samples = px[base:base + 3] if ch == 3 else [px[base]] * 3
    m = to_double(Fraction(mx))
    return [_clip01(fmul(full_factor, fdiv(to_double(Fraction(s)), m))) for s in samples]


def op_plane_basis(n, p0, p1) -> dict[str, list[float]]:
    nn = vdot(n, n)
    d = vsub(p1, p0)
    dd = vdot(d, d)
    if not all_finite(nn, *d, dd):
        raise _oor("overflow")
    if nn < MIN_NORMAL:
        raise _deg("zero or subnormal normal")
    if dd < MIN_NORMAL:
        raise _deg("p1 = p0")
    big_n = vdiv(n, fsqrt(nn))
    k = vdot(d, big_n)
    w = tuple(fsub(d[i], fmul(k, big_n[i])) for i in range(3))
    k2 = vdot(w, big_n)
    w = tuple(fsub(w[i], fmul(k2, big_n[i])) for i in range(3))
    ww = vdot(w, w)
    if ww <= fmul(SIN2_MIN, dd) or ww < MIN_NORMAL:
        raise _deg("parallel")
    u = vdiv(w, fsqrt(ww))
    v = vcross(big_n, u)
    return {"u": list(u), "v": list(v), "n": list(big_n)}


def op_plane_coords(p, p0, u, v) -> list[float]:
    d = vsub(p, p0)
    if not all_finite(*d):
        raise _oor("p - p0")
    uu, vv, uv = vdot(u, u), vdot(v, v), vdot(u, v)
    # abs() is a sign-bit clear (exact); a NaN or infinite dot fails every <=.
    if not (abs(fsub(uu, 1.0)) <= ORTHO_TOL and abs(fsub(vv, 1.0)) <= ORTHO_TOL
            and abs(uv) <= ORTHO_TOL):
        raise _deg("not orthonormal")
    a = vdot(d, u)
    b = vdot(d, v)
    if not all_finite(a, b):
        raise _oor("coordinate overflow")
    return [a, b]


def op_triangle(a, b, c, p, ta, tb, tc) -> dict[str, Any]:
    v0, v1, v2 = vsub(b, a), vsub(c, a), vsub(p, a)
    d00, d01, d11 = vdot(v0, v0), vdot(v0, v1), vdot(v1, v1)
    d20, d21 = vdot(v2, v0), vdot(v2, v1)
    m = fmul(d00, d11)
    q = fmul(d01, d01)
    denom = fsub(m, q)
    if not all_finite(*v0, *v1, *v2, d00, d01, d11, d20, d21, m, q, denom):
        raise _oor("overflow")
    if denom <= fmul(SIN2_MIN, m) or denom < MIN_NORMAL:
        raise _deg("zero area")
    beta = fdiv(fsub(fmul(d11, d20), fmul(d01, d21)), denom)
    gamma = fdiv(fsub(fmul(d00, d21), fmul(d01, d20)), denom)
    alpha = fsub(fsub(1.0, beta), gamma)
    s = fadd(fadd(fmul(alpha, ta[0]), fmul(beta, tb[0])), fmul(gamma, tc[0]))
    t = fadd(fadd(fmul(alpha, ta[1]), fmul(beta, tb[1])), fmul(gamma, tc[1]))
    if not all_finite(alpha, beta, gamma, s, t):
        raise _oor("overflow")
    return {"bary": [alpha, beta, gamma], "uv": [s, t],
            "inside": alpha >= 0 and beta >= 0 and gamma >= 0}


# --- uv.sphere ---------------------------------------------------------------------------

mpmath.mp.prec = 200


def _mp_to_double(x: mpmath.mpf) -> float:
    # man_exp gives |mantissa| (the sign is separate in mpmath's representation)
    man, exp = x.man_exp
    r = Fraction(int(man)) * (Fraction(2) ** int(exp))
    return to_double(-r if x < 0 else r)


def cr_acos(x: float) -> float:
    if x == 1:
        return 0.0
    return _mp_to_double(mpmath.acos(mpmath.mpf(x)))


def cr_atan(x: float) -> float:
    if math.isinf(x):
        return PI_2 if x > 0 else -PI_2       # pi/2 correctly rounded is PI_2
    if x == 0:
        return x                              # atan(+-0) = +-0
    return _mp_to_double(mpmath.atan(mpmath.mpf(x)))


def cr_atan2(y: float, x: float) -> float:
    # Only reached with (y, x) != (0, 0) and y never -0.0 (the spec canonicalises it).
    if y == 0:
        return 0.0 if x > 0 else PI            # +pi correctly rounded is PI
    return _mp_to_double(mpmath.atan2(mpmath.mpf(y), mpmath.mpf(x)))


def _sphere_front(center, radius, point):
    """The checks and the libm arguments: (dx, dy, dz, ratio), or SpecError."""
    dx, dy, dz = vsub(point, center)
    s = vdot((dx, dy, dz), (dx, dy, dz))
    if not all_finite(dx, dy, dz, s):
        raise _oor("overflow")
    if not radius > 0:
        raise _deg("radius")
    if s < MIN_NORMAL:
        raise _deg("subnormal squared distance")
    dist = fsqrt(s)
    gap = fsub(dist, radius)
    if not abs(gap) <= fmul(SPHERE_TOL, radius):
        raise _deg("off the sphere")
    if dx == 0:
        dx = 0.0
    ratio = fdiv(dy, radius)
    if ratio < -1.0:
        ratio = -1.0
    elif ratio > 1.0:
        ratio = 1.0
    return dx, dy, dz, ratio


def _theta_kind(variant: str, dx: float, dz: float) -> tuple[str, Any]:
    """Which libm call gives theta, and its argument; or a pinned constant."""
    if variant == "lecture":
        if dz != 0:
            return "atan", fdiv(dx, dz)
        if dx > 0:
            return "const", PI_2
        if dx < 0:
            return "const", -PI_2
        return "const", 0.0
    if dx == 0 and dz == 0:
        return "const", 0.0
    return "atan2", (dx, dz)


def _sphere_back(variant: str, phi: float, theta: float, width: int, height: int) -> list[int]:
    W, H = to_double(Fraction(width)), to_double(Fraction(height))
    vr = fdiv(fmul(phi, H), PI)
    if variant == "lecture":
        hr = fdiv(fmul(fadd(theta, PI_2), W), PI)
    else:
        hr = fdiv(fmul(fadd(theta, PI), W), TWO_PI)
    v = cast_trunc_int32(vr)
    h = cast_trunc_int32(hr)
    v = 0 if v < 0 else (height - 1 if v >= height else v)
    v = height - v - 1
    h = 0 if h < 0 else (width - 1 if h >= width else h)
    h = width - h - 1
    return [h, v]


def _cr_theta(kind: str, arg: Any) -> float:
    if kind == "const":
        return arg
    if kind == "atan":
        return cr_atan(arg)
    return cr_atan2(*arg)


def op_sphere(center, radius, point, width, height, variant) -> list[int]:
    dx, dy, dz, ratio = _sphere_front(center, radius, point)
    kind, arg = _theta_kind(variant, dx, dz)
    return _sphere_back(variant, cr_acos(ratio), _cr_theta(kind, arg), width, height)


def _neighbours(x: float, n: int) -> list[float]:
    out = [x]
    lo = hi = x
    for _ in range(n):
        lo, hi = next_down(lo), next_up(hi)
        out += [lo, hi]
    return out


def sphere_robust(center, radius, point, width, height, variant, ulps: int = LIBM_ULPS) -> bool:
    """True if every libm result within `ulps` of the correctly rounded one gives the
    same pixel (spec/texture.md#libm, point 2). Error cases are trivially robust: the
    errors are decided before any libm call."""
    try:
        dx, dy, dz, ratio = _sphere_front(center, radius, point)
    except SpecError:
        return True
    kind, arg = _theta_kind(variant, dx, dz)
    phis = _neighbours(cr_acos(ratio), ulps)
    thetas = [arg] if kind == "const" else _neighbours(_cr_theta(kind, arg), ulps)
    results = {tuple(_sphere_back(variant, ph, th, width, height)) for ph in phis for th in thetas}
    return len(results) == 1


def exact_sphere_cells(center, radius, point, width, height, variant) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(vr, hr) in real arithmetic with the true pi, from the exact inputs (no rounding)."""
    with mpmath.workprec(200):
        dx, dy, dz = (mpmath.mpf(point[i]) - mpmath.mpf(center[i]) for i in range(3))
        r = mpmath.mpf(radius)
        ratio = max(mpmath.mpf(-1), min(mpmath.mpf(1), dy / r))
        phi = mpmath.acos(ratio)
        vr = phi * height / mpmath.pi
        if variant == "lecture":
            theta = mpmath.atan(dx / dz) if dz != 0 else (mpmath.pi / 2 * mpmath.sign(dx))
            hr = (theta + mpmath.pi / 2) * width / mpmath.pi
        else:
            theta = mpmath.atan2(dx, dz) if (dx != 0 or dz != 0) else mpmath.mpf(0)
            hr = (theta + mpmath.pi) * width / (2 * mpmath.pi)
        return vr, hr


def sphere_margin_ok(center, radius, point, width, height, variant, rel: float = 1e-9) -> bool:
    """The exact vr and hr are at least rel * max(1, |value|) from an integer (spec#libm, 2)."""
    vr, hr = exact_sphere_cells(center, radius, point, width, height, variant)
    for x in (vr, hr):
        dist = abs(x - mpmath.nint(x))
        if dist < rel * max(1, abs(x)):
            return False
    return True


def numpy_sphere(center, radius, point, width, height, variant) -> list[int]:
    """The sphere pipeline once more, in numpy float64 with numpy's own arccos, arctan and
    arctan2 (not the platform libm that the reference implementations call): a second,
    independent recomputation. Valid inputs only."""
    import numpy as np
    c = np.array(center, dtype=np.float64)
    p = np.array(point, dtype=np.float64)
    r = np.float64(radius)
    d = p - c
    dx, dy, dz = d[0], d[1], d[2]
    if dx == 0:
        dx = np.float64(0.0)
    ratio = np.clip(dy / r, -1.0, 1.0)
    phi = np.arccos(ratio)
    W, H = np.float64(width), np.float64(height)
    pi = np.float64(PI)
    if variant == "lecture":
        if dz != 0:
            with np.errstate(over="ignore", divide="ignore"):
                theta = np.arctan(dx / dz)
        else:
            theta = np.float64(PI_2) * np.sign(dx)
        vr = (phi * H) / pi
        hr = ((theta + np.float64(PI_2)) * W) / pi
    else:
        theta = np.float64(0.0) if (dx == 0 and dz == 0) else np.arctan2(dx, dz)
        vr = (phi * H) / pi
        hr = ((theta + pi) * W) / np.float64(TWO_PI)
    v, h = int(np.trunc(vr)), int(np.trunc(hr))
    v = min(max(v, 0), height - 1)
    h = min(max(h, 0), width - 1)
    return [width - h - 1, height - v - 1]


# ---------------------------------------------------------------------------------------
# Exact geometry (no rounding), to check the pipeline and to find knife-edges
# ---------------------------------------------------------------------------------------

def exact_bary(a, b, c, p) -> tuple[Fraction, Fraction, Fraction] | None:
    """Barycentric coordinates of p's orthogonal projection onto plane(a, b, c), exactly;
    None for collinear or coincident vertices."""
    A, B, C, P = ([Fraction(x) for x in v] for v in (a, b, c, p))
    v0 = [B[i] - A[i] for i in range(3)]
    v1 = [C[i] - A[i] for i in range(3)]
    v2 = [P[i] - A[i] for i in range(3)]
    dot = lambda x, y: sum(x[i] * y[i] for i in range(3))  # noqa: E731
    d00, d01, d11, d20, d21 = dot(v0, v0), dot(v0, v1), dot(v1, v1), dot(v2, v0), dot(v2, v1)
    den = d00 * d11 - d01 * d01
    if den == 0:
        return None
    beta = (d11 * d20 - d01 * d21) / den
    gamma = (d00 * d21 - d01 * d20) / den
    return (1 - beta - gamma, beta, gamma)


def triangle_arithmetic_exact(a, b, c, p) -> bool:
    """Whether every operation of op_triangle up to beta's and gamma's numerators is exact, so
    that no other order or fused multiply-add can change them (a weight computed as 0 is then
    0 in every honest port; otherwise an exact 0, at a vertex, may come out as +-1e-17)."""
    A, B, C, P = ([Fraction(x) for x in v] for v in (a, b, c, p))
    v = [[B[i] - A[i] for i in range(3)], [C[i] - A[i] for i in range(3)], [P[i] - A[i] for i in range(3)]]
    if any(Fraction(float(x)) != x for w in v for x in w):
        return False
    terms = [x * y for i, j in ((0, 0), (0, 1), (1, 1), (2, 0), (2, 1)) for x, y in zip(v[i], v[j])]
    if any(Fraction(float(t)) != t for t in terms):
        return False
    dot = lambda x, y: sum(x[i] * y[i] for i in range(3))  # noqa: E731
    d00, d01, d11, d20, d21 = dot(v[0], v[0]), dot(v[0], v[1]), dot(v[1], v[1]), dot(v[2], v[0]), dot(v[2], v[1])
    parts = [d00, d01, d11, d20, d21, d00 * d11, d01 * d01, d11 * d20, d01 * d21, d00 * d21, d01 * d20,
             d11 * d20 - d01 * d21, d00 * d21 - d01 * d20]
    return all(Fraction(float(x)) == x for x in parts)


def exact_inside(a, b, c, p) -> bool | None:
    bc = exact_bary(a, b, c, p)
    return None if bc is None else all(x >= 0 for x in bc)


def exact_plane_coords(p, p0, u, v) -> tuple[Fraction, Fraction]:
    d = [Fraction(p[i]) - Fraction(p0[i]) for i in range(3)]
    return (sum(d[i] * Fraction(u[i]) for i in range(3)), sum(d[i] * Fraction(v[i]) for i in range(3)))


def exact_stretch_cell(x, lo, hi, n, flip: bool) -> int:
    """The texel whose cell contains x in exact arithmetic (clamped), flip for rows."""
    s = (Fraction(hi) - Fraction(x)) / (Fraction(hi) - Fraction(lo)) if flip else \
        (Fraction(x) - Fraction(lo)) / (Fraction(hi) - Fraction(lo))
    t = s * n
    if t < 0:
        return 0
    if t >= n:
        return n - 1
    return t.numerator // t.denominator


# ---------------------------------------------------------------------------------------
# Entry point: JSON args in, expected value (or SpecError) out
# ---------------------------------------------------------------------------------------

def _finite_or_invalid(*xs: float) -> None:
    if not all_finite(*xs):
        raise _inv("non-finite")


def _not_nan(*xs: float) -> None:
    if any(math.isnan(x) for x in xs):
        raise _inv("NaN")


def _e_stripes(a):
    x = j_number(_get(a, "x")); mode = j_enum(_get(a, "mode"), MODES)
    _not_nan(x)
    return op_stripes(x, mode)


def _e_checks(a):
    x = j_number(_get(a, "x")); y = j_number(_get(a, "y")); mode = j_enum(_get(a, "mode"), MODES)
    _not_nan(x, y)
    return op_checks(x, y, mode)


def _e_tile(a):
    x = j_number(_get(a, "x")); y = j_number(_get(a, "y"))
    w = j_dim(_get(a, "width")); h = j_dim(_get(a, "height"))
    mode = j_enum(_get(a, "mode"), MODES)
    _not_nan(x, y)
    return op_tile(x, y, w, h, mode)


def _e_stretch(a):
    x = j_number(_get(a, "x")); y = j_number(_get(a, "y")); reg = j_window(_get(a, "region"))
    w = j_dim(_get(a, "width")); h = j_dim(_get(a, "height"))
    _finite_or_invalid(x, y, *reg)
    if reg[0] > reg[2] or reg[1] > reg[3]:
        raise _inv("inverted region")
    orientation = a.get("orientation", "upright") if isinstance(a, dict) else "upright"
    if orientation not in ("upright", "tile"):
        raise _inv("orientation")
    return op_stretch(x, y, reg, w, h, orientation)


def _e_sample(a):
    img = j_image(_get(a, "image")); h = j_int(_get(a, "h")); v = j_int(_get(a, "v"))
    ff = j_number(_get(a, "full_factor"))
    _finite_or_invalid(ff)
    # image checks come before the finite check of full_factor in the spec, but both are
    # invalid_argument, so the order is invisible in the code.
    return op_sample(img, h, v, ff)


def _e_plane_basis(a):
    n, p0, p1 = (j_vec(_get(a, k), 3) for k in ("n", "p0", "p1"))
    _finite_or_invalid(*n, *p0, *p1)
    return op_plane_basis(n, p0, p1)


def _e_plane_coords(a):
    p, p0, u, v = (j_vec(_get(a, k), 3) for k in ("p", "p0", "u", "v"))
    _finite_or_invalid(*p, *p0, *u, *v)
    return op_plane_coords(p, p0, u, v)


def _e_triangle(a):
    A, B, C, P = (j_vec(_get(a, k), 3) for k in ("a", "b", "c", "p"))
    ta, tb, tc = (j_vec(_get(a, k), 2) for k in ("ta", "tb", "tc"))
    _finite_or_invalid(*A, *B, *C, *P, *ta, *tb, *tc)
    return op_triangle(A, B, C, P, ta, tb, tc)


def _e_sphere(a):
    center = j_vec(_get(a, "center"), 3); radius = j_number(_get(a, "radius"))
    point = j_vec(_get(a, "point"), 3)
    w = j_dim(_get(a, "width")); h = j_dim(_get(a, "height"))
    variant = j_enum(_get(a, "variant"), ("lecture", "atan2"))
    _finite_or_invalid(*center, radius, *point)
    return op_sphere(center, radius, point, w, h, variant)


EVALUATORS: dict[str, Callable[[dict[str, Any]], Any]] = {
    "texture.stripes": _e_stripes,
    "texture.checks": _e_checks,
    "texture.tile": _e_tile,
    "texture.stretch": _e_stretch,
    "texture.sample": _e_sample,
    "uv.plane_basis": _e_plane_basis,
    "uv.plane_coords": _e_plane_coords,
    "uv.triangle": _e_triangle,
    "uv.sphere": _e_sphere,
}


SPEC_OPS = EVALUATORS


def spec_call(op: str, args: Any) -> tuple[str, Any]:
    """The entry point of every area's oracle (cgspec.oracle.spec_call): ("result", value) or
    ("error", code), what a conforming implementation replies."""
    try:
        return "result", EVALUATORS[op](args)
    except SpecError as e:
        return "error", e.code


def evaluate(op: str, args: dict[str, Any]) -> Any:
    """The spec's answer for one call: a JSON-ready value, or raises SpecError."""
    return EVALUATORS[op](args)


def outcome(op: str, args: dict[str, Any]) -> tuple[str, Any]:
    """spec_call with the tag "value" for a result (kept for the generators and tests that use it)."""
    kind, v = spec_call(op, args)
    return ("value" if kind == "result" else kind), v
