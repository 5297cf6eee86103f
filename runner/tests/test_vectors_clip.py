"""Checks of cases/clip/*.json that need no implementation.

(a) every hand case's literal expectation agrees with the oracle's spec-pipeline emulation
    (a cross-check of the hand work: a disagreement means the hand working, the oracle or
    the spec is wrong, and is resolved by finding out which);
(b) the generator rewrites the committed files byte for byte (test_vectors_regenerate.py);
(c) every file validates against spec/schema/cases.schema.json, and success-case args
    match the declared argument types of spec/schema/types.schema.json;
(d) each op has >= 30 hand cases, clip.cohen_sutherland and clip.liang_barsky >= 1000
    oracle cases;
(e) ids are unique across the suite, carry the op's prefix, and every flag has a note.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pytest
from jsonschema import Draft202012Validator

from cgspec.oracle import clip as oracle
from cgspec.paths import CASES, SPEC
from cgspec.validate import schema, schema_registry, type_validator
from cgspec.vectors import clip as gen
from cgspec.vectors import common
from cgspec.vectors import hand_clip

CLIP_FILES = [name for name, _op, _spec in gen.FILES]
OPS = {name: op for name, op, _spec in gen.FILES}
PREFIX = {"clip.outcode": "outcode", "clip.cs_classify": "cs-classify", "clip.cohen_sutherland": "cs",
          "clip.lb_pq": "lb-pq", "clip.lb_rule": "lb-rule", "clip.liang_barsky": "lb",
          "clip.window_to_viewport": "w2v"}
NONFINITE = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


def load(name: str) -> dict[str, Any]:
    return json.loads((CASES / "clip" / name).read_text(encoding="utf-8"))


def decode(v: Any) -> Any:
    """Expected values as written in a vector file: non-finite strings become doubles."""
    if isinstance(v, str) and v in NONFINITE:
        return NONFINITE[v]
    if isinstance(v, list):
        return [decode(x) for x in v]
    if isinstance(v, dict):
        return {k: decode(x) for k, x in v.items()}
    return v


def mismatches(want: Any, got: Any, path: str = "$") -> list[str]:
    """Subset rule at every depth; doubles compared bit for bit (so -0.0 != 0.0)."""
    if isinstance(want, dict):
        if not isinstance(got, dict):
            return [f"{path}: want object, got {got!r}"]
        out = []
        for k, v in want.items():
            if k not in got:
                out.append(f"{path}.{k}: missing")
            else:
                out += mismatches(v, got[k], f"{path}.{k}")
        return out
    if isinstance(want, list):
        if not isinstance(got, list) or len(got) != len(want):
            return [f"{path}: want {want!r}, got {got!r}"]
        return [m for i, (a, b) in enumerate(zip(want, got)) for m in mismatches(a, b, f"{path}[{i}]")]
    if isinstance(want, bool) or want is None or isinstance(want, str):
        return [] if (type(got) is type(want) and got == want) else [f"{path}: want {want!r}, got {got!r}"]
    if isinstance(want, (int, float)):
        if isinstance(got, bool) or not isinstance(got, (int, float)):
            return [f"{path}: want {want!r}, got {got!r}"]
        a, b = float(want), float(got)
        if math.isnan(a) and math.isnan(b):
            return []
        if a == b and math.copysign(1.0, a) == math.copysign(1.0, b):
            return []
        return [f"{path}: want {want!r}, got {got!r}"]
    return [f"{path}: unexpected {want!r}"]


# ---------------------------------------------------------------------------------------
# (a) hand cases against the oracle
# ---------------------------------------------------------------------------------------

HAND_CASES = [(op, c) for op, cases in hand_clip.HAND.items() for c in cases]


@pytest.mark.parametrize("op, case", HAND_CASES, ids=[c["id"] for _, c in HAND_CASES])
def test_hand_case_agrees_with_oracle(op, case):
    args = json.loads(json.dumps(common.enc(case["args"])))     # exactly as sent
    kind, value = oracle.spec_call(op, args)
    if "expect_error" in case:
        assert (kind, value) == ("error", case["expect_error"])
    else:
        assert kind == "result", f"oracle raised {value}"
        assert mismatches(decode(case["expect"]), value) == []


@pytest.mark.parametrize("op, case", [(op, c) for op, c in HAND_CASES if "acceptable" in c],
                         ids=[c["id"] for _, c in HAND_CASES if "acceptable" in c])
def test_hand_knife_edges_acceptable_is_the_exact_outcome(op, case):
    a = case["args"]
    check = oracle.check_segment(a["p0"], a["p1"], oracle.decode_window(a, "window"))
    pc = check.cs if op == "clip.cohen_sutherland" else check.lb
    assert pc.knife_edge and "knife-edge" in case["flags"]
    assert case["acceptable"] == [pc.acceptable]


def test_hand_cases_are_marked_hand():
    for _op, c in HAND_CASES:
        assert c["provenance"] == "hand" and c["description"]


# ---------------------------------------------------------------------------------------
# (c) schemas
# ---------------------------------------------------------------------------------------

CASES_SCHEMA = schema("cases.schema.json")
TYPES_SCHEMA = schema("types.schema.json")
REGISTRY = schema_registry()
CATALOGUE = json.loads((SPEC / "ops" / "clip.json").read_text(encoding="utf-8"))["ops"]
_type_validator = type_validator


@pytest.mark.parametrize("name", CLIP_FILES)
def test_file_validates_against_schema(name):
    doc = load(name)
    Draft202012Validator.check_schema(CASES_SCHEMA)
    errors = list(Draft202012Validator(CASES_SCHEMA, registry=REGISTRY).iter_errors(doc))
    assert not errors, errors[0].message
    assert doc["op"] == OPS[name]
    assert doc["spec"] == CATALOGUE[doc["op"]]["spec"]


@pytest.mark.parametrize("name", CLIP_FILES)
def test_success_args_match_declared_types(name):
    doc = load(name)
    decl = CATALOGUE[doc["op"]]["args"]
    validators = {arg: _type_validator(spec["type"]) for arg, spec in decl.items()}
    for c in doc["cases"]:
        if "expect" not in c:
            continue
        for arg, v in validators.items():
            if decl[arg].get("optional") and arg not in c["args"]:
                continue
            assert arg in c["args"], f"{c['id']}: missing {arg}"
            errs = list(v.iter_errors(c["args"][arg]))
            assert not errs, f"{c['id']}.{arg}: {errs[0].message}"


RESULT_FIELDS = {op: set(spec["result"].get("fields", {})) for op, spec in CATALOGUE.items()}


@pytest.mark.parametrize("name", CLIP_FILES)
def test_expect_is_the_full_result(name):
    """Every case gives every field of an object result (and arrays their full length)."""
    doc = load(name)
    op = doc["op"]
    for c in doc["cases"]:
        if "expect" not in c:
            continue
        e = c["expect"]
        if RESULT_FIELDS[op]:
            assert set(e) == RESULT_FIELDS[op], c["id"]
        elif op == "clip.lb_pq":
            assert len(e) == 4 and all(len(pq) == 2 for pq in e)
        elif op == "clip.window_to_viewport":
            assert len(e) == 2


# ---------------------------------------------------------------------------------------
# (d) counts, (e) ids and flags, oracle-case bookkeeping
# ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", CLIP_FILES)
def test_counts(name):
    doc = load(name)
    prov = [c["provenance"] for c in doc["cases"]]
    assert prov.count("hand") >= 30
    if doc["op"] in ("clip.cohen_sutherland", "clip.liang_barsky"):
        assert prov.count("oracle") >= 1000
    if doc["op"] in ("clip.lb_pq", "clip.lb_rule"):
        assert prov.count("oracle") >= 200
    # hand cases first, in a stable order
    assert prov == sorted(prov, key=lambda p: p != "hand")


def test_ids_unique_across_the_suite():
    seen: dict[str, Path] = {}
    for path in sorted(CASES.rglob("*.json")):
        doc = json.loads(path.read_text(encoding="utf-8"))
        for c in doc.get("cases", []):
            assert c["id"] not in seen, f"{c['id']} in {path} and {seen[c['id']]}"
            seen[c["id"]] = path


@pytest.mark.parametrize("name", CLIP_FILES)
def test_ids_prefixes_flags_notes(name):
    doc = load(name)
    prefix = PREFIX[doc["op"]]
    used = set()
    for c in doc["cases"]:
        assert c["id"].split("/")[0] == prefix, c["id"]
        assert c.get("flags"), f"{c['id']} has no flags"
        used |= set(c["flags"])
        assert set(c["flags"]) <= set(doc["notes"]), f"{c['id']}: flag without a note"
        if "acceptable" in c:
            assert "knife-edge" in c["flags"]
        if "knife-edge" in c["flags"]:
            assert "acceptable" in c
        if c["provenance"] == "oracle":
            assert c["oracle"] == oracle.ORACLE_NAME
            assert "random.Random(" in c["derivation"], f"{c['id']}: no seed in the derivation"
    assert used == set(doc["notes"]), "notes nobody uses"


@pytest.mark.parametrize("name", ["cohen_sutherland.json", "liang_barsky.json"])
def test_oracle_knife_edges_agree_with_exact_geometry(name):
    doc = load(name)
    n = 0
    for c in doc["cases"]:
        if c["provenance"] != "oracle" or "expect_error" in c:
            continue
        a = c["args"]
        check = oracle.check_segment(a["p0"], a["p1"], oracle.decode_window(a, "window"))
        pc = check.cs if doc["op"] == "clip.cohen_sutherland" else check.lb
        assert ("knife-edge" in c["flags"]) == pc.knife_edge
        if pc.knife_edge:
            n += 1
            assert c["acceptable"] == [pc.acceptable]
            assert c["expect"]["accepted"] != check.exact.accepted
        else:
            assert c["expect"]["accepted"] == check.exact.accepted
    assert n > 0
