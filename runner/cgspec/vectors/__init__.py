"""Vector generators: `python -m cgspec.vectors [AREA ...]` rewrites cases/<area>/*.json.

Every area module (one per folder of cases/, listed in AREAS) exports `case_files()`: a
list of `common.CaseFile` records (path, op, spec, notes, cases). Hand cases are literal
data written out by hand in hand_<area>.py (the working in each case's description or
derivation); oracle cases are computed by cgspec.oracle."""

from __future__ import annotations

import importlib
from pathlib import Path

AREAS = ("clip", "bump", "texture", "uv", "ppm", "numbers", "render")


def generate(areas: tuple[str, ...] | list[str] = AREAS) -> list[Path]:
    """Write every file of the given areas; returns the paths written."""
    paths = []
    for area in areas:
        if area not in AREAS:
            raise ValueError(f"no vector area {area!r} (areas: {', '.join(AREAS)})")
        module = importlib.import_module(f"{__name__}.{area}")
        for f in module.case_files():
            paths.append(f.write(module.__name__))
            hand = sum(1 for c in f.cases if c.get("provenance") == "hand")
            print(f"cases/{f.path}: {len(f.cases)} cases ({hand} hand, {len(f.cases) - hand} oracle)")
    return paths
