"""`make bench-fuzz`: the cost of the protocol and of differential fuzzing, measured in one run.

Prints, for each implementation, the protocol round-trip cost of one synchronous call
(what fuzzing pays per example and implementation) and the pipelined cost per call (what
`cgspec run` pays), each as a ratio to the in-process cost of the same call in the Python
library; then differential examples per second across all the implementations, as a ratio
to the rate at which hypothesis alone generates the same inputs. Ratios against a baseline
taken in the same run are what to compare between machines, not the absolute figures.
"""

from __future__ import annotations

import argparse
import time

from hypothesis import HealthCheck, Phase, given, seed, settings

from .cases import case_files, load_cases
from .client import Client
from .fuzz import fuzz_op
from .impls import available_references, parse_impl
from .run import Settings, run_implementation
from .strategies import args_for

ARGS = {"p0": [-5.0, 2.5], "p1": [15.0, 7.5], "window": {"xmin": 0.0, "ymin": 0.0, "xmax": 10.0, "ymax": 10.0}}
OP = "clip.liang_barsky"


def in_process_cost(n: int) -> float:
    """Seconds per call of the op in the Python library through its wire layer, no protocol."""
    from cgref.wire import call
    start = time.perf_counter()
    for _ in range(n):
        call(OP, ARGS)
    return (time.perf_counter() - start) / n


def round_trip_cost(client: Client, n: int) -> float:
    client.call(OP, ARGS)   # start the process and greet outside the timing
    start = time.perf_counter()
    for _ in range(n):
        a = client.call(OP, ARGS)
        assert a.kind == "result", a
    return (time.perf_counter() - start) / n


def pipelined_cost(impl, cases) -> float:
    start = time.perf_counter()
    run = run_implementation(impl, cases, Settings())
    assert all(r.passed for r in run.results)
    return (time.perf_counter() - start) / len(cases)


def generation_rate(op: str, n: int) -> float:
    """Inputs per second hypothesis generates for the op with nothing called: the floor of fuzzing."""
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


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cgspec.bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--impl", action="append", default=[], help="python, cpp, rust or LABEL=COMMAND")
    ap.add_argument("--calls", type=int, default=5000, help="synchronous calls per implementation")
    ap.add_argument("--examples", type=int, default=2000, help="differential examples")
    a = ap.parse_args(argv)
    impls = [parse_impl(s) for s in a.impl] if a.impl else available_references()
    base = in_process_cost(a.calls)
    print(f"baseline: {OP} in-process in the Python library: {base * 1e6:.1f} µs per call")
    cases = [c for c in load_cases(case_files()) if c.op.startswith("clip.")]
    print(f"{'implementation':<16}{'round trip µs':>14}{'× in-process':>14}{'pipelined µs':>14}{'× in-process':>14}")
    clients = []
    for impl in impls:
        client = Client(impl, Settings(timeout=10))
        clients.append(client)
        rt = round_trip_cost(client, a.calls)
        pl = pipelined_cost(impl, cases)
        print(f"{impl.label:<16}{rt * 1e6:>14.1f}{rt / base:>14.1f}{pl * 1e6:>14.1f}{pl / base:>14.1f}")
    try:
        gen = generation_rate(OP, a.examples)
        f = fuzz_op(OP, clients, a.examples, 0, "strict", False)
    finally:
        for c in clients:
            c.close()
    assert f.problem is None, f.problem
    print(f"differential fuzzing of {OP} across {', '.join(i.label for i in impls)}: "
          f"{f.rate:.0f} examples/s; hypothesis alone generates {gen:.0f} inputs/s, "
          f"so the protocol calls take {100 * (1 - f.rate / gen):.0f}% of the time "
          f"(rate ratio {f.rate / gen:.2f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
