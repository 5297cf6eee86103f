"""`cgspec report`: one self-contained HTML page from `cgspec run --format json` or
`cgspec grade --format json` (spec/grading.md#html-report).

Inline CSS and JS, nothing fetched: the op × implementation matrix with colours, and from
each op a drill-down to each failing case with its args, expected vs got, the diff and the
spec section. Static HTML (<details>), so it reads without JS too; the script only links
matrix cells to their op and offers expand/collapse and a filter.
"""

from __future__ import annotations

import html
import json
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any, Optional

from ..run import OUTCOMES

GOOD = ("pass", "acceptable")
SHOWN = ("fail", "error-mismatch", "crash", "timeout", "protocol-error")
MAX_CASES = 200          # failing cases listed per op and implementation

CSS = """
:root { --pass:#1a7f37; --fail:#cf222e; --unsup:#9a6700; --broken:#8250df; --acc:#0969da; --bg:#fff; --fg:#1f2328;
        --muted:#656d76; --line:#d0d7de; --soft:#f6f8fa; }
* { box-sizing: border-box; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; color: var(--fg); background: var(--bg);
       margin: 0 auto; max-width: 1200px; padding: 16px 24px 64px; }
h1 { font-size: 22px; margin: 8px 0 4px; } h2 { font-size: 17px; margin: 28px 0 8px; }
.prov { color: var(--muted); font-size: 12px; margin-bottom: 12px; }
.prov code { font-size: 12px; }
table { border-collapse: collapse; }
table.matrix th, table.matrix td, table.items th, table.items td { border: 1px solid var(--line); padding: 4px 8px; }
table.matrix th { background: var(--soft); text-align: left; position: sticky; top: 0; }
td.op a { color: var(--fg); text-decoration: none; font-family: ui-monospace, monospace; }
td.cell { cursor: pointer; white-space: nowrap; font-variant-numeric: tabular-nums; }
td.cell.all-pass { background: #dafbe1; } td.cell.some-fail { background: #ffebe9; }
td.cell.unsupported { background: #fff8c5; } td.cell.broken { background: #fbefff; } td.cell.empty { color: var(--muted); }
span.n { font-weight: 600; } span.pass, span.acceptable { color: var(--pass); } span.fail, span.error-mismatch { color: var(--fail); }
span.unsupported { color: var(--unsup); } span.crash, span.timeout, span.protocol-error { color: var(--broken); }
details.op { border: 1px solid var(--line); border-radius: 6px; margin: 6px 0; }
details.op > summary { padding: 6px 10px; cursor: pointer; font-family: ui-monospace, monospace; background: var(--soft); }
details.op[open] > summary { border-bottom: 1px solid var(--line); }
.opbody { padding: 6px 12px 10px; }
details.case { border-left: 3px solid var(--fail); margin: 6px 0; padding-left: 8px; }
details.case.broken { border-left-color: var(--broken); }
details.case > summary { cursor: pointer; font-family: ui-monospace, monospace; }
pre { background: var(--soft); padding: 6px 8px; border-radius: 4px; overflow-x: auto; margin: 4px 0; font-size: 12px;
      white-space: pre-wrap; word-break: break-all; }
table.diff { font-size: 12px; margin: 4px 0; } table.diff th, table.diff td { border: 1px solid var(--line); padding: 2px 6px;
      vertical-align: top; font-family: ui-monospace, monospace; } table.diff th { background: var(--soft); }
.label { color: var(--muted); font-size: 12px; margin-top: 6px; }
.toolbar { margin: 8px 0; } .toolbar button, .toolbar input { font: inherit; padding: 3px 8px; }
.score { font-size: 18px; font-weight: 600; } .cnr { color: var(--fail); font-weight: 600; }
.legend span { margin-right: 12px; }
"""

