"""Texture-coordinate mappings: spec/texture.md sections plane-basis, plane-coords,
triangle and sphere, one function each, in the spec's operation order."""

from __future__ import annotations

import math

from . import vec3
from .errors import invalid, out_of_range, degenerate
from .numerics import all_finite, clamp, trunc_int32
from .texture import check_dim
from .vec3 import Vec3

PI = 3.141592653589793
PI_2 = PI / 2           # exact: halving only moves the exponent
TWO_PI = 2 * PI         # exact
SIN2_MIN = 1e-12
ORTHO_TOL = 1e-9
SPHERE_TOL = 1e-9
MIN_NORMAL = 2.2250738585072014e-308   # 2^-1022: below it a square has too few bits to normalise
VARIANTS = ("lecture", "atan2")

Point2 = tuple[float, float]


def _require_finite(name: str, *values: float) -> None:
    if not all_finite(*values):
        raise invalid(f"{name} has a non-finite component")


# spec/texture.md#plane-basis

def plane_basis(n: Vec3, p0: Vec3, p1: Vec3) -> dict:
    _require_finite("n", *n)
    _require_finite("p0", *p0)
    _require_finite("p1", *p1)
    nn = vec3.dot(n, n)
    d = vec3.sub(p1, p0)
    dd = vec3.dot(d, d)
    if not all_finite(nn, *d, dd):
        raise out_of_range("|n|^2, p1 - p0 or |p1 - p0|^2 overflows binary64")
    if nn < MIN_NORMAL:                # also the zero test
        raise degenerate("zero (or subnormal-length) normal")
    if dd < MIN_NORMAL:
        raise degenerate("p1 = p0 (or closer than 1.5e-154)")
    big_n = vec3.div(n, math.sqrt(nn))
    k = vec3.dot(d, big_n)
    # Project p1 - p0 onto the plane (Gram-Schmidt) so u is perpendicular to N even
    # when the two points do not lie exactly in the plane.
    w = (d[0] - k * big_n[0], d[1] - k * big_n[1], d[2] - k * big_n[2])
    # Project again: one pass leaves ~eps/sin(angle) along N; twice is enough.
    k2 = vec3.dot(w, big_n)
    w = (w[0] - k2 * big_n[0], w[1] - k2 * big_n[1], w[2] - k2 * big_n[2])
    ww = vec3.dot(w, w)
    if ww <= SIN2_MIN * dd or ww < MIN_NORMAL:   # squared sine of the angle between d and N
        raise degenerate("p1 - p0 is parallel to the normal")
    u = vec3.div(w, math.sqrt(ww))
    v = vec3.cross(big_n, u)           # not renormalised: unit to rounding already
    return {"u": u, "v": v, "n": big_n}


# spec/texture.md#plane-coords

def plane_coords(p: Vec3, p0: Vec3, u: Vec3, v: Vec3) -> tuple[float, float]:
    for name, x in (("p", p), ("p0", p0), ("u", u), ("v", v)):
        _require_finite(name, *x)
    d = vec3.sub(p, p0)
    if not all_finite(*d):
        raise out_of_range("p - p0 overflows binary64")
    uu = vec3.dot(u, u)
    vv = vec3.dot(v, v)
    uv = vec3.dot(u, v)
    # Written as not(<=) so an overflowing uu (inf) is a bad basis, not out_of_range.
    if not (abs(uu - 1.0) <= ORTHO_TOL and abs(vv - 1.0) <= ORTHO_TOL and abs(uv) <= ORTHO_TOL):
        raise degenerate("u, v are not an orthonormal basis")
    a = vec3.dot(d, u)                 # drops the normal component: off-plane P projects
    b = vec3.dot(d, v)
    if not all_finite(a, b):
        raise out_of_range("a plane coordinate overflows binary64")
    return (a, b)


# spec/texture.md#triangle

