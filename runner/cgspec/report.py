"""Reports of a run: text (rich), json, junit."""

from __future__ import annotations

import json
import platform
import time
import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Optional, TextIO

from rich.console import Console
from rich.table import Table
from rich.text import Text

from . import __version__
from .catalogue import catalogue
from .compare import Diff
from .run import OUTCOMES, CaseResult, ImplRun

STYLE = {"pass": "green", "acceptable": "cyan", "fail": "red", "error-mismatch": "red",
         "unsupported": "yellow", "crash": "magenta", "timeout": "magenta", "protocol-error": "magenta"}


@dataclass
class RunReport:
    runs: list[ImplRun]
    level: str
    vectors_sha256: str
    case_files: list[str]
    started: float = field(default_factory=time.time)
    finished: float = 0.0

    def all_results(self) -> list[CaseResult]:
        return [r for run in self.runs for r in run.results]

    @property
    def ok(self) -> bool:
        return all(r.passed or r.known_failure for r in self.all_results())

    def header(self) -> dict[str, Any]:
        cat = catalogue()
        return {
            "suite": "cgspec",
            "runner_version": __version__,
            "catalogue_version": cat.version,
            "protocol": cat.protocol,
            "level": self.level,
            "vectors_sha256": self.vectors_sha256,
            "case_files": self.case_files,
            "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(self.started)),
            "seconds": round(self.finished - self.started, 3),
            "python": platform.python_version(),
            "implementations": [
                {"label": run.impl.label,
                 "command": run.impl.command if isinstance(run.impl.command, str) else " ".join(run.impl.command),
                 "hello": run.hello, "starts": run.starts,
                 "counts": dict(Counter(r.outcome for r in run.results))}
                for run in self.runs],
        }


def spec_anchor(r: CaseResult) -> str:
    op = catalogue().ops.get(r.case.op)
    return op.spec if op else r.case.spec


def diff_json(d: Diff) -> dict[str, Any]:
    out = {"path": d.path, "want": d.want, "got": d.got, "comparator": d.comparator, "reason": d.reason}
    if d.ulps is not None:
        out["ulps"] = d.ulps
    return out


def record(r: CaseResult) -> dict[str, Any]:
    data = r.case.data
    rec: dict[str, Any] = {"impl": r.impl, "id": r.case.id, "op": r.case.op, "outcome": r.outcome,
                           "file": r.case.file, "spec": spec_anchor(r),
                           "description": r.case.description, "args": data["args"]}
    for key in ("expect", "expect_error", "expect_detail"):
        if key in data:
            rec[key] = data[key]
    rec["got"] = r.got
    if r.diffs:
        rec["diffs"] = [diff_json(d) for d in r.diffs]
    if r.note:
        rec["note"] = r.note
    if r.known_failure:
        rec["known_failure"] = r.known_failure
    if r.diagnostics:
        rec["diagnostics"] = r.diagnostics
    rec["seconds"] = round(r.seconds, 6)
    return rec


def write_json(rep: RunReport, out: TextIO) -> None:
    doc = {"header": rep.header(), "records": [record(r) for r in rep.all_results()]}
    json.dump(doc, out, indent=1, allow_nan=False)
    out.write("\n")


# --- JUnit -----------------------------------------------------------------------------

def failure_text(r: CaseResult) -> str:
    lines = [f"{r.case.id} ({r.case.op}): {r.outcome}", f"spec: {spec_anchor(r)}"]
    if r.case.description:
        lines.append(f"description: {r.case.description}")
    lines.append("args: " + compact(r.case.args, 2000))
    if "expect_error" in r.case.data:
        lines.append(f"expected error: {r.case.data['expect_error']}")
    elif "expect" in r.case.data:
        lines.append("expected: " + compact(r.case.data["expect"], 2000))
    if r.got is not None:
        lines.append("got: " + compact(r.got, 2000))
    for d in r.diffs:
        lines.append(f"  {d.path or '(value)'}: want {compact(d.want, 200)} got {compact(d.got, 200)}"
                     f" [{d.comparator}{'' if d.ulps is None else f', {d.ulps} ulps'}] {d.reason}")
    if r.note:
        lines.append(f"note: {r.note}")
    lines.extend(r.diagnostics[:50])
    return "\n".join(lines)


def write_junit(rep: RunReport, out: TextIO) -> None:
    root = ET.Element("testsuites", name="cgspec", tests=str(len(rep.all_results())))
    header = rep.header()
    for run in rep.runs:
        counts = Counter(r.outcome for r in run.results if not r.known_failure)
        known = sum(1 for r in run.results if r.known_failure)
        suite = ET.SubElement(root, "testsuite", name=run.impl.label, tests=str(len(run.results)),
                              failures=str(counts["fail"] + counts["error-mismatch"]),
                              errors=str(counts["crash"] + counts["timeout"] + counts["protocol-error"]),
                              skipped=str(counts["unsupported"] + known),
                              time=f"{sum(r.seconds for r in run.results):.3f}")
        props = ET.SubElement(suite, "properties")      # what the run can be reproduced from
        for key in ("runner_version", "catalogue_version", "vectors_sha256", "level"):
            ET.SubElement(props, "property", name=key, value=str(header[key]))
        for r in run.results:
            tc = ET.SubElement(suite, "testcase", name=r.case.id, classname=r.case.op, time=f"{r.seconds:.6f}")
            if r.known_failure:     # like pytest's xfail: skipped, with the reason and what happened
                el = ET.SubElement(tc, "skipped", message=f"known failure: {r.known_failure}", type="known-failure")
                el.text = failure_text(r)
            elif r.outcome in ("fail", "error-mismatch"):
                el = ET.SubElement(tc, "failure", message=short_reason(r), type=r.outcome)
                el.text = failure_text(r)
            elif r.outcome in ("crash", "timeout", "protocol-error"):
                el = ET.SubElement(tc, "error", message=short_reason(r), type=r.outcome)
                el.text = failure_text(r)
            elif r.outcome == "unsupported":
                ET.SubElement(tc, "skipped", message=r.note or "unsupported")
            if r.diagnostics:
                ET.SubElement(tc, "system-out").text = "\n".join(r.diagnostics)
    ET.indent(root)
    out.write(ET.tostring(root, encoding="unicode", xml_declaration=True))
    out.write("\n")


