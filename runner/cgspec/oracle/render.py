"""Independent oracle for spec/render.md, composed from the other oracles.

Every frame, pattern, perturbed normal, texel and mapping is the exact-rational pipeline of
cgspec.oracle.bump and cgspec.oracle.texture (IEEE binary64 emulated in fractions.Fraction,
libm correctly rounded by mpmath); this module adds the light model, quantisation, the
pixel grid and the nearest-hit rule in the same emulated arithmetic, reading the scene
JSON itself. It shares no code with any reference implementation.

`libm_offset(k)` re-runs a rendering with every libm result (acos, atan, atan2 of both
oracles) moved k ulps, for the libm-robustness check of spec/render.md#exactness.
"""

from __future__ import annotations

import contextlib
import math
from typing import Any, Iterator, Optional

from . import SpecError
from . import bump as ob
from . import texture as ot
from .binary64 import fadd, fmul, fsub, fdiv, from_int, next_down, next_up

ORACLE = "cgspec.oracle.render (fractions, composed from cgspec.oracle.bump and cgspec.oracle.texture)"

SURFACES = ("plane", "sphere", "parabola", "cone", "wave")
PATTERNS = ob.PATTERNS
KINDS = ("stripes", "checks", "tile", "stretch", "sphere", "triangle")
COLOURS = {"red": (1.0, 0.0, 0.0), "blue": (0.0, 0.0, 1.0), "cyan": (0.0, 1.0, 1.0), "magenta": (1.0, 0.0, 1.0)}
NUMERIC = ("radius", "height", "amplitude", "wavelength")


def _inv(msg: str) -> SpecError:
    return SpecError("invalid_argument", msg)


# spec/render.md#quantise and #shade -----------------------------------------------------

def quantise(c: float) -> int:
    q = 0.0 if c < 0 else (1.0 if c > 1 else c)
    return math.floor(fadd(fmul(q, 255.0), 0.5))   # floor of a double is exact


