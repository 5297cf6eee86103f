"""Independent oracle for spec/bump.md. Shares no code with any reference implementation.

Three layers:

* **IEEE binary64 emulation** (`f_add`, `f_mul`, `f_sqrt`, `f_fmod`, ...): every pinned
  operation is done exactly in `fractions.Fraction` and rounded once to the nearest double
  (ties to even, overflow to infinity, subnormals, IEEE signed-zero rules written out).
  `f_sqrt` rounds an exact integer square root, `f_fmod` is exact. Python's float
  arithmetic is never used to produce a value, only to hold one.
* **Spec pipeline** (`blinn_normal`, `exact_normal`, `frame`, `pattern`, `apply`,
  `image_gradient`): the spec's pseudo-code written out with those operations, error
  codes included; what a conforming implementation returns bit for bit. The only
  non-arithmetic steps are `acos` and `atan` in the sphere frame, evaluated by mpmath at
  200 bits and rounded once to the nearest double (`acos_rn`, `atan_rn`).
* **Mathematics** (`mp_*`): the surfaces, their unit normals and the ten patterns' heights
  as real functions in mpmath, and central finite differences of them. These do not
  follow the pipeline at all: they are what the pipeline's numbers must approximate
  (`check_*`), which is what proves the sign convention.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Callable

import mpmath

from . import SpecError
from . import args as A
from .binary64 import (c_remainder, fabs as f_abs, fadd as f_add, fdiv as f_div, fmod as f_fmod, fmul as f_mul,
                       fneg as f_neg, from_int as f_of_int, fsqrt as f_sqrt, fsub as f_sub, isfinite as finite,
                       round_fraction as rn, signed_inf as _inf, signed_zero as _zero)

ORACLE_FRACTIONS = "cgspec.oracle.bump (fractions)"
ORACLE_MPMATH = "cgspec.oracle.bump (mpmath)"

INF = float("inf")
NAN = float("nan")


# =======================================================================================
# IEEE binary64 emulation
# =======================================================================================

# vectors in the spec's pinned order ----------------------------------------------------

def v_cross(a, b):
    return (f_sub(f_mul(a[1], b[2]), f_mul(a[2], b[1])),
            f_sub(f_mul(a[2], b[0]), f_mul(a[0], b[2])),
            f_sub(f_mul(a[0], b[1]), f_mul(a[1], b[0])))


def v_dot(a, b):
    return f_add(f_add(f_mul(a[0], b[0]), f_mul(a[1], b[1])), f_mul(a[2], b[2]))


def check_fin(values, what: str):
    vals = values if isinstance(values, tuple) else (values,)
    for x in vals:
        if not finite(x):
            raise SpecError("out_of_range", f"{what} is not finite")
    return values


def v_length(v, what: str) -> float:
    l2 = v_dot(v, v)
    if math.isinf(l2):
        raise SpecError("out_of_range", f"|{what}|^2 overflows")
    ln = f_sqrt(l2)
    if ln == 0:
        raise SpecError("degenerate", f"{what} has zero length")
    return ln


def v_unit(v, what: str):
    ln = v_length(v, what)
    return (f_div(v[0], ln), f_div(v[1], ln), f_div(v[2], ln))


# libm-derived values, correctly rounded -------------------------------------------------

_MP_BITS = 200


def mpf_to_fraction(x: mpmath.mpf) -> Fraction:
    """The exact value of a finite mpf: (-1)^sign * man * 2^exp."""
    sign, man, exp, _ = x._mpf_
    q = Fraction(int(man)) * (Fraction(2) ** int(exp))
    return -q if sign else q


def _libm_rn(fn: Callable, a: float) -> float:
    """fn(a) evaluated at 200 bits and rounded once to the nearest double."""
    with mpmath.workprec(_MP_BITS):
        return rn(mpf_to_fraction(fn(mpmath.mpf(a))))


def acos_rn(c: float) -> float:
    """acos of a double in [-1, 1], correctly rounded; acos(1) = +0 exactly."""
    if c == 1.0:
        return 0.0
    return _libm_rn(mpmath.acos, c)


def atan_rn(x: float) -> float:
    """atan correctly rounded; atan(+-0) = +-0, atan(+-inf) = +-(the double nearest pi/2)."""
    if x == 0:
        return x
    if math.isinf(x):
        half = _libm_rn(lambda _: mpmath.pi / 2, 1.0)
        return half if x > 0 else -half
    return _libm_rn(mpmath.atan, x)


# =======================================================================================
# The spec pipeline (spec/bump.md), each op written out in the pinned order
# =======================================================================================

PI = 3.141592653589793
HALF_PI = f_div(PI, 2.0)
DEG_K = f_div(PI, 360.0)
SIZE_MIN = rn(Fraction(1, 2 ** 60))
SIZE_MAX = rn(Fraction(2 ** 60))

FORMS = ("lecture", "unit")
SURFACES = ("plane", "sphere", "parabola", "cone", "wave")
PATTERNS = ("dimples", "spheres", "horizontal_wave", "vertical_wave", "ripple", "ripples",
            "mesh", "waffle", "squares", "dots_and_dimples")
EDGES = ("clamp", "wrap")
DEFAULTS = {"plane": {}, "sphere": {"radius": 280.0},
            "parabola": {"radius": 280.0, "height": 140.0},
            "cone": {"radius": 280.0, "height": 280.0},
            "wave": {"amplitude": 20.0, "wavelength": 128.0}}


def _need_vec(v, name):
    if not (isinstance(v, (tuple, list)) and len(v) == 3):
        raise SpecError("invalid_argument", f"{name} is not a 3-vector")
    for c in v:
        _need_num(c, name)
    return tuple(v)


def _need_num(x, name):
    if isinstance(x, bool) or not isinstance(x, float) or not finite(x):
        raise SpecError("invalid_argument", f"{name} must be a finite double")
    return x


def _need_enum(x, allowed, name):
    if x not in allowed:
        raise SpecError("invalid_argument", f"{name} unknown")
    return x


def blinn_normal(pu, pv, bu, bv, form) -> dict:
    pu = _need_vec(pu, "pu"); pv = _need_vec(pv, "pv")
    bu = _need_num(bu, "bu"); bv = _need_num(bv, "bv")
    _need_enum(form, FORMS, "form")
    n = check_fin(v_cross(pu, pv), "N")
    ln = v_length(n, "N")
    a = check_fin(v_cross(n, pv), "A")
    b = check_fin(v_cross(n, pu), "B")
    d = check_fin(tuple(f_sub(f_mul(bu, a[k]), f_mul(bv, b[k])) for k in range(3)), "D")
    if form == "unit":
        d = tuple(f_div(d[k], ln) for k in range(3))
    npr = check_fin(tuple(f_add(n[k], d[k]) for k in range(3)), "N'")
    return {"n": n, "a": a, "b": b, "d": d, "n_prime": npr, "n_len": ln}


def exact_normal(pu, pv, nu, nv, b, bu, bv) -> dict:
    pu = _need_vec(pu, "pu"); pv = _need_vec(pv, "pv")
    nu = _need_vec(nu, "nu"); nv = _need_vec(nv, "nv")
    b = _need_num(b, "b"); bu = _need_num(bu, "bu"); bv = _need_num(bv, "bv")
    n = check_fin(v_cross(pu, pv), "N")
    v_length(n, "N")
    pup = check_fin(tuple(f_add(f_add(pu[k], f_mul(bu, n[k])), f_mul(b, nu[k])) for k in range(3)), "P'u")
    pvp = check_fin(tuple(f_add(f_add(pv[k], f_mul(bv, n[k])), f_mul(b, nv[k])) for k in range(3)), "P'v")
    npr = check_fin(v_cross(pup, pvp), "N'")
    return {"n": n, "pu_prime": pup, "pv_prime": pvp, "n_prime": npr}


MISS = {"hit": False, "point": None, "n": None, "du": None, "dv": None, "uu": None,
        "vv": None, "lecture_du": None, "lecture_dv": None}


def _frame_params(surface, params) -> dict:
    if not isinstance(params, dict):
        raise SpecError("invalid_argument", "params")
    p = {}
    for k, dflt in DEFAULTS[surface].items():
        p[k] = _need_num(params.get(k, dflt), f"params.{k}")
    for k, v in p.items():
        if k in ("radius", "wavelength"):
            ok = SIZE_MIN <= v <= SIZE_MAX
        else:
            ok = f_neg(SIZE_MAX) <= v <= SIZE_MAX
        if not ok:
            raise SpecError("out_of_range", f"params.{k}")
    return p


def frame(surface, x, y, params) -> dict:
    _need_enum(surface, SURFACES, "surface")
    x = _need_num(x, "x"); y = _need_num(y, "y")
    p = _frame_params(surface, params)
    if surface == "plane":
        return {"hit": True, "point": (x, y, 0.0), "n": (0.0, 0.0, 1.0), "du": (1.0, 0.0, 0.0),
                "dv": (0.0, 1.0, 0.0), "uu": x, "vv": y, "lecture_du": (-1.0, 0.0, 0.0),
                "lecture_dv": (0.0, 1.0, 0.0)}
    if surface == "sphere":
        return _sphere(x, y, p["radius"])
    if surface == "parabola":
        return _parabola(x, y, p["radius"], p["height"])
    if surface == "cone":
        return _cone(x, y, p["radius"], p["height"])
    return _wave_surface(x, y, p["amplitude"], p["wavelength"])


def _lecture_tangent(v):
    ln = f_sqrt(v_dot(v, v))
    if ln == 0:
        return None
    return tuple(f_mul(-1.0, f_div(c, ln)) for c in v)


def _sphere(x, y, r) -> dict:
    d = f_sub(f_sub(f_mul(r, r), f_mul(y, y)), f_mul(x, x))
    if d < 0:
        return dict(MISS)
    z = f_sqrt(d)
    point = (x, y, z)
    n = v_unit(point, "point")
    du = (f_mul(z, DEG_K), 0.0, f_mul(f_neg(x), DEG_K))
    s = f_sqrt(f_add(f_mul(x, x), f_mul(z, z)))
    if s == 0:
        dv = (0.0, 0.0, f_mul(y, DEG_K))
    else:
        dv = (f_mul(f_div(f_mul(x, y), s), DEG_K), f_mul(f_neg(s), DEG_K),
              f_mul(f_div(f_mul(y, z), s), DEG_K))
    c = f_div(y, r)
    c = 1.0 if c > 1 else (-1.0 if c < -1 else c)
    vv = f_div(f_mul(acos_rn(c), 360.0), PI)
    if z == 0:
        theta = HALF_PI if x > 0 else (f_neg(HALF_PI) if x < 0 else 0.0)
    else:
        theta = atan_rn(f_div(x, z))
    uu = f_div(f_mul(f_add(HALF_PI, theta), 360.0), PI)
    ldu = _lecture_tangent((z, 0.0, f_neg(x)))
    ldv = _lecture_tangent((f_neg(f_mul(x, y)), f_add(f_mul(x, x), f_mul(z, z)), f_neg(f_mul(y, z))))
    return {"hit": True, "point": point, "n": n, "du": du, "dv": dv, "uu": uu, "vv": vv,
            "lecture_du": ldu, "lecture_dv": ldv}


def _height_field(x, y, z, hx, hy) -> dict:
    n = v_unit((f_neg(hx), f_neg(hy), 1.0), "(-hx, -hy, 1)")
    return {"hit": True, "point": (x, y, z), "n": n, "du": (1.0, 0.0, hx), "dv": (0.0, 1.0, hy),
            "uu": x, "vv": y, "lecture_du": None, "lecture_dv": None}


def _parabola(x, y, radius, height) -> dict:
    rr = f_mul(radius, radius)
    d2 = f_add(f_mul(x, x), f_mul(y, y))
    if not d2 <= rr:
        return dict(MISS)
    z = f_mul(height, f_sub(1.0, f_div(d2, rr)))
    c = f_div(f_mul(2.0, height), rr)
    return _height_field(x, y, z, f_neg(f_mul(c, x)), f_neg(f_mul(c, y)))


def _cone(x, y, radius, height) -> dict:
    rr = f_mul(radius, radius)
    d2 = f_add(f_mul(x, x), f_mul(y, y))
    if not d2 <= rr:
        return dict(MISS)
    rho = f_sqrt(d2)
    m = f_div(height, radius)
    z = f_sub(height, f_mul(m, rho))
    if rho == 0:
        return _height_field(x, y, z, 0.0, 0.0)
    return _height_field(x, y, z, f_neg(f_div(f_mul(m, x), rho)), f_neg(f_div(f_mul(m, y), rho)))


def _wave_surface(x, y, amplitude, wavelength) -> dict:
    k = f_div(32.0, wavelength)
    a = check_fin(f_mul(x, k), "x*k")
    w, g = _wave(a)
    z = f_div(f_mul(amplitude, w), 2.0)
    hx = f_div(f_mul(f_mul(amplitude, g), k), 2.0)
    return _height_field(x, y, z, hx, 0.0)


# patterns ------------------------------------------------------------------------------

def _cell(w):
    m2 = f_fmod(w, 64.0)
    if m2 < 0:
        m2 = f_add(m2, 64.0)
    if m2 == 64.0:
        m2 = 0.0
    if m2 >= 32.0:
        return f_sub(m2, 32.0), 1
    if m2 == 0:
        m2 = 0.0
    return m2, 0


def _wave(x):
    m, _ = _cell(x)
    if m < 16.0:
        return (f_div(f_mul(m, f_sub(16.0, m)), 32.0), f_div(f_sub(8.0, m), 16.0))
    n = f_sub(m, 16.0)
    return (f_sub(0.0, f_div(f_mul(n, f_sub(16.0, n)), 32.0)), f_div(f_sub(n, 8.0), 16.0))


def _cap(s, t, raised: bool):
    q = f_sub(f_sub(225.0, f_mul(s, s)), f_mul(t, t))
    if q > 100.0:
        r = f_sqrt(q)
        if raised:
            return (f_sub(r, 10.0), f_div(f_neg(s), r), f_div(f_neg(t), r))
        return (f_sub(10.0, r), f_div(s, r), f_div(t, r))
    return (0.0, 0.0, 0.0)


def _rings(g, s, t, rho):
    if rho == 0:
        return (0.0, 0.0)
    return (f_div(f_mul(g, s), rho), f_div(f_mul(g, t), rho))


def _ridge(s):
    d = f_sub(16.0, f_abs(s))
    if d < 4.0:
        g = f_div(d, 4.0) if s > 0 else f_div(f_sub(0.0, d), 4.0)
        return (f_div(f_sub(16.0, f_mul(d, d)), 8.0), g)
    return (0.0, 0.0)


def _chebyshev(s, t):
    a, b = f_abs(s), f_abs(t)
    return (a, "u", s) if a >= b else (b, "v", t)


def _on_axis(axis, g):
    return (g, 0.0) if axis == "u" else (0.0, g)


def c_trunc_int32(x: float) -> int:
    if math.isnan(x):
        raise SpecError("invalid_argument", "NaN cast to int")
    if math.isinf(x):
        raise SpecError("out_of_range", "inf cast to int")
    q = Fraction(x)
    i = q.numerator // q.denominator if q >= 0 else -((-q.numerator) // q.denominator)
    if not -2 ** 31 <= i <= 2 ** 31 - 1:
        raise SpecError("out_of_range", "outside int32")
    return i


def pattern(name, uu, vv) -> dict:
    _need_enum(name, PATTERNS, "name")
    for val, nm in ((uu, "uu"), (vv, "vv")):
        if isinstance(val, bool) or not isinstance(val, float):
            raise SpecError("invalid_argument", nm)
        if math.isnan(val):
            raise SpecError("invalid_argument", f"{nm} is NaN")
    if name == "dimples":
        iu = c_remainder(c_trunc_int32(uu), 30) - 15
        iv = c_remainder(c_trunc_int32(vv), 30) - 15
        r2 = f_sub(f_sub(225.0, f_mul(f_of_int(iu), f_of_int(iu))), f_mul(f_of_int(iv), f_of_int(iv)))
        if r2 > 100.0:
            root = f_sqrt(r2)
            return _bump((f_sub(10.0, root), f_div(f_of_int(iu), root), f_div(f_of_int(iv), root)))
        return _bump((0.0, 0.0, 0.0))
    _need_num(uu, "uu"); _need_num(vv, "vv")
    if name == "horizontal_wave":
        w, g = _wave(vv)
        return _bump((w, 0.0, g))
    if name == "vertical_wave":
        w, g = _wave(uu)
        return _bump((w, g, 0.0))
    if name == "ripple":
        r2 = check_fin(f_add(f_mul(uu, uu), f_mul(vv, vv)), "uu^2+vv^2")
        rho = f_sqrt(r2)
        w, g = _wave(f_add(rho, 8.0))
        return _bump((w,) + _rings(g, uu, vv, rho))
    mu, ou = _cell(uu)
    mv, ov = _cell(vv)
    s, t = f_sub(mu, 16.0), f_sub(mv, 16.0)
    if name == "spheres":
        return _bump(_cap(s, t, True))
    if name == "dots_and_dimples":
        return _bump(_cap(s, t, ou == ov))
    if name == "ripples":
        rho = f_sqrt(f_add(f_mul(s, s), f_mul(t, t)))
        w, g = _wave(f_add(f_mul(4.0, rho), 8.0))
        return _bump((f_div(w, 4.0),) + _rings(g, s, t, rho))
    if name == "mesh":
        hs, gs = _ridge(s)
        ht, gt = _ridge(t)
        return _bump((f_add(hs, ht), gs, gt))
    c, axis, side = _chebyshev(s, t)
    if name == "waffle":
        if c < 8.0:
            return _bump((-2.0, 0.0, 0.0))
        if c < 12.0:
            return _bump((f_div(f_sub(c, 12.0), 2.0),) + _on_axis(axis, 0.5 if side > 0 else -0.5))
        return _bump((0.0, 0.0, 0.0))
    if c < 10.0:                                    # squares
        return _bump((2.0, 0.0, 0.0))
    if c < 14.0:
        return _bump((f_div(f_sub(14.0, c), 2.0),) + _on_axis(axis, -0.5 if side > 0 else 0.5))
    return _bump((0.0, 0.0, 0.0))


def _bump(t) -> dict:
    return {"b": t[0], "bu": t[1], "bv": t[2]}


def apply(n, du, dv, bu, bv):
    n = _need_vec(n, "n"); du = _need_vec(du, "du"); dv = _need_vec(dv, "dv")
    bu = _need_num(bu, "bu"); bv = _need_num(bv, "bv")
    m = v_unit(n, "n")
    c = check_fin(v_cross(du, dv), "du x dv")
    t = check_fin(v_dot(m, c), "n.(du x dv)")
    if t == 0:
        raise SpecError("degenerate", "n.(du x dv) = 0")
    a = check_fin(v_cross(m, dv), "n x dv")
    b = check_fin(v_cross(m, du), "n x du")
    d = check_fin(tuple(f_div(f_sub(f_mul(bu, a[k]), f_mul(bv, b[k])), t) for k in range(3)), "D")
    p = check_fin(tuple(f_add(m[k], d[k]) for k in range(3)), "n + D")
    return v_unit(p, "n + D")


def apply_lecture(n, du, dv, bu, bv):
    """The slides' N' = N + Bu Du - Bv Dv on the vectors as given (spec/bump.md#apply-lecture)."""
    n = _need_vec(n, "n"); du = _need_vec(du, "du"); dv = _need_vec(dv, "dv")
    bu = _need_num(bu, "bu"); bv = _need_num(bv, "bv")
    d = check_fin(tuple(f_sub(f_mul(bu, du[k]), f_mul(bv, dv[k])) for k in range(3)), "D")
    return check_fin(tuple(f_add(n[k], d[k]) for k in range(3)), "N + D")


def lecture_tilt_cosines(surface: str, x: float, y: float, params: dict | None = None) -> dict:
    """The slides' combination N + Bu Du - Bv Dv with the code's N (the outward unit normal) and
    its Du, Dv, against the true normal of P + eps*B*n, one gradient direction at a time (B =
    eps*(uu - uu0), then eps*(vv - vv0)), and both together: the cosine between the two tilts
    (N'/|N'| - n), and |tilt| / |true tilt|. Also the same with + Bv Dv, the combination the
    old errata assumed, and how far Du, Dv are from unit(A), unit(B) (A = N x Pv, B = N x Pu,
    N = Pu x Pv)."""
    params = params or {}
    fr = frame(surface, x, y, params)
    out: dict = {}
    with mpmath.workdps(MP_DPS):
        pu, pv = [mp(c) for c in fr["du"]], [mp(c) for c in fr["dv"]]
        N = mp_cross(pu, pv)
        out["du_vs_unit_a"] = max_abs_diff(mp_unit(mp_cross(N, pv)), fr["lecture_du"])
        out["dv_vs_unit_b"] = max_abs_diff(mp_unit(mp_cross(N, pu)), fr["lecture_dv"])
        u0, v0 = mp(fr["uu"]), mp(fr["vv"])
        P = mp_surface(surface, params)
        sign = HANDEDNESS[surface]
        nfield = mp_outward_normal(P, sign)
        n = [mp(c) for c in fr["n"]]
        eps = mp(2) ** -30
        for label, (gu, gv) in (("u", (1, 0)), ("v", (0, 1)), ("uv", (1, 1))):
            q = displaced_normal(P, lambda u, v: gu * (u - u0) + gv * (v - v0), nfield, u0, v0, False, eps)
            true = [c - m for c, m in zip((sign * c for c in mp_unit(q)), n)]
            for key, s_v in (("minus", -1), ("plus", 1)):
                np_ = [n[k] + eps * gu * mp(fr["lecture_du"][k]) + s_v * eps * gv * mp(fr["lecture_dv"][k])
                       for k in range(3)]
                tilt = [c - m for c, m in zip(mp_unit(np_), n)]
                cos = mp_dot(tilt, true) / mpmath.sqrt(mp_dot(tilt, tilt) * mp_dot(true, true))
                out[f"cos_{key}_{label}"] = float(cos)
                out[f"ratio_{key}_{label}"] = float(mpmath.sqrt(mp_dot(tilt, tilt) / mp_dot(true, true)))
    return out


def image_gradient(image, u, v, scale, edge) -> dict:
    img = _need_image(image)
    for val, nm in ((u, "u"), (v, "v")):
        if isinstance(val, bool) or not isinstance(val, int):
            raise SpecError("invalid_argument", nm)
    _need_num(scale, "scale")
    _need_enum(edge, EDGES, "edge")
    for val in (u, v):
        if not -2 ** 31 <= val <= 2 ** 31 - 1:
            raise SpecError("out_of_range", "u or v outside int32")
    w, h, ch, mx, px = img
    if w == 0 or h == 0:
        raise SpecError("degenerate", "empty image")

    def index(i, size):
        if edge == "wrap":
            return i - size * (i // size)               # floor modulus, Python ints
        return min(max(i, 0), size - 1)

    def gray(i, j):
        col = index(i, w)
        row = h - 1 - index(j, h)
        return sum(px[(row * w + col) * ch + k] for k in range(ch))

    white = ch * mx
    b = f_mul(rn(Fraction(gray(u, v), white)), scale)
    bu = f_mul(rn(Fraction(gray(u + 1, v) - gray(u - 1, v), 2 * white)), scale)
    bv = f_mul(rn(Fraction(gray(u, v + 1) - gray(u, v - 1), 2 * white)), scale)
    return {"b": b, "bu": bu, "bv": bv}


def _need_image(image):
    if not isinstance(image, dict):
        raise SpecError("invalid_argument", "image")
    vals = []
    for k in ("width", "height", "channels", "maxval"):
        x = image.get(k)
        if isinstance(x, bool) or not isinstance(x, int):
            raise SpecError("invalid_argument", f"image.{k}")
        vals.append(x)
    w, h, ch, mx = vals
    px = image.get("pixels")
    if not (0 <= w <= 2 ** 31 - 1 and 0 <= h <= 2 ** 31 - 1) or ch not in (1, 3) \
            or not 1 <= mx <= 65535 or not isinstance(px, list) or len(px) != w * h * ch:
        raise SpecError("invalid_argument", "image")
    for s in px:
        if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s <= mx:
            raise SpecError("invalid_argument", "image sample")
    return w, h, ch, mx, px


# =======================================================================================
# Mathematics in mpmath: surfaces, normals, pattern heights, finite differences
# =======================================================================================

MP_DPS = 100
FD_H = mpmath.mpf(10) ** -24


def mp(x) -> mpmath.mpf:
    return mpmath.mpf(x)


def mp_surface(surface: str, params: dict) -> Callable:
    """P(uu, vv) as a real function (the parametrisation the spec's frames define)."""
    p = {**DEFAULTS[surface], **params}
    if surface == "plane":
        return lambda u, v: (u, v, mp(0))
    if surface == "sphere":
        r = mp(p["radius"])

        def sph(u, v):
            th = u * mpmath.pi / 360 - mpmath.pi / 2
            ph = v * mpmath.pi / 360
            return (r * mpmath.sin(ph) * mpmath.sin(th), r * mpmath.cos(ph),
                    r * mpmath.sin(ph) * mpmath.cos(th))
        return sph
    if surface == "parabola":
        R, H = mp(p["radius"]), mp(p["height"])
        return lambda u, v: (u, v, H * (1 - (u * u + v * v) / (R * R)))
    if surface == "cone":
        R, H = mp(p["radius"]), mp(p["height"])
        return lambda u, v: (u, v, H * (1 - mpmath.sqrt(u * u + v * v) / R))
    A, L = mp(p["amplitude"]), mp(p["wavelength"])
    return lambda u, v: (u, v, A / 2 * mp_wave(u * 32 / L))


def mp_wave(x):
    m = x - 32 * mpmath.floor(x / 32)
    if m < 16:
        return m * (16 - m) / 32
    return -(m - 16) * (32 - m) / 32


def _mp_cells(u, v):
    ku, kv = mpmath.floor(u / 32), mpmath.floor(v / 32)
    return u - 32 * ku - 16, v - 32 * kv - 16, int(ku) % 2, int(kv) % 2


def _mp_cap(s, t):
    q = 225 - s * s - t * t
    return mpmath.sqrt(q) - 10 if q > 100 else mp(0)


def mp_pattern_height(name: str) -> Callable:
    """b(uu, vv) of each pattern as a real function (dimples: its continuous form in the
    cell coordinates, evaluated by the caller at the lattice point)."""
    def ripple(u, v):
        return mp_wave(mpmath.sqrt(u * u + v * v) + 8)

    def cell_fn(f):
        def g(u, v):
            s, t, pu, pv = _mp_cells(u, v)
            return f(s, t, pu, pv)
        return g

    def ridge(s):
        d = 16 - abs(s)
        return (16 - d * d) / 8 if d < 4 else mp(0)

    def cheb(lo_hi):
        inner, outer, low, high = lo_hi

        def f(s, t, pu, pv):
            c = max(abs(s), abs(t))
            if c < inner:
                return mp(low)
            if c >= outer:
                return mp(high)
            return low + (c - inner) * (high - low) / (outer - inner)
        return f

    table = {
        "spheres": cell_fn(lambda s, t, pu, pv: _mp_cap(s, t)),
        "dots_and_dimples": cell_fn(lambda s, t, pu, pv: _mp_cap(s, t) if pu == pv else -_mp_cap(s, t)),
        "horizontal_wave": lambda u, v: mp_wave(v),
        "vertical_wave": lambda u, v: mp_wave(u),
        "ripple": ripple,
        "ripples": cell_fn(lambda s, t, pu, pv: mp_wave(4 * mpmath.sqrt(s * s + t * t) + 8) / 4),
        "mesh": cell_fn(lambda s, t, pu, pv: ridge(s) + ridge(t)),
        "waffle": cell_fn(cheb((8, 12, -2, 0))),
        "squares": cell_fn(cheb((10, 14, 2, 0))),
        "dimples": lambda s, t: (10 - mpmath.sqrt(225 - s * s - t * t)
                                 if 225 - s * s - t * t > 100 else mp(0)),
    }
    return table[name]


def fd_partial(f: Callable, u, v, axis: int, side: int = 0, h=FD_H):
    """Central (side 0) or one-sided (side -1 / +1) difference of a scalar or vector f."""
    def at(du, dv):
        return f(u + du, v + dv)
    h = h * max(1, abs(u if axis == 0 else v))      # a relative step for large coordinates
    step = (h, 0) if axis == 0 else (0, h)
    if side == 0:
        hi, lo, den = at(*step), at(-step[0], -step[1]), 2 * h
    elif side > 0:
        hi, lo, den = at(*step), at(0, 0), h
    else:
        hi, lo, den = at(0, 0), at(-step[0], -step[1]), h
    if isinstance(hi, tuple):
        return tuple((a - b) / den for a, b in zip(hi, lo))
    return (hi - lo) / den


def mp_cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def mp_dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def mp_unit(a):
    ln = mpmath.sqrt(mp_dot(a, a))
    return tuple(c / ln for c in a)


# orientation of (dP/duu, dP/dvv, outward n): +1 right-handed, -1 left-handed
HANDEDNESS = {"plane": 1, "sphere": -1, "parabola": 1, "cone": 1, "wave": 1}


def mp_outward_normal(P: Callable, sign: int) -> Callable:
    """n(u, v) = sign * unit(Pu x Pv), Pu and Pv by central differences."""
    def n(u, v):
        pu = fd_partial(P, u, v, 0, h=mp(10) ** -28)
        pv = fd_partial(P, u, v, 1, h=mp(10) ** -28)
        return tuple(sign * c for c in mp_unit(mp_cross(pu, pv)))
    return n


def mp_lecture_normal(P: Callable) -> Callable:
    """N(u, v) = Pu x Pv, unnormalised (the lecture's N)."""
    def n(u, v):
        return mp_cross(fd_partial(P, u, v, 0, h=mp(10) ** -28), fd_partial(P, u, v, 1, h=mp(10) ** -28))
    return n


def displaced_normal(P: Callable, B: Callable, dirn: Callable, u0, v0, shift: bool,
                     eps=1) -> tuple:
    """Q_u x Q_v at (u0, v0) for Q = P + eps*(B - B(u0, v0) if shift else B)*dirn, by
    central differences; dirn is the displacement direction field."""
    b0 = B(u0, v0) if shift else 0

    def Q(u, v):
        p = P(u, v)
        k = eps * (B(u, v) - b0)
        d = dirn(u, v)
        return tuple(p[i] + k * d[i] for i in range(3))
    return mp_cross(fd_partial(Q, u0, v0, 0, h=mp(10) ** -18), fd_partial(Q, u0, v0, 1, h=mp(10) ** -18))


def max_abs_diff(a, b) -> float:
    return float(max(abs(mp(x) - mp(y)) for x, y in zip(a, b)))


# =======================================================================================
# Checks: the pipeline's numbers against the mathematics
# =======================================================================================

def _close(got: float, want, tol: float) -> bool:
    return abs(mp(got) - want) <= tol * (1 + abs(want))


# cell() rounds fmod(w, 64) + 64 once (spec/bump.md#cell): a coordinate within half an
# ulp of 64 of a cell border may be evaluated at the border itself.
CELL_ROUNDING = mp(2) ** -47


def _border_sides(f, u0, v0, axis) -> list:
    """The one-sided derivatives at the cell border (a multiple of 32) nearest to the point
    along axis, if the point lies within CELL_ROUNDING of it; else nothing."""
    c = (u0, v0)[axis]
    border = mpmath.nint(c / 32) * 32
    if c == border or abs(c - border) > CELL_ROUNDING:
        return []
    at = (border, v0) if axis == 0 else (u0, border)
    h = mp(10) ** -40
    return [fd_partial(f, *at, axis, -1, h=h), fd_partial(f, *at, axis, +1, h=h)]


def check_pattern(name: str, uu: float, vv: float, got: dict, tol: float = 1e-9) -> list[str]:
    """b against the pattern's real height at (uu, vv); bu, bv against central differences
    of that height. At a crease (the one-sided differences disagree) the pipeline must
    give one of the one-sided derivatives; within cell()'s rounding of a cell border it may
    also give a one-sided derivative at that border. Dimples: the continuous depression at
    the lattice point (iu, iv) of the lecture's code."""
    problems = []
    with mpmath.workdps(MP_DPS):
        if name == "dimples":
            iu = c_remainder(c_trunc_int32(uu), 30) - 15
            iv = c_remainder(c_trunc_int32(vv), 30) - 15
            u0, v0 = mp(iu), mp(iv)
            f = mp_pattern_height("dimples")
        else:
            u0, v0 = mp(uu), mp(vv)
            f = mp_pattern_height(name)
        if not _close(got["b"], f(u0, v0), tol):
            problems.append(f"b {got['b']!r} vs {mpmath.nstr(f(u0, v0), 17)}")
        for axis, key in ((0, "bu"), (1, "bv")):
            central = fd_partial(f, u0, v0, axis)
            left = fd_partial(f, u0, v0, axis, -1, h=mp(10) ** -40)
            right = fd_partial(f, u0, v0, axis, +1, h=mp(10) ** -40)
            smooth = abs(left - right) < 1e-12
            border = [] if name == "dimples" else _border_sides(f, u0, v0, axis)
            if any(_close(got[key], d, 1e-6) for d in border):
                continue
            if smooth and not _close(got[key], central, tol):
                problems.append(f"{key} {got[key]!r} vs central difference {mpmath.nstr(central, 17)}")
            if not smooth and not (_close(got[key], left, 1e-6) or _close(got[key], right, 1e-6)):
                problems.append(f"{key} {got[key]!r} at a crease: one-sided {mpmath.nstr(left, 10)}, "
                                f"{mpmath.nstr(right, 10)}")
    return problems


def check_frame(surface: str, x: float, y: float, params: dict, got: dict,
                tol: float = 1e-9) -> list[str]:
    """A hit: P(uu, vv) is the point, du and dv are the partial derivatives of P (central
    differences), n is the outward unit normal, the lecture's tangents are what the
    errata say. A miss: the pixel is off the surface (up to rounding)."""
    problems = []
    p = {**DEFAULTS[surface], **params}
    with mpmath.workdps(MP_DPS):
        P = mp_surface(surface, params)
        if not got["hit"]:
            if surface in ("sphere", "parabola", "cone"):
                r = mp(p["radius"])
                if mp(x) ** 2 + mp(y) ** 2 < r * r * (1 - mp(10) ** -12):
                    problems.append("miss inside the disc")
            elif surface in ("plane", "wave"):
                problems.append("plane and wave never miss")
            return problems
        u, v = mp(got["uu"]), mp(got["vv"])
        pole = surface == "sphere" and got["point"][0] == 0 and got["point"][2] == 0
        apex = surface == "cone" and got["point"][0] == 0 and got["point"][1] == 0
        want_point = P(u, v)
        scale = mp(p.get("radius", 1)) if surface == "sphere" else 1
        for k in range(3):
            if abs(mp(got["point"][k]) - want_point[k]) > tol * (scale + abs(want_point[k])):
                problems.append(f"point[{k}] {got['point'][k]!r} vs P(uu, vv) {mpmath.nstr(want_point[k], 17)}")
        if not pole and not apex:
            pu = fd_partial(P, u, v, 0)
            pv = fd_partial(P, u, v, 1)
            n = tuple(HANDEDNESS[surface] * c for c in mp_unit(mp_cross(pu, pv)))
            for name, want in (("du", pu), ("dv", pv), ("n", n)):
                for k in range(3):
                    if not _close(got[name][k], want[k], tol):
                        problems.append(f"{name}[{k}] {got[name][k]!r} vs {mpmath.nstr(want[k], 17)}")
            if surface == "sphere":
                ldu = tuple(-c for c in mp_unit(pu))
                ldv = mp_unit(pv)
                for name, want in (("lecture_du", ldu), ("lecture_dv", ldv)):
                    for k in range(3):
                        if not _close(got[name][k], want[k], tol):
                            problems.append(f"{name}[{k}] {got[name][k]!r} vs {mpmath.nstr(want[k], 17)}")
    return problems


def _mp_b(pattern_name: str) -> Callable:
    if pattern_name == "dimples":
        raise ValueError("dimples is piecewise constant in (uu, vv): use a continuous pattern")
    return mp_pattern_height(pattern_name)


def displaced_unit_normal(surface: str, params: dict, pattern_name: str, u0, v0, eps,
                          shift: bool) -> tuple:
    """Unit outward normal of Q = P + eps * (B or B - B(u0, v0)) * n, at (u0, v0)."""
    P = mp_surface(surface, params)
    sign = HANDEDNESS[surface]
    nfield = mp_outward_normal(P, sign)
    q = displaced_normal(P, _mp_b(pattern_name), nfield, mp(u0), mp(v0), shift, eps)
    return tuple(sign * c for c in mp_unit(q))


def check_apply(surface: str, params: dict, pattern_name: str, x: float, y: float,
                eps: float = 2.0 ** -20) -> dict:
    """bump.apply and the unit form of bump.blinn_normal on the frame at pixel (x, y)
    with the pattern's (eps*bu, eps*bv), against the finite-difference normal of the
    displaced surface P + eps*B*n (no shift: the O(eps^2) agreement the convention
    predicts) and of P + (B - B0)*n with eps = 1 (exact agreement). Returns the errors;
    `flip` is what the opposite sign convention would have given, for contrast."""
    fr = frame(surface, x, y, params)
    pt = pattern(pattern_name, fr["uu"], fr["vv"])
    out = {}
    with mpmath.workdps(MP_DPS):
        for label, e, shift in (("small", eps, False), ("exact", 1.0, True)):
            bu, bv = f_mul(e, pt["bu"]), f_mul(e, pt["bv"])
            truth = displaced_unit_normal(surface, params, pattern_name, fr["uu"], fr["vv"], e, shift)
            got = apply(fr["n"], fr["du"], fr["dv"], bu, bv)
            flip = apply(fr["n"], fr["du"], fr["dv"], -bu, -bv)
            if HANDEDNESS[surface] > 0:
                bl = blinn_normal(fr["du"], fr["dv"], bu, bv, "unit")
            else:   # Blinn measures B along Pu x Pv: swap the parameters on a left-handed frame
                bl = blinn_normal(fr["dv"], fr["du"], bv, bu, "unit")
            with mpmath.workdps(MP_DPS):
                bl_unit = mp_unit(tuple(mp(c) for c in bl["n_prime"]))
            out[label] = {"apply": max_abs_diff(got, truth), "blinn_unit": max_abs_diff(bl_unit, truth),
                          "flipped": max_abs_diff(flip, truth),
                          "change": max_abs_diff(fr["n"], truth)}
    return out


def check_exact_normal(surface: str, params: dict, pattern_name: str, uu: float, vv: float,
                       got_n_prime, args: dict) -> float:
    """N' of bump.exact_normal against Q_u x Q_v of Q = P + B*N (N = Pu x Pv, nothing
    dropped), by central differences; relative error."""
    with mpmath.workdps(MP_DPS):
        P = mp_surface(surface, params)
        B = _mp_b(pattern_name)
        q = displaced_normal(P, B, mp_lecture_normal(P), mp(uu), mp(vv), False, 1)
        size = max(abs(c) for c in q)
        return float(max(abs(mp(g) - w) for g, w in zip(got_n_prime, q)) / (1 + size))


def lecture_normal_partials(surface: str, params: dict, uu: float, vv: float) -> tuple:
    """(Nu, Nv) of the lecture's N = Pu x Pv, by central differences, rounded to doubles."""
    with mpmath.workdps(MP_DPS):
        N = mp_lecture_normal(mp_surface(surface, params))
        nu = fd_partial(N, mp(uu), mp(vv), 0, h=mp(10) ** -18)
        nv = fd_partial(N, mp(uu), mp(vv), 1, h=mp(10) ** -18)
        return (tuple(rn(mpf_to_fraction(c)) for c in nu), tuple(rn(mpf_to_fraction(c)) for c in nv))


def mp_to_double(x) -> float:
    return rn(mpf_to_fraction(mp(x)))


# =======================================================================================
# JSON front end: decode a case's args as spec/numerics.md says, run the pipeline
# =======================================================================================

def _num(v: Any, what: str) -> float:
    return A.number(v, what)


def _get(args: Any, name: str) -> Any:
    return A.get(args, name)


def _vec(args, name):
    return A.numbers(A.get(args, name), 3, name)


def _int(args, name):
    return A.integer(A.get(args, name), name)


def _str(args, name):
    return A.string(A.get(args, name), name)


SPEC_OPS = ("bump.blinn_normal", "bump.exact_normal", "bump.frame", "bump.pattern", "bump.apply",
            "bump.image_gradient")


def spec_call(op: str, args: Any) -> tuple[str, Any]:
    """The entry point of every area's oracle (cgspec.oracle.spec_call): ("result", value) or
    ("error", code), what a conforming implementation replies."""
    try:
        return "result", call(op, args)
    except SpecError as e:
        return "error", e.code


def call(op: str, args: dict) -> Any:
    """The expected reply of one case: a JSON-ready value, or SpecError(code)."""
    if op == "bump.blinn_normal":
        r = blinn_normal(_vec(args, "pu"), _vec(args, "pv"), _num(_get(args, "bu"), "bu"),
                         _num(_get(args, "bv"), "bv"), _str(args, "form"))
    elif op == "bump.exact_normal":
        r = exact_normal(_vec(args, "pu"), _vec(args, "pv"), _vec(args, "nu"), _vec(args, "nv"),
                         _num(_get(args, "b"), "b"), _num(_get(args, "bu"), "bu"),
                         _num(_get(args, "bv"), "bv"))
    elif op == "bump.frame":
        surface = _str(args, "surface")
        _need_enum(surface, SURFACES, "surface")
        x, y = _num(_get(args, "x"), "x"), _num(_get(args, "y"), "y")
        params = _get(args, "params")
        if not isinstance(params, dict):
            raise SpecError("invalid_argument", "params")
        p = {k: _num(params[k], k) for k in DEFAULTS[surface] if k in params}
        r = frame(surface, x, y, p)
    elif op == "bump.pattern":
        r = pattern(_str(args, "name"), _num(_get(args, "uu"), "uu"), _num(_get(args, "vv"), "vv"))
    elif op == "bump.apply":
        form = _str(args, "form") if isinstance(args, dict) and "form" in args else "spec"
        fn = {"spec": apply, "lecture": apply_lecture}.get(form)
        vecs = (_vec(args, "n"), _vec(args, "du"), _vec(args, "dv"))
        nums = (_num(_get(args, "bu"), "bu"), _num(_get(args, "bv"), "bv"))
        if fn is None:
            raise SpecError("invalid_argument", "form")
        r = fn(*vecs, *nums)
    elif op == "bump.image_gradient":
        r = image_gradient(_get(args, "image"), _int(args, "u"), _int(args, "v"),
                           _num(_get(args, "scale"), "scale"), _str(args, "edge"))
    else:
        raise KeyError(op)
    return _json(r)


def _json(v: Any) -> Any:
    if isinstance(v, dict):
        return {k: _json(x) for k, x in v.items()}
    if isinstance(v, (tuple, list)):
        return [_json(x) for x in v]
    return v
