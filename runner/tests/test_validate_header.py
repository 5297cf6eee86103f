"""The vector-file header (spec/cases.md#header): optional, and checked when present."""

from __future__ import annotations

import json

from cgspec.validate import validate_files
from cgspec.vectors.common import SCHEMA_ID

CASE = {"id": "header-test/one", "description": "An inside point.", "provenance": "hand",
        "args": {"point": [1.0, 1.0], "window": {"xmin": 0.0, "ymin": 0.0, "xmax": 2.0, "ymax": 2.0}},
        "expect": 0}


def _problems(tmp_path, **header):
    doc = {**header, "op": "clip.outcode", "spec": "spec/clip.md#outcode", "cases": [CASE]}
    path = tmp_path / "f.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    problems, _n = validate_files([path])
    return [str(p) for p in problems]


def test_no_header_is_fine(tmp_path):
    assert _problems(tmp_path) == []


def test_a_full_header_is_fine(tmp_path):
    assert _problems(tmp_path, schema=SCHEMA_ID, generator={"name": "by hand", "version": "1"},
                     case_count=1) == []


def test_a_wrong_count_is_reported(tmp_path):
    problems = _problems(tmp_path, case_count=2)
    assert len(problems) == 1 and "case_count" in problems[0], problems


def test_a_foreign_schema_or_bad_generator_is_reported(tmp_path):
    assert _problems(tmp_path, schema="https://example.org/other.json")
    assert _problems(tmp_path, generator={"name": "x"})
    assert _problems(tmp_path, generator="cgspec")
