"""Reports of a run: text (rich), json, junit."""

from __future__ import annotations

import json
import platform
import re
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
from .hints import OpExplanation, explain
from .run import OUTCOMES, CaseResult, ImplRun

STYLE = {"pass": "green", "acceptable": "cyan", "fail": "red", "error-mismatch": "red",
         "unsupported": "yellow", "crash": "magenta", "timeout": "magenta", "protocol-error": "magenta",
         "not-run": "magenta"}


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
                 "hello": run.hello, "starts": run.starts, "gave_up": run.gave_up or None,
                 "counts": dict(Counter(r.outcome for r in run.results))}
                for run in self.runs],
        }


def spec_anchor(r: CaseResult) -> str:
    """The case's own anchor where the op spans several sections (spec/cases.md#case), else the op's."""
    if isinstance(r.case.data.get("spec"), str):
        return r.case.data["spec"]
    op = catalogue().ops.get(r.case.op)
    return op.spec if op else r.case.spec


def diff_json(d: Diff) -> dict[str, Any]:
    out = {"path": d.path, "want": d.want, "got": d.got, "comparator": d.comparator, "reason": d.reason}
    if d.ulps is not None:
        out["ulps"] = d.ulps
    if d.abs_diff is not None:
        out["abs_diff"] = d.abs_diff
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
                     f" [{d.comparator}{'' if not ulps_text(d) else f', {ulps_text(d)}'}] {d.reason}")
    if r.note:
        lines.append(f"note: {r.note}")
    lines.extend(r.diagnostics[:50])
    return "\n".join(lines)


# XML 1.0 allows tab, newline, carriage return and U+0020.. (minus surrogates, U+FFFE, U+FFFF);
# anything else a program prints (ESC, NUL, BEL, VT, FF) is written as a visible \\xNN escape.
_XML_BAD = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f\ud800-\udfff\ufffe\uffff]")
JUNIT_TESTCASE_CAP = 64 * 1024          # characters of one testcase's failure body or system-out
JUNIT_FILE_CAP = 20 * 1000 * 1000       # the whole file, well under GitLab's 30 MB


def xml_safe(text: str, cap: Optional[int] = None) -> str:
    """`text` as XML 1.0 can hold it (control characters escaped), cut to `cap` characters."""
    text = _XML_BAD.sub(lambda m: f"\\x{ord(m.group()):02x}" if ord(m.group()) < 0x100
                        else f"\\u{ord(m.group()):04x}", text)
    if cap is not None and len(text) > cap:
        text = text[:cap] + f"\n… {len(text) - cap} more characters cut (size cap)"
    return text