JS = """
(function () {
  function openOp(op) {
    var el = document.getElementById('op-' + op);
    if (!el) return;
    el.open = true;
    el.scrollIntoView({block: 'start'});
  }
  document.querySelectorAll('td.cell').forEach(function (td) {
    td.addEventListener('click', function () { openOp(td.dataset.op); });
  });
  document.getElementById('expand').addEventListener('click', function () {
    document.querySelectorAll('details').forEach(function (d) { d.open = true; });
  });
  document.getElementById('collapse').addEventListener('click', function () {
    document.querySelectorAll('details').forEach(function (d) { d.open = false; });
  });
  document.getElementById('filter').addEventListener('input', function (e) {
    var q = e.target.value.toLowerCase();
    document.querySelectorAll('table.matrix tbody tr').forEach(function (tr) {
      tr.style.display = tr.dataset.op.toLowerCase().indexOf(q) >= 0 ? '' : 'none';
    });
    document.querySelectorAll('details.op').forEach(function (d) {
      d.style.display = d.dataset.op.toLowerCase().indexOf(q) >= 0 ? '' : 'none';
    });
  });
  if (location.hash.indexOf('#op-') === 0) openOp(decodeURIComponent(location.hash.slice(4)));
})();
"""


def esc(x: Any) -> str:
    return html.escape(str(x), quote=True)


def pretty(v: Any, limit: int = 6000) -> str:
    """JSON, one line per key of an object (or item of a list of objects), each value compact."""
    def one(x: Any) -> str:
        return json.dumps(x, separators=(", ", ": "), allow_nan=True, ensure_ascii=False)
    if isinstance(v, dict) and v:
        s = "{\n" + ",\n".join(f"  {json.dumps(k)}: {one(x)}" for k, x in v.items()) + "\n}"
    elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
        s = "[\n" + ",\n".join(f"  {one(x)}" for x in v) + "\n]"
    else:
        s = one(v)
    if len(s) > limit:
        s = s[:limit] + f"\n… ({len(s)} chars)"
    return esc(s)


def compact(v: Any, limit: int = 200) -> str:
    s = json.dumps(v, separators=(",", ":"), allow_nan=True, ensure_ascii=False)
    return esc(s if len(s) <= limit else s[:limit] + "…")


def cell_class(c: Counter) -> str:
    total = sum(c.values())
    if not total:
        return "empty"
    if sum(c[o] for o in GOOD) == total:
        return "all-pass"
    if c["fail"] or c["error-mismatch"]:
        return "some-fail"
    if c["crash"] or c["timeout"] or c["protocol-error"]:
        return "broken"
    return "unsupported"


def counts_html(c: Counter) -> str:
    if not c:
        return "—"
    return " ".join(f'<span class="{o}"><span class="n">{c[o]}</span> {o}</span>' for o in OUTCOMES if c[o])


def case_html(r: dict[str, Any]) -> str:
    cls = "case broken" if r["outcome"] in ("crash", "timeout", "protocol-error") else "case"
    parts = [f'<details class="{cls}" data-id="{esc(r["id"])}" data-impl="{esc(r["impl"])}">',
             f'<summary>{esc(r["id"])} — <span class="{esc(r["outcome"])}">{esc(r["outcome"])}</span>'
             f' <span class="label">[{esc(r["impl"])}]</span></summary>']
    if r.get("description"):
        parts.append(f'<div>{esc(r["description"])}</div>')
    parts.append(f'<div class="label">spec section: <code class="spec">{esc(r.get("spec", ""))}</code>'
                 f' · file <code>{esc(r.get("file", ""))}</code></div>')
    parts.append(f'<div class="label">args</div><pre class="args">{pretty(r.get("args"))}</pre>')
    if "expect_error" in r:
        exp = r["expect_error"] + (f" (detail {r['expect_detail']})" if "expect_detail" in r else "")
        parts.append(f'<div class="label">expected</div><pre class="expected">error {esc(exp)}</pre>')
    elif "expect" in r:
        parts.append(f'<div class="label">expected</div><pre class="expected">{pretty(r["expect"])}</pre>')
    parts.append(f'<div class="label">got</div><pre class="got">{pretty(r.get("got"))}</pre>')
    if r.get("diffs"):
        rows = "".join(f'<tr><td>{esc(d.get("path") or "(value)")}</td><td>{compact(d.get("want"))}</td>'
                       f'<td>{compact(d.get("got"))}</td><td>{esc(d.get("comparator", ""))}</td>'
                       f'<td>{esc(d.get("ulps", ""))}</td><td>{esc(d.get("reason", ""))}</td></tr>'
                       for d in r["diffs"][:50])
        parts.append('<div class="label">diff</div><table class="diff"><thead><tr><th>field</th><th>expected</th>'
                     f'<th>got</th><th>comparator</th><th>ulps</th><th>why</th></tr></thead><tbody>{rows}</tbody></table>')
    parts.append(picture_html(r))
    if r.get("note"):
        parts.append(f'<div class="label">note</div><pre class="note">{esc(r["note"])}</pre>')
    if r.get("diagnostics"):
        parts.append(f'<div class="label">the program\'s output</div><pre class="diag">'
                     f'{esc(chr(10).join(r["diagnostics"][:40]))}</pre>')
    parts.append("</details>")
    return "".join(parts)


