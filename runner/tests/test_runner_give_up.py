"""A broken implementation costs a bounded time: the runner gives up after a number of failed
sessions in a row and reports the rest as not run (Settings.max_failed_sessions)."""

from __future__ import annotations

import io

from cgspec.cases import load_cases
from cgspec.report import RunReport, write_text
from cgspec.run import Implementation, Settings, run_implementation

OK = {"action": "no_change", "t": None}


def test_a_program_that_hangs_at_its_third_call_is_given_up(fake_cmd, case_file):
    cases = load_cases([case_file([(f"t/{i}", {"reply": OK}, OK) for i in range(200)])])
    settings = Settings(timeout=0.3, start_timeout=10.0, max_failed_sessions=4)
    res = run_implementation(Implementation("hangs", fake_cmd("--hang-at", "3")), cases, settings)
    outcomes = [r.outcome for r in res.results]
    assert len(outcomes) == 200
    # four sessions: two answers and a timeout each, then the rest is not run
    assert outcomes[:12] == ["pass", "pass", "timeout"] * 4
    assert set(outcomes[12:]) == {"not-run"}
    assert res.starts == 4
    assert "gave up after 4 sessions in a row" in res.gave_up and "188 cases not run" in res.gave_up
    assert res.results[-1].note.startswith("not run: the runner gave up")
    out = io.StringIO()
    write_text(RunReport([res], "strict", "0" * 64, ["fake.json"]), out, color=False)
    text = out.getvalue()
    assert "188 not-run" in text and "[hangs] the runner gave up after 4 sessions" in text
    assert "NOT all passed" in text


def test_sparse_failures_do_not_give_up(fake_cmd, case_file):
    """Sessions that answer many calls before failing are not counted: a crash every 20 calls
    still runs every case."""
    spec = [(f"t/{i}", {"behave": "crash"} if i % 20 == 19 else {"reply": OK}, OK) for i in range(120)]
    res = run_implementation(Implementation("sparse", fake_cmd()), load_cases([case_file(spec)]),
                             Settings(timeout=3.0, start_timeout=10.0, max_failed_sessions=2))
    outcomes = [r.outcome for r in res.results]
    assert outcomes.count("crash") == 6 and outcomes.count("pass") == 114
    assert res.gave_up == ""


def test_zero_means_never_give_up(fake_cmd, case_file):
    cases = load_cases([case_file([(f"t/{i}", {"reply": OK}, OK) for i in range(9)])])
    res = run_implementation(Implementation("hangs", fake_cmd("--hang-at", "3")), cases,
                             Settings(timeout=0.3, start_timeout=10.0, max_failed_sessions=0))
    assert [r.outcome for r in res.results] == ["pass", "pass", "timeout"] * 3
