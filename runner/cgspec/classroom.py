"""`cgspec classroom`: a GitHub Classroom autograding workflow for a starter kit.

    cgspec classroom --lang cpp [--rubric rubric.toml] [-o .github/workflows/classroom.yml]
    cgspec classroom --check ITEM --impl 'student=./build/student-driver' [--rubric rubric.toml]

The workflow installs cgspec, builds the kit, then runs one classroom-resources
`autograding-command-grader` step per rubric item, with that item's points as `max-score`,
and reports them all with `autograding-grading-reporter`. Each step's command is
`cgspec classroom --check ITEM`, which runs exactly the vectors the rubric gives that item
(`Rubric.assign`: op, flags, ids) and exits 0 iff every one passes, printing the runner's
diffs. The command grader scores a step all or nothing: split an op into several items
(by flags or ids) for finer partial credit.
"""

from __future__ import annotations

import argparse
import json
import re
import shlex
import sys
from pathlib import Path
from typing import Optional

from . import __version__

CHECKOUT = "actions/checkout@v4"
SETUP_PYTHON = "actions/setup-python@v5"
GRADER = "classroom-resources/autograding-command-grader@v1"
REPORTER = "classroom-resources/autograding-grading-reporter@v1"
DEFAULT_INSTALL = f"python -m pip install cgspec=={__version__}"


def step_id(name: str, taken: set[str]) -> str:
    """A step id GitHub accepts (letters, digits, '-', '_', starting with a letter), unique."""
    base = re.sub(r"[^A-Za-z0-9_-]+", "-", name).strip("-").lower() or "item"
    if not base[0].isalpha():
        base = "item-" + base
    sid, n = base, 2
    while sid in taken:
        sid, n = f"{base}-{n}", n + 1
    taken.add(sid)
    return sid


def q(s: str) -> str:
    """A YAML double-quoted scalar (JSON's string syntax is a subset of it)."""
    return json.dumps(s, ensure_ascii=False)


def workflow(lang: str, rubric_path: Optional[str], install: str, timeout_minutes: int = 10) -> str:
    from .grade.rubric import load as load_rubric
    from .grade.scaffold import KITS
    kit = KITS[lang]
    rubric = load_rubric(rubric_path)
    impl = f"student={kit.command}"
    lines = [
        f"# GitHub Classroom autograding for the cgspec {lang} starter kit (written by cgspec classroom {__version__}).",
        f"# One step per rubric item ({rubric.source}); a step scores its points iff every vector of the item passes.",
        "name: Autograding Tests",
        "'on':",
        "- push",
        "- workflow_dispatch",
        "- repository_dispatch",
        "permissions:",
        "  checks: write",
        "  actions: read",
        "  contents: read",
        "jobs:",
        "  run-autograding-tests:",
        "    runs-on: ubuntu-latest",
        "    if: github.actor != 'github-classroom[bot]'",
        "    steps:",
        "    - name: Checkout code",
        f"      uses: {CHECKOUT}",
        "    - name: Set up Python",
        f"      uses: {SETUP_PYTHON}",
        "      with:",
        "        python-version: '3.12'",
        "    - name: Install cgspec",
        f"      run: {q(install)}",
    ]
    libraries = [p for p in kit.apt if p.endswith("-dev")]     # compilers and JDKs come with ubuntu-latest
    if libraries:
        lines += ["    - name: Install libraries",
                  f"      run: {q('sudo apt-get update -qq && sudo apt-get install -y -qq ' + ' '.join(libraries))}"]
    if kit.build:
        lines += ["    - name: Build", f"      run: {q(kit.build)}"]
    taken: set[str] = set()
    ids = []
    for item in rubric.items:
        sid = step_id(item.name, taken)
        ids.append(sid)
        argv = ["cgspec", "classroom", "--check", item.name, "--impl", impl]
        command = shlex.join(argv + (["--rubric", rubric_path] if rubric_path else []))
        lines += [
            f"    - name: {q(item.name)}",
            f"      id: {sid}",
            f"      uses: {GRADER}",
            "      with:",
            f"        test-name: {q(item.name)}",
            "        setup-command: ''",
            f"        command: {q(command)}",
            f"        timeout: {timeout_minutes}",
            f"        max-score: {int(item.points) if float(item.points).is_integer() else item.points}",
        ]
    lines += ["    - name: Autograding Reporter", f"      uses: {REPORTER}", "      env:"]
    lines += [f"        {sid.upper()}_RESULTS: \"${{{{steps.{sid}.outputs.result}}}}\"" for sid in ids]
    lines += ["      with:", f"        runners: {','.join(ids)}"]
    return "\n".join(lines) + "\n"