# --- text ------------------------------------------------------------------------------

def compact(v: Any, limit: int = 300) -> str:
    s = json.dumps(v, separators=(",", ":"), allow_nan=True)
    return s if len(s) <= limit else s[:limit] + f"… ({len(s)} chars)"


def short_reason(r: CaseResult) -> str:
    if r.diffs:
        d = r.diffs[0]
        more = f" (+{len(r.diffs) - 1} more)" if len(r.diffs) > 1 else ""
        return f"{d.path or 'value'}: want {compact(d.want, 80)}, got {compact(d.got, 80)}{more}"
    return r.note or r.outcome


def matrix_counts(rep: RunReport) -> tuple[list[str], list[str], dict[tuple[str, str], Counter]]:
    ops = sorted({r.case.op for r in rep.all_results()})
    impls = [run.impl.label for run in rep.runs]
    cells: dict[tuple[str, str], Counter] = {}
    for run in rep.runs:
        for r in run.results:
            cells.setdefault((r.case.op, run.impl.label), Counter())[r.outcome] += 1
    return ops, impls, cells


def cell_text(c: Optional[Counter]) -> Text:
    if not c:
        return Text("—", style="dim")
    t = Text()
    for outcome in OUTCOMES:
        if c[outcome]:
            if t:
                t.append(" ")
            t.append(f"{c[outcome]} {outcome}", style=STYLE[outcome])
    return t


def write_text(rep: RunReport, out: TextIO, max_failures: int = 25, color: Optional[bool] = None) -> None:
    console = Console(file=out, force_terminal=color, no_color=(color is False), width=140,
                      highlight=False, soft_wrap=False)
    h = rep.header()
    console.print(f"cgspec {h['runner_version']} · catalogue {h['catalogue_version']} · protocol {h['protocol']}"
                  f" · level {rep.level} · vectors {rep.vectors_sha256[:12]} · {h['seconds']:.1f} s")
    ops, impls, cells = matrix_counts(rep)
    table = Table(title="op × implementation", show_lines=False)
    table.add_column("op", style="bold")
    for label in impls:
        table.add_column(label)
    for op in ops:
        table.add_row(op, *(cell_text(cells.get((op, label))) for label in impls))
    totals = []
    for label in impls:
        c: Counter = Counter()
        for op in ops:
            c.update(cells.get((op, label), Counter()))
        totals.append(cell_text(c))
    table.add_section()
    table.add_row("all", *totals)
    console.print(table)
    for run in rep.runs:
        bad = [r for r in run.results
               if r.outcome not in ("pass", "acceptable", "unsupported") and not r.known_failure]
        for r in bad[:max_failures]:
            print_failure(console, r)
        if len(bad) > max_failures:
            console.print(f"[{run.impl.label}] … {len(bad) - max_failures} more non-passing cases "
                          "(use --max-failures or --format json to see all)")
    console.print(Text("all passed" if rep.ok else "NOT all passed", style="bold green" if rep.ok else "bold red"))


def print_failure(console: Console, r: CaseResult) -> None:
    console.print()
    console.print(Text(f"[{r.impl}] {r.case.id}", style="bold") + Text(f"  {r.case.op}  ") +
                  Text(r.outcome, style=STYLE[r.outcome]))
    if r.case.description:
        console.print(f"  {r.case.description}", markup=False)
    console.print(f"  spec: {spec_anchor(r)}   file: {r.case.file}", markup=False)
    console.print(f"  args: {compact(r.case.args)}", markup=False)
    if r.diffs:
        t = Table(box=None, padding=(0, 2), show_header=True, header_style="dim")
        for col in ("field", "expected", "got", "comparator", "ulps", "why"):
            t.add_column(col)
        for d in r.diffs[:20]:
            t.add_row(d.path or "(value)", compact(d.want, 60), compact(d.got, 60), d.comparator,
                      "" if d.ulps is None else str(d.ulps), d.reason)
        console.print(t)
        if len(r.diffs) > 20:
            console.print(f"  … {len(r.diffs) - 20} more differing fields")
    else:
        if "expect_error" in r.case.data:
            console.print(f"  expected error: {r.case.data['expect_error']}", markup=False)
        elif "expect" in r.case.data:
            console.print(f"  expected: {compact(r.case.data['expect'])}", markup=False)
        if r.got is not None:
            console.print(f"  got: {compact(r.got)}", markup=False)
    if r.note:
        console.print(f"  note: {r.note}", markup=False)
    for line in r.diagnostics[:20]:
        console.print(f"  | {line[:200]}", markup=False)
    if len(r.diagnostics) > 20:
        console.print(f"  | … {len(r.diagnostics) - 20} more lines", markup=False)
