"""Checks of cases/ppm/encode.json that need no implementation: every hand case's typed-in
file is read back to its image by netpbm (pamfile, ppmtoppm), Pillow (maxval 255) and the
independent decoder; the generator's writer agrees with the hand files; the committed
file holds the hand cases first."""

from __future__ import annotations

import base64
import json

import pytest

from cgspec.paths import CASES
from cgspec.vectors import hand_ppm_encode, ppm_encode

SUCCESS = [c for c in hand_ppm_encode.ALL if "expect" in c]


@pytest.mark.parametrize("case", SUCCESS, ids=lambda c: c["id"])
def test_hand_file_reads_back(case):
    data = base64.b64decode(case["expect"])
    ppm_encode.check_readers(case["args"]["image"], data)
    assert ppm_encode.write(case["args"]["image"], case["args"]["format"]) == data
    assert max(len(line) for line in data.split(b"\n")) <= 70


def test_readers_reject_a_wrong_file():
    case = SUCCESS[0]
    bad = base64.b64decode(case["expect"])[:-1] + b"\x01"
    with pytest.raises(AssertionError):
        ppm_encode.check_readers(case["args"]["image"], bad)


def test_committed_file_starts_with_the_hand_cases():
    doc = json.loads((CASES / "ppm" / "encode.json").read_text(encoding="utf-8"))
    ids = [c["id"] for c in doc["cases"]]
    assert ids[:len(hand_ppm_encode.ALL)] == [c["id"] for c in hand_ppm_encode.ALL]
