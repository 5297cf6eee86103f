"""Protocol bindings of the render ops (spec/ops/render.json): the scene JSON's shape.

Only shapes are checked here (an object, numbers, arrays of the right length, strings);
the value rules and their order are cgref.render.check_scene's."""

from __future__ import annotations

from typing import Any

from .. import bump, render
from ..errors import invalid
from .codec import arg, as_enum, as_image, as_int, as_number, as_vector, as_window, number, vec3


def _opt(obj: dict[str, Any], key: str) -> Any:
    """A key left out and a key given as null are the same (spec/render.md#scene)."""
    return obj.get(key)


def _object(v: Any, what: str) -> dict[str, Any]:
    if not isinstance(v, dict):
        raise invalid(f"{what} must be an object")
    return v


def _texture(v: Any, what: str) -> render.Texture:
    t = _object(v, what)
    kind = as_enum(arg(t, "kind"), render.TEXTURE_KINDS, f"{what}.kind")
    kw: dict[str, Any] = {"kind": kind}
    if kind in ("stripes", "checks", "tile"):
        kw["mode"] = as_enum(arg(t, "mode"), ("lecture", "periodic"), f"{what}.mode")
    if kind in ("tile", "stretch", "sphere", "triangle"):
        kw["image"] = as_image(arg(t, "image"), f"{what}.image")
    if kind == "stretch":
        kw["region"] = as_window(arg(t, "region"), f"{what}.region")
    if kind == "sphere":
        kw["variant"] = as_enum(arg(t, "variant"), ("lecture", "atan2"), f"{what}.variant")
    if kind == "triangle":
        kw["corners"] = tuple(as_vector(arg(t, k), 3, f"{what}.{k}") for k in ("a", "b", "c"))
        kw["coords"] = tuple(as_vector(arg(t, k), 2, f"{what}.{k}") for k in ("ta", "tb", "tc"))
    return render.Texture(**kw)


def _scene_object(v: Any, what: str) -> render.SceneObject:
    o = _object(v, what)
    surface = as_enum(arg(o, "surface"), bump.SURFACES, f"{what}.surface")
    p = _opt(o, "params")
    params = {}
    if p is not None:
        p = _object(p, f"{what}.params")
        params = {k: as_number(p[k], f"{what}.params.{k}") for k in bump.PARAM_DEFAULTS[surface] if k in p}
    offset = _opt(o, "offset")
    extent = _opt(o, "extent")
    b = _opt(o, "bump")
    t = _opt(o, "texture")
    return render.SceneObject(
        surface=surface,
        params=params,
        offset=render.ORIGIN if offset is None else as_vector(offset, 3, f"{what}.offset"),
        extent=None if extent is None else as_window(extent, f"{what}.extent"),
        color=as_vector(arg(o, "color"), 3, f"{what}.color"),
        pattern=None if b is None or "pattern" not in _object(b, f"{what}.bump") else as_enum(
            b["pattern"], bump.PATTERNS, f"{what}.bump.pattern"),
        texture=None if t is None else _texture(t, f"{what}.texture"),
        bump_image=None if b is None or "pattern" in b else render.BumpImage(
            as_image(arg(b, "image"), f"{what}.bump.image"), as_number(arg(b, "scale"), f"{what}.bump.scale"),
            as_enum(arg(b, "edge"), bump.EDGES, f"{what}.bump.edge")))


def scene_arg(a: dict[str, Any]) -> render.Scene:
    s = _object(arg(a, "scene"), "scene")
    objects = arg(s, "objects")
    if not isinstance(objects, list):
        raise invalid("scene.objects must be an array")
    return render.Scene(
        width=as_int(arg(s, "width"), "scene.width"),
        height=as_int(arg(s, "height"), "scene.height"),
        view=as_window(arg(s, "view"), "scene.view"),
        background=as_vector(arg(s, "background"), 3, "scene.background"),
        ambient=as_number(arg(s, "ambient"), "scene.ambient"),
        light=as_vector(arg(s, "light"), 3, "scene.light"),
        objects=tuple(_scene_object(o, f"scene.objects[{i}]") for i, o in enumerate(objects)))


OPS = {
    "render.shade": lambda a: render.shade(vec3(a, "n"), vec3(a, "light"), vec3(a, "color"),
                                           number(a, "ambient")),
    "render.scene": lambda a: render.scene(scene_arg(a)),
}
