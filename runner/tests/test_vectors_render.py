"""Checks of cases/render/*.json that need no implementation.

(a) every hand case's expectation (image, triple or error code) agrees with the independent
    oracle (cgspec.oracle.render);
(b) the oracle's libm perturbation really changes libm results (so the robustness check can
    fail) and a knife-edge sphere scene is caught by it;
(c) the image comparator: exact at image:0:0, a per-channel bound and a pixel fraction at
    image:C:F, the worst pixel located.
"""

from __future__ import annotations

import json
from typing import Any

import pytest

from cgspec.compare import compare, image_difference
from cgspec.catalogue import catalogue
from cgspec.oracle import bump as ob
from cgspec.oracle import render as oracle
from cgspec.paths import CASES
from cgspec.vectors import hand_render


def hand_cases() -> list[dict[str, Any]]:
    return [(c, "render.shade") for c in hand_render.SHADE] + [(c, "render.scene") for c in hand_render.SCENE]


@pytest.mark.parametrize("case,op", hand_cases(), ids=lambda c: c["id"] if isinstance(c, dict) else c)
def test_hand_case_agrees_with_oracle(case, op):
    kind, value = oracle.spec_call(op, case["args"])
    if "expect_error" in case:
        assert (kind, value) == ("error", case["expect_error"])
    else:
        assert (kind, value) == ("result", case["expect"])


def test_committed_files_hold_the_hand_cases():
    for name, cases in (("shade", hand_render.SHADE), ("scene", hand_render.SCENE)):
        doc = json.loads((CASES / "render" / f"{name}.json").read_text(encoding="utf-8"))
        ids = [c["id"] for c in doc["cases"]]
        assert ids[:len(cases)] == [c["id"] for c in cases]
        assert len(ids) > len(cases)          # and oracle cases after them


def test_libm_offset_moves_results_and_restores():
    base = ob.acos_rn(0.3)
    with oracle.libm_offset(8, 0):
        assert ob.acos_rn(0.3) != base
    assert ob.acos_rn(0.3) == base


def test_robustness_check_rejects_a_knife_edge():
    # A sphere texture two rows high sampled on the equator y = 0: phi = acos(0) and
    # vr = (phi * 2) / PI = 1 exactly, so one ulp of acos picks the other row.
    img = {"width": 1, "height": 2, "channels": 3, "maxval": 255, "pixels": [255, 0, 0, 0, 0, 255]}
    s = {"width": 1, "height": 1, "view": {"xmin": 10.0, "ymin": 0.0, "xmax": 11.0, "ymax": 1.0},
         "background": [0, 0, 0], "ambient": 1.0, "light": [0, 0, 1],
         "objects": [{"surface": "sphere", "color": [1, 1, 1],
                      "texture": {"kind": "sphere", "variant": "atan2", "image": img}}]}
    assert not oracle.libm_robust(s, oracle.render(s))


def image(px):
    return {"width": 2, "height": 2, "channels": 3, "maxval": 255, "pixels": px}


def test_image_comparator_levels():
    node = catalogue().ops["render.scene"].result
    want = image([10] * 12)
    one_off = image([11] + [10] * 11)
    far = image([10] * 9 + [10, 90, 10])
    assert compare(want, want, node, "strict") == []
    assert len(compare(want, one_off, node, "strict")) == 1          # one diff for the image, not per sample
    assert compare(want, one_off, node, "tolerant") == []             # within C = 1
    diffs = compare(want, far, node, "tolerant")                      # 1 of 4 pixels beyond, F = 1 %
    assert len(diffs) == 1 and "column 1, row 1" in diffs[0].reason
    assert compare(want, dict(want, width=4, height=1), node, "tolerant")   # shapes differ


def test_image_difference_counts_and_worst():
    d = image_difference(image([0] * 12), image([0, 0, 1] + [0] * 6 + [0, 200, 0]), bound=1)
    assert (d.differing, d.beyond, d.worst_delta) == (2, 1, 200)
    assert d.worst == (1, 1, [0, 0, 0], [0, 200, 0])
