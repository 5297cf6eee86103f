"""Mutation score of the vectors: how many deliberately wrong variants of the Python reference
`cgspec run` catches (cosmic-ray, https://cosmic-ray.readthedocs.io).

    python -m cgspec.mutation [--module clip.py]... [--op 'clip.*']...
    python -m cgspec.mutation --report --module bump.py     # re-read the last session
    python -m cgspec.mutation --recheck --module bump.py    # its survivors vs today's vectors

Each mutant is one small change to a module of impl-python/cgref (a flipped comparison, a
changed constant, a swapped operator); it is killed when `cgspec run` over the vectors
fails on it. The mutants are made in a copy of the package under build/mutation/, never in
the working tree. Survivors are listed with their diff; those recorded as equivalent
programs in runner/cgspec/mutation_equivalents.json (with the reason) are reported as such
and left out of the score's denominator.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

from .paths import ROOT

WORK = ROOT / "build" / "mutation"
EQUIVALENTS = Path(__file__).with_name("mutation_equivalents.json")
AREA_OPS = {"clip.py": "clip.*", "bump.py": "bump.*", "texture.py": "texture.*", "uv.py": "uv.*",
            "ppm.py": "ppm.*", "vec3.py": "*", "numerics.py": "*"}


def cosmic_ray(*args: str) -> subprocess.CompletedProcess:
    exe = Path(sys.executable).with_name("cosmic-ray")
    return subprocess.run([str(exe), *args], cwd=WORK, text=True, capture_output=True)


def copy_package(tree: Path) -> None:
    """A fresh copy of impl-python's cgref package under tree/ (mutants never touch the source)."""
    if tree.exists():
        shutil.rmtree(tree)
    shutil.copytree(ROOT / "impl-python" / "cgref", tree / "cgref",
                    ignore=shutil.ignore_patterns("__pycache__"))


def session_path(module: str) -> Path:
    return WORK / f"{Path(module).stem}.sqlite"


def prepare(module: str, ops: list[str], timeout: float) -> tuple[Path, Path]:
    tree = WORK / "tree"
    copy_package(tree)
    op_args = " ".join(f"--op '{g}'" for g in ops)
    command = f"{sys.executable} -m cgspec.mutation check --tree {tree} {op_args}"
    config = WORK / f"{Path(module).stem}.toml"
    config.write_text(
        "[cosmic-ray]\n"
        f"module-path = \"{tree / 'cgref' / module}\"\n"
        f"timeout = {timeout}\n"
        "excluded-modules = []\n"
        f"test-command = {json.dumps(command)}\n"
        "[cosmic-ray.distributor]\nname = \"local\"\n")
    return config, session_path(module)


def load_equivalents() -> list[dict]:
    return json.loads(EQUIVALENTS.read_text()) if EQUIVALENTS.exists() else []


def recorded(eq: list[dict], module: str, diff: str, kind: str = "equivalent") -> str | None:
    """The reason recorded for a survivor of this kind: "equivalent" (an equivalent program,
    left out of the score) or "unreached" (not proven equivalent, but no input could be found
    that tells it apart; it still counts against the score)."""
    for e in eq:
        if (e["module"] == module and e.get("kind", "equivalent") == kind
                and all(line in diff for line in e["diff_contains"])):
            return e["reason"]
    return None



def run_module(module: str, ops: list[str], timeout: float) -> dict:
    config, session = prepare(module, ops, timeout)
    if session.exists():
        session.unlink()
    for step in (("init", str(config), str(session)), ("baseline", str(config)),
                 ("exec", str(config), str(session))):
        p = cosmic_ray(*step)
        if p.returncode != 0:
            raise SystemExit(f"cosmic-ray {step[0]} failed:\n{p.stdout}\n{p.stderr}")
    return summarize(module, session)


def summarize(module: str, session: Path) -> dict:
    """Counts and survivors of a finished (or interrupted) session, equivalents marked."""
    dump = cosmic_ray("dump", str(session)).stdout.splitlines()
    eq = load_equivalents()
    counts: Counter = Counter()
    survivors = []
    for line in dump:
        item, result = json.loads(line)
        if result is None:
            counts["not run"] += 1
            continue
        outcome = result.get("test_outcome") or result.get("worker_outcome")
        if outcome == "survived":
            diff = result.get("diff") or ""
            why = recorded(eq, module, diff)
            counts["equivalent" if why else "survived"] += 1
            m = item["mutations"][0]
            survivors.append({"operator": m["operator_name"], "line": m["start_pos"][0],
                              "equivalent": why, "unreached": recorded(eq, module, diff, "unreached"),
                              "diff": diff})
        else:
            counts[outcome] += 1
    return {"module": module, "counts": dict(counts), "survivors": survivors}


