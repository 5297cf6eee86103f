"""The grading subcommands of `cgspec`: grade, rubric, scaffold, report, autograder."""

from __future__ import annotations

import argparse
import fnmatch
import json
import os
import sys
import threading
import time
from pathlib import Path
from typing import Optional

from rich.console import Console

from ..cases import case_files, load_cases
from ..impls import parse_impl
from .formats import FORMATS, render, write_csv, write_text
from .grader import GradeOptions, grade_submission
from .rubric import Rubric, RubricError, load as load_rubric, to_toml
from .sandbox import Limits
from .score import Grade, provenance

GRADESCOPE_RESULTS = Path("/autograder/results/results.json")
ALL_FORMATS = {"gradescope": "gradescope.json", "prairielearn": "prairielearn.json", "junit": "junit.xml",
               "json": "grade.json", "csv": "grade.csv", "text": "grade.txt"}


def reference_python_command() -> list[str]:
    """The Python reference's command inside a sandbox: a Python the sandbox user can run (the
    venv's may live where that user cannot go, e.g. pyenv under /root) on the sandbox's lib
    folder, which holds the copy of cgref that `reference_provides` asks for (cgref needs
    nothing but the standard library)."""
    from .sandbox import python_for_sandbox
    return [python_for_sandbox(), "-m", "cgref.driver"]


def reference_provides(name: str) -> list[Path]:
    """What a reference needs copied into the sandbox: the checkout may be in a folder the
    sandbox's user cannot enter (a clone under /root), and with namespaces it is not in view."""
    from ..impls import BUILT
    from ..paths import cgref_path
    return [cgref_path() / "cgref"] if name == "python" else [BUILT[name]]


def _select(cases, globs):
    return [c for c in cases if not globs or any(fnmatch.fnmatchcase(c.op, g) for g in globs)]


def _write(text: str, output: Optional[str], fmt: str) -> Optional[Path]:
    path: Optional[Path] = Path(output) if output else None
    if path is None and fmt == "gradescope" and GRADESCOPE_RESULTS.parent.parent.is_dir():
        path = GRADESCOPE_RESULTS     # inside Gradescope
    if path is None:
        sys.stdout.write(text)
        return None
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def _limits(a: argparse.Namespace) -> Limits:
    return Limits(timeout=a.timeout, start_timeout=a.start_timeout, run_timeout=a.run_timeout,
                  build_timeout=a.build_timeout, memory_mb=a.memory, cpu_seconds=a.cpu, processes=a.processes,
                  file_size_mb=a.file_size, output_mb=a.output_limit, disk_mb=a.disk)


def _platform(a: argparse.Namespace) -> None:
    """--platform: the paths a grading platform's image uses (base paths overridable for tests)."""
    if a.platform == "gradescope":
        base = Path(os.environ.get("CGSPEC_AUTOGRADER_ROOT", "/autograder"))
        a.submission = a.submission or str(base / "submission")
        a.output = a.output or str(base / "results" / "results.json")
        a.format = "gradescope"
    elif a.platform == "prairielearn":
        # PrairieLearn's external grader: the files in /grade/student, results in /grade/results
        base = Path(os.environ.get("CGSPEC_PRAIRIELEARN_ROOT", "/grade"))
        a.submission = a.submission or str(base / "student")
        a.output = a.output or str(base / "results" / "results.json")
        a.format = "prairielearn"
        _prairielearn_data(a, base)


PL_SETTINGS = ("impl", "build", "rubric", "level", "op")


def _prairielearn_settings(doc) -> dict:
    """The settings in data.json's params.cgspec (spec/grading.md#prairielearn), checked: a
    typo must not silently grade by the defaults. ValueError names the problem."""
    if not isinstance(doc, dict):
        raise ValueError("it is not a JSON object")
    params = doc.get("params", {})
    if not isinstance(params, dict):
        raise ValueError("params is not an object")
    cg = params.get("cgspec", {})
    if not isinstance(cg, dict):
        raise ValueError("params.cgspec is not an object")
    unknown = sorted(set(cg) - set(PL_SETTINGS))
    if unknown:
        raise ValueError(f"params.cgspec has unknown keys {', '.join(unknown)} (known: {', '.join(PL_SETTINGS)})")
    for key in ("impl", "build", "rubric"):
        if key in cg and not (isinstance(cg[key], str) and cg[key].strip()):
            raise ValueError(f"params.cgspec.{key} is not a non-empty string")
    if "level" in cg and cg["level"] not in ("strict", "tolerant"):
        raise ValueError(f"params.cgspec.level is {cg['level']!r}, not \"strict\" or \"tolerant\"")
    if "op" in cg:
        ops = [cg["op"]] if isinstance(cg["op"], str) else cg["op"]
        if not (isinstance(ops, list) and ops and all(isinstance(o, str) and o for o in ops)):
            raise ValueError("params.cgspec.op is not an op glob or a non-empty list of them")
        cg = {**cg, "op": ops}
    return cg


