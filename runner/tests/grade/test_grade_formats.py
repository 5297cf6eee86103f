"""Rubrics, scores and the platforms' formats (spec/grading.md), with real programs in the sandbox:
the Python reference, a deliberately broken copy of it, and programs that cannot run."""

from __future__ import annotations

import csv
import re
import io
import json
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from cgspec import __version__
from cgspec.cases import case_files, load_cases, vector_set_hash
from cgspec.catalogue import catalogue
from cgspec.cli import main as cgspec_main
from cgspec.grade import commands
from cgspec.grade.demo import BROKEN
from cgspec.grade.formats import gradescope, junit, prairielearn, render
from cgspec.grade.grader import GradeOptions, grade_submission
from cgspec.grade.rubric import RubricError, default_rubric, load as load_rubric, to_toml
from cgspec.grade.sandbox import Limits
from cgspec.paths import CASES

CLIP = [CASES / "clip" / "outcode.json", CASES / "clip" / "cohen_sutherland.json", CASES / "clip" / "lb_rule.json"]
VIS = {"visible", "hidden", "after_due_date", "after_published"}

RUBRIC = """
title = "Assignment 2: clipping"
total = 100

[defaults]
points = 10
show = "answer"

[[items]]
op = "clip.cohen_sutherland"
flags = ["corner-touch", "along-edge"]
name = "Cohen-Sutherland: touching segments"
points = 5
visibility = "hidden"
show = "none"

[[items]]
op = "clip.cohen_sutherland"
points = 15
show = "diff"

[[items]]
op = "clip.outcode"
visibility = "after_due_date"

[[items]]
op = "clip.lb_*"
"""


def broken_submission(tmp_path: Path) -> tuple[Path, str]:
    sub = tmp_path / "broken"
    sub.mkdir()
    (sub / "broken.py").write_text(BROKEN)
    py = commands.reference_python_command()
    return sub, f"{py[0]} broken.py"


CGREF = tuple(commands.reference_provides("python"))     # broken.py imports the reference


def clip_grade(tmp_path, rubric_text=RUBRIC, **opts):
    rpath = tmp_path / "rubric.toml"
    rpath.write_text(rubric_text)
    sub, command = broken_submission(tmp_path)
    files = case_files(CLIP)
    return grade_submission("broken", command, sub, load_cases(files), files, load_rubric(rpath),
                            GradeOptions(provide=CGREF, **opts))


# --- rubrics ------------------------------------------------------------------------------

def test_default_rubric_covers_every_catalogue_op():
    r = default_rubric()
    assert [i.op for i in r.items] == sorted(catalogue().ops)
    assert all(i.points == 10 and i.visibility == "visible" and i.show == "diff" for i in r.items)


def test_rubric_toml_and_json_agree_and_the_schema_rejects_mistakes(tmp_path):
    t = tmp_path / "r.toml"
    t.write_text(RUBRIC)
    rt = load_rubric(t)
    import tomllib
    j = tmp_path / "r.json"
    j.write_text(json.dumps(tomllib.loads(RUBRIC)))
    rj = load_rubric(j)
    assert [i.as_dict() for i in rt.items] == [i.as_dict() for i in rj.items]
    # the glob made one item per matching op
    assert [i.op for i in rt.items] == ["clip.cohen_sutherland", "clip.cohen_sutherland", "clip.outcode",
                                        "clip.lb_pq", "clip.lb_rule"]
    # to_toml round-trips
    again = tmp_path / "again.toml"
    again.write_text(to_toml(rt))
    assert [i.as_dict() for i in load_rubric(again).items] == [i.as_dict() for i in rt.items]
    for bad, why in [('[[items]]\nop = "clip.outcode"\nvisibility = "secret"\n', "visibility"),
                     ('[[items]]\nop = "clip.outcode"\npoints = -1\n', "points"),
                     ('[[items]]\nop = "clip.outcode"\nshow = "all"\n', "show"),
                     ('colour = "red"\n', "colour"),
                     ('[[items]]\npoints = 3\n', "op")]:
        t.write_text(bad)
        with pytest.raises(RubricError, match=why):
            load_rubric(t)
    t.write_text('[[items]]\nop = "clip.nope"\n')
    with pytest.raises(RubricError, match="matches no op"):
        load_rubric(t)


