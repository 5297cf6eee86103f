"""Scores (spec/grading.md#score): partial credit per rubric item, the could-not-run test,
and the explanation of each item at the detail its `show` allows."""

from __future__ import annotations

import json
import platform
import time
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Optional

from .. import __version__
from ..catalogue import catalogue
from ..compare import Diff
from ..run import OUTCOMES, PASSING, CaseResult, ImplRun
from .rubric import Item, Rubric

COULD_NOT_RUN = "could not run"
BROKEN = ("crash", "timeout", "protocol-error")


@dataclass
class ItemScore:
    item: Item
    results: list[CaseResult]
    points: float                       # the item's points after the rubric's scaling

    @property
    def total(self) -> int:
        return len(self.results)

    @property
    def passed(self) -> int:
        return sum(r.outcome in PASSING for r in self.results)

    @property
    def counts(self) -> Counter:
        return Counter(r.outcome for r in self.results)

    @property
    def score(self) -> float:
        return round(self.points * self.passed / self.total, 4) if self.total else 0.0

    @property
    def max_score(self) -> float:
        return round(self.points, 4)

    @property
    def full(self) -> bool:
        return self.total > 0 and self.passed == self.total


@dataclass
class Grade:
    label: str
    command: str
    submission: Optional[str]
    rubric: Rubric
    items: list[ItemScore]
    provenance: dict[str, Any]
    run: Optional[ImplRun] = None
    build: Optional[dict[str, Any]] = None      # BuildResult.as_dict()
    sandbox: Optional[dict[str, Any]] = None
    could_not_run: Optional[str] = None         # the reason, when the program could not run
    could_not_run_detail: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    started: float = field(default_factory=time.time)
    seconds: float = 0.0

    @property
    def score(self) -> float:
        return round(sum(i.score for i in self.items), 4)

    @property
    def max_score(self) -> float:
        return round(sum(i.max_score for i in self.items), 4)

    @property
    def fraction(self) -> float:
        return self.score / self.max_score if self.max_score else 0.0

    @property
    def gradable(self) -> bool:
        return self.could_not_run is None

    def results(self) -> list[CaseResult]:
        return [r for i in self.items for r in i.results]

    def counts(self) -> Counter:
        return Counter(r.outcome for r in self.results())

    def summary_line(self) -> str:
        head = f"{self.label}: {fmt_points(self.score)} / {fmt_points(self.max_score)} points"
        if self.could_not_run:
            head += f" — {COULD_NOT_RUN}: {self.could_not_run}"
        return head


def fmt_points(x: float) -> str:
    return f"{x:.2f}".rstrip("0").rstrip(".") if x != int(x) else str(int(x))


