"""The runner against hostile fake implementations (spec/protocol.md#failures).

Every test runs real processes through the real session code; the fake answers what
each case's args tell it to, so the expected outcome of every case is known here.
"""

from __future__ import annotations

import io
import json
import xml.etree.ElementTree as ET

from cgspec.cases import load_cases
from cgspec.report import RunReport, write_json, write_junit, write_text
from cgspec.run import Implementation, Settings, run_implementation
from cgspec.session import MAX_DIAG_CASE

OK = {"action": "no_change", "t": None}
FAST = Settings(timeout=3.0, start_timeout=10.0)   # generous: CI machines are busy


def run(fake_cmd, case_file, cases, *flags, settings=FAST):
    loaded = load_cases([case_file(cases)])
    return run_implementation(Implementation("fake", fake_cmd(*flags)), loaded, settings)


def outcomes(result):
    return {r.case.id: r.outcome for r in result.results}


def test_well_behaved_passes(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [(f"t/ok-{i}", {"reply": OK}, OK) for i in range(200)])
    assert set(outcomes(res).values()) == {"pass"}
    assert res.starts == 1
    assert len(res.results) == 200


def test_wrong_answer_gives_a_diff_with_the_case_id(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [
        ("t/right", {"reply": OK}, OK),
        ("t/wrong", {"reply": {"action": "reject", "t": -0.0}}, {"action": "reject", "t": 0.0}),
    ])
    wrong = [r for r in res.results if r.case.id == "t/wrong"][0]
    assert wrong.outcome == "fail"
    assert [(d.path, d.want, d.got) for d in wrong.diffs] == [("t", 0.0, -0.0)]
    assert outcomes(res)["t/right"] == "pass"


def test_partial_implementation_reports_the_rest_unsupported(fake_cmd, case_file, tmp_path):
    files = [case_file([("t/rule", {"reply": OK}, OK)]),
             case_file([("t/outcode", {"reply": 0}, 0)], op="clip.outcode", name="o.json")]
    res = run_implementation(Implementation("fake", fake_cmd("--ops", "clip.lb_rule")), load_cases(files), FAST)
    assert outcomes(res) == {"t/rule": "pass", "t/outcode": "unsupported"}
    res = run(fake_cmd, case_file, [("t/u", {"behave": "unsupported"}, OK)])
    assert outcomes(res) == {"t/u": "unsupported"}


def test_crash_is_reported_against_its_case_and_the_run_goes_on(fake_cmd, case_file):
    cases = [("t/a", {"reply": OK}, OK), ("t/crash", {"behave": "crash"}, OK),
             ("t/b", {"reply": OK}, OK), ("t/segv", {"behave": "segv"}, OK), ("t/c", {"reply": OK}, OK)]
    res = run(fake_cmd, case_file, cases)
    assert outcomes(res) == {"t/a": "pass", "t/crash": "crash", "t/b": "pass", "t/segv": "crash", "t/c": "pass"}
    notes = {r.case.id: r.note for r in res.results}
    assert "status 3" in notes["t/crash"]
    assert "SIGSEGV" in notes["t/segv"]
    assert res.starts == 3


def test_a_crash_keeps_its_traceback(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/a", {"reply": OK}, OK), ("t/tb", {"behave": "traceback"}, OK)])
    tb = res.results[1]
    assert tb.outcome == "crash" and "status 1" in tb.note
    assert "[stderr] ZeroDivisionError: division by zero" in tb.diagnostics


def test_hang_times_out_and_the_next_case_runs(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/hang", {"behave": "hang"}, OK), ("t/after", {"reply": OK}, OK)],
              settings=Settings(timeout=1.5, start_timeout=10.0))
    assert outcomes(res) == {"t/hang": "timeout", "t/after": "pass"}


def test_non_protocol_stdout_and_stderr_are_kept_with_the_case(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/garbage", {"behave": "garbage", "reply": OK}, OK),
                                    ("t/stderr", {"behave": "stderr", "reply": OK}, OK)])
    by_id = {r.case.id: r for r in res.results}
    assert by_id["t/garbage"].outcome == "pass"
    assert any("debug: computing the answer" in d for d in by_id["t/garbage"].diagnostics)
    assert any("{not json" in d for d in by_id["t/garbage"].diagnostics)
    assert by_id["t/stderr"].outcome == "pass"
    # stderr is a separate pipe: the line is kept, with its case or (written right after the
    # previous reply) with the case before it
    kept = by_id["t/stderr"].diagnostics + by_id["t/garbage"].diagnostics
    assert sum(d.startswith("[stderr] warning: about to answer") for d in kept) == 1


