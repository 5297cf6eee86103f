"""`cgspec scaffold`: a student starter kit in Python, C++, Rust or Java (spec/grading.md#starter-kits).

The protocol driver is written (templates/LANG, op-independent) and one function per op of
the catalogue is generated with the spec's argument names and types, returning
unsupported; the dispatch from op name to function is generated too, so the kit follows
the catalogue as ops are added.
"""

from __future__ import annotations

import json
import keyword
import re
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

from ..catalogue import Catalogue, Op, catalogue

TEMPLATES = Path(__file__).parent / "templates"
LANGS = ("python", "cpp", "rust", "java")


@dataclass(frozen=True)
class Kit:
    lang: str
    build: Optional[str]        # run in the kit's folder
    command: str                # the program, run in the kit's folder
    edit: str                   # the file with the stubs
    apt: tuple[str, ...]        # Debian/Ubuntu packages to build and run it


JAVA_RUN = ("java -Xmx256m -Xss8m -XX:+UseSerialGC -XX:TieredStopAtLevel=1 -XX:ReservedCodeCacheSize=64m "
            "-XX:CompressedClassSpaceSize=64m -XX:MaxMetaspaceSize=128m "
            "-cp 'target/classes:target/lib/*' cgspec.student.Main")

KITS = {
    "python": Kit("python", None, "python3 driver.py", "ops.py", ("python3",)),
    "cpp": Kit("cpp", "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build",
               "./build/student-driver", "src/ops.cpp", ("cmake", "make", "g++", "nlohmann-json3-dev")),
    "rust": Kit("rust", "cargo build --release --quiet", "./target/release/student-driver", "src/ops.rs",
                ("cargo",)),
    "java": Kit("java", "mvn -q -B package", JAVA_RUN, "src/main/java/cgspec/student/Ops.java",
                ("default-jdk-headless", "maven")),
}

CPP_RESERVED = {"and", "auto", "bool", "break", "case", "char", "class", "const", "default", "delete", "do",
                "double", "else", "enum", "float", "for", "int", "long", "new", "not", "or", "register",
                "return", "short", "signed", "static", "struct", "switch", "template", "this", "union", "using",
                "virtual", "void", "while", "xor", "json"}
RUST_RESERVED = {"as", "break", "const", "crate", "else", "enum", "fn", "for", "if", "impl", "in", "let", "loop",
                 "match", "mod", "move", "mut", "pub", "ref", "return", "self", "static", "struct", "super",
                 "trait", "type", "unsafe", "use", "where", "while", "box", "yield"}
JAVA_RESERVED = {"abstract", "boolean", "byte", "case", "char", "class", "default", "double", "final", "float",
                 "int", "long", "new", "package", "private", "public", "return", "short", "static", "switch",
                 "this", "var", "void", "record"}


def ident(name: str, reserved: set[str]) -> str:
    s = re.sub(r"\W", "_", name)
    return s + "_" if s in reserved or keyword.iskeyword(s) else s


def snake(op: str) -> str:
    return re.sub(r"\W", "_", op)


def camel(op: str) -> str:
    parts = re.split(r"[._]", op)
    return parts[0] + "".join(p[:1].upper() + p[1:] for p in parts[1:])


# --- describing types ----------------------------------------------------------------------

def describe(node: dict[str, Any]) -> str:
    """A catalogue type node in words, e.g. {accepted: bool, p0: point | null}."""
    t = node.get("type", "any")
    if t == "string" and "enum" in node:
        s = " | ".join(json.dumps(e) for e in node["enum"])
    elif t == "array":
        n = f"{node['length']} × " if "length" in node else ""
        s = f"[{n}{describe(node.get('items', {}))}]"
    elif t == "object":
        fields = node.get("fields", {})
        s = "{" + ", ".join(f"{k}: {describe(v)}" for k, v in fields.items()) + "}" if fields else "object"
    else:
        s = t
    if node.get("nullable"):
        s += " | null"
    return s


