"""Starter kits (spec/grading.md#starter-kits): each language's kit builds as it stands, answers
hello, reports every op unsupported — and filling in one op (clip.outcode, by editing the
generated source as a student would) makes exactly that op pass.

The Python and C++ kits are built and graded inside the sandbox (the C++ build by --build);
the Rust and Java kits need crates.io / Maven Central for their first build, so they are
built here with the network and then graded in the sandbox.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from collections import Counter
from pathlib import Path

import pytest

from cgspec.cases import case_files, load_cases
from cgspec.catalogue import catalogue
from cgspec.grade.grader import GradeOptions, grade_submission
from cgspec.grade.rubric import default_rubric
from cgspec.grade.sandbox import Limits
from cgspec.grade.scaffold import KITS, files, scaffold
from cgspec.paths import CASES
from cgspec.run import Implementation, Settings, hello_only
from gradehelpers import fill_in_outcode

NEEDS = {"python": ["python3"], "cpp": ["cmake", "g++"], "rust": ["cargo"], "java": ["mvn", "javac"]}


def build_outside(lang: str, kit: Path) -> None:
    if KITS[lang].build:
        r = subprocess.run(KITS[lang].build, shell=True, cwd=kit, capture_output=True, text=True, timeout=900)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]


def grade(lang: str, kit: Path, cases, files_, sandbox_build: bool):
    opts = GradeOptions(limits=Limits(timeout=10.0, start_timeout=30.0, run_timeout=300),
                        build=KITS[lang].build if sandbox_build else None)
    return grade_submission("student", KITS[lang].command, kit, cases, files_, default_rubric(), opts)


def test_every_kit_has_one_stub_per_catalogue_op():
    ops = sorted(catalogue().ops)
    for lang in KITS:
        fs = files(lang)
        edit = fs[KITS[lang].edit]
        for op in ops:
            assert f'"{op}"' in edit, f"{lang}: no stub for {op}"
            assert catalogue().ops[op].spec in fs["README.md"], f"{lang}: README does not name {op}'s section"
        assert "cgspec run --impl" in fs["README.md"]


def test_scaffold_refuses_a_non_empty_folder(tmp_path):
    (tmp_path / "x").write_text("mine")
    with pytest.raises(FileExistsError):
        scaffold("python", tmp_path)


@pytest.mark.parametrize("lang", ["python", "cpp", "rust", "java"])
def test_kit_builds_answers_hello_is_all_unsupported_and_one_filled_op_passes(lang, tmp_path):
    if lang != "python" and os.environ.get("CGSPEC_SLOW") != "1":
        # python is cheap and always runs; the compiled kits are the slow part of the suite
        pytest.skip("slow: run by `make test-grade` (CGSPEC_SLOW=1)")
    missing = [t for t in NEEDS[lang] if shutil.which(t) is None]
    if missing:
        pytest.fail(f"{lang} kit needs {missing} (make test-grade installs them)")
    kit = scaffold(lang, tmp_path / f"{lang}-kit")
    files_ = case_files([CASES])
    cases = load_cases(files_)
    in_sandbox = lang in ("python", "cpp")
    if not in_sandbox:
        build_outside(lang, kit)

    # as it stands: builds, says hello listing every op, and every vector is unsupported
    g = grade(lang, kit, cases, files_, sandbox_build=in_sandbox)
    assert g.gradable, g.could_not_run
    if in_sandbox and KITS[lang].build:
        assert g.build["ok"], g.build["output"][-2000:]
    assert set(g.run.hello["ops"]) == set(catalogue().ops)
    assert g.run.hello["language"] == lang
    assert Counter(r.outcome for r in g.results()) == Counter({"unsupported": len(g.results())})
    assert g.score == 0 and g.max_score > 0

    # fill in clip.outcode: that op passes, everything else stays unsupported
    fill_in_outcode(lang, kit)
    if not in_sandbox:
        build_outside(lang, kit)
    g = grade(lang, kit, cases, files_, sandbox_build=in_sandbox)
    by_op: dict[str, Counter] = {}
    for r in g.results():
        by_op.setdefault(r.case.op, Counter())[r.outcome] += 1
    bad = [r for r in g.results() if r.case.op == "clip.outcode" and not r.passed]
    assert not bad, [(r.case.id, r.outcome, r.note, r.got) for r in bad[:5]]
    assert all(set(c) == {"unsupported"} for op, c in by_op.items() if op != "clip.outcode"), by_op
    item = [s for s in g.items if s.item.op == "clip.outcode"][0]
    assert item.full and g.score == item.max_score


def test_python_kit_hello_by_itself(tmp_path):
    kit = scaffold("python", tmp_path / "kit")
    hello = hello_only(Implementation("k", ["python3", "driver.py"], cwd=str(kit)), Settings(start_timeout=10))
    assert hello and hello["protocol"] == 1 and hello["name"] == "student"
