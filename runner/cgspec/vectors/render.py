"""The render area's vector files, cases/render/shade.json and scene.json (`python -m cgspec.vectors render`).

Hand cases (hand_render.py) first, then oracle cases whose expected values come from
cgspec.oracle.render (exact rationals composed from the bump and texture oracles, never
an implementation). Scenes are small (8 x 8 to 12 x 12) so that `make vectors-check`
stays quick; every scene with a sphere is kept only if it is libm-robust
(spec/render.md#exactness): the same image with every libm result moved -8, -1, +1, +8 ulps.
"""

from __future__ import annotations

import random
from typing import Any

from ..oracle import render as oracle
from . import hand_render
from .common import CaseFile, window

NOTES_SHADE = {
    "rounding": "quantise is floor(q * 255 + 0.5): a sample at an exact half rounds up, unlike round-half-even.",
    "back-facing": "c <= 0 (the surface faces away from the light, or grazes it): ambient only.",
    "normalise": "n and light are normalised first: any positive multiple gives the same colour.",
    "clamp": "A channel below 0 or above 1 after the light is clamped before quantisation.",
    "errors": "A bad argument and its error code, in the spec's order of checks.",
    "random": "Oracle case: a random normal, light, colour and ambient (fixed seed).",
}

NOTES_SCENE = {
    "background": "No object covers the pixel: the background colour, quantised, without shading.",
    "camera": "The pixel grid: row 0 is the top (largest y), the ray through the lower-left corner of the pixel.",
    "extent": "An object bounded by its extent window (closed), so that planes can share a picture.",
    "nearest": "Several objects on one ray: the largest z wins, a tie goes to the object listed first.",
    "texture": "A texture instead of the object's colour (stripes, checks, tile, stretch, sphere, triangle).",
    "errors": "A bad scene and its error code, in the spec's order of checks.",
    "pattern": "Oracle case: a gallery pattern on a surface, bump.pattern and bump.apply at every pixel.",
    "light-direction": "The same scene under another light: the bump map is sensitive to the light's direction.",
    "libm": "The big sphere's frame (atan, acos) or the sphere mapping: the image is libm-robust (spec/render.md#exactness).",
    "sphere-on-plane": "A big sphere in front of a plane: the nearest hit wins, the rim goes to the sphere.",
    "image-bump": "A gray image as a height map instead of a pattern (bump.image_gradient at floor(uu), floor(vv)).",
}

SEED = 1212
LIGHT = [-1.0, 1.0, 1.0]
LIGHT_LOWER_RIGHT = [1.0, -1.0, 1.0]
GREY = [0.9, 0.9, 0.9]
BACKGROUND = [0.1, 0.1, 0.3]
CURVED_VIEW = window(-300.0, -300.0, 300.0, 300.0)
SHIFTED_VIEW = window(-297.0, -303.0, 303.0, 297.0)


