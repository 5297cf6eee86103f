"""The `cgspec` command: run, list, validate (DESIGN.md, "The cgspec command")."""

from __future__ import annotations

import argparse
import fnmatch
import json
import sys
import time
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Optional

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from . import __version__
from .cases import case_files, display_path, load_cases, vector_set_hash
from .catalogue import catalogue
from .impls import available_references, parse_impl
from .report import RunReport, write_json, write_junit, write_text
from .run import Implementation, Settings, hello_only, run_implementation
from .validate import validate_files


def _impls(specs: list[str]) -> list[Implementation]:
    return [parse_impl(s) for s in specs] if specs else available_references()


def _select(cases, op_globs: list[str]):
    if not op_globs:
        return cases
    return [c for c in cases if any(fnmatch.fnmatchcase(c.op, g) for g in op_globs)]


def cmd_run(a: argparse.Namespace) -> int:
    files = case_files(a.cases)
    loaded = load_cases(files)
    cases = _select(loaded, a.op)
    known = None
    if a.known_failures:
        from .known_failures import load
        known = load(a.known_failures)      # before the run: a bad list is a usage error at once
    if not cases:
        print("no cases selected", file=sys.stderr)
        return 2
    impls = _impls(a.impl)
    settings = Settings(level=a.level, timeout=a.timeout, start_timeout=max(a.timeout, a.start_timeout),
                        window=a.window)
    rep = RunReport([], a.level, vector_set_hash(files), [display_path(f) for f in files])
    err = Console(stderr=True)
    show_progress = err.is_terminal and not a.quiet
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=err, disable=not show_progress, transient=True) as progress:
        tasks = {i.label: progress.add_task(i.label, total=len(cases)) for i in impls}

        def one(impl: Implementation):
            return run_implementation(impl, cases, settings,
                                      lambda n, t=tasks[impl.label]: progress.advance(t, n))

        with ThreadPoolExecutor(max_workers=len(impls)) as pool:
            rep.runs = list(pool.map(one, impls))
    rep.finished = time.time()
    verdict = None
    if known is not None:
        from .known_failures import apply
        verdict = apply(known, rep.runs, {c.id for c in loaded})
    writers = {"json": write_json, "junit": write_junit}
    if a.output:
        with open(a.output, "w", encoding="utf-8") as out:
            if a.format == "text":
                write_text(rep, out, a.max_failures, color=False)
            else:
                writers[a.format](rep, out)
        if not a.quiet:
            write_text(rep, sys.stdout, a.max_failures)
    elif a.format == "text":
        write_text(rep, sys.stdout, a.max_failures)
    else:
        writers[a.format](rep, sys.stdout)
    if a.write_known_failures:
        from .known_failures import template
        Path(a.write_known_failures).write_text(template(rep.all_results()), encoding="utf-8")
    if verdict is not None:
        for line in verdict.lines():
            print(line, file=sys.stderr)
        if verdict.problems(a.strict_known_failures):
            print("the known-failures list is out of date (--strict-known-failures)", file=sys.stderr)
            return 1
    return 0 if rep.ok else 1


def cmd_list(a: argparse.Namespace) -> int:
    cat = catalogue()
    counts = Counter(c.op for c in load_cases(case_files(a.cases)))
    impls = _impls(a.impl)
    hellos = {i.label: hello_only(i, Settings(timeout=a.timeout, start_timeout=a.timeout)) for i in impls}
    table = Table(title=f"cgspec catalogue {cat.version}")
    table.add_column("op", style="bold")
    table.add_column("vectors", justify="right")
    for label in hellos:
        table.add_column(label)
    for name in sorted(set(cat.ops) | set(counts)):
        marks = []
        for label, hello in hellos.items():
            if hello is None:
                marks.append("[magenta]no hello[/]")
            else:
                marks.append("[green]yes[/]" if name in hello.get("ops", []) else "[yellow]no[/]")
        table.add_row(name if name in cat.ops else f"{name} [red](not in catalogue)[/]", str(counts[name]), *marks)
    Console().print(table)
    return 0


def cmd_validate(a: argparse.Namespace) -> int:
    files = case_files(a.cases)
    problems, n = validate_files(files)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problems in {len(files)} files ({n} cases)")
        return 1
    print(f"ok: {len(files)} files, {n} cases, ids unique, every file matches the schema and the catalogue")
    return 0