def _prairielearn_data(a: argparse.Namespace, base: Path) -> None:
    """PrairieLearn's BASE/data/data.json: what params.cgspec sets, where the command line does
    not (a.platform_data records what happened; a.platform_data_error is the grader's mistake)."""
    path = base / "data" / "data.json"
    a.platform_data_error = None
    if not path.is_file():
        a.platform_data = f"{path}: absent"
        return
    try:
        cg = _prairielearn_settings(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError) as e:      # JSONDecodeError and UnicodeDecodeError are ValueErrors
        a.platform_data = f"{path}: not usable"
        a.platform_data_error = f"PrairieLearn's {path} is not usable: {e}"
        return
    taken, overridden = [], []
    for key in PL_SETTINGS:
        if key not in cg:
            continue
        if getattr(a, key):                 # the command line wins
            overridden.append(key)
        elif key == "impl":
            a.impl = [cg["impl"]]
        elif key == "rubric":               # relative to the PrairieLearn root, like serverFilesCourse/
            a.rubric = str(base / cg["rubric"])
        else:
            setattr(a, key, cg[key])
        if key not in overridden:
            taken.append(key)
    a.platform_data = (f"{path}: read; params.cgspec gave " + (", ".join(taken) or "nothing")
                       + (f" (the command line's {', '.join(overridden)} kept)" if overridden else ""))


def _stamp(a: argparse.Namespace, g: Grade) -> Grade:
    """The platform's data file, in the provenance, when the platform has one."""
    if getattr(a, "platform_data", None):
        g.provenance["platform_data"] = a.platform_data
    return g


def _grader_mistake(a: argparse.Namespace, label: str, command, reason: str, title: str, source: str = "") -> int:
    """The grader's own mistake (an invalid rubric or platform data): exit 2, and still a
    report, so the platform shows the reason instead of a silent zero."""
    print(f"cgspec grade: {reason}", file=sys.stderr)
    bad = Rubric(title, "strict", [], source=source)
    g = _stamp(a, Grade(label, command if isinstance(command, str) else " ".join(command), a.submission, bad, [],
                        provenance("", [], bad, a.seed, "strict"), could_not_run=reason))
    if a.format != "text" and not a.batch:
        _write(render(g, a.format), a.output, a.format)
    return 2


def _watchdog(a: argparse.Namespace, label: str, command, rubric: Rubric, files) -> threading.Timer:
    """At the end of --time-budget, write a report saying "time limit reached" (so the platform
    has one before its own limit kills everything), kill every sandbox, exit."""
    def fire() -> None:
        from .sandbox import LIVE
        for sb in list(LIVE):
            try:
                sb.reap()
            except Exception:       # noqa: BLE001 - the report matters more
                pass
        cmd = command if isinstance(command, str) else " ".join(command)
        prov = provenance("", [str(f) for f in files], rubric, a.seed, rubric.level)
        g = _stamp(a, Grade(label, cmd, a.submission, rubric, [], prov,
                            could_not_run=f"time limit reached: the grader's time budget of {a.time_budget:g} s "
                                          "ran out before the grading finished"))
        if a.output:
            Path(a.output).parent.mkdir(parents=True, exist_ok=True)
            Path(a.output).write_text(render(g, a.format if a.format != "text" else "json"), encoding="utf-8")
        print(f"cgspec grade: {g.could_not_run}", file=sys.stderr)
        os._exit(1)
    t = threading.Timer(a.time_budget, fire)
    t.daemon = True
    t.start()
    return t


