"""Pinned numeric helpers (spec/numerics.md)."""

from __future__ import annotations

import math

from .errors import invalid, out_of_range

INT32_MIN = -2147483648
INT32_MAX = 2147483647


def all_finite(*values: float) -> bool:
    """Every value is neither NaN nor infinite."""
    return all(math.isfinite(x) for x in values)


def clamp(v: float, lo: float, hi: float) -> float:
    """`lo if v < lo else (hi if v > hi else v)`: written out so the zero kept is pinned."""
    if v < lo:
        return lo
    if v > hi:
        return hi
    return v


def clamp_between(v: float, a: float, b: float) -> float:
    """Clamp v into the interval spanned by a and b, in either order."""
    return clamp(v, a, b) if a <= b else clamp(v, b, a)


def trunc_int32(x: float) -> int:
    """C's `(int)x`: round toward zero; NaN is invalid, outside int32 out of range."""
    if math.isnan(x):
        raise invalid("NaN where the lecture casts to int")
    if math.isinf(x):
        raise out_of_range(f"{x} cast to int")
    i = math.trunc(x)
    if i < INT32_MIN or i > INT32_MAX:
        raise out_of_range(f"{x!r} is outside int32")
    return i


def c_rem(a: int, b: int) -> int:
    """C's `%`: the remainder takes the sign of the dividend (C99 6.5.5)."""
    r = abs(a) % abs(b)
    return -r if a < 0 else r


def floor_mod(a: int, b: int) -> int:
    """The periodic modulus: 0 <= r < b for b > 0."""
    return a % b