def test_partial_credit_first_match_and_scaling(tmp_path):
    g = clip_grade(tmp_path)
    assert g.gradable, g.could_not_run
    items = {s.item.name: s for s in g.items}
    touching = items["Cohen-Sutherland: touching segments"]
    rest = items["clip.cohen_sutherland"]
    # every vector counted once, by the first item that selects it
    cs = [c for c in load_cases([CASES / "clip" / "cohen_sutherland.json"])]
    flagged = [c for c in cs if {"corner-touch", "along-edge"} & set(c.data.get("flags", []))]
    assert touching.total == len(flagged) and rest.total == len(cs) - len(flagged)
    # clip.lb_pq has no vectors here: left out (with a note), not free points
    assert "clip.lb_pq" not in items and any("'clip.lb_pq' selects no vectors" in n for n in g.notes)
    # points scale to total = 100: raw 5 + 15 + 10 + 10 = 40
    assert abs(g.max_score - 100) < 1e-6 and abs(rest.max_score - 37.5) < 1e-6
    # partial credit = fraction passed x points
    assert 0 < rest.passed < rest.total
    assert abs(rest.score - round(37.5 * rest.passed / rest.total, 4)) < 1e-9
    assert items["clip.outcode"].full and items["clip.lb_rule"].full
    assert 0 < g.score < g.max_score


# --- formats ------------------------------------------------------------------------------

GS_TEST_KEYS = {"name", "number", "score", "max_score", "status", "output", "visibility", "tags"}


def test_gradescope_results_json(tmp_path):
    g = clip_grade(tmp_path, seed=7)
    doc = gradescope(g)
    assert set(doc) >= {"score", "execution_time", "output", "tests"}
    assert isinstance(doc["execution_time"], int) and isinstance(doc["score"], float)
    assert abs(doc["score"] - sum(t["score"] for t in doc["tests"])) < 1e-3
    for t in doc["tests"]:
        assert GS_TEST_KEYS <= set(t)
        assert isinstance(t["name"], str) and isinstance(t["number"], str) and isinstance(t["tags"], list)
        assert t["status"] in ("passed", "failed") and t["visibility"] in VIS
        assert (t["status"] == "passed") == (t["score"] == t["max_score"])
    by = {t["name"]: t for t in doc["tests"]}
    # show = diff: args, expected, got, the field diff, the spec section
    out = by["clip.cohen_sutherland"]["output"]
    assert "expected:" in out and "got:" in out and "steps[0].boundary" in out and "spec/clip.md#cohen-sutherland" in out
    # show = none (and hidden): only counts, no vector ids, no answers
    hidden = by["Cohen-Sutherland: touching segments"]
    assert hidden["visibility"] == "hidden"
    assert "cs/" not in hidden["output"] and "args" not in hidden["output"]
    assert by["clip.outcode"]["visibility"] == "after_due_date"
    # provenance: seed, vector set hash, runner and catalogue versions
    prov = doc["extra_data"]["cgspec"]
    assert prov["seed"] == 7 and prov["vectors_sha256"] == vector_set_hash(case_files(CLIP))
    assert prov["runner_version"] == __version__ and prov["catalogue_version"] == catalogue().version
    assert "seed 7" in doc["output"] and prov["vectors_sha256"][:16] in doc["output"]


def test_show_answer_never_shows_the_expected_value(tmp_path):
    rubric = '[defaults]\nshow = "answer"\n[[items]]\nop = "clip.cohen_sutherland"\n'
    g = clip_grade(tmp_path, rubric)
    out = gradescope(g)["tests"][0]["output"]
    assert "your program answered:" in out and "args:" in out
    assert "expected" not in out.replace("the expected values are hidden", "")
    j = junit(g)
    assert "want" not in j and "expected:" not in j


def test_prairielearn_results_json(tmp_path):
    g = clip_grade(tmp_path)
    doc = prairielearn(g)
    assert doc["gradable"] is True and 0 < doc["score"] < 1
    assert abs(doc["score"] - g.score / g.max_score) < 1e-5
    for t in doc["tests"]:
        assert {"name", "points", "max_points", "output"} <= set(t) and 0 <= t["points"] <= t["max_points"]
    # what Gradescope would hide, PrairieLearn (which shows everything) gives as a score only
    hidden = [t for t in doc["tests"] if t["name"] == "clip.outcode"][0]
    assert "args" not in hidden["output"]


