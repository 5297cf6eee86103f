"""Hand-worked checks of cgref.render and cgref.ppm.encode_ppm (spec/render.md, spec/ppm.md#encode)."""

import pytest

from cgref import ppm, render
from cgref.errors import CgError
from cgref.texture import Image


def test_quantise_half_up():
    assert [render.quantise(c) for c in (0.3, 0.7, -0.0, -1.0, 2.0)] == [77, 179, 0, 0, 255]


def test_shade():
    up = (0.0, 0.0, 1.0)
    assert render.shade(up, up, (1.0, 0.5, 0.0), 0.2) == (255, 128, 0)
    assert render.shade(up, (0.0, 0.0, -1.0), (1.0, 1.0, 1.0), 0.2) == (51, 51, 51)
    with pytest.raises(CgError) as e:
        render.shade(up, (0.0, 0.0, 0.0), (1.0, 1.0, 1.0), 0.2)
    assert e.value.code == "degenerate"


def test_nearest_hit():
    red = render.SceneObject("plane", (1.0, 0.0, 0.0))
    blue = render.SceneObject("plane", (0.0, 0.0, 1.0), offset=(0.0, 0.0, 1.0))
    s = render.Scene(1, 1, render.Window(0.0, 0.0, 1.0, 1.0), (0.0, 0.0, 0.0), 0.2, (0.0, 0.0, 1.0), (red, blue))
    assert render.scene(s).pixels == (0, 0, 255)
    s = render.Scene(1, 1, s.view, s.background, 0.2, s.light, (red, render.SceneObject("plane", (0.0, 0.0, 1.0))))
    assert render.scene(s).pixels == (255, 0, 0)


def test_encode_plain_wraps_at_70():
    data = ppm.encode_ppm(Image(8, 1, 3, 255, (255,) * 24), "P3")
    lines = data.split(b"\n")
    assert lines[3] == b" ".join([b"255"] * 17) and len(lines[3]) == 67
    assert ppm.decode_ppm(data).pixels == (255,) * 24
