"""The bump area's vector files, cases/bump/*.json (`python -m cgspec.vectors bump`), deterministic.

Hand cases come from hand_bump.py (literal data). Oracle cases are generated here from
seeded pseudo-random inputs, with every expected value computed by cgspec.oracle.bump:
the spec pipeline emulated in exact rational arithmetic (fractions), and for the sphere
frame's uu and vv, acos/atan evaluated in mpmath and correctly rounded.

Frame-derived cases (blinn_normal, exact_normal, apply) take their vectors from the
oracle's own frames and patterns at a pixel, so that runner/tests/test_oracle_bump.py can
check them against finite differences of the displaced surface (`frame_samples`).
"""

from __future__ import annotations

import random
from typing import Any, Iterator

from ..oracle import bump as O
from .common import CaseFile, enc, used_notes
from . import hand_bump as H

SPEC = "spec/bump.md"

SEEDS = {"blinn_normal": 1978_01, "exact_normal": 1978_02, "frame": 1978_03,
         "pattern": 1978_04, "apply": 1978_05, "image_gradient": 1978_06}

CONTINUOUS = ("spheres", "horizontal_wave", "vertical_wave", "ripple", "ripples", "mesh",
              "waffle", "squares", "dots_and_dimples")

# pixel ranges that hit each surface (default params) most of the time
PIXEL_SPAN = {"plane": 300.0, "sphere": 300.0, "parabola": 300.0, "cone": 300.0, "wave": 300.0}


def oracle_case(id: str, description: str, flags: list[str], args: dict, op: str,
                derivation: str, oracle: str = O.ORACLE_FRACTIONS) -> dict[str, Any]:
    c: dict[str, Any] = {"id": id, "description": description, "flags": flags,
                         "provenance": "oracle", "oracle": oracle, "derivation": derivation,
                         "args": enc(args)}
    try:
        c["expect"] = O.call(op, c["args"])
    except O.SpecError as e:
        c["expect_error"] = e.code
    return c


def _r(rng: random.Random, lo: float, hi: float) -> float:
    return rng.uniform(lo, hi)


def _messy(rng: random.Random) -> float:
    """A double of varied magnitude and sign, sometimes an integer or a signed zero."""
    k = rng.random()
    if k < 0.1:
        return rng.choice([0.0, -0.0])
    if k < 0.3:
        return float(rng.randint(-20, 20))
    if k < 0.5:
        return rng.randint(-64, 64) / 8.0
    return rng.uniform(-1, 1) * 10.0 ** rng.randint(-6, 6)


def _vec(rng: random.Random) -> list[float]:
    return [_messy(rng) for _ in range(3)]


