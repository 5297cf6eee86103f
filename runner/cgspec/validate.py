"""`cgspec validate`: every vector file against the schema and the op catalogue."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from jsonschema import Draft202012Validator
from referencing import Registry, Resource

from .cases import display_path, load_file
from .catalogue import Catalogue, catalogue
from .compare import TOLERANT_RULES
from .paths import SPEC

TYPES_ID = "https://cgspec.invalid/schema/types.schema.json"


@dataclass
class Problem:
    file: str
    where: str
    message: str

    def __str__(self) -> str:
        return f"{self.file}: {self.where}: {self.message}" if self.where else f"{self.file}: {self.message}"


def schema(name: str) -> dict[str, Any]:
    """spec/schema/<name>."""
    return json.loads((SPEC / "schema" / name).read_text(encoding="utf-8"))


def schema_registry() -> Registry:
    """The vector-file and type schemas, by their $id, for $refs between them."""
    return Registry().with_resources([(s["$id"], Resource.from_contents(s))
                                      for s in (schema("cases.schema.json"), schema("types.schema.json"))])


def type_validator(name: str) -> Draft202012Validator:
    """A validator of one type of spec/schema/types.schema.json (`point`, `image`, …)."""
    return Draft202012Validator({"$ref": f"{TYPES_ID}#/$defs/{name}"}, registry=schema_registry())


def type_schema(node: dict[str, Any], result: bool) -> dict[str, Any]:
    """JSON Schema of a catalogue type node; results must be finite, args may be any double."""
    t = node.get("type")
    ref = lambda name: {"$ref": f"{TYPES_ID}#/$defs/{name}"}  # noqa: E731
    num = ref("finite") if result else ref("number")
    if t == "number":
        s: dict[str, Any] = num
    elif t in ("point", "vec3"):
        n = 2 if t == "point" else 3
        s = {"type": "array", "items": num, "minItems": n, "maxItems": n}
    elif t == "string" and "enum" in node:
        s = {"enum": list(node["enum"])}
    elif t == "array":
        s = {"type": "array", "items": type_schema(node.get("items", {}), result)}
        if "length" in node:
            s["minItems"] = s["maxItems"] = node["length"]
    elif t == "object":
        # subset rule: an expected object may give any of its fields, and no others
        s = {"type": "object", "additionalProperties": False,
             "properties": {k: type_schema(v, result) for k, v in node.get("fields", {}).items()}}
    elif t in ("int", "bool", "string", "base64", "window", "image"):
        s = ref(t)
    else:
        s = {}
    if node.get("nullable"):
        s = {"anyOf": [s, {"type": "null"}]}
    return s


def args_schema(op_args: dict[str, Any]) -> dict[str, Any]:
    return {"type": "object", "required": [k for k, v in op_args.items() if not v.get("optional")],
            "properties": {k: type_schema(v, result=False) for k, v in op_args.items()}}


@lru_cache(maxsize=None)
def _anchors(chapter: str) -> frozenset[str]:
    """The `<a id="…">` anchors of a spec chapter (spec/bump.md)."""
    path = SPEC.parent / chapter
    text = path.read_text(encoding="utf-8") if path.is_file() else ""
    return frozenset(re.findall(r'<a id="([^"]+)"></a>', text))


def validate_files(files: list[Path], cat: Catalogue | None = None) -> tuple[list[Problem], int]:
    """(problems, number of cases checked)."""
    cat = cat or catalogue()
    registry = schema_registry()
    file_validator = Draft202012Validator(schema("cases.schema.json"), registry=registry)
    problems: list[Problem] = []
    seen: dict[str, str] = {}
    n = 0
    for f in files:
        name = display_path(f)
        try:
            doc = load_file(f)
        except (ValueError, UnicodeDecodeError) as e:
            problems.append(Problem(name, "", f"not JSON: {e}"))
            continue
        errs = sorted(file_validator.iter_errors(doc), key=lambda e: list(e.path))
        for e in errs[:20]:
            problems.append(Problem(name, "/".join(str(p) for p in e.path), e.message[:300]))
        if errs:
            continue
        op = cat.ops.get(doc["op"])
        if op is None:
            problems.append(Problem(name, "op", f"{doc['op']!r} is not in the op catalogue"))
            continue
        rule = op.result.get("tolerant_rule")
        if rule is not None and rule not in TOLERANT_RULES:
            problems.append(Problem(name, "op", f"{op.name} declares an unknown tolerant_rule {rule!r}"))
        if doc["spec"].split("#")[0] != op.spec.split("#")[0]:
            problems.append(Problem(name, "spec", f"{doc['spec']} is not the op's chapter ({op.spec})"))
        if "case_count" in doc and doc["case_count"] != len(doc["cases"]):
            problems.append(Problem(name, "case_count", f"the header says {doc['case_count']} cases, "
                                                        f"the file holds {len(doc['cases'])}"))
        expect_v = Draft202012Validator(type_schema(op.result, result=True), registry=registry)
        args_v = Draft202012Validator(args_schema(op.args), registry=registry)
        notes = doc.get("notes", {})
        for c in doc["cases"]:
            n += 1
            where = c["id"]
            if c["id"] in seen:
                problems.append(Problem(name, where, f"id already used in {seen[c['id']]}"))
            seen[c["id"]] = name
            if "spec" in c:
                chapter, _, anchor = c["spec"].partition("#")
                if chapter != op.spec.split("#")[0]:
                    problems.append(Problem(name, where, f"spec {c['spec']} is not in the op's chapter ({op.spec})"))
                elif anchor not in _anchors(chapter):
                    problems.append(Problem(name, where, f"spec {c['spec']}: no such anchor in {chapter}"))
            for flag in c.get("flags", []):
                if flag not in notes:
                    problems.append(Problem(name, where, f"flag {flag!r} has no entry in notes"))
            if "expect" in c:
                for e in list(args_v.iter_errors(c["args"]))[:3]:
                    problems.append(Problem(name, where, f"args: {e.message[:200]}"))
                for key, values in (("expect", [c["expect"]]), ("acceptable", c.get("acceptable", []))):
                    for v in values:
                        for e in list(expect_v.iter_errors(v))[:3]:
                            problems.append(Problem(name, where, f"{key}: {e.message[:200]}"))
            else:
                if c["expect_error"] not in op.errors:
                    problems.append(Problem(name, where, f"{op.name} never raises {c['expect_error']!r} "
                                                         f"(catalogue: {', '.join(op.errors)})"))
                if "expect_detail" in c and c["expect_detail"] not in cat.malformed_details:
                    problems.append(Problem(name, where, f"unknown malformed detail {c['expect_detail']!r}"))
    return problems, n
