"""The uv area's vector files, cases/uv/*.json (`python -m cgspec.vectors uv`).

Each file is the hand cases of hand_texture.py (literal data) followed by seeded oracle
cases whose expected values come from cgspec.oracle.texture, drawn by the texture area's
oracle loop. Deterministic: the same code writes the same bytes.
"""

from __future__ import annotations

import math
import random
from typing import Any, Iterator, Optional

from ..oracle import texture as O
from .common import CaseFile
from .texture import NEAR, OracleDraws, area_case_files

SPHERE_ORACLE = "cgspec.oracle.texture (mpmath, numpy)"


# --- drawing helpers (floats only from the seeded stream, so regeneration is stable) ---

def _gauss3(r: random.Random, s: float = 1.0) -> list[float]:
    return [r.gauss(0.0, s) for _ in range(3)]


def _ints3(r: random.Random, lo: int = -8, hi: int = 8) -> list[float]:
    return [float(r.randint(lo, hi)) for _ in range(3)]


# --- per-op argument streams -------------------------------------------------------------

def gen_plane_basis(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        kind = r.random()
        if kind < 0.3:
            n, p0, p1 = _ints3(r), _ints3(r), _ints3(r)
            what = "small-integer n, P0, P1"
        elif kind < 0.75:
            s = r.choice([1.0, 1.0, 1e-3, 1e3, 1e100, 1e-100])
            n, p0, p1 = _gauss3(r), _gauss3(r, s), _gauss3(r, s)
            what = "random n, P0, P1"
        elif kind < 0.9:
            n, p0 = _gauss3(r), _gauss3(r)
            t = r.choice([1.0, -2.0, 0.5])
            eps = r.choice([0.0, 1e-9, 1e-7, 1e-6, 1e-5, 1e-3])
            p1 = [p0[i] + t * n[i] + eps * r.gauss(0.0, 1.0) for i in range(3)]
            what = "P1 - P0 (nearly) parallel to n: the 1e-12 squared-sine threshold"
        else:
            n = _gauss3(r)
            p0 = _gauss3(r)
            p1 = [p0[i] + r.gauss(0.0, 1.0) for i in range(3)]
            k = r.uniform(-5.0, 5.0)
            p1 = [p1[i] + k * n[i] for i in range(3)]
            what = "P1 well off the plane through P0: projected"
        yield what, {"n": n, "p0": p0, "p1": p1}


def gen_plane_coords(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        try:
            basis = O.op_plane_basis(_gauss3(r), _gauss3(r), _gauss3(r))
        except O.SpecError:
            continue
        u, v, n = basis["u"], basis["v"], basis["n"]
        p0 = _gauss3(r, r.choice([1.0, 10.0, 1e3]))
        a, b, hgt = r.uniform(-10, 10), r.uniform(-10, 10), r.choice([0.0, 0.0, r.uniform(-5, 5)])
        p = [p0[i] + a * u[i] + b * v[i] + hgt * n[i] for i in range(3)]
        kind = r.random()
        what = "an orthonormal basis from oracle plane_basis, P on or off the plane"
        if kind < 0.1:
            e = r.choice([1e-10, 5e-10, 2e-9, 1e-8])
            u = [u[0] + e, u[1], u[2]]
            what = "a basis perturbed near the 1e-9 orthonormality tolerance"
        elif kind < 0.25:
            u, v = [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]
            p0, p = _ints3(r, -50, 50), _ints3(r, -50, 50)
            what = "the axis basis with integer points: exact coordinates"
        yield what, {"p": p, "p0": p0, "u": u, "v": v}


def gen_triangle(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        kind = r.random()
        if kind < 0.25:
            a, b, c = _ints3(r), _ints3(r), _ints3(r)
        else:
            s = r.choice([1.0, 1.0, 10.0, 1e-3, 1e50])
            a, b, c = _gauss3(r, s), _gauss3(r, s), _gauss3(r, s)
        tex = [[r.uniform(0, 1), r.uniform(0, 1)] for _ in range(3)]
        if r.random() < 0.2:
            tex = [[float(r.randint(0, 256)), float(r.randint(0, 256))] for _ in range(3)]
        k2 = r.random()
        if k2 < 0.35:
            w = [r.random() for _ in range(3)]
            sw = sum(w)
            p = [(w[0] * a[i] + w[1] * b[i] + w[2] * c[i]) / sw for i in range(3)]
            what = "P inside (random convex weights)"
        elif k2 < 0.55:
            e0, e1 = r.choice([(a, b), (b, c), (c, a)])
            t = r.choice([0.5, 0.25, r.random()])
            p = [e0[i] + t * (e1[i] - e0[i]) for i in range(3)]
            what = "P on an edge (rounded): the closed inside test and its knife-edges"
        elif k2 < 0.65:
            p = list(r.choice([a, b, c]))
            what = "P at a vertex"
        elif k2 < 0.85:
            w = [r.uniform(-1.5, 2.0) for _ in range(3)]
            p = [a[i] + w[1] * (b[i] - a[i]) + w[2] * (c[i] - a[i]) for i in range(3)]
            what = "P in the plane, possibly outside"
        else:
            p = [a[i] + r.gauss(0.0, 2.0) for i in range(3)]
            what = "P off the plane"
        if r.random() < 0.04:
            c = [a[i] + 2.0 * (b[i] - a[i]) for i in range(3)]
            what = "collinear vertices (rounded): degenerate or a thin triangle"
        yield what, {"a": a, "b": b, "c": c, "p": p, "ta": tex[0], "tb": tex[1], "tc": tex[2]}


def gen_sphere(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        center = _gauss3(r, r.choice([0.0, 1.0, 10.0, 1000.0]))
        radius = r.choice([1.0, r.uniform(0.01, 100.0), r.uniform(1.0, 10.0)])
        d = _gauss3(r)
        kind = r.random()
        if kind < 0.08:
            d = [d[0] * 1e-3, d[1], 0.0]               # near the z = 0 circle
        elif kind < 0.14:
            d = [0.0, d[1], d[2]]                      # on the meridian x = 0
        norm = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
        if norm == 0:
            continue
        point = [center[i] + radius * d[i] / norm for i in range(3)]
        what = "a random point on the sphere (libm-robust, 1e-9 from every cell boundary)"
        if r.random() < 0.08:
            f = r.choice([1.0 + 1e-7, 1.0 - 1e-7, 1.0 + 1e-11, 1.0 - 1e-11])
            point = [center[i] + f * radius * d[i] / norm for i in range(3)]
            what = "a point scaled off the sphere by 1e-7 (degenerate) or 1e-11 (within the 1e-9 tolerance)"
        w = r.choice([r.randint(1, 1024), r.randint(1, 64), 360, 512, 2147483647])
        h = r.choice([r.randint(1, 1024), r.randint(1, 64), 180, 256])
        yield what, {"center": center, "radius": radius, "point": point, "width": w, "height": h,
                     "variant": r.choice(("lecture", "atan2"))}


# --- which draws become vectors, and their acceptable alternatives --------------------------

def sphere_keep(args: dict[str, Any], value: Any) -> Optional[str]:
    """Only libm-robust points: None (skip) at a libm or operation-order knife-edge."""
    a = (args["center"], args["radius"], args["point"], args["width"], args["height"], args["variant"])
    if not (O.sphere_robust(*a) and O.sphere_margin_ok(*a)):
        return None                       # a libm or order knife-edge: not a strict vector
    if O.numpy_sphere(*a) != value:
        raise AssertionError(f"numpy recomputation disagrees on {args}")
    return (" Robust: the same pixel for every acos/atan/atan2 result within 8 ulps of the correctly"
            " rounded one (mpmath), and the exact vr, hr are >= 1e-9 (relative) from an integer;"
            " numpy's float64 recomputation agrees.")


def triangle_acceptable(args: dict[str, Any], value: Any) -> Optional[list]:
    bary = O.exact_bary(args["a"], args["b"], args["c"], args["p"])
    if bary is None:
        return None
    exact_inside = all(w >= 0 for w in bary)
    # the inside test hangs on a rounding where an exact weight is within 1e-12 of 0,
    # exactly 0 included (P at a vertex: the pinned order cancels to 0, a fused
    # multiply-add leaves +-1e-17), unless every operation is exact in any order
    exact = O.triangle_arithmetic_exact(args["a"], args["b"], args["c"], args["p"])
    near_edge = any(abs(w) <= NEAR and not (w == 0 and got == 0 and exact)
                    for w, got in zip(bary, value["bary"]))
    if exact_inside != value["inside"] or near_edge:
        return [dict(value, inside=not value["inside"])]
    return None


DRAWS = {
    "uv.plane_basis": OracleDraws(4106, "plane-basis", gen_plane_basis),
    "uv.plane_coords": OracleDraws(4107, "plane-coords", gen_plane_coords),
    "uv.triangle": OracleDraws(4108, "triangle", gen_triangle, acceptable=triangle_acceptable),
    "uv.sphere": OracleDraws(4109, "sphere", gen_sphere, oracle=SPHERE_ORACLE, keep=sphere_keep),
}


def case_files() -> list[CaseFile]:
    """Every uv file."""
    return area_case_files("uv", DRAWS)