def check_item(name: str, impl_spec: str, rubric_path: Optional[str], timeout: float) -> int:
    """Run the vectors of one rubric item; 0 iff all pass (the command grader's verdict)."""
    from .cases import case_files, load_cases, vector_set_hash
    from .grade.rubric import load as load_rubric
    from .impls import parse_impl
    from .report import RunReport, write_text
    from .run import Settings, run_implementation
    rubric = load_rubric(rubric_path)
    matches = [i for i, item in enumerate(rubric.items) if item.name == name]
    if not matches:
        print(f"cgspec classroom: no rubric item named {name!r} ({rubric.source})", file=sys.stderr)
        return 2
    files = case_files()
    by_item, _ = rubric.assign(load_cases(files))
    cases = by_item[matches[0]]
    if not cases:
        print(f"cgspec classroom: rubric item {name!r} selects no vectors", file=sys.stderr)
        return 2
    settings = Settings(level=rubric.level, timeout=timeout, start_timeout=max(timeout, 10.0))
    rep = RunReport([run_implementation(parse_impl(impl_spec), cases, settings)], rubric.level,
                    vector_set_hash(files), [])
    import time
    rep.finished = time.time()
    write_text(rep, sys.stdout, max_failures=rubric.max_failures_shown, color=False)
    return 0 if rep.ok else 1


def add_arguments(p: argparse.ArgumentParser) -> None:
    from .grade.scaffold import KITS
    p.add_argument("--lang", choices=sorted(KITS), help="the starter kit's language (writes the workflow)")
    p.add_argument("--rubric", metavar="FILE", help="TOML or JSON rubric, a path in the student's repository "
                                                     "(default: every op, as cgspec rubric prints)")
    p.add_argument("-o", "--output", default=".github/workflows/classroom.yml", metavar="FILE",
                   help="where to write the workflow (default .github/workflows/classroom.yml; - for stdout)")
    p.add_argument("--install", default=DEFAULT_INSTALL, metavar="CMD",
                   help=f"how the workflow installs cgspec (default {DEFAULT_INSTALL!r}; "
                        "e.g. 'pip install ./cgspec-0.1.0-py3-none-any.whl' for a wheel in the repository)")
    p.add_argument("--step-timeout", type=int, default=10, metavar="MINUTES", help="per grading step (default 10)")
    p.add_argument("--check", metavar="ITEM", help="run one rubric item's vectors (the workflow's step command)")
    p.add_argument("--impl", metavar="LABEL=COMMAND", help="with --check: the program")
    p.add_argument("--timeout", type=float, default=5.0, help="with --check: per-call timeout in seconds")
    p.set_defaults(func=cmd_classroom)


def cmd_classroom(a: argparse.Namespace) -> int:
    if a.check:
        if not a.impl:
            print("cgspec classroom --check needs --impl LABEL=COMMAND", file=sys.stderr)
            return 2
        return check_item(a.check, a.impl, a.rubric, a.timeout)
    if not a.lang:
        print("cgspec classroom: give --lang (to write a workflow) or --check ITEM", file=sys.stderr)
        return 2
    text = workflow(a.lang, a.rubric, a.install, a.step_timeout)
    if a.output == "-":
        sys.stdout.write(text)
        return 0
    out = Path(a.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    print(f"wrote {out}")
    return 0

