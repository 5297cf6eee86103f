"""JSON argument decoding for every oracle (spec/numerics.md#numbers-in-json), written once.

A case's args as the json module reads them (the integer token -0 is the int 0) become
doubles, ints and strings; anything of the wrong JSON shape is SpecError("invalid_argument").
Range and finiteness rules that belong to one op stay with that op.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

from . import SpecError
from .binary64 import isfinite, round_fraction

NONFINITE = {"NaN": float("nan"), "Infinity": float("inf"), "-Infinity": float("-inf")}
INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1


def get(args: Any, name: str) -> Any:
    """The named argument (or field): missing is invalid_argument."""
    if not isinstance(args, dict) or name not in args:
        raise SpecError("invalid_argument", f"missing {name}")
    return args[name]


def number(v: Any, what: str = "a number") -> float:
    """A JSON number or non-finite string as a double; an integer token is the nearest double
    (one that overflows binary64 is not cgspec JSON: invalid_argument)."""
    if type(v) is float:
        return v
    if type(v) is int:
        r = round_fraction(Fraction(v))
        if not isfinite(r):
            raise SpecError("invalid_argument", f"{what}: integer too large")
        return r
    if type(v) is str and v in NONFINITE:
        return NONFINITE[v]
    raise SpecError("invalid_argument", f"{what}: not a number")


def integer(v: Any, what: str = "an int") -> int:
    """An `int` argument: an integer token (no fraction, no exponent, not a boolean) in int64."""
    if type(v) is not int:
        raise SpecError("invalid_argument", f"{what}: not an integer token")
    if not INT64_MIN <= v <= INT64_MAX:
        raise SpecError("invalid_argument", f"{what}: outside int64")
    return v


def numbers(v: Any, n: int, what: str = "a vector") -> tuple[float, ...]:
    """Exactly n numbers (a point, a vec3)."""
    if not isinstance(v, list) or len(v) != n:
        raise SpecError("invalid_argument", f"{what}: not {n} numbers")
    return tuple(number(c, what) for c in v)


def string(v: Any, what: str = "a string") -> str:
    if type(v) is not str:
        raise SpecError("invalid_argument", f"{what}: not a string")
    return v


def enum(v: Any, allowed: tuple[str, ...], what: str = "an enum") -> str:
    if type(v) is not str or v not in allowed:
        raise SpecError("invalid_argument", f"{what}: not one of {', '.join(allowed)}")
    return v
