"""The pictures of failing cases in `cgspec report` (runner/cgspec/grade/html.py): a clip
drawing (window, input, expected, got) and colour swatches, present for a failing case and
absent for a passing one."""

from __future__ import annotations

import re

from cgspec.grade.html import case_html, picture_html

WINDOW = {"xmin": 0.0, "ymin": 0.0, "xmax": 1.0, "ymax": 1.0}


def lb(outcome: str, got):
    return {"id": "lb/x", "impl": "student", "outcome": outcome, "op": "clip.liang_barsky",
            "args": {"p0": [-1.0, 0.5], "p1": [2.0, 0.5], "window": WINDOW},
            "expect": {"accepted": True, "p0": [0.0, 0.5], "p1": [1.0, 0.5]}, "got": got}


def test_failing_clip_case_is_drawn_with_its_answer():
    h = case_html(lb("fail", {"accepted": True, "p0": [0.0, 0.5], "p1": [1.5, 0.5]}))
    svg = re.search(r"<svg class=\"clip-drawing\".*?</svg>", h).group(0)
    assert svg.count('class="window"') == 1 and svg.count('<line class="input"') == 1
    exp = re.search(r'<line class="expected" x1="([\d.]+)" y1="[\d.]+" x2="([\d.]+)"', svg)
    got = re.search(r'<line class="got" x1="([\d.]+)" y1="[\d.]+" x2="([\d.]+)"', svg)
    assert exp.group(1) == got.group(1)                      # both start on the left edge
    assert float(got.group(2)) > float(exp.group(2))         # the answer runs past the right edge


def test_dropped_touch_is_said():
    h = picture_html(lb("fail", {"accepted": False, "p0": None, "p1": None}))
    assert '<line class="expected"' in h and '<line class="got"' not in h and "accepted nothing" in h


def test_passing_case_has_no_drawing():
    assert picture_html(lb("pass", {"accepted": True, "p0": [0.0, 0.5], "p1": [1.0, 0.5]})) == ""
    assert "clip-drawing" not in case_html(lb("pass", {"accepted": True, "p0": [0.0, 0.5], "p1": [1.0, 0.5]}))


def test_non_finite_window_is_not_drawn():
    r = lb("fail", None)
    r["args"]["window"] = dict(WINDOW, xmax="Infinity")
    assert picture_html(r) == ""


def test_colour_swatches():
    r = {"id": "s", "impl": "x", "outcome": "fail", "op": "render.shade", "args": {}, "expect": [255, 128, 0],
         "got": [0, 0, 255]}
    h = picture_html(r)
    assert "background:#ff8000" in h and "background:#0000ff" in h
    r = dict(r, op="texture.stripes", expect="red", got="blue")
    assert "background:#ff0000" in picture_html(r)
    assert picture_html(dict(r, op="bump.frame")) == ""