# --- pictures of failing cases: what is easier to see than to read ---------------

CLIP_OPS = ("clip.cs_classify", "clip.cohen_sutherland", "clip.lb_pq", "clip.liang_barsky", "clip.outcode")
SWATCH_COLOURS = {"red": (1.0, 0.0, 0.0), "blue": (0.0, 0.0, 1.0), "cyan": (0.0, 1.0, 1.0), "magenta": (1.0, 0.0, 1.0)}


def _xy(v: Any) -> Optional[tuple[float, float]]:
    """A finite [x, y] point, else None."""
    if (isinstance(v, list) and len(v) == 2 and all(isinstance(c, (int, float)) and not isinstance(c, bool)
                                                    and abs(c) < 1e300 for c in v)):
        return float(v[0]), float(v[1])
    return None


def _segment(v: Any) -> Optional[tuple[tuple[float, float], tuple[float, float]]]:
    """The clipped segment of a clip result ({accepted, p0, p1}), or None."""
    if isinstance(v, dict) and v.get("accepted") is True:
        a, b = _xy(v.get("p0")), _xy(v.get("p1"))
        if a and b:
            return a, b
    return None


def clip_svg(r: dict[str, Any]) -> str:
    """The window, the input segment (or point), the expected clipped part and the program's."""
    args = r.get("args") or {}
    w = args.get("window")
    if not isinstance(w, dict):
        return ""
    try:
        box = [float(w[k]) for k in ("xmin", "ymin", "xmax", "ymax")]
    except (KeyError, TypeError, ValueError):
        return ""
    if not all(abs(c) < 1e300 for c in box):
        return ""
    pts = [p for p in (_xy(args.get("p0")), _xy(args.get("p1")), _xy(args.get("point"))) if p]
    want, got = _segment(r.get("expect")), _segment(r.get("got"))
    every = pts + [(box[0], box[1]), (box[2], box[3])] + [p for s in (want, got) if s for p in s]
    xs, ys = [p[0] for p in every], [p[1] for p in every]
    span = max(max(xs) - min(xs), max(ys) - min(ys)) or 1.0
    size, pad = 240.0, 14.0
    k = (size - 2 * pad) / span

    def X(x: float) -> str:
        return f"{pad + (x - min(xs)) * k:.2f}"

    def Y(y: float) -> str:                      # y up
        return f"{size - pad - (y - min(ys)) * k:.2f}"

    el = [f'<rect class="window" x="{X(box[0])}" y="{Y(box[3])}" width="{(box[2] - box[0]) * k:.2f}" '
          f'height="{(box[3] - box[1]) * k:.2f}" fill="#f6f8fa" stroke="#656d76"/>']
    if len(pts) >= 2 and "point" not in args:
        (x0, y0), (x1, y1) = pts[0], pts[1]
        el.append(f'<line class="input" x1="{X(x0)}" y1="{Y(y0)}" x2="{X(x1)}" y2="{Y(y1)}" '
                  f'stroke="#8c959f" stroke-dasharray="4 3"/>')
    for name, seg, colour, width in (("expected", want, "#1a7f37", 5), ("got", got, "#cf222e", 2)):
        if seg:
            (x0, y0), (x1, y1) = seg
            el.append(f'<line class="{name}" x1="{X(x0)}" y1="{Y(y0)}" x2="{X(x1)}" y2="{Y(y1)}" '
                      f'stroke="{colour}" stroke-width="{width}" stroke-linecap="round" opacity="0.8"/>')
            el += [f'<circle class="{name}" cx="{X(x)}" cy="{Y(y)}" r="3" fill="{colour}"/>' for x, y in seg]
    for x, y in pts:
        el.append(f'<circle class="input" cx="{X(x)}" cy="{Y(y)}" r="2.5" fill="#57606a"/>')
    legend = ('<div class="label">window (grey box), input (dashed), <span class="pass">expected</span>, '
              f'<span class="fail">got</span>{"" if got else " (the program accepted nothing)" if want else ""}</div>')
    return (f'<div class="label">drawing</div><svg class="clip-drawing" data-op="{esc(r.get("op", ""))}" '
            f'viewBox="0 0 {size:.0f} {size:.0f}" width="{size:.0f}" height="{size:.0f}" role="img">'
            + "".join(el) + "</svg>" + legend)


