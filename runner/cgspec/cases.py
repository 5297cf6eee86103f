"""Loading vector files (spec/cases.md) from files and folders.

Each case keeps its `args` exactly as written in the file (the raw JSON text, whitespace
outside strings removed), which is what the runner sends: number-token rules such as
"the integer token `-0` means 0.0" (spec/numerics.md#numbers-in-json) can then be tested.

A loaded vector set is cached in build/cache/ keyed by the vector-set hash, in a compact
form (per case: id, raw args, the case as JSON bytes parsed only when needed, the
canonical bytes of the expected value), so the next run does not parse the JSON again.
"""

from __future__ import annotations

import hashlib
import json
import marshal
import os
import re
import tempfile
from json.decoder import scanstring
from pathlib import Path
from typing import Any, Callable, Iterable, Optional

import orjson

from .compare import has_nonfinite
from .paths import CASES, ROOT

CACHE_DIR = ROOT / "build" / "cache" / "vectors"
CACHE_FORMAT = 1
CACHE_MIN_BYTES = 256 * 1024    # smaller vector sets parse in milliseconds: not worth a cache file


class Case:
    """One case of a vector file. `data` is the case object as written (parsed on first use)."""

    __slots__ = ("op", "id", "file", "spec", "raw_args", "expect_bytes", "_data", "_blob")

    def __init__(self, op: str, id: str, data: Optional[dict[str, Any]], file: str, spec: str,
                 raw_args: Optional[bytes] = None, blob: Optional[bytes] = None,
                 expect_bytes: Optional[bytes] = None):
        self.op = op
        self.id = id
        self.file = file                # path relative to the repo root where possible
        self.spec = spec                # the file's spec anchor
        self.raw_args = raw_args        # the args as written, one line; None: serialise `data["args"]`
        self.expect_bytes = expect_bytes  # canonical_json(expect) when a byte match means pass
        self._data = data
        self._blob = blob

    @property
    def data(self) -> dict[str, Any]:
        if self._data is None:
            self._data = json.loads(self._blob)
        return self._data

    @property
    def args(self) -> dict[str, Any]:
        return self.data["args"]

    @property
    def description(self) -> str:
        return self.data.get("description", "")

    def wire_args(self) -> bytes:
        """The args as sent on the wire."""
        if self.raw_args is not None:
            return self.raw_args
        return dumps(self.args)

    def __repr__(self) -> str:
        return f"Case({self.op!r}, {self.id!r}, file={self.file!r})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Case) and (self.op, self.id, self.file, self.data) == (
            other.op, other.id, other.file, other.data)

    __hash__ = None  # type: ignore[assignment]


def dumps(v: Any) -> bytes:
    """Compact JSON bytes: orjson, or the json module for what orjson refuses (ints past 64
    bits) and where orjson may have written a NaN or infinity as null (the json module then
    raises ValueError: a non-finite double is never sent, spec/numerics.md#numbers-in-json)."""
    try:
        out = orjson.dumps(v)
        if b"null" not in out:
            return out
    except TypeError:
        pass
    return json.dumps(v, allow_nan=False, separators=(",", ":"), ensure_ascii=False).encode()


def canonical_json(v: Any) -> Optional[bytes]:
    """Bytes such that equal bytes mean equal values at every comparison level, or None when
    no such shortcut is sound for v (a non-finite string fails every number comparison)."""
    if has_nonfinite(v):
        return None
    try:
        return orjson.dumps(v, option=orjson.OPT_SORT_KEYS)
    except TypeError:
        return None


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


# --- the args as written --------------------------------------------------------------

_WS = re.compile(r"[ \t\n\r]*")
_STRING = re.compile(r'("[^"\\]*(?:\\.[^"\\]*)*")')
_NO_WS = str.maketrans("", "", " \t\n\r")
_SCAN = json.JSONDecoder().scan_once


def minify(text: str) -> str:
    """JSON text without whitespace outside strings; every token stays as written. (In valid
    JSON two literals are always parted by a structural character, so none merge.)"""
    if '"' not in text:
        return text.translate(_NO_WS)
    parts = _STRING.split(text)     # odd indexes are the strings
    return "".join(p if k % 2 else p.translate(_NO_WS) for k, p in enumerate(parts))


