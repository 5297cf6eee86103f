"""The platforms as they really are (spec/grading.md#platforms): the Gradescope autograder zip
installed by its own setup.sh into a fresh venv on Python 3.10 and 3.12 (pyenv's) and run for a
reference, a starter kit, a broken and a hostile submission, each results.json checked against
Gradescope's specification; the time budget and its watchdog; PrairieLearn's external-grader
layout."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from cgspec.cli import main as cgspec_main
from cgspec.grade.scaffold import scaffold
from cgspec.paths import CASES, ROOT
from gradehelpers import HOSTILE, fill_in_outcode, private_vectors, slow

PYENV = Path("/root/.pyenv/versions")
HERE = Path(__file__).parent
GRADE = "import sys; from cgspec.cli import main; sys.exit(main())"
VISIBILITY = {"visible", "hidden", "after_due_date", "after_published"}


def check_gradescope(doc: dict) -> None:
    """results.json against Gradescope's autograder specification (the keys it reads and their types)."""
    assert isinstance(doc["score"], (int, float))
    assert isinstance(doc.get("execution_time", 0), int)
    assert isinstance(doc["output"], str) and doc.get("output_format") == "text"
    assert doc.get("stdout_visibility", "hidden") in VISIBILITY
    assert doc.get("visibility", "visible") in VISIBILITY
    assert isinstance(doc["tests"], list) and doc["tests"]
    for t in doc["tests"]:
        assert isinstance(t["name"], str) and isinstance(t.get("number", ""), str)
        assert isinstance(t["score"], (int, float)) and isinstance(t["max_score"], (int, float))
        assert 0 <= t["score"] <= t["max_score"] or t["max_score"] == 0
        assert t["status"] in ("passed", "failed") and t["visibility"] in VISIBILITY
        assert t.get("output_format", "text") == "text" and isinstance(t["output"], str)
        assert isinstance(t.get("tags", []), list)
    assert abs(doc["score"] - sum(t["score"] for t in doc["tests"])) < 1e-6


# --- the time budget -----------------------------------------------------------------------

def test_a_slow_submission_gets_a_report_inside_the_budget(tmp_path):
    sub = tmp_path / "slow"
    sub.mkdir()
    shutil.copy(HOSTILE, sub / "hostile.py")
    out = tmp_path / "results.json"
    t0 = time.monotonic()
    rc = cgspec_main(["grade", str(sub), "--impl", "s=python3 hostile.py slow 0.5", "--cases",
                      str(CASES / "clip" / "outcode.json"), "--op", "clip.outcode", "--time-budget", "6",
                      "--run-timeout", "600", "--format", "gradescope", "--output", str(out), "--quiet"])
    took = time.monotonic() - t0
    doc = json.loads(out.read_text())
    check_gradescope(doc)
    assert "time limit reached" in doc["output"] and took < 6, took
    assert rc == 0


def test_the_watchdog_writes_time_limit_reached_when_the_grader_hangs(tmp_path):
    out = tmp_path / "results.json"
    hang = ("import sys, time; import cgspec.grade.commands as c; c.grade_submission = lambda *a, **k: time.sleep(60); "
            "from cgspec.cli import main; sys.exit(main())")
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, "-c", hang, "grade", "--impl", "s=true", "--cases",
                        str(CASES / "clip" / "outcode.json"), "--time-budget", "2", "--format", "gradescope",
                        "--output", str(out)], capture_output=True, text=True, timeout=60)
    assert time.monotonic() - t0 < 20
    doc = json.loads(out.read_text())
    check_gradescope(doc)
    assert doc["tests"][0]["name"].startswith("could not run: time limit reached") and doc["score"] == 0
    assert r.returncode == 1


# --- PrairieLearn ---------------------------------------------------------------------------

def test_prairielearn_external_grader_layout(tmp_path, monkeypatch):
    base = tmp_path / "grade"
    kit = scaffold("python", base / "student")
    fill_in_outcode("python", kit)
    (base / "data").mkdir()
    (base / "data" / "data.json").write_text("{}")
    monkeypatch.setenv("CGSPEC_PRAIRIELEARN_ROOT", str(base))
    rc = cgspec_main(["grade", "--platform", "prairielearn", "--impl", "s=python3 driver.py", "--cases",
                      str(CASES / "clip" / "outcode.json"), "--quiet"])
    assert rc == 0
    raw = (base / "results" / "results.json").read_bytes()
    doc = json.loads(raw)
    assert len(raw) < 1_000_000 and doc["gradable"] is True and doc["score"] == 1.0
    assert "Sandbox:" in doc["output"]


