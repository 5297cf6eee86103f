"""Protocol bindings of the texture and uv ops (spec/ops/texture.json).

Every argument is decoded before the library runs, so a mistyped argument is always
invalid_argument, ahead of any out_of_range or degenerate the op itself raises."""

from __future__ import annotations

from .. import texture, uv
from .codec import arg, as_enum, image, integer, number, optional_enum, point, vec3, window

_MODES = texture.MODES


def _mode(a, name="mode", allowed=_MODES):
    return as_enum(arg(a, name), allowed, name)


OPS = {
    "texture.stripes": lambda a: texture.stripes(number(a, "x"), _mode(a)),
    "texture.checks": lambda a: texture.checks(number(a, "x"), number(a, "y"), _mode(a)),
    "texture.tile": lambda a: texture.tile(number(a, "x"), number(a, "y"), integer(a, "width"),
                                           integer(a, "height"), _mode(a)),
    "texture.stretch": lambda a: texture.stretch(number(a, "x"), number(a, "y"), window(a, "region"),
                                                 integer(a, "width"), integer(a, "height"),
                                                 optional_enum(a, "orientation", texture.ORIENTATIONS, "upright")),
    "texture.sample": lambda a: texture.sample(image(a, "image"), integer(a, "h"), integer(a, "v"),
                                               number(a, "full_factor")),
    "uv.plane_basis": lambda a: uv.plane_basis(vec3(a, "n"), vec3(a, "p0"), vec3(a, "p1")),
    "uv.plane_coords": lambda a: uv.plane_coords(vec3(a, "p"), vec3(a, "p0"), vec3(a, "u"), vec3(a, "v")),
    "uv.triangle": lambda a: uv.triangle(vec3(a, "a"), vec3(a, "b"), vec3(a, "c"), vec3(a, "p"),
                                         point(a, "ta"), point(a, "tb"), point(a, "tc")),
    "uv.sphere": lambda a: uv.sphere(vec3(a, "center"), number(a, "radius"), vec3(a, "point"),
                                     integer(a, "width"), integer(a, "height"),
                                     _mode(a, "variant", uv.VARIANTS)),
}