def cmd_grade(a: argparse.Namespace) -> int:
    err = Console(stderr=True, highlight=False)
    _platform(a)
    started = time.monotonic()
    if getattr(a, "platform_data_error", None):
        return _grader_mistake(a, "submission", a.impl[0] if a.impl else "", a.platform_data_error,
                               "invalid platform data")
    if len(a.impl) != 1:
        print("cgspec grade: give exactly one --impl (LABEL=COMMAND, or python/cpp/rust)", file=sys.stderr)
        return 2
    spec = a.impl[0]
    provide = [Path(p) for p in a.provide]
    if "=" in spec:
        label, command = spec.split("=", 1)
    elif spec == "python" and not a.no_sandbox:
        label, command = "python", reference_python_command()
        provide += reference_provides("python")
    elif spec in ("cpp", "rust") and not a.no_sandbox:
        parse_impl(spec)                        # says so when it is not built
        label, command = spec, '"$CGSPEC_LIB/cgref-driver"'
        provide += reference_provides(spec)
    else:
        impl = parse_impl(spec)
        label, command = impl.label, impl.command
    files = case_files(a.cases)
    cases = _select(load_cases(files), a.op)
    if not cases:
        print("cgspec grade: no cases selected", file=sys.stderr)
        return 2
    try:
        rubric = load_rubric(a.rubric)
    except RubricError as e:
        return _grader_mistake(a, label, command, f"the grader's rubric is invalid: {e}",
                               "invalid rubric", str(a.rubric))
    if a.level:
        rubric.level = a.level
    if a.op:   # --op narrows the rubric too: items of other ops are not this run's business
        rubric.items = [i for i in rubric.items if any(fnmatch.fnmatchcase(i.op, g) for g in a.op)]
    opts = GradeOptions(limits=_limits(a), build=a.build, sandbox=not a.no_sandbox, allow_network=a.allow_network,
                        in_place=a.in_place, seed=a.seed, window=a.window, keep_workdir=a.keep_workdir,
                        provide=tuple(provide), insecure=a.insecure_same_user,
                        require_network_isolation=a.require_network_isolation)
    watchdog = None
    if a.time_budget:
        # the run ends early enough for the report to be written inside the budget
        opts.deadline = started + max(1.0, a.time_budget - min(30.0, a.time_budget / 10))
        if not a.batch:
            watchdog = _watchdog(a, label, command, rubric, files)
    if a.batch:
        from .batch import grade_batch
        if not a.submission:
            print("cgspec grade --batch: give the folder of submissions", file=sys.stderr)
            return 2
        if a.format not in ("csv", "json"):
            print("cgspec grade --batch: --format csv (one row per submission) or json; per-submission reports "
                  "go to --reports DIR in --report-format", file=sys.stderr)
            return 2
        done = lambda g: None if a.quiet else err.print(g.summary_line(), markup=False)  # noqa: E731
        grades = grade_batch(a.submission, command, cases, files, rubric, opts, a.jobs,
                             Path(a.reports) if a.reports else None, a.report_format, done, a.scheduler)
        if a.format == "csv":
            import io
            buf = io.StringIO()
            write_csv(grades, buf)
            text = buf.getvalue()
        else:
            from .formats import as_json
            text = json.dumps([as_json(g) for g in grades], indent=1, allow_nan=False) + "\n"
        where = _write(text, a.output, a.format)
        if where and not a.quiet:
            err.print(f"{len(grades)} submissions graded; {a.format} written to {where}", markup=False)
        return 0 if all(g.gradable for g in grades) else 1
    g = _stamp(a, grade_submission(label, command, a.submission, cases, files, rubric, opts))
    if watchdog is not None:
        watchdog.cancel()
    if a.all_formats:
        folder = Path(a.all_formats)
        folder.mkdir(parents=True, exist_ok=True)
        for fmt, name in ALL_FORMATS.items():
            (folder / name).write_text(render(g, fmt), encoding="utf-8")
        if not a.quiet:
            err.print(f"every format written to {folder}: {', '.join(ALL_FORMATS.values())}", markup=False)
    where = _write(render(g, a.format), a.output, a.format)
    if not a.quiet and (where is not None or a.format != "text"):
        write_text(g, sys.stderr)
        if where:
            err.print(f"{a.format} written to {where}", markup=False)
    return 0 if g.gradable else 1