def cmd_fuzz(a: argparse.Namespace) -> int:
    from .client import Client
    from .fuzz import PROFILES, fuzz_op, write_regression

    cat = catalogue()
    ops = [o for o in sorted(cat.ops) if not a.op or any(fnmatch.fnmatchcase(o, g) for g in a.op)]
    if not ops:
        print("no ops selected", file=sys.stderr)
        return 2
    impls = _impls(a.impl)
    examples = a.examples or PROFILES[a.profile]
    settings = Settings(level=a.level, timeout=a.timeout, start_timeout=max(a.timeout, 10.0))
    clients = [Client(i, settings) for i in impls]
    console = Console()
    console.print(f"cgspec fuzz · profile {a.profile} · {examples} examples per op (+{max(examples // 4, 20)} "
                  f"non-finite) · seed {a.seed} · level {a.level} · {', '.join(i.label for i in impls)}")
    table = Table(title="differential fuzzing")
    for col in ("op", "inputs", "examples", "compared", "results", "examples/s", "verdict"):
        table.add_column(col)
    found = 0
    total_examples, total_seconds = 0, 0.0
    try:
        for op in ops:
            for nonfinite in (False, True):
                n = max(examples // 4, 20) if nonfinite else examples
                f = fuzz_op(op, clients, n, a.seed, a.level, nonfinite)
                total_examples += f.examples
                total_seconds += f.seconds
                verdict = "[green]agree[/]"
                if f.problem:
                    found += 1
                    where = write_regression(f, a.seed) if a.write else "not written (--no-write)"
                    verdict = f"[red]{f.problem}[/]\n  args {json.dumps(f.args)[:300]}\n  → {where}"
                table.add_row(op, "non-finite" if nonfinite else "finite", str(f.examples), str(f.compared),
                              str(f.results), f"{f.rate:.0f}", verdict)
    finally:
        for c in clients:
            c.close()
    console.print(table)
    rate = total_examples / total_seconds if total_seconds else 0.0
    console.print(f"{total_examples} differential examples in {total_seconds:.1f} s: "
                  f"{rate:.0f} examples/s across {len(impls)} implementations; {found} problems")
    return 1 if found else 0


def cmd_data_dir(a: argparse.Namespace) -> int:
    from .paths import ROOT
    print(ROOT)
    return 0


class VersionAction(argparse.Action):
    """Runner, catalogue (suite) and vector-set hash: what a report needs to be reproduced."""

    def __init__(self, option_strings, dest, **kw):
        super().__init__(option_strings, dest, nargs=0, help="print runner, catalogue and vector-set versions")

    def __call__(self, parser, namespace, values, option_string=None):
        from .paths import CASES
        files = case_files([CASES])
        print(f"cgspec runner {__version__}\n"
              f"catalogue {catalogue().version} (protocol {catalogue().protocol})\n"
              f"vectors sha256 {vector_set_hash(files)} ({len(files)} files, {len(load_cases(files))} cases, {CASES})")
        parser.exit()


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="cgspec", description="cgspec conformance runner")
    p.add_argument("--version", action=VersionAction)
    sub = p.add_subparsers(dest="command", required=True)

    def common(sp: argparse.ArgumentParser, impls: bool = True, cases: bool = True) -> None:
        if cases:
            sp.add_argument("--cases", action="append", default=[], metavar="PATH",
                            help="vector file or folder (repeatable; default cases/)")
        if impls:
            sp.add_argument("--impl", action="append", default=[], metavar="NAME|LABEL=COMMAND",
                            help="python, cpp, rust, or LABEL=COMMAND (repeatable; default: every built reference)")
            sp.add_argument("--timeout", type=float, default=5.0, help="per-call timeout in seconds (default 5)")

    r = sub.add_parser("run", help="run vectors on implementations")
    common(r)
    r.add_argument("--op", action="append", default=[], metavar="GLOB", help="only ops matching (repeatable)")
    r.add_argument("--level", choices=("strict", "tolerant"), default="strict")
    r.add_argument("--format", choices=("text", "json", "junit"), default="text")
    r.add_argument("--output", metavar="FILE", help="write the report here (text summary still on stdout)")
    r.add_argument("--max-failures", type=int, default=25, help="non-passing cases shown per implementation in text")
    r.add_argument("--start-timeout", type=float, default=10.0, help="seconds to wait for hello (default 10)")
    r.add_argument("--window", type=int, default=64, help="calls in flight (default 64)")
    r.add_argument("--quiet", action="store_true", help="no progress bar; with --output, no text summary")
    r.add_argument("--known-failures", metavar="FILE",
                   help="TOML/JSON of vector ids expected to fail, each with a reason: they do not fail the run")
    r.add_argument("--strict-known-failures", action="store_true",
                   help="a listed vector that passes (stale) or is not in the vector set fails the run")
    r.add_argument("--write-known-failures", metavar="FILE",
                   help="write every non-passing vector of this run as a known-failures file to fill in")
    r.set_defaults(func=cmd_run)

    ls = sub.add_parser("list", help="ops, vector counts, and which implementations support each")
    common(ls)
    ls.set_defaults(func=cmd_list)

    v = sub.add_parser("validate", help="every vector file against the schema and the catalogue")
    common(v, impls=False)
    v.set_defaults(func=cmd_validate)

    fz = sub.add_parser("fuzz", help="differential fuzzing across implementations (hypothesis)")
    common(fz, cases=False)
    fz.add_argument("--op", action="append", default=[], metavar="GLOB", help="only ops matching (repeatable)")
    fz.add_argument("--examples", type=int, default=0, help="examples per op (default: the profile's)")
    fz.add_argument("--seed", type=int, default=0, help="hypothesis seed (default 0)")
    fz.add_argument("--level", choices=("strict", "tolerant"), default="strict")
    fz.add_argument("--profile", choices=("ci", "long"), default="ci")
    fz.add_argument("--no-write", dest="write", action="store_false",
                    help="do not write shrunk failures as regression vectors")
    fz.set_defaults(func=cmd_fuzz)

    dd = sub.add_parser("data-dir", help="print the folder holding spec/ and cases/ (for CGSPEC_DATA in gtest / cargo test)")
    dd.set_defaults(func=cmd_data_dir)

    cl = sub.add_parser("classroom", help="write a GitHub Classroom autograding workflow for a starter kit")
    from .classroom import add_arguments as add_classroom_arguments
    add_classroom_arguments(cl)

    # grading: grade, rubric, scaffold, report, autograder (spec/grading.md)
    from .grade.commands import add_commands as add_grade_commands
    add_grade_commands(sub)
    return p


def main(argv: Optional[list[str]] = None) -> int:
    a = build_parser().parse_args(argv)
    try:
        return a.func(a)
    except (FileNotFoundError, ValueError) as e:
        print(f"cgspec: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