def kind(node: dict[str, Any]) -> str:
    """The decoder kind of an argument type node."""
    t = node.get("type")
    if node.get("nullable"):
        return "json"
    if t in ("number", "int", "bool", "point", "vec3", "window", "image", "object"):
        return t
    if t in ("string", "base64"):
        return "string"
    return "json"


PY_TYPES = {"number": "float", "int": "int", "bool": "bool", "string": "str", "point": "Point", "vec3": "Vec3",
            "window": "Window", "image": "Image", "object": "dict", "json": "Any"}
CPP_TYPES = {"number": "double", "int": "int64_t", "bool": "bool", "string": "const std::string&",
             "point": "const Point&", "vec3": "const Vec3&", "window": "const Window&", "image": "const Image&",
             "object": "const json&", "json": "const json&"}
RUST_TYPES = {"number": "f64", "int": "i64", "bool": "bool", "string": "String", "point": "Point", "vec3": "Vec3",
              "window": "Window", "image": "Image", "object": "Value", "json": "Value"}
JAVA_TYPES = {"number": "double", "int": "long", "bool": "boolean", "string": "String", "point": "Point",
              "vec3": "Vec3", "window": "Window", "image": "Image", "object": "JsonNode", "json": "JsonNode"}


def _doc_lines(op: Op) -> list[str]:
    lines = [f"{op.name} — {op.spec}", ""]
    if op.summary:
        lines += _wrap(op.summary, 88) + [""]
    lines.append("Arguments:")
    for name, node in op.args.items():
        lines.append(f"  {name}: {describe(node)}")
    lines.append(f"Returns: {describe(op.result)}")
    if op.errors:
        lines.append(f"Errors: {', '.join(op.errors)}")
    return lines


def _wrap(text: str, width: int) -> list[str]:
    out, line = [], ""
    for word in text.split():
        if line and len(line) + 1 + len(word) > width:
            out.append(line)
            line = word
        else:
            line = f"{line} {word}" if line else word
    if line:
        out.append(line)
    return out


def _ops(cat: Catalogue) -> list[Op]:
    return [cat.ops[n] for n in sorted(cat.ops)]


# placeholder arguments, to ask a function whether it is still a stub (see the drivers)
def _first(node: dict[str, Any]) -> str:
    return json.dumps(node["enum"][0]) if node.get("enum") else '""'


CPP_PLACEHOLDER = {"number": lambda t: "0.0", "int": lambda t: "int64_t{1}", "bool": lambda t: "false",
                   "string": lambda t: f"std::string({_first(t)})", "point": lambda t: "Point{0.0, 0.0}",
                   "vec3": lambda t: "Vec3{0.0, 0.0, 1.0}", "window": lambda t: "Window{0.0, 0.0, 1.0, 1.0}",
                   "image": lambda t: "Image{1, 1, 1, 255, {0}}", "object": lambda t: "json::object()",
                   "json": lambda t: "json()"}
RUST_PLACEHOLDER = {"number": lambda t: "0.0", "int": lambda t: "1", "bool": lambda t: "false",
                    "string": lambda t: f"String::from({_first(t)})", "point": lambda t: "[0.0, 0.0]",
                    "vec3": lambda t: "[0.0, 0.0, 1.0]",
                    "window": lambda t: "Window { xmin: 0.0, ymin: 0.0, xmax: 1.0, ymax: 1.0 }",
                    "image": lambda t: "Image { width: 1, height: 1, channels: 1, maxval: 255, pixels: vec![0] }",
                    "object": lambda t: "json!({})", "json": lambda t: "Value::Null"}
JAVA_PLACEHOLDER = {"number": lambda t: "0.0", "int": lambda t: "1L", "bool": lambda t: "false",
                    "string": lambda t: _first(t), "point": lambda t: "new Point(0.0, 0.0)",
                    "vec3": lambda t: "new Vec3(0.0, 0.0, 1.0)", "window": lambda t: "new Window(0.0, 0.0, 1.0, 1.0)",
                    "image": lambda t: "new Image(1, 1, 1, 255, new long[] {0})",
                    "object": lambda t: "CgTypes.object()", "json": lambda t: "CgTypes.JSON.nullNode()"}


