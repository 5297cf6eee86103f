"""cgspec fuzz finds a planted bug, shrinks it, and writes a regression vector from the oracle."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from cgspec import oracle
from cgspec.client import Answer, Client
from cgspec.fuzz import disagreement, fuzz_op, recombine, write_regression
from cgspec.impls import Implementation, reference
from cgspec.session import Settings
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


PLANTED = Path(__file__).parent / "fakes" / "planted.py"


@pytest.mark.parametrize("op", ["clip.outcode", "bump.pattern", "texture.checks", "uv.plane_coords", "ppm.decode"])
def test_a_planted_disagreement_in_each_area_gets_the_oracles_expected_value(op, tmp_path):
    planted = Implementation(f"planted-{op}", [sys.executable, str(PLANTED)], env={"PLANT_OP": op, **_env()})
    clients = [Client(reference("python"), Settings(timeout=5)), Client(planted, Settings(timeout=5))]
    try:
        f = fuzz_op(op, clients, 200, 0, "strict", False)
    finally:
        for c in clients:
            c.close()
    assert f.problem is not None
    assert "answers result" in f.problem and "error degenerate" in f.problem
    where = write_regression(f, 0, cases_dir=tmp_path, pending_dir=tmp_path / "pending")
    path = tmp_path / "regressions" / f"{op.replace('.', '_')}.json"
    assert Path(where) == path, "no oracle expected value: written for a person to decide"
    case = json.loads(path.read_text())["cases"][0]
    kind, value = oracle.spec_call(op, f.args)
    assert kind == "result" and case["expect"] == value
    assert validate_files([path]) == ([], 1)
    from cgspec.cases import load_cases
    from cgspec.run import run_implementation
    cases = load_cases([path])
    assert run_implementation(reference("python"), cases).results[0].outcome == "pass"
    assert run_implementation(planted, cases).results[0].outcome == "error-mismatch"


def test_recombined_batches_shrink_to_one_failing_input():
    """The planted cs-order bug found through batches: what is reported is one argument set
    (not the batch), and replaying that one input alone shows the disagreement."""
    clients = [Client(reference("python"), Settings(timeout=5)), Client(mutant("cs-order"), Settings(timeout=5))]
    try:
        f = fuzz_op("clip.cohen_sutherland", clients, 2000, 0, "strict", False)
        assert f.problem is not None
        assert set(f.args) == {"p0", "p1", "window"}
        replay = {c.impl.label: c.call("clip.cohen_sutherland", f.args) for c in clients}
        assert disagreement("clip.cohen_sutherland", replay, "strict") == f.problem
    finally:
        for c in clients:
            c.close()


def test_recombine_is_deterministic_and_keeps_the_drawn_sets_first():
    drawn = [{"point": [float(i), -float(i)], "window": {"xmin": 0.0, "ymin": 0.0, "xmax": float(i), "ymax": 1.0}}
             for i in range(1, 4)]
    a, b = recombine(drawn, 50), recombine(drawn, 50)
    # point x, point y and xmax take 3 values each; xmin, ymin, ymax one: 27 distinct sets in all
    assert a == b and a[:3] == drawn and len(a) == 27
    assert len({json.dumps(x) for x in a}) == 27              # each once
    assert len(recombine(drawn, 10)) == 10
    assert recombine(drawn[:1], 50) == drawn[:1]               # one set: nothing to mix
    one_slot = [{"data": "QQ=="}, {"data": "Qg=="}]
    assert recombine(one_slot, 50) == one_slot                 # nothing new to make
