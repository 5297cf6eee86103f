"""The number-token vectors (cases/numbers/): sent exactly as written, and right by the oracle."""

from __future__ import annotations

import json
import sys
import textwrap

from cgspec import oracle
from cgspec.cases import case_files, load_cases
from cgspec.impls import Implementation
from cgspec.paths import CASES
from cgspec.run import Settings, run_implementation

NUMBERS = case_files([CASES / "numbers"])


def test_each_case_agrees_with_the_oracle_on_the_args_as_written():
    cases = load_cases(NUMBERS)
    assert len(cases) >= 5
    for c in cases:
        args = json.loads(c.raw_args)   # the json module reads -0 as the integer 0, as the spec does
        want = ("error", c.data["expect_error"]) if "expect_error" in c.data else ("result", c.data["expect"])
        got = oracle.spec_call(c.op, args)
        assert got is not None and got[0] == want[0], c.id
        if want[0] == "result":
            assert json.dumps(got[1]) == json.dumps(want[1]), c.id   # -0.0 and 0.0 differ here
        else:
            assert got[1] == want[1], c.id


def test_the_runner_sends_the_args_as_written(tmp_path):
    seen = tmp_path / "lines.txt"
    recorder = textwrap.dedent(f"""
        import json, sys
        out = open({str(seen)!r}, "w")
        for line in sys.stdin:
            msg = json.loads(line)
            if msg["type"] == "hello":
                print(json.dumps({{"type": "hello", "protocol": 1, "ops": ["clip.liang_barsky"]}}), flush=True)
            elif msg["type"] == "call":
                out.write(line)
                print(json.dumps({{"type": "unsupported", "id": msg["id"]}}), flush=True)
            else:
                break
        out.close()
    """)
    impl = Implementation("recorder", [sys.executable, "-c", recorder])
    cases = [c for c in load_cases(NUMBERS) if c.id == "numbers/lb-int-minus-zero"]
    run = run_implementation(impl, cases, Settings(timeout=5))
    assert [r.outcome for r in run.results] == ["unsupported"]
    line = seen.read_text()
    assert '"args":{"p0":[-0,5.0],"p1":[3.0,4.0],' in line, line
    # the report keeps the args as parsed
    assert cases[0].args["p0"] == [0, 5.0]
