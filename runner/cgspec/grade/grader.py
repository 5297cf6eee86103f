"""Grading one submission: sandbox, build, run, score (spec/grading.md#flow).

Whatever happens — the sandbox refused, the build failed, the program never said hello,
crashed or timed out on every vector — the result is a Grade that every format can
write, with a visible "could not run" test giving the reason; never a silent zero.
"""

from __future__ import annotations

import random
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional, Sequence, Union

from ..cases import Case, display_path, vector_set_hash
from ..run import CaseResult, Settings, run_implementation
from .rubric import Rubric
from .sandbox import Limits, Sandbox, SandboxError
from .score import Grade, detect_could_not_run, provenance, score_items


@dataclass
class GradeOptions:
    limits: Limits = field(default_factory=Limits)
    build: Optional[str] = None             # the build command, run in the submission folder
    sandbox: bool = True
    allow_network: bool = False
    in_place: bool = False
    seed: Optional[int] = None              # shuffles the order the vectors are sent in
    window: int = 64
    keep_workdir: bool = False
    provide: tuple[Path, ...] = ()          # files the program may use, copied into the sandbox
    insecure: bool = False                  # --insecure-same-user
    require_network_isolation: bool = False
    deadline: Optional[float] = None        # time.monotonic() by which the run must be over (--time-budget)


def protected_paths(files: Sequence[Path], rubric: Rubric) -> list[Path]:
    """What must be out of the program's reach: the vectors, the rubric, the runner and the
    references (the runner's oracles and the references compute the answers)."""
    from .. import __file__ as runner_init
    from ..paths import ROOT
    out = [Path(f) for f in files]
    if rubric.source and Path(rubric.source).is_file():
        out.append(Path(rubric.source))
    out += [Path(runner_init).parent, Path(runner_init).parent / "oracle", ROOT / "impl-python" / "cgref", ROOT / "cases"]
    return [p for p in out if p.exists()]


def command_text(command: Union[str, Sequence[str]]) -> str:
    return command if isinstance(command, str) else " ".join(command)


