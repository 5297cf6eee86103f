"""3-vectors with a pinned evaluation order (spec/texture.md#vec3).

Every function is one fixed sequence of IEEE binary64 operations, so that a port that
follows the same order gets the same bits. Shared by the texture and bump areas.
"""

from __future__ import annotations

import math

Vec3 = tuple[float, float, float]


def sub(a: Vec3, b: Vec3) -> Vec3:
    """(a.x - b.x, a.y - b.y, a.z - b.z)."""
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a: Vec3, b: Vec3) -> float:
    """(a.x*b.x + a.y*b.y) + a.z*b.z: left to right, no fused multiply-add."""
    return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]


def cross(a: Vec3, b: Vec3) -> Vec3:
    """(a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x)."""
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def div(a: Vec3, s: float) -> Vec3:
    """Each component divided by s (a division, never a multiplication by 1/s)."""
    return (a[0] / s, a[1] / s, a[2] / s)


def norm(a: Vec3) -> float:
    """sqrt(dot(a, a))."""
    return math.sqrt(dot(a, a))


def normalize(a: Vec3) -> Vec3:
    """div(a, norm(a)); the caller checks for a zero or overflowing length first."""
    return div(a, norm(a))

