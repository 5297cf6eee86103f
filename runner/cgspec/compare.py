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
    ulps: Optional[int] = None          # None across a sign change, where ulps mean nothing
    abs_diff: Optional[float] = None    # |got - want| for two finite doubles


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
    if kind in ("absrel", "crossrel"):      # crossrel's scale is passed in as `want` terms (below)
        a, r = (float(s) for s in params.split(":")[:2])
        err = abs(got - want)
        bound = max(a, r * abs(want))
        return err <= bound, "" if err <= bound else f"|error| {err:.3g} > {bound:.3g}"
    raise ValueError(f"unknown comparator {comparator!r}")


def _number_diff(path: str, want: Any, got: Any, w: float, g: float, cmp: str, reason: str) -> Diff:
    """A differing number: ulps only where both have one sign (across a sign change the
    ordinal distance is meaningless), the absolute difference always."""
    if not (math.isfinite(w) and math.isfinite(g)):
        return Diff(path, want, got, cmp, reason)
    same_sign = math.copysign(1.0, w) == math.copysign(1.0, g)
    if not same_sign:
        reason = ("-0.0 vs +0.0" if w == g == 0 else "sign differs") + (f"; {reason}" if reason else "")
    return Diff(path, want, got, cmp, reason, ulp_distance(w, g) if same_sign else None, abs(g - w))