def grade_submission(label: str, command: Union[str, Sequence[str]], submission: Optional[Union[str, Path]],
                     cases: list[Case], files: list[Path], rubric: Rubric, opts: GradeOptions,
                     progress: Optional[Callable[[int], None]] = None) -> Grade:
    started = time.time()
    t0 = time.monotonic()
    by_item, ungraded = rubric.assign(cases)
    graded_cases = [c for i in sorted(by_item) for c in by_item[i]]
    g = Grade(label, command_text(command), str(submission) if submission else None, rubric, [],
              provenance(vector_set_hash(files), [display_path(f) for f in files], rubric, opts.seed, rubric.level),
              started=started)
    if ungraded:
        g.notes.append(f"{len(ungraded)} vectors are graded by no rubric item (ops: "
                       f"{', '.join(sorted({c.op for c in ungraded}))}); they were not run")

    def finish(results: dict[str, CaseResult]) -> Grade:
        rs = {i: [results[c.id] for c in cs if c.id in results] for i, cs in by_item.items()}
        # cases never run (could not run before the run started) count as failed, with the reason
        for i, cs in by_item.items():
            for c in cs:
                if c.id not in results:
                    rs[i].append(CaseResult(label, c, "crash", note=g.could_not_run or "not run"))
        g.items, notes = score_items(rubric, rs)
        g.notes.extend(notes)
        g.seconds = time.monotonic() - t0
        return g

    sandbox: Optional[Sandbox] = None
    try:
        try:
            sandbox = Sandbox.create(submission, opts.limits, opts.allow_network, opts.sandbox, opts.in_place,
                                     protected=protected_paths(files, rubric), provide=opts.provide,
                                     insecure=opts.insecure,
                                     require_network_isolation=opts.require_network_isolation)
        except (SandboxError, OSError) as e:
            g.could_not_run = f"the grader's sandbox could not be set up: {e}"
            g.provenance["sandbox"] = f"refused: {e}"
            g.provenance["sandbox_layers"] = []
            return finish({})
        g.sandbox = sandbox.describe()
        g.provenance["sandbox"] = sandbox.summary()
        g.provenance["sandbox_layers"] = sandbox.layer_list()
        if opts.build:
            build_timeout = opts.limits.build_timeout
            if opts.deadline is not None:
                build_timeout = max(1.0, min(build_timeout, opts.deadline - time.monotonic()))
            b = sandbox.build(opts.build, build_timeout)
            g.build = b.as_dict()
            if not b.ok:
                g.could_not_run = f"the build failed: `{opts.build}`: {b.status}"
                return finish({})
        # Two runs: the vectors whose tests students see now first, then the rest in a fresh
        # process. Everything the program says on a visible test (its answers, messages and
        # output) is then written before it has seen one hidden vector's args.
        shown = {c.id for i, cs in by_item.items() if rubric.shows_now(rubric.items[i]) for c in cs}
        phases = [[c for c in graded_cases if c.id in shown], [c for c in graded_cases if c.id not in shown]]
        if opts.seed is not None:
            rng = random.Random(opts.seed)
            for ph in phases:
                rng.shuffle(ph)
        deadline = time.monotonic() + opts.limits.run_timeout
        if opts.deadline is not None and opts.deadline < deadline:
            deadline = opts.deadline
            g.notes.append(f"the time budget leaves the run {max(0.0, deadline - time.monotonic()):.0f} s")
        impl = sandbox.implementation(label, command)
        run = None
        for ph in phases:
            if not ph:
                continue
            # max_failed_sessions=0: a grade never gives up on a program. A bug that crashes on ten
            # vectors in a row (one op's, in file order) must not cost the points of every vector
            # after them; the whole-run timeout and the time budget bound what a broken program costs.
            settings = Settings(level=rubric.level, timeout=opts.limits.timeout, max_failed_sessions=0,
                                start_timeout=max(opts.limits.timeout, opts.limits.start_timeout), window=opts.window,
                                run_timeout=max(0.1, deadline - time.monotonic()),
                                output_limit=int(opts.limits.output_mb * 1024 * 1024) if opts.sandbox else None)
            part = run_implementation(impl, ph, settings, progress)
            sandbox.reap()      # nothing of the first run lives on into the second
            if run is None:
                run = part
            else:
                run.results.extend(part.results)
                run.starts += part.starts
                run.run_timed_out |= part.run_timed_out
        assert run is not None
        g.run = run
        sandbox.name_signals(run.results)
        results = {r.case.id: r for r in run.results}
        cut = [r for r in run.results if "output cap:" in r.note]
        if cut:
            g.notes.append(f"output cap: the program was cut off {len(cut)} time(s) for printing more than "
                           f"{opts.limits.output_mb:g} MiB (e.g. at {cut[0].case.id})")
        if run.run_timed_out:
            n = sum("whole-run timeout" in r.note for r in run.results)
            g.notes.append(f"time limit reached (whole-run timeout): the run was stopped at its deadline; "
                           f"{n} vectors were not answered in time")
        dead = detect_could_not_run(run.results, bool(run.results) and run.results[0].case.id in shown)
        if dead is not None:
            g.could_not_run, first = dead
            if first.diagnostics and first.case.id in shown:
                g.could_not_run_detail = first.diagnostics
        return finish(results)
    except Exception as e:  # the report is written whatever broke
        g.could_not_run = f"internal error of the grader: {e!r}"
        g.could_not_run_detail = traceback.format_exc().splitlines()[-20:]
        return finish({})
    finally:
        if sandbox is not None:
            # every process of the sandbox is gone before any report is written
            sandbox.close(keep=opts.keep_workdir)
            g.sandbox = sandbox.describe()
            g.notes.extend(n for n in sandbox.notes if n.startswith("disk cap"))
