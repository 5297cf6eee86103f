"""Protocol bindings of the texture ops (spec/ops/texture.json).

Every argument is decoded before the library runs, so a mistyped argument is always
invalid_argument, ahead of any out_of_range or degenerate the op itself raises."""

from __future__ import annotations

from .. import texture
from .codec import enum, image, integer, number, optional_enum, window


OPS = {
    "texture.stripes": lambda a: texture.stripes(number(a, "x"), enum(a, "mode", texture.MODES)),
    "texture.checks": lambda a: texture.checks(number(a, "x"), number(a, "y"), enum(a, "mode", texture.MODES)),
    "texture.tile": lambda a: texture.tile(number(a, "x"), number(a, "y"), integer(a, "width"),
                                           integer(a, "height"), enum(a, "mode", texture.MODES)),
    "texture.stretch": lambda a: texture.stretch(number(a, "x"), number(a, "y"), window(a, "region"),
                                                 integer(a, "width"), integer(a, "height"),
                                                 optional_enum(a, "orientation", texture.ORIENTATIONS, "upright")),
    "texture.sample": lambda a: texture.sample(image(a, "image"), integer(a, "h"), integer(a, "v"),
                                               number(a, "full_factor")),
}
