"""IEEE 754 binary64 by exact rationals: each operation computed exactly in `Fraction`, then
rounded once to the nearest double (ties to even), with IEEE's rules for signed zeros,
infinities and NaN written out. This is what any conforming implementation must produce
for the spec's pinned operation order, computed without sharing code with any of them.

Doubles are carried as Python floats (a float *is* a binary64 value); Python's float
arithmetic never produces a result here, only comparisons (exact) and sign inspection.
"""

from __future__ import annotations

import math
import struct
from fractions import Fraction

NAN = float("nan")
INF = float("inf")


def signbit(x: float) -> bool:
    return math.copysign(1.0, x) < 0


def signed_zero(negative: bool) -> float:
    return -0.0 if negative else 0.0


def signed_inf(negative: bool) -> float:
    return -INF if negative else INF


def isfinite(x: float) -> bool:
    return not (math.isnan(x) or math.isinf(x))


def round_fraction(r: Fraction) -> float:
    """The binary64 nearest to r (ties to even), ±inf on overflow.

    CPython's int/int true division is correctly rounded, also into the subnormal range,
    and raises OverflowError exactly where the rounded value would be infinite. A nonzero
    r that rounds to zero keeps its sign (underflow)."""
    if r == 0:
        return 0.0
    neg = r < 0
    try:
        v = r.numerator / r.denominator
    except OverflowError:
        return signed_inf(neg)
    if v == 0:
        return signed_zero(neg)
    return v


def _with_sign(mag: float, neg: bool) -> float:
    return math.copysign(mag, -1.0 if neg else 1.0)


def fneg(a: float) -> float:
    """Negation flips the sign bit, of zeros and infinities too; exact."""
    if math.isnan(a):
        return NAN
    return _with_sign(abs(a), not signbit(a))


def fabs(a: float) -> float:
    return math.copysign(a, 1.0)


def fadd(a: float, b: float) -> float:
    if math.isnan(a) or math.isnan(b):
        return NAN
    if math.isinf(a) or math.isinf(b):
        if math.isinf(a) and math.isinf(b) and signbit(a) != signbit(b):
            return NAN                      # inf - inf
        return a if math.isinf(a) else b
    s = Fraction(a) + Fraction(b)
    if s == 0:
        # IEEE 754 section 6.3: an exact zero sum is +0 in round-to-nearest, except that
        # (-0) + (-0) is -0. A nonzero sum of doubles never rounds to zero.
        return -0.0 if (a == 0 and b == 0 and signbit(a) and signbit(b)) else 0.0
    return round_fraction(s)


def fsub(a: float, b: float) -> float:
    return fadd(a, fneg(b))


def fmul(a: float, b: float) -> float:
    if math.isnan(a) or math.isnan(b):
        return NAN
    neg = signbit(a) != signbit(b)
    if math.isinf(a) or math.isinf(b):
        return NAN if (a == 0 or b == 0) else signed_inf(neg)      # inf * 0 is NaN
    if a == 0 or b == 0:
        return signed_zero(neg)
    return _with_sign(round_fraction(abs(Fraction(a) * Fraction(b))), neg)


def fdiv(a: float, b: float) -> float:
    if math.isnan(a) or math.isnan(b):
        return NAN
    neg = signbit(a) != signbit(b)
    if math.isinf(a):
        return NAN if math.isinf(b) else signed_inf(neg)
    if math.isinf(b):
        return signed_zero(neg)
    if b == 0:
        return NAN if a == 0 else signed_inf(neg)
    if a == 0:
        return signed_zero(neg)
    return _with_sign(round_fraction(abs(Fraction(a) / Fraction(b))), neg)


def fsqrt(a: float) -> float:
    if math.isnan(a) or a < 0:
        return NAN
    if a == 0 or math.isinf(a):
        return a                            # sqrt(-0) = -0, sqrt(+inf) = +inf
    return sqrt_rounded(Fraction(a))


def fmod(a: float, b: float) -> float:
    """C's fmod: a - trunc(a/b)*b, exact (always representable), with the sign of a."""
    if not (isfinite(a) and isfinite(b)) or b == 0:
        return NAN
    qa, qb = Fraction(a), Fraction(b)
    r = qa - math.trunc(qa / qb) * qb
    if r == 0:
        return signed_zero(signbit(a))
    v = round_fraction(r)
    assert Fraction(v) == r
    return v


def from_int(i: int) -> float:
    """An integer as a double, rounded (exact below 2^53)."""
    return round_fraction(Fraction(i))


def next_up(x: float) -> float:
    return math.nextafter(x, INF)


def next_down(x: float) -> float:
    return math.nextafter(x, -INF)


def _even(x: float) -> bool:
    return (struct.unpack("<q", struct.pack("<d", x))[0] & 1) == 0


def sqrt_rounded(q: Fraction) -> float:
    """The double nearest sqrt(q) for a positive rational q, ties to even, decided by
    comparing q with the exact squares of the midpoints between neighbouring doubles."""
    n, d = q.numerator, q.denominator
    e = 140 - (n.bit_length() - d.bit_length())      # q * 2^e has about 140 bits
    e += e & 1                                        # even, so sqrt(2^e) is a power of 2
    if e >= 0:
        x = round_fraction(Fraction(math.isqrt((n << e) // d), 1 << (e // 2)))
    else:
        x = round_fraction(Fraction(math.isqrt(n // (d << -e)) << (-e // 2)))
    for _ in range(8):                                # the start is within an ulp or two
        hi = (Fraction(x) + Fraction(next_up(x))) / 2
        lo = (Fraction(next_down(x)) + Fraction(x)) / 2
        if hi * hi < q:
            x = next_up(x)
        elif lo * lo > q:
            x = next_down(x)
        else:
            break
    hi = (Fraction(x) + Fraction(next_up(x))) / 2
    lo = (Fraction(next_down(x)) + Fraction(x)) / 2
    assert lo * lo <= q <= hi * hi
    if hi * hi == q:                                  # an exact tie: the even significand
        return x if _even(x) else next_up(x)
    if lo * lo == q:
        return x if _even(x) else next_down(x)
    return x


def c_remainder(a: int, b: int) -> int:
    """C99 6.5.5: a/b truncates toward zero and a == (a/b)*b + a%b."""
    q = abs(a) // abs(b)
    if (a < 0) != (b < 0):
        q = -q
    return a - q * b