def _rgb(v: Any, op: str) -> Optional[tuple[float, float, float]]:
    if isinstance(v, str) and v in SWATCH_COLOURS:
        return SWATCH_COLOURS[v]
    if isinstance(v, list) and len(v) == 3 and all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in v):
        scale = 255.0 if op == "render.shade" else 1.0
        return tuple(min(1.0, max(0.0, c / scale)) for c in v)  # type: ignore[return-value]
    return None


def swatches_html(r: dict[str, Any]) -> str:
    """Expected and got colours side by side for the ops whose result is a colour."""
    op = r.get("op", "")
    want, got = _rgb(r.get("expect"), op), _rgb(r.get("got"), op)
    if not want and not got:
        return ""
    boxes = []
    for name, c in (("expected", want), ("got", got)):
        style = "background:#" + "".join(f"{round(x * 255):02x}" for x in c) if c else "background:none"
        boxes.append(f'<span class="swatch {name}" title="{name}" style="display:inline-block;width:40px;height:24px;'
                     f'border:1px solid #656d76;margin-right:6px;{style}"></span>{name} ')
    return '<div class="label">colours</div><div class="swatches">' + "".join(boxes) + "</div>"


def picture_html(r: dict[str, Any]) -> str:
    """A drawing of a failing case where one helps; nothing for a passing one."""
    if r.get("outcome") in GOOD:
        return ""
    op = r.get("op", "")
    if op in CLIP_OPS:
        return clip_svg(r)
    if op in ("texture.sample", "texture.stripes", "texture.checks", "render.shade"):
        return swatches_html(r)
    return ""


def grade_html(grade: dict[str, Any]) -> str:
    out = [f'<h2>Score</h2><div class="score" id="score">{grade["score"]:g} / {grade["max_score"]:g} points'
           f' ({100 * grade.get("fraction", 0):.1f}%)</div>']
    if grade.get("could_not_run"):
        out.append(f'<p class="cnr" id="could-not-run">Could not run: {esc(grade["could_not_run"])}</p>')
    rows = "".join(f'<tr><td>{esc(i["name"])}</td><td>{i["passed"]}/{i["total"]}</td><td>{i["score"]:g}/{i["max_score"]:g}</td>'
                   f'<td>{esc(i["visibility"])}</td><td>{esc(i["show"])}</td></tr>' for i in grade.get("items", []))
    out.append('<table class="items"><thead><tr><th>test</th><th>vectors passed</th><th>score</th><th>visibility</th>'
               f'<th>show</th></tr></thead><tbody>{rows}</tbody></table>')
    b = grade.get("build")
    if b:
        out.append(f'<h2>Build</h2><div class="label"><code>{esc(b["command"])}</code>: {esc(b["status"])}</div>'
                   f'<pre class="build">{esc(b.get("output", "")[-20000:])}</pre>')
    for n in grade.get("notes", []):
        out.append(f'<div class="label">note: {esc(n)}</div>')
    return "".join(out)


