"""Rubrics (spec/grading.md#rubric): TOML or JSON, validated against spec/schema/rubric.schema.json.

A rubric is a list of items; an item selects vectors (an op, optionally flags and id globs)
and gives them points, a Gradescope visibility and how much a failure shows. Each vector
counts towards the first item, in rubric order, that selects it.
"""

from __future__ import annotations

import fnmatch
import hashlib
import json
try:
    import tomllib
except ImportError:             # Python 3.10 (e.g. Gradescope's Ubuntu 22.04 image)
    import tomli as tomllib  # type: ignore[no-redef]
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Optional

from jsonschema import Draft202012Validator

from ..cases import Case
from ..catalogue import Catalogue, catalogue
from ..paths import SPEC

VISIBILITIES = ("visible", "hidden", "after_due_date", "after_published")
VISIBILITY_RANK = {"visible": 0, "after_due_date": 1, "after_published": 2, "hidden": 3}   # later shows less
SHOWS = ("diff", "answer", "none")
DEFAULT_POINTS = 10.0
DEFAULT_MAX_FAILURES_SHOWN = 10


class RubricError(ValueError):
    """A rubric that does not validate, or names ops the catalogue does not have."""


@dataclass
class Item:
    op: str
    name: str
    points: float
    visibility: str = "visible"
    show: str = "diff"
    flags: tuple[str, ...] = ()
    ids: tuple[str, ...] = ()
    tags: tuple[str, ...] = ()

    def selects(self, case: Case) -> bool:
        if case.op != self.op:
            return False
        if self.flags and not set(self.flags) & set(case.data.get("flags", ())):
            return False
        if self.ids and not any(fnmatch.fnmatchcase(case.id, g) for g in self.ids):
            return False
        return True

    def as_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"op": self.op, "name": self.name, "points": self.points,
                             "visibility": self.visibility, "show": self.show}
        for key in ("flags", "ids", "tags"):
            if getattr(self, key):
                d[key] = list(getattr(self, key))
        return d


@dataclass
class Rubric:
    title: str
    level: str
    items: list[Item]
    total: Optional[float] = None
    max_failures_shown: int = DEFAULT_MAX_FAILURES_SHOWN
    visibility: Optional[str] = None
    stdout_visibility: Optional[str] = None
    source: str = "default rubric (every op of the catalogue)"
    sha256: str = ""
    warnings: list[str] = field(default_factory=list)

    def visibility_of(self, item: Item) -> str:
        """The item's visibility under the rubric's own: never more visible than the whole result."""
        return max(item.visibility, self.visibility or "visible", key=VISIBILITY_RANK.__getitem__)

    def shows_now(self, item: Item) -> bool:
        """Does a student see this item's failing vectors as soon as it is graded?"""
        return self.visibility_of(item) == "visible" and item.show != "none"

    def assign(self, cases: list[Case]) -> tuple[dict[int, list[Case]], list[Case]]:
        """Each case to the first item selecting it: ({item index: cases}, cases no item selects)."""
        by_item: dict[int, list[Case]] = {i: [] for i in range(len(self.items))}
        by_op: dict[str, list[int]] = {}
        for i, item in enumerate(self.items):
            by_op.setdefault(item.op, []).append(i)
        ungraded = []
        for c in cases:
            for i in by_op.get(c.op, ()):
                if self.items[i].selects(c):
                    by_item[i].append(c)
                    break
            else:
                ungraded.append(c)
        return by_item, ungraded

    def as_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"title": self.title, "level": self.level, "source": self.source,
                             "sha256": self.sha256, "max_failures_shown": self.max_failures_shown,
                             "items": [i.as_dict() for i in self.items]}
        if self.total is not None:
            d["total"] = self.total
        return d


@lru_cache(maxsize=1)
def schema() -> dict[str, Any]:
    return json.loads((SPEC / "schema" / "rubric.schema.json").read_text(encoding="utf-8"))


def parse_text(text: str, name: str) -> dict[str, Any]:
    """A rubric document from TOML or JSON text (by extension; else tried in that order)."""
    if name.endswith(".json"):
        try:
            return json.loads(text)
        except ValueError as e:
            raise RubricError(f"{name}: not JSON: {e}") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        if name.endswith(".toml"):
            raise RubricError(f"{name}: not TOML: {e}") from None
        try:
            return json.loads(text)
        except ValueError:
            raise RubricError(f"{name}: neither TOML ({e}) nor JSON") from None


