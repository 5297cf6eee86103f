"""JSON <-> library types for protocol v1 (spec/numerics.md#numbers-in-json).

`OPS` maps each op name to a function of the call's `args` object that returns the
JSON-ready result. Each area registers its ops in its own module.
"""

from __future__ import annotations

from typing import Any, Callable

from . import bump as _bump
from . import clip as _clip
from . import ppm as _ppm
from . import render as _render
from . import texture as _texture
from . import uv as _uv
from .codec import encode

OPS: dict[str, Callable[[dict[str, Any]], Any]] = {}
for _area in (_clip, _bump, _texture, _uv, _ppm, _render):
    OPS.update(_area.OPS)


def call(op: str, args: dict[str, Any]) -> Any:
    """Run one op on decoded JSON args; raises KeyError for an unknown op, CgError for bad input."""
    return encode(OPS[op](args))