def render(doc: dict[str, Any], title: Optional[str] = None) -> str:
    header = doc.get("header", {})
    records = doc.get("records", [])
    impls = [i["label"] for i in header.get("implementations", [])] or sorted({r["impl"] for r in records})
    ops = sorted({r["op"] for r in records})
    cells: dict[tuple[str, str], Counter] = defaultdict(Counter)
    spec_of: dict[str, str] = {}
    bad: dict[tuple[str, str], list[dict[str, Any]]] = defaultdict(list)
    for r in records:
        cells[(r["op"], r["impl"])][r["outcome"]] += 1
        spec_of.setdefault(r["op"], r.get("spec", ""))
        if r["outcome"] in SHOWN:
            bad[(r["op"], r["impl"])].append(r)
    title = title or ("cgspec grade report" if "grade" in doc else "cgspec report")
    prov = (f'cgspec {esc(header.get("runner_version", "?"))} · catalogue {esc(header.get("catalogue_version", "?"))}'
            f' · level {esc(header.get("level", "?"))} · vectors sha256 <code id="vectors">{esc(header.get("vectors_sha256", ""))}</code>'
            f' · seed {esc(header.get("seed", "none") if header.get("seed") is not None else "none")}'
            f' · started {esc(header.get("started", ""))} · {len(records)} results')
    head = "".join(f"<th>{esc(i)}</th>" for i in impls)
    body = []
    for op in ops:
        tds = []
        for i in impls:
            c = cells.get((op, i), Counter())
            data = " ".join(f'data-{o}="{c[o]}"' for o in OUTCOMES)
            tds.append(f'<td class="cell {cell_class(c)}" data-op="{esc(op)}" data-impl="{esc(i)}" {data}>'
                       f"{counts_html(c)}</td>")
        body.append(f'<tr data-op="{esc(op)}"><td class="op"><a href="#op-{esc(op)}">{esc(op)}</a></td>{"".join(tds)}</tr>')
    totals: dict[str, Counter] = defaultdict(Counter)
    for (op, i), c in cells.items():
        totals[i].update(c)
    foot = "".join(f'<td class="total" data-impl="{esc(i)}">{counts_html(totals[i])}</td>' for i in impls)
    sections = []
    for op in ops:
        c_all = Counter()
        for i in impls:
            c_all.update(cells.get((op, i), Counter()))
        inner = []
        for i in impls:
            cases = bad.get((op, i), [])
            c = cells.get((op, i), Counter())
            line = f'<div class="label">[{esc(i)}] {counts_html(c)}</div>'
            inner.append(line)
            for r in cases[:MAX_CASES]:
                inner.append(case_html(r))
            if len(cases) > MAX_CASES:
                inner.append(f'<div class="label">… {len(cases) - MAX_CASES} more failing cases of {esc(i)} '
                             f'(the JSON has them all)</div>')
            if c["unsupported"]:
                inner.append(f'<div class="label">[{esc(i)}] {c["unsupported"]} cases unsupported (not listed)</div>')
        n_bad = sum(len(bad.get((op, i), [])) for i in impls)
        sections.append(f'<details class="op" id="op-{esc(op)}" data-op="{esc(op)}" data-failing="{n_bad}">'
                        f'<summary>{esc(op)} — {counts_html(c_all)} · spec <code>{esc(spec_of.get(op, ""))}</code>'
                        f'</summary><div class="opbody">{"".join(inner)}</div></details>')
    grade = grade_html(doc["grade"]) if "grade" in doc else ""
    legend = ('<div class="legend label"><span class="pass">■ all passed</span><span class="fail">■ failures</span>'
              '<span class="unsupported">■ unsupported</span><span class="crash">■ crash / timeout / protocol error</span></div>')
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:">
<title>{esc(title)}</title><style>{CSS}</style></head>
<body>
<h1>{esc(title)}</h1>
<div class="prov">{prov}</div>
{grade}
<h2>Op × implementation</h2>
{legend}
<div class="toolbar"><input id="filter" placeholder="filter ops" aria-label="filter ops">
<button id="expand" type="button">expand all</button> <button id="collapse" type="button">collapse all</button></div>
<table class="matrix" id="matrix"><thead><tr><th>op</th>{head}</tr></thead>
<tbody>{"".join(body)}</tbody>
<tfoot><tr><th>all</th>{foot}</tr></tfoot></table>
<h2>Failing cases by op</h2>
{"".join(sections)}
<script>{JS}</script>
</body></html>
"""


def write_html(doc: dict[str, Any], out: Path, title: Optional[str] = None) -> None:
    if "records" not in doc:
        raise ValueError("not a cgspec results file: no records (use `cgspec run --format json` or "
                         "`cgspec grade --format json`)")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(render(doc, title), encoding="utf-8")
