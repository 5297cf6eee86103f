"""`cgspec classroom`: the GitHub Classroom workflow parses, has one graded step per rubric item with
its points, wires the reporter to every step, and each step's command works when run locally."""

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from cgspec.classroom import GRADER, REPORTER
from cgspec.cli import main
from cgspec.grade.rubric import load as load_rubric
from cgspec.grade.scaffold import KITS, scaffold

RUBRIC = '''title = "two ops, one split by flags"
level = "strict"
[[items]]
op = "clip.lb_rule"
name = "lb_rule: the lecture's table"
flags = ["table-row"]
points = 2.5
[[items]]
op = "clip.lb_rule"
name = "lb_rule: everything else"
points = 4
[[items]]
op = "clip.outcode"
points = 3
'''


# a student who has written clip.lb_rule in ops.py (with the reference's help)
SOLVED_LB_RULE = """
from cgref import clip as _clip
from cgref.errors import CgError as _CgError

def clip_lb_rule(p, q):
    try:
        return _clip.lb_rule(p, q)
    except _CgError as e:
        raise SpecError(e.code, str(e)) from None
"""


def write(tmp_path, *args):
    out = tmp_path / "classroom.yml"
    assert main(["classroom", *args, "-o", str(out)]) == 0
    return yaml.safe_load(out.read_text())


def graders(doc):
    steps = doc["jobs"]["run-autograding-tests"]["steps"]
    return [s for s in steps if s.get("uses") == GRADER], steps


@pytest.mark.parametrize("lang", sorted(KITS))
def test_one_graded_step_per_rubric_item_with_its_points(tmp_path, lang):
    doc = write(tmp_path, "--lang", lang)
    assert doc["on"] == ["push", "workflow_dispatch", "repository_dispatch"]
    assert doc["permissions"]["checks"] == "write"
    grade, steps = graders(doc)
    rubric = load_rubric(None)
    assert [s["with"]["test-name"] for s in grade] == [i.name for i in rubric.items]
    assert [s["with"]["max-score"] for s in grade] == [i.points for i in rubric.items]
    ids = [s["id"] for s in grade]
    assert len(set(ids)) == len(ids) and all(re.fullmatch(r"[A-Za-z][A-Za-z0-9_-]*", i) for i in ids)
    reporter = steps[-1]
    assert reporter["uses"] == REPORTER
    assert reporter["with"]["runners"].split(",") == ids
    assert reporter["env"] == {f"{i.upper()}_RESULTS": f"${{{{steps.{i}.outputs.result}}}}" for i in ids}
    for s, item in zip(grade, rubric.items):
        argv = shlex.split(s["with"]["command"])
        assert argv == ["cgspec", "classroom", "--check", item.name, "--impl", f"student={KITS[lang].command}"]
    builds = [s for s in steps if s.get("name") == "Build"]
    assert (builds[0]["run"] if builds else None) == KITS[lang].build


def test_a_rubric_split_by_flags_keeps_names_and_fractional_points(tmp_path, monkeypatch):
    (tmp_path / "rubric.toml").write_text(RUBRIC)
    monkeypatch.chdir(tmp_path)
    doc = write(tmp_path, "--lang", "python", "--rubric", "rubric.toml")
    grade, _ = graders(doc)
    assert [s["with"]["max-score"] for s in grade] == [2.5, 4, 3]
    assert [s["id"] for s in grade] == ["lb_rule-the-lecture-s-table", "lb_rule-everything-else", "clip-outcode"]
    assert all(s["with"]["command"].endswith("--rubric rubric.toml") for s in grade)


def run_step(command, cwd):
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}")
    return subprocess.run(command, shell=True, cwd=cwd, env=env, text=True, capture_output=True, timeout=300)


def test_each_steps_command_runs_locally_and_scores_what_passes(tmp_path, monkeypatch):
    kit = scaffold("python", tmp_path / "kit")
    (kit / "rubric.toml").write_text(RUBRIC)
    monkeypatch.chdir(kit)
    doc = write(kit, "--lang", "python", "--rubric", "rubric.toml", "--install", "cgspec --version")
    grade, steps = graders(doc)
    for s in steps:                          # the plain steps (here: the install stand-in)
        if "run" in s:
            assert run_step(s["run"], kit).returncode == 0, s
    # the stubs answer unsupported: no step passes
    assert [run_step(s["with"]["command"], kit).returncode for s in grade] == [1, 1, 1]
    # a student who has written lb_rule (with the reference's help) gets both lb_rule items
    with open(kit / "ops.py", "a") as f:
        f.write(SOLVED_LB_RULE)
    results = [run_step(s["with"]["command"], kit) for s in grade]
    assert [r.returncode for r in results] == [0, 0, 1]
    assert "all passed" in results[0].stdout
    assert "clip.outcode" in results[2].stdout and "unsupported" in results[2].stdout


def test_check_selects_exactly_the_items_vectors(tmp_path, capsys, monkeypatch):
    (tmp_path / "rubric.toml").write_text(RUBRIC)
    monkeypatch.chdir(tmp_path)
    rc = main(["classroom", "--check", "lb_rule: the lecture's table", "--impl", "python", "--rubric", "rubric.toml"])
    assert rc == 0
    out = capsys.readouterr().out
    from cgspec.cases import case_files, load_cases
    n = sum(1 for c in load_cases(case_files()) if c.op == "clip.lb_rule" and "table-row" in c.data.get("flags", ()))
    assert f"{n} pass" in out and 0 < n
    assert main(["classroom", "--check", "no such item", "--impl", "python", "--rubric", "rubric.toml"]) == 2
