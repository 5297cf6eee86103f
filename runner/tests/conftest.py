import json
import sys
from pathlib import Path

import pytest

FAKE = Path(__file__).parent / "fakes" / "fake_impl.py"


@pytest.fixture
def fake_cmd():
    """The command line of the fake implementation, with extra flags."""
    def make(*flags: str) -> list[str]:
        return [sys.executable, str(FAKE), *flags]
    return make


@pytest.fixture
def case_file(tmp_path):
    """Write a one-op vector file of lb_rule cases; each case is (id, args, expect-or-error)."""
    def make(cases, op="clip.lb_rule", name="fake.json"):
        doc = {"op": op, "spec": "spec/clip.md#lb-rule", "cases": []}
        for cid, args, expect in cases:
            c = {"id": cid, "description": f"runner test {cid}", "provenance": "hand", "args": args}
            if isinstance(expect, str):
                c["expect_error"] = expect
            else:
                c["expect"] = expect
            doc["cases"].append(c)
        path = tmp_path / name
        path.write_text(json.dumps(doc))
        return path
    return make