def _num(v: Any, what: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        if isinstance(v, str) and v in ("NaN", "Infinity", "-Infinity"):
            raise _inv(f"{what} is not finite")
        raise _inv(f"{what} is not a number")
    x = float(v)
    if not math.isfinite(x):
        raise _inv(f"{what} is not finite")
    return x


def _vec(v: Any, n: int, what: str) -> tuple[float, ...]:
    if not isinstance(v, list) or len(v) != n:
        raise _inv(f"{what} must have {n} numbers")
    return tuple(_num(c, what) for c in v)


def _ambient(v: Any) -> float:
    a = _num(v, "ambient")
    if not 0 <= a <= 1:
        raise _inv("ambient outside [0, 1]")
    return a


def shade(n, light, color, ambient) -> list[int]:
    m = ob.v_unit(n, "n")
    l = ob.v_unit(light, "light")
    c = ob.v_dot(m, l)
    if not c > 0:
        c = 0.0
    k = fadd(ambient, fmul(fsub(1.0, ambient), c))
    return [quantise(fmul(color[i], k)) for i in range(3)]


def spec_shade(args: dict[str, Any]) -> list[int]:
    if not isinstance(args, dict):
        raise _inv("args")
    for k in ("n", "light", "color", "ambient"):
        if k not in args:
            raise _inv(f"missing {k}")
    n = _vec(args["n"], 3, "n")
    light = _vec(args["light"], 3, "light")
    color = _vec(args["color"], 3, "color")
    return shade(n, light, color, _ambient(args["ambient"]))


# spec/render.md#validation ----------------------------------------------------------------

def _get(d: dict, k: str) -> Any:
    if k not in d:
        raise _inv(f"missing {k}")
    return d[k]


def _int(v: Any, what: str) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise _inv(f"{what} must be an integer")
    return v


def _window(v: Any, what: str, strict: bool) -> tuple[float, float, float, float]:
    if not isinstance(v, dict):
        raise _inv(f"{what} must be a window")
    w = tuple(_num(_get(v, k), f"{what}.{k}") for k in ("xmin", "ymin", "xmax", "ymax"))
    ok = (w[0] < w[2] and w[1] < w[3]) if strict else (w[0] <= w[2] and w[1] <= w[3])
    if not ok:
        raise _inv(f"{what} is inverted or empty")
    return w


def _image(v: Any, what: str) -> dict:
    if not isinstance(v, dict):
        raise _inv(f"{what} must be an image")
    img = ot.j_image(v)
    w, h, ch, mx, px = img["width"], img["height"], img["channels"], img["maxval"], img["pixels"]
    if not (1 <= w <= 2 ** 31 - 1 and 1 <= h <= 2 ** 31 - 1) or ch not in (1, 3) or not 1 <= mx <= 65535:
        raise _inv(f"{what}: bad image header or an empty image")
    if len(px) != w * h * ch or any(not 0 <= s <= mx for s in px):
        raise _inv(f"{what}: bad pixels")
    return img


def _object(v: Any, i: int) -> dict:
    what = f"objects[{i}]"
    if not isinstance(v, dict):
        raise _inv(what)
    surface = _get(v, "surface")
    if surface not in SURFACES:
        raise _inv(f"{what}.surface")
    params = v.get("params")
    if params is None:
        params = {}
    if not isinstance(params, dict):
        raise _inv(f"{what}.params")
    keys = ob.DEFAULTS[surface]
    params = {k: _num(params[k], f"{what}.params.{k}") for k in keys if k in params}
    offset = v.get("offset")
    offset = (0.0, 0.0, 0.0) if offset is None else _vec(offset, 3, f"{what}.offset")
    extent = v.get("extent")
    extent = None if extent is None else _window(extent, f"{what}.extent", strict=False)
    color = _vec(_get(v, "color"), 3, f"{what}.color")
    b = v.get("bump")
    pattern = bump_image = None
    if b is not None:
        if not isinstance(b, dict):
            raise _inv(f"{what}.bump")
        if "pattern" in b:
            if b["pattern"] not in PATTERNS:
                raise _inv(f"{what}.bump.pattern")
            pattern = b["pattern"]
        else:
            bump_image = {"image": _image(_get(b, "image"), f"{what}.bump.image"),
                          "scale": _num(_get(b, "scale"), f"{what}.bump.scale"), "edge": _get(b, "edge")}
            if bump_image["edge"] not in ("clamp", "wrap"):
                raise _inv(f"{what}.bump.edge")
    t = v.get("texture")
    tex = None
    if t is not None:
        if not isinstance(t, dict) or t.get("kind") not in KINDS:
            raise _inv(f"{what}.texture")
        kind = t["kind"]
        tex = {"kind": kind}
        if kind in ("stripes", "checks", "tile"):
            if _get(t, "mode") not in ("lecture", "periodic"):
                raise _inv("mode")
            tex["mode"] = t["mode"]
        if kind in ("tile", "stretch", "sphere", "triangle"):
            tex["image"] = _image(_get(t, "image"), f"{what}.texture.image")
        if kind == "stretch":
            tex["region"] = _window(_get(t, "region"), "region", strict=False)
        if kind == "sphere":
            if _get(t, "variant") not in ("lecture", "atan2"):
                raise _inv("variant")
            tex["variant"] = t["variant"]
        if kind == "triangle":
            for k in ("a", "b", "c"):
                tex[k] = _vec(_get(t, k), 3, k)
            for k in ("ta", "tb", "tc"):
                tex[k] = _vec(_get(t, k), 2, k)
        if kind == "sphere" and surface != "sphere":
            raise _inv("the sphere mapping needs a sphere")
    return {"surface": surface, "params": params, "offset": offset, "extent": extent,
            "color": color, "pattern": pattern, "texture": tex, "bump_image": bump_image}


def parse_scene(s: Any) -> dict:
    if not isinstance(s, dict):
        raise _inv("scene must be an object")
    width, height = _int(_get(s, "width"), "width"), _int(_get(s, "height"), "height")
    if not (1 <= width <= 4096 and 1 <= height <= 4096):
        raise _inv("size")
    view = _window(_get(s, "view"), "view", strict=True)
    background = _vec(_get(s, "background"), 3, "background")
    ambient = _ambient(_get(s, "ambient"))
    light = _vec(_get(s, "light"), 3, "light")
    objs = _get(s, "objects")
    if not isinstance(objs, list):
        raise _inv("objects")
    objects = [_object(o, i) for i, o in enumerate(objs)]
    for o in objects:                          # the parameter ranges: out_of_range
        ob._frame_params(o["surface"], o["params"])
    ob.v_unit(light, "light")
    sx = fdiv(fsub(view[2], view[0]), from_int(width))
    sy = fdiv(fsub(view[3], view[1]), from_int(height))
    if not (math.isfinite(sx) and math.isfinite(sy)):
        raise SpecError("out_of_range", "view size overflows")
    return {"width": width, "height": height, "view": view, "background": background,
            "ambient": ambient, "light": light, "objects": objects, "steps": (sx, sy)}


# spec/render.md#textures and #pixel -------------------------------------------------------

def _texel_colour(o: dict, f: dict, tri: Optional[dict]) -> tuple[float, ...]:
    t = o["texture"]
    if t is None:
        return o["color"]
    px, py, _ = f["point"]
    kind = t["kind"]
    if kind == "stripes":
        return COLOURS[ot.op_stripes(px, t["mode"])]
    if kind == "checks":
        return COLOURS[ot.op_checks(px, py, t["mode"])]
    img = t["image"]
    w, h = img["width"], img["height"]
    if kind == "tile":
        i, j = ot.op_tile(px, py, w, h, t["mode"])
    elif kind == "stretch":
        i, j = ot.op_stretch(px, py, t["region"], w, h)
    elif kind == "sphere":
        radius = o["params"].get("radius", 280.0)
        i, j = ot.op_sphere((0.0, 0.0, 0.0), radius, f["point"], w, h, t["variant"])
    else:
        s_, t_ = tri["uv"]
        i, j = ot.op_stretch(s_, t_, (0.0, 0.0, 1.0, 1.0), w, h)
    return tuple(ot.op_sample(img, i, j, 1.0))


def render_pixel(sc: dict, col: int, row: int) -> list[int]:
    sx, sy = sc["steps"]
    view = sc["view"]
    x = fadd(view[0], fmul(from_int(col), sx))
    y = fadd(view[1], fmul(from_int((sc["height"] - 1) - row), sy))
    best = None
    for o in sc["objects"]:
        xo, yo = fsub(x, o["offset"][0]), fsub(y, o["offset"][1])
        e = o["extent"]
        if e is not None and not (e[0] <= xo <= e[2] and e[1] <= yo <= e[3]):
            continue
        f = ob.frame(o["surface"], xo, yo, o["params"])
        if not f["hit"]:
            continue
        tri = None
        t = o["texture"]
        if t is not None and t["kind"] == "triangle":
            tri = ot.op_triangle(t["a"], t["b"], t["c"], f["point"], t["ta"], t["tb"], t["tc"])
            if not tri["inside"]:
                continue
        z = fadd(f["point"][2], o["offset"][2])
        if best is None or z > best[3]:
            best = (o, f, tri, z)
    if best is None:
        return [quantise(c) for c in sc["background"]]
    o, f, tri, _ = best
    normal = f["n"]
    p = None
    if o["pattern"] is not None:
        p = ob.pattern(o["pattern"], f["uu"], f["vv"])
    elif o["bump_image"] is not None:
        bi = o["bump_image"]
        p = ob.image_gradient(bi["image"], ot.cast_floor_int32(f["uu"]), ot.cast_floor_int32(f["vv"]),
                              bi["scale"], bi["edge"])
    if p is not None:
        try:
            normal = ob.apply(f["n"], f["du"], f["dv"], p["bu"], p["bv"])
        except SpecError as e:
            if e.code != "degenerate":
                raise
    return shade(normal, sc["light"], _texel_colour(o, f, tri), sc["ambient"])


def render(scene: Any) -> dict:
    sc = parse_scene(scene)
    pixels: list[int] = []
    for row in range(sc["height"]):
        for col in range(sc["width"]):
            pixels.extend(render_pixel(sc, col, row))
    return {"width": sc["width"], "height": sc["height"], "channels": 3, "maxval": 255, "pixels": pixels}


def uses_libm(scene: dict) -> bool:
    return any(o.get("surface") == "sphere" for o in scene.get("objects", []))


# spec/render.md#exactness: libm robustness -------------------------------------------------

def _moved(fn, k: int):
    def g(*a):
        x = fn(*a)
        step = next_up if k > 0 else next_down
        for _ in range(abs(k)):
            x = step(x)
        return x
    return g


@contextlib.contextmanager
def libm_offset(k_acos: int, k_atan: int) -> Iterator[None]:
    """Every acos result moved k_acos ulps and every atan/atan2 result k_atan ulps."""
    saved = (ob.acos_rn, ob.atan_rn, ot.cr_acos, ot.cr_atan, ot.cr_atan2)
    ob.acos_rn, ot.cr_acos = _moved(saved[0], k_acos), _moved(saved[2], k_acos)
    ob.atan_rn, ot.cr_atan, ot.cr_atan2 = (_moved(saved[1], k_atan), _moved(saved[3], k_atan),
                                           _moved(saved[4], k_atan))
    try:
        yield
    finally:
        ob.acos_rn, ob.atan_rn, ot.cr_acos, ot.cr_atan, ot.cr_atan2 = saved


OFFSETS = [(k, k) for k in (-8, -1, 1, 8)]


def libm_robust(scene: dict, image: dict) -> bool:
    """The same image with every libm result (both functions together) moved -8, -1, +1, +8 ulps."""
    for ka, kt in OFFSETS:
        with libm_offset(ka, kt):
            if render(scene)["pixels"] != image["pixels"]:
                return False
    return True


SPEC_OPS = {"render.shade": spec_shade, "render.scene": lambda a: render(_get(a, "scene"))}


def spec_call(op: str, args: Any) -> tuple[str, Any]:
    try:
        return "result", SPEC_OPS[op](args)
    except SpecError as e:
        return "error", e.code
