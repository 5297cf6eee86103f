"""`make grade-demo`: the issue's "done when", end to end, through the `cgspec` command as a
grader types it (spec/grading.md#demo):

1. scaffold a C++ kit, build it (in the sandbox) and grade it: every op unsupported, score 0,
   with explanations;
2. grade the three reference implementations: full scores (for the C++ and Rust references
   full on every op their hello lists; the demo says which catalogue ops they lack, if any);
3. grade a deliberately broken program (the Python reference with Cohen–Sutherland's
   boundary order wrong): a partial score, with diffs;

each in Gradescope, PrairieLearn, JUnit and CSV (and json). Prints the first lines of each
format and exits non-zero if a score is not what it must be.

    python -m cgspec.grade.demo [OUT]      (default build/grade-demo)
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

from ..catalogue import catalogue
from ..impls import BUILT
from ..paths import ROOT
from .scaffold import KITS

BROKEN = '''"""A deliberately broken program: the Python reference, with Cohen-Sutherland clipping the
bottom boundary before the left one (the spec's order is top, left, bottom, right)."""
import sys

from cgref import clip
from cgref.driver import main

clip.CS_BOUNDARIES = (("top", clip.TOP), ("bottom", clip.BOTTOM), ("left", clip.LEFT), ("right", clip.RIGHT))
sys.exit(main())
'''


def cgspec(*args: str) -> subprocess.CompletedProcess:
    exe = Path(sys.executable).with_name("cgspec")
    cmd = [str(exe) if exe.exists() else "cgspec", *args]
    print("$ " + " ".join(a if " " not in a else repr(a) for a in cmd), flush=True)
    return subprocess.run(cmd, text=True, capture_output=True)


def load(folder: Path) -> dict[str, Any]:
    return {"gradescope": json.loads((folder / "gradescope.json").read_text()),
            "prairielearn": json.loads((folder / "prairielearn.json").read_text()),
            "junit": ET.parse(folder / "junit.xml").getroot(),
            "csv": list(csv.DictReader((folder / "grade.csv").open())),
            "json": json.loads((folder / "grade.json").read_text())}


def head(path: Path, n: int = 12) -> str:
    return "\n".join(path.read_text().splitlines()[:n])


class Check:
    def __init__(self) -> None:
        self.problems: list[str] = []

    def __call__(self, ok: bool, what: str) -> None:
        print(("  ok   " if ok else "  FAIL ") + what, flush=True)
        if not ok:
            self.problems.append(what)


def consistent(check: Check, name: str, f: dict[str, Any]) -> tuple[float, float]:
    """The four formats agree on the score; returns (score, max)."""
    gs, pl, ju, rows, js = f["gradescope"], f["prairielearn"], f["junit"], f["csv"], f["json"]
    score, top = js["grade"]["score"], js["grade"]["max_score"]
    check(abs(gs["score"] - score) < 1e-6 and abs(sum(t["max_score"] for t in gs["tests"]) - top) < 1e-6,
          f"{name}: gradescope score {gs['score']} of {top}")
    check(abs(pl["score"] - (score / top if top else 0)) < 1e-5, f"{name}: prairielearn score {pl['score']}")
    props = {p.get("name"): p.get("value") for p in ju.iter("property")}
    n_cases = sum(1 for tc in ju.iter("testcase") if tc.get("classname") != "cgspec.grade")
    check(abs(float(props["score"]) - score) < 1e-2 and n_cases == len(js["records"]),
          f"{name}: junit score {props['score']}, {n_cases} testcases (one per vector)")
    check(len(rows) == 1 and abs(float(rows[0]["score"]) - score) < 1e-2, f"{name}: csv row score {rows[0]['score']}")
    return score, top


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else ROOT / "build" / "grade-demo").resolve()
    out.mkdir(parents=True, exist_ok=True)
    check = Check()
    cat = catalogue()

    # 1. the C++ starter kit, built and graded in the sandbox
    kit = out / "cpp-kit"
    if kit.exists():
        import shutil
        shutil.rmtree(kit)
    r = cgspec("scaffold", "--lang", "cpp", str(kit))
    check(r.returncode == 0, "scaffold --lang cpp")
    r = cgspec("grade", str(kit), "--impl", f"student={KITS['cpp'].command}", "--build", KITS["cpp"].build,
               "--all-formats", str(out / "grade-cpp-kit"), "--output", str(out / "grade-cpp-kit" / "gradescope.json"),
               "--quiet")
    check(r.returncode == 0, f"grade the C++ kit (exit {r.returncode}) {r.stderr[-500:]}")
    f = load(out / "grade-cpp-kit")
    score, top = consistent(check, "cpp kit", f)
    check(score == 0 and top > 0, f"cpp kit: score 0 of {top}")
    outs = [t["output"] for t in f["gradescope"]["tests"]]
    check(all("answers `unsupported`" in o for o in outs) and len(outs) == len(f["json"]["grade"]["items"]),
          f"cpp kit: each of the {len(outs)} tests explains that its op is unsupported")
    check(f["json"]["grade"]["build"]["ok"], "cpp kit: built by --build in the sandbox")

    # 2. the three references
    for name in ("python", "cpp", "rust"):
        if name != "python" and not Path(BUILT[name]).exists():
            check(False, f"reference {name} is not built (make build)")
            continue
        folder = out / f"grade-{name}"
        r = cgspec("grade", "--impl", name, "--all-formats", str(folder), "--output", str(folder / "gradescope.json"),
                   "--quiet")
        check(r.returncode == 0, f"grade the {name} reference (exit {r.returncode}) {r.stderr[-300:]}")
        f = load(folder)
        score, top = consistent(check, name, f)
        hello = f["json"]["header"]["implementations"][0]["hello"] or {}
        listed = set(hello.get("ops", []))
        graded = {i["op"] for i in f["json"]["grade"]["items"]}
        missing = sorted(graded - listed)
        listed_items = [i for i in f["json"]["grade"]["items"] if i["op"] in listed]
        check(all(i["score"] == i["max_score"] for i in listed_items),
              f"{name}: full score on every op it implements ({len(listed_items)} ops)")
        if not missing:
            check(score == top, f"{name}: full score {score} of {top}")
        else:
            print(f"  note {name}: the reference does not implement {len(missing)} catalogue ops yet "
                  f"({', '.join(missing)}); their items score 0: {score} of {top}", flush=True)

    # 3. a deliberately broken program
    broken = out / "broken"
    broken.mkdir(exist_ok=True)
    (broken / "broken.py").write_text(BROKEN)
    from .commands import reference_provides, reference_python_command
    command = f"{reference_python_command()[0]} broken.py"       # broken.py imports the reference
    folder = out / "grade-broken"
    r = cgspec("grade", str(broken), "--impl", f"broken={command}", "--provide", str(reference_provides("python")[0]),
               "--all-formats", str(folder),
               "--output", str(folder / "gradescope.json"), "--quiet")
    check(r.returncode == 0, f"grade the broken program (exit {r.returncode}) {r.stderr[-300:]}")
    f = load(folder)
    score, top = consistent(check, "broken", f)
    check(0 < score < top, f"broken: partial score {score} of {top}")
    cs = [t for t in f["gradescope"]["tests"] if t["name"] == "clip.cohen_sutherland"][0]
    check(cs["score"] < cs["max_score"] and "expected:" in cs["output"] and "got:" in cs["output"]
          and "steps[0].boundary" in cs["output"], "broken: clip.cohen_sutherland shows diffs (steps[0].boundary)")
    failures = [tc for tc in f["junit"].iter("testcase") if tc.find("failure") is not None]
    check(bool(failures) and all(tc.get("classname") == "clip.cohen_sutherland" for tc in failures)
          and all(tc.find("failure").text for tc in failures),
          f"broken: {len(failures)} junit failures, all clip.cohen_sutherland, each with a body")

    # the first lines of each format
    for folder, label in ((out / "grade-cpp-kit", "C++ kit"), (out / "grade-python", "python reference"),
                          (out / "grade-broken", "broken program")):
        for name in ("gradescope.json", "prairielearn.json", "junit.xml", "grade.csv"):
            print(f"\n--- {label}: {name} (first lines) ---")
            print(head(folder / name, 14 if name != "grade.csv" else 2))
    print()
    if check.problems:
        print(f"grade demo: {len(check.problems)} checks FAILED:")
        for p in check.problems:
            print(f"  - {p}")
        return 1
    print(f"grade demo: every check passed; reports in {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
