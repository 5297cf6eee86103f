"""`cgspec gallery`: render every gallery scene (gallery/*.json) with every implementation,
write PNGs and one self-contained HTML page: per scene the reference image, each
implementation's image and a difference heat map with the count of differing pixels and
the worst difference (spec/render.md#gallery, #exactness).

The scene files are written by `python -m cgspec.gallery --write-scenes` from SCENES below
(one per lecture picture, named after its caption); the test card and portrait in
gallery/images/ are synthetic P6 pictures made here too. `--write-vectors` writes
gallery/vectors (every scene at 16 x 16, expected images from cgspec.oracle.render) and
gallery/rubric.toml (one rubric item per scene) for `cgspec grade`.
"""

from __future__ import annotations

import argparse
import base64
import html
import io
import json
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from .compare import image_diffs, image_difference
from .impls import available_references, parse_impl
from .oracle import ppm as oracle_ppm
from .paths import ROOT
from .run import Implementation, Settings

GALLERY = ROOT / "gallery"
TOLERANT = "image:1:0.01"          # spec/ops/render.json's tolerant comparator

LIGHT = [-1.0, 1.0, 1.0]
LIGHT_LOWER_RIGHT = [1.0, -1.0, 1.0]
GREY = [0.9, 0.9, 0.9]
BACKGROUND = [0.1, 0.1, 0.3]
PLANE_VIEW = {"xmin": 0.0, "ymin": 0.0, "xmax": 512.0, "ymax": 512.0}
CURVED_VIEW = {"xmin": -300.0, "ymin": -300.0, "xmax": 300.0, "ymax": 300.0}
CARD = {"ppm": "images/card.ppm"}
PORTRAIT = {"ppm": "images/portrait.ppm"}


# --- the scenes (spec/render.md#gallery) --------------------------------------------------

def _scene(size: tuple[int, int], view: dict, objects: list[dict], light=None) -> dict[str, Any]:
    return {"width": size[0], "height": size[1], "view": view, "background": BACKGROUND, "ambient": 0.2,
            "light": light or LIGHT, "objects": objects}


def _obj(surface: str, pattern: Optional[str] = None, **kw: Any) -> dict[str, Any]:
    o: dict[str, Any] = {"surface": surface, "color": GREY}
    if pattern:
        o["bump"] = {"pattern": pattern}
    o.update(kw)
    return o


PLANE_SIZE = (512, 512)            # 1 world unit per pixel over [0, 512)^2: the lecture's pixel = point
CURVED_SIZE = (600, 600)           # 1 world unit per pixel over [-300, 300)^2


def _plane(pattern: str, **kw: Any) -> dict[str, Any]:
    return _scene(PLANE_SIZE, PLANE_VIEW, [_obj("plane", pattern, **kw)])


def _curved(surface: str, pattern: str, light=None) -> dict[str, Any]:
    return _scene(CURVED_SIZE, CURVED_VIEW, [_obj(surface, pattern)], light)


def _sphere_on_plane(pattern: str) -> dict[str, Any]:
    return _scene(CURVED_SIZE, CURVED_VIEW, [_obj("sphere", pattern), _obj("plane", pattern)])


def _panels(kinds: list[dict], width: float = 512.0) -> dict[str, Any]:
    step = width / len(kinds)
    objects = [_obj("plane", extent={"xmin": i * step, "ymin": 0.0, "xmax": (i + 1) * step - 8.0, "ymax": 256.0},
                    texture=t) for i, t in enumerate(kinds)]
    return _scene((512, 256), {"xmin": 0.0, "ymin": 0.0, "xmax": width, "ymax": 256.0}, objects)


def _triangle(a, b, c, ta, tb, tc) -> dict[str, Any]:
    return _scene(CURVED_SIZE, CURVED_VIEW, [_obj("plane", texture={
        "kind": "triangle", "image": PORTRAIT, "a": a, "b": b, "c": c, "ta": ta, "tb": tb, "tc": tc})])


def _spheres(image: dict, variant: str, centres: list[tuple[float, float]], radius: float) -> dict[str, Any]:
    return _scene(CURVED_SIZE, CURVED_VIEW, [
        _obj("sphere", params={"radius": radius}, offset=[cx, cy, 0.0],
             texture={"kind": "sphere", "variant": variant, "image": image}) for cx, cy in centres])


