"""cgspec fuzz finds a planted bug, shrinks it, and writes a regression vector from the oracle."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from cgspec.client import Client
from cgspec.fuzz import disagreement, fuzz_op, write_regression
from cgspec.client import Answer
from cgspec.impls import reference
from cgspec.run import Implementation, Settings
from cgspec.validate import validate_files

MUTANT = Path(__file__).parent / "fakes" / "mutant_python.py"


def mutant(name: str) -> Implementation:
    return Implementation(f"mutant-{name}", [sys.executable, str(MUTANT)], env={"MUTANT": name, **_env()})


def _env():
    import os
    return dict(os.environ)


def test_disagreement_rules():
    r = lambda v: Answer("result", value=v)  # noqa: E731
    assert disagreement("clip.outcode", {"a": r(1), "b": r(1)}, "strict") is None
    assert "differ" in disagreement("clip.outcode", {"a": r(1), "b": r(2)}, "strict")
    assert "error invalid_argument" in disagreement(
        "clip.outcode", {"a": r(1), "b": Answer("error", code="invalid_argument")}, "strict")
    assert disagreement("clip.outcode", {"a": r(1), "b": Answer("unsupported")}, "strict") is None  # abstains
    assert "crash" in disagreement("clip.outcode", {"a": Answer("crash", note="x")}, "strict")
    assert "non-finite" in disagreement("clip.lb_pq", {"a": r([["NaN", 0.0]] * 4)}, "strict")
    t = lambda z: r({"action": "no_change", "t": z})  # noqa: E731
    assert "differ at t" in disagreement("clip.lb_rule", {"a": t(0.0), "b": t(-0.0)}, "strict")


def test_fuzz_finds_shrinks_and_records_a_planted_bug(tmp_path):
    clients = [Client(reference("python"), Settings(timeout=5)), Client(mutant("cs-order"), Settings(timeout=5))]
    try:
        f = fuzz_op("clip.cohen_sutherland", clients, 400, 0, "strict", False)
    finally:
        for c in clients:
            c.close()
    assert f.problem is not None, "the planted bug was not found"
    where = write_regression(f, 0, cases_dir=tmp_path, pending_dir=tmp_path / "pending")
    path = tmp_path / "regressions" / "clip_cohen_sutherland.json"
    assert Path(where) == path
    doc = json.loads(path.read_text())
    case = doc["cases"][0]
    assert case["provenance"] == "regression" and case["seed"] == 0
    assert "expect" in case or "expect_error" in case
    problems, n = validate_files([path])
    assert problems == [] and n == 1
    # the recorded vector fails the mutant and passes the reference
    from cgspec.cases import load_cases
    from cgspec.run import run_implementation
    cases = load_cases([path])
    assert run_implementation(reference("python"), cases).results[0].outcome == "pass"
    assert run_implementation(mutant("cs-order"), cases).results[0].outcome == "fail"
