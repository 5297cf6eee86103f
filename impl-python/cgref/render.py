"""Rendering the lecture's pictures: spec/render.md, one function per section.

Nothing here is a new geometric algorithm: frames, patterns, perturbed normals, texels and
mappings are the functions of cgref.bump, cgref.texture and cgref.uv; this module only
adds the light model (shade), the pixel grid and the nearest-hit rule.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Optional

from . import bump, texture, uv
from .clip import Window
from .errors import CgError, invalid
from .ppm import Image
from .texture import Image as Texels
from .vec3 import Vec3, dot

MAX_SIDE = 4096
TEXTURE_KINDS = ("stripes", "checks", "tile", "stretch", "sphere", "triangle")
COLOURS = {"red": (1.0, 0.0, 0.0), "blue": (0.0, 0.0, 1.0),
           "cyan": (0.0, 1.0, 1.0), "magenta": (1.0, 0.0, 1.0)}
UNIT_SQUARE = Window(0.0, 0.0, 1.0, 1.0)
ORIGIN = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Texture:
    kind: str
    mode: str = "periodic"                   # stripes, checks, tile
    image: Optional[Texels] = None           # tile, stretch, sphere, triangle
    region: Optional[Window] = None          # stretch
    variant: str = "atan2"                   # sphere
    corners: tuple[Vec3, Vec3, Vec3] = (ORIGIN, ORIGIN, ORIGIN)          # triangle a, b, c
    coords: tuple[tuple[float, float], ...] = ((0.0, 0.0), (0.0, 0.0), (0.0, 0.0))  # ta, tb, tc


@dataclass(frozen=True)
class BumpImage:
    """A gray image as a height map (spec/bump.md#image-gradient), sampled at the frame's
    floor(uu), floor(vv)."""
    image: Texels
    scale: float
    edge: str


@dataclass(frozen=True)
class SceneObject:
    surface: str
    color: Vec3
    params: dict[str, float] = field(default_factory=dict)
    offset: Vec3 = ORIGIN
    extent: Optional[Window] = None
    pattern: Optional[str] = None
    texture: Optional[Texture] = None
    bump_image: Optional[BumpImage] = None


@dataclass(frozen=True)
class Scene:
    width: int
    height: int
    view: Window
    background: Vec3
    ambient: float
    light: Vec3
    objects: tuple[SceneObject, ...]


# spec/render.md#quantise -----------------------------------------------------------------

def quantise(c: float) -> int:
    q = 0.0 if c < 0.0 else (1.0 if c > 1.0 else c)
    return math.floor(q * 255.0 + 0.5)


# spec/render.md#shade --------------------------------------------------------------------

def _finite(v: tuple[float, ...], name: str) -> None:
    if not all(math.isfinite(x) for x in v):
        raise invalid(f"{name} must be finite")


def _check_ambient(ambient: float) -> None:
    if not (math.isfinite(ambient) and 0.0 <= ambient <= 1.0):
        raise invalid("ambient must be a finite number in [0, 1]")


def shade(n: Vec3, light: Vec3, color: Vec3, ambient: float) -> tuple[int, int, int]:
    _finite(n, "n")
    _finite(light, "light")
    _finite(color, "color")
    _check_ambient(ambient)
    m = bump.unit(n, "n")
    l = bump.unit(light, "light")
    c = dot(m, l)
    if not c > 0.0:
        c = 0.0
    k = ambient + (1.0 - ambient) * c
    return (quantise(color[0] * k), quantise(color[1] * k), quantise(color[2] * k))


# spec/render.md#validation ---------------------------------------------------------------

def _check_window(w: Window, name: str, strict: bool) -> None:
    _finite(tuple(w), name)
    if strict and not (w.xmin < w.xmax and w.ymin < w.ymax):
        raise invalid(f"{name} must have xmin < xmax and ymin < ymax")
    if not strict and not (w.xmin <= w.xmax and w.ymin <= w.ymax):
        raise invalid(f"{name} is inverted")


def _check_texture(t: Texture, surface: str, name: str) -> None:
    if t.kind not in TEXTURE_KINDS:
        raise invalid(f"{name}.kind must be one of {', '.join(TEXTURE_KINDS)}")
    if t.kind in ("stripes", "checks", "tile") and t.mode not in texture.MODES:
        raise invalid(f"{name}.mode must be lecture or periodic")
    if t.kind == "sphere" and t.variant not in uv.VARIANTS:
        raise invalid(f"{name}.variant must be lecture or atan2")
    if t.kind in ("tile", "stretch", "sphere", "triangle"):
        if t.image is None:
            raise invalid(f"{name}.image is missing")
        texture.check_image(t.image)
        if t.image.width == 0 or t.image.height == 0:
            raise invalid(f"{name}.image is empty")
    if t.kind == "stretch":
        if t.region is None:
            raise invalid(f"{name}.region is missing")
        _check_window(t.region, f"{name}.region", strict=False)
    if t.kind == "sphere" and surface != "sphere":
        raise invalid(f"{name}: the sphere mapping needs the sphere surface")
    if t.kind == "triangle":
        for i, p in enumerate(t.corners):
            _finite(p, f"{name}.{'abc'[i]}")
        for i, p in enumerate(t.coords):
            _finite(p, f"{name}.t{'abc'[i]}")


def check_scene(s: Scene) -> None:
    """Every invalid_argument check, then the parameter ranges, then the light (spec order)."""
    for name, n in (("width", s.width), ("height", s.height)):
        if not 1 <= n <= MAX_SIDE:
            raise invalid(f"{name} must be in [1, {MAX_SIDE}]")
    _check_window(s.view, "view", strict=True)
    _finite(s.background, "background")
    _check_ambient(s.ambient)
    _finite(s.light, "light")
    for i, o in enumerate(s.objects):
        name = f"objects[{i}]"
        if o.surface not in bump.SURFACES:
            raise invalid(f"{name}.surface is unknown")
        for key in bump.PARAM_DEFAULTS[o.surface]:
            if key in o.params and not math.isfinite(o.params[key]):
                raise invalid(f"{name}.params.{key} must be finite")
        _finite(o.offset, f"{name}.offset")
        if o.extent is not None:
            _check_window(o.extent, f"{name}.extent", strict=False)
        _finite(o.color, f"{name}.color")
        if o.pattern is not None and o.pattern not in bump.PATTERNS:
            raise invalid(f"{name}.bump.pattern is unknown")
        if o.bump_image is not None:
            texture.check_image(o.bump_image.image)
            if o.bump_image.image.width == 0 or o.bump_image.image.height == 0:
                raise invalid(f"{name}.bump.image is empty")
            _finite((o.bump_image.scale,), f"{name}.bump.scale")
            if o.bump_image.edge not in bump.EDGES:
                raise invalid(f"{name}.bump.edge must be clamp or wrap")
        if o.texture is not None:
            _check_texture(o.texture, o.surface, f"{name}.texture")
    for o in s.objects:
        bump.frame(o.surface, 0.0, 0.0, o.params)     # the range checks of spec/bump.md#frame-params
    bump.unit(s.light, "light")


# spec/render.md#camera -------------------------------------------------------------------

def pixel_steps(s: Scene) -> tuple[float, float]:
    sx = bump.fin1((s.view.xmax - s.view.xmin) / s.width, "view width")
    sy = bump.fin1((s.view.ymax - s.view.ymin) / s.height, "view height")
    return sx, sy


def pixel(s: Scene, steps: tuple[float, float], col: int, row: int) -> tuple[float, float]:
    v = (s.height - 1) - row
    return s.view.xmin + float(col) * steps[0], s.view.ymin + float(v) * steps[1]


# spec/render.md#textures -----------------------------------------------------------------

def texel_colour(o: SceneObject, f: bump.Frame, tri: Optional[dict]) -> Vec3:
    t = o.texture
    if t is None:
        return o.color
    px, py, _ = f.point
    if t.kind == "stripes":
        return COLOURS[texture.stripes(px, t.mode)]
    if t.kind == "checks":
        return COLOURS[texture.checks(px, py, t.mode)]
    img = t.image
    if t.kind == "tile":
        i, j = texture.tile(px, py, img.width, img.height, t.mode)
    elif t.kind == "stretch":
        i, j = texture.stretch(px, py, t.region, img.width, img.height)
    elif t.kind == "sphere":
        radius = o.params.get("radius", bump.PARAM_DEFAULTS["sphere"]["radius"])
        i, j = uv.sphere(ORIGIN, radius, f.point, img.width, img.height, t.variant)
    else:
        s_, t_ = tri["uv"]
        i, j = texture.stretch(s_, t_, UNIT_SQUARE, img.width, img.height)
    return texture.texel(img, i, j, 1.0)


# spec/render.md#pixel --------------------------------------------------------------------

def render_pixel(s: Scene, steps: tuple[float, float], col: int, row: int) -> tuple[int, int, int]:
    x, y = pixel(s, steps, col, row)
    best = None
    for o in s.objects:
        xo = x - o.offset[0]
        yo = y - o.offset[1]
        e = o.extent
        if e is not None and not (e.xmin <= xo <= e.xmax and e.ymin <= yo <= e.ymax):
            continue
        f = bump.frame(o.surface, xo, yo, o.params)
        if not f.hit:
            continue
        tri = None
        if o.texture is not None and o.texture.kind == "triangle":
            a, b, c = o.texture.corners
            ta, tb, tc = o.texture.coords
            tri = uv.triangle(a, b, c, f.point, ta, tb, tc)
            if not tri["inside"]:
                continue
        z = f.point[2] + o.offset[2]
        if best is None or z > best[3]:
            best = (o, f, tri, z)
    if best is None:
        return (quantise(s.background[0]), quantise(s.background[1]), quantise(s.background[2]))
    o, f, tri, _ = best
    normal = f.n
    g = None
    if o.pattern is not None:
        g = bump.pattern(o.pattern, f.uu, f.vv)
    elif o.bump_image is not None:
        bi = o.bump_image
        g = bump.sample_gradient(bi.image, texture.floor_int32(f.uu), texture.floor_int32(f.vv), bi.scale, bi.edge)
    if g is not None:
        try:
            normal = bump.apply(f.n, f.du, f.dv, g.bu, g.bv)
        except CgError as err:
            if err.code != "degenerate":      # the sphere's poles: keep the unperturbed normal
                raise
    return shade(normal, s.light, texel_colour(o, f, tri), s.ambient)


# spec/render.md#scene --------------------------------------------------------------------

def scene(s: Scene) -> Image:
    check_scene(s)
    steps = pixel_steps(s)
    pixels: list[int] = []
    for row in range(s.height):
        for col in range(s.width):
            pixels.extend(render_pixel(s, steps, col, row))
    return Image(s.width, s.height, 3, 255, tuple(pixels))
