"""`python -m cgspec.vectors.texture`: rewrites cases/texture/*.json and cases/uv/*.json.

Each file is the hand cases of hand_texture.py (literal data) followed by seeded oracle
cases whose expected values come from cgspec.oracle.texture. Deterministic: the same
code writes the same bytes.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction
from typing import Any, Callable, Iterator

from ..oracle import texture as O
from .common import write_case_file
from .hand_texture import ALL

N_ORACLE = 240
FRACTIONS = O.ORACLE_FRACTIONS
SPHERE_ORACLE = "cgspec.oracle.texture (mpmath, numpy)"

ORACLE_NOTES = {
    "oracle": "A seeded random case; the expected value is computed by cgspec.oracle.texture (each pinned IEEE operation exact in Fraction, rounded once; libm values by mpmath) and never by an implementation.",
}

SEEDS = {
    "texture.stripes": 4101, "texture.checks": 4102, "texture.tile": 4103, "texture.stretch": 4104,
    "texture.sample": 4105, "uv.plane_basis": 4106, "uv.plane_coords": 4107, "uv.triangle": 4108,
    "uv.sphere": 4109,
}

PREFIX = {
    "texture.stripes": "stripes", "texture.checks": "checks", "texture.tile": "tile",
    "texture.stretch": "stretch", "texture.sample": "sample", "uv.plane_basis": "plane-basis",
    "uv.plane_coords": "plane-coords", "uv.triangle": "triangle", "uv.sphere": "sphere",
}


# --- drawing helpers (floats only from the seeded stream, so regeneration is stable) ---

def _near_boundary(r: random.Random, step: int, span: int) -> float:
    k = r.randint(-span, span) * step
    d = r.choice([0.0, 0.5, -0.5, 1e-9, -1e-9, 0.999, -0.999, 1.0, -1.0])
    x = float(k) + d
    if r.random() < 0.2:
        x = math.nextafter(float(k), r.choice([-math.inf, math.inf]))
    return x


def _coordinate(r: random.Random, step: int) -> float:
    kind = r.random()
    if kind < 0.35:
        return r.uniform(-300.0, 300.0)
    if kind < 0.7:
        return _near_boundary(r, step, 12)
    if kind < 0.85:
        return r.uniform(-2.3e9, 2.3e9)
    base = r.choice([2147483647.0, -2147483648.0, 2147483648.0, -2147483649.0])
    return base + r.choice([0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75])


def _dim(r: random.Random) -> int:
    kind = r.random()
    if kind < 0.15:
        return r.choice([1, 2, 3, 7, 25, 50, 64, 97, 1000, 2147483647])
    return r.randint(1, 500)


def _gauss3(r: random.Random, s: float = 1.0) -> list[float]:
    return [r.gauss(0.0, s) for _ in range(3)]


def _ints3(r: random.Random, lo: int = -8, hi: int = 8) -> list[float]:
    return [float(r.randint(lo, hi)) for _ in range(3)]


# --- per-op argument streams -------------------------------------------------------------

def gen_stripes(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        mode = r.choice(O.MODES)
        yield "x drawn near stripe boundaries, at random, or near the int32 limits", {"x": _coordinate(r, 25), "mode": mode}


def gen_checks(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        mode = r.choice(O.MODES)
        yield "(x, y) drawn near cell boundaries, at random, or near the int32 limits", \
            {"x": _coordinate(r, 25), "y": _coordinate(r, 25), "mode": mode}


def gen_tile(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        w, h = _dim(r), _dim(r)
        step = w if w < 10**6 else 1
        x = _coordinate(r, step) if r.random() < 0.5 else r.uniform(-3.0 * w, 3.0 * w)
        y = _coordinate(r, h if h < 10**6 else 1) if r.random() < 0.5 else r.uniform(-3.0 * h, 3.0 * h)
        yield "(x, y) near tile boundaries or at random, random dimensions", \
            {"x": x, "y": y, "width": w, "height": h, "mode": r.choice(O.MODES)}


def _region(r: random.Random) -> dict[str, float]:
    scale = r.choice([1.0, 1.0, 1.0, 0.001, 1000.0, 1e-200, 1e150])
    a, b = sorted([r.uniform(-100.0, 100.0) * scale, r.uniform(-100.0, 100.0) * scale])
    c, d = sorted([r.uniform(-100.0, 100.0) * scale, r.uniform(-100.0, 100.0) * scale])
    if r.random() < 0.03:
        b = a                        # degenerate
    return {"xmin": a, "ymin": c, "xmax": b, "ymax": d}


def gen_stretch(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        reg = _region(r)
        w, h = (r.randint(1, 64), r.randint(1, 64)) if r.random() < 0.9 else (_dim(r), _dim(r))
        kind = r.random()
        rw, rh = reg["xmax"] - reg["xmin"], reg["ymax"] - reg["ymin"]   # only to place points
        if kind < 0.4:
            x = reg["xmin"] + r.random() * rw
            y = reg["ymin"] + r.random() * rh
            what = "a point inside the region"
        elif kind < 0.8:
            # on a texel boundary in real arithmetic, rounded: the knife-edges
            x = reg["xmin"] + r.randint(0, w) * rw / w
            y = reg["ymax"] - r.randint(0, h) * rh / h
            what = "a point on texel boundaries (rounded), the knife-edges"
        else:
            x = reg["xmin"] + r.uniform(-2.0, 3.0) * rw
            y = reg["ymin"] + r.uniform(-2.0, 3.0) * rh
            what = "a point possibly outside the region (clamped)"
        if not (math.isfinite(x) and math.isfinite(y)):
            continue
        yield what, {"x": x, "y": y, "region": reg, "width": w, "height": h}


def gen_sample(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    while True:
        w, h = r.randint(1, 5), r.randint(1, 4)
        ch = r.choice([1, 3, 3])
        mx = r.choice([1, 15, 255, 255, 255, 256, 1000, 65535])
        px = [r.randint(0, mx) if r.random() < 0.8 else r.choice([0, mx]) for _ in range(w * h * ch)]
        hh = r.randint(-1, w) if r.random() < 0.15 else r.randint(0, w - 1)
        vv = r.randint(-1, h) if r.random() < 0.15 else r.randint(0, h - 1)
        f = r.choice([1.0, 1.0, 0.5, 2.0, 0.0, -1.0, r.uniform(-0.5, 3.0), r.uniform(0.0, 1.5)])
        yield "a random small image, texel and full_factor", \
            {"image": {"width": w, "height": h, "channels": ch, "maxval": mx, "pixels": px},
             "h": hh, "v": vv, "full_factor": f}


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


GENERATORS: dict[str, Callable[[random.Random], Iterator[tuple[str, dict[str, Any]]]]] = {
    "texture.stripes": gen_stripes, "texture.checks": gen_checks, "texture.tile": gen_tile,
    "texture.stretch": gen_stretch, "texture.sample": gen_sample, "uv.plane_basis": gen_plane_basis,
    "uv.plane_coords": gen_plane_coords, "uv.triangle": gen_triangle, "uv.sphere": gen_sphere,
}


# --- acceptable alternatives (the exact answer where the pipeline's discrete outcome differs) ---

NEAR = Fraction(1, 10**12)


def _axis_candidates(x: float, lo: float, hi: float, n: int, flip: bool) -> set[int]:
    """The exact texel, and both texels of a boundary the exact t lies within 1e-12
    (relative) of: the cells another operation order may reach."""
    s = (Fraction(hi) - Fraction(x)) if flip else (Fraction(x) - Fraction(lo))
    t = s / (Fraction(hi) - Fraction(lo)) * n
    out = {O.exact_stretch_cell(x, lo, hi, n, flip)}
    k = round(t)
    if abs(t - k) <= NEAR * max(1, abs(k)):
        out |= {c for c in (k - 1, k) if 0 <= c < n}
    return out


def _acceptable(op: str, args: dict[str, Any], value: Any) -> list | None:
    if op == "texture.stretch":
        reg = args["region"]
        cx = _axis_candidates(args["x"], reg["xmin"], reg["xmax"], args["width"], flip=False) | {value[0]}
        upright = args.get("orientation", "upright") == "upright"
        cy = _axis_candidates(args["y"], reg["ymin"], reg["ymax"], args["height"], flip=upright) | {value[1]}
        alts = [[i, j] for i in sorted(cx) for j in sorted(cy) if [i, j] != value]
        return alts or None
    if op == "uv.triangle":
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


def oracle_cases(op: str) -> list[dict[str, Any]]:
    seed = SEEDS[op]
    r = random.Random(seed)
    gen = GENERATORS[op](r)
    out: list[dict[str, Any]] = []
    draw = 0
    while len(out) < N_ORACLE:
        what, args = next(gen)
        draw += 1
        kind, value = O.outcome(op, args)
        extra = ""
        if op == "uv.sphere" and kind == "value":
            a = (args["center"], args["radius"], args["point"], args["width"], args["height"], args["variant"])
            if not (O.sphere_robust(*a) and O.sphere_margin_ok(*a)):
                continue                      # a libm or order knife-edge: not a strict vector
            if O.numpy_sphere(*a) != value:
                raise AssertionError(f"numpy recomputation disagrees on {args}")
            extra = (" Robust: the same pixel for every acos/atan/atan2 result within 8 ulps of the correctly"
                     " rounded one (mpmath), and the exact vr, hr are >= 1e-9 (relative) from an integer;"
                     " numpy's float64 recomputation agrees.")
        n = len(out) + 1
        c: dict[str, Any] = {
            "id": f"{PREFIX[op]}/oracle-{n:04d}",
            "description": f"Oracle: {what}.",
            "flags": ["oracle"],
            "provenance": "oracle",
            "oracle": SPHERE_ORACLE if op == "uv.sphere" else FRACTIONS,
            "derivation": f"random.Random({seed}), draw {draw}; expected by cgspec.oracle.texture.evaluate.{extra}",
            "args": args,
        }
        if kind == "error":
            c["expect_error"] = value
        else:
            c["expect"] = value
            acc = _acceptable(op, args, value)
            if acc:
                c["acceptable"] = acc
                c["flags"] = ["oracle", "knife-edge"]
        out.append(c)
    return out


N_TILE_ORIENTED = 60


def stretch_tile_cases() -> list[dict[str, Any]]:
    """texture.stretch with orientation "tile": a family of its own (its own seed and ids), so
    that the published stretch/oracle-* cases keep their draws."""
    seed = SEEDS["texture.stretch"] + 1
    r = random.Random(seed)
    gen = gen_stretch(r)
    out: list[dict[str, Any]] = []
    draw = 0
    while len(out) < N_TILE_ORIENTED:
        what, args = next(gen)
        draw += 1
        args = dict(args, orientation="tile")
        kind, value = O.outcome("texture.stretch", args)
        c: dict[str, Any] = {
            "id": f"stretch/tile-oracle-{len(out) + 1:04d}",
            "description": f"Oracle, orientation tile (row 0 along ymin): {what}.",
            "flags": ["oracle", "orientation-tile"], "provenance": "oracle", "oracle": FRACTIONS,
            "derivation": f"random.Random({seed}), draw {draw}; expected by cgspec.oracle.texture.evaluate.",
            "args": args,
        }
        if kind == "error":
            c["expect_error"] = value
        else:
            c["expect"] = value
            acc = _acceptable("texture.stretch", args, value)
            if acc:
                c["acceptable"] = acc
                c["flags"] = ["oracle", "orientation-tile", "knife-edge"]
        out.append(c)
    return out


def build() -> dict[str, tuple[str, str, dict[str, str], list[dict[str, Any]]]]:
    files = {}
    for rel, (op, spec, notes, hand) in ALL.items():
        cases = list(hand) + oracle_cases(op) + (stretch_tile_cases() if op == "texture.stretch" else [])
        merged = dict(notes)
        merged.update(ORACLE_NOTES)
        if any("knife-edge" in c.get("flags", []) for c in cases) and "knife-edge" not in merged:
            merged["knife-edge"] = ("The pipeline's discrete outcome and the exact one differ by one rounding; "
                                    "acceptable holds the exact outcome (tolerant level).")
        files[rel] = (op, spec, merged, cases)
    return files


def main() -> None:
    for rel, (op, spec, notes, cases) in build().items():
        path = write_case_file(rel, op, spec, notes, cases)
        print(f"{path}: {len(cases)} cases")


if __name__ == "__main__":
    main()
