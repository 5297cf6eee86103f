"""The `cgspec` command: run vectors on implementations (spec/protocol.md, spec/cases.md), list the ops,
validate the vector files, fuzz implementations against each other; `cgspec --help` for the rest."""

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


def _impls(specs: list[str]) -> list[Implementation]:
    return [parse_impl(s) for s in specs] if specs else available_references()


def _select(cases, op_globs: list[str]):
    if not op_globs:
        return cases
    return [c for c in cases if any(fnmatch.fnmatchcase(c.op, g) for g in op_globs)]


def cmd_run(a: argparse.Namespace) -> int:
    files = case_files(a.cases)
    digest = vector_set_hash(files)
    loaded = load_cases(files, digest)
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
                        window=a.window, max_failed_sessions=a.max_failed_sessions)
    rep = RunReport([], a.level, digest, [display_path(f) for f in files])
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
                write_text(rep, out, a.max_failures, color=False, max_per_op=a.max_failures_per_op)
            else:
                writers[a.format](rep, out)
        if not a.quiet:
            write_text(rep, sys.stdout, a.max_failures, max_per_op=a.max_failures_per_op)
    elif a.format == "text":
        write_text(rep, sys.stdout, a.max_failures, max_per_op=a.max_failures_per_op)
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
    from .validate import validate_files   # jsonschema: imported only for this command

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
    import os

    from .fuzz import PROFILES, merge, run_shards, shards_for, write_regression

    cat = catalogue()
    ops = [o for o in sorted(cat.ops) if not a.op or any(fnmatch.fnmatchcase(o, g) for g in a.op)]
    if not ops:
        print("no ops selected", file=sys.stderr)
        return 2
    impl_specs = a.impl or [i.label for i in available_references()]
    for spec in impl_specs:
        parse_impl(spec)                 # a bad --impl fails here, not in a worker
    examples = a.examples or PROFILES[a.profile]
    workers = a.workers if a.workers is not None else (os.cpu_count() or 1)
    shards = shards_for(ops, impl_specs, examples, a.seed, a.level, a.timeout, a.seconds, a.seed_ranges)
    workers = min(workers, len(shards))
    console = Console()
    budget = f" · {a.seconds:g} s budget" if a.seconds else ""
    where = f"Dask {a.scheduler}" if a.scheduler else f"{workers} worker process{'es' if workers > 1 else ''}"
    console.print(f"cgspec fuzz · profile {a.profile} · {examples} examples per op (+{max(examples // 4, 20)} "
                  f"non-finite) · seed {a.seed}{budget} · level {a.level} · {', '.join(impl_specs)} · "
                  f"{len(shards)} shards on {where}")
    started = time.monotonic()
    with Progress(TextColumn("{task.description}"), TextColumn("{task.completed:>9,.0f} examples"),
                  TextColumn("{task.fields[rate]:>7,.0f}/s"), TextColumn("{task.fields[problems]} problems"),
                  TextColumn("{task.fields[shards]}"), TimeElapsedColumn(), console=console, transient=True,
                  disable=not console.is_terminal) as progress:
        task = progress.add_task("fuzz", total=None, rate=0.0, problems=0, shards=f"0/{len(shards)} shards")
        done = {"shards": 0, "problems": 0}

        def advance(n: int) -> None:
            progress.update(task, advance=n,
                            rate=progress.tasks[0].completed / max(time.monotonic() - started, 1e-9))

        def finished(f) -> None:
            done["shards"] += 1
            done["problems"] += f.problem is not None
            if workers > 1 or a.scheduler:
                advance(f.examples)
            progress.update(task, description=f.op, problems=done["problems"],
                            shards=f"{done['shards']}/{len(shards)} shards")
        results = merge(shards, run_shards(shards, workers, a.scheduler, finished, advance))
    for f in results:
        if f.problem:
            f.written = write_regression(f, f.seeds[-1]) if a.write else "not written (--no-write)"
    print_fuzz_report(console, results, time.monotonic() - started, len(impl_specs))
    return 1 if any(f.problem for f in results) else 0