def junit_tree_safe(root: ET.Element, file_cap: int = JUNIT_FILE_CAP) -> None:
    """Make every attribute and text of the tree XML-safe and keep the file under `file_cap`:
    each body at most JUNIT_TESTCASE_CAP, and less when there are many."""
    bodies = [el for el in root.iter() if el.text and len(el.text) > 200]
    fixed = sum(len(el.text or "") for el in root.iter()) - sum(len(el.text) for el in bodies)
    per = JUNIT_TESTCASE_CAP
    if bodies:
        per = max(200, min(per, (file_cap // 2 - fixed) // len(bodies)))
    for el in root.iter():
        for k, v in el.attrib.items():
            el.set(k, xml_safe(v, 2000))
        if el.text:
            el.text = xml_safe(el.text, per if el in bodies else 2000)


def write_junit(rep: RunReport, out: TextIO) -> None:
    root = ET.Element("testsuites", name="cgspec", tests=str(len(rep.all_results())))
    header = rep.header()
    for run in rep.runs:
        counts = Counter(r.outcome for r in run.results if not r.known_failure)
        known = sum(1 for r in run.results if r.known_failure)
        suite = ET.SubElement(root, "testsuite", name=run.impl.label, tests=str(len(run.results)),
                              failures=str(counts["fail"] + counts["error-mismatch"]),
                              errors=str(counts["crash"] + counts["timeout"] + counts["protocol-error"]
                                         + counts["not-run"]),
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
            elif r.outcome in ("crash", "timeout", "protocol-error", "not-run"):
                el = ET.SubElement(tc, "error", message=short_reason(r), type=r.outcome)
                el.text = failure_text(r)
            elif r.outcome == "unsupported":
                ET.SubElement(tc, "skipped", message=r.note or "unsupported")
            if r.diagnostics:
                ET.SubElement(tc, "system-out").text = "\n".join(r.diagnostics)
    junit_tree_safe(root)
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


def write_text(rep: RunReport, out: TextIO, max_failures: int = 25, color: Optional[bool] = None,
               max_per_op: Optional[int] = None) -> None:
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
               if r.outcome not in ("pass", "acceptable", "unsupported", "not-run") and not r.known_failure]
        shown = select_failures(bad, max_failures, max_per_op)
        for r in shown:
            print_failure(console, r)
        if len(bad) > len(shown):
            console.print(f"[{run.impl.label}] … {len(bad) - len(shown)} more non-passing cases "
                          "(use --max-failures, --max-failures-per-op or --format json to see all)")
        print_explanations(console, run.impl.label, explain(run.results))
    for run in rep.runs:
        if run.gave_up:
            console.print(Text(f"[{run.impl.label}] the runner {run.gave_up}", style="bold magenta"))
    console.print(Text("all passed" if rep.ok else "NOT all passed", style="bold green" if rep.ok else "bold red"))


def select_failures(bad: list[CaseResult], max_failures: int, max_per_op: Optional[int]) -> list[CaseResult]:
    """At most max_per_op per op (so one broken op does not hide the others), max_failures in all."""
    if max_per_op is None:
        return bad[:max_failures]
    per_op: Counter = Counter()
    out = []
    for r in bad:
        if per_op[r.case.op] < max_per_op and len(out) < max_failures:
            per_op[r.case.op] += 1
            out.append(r)
    return out


def print_explanations(console: Console, label: str, exps: list[OpExplanation]) -> None:
    """After the diffs: each failing op's flags with their notes, and the likely bug."""
    for e in exps:
        console.print()
        console.print(Text(f"[{label}] {e.op}: {e.failed} of {e.total} cases fail", style="bold"))
        for hint_id, n, text in e.hints:
            console.print(Text("  likely: ", style="bold yellow") + Text(text) +
                          Text(f"  ({n} of {e.failed} failures; hint {hint_id})", style="dim"))
        for flag, n, note in e.flags:
            console.print(f"  {n:>5} flagged {flag}: {note}", markup=False)


def ulps_text(d: Diff) -> str:
    """The ulps column: the distance where both numbers have one sign; across a sign change
    the sign change and the absolute difference (an ulp count there means nothing)."""
    if d.ulps is not None:
        return str(d.ulps)
    if d.abs_diff is not None:
        return "±0" if d.abs_diff == 0 else f"sign, |Δ| {d.abs_diff:.3g}"
    return ""


def _is_object_list(v: Any) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)


def _item_fields(item: Any) -> list[str]:
    if not isinstance(item, dict):
        return [compact(item, 10_000)]
    return [v if isinstance(v, str) else compact(v, 10_000) for v in item.values()]


def _aligned(rows: list[list[str]]) -> list[str]:
    """Each element's fields padded to the widest of its position, so the columns line up."""
    widths: dict[int, int] = {}
    for row in rows:
        for i, f in enumerate(row):
            widths[i] = max(widths.get(i, 0), len(f))
    return ["  ".join(f.ljust(widths[i]) for i, f in enumerate(row)).rstrip() for row in rows]


def print_object_lists(console: Console, r: CaseResult) -> None:
    """An array of objects (Cohen-Sutherland's steps) shown in full, aligned element by element."""
    want, got = r.case.data.get("expect"), r.got
    if not (isinstance(want, dict) and isinstance(got, dict)):
        return
    for key, w in want.items():
        g = got.get(key)
        if not (_is_object_list(w) or _is_object_list(g)) or w == g:
            continue
        w = w if isinstance(w, list) else []
        g = g if isinstance(g, list) else []
        t = Table(box=None, padding=(0, 2), show_header=True, header_style="dim", title_justify="left",
                  title=f"  {key}, element by element", title_style="dim")
        for col in ("#", "expected", "", "got"):
            t.add_column(col)
        texts = _aligned([_item_fields(x) for x in w] + [_item_fields(x) for x in g])
        wt, gt = texts[:len(w)], texts[len(w):]
        for i in range(max(len(w), len(g))):
            a = wt[i] if i < len(w) else "(none)"
            b = gt[i] if i < len(g) else "(none)"
            same = i < len(w) and i < len(g) and w[i] == g[i]
            t.add_row(str(i), a, "" if same else "≠", b)
        console.print(t)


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
            listed = _is_object_list(d.want) or _is_object_list(d.got)
            t.add_row(d.path or "(value)", "(below)" if listed else compact(d.want, 60),
                      "(below)" if listed else compact(d.got, 60), d.comparator, ulps_text(d), d.reason)
        console.print(t)
        if len(r.diffs) > 20:
            console.print(f"  … {len(r.diffs) - 20} more differing fields")
        print_object_lists(console, r)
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
