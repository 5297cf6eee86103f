"""Hand-worked vectors for spec/render.md: `render.shade` and tiny `render.scene` images.

Every expected value below was worked out from the pseudo-code of spec/render.md (the
working is in each description); runner/tests/test_vectors_render.py checks each one
against the independent oracle (cgspec.oracle.render) as well.
"""

from __future__ import annotations

from typing import Any

from . import common

WHITE = [1.0, 1.0, 1.0]
ORANGE = [1.0, 0.5, 0.0]


def shade(name: str, description: str, flags: list[str], n, light, color, ambient, *,
          expect: list[int] | None = None, error: str | None = None) -> dict[str, Any]:
    args = {"n": n, "light": light, "color": color, "ambient": ambient}
    return common.hand(f"shade/{name}", description, flags, args, expect=expect, error=error)


SHADE = [
    shade("facing-light", "n = light = +z: c = 1, k = 0.2 + (1 - 0.2) * 1 = 0.2 + 0.8 = 1.0 exactly; "
          "quantise(1) = floor(255 + 0.5) = 255, quantise(0.5) = floor(127.5 + 0.5) = 128, quantise(0) = 0.",
          [], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], ORANGE, 0.2, expect=[255, 128, 0]),
    shade("half-up", "ambient 1: k = 1 + 0 * c = 1 whatever the light. 0.3 * 255 = 76.5 and 0.7 * 255 = 178.5 "
          "(both exact after rounding), + 0.5 gives 77.0 and 179.0: round half up. A round-half-to-even "
          "(Python's round) gives 76 and 178; C's round gives the same as the spec here.",
          ["rounding"], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.3, 0.7, 0.5], 1.0, expect=[77, 179, 128]),
    shade("facing-away", "light = -z behind the surface: c = -1 is not > 0, so c = 0 and k = ambient = 0.2; "
          "0.2 * 255 = 51.0, + 0.5 = 51.5, floor 51.",
          ["back-facing"], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0], WHITE, 0.2, expect=[51, 51, 51]),
    shade("grazing", "n = +x, light = +z: c = 0 (not > 0), k = 0.25; 0.25 * 255 = 63.75, + 0.5 = 64.25, floor 64.",
          ["back-facing"], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], WHITE, 0.25, expect=[64, 64, 64]),
    shade("unnormalised", "n = (0, 0, 5) and light = (0, 0, 2) are normalised first: the result of facing-light.",
          ["normalise"], [0.0, 0.0, 5.0], [0.0, 0.0, 2.0], ORANGE, 0.2, expect=[255, 128, 0]),
    shade("45-degrees", "light (1, 0, 1): |l| = sqrt(2) = 1.4142135623730951, l.z = 1 / that = 0.7071067811865475; "
          "c = (0 * l.x + 0 * 0) + 1 * l.z = 0.7071067811865475; ambient 0: k = 0 + 1 * c = c; "
          "255 c = 180.31..., + 0.5 = 180.81..., floor 180.",
          [], [0.0, 0.0, 1.0], [1.0, 0.0, 1.0], WHITE, 0.0, expect=[180, 180, 180]),
    shade("clamp", "ambient 1, k = 1: channel 2 * 1 = 2 clamps to 1 (255), -1 clamps to 0 (0), 0.5 gives 128.",
          ["clamp"], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [2.0, -1.0, 0.5], 1.0, expect=[255, 0, 128]),
    shade("ambient-above-one", "ambient must be in [0, 1].", ["errors"],
          [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], WHITE, 1.5, error="invalid_argument"),
    shade("ambient-negative", "ambient must be in [0, 1].", ["errors"],
          [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], WHITE, -0.5, error="invalid_argument"),
    shade("ambient-nan", "a non-finite ambient is invalid.", ["errors"],
          [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], WHITE, "NaN", error="invalid_argument"),
    shade("zero-normal", "unit(0) is degenerate.", ["errors"],
          [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], WHITE, 0.2, error="degenerate"),
    shade("zero-light", "a zero light has no direction: degenerate.", ["errors"],
          [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], WHITE, 0.2, error="degenerate"),
    shade("light-square-overflows", "|light|^2 = 1e400 overflows: out_of_range (spec/bump.md#vectors).", ["errors"],
          [0.0, 0.0, 1.0], [1e200, 0.0, 0.0], WHITE, 0.2, error="out_of_range"),
    shade("nan-normal", "a NaN component is invalid.", ["errors"],
          ["NaN", 0.0, 1.0], [0.0, 0.0, 1.0], WHITE, 0.2, error="invalid_argument"),
    shade("infinite-colour", "a colour component must be finite.", ["errors"],
          [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [1.0, "Infinity", 0.0], 0.2, error="invalid_argument"),
    shade("invalid-before-degenerate", "a zero normal and a bad ambient: every invalid_argument check comes first.",
          ["errors"], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], WHITE, 2.0, error="invalid_argument"),
]


