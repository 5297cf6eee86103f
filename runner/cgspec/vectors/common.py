"""Shared by the generators: JSON encoding of doubles and deterministic file writing."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

from ..paths import CASES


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


def window(xmin: float, ymin: float, xmax: float, ymax: float) -> dict[str, float]:
    return {"xmin": xmin, "ymin": ymin, "xmax": xmax, "ymax": ymax}


def write_case_file(relpath: str, op: str, spec: str, notes: dict[str, str],
                    cases: list[dict[str, Any]]) -> Path:
    """Write cases/<relpath> deterministically (same input, same bytes)."""
    ids = [c["id"] for c in cases]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise ValueError(f"duplicate ids in {relpath}: {sorted(dup)}")
    used = {f for c in cases for f in c.get("flags", [])}
    missing = used - set(notes)
    if missing:
        raise ValueError(f"{relpath}: flags without a note: {sorted(missing)}")
    doc = {"op": op, "spec": spec, "notes": dict(sorted(notes.items())), "cases": enc(cases)}
    path = CASES / relpath
    path.parent.mkdir(parents=True, exist_ok=True)
    text = _TOKEN_JSON.sub(lambda m: m.group(1), json.dumps(doc, indent=1, ensure_ascii=False, allow_nan=False))
    path.write_text(text + "\n", encoding="utf-8")
    return path