def cmd_rubric(a: argparse.Namespace) -> int:
    try:
        r = load_rubric(a.check)
    except RubricError as e:
        print(e, file=sys.stderr)
        return 1
    if a.check:
        print(f"ok: {a.check}: {len(r.items)} items, {sum(i.points for i in r.items):g} points before scaling")
        return 0
    if a.format == "json":
        doc = {"title": r.title, "level": r.level, "items": [i.as_dict() for i in r.items]}
        print(json.dumps(doc, indent=1))
    else:
        print(to_toml(r))
    return 0


def cmd_scaffold(a: argparse.Namespace) -> int:
    from .scaffold import scaffold
    try:
        out = scaffold(a.lang, Path(a.dir), force=a.force)
    except FileExistsError as e:
        print(f"cgspec scaffold: {e}", file=sys.stderr)
        return 2
    print(f"wrote a {a.lang} starter kit to {out}; see {out / 'README.md'}")
    return 0


def cmd_report(a: argparse.Namespace) -> int:
    from .html import write_html
    doc = json.loads(Path(a.results).read_text(encoding="utf-8"))
    out = Path(a.output)
    write_html(doc, out, title=a.title)
    print(f"wrote {out}")
    return 0


def cmd_autograder(a: argparse.Namespace) -> int:
    from .autograder import write_autograder
    out = write_autograder(Path(a.output), lang=a.lang, command=a.command, build=a.build, rubric=a.rubric,
                           cases=a.cases, grade_args=a.grade_args)
    print(f"wrote the Gradescope autograder {out} (setup.sh, run_autograder, cgspec); upload it as the "
          "assignment's autograder")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    g = sub.add_parser("grade", help="grade a submission (or a folder of them) for a grading platform",
                       description="Run a student's program in a sandbox against the vectors and score it by a rubric.")
    g.add_argument("submission", nargs="?", help="the submission folder (with --batch: a folder of submission folders)")
    g.add_argument("--impl", action="append", default=[], metavar="LABEL=COMMAND",
                   help="the program: LABEL=COMMAND (run with sh -c in the submission folder), or python/cpp/rust")
    g.add_argument("--build", metavar="CMD", help="build command, run first in the submission folder, in the sandbox")
    g.add_argument("--rubric", metavar="FILE", help="TOML or JSON rubric (default: every op, 10 points each)")
    g.add_argument("--cases", action="append", default=[], metavar="PATH", help="vector file or folder (repeatable)")
    g.add_argument("--op", action="append", default=[], metavar="GLOB", help="only ops matching (repeatable)")
    g.add_argument("--format", choices=FORMATS, default="gradescope")
    g.add_argument("--output", metavar="FILE", help="where to write it (default stdout; in Gradescope "
                                                   f"{GRADESCOPE_RESULTS} for --format gradescope)")
    g.add_argument("--all-formats", metavar="DIR", help="also write every format into DIR (gradescope.json, "
                   "prairielearn.json, junit.xml, grade.json, grade.csv, grade.txt) from the one run")
    g.add_argument("--level", choices=("strict", "tolerant"), help="override the rubric's level")
    g.add_argument("--seed", type=int, help="shuffle the order the vectors are sent in (recorded in the report)")
    g.add_argument("--batch", action="store_true", help="SUBMISSION is a folder of submissions: one CSV row each")
    g.add_argument("--jobs", type=int, default=0, help="submissions graded at once with --batch (default: cores)")
    g.add_argument("--scheduler", metavar="ADDRESS",
                   help="with --batch: grade on the Dask cluster at ADDRESS, or a LocalCluster of N workers "
                        "here with local:N (needs cgspec[dask]; each worker needs the same checkout and builds)")
    g.add_argument("--reports", metavar="DIR", help="with --batch: write each submission's report here")
    g.add_argument("--report-format", choices=[f for f in FORMATS if f != "csv"], default="json")
    s = g.add_argument_group("sandbox")
    s.add_argument("--timeout", type=float, default=5.0, help="per-call timeout, s (default 5)")
    s.add_argument("--start-timeout", type=float, default=10.0, help="hello timeout, s (default 10)")
    s.add_argument("--run-timeout", type=float, default=300.0, help="whole-run timeout, s (default 300)")
    s.add_argument("--build-timeout", type=float, default=180.0, help="build timeout, s (default 180)")
    s.add_argument("--memory", type=int, default=2048, help="address-space limit, MiB (default 2048)")
    s.add_argument("--cpu", type=int, default=300, help="CPU limit per process, s (default 300)")
    s.add_argument("--processes", type=int, default=64, help="process and thread limit (default 64)")
    s.add_argument("--file-size", type=int, default=64, help="largest file the program may write, MiB (default 64)")
    s.add_argument("--output-limit", type=float, default=16.0, help="stdout+stderr cap, MiB (default 16)")
    s.add_argument("--allow-network", action="store_true",
                   help="do not isolate the program's network (trusted programs only; the report says so)")
    s.add_argument("--require-network-isolation", action="store_true",
                   help="refuse to grade where no network namespace can be made (default: grade, and say "
                        "'network NOT isolated' in the report)")
    s.add_argument("--insecure-same-user", action="store_true",
                   help="grade even where the program could read the vectors (no namespaces and no uid to "
                        "switch to, or the grader's files readable by others); the report says "
                        "'answers readable by the program'")
    s.add_argument("--provide", action="append", default=[], metavar="PATH",
                   help="a file or folder the program may use, copied read-only into the sandbox "
                        "($CGSPEC_LIB, also on PYTHONPATH); repeatable")
    s.add_argument("--disk", type=int, default=1024,
                   help="disk cap for everything the program writes, MiB (default 1024)")
    s.add_argument("--no-sandbox", action="store_true", help="run the program as is (trusted code only)")
    s.add_argument("--in-place", action="store_true", help="run in the submission folder itself, not a private copy")
    s.add_argument("--keep-workdir", action="store_true", help="keep the private working copy (debugging)")
    g.add_argument("--platform", choices=("gradescope", "prairielearn"),
                   help="use the platform's paths: Gradescope /autograder/submission -> /autograder/results/"
                        "results.json (CGSPEC_AUTOGRADER_ROOT), PrairieLearn /grade/student -> "
                        "/grade/results/results.json (CGSPEC_PRAIRIELEARN_ROOT), settings missing from the "
                        "command line from /grade/data/data.json's params.cgspec")
    g.add_argument("--time-budget", type=float, metavar="S",
                   help="the whole grading's time: build and run end early enough to write the report in time, "
                        "and a watchdog writes a 'time limit reached' report at S (the autograder: 540)")
    g.add_argument("--window", type=int, default=64, help=argparse.SUPPRESS)
    g.add_argument("--quiet", action="store_true", help="no summary on stderr")
    g.set_defaults(func=cmd_grade)

    r = sub.add_parser("rubric", help="print the default rubric (every op) as TOML, or check a rubric file")
    r.add_argument("--check", metavar="FILE", help="validate this rubric against the schema and the catalogue")
    r.add_argument("--format", choices=("toml", "json"), default="toml")
    r.set_defaults(func=cmd_rubric)

    sc = sub.add_parser("scaffold", help="write a student starter kit (protocol driver + one stub per op)")
    sc.add_argument("--lang", choices=("python", "cpp", "rust", "java"), required=True)
    sc.add_argument("dir", help="the folder to write (must be empty or new, unless --force)")
    sc.add_argument("--force", action="store_true", help="write into a non-empty folder")
    sc.set_defaults(func=cmd_scaffold)

    rp = sub.add_parser("report", help="a self-contained HTML report from `run --format json` or `grade --format json`")
    rp.add_argument("results", help="RESULTS.json")
    rp.add_argument("-o", "--output", default="report.html")
    rp.add_argument("--title", default=None)
    rp.set_defaults(func=cmd_report)

    ag = sub.add_parser("autograder", help="write a Gradescope autograder zip (setup.sh + run_autograder)")
    ag.add_argument("--lang", choices=("python", "cpp", "rust", "java"), required=True,
                    help="the language of the starter kit the students use (sets build and command)")
    ag.add_argument("--command", help="override the program's command (default: the starter kit's)")
    ag.add_argument("--build", help="override the build command (default: the starter kit's)")
    ag.add_argument("--rubric", help="the rubric to bundle (default: every op)")
    ag.add_argument("--cases", action="append", default=[], metavar="PATH",
                    help="vectors to bundle (default cases/; repeatable, e.g. private vectors)")
    ag.add_argument("--grade-args", default="", help="more `cgspec grade` options, e.g. '--timeout 2 --memory 1024'")
    ag.add_argument("-o", "--output", default="autograder.zip")
    ag.set_defaults(func=cmd_autograder)