def _placeholders(op: Op, table: dict[str, Any]) -> str:
    return ", ".join(table[kind(t)](t) for t in op.args.values())


# --- Python ------------------------------------------------------------------------------

def python_files(cat: Catalogue) -> dict[str, str]:
    table, stubs = [], []
    for op in _ops(cat):
        fn = snake(op.name)
        table.append(f"    {op.name!r}: (ops.{fn}, {op.args!r}),")
        params = ", ".join(f"{ident(n, set())}: {PY_TYPES[kind(t)]}" for n, t in op.args.items())
        doc = "\n    ".join(_doc_lines(op)).rstrip()
        stubs.append(f'def {fn}({params}) -> Any:\n    """{doc}\n    """\n    raise Unsupported("{op.name}")\n')
    driver = (TEMPLATES / "python" / "driver.py.tmpl").read_text()
    driver = driver.replace("@@OPS_TABLE@@", "\n".join(table)).replace("@@CATALOGUE_VERSION@@", cat.version)
    ops = ('"""Your implementation: one function per op of the cgspec catalogue. Edit this file.\n\n'
           "Each function gets the op's arguments already decoded (see cgtypes.py) and returns the\n"
           "result as plain Python values: float, int, bool, str, None, tuples/lists, dicts. Raise\n"
           "SpecError(code, message) for the errors the spec defines; leave `raise Unsupported(...)` in the\n"
           'ops you have not done yet.\n"""\n\n'
           "from typing import Any\n\n"
           "from cgtypes import Image, Point, SpecError, Unsupported, Vec3, Window  # noqa: F401\n\n\n"
           + "\n\n".join(stubs))
    return {"driver.py": driver, "ops.py": ops, "cgtypes.py": (TEMPLATES / "python" / "cgtypes.py.tmpl").read_text(),
            ".gitignore": (TEMPLATES / "python" / "gitignore").read_text()}


# --- C++ ---------------------------------------------------------------------------------

def _cpp_decode(name: str, node: dict[str, Any]) -> str:
    k = kind(node)
    if k == "string":
        allowed = ", ".join(json.dumps(e) for e in node.get("enum", []))
        call = f'as_string(a, "{name}", {{{allowed}}})'
        if node.get("optional"):         # absent: the catalogue's default (spec/numerics.md)
            return f'(a.contains("{name}") ? {call} : std::string({json.dumps(node["default"])}))'
        return call
    return {"number": "as_number", "int": "as_int", "bool": "as_bool", "point": "as_point", "vec3": "as_vec3",
            "window": "as_window", "image": "as_image", "object": "as_object",
            "json": "as_json"}[k] + f'(a, "{name}")'