def print_fuzz_report(console: Console, results, wall: float, n_impls: int) -> None:
    """The summary table, then each problem in full (its input and every answer, unwrapped)."""
    table = Table(title="differential fuzzing")
    for col in ("op", "inputs", "examples", "drawn", "compared", "results", "examples/s", "verdict"):
        table.add_column(col, no_wrap=col != "verdict")
    for f in results:
        verdict = f"[red]problem {sum(1 for g in results[:results.index(f) + 1] if g.problem)}[/]" if f.problem \
            else "[green]agree[/]"
        table.add_row(f.op, "non-finite" if f.nonfinite else "finite", str(f.examples), str(f.drawn), str(f.compared),
                      str(f.results), f"{f.rate:.0f}", verdict)
    console.print(table)
    problems = [f for f in results if f.problem]
    for k, f in enumerate(problems, 1):
        console.rule(f"problem {k}: {f.op} ({'non-finite' if f.nonfinite else 'finite'} inputs, seed {f.seeds[-1]})")
        console.print(f.problem, markup=False, soft_wrap=True)
        console.print("args:", markup=False)
        console.print(json.dumps(f.args, indent=1), markup=False, soft_wrap=True)
        for label, answer in f.answers.items():
            console.print(f"{label} answers: {answer}", markup=False, soft_wrap=True)
        console.print(f"→ {f.written}", markup=False, soft_wrap=True)
    total = sum(f.examples for f in results)
    console.print(f"{total} differential examples in {wall:.1f} s: {total / wall if wall else 0:.0f} examples/s "
                  f"across {n_impls} implementations; {len(problems)} problems")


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


CORE_COMMANDS = ("run", "list", "validate", "fuzz")


def build_parser(argv: Optional[list[str]] = None) -> argparse.ArgumentParser:
    """The parser; the grading commands are left out (and not imported, which saves start-up
    time) when argv names a core command."""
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
    r.add_argument("--max-failures-per-op", type=int, default=None, metavar="N",
                   help="at most N non-passing cases shown per op (so one broken op does not hide the others)")
    r.add_argument("--start-timeout", type=float, default=10.0, help="seconds to wait for hello (default 10)")
    r.add_argument("--window", type=int, default=256, help="calls in flight (default 256)")
    r.add_argument("--max-failed-sessions", type=int, default=Settings.max_failed_sessions, metavar="N",
                   help="give up on an implementation after N sessions in a row end in a crash, timeout or "
                        "protocol error, each after fewer than 16 answers; the rest is reported not-run "
                        f"(default {Settings.max_failed_sessions}; 0: never)")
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
    fz.add_argument("--seconds", type=float, default=0.0, metavar="N",
                    help="a time budget: each op gets its share of N seconds, in rounds of the profile's "
                         "examples with seeds SEED, SEED+1, ... (default: one round)")
    fz.add_argument("--workers", type=int, default=None, metavar="N",
                    help="worker processes to shard over (default: one per core; 1: in this process)")
    fz.add_argument("--scheduler", metavar="ADDRESS",
                    help="run the shards on the Dask cluster at ADDRESS (tcp://host:8786), or on a "
                         "LocalCluster of N workers here with local:N (needs cgspec[dask])")
    fz.add_argument("--seed-ranges", type=int, default=1, metavar="K",
                    help="cut each op into K seed ranges (shards), each with 1/K of the examples")
    fz.add_argument("--no-write", dest="write", action="store_false",
                    help="do not write shrunk failures as regression vectors")
    fz.set_defaults(func=cmd_fuzz)

    dd = sub.add_parser("data-dir", help="print the folder holding spec/ and cases/ (for CGSPEC_DATA in gtest / cargo test)")
    dd.set_defaults(func=cmd_data_dir)

    cl = sub.add_parser("classroom", help="write a GitHub Classroom autograding workflow for a starter kit")
    from .classroom import add_arguments as add_classroom_arguments
    add_classroom_arguments(cl)

    # grading: grade, rubric, scaffold, report, autograder (spec/grading.md)
    if not (argv and argv[0] in CORE_COMMANDS):
        from .grade.commands import add_commands as add_grade_commands
        add_grade_commands(sub)
        from .gallery import add_command as add_gallery_command
        add_gallery_command(sub)
    return p


def main(argv: Optional[list[str]] = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    a = build_parser(argv).parse_args(argv)
    try:
        return a.func(a)
    except (FileNotFoundError, ValueError) as e:
        print(f"cgspec: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
