"""cases/bump/*.json: hand cases agree with the oracle, they validate, and each op has
enough cases of each kind (that the files are what the generator writes:
test_vectors_regenerate.py)."""

from __future__ import annotations

import json
import re

import pytest
from jsonschema import Draft202012Validator

from cgspec.catalogue import catalogue
from cgspec.compare import compare
from cgspec.oracle import bump as O
from cgspec.paths import CASES, SPEC
from cgspec.validate import validate_files
from cgspec.vectors import bump as G
from cgspec.vectors import common
from cgspec.vectors import hand_bump as H

FILES = sorted(G.FILES)
PREFIX = {"blinn_normal": "blinn/", "exact_normal": "exact-normal/", "frame": "frame/",
          "pattern": "pattern/", "apply": "apply/", "image_gradient": "image-gradient/"}


def doc(name: str) -> dict:
    return json.loads((CASES / "bump" / f"{name}.json").read_text(encoding="utf-8"))


HAND = [(name, c) for name in FILES for c in G.FILES[name][2]]


@pytest.mark.parametrize("name,case", HAND, ids=[c["id"] for _, c in HAND])
def test_hand_case_agrees_with_oracle(name, case):
    op = G.FILES[name][0]
    args = common.enc(case["args"])
    if "expect_error" in case:
        with pytest.raises(O.SpecError) as e:
            O.call(op, args)
        assert e.value.code == case["expect_error"]
        return
    got = O.call(op, args)
    diffs = compare(case["expect"], got, catalogue().ops[op].result, "strict")
    assert not diffs, [(d.path, d.want, d.got, d.reason) for d in diffs]
    # hand values of libm fields are the correctly rounded ones: no slack used
    if op == "bump.frame":
        for k in ("uu", "vv"):
            if k in case["expect"]:
                assert case["expect"][k] == got[k]


@pytest.mark.parametrize("name", FILES)
def test_oracle_cases_are_the_oracles(name):
    op = G.FILES[name][0]
    for c in doc(name)["cases"]:
        if c["provenance"] != "oracle":
            continue
        assert c["oracle"] in (O.ORACLE_FRACTIONS, O.ORACLE_MPMATH)
        assert re.search(r"seed \d+|Fixed inputs", c["derivation"]), c["id"]
        try:
            got = O.call(op, c["args"])
        except O.SpecError as e:
            assert c.get("expect_error") == e.code, c["id"]
            continue
        assert c["expect"] == got, c["id"]


@pytest.mark.parametrize("name", FILES)
def test_schema_valid(name):
    schema = json.loads((SPEC / "schema" / "cases.schema.json").read_text(encoding="utf-8"))
    errors = list(Draft202012Validator(schema).iter_errors(doc(name)))
    assert not errors, [e.message for e in errors[:5]]


def test_catalogue_validation():
    problems, n = validate_files(sorted((CASES / "bump").glob("*.json")))
    assert not problems, [str(p) for p in problems[:10]]
    assert n >= 6 * 225


@pytest.mark.parametrize("name", FILES)
def test_counts_ids_and_flags(name):
    d = doc(name)
    assert d["op"] == G.FILES[name][0]
    cases = d["cases"]
    hand = [c for c in cases if c["provenance"] == "hand"]
    oracle = [c for c in cases if c["provenance"] == "oracle"]
    assert len(hand) >= 25, len(hand)
    assert len(oracle) >= 200, len(oracle)
    assert sum(1 for c in hand if "expect_error" in c) >= 3
    for c in cases:
        assert c["id"].startswith(PREFIX[name]), c["id"]
        assert c.get("flags"), c["id"]
        for f in c["flags"]:
            assert f in d["notes"], (c["id"], f)
    for c in hand:
        assert c.get("derivation") or len(c["description"]) > 20, c["id"]


def test_hand_module_is_literal_data():
    """hand_bump.py assembles dicts; it imports nothing that computes (common.hand only builds
    the case dict)."""
    src = (G.__file__.replace("bump.py", "hand_bump.py"))
    text = open(src, encoding="utf-8").read()
    imports = [ln for ln in text.splitlines() if ln.startswith(("import ", "from "))]
    assert imports == ["from __future__ import annotations", "from typing import Any",
                       "from .common import hand"], imports
    assert H.BLINN and H.EXACT and H.FRAME and H.PATTERN and H.APPLY and H.IMAGE