def cpp_files(cat: Catalogue) -> dict[str, str]:
    decls, stubs, dispatch, names, probe = [], [], [], [], []
    for op in _ops(cat):
        fn = snake(op.name)
        probe.append(f'    if (op == "{op.name}") return {fn}({_placeholders(op, CPP_PLACEHOLDER)});')
        params = ", ".join(f"{CPP_TYPES[kind(t)]} {ident(n, CPP_RESERVED)}" for n, t in op.args.items())
        doc = "\n".join(f"// {l}".rstrip() for l in _doc_lines(op))
        decls.append(f"{doc}\njson {fn}({params});\n")
        stubs.append(f"// {op.name} — {op.spec}\njson {fn}({params}) {{\n    throw Unsupported(\"{op.name}\");\n}}\n")
        args = ", ".join(_cpp_decode(n, t) for n, t in op.args.items())
        dispatch.append(f'    if (op == "{op.name}") return {fn}({args});')
        names.append(f'    "{op.name}",')
    header = ("// Your functions, one per op of the cgspec catalogue (generated; see ops.cpp). Do not edit.\n"
              "#pragma once\n\n#include \"cgtypes.hpp\"\n\n" + "\n".join(decls))
    ops = ("// Your implementation: one function per op of the cgspec catalogue. Edit this file.\n//\n"
           "// Each function gets the op's arguments already decoded (see cgtypes.hpp) and returns the\n"
           "// result as a JSON value: json(int), num(double), point(p), vec3(v), json::array(...),\n"
           "// json::object({...}). Throw SpecError(code, message) for the errors the spec defines; leave\n"
           "// `throw Unsupported(...)` in the ops you have not done yet. The comments in ops.hpp give each\n"
           "// op's arguments, result and spec section.\n"
           "#include \"ops.hpp\"\n\n" + "\n".join(stubs))
    driver = ((TEMPLATES / "cpp" / "src" / "driver.cpp").read_text()
              .replace("@@OPS_LIST@@", "\n".join(names)).replace("@@DISPATCH@@", "\n".join(dispatch))
              .replace("@@PROBE@@", "\n".join(probe))
              .replace("@@CATALOGUE_VERSION@@", cat.version))
    return {"CMakeLists.txt": (TEMPLATES / "cpp" / "CMakeLists.txt").read_text(), "src/driver.cpp": driver,
            "src/cgtypes.hpp": (TEMPLATES / "cpp" / "src" / "cgtypes.hpp").read_text(), "src/ops.hpp": header,
            "src/ops.cpp": ops, ".gitignore": (TEMPLATES / "cpp" / "gitignore").read_text()}


# --- Rust --------------------------------------------------------------------------------

def _rust_decode(name: str, node: dict[str, Any]) -> str:
    k = kind(node)
    if k == "string":
        allowed = ", ".join(json.dumps(e) for e in node.get("enum", []))
        call = f'as_string(a, "{name}", &[{allowed}])?'
        if node.get("optional"):         # absent: the catalogue's default (spec/numerics.md)
            return f'if a.get("{name}").is_some() {{ {call} }} else {{ {json.dumps(node["default"])}.to_string() }}'
        return call
    return {"number": "as_number", "int": "as_int", "bool": "as_bool", "point": "as_point", "vec3": "as_vec3",
            "window": "as_window", "image": "as_image", "object": "as_object",
            "json": "as_json"}[k] + f'(a, "{name}")?'


def rust_files(cat: Catalogue) -> dict[str, str]:
    stubs, dispatch, names, probe = [], [], [], []
    for op in _ops(cat):
        fn = snake(op.name)
        probe.append(f'        "{op.name}" => ops::{fn}({_placeholders(op, RUST_PLACEHOLDER)}),')
        params = ", ".join(f"{ident(n, RUST_RESERVED)}: {RUST_TYPES[kind(t)]}" for n, t in op.args.items())
        doc = "\n".join(f"/// {l}".rstrip() for l in _doc_lines(op))
        stubs.append(f"{doc}\npub fn {fn}({params}) -> Result<Value, Error> {{\n"
                     f"    Err(Error::unsupported(\"{op.name}\"))\n}}\n")
        args = ", ".join(_rust_decode(n, t) for n, t in op.args.items())
        dispatch.append(f'            "{op.name}" => ops::{fn}({args}),')
        names.append(f'    "{op.name}",')
    ops = ("//! Your implementation: one function per op of the cgspec catalogue. Edit this file.\n//!\n"
           "//! Each function gets the op's arguments already decoded (see cgtypes.rs) and returns the\n"
           "//! result as a JSON value: json!(3), num(x), point(p), vec3(v), json!({\"accepted\": true, ...}).\n"
           "//! Return Err(Error::spec(code, message)) for the errors the spec defines; leave\n"
           "//! `Err(Error::unsupported(...))` in the ops you have not done yet.\n"
           "#![allow(unused_variables, unused_imports)]\n\n"
           "use crate::cgtypes::{json, num, point, vec3, Error, Image, Point, Value, Vec3, Window};\n\n"
           + "\n".join(stubs))
    main = ((TEMPLATES / "rust" / "src" / "main.rs").read_text()
            .replace("@@OPS_LIST@@", "\n".join(names)).replace("@@DISPATCH@@", "\n".join(dispatch))
            .replace("@@PROBE@@", "\n".join(probe))
            .replace("@@CATALOGUE_VERSION@@", cat.version))
    return {"Cargo.toml": (TEMPLATES / "rust" / "Cargo.toml").read_text(), "src/main.rs": main,
            "src/cgtypes.rs": (TEMPLATES / "rust" / "src" / "cgtypes.rs").read_text(), "src/ops.rs": ops,
            ".gitignore": (TEMPLATES / "rust" / "gitignore").read_text()}