def triangle(a: Vec3, b: Vec3, c: Vec3, p: Vec3, ta: Point2, tb: Point2, tc: Point2) -> dict:
    for name, x in (("a", a), ("b", b), ("c", c), ("p", p), ("ta", ta), ("tb", tb), ("tc", tc)):
        _require_finite(name, *x)
    v0 = vec3.sub(b, a)
    v1 = vec3.sub(c, a)
    v2 = vec3.sub(p, a)
    d00 = vec3.dot(v0, v0)
    d01 = vec3.dot(v0, v1)
    d11 = vec3.dot(v1, v1)
    d20 = vec3.dot(v2, v0)
    d21 = vec3.dot(v2, v1)
    m = d00 * d11
    q = d01 * d01
    denom = m - q                      # |v0 x v1|^2 (Lagrange's identity)
    if not all_finite(*v0, *v1, *v2, d00, d01, d11, d20, d21, m, q, denom):
        raise out_of_range("a triangle intermediate overflows binary64")
    if denom <= SIN2_MIN * m or denom < MIN_NORMAL:   # squared sine of the angle at A
        raise degenerate("zero-area triangle")
    # pbrt-style b0, b1, b2 = weights of A, B, C (the spec's alpha, beta, gamma)
    b1 = (d11 * d20 - d01 * d21) / denom
    b2 = (d00 * d21 - d01 * d20) / denom
    b0 = (1.0 - b1) - b2
    s = (b0 * ta[0] + b1 * tb[0]) + b2 * tc[0]
    t = (b0 * ta[1] + b1 * tb[1]) + b2 * tc[1]
    if not all_finite(b0, b1, b2, s, t):
        raise out_of_range("a barycentric coordinate or uv overflows binary64")
    inside = b0 >= 0 and b1 >= 0 and b2 >= 0     # closed triangle; -0.0 >= 0 holds
    return {"bary": (b0, b1, b2), "uv": (s, t), "inside": inside}


# spec/texture.md#sphere

def sphere(center: Vec3, radius: float, point: Vec3, width: int, height: int, variant: str) -> tuple[int, int]:
    _require_finite("center", *center)
    _require_finite("radius", radius)
    _require_finite("point", *point)
    check_dim(width, "width")
    check_dim(height, "height")
    if variant not in VARIANTS:
        raise invalid("variant must be lecture or atan2")
    dx, dy, dz = vec3.sub(point, center)
    s = vec3.dot((dx, dy, dz), (dx, dy, dz))
    if not all_finite(dx, dy, dz, s):
        raise out_of_range("point - center or its square overflows binary64")
    if not radius > 0:
        raise degenerate("radius must be positive")
    if s < MIN_NORMAL:
        raise degenerate("point too close to the centre for the tolerance test")
    dist = math.sqrt(s)
    if not abs(dist - radius) <= SPHERE_TOL * radius:
        raise degenerate("point is not on the sphere")
    if dx == 0:
        dx = 0.0                       # -0.0 -> +0.0: the atan2 seam belongs to +pi
    ratio = clamp(dy / radius, -1.0, 1.0)   # acos is NaN past +-1
    phi = math.acos(ratio)
    if variant == "lecture":
        if dz != 0:
            # IEEE division: a tiny dz gives +-inf, and atan(+-inf) = +-pi/2. Python
            # raises on float division by zero only, which dz != 0 rules out.
            theta = math.atan(dx / dz)
        elif dx > 0:
            theta = PI_2               # the lecture's `else phi = 0` bug, fixed
        elif dx < 0:
            theta = -PI_2
        else:
            theta = 0.0
        vr = (phi * height) / PI
        hr = ((theta + PI_2) * width) / PI
    else:
        if dx == 0 and dz == 0:
            theta = 0.0
        else:
            theta = math.atan2(dx, dz)
        vr = (phi * height) / PI
        hr = ((theta + PI) * width) / TWO_PI
    v = trunc_int32(vr)                # C's assignment of a double to an int
    h = trunc_int32(hr)
    if v < 0:
        v = 0
    elif v >= height:
        v = height - 1
    v = height - v - 1
    if h < 0:
        h = 0
    elif h >= width:
        h = width - 1
    h = width - h - 1
    return (h, v)