PATTERN_NAMES = {"spheres": "Spheres", "horizontal_wave": "Horizontal Wave", "vertical_wave": "Vertical Wave",
                 "ripple": "Ripple", "ripples": "Ripples", "mesh": "Mesh", "waffle": "Waffle",
                 "dimples": "Dimples", "squares": "Squares"}

# (caption, slide, choices, scene); the caption is the file name.
SCENES: list[tuple[str, str, str, dict[str, Any]]] = []
for _p in ("spheres", "horizontal_wave", "vertical_wave", "ripple", "mesh", "waffle", "dimples", "squares"):
    _kw = {"offset": [256.0, 256.0, 0.0]} if _p == "ripple" else {}
    SCENES.append((f"Plane with {PATTERN_NAMES[_p]}", "bump gallery",
                   "view [0, 512)^2, one unit per pixel, uu = x, vv = y as on the slide, so that the "
                   "lecture's dimples (positive coordinates only) cover the picture"
                   + ("; the ripple's centre moved to the middle of the picture (offset 256, 256)" if _kw else ""),
                   _plane(_p, **_kw)))
SCENES.append(("Dots and Dimples", "bump gallery", "the dots_and_dimples pattern on the plane", _plane("dots_and_dimples")))
SCENES.append(("Plane with Ripples", "bump gallery", "ripples, one ring system per 32 x 32 cell", _plane("ripples")))
for _p in ("spheres", "horizontal_wave", "vertical_wave", "mesh", "waffle", "dimples", "squares", "ripples"):
    SCENES.append((f"Sphere on Plane with {PATTERN_NAMES[_p]}", "bump gallery, Sphere on Plane",
                   "the big sphere (radius 280) before a plane at z = 0, the same pattern on both; the OCR lost "
                   "some of the eight captions' pattern names: vertical wave, mesh and ripples are the spec's "
                   "guesses", _sphere_on_plane(_p)))
SCENES.append(("Wave with Spheres", "bump gallery", "the wave surface (amplitude 20, wavelength 128)",
               _curved("wave", "spheres")))
for _p in ("spheres", "dimples", "squares"):
    SCENES.append((f"Parabola with {PATTERN_NAMES[_p]}", "bump gallery", "parabola radius 280, height 140",
                   _curved("parabola", _p)))
for _p in ("dimples", "squares", "vertical_wave", "mesh"):
    SCENES.append((f"Big Sphere with {PATTERN_NAMES[_p]}", "Bump Map Code — Big Sphere",
                   "the lecture's sphere, radius 280; the pattern repeats over (uu, vv) in [0, 360]^2",
                   _curved("sphere", _p)))
SCENES.append(("Cone Vertical with Wave", "bump gallery", "the cone (radius 280, height 280) with vertical_wave",
               _curved("cone", "vertical_wave")))
for _p in ("dimples", "ripple", "ripples"):
    SCENES.append((f"Cone with {PATTERN_NAMES[_p]}", "bump gallery", "cone radius 280, height 280",
                   _curved("cone", _p)))
SCENES.append(("Plane with Spheres (light from lower right)", "Image as a Bump Map: sensitive to the light direction",
               "Plane with Spheres lit from (1, -1, 1) instead of (-1, 1, 1)",
               _scene(PLANE_SIZE, PLANE_VIEW, [_obj("plane", "spheres")], LIGHT_LOWER_RIGHT)))
SCENES.append(("Big Sphere with Dimples (light from lower right)", "Image as a Bump Map: sensitive to the light direction",
               "Big Sphere with Dimples lit from (1, -1, 1)", _curved("sphere", "dimples", LIGHT_LOWER_RIGHT)))
SCENES.append(("Bump Map from an Image", "Image as a Bump Map, Bump Map from an Image",
               "the synthetic portrait as a height map (lighter raised, scale 6, wrapped) on the plane, in place of "
               "the slide's photograph", _scene(PLANE_SIZE, PLANE_VIEW, [_obj("plane", bump={
                   "image": PORTRAIT, "scale": 6.0, "edge": "wrap"})])))