# --- Java --------------------------------------------------------------------------------

def _java_decode(name: str, node: dict[str, Any]) -> str:
    k = kind(node)
    if k == "string":
        allowed = ", ".join(json.dumps(e) for e in node.get("enum", []))
        call = f'asString(a, "{name}", Set.of({allowed}))'
        if node.get("optional"):         # absent: the catalogue's default (spec/numerics.md)
            return f'(a.has("{name}") ? {call} : {json.dumps(node["default"])})'
        return call
    return {"number": "asNumber", "int": "asInt", "bool": "asBool", "point": "asPoint", "vec3": "asVec3",
            "window": "asWindow", "image": "asImage", "object": "asObject", "json": "asJson"}[k] + f'(a, "{name}")'


def java_files(cat: Catalogue) -> dict[str, str]:
    stubs, dispatch, names, probe = [], [], [], []
    for op in _ops(cat):
        fn = camel(op.name)
        probe.append(f'            case "{op.name}": return Ops.{fn}({_placeholders(op, JAVA_PLACEHOLDER)});')
        params = ", ".join(f"{JAVA_TYPES[kind(t)]} {ident(camel(n), JAVA_RESERVED)}" for n, t in op.args.items())
        doc = "\n".join(f"     * {l}".rstrip() for l in _doc_lines(op))
        stubs.append(f"    /**\n{doc}\n     */\n    public static JsonNode {fn}({params}) {{\n"
                     f"        throw new Unsupported(\"{op.name}\");\n    }}\n")
        args = ", ".join(_java_decode(n, t) for n, t in op.args.items())
        dispatch.append(f'            case "{op.name}": return Ops.{fn}({args});')
        names.append(f'        "{op.name}",')
    ops = ("// Your implementation: one method per op of the cgspec catalogue. Edit this file.\n//\n"
           "// Each method gets the op's arguments already decoded (see CgTypes.java) and returns the\n"
           "// result as a JSON value (Jackson's JsonNode): integer(3), num(x), point(p), vec3(v), text(s),\n"
           "// object().put(...), array().add(...). Throw new SpecError(code, message) for the errors the\n"
           "// spec defines; leave `throw new Unsupported(...)` in the ops you have not done yet.\n"
           "package cgspec.student;\n\n"
           "import static cgspec.student.CgTypes.*;\n\n"
           "import com.fasterxml.jackson.databind.JsonNode;\n\n"
           "public final class Ops {\n    private Ops() {}\n\n" + "\n".join(stubs) + "}\n")
    main = ((TEMPLATES / "java" / "src/main/java/cgspec/student/Main.java").read_text()
            .replace("@@OPS_LIST@@", "\n".join(names)).replace("@@DISPATCH@@", "\n".join(dispatch))
            .replace("@@PROBE@@", "\n".join(probe))
            .replace("@@CATALOGUE_VERSION@@", cat.version))
    base = "src/main/java/cgspec/student/"
    return {"pom.xml": (TEMPLATES / "java" / "pom.xml").read_text(), base + "Main.java": main,
            base + "CgTypes.java": (TEMPLATES / "java" / base / "CgTypes.java").read_text(), base + "Ops.java": ops,
            ".gitignore": (TEMPLATES / "java" / "gitignore").read_text()}


