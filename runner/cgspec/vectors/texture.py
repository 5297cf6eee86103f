"""The texture area's vector files, cases/texture/*.json (`python -m cgspec.vectors texture`),
and the seeded oracle loop the uv area shares.

Each file is the hand cases of hand_texture.py (literal data) followed by seeded oracle
cases whose expected values come from cgspec.oracle.texture. Deterministic: the same
code writes the same bytes.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Callable, Iterator, Optional

from ..oracle import texture as O
from .common import CaseFile
from .hand_texture import ALL

Draws = Callable[[random.Random], Iterator[tuple[str, dict[str, Any]]]]

N_ORACLE = 240
FRACTIONS = O.ORACLE_FRACTIONS

ORACLE_NOTES = {
    "oracle": "A seeded random case; the expected value is computed by cgspec.oracle.texture (each pinned IEEE operation exact in Fraction, rounded once; libm values by mpmath) and never by an implementation.",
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


def stretch_acceptable(args: dict[str, Any], value: Any) -> list | None:
    """Every texel pair another operation order may reach near a boundary."""
    reg = args["region"]
    cx = _axis_candidates(args["x"], reg["xmin"], reg["xmax"], args["width"], flip=False) | {value[0]}
    upright = args.get("orientation", "upright") == "upright"
    cy = _axis_candidates(args["y"], reg["ymin"], reg["ymax"], args["height"], flip=upright) | {value[1]}
    alts = [[i, j] for i in sorted(cx) for j in sorted(cy) if [i, j] != value]
    return alts or None


# --- the seeded oracle loop (texture and uv) ----------------------------------------------

@dataclass(frozen=True)
class OracleDraws:
    """How one op's oracle cases are drawn: `draws` yields (what, args) from the seeded
    stream; `keep` (on a value) returns None to skip the draw or extra derivation text;
    `acceptable` (on a value) returns the alternatives another operation order may give."""
    seed: int
    prefix: str
    draws: Draws
    oracle: str = FRACTIONS
    keep: Optional[Callable[[dict[str, Any], Any], Optional[str]]] = None
    acceptable: Optional[Callable[[dict[str, Any], Any], Optional[list]]] = None
    # a family of its own beside an op's main one: its id stem, description, extra flags, count
    stem: str = "oracle"
    label: str = "Oracle"
    flags: tuple[str, ...] = ()
    count: int = N_ORACLE


def oracle_cases(op: str, d: OracleDraws) -> list[dict[str, Any]]:
    r = random.Random(d.seed)
    gen = d.draws(r)
    out: list[dict[str, Any]] = []
    draw = 0
    while len(out) < d.count:
        what, args = next(gen)
        draw += 1
        kind, value = O.outcome(op, args)
        extra = ""
        if kind != "error" and d.keep is not None:
            kept = d.keep(args, value)
            if kept is None:
                continue
            extra = kept
        n = len(out) + 1
        c: dict[str, Any] = {
            "id": f"{d.prefix}/{d.stem}-{n:04d}",
            "description": f"{d.label}: {what}.",
            "flags": ["oracle", *d.flags],
            "provenance": "oracle",
            "oracle": d.oracle,
            "derivation": f"random.Random({d.seed}), draw {draw}; expected by cgspec.oracle.texture.evaluate.{extra}",
            "args": args,
        }
        if kind == "error":
            c["expect_error"] = value
        else:
            c["expect"] = value
            acc = d.acceptable(args, value) if d.acceptable else None
            if acc:
                c["acceptable"] = acc
                c["flags"] = ["oracle", *d.flags, "knife-edge"]
        out.append(c)
    return out


N_TILE_ORIENTED = 60


def gen_stretch_tile(r: random.Random) -> Iterator[tuple[str, dict[str, Any]]]:
    for what, args in gen_stretch(r):
        yield what, dict(args, orientation="tile")




def area_case_files(folder: str, draws: dict[str, OracleDraws]) -> list[CaseFile]:
    """The files of hand_texture.ALL under cases/<folder>/: hand cases, then oracle cases."""
    files = []
    for rel, (op, spec, notes, hand) in ALL.items():
        if not rel.startswith(folder + "/"):
            continue
        cases = list(hand) + oracle_cases(op, draws[op])
        if op == "texture.stretch":
            cases += oracle_cases(op, STRETCH_TILE)
        merged = dict(notes)
        merged.update(ORACLE_NOTES)
        if any("knife-edge" in c.get("flags", []) for c in cases) and "knife-edge" not in merged:
            merged["knife-edge"] = ("The pipeline's discrete outcome and the exact one differ by one rounding; "
                                    "acceptable holds the exact outcome (tolerant level).")
        files.append(CaseFile(rel, op, spec, merged, cases))
    return files


DRAWS = {
    "texture.stripes": OracleDraws(4101, "stripes", gen_stripes),
    "texture.checks": OracleDraws(4102, "checks", gen_checks),
    "texture.tile": OracleDraws(4103, "tile", gen_tile),
    "texture.stretch": OracleDraws(4104, "stretch", gen_stretch, acceptable=stretch_acceptable),
    "texture.sample": OracleDraws(4105, "sample", gen_sample),
}

# texture.stretch with orientation "tile": a family of its own (its own seed and ids), so
# that the published stretch/oracle-* cases keep their draws
STRETCH_TILE = OracleDraws(DRAWS["texture.stretch"].seed + 1, "stretch", gen_stretch_tile,
                           acceptable=stretch_acceptable, stem="tile-oracle", label="Oracle, orientation tile (row 0 along ymin)",
                           flags=("orientation-tile",), count=N_TILE_ORIENTED)


def case_files() -> list[CaseFile]:
    """Every texture file."""
    return area_case_files("texture", DRAWS)
