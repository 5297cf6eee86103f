"""Blinn bump mapping: spec/bump.md, one function per section, in the spec's operation order.

Convention (spec/bump.md#convention): B is a height along the OUTWARD unit normal,
bu = dB/duu, bv = dB/dvv; a frame's du, dv are the partial derivatives dP/duu, dP/dvv
themselves (not normalized, not negated). Every value is an IEEE binary64; every
formula is evaluated exactly as written, left to right, no fused multiply-add.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional

from .errors import degenerate, invalid, out_of_range
from .numerics import INT32_MAX, INT32_MIN, all_finite, c_rem, clamp, floor_mod, trunc_int32
from .texture import Image, check_image
from .vec3 import Vec3, cross, dot

PI = 3.141592653589793          # the double nearest pi (0x400921FB54442D18)
H = PI / 2.0                    # exact: halving a double
K = PI / 360.0                  # d(theta)/d(uu) = d(phi)/d(vv) of the lecture's sphere

FORMS = ("lecture", "unit")
SURFACES = ("plane", "sphere", "parabola", "cone", "wave")
PATTERNS = ("dimples", "spheres", "horizontal_wave", "vertical_wave", "ripple", "ripples",
            "mesh", "waffle", "squares", "dots_and_dimples")
EDGES = ("clamp", "wrap")

# Size parameters must lie in [SIZE_MIN, SIZE_MAX] (|value| for heights): inside that
# range no pinned intermediate of a frame can overflow and r*r is a normal double.
SIZE_MIN = 2.0 ** -60
SIZE_MAX = 2.0 ** 60

PARAM_DEFAULTS = {
    "plane": {},
    "sphere": {"radius": 280.0},
    "parabola": {"radius": 280.0, "height": 140.0},
    "cone": {"radius": 280.0, "height": 280.0},
    "wave": {"amplitude": 20.0, "wavelength": 128.0},
}


# spec/bump.md#vectors, #overflow ----------------------------------------------------------

def fin(v: Vec3, what: str) -> Vec3:
    """An intermediate that is +-inf or NaN is out_of_range (spec/bump.md#overflow)."""
    if not all_finite(*v):
        raise out_of_range(f"{what} overflows binary64")
    return v


def fin1(x: float, what: str) -> float:
    if not math.isfinite(x):
        raise out_of_range(f"{what} overflows binary64")
    return x


def length(v: Vec3, what: str) -> float:
    """sqrt(dot(v, v)): out_of_range if the square overflows, degenerate if it is 0."""
    l2 = dot(v, v)
    if math.isinf(l2):
        raise out_of_range(f"|{what}|^2 overflows binary64")
    ln = math.sqrt(l2)
    if ln == 0.0:
        raise degenerate(f"{what} has zero length")
    return ln


def unit(v: Vec3, what: str) -> Vec3:
    """v / |v|: three divisions (never a multiplication by 1/|v|)."""
    ln = length(v, what)
    return (v[0] / ln, v[1] / ln, v[2] / ln)


def _neg(v: Vec3) -> Vec3:
    # The lecture's -1*Norm(v): the same bits as negation (zeros flip sign).
    return (-v[0], -v[1], -v[2])


def _check_vec(v: Vec3, name: str) -> None:
    if not all_finite(*v):
        raise invalid(f"{name} has a non-finite component")


def _check_num(x: float, name: str) -> None:
    if not math.isfinite(x):
        raise invalid(f"{name} must be finite")


# spec/bump.md#blinn-normal --------------------------------------------------------------

@dataclass
class BlinnNormal:
    n: Vec3
    a: Vec3
    b: Vec3
    d: Vec3
    n_prime: Vec3
    n_len: float


def blinn_normal(pu: Vec3, pv: Vec3, bu: float, bv: float, form: str) -> BlinnNormal:
    _check_vec(pu, "pu")
    _check_vec(pv, "pv")
    _check_num(bu, "bu")
    _check_num(bv, "bv")
    if form not in FORMS:
        raise invalid("form must be lecture or unit")
    n = fin(cross(pu, pv), "N")
    n_len = length(n, "N = Pu x Pv")         # both forms: the same domain for every op
    a = fin(cross(n, pv), "A")
    b = fin(cross(n, pu), "B")
    d = fin((bu * a[0] - bv * b[0], bu * a[1] - bv * b[1], bu * a[2] - bv * b[2]), "D")
    if form == "unit":
        # Blinn 1978 displaces along N/|N|: the dropped-term derivation then divides D by |N|.
        d = (d[0] / n_len, d[1] / n_len, d[2] / n_len)
    n_prime = fin((n[0] + d[0], n[1] + d[1], n[2] + d[2]), "N'")
    return BlinnNormal(n, a, b, d, n_prime, n_len)


# spec/bump.md#exact-normal --------------------------------------------------------------

@dataclass
class ExactNormal:
    n: Vec3
    pu_prime: Vec3
    pv_prime: Vec3
    n_prime: Vec3


def exact_normal(pu: Vec3, pv: Vec3, nu: Vec3, nv: Vec3, b: float, bu: float,
                 bv: float) -> ExactNormal:
    for v, name in ((pu, "pu"), (pv, "pv"), (nu, "nu"), (nv, "nv")):
        _check_vec(v, name)
    for x, name in ((b, "b"), (bu, "bu"), (bv, "bv")):
        _check_num(x, name)
    n = fin(cross(pu, pv), "N")
    length(n, "N = Pu x Pv")                  # same domain as blinn_normal
    # P'u = Pu + Bu N + B Nu, P'v = Pv + Bv N + B Nv: no term dropped.
    pu_p = fin(tuple((pu[k] + bu * n[k]) + b * nu[k] for k in range(3)), "P'u")
    pv_p = fin(tuple((pv[k] + bv * n[k]) + b * nv[k] for k in range(3)), "P'v")
    n_p = fin(cross(pu_p, pv_p), "N'")
    return ExactNormal(n, pu_p, pv_p, n_p)


# spec/bump.md#frame ---------------------------------------------------------------------

@dataclass
class Frame:
    hit: bool
    point: Optional[Vec3] = None
    n: Optional[Vec3] = None
    du: Optional[Vec3] = None
    dv: Optional[Vec3] = None
    uu: Optional[float] = None
    vv: Optional[float] = None
    lecture_du: Optional[Vec3] = None
    lecture_dv: Optional[Vec3] = None


MISS = Frame(False)


def _params(surface: str, params: dict[str, Any]) -> dict[str, float]:
    """Defaults filled in; finite numbers in the size range (spec/bump.md#frame-params)."""
    out = {key: params.get(key, default) for key, default in PARAM_DEFAULTS[surface].items()}
    for key, val in out.items():                  # every invalid_argument check first
        if not math.isfinite(val):
            raise invalid(f"params.{key} must be finite")
    for key, val in out.items():
        if key in ("radius", "wavelength"):
            if not SIZE_MIN <= val <= SIZE_MAX:
                raise out_of_range(f"params.{key} must be in [2^-60, 2^60]")
        elif not -SIZE_MAX <= val <= SIZE_MAX:
            raise out_of_range(f"|params.{key}| must be at most 2^60")
    return out


def frame(surface: str, x: float, y: float, params: dict[str, Any]) -> Frame:
    if surface not in SURFACES:
        raise invalid(f"unknown surface {surface!r}")
    _check_num(x, "x")
    _check_num(y, "y")
    p = _params(surface, params)
    if surface == "plane":
        return plane_frame(x, y)
    if surface == "sphere":
        return sphere_frame(x, y, p["radius"])
    if surface == "parabola":
        return parabola_frame(x, y, p["radius"], p["height"])
    if surface == "cone":
        return cone_frame(x, y, p["radius"], p["height"])
    return wave_frame(x, y, p["amplitude"], p["wavelength"])


def plane_frame(x: float, y: float) -> Frame:
    # Slide "Bump Map - Plane": N = (0,0,1), Du = (-1,0,0), Dv = (0,1,0), uu = x, vv = y.
    return Frame(True, (x, y, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0),
                 x, y, (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0))


def lecture_tangent(v: Vec3) -> Optional[Vec3]:
    """-1*Norm(v) of the lecture's sphere code; null where v has zero length (the poles)."""
    l2 = dot(v, v)
    ln = math.sqrt(l2)
    if ln == 0.0:
        return None
    return _neg((v[0] / ln, v[1] / ln, v[2] / ln))


def sphere_frame(x: float, y: float, r: float) -> Frame:
    # Slide "Bump Map Code - Big Sphere".
    d = (r * r - y * y) - x * x               # radius*radius - y*y - x*x, left to right
    if d < 0.0:
        return MISS
    z = math.sqrt(d)                          # d is never -0.0, so z is +0.0 on the rim
    point = (x, y, z)
    n = unit(point, "(x, y, z)")
    # du = dP/duu = (z, 0, -x) * pi/360; dv = dP/dvv = (xy/s, -s, yz/s) * pi/360.
    du = (z * K, 0.0, (-x) * K)
    s = math.sqrt(x * x + z * z)
    if s == 0.0:                              # a pole: theta is taken as 0 (below)
        dv = (0.0, 0.0, y * K)
    else:
        dv = (((x * y) / s) * K, (-s) * K, ((y * z) / s) * K)
    c = clamp(y / r, -1.0, 1.0)               # unreachable on a hit (spec), kept as a guard
    vv = (math.acos(c) * 360.0) / PI
    if z == 0.0:                              # the rim: x/z would be +-inf or 0/0
        theta = H if x > 0.0 else (-H if x < 0.0 else 0.0)
    else:
        theta = math.atan(x / z)
    uu = ((H + theta) * 360.0) / PI
    lecture_du = lecture_tangent((z, 0.0, -x))
    lecture_dv = lecture_tangent((-(x * y), x * x + z * z, -(y * z)))
    return Frame(True, point, n, du, dv, uu, vv, lecture_du, lecture_dv)


def height_field_frame(x: float, y: float, z: float, hx: float, hy: float) -> Frame:
    """P(uu, vv) = (uu, vv, h(uu, vv)) with uu = x, vv = y: right-handed, n toward +z."""
    n = unit((-hx, -hy, 1.0), "(-hx, -hy, 1)")
    return Frame(True, (x, y, z), n, (1.0, 0.0, hx), (0.0, 1.0, hy), x, y, None, None)


def parabola_frame(x: float, y: float, radius: float, height: float) -> Frame:
    rr = radius * radius
    d2 = x * x + y * y
    if not d2 <= rr:                          # also a d2 that overflowed to +inf
        return MISS
    q = d2 / rr
    z = height * (1.0 - q)
    c = (2.0 * height) / rr
    return height_field_frame(x, y, z, -(c * x), -(c * y))


def cone_frame(x: float, y: float, radius: float, height: float) -> Frame:
    rr = radius * radius
    d2 = x * x + y * y
    if not d2 <= rr:
        return MISS
    rho = math.sqrt(d2)
    m = height / radius
    z = height - m * rho
    if rho == 0.0:                            # the apex has no tangent plane: take the axis
        return height_field_frame(x, y, z, 0.0, 0.0)
    return height_field_frame(x, y, z, -((m * x) / rho), -((m * y) / rho))


def wave_frame(x: float, y: float, amplitude: float, wavelength: float) -> Frame:
    k = 32.0 / wavelength
    a = fin1(x * k, "x * k")
    w, g = wave(a)
    z = (amplitude * w) / 2.0
    hx = ((amplitude * g) * k) / 2.0
    return height_field_frame(x, y, z, hx, 0.0)


# spec/bump.md#pattern -------------------------------------------------------------------

@dataclass
class Bump:
    b: float
    bu: float
    bv: float


FLAT = Bump(0.0, 0.0, 0.0)


def cell(w: float) -> tuple[float, int]:
    """(m, odd): w = 32*k + m with 0 <= m < 32, odd = k mod 2 (spec/bump.md#cell)."""
    m2 = math.fmod(w, 64.0)                   # exact, the sign of w
    if m2 < 0.0:
        m2 = m2 + 64.0                        # one rounding; may land on 64.0
    if m2 == 64.0:
        m2 = 0.0
    if m2 >= 32.0:
        return m2 - 32.0, 1                   # exact (Sterbenz)
    if m2 == 0.0:
        m2 = 0.0                              # -0.0 becomes +0.0
    return m2, 0


def wave(x: float) -> tuple[float, float]:
    """The parabolic sine W(x) of period 32, amplitude 2, and W'(x)."""
    m, _ = cell(x)
    if m < 16.0:
        return (m * (16.0 - m)) / 32.0, (8.0 - m) / 16.0
    n = m - 16.0                              # exact
    return 0.0 - (n * (16.0 - n)) / 32.0, (n - 8.0) / 16.0


def cap(s: float, t: float) -> Bump:
    """A spherical cap of radius 15, 5 high, rim where 225 - s^2 - t^2 = 100."""
    q = (225.0 - s * s) - t * t
    if q > 100.0:
        r = math.sqrt(q)
        return Bump(r - 10.0, (-s) / r, (-t) / r)
    return FLAT


def cup(s: float, t: float) -> Bump:
    """The cap upside down: a dimple 5 deep with continuous coordinates."""
    q = (225.0 - s * s) - t * t
    if q > 100.0:
        r = math.sqrt(q)
        return Bump(10.0 - r, s / r, t / r)
    return FLAT


def ridge(s: float) -> tuple[float, float]:
    """A rounded ridge 2 high and 8 wide along the cell border |s| = 16."""
    d = 16.0 - abs(s)
    if d < 4.0:
        g = d / 4.0 if s > 0.0 else (0.0 - d) / 4.0
        return (16.0 - d * d) / 8.0, g
    return 0.0, 0.0


def ring_gradient(g: float, s: float, t: float, rho: float) -> tuple[float, float]:
    if rho == 0.0:                            # the centre of the rings: no direction
        return 0.0, 0.0
    return (g * s) / rho, (g * t) / rho


def dimples(uu: float, vv: float) -> Bump:
    # Slide "Bump Map Code - Dimples", with C's (int) cast and C's %.
    iu = c_rem(trunc_int32(uu), 30) - 15
    iv = c_rem(trunc_int32(vv), 30) - 15
    r2 = (225.0 - float(iu) * iu) - float(iv) * iv
    if r2 > 100.0:
        root = math.sqrt(r2)
        # The lecture's Bu = iu/sqrt(r2) is the gradient of b = 10 - sqrt(r2): a depression.
        return Bump(10.0 - root, float(iu) / root, float(iv) / root)
    return FLAT


def pattern(name: str, uu: float, vv: float) -> Bump:
    if name not in PATTERNS:
        raise invalid(f"unknown pattern {name!r}")
    if math.isnan(uu) or math.isnan(vv):
        raise invalid("uu and vv must not be NaN")
    if name == "dimples":
        return dimples(uu, vv)                # trunc_int32: infinities are out_of_range
    _check_num(uu, "uu")
    _check_num(vv, "vv")
    if name == "horizontal_wave":
        w, g = wave(vv)
        return Bump(w, 0.0, g)
    if name == "vertical_wave":
        w, g = wave(uu)
        return Bump(w, g, 0.0)
    if name == "ripple":
        r2 = fin1(uu * uu + vv * vv, "uu^2 + vv^2")
        rho = math.sqrt(r2)
        w, g = wave(rho + 8.0)             # a crest at the centre: smooth there
        return Bump(w, *ring_gradient(g, uu, vv, rho))
    mu, odd_u = cell(uu)
    mv, odd_v = cell(vv)
    s = mu - 16.0
    t = mv - 16.0
    if name == "spheres":
        return cap(s, t)
    if name == "dots_and_dimples":
        return cap(s, t) if odd_u == odd_v else cup(s, t)
    if name == "ripples":
        rho = math.sqrt(s * s + t * t)
        w, g = wave(4.0 * rho + 8.0)
        return Bump(w / 4.0, *ring_gradient(g, s, t, rho))
    if name == "mesh":
        hs, gs = ridge(s)
        ht, gt = ridge(t)
        return Bump(hs + ht, gs, gt)
    if name == "waffle":
        return waffle(s, t)
    return squares(s, t)


def _dominant(s: float, t: float) -> tuple[float, bool, float]:
    """(c, along_u, side): c = max(|s|, |t|), a tie going to u; side the signed coordinate."""
    a_s = abs(s)
    a_t = abs(t)
    if a_s >= a_t:
        return a_s, True, s
    return a_t, False, t


def _axis(along_u: bool, g: float) -> tuple[float, float]:
    return (g, 0.0) if along_u else (0.0, g)


def waffle(s: float, t: float) -> Bump:
    """Square pockets 2 deep: flat floor c < 8, bevel 8 <= c < 12, flat grid c >= 12."""
    c, along_u, side = _dominant(s, t)
    if c < 8.0:
        return Bump(-2.0, 0.0, 0.0)
    if c < 12.0:
        return Bump((c - 12.0) / 2.0, *_axis(along_u, 0.5 if side > 0.0 else -0.5))
    return FLAT


def squares(s: float, t: float) -> Bump:
    """Raised square tiles 2 high: top c < 10, bevel 10 <= c < 14, grout c >= 14."""
    c, along_u, side = _dominant(s, t)
    if c < 10.0:
        return Bump(2.0, 0.0, 0.0)
    if c < 14.0:
        return Bump((14.0 - c) / 2.0, *_axis(along_u, -0.5 if side > 0.0 else 0.5))
    return FLAT


# spec/bump.md#apply ---------------------------------------------------------------------

def apply(n: Vec3, du: Vec3, dv: Vec3, bu: float, bv: float) -> Vec3:
    _check_vec(n, "n")
    _check_vec(du, "du")
    _check_vec(dv, "dv")
    _check_num(bu, "bu")
    _check_num(bv, "bv")
    m = unit(n, "n")
    c = fin(cross(du, dv), "du x dv")
    t = fin1(dot(m, c), "n . (du x dv)")
    if t == 0.0:
        raise degenerate("du, dv and n span no volume")
    a = fin(cross(m, dv), "n x dv")
    b = fin(cross(m, du), "n x du")
    # Blinn's unit form divided by |N|, with the signed n.(du x dv) in place of |du x dv|
    # so that a left-handed frame (the lecture's sphere) still raises along n.
    d = fin(tuple((bu * a[k] - bv * b[k]) / t for k in range(3)), "D")
    p = fin((m[0] + d[0], m[1] + d[1], m[2] + d[2]), "n + D")
    return unit(p, "n + D")


APPLY_FORMS = ("spec", "lecture")


# spec/bump.md#apply-lecture -------------------------------------------------------------

def apply_lecture(n: Vec3, du: Vec3, dv: Vec3, bu: float, bv: float) -> Vec3:
    """The slides' own N' = N + Bu Du - Bv Dv, on the vectors as given, not normalised."""
    _check_vec(n, "n")
    _check_vec(du, "du")
    _check_vec(dv, "dv")
    _check_num(bu, "bu")
    _check_num(bv, "bv")
    d = fin(tuple(bu * du[k] - bv * dv[k] for k in range(3)), "D")
    return fin((n[0] + d[0], n[1] + d[1], n[2] + d[2]), "N + D")


# spec/bump.md#image-gradient ------------------------------------------------------------

@dataclass
class ImageGradient:
    b: float
    bu: float
    bv: float


def _edge_index(i: int, size: int, edge: str) -> int:
    if edge == "wrap":
        return floor_mod(i, size)
    return 0 if i < 0 else (size - 1 if i > size - 1 else i)


def image_gradient(image: Image, u: int, v: int, scale: float, edge: str) -> ImageGradient:
    check_image(image)                        # u, v: int64 integers, checked by the wire
    _check_num(scale, "scale")
    if edge not in EDGES:
        raise invalid("edge must be clamp or wrap")
    for val, name in ((u, "u"), (v, "v")):
        if not INT32_MIN <= val <= INT32_MAX:
            raise out_of_range(f"{name} is outside int32")
    if image.width == 0 or image.height == 0:
        raise degenerate("an empty image has no height to sample")
    return sample_gradient(image, u, v, scale, edge)


def sample_gradient(image: Image, u: int, v: int, scale: float, edge: str) -> ImageGradient:
    """image_gradient after its checks, for a caller that validated the image, scale and edge
    once and passes int32 u, v (spec/render.md#pixel)."""
    w, h, ch = image.width, image.height, image.channels
    big_g = ch * image.maxval                 # the gray value of white

    def gray(i: int, j: int) -> int:
        # j counts rows up from the bottom (v up, like the plane's vv = y).
        col = _edge_index(i, w, edge)
        row = (h - 1) - _edge_index(j, h, edge)
        base = (row * w + col) * ch
        return sum(image.pixels[base:base + ch])

    d_u = gray(u + 1, v) - gray(u - 1, v)     # exact integers
    d_v = gray(u, v + 1) - gray(u, v - 1)
    b = (float(gray(u, v)) / float(big_g)) * scale
    bu = (float(d_u) / float(2 * big_g)) * scale
    bv = (float(d_v) / float(2 * big_g)) * scale
    return ImageGradient(b, bu, bv)
