import json
import shutil
from pathlib import Path

import pytest

from cgspec.cases import load_cases
from cgspec.paths import CASES

from gradehelpers import HOSTILE


@pytest.fixture
def submission(tmp_path):
    """A submission folder holding the hostile fake (readable by the sandbox user after the copy)."""
    def make(extra: dict | None = None) -> Path:
        sub = tmp_path / "submission"
        sub.mkdir(exist_ok=True)
        shutil.copy(HOSTILE, sub / "hostile.py")
        for name, text in (extra or {}).items():
            (sub / name).write_text(text)
        return sub
    return make


@pytest.fixture
def outcode_cases(tmp_path):
    """The first n real clip.outcode vectors, in a file of their own."""
    def make(n: int = 3):
        doc = json.loads((CASES / "clip" / "outcode.json").read_text())
        doc["cases"] = [c for c in doc["cases"] if "expect" in c][:n]
        path = tmp_path / f"outcode-{n}.json"
        path.write_text(json.dumps(doc))
        return path, load_cases([path])
    return make