def _fmt(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


class _Walker:
    def __init__(self, level: str, context: Optional[dict[str, Any]] = None):
        self.level = level
        self.diffs: list[Diff] = []
        self.context = context or {}    # the case's args, then the expected object's fields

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
        if cmp.startswith("crossrel:") and t == "vec3":
            self.cross(want, got, cmp, path)
        elif t == "number":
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
            self.diffs.append(_number_diff(path, want, got, w, g, cmp, reason))

    def cross(self, want: Any, got: Any, cmp: str, path: str) -> None:
        """`crossrel:A:R:u:v`: want is u x v; component i may be off by max(A, R * the size of its
        two products |u_j v_k| + |u_k v_j|), not of their difference (spec/numerics.md#comparators)."""
        _, a, r, u_name, v_name = cmp.split(":")
        u, v = self.context.get(u_name), self.context.get(v_name)
        if u is None or v is None:
            raise ValueError(f"{cmp}: the case has no {u_name!r} or {v_name!r} to scale by")
        if not (isinstance(got, list) and len(got) == 3 and isinstance(want, list) and len(want) == 3):
            self.diffs.append(Diff(path, want, got, "exact", "array lengths differ"))
            return
        for i in range(3):
            j, k = (i + 1) % 3, (i + 2) % 3
            w, g = as_double(want[i]), as_double(got[i])
            if w is None or g is None:
                self.diffs.append(Diff(f"{path}[{i}]", want[i], got[i], cmp, "expected a number"))
                continue
            if not math.isfinite(g):
                self.diffs.append(Diff(f"{path}[{i}]", want[i], got[i], cmp, "non-finite result"))
                continue
            scale = abs(float(u[j]) * float(v[k])) + abs(float(u[k]) * float(v[j]))
            bound = max(float(a), float(r) * scale)
            err = abs(g - w)
            if not err <= bound:
                self.diffs.append(_number_diff(f"{path}[{i}]", want[i], got[i], w, g, cmp,
                                               f"|error| {err:.3g} > {bound:.3g}"))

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


def compare(want: Any, got: Any, result_node: dict[str, Any], level: str,
            default: Optional[str] = None, args: Optional[dict[str, Any]] = None) -> list[Diff]:
    """Differences between an expected value and a result under the level's comparators
    (`default`: the comparator of a field that declares none; the catalogue's by default);
    `args` (the case's arguments) are what a `crossrel` comparator may name besides the
    expected object's own fields."""
    context = dict(args or {})
    if isinstance(want, dict):
        context.update(want)
    w = _Walker(level, context)
    w.node(want, got, result_node, default or catalogue().default_comparator(level), "")
    return w.diffs


# --- the tolerant rule of clip.cohen_sutherland (spec/clip.md#cs-tolerant) ----------------

def _close(a: Any, b: Any, cmp: str) -> bool:
    return (isinstance(a, list) and isinstance(b, list) and len(a) == len(b) == 2
            and all(as_double(x) is not None and as_double(y) is not None
                    and check_double(as_double(x), as_double(y), cmp)[0] for x, y in zip(a, b)))


def _replay(p0: Any, p1: Any, steps: Any, cmp: str) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The steps that move their endpoint by more than the tolerance, and the final endpoints."""
    at = {"p0": p0, "p1": p1}
    kept = []
    for s in steps if isinstance(steps, list) else []:
        if not isinstance(s, dict) or s.get("endpoint") not in at:
            kept.append(s)
            continue
        if not _close(at[s["endpoint"]], s.get("point"), cmp):
            kept.append(s)
        at[s["endpoint"]] = s.get("point")
    return kept, at


def _outside_bits(p: Any, w: dict[str, Any]) -> int:
    """Which sides of the closed window p is strictly outside of (bit per side, any numbering)."""
    x, y = float(p[0]), float(p[1])
    return ((y > w["ymax"]) << 3) | ((y < w["ymin"]) << 2) | ((x > w["xmax"]) << 1) | (x < w["xmin"])


def _same_steps(want: list, got: list, item: dict[str, Any], level: str, path: str) -> list[Diff]:
    w = _Walker(level)
    if len(want) != len(got):
        return [Diff(path, want, got, "exact", "array lengths differ (after dropping steps within tolerance)")]
    for i, (a, b) in enumerate(zip(want, got)):
        w.node(a, b, item, catalogue().default_comparator(level), f"{path}[{i}]")
    return w.diffs


def cs_tolerant(want: Any, got: Any, node: dict[str, Any], args: dict[str, Any], level: str) -> list[Diff]:
    """Differences left under spec/clip.md#cs-tolerant: steps that move an endpoint by no more
    than the tolerance are dropped from both lists, and a touch (an accepted single point) may
    be lost to a rejection whose endpoints the implementation's own steps left outside one side."""
    if not (isinstance(want, dict) and isinstance(got, dict)) or "steps" not in want:
        return compare(want, got, node, level, args=args)
    fields = node.get("fields", {})
    item = fields.get("steps", {}).get("items", {})
    cmp = catalogue().default_comparator(level)
    win = args["window"]
    kept_w, at_w = _replay(args["p0"], args["p1"], want["steps"], cmp)
    kept_g, at_g = _replay(args["p0"], args["p1"], got.get("steps"), cmp)
    rest_want = {k: v for k, v in want.items() if k != "steps"}
    if want.get("accepted") == got.get("accepted"):
        return compare(rest_want, got, node, level, args=args) + _same_steps(kept_w, kept_g, item, level, "steps")

    def touch_lost(acc: dict[str, Any], kept_acc: list, rej_at: dict[str, Any], kept_rej: list) -> bool:
        """acc accepted a single point; the rejection's endpoints are outside one side, one of
        them within the tolerance of that point; the rejection's steps begin the accepted ones."""
        point = acc.get("p0")
        return (_close(point, acc.get("p1"), cmp)
                and all(isinstance(rej_at[e], list) and len(rej_at[e]) == 2 for e in ("p0", "p1"))
                and (_outside_bits(rej_at["p0"], win) & _outside_bits(rej_at["p1"], win)) != 0
                and any(_close(point, rej_at[e], cmp) for e in ("p0", "p1"))
                and len(kept_rej) <= len(kept_acc)
                and not _same_steps(kept_acc[:len(kept_rej)], kept_rej, item, level, "steps"))

    if want.get("accepted") is True and got.get("accepted") is False and touch_lost(want, kept_w, at_g, kept_g):
        return []
    if want.get("accepted") is False and got.get("accepted") is True and touch_lost(got, kept_g, at_w, kept_w):
        return []
    return compare(want, got, node, level, args=args)


# the tolerant rules an op's result may declare ("tolerant_rule"), with the section stating each
TOLERANT_RULES = {"cs_tolerant": cs_tolerant}
TOLERANT_RULE_SPEC = {"cs_tolerant": "spec/clip.md#cs-tolerant"}
