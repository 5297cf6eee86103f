"""`make peers`: run the vectors on popular libraries through small adapters and write docs/peers.md.

Each peer is judged on what its library can answer: a clipping library gives the clipped
segment, so its expectations are cut down to {accepted, p0, p1} (not the steps or t values of
the lecture's algorithms); a PPM reader cannot know the spec's malformed detail codes, so
expect_detail is dropped. Those projected vector files (same ids, same args) go to
build/peers/cases/PEER/, the runs at the tolerant level to build/peers/PEER.json, and the
summary — per library and op the vectors passed, the failures grouped by the notes of their
flags, each group with what the library does instead — to docs/peers.md.

    python peers/run.py [--python build/peers/venv/bin/python] [--only pygame]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CLIP = {"clip.cohen_sutherland": ("accepted", "p0", "p1"), "clip.liang_barsky": ("accepted", "p0", "p1")}
PPM = {"ppm.decode": ("width", "height", "channels", "maxval", "pixels")}
PEERS = {   # name -> (adapter, what it calls, {op: the result fields it is judged on})
    "pygame": ("pygame_clip.py", "pygame `Rect.clipline` (integer coordinates)", CLIP),
    "opencv": ("opencv_clip.py", "OpenCV `cv2.clipLine` (integer coordinates)", CLIP),
    "shapely": ("shapely_clip.py", "Shapely `clip_by_rect` (GEOS)", CLIP),
    "pillow": ("pillow_ppm.py", "Pillow `Image.open` (PpmImagePlugin)", PPM),
    "netpbm": ("netpbm_ppm.py", "netpbm `pamfile` + `pamtopnm -plain`", PPM),
}


def project(value, fields):
    return {k: value[k] for k in fields if k in value} if isinstance(value, dict) else value


def write_cases(peer: str, ops: dict[str, tuple[str, ...]], out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for f in sorted((ROOT / "cases").rglob("*.json")):
        if f.parent.name == "numbers":      # number-token vectors: only meaningful sent as written
            continue
        doc = json.loads(f.read_text())
        if doc["op"] not in ops:
            continue
        fields = ops[doc["op"]]
        for c in doc["cases"]:
            c.pop("expect_detail", None)
            if "expect" in c:
                c["expect"] = project(c["expect"], fields)
            if "acceptable" in c:
                c["acceptable"] = [project(a, fields) for a in c["acceptable"]]
        target = out / f"{doc['op']}.json"
        target.write_text(json.dumps(doc))
        written.append(target)
    return written


def run_peer(peer: str, python: str, out: Path) -> dict:
    adapter, _, ops = PEERS[peer]
    cases = out / "cases" / peer
    write_cases(peer, ops, cases)
    report = out / f"{peer}.json"
    cmd = [str(Path(sys.executable).with_name("cgspec")), "run", "--impl", f"{peer}={python} {ROOT / 'peers' / adapter}",
           "--cases", str(cases), "--level", "tolerant", "--format", "json", "--output", str(report), "--quiet",
           "--timeout", "20"]
    r = subprocess.run(cmd, text=True, capture_output=True)
    if r.returncode not in (0, 1):
        raise SystemExit(f"{peer}: cgspec run exited {r.returncode}\n{r.stderr[-2000:]}")
    return json.loads(report.read_text())


def compact(v, limit=160) -> str:
    s = json.dumps(v, separators=(",", ":"))
    return s if len(s) <= limit else s[:limit] + "…"


def instead(rec: dict) -> str:
    got = rec.get("got")
    if rec["outcome"] == "unsupported":
        return "unsupported"
    if isinstance(got, dict) and got.get("type") == "error":
        return f"error {got.get('code')}: {str(got.get('message', ''))[:140]}"
    return "result " + compact(got)


def kind(rec: dict) -> str:
    """What the library did, coarsely: another result, or the error it raised."""
    got = rec.get("got")
    if isinstance(got, dict) and got.get("type") == "error":
        msg = str(got.get("message", ""))
        return f"error {got.get('code')} ({msg.split(':')[0][:60] if 'raised' not in msg else msg[:90]})"
    return "another result" if "expect" in rec else "a result where an error is expected"


def expected(rec: dict) -> str:
    return f"error {rec['expect_error']}" if "expect_error" in rec else compact(rec.get("expect"))


def summarize(results: dict[str, dict]) -> str:
    notes: dict[str, dict[str, str]] = {}
    flags_of: dict[tuple[str, str], list[str]] = {}
    for f in sorted((ROOT / "cases").rglob("*.json")):
        if f.parent.name == "numbers":      # number-token vectors: only meaningful sent as written
            continue
        doc = json.loads(f.read_text())
        notes.setdefault(doc["op"], {}).update(doc.get("notes", {}))
        for c in doc["cases"]:
            flags_of[(doc["op"], c["id"])] = c.get("flags", [])
    lines = ["# How popular libraries fare against the cgspec vectors", "",
             "Written by `make peers` (peers/run.py); do not edit. Each library runs through a small protocol",
             "adapter in `peers/`, in its own venv, at the **tolerant** level, judged only on the result fields it",
             "can produce: a clipping library on `{accepted, p0, p1}` (not the lecture's `steps` or `t` values),",
             "a PPM reader on the image, with any `malformed` error accepted whatever its detail. Integer-only APIs",
             "answer `unsupported` for vectors with fractional coordinates. Non-passing is not a bug in the",
             "library: it marks where the library's contract differs from the spec's.", "",
             "| library | op | vectors | passed | failed | unsupported |", "|---|---|---:|---:|---:|---:|"]
    sections = []
    for peer, doc in results.items():
        _, calls, _ = PEERS[peer]
        version = (doc["header"]["implementations"][0].get("hello") or {}).get("version", "?")
        by_op = defaultdict(list)
        for rec in doc["records"]:
            by_op[rec["op"]].append(rec)
        sections += ["", f"## {peer}: {calls}", "", f"Version: {version}."]
        for op, recs in sorted(by_op.items()):
            c = Counter("passed" if r["outcome"] in ("pass", "acceptable") else
                        "unsupported" if r["outcome"] == "unsupported" else "failed" for r in recs)
            lines.append(f"| {peer} | `{op}` | {len(recs)} | {c['passed']} | {c['failed']} | {c['unsupported']} |")
            failing = [r for r in recs if r["outcome"] not in ("pass", "acceptable", "unsupported")]
            unsupported = f", {c['unsupported']} unsupported" if c["unsupported"] else ""
            sections += ["", f"### {peer} · `{op}`: {c['passed']} of {len(recs)} passed{unsupported}"]
            if not failing:
                sections.append("\nNo failures.")
                continue
            groups: dict[str, list[dict]] = defaultdict(list)
            for r in failing:
                for fl in flags_of.get((op, r["id"]), []) or ["(no flag)"]:
                    groups[fl].append(r)
            totals = Counter(fl for (o, _), fls in flags_of.items() if o == op for fl in fls)
            sections += ["", "| note | failed | of | what the library does instead (an example) |", "|---|---:|---:|---|"]
            for fl, rs in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
                # the library's most common answer in the group, with one example of it
                kinds = Counter(kind(r) for r in rs)
                top, n = kinds.most_common(1)[0]
                ex = next(r for r in rs if kind(r) == top)
                note = notes.get(op, {}).get(fl, "")
                share = "" if n == len(rs) else f" ({n} of the {len(rs)} like this)"
                what = f"{top}{share}: `{ex['id']}` expected `{expected(ex)}`, got `{instead(ex)}`".replace("|", "\\|")
                sections.append(f"| **{fl}**: {note.replace('|', '/')} | {len(rs)} | {totals.get(fl, '?')} | {what} |")
    return "\n".join(lines + sections) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--python", default=str(ROOT / "build" / "peers" / "venv" / "bin" / "python"))
    p.add_argument("--only", action="append", choices=sorted(PEERS), help="run only these peers")
    p.add_argument("--out", default=str(ROOT / "build" / "peers"))
    p.add_argument("--doc", default=str(ROOT / "docs" / "peers.md"))
    a = p.parse_args(argv)
    out = Path(a.out)
    results = {}
    for peer in a.only or PEERS:
        print(f"peers: {peer} …", flush=True)
        results[peer] = run_peer(peer, a.python, out)
    text = summarize(results)
    Path(a.doc).write_text(text)
    print(text.split("\n\n## ")[0])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
