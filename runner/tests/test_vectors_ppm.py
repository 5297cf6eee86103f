"""Checks of cases/ppm/decode.json that need no implementation.

(a) every hand case's literal expectation (image, or error code and detail) agrees with
    the independent oracle (cgspec.oracle.ppm);
(b) the generator rewrites the committed file byte for byte (test_vectors_regenerate.py);
(c) the file validates against spec/schema/cases.schema.json, success args are base64
    and every expected image matches the image type;
(d) counts: >= 25 hand cases covering every malformed detail and every choice of
    spec/ppm.md#choices, >= 200 oracle cases including each real-encoder family;
(e) ids carry the ppm/ prefix and are unique, every flag has a note, every malformed
    case names its detail.
"""

from __future__ import annotations

import base64
import json
from typing import Any

import pytest
from jsonschema import Draft202012Validator

from cgspec.oracle import ppm as oracle
from cgspec.paths import CASES, SPEC
from cgspec.validate import schema, schema_registry, type_validator
from cgspec.vectors import hand_ppm

DETAILS = ("bad_magic", "bad_header", "maxval_out_of_range", "sample_exceeds_maxval", "truncated", "too_large")
CHOICE_FLAGS = ("vt-ff", "comment-after-maxval", "comment-in-token", "comment-after-magic", "comment-in-raster",
                "comment-after-delimiter", "sign", "leading-zeros", "junk-terminator", "no-final-newline",
                "trailing-data", "sample-exceeds", "huge-number", "zero-size", "crlf", "other-magic",
                "sixteen-bit")


def load() -> dict[str, Any]:
    return json.loads((CASES / "ppm" / "decode.json").read_text(encoding="utf-8"))


def expected(case: dict[str, Any]) -> tuple:
    if "expect" in case:
        return ("result", case["expect"])
    return ("error", case["expect_error"], case.get("expect_detail"))


# (a) ---------------------------------------------------------------------------------

@pytest.mark.parametrize("case", hand_ppm.ALL, ids=[c["id"] for c in hand_ppm.ALL])
def test_hand_case_agrees_with_oracle(case):
    args = json.loads(json.dumps(case["args"]))
    assert oracle.spec_answer("ppm.decode", args) == expected(case)
    kind, value = oracle.spec_call("ppm.decode", args)
    assert kind == expected(case)[0] and value == expected(case)[1]


def test_hand_cases_are_marked_hand():
    for c in hand_ppm.ALL:
        assert c["provenance"] == "hand" and c["description"] and c["id"].startswith("ppm/")


def test_committed_hand_cases_are_the_literal_ones():
    committed = {c["id"]: c for c in load()["cases"]}
    for c in hand_ppm.ALL:
        assert committed[c["id"]] == json.loads(json.dumps(c))


# (c) ---------------------------------------------------------------------------------

CASES_SCHEMA = schema("cases.schema.json")
TYPES_SCHEMA = schema("types.schema.json")
REGISTRY = schema_registry()
CATALOGUE = json.loads((SPEC / "ops" / "ppm.json").read_text(encoding="utf-8"))["ops"]
_type_validator = type_validator


def test_file_validates_against_schema():
    doc = load()
    errors = list(Draft202012Validator(CASES_SCHEMA, registry=REGISTRY).iter_errors(doc))
    assert not errors, errors[0].message
    assert doc["op"] == "ppm.decode" and doc["spec"] == CATALOGUE["ppm.decode"]["spec"]


def test_catalogue_entry():
    op = CATALOGUE["ppm.decode"]
    assert op["args"] == {"data": {"type": "base64"}}
    assert op["result"] == {"type": "image"}
    assert op["errors"] == ["invalid_argument", "malformed"]
    assert tuple(op["malformed_details"]) == DETAILS


def test_success_args_are_base64_and_results_images():
    b64v, imgv = _type_validator("base64"), _type_validator("image")
    for c in load()["cases"]:
        if "expect" not in c:
            continue
        assert not list(b64v.iter_errors(c["args"]["data"])), c["id"]
        e = c["expect"]
        assert not list(imgv.iter_errors(e)), c["id"]
        assert set(e) == {"width", "height", "channels", "maxval", "pixels"}, c["id"]
        assert len(e["pixels"]) == e["width"] * e["height"] * e["channels"], c["id"]
        assert all(0 <= s <= e["maxval"] for s in e["pixels"]), c["id"]
        base64.b64decode(c["args"]["data"], validate=True)


# (d) ---------------------------------------------------------------------------------

def test_counts():
    cases = load()["cases"]
    hand = [c for c in cases if c["provenance"] == "hand"]
    orc = [c for c in cases if c["provenance"] == "oracle"]
    assert len(hand) >= 25 and len(orc) >= 200
    assert len(hand) == len(hand_ppm.ALL)
    for d in DETAILS:
        assert sum(c.get("expect_detail") == d for c in hand) >= 3, d
        assert any(c.get("expect_detail") == d for c in orc), d
    assert sum(c.get("expect_error") == "invalid_argument" for c in hand) >= 5
    for flag in CHOICE_FLAGS:
        assert any(flag in c["flags"] for c in hand), flag
    ids = {c["id"] for c in orc}
    for prefix, least in (("ppm/pillow-p6-", 20), ("ppm/pillow-p5-16bit-", 10), ("ppm/pillow-p5-0", 10),
                          ("ppm/netpbm-p3-", 20), ("ppm/netpbm-p6-16bit-", 20), ("ppm/netpbm-p2-", 5),
                          ("ppm/netpbm-p5-", 5), ("ppm/layout-", 50), ("ppm/cut-", 50),
                          ("ppm/mutation-", 100), ("ppm/bad-values-", 20), ("ppm/base64-mutation-", 10)):
        assert sum(i.startswith(prefix) for i in ids) >= least, prefix
    assert sum("expect" in c for c in orc) >= 150


def test_encoder_files_are_what_they_say():
    by_id = {c["id"]: c for c in load()["cases"]}
    for cid, c in by_id.items():
        if not cid.startswith(("ppm/pillow-", "ppm/netpbm-")):
            continue
        data = base64.b64decode(c["args"]["data"])
        magic = data[:2]
        assert "expect" in c, cid
        if cid.startswith("ppm/pillow-p6"):
            assert magic == b"P6" and c["expect"]["maxval"] == 255
        if cid.startswith("ppm/pillow-p5-16bit"):
            assert magic == b"P5" and c["expect"]["maxval"] == 65535
        if cid.startswith("ppm/netpbm-p3"):
            assert magic == b"P3"
        if cid.startswith("ppm/netpbm-p6-16bit"):
            assert magic == b"P6" and c["expect"]["maxval"] > 255


# (e) ---------------------------------------------------------------------------------

def test_ids_flags_details():
    doc = load()
    ids = [c["id"] for c in doc["cases"]]
    assert len(ids) == len(set(ids))
    for c in doc["cases"]:
        assert c["id"].startswith("ppm/")
        for f in c.get("flags", []):
            assert f in doc["notes"], (c["id"], f)
        if c.get("expect_error") == "malformed":
            assert c.get("expect_detail") in DETAILS, c["id"]
        if c["provenance"] == "oracle":
            assert c["oracle"] == oracle.ORACLE_NAME


def test_oracle_cases_agree_with_oracle():
    for c in load()["cases"]:
        if c["provenance"] == "oracle":
            assert oracle.spec_answer("ppm.decode", c["args"]) == expected(c), c["id"]