def test_junit_one_testcase_per_vector_with_the_message_in_the_body(tmp_path):
    g = clip_grade(tmp_path)
    root = ET.fromstring(junit(g).split("\n", 1)[1])
    cases = list(root.iter("testcase"))
    assert len(cases) == len(g.results())
    assert {tc.get("classname") for tc in cases} == {"clip.outcode", "clip.cohen_sutherland", "clip.lb_rule"}
    fails = [tc for tc in cases if tc.find("failure") is not None]
    assert fails and all(tc.get("classname") == "clip.cohen_sutherland" for tc in fails)
    for tc in fails:
        f = tc.find("failure")
        assert f.get("message").startswith("fail: ") and "spec: spec/clip.md#cohen-sutherland" in f.text
        assert f.text.startswith(f.get("message") + "\n")     # the message, in the body too
    props = {p.get("name"): p.get("value") for p in root.iter("property")}
    assert props["runner_version"] == __version__ and len(props["vectors_sha256"]) == 64


# --- could not run ------------------------------------------------------------------------

def _grade_command(tmp_path, command, build=None, **limits):
    sub = tmp_path / "sub"
    sub.mkdir(exist_ok=True)
    (sub / "crash.py").write_text("import sys\nsys.stdin.readline()\nprint('booting', file=sys.stderr)\nsys.exit(3)\n")
    (sub / "crashcall.py").write_text(
        "import json, sys\nfor line in sys.stdin:\n m = json.loads(line)\n if m['type'] == 'hello':\n"
        "  print(json.dumps({'type':'hello','protocol':1,'ops':['clip.outcode']}), flush=True)\n"
        " else:\n  raise ZeroDivisionError('oops')\n")
    files = [CASES / "clip" / "outcode.json"]
    return grade_submission("student", command, sub, load_cases(files)[:20], files, default_rubric(),
                            GradeOptions(build=build, limits=Limits(**{"timeout": 0.5, "start_timeout": 2, **limits})))


@pytest.mark.parametrize("command,build,reason", [
    ("./no-such-program", None, "no hello reply: the process exited with status 127"),
    ("python3 crash.py", None, "no hello reply: the process exited with status 3"),
    ("python3 crashcall.py", None, "crashed on every one of the 20 vectors"),
    ("sleep 100", None, "no hello reply within"),
    ("python3 crash.py", "echo compiling; echo 'error: expected ;' >&2; exit 2", "the build failed"),
])
def test_could_not_run_gives_a_visible_zero_point_test_with_the_reason(tmp_path, command, build, reason):
    g = _grade_command(tmp_path, command, build)
    assert not g.gradable and reason in g.could_not_run, g.could_not_run
    gs = gradescope(g)
    first = gs["tests"][0]
    assert first["name"].startswith("could not run") and first["visibility"] == "visible"
    assert first["score"] == 0 and first["max_score"] == 0 and first["status"] == "failed"
    assert reason in first["output"] and gs["score"] == 0
    assert all(t["score"] == 0 for t in gs["tests"])
    pl = prairielearn(g)
    assert pl["gradable"] is False and pl["score"] == 0 and reason in pl["format_errors"][0]
    j = ET.fromstring(junit(g).split("\n", 1)[1])
    err = [tc for tc in j.iter("testcase") if tc.get("name") == "could not run"][0].find("error")
    assert reason in err.get("message") and reason in err.text
    row = list(csv.DictReader(io.StringIO(render(g, "csv"))))[0]
    assert row["status"] == "could not run" and reason in row["reason"] and row["score"] == "0"
    if build:
        assert "error: expected ;" in first["output"] and "compiling" in first["output"]
    if "crash.py" in command and not build:
        assert "booting" in first["output"]          # the program's own stderr


