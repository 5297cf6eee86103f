"""MkDocs hooks for `make site`: every spec section followed by its vectors, as CommonMark's
spec shows its examples (id, description, args, expected outcome, the notes of its flags).

A vector file's `spec` anchor ("spec/clip.md#lb-rule") places its vectors after the heading
that anchor names (the spec's explicit `<a id="lb-rule"></a>`, so links stay stable); each
vector gets its own anchor, `v-<id>`. The home page lists every op with its section and
count, and any vector file whose anchor names no section (the build fails on those).
"""

from __future__ import annotations

import html
import json
import re
from collections import defaultdict
from pathlib import Path

from mkdocs.structure.files import File

from cgspec.cases import case_files, display_path, load_file

ANCHOR = re.compile(r'^<a id="([^"]+)"></a>\s*$')
HEADING = re.compile(r"^#{1,6} ")
LIMIT = 600          # characters of args / expected shown; longer values point to the file
CSS = """
details.cgspec-vectors { margin: .5em 0 1.5em; border-left: 3px solid #8ab; padding-left: .8em; }
details.cgspec-vectors > summary { cursor: pointer; font-weight: 600; }
.cgspec-vector { margin: .6em 0; padding: .3em .5em; background: #f6f8fa; }
.cgspec-vector pre { margin: .2em 0; white-space: pre-wrap; word-break: break-all; font-size: 85%; }
.cgspec-vector .notes { font-size: 90%; color: #444; margin: .2em 0; }
"""

_by_anchor: dict[str, list[tuple[str, dict, dict]]] = defaultdict(list)   # "clip.md#lb-rule" -> (file, doc, case)
_placed: set[str] = set()


def on_config(config):
    _by_anchor.clear()
    _placed.clear()
    for f in case_files():
        doc = load_file(f)
        key = doc.get("spec", "").removeprefix("spec/")
        for case in doc.get("cases", []):
            _by_anchor[key].append((display_path(f), doc, case))
    return config


def _json(v) -> str:
    s = json.dumps(v, separators=(", ", ": "), allow_nan=True)
    return s if len(s) <= LIMIT else s[:LIMIT] + f" … ({len(s)} characters in all)"


def _expected(case: dict) -> str:
    if "expect_error" in case:
        detail = f" ({case['expect_detail']})" if "expect_detail" in case else ""
        return f"error: {case['expect_error']}{detail}"
    out = "expect: " + _json(case.get("expect"))
    for alt in case.get("acceptable", []):
        out += "\nacceptable (tolerant): " + _json(alt)
    return out


def vectors_html(key: str) -> str:
    entries = _by_anchor.get(key, [])
    if not entries:
        return ""
    ops = sorted({doc["op"] for _, doc, _ in entries})
    files = sorted({f for f, _, _ in entries})
    anchor = key.split("#", 1)[1]
    parts = [f'<details class="cgspec-vectors" id="vectors-{html.escape(anchor)}">',
             f"<summary>{len(entries)} vectors of {', '.join(ops)} ({', '.join(files)})</summary>"]
    for file, doc, case in entries:
        notes = doc.get("notes", {})
        flags = "".join(f"<br><code>{html.escape(fl)}</code>: {html.escape(notes.get(fl, ''))}"
                        for fl in case.get("flags", []))
        cid = html.escape(case["id"])
        parts.append(
            f'<div class="cgspec-vector" id="v-{cid}"><a href="#v-{cid}"><code>{cid}</code></a> '
            f"{html.escape(case.get('description', ''))}"
            f"<pre>args: {html.escape(_json(case['args']))}\n{html.escape(_expected(case))}</pre>"
            f'<p class="notes">provenance: {html.escape(str(case.get("provenance", "")))}{flags}</p></div>')
    parts.append("</details>")
    return "\n".join(parts)


def on_page_markdown(markdown, page, config, files):
    src = page.file.src_uri
    out, anchor = [], None
    for line in markdown.split("\n"):
        out.append(line)
        m = ANCHOR.match(line)
        if m:
            anchor = m.group(1)
        elif anchor and HEADING.match(line):
            key = f"{src}#{anchor}"
            block = vectors_html(key)
            if block:
                _placed.add(key)
                out += ["", block, ""]
            anchor = None
        elif line.strip():
            anchor = None
    return "\n".join(out)


def on_files(files, config):
    files.append(File.generated(config, "cgspec-site.css", content=CSS))
    if not files.get_file_from_path("index.md"):
        files.append(File.generated(config, "index.md", content=_index()))
    return files


def _index() -> str:
    rows = []
    for key in sorted(_by_anchor):
        entries = _by_anchor[key]
        op = entries[0][1]["op"]
        page, anchor = key.split("#", 1)
        rows.append(f"| `{op}` | [{key}]({page}#{anchor}) | {len(entries)} |")
    readme = Path(__file__).resolve().parents[2] / "README.md"
    intro = readme.read_text(encoding="utf-8").split("\n## ", 1)[0].split("\n", 1)[1].strip() if readme.exists() else ""
    return "\n".join([
        "# cgspec", "", intro, "",
        "Every section of the spec lists its vectors after its heading (collapsed: click to open);",
        "each vector has its own anchor, `#v-<id>`. Chapters: [numerics](numerics.md), [protocol](protocol.md),",
        "[vector files](cases.md), [clipping](clip.md), [bump mapping](bump.md), [texture mapping](texture.md),",
        "[PPM](ppm.md), [grading](grading.md).", "",
        "| op | section | vectors |", "|---|---|---|", *rows, ""])


def on_post_build(config):
    unplaced = sorted(set(_by_anchor) - _placed)
    if unplaced:
        raise SystemExit(f"vector files whose spec anchor names no section: {', '.join(unplaced)}")