def validate_doc(doc: Any, name: str) -> None:
    errors = sorted(Draft202012Validator(schema()).iter_errors(doc), key=lambda e: list(e.path))
    if errors:
        lines = [f"  {'/'.join(str(p) for p in e.path) or '(top)'}: {e.message}" for e in errors[:20]]
        raise RubricError(f"{name}: the rubric does not match spec/schema/rubric.schema.json:\n" + "\n".join(lines))


def build(doc: dict[str, Any], cat: Optional[Catalogue] = None, source: str = "", sha256: str = "") -> Rubric:
    """A Rubric from a validated document: globs expanded, unlisted ops added if asked."""
    cat = cat or catalogue()
    defaults = doc.get("defaults", {})
    d_points = float(defaults.get("points", DEFAULT_POINTS))
    d_vis = defaults.get("visibility", "visible")
    d_show = defaults.get("show", "diff")
    items: list[Item] = []
    named: set[str] = set()
    for n, it in enumerate(doc.get("items", [])):
        ops = sorted(o for o in cat.ops if fnmatch.fnmatchcase(o, it["op"]))
        if not ops:
            raise RubricError(f"{source or 'rubric'}: items[{n}]: op {it['op']!r} matches no op of the catalogue "
                              f"({', '.join(sorted(cat.ops))})")
        for op in ops:
            flags = tuple(it.get("flags", ()))
            name = it.get("name") or (op + (f" [{', '.join(flags)}]" if flags else ""))
            if it.get("name") and len(ops) > 1:
                name = f"{it['name']}: {op}"
            items.append(Item(op, name, float(it.get("points", d_points)), it.get("visibility", d_vis),
                              it.get("show", d_show), flags, tuple(it.get("ids", ())), tuple(it.get("tags", ()))))
            named.add(op)
    if doc.get("include_unlisted", not doc.get("items")):
        for op in sorted(cat.ops):
            if op not in named:
                items.append(Item(op, op, d_points, d_vis, d_show))
    return Rubric(doc.get("title", "cgspec"), doc.get("level", "strict"), items, doc.get("total"),
                  int(doc.get("max_failures_shown", DEFAULT_MAX_FAILURES_SHOWN)), doc.get("visibility"),
                  doc.get("stdout_visibility"), source or "rubric", sha256)


def load(path: Optional[str | Path] = None, cat: Optional[Catalogue] = None) -> Rubric:
    """The rubric in a TOML or JSON file, or the default rubric (every op, 10 points each)."""
    if path is None:
        return default_rubric(cat)
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as e:
        raise RubricError(f"cannot read rubric {p}: {e}") from None
    doc = parse_text(raw.decode("utf-8"), p.name)
    validate_doc(doc, p.name)
    return build(doc, cat, str(p), hashlib.sha256(raw).hexdigest())


def default_doc() -> dict[str, Any]:
    return {"title": "cgspec default rubric", "level": "strict",
            "defaults": {"points": DEFAULT_POINTS, "visibility": "visible", "show": "diff"},
            "include_unlisted": True, "items": []}


def default_rubric(cat: Optional[Catalogue] = None) -> Rubric:
    doc = default_doc()
    raw = json.dumps(doc, sort_keys=True).encode()
    return build(doc, cat, "default rubric (every op of the catalogue, 10 points each)",
                 hashlib.sha256(raw).hexdigest())


def to_toml(r: Rubric) -> str:
    """The rubric written out as TOML, every item listed (a grader's starting point)."""
    def q(s: str) -> str:
        return json.dumps(s, ensure_ascii=False)
    lines = ["# cgspec rubric (spec/grading.md#rubric); validate with: cgspec rubric --check FILE",
             f"title = {q(r.title)}", f"level = {q(r.level)}"]
    if r.total is not None:
        lines.append(f"total = {r.total:g}")
    lines += [f"max_failures_shown = {r.max_failures_shown}", "",
              "[defaults]", "points = 10.0", 'visibility = "visible"', 'show = "diff"', ""]
    for it in r.items:
        lines.append("[[items]]")
        lines.append(f"op = {q(it.op)}")
        if it.name != it.op:
            lines.append(f"name = {q(it.name)}")
        for key in ("flags", "ids", "tags"):
            if getattr(it, key):
                lines.append(f"{key} = [{', '.join(q(x) for x in getattr(it, key))}]")
        lines += [f"points = {it.points:g}", f"visibility = {q(it.visibility)}", f"show = {q(it.show)}", ""]
    return "\n".join(lines)