def test_a_grade_never_gives_up_on_a_program_that_crashes_on_one_op(tmp_path):
    # `cgspec run` gives up after ten failed sessions in a row; a grade must not: this program
    # crashes on every outcode vector (all first in file order, each one a failed session) and is
    # right on every Cohen-Sutherland vector after them, which must all be run and scored
    sub = tmp_path / "sub"
    sub.mkdir()
    (sub / "crashop.py").write_text(
        "import os, sys\nfrom cgref import protocol\nfrom cgref.driver import main\nanswer = protocol.answer\n"
        "protocol.answer = lambda m: os._exit(3) if m.get('op') == 'clip.outcode' else answer(m)\n"
        "sys.exit(main())\n")
    files = [CASES / "clip" / "outcode.json", CASES / "clip" / "cohen_sutherland.json"]
    cases = load_cases(files)
    n_outcode = sum(c.op == "clip.outcode" for c in cases)
    assert n_outcode > 10 and [c.op for c in cases[:n_outcode]] == ["clip.outcode"] * n_outcode
    rpath = tmp_path / "rubric.toml"
    rpath.write_text('[[items]]\nop = "clip.outcode"\npoints = 10\n[[items]]\nop = "clip.cohen_sutherland"\npoints = 10\n')
    py = commands.reference_python_command()
    g = grade_submission("student", f"{py[0]} crashop.py", sub, cases, files, load_rubric(rpath),
                         GradeOptions(provide=CGREF))
    assert g.gradable, g.could_not_run
    outcode, cs = g.items
    assert outcode.counts == {"crash": n_outcode} and outcode.score == 0
    assert cs.full and cs.score == 10 and cs.counts["not-run"] == 0


def test_could_not_run_counts_vectors_the_runner_gave_up_on_as_not_answered():
    from cgspec.grade.score import detect_could_not_run
    from cgspec.run import CaseResult
    cs = load_cases([CASES / "clip" / "outcode.json"])[:5]
    crashed = [CaseResult("s", c, "crash", note="boom") for c in cs[:3]]
    skipped = [CaseResult("s", c, "not-run", note="not run: the runner gave up") for c in cs[3:]]
    reason, first = detect_could_not_run(crashed + skipped)
    assert first is crashed[0]
    assert reason == ("the program crashed on every one of the 3 vectors it was given; the runner gave up on it "
                      "and did not run the other 2; first: boom")
    assert detect_could_not_run(crashed + skipped + [CaseResult("s", cs[0], "fail")]) is None
    assert detect_could_not_run(skipped) is None        # nothing tried: no verdict on the program


def test_a_sandbox_refusal_still_writes_a_report(tmp_path, monkeypatch):
    # no namespaces and no uid to switch to: the answers would be readable, so the grader refuses
    monkeypatch.setenv("CGSPEC_SANDBOX_DENY", "namespaces,uid")
    g = _grade_command(tmp_path, "python3 crash.py")
    assert not g.gradable and "--insecure-same-user" in g.could_not_run
    assert "answers readable by the program" in g.could_not_run
    assert gradescope(g)["tests"][0]["name"].startswith("could not run")


# --- the command --------------------------------------------------------------------------

def test_cgspec_grade_writes_gradescope_results_inside_gradescope(tmp_path, monkeypatch, capsys):
    target = tmp_path / "autograder" / "results" / "results.json"
    target.parent.mkdir(parents=True)
    monkeypatch.setattr(commands, "GRADESCOPE_RESULTS", target)
    sub, command = broken_submission(tmp_path)
    rc = cgspec_main(["grade", str(sub), "--impl", f"broken={command}", "--provide", str(CGREF[0]),
                      "--cases", str(CLIP[0]), "--quiet"])
    assert rc == 0
    doc = json.loads(target.read_text())
    assert doc["score"] == doc["extra_data"]["max_score"] > 0


def test_batch_grading_one_csv_row_per_submission_in_parallel(tmp_path):
    root = tmp_path / "submissions"
    for name, text in [("alice", BROKEN), ("bob", "this is not python"),
                       ("carol", BROKEN.replace("clip.CS_BOUNDARIES = ", "_ = "))]:
        (root / name).mkdir(parents=True)
        (root / name / "broken.py").write_text(text)
    py = commands.reference_python_command()
    out = tmp_path / "grades.csv"
    t0 = time.monotonic()
    rc = cgspec_main(["grade", str(root), "--batch", "--jobs", "3", "--impl", f"s={py[0]} broken.py",
                      "--provide", str(CGREF[0]),
                      "--build", "sleep 2", "--cases", str(CLIP[1]), "--format", "csv", "--output", str(out),
                      "--reports", str(tmp_path / "reports"), "--report-format", "gradescope", "--quiet"])
    took = time.monotonic() - t0
    assert rc == 1                                     # bob could not run
    rows = {r["label"]: r for r in csv.DictReader(out.open())}
    assert set(rows) == {"alice", "bob", "carol"}
    assert rows["carol"]["percent"] == "100.00" and rows["carol"]["status"] == "graded"
    assert 0 < float(rows["alice"]["percent"]) < 100
    assert rows["bob"]["status"] == "could not run" and rows["bob"]["score"] == "0"
    assert "item:clip.cohen_sutherland" in rows["alice"]
    assert {p.name for p in (tmp_path / "reports").iterdir()} == {
        "alice.gradescope.json", "bob.gradescope.json", "carol.gradescope.json"}
    # three 2 s builds at once, not one after another
    assert took < 5.5, f"{took:.1f} s"