def _object(text: str, i: int, on_member: Callable[[str, int], int]) -> int:
    """Walk the object at text[i] ('{'), calling on_member(key, value start) -> value end for
    each member; the index after the object."""
    i = _WS.match(text, i + 1).end()
    if text[i] == "}":
        return i + 1
    while True:
        if text[i] != '"':
            raise ValueError(f"expected a key at character {i}")
        key, i = scanstring(text, i + 1)
        i = _WS.match(text, i).end()
        if text[i] != ":":
            raise ValueError(f"expected ':' at character {i}")
        i = _WS.match(text, on_member(key, _WS.match(text, i + 1).end())).end()
        if text[i] == ",":
            i = _WS.match(text, i + 1).end()
        elif text[i] == "}":
            return i + 1
        else:
            raise ValueError(f"expected ',' or '}}' at character {i}")


def _value(text: str, i: int) -> tuple[Any, int]:
    return _SCAN(text, i)


def parse_with_raw_args(text: str) -> tuple[dict[str, Any], list[Optional[str]]]:
    """The document (json-module semantics) and, per case in order, its args' text as written."""
    raws: list[Optional[str]] = []
    doc: dict[str, Any] = {}

    def case_member(case: dict[str, Any]):
        def on(key: str, start: int) -> int:
            value, end = _value(text, start)
            case[key] = value
            if key == "args":
                case["\0raw"] = text[start:end]
            return end
        return on

    def cases_array(start: int) -> int:
        out: list[Any] = []
        doc["cases"] = out
        i = _WS.match(text, start + 1).end()
        if text[i] == "]":
            return i + 1
        while True:
            if text[i] == "{":
                case: dict[str, Any] = {}
                i = _object(text, i, case_member(case))
                raws.append(minify(case.pop("\0raw")) if "\0raw" in case else None)
                out.append(case)
            else:
                value, i = _value(text, i)
                raws.append(None)
                out.append(value)
            i = _WS.match(text, i).end()
            if text[i] == ",":
                i = _WS.match(text, i + 1).end()
                continue
            if text[i] != "]":
                raise ValueError(f"expected ',' or ']' at {i}")
            return i + 1

    def top(key: str, start: int) -> int:
        if key == "cases" and text[start] == "[":
            return cases_array(start)
        doc[key], end = _value(text, start)
        return end

    i = _WS.match(text).end()
    if text[i] != "{":
        return json.loads(text), []
    end = _object(text, i, top)
    if text[_WS.match(text, end).end():]:
        raise ValueError("extra data after the document")
    return doc, raws


def _file_cases(path: Path) -> tuple[str, str, str, list[tuple]]:
    """(op, spec, file, [(id, raw args, case blob, expect bytes)]) for one vector file."""
    doc, raws = parse_with_raw_args(path.read_text(encoding="utf-8"))
    rows = []
    for c, raw in zip(doc.get("cases", []), raws):
        expect = canonical_json(c["expect"]) if "expect" in c else None
        rows.append((c["id"], raw.encode() if raw is not None else None, dumps(c), expect))
    return doc["op"], doc.get("spec", ""), display_path(path), rows


def _cache_path(digest: str) -> Path:
    return CACHE_DIR / f"{digest}.marshal"


def _read_cache(path: Path) -> Optional[list]:
    try:
        fmt, files = marshal.loads(path.read_bytes())
    except (OSError, ValueError, EOFError, TypeError):
        return None
    return files if fmt == CACHE_FORMAT else None


def _write_cache(path: Path, files: list) -> None:
    """Best effort: a read-only checkout just parses every time."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
        with os.fdopen(fd, "wb") as out:
            out.write(marshal.dumps((CACHE_FORMAT, files)))
        os.replace(tmp, path)
    except OSError:
        pass


def load_cases(files: list[Path], digest: Optional[str] = None) -> list[Case]:
    """Every case of the files, in order; through the cache keyed by the vector-set hash."""
    cached = sum(f.stat().st_size for f in files) >= CACHE_MIN_BYTES
    path = _cache_path(digest or vector_set_hash(files)) if cached else None
    parsed = _read_cache(path) if path else None
    if parsed is None:
        parsed = [_file_cases(f) for f in files]
        if path:
            _write_cache(path, parsed)
    cases: list[Case] = []
    for op, spec, file, rows in parsed:
        for cid, raw, blob, expect in rows:
            cases.append(Case(op, cid, None, file, spec, raw_args=raw, blob=blob, expect_bytes=expect))
    return cases


def vector_set_hash(files: list[Path]) -> str:
    """sha256 over (relative path, bytes) of every file, so a report names the exact vectors."""
    h = hashlib.sha256()
    for f in sorted(files, key=display_path):
        h.update(display_path(f).encode() + b"\0")
        h.update(f.read_bytes() + b"\0")
    return h.hexdigest()
