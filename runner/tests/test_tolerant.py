"""The tolerant level passes an honest port and still fails a real bug (spec/numerics.md#levels).

Each mutant is the Python reference with one change (runner/tests/fakes/mutant_python.py), run
on the committed vectors of the op it touches. `cs-fma` rounds differently, nothing more: it must
fail strict (bits differ) and pass tolerant. The others are bugs: they must fail tolerant.
"""

from __future__ import annotations

import os
import sys
from collections import Counter
from pathlib import Path

import pytest

from cgspec.cases import load_cases
from cgspec.compare import cs_tolerant
from cgspec.catalogue import catalogue
from cgspec.paths import CASES
from cgspec.run import Implementation, Settings, run_implementation

MUTANT = Path(__file__).parent / "fakes" / "mutant_python.py"


def mutant(name: str) -> Implementation:
    return Implementation(f"mutant-{name}", [sys.executable, str(MUTANT)], env={**os.environ, "MUTANT": name})


def outcomes(name: str, rel: str, level: str) -> Counter:
    run = run_implementation(mutant(name), load_cases([CASES / rel]), Settings(level=level))
    return Counter(r.outcome for r in run.results)


def test_fused_cohen_sutherland_passes_tolerant_and_fails_strict():
    strict = outcomes("cs-fma", "clip/cohen_sutherland.json", "strict")
    assert strict["fail"] > 0, strict                       # the bits differ somewhere
    tolerant = outcomes("cs-fma", "clip/cohen_sutherland.json", "tolerant")
    assert set(tolerant) <= {"pass", "acceptable"}, tolerant


@pytest.mark.parametrize("name,rel", [
    ("cs-order", "clip/cohen_sutherland.json"),
    ("cs-open", "clip/cohen_sutherland.json"),
    ("tri-open", "uv/triangle.json"),
    ("cross-sign", "bump/exact_normal.json"),
])
def test_a_real_bug_still_fails_tolerant(name, rel):
    assert outcomes(name, rel, "tolerant")["fail"] > 0


NODE = catalogue().ops["clip.cohen_sutherland"].result
W = {"xmin": 0.0, "ymin": 0.0, "xmax": 10.0, "ymax": 10.0}


def step(boundary, endpoint, point):
    return {"boundary": boundary, "endpoint": endpoint, "point": point}


def test_a_step_within_tolerance_may_be_extra_or_missing():
    args = {"p0": [-5.0, 15.0], "p1": [5.0, 5.0], "window": W}
    want = {"accepted": True, "p0": [0.0, 10.0], "p1": [5.0, 5.0], "steps": [step("top", "p0", [0.0, 10.0])]}
    got = {"accepted": True, "p0": [0.0, 10.0], "p1": [5.0, 5.0],
           "steps": [step("top", "p0", [-2e-16, 10.0]), step("left", "p0", [0.0, 10.0])]}
    assert cs_tolerant(want, got, NODE, args, "tolerant") == []
    assert cs_tolerant(got, want, NODE, args, "tolerant") == []
    # a step that moves its endpoint by more than the tolerance is not slack
    far = dict(got, steps=[step("top", "p0", [-0.5, 10.0]), step("left", "p0", [0.0, 10.0])])
    assert cs_tolerant(want, far, NODE, args, "tolerant")


def test_a_touch_lost_to_rounding_is_acceptable_but_not_a_border_rejected():
    # (8, -2)-(12, 2) touches the corner (10, 0) only; a port's bottom step lands a hair right
    # of it, so both endpoints are right of the window and the next test rejects
    args = {"p0": [8.0, -2.0], "p1": [12.0, 2.0], "window": W}
    want = {"accepted": True, "p0": [10.0, 0.0], "p1": [10.0, 0.0],
            "steps": [step("bottom", "p0", [10.0, 0.0]), step("right", "p1", [10.0, 0.0])]}
    hair = {"accepted": False, "p0": None, "p1": None, "steps": [step("bottom", "p0", [10.000000000000002, 0.0])]}
    assert cs_tolerant(want, hair, NODE, args, "tolerant") == []
    # an open window rejects the exact corner: its endpoint is on the border, not outside
    border = {"accepted": False, "p0": None, "p1": None, "steps": [step("bottom", "p0", [10.0, 0.0])]}
    assert cs_tolerant(want, border, NODE, args, "tolerant")
    # a rejection of a segment whose expected result is not a single point is a bug
    long_args = {"p0": [8.0, -2.0], "p1": [6.0, 4.0], "window": W}
    long_ = {"accepted": True, "p0": [10.0, 0.0], "p1": [6.0, 4.0], "steps": [step("bottom", "p0", [10.0, 0.0])]}
    assert cs_tolerant(long_, hair, NODE, long_args, "tolerant")