def card(w: int, h: int) -> dict[str, Any]:
    """A small test picture: red grows to the right, green downward, blue on a checker."""
    px: list[int] = []
    for j in range(h):
        for i in range(w):
            px += [(i * 255) // (w - 1), (j * 255) // (h - 1), 200 if (i + j) % 2 else 40]
    return {"width": w, "height": h, "channels": 3, "maxval": 255, "pixels": px}


def scene_doc(size: int, view: dict, objects: list[dict], light=None) -> dict[str, Any]:
    return {"width": size, "height": size, "view": view, "background": BACKGROUND, "ambient": 0.2,
            "light": light or LIGHT, "objects": objects}


def obj(surface: str, pattern: str | None = None, **kw: Any) -> dict[str, Any]:
    o: dict[str, Any] = {"surface": surface, "color": GREY}
    if pattern:
        o["bump"] = {"pattern": pattern}
    o.update(kw)
    return o


def oracle_case(cid: str, description: str, flags: list[str], args: dict[str, Any], op: str) -> dict[str, Any]:
    kind, value = oracle.spec_call(op, args)
    c: dict[str, Any] = {"id": cid, "description": description, "flags": flags, "provenance": "oracle",
                         "oracle": oracle.ORACLE, "args": args}
    if kind == "result":
        c["expect"] = value
    else:
        c["expect_error"] = value
    return c


def shade_cases() -> list[dict[str, Any]]:
    r = random.Random(SEED)
    out = []
    for k in range(24):
        n = [r.uniform(-1, 1) for _ in range(3)]
        light = [r.uniform(-1, 1) for _ in range(3)]
        color = [r.choice([0.0, 1.0, r.random()]) for _ in range(3)]
        ambient = r.choice([0.0, 0.2, 1.0, r.random()])
        out.append(oracle_case(f"shade/random-{k:02d}", "A random normal, light, colour and ambient.", ["random"],
                               {"n": n, "light": light, "color": color, "ambient": ambient}, "render.shade"))
    return out


def scene_specs() -> list[tuple[str, str, list[str], dict[str, Any]]]:
    plane_view = window(3.0, 5.0, 67.0, 69.0)     # off the cells' symmetry points
    specs = []
    for p in ("spheres", "horizontal_wave", "vertical_wave", "ripple", "ripples", "mesh", "waffle",
              "squares", "dots_and_dimples"):
        specs.append((f"plane-{p}", f"The plane with {p}, view [3, 67) x [5, 69) at 8 x 8 (sx = 8).", ["pattern"],
                      scene_doc(8, plane_view, [obj("plane", p)])))
    specs.append(("plane-dimples", "The lecture's dimples (period 30) on the plane, view [0, 60)^2 at 12 x 12 (sx = 5).",
                  ["pattern"], scene_doc(12, window(0.0, 0.0, 60.0, 60.0), [obj("plane", "dimples")])))
    specs.append(("plane-spheres-lower-right", "plane-spheres lit from (1, -1, 1): the domes' lit and shaded sides swap.",
                  ["pattern", "light-direction"], scene_doc(8, plane_view, [obj("plane", "spheres")], LIGHT_LOWER_RIGHT)))
    specs.append(("big-sphere-dimples", "The lecture's big sphere (radius 280) with dimples, view [-300, 300)^2 at 8 x 8.",
                  ["pattern", "libm"], scene_doc(8, CURVED_VIEW, [obj("sphere", "dimples")])))
    specs.append(("sphere-on-plane-squares", "The big sphere before a plane, both with squares; the corners are plane.",
                  ["pattern", "libm", "sphere-on-plane", "nearest"],
                  scene_doc(8, CURVED_VIEW, [obj("sphere", "squares"), obj("plane", "squares")])))
    specs.append(("parabola-spheres", "The parabola (radius 280, height 140) with spheres, on the background.",
                  ["pattern"], scene_doc(8, CURVED_VIEW, [obj("parabola", "spheres")])))
    specs.append(("cone-ripple", "The cone (radius 280, height 280) with ripple.", ["pattern"],
                  scene_doc(8, CURVED_VIEW, [obj("cone", "ripple")])))
    specs.append(("wave-spheres", "The wave surface (amplitude 20, wavelength 128) with spheres.", ["pattern"],
                  scene_doc(8, CURVED_VIEW, [obj("wave", "spheres")])))
    img = card(6, 4)
    specs.append(("stripes-checks-image", "Three planes side by side (extents): stripes, checks, a tiled image; "
                  "view [0, 150) x [0, 50) at 12 x 4.", ["texture", "extent"],
                  {"width": 12, "height": 4, "view": window(0.0, 0.0, 150.0, 50.0), "background": BACKGROUND,
                   "ambient": 0.2, "light": LIGHT, "objects": [
                       obj("plane", extent=window(0.0, 0.0, 49.0, 50.0), texture={"kind": "stripes", "mode": "periodic"}),
                       obj("plane", extent=window(50.0, 0.0, 99.0, 50.0), texture={"kind": "checks", "mode": "periodic"}),
                       obj("plane", extent=window(100.0, 0.0, 150.0, 50.0),
                           texture={"kind": "tile", "mode": "periodic", "image": img})]}))
    specs.append(("stretch", "An image stretched over [-200, 200]^2 of a plane, clamped outside.", ["texture"],
                  scene_doc(8, CURVED_VIEW, [obj("plane", texture={"kind": "stretch", "image": img,
                                                                    "region": window(-200.0, -200.0, 200.0, 200.0)})])))
    specs.append(("triangle", "An image on a triangle: outside it the pixel is background.", ["texture"],
                  scene_doc(8, CURVED_VIEW, [obj("plane", texture={
                      "kind": "triangle", "image": img, "a": [-250.0, -250.0, 0.0], "b": [250.0, -250.0, 0.0],
                      "c": [0.0, 250.0, 0.0], "ta": [0.0, 0.0], "tb": [1.0, 0.0], "tc": [0.5, 1.0]})])))
    specs.append(("plane-image-bump", "The test picture as a height map on the plane (bump.image_gradient at "
                  "floor(uu), floor(vv), scale 8, wrap): lighter is raised.", ["pattern", "image-bump"],
                  scene_doc(8, window(0.5, 0.5, 8.5, 8.5), [obj("plane", bump={"image": img, "scale": 8.0, "edge": "wrap"})])))
    specs.append(("sphere-image-bump", "The test picture as a height map on the big sphere, clamped at the edges.",
                  ["pattern", "image-bump", "libm"],
                  scene_doc(8, CURVED_VIEW, [obj("sphere", bump={"image": img, "scale": 40.0, "edge": "clamp"})])))
    for variant in ("atan2", "lecture"):
        specs.append((f"sphere-texture-{variant}", f"The image on the big sphere by uv.sphere ({variant}); the view is "
                      "shifted by 3 so that no pixel lies on the meridian x = 0, where the even-width image's column "
                      "boundary is an exact knife edge (spec/texture.md#libm, point 4).",
                      ["texture", "libm"],
                      scene_doc(8, SHIFTED_VIEW, [obj("sphere", texture={"kind": "sphere", "variant": variant, "image": img})])))
    return specs


def scene_cases() -> list[dict[str, Any]]:
    out = []
    for name, description, flags, s in scene_specs():
        c = oracle_case(f"scene/{name}", description, flags, {"scene": s}, "render.scene")
        if oracle.uses_libm(s):
            assert "expect" in c and oracle.libm_robust(s, c["expect"]), f"{name} is not libm-robust"
        out.append(c)
    return out


def case_files() -> list[CaseFile]:
    """Every render file, hand cases first."""
    return [CaseFile("render/shade.json", "render.shade", "spec/render.md#shade", NOTES_SHADE,
                     hand_render.SHADE + shade_cases()),
            CaseFile("render/scene.json", "render.scene", "spec/render.md#scene", NOTES_SCENE,
                     hand_render.SCENE + scene_cases())]
