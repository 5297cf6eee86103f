"""The named comparators of spec/numerics.md#comparators, implemented once.

`compare(want, got, node, level)` walks the catalogue's result type tree alongside the
expected value and returns the differences; an empty list means the result matches.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from typing import Any, Optional

from .catalogue import catalogue

NONFINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


@dataclass
class Diff:
    path: str                 # "p0[1]", "steps[0].point[0]", "" for the whole value
    want: Any
    got: Any
    comparator: str
    reason: str
    ulps: Optional[int] = None


def ordinal(x: float) -> int:
    """Doubles mapped to integers in order, -0.0 and 0.0 both to 0, so ulps are a difference."""
    (i,) = struct.unpack("<q", struct.pack("<d", x))
    return -(i & 0x7FFFFFFFFFFFFFFF) if i < 0 else i


def ulp_distance(a: float, b: float) -> int:
    return abs(ordinal(a) - ordinal(b))


def as_double(v: Any) -> Optional[float]:
    """A JSON number (or non-finite string) as a double; None if it is not one."""
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str) and v in NONFINITE:
        return NONFINITE[v]
    return None


def check_double(want: float, got: float, comparator: str) -> tuple[bool, str]:
    if not math.isfinite(got):
        return False, "non-finite result"
    kind, _, params = comparator.partition(":")
    if kind == "exact":
        same = struct.pack("<d", want) == struct.pack("<d", got)
        return same, "" if same else "bits differ"
    if kind == "ulps":
        n = int(params)
        d = ulp_distance(want, got)
        return d <= n, "" if d <= n else f"{d} ulps apart, bound {n}"
    if kind == "absrel":
        a, r = (float(s) for s in params.split(":"))
        err = abs(got - want)
        bound = max(a, r * abs(want))
        return err <= bound, "" if err <= bound else f"|error| {err:.3g} > {bound:.3g}"
    raise ValueError(f"unknown comparator {comparator!r}")


def _fmt(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


class _Walker:
    def __init__(self, level: str):
        self.level = level
        self.diffs: list[Diff] = []

    def node(self, want: Any, got: Any, node: dict[str, Any], cmp: str, path: str) -> None:
        cmp = node.get("compare", {}).get(self.level, cmp)
        if want is None:
            if got is not None:
                self.diffs.append(Diff(path, want, got, "exact", "expected null"))
            return
        if got is None:
            self.diffs.append(Diff(path, want, got, "exact", "got null"))
            return
        t = node.get("type")
        if t == "number":
            self.number(want, got, cmp, path)
        elif t in ("point", "vec3"):
            n = 2 if t == "point" else 3
            self.sequence(want, got, [{"type": "number"}] * n, cmp, path)
        elif t == "array" and isinstance(want, list):
            item = node.get("items", {})
            self.sequence(want, got, [item] * len(want), cmp, path)
        elif t == "object" and isinstance(want, dict):
            if not isinstance(got, dict):
                self.diffs.append(Diff(path, want, got, "exact", "expected an object"))
                return
            fields = node.get("fields", {})
            for key, w in want.items():
                if key not in got:
                    self.diffs.append(Diff(_fmt(path, key), w, None, "exact", "missing field"))
                else:
                    self.node(w, got[key], fields.get(key, {}), cmp, _fmt(path, key))
        elif t == "int":
            ok = isinstance(got, int) and not isinstance(got, bool) and got == want
            if not ok:
                self.diffs.append(Diff(path, want, got, "exact", "integers differ" if isinstance(got, int) else "expected an integer"))
        elif t == "image" and cmp.startswith("image:"):
            self.diffs.extend(image_diffs(want, got, cmp, path))
        else:  # bool, string, image, base64, or anything without a finer rule: JSON equality
            self.plain(want, got, path, cmp)

    def number(self, want: Any, got: Any, cmp: str, path: str) -> None:
        w, g = as_double(want), as_double(got)
        if w is None or g is None:
            self.diffs.append(Diff(path, want, got, cmp, "expected a number"))
            return
        ok, reason = check_double(w, g, cmp)
        if not ok:
            d = ulp_distance(w, g) if math.isfinite(w) and math.isfinite(g) else None
            self.diffs.append(Diff(path, want, got, cmp, reason, d))

    def sequence(self, want: Any, got: Any, items: list[dict[str, Any]], cmp: str, path: str) -> None:
        if not isinstance(got, list) or not isinstance(want, list) or len(got) != len(want):
            self.diffs.append(Diff(path, want, got, "exact", "array lengths differ"))
            return
        for i, (w, g, item) in enumerate(zip(want, got, items)):
            self.node(w, g, item, cmp, f"{path}[{i}]")

    def plain(self, want: Any, got: Any, path: str, cmp: str) -> None:
        if isinstance(want, dict) and isinstance(got, dict):
            for key, w in want.items():
                if key not in got:
                    self.diffs.append(Diff(_fmt(path, key), w, None, "exact", "missing field"))
                else:
                    self.plain(w, got[key], _fmt(path, key), cmp)
        elif isinstance(want, list) and isinstance(got, list):
            if len(want) != len(got):
                self.diffs.append(Diff(path, want, got, "exact", "array lengths differ"))
            for i, (w, g) in enumerate(zip(want, got)):
                self.plain(w, g, f"{path}[{i}]", cmp)
        elif isinstance(want, float) or isinstance(got, float):
            self.number(want, got, cmp, path)
        elif type(want) is not type(got) or want != got:
            self.diffs.append(Diff(path, want, got, "exact", "values differ"))


@dataclass
class ImageDiff:
    """How two images of the same shape differ (spec/render.md#exactness)."""
    differing: int              # pixels with any sample different
    beyond: int                 # pixels with a sample more than the bound apart
    worst: Optional[tuple[int, int, list[int], list[int]]]   # (column, row, want, got) of the largest difference
    worst_delta: int
    pixels: int


def image_difference(want: dict[str, Any], got: dict[str, Any], bound: int = 0) -> ImageDiff:
    """Per-pixel comparison of two images whose width, height and channels agree."""
    import numpy as np
    w, ch = want["width"], want["channels"]
    if not ch or not want["pixels"]:
        return ImageDiff(0, 0, None, 0, 0)
    a = np.asarray(want["pixels"], dtype=np.int64).reshape(-1, ch)
    b = np.asarray(got["pixels"], dtype=np.int64).reshape(-1, ch)
    delta = np.abs(a - b).max(axis=1)                 # the largest channel difference of each pixel
    worst_delta = int(delta.max())
    worst = None
    if worst_delta:
        p = int(np.argmax(delta))                     # the first pixel with the largest difference
        worst = (p % w, p // w, [int(x) for x in a[p]], [int(x) for x in b[p]])
    return ImageDiff(int(np.count_nonzero(delta)), int(np.count_nonzero(delta > bound)), worst, worst_delta,
                     len(delta))


def image_diffs(want: Any, got: Any, comparator: str, path: str) -> list[Diff]:
    """`image:C:F`: same shape; at most F * pixels pixels with a sample more than C apart."""
    _, c, f = comparator.split(":")
    bound, fraction = int(c), float(f)
    if not isinstance(got, dict) or not isinstance(want, dict):
        return [Diff(path, want, got, comparator, "expected an image object")]
    for key in ("width", "height", "channels", "maxval"):
        if got.get(key) != want.get(key):
            return [Diff(_fmt(path, key), want.get(key), got.get(key), comparator, "image shapes differ")]
    px = got.get("pixels")
    if (not isinstance(px, list) or len(px) != len(want["pixels"])
            or any(isinstance(s, bool) or not isinstance(s, int) for s in px)):
        return [Diff(_fmt(path, "pixels"), None, None, comparator, "pixels is not an array of the right number of integers")]
    d = image_difference(want, got, bound)
    if d.beyond <= fraction * d.pixels:
        return []
    col, row, w_px, g_px = d.worst
    return [Diff(_fmt(path, "pixels"), w_px, g_px, comparator,
                 f"{d.beyond} of {d.pixels} pixels differ by more than {bound} (bound {fraction:g} of the pixels), "
                 f"{d.differing} differ at all; worst at column {col}, row {row}: want {w_px}, got {g_px}")]


def compare(want: Any, got: Any, result_node: dict[str, Any], level: str) -> list[Diff]:
    """Differences between an expected value and a result under the level's comparators."""
    w = _Walker(level)
    w.node(want, got, result_node, catalogue().default_comparator(level), "")
    return w.diffs