# --- what the platforms accept, whatever the program printed --------------------------------

NASTY = "<b>x</b>\x1b[31m\x00\x07\x0b\x0c\x1f\x7f\ufffe"
BAD_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")


def test_formats_survive_control_characters_and_megabytes_of_output(tmp_path):
    g = clip_grade(tmp_path, rubric_text='[[items]]\nop = "clip.cohen_sutherland"\n')
    bad = [r for r in g.results() if r.outcome != "pass"]
    assert len(bad) > 50
    for r in bad:                               # 40 MB of program output in all, every byte kind
        r.diagnostics = [(NASTY + "y" * 2000)] * 400
        r.note = NASTY
    text = junit(g)
    ET.fromstring(text.split("\n", 1)[1])       # well-formed
    assert not BAD_XML.search(text)
    assert "\\x1b" in text                      # the escape is kept, visibly
    assert len(text.encode()) < 30_000_000      # GitLab's limit
    pl = render(g, "prairielearn")
    assert len(pl.encode()) < 1_000_000 and not BAD_XML.search(json.loads(pl)["tests"][0]["output"])
    gs = json.loads(render(g, "gradescope"))
    assert gs["output_format"] == "text" and gs["tests"][0]["output_format"] == "text"
    assert not BAD_XML.search(gs["tests"][0]["output"]) and "<b>x</b>" in gs["tests"][0]["output"]   # text, not HTML
    for fmt in ("csv", "text"):
        assert not BAD_XML.search(render(g, fmt))


def test_top_level_visibility_is_never_overridden_by_a_visible_test(tmp_path):
    rubric = 'visibility = "after_due_date"\n[[items]]\nop = "clip.outcode"\nvisibility = "visible"\n' \
             '[[items]]\nop = "clip.lb_rule"\nvisibility = "hidden"\n'
    g = clip_grade(tmp_path, rubric)
    doc = gradescope(g)
    assert doc["visibility"] == "after_due_date" and doc["stdout_visibility"] == "hidden"
    vis = {t["name"]: t["visibility"] for t in doc["tests"]}
    assert vis == {"clip.outcode": "after_due_date", "clip.lb_rule": "hidden"}
    # nothing is shown now, so PrairieLearn (which shows everything at once) shows scores only
    assert all("args" not in t["output"] for t in prairielearn(g)["tests"])


def test_provenance_in_every_format(tmp_path):
    g = clip_grade(tmp_path, seed=11)
    p = g.provenance
    assert p["sandbox_layers"] and "rlimits" in p["sandbox"]
    want = [p["runner_version"], p["vectors_sha256"], p["rubric_sha256"], "11", p["python"], p["started"], p["sandbox"]]
    assert len(p["vectors_sha256"]) == 64
    for fmt in ("gradescope", "prairielearn", "junit", "json", "csv"):
        text = render(g, fmt)
        for w in want:
            assert w in text, (fmt, w)


def test_cgspec_run_junit_is_xml_safe_and_capped():
    """The same sanitising in `cgspec run --format junit` (report.write_junit) as in grading."""
    from cgspec.report import JUNIT_TESTCASE_CAP, junit_tree_safe
    root = ET.Element("testsuites")
    suite = ET.SubElement(root, "testsuite", name=NASTY)
    for i in range(50):
        tc = ET.SubElement(suite, "testcase", name=f"c{i}")
        ET.SubElement(tc, "system-out").text = (NASTY + "z" * 1000) * 1000       # ~1 MB each
    junit_tree_safe(root, file_cap=4_000_000)
    text = ET.tostring(root, encoding="unicode")
    ET.fromstring(text)
    assert not BAD_XML.search(text)
    assert len(text) < 4_000_000
    assert all(len(el.text) <= JUNIT_TESTCASE_CAP + 100 for el in root.iter("system-out"))
