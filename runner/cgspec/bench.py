"""`make bench`: how close the runner and the fuzzer come to the implementations' own speed,
every figure a ratio to a baseline measured in the same run.

Figures (each printed with its baseline and the ratio):

* per implementation, `cgspec run`'s checks per second over every vector against the
  driver's own streaming rate (every vector's call piped from a file into the driver,
  its output to a file: the ceiling for any runner);
* the whole suite (`cgspec run` on the three references, a fresh process, start-up
  included) against the slowest driver's streaming time;
* `cgspec fuzz` examples per second across the implementations, against the rate at
  which hypothesis alone draws the same op's arguments, and against the slowest
  driver's streaming rate;
* fuzzing over 1 and 2 worker processes and (with dask[distributed] installed) a
  LocalCluster of two workers;
* with `--before REV`, `cgspec run` and `cgspec fuzz` of that git revision (its runner
  package from `git archive`), timed the same way in the same run.

Ratios against baselines from the same run are what to compare between machines, not
the absolute figures; on a shared machine, run it twice. To see where the runner's time
goes: `.venv/bin/python -m cProfile -s tottime -m cgspec.cli run --impl rust --quiet`
(the main thread only; the implementations are driven from worker threads, so profile
`cgspec.run.run_implementation` directly for those), or `py-spy record -- .venv/bin/cgspec run`.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path
from typing import Optional

from hypothesis import HealthCheck, Phase, given, seed, settings

from .cases import case_files, load_cases
from .client import Client
from .fuzz import fuzz_op
from .impls import Implementation, available_references, parse_impl
from .paths import ROOT
from .run import Settings, run_implementation
from .strategies import args_for

FUZZ_OP = "clip.liang_barsky"


def streaming_seconds(impl: Implementation, calls: Path) -> float:
    """Wall time of the driver alone on every call, piped from a file, output to a file."""
    with open(calls, "rb") as inp, tempfile.TemporaryFile() as out:
        start = time.perf_counter()
        subprocess.run(impl.command, stdin=inp, stdout=out, stderr=subprocess.DEVNULL, env=impl.env,
                       shell=isinstance(impl.command, str), check=True)
        return time.perf_counter() - start


def write_calls(cases, path: Path, op: Optional[str] = None) -> int:
    n = 0
    with open(path, "wb") as f:
        f.write(b'{"type":"hello","protocol":1}\n')
        for i, c in enumerate(cases):
            if op is None or c.op == op:
                f.write(b'{"type":"call","id":%d,"op":"%s","args":%s}\n' % (i, c.op.encode(), c.wire_args()))
                n += 1
        f.write(b'{"type":"bye"}\n')
    return n


def generation_rate(op: str, n: int) -> float:
    """Argument sets per second hypothesis draws for the op with nothing called."""
    count = 0

    @settings(max_examples=n, deadline=None, database=None, suppress_health_check=list(HealthCheck),
              phases=[Phase.generate])
    @given(args_for(op))
    def draw(args):
        nonlocal count
        count += 1

    start = time.perf_counter()
    seed(0)(draw)()
    return count / (time.perf_counter() - start)


def timed(cmd: list[str], env: Optional[dict[str, str]] = None) -> tuple[float, str]:
    start = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return time.perf_counter() - start, p.stdout + p.stderr


def fuzz_rate_of(output: str) -> Optional[float]:
    m = re.search(r"(\d+) differential examples in ([\d.]+) s", output)
    return int(m.group(1)) / float(m.group(2)) if m and float(m.group(2)) else None


def checkout(rev: str, into: Path) -> Path:
    """The runner package of a git revision, extracted under `into`."""
    data = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "runner"], capture_output=True,
                          check=True).stdout
    with tarfile.open(fileobj=BytesIO(data)) as t:
        t.extractall(into)
    return into / "runner"


def row(what: str, value: str, baseline: str, ratio: float) -> None:
    print(f"{what:<44}{value:>16}{baseline:>26}{ratio:>9.2f}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cgspec.bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--impl", action="append", default=[], help="python, cpp, rust or LABEL=COMMAND")
    ap.add_argument("--examples", type=int, default=10000, help="differential examples per fuzz figure")
    ap.add_argument("--before", metavar="REV", help="also time this git revision's runner")
    ap.add_argument("--no-scaling", action="store_true", help="skip the worker-scaling figures")
    a = ap.parse_args(argv)
    impls = [parse_impl(s) for s in a.impl] if a.impl else available_references()
    files = case_files()
    cases = load_cases(files)
    tmp = Path(tempfile.mkdtemp(prefix="cgspec-bench-"))
    calls = tmp / "calls.jsonl"
    write_calls(cases, calls)
    print(f"cgspec bench · {len(cases)} vectors · {', '.join(i.label for i in impls)} · "
          f"{os.cpu_count()} cores · load {os.getloadavg()[0]:.1f}")
    print(f"{'figure':<44}{'measured':>16}{'baseline':>26}{'ratio':>9}")

    # runner vs the drivers' own streaming rate
    stream = {}
    for impl in impls:
        stream[impl.label] = streaming_seconds(impl, calls)
        start = time.perf_counter()
        run = run_implementation(impl, cases, Settings())
        dt = time.perf_counter() - start
        assert all(r.passed for r in run.results), f"{impl.label} does not pass every vector"
        row(f"run {impl.label}: checks/s", f"{len(cases) / dt:,.0f}",
            f"driver streams {len(cases) / stream[impl.label]:,.0f}/s", (len(cases) / dt) / (len(cases) / stream[impl.label]))

    # the whole suite, start-up included
    cli = [sys.executable, "-m", "cgspec.cli"]
    labels = [x for i in impls for x in ("--impl", i.label if i.label in ("python", "cpp", "rust") else f"{i.label}={i.command}")]
    wall, _ = timed(cli + ["run", *labels, "--quiet"])
    slowest = max(stream.values())
    row("run, whole suite (s, incl. start-up)", f"{wall:.2f}", f"slowest driver {slowest:.2f} s", wall / slowest)

    # fuzzing
    gen = generation_rate(FUZZ_OP, 500)
    clients = [Client(i, Settings(timeout=10)) for i in impls]
    try:
        for c in clients:
            c.supports(FUZZ_OP)       # started and greeted outside the timing
        f = fuzz_op(FUZZ_OP, clients, a.examples, 0, "strict", False)
    finally:
        for c in clients:
            c.close()
    assert f.problem is None, f.problem
    row(f"fuzz {FUZZ_OP}: examples/s", f"{f.rate:,.0f}", f"hypothesis draws {gen:,.0f}/s", f.rate / gen)
    fcalls = tmp / "fuzz-calls.jsonl"
    n_op = write_calls(cases, fcalls, FUZZ_OP)
    slow_rate = min(n_op / streaming_seconds(i, fcalls) for i in impls)
    row(f"fuzz {FUZZ_OP}: examples/s", f"{f.rate:,.0f}", f"slowest driver {slow_rate:,.0f}/s", f.rate / slow_rate)

    if not a.no_scaling:
        scaling(cli, labels, a.examples)

    if a.before:
        old = checkout(a.before, tmp / "before")
        env = dict(os.environ, PYTHONPATH=str(old), CGSPEC_ROOT=str(ROOT))
        now, _ = timed(cli + ["run", "--impl", "rust", "--quiet"])
        then, _ = timed(cli + ["run", "--impl", "rust", "--quiet"], env)
        row(f"run rust (s): now vs {a.before}", f"{now:.2f}", f"{a.before}: {then:.2f} s", now / then)
        then_wall, _ = timed(cli + ["run", *labels, "--quiet"], env)
        row(f"run, whole suite (s): now vs {a.before}", f"{wall:.2f}", f"{a.before}: {then_wall:.2f} s",
            wall / then_wall)
        fz = ["fuzz", *labels, "--op", FUZZ_OP, "--examples", "2500", "--no-write"]
        then_rate = fuzz_rate_of(timed(cli + fz, env)[1])
        if then_rate:
            row(f"fuzz examples/s: now vs {a.before}", f"{f.rate:,.0f}", f"{a.before}: {then_rate:,.0f}/s",
                f.rate / then_rate)
    return 0


def scaling(cli: list[str], labels: list[str], examples: int) -> None:
    """`cgspec fuzz` over a few ops with 1 and 2 worker processes (and a LocalCluster)."""
    ops = ["--op", "clip.*"]
    base = None
    for workers in (1, 2):
        out = timed(cli + ["fuzz", *labels, *ops, "--examples", str(examples // 4), "--no-write",
                           "--workers", str(workers)])[1]
        rate = fuzz_rate_of(out)
        if rate is None:
            print(f"{'fuzz clip.* with ' + str(workers) + ' workers':<44}{'n/a':>16}   (no --workers support)")
            return
        base = base or rate
        row(f"fuzz clip.* examples/s, {workers} worker(s)", f"{rate:,.0f}", f"1 worker {base:,.0f}/s", rate / base)
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        print(f"{'fuzz clip.* on a LocalCluster':<44}{'n/a':>16}   (pip install 'cgspec[dask]')")
        return
    out = timed(cli + ["fuzz", *labels, *ops, "--examples", str(examples // 4), "--no-write",
                       "--scheduler", "local:2"])[1]
    rate = fuzz_rate_of(out)
    if rate:
        row("fuzz clip.* examples/s, LocalCluster(2)", f"{rate:,.0f}", f"1 worker {base:,.0f}/s", rate / base)


if __name__ == "__main__":
    raise SystemExit(main())
