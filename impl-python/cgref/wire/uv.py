"""Protocol bindings of the uv ops (spec/ops/uv.json).

Every argument is decoded before the library runs, so a mistyped argument is always
invalid_argument, ahead of any out_of_range or degenerate the op itself raises."""

from __future__ import annotations

from .. import uv
from .codec import enum, integer, number, point, vec3

OPS = {
    "uv.plane_basis": lambda a: uv.plane_basis(vec3(a, "n"), vec3(a, "p0"), vec3(a, "p1")),
    "uv.plane_coords": lambda a: uv.plane_coords(vec3(a, "p"), vec3(a, "p0"), vec3(a, "u"), vec3(a, "v")),
    "uv.triangle": lambda a: uv.triangle(vec3(a, "a"), vec3(a, "b"), vec3(a, "c"), vec3(a, "p"),
                                         point(a, "ta"), point(a, "tb"), point(a, "tc")),
    "uv.sphere": lambda a: uv.sphere(vec3(a, "center"), number(a, "radius"), vec3(a, "point"),
                                     integer(a, "width"), integer(a, "height"),
                                     enum(a, "variant", uv.VARIANTS)),
}
