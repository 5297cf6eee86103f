"""The named comparators of spec/numerics.md#comparators, the runner's implementation.

`compare(want, got, node, level)` walks the catalogue's result type tree alongside the
expected value and returns the differences; an empty list means the result matches.

The C++ and Rust references carry their own copies (impl-cpp/tests/compare.cpp,
impl-rust/cgref-driver/tests/vectors.rs) because each language's native tests load the
vectors in-process, without Python. The three are held together by one file of comparator
vectors, spec/comparators.json, that each test suite loads and must agree on
(runner/tests/test_compare.py here).
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from typing import Any, Optional

from .catalogue import catalogue

# The one map of the runner between non-finite doubles and their JSON strings (spec/numerics.md#numbers-in-json).
NONFINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


def nonfinite_string(x: float) -> str:
    """The JSON string of a non-finite double."""
    return "NaN" if x != x else ("Infinity" if x > 0 else "-Infinity")


def has_nonfinite(v: Any) -> bool:
    """Whether a JSON value holds a non-finite double, as a string or (read from a bare token) a float."""
    if isinstance(v, str):
        return v in NONFINITE
    if isinstance(v, float):
        return not math.isfinite(v)
    if isinstance(v, list):
        return any(has_nonfinite(x) for x in v)
    if isinstance(v, dict):
        return any(has_nonfinite(x) for x in v.values())
    return False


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
            n = node.get("length", len(want))
            self.sequence(want, got, [node.get("items", {})] * n, cmp, path)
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
            ok = all(isinstance(v, int) and not isinstance(v, bool) for v in (want, got)) and got == want
            if not ok:
                self.diffs.append(Diff(path, want, got, "exact", "integers differ" if isinstance(got, int) else "expected an integer"))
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
        """Arrays of equal length, and of the length the type declares (items)."""
        if not isinstance(got, list) or not isinstance(want, list) or not len(got) == len(want) == len(items):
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


def compare(want: Any, got: Any, result_node: dict[str, Any], level: str,
            default: Optional[str] = None) -> list[Diff]:
    """Differences between an expected value and a result under the level's comparators
    (`default`: the comparator of a field that declares none; the catalogue's by default)."""
    w = _Walker(level)
    w.node(want, got, result_node, default or catalogue().default_comparator(level), "")
    return w.diffs