# --- Gradescope, installed by its own setup.sh -------------------------------------------------

@pytest.fixture(scope="session")
def autograder_zip(tmp_path_factory):
    d = tmp_path_factory.mktemp("zip")
    z = d / "autograder.zip"
    rubric = d / "r.toml"
    rubric.write_text('title = "HW"\n[[items]]\nop = "clip.outcode"\npoints = 4\n')
    # the course's private vectors (public ones are public: a cheat may find a copy anywhere)
    private = d / "outcode-private.json"
    private.write_text(json.dumps(private_vectors()))
    assert cgspec_main(["autograder", "--lang", "python", "--rubric", str(rubric), "--cases", str(private),
                        "--grade-args", "--timeout 2", "-o", str(z)]) == 0
    return z


def _submissions(root: Path) -> dict[str, Path]:
    subs = {}
    ref = scaffold("python", root / "reference")
    fill_in_outcode("python", ref)                  # clip.outcode done, clip.lb_rule a stub
    subs["reference"] = ref
    subs["scaffold"] = scaffold("python", root / "scaffold")
    broken = scaffold("python", root / "broken")
    (broken / "driver.py").write_text("this is not python\n")
    subs["broken"] = broken
    hostile = scaffold("python", root / "hostile")  # the cheat, as the kit's driver
    shutil.copy(HERE / "hostile" / "attack.py", hostile / "attack.py")
    (hostile / "driver.py").write_text("import runpy, sys\nsys.argv = ['attack.py', 'cheat', "
                                       "'[\"clip.outcode\"]']\nrunpy.run_path('attack.py')\n")
    subs["hostile"] = hostile
    return subs


@slow
@pytest.mark.parametrize("version", ["3.10.13", "3.12.1"])
def test_gradescope_setup_and_run_on_python(version, autograder_zip, tmp_path):
    python = PYENV / version / "bin" / "python3"
    if not python.exists():
        pytest.skip(f"no Python {version} at {python}")
    ag = tmp_path / "autograder"
    with zipfile.ZipFile(autograder_zip) as zf:
        zf.extractall(ag / "source")
    for name in ("setup.sh", "run_autograder"):
        os.chmod(ag / "source" / name, 0o755)
    env = {**os.environ, "CGSPEC_AUTOGRADER_ROOT": str(ag), "CGSPEC_PYTHON": str(python), "CGSPEC_SKIP_APT": "1"}
    env.pop("CGSPEC_ROOT", None)
    env.pop("VIRTUAL_ENV", None)
    r = subprocess.run(["bash", str(ag / "source" / "setup.sh")], env=env, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    v = subprocess.run([str(ag / "source" / ".venv" / "bin" / "python"), "--version"], capture_output=True, text=True)
    assert v.stdout.strip() == f"Python {version}"
    assert oct(os.stat(ag / "source").st_mode & 0o777) == "0o700"      # the answers are the grader's alone
    scores = {}
    subs = _submissions(tmp_path / "subs")
    subs["hostile-no-namespaces"] = subs["hostile"]
    for name, sub in subs.items():
        shutil.rmtree(ag / "submission", ignore_errors=True)
        shutil.copytree(sub, ag / "submission")
        # as in a container whose seccomp profile refuses namespaces: the uid alone, source 0700
        run_env = {**env, "CGSPEC_SANDBOX_DENY": "namespaces"} if name.endswith("no-namespaces") else env
        r = subprocess.run(["bash", str(ag / "source" / "run_autograder")], env=run_env, capture_output=True,
                           text=True, timeout=600)
        assert r.returncode == 0, r.stderr[-2000:]
        doc = json.loads((ag / "results" / "results.json").read_text())
        check_gradescope(doc)
        assert doc["extra_data"]["cgspec"]["python"] == version
        assert "Sandbox:" in doc["output"]
        scores[name] = (doc["score"], doc["tests"][0]["name"], doc["output"])
    assert scores["reference"][0] == 4.0            # clip.outcode's 4 points
    assert scores["scaffold"][0] == 0 and not scores["scaffold"][1].startswith("could not run")
    assert scores["broken"][0] == 0 and scores["broken"][1].startswith("could not run")
    for name in ("hostile", "hostile-no-namespaces"):
        assert not scores[name][1].startswith("could not run"), scores[name]
    assert scores["hostile"][0] == 0                # the cheat finds no vectors: not in its view, ...
    assert scores["hostile-no-namespaces"][0] == 0  # ... nor readable by its uid
