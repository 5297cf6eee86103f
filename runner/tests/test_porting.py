"""spec/porting.md names vectors; each exists and still shows what its note says."""

from __future__ import annotations

import base64
import binascii
import json
import re
from pathlib import Path

import pytest

from cgspec.cases import case_files, load_cases
from cgspec.catalogue import catalogue
from cgspec.compare import compare
from cgspec.paths import SPEC

TEXT = (SPEC / "porting.md").read_text(encoding="utf-8")
CASES = {c.id: c for c in load_cases(case_files())}
CITED = sorted({m for m in re.findall(r"`([a-z0-9-]+/[a-z0-9-]+)`", TEXT) if not m.startswith("encoding/")})


@pytest.mark.parametrize("cid", CITED)
def test_every_cited_vector_exists(cid):
    assert cid in CASES, f"spec/porting.md cites {cid}, which no vector file holds"


def _go_style(v):
    """What Go's encoding/json does to a result: -0.0 written `-0`, read back as the integer 0."""
    return json.loads(re.sub(r"-0\.0(?![0-9])", "-0", json.dumps(v)))


def test_minus_zero_written_as_minus_0_fails_the_cited_vectors():
    for cid in ("frame/sphere-centre", "lb-pq/vertical-negative-zero-p"):
        c = CASES[cid]
        node = catalogue().ops[c.op].result
        want = c.data["expect"]
        assert compare(want, want, node, "strict", args=c.args) == []
        assert compare(want, _go_style(want), node, "strict", args=c.args), cid


def test_minus_zero_count_is_what_the_note_says():
    def has(v):
        if isinstance(v, float):
            return v == 0 and str(v) == "-0.0"
        if isinstance(v, list):
            return any(has(x) for x in v)
        if isinstance(v, dict):
            return any(has(x) for x in v.values())
        return False
    n = sum(1 for c in CASES.values() if "expect" in c.data and has(c.data["expect"]))
    assert f"{n} vectors expect a −0.0" in TEXT, n


def test_line_breaks_in_base64_are_rejected_where_go_would_skip_them():
    for cid in ("ppm/base64-line-break", "ppm/base64-mutation-013"):
        c = CASES[cid]
        data = c.args["data"]
        assert "\n" in data
        assert c.data["expect_error"] == "invalid_argument"
        # a decoder that skips \r and \n (Go's) would decode it without complaint
        base64.b64decode(data.replace("\r", "").replace("\n", ""))
        with pytest.raises(binascii.Error):
            base64.b64decode(data, validate=True)


def test_the_spec_constant_k_is_what_exact_folding_gives_but_pi_over_3_is_not():
    import math
    import mpmath
    with mpmath.workprec(300):
        assert math.pi / 360.0 == float(mpmath.pi / 360)
        assert math.pi / 3.0 != float(mpmath.pi / 3)
    assert "0x3F81DF46A2529D39" in TEXT
    assert (0.008726646259971648).hex() == "0x1.1df46a2529d39p-7"
