"""`cgspec gallery`: the scene files are what SCENES writes, the reference renders agree with
themselves, and a deliberately wrong student renderer shows a visible, correctly located
difference (counts and worst pixel on the page)."""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import pytest

from cgspec import gallery
from cgspec.paths import ROOT

STUDENT = ROOT / "runner" / "tests" / "fakes" / "render_student.py"


def student(bug: str) -> str:
    return f"student=env BUG={bug} {sys.executable} {STUDENT}"


def test_scene_files_are_written_by_scenes(tmp_path):
    gallery.write_scenes(tmp_path)
    for f in sorted(tmp_path.rglob("*")):
        if f.is_file():
            assert f.read_bytes() == (gallery.GALLERY / f.relative_to(tmp_path)).read_bytes(), f.name
    cat = json.loads((tmp_path / "catalogue.json").read_text())
    assert len(cat["scenes"]) == len(gallery.SCENES) >= 30


def pixel_world(scene, col, row):
    v = scene["view"]
    sx = (v["xmax"] - v["xmin"]) / scene["width"]
    sy = (v["ymax"] - v["ymin"]) / scene["height"]
    return v["xmin"] + col * sx, v["ymin"] + ((scene["height"] - 1) - row) * sy


@pytest.fixture(scope="module")
def swapped(tmp_path_factory):
    out = tmp_path_factory.mktemp("gallery")
    rows, _ = gallery.run_gallery(["python", student("swap-bu-bv")], "python", 32, out,
                                  ["Big Sphere with Squares", "Plane with Horizontal Wave"], 120.0)
    return out, {r.caption: r for r in rows}


def test_reference_agrees_with_itself(swapped):
    _, rows = swapped
    for row in rows.values():
        ref = row.cells[0]
        assert ref.impl == "python" and ref.strict and ref.differing == 0


def test_swapped_gradient_differs_only_on_the_sphere(swapped):
    _, rows = swapped
    row = rows["Big Sphere with Squares"]
    c = row.cells[1]
    assert c.impl == "student" and not c.strict and not c.tolerant
    assert c.differing > 20 and c.worst_delta > 10
    scene = gallery.sized(json.loads((gallery.GALLERY / "Big Sphere with Squares.json").read_text())["scene"], 32)
    ref, got = row.reference.image["pixels"], c.render.image["pixels"]
    inside = 0
    for p in range(32 * 32):
        if ref[3 * p:3 * p + 3] != got[3 * p:3 * p + 3]:
            x, y = pixel_world(scene, p % 32, p // 32)
            assert x * x + y * y <= 280.0 * 280.0, (p % 32, p // 32)   # only where the sphere is
            inside += 1
    assert inside == c.differing
    col, r, _, _ = c.worst
    x, y = pixel_world(scene, col, r)
    assert x * x + y * y <= 280.0 * 280.0


def test_swapped_horizontal_wave_is_a_vertical_one(swapped):
    _, rows = swapped
    c = rows["Plane with Horizontal Wave"].cells[1]
    assert c.differing > 32 * 32 // 3


def test_page_shows_the_numbers(swapped):
    out, rows = swapped
    page = (out / "index.html").read_text()
    c = rows["Big Sphere with Squares"].cells[1]
    assert f"data-impl='student' data-differing='{c.differing}'" in page
    assert re.search(r"worst \d+ at column \d+, row \d+", page)
    assert (out / "s0-student-diff.png").exists() and (out / "s0-reference.png").exists()
    assert "http://" not in page and "https://" not in page         # self-contained


def test_lecture_normal_is_visible(tmp_path):
    rows, _ = gallery.run_gallery(["python", student("lecture-normal")], "python", 24, tmp_path,
                                  ["Big Sphere with Dimples"], 120.0)
    c = rows[0].cells[1]
    assert c.impl == "student" and c.differing > 24 * 24 // 10 and not c.tolerant


def test_gallery_vectors_grade_by_scene(tmp_path):
    """Rubric items by scene (gallery/rubric.toml) over gallery/vectors, the image diff in the feedback."""
    from cgspec.cli import main
    from cgspec.validate import validate_files
    vectors = gallery.GALLERY / "vectors" / "scenes.json"
    problems, n = validate_files([vectors])
    assert problems == [] and n >= 30
    rubric = (gallery.GALLERY / "rubric.toml").read_text()
    ids = [c["id"] for c in json.loads(vectors.read_text())["cases"]]
    assert all(f'ids = ["{i}"]' in rubric for i in ids)
    sub = tmp_path / "sub"
    sub.mkdir()
    out = tmp_path / "gs.json"
    rc = main(["grade", str(sub), "--no-sandbox", "--timeout", "60", "--impl", student("swap-bu-bv"),
               "--cases", str(vectors), "--rubric", str(gallery.GALLERY / "rubric.toml"),
               "--format", "gradescope", "--output", str(out), "--quiet"])
    assert rc == 0
    tests = json.loads(out.read_text())["tests"]
    assert len(tests) == len(ids)
    failed = {t["name"]: t for t in tests if t["score"] < t["max_score"]}
    assert "Big Sphere with Squares" in failed and "Stripes and Checks" not in failed   # no bump, no bug
    assert re.search(r"\d+ of 256 pixels differ by more than 1 .* worst at column \d+, row \d+",
                     failed["Big Sphere with Squares"]["output"])
