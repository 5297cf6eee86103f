"""Batch grading (spec/grading.md#batch): every submission folder of a folder, in parallel
across the machine's cores, one CSV row per submission."""

from __future__ import annotations

import dataclasses
import functools
import os
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Callable, Optional, Sequence, Union

from ..cases import Case
from .formats import EXTENSIONS, render
from .grader import GradeOptions, grade_submission
from .rubric import Rubric
from .score import Grade


def submissions(folder: Union[str, Path]) -> list[Path]:
    """The submission folders: every folder directly inside `folder`, by name."""
    root = Path(folder)
    if not root.is_dir():
        raise FileNotFoundError(f"no folder of submissions {root}")
    return sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith("."))


def grade_batch(folder: Union[str, Path], command: Union[str, Sequence[str]], cases: list[Case], files: list[Path],
                rubric: Rubric, opts: GradeOptions, jobs: Optional[int] = None,
                reports: Optional[Path] = None, report_format: str = "json",
                on_done: Optional[Callable[[Grade], None]] = None,
                scheduler: Optional[str] = None) -> list[Grade]:
    """Grade every submission (each in its own sandbox, with its own uid) with `jobs` workers
    (default: the number of cores), or on the Dask cluster at `scheduler` (see cgspec fuzz:
    an address, or local:N); write each one's report into `reports` if given."""
    subs = submissions(folder)
    jobs = jobs or os.cpu_count() or 1
    if reports is not None:
        reports.mkdir(parents=True, exist_ok=True)

    def one(sub: Path) -> Grade:
        g = grade_submission(sub.name, command, sub, cases, files, rubric, opts)
        if reports is not None:
            (reports / f"{sub.name}.{EXTENSIONS[report_format]}").write_text(render(g, report_format),
                                                                             encoding="utf-8")
        if on_done is not None:
            on_done(g)
        return g

    if scheduler:
        from ..fuzz import dask_client
        with dask_client(scheduler) as dc:
            one_remote = functools.partial(_grade_one, command=command, cases=cases, files=files,
                                           rubric=rubric, opts=opts)
            futures = dc.map(one_remote, subs, pure=False)
            grades = []
            for sub, fut in zip(subs, futures):     # in submission order: the same report wherever it ran
                g = fut.result()
                if reports is not None:
                    (reports / f"{sub.name}.{EXTENSIONS[report_format]}").write_text(render(g, report_format),
                                                                                     encoding="utf-8")
                if on_done is not None:
                    on_done(g)
                grades.append(g)
            return grades
    with ThreadPoolExecutor(max_workers=max(1, min(jobs, len(subs) or 1))) as pool:
        return list(pool.map(one, subs))


def _grade_one(sub: Path, command, cases, files, rubric, opts) -> Grade:
    """One submission on a Dask worker (a module-level function, so that it can be sent). The
    sandbox's preexec hook is dropped from the result: it ran on the worker and cannot travel."""
    g = grade_submission(sub.name, command, sub, cases, files, rubric, opts)
    if g.run is not None:
        g.run.impl = dataclasses.replace(g.run.impl, preexec_fn=None)
    return g
