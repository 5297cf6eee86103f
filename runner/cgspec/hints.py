"""Naming the likely bug: failures grouped by their vectors' flags, and the documented mistakes
of runner/cgspec/vectors/hints.json that a run's failures match.

A hint is data: an op (or "*"), a kind from KINDS, the kind's parameters and a text. A hint is
shown for an op when its predicate holds for at least `min_share` of that op's failures (and
for at least one), unless a more specific hint it lists in `unless` is shown too.
"""

from __future__ import annotations

import json
import math
from collections import Counter, defaultdict
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable, Optional

from .compare import as_double
from .paths import ROOT
from .catalogue import catalogue
from .run import PASSING, CaseResult, judge

HINTS_FILE = Path(__file__).parent / "vectors" / "hints.json"


def _value_map(h: dict[str, Any], r: CaseResult) -> bool:
    want = r.case.data.get("expect")
    return isinstance(want, int) and str(want) in h["map"] and r.got == h["map"][str(want)]


def _numbers(v: Any, path: str = "") -> list[tuple[str, Any]]:
    if isinstance(v, dict):
        return [x for k, w in v.items() for x in _numbers(w, f"{path}.{k}")]
    if isinstance(v, list):
        return [x for i, w in enumerate(v) for x in _numbers(w, f"{path}[{i}]")]
    return [(path, v)]


def _zero_sign(h: dict[str, Any], r: CaseResult) -> bool:
    """Every differing number is a zero of the other sign (and there is at least one)."""
    flipped = 0
    for d in r.diffs:
        ws, gs = _numbers(d.want), _numbers(d.got)
        if len(ws) != len(gs):
            return False
        for (_, w), (_, g) in zip(ws, gs):
            if w == g and type(w) is type(g) and not isinstance(w, float):
                continue                        # equal strings, bools, nulls, ints
            w, g = as_double(w), as_double(g)
            if w is None or g is None or w != g:
                return False
            if math.copysign(1.0, w) != math.copysign(1.0, g):
                flipped += 1
    return flipped > 0


def _tolerant(h: dict[str, Any], r: CaseResult) -> bool:
    """A strict failure that the tolerant level would pass: it differs by rounding only."""
    if r.outcome != "fail" or "expect" not in r.case.data:
        return False
    outcome, _, _ = judge(r.case, {"type": "result", "value": r.got}, "tolerant", catalogue())
    return outcome in PASSING


def _flag(h: dict[str, Any], r: CaseResult) -> bool:
    return h["flag"] in r.case.data.get("flags", [])


def _row_flip(h: dict[str, Any], r: CaseResult) -> bool:
    want, got, n = r.case.data.get("expect"), r.got, r.case.args.get(h["arg"])
    return (isinstance(want, list) and isinstance(got, list) and len(want) == len(got) == 2
            and isinstance(n, int) and got[0] == want[0] and got[1] == n - 1 - want[1] != want[1])


KINDS: dict[str, Callable[[dict[str, Any], CaseResult], bool]] = {
    "value-map": _value_map, "zero-sign": _zero_sign, "tolerant": _tolerant, "flag": _flag,
    "row-flip": _row_flip,
}


@lru_cache(maxsize=1)
def load_hints(path: Path = HINTS_FILE) -> tuple[dict[str, Any], ...]:
    hints = tuple(json.loads(path.read_text(encoding="utf-8"))["hints"])
    for h in hints:
        if h["kind"] not in KINDS:
            raise ValueError(f"hint {h['id']}: unknown kind {h['kind']!r} (known: {', '.join(KINDS)})")
    return hints


@lru_cache(maxsize=None)
def file_notes(file: str) -> dict[str, str]:
    p = Path(file) if Path(file).is_absolute() else ROOT / file
    try:
        return json.loads(p.read_text(encoding="utf-8")).get("notes", {})
    except (OSError, ValueError):
        return {}


@dataclass
class OpExplanation:
    op: str
    failed: int
    total: int
    flags: list[tuple[str, int, str]]       # (flag, failures with it, the note's text)
    hints: list[tuple[str, int, str]]       # (hint id, failures it matches, text)


def explain(results: list[CaseResult], hints: Optional[tuple[dict[str, Any], ...]] = None,
            top_flags: int = 6) -> list[OpExplanation]:
    """Per op with failures: the flags of the failing vectors (most common first) and the
    hints whose predicate holds for enough of them."""
    hints = load_hints() if hints is None else hints
    total = Counter(r.case.op for r in results)
    failing: dict[str, list[CaseResult]] = defaultdict(list)
    for r in results:
        if r.outcome == "fail":
            failing[r.case.op].append(r)
    out = []
    for op in sorted(failing):
        rs = failing[op]
        flags = Counter(f for r in rs for f in r.case.data.get("flags", []))
        notes: dict[str, str] = {}
        for r in rs:
            notes.update(file_notes(r.case.file))
        shown = [(f, n, notes.get(f, "")) for f, n in flags.most_common(top_flags)]
        matched = []
        for h in hints:
            if h["op"] not in ("*", op):
                continue
            n = sum(1 for r in rs if KINDS[h["kind"]](h, r))
            if n and n >= h.get("min_share", 0.5) * len(rs):
                matched.append((h["id"], n, h["text"]))
        named = {m[0] for m in matched}
        by_id = {h["id"]: h for h in hints}
        matched = [m for m in matched if not named & set(by_id[m[0]].get("unless", ()))]
        out.append(OpExplanation(op, len(rs), total[op], shown, matched))
    return out
