"""Loading vector files (spec/cases.md) from files and folders."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

from .paths import CASES, ROOT


@dataclass(frozen=True)
class Case:
    op: str
    id: str
    data: dict[str, Any]     # the case object as written
    file: str                # path relative to the repo root where possible
    spec: str                # the file's spec anchor

    @property
    def args(self) -> dict[str, Any]:
        return self.data["args"]

    @property
    def description(self) -> str:
        return self.data.get("description", "")


def case_files(paths: Iterable[Path | str] = ()) -> list[Path]:
    """Every *.json under the given files and folders (default cases/), sorted."""
    out: list[Path] = []
    for p in [Path(p) for p in paths] or [CASES]:
        if p.is_dir():
            out.extend(sorted(p.rglob("*.json")))
        elif p.is_file():
            out.append(p)
        else:
            raise FileNotFoundError(f"no vector file or folder {p}")
    return sorted(set(out))


def display_path(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(ROOT))
    except ValueError:
        return str(path)


def load_file(path: Path) -> dict[str, Any]:
    return json.loads(path.read_text(encoding="utf-8"))


def load_cases(files: list[Path]) -> list[Case]:
    cases: list[Case] = []
    for f in files:
        doc = load_file(f)
        for c in doc.get("cases", []):
            cases.append(Case(doc["op"], c["id"], c, display_path(f), doc.get("spec", "")))
    return cases


def vector_set_hash(files: list[Path]) -> str:
    """sha256 over (relative path, bytes) of every file, so a report names the exact vectors."""
    h = hashlib.sha256()
    for f in sorted(files, key=display_path):
        h.update(display_path(f).encode() + b"\0")
        h.update(f.read_bytes() + b"\0")
    return h.hexdigest()
