"""Every area's generator rewrites its committed vector files byte for byte (what
`make vectors-check` checks through git, here without touching cases/)."""

from __future__ import annotations

import importlib
import json
import shutil

import pytest

from cgspec.paths import CASES
from cgspec.vectors import AREAS, common


@pytest.mark.parametrize("area", AREAS)
def test_regeneration_is_byte_identical(area, tmp_path, monkeypatch):
    if area == "ppm" and not (shutil.which("pnmtopnm") and shutil.which("pnmtoplainpnm")):
        pytest.skip("netpbm is not installed (apt-get install netpbm; make apt-deps installs it)")
    monkeypatch.setattr(common, "CASES", tmp_path)
    module = importlib.import_module(f"cgspec.vectors.{area}")
    files = module.case_files()
    assert files, f"area {area} exports no case files"
    for f in files:
        f.write(module.__name__)
        fresh = (tmp_path / f.path).read_bytes()
        assert fresh == (CASES / f.path).read_bytes(), f"cases/{f.path} is not what the generator writes: make vectors"


def test_every_generated_file_belongs_to_an_area():
    """No committed vector file outside cases/regressions/ lacks a generator that writes it."""
    written = set()
    for area in AREAS:
        doc_paths = {p.relative_to(CASES).as_posix() for p in (CASES / area).glob("*.json")}
        written |= doc_paths
        for rel in doc_paths:
            doc = json.loads((CASES / rel).read_text(encoding="utf-8"))
            assert doc["generator"]["name"] == f"cgspec.vectors.{area}", rel
    committed = {p.relative_to(CASES).as_posix() for p in CASES.rglob("*.json")}
    assert {r for r in committed if not r.startswith("regressions/")} == written
