"""Shared by the generators: the case-file record every area exports, JSON encoding of
doubles, the hand-case constructor and deterministic file writing."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
import re
from pathlib import Path
from typing import Any

from .. import __version__
from ..paths import CASES, SPEC

# The `schema` of every file written here: the $id of the vector-file schema.
SCHEMA_ID = json.loads((SPEC / "schema" / "cases.schema.json").read_text(encoding="utf-8"))["$id"]


@dataclass
class CaseFile:
    """One vector file as an area's generator builds it; `case_files()` in each area module
    returns a list of these, and `python -m cgspec.vectors` writes them."""
    path: str                     # under cases/, e.g. "clip/outcode.json"
    op: str
    spec: str                     # the spec anchor, "spec/clip.md#outcode"
    notes: dict[str, str]         # flag -> why cases with that flag exist
    cases: list[dict[str, Any]]   # hand cases first, then oracle cases

    def write(self, generator: str) -> Path:
        """Write cases/<path>, headed by the schema id, `generator` (the module that built
        it) with the suite's version, and the number of cases."""
        return write_case_file(self.path, self.op, self.spec, self.notes, self.cases, generator)


def enc(value: Any) -> Any:
    """Non-finite doubles become the strings of spec/numerics.md; tuples become lists."""
    if isinstance(value, float) and not math.isfinite(value):
        return "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
    if isinstance(value, (list, tuple)):
        return [enc(v) for v in value]
    if isinstance(value, dict):
        return {k: enc(v) for k, v in value.items()}
    return value


_TOKEN = "\0token:"
_TOKEN_JSON = re.compile(r'"\\u0000token:([-+.0-9eE]+)"')


def token(text: str) -> str:
    """A JSON number token written into the file exactly as `text` (`-0`, `5`, `4.0`, `4e0`):
    for vectors about number tokens (spec/numerics.md#numbers-in-json), which a Python value
    cannot express (json.dumps writes the int -0 as 0). The runner sends args as written."""
    json.loads(text)    # a valid JSON number
    return _TOKEN + text


def hand(id: str, description: str, flags: list[str] | tuple[str, ...], args: dict[str, Any], *,
         expect: Any = None, error: str | None = None, detail: str | None = None,
         derivation: str | None = None, acceptable: list[Any] | None = None) -> dict[str, Any]:
    """A hand case: the expected value (or error, with its detail) typed in by whoever worked it out."""
    c: dict[str, Any] = {"id": id, "description": description}
    if flags:
        c["flags"] = list(flags)
    c["provenance"] = "hand"
    if derivation:
        c["derivation"] = derivation
    c["args"] = args
    if error is not None:
        c["expect_error"] = error
        if detail is not None:
            c["expect_detail"] = detail
    else:
        c["expect"] = expect
    if acceptable:
        c["acceptable"] = acceptable
    return c


def used_notes(notes: dict[str, str], cases: list[dict[str, Any]]) -> dict[str, str]:
    """The notes of the flags these cases use (an area's glossary holds every flag's)."""
    used = {f for c in cases for f in c.get("flags", [])}
    return {k: v for k, v in notes.items() if k in used}


def window(xmin: float, ymin: float, xmax: float, ymax: float) -> dict[str, float]:
    return {"xmin": xmin, "ymin": ymin, "xmax": xmax, "ymax": ymax}


def write_case_file(relpath: str, op: str, spec: str, notes: dict[str, str],
                    cases: list[dict[str, Any]], generator: str) -> Path:
    """Write cases/<relpath> deterministically (same input, same bytes)."""
    ids = [c["id"] for c in cases]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise ValueError(f"duplicate ids in {relpath}: {sorted(dup)}")
    used = {f for c in cases for f in c.get("flags", [])}
    missing = used - set(notes)
    if missing:
        raise ValueError(f"{relpath}: flags without a note: {sorted(missing)}")
    doc = {"schema": SCHEMA_ID, "generator": {"name": generator, "version": __version__},
           "case_count": len(cases),
           "op": op, "spec": spec, "notes": dict(sorted(notes.items())), "cases": enc(cases)}
    path = CASES / relpath
    path.parent.mkdir(parents=True, exist_ok=True)
    text = _TOKEN_JSON.sub(lambda m: m.group(1), json.dumps(doc, indent=1, ensure_ascii=False, allow_nan=False))
    path.write_text(text + "\n", encoding="utf-8")
    return path
