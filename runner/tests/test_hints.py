"""Each hint of runner/cgspec/vectors/hints.json is named for a program that has its mistake,
and for no other (runner/tests/fakes/mutant_python.py holds the programs)."""

from __future__ import annotations

import io
import os
import sys
from pathlib import Path

import pytest

from cgspec.cases import load_cases
from cgspec.hints import KINDS, explain, load_hints
from cgspec.paths import CASES
from cgspec.report import RunReport, write_text
from cgspec.run import Implementation, Settings, run_implementation

MUTANT = Path(__file__).parent / "fakes" / "mutant_python.py"

# hint id -> (mutant, vector file, level)
PROGRAMS = {
    "outcode-slide-numbering": ("outcode-slide", "clip/outcode.json", "strict"),
    "negative-zero": ("pq-zero-sign", "clip/lb_pq.json", "strict"),
    "last-bits": ("wv-fma", "clip/window_to_viewport.json", "strict"),
    "checks-235": ("checks-235", "texture/checks.json", "strict"),
    "stretch-tile-orientation": ("stretch-flip", "texture/stretch.json", "strict"),
}


def run(mutant: str, rel: str, level: str):
    impl = Implementation(f"mutant-{mutant}", [sys.executable, str(MUTANT)], env={**os.environ, "MUTANT": mutant})
    return run_implementation(impl, load_cases([CASES / rel]), Settings(level=level))


def test_every_hint_has_a_known_kind_and_a_program():
    ids = {h["id"] for h in load_hints()}
    assert ids == set(PROGRAMS), "each hint needs a program with its mistake in PROGRAMS"
    assert all(h["kind"] in KINDS for h in load_hints())


@pytest.mark.parametrize("hint_id", sorted(PROGRAMS))
def test_the_hint_names_its_mistake_and_only_it(hint_id):
    mutant, rel, level = PROGRAMS[hint_id]
    r = run(mutant, rel, level)
    exps = explain(r.results)
    assert exps, f"{mutant} fails no vector of {rel}"
    named = {h for e in exps for h, _, _ in e.hints}
    assert hint_id in named, [(e.op, e.failed, e.hints) for e in exps]
    assert named == {hint_id}, f"other hints named too: {named}"


def test_the_text_report_shows_the_hint_the_flags_and_full_steps():
    r = run("outcode-slide", "clip/outcode.json", "strict")
    rep = RunReport([r], "strict", "0" * 64, ["cases/clip/outcode.json"])
    out = io.StringIO()
    write_text(rep, out, max_failures=2, color=False)
    text = out.getvalue()
    assert "likely: your codes are the slide's numbering" in text
    assert "flagged grid: Oracle case: integer or half/quarter-integer grid segment" in text
    assert "clip.outcode: " in text and " cases fail" in text


def test_steps_are_shown_element_by_element_and_ulps_across_a_sign_change_are_not_a_count():
    r = run("cs-order", "clip/cohen_sutherland.json", "strict")
    rep = RunReport([r], "strict", "0" * 64, ["cases/clip/cohen_sutherland.json"])
    out = io.StringIO()
    write_text(rep, out, max_failures=3, color=False)
    text = out.getvalue()
    assert "steps, element by element" in text and "(chars)" not in text
    # a real bug is not called rounding: another boundary order fails tolerant too
    assert not any(e.hints for e in explain(r.results)), [e.hints for e in explain(r.results)]
    r = run("pq-zero-sign", "clip/lb_pq.json", "strict")
    diffs = [d for x in r.results for d in x.diffs]
    assert diffs and all(d.ulps is None and d.abs_diff == 0 and "-0.0 vs +0.0" in d.reason for d in diffs)


def test_max_failures_per_op():
    from cgspec.report import select_failures
    r1 = run("outcode-slide", "clip/outcode.json", "strict").results
    r2 = run("checks-235", "texture/checks.json", "strict").results
    bad = [x for x in r1 + r2 if x.outcome == "fail"]
    shown = select_failures(bad, 25, 2)
    assert {x.case.op for x in shown} == {"clip.outcode", "texture.checks"}
    assert all(sum(1 for x in shown if x.case.op == op) <= 2 for op in ("clip.outcode", "texture.checks"))


def test_a_case_points_at_the_section_its_rule_lives_in(tmp_path):
    import json
    from cgspec.cases import load_cases as lc
    from cgspec.report import spec_anchor
    from cgspec.run import CaseResult
    from cgspec.validate import validate_files
    cases = {c.id: c for c in lc([CASES / "bump/pattern.json"])}
    wave = next(c for c in cases.values() if c.args.get("name") == "horizontal_wave")
    dimple = next(c for c in cases.values() if c.args.get("name") == "dimples")
    assert spec_anchor(CaseResult("x", wave, "fail")) == "spec/bump.md#wave"
    assert spec_anchor(CaseResult("x", dimple, "fail")) == "spec/bump.md#dimples"
    doc = json.loads((CASES / "bump/pattern.json").read_text())
    doc["cases"] = [dict(doc["cases"][0], spec="spec/bump.md#no-such-section"),
                    dict(doc["cases"][1], id="pattern/other-chapter", spec="spec/clip.md#outcode")]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    problems, _ = validate_files([bad])
    assert any("no such anchor" in p.message for p in problems), problems
    assert any("not in the op's chapter" in p.message for p in problems), problems