def provenance(vectors_sha256: str, case_files: list[str], rubric: Rubric, seed: Optional[int],
               level: str) -> dict[str, Any]:
    cat = catalogue()
    return {"suite": "cgspec", "runner_version": __version__, "catalogue_version": cat.version,
            "protocol": cat.protocol, "vectors_sha256": vectors_sha256, "case_files": case_files,
            "seed": seed, "level": level, "rubric": rubric.source, "rubric_sha256": rubric.sha256,
            "python": platform.python_version(),
            "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "sandbox": "not set up", "sandbox_layers": []}


def score_items(rubric: Rubric, by_item: dict[int, list[CaseResult]]) -> tuple[list[ItemScore], list[str]]:
    """ItemScores for the items that have vectors (an item with none is left out, with a note),
    the points scaled to the rubric's total if it sets one."""
    notes = []
    kept = []
    empty = []
    for i, item in enumerate(rubric.items):
        results = by_item.get(i, [])
        if not results:
            empty.append(item.name)
            continue
        kept.append((item, results))
    if len(empty) == 1:
        notes.append(f"rubric item {empty[0]!r} selects no vectors in this vector set; it is left out")
    elif empty:
        notes.append(f"{len(empty)} rubric items select no vectors in this vector set and are left out: "
                     + ", ".join(repr(n) for n in empty[:6]) + (f", … ({len(empty) - 6} more)" if len(empty) > 6 else ""))
    raw = sum(item.points for item, _ in kept)
    scale = rubric.total / raw if rubric.total is not None and raw > 0 else 1.0
    return [ItemScore(item, results, item.points * scale) for item, results in kept], notes


def detect_could_not_run(results: list[CaseResult], first_shown: bool = True) -> Optional[tuple[str, CaseResult]]:
    """A run that never got one well-formed answer: every case crashed, timed out or broke the
    protocol, or was not run because the runner gave up on the program after such failures.
    (reason, the first case) or None."""
    if not results or not all(r.outcome in BROKEN + ("not-run",) for r in results):
        return None
    tried = [r for r in results if r.outcome != "not-run"]
    if not tried:           # nothing was tried: not a verdict on the program
        return None
    first = tried[0]
    kinds = Counter(r.outcome for r in tried)
    skipped = len(results) - len(tried)
    if len(kinds) == 1:
        what = {"crash": "crashed", "timeout": "timed out", "protocol-error": "broke the protocol"}[first.outcome]
        reason = (f"the program {what} on every one of the {len(tried)} vectors it was given" if skipped else
                  f"the program {what} on every one of the {len(results)} vectors")
    else:
        reason = (f"the program answered none of the {len(tried)} vectors it was given (" if skipped else
                  f"the program answered none of the {len(results)} vectors (") \
            + ", ".join(f"{n} {k}" for k, n in kinds.most_common()) + ")"
    if skipped:
        reason += f"; the runner gave up on it and did not run the other {skipped}"
    if first.note and first_shown:      # a hidden vector's note may quote the program, which saw its args
        reason += f"; first: {first.note}"
    return reason, first


# --- explanations -------------------------------------------------------------------------

def compact(v: Any, limit: int = 400) -> str:
    s = json.dumps(v, separators=(",", ":"), allow_nan=True, ensure_ascii=False)
    return s if len(s) <= limit else s[:limit] + f"… ({len(s)} chars)"


def spec_anchor(op: str, fallback: str = "") -> str:
    o = catalogue().ops.get(op)
    return o.spec if o else fallback


def diff_line(d: Diff) -> str:
    ulps = "" if d.ulps is None else f", {d.ulps} ulps"
    return f"    {d.path or '(value)'}: expected {compact(d.want, 120)}, got {compact(d.got, 120)} [{d.comparator}{ulps}] {d.reason}"


def case_text(r: CaseResult, show: str, output: bool = True) -> list[str]:
    """One failing case at the detail `show` allows (never the expected value below diff); the
    program's own output only if `output` (see Grade.output_shown)."""
    if show == "none":
        return []
    lines = [f"- {r.case.id}: {r.outcome}"]
    if show == "diff":
        if r.case.description:
            lines.append(f"    {r.case.description}")
        lines.append(f"    args: {compact(r.case.args)}")
        if "expect_error" in r.case.data:
            exp = r.case.data["expect_error"] + (f" (detail {r.case.data['expect_detail']})"
                                                 if "expect_detail" in r.case.data else "")
            lines.append(f"    expected: error {exp}")
        elif "expect" in r.case.data:
            lines.append(f"    expected: {compact(r.case.data['expect'])}")
        if r.got is not None:
            lines.append(f"    got: {compact(r.got)}")
        lines.extend(diff_line(d) for d in r.diffs[:12])
        if len(r.diffs) > 12:
            lines.append(f"    … {len(r.diffs) - 12} more differing fields")
        if r.note:
            lines.append(f"    note: {r.note}")
    else:  # answer: the question and the program's answer only
        lines.append(f"    args: {compact(r.case.args)}")
        if r.got is not None:
            lines.append(f"    your program answered: {compact(r.got)}")
        if r.outcome in BROKEN and r.note:
            lines.append(f"    note: {r.note}")
    for d in r.diagnostics[:8] if output else ():
        lines.append(f"    | {d[:300]}")
    if output and len(r.diagnostics) > 8:
        lines.append(f"    | … {len(r.diagnostics) - 8} more lines of your program's output")
    return lines


def item_text(s: ItemScore, max_shown: int, output: bool = True) -> str:
    """The explanation of one rubric item: the score, the counts, the failing cases."""
    op = s.item.op
    spec = spec_anchor(op)
    c = s.counts
    lines = [f"{s.passed} of {s.total} vectors passed: {fmt_points(s.score)} of {fmt_points(s.max_score)} points.",
             f"Spec: {spec}"]
    if not s.full:
        lines.append("Outcomes: " + ", ".join(f"{c[o]} {o}" for o in OUTCOMES if c[o]))
    if c["unsupported"] == s.total:
        fn = op.replace(".", "_")
        lines.append(f"Your program answers `unsupported` for {op} (or leaves it out of its hello): "
                     f"implement it ({fn} in the starter kit), as {spec} specifies.")
    elif c["unsupported"]:
        lines.append(f"{c['unsupported']} vectors were answered `unsupported`.")
    bad = [r for r in s.results if r.outcome not in PASSING and r.outcome != "unsupported"]
    if bad:
        if s.item.show == "none":
            lines.append(f"{len(bad)} vectors failed; their details are hidden for this test.")
        else:
            lines.append("")
            lines.append("Failing vectors" + (" (your answers only; the expected values are hidden):"
                                              if s.item.show == "answer" else ":"))
            for r in bad[:max_shown]:
                lines.extend(case_text(r, s.item.show, output))
            if len(bad) > max_shown:
                lines.append(f"… and {len(bad) - max_shown} more failing vectors.")
    return "\n".join(lines)


def could_not_run_text(g: Grade) -> str:
    lines = [f"Your program could not be run, so every test scores 0: {g.could_not_run}."]
    if g.build and not g.build.get("ok", True):
        lines.append("")
        lines.append(f"Build command: {g.build['command']}")
        lines.append(f"Build result: {g.build['status']}")
        lines.append("Build output (head and tail):")
        lines.append(g.build.get("output", "")[-20000:] or "(no output)")
    if g.could_not_run_detail:
        lines.append("")
        lines.append("Your program's output:")
        lines.extend(f"| {d[:300]}" for d in g.could_not_run_detail[:40])
    lines.append("")
    lines.append(f"The command run was: {g.command}")
    return "\n".join(lines)


def overall_text(g: Grade) -> str:
    """The top-level output: score, provenance, build log, notes."""
    p = g.provenance
    lines = [f"{g.rubric.title}: {fmt_points(g.score)} / {fmt_points(g.max_score)} points"]
    if g.could_not_run:
        lines.append(f"{COULD_NOT_RUN.capitalize()}: {g.could_not_run}")
    c = g.counts()
    if c:
        lines.append("Vectors: " + ", ".join(f"{c[o]} {o}" for o in OUTCOMES if c[o]))
    lines.append(f"cgspec {p['runner_version']} · catalogue {p['catalogue_version']} · level {p['level']} · "
                 f"seed {p['seed'] if p['seed'] is not None else 'none'} · Python {p['python']} · started {p['started']}")
    lines.append(f"Vectors sha256 {p['vectors_sha256']} · rubric sha256 {p.get('rubric_sha256') or 'none'}")
    lines.append(f"Sandbox: {p.get('sandbox', 'not set up')}")
    if p.get("platform_data"):
        lines.append(f"Platform data: {p['platform_data']}")
    if g.build:
        lines.append(f"Build: `{g.build['command']}`: {g.build['status']} in {g.build['seconds']:.1f} s")
    for n in g.notes:
        lines.append(f"Note: {n}")
    return "\n".join(lines)
