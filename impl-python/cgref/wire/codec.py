"""Decoding of argument values and encoding of results."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from ..clip import Window
from ..errors import invalid

NONFINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


def arg(args: dict[str, Any], name: str) -> Any:
    if not isinstance(args, dict) or name not in args:
        raise invalid(f"missing argument {name!r}")
    return args[name]


def as_number(v: Any, what: str) -> float:
    if isinstance(v, bool):
        raise invalid(f"{what} must be a number, not a boolean")
    if isinstance(v, float):
        return v
    if isinstance(v, int):
        try:
            return float(v)
        except OverflowError:   # an integer token beyond binary64: read as infinity, like strtod
            return math.inf if v > 0 else -math.inf
    if isinstance(v, str) and v in NONFINITE:
        return NONFINITE[v]
    raise invalid(f"{what} must be a number")


INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1


def as_int(v: Any, what: str) -> int:
    """A JSON integer token within int64 (spec/numerics.md); the op checks any narrower range."""
    if isinstance(v, bool) or not isinstance(v, int):
        raise invalid(f"{what} must be an integer")
    if not INT64_MIN <= v <= INT64_MAX:
        raise invalid(f"{what} is outside the range of a 64-bit integer")
    return v


def as_vector(v: Any, n: int, what: str) -> tuple[float, ...]:
    if not isinstance(v, list) or len(v) != n:
        raise invalid(f"{what} must be an array of {n} numbers")
    return tuple(as_number(c, what) for c in v)


def as_enum(v: Any, allowed: tuple[str, ...], what: str) -> str:
    if not isinstance(v, str) or v not in allowed:
        raise invalid(f"{what} must be one of {', '.join(allowed)}")
    return v


def as_window(v: Any, what: str) -> Window:
    if not isinstance(v, dict):
        raise invalid(f"{what} must be an object with xmin, ymin, xmax, ymax")
    return Window(*(as_number(arg(v, k), f"{what}.{k}") for k in ("xmin", "ymin", "xmax", "ymax")))


def as_image(v: Any, what: str):
    """An image object {width, height, channels, maxval, pixels} (spec/numerics.md).

    Only the JSON shape is checked here (five keys, integers, a list of integers); the
    value rules (channels 1 or 3, maxval range, pixel count, samples <= maxval) belong
    to the op's own validation, e.g. cgref.texture.check_image."""
    from ..texture import Image
    if not isinstance(v, dict):
        raise invalid(f"{what} must be an image object")
    fields = []
    for k in ("width", "height", "channels", "maxval"):
        fields.append(as_int(arg(v, k), f"{what}.{k}"))
    pixels = arg(v, "pixels")
    if not isinstance(pixels, list):
        raise invalid(f"{what}.pixels must be an array of integers")
    return Image(*fields, tuple(as_int(s, f"{what}.pixels[]") for s in pixels))


def number(args: dict[str, Any], name: str) -> float:
    return as_number(arg(args, name), name)


def integer(args: dict[str, Any], name: str) -> int:
    return as_int(arg(args, name), name)


def point(args: dict[str, Any], name: str) -> tuple[float, float]:
    return as_vector(arg(args, name), 2, name)  # type: ignore[return-value]


def vec3(args: dict[str, Any], name: str) -> tuple[float, float, float]:
    return as_vector(arg(args, name), 3, name)  # type: ignore[return-value]


def window(args: dict[str, Any], name: str) -> Window:
    return as_window(arg(args, name), name)


def image(args: dict[str, Any], name: str):
    return as_image(arg(args, name), name)


def enum(args: dict[str, Any], name: str, allowed: tuple[str, ...]) -> str:
    return as_enum(arg(args, name), allowed, name)


def optional_enum(args: dict[str, Any], name: str, allowed: tuple[str, ...], default: str) -> str:
    """An optional enum argument (spec/numerics.md#numbers-in-json): absent means the default."""
    return default if isinstance(args, dict) and name not in args else enum(args, name, allowed)


def encode(value: Any) -> Any:
    """Library value -> JSON value: dataclasses to objects, tuples to arrays, non-finite to strings."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: encode(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, (list, tuple)):
        return [encode(v) for v in value]
    if isinstance(value, dict):
        return {k: encode(v) for k, v in value.items()}
    if isinstance(value, float) and not math.isfinite(value):
        return "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
    return value