def view(xmin: float, ymin: float, xmax: float, ymax: float) -> dict[str, float]:
    return common.window(xmin, ymin, xmax, ymax)


def scene_doc(width: int, height: int, v: dict, objects: list[dict], *, background=None,
              ambient: float = 0.2, light=None) -> dict[str, Any]:
    return {"width": width, "height": height, "view": v,
            "background": background or [0.0, 0.0, 0.0], "ambient": ambient,
            "light": light or [0.0, 0.0, 1.0], "objects": objects}


def image(width: int, height: int, pixels: list[int]) -> dict[str, Any]:
    return {"width": width, "height": height, "channels": 3, "maxval": 255, "pixels": pixels}


def scene(name: str, description: str, flags: list[str], s: Any, *, expect=None, error=None) -> dict[str, Any]:
    return common.hand(f"scene/{name}", description, flags, {"scene": s}, expect=expect, error=error)


PLANE_WHITE = {"surface": "plane", "color": WHITE}
TEX2 = {"width": 1, "height": 1, "channels": 3, "maxval": 255, "pixels": [10, 20, 30]}
TEX21 = {"width": 2, "height": 1, "channels": 3, "maxval": 255, "pixels": [10, 20, 30, 40, 50, 60]}

SCENE = [
    scene("background-only", "No objects: every pixel is quantise(background): 0.1 * 255 = 25.5, + 0.5 = 26.0 "
          "-> 26; 0.5 -> 128; 1.0 -> 255.", ["background"],
          scene_doc(2, 1, view(0, 0, 2, 1), [], background=[0.1, 0.5, 1.0]),
          expect=image(2, 1, [26, 128, 255, 26, 128, 255])),
    scene("flat-plane", "One pixel on a plane without bump: n = +z = light, k = 1: the colour (1, 0.5, 0) "
          "quantised, (255, 128, 0).", [],
          scene_doc(1, 1, view(0, 0, 1, 1), [{"surface": "plane", "color": ORANGE}]),
          expect=image(1, 1, [255, 128, 0])),
    scene("extent", "view [0, 2) x [0, 1), 2 x 1: sx = 1, pixel 0 at x = 0, pixel 1 at x = 1. The plane's extent "
          "x <= 0.5 covers pixel 0 only (white, k = 1); pixel 1 is the black background.", ["extent"],
          scene_doc(2, 1, view(0, 0, 2, 1), [dict(PLANE_WHITE, extent=view(0, 0, 0.5, 1))]),
          expect=image(2, 1, [255, 255, 255, 0, 0, 0])),
    scene("rows-top-down", "1 x 2, view [0, 1) x [0, 2): row 0 has v = 1, y = 1 (the top), row 1 has y = 0. "
          "The plane exists for y >= 0.5 only: row 0 white, row 1 background.", ["camera"],
          scene_doc(1, 2, view(0, 0, 1, 2), [dict(PLANE_WHITE, extent=view(0, 0.5, 1, 2))]),
          expect=image(1, 2, [255, 255, 255, 0, 0, 0])),
    scene("tie-first-wins", "Two planes at the same z = 0: the tie goes to the object listed first (red).",
          ["nearest"],
          scene_doc(1, 1, view(0, 0, 1, 1), [{"surface": "plane", "color": [1.0, 0.0, 0.0]},
                                            {"surface": "plane", "color": [0.0, 0.0, 1.0]}]),
          expect=image(1, 1, [255, 0, 0])),
    scene("nearest-largest-z", "The second plane is offset to z = 1, nearer the viewer on +z: it wins (blue).",
          ["nearest"],
          scene_doc(1, 1, view(0, 0, 1, 1), [{"surface": "plane", "color": [1.0, 0.0, 0.0]},
                                            {"surface": "plane", "color": [0.0, 0.0, 1.0], "offset": [0.0, 0.0, 1.0]}]),
          expect=image(1, 1, [0, 0, 255])),
    scene("stripes", "view [0, 50) x [0, 1), 2 x 1: sx = 25, x = 0 and x = 25: periodic stripes red then blue.",
          ["texture"],
          scene_doc(2, 1, view(0, 0, 50, 1), [dict(PLANE_WHITE, texture={"kind": "stripes", "mode": "periodic"})]),
          expect=image(2, 1, [255, 0, 0, 0, 0, 255])),
    scene("tile-one-texel", "A 1 x 1 texture tiled: every point gets texel (0, 0) = (10, 20, 30) / 255; k = 1, "
          "so quantise(s / 255) = floor(s + 0.5) = s (s / 255 * 255 is s again for these s).", ["texture"],
          scene_doc(1, 1, view(0, 0, 1, 1), [dict(PLANE_WHITE, texture={"kind": "tile", "mode": "periodic", "image": TEX2})]),
          expect=image(1, 1, [10, 20, 30])),
    scene("width-zero", "width must be in [1, 4096].", ["errors"],
          scene_doc(0, 1, view(0, 0, 1, 1), []), error="invalid_argument"),
    scene("width-too-large", "width must be in [1, 4096].", ["errors"],
          scene_doc(4097, 1, view(0, 0, 1, 1), []), error="invalid_argument"),
    scene("view-empty", "view needs xmin < xmax.", ["errors"],
          scene_doc(1, 1, view(1, 0, 1, 1), []), error="invalid_argument"),
    scene("zero-light", "unit(light) of a zero light: degenerate, checked before any pixel.", ["errors"],
          scene_doc(1, 1, view(0, 0, 1, 1), [], light=[0.0, 0.0, 0.0]), error="degenerate"),
    scene("unknown-pattern", "bump.pattern must be one of the ten names.", ["errors"],
          scene_doc(1, 1, view(0, 0, 1, 1), [dict(PLANE_WHITE, bump={"pattern": "bricks"})]), error="invalid_argument"),
    scene("sphere-mapping-on-plane", "kind sphere needs the sphere surface.", ["errors"],
          scene_doc(1, 1, view(0, 0, 1, 1), [dict(PLANE_WHITE, texture={"kind": "sphere", "variant": "atan2", "image": TEX2})]),
          error="invalid_argument"),
    scene("radius-out-of-range", "a sphere radius of 0 is outside [2^-60, 2^60]: out_of_range (spec/bump.md#frame-params), "
          "after every invalid_argument check.", ["errors"],
          scene_doc(1, 1, view(0, 0, 1, 1), [{"surface": "sphere", "params": {"radius": 0.0}, "color": WHITE}]),
          error="out_of_range"),
    scene("lecture-tile-negative", "lecture-mode tiling of a 2 x 1 image at x = -11: texture.tile gives C's "
          "index -11 % 2 = -1 and texture.sample rejects it: the rendering fails with out_of_range where the C "
          "code would read outside its array.", ["errors", "texture"],
          scene_doc(1, 1, view(-11, 0, -10, 1), [dict(PLANE_WHITE, texture={"kind": "tile", "mode": "lecture", "image": TEX21})]),
          error="out_of_range"),
    scene("degenerate-triangle", "a triangle with collinear corners: uv.triangle is degenerate at the first pixel.",
          ["errors", "texture"],
          scene_doc(1, 1, view(0, 0, 1, 1), [dict(PLANE_WHITE, texture={
              "kind": "triangle", "image": TEX2, "a": [0.0, 0.0, 0.0], "b": [1.0, 1.0, 0.0], "c": [2.0, 2.0, 0.0],
              "ta": [0.0, 0.0], "tb": [1.0, 0.0], "tc": [0.0, 1.0]})]),
          error="degenerate"),
    scene("empty-image", "a texture image must not be empty.", ["errors"],
          scene_doc(1, 1, view(0, 0, 1, 1), [dict(PLANE_WHITE, texture={
              "kind": "tile", "mode": "periodic", "image": {"width": 0, "height": 0, "channels": 3, "maxval": 255, "pixels": []}})]),
          error="invalid_argument"),
    scene("bump-image-empty", "an image used as a height map must not be empty.", ["errors"],
          scene_doc(1, 1, view(0, 0, 1, 1), [dict(PLANE_WHITE, bump={
              "image": {"width": 0, "height": 0, "channels": 1, "maxval": 255, "pixels": []}, "scale": 1.0, "edge": "wrap"})]),
          error="invalid_argument"),
    scene("bump-image-bad-edge", "the height map's edge rule must be clamp or wrap.", ["errors"],
          scene_doc(1, 1, view(0, 0, 1, 1), [dict(PLANE_WHITE, bump={"image": TEX2, "scale": 1.0, "edge": "mirror"})]),
          error="invalid_argument"),
    scene("bump-image-flat", "A 1 x 1 height map: every central difference is g - g = 0, so bu = bv = 0 "
          "(times the scale) and the normal stays +z: the colour (1, 0.5, 0) quantised, (255, 128, 0).", ["texture"],
          scene_doc(1, 1, view(0, 0, 1, 1), [{"surface": "plane", "color": ORANGE,
                                             "bump": {"image": TEX2, "scale": 5.0, "edge": "clamp"}}]),
          expect=image(1, 1, [255, 128, 0])),
    scene("not-an-object", "scene must be an object.", ["errors"], [1, 2, 3], error="invalid_argument"),
]