def test_output_before_hello_is_kept(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/a", {"reply": OK}, OK)], "--print-before-hello")
    assert outcomes(res) == {"t/a": "pass"}
    assert any("hello world" in d for d in res.results[0].diagnostics)


def test_flood_of_output_is_cut_and_bounded(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/flood", {"behave": "flood"}, OK), ("t/after", {"reply": OK}, OK)],
              settings=Settings(timeout=2.0, start_timeout=10.0))
    flood = res.results[0]
    assert flood.outcome == "timeout"
    assert sum(len(d) for d in flood.diagnostics) < MAX_DIAG_CASE + 1000
    assert "more lines of output not kept" in flood.diagnostics[-1]
    assert res.results[1].outcome == "pass"


def test_endless_line_is_cut(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/huge", {"behave": "huge_line"}, OK), ("t/after", {"reply": OK}, OK)],
              settings=Settings(timeout=2.0, start_timeout=10.0))
    assert outcomes(res) == {"t/huge": "timeout", "t/after": "pass"}


def test_out_of_order_and_missing_replies_are_protocol_errors(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [
        ("t/ooo", {"behave": "out_of_order", "reply": OK}, OK), ("t/a", {"reply": OK}, OK),
        ("t/skip", {"behave": "skip"}, OK), ("t/b", {"reply": OK}, OK)])
    o = outcomes(res)
    assert o["t/ooo"] == "protocol-error"
    assert o["t/a"] == "pass"
    # the skipped reply shows up as the next call's id arriving while t/skip is awaited
    assert o["t/skip"] == "protocol-error"
    assert o["t/b"] == "pass"


def test_malformed_replies_are_protocol_errors(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/code", {"behave": "bad_code"}, OK), ("t/nov", {"behave": "no_value"}, OK),
                                    ("t/ok", {"reply": OK}, OK)])
    assert outcomes(res) == {"t/code": "protocol-error", "t/nov": "protocol-error", "t/ok": "pass"}


def test_error_codes_are_compared(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [
        ("t/right-code", {"behave": "error", "code": "out_of_range"}, "out_of_range"),
        ("t/wrong-code", {"behave": "error", "code": "degenerate"}, "out_of_range"),
        ("t/result-not-error", {"reply": OK}, "invalid_argument"),
        ("t/error-not-result", {"behave": "error", "code": "invalid_argument"}, OK)])
    assert outcomes(res) == {"t/right-code": "pass", "t/wrong-code": "error-mismatch",
                             "t/result-not-error": "error-mismatch", "t/error-not-result": "error-mismatch"}


def test_no_hello_gives_up_after_three_starts(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/a", {"reply": OK}, OK), ("t/b", {"reply": OK}, OK)], "--no-hello")
    assert set(outcomes(res).values()) == {"crash"}
    assert res.starts == 3
    assert "3 starts failed" in res.results[0].note


def test_bad_hello_is_a_protocol_error(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/a", {"reply": OK}, OK)], "--bad-hello")
    assert outcomes(res) == {"t/a": "protocol-error"}


def test_an_implementation_that_stops_reading_does_not_block_the_runner(fake_cmd, case_file):
    big = {"reply": OK, "padding": "z" * 200_000}   # three calls of 200 kB overfill any pipe buffer
    res = run(fake_cmd, case_file, [(f"t/{i}", big, OK) for i in range(3)], "--no-read",
              settings=Settings(timeout=0.5, start_timeout=5.0, max_start_failures=1))
    assert set(outcomes(res).values()) == {"timeout"}


def test_command_as_shell_string(case_file, fake_cmd):
    cmd = " ".join(fake_cmd())
    loaded = load_cases([case_file([("t/a", {"reply": OK}, OK)])])
    res = run_implementation(Implementation("shell", cmd), loaded, FAST)
    assert outcomes(res) == {"t/a": "pass"}


def test_reports_in_every_format(fake_cmd, case_file):
    res = run(fake_cmd, case_file, [("t/ok", {"reply": OK}, OK),
                                    ("t/bad", {"reply": {"action": "reject", "t": None}}, OK),
                                    ("t/crash", {"behave": "crash"}, OK)])
    rep = RunReport([res], "strict", "0" * 64, ["fake.json"])
    out = io.StringIO()
    write_json(rep, out)
    doc = json.loads(out.getvalue())
    assert doc["header"]["vectors_sha256"] == "0" * 64
    assert doc["header"]["protocol"] == 1
    assert [r["outcome"] for r in doc["records"]] == ["pass", "fail", "crash"]
    assert doc["records"][1]["diffs"][0]["path"] == "action"
    out = io.StringIO()
    write_junit(rep, out)
    root = ET.fromstring(out.getvalue().split("\n", 1)[1])
    suite = root.find("testsuite")
    assert suite.get("name") == "fake" and suite.get("failures") == "1" and suite.get("errors") == "1"
    names = [(tc.get("name"), tc.get("classname")) for tc in suite.findall("testcase")]
    assert names == [("t/ok", "clip.lb_rule"), ("t/bad", "clip.lb_rule"), ("t/crash", "clip.lb_rule")]
    assert "want \"no_change\"" in suite.findall("testcase")[1].find("failure").text
    out = io.StringIO()
    write_text(rep, out, color=False)
    text = out.getvalue()
    assert "t/bad" in text and "1 pass 1 fail 1 crash" in text and "NOT all passed" in text
