"""The pytest plugin (cgspec.pytest): vectors as pytest items through the protocol, and @vectors in-process."""

import sys
from functools import lru_cache
from pathlib import Path

import pytest

from cgspec.cases import case_files, load_cases

pytest_plugins = ["pytester"]

MUTANT = Path(__file__).parent / "fakes" / "mutant_python.py"
BROKEN_CS = f"broken=env MUTANT=cs-order {sys.executable} {MUTANT}"


@lru_cache(maxsize=None)
def n_vectors(op):
    return sum(1 for c in load_cases(case_files()) if c.op == op)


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


def test_every_vector_is_one_item_named_by_its_id(pytester):
    r = pytester.runpytest("--cgspec-impl", "python", "--cgspec-op", "clip.lb_rule", "--collect-only", "-q")
    ids = [line for line in r.outlines if line.startswith("cgspec[python]::")]
    want = [c.id for c in load_cases(case_files()) if c.op == "clip.lb_rule"]
    assert ids == [f"cgspec[python]::{i}" for i in want]


def test_the_reference_passes_every_item(pytester):
    r = pytester.runpytest("--cgspec-impl", "python", "--cgspec-op", "clip.lb_rule", "--cgspec-op", "clip.outcode")
    r.assert_outcomes(passed=n_vectors("clip.lb_rule") + n_vectors("clip.outcode"))


def test_a_broken_program_fails_items_with_the_runners_diff(pytester):
    r = pytester.runpytest("--cgspec-impl", BROKEN_CS, "--cgspec-op", "clip.cohen_sutherland")
    outcomes = r.parseoutcomes()
    assert outcomes["failed"] > 0 and outcomes["passed"] > 0
    assert outcomes["failed"] + outcomes["passed"] == n_vectors("clip.cohen_sutherland")
    text = r.stdout.str()
    # the runner's failure text: id, spec anchor, args, expected, got, a per-field diff
    assert "cs/both-outside-corner-regions (clip.cohen_sutherland): fail" in text
    assert "spec: spec/clip.md#cohen-sutherland" in text
    assert '"boundary":"bottom"' in text and "[exact] array lengths differ" in text


def test_k_selects_vectors_by_id(pytester):
    r = pytester.runpytest("--cgspec-impl", "python", "--cgspec-op", "clip.lb_rule", "-k", "entering-t-negative")
    r.assert_outcomes(passed=1)


def test_known_failures_become_xfail(pytester):
    pytester.makefile(".toml", known='"cs/both-outside-corner-regions" = "we clip bottom first"\n')
    r = pytester.runpytest("--cgspec-impl", BROKEN_CS, "--cgspec-op", "clip.cohen_sutherland",
                           "--cgspec-known-failures", "known.toml", "-k", "both-outside-corner-regions")
    outcomes = r.parseoutcomes()
    assert outcomes.get("xfailed") == 1 and outcomes.get("failed", 0) >= 1   # the -reversed twin is not listed


def test_unsupported_fails_unless_skipped(pytester):
    stub = pytester.makepyfile(stub='''
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m["type"] == "hello":
        print(json.dumps({"type": "hello", "protocol": 1, "name": "stub", "version": "0", "ops": []}), flush=True)
    elif m["type"] == "bye":
        break
''')
    impl = f"stub={sys.executable} {stub}"
    r = pytester.runpytest("--cgspec-impl", impl, "--cgspec-op", "clip.outcode")
    r.assert_outcomes(failed=n_vectors("clip.outcode"))
    r = pytester.runpytest("--cgspec-impl", impl, "--cgspec-op", "clip.outcode", "--cgspec-skip-unsupported")
    r.assert_outcomes(skipped=n_vectors("clip.outcode"))


def test_no_option_no_items(pytester):
    pytester.makepyfile("def test_x():\n    pass\n")
    pytester.runpytest().assert_outcomes(passed=1)


# --- in-process -------------------------------------------------------------------------

IN_PROCESS = '''
from cgref import clip
from cgref.errors import CgError
from cgspec.pytest import vectors

@vectors("clip.lb_rule")
def test_right(vector):
    vector.check(clip.lb_rule)

def wrong(p, q):
    r = clip.lb_rule(p, q)
    if r.t is not None and r.t < 0:
        return type(r)(r.action, -r.t)      # a sign bug
    return r

@vectors("clip.lb_rule")
def test_wrong(vector):
    vector.check(wrong)
'''


def test_in_process_right_and_wrong_functions(pytester):
    pytester.makepyfile(test_student=IN_PROCESS)
    r = pytester.runpytest("-q", "-k", "test_right")
    out = r.parseoutcomes()
    n = n_vectors("clip.lb_rule")
    # every vector passes except those checking the protocol's argument decoding, which are skipped
    assert out.get("failed", 0) == 0 and out["passed"] + out.get("skipped", 0) == n and out["skipped"] > 0
    r = pytester.runpytest("-q", "-k", "test_wrong", "-rs")
    out = r.parseoutcomes()
    assert out["failed"] > 0 and out["passed"] > 0
    text = r.stdout.str()
    assert "test_wrong[lb-rule/entering-t-negative]" in text
    assert "(clip.lb_rule): fail" in text and "want -0.5 got 0.5" in text
    assert "checks the protocol layer's argument decoding" in text


def test_in_process_errors_compare_codes(pytester):
    pytester.makepyfile(test_err='''
from cgref import clip
from cgspec.pytest import vectors

class SpecError(Exception):
    def __init__(self, code):
        super().__init__(code)
        self.code = code

def always_degenerate(p, q):
    raise SpecError("degenerate")

def crash(p, q):
    raise ZeroDivisionError("oops")

errs = lambda v: v.expect_error is not None and "missing" not in v.id and "mistyped" not in v.id

@vectors("clip.lb_rule", where=errs)
def test_codes(vector):
    vector.check(always_degenerate)

@vectors("clip.lb_rule", where=lambda v: v.id == "lb-rule/entering-t-negative")
def test_crash(vector):
    vector.check(crash)
''')
    r = pytester.runpytest("-q")
    text = r.stdout.str()
    assert "expected error 'out_of_range', got error 'degenerate'" in text \
        or "expected error 'invalid_argument', got error 'degenerate'" in text
    assert "ZeroDivisionError" in text                # a plain exception is a crash, not a result
    assert r.parseoutcomes()["failed"] >= 2


def test_vectors_for_an_unknown_op_is_an_error():
    from cgspec.pytest import load_vectors
    with pytest.raises(ValueError, match="no vectors"):
        load_vectors("clip.nonexistent")


def test_the_python_kit_runs_the_vectors_with_plain_pytest(pytester, tmp_path):
    from cgspec.grade.scaffold import scaffold
    kit = scaffold("python", tmp_path / "kit")
    with open(kit / "ops.py", "a") as f:         # a student who has written one op, with cgref's help
        f.write(SOLVED_LB_RULE)
    pytester.chdir()
    r = pytester.runpytest(str(kit), "-q", "-k", "lb-rule or outcode", "-p", "no:cacheprovider")
    out = r.parseoutcomes()
    n = n_vectors("clip.lb_rule")
    # lb_rule passes (its argument-shape vectors are the driver's and skipped); outcode is a stub: skipped
    assert out.get("failed", 0) == 0 and 0 < out["passed"] < n
    assert out["passed"] + out["skipped"] == n + n_vectors("clip.outcode")
