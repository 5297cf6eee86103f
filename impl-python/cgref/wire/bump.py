"""Protocol bindings of the bump ops (spec/ops/bump.json)."""

from __future__ import annotations

from typing import Any

from .. import bump
from ..errors import invalid
from .codec import arg, as_number, enum, image, integer, number, optional_enum, vec3


def _params(a: dict[str, Any]) -> tuple[str, dict[str, float]]:
    """surface and the params it reads; keys the surface does not use are ignored."""
    surface = enum(a, "surface", bump.SURFACES)
    p = arg(a, "params")
    if not isinstance(p, dict):
        raise invalid("params must be an object")
    return surface, {k: as_number(p[k], f"params.{k}")
                     for k in bump.PARAM_DEFAULTS[surface] if k in p}


def _frame(a: dict[str, Any]) -> bump.Frame:
    surface, params = _params(a)
    return bump.frame(surface, number(a, "x"), number(a, "y"), params)


def _apply(a: dict[str, Any]) -> Any:
    """`form` is optional and checked last, in argument order (spec/bump.md#apply-lecture)."""
    vecs = (vec3(a, "n"), vec3(a, "du"), vec3(a, "dv"))
    nums = (number(a, "bu"), number(a, "bv"))
    form = optional_enum(a, "form", bump.APPLY_FORMS, "spec")
    return (bump.apply_lecture if form == "lecture" else bump.apply)(*vecs, *nums)


OPS = {
    "bump.blinn_normal": lambda a: bump.blinn_normal(
        vec3(a, "pu"), vec3(a, "pv"), number(a, "bu"), number(a, "bv"),
        enum(a, "form", bump.FORMS)),
    "bump.exact_normal": lambda a: bump.exact_normal(
        vec3(a, "pu"), vec3(a, "pv"), vec3(a, "nu"), vec3(a, "nv"),
        number(a, "b"), number(a, "bu"), number(a, "bv")),
    "bump.frame": _frame,
    "bump.pattern": lambda a: bump.pattern(
        enum(a, "name", bump.PATTERNS), number(a, "uu"), number(a, "vv")),
    "bump.apply": _apply,
    "bump.image_gradient": lambda a: bump.image_gradient(
        image(a, "image"), integer(a, "u"), integer(a, "v"), number(a, "scale"),
        enum(a, "edge", bump.EDGES)),
}
