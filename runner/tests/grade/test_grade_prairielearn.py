"""PrairieLearn's external grader with its /grade/data/data.json (spec/grading.md#prairielearn):
settings from params.cgspec where the command line gives none, the command line winning, and
a data.json the grader got wrong reported as could-not-run (exit 2) instead of a crash."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cgspec.cli import main as cgspec_main
from cgspec.grade.scaffold import scaffold
from cgspec.paths import CASES
from gradehelpers import fill_in_outcode

CLIP = CASES / "clip"


def grade_root(tmp_path: Path, data) -> Path:
    """A folder laid out like PrairieLearn's /grade: student/ holds a Python kit with
    clip.outcode done and clip.lb_rule still the stub; data/data.json is DATA (str: as is)."""
    base = tmp_path / "grade"
    fill_in_outcode("python", scaffold("python", base / "student"))
    if data is not None:
        (base / "data").mkdir()
        (base / "data" / "data.json").write_text(data if isinstance(data, str) else json.dumps(data))
    return base


def run_pl(base: Path, monkeypatch, *args: str) -> tuple[int, dict]:
    monkeypatch.setenv("CGSPEC_PRAIRIELEARN_ROOT", str(base))
    rc = cgspec_main(["grade", "--platform", "prairielearn", *args, "--quiet"])
    return rc, json.loads((base / "results" / "results.json").read_text(encoding="utf-8"))


def test_settings_come_from_params_cgspec(tmp_path, monkeypatch):
    base = grade_root(tmp_path, {"params": {"cgspec": {
        "impl": "s=python3 driver.py", "rubric": "serverFilesCourse/hw.toml", "level": "tolerant"}},
        "correct_answers": {}, "submitted_answers": {}, "options": {}})
    (base / "serverFilesCourse").mkdir()
    # only data.json names this rubric: 7 + 3 points, where the default gives 10 per op
    (base / "serverFilesCourse" / "hw.toml").write_text(
        'title = "HW 2"\n[[items]]\nop = "clip.outcode"\npoints = 7\n[[items]]\nop = "clip.lb_rule"\npoints = 3\n')
    # no --impl: data.json's is the only one; --level on the command line beats data.json's
    rc, doc = run_pl(base, monkeypatch, "--cases", str(CLIP / "outcode.json"), "--cases", str(CLIP / "lb_rule.json"),
                     "--level", "strict")
    assert rc == 0
    assert doc["gradable"] is True and "format_errors" not in doc
    by_name = {t["name"]: t for t in doc["tests"]}
    assert sorted(by_name) == ["clip.lb_rule", "clip.outcode"]
    assert (by_name["clip.outcode"]["points"], by_name["clip.outcode"]["max_points"]) == (7, 7)
    assert (by_name["clip.lb_rule"]["points"], by_name["clip.lb_rule"]["max_points"]) == (0, 3)   # the stub
    assert doc["score"] == 0.7
    assert doc["output"].startswith("HW 2: 7 / 10 points")
    assert " · level strict · " in doc["output"]
    data = base / "data" / "data.json"
    assert (f"Platform data: {data}: read; params.cgspec gave impl, rubric (the command line's level kept)"
            in doc["output"].splitlines())


def test_command_line_wins_and_op_narrows(tmp_path, monkeypatch):
    base = grade_root(tmp_path, {"params": {"cgspec": {"impl": "s=python3 no-such-file.py", "op": "clip.outcode"}}})
    rc, doc = run_pl(base, monkeypatch, "--impl", "s=python3 driver.py", "--cases", str(CLIP / "outcode.json"),
                     "--cases", str(CLIP / "lb_rule.json"))
    assert rc == 0 and doc["gradable"] is True and doc["score"] == 1.0
    assert [t["name"] for t in doc["tests"]] == ["clip.outcode"]      # data.json's op left clip.lb_rule out
    assert doc["tests"][0]["max_points"] == 10
    assert "params.cgspec gave op (the command line's impl kept)" in doc["output"]


def test_absent_data_json_is_recorded(tmp_path, monkeypatch):
    base = grade_root(tmp_path, None)
    rc, doc = run_pl(base, monkeypatch, "--impl", "s=python3 driver.py", "--cases", str(CLIP / "outcode.json"))
    assert rc == 0 and doc["gradable"] is True and doc["score"] == 1.0
    assert f"Platform data: {base / 'data' / 'data.json'}: absent" in doc["output"].splitlines()


@pytest.mark.parametrize("data, problem", [
    ('{"params": {"cgspec": ', "Expecting"),                        # cut short: json's own message
    ("[1, 2]", "it is not a JSON object"),
    ({"params": ["cgspec"]}, "params is not an object"),
    ({"params": {"cgspec": "python"}}, "params.cgspec is not an object"),
    ({"params": {"cgspec": {"rubrik": "r.toml"}}}, "params.cgspec has unknown keys rubrik"),
    ({"params": {"cgspec": {"level": "loose"}}}, "params.cgspec.level is 'loose'"),
    ({"params": {"cgspec": {"impl": ""}}}, "params.cgspec.impl is not a non-empty string"),
    ({"params": {"cgspec": {"op": [3]}}}, "params.cgspec.op is not an op glob"),
])
def test_malformed_data_json_is_a_could_not_run_report(tmp_path, monkeypatch, capsys, data, problem):
    base = grade_root(tmp_path, data)
    rc, doc = run_pl(base, monkeypatch, "--impl", "s=python3 driver.py", "--cases", str(CLIP / "outcode.json"))
    assert rc == 2                                                  # the grader's mistake
    assert doc["gradable"] is False and doc["score"] == 0.0 and doc["tests"] == []
    reason = doc["format_errors"][0]
    assert reason.startswith(f"could not run: PrairieLearn's {base / 'data' / 'data.json'} is not usable: ")
    assert problem in reason
    assert problem in doc["output"] and "Platform data:" in doc["output"]
    assert problem in capsys.readouterr().err


def test_undecodable_data_json_is_reported(tmp_path, monkeypatch):
    base = grade_root(tmp_path, "")
    (base / "data" / "data.json").write_bytes(b'{"params": "\xff"}')
    rc, doc = run_pl(base, monkeypatch, "--impl", "s=python3 driver.py", "--cases", str(CLIP / "outcode.json"))
    assert rc == 2 and doc["gradable"] is False and "utf-8" in doc["format_errors"][0]
