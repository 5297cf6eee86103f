"""The grading platforms' formats (spec/grading.md#formats): Gradescope results.json,
PrairieLearn results.json, JUnit XML, json (the full record), CSV, and a text summary."""

from __future__ import annotations

import csv
import io
import json
import math
import xml.etree.ElementTree as ET
from collections import Counter
from typing import Any, Optional, TextIO

from rich.console import Console
from rich.table import Table

from ..report import JUNIT_FILE_CAP, junit_tree_safe, record, short_reason, xml_safe
from ..run import OUTCOMES, PASSING
from .score import (BROKEN, COULD_NOT_RUN, Grade, ItemScore, case_text, could_not_run_text, fmt_points, item_text,
                    overall_text, spec_anchor)

FORMATS = ("gradescope", "prairielearn", "junit", "json", "csv", "text")
PRAIRIELEARN_CAP = 900_000          # bytes of results.json; PrairieLearn refuses more than 1 MB
GRADESCOPE_TEST_CAP = 64 * 1024     # characters of one test's output
TOP_OUTPUT_CAP = 32 * 1024          # characters of the top-level output


def clean(value: Any, cap: Optional[int] = None) -> Any:
    """Every string in `value` free of control characters (written as visible escapes), cut to cap."""
    if isinstance(value, str):
        return xml_safe(value, cap)
    if isinstance(value, dict):
        return {k: clean(v, cap) for k, v in value.items()}
    if isinstance(value, list):
        return [clean(v, cap) for v in value]
    return value


def _item_output(g: Grade, s: ItemScore, show: Optional[str] = None) -> str:
    if g.could_not_run:
        return (f"Not run: {COULD_NOT_RUN} ({g.could_not_run}). 0 of {fmt_points(s.max_score)} points. "
                f"Spec: {spec_anchor(s.item.op)}")
    if show is not None and show != s.item.show:
        item = s.item
        s = ItemScore(type(item)(**{**item.__dict__, "show": show}), s.results, s.points)
    return item_text(s, g.rubric.max_failures_shown)


def _tags(s: ItemScore) -> list[str]:
    area = s.item.op.split(".")[0]
    return [area, s.item.op, *s.item.tags]


# --- Gradescope --------------------------------------------------------------------------

def gradescope(g: Grade) -> dict[str, Any]:
    """Gradescope's autograder results.json: score, execution_time, output, tests[]."""
    tests: list[dict[str, Any]] = []
    if g.could_not_run:
        tests.append({"name": f"{COULD_NOT_RUN}: {g.could_not_run}"[:250], "number": "0", "score": 0.0,
                      "max_score": 0.0, "status": "failed", "output": could_not_run_text(g),
                      "visibility": "visible", "tags": ["could-not-run"]})
    for n, s in enumerate(g.items, 1):
        # a test is never more visible than the whole result (Gradescope lets a test's
        # "visible" override a hidden top level)
        vis = g.rubric.visibility_of(s.item)
        tests.append({"name": s.item.name, "number": str(n), "score": s.score, "max_score": s.max_score,
                      "status": "passed" if s.full else "failed", "output": _item_output(g, s),
                      "output_format": "text", "visibility": vis, "tags": _tags(s)})
    for t in tests:
        t["output_format"] = "text"
        t["output"] = xml_safe(t["output"], GRADESCOPE_TEST_CAP)
    doc: dict[str, Any] = {"score": g.score, "execution_time": int(math.ceil(g.seconds)),
                           "output": xml_safe(overall_text(g), TOP_OUTPUT_CAP), "output_format": "text",
                           "test_output_format": "text", "tests": tests}
    if g.rubric.visibility:
        doc["visibility"] = g.rubric.visibility
    # the autograder's stdout carries the grader's log: hidden from students unless the rubric says
    doc["stdout_visibility"] = g.rubric.stdout_visibility or "hidden"
    doc["extra_data"] = {"cgspec": g.provenance, "max_score": g.max_score, "gradable": g.gradable}
    return clean(doc, GRADESCOPE_TEST_CAP)


# --- PrairieLearn ------------------------------------------------------------------------