SCENES.append(("Stripes and Checks", "Stripes and Checks", "two planes side by side: periodic stripes, periodic checks",
               _panels([{"kind": "stripes", "mode": "periodic"}, {"kind": "checks", "mode": "periodic"}])))
SCENES.append(("Stripes, Checks, Image", "Stripes, Checks, Image", "three planes: stripes, checks, the test card tiled",
               _panels([{"kind": "stripes", "mode": "periodic"}, {"kind": "checks", "mode": "periodic"},
                        {"kind": "tile", "mode": "periodic", "image": CARD}])))
SCENES.append(("Mona Scroll", "Mona Scroll", "the synthetic portrait tiled over a plane (periodic: the lecture's "
               "x % width reaches negative indexes left of 0)",
               _scene(CURVED_SIZE, CURVED_VIEW, [_obj("plane", texture={"kind": "tile", "mode": "periodic", "image": PORTRAIT})])))
SCENES.append(("Textures on 2 Planes", "Textures on 2 Planes", "a plane with the stretched portrait at z = 10 in "
               "front of a checked plane: the nearest hit wins",
               _scene(CURVED_SIZE, CURVED_VIEW, [
                   _obj("plane", offset=[0.0, 0.0, 10.0], extent={"xmin": -200.0, "ymin": -250.0, "xmax": 100.0, "ymax": 150.0},
                        texture={"kind": "stretch", "image": PORTRAIT,
                                 "region": {"xmin": -200.0, "ymin": -250.0, "xmax": 100.0, "ymax": 150.0}}),
                   _obj("plane", texture={"kind": "checks", "mode": "periodic"})])))
SCENES.append(("Image to Triangle - 1", "Image to Triangle - 1", "the portrait on an upright triangle",
               _triangle([-250.0, -250.0, 0.0], [250.0, -250.0, 0.0], [0.0, 250.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.5, 1.0])))
SCENES.append(("Image to Triangle - 2", "Image to Triangle - 2", "a right triangle carrying the image's lower-left half",
               _triangle([-250.0, -250.0, 0.0], [250.0, -250.0, 0.0], [-250.0, 250.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0])))
SCENES.append(("Image to Triangle - 3", "Image to Triangle - 3", "a skewed triangle: the image sheared",
               _triangle([-280.0, -200.0, 0.0], [200.0, -260.0, 0.0], [120.0, 280.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.5, 1.0])))
SCENES.append(("Mona Spheres", "Mona Spheres", "four spheres of radius 130 with the portrait, atan2 mapping; "
               "the lecture's flips show the picture turned by 180 degrees (spec/texture.md#sphere-back)",
               _spheres(PORTRAIT, "atan2", [(-145.0, 145.0), (145.0, 145.0), (-145.0, -145.0), (145.0, -145.0)], 130.0)))
SCENES.append(("More Textured Spheres", "More Textured Spheres", "the test card on two spheres, the lecture's "
               "atan(x/z) mapping (the picture painted twice round the sphere, spec/texture.md#sphere-back)",
               _spheres(CARD, "lecture", [(-140.0, 0.0), (140.0, 0.0)], 135.0)))

NOT_REPRODUCED = [
    ("Student Images", "students' own pictures: no scene to reproduce"),
    ("Mandrill Sphere", "a photograph of a mandrill, not in the repository"),
    ("Tova Sphere", "a photograph, not in the repository"),
]


