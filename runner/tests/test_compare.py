"""The runner's comparators on the shared comparator vectors (spec/comparators.json).

The C++ (impl-cpp/tests/test_compare.cpp) and Rust (impl-rust/cgref-driver/tests/vectors.rs)
copies of the comparators load the same file, so the three agree case for case.
"""

from __future__ import annotations

import json

import pytest

from cgspec.compare import compare
from cgspec.paths import SPEC

DOC = json.loads((SPEC / "comparators.json").read_text(encoding="utf-8"))


def test_the_file_has_both_outcomes_at_both_levels():
    seen = {(c["level"], c["pass"]) for c in DOC["cases"]}
    assert seen == {("strict", True), ("strict", False), ("tolerant", True), ("tolerant", False)}


@pytest.mark.parametrize("case", DOC["cases"], ids=[c["id"] for c in DOC["cases"]])
def test_comparator_vector(case):
    diffs = compare(case["want"], case["got"], case["type"], case["level"],
                    DOC["defaults"][case["level"]])
    assert (not diffs) == case["pass"], f"{case['description']} diffs: {diffs}"