def prairielearn(g: Grade) -> dict[str, Any]:
    """PrairieLearn's external-grader results.json: score in [0, 1], tests[] with points.

    PrairieLearn shows every test at once, so an item that Gradescope would hide (any
    visibility but `visible`) shows its score only, never its vectors."""
    tests = []
    for s in g.items:
        show = None if g.rubric.shows_now(s.item) or s.item.show == "none" else "none"
        tests.append({"name": s.item.name, "description": f"{s.item.op} — {spec_anchor(s.item.op)}",
                      "points": s.score, "max_points": s.max_score,
                      "message": f"{s.passed} of {s.total} vectors passed",
                      "output": _item_output(g, s, show)})
    doc: dict[str, Any] = {"gradable": g.gradable, "score": round(g.fraction, 6) if g.gradable else 0.0,
                           "message": g.summary_line(), "output": xml_safe(overall_text(g), TOP_OUTPUT_CAP),
                           "tests": tests}
    if not g.gradable:
        doc["format_errors"] = [f"{COULD_NOT_RUN}: {g.could_not_run}", xml_safe(could_not_run_text(g), 64 * 1024)]
    doc = clean(doc)
    # under PrairieLearn's 1 MB: the tests share what the rest leaves, evenly
    size = len(json.dumps(doc, ensure_ascii=False).encode())
    if size > PRAIRIELEARN_CAP and tests:
        rest = size - sum(len(t["output"].encode()) for t in doc["tests"])
        per = max(500, (PRAIRIELEARN_CAP - rest) // len(tests) // 2)      # // 2: multi-byte characters
        for t in doc["tests"]:
            t["output"] = xml_safe(t["output"], per)
    return doc


# --- JUnit -------------------------------------------------------------------------------

def junit(g: Grade) -> str:
    """One testsuite, one testcase per vector (the op as classname), failure text in the body
    at the detail the vector's rubric item shows; a could-not-run testcase when it applies."""
    results = g.results()
    c = Counter(r.outcome for r in results)
    root = ET.Element("testsuites", name="cgspec grade", tests=str(len(results) + bool(g.could_not_run)))
    suite = ET.SubElement(root, "testsuite", name=g.label, tests=str(len(results) + bool(g.could_not_run)),
                          failures=str(c["fail"] + c["error-mismatch"]),
                          errors=str(c["crash"] + c["timeout"] + c["protocol-error"] + bool(g.could_not_run)),
                          skipped=str(c["unsupported"]), time=f"{g.seconds:.3f}")
    props = ET.SubElement(suite, "properties")
    for k, v in [("score", fmt_points(g.score)), ("max_score", fmt_points(g.max_score)),
                 *[(k, "" if v is None else str(v)) for k, v in g.provenance.items() if not isinstance(v, list)]]:
        ET.SubElement(props, "property", name=k, value=v)
    for s in g.items:
        ET.SubElement(props, "property", name=f"item:{s.item.name}",
                      value=f"{fmt_points(s.score)}/{fmt_points(s.max_score)} ({s.passed}/{s.total} vectors)")
    if g.could_not_run:
        tc = ET.SubElement(suite, "testcase", name=COULD_NOT_RUN, classname="cgspec.grade", time="0")
        el = ET.SubElement(tc, "error", message=f"{COULD_NOT_RUN}: {g.could_not_run}", type="could-not-run")
        el.text = could_not_run_text(g)
    for s in g.items:
        for r in s.results:
            tc = ET.SubElement(suite, "testcase", name=r.case.id, classname=r.case.op, time=f"{r.seconds:.6f}")
            if r.outcome in PASSING:
                continue
            if r.outcome == "unsupported":
                ET.SubElement(tc, "skipped", message=r.note or "unsupported")
                continue
            tag = "failure" if r.outcome in ("fail", "error-mismatch") else "error"
            if not g.rubric.shows_now(s.item):
                msg = "details hidden for this test"
                body = f"spec: {spec_anchor(r.case.op)}\n{r.case.op}: {r.outcome}; details hidden for this test"
            else:
                lines = case_text(r, s.item.show)
                if s.item.show == "diff":
                    msg = short_reason(r)
                else:  # answer: never a hint of the expected value
                    msg = r.note if r.outcome in BROKEN else "wrong answer (the expected value is hidden)"
                body = "\n".join([f"spec: {spec_anchor(r.case.op)}", *lines])
            message = f"{r.outcome}: {msg}"[:500]
            el = ET.SubElement(tc, tag, message=message, type=r.outcome)
            el.text = f"{message}\n{body}"          # the message in the body as well
    junit_tree_safe(root, JUNIT_FILE_CAP)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


# --- json --------------------------------------------------------------------------------

def item_json(s: ItemScore) -> dict[str, Any]:
    return {**s.item.as_dict(), "spec": spec_anchor(s.item.op), "score": s.score, "max_score": s.max_score,
            "passed": s.passed, "total": s.total, "counts": dict(s.counts)}


def as_json(g: Grade) -> dict[str, Any]:
    """The grader's full record: provenance header (as `cgspec run --format json`), the grade,
    and one record per vector — `cgspec report` reads it."""
    results = g.results()
    header = {**g.provenance, "seconds": round(g.seconds, 3),
              "implementations": [{"label": g.label, "command": g.command,
                                   "hello": g.run.hello if g.run else None,
                                   "starts": g.run.starts if g.run else 0,
                                   "counts": dict(Counter(r.outcome for r in results))}]}
    grade = {"label": g.label, "submission": g.submission, "score": g.score, "max_score": g.max_score,
             "fraction": round(g.fraction, 6), "gradable": g.gradable, "could_not_run": g.could_not_run,
             "could_not_run_detail": g.could_not_run_detail, "rubric": g.rubric.as_dict(),
             "items": [item_json(s) for s in g.items], "build": g.build, "sandbox": g.sandbox, "notes": g.notes}
    return {"header": header, "grade": grade, "records": [record(r) for r in results]}


# --- CSV ---------------------------------------------------------------------------------

def csv_header(items: list[str]) -> list[str]:
    return (["submission", "label", "status", "score", "max_score", "percent", "reason"]
            + [f"item:{n}" for n in items] + list(OUTCOMES)
            + ["seconds", "vectors_sha256", "runner_version", "catalogue_version", "seed", "rubric_sha256",
               "python", "started", "sandbox"])


def csv_row(g: Grade, items: list[str]) -> list[Any]:
    by_name = {s.item.name: s for s in g.items}
    c = g.counts()
    p = g.provenance
    return ([g.submission or "", g.label, "graded" if g.gradable else COULD_NOT_RUN, fmt_points(g.score),
             fmt_points(g.max_score), f"{100 * g.fraction:.2f}", g.could_not_run or ""]
            + [fmt_points(by_name[n].score) if n in by_name else "" for n in items]
            + [c[o] for o in OUTCOMES]
            + [f"{g.seconds:.2f}", p["vectors_sha256"], p["runner_version"], p["catalogue_version"],
               "" if p["seed"] is None else p["seed"], p.get("rubric_sha256", ""), p["python"], p["started"],
               p.get("sandbox", "")])


def write_csv(grades: list[Grade], out: TextIO) -> None:
    """One row per submission; one column per rubric item."""
    items: list[str] = []
    for g in grades:
        for s in g.items:
            if s.item.name not in items:
                items.append(s.item.name)
    w = csv.writer(out, lineterminator="\n")
    w.writerow(csv_header(items))
    for g in grades:
        w.writerow(clean(csv_row(g, items), 4000))


# --- writing -----------------------------------------------------------------------------

def render(g: Grade, fmt: str) -> str:
    if fmt == "gradescope":
        return json.dumps(gradescope(g), indent=1, allow_nan=False, ensure_ascii=False) + "\n"
    if fmt == "prairielearn":
        return json.dumps(prairielearn(g), indent=1, allow_nan=False, ensure_ascii=False) + "\n"
    if fmt == "junit":
        return junit(g)
    if fmt == "json":
        return json.dumps(as_json(g), indent=1, allow_nan=False, ensure_ascii=False) + "\n"
    if fmt == "csv":
        buf = io.StringIO()
        write_csv([g], buf)
        return buf.getvalue()
    if fmt == "text":
        buf = io.StringIO()
        write_text(g, buf, color=False)
        return xml_safe(buf.getvalue())
    raise ValueError(f"unknown format {fmt!r} (one of {', '.join(FORMATS)})")


EXTENSIONS = {"gradescope": "gradescope.json", "prairielearn": "prairielearn.json", "junit": "xml",
              "json": "json", "csv": "csv", "text": "txt"}


def write_text(g: Grade, out: TextIO, color: Optional[bool] = None) -> None:
    console = Console(file=out, force_terminal=color, no_color=(color is False), width=120, highlight=False)
    table = Table(title=f"{g.rubric.title} · {g.label}")
    for col in ("test", "vectors passed", "score", "outcomes"):
        table.add_column(col)
    for s in g.items:
        cnt = s.counts
        table.add_row(s.item.name, f"{s.passed}/{s.total}", f"{fmt_points(s.score)}/{fmt_points(s.max_score)}",
                      ", ".join(f"{cnt[o]} {o}" for o in OUTCOMES if cnt[o]))
    console.print(table)
    console.print(overall_text(g), markup=False)