def card_image(w: int = 64, h: int = 64) -> dict[str, Any]:
    """A test card: colour ramps, a white grid every 16 texels, a dark diagonal."""
    px: list[int] = []
    for j in range(h):
        for i in range(w):
            if i % 16 == 0 or j % 16 == 0:
                px += [255, 255, 255]
            elif abs(i - j) < 2:
                px += [20, 20, 20]
            else:
                px += [(i * 255) // (w - 1), (j * 255) // (h - 1), 255 - (i * 255) // (w - 1)]
    return {"width": w, "height": h, "channels": 3, "maxval": 255, "pixels": px}


def portrait_image(w: int = 72, h: int = 96) -> dict[str, Any]:
    """A synthetic portrait: a face-coloured oval with eyes and a mouth on a dark green ground."""
    px: list[int] = []
    for j in range(h):
        for i in range(w):
            x, y = (i - w / 2) / (w * 0.32), (j - h * 0.45) / (h * 0.36)
            c = [30, 60 + j // 3, 40]
            if x * x + y * y <= 1.0:
                c = [225, 180, 140]
                for ex in (-0.4, 0.4):
                    if (x - ex) ** 2 + (y + 0.25) ** 2 < 0.02:
                        c = [40, 30, 20]
                if abs(y - 0.45) < 0.05 and abs(x) < 0.35:
                    c = [160, 40, 50]
            elif y < -0.2 and x * x + (y + 0.2) ** 2 <= 1.6:
                c = [70, 40, 20]          # hair
            px += c
    return {"width": w, "height": h, "channels": 3, "maxval": 255, "pixels": px}


def write_scenes(folder: Path = GALLERY) -> None:
    from .vectors.ppm_encode import write
    (folder / "images").mkdir(parents=True, exist_ok=True)
    (folder / "images" / "card.ppm").write_bytes(write(card_image(), "P6"))
    (folder / "images" / "portrait.ppm").write_bytes(write(portrait_image(), "P6"))
    entries = []
    for caption, slide, choices, scene in SCENES:
        doc = {"caption": caption, "slide": slide, "notes": choices, "scene": scene}
        (folder / f"{caption}.json").write_text(json.dumps(doc, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        entries.append({"file": f"{caption}.json", "caption": caption, "slide": slide, "choices": choices})
    cat = {"about": "One render.scene per lecture picture (spec/render.md#gallery); `cgspec gallery` renders them.",
           "scenes": entries,
           "not_reproduced": [{"caption": c, "reason": r} for c, r in NOT_REPRODUCED]}
    (folder / "catalogue.json").write_text(json.dumps(cat, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


# --- grading by scene: small oracle vectors and a rubric (spec/render.md#gallery) ---------

VECTOR_SIZE = 16


def slug(caption: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in caption.lower()).strip("-").replace("--", "-")


def write_vectors(folder: Path = GALLERY, size: int = VECTOR_SIZE) -> list[str]:
    """gallery/vectors/scenes.json: every scene at size x size, expected images from the
    independent oracle (cgspec.oracle.render), sphere scenes kept only if libm-robust; and
    gallery/rubric.toml, one rubric item per scene. Returns the captions left out."""
    from .oracle import render as oracle
    from .vectors.common import write_case_file
    cases, left_out = [], []
    for doc in load_scenes(folder):
        scene = sized(resolve_images(doc["scene"], folder), size)
        image = oracle.render(scene)
        if oracle.uses_libm(scene) and not oracle.libm_robust(scene, image):
            left_out.append(doc["caption"])
            continue
        cases.append({"id": f"gallery/{slug(doc['caption'])}", "description": f"{doc['caption']} at {size} x {size}: "
                      f"{doc.get('notes', '')}", "flags": ["gallery"], "provenance": "oracle", "oracle": oracle.ORACLE,
                      "args": {"scene": scene}, "expect": image})
    # write_case_file writes under cases/ (and checks ids and flags); the gallery's vectors
    # live beside the scenes instead, one case per line: the images inside make them large
    path = write_case_file("../gallery/vectors/scenes.json", "render.scene", "spec/render.md#gallery",
                           {"gallery": "A lecture picture (gallery/) at a small size, for grading by scene."}, cases)
    doc = json.loads(path.read_text(encoding="utf-8"))
    head = json.dumps({k: doc[k] for k in ("op", "spec", "notes")}, ensure_ascii=False)[:-1]
    lines = ",\n".join(json.dumps(c, ensure_ascii=False, separators=(",", ":")) for c in doc["cases"])
    path.write_text(f'{head}, "cases": [\n{lines}\n]}}\n', encoding="utf-8")
    items = "".join(f'\n[[items]]\nop = "render.scene"\nids = ["{c["id"]}"]\nname = "{c["description"].split(" at ")[0]}"\n'
                    for c in cases)
    (folder / "rubric.toml").write_text(
        '# One test per gallery scene (cgspec gallery --write-vectors):\n'
        '#   cgspec grade SUBMISSION --impl student=CMD --cases gallery/vectors --rubric gallery/rubric.toml\n'
        'title = "The lecture\'s pictures"\nlevel = "tolerant"\n\n[defaults]\npoints = 1\nshow = "diff"\n' + items,
        encoding="utf-8")
    print(f"{path.resolve()}: {len(cases)} scenes; not libm-robust at {size} x {size}, left out: {left_out or 'none'}")
    return left_out


# --- loading and rendering -------------------------------------------------------------

def load_scenes(folder: Path = GALLERY) -> list[dict[str, Any]]:
    cat = json.loads((folder / "catalogue.json").read_text(encoding="utf-8"))
    return [json.loads((folder / e["file"]).read_text(encoding="utf-8")) for e in cat["scenes"]]


def resolve_images(value: Any, folder: Path) -> Any:
    """Every {"ppm": path} replaced by the image object ppm.decode gives for that file."""
    if isinstance(value, dict):
        if set(value) == {"ppm"}:
            return oracle_ppm.decode((folder / value["ppm"]).read_bytes())
        return {k: resolve_images(v, folder) for k, v in value.items()}
    if isinstance(value, list):
        return [resolve_images(v, folder) for v in value]
    return value


def sized(scene: dict[str, Any], size: Optional[int]) -> dict[str, Any]:
    """The same view at size pixels across (the height keeps the aspect ratio)."""
    if not size:
        return scene
    w, h = scene["width"], scene["height"]
    return dict(scene, width=size, height=max(1, round(size * h / w)))


@dataclass
class Render:
    image: Optional[dict[str, Any]] = None
    error: str = ""
    seconds: float = 0.0


def render_with(impl: Implementation, scenes: list[dict[str, Any]], timeout: float) -> list[Render]:
    from .client import Client
    out = []
    with Client(impl, Settings(timeout=timeout, start_timeout=max(10.0, timeout))) as c:
        for s in scenes:
            t0 = time.perf_counter()
            a = c.call("render.scene", {"scene": s})
            dt = time.perf_counter() - t0
            if a.kind == "result":
                out.append(Render(a.value, seconds=dt))
            else:
                out.append(Render(None, f"{a.summary()} {a.note}".strip(), dt))
    return out


# --- pictures ----------------------------------------------------------------------------

def png(image: dict[str, Any]) -> bytes:
    from PIL import Image
    im = Image.frombytes("RGB", (image["width"], image["height"]), bytes(bytearray(image["pixels"])))
    buf = io.BytesIO()
    im.save(buf, format="PNG", optimize=True)
    return buf.getvalue()


def heatmap(want: dict[str, Any], got: dict[str, Any]) -> dict[str, Any]:
    """Black where equal; dark red for a difference of 1, through red and yellow to white at >= 128."""
    import numpy as np
    a = np.asarray(want["pixels"], dtype=np.int64).reshape(-1, 3)
    b = np.asarray(got["pixels"], dtype=np.int64).reshape(-1, 3)
    t = np.minimum(np.abs(a - b).max(axis=1), 128) / 128.0
    rgb = np.stack([np.minimum(255, 110 + (290 * t).astype(np.int64)),
                    np.clip((255 * (2 * t - 0.5)).astype(np.int64), 0, 255),
                    np.clip((255 * (2 * t - 1.0)).astype(np.int64), 0, 255)], axis=1)
    rgb[t == 0] = 0
    return dict(want, pixels=rgb.reshape(-1).tolist())


@dataclass
class Cell:
    impl: str
    render: Render
    differing: int = 0
    beyond: int = 0
    worst_delta: int = 0
    worst: Optional[tuple] = None
    strict: bool = False
    tolerant: bool = False
    note: str = ""


@dataclass
class Row:
    caption: str
    notes: str
    reference: Render
    cells: list[Cell] = field(default_factory=list)


def compare_cell(label: str, ref: Render, r: Render) -> Cell:
    c = Cell(label, r)
    if ref.image is None or r.image is None:
        c.note = r.error or "no reference image"
        return c
    shape = all(ref.image[k] == r.image.get(k) for k in ("width", "height", "channels", "maxval"))
    if not shape or len(r.image.get("pixels", [])) != len(ref.image["pixels"]):
        c.note = "the image has another shape"
        return c
    d = image_difference(ref.image, r.image, bound=1)
    c.differing, c.beyond, c.worst_delta, c.worst = d.differing, d.beyond, d.worst_delta, d.worst
    c.strict = d.differing == 0
    c.tolerant = not image_diffs(ref.image, r.image, TOLERANT, "")
    return c


def data_uri(b: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(b).decode("ascii")


CSS = """body{font-family:system-ui,sans-serif;margin:1.5em;background:#fafafa;color:#222}
h1{font-size:1.4em} table{border-collapse:collapse} td,th{padding:4px 8px;vertical-align:top}
section.scene{background:#fff;border:1px solid #ddd;border-radius:6px;margin:1em 0;padding:.6em 1em}
section.scene h2{font-size:1.1em;margin:.2em 0} .notes{color:#555;font-size:.9em}
figure{display:inline-block;margin:.4em;text-align:center;font-size:.85em}
figure img{display:block;image-rendering:pixelated;width:200px;border:1px solid #ccc}
.pass{color:#060}.fail{color:#b00}.summary td{border-bottom:1px solid #eee}"""


def write_page(out: Path, rows: list[Row], ref_label: str, impls: list[str], size_note: str) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>cgspec gallery</title>"
             f"<style>{CSS}</style></head><body><h1>cgspec gallery</h1>",
             f"<p>Reference: <b>{html.escape(ref_label)}</b>. {html.escape(size_note)} A pixel differs if any "
             f"sample differs; tolerant is <code>{TOLERANT}</code> (spec/render.md#exactness).</p>",
             "<table class='summary'><tr><th>scene</th>"
             + "".join(f"<th>{html.escape(i)}</th>" for i in impls) + "</tr>"]
    for k, row in enumerate(rows):
        tds = "".join(
            f"<td class='{'pass' if c.strict else 'fail'}'>{'same' if c.strict else html.escape(c.note or f'{c.differing} px differ')}</td>"
            for c in row.cells)
        parts.append(f"<tr><td><a href='#s{k}'>{html.escape(row.caption)}</a></td>{tds}</tr>")
    parts.append("</table>")
    for k, row in enumerate(rows):
        slug = f"s{k}"
        figs = []
        if row.reference.image is not None:
            b = png(row.reference.image)
            (out / f"{slug}-reference.png").write_bytes(b)
            figs.append(f"<figure class='reference'><img alt='reference' src='{data_uri(b)}'>"
                        f"<figcaption>reference ({html.escape(ref_label)})</figcaption></figure>")
        else:
            figs.append(f"<figure class='reference'><figcaption>reference failed: "
                        f"{html.escape(row.reference.error)}</figcaption></figure>")
        for c in row.cells:
            attrs = (f"data-impl='{html.escape(c.impl)}' data-differing='{c.differing}' data-beyond='{c.beyond}' "
                     f"data-worst='{c.worst_delta}' data-strict='{str(c.strict).lower()}' "
                     f"data-tolerant='{str(c.tolerant).lower()}'")
            if c.render.image is None:
                figs.append(f"<figure class='impl' {attrs}><figcaption>{html.escape(c.impl)}: "
                            f"{html.escape(c.note)}</figcaption></figure>")
                continue
            b = png(c.render.image)
            name = "".join(ch if ch.isalnum() else "_" for ch in c.impl)
            (out / f"{slug}-{name}.png").write_bytes(b)
            figs.append(f"<figure class='impl' {attrs}><img alt='{html.escape(c.impl)}' src='{data_uri(b)}'>"
                        f"<figcaption>{html.escape(c.impl)} ({c.render.seconds:.2f} s)</figcaption></figure>")
            if row.reference.image is not None and not c.note:
                hb = png(heatmap(row.reference.image, c.render.image))
                (out / f"{slug}-{name}-diff.png").write_bytes(hb)
                if c.worst:
                    col, r_, w_px, g_px = c.worst
                    worst = (f"worst {c.worst_delta} at column {col}, row {r_}: reference {w_px}, "
                             f"{html.escape(c.impl)} {g_px}")
                else:
                    worst = "identical"
                verdict = ("strict: same" if c.strict else
                           f"strict: {c.differing} pixels differ; tolerant: {'pass' if c.tolerant else 'fail'}"
                           f" ({c.beyond} beyond 1)")
                figs.append(f"<figure class='diff' {attrs}><img alt='difference' src='{data_uri(hb)}'>"
                            f"<figcaption>difference: {verdict}<br>{worst}</figcaption></figure>")
        parts.append(f"<section class='scene' id='{slug}' data-caption='{html.escape(row.caption)}'>"
                     f"<h2>{html.escape(row.caption)}</h2><p class='notes'>{html.escape(row.notes)}</p>"
                     + "".join(figs) + "</section>")
    parts.append("</body></html>")
    page = out / "index.html"
    page.write_text("".join(parts), encoding="utf-8")
    return page


def run_gallery(impl_specs: list[str], reference: Optional[str], size: Optional[int], out: Path,
                only: list[str], timeout: float, folder: Path = GALLERY,
                serial: bool = False) -> tuple[list[Row], dict[str, float]]:
    docs = [d for d in load_scenes(folder) if not only or any(o.lower() in d["caption"].lower() for o in only)]
    scenes = [sized(resolve_images(d["scene"], folder), size) for d in docs]
    impls = [parse_impl(s) for s in impl_specs] if impl_specs else available_references()
    ref_impl = parse_impl(reference) if reference else next((i for i in impls if i.label in ("cpp", "rust")), impls[0])
    everyone = [ref_impl] + [i for i in impls if i.label != ref_impl.label]
    with ThreadPoolExecutor(max_workers=1 if serial else len(everyone)) as pool:
        results = list(pool.map(lambda i: render_with(i, scenes, timeout), everyone))
    by_label = {i.label: r for i, r in zip(everyone, results)}
    rows = []
    for k, d in enumerate(docs):
        ref = by_label[ref_impl.label][k]
        row = Row(d["caption"], d.get("notes", ""), ref)
        for i in impls:
            row.cells.append(compare_cell(i.label, ref, by_label[i.label][k]))
        rows.append(row)
    note = f"Images at --size {size}." if size else "Images at the scenes' full size."
    write_page(out, rows, ref_impl.label, [i.label for i in impls], note)
    times = {label: sum(r.seconds for r in rs) for label, rs in by_label.items()}
    return rows, times


def cmd_gallery(a: argparse.Namespace) -> int:
    out = Path(a.output)
    rows, times = run_gallery(a.impl, a.reference, a.size, out, a.scene, a.timeout, serial=a.serial)
    base_label = next(iter(times))                       # the reference, rendered in the same run
    for label, t in times.items():
        ratio = t / times[base_label] if times[base_label] > 0 else float("nan")
        print(f"{label}: {len(rows)} scenes in {t:.2f} s ({ratio:.2f} x {base_label})")
    bad = [(r.caption, c.impl) for r in rows for c in r.cells if not c.strict]
    for caption, impl in bad:
        print(f"differs: {caption} ({impl})")
    print(f"wrote {out / 'index.html'}")
    return 1 if bad else 0


def add_command(sub) -> None:
    g = sub.add_parser("gallery", help="render the lecture's pictures with each implementation (HTML + PNG)")
    g.add_argument("--impl", action="append", default=[], metavar="NAME|LABEL=COMMAND",
                   help="python, cpp, rust, or LABEL=COMMAND (repeatable; default: every built reference)")
    g.add_argument("--reference", metavar="NAME|LABEL=COMMAND",
                   help="whose image the others are compared with (default: cpp or rust, else the first)")
    g.add_argument("--size", type=int, default=0, help="render N pixels across (default: the scenes' full size)")
    g.add_argument("--scene", action="append", default=[], metavar="TEXT", help="only scenes whose caption contains TEXT")
    g.add_argument("--timeout", type=float, default=900.0, help="seconds per scene (default 900)")
    g.add_argument("--serial", action="store_true",
                   help="one implementation at a time, so that the printed render times do not share the cores")
    g.add_argument("-o", "--output", required=True, metavar="DIR", help="folder for index.html and the PNGs")
    g.set_defaults(func=cmd_gallery)


if __name__ == "__main__":
    import sys
    if sys.argv[1:] == ["--write-scenes"]:
        write_scenes()
        print(f"wrote {len(SCENES)} scenes to {GALLERY}")
    elif sys.argv[1:] == ["--write-vectors"]:
        write_vectors()
