"""Shared by the grading tests (imported by name: pytest puts this folder on sys.path)."""

import json
import os
from pathlib import Path

import pytest

from cgspec.grade.scaffold import KITS
from cgspec.paths import CASES

HERE = Path(__file__).parent
HOSTILE = HERE / "fakes" / "hostile.py"

# The slow tests (scaffold builds in four languages, the end-to-end demo) run in `make test-grade`,
# which sets CGSPEC_SLOW=1; a plain `pytest runner/tests` runs the rest.
slow = pytest.mark.skipif(os.environ.get("CGSPEC_SLOW") != "1",
                          reason="slow: run by `make test-grade` (CGSPEC_SLOW=1)")

needs_root = pytest.mark.skipif(os.geteuid() != 0, reason="the sandbox's user switch needs root")


# clip.outcode as a student would write it, for each starter kit (replacing the stub line)
OUTCODE = {
    "python": ('    raise Unsupported("clip.outcode")', '''\
    x, y = point
    values = (x, y, window.xmin, window.ymin, window.xmax, window.ymax)
    if any(v != v or v in (float("inf"), float("-inf")) for v in values):
        raise SpecError("invalid_argument", "non-finite coordinate")
    if window.xmin > window.xmax or window.ymin > window.ymax:
        raise SpecError("invalid_argument", "inverted window")
    code = 0
    if y > window.ymax:
        code |= 8
    elif y < window.ymin:
        code |= 4
    if x > window.xmax:
        code |= 2
    elif x < window.xmin:
        code |= 1
    if numbering == "lecture":             # the slide's above, left, below, right = 8, 4, 2, 1
        code = (code & 8) | (2 if code & 4 else 0) | (1 if code & 2 else 0) | (4 if code & 1 else 0)
    return code'''),
    "cpp": ('    throw Unsupported("clip.outcode");', '''\
    const double x = point[0], y = point[1];
    for (double v : {x, y, window.xmin, window.ymin, window.xmax, window.ymax})
        if (!std::isfinite(v)) throw SpecError("invalid_argument", "non-finite coordinate");
    if (window.xmin > window.xmax || window.ymin > window.ymax) throw SpecError("invalid_argument", "inverted window");
    int code = 0;
    if (y > window.ymax) code |= 8; else if (y < window.ymin) code |= 4;
    if (x > window.xmax) code |= 2; else if (x < window.xmin) code |= 1;
    if (numbering == "lecture")
        code = (code & 8) | ((code & 4) ? 2 : 0) | ((code & 2) ? 1 : 0) | ((code & 1) ? 4 : 0);
    return code;'''),
    "rust": ('    Err(Error::unsupported("clip.outcode"))', '''\
    let [x, y] = point;
    let w = window;
    if [x, y, w.xmin, w.ymin, w.xmax, w.ymax].iter().any(|v| !v.is_finite()) {
        return Err(Error::spec("invalid_argument", "non-finite coordinate"));
    }
    if w.xmin > w.xmax || w.ymin > w.ymax {
        return Err(Error::spec("invalid_argument", "inverted window"));
    }
    let mut code = 0;
    if y > w.ymax { code |= 8 } else if y < w.ymin { code |= 4 }
    if x > w.xmax { code |= 2 } else if x < w.xmin { code |= 1 }
    if numbering == "lecture" {
        let b = move |bit: i64, to: i64| if code & bit != 0 { to } else { 0 };
        code = (code & 8) | b(4, 2) | b(2, 1) | b(1, 4);
    }
    Ok(json!(code))'''),
    "java": ('        throw new Unsupported("clip.outcode");', '''\
        double x = point.x(), y = point.y();
        for (double v : new double[] {x, y, window.xmin(), window.ymin(), window.xmax(), window.ymax()})
            if (!Double.isFinite(v)) throw new SpecError("invalid_argument", "non-finite coordinate");
        if (window.xmin() > window.xmax() || window.ymin() > window.ymax())
            throw new SpecError("invalid_argument", "inverted window");
        int code = 0;
        if (y > window.ymax()) code |= 8; else if (y < window.ymin()) code |= 4;
        if (x > window.xmax()) code |= 2; else if (x < window.xmin()) code |= 1;
        if (numbering.equals("lecture"))
            code = (code & 8) | ((code & 4) != 0 ? 2 : 0) | ((code & 2) != 0 ? 1 : 0) | ((code & 1) != 0 ? 4 : 0);
        return integer(code);'''),
}



def fill_in_outcode(lang: str, kit: Path) -> None:
    path = kit / KITS[lang].edit
    stub, body = OUTCODE[lang]
    text = path.read_text()
    assert text.count(stub) == 1, f"the clip.outcode stub is not in {path}"
    path.write_text(text.replace(stub, body))




def private_vectors() -> dict:
    """A course's private vectors, found nowhere else on the machine: clip.outcode's vectors with
    point and window moved by (1024, 1024), kept only where that move is exact, so every
    comparison and so the outcode is the same (spec/clip.md#outcode compares coordinates)."""
    doc = json.loads((CASES / "clip" / "outcode.json").read_text())
    out = []
    for c in doc["cases"]:
        a = c["args"]
        try:
            vals = [*a["point"], *a["window"].values()]
        except (KeyError, TypeError, AttributeError):
            continue
        if "expect" not in c or not all(isinstance(v, float) and abs(v) < 1e6 and (v + 1024) - 1024 == v
                                        for v in vals):
            continue
        # every other argument (the bit numbering) is kept: it changes the expected outcode
        moved = {**a, "point": [v + 1024 for v in a["point"]], "window": {k: v + 1024 for k, v in a["window"].items()}}
        out.append({"id": "private/" + c["id"], "provenance": "hand", "args": moved, "expect": c["expect"],
                    "description": f"{c['id']} moved by (1024, 1024)"})
    return {**doc, "cases": out}