def frame_samples(seed: int, count: int) -> Iterator[dict[str, Any]]:
    """Deterministic (surface, pixel, pattern) samples that hit, away from poles and the
    apex, with the oracle's frame and pattern there."""
    rng = random.Random(seed)
    i = 0
    while i < count:
        surface = O.SURFACES[i % len(O.SURFACES)]
        name = CONTINUOUS[(i // len(O.SURFACES)) % len(CONTINUOUS)]
        span = PIXEL_SPAN[surface]
        x, y = _r(rng, -span, span), _r(rng, -span, span)
        fr = O.frame(surface, x, y, {})
        if not fr["hit"] or (surface == "sphere" and abs(fr["point"][2]) < 20) \
                or (surface == "cone" and x * x + y * y < 1):
            continue
        pt = O.pattern(name, fr["uu"], fr["vv"])
        yield {"i": i, "surface": surface, "pattern": name, "x": x, "y": y, "frame": fr,
               "pat": pt}
        i += 1


def _where(s: dict[str, Any], seed: int) -> str:
    return (f"seed {seed}, sample {s['i']}: the {s['surface']} frame (default params) at "
            f"pixel ({s['x']!r}, {s['y']!r}), pattern {s['pattern']} at its (uu, vv)")


# ---- bump.blinn_normal ------------------------------------------------------------------

def blinn_oracle() -> list[dict[str, Any]]:
    seed = SEEDS["blinn_normal"]
    out = []
    for s in frame_samples(seed, 120):
        fr, pt = s["frame"], s["pat"]
        if O.HANDEDNESS[s["surface"]] > 0:
            args = {"pu": fr["du"], "pv": fr["dv"], "bu": pt["bu"], "bv": pt["bv"]}
            order = "Pu = du, Pv = dv"
        else:
            args = {"pu": fr["dv"], "pv": fr["du"], "bu": pt["bv"], "bv": pt["bu"]}
            order = "left-handed frame, so Pu = dv, Pv = du and (bu, bv) swapped"
        form = ("lecture", "unit")[s["i"] % 2]
        args["form"] = form
        out.append(oracle_case(
            f"blinn/frame-{s['surface']}-{s['pattern'].replace('_', '-')}-{s['i']:03d}",
            f"Blinn's normal, {form} form, on the {s['surface']} frame with the "
            f"{s['pattern']} pattern ({order}).",
            ["frame-derived", f"{form}-form"], args, "bump.blinn_normal",
            _where(s, seed) + f"; {order}."))
    rng = random.Random(seed + 1)
    for i in range(90):
        form = ("lecture", "unit")[i % 2]
        args = {"pu": _vec(rng), "pv": _vec(rng), "bu": _messy(rng), "bv": _messy(rng),
                "form": form}
        out.append(oracle_case(
            f"blinn/random-{i:03d}", f"Blinn's normal, {form} form, on arbitrary vectors "
            "(mixed magnitudes, integers, eighths, signed zeros).",
            ["random", f"{form}-form"], args, "bump.blinn_normal",
            f"seed {seed + 1}, draw {i}."))
    return out


# ---- bump.exact_normal ------------------------------------------------------------------

def exact_oracle() -> list[dict[str, Any]]:
    seed = SEEDS["exact_normal"]
    out = []
    for s in frame_samples(seed, 130):
        fr, pt = s["frame"], s["pat"]
        nu, nv = O.lecture_normal_partials(s["surface"], {}, fr["uu"], fr["vv"])
        args = {"pu": fr["du"], "pv": fr["dv"], "nu": nu, "nv": nv, "b": pt["b"],
                "bu": pt["bu"], "bv": pt["bv"]}
        out.append(oracle_case(
            f"exact-normal/frame-{s['surface']}-{s['pattern'].replace('_', '-')}-{s['i']:03d}",
            f"P'u x P'v with every term kept, on the {s['surface']} frame with the "
            f"{s['pattern']} pattern; nu, nv are dN/duu, dN/dvv of N = Pu x Pv.",
            ["frame-derived"], args, "bump.exact_normal",
            _where(s, seed) + "; nu, nv by central differences of N = Pu x Pv in mpmath, "
            "rounded to nearest."))
    rng = random.Random(seed + 1)
    for i in range(80):
        args = {"pu": _vec(rng), "pv": _vec(rng), "nu": _vec(rng), "nv": _vec(rng),
                "b": _messy(rng), "bu": _messy(rng), "bv": _messy(rng)}
        out.append(oracle_case(
            f"exact-normal/random-{i:03d}", "P'u x P'v on arbitrary vectors.",
            ["random"], args, "bump.exact_normal", f"seed {seed + 1}, draw {i}."))
    return out


# ---- bump.frame -------------------------------------------------------------------------

def _frame_params(rng: random.Random, surface: str) -> dict[str, float]:
    if rng.random() < 0.5:
        return {}
    if surface == "sphere":
        return {"radius": rng.choice([1.0, 5.0, 100.0, 280.0, rng.uniform(10, 400)])}
    if surface in ("parabola", "cone"):
        return {"radius": rng.choice([50.0, 280.0, rng.uniform(10, 400)]),
                "height": rng.choice([-140.0, 0.0, 70.0, rng.uniform(-300, 300)])}
    if surface == "wave":
        return {"amplitude": rng.choice([-20.0, 5.0, rng.uniform(-50, 50)]),
                "wavelength": rng.choice([64.0, 100.0, rng.uniform(10, 300)])}
    return {}


def frame_oracle() -> list[dict[str, Any]]:
    seed = SEEDS["frame"]
    rng = random.Random(seed)
    out = []
    for i in range(230):
        surface = O.SURFACES[i % len(O.SURFACES)]
        params = _frame_params(rng, surface)
        reach = params.get("radius", 280.0) * 1.1 if surface != "plane" else 300.0
        if rng.random() < 0.2:
            x, y = float(rng.randint(-300, 300)), float(rng.randint(-300, 300))
        else:
            x, y = rng.uniform(-reach, reach), rng.uniform(-reach, reach)
        args = {"surface": surface, "x": x, "y": y, "params": params}
        oracle = O.ORACLE_MPMATH if surface == "sphere" else O.ORACLE_FRACTIONS
        c = oracle_case(f"frame/{surface}-{i:03d}",
                        f"The {surface} frame at a pseudo-random pixel"
                        + (f", params {params}" if params else ", default params") + ".",
                        ["random", surface], args, "bump.frame",
                        f"seed {seed}, draw {i}." + (" uu and vv: acos and atan in mpmath "
                                                     "(200 bits), rounded once; the rest in "
                                                     "fractions." if surface == "sphere" else ""),
                        oracle)
        if "expect" in c and not c["expect"]["hit"]:
            c["flags"].append("miss")
        out.append(c)
    # Toward the left rim of the big sphere uu = (H + atan(x/z))*360/PI cancels: these pin
    # the absolute bound of spec/bump.md#libm (and the rim from inside, both sides).
    for k in range(3, 15):
        for sign in (-1.0, 1.0):
            x = sign * 280.0 * (1.0 - 10.0 ** -k)
            args = {"surface": "sphere", "x": x, "y": 0.0, "params": {}}
            out.append(oracle_case(f"frame/sphere-rim-{'left' if sign < 0 else 'right'}-1e-{k}",
                                   f"The big sphere at x = {sign:+.0f}*280*(1 - 1e-{k}), y = 0, "
                                   "approaching the rim from inside.", ["rim", "sphere"], args,
                                   "bump.frame", "Fixed inputs (no seed); uu and vv: acos and "
                                   "atan in mpmath (200 bits), rounded once.", O.ORACLE_MPMATH))
    return out


# ---- bump.pattern -----------------------------------------------------------------------

def pattern_oracle() -> list[dict[str, Any]]:
    seed = SEEDS["pattern"]
    rng = random.Random(seed)
    out = []
    for i in range(240):
        name = O.PATTERNS[i % len(O.PATTERNS)]
        k = rng.random()
        if k < 0.5:
            uu, vv = rng.uniform(-100, 400), rng.uniform(-100, 400)
        elif k < 0.7:
            uu, vv = rng.randint(-400, 400) / 4.0, rng.randint(-400, 400) / 4.0
        elif k < 0.85:
            uu, vv = rng.uniform(-1e6, 1e6), rng.uniform(-1e6, 1e6)
        else:
            uu, vv = float(rng.randint(-200, 200)), float(rng.randint(-200, 200))
        flags = ["random"]
        if uu < 0 or vv < 0:
            flags.append("negative")
        out.append(oracle_case(f"pattern/{name.replace('_', '-')}-{i:03d}",
                               f"The {name} pattern at a pseudo-random (uu, vv).", flags,
                               {"name": name, "uu": uu, "vv": vv}, "bump.pattern",
                               f"seed {seed}, draw {i}."))
    return out


# ---- bump.apply -------------------------------------------------------------------------

def apply_oracle() -> list[dict[str, Any]]:
    seed = SEEDS["apply"]
    out = []
    for s in frame_samples(seed, 150):
        fr, pt = s["frame"], s["pat"]
        args = {"n": fr["n"], "du": fr["du"], "dv": fr["dv"], "bu": pt["bu"], "bv": pt["bv"]}
        flags = ["frame-derived"] + (["left-handed"] if O.HANDEDNESS[s["surface"]] < 0 else [])
        out.append(oracle_case(
            f"apply/frame-{s['surface']}-{s['pattern'].replace('_', '-')}-{s['i']:03d}",
            f"The perturbed unit normal on the {s['surface']} frame with the {s['pattern']} "
            "pattern.", flags, args, "bump.apply", _where(s, seed) + "."))
    rng = random.Random(seed + 1)
    for i in range(70):
        args = {"n": _vec(rng), "du": _vec(rng), "dv": _vec(rng), "bu": _messy(rng),
                "bv": _messy(rng)}
        out.append(oracle_case(f"apply/random-{i:03d}", "bump.apply on arbitrary vectors.",
                               ["random"], args, "bump.apply", f"seed {seed + 1}, draw {i}."))
    # form lecture on the frames the lecture has code for (plane, sphere), with its own Du, Dv;
    # each sample's tilt is checked against the finite-difference normal of P + eps*B*n
    n_lecture = 0
    for s in frame_samples(seed + 2, 400):
        fr, pt = s["frame"], s["pat"]
        if s["surface"] not in ("plane", "sphere") or fr["lecture_du"] is None:
            continue
        cos = O.lecture_tilt_cosines(s["surface"], s["x"], s["y"])
        if min(cos["cos_minus_u"], cos["cos_minus_v"]) < 1 - 1e-9:
            raise AssertionError(f"the slides' combination does not raise along n at {s}: {cos}")
        args = {"n": fr["n"], "du": fr["lecture_du"], "dv": fr["lecture_dv"], "bu": pt["bu"],
                "bv": pt["bv"], "form": "lecture"}
        out.append(oracle_case(
            f"apply/lecture-{s['surface']}-{s['pattern'].replace('_', '-')}-{s['i']:03d}",
            f"The slides' N + Bu Du - Bv Dv on the {s['surface']} frame's n and lecture Du, Dv, "
            f"with the {s['pattern']} pattern's gradient.", ["frame-derived", "lecture", "form"], args,
            "bump.apply", _where(s, seed + 2) + ". Finite differences (the oracle's lecture_tilt_cosines): "
            f"the tilt has cosine {cos['cos_minus_u']:.6f} (uu) and {cos['cos_minus_v']:.6f} (vv) with the "
            f"true normal's of P + eps*B*n, and is {cos['ratio_minus_u']:.4f} and "
            f"{cos['ratio_minus_v']:.4f} times as strong (the unit tangents drop the metric, erratum 6)."))
        n_lecture += 1
        if n_lecture == 30:
            break
    return out


# ---- bump.image_gradient ----------------------------------------------------------------

def image_oracle() -> list[dict[str, Any]]:
    seed = SEEDS["image_gradient"]
    rng = random.Random(seed)
    out = []
    for i in range(220):
        w, h = rng.randint(1, 6), rng.randint(1, 5)
        ch = rng.choice([1, 1, 3])
        mx = rng.choice([1, 15, 255, 255, 1000, 65535])
        px = [rng.randint(0, mx) for _ in range(w * h * ch)]
        if rng.random() < 0.75:
            u, v = rng.randint(0, w - 1), rng.randint(0, h - 1)
        else:
            u, v = rng.randint(-8, w + 8), rng.randint(-8, h + 8)
        scale = rng.choice([1.0, 1.0, 10.0, -3.0, 0.1, rng.uniform(-50, 50)])
        edge = rng.choice(["clamp", "wrap"])
        args = {"image": {"width": w, "height": h, "channels": ch, "maxval": mx, "pixels": px},
                "u": u, "v": v, "scale": scale, "edge": edge}
        flags = ["random", edge]
        if not (0 <= u < w and 0 <= v < h):
            flags.append("outside-image")
        out.append(oracle_case(f"image-gradient/random-{i:03d}",
                               f"Central differences of a pseudo-random {w}x{h} "
                               f"{'gray' if ch == 1 else 'RGB'} image, maxval {mx}, edge {edge}.",
                               flags, args, "bump.image_gradient", f"seed {seed}, draw {i}."))
    return out


# ---- assembly ---------------------------------------------------------------------------

NOTES_ORACLE = {
    "random": "Pseudo-random inputs from a recorded seed; expected values from the oracle.",
    "frame-derived": "Vectors taken from a surface frame and a pattern at one pixel: the "
                     "oracle tests also check these against the finite-difference normal "
                     "of the displaced surface.",
    "lecture-form": "The lecture's form: N' = N + D.",
    "unit-form": "Blinn's 1978 unit form: N' = N + D/|N|.",
    "left-handed": "The lecture's sphere frame: (du, dv, n) is left-handed (du x dv "
                   "points inward).",
    "miss": "The pixel misses the surface: hit false, every other field null.",
    "negative": "A negative coordinate: the lecture's dimples use C's truncating cast and "
                "remainder there; the spec's patterns are periodic across 0.",
    "outside-image": "(u, v) outside the image: the edge rule extends it.",
    "rim": "Near the sphere's silhouette, where uu's sum cancels (spec/bump.md#libm).",
    "clamp": "Edge rule clamp: the border pixels repeat outward.",
    "wrap": "Edge rule wrap: the image tiles the plane.",
    **{s: f"The {s} surface." for s in O.SURFACES},
}

FILES = {
    "blinn_normal": ("bump.blinn_normal", "blinn-normal", H.BLINN, blinn_oracle),
    "exact_normal": ("bump.exact_normal", "exact-normal", H.EXACT, exact_oracle),
    "frame": ("bump.frame", "frame", H.FRAME, frame_oracle),
    "pattern": ("bump.pattern", "pattern", H.PATTERN, pattern_oracle),
    "apply": ("bump.apply", "apply", H.APPLY, apply_oracle),
    "image_gradient": ("bump.image_gradient", "image-gradient", H.IMAGE, image_oracle),
}


# bump.pattern spans several sections: each case points at the one its pattern's rule is in
PATTERN_ANCHORS = {"dimples": "dimples", "horizontal_wave": "wave", "vertical_wave": "wave"}


def _with_anchor(op: str, c: dict[str, Any]) -> dict[str, Any]:
    if op == "bump.apply" and isinstance(c.get("args"), dict) and c["args"].get("form") == "lecture":
        return {**c, "spec": f"{SPEC}#apply-lecture"}
    name = c["args"].get("name") if isinstance(c.get("args"), dict) else None
    if op != "bump.pattern" or not isinstance(name, str) or name not in O.PATTERNS:
        return c
    return {**c, "spec": f"{SPEC}#{PATTERN_ANCHORS.get(name, 'patterns')}"}


def case_file(name: str) -> CaseFile:
    op, anchor, hand, gen = FILES[name]
    cases = [_with_anchor(op, c) for c in list(hand) + gen()]
    notes = used_notes({**NOTES_ORACLE, **H.NOTES[name]}, cases)
    return CaseFile(f"bump/{name}.json", op, f"{SPEC}#{anchor}", notes, cases)


def case_files() -> list[CaseFile]:
    """Every bump file, hand cases first."""
    return [case_file(name) for name in FILES]
