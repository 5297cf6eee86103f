"""The op catalogue: spec/ops.json (defaults, errors) and spec/ops/*.json (one area each)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from .paths import SPEC


@dataclass(frozen=True)
class Op:
    name: str
    spec: str
    summary: str
    args: dict[str, Any]
    result: dict[str, Any]
    errors: tuple[str, ...]


@dataclass(frozen=True)
class Catalogue:
    version: str
    protocol: int
    defaults: dict[str, str]        # level -> comparator
    errors: tuple[str, ...]
    malformed_details: tuple[str, ...]
    ops: dict[str, Op]

    def default_comparator(self, level: str) -> str:
        return self.defaults[level]


def load_catalogue(spec_dir: Path = SPEC) -> Catalogue:
    root = json.loads((spec_dir / "ops.json").read_text(encoding="utf-8"))
    ops: dict[str, Op] = {}
    for area_file in sorted((spec_dir / "ops").glob("*.json")):
        area = json.loads(area_file.read_text(encoding="utf-8"))
        for name, o in area["ops"].items():
            if name in ops:
                raise ValueError(f"op {name} defined twice ({area_file.name})")
            ops[name] = Op(name, o["spec"], o.get("summary", ""), o["args"], o["result"],
                           tuple(o.get("errors", ())))
    return Catalogue(root["version"], root["protocol"], root["defaults"]["compare"],
                     tuple(root["errors"]), tuple(root["malformed_details"]), ops)


@lru_cache(maxsize=1)
def catalogue() -> Catalogue:
    return load_catalogue()