# --- README ------------------------------------------------------------------------------

def readme(lang: str, cat: Catalogue) -> str:
    kit = KITS[lang]
    fname = camel if lang == "java" else snake
    rows = "\n".join(f"| `{fname(op.name)}` | `{op.name}` | [{op.spec}]({op.spec}) | {op.summary.split('. ')[0][:110]} |"
                     for op in _ops(cat))
    build = f"```sh\n{kit.build}\n```" if kit.build else "Nothing to build: Python runs as it is."
    deps = {"python": "Python 3.8 or newer; nothing else.",
            "cpp": "CMake ≥ 3.16, a C++17 compiler and nlohmann-json "
                   "(Debian/Ubuntu: `apt install cmake g++ nlohmann-json3-dev`).",
            "rust": "Rust (cargo); the one dependency, serde_json, comes from crates.io on the first build.",
            "java": "JDK 17 and Maven; the one dependency, jackson-databind, comes from Maven Central on the "
                    "first build."}[lang]
    return f"""# cgspec starter kit ({lang})

Your implementation of the lecture's algorithms, checked against the cgspec vectors.
Everything that speaks the protocol (spec/protocol.md) is written: **you only fill in the
functions in `{kit.edit}`**, one per op. Each starts out answering `unsupported`; the
runner scores an op as soon as its function returns results.

Generated from the op catalogue {cat.version} by `cgspec scaffold --lang {lang}`.

## Build and run

Needs: {deps}

{build}

The program is `{kit.command}`: it reads protocol messages on stdin and answers on stdout,
so print your debugging output to stderr — it is shown with the vector that was being
answered.

## Check it

From the cgspec checkout (its `.venv/bin/cgspec`), with this folder as the working folder
or the command's path adjusted:

```sh
cgspec run --impl mine='{kit.command}'                       # every vector
cgspec run --impl mine='{kit.command}' --op 'clip.*'         # one area
cgspec run --impl mine='{kit.command}' --op clip.outcode --max-failures 5
cgspec grade . --impl mine='{kit.command}'{f" --build '{kit.build}'" if kit.build else ""} --format text   # as the grader scores it
```

Each failing vector shows its id, the arguments, expected vs. your answer field by field
(with the distance in ULPs for numbers), and the spec section it checks.

## The functions

Arguments arrive decoded (a missing or mistyped argument or an unknown enum value is
answered `invalid_argument` by the driver before your function runs). What is left to you
is what the spec says: the algorithm, and the errors it defines (a non-finite coordinate,
an inverted window, …) — signal those as the comments in `{kit.edit}` show.

| function | op | spec section | what it computes |
|---|---|---|---|
{rows}
"""


GENERATORS = {"python": python_files, "cpp": cpp_files, "rust": rust_files, "java": java_files}


def files(lang: str, cat: Optional[Catalogue] = None) -> dict[str, str]:
    if lang not in GENERATORS:
        raise ValueError(f"no starter kit for {lang!r} (one of {', '.join(LANGS)})")
    cat = cat or catalogue()
    out = GENERATORS[lang](cat)
    out["README.md"] = readme(lang, cat)
    from ..native import native_test_files      # the vectors in pytest / ctest / cargo test
    out.update(native_test_files(lang))
    return out


def scaffold(lang: str, target: Path, force: bool = False, cat: Optional[Catalogue] = None) -> Path:
    """Write the kit into `target` (new or empty, unless force)."""
    target = Path(target)
    if target.exists() and any(target.iterdir()) and not force:
        raise FileExistsError(f"{target} is not empty (use --force to write into it)")
    for rel, text in files(lang, cat).items():
        p = target / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text, encoding="utf-8")
    return target


def copy_kit(lang: str, target: Path) -> Path:
    """The kit in a fresh folder (tests, the autograder)."""
    if target.exists():
        shutil.rmtree(target)
    return scaffold(lang, target)