def check(tree: str, ops: list[str]) -> int:
    """The test command of one mutant: the vectors through the protocol, stopping at the first
    case that does not pass (exit 1), so most mutants are judged in a fraction of a second."""
    import fnmatch
    import os

    from .cases import case_files, load_cases
    from .catalogue import catalogue
    from .client import Client
    from .run import Implementation, Settings, judge

    env = dict(os.environ, PYTHONPATH=tree)
    impl = Implementation("mutant", [sys.executable, "-m", "cgref.driver"], env=env)
    cat = catalogue()
    cases = [c for c in load_cases(case_files()) if any(fnmatch.fnmatchcase(c.op, g) for g in ops)]
    with Client(impl, Settings(timeout=2.0, start_timeout=10.0)) as client:
        for case in cases:
            a = client.call(case.op, case.wire_args())   # the args as written, as cgspec run sends them
            if a.kind in ("crash", "timeout", "protocol-error"):
                print(f"{case.id}: {a.kind}")
                return 1
            reply = ({"type": "result", "value": a.value} if a.kind == "result" else
                     {"type": "error", "code": a.code, "detail": a.detail} if a.kind == "error" else
                     {"type": "unsupported"})
            outcome, _, _ = judge(case, reply, "strict", cat)
            if outcome != "pass":
                print(f"{case.id}: {outcome}")
                return 1
    return 0


def recheck(module: str, ops: list[str]) -> list[tuple[dict, str]]:
    """Each non-equivalent survivor of the module's last session, re-applied (patch) to a
    fresh copy of today's package and judged against today's vectors: the quick loop after
    adding vectors for survivors. A mutant whose code is gone no longer applies."""
    survivors = [x for x in summarize(module, session_path(module))["survivors"]
                 if not x["equivalent"]]
    tree = WORK / "recheck"
    copy_package(tree)
    target = tree / "cgref" / module
    out = []
    for x in survivors:
        shutil.copyfile(ROOT / "impl-python" / "cgref" / module, target)   # undo the last mutant
        p = subprocess.run(["patch", "-s", "-p0", "-F0", str(target)],
                           input=_body(x["diff"]), text=True, capture_output=True)
        if p.returncode != 0:
            out.append((x, "no longer applies"))
            continue
        q = subprocess.run([sys.executable, "-m", "cgspec.mutation", "check", "--tree", str(tree),
                            *[a for g in ops for a in ("--op", g)]], capture_output=True, text=True)
        out.append((x, "killed" if q.returncode != 0 else "SURVIVED"))
    return out


def _body(diff: str) -> str:
    """The hunks of a cosmic-ray diff, without its file header (patch is given the file)."""
    lines = diff.splitlines(keepends=True)
    start = next(i for i, line in enumerate(lines) if line.startswith("@@"))
    body = "".join(lines[start:])
    return body if body.endswith("\n") else body + "\n"


def main(argv: list[str] | None = None) -> int:
    if argv is None:
        argv = sys.argv[1:]
    if argv[:1] == ["check"]:
        sub = argparse.ArgumentParser(prog="python -m cgspec.mutation check")
        sub.add_argument("--tree", required=True)
        sub.add_argument("--op", action="append", default=[])
        b = sub.parse_args(argv[1:])
        return check(b.tree, b.op or ["*"])
    ap = argparse.ArgumentParser(prog="python -m cgspec.mutation", description=__doc__.split("\n\n")[0])
    ap.add_argument("--module", action="append", default=[], help="module of impl-python/cgref (default clip.py)")
    ap.add_argument("--op", action="append", default=[], help="op globs to run (default: the module's area)")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per mutant")
    ap.add_argument("--json", metavar="FILE", help="also write the results here")
    ap.add_argument("--recheck", action="store_true",
                    help="re-judge the last session's survivors against the current vectors")
    ap.add_argument("--report", action="store_true",
                    help="only re-read the last session of each module (e.g. after recording equivalents)")
    a = ap.parse_args(argv)
    WORK.mkdir(parents=True, exist_ok=True)
    results = []
    for module in a.module or ["clip.py"]:
        ops = a.op or [AREA_OPS.get(module, "*")]
        if a.recheck:
            verdicts = recheck(module, ops)
            for x, verdict in verdicts:
                print(f"  line {x['line']} {x['operator']} — {verdict}")
            left = sum(v == "SURVIVED" for _, v in verdicts)
            print(f"{module}: {len(verdicts)} survivors rechecked, {left} still survive")
            continue
        r = (summarize(module, session_path(module)) if a.report
             else run_module(module, ops, a.timeout))
        results.append(r)
        c = Counter(r["counts"])
        judged = c["killed"] + c["survived"]
        pending = f", {c['not run']} not run yet" if c["not run"] else ""
        print(f"{module}: {c['killed']} killed, {c['survived']} survived, {c['equivalent']} equivalent, "
              f"{c['incompetent']} incompetent (did not run){pending} of {sum(c.values())} mutants; "
              f"score {100.0 * c['killed'] / judged if judged else 0.0:.1f}% "
              f"(killed / (killed + non-equivalent survivors))")
        for s in r["survivors"]:
            tag = (f"equivalent: {s['equivalent']}" if s["equivalent"] else
                   f"SURVIVED, no input found: {s['unreached']}" if s["unreached"] else "SURVIVED")
            print(f"  line {s['line']} {s['operator']} — {tag}")
            for d in s["diff"].splitlines():
                if d.startswith(("+", "-")) and not d.startswith(("+++", "---")):
                    print(f"      {d}")
    if a.json:
        Path(a.json).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
