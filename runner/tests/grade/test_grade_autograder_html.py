"""The Gradescope autograder zip (run as Gradescope would, with a local cgspec) and the HTML
report's self-containedness (its browser test is runner/tests/html, `make test-report`)."""

from __future__ import annotations

import json
import os
import re
import stat
import subprocess
import sys
import zipfile
from pathlib import Path

from cgspec.cli import main as cgspec_main
from cgspec.grade.html import render
from cgspec.grade.scaffold import scaffold
from cgspec.paths import CASES
from gradehelpers import fill_in_outcode

CGSPEC = str(Path(sys.executable).with_name("cgspec"))


def test_autograder_zip_runs_as_gradescope_runs_it(tmp_path):
    z = tmp_path / "autograder.zip"
    rubric = tmp_path / "r.toml"
    rubric.write_text('title = "HW"\n[[items]]\nop = "clip.outcode"\npoints = 4\n[[items]]\nop = "clip.lb_rule"\n')
    assert cgspec_main(["autograder", "--lang", "python", "--rubric", str(rubric), "--cases",
                        str(CASES / "clip"), "--grade-args", "--timeout 2", "-o", str(z)]) == 0
    with zipfile.ZipFile(z) as zf:
        names = zf.namelist()
        for script in ("setup.sh", "run_autograder"):
            assert script in names                                   # at the zip's root
            mode = zf.getinfo(script).external_attr >> 16
            assert mode & stat.S_IXUSR, f"{script} is not executable"
        assert "cgspec/rubric.toml" in names and "cgspec/spec/ops.json" in names
        assert any(n.startswith("cgspec/vectors/") for n in names) and "cgspec/kit/driver.py" in names
        assert not any("/tests/" in n for n in names)
        ag = tmp_path / "autograder"
        zf.extractall(ag / "source")
    for script in ("setup.sh", "run_autograder"):
        subprocess.run(["bash", "-n", str(ag / "source" / script)], check=True)
    # a submission: the python kit with clip.outcode done
    sub = scaffold("python", ag / "submission")
    fill_in_outcode("python", sub)
    env = {**os.environ, "AUTOGRADER": str(ag), "CGSPEC": CGSPEC}
    r = subprocess.run(["bash", str(ag / "source" / "run_autograder")], env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    doc = json.loads((ag / "results" / "results.json").read_text())
    tests = {t["name"]: t for t in doc["tests"]}
    assert set(tests) == {"clip.outcode", "clip.lb_rule"}
    assert tests["clip.outcode"]["score"] == tests["clip.outcode"]["max_score"] == 4.0
    assert tests["clip.lb_rule"]["score"] == 0 and doc["score"] == 4.0
    # should cgspec itself fail, run_autograder still leaves a could-not-run result
    env["CGSPEC"] = "/bin/false"
    subprocess.run(["bash", str(ag / "source" / "run_autograder")], env=env, check=True, timeout=60)
    doc = json.loads((ag / "results" / "results.json").read_text())
    assert doc["score"] == 0 and doc["tests"][0]["name"].startswith("could not run")


def test_html_report_is_self_contained(tmp_path):
    results = tmp_path / "g.json"
    sub = scaffold("python", tmp_path / "kit")
    fill_in_outcode("python", sub)
    cgspec_main(["grade", str(sub), "--impl", "s=python3 driver.py", "--cases", str(CASES / "clip" / "outcode.json"),
                 "--cases", str(CASES / "clip" / "lb_rule.json"), "--format", "json", "--output", str(results),
                 "--quiet"])
    page = tmp_path / "r.html"
    assert cgspec_main(["report", str(results), "-o", str(page)]) == 0
    text = page.read_text()
    assert not re.search(r'(src|href)="(https?:)?//', text)           # nothing fetched
    assert "<script>" in text and "<style>" in text and 'id="score"' in text
    doc = json.loads(results.read_text())
    assert render(doc).count('class="cell') == 2                       # two ops, one implementation
