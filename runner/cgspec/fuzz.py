"""`cgspec fuzz`: differential fuzzing of every op across implementations (hypothesis).

Every generated input goes to every implementation through the protocol; the answers are
compared with the catalogue's comparators. Implementations that answer `unsupported`
abstain. A disagreement, a crash, a hang, a protocol error or a non-finite result is
shrunk by hypothesis to a minimal input and written as a regression vector, with the
expected value taken from the independent oracle (never from an implementation); where
no oracle covers the op, the shrunk input and every answer are written under
results/fuzz/ for a person to decide.

Inputs are generated in batches: one hypothesis example is a list of up to DRAWN argument
sets, recombined (`recombine`) into BATCH inputs that go to every implementation at once
(pipelined, all implementations working at the same time) and are compared as the answers
arrive. Hypothesis shrinks the drawn list like any other value, so a failure still ends
as one minimal input.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import random
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

import orjson
from hypothesis import HealthCheck, Phase, given, seed as hseed, settings, strategies as st
from hypothesis.errors import Unsatisfiable

from . import oracle
from .cases import dumps, load_file
from .catalogue import catalogue
from .client import Answer, Client
from .compare import compare, has_nonfinite
from .paths import CASES, ROOT
from .strategies import args_for

PROFILES = {"ci": 5000, "long": 400000}     # inputs per op (about 1 in 30 drawn, the rest recombined)
DRAWN = 6       # argument sets hypothesis draws per example
BATCH = 192     # inputs per example after recombination (sent to every implementation at once)


class Disagreement(Exception):
    def __init__(self, problem: str, args: dict[str, Any], answers: dict[str, Answer]):
        super().__init__(problem)
        self.problem = problem
        self.call_args = args      # not `args`: Exception.args is a tuple
        self.answers = answers


@dataclass
class OpFuzz:
    op: str
    nonfinite: bool
    examples: int = 0
    seconds: float = 0.0
    problem: Optional[str] = None
    args: Optional[dict[str, Any]] = None
    answers: dict[str, str] = field(default_factory=dict)
    written: Optional[str] = None
    compared: int = 0            # examples where at least two implementations answered
    results: int = 0             # examples answered with a result (not an error): the strategy's reach
    seeds: list[int] = field(default_factory=list)
    drawn: int = 0               # argument sets hypothesis drew (the rest are recombinations)

    @property
    def rate(self) -> float:
        return self.examples / self.seconds if self.seconds else 0.0

    def add(self, other: "OpFuzz") -> None:
        """Merge another run of the same op and profile (a later seed) into this one."""
        self.examples += other.examples
        self.drawn += other.drawn
        self.seconds += other.seconds
        self.compared += other.compared
        self.results += other.results
        self.seeds += other.seeds
        if self.problem is None and other.problem is not None:
            self.problem, self.args, self.answers = other.problem, other.args, other.answers


_NONFINITE_BYTES = (b'"NaN"', b'Infinity"')


def agree_bytewise(answers: dict[str, Answer]) -> bool:
    """Every implementation answered, with the same canonical bytes and nothing non-finite:
    agreement at every level, found without walking the values."""
    first: Optional[bytes] = None
    for a in answers.values():
        if a.kind == "result":
            try:
                b = b"r" + orjson.dumps(a.value, option=orjson.OPT_SORT_KEYS)
            except TypeError:
                return False
            if _NONFINITE_BYTES[0] in b or _NONFINITE_BYTES[1] in b:
                return False
        elif a.kind == "error":
            b = f"e{a.code}/{a.detail}".encode()
        else:
            return False
        if first is None:
            first = b
        elif b != first:
            return False
    return True


def disagreement(op: str, answers: dict[str, Answer], level: str,
                 args: Optional[dict[str, Any]] = None) -> Optional[str]:
    """Why these answers to one call are not acceptable together, or None."""
    if agree_bytewise(answers):
        return None
    for label, a in answers.items():
        if a.kind in ("crash", "timeout", "protocol-error"):
            return f"{label}: {a.kind} ({a.note})"
        if a.kind == "result" and has_nonfinite(a.value):
            return f"{label}: a non-finite value in the result"
    voting = {label: a for label, a in answers.items() if a.kind in ("result", "error")}
    if len(voting) < 2:
        return None
    (ref_label, ref), *others = voting.items()
    node = catalogue().ops[op].result
    for label, a in others:
        if a.summary() != ref.summary():
            return f"{ref_label} answers {ref.summary()}, {label} answers {a.summary()}"
        if a.kind == "result":
            diffs = compare(ref.value, a.value, node, level, args=args)
            if diffs:
                d = diffs[0]
                return (f"{ref_label} and {label} differ at {d.path or 'value'}: {d.want!r} vs {d.got!r}"
                        + (f" ({d.ulps} ulps)" if d.ulps is not None else ""))
    return None


@st.composite
def batches(draw, op: str, nonfinite: bool, size: int) -> list[dict[str, Any]]:
    """A list of up to `size` argument sets drawn by hypothesis: mostly `size` of them (so each
    example keeps the pipeline full); where hypothesis shrinks, the size shrinks to 1."""
    n = size if draw(st.integers(0, 7)) else draw(st.integers(1, size))
    return draw(st.lists(args_for(op, nonfinite), min_size=n, max_size=n))


def _slots(args: dict[str, Any]) -> list[tuple[str, Optional[Any]]]:
    """The recombinable parts of an argument set: each top-level argument, or, for a window-like
    object of scalars or a point/vec3 of numbers, each of its fields or coordinates."""
    out: list[tuple[str, Optional[Any]]] = []
    for k, v in args.items():
        if isinstance(v, dict) and v and all(not isinstance(x, (dict, list)) for x in v.values()):
            out += [(k, f) for f in v]
        elif isinstance(v, list) and 2 <= len(v) <= 3 and all(not isinstance(x, (dict, list)) for x in v):
            out += [(k, i) for i in range(len(v))]
        else:
            out.append((k, None))
    return out


def recombine(drawn: list[dict[str, Any]], limit: int) -> list[dict[str, Any]]:
    """The drawn argument sets first, then up to `limit` in all that take each part (an argument,
    a window field, a coordinate) from one of the drawn sets, chosen by a fixed-seed random
    generator (deterministic). Every value came from the op's own edge-biased strategy, so
    the new sets are as boundary-heavy, at a fraction of hypothesis's cost per drawn set.
    Drawn sets of different shapes are not mixed; a shrunk list of one set gives that set."""
    out = list(drawn)
    slots = _slots(drawn[0]) if drawn else []
    if len(drawn) < 2 or any(_slots(d) != slots for d in drawn[1:]):
        return out
    rng = random.Random(len(drawn))
    # per slot, its distinct values (by repr: -0.0 is not 0.0) and each drawn set's choice among them
    values: list[list[Any]] = []
    chosen: list[list[int]] = []
    for key, sub in slots:
        distinct: dict[str, int] = {}
        vals: list[Any] = []
        ids = []
        for d in drawn:
            v = d[key] if sub is None else d[key][sub]
            r = repr(v)
            if r not in distinct:
                distinct[r] = len(vals)
                vals.append(v)
            ids.append(distinct[r])
        values.append(vals)
        chosen.append(ids)
    seen = {tuple(chosen[j][i] for j in range(len(slots))) for i in range(len(drawn))}
    space = 1
    for vals in values:
        space *= len(vals)
    groups: dict[str, list[int]] = {}
    for j, (key, sub) in enumerate(slots):
        groups.setdefault(key, []).append(j)
    shapes = [(key, js, slots[js[0]][1] is None, isinstance(drawn[0][key], dict)) for key, js in groups.items()]
    sizes = [len(vals) for vals in values]
    target = min(limit, len(drawn) + space - len(seen))    # every distinct set at most once
    while len(out) < target:
        picks = tuple(rng.randrange(k) for k in sizes)
        if picks in seen:
            continue
        seen.add(picks)
        new: dict[str, Any] = {}
        for key, js, whole, is_dict in shapes:
            if whole:
                new[key] = values[js[0]][picks[js[0]]]
            elif is_dict:
                new[key] = {slots[j][1]: values[j][picks[j]] for j in js}
            else:
                new[key] = [values[j][picks[j]] for j in js]
        out.append(new)
    return out


@contextlib.contextmanager
def _no_local_constants():
    """Hypothesis mixes into its draws constants it finds in the source of every local module
    imported so far, so the same seed draws differently in a pytest process, a pool worker
    and a Dask worker. The fuzzer's strategies carry their own edge values; without that
    pool the same shard gives the same inputs in any process (deterministic merge)."""
    try:
        from hypothesis.internal.conjecture import providers
        from sortedcontainers import SortedSet
        empty = providers.Constants(integers=SortedSet(), floats=SortedSet(key=providers.float_to_int),
                                    bytes=SortedSet(), strings=SortedSet())
        original = providers._get_local_constants
    except (ImportError, AttributeError, TypeError):
        yield               # another hypothesis: draws may then depend on the process
        return
    providers._get_local_constants = lambda: empty
    try:
        yield
    finally:
        providers._get_local_constants = original


def fuzz_op(op: str, clients: list[Client], examples: int, seed: int, level: str,
            nonfinite: bool, batch: int = BATCH, drawn: int = DRAWN,
            progress: Optional[Callable[[int], None]] = None) -> OpFuzz:
    """About `examples` inputs of op across the clients, from `seed`: each hypothesis example
    draws `drawn` argument sets and recombines them into `batch` inputs."""
    out = OpFuzz(op, nonfinite, seeds=[seed])
    progress = progress or (lambda n: None)

    @settings(max_examples=max(1, -(-examples // batch)), deadline=None, database=None,
              report_multiple_bugs=False, suppress_health_check=list(HealthCheck),
              phases=[Phase.generate, Phase.shrink])
    @given(batches(op, nonfinite, drawn))
    def prop(drawn_args: list[dict[str, Any]]) -> None:
        batch_args = recombine(drawn_args, batch)
        raws = [dumps(a) for a in batch_args]
        pending = [(c, c.begin(op, raws)) for c in clients]     # every implementation at work at once
        replies = {c.impl.label: c.end(p) for c, p in pending}
        out.examples += len(batch_args)
        out.drawn += len(drawn_args)
        progress(len(batch_args))
        for k, args in enumerate(batch_args):
            answers = {label: got[k] for label, got in replies.items()}
            if sum(a.kind in ("result", "error") for a in answers.values()) >= 2:
                out.compared += 1
            if any(a.kind == "result" for a in answers.values()):
                out.results += 1
            problem = disagreement(op, answers, level, args)
            if problem:
                raise Disagreement(problem, args, answers)

    start = time.monotonic()
    try:
        with _no_local_constants():
            hseed(seed)(prop)()
    except Disagreement as d:
        out.problem, out.args = d.problem, d.call_args
        out.answers = {k: (a.summary() if a.kind != "result" else json.dumps(a.value)) for k, a in d.answers.items()}
    except Unsatisfiable:
        pass
    out.seconds = time.monotonic() - start
    return out


def regression_case(f: OpFuzz, seed: int) -> tuple[dict[str, Any], bool]:
    """(the case, whether its expectation comes from an oracle)."""
    digest = hashlib.sha256(json.dumps(f.args, sort_keys=True).encode()).hexdigest()[:10]
    short = f.op.split(".", 1)[1].replace("_", "-")
    answers = "; ".join(f"{k}: {v}" for k, v in f.answers.items())
    case: dict[str, Any] = {
        "id": f"regression/{short}-{digest}",
        "description": f"Found by cgspec fuzz (seed {seed}): {f.problem}. Answers then: {answers}",
        "flags": ["fuzz"], "provenance": "regression", "seed": seed, "found_by": "cgspec fuzz",
        "args": f.args,
    }
    expected = oracle.spec_call(f.op, f.args)
    if expected is None:
        return case, False
    kind, value = expected
    if kind == "error":
        case["expect_error"] = value
    else:
        case["expect"] = value
    return case, True


def write_regression(f: OpFuzz, seed: int, cases_dir: Path = CASES, pending_dir: Path = ROOT / "results" / "fuzz") -> str:
    """Append the shrunk failure to cases/regressions/<op>.json (or results/fuzz/ without an oracle)."""
    case, has_oracle = regression_case(f, seed)
    if has_oracle:
        path = cases_dir / "regressions" / f"{f.op.replace('.', '_')}.json"
        op = catalogue().ops[f.op]
        doc = load_file(path) if path.exists() else {
            "op": f.op, "spec": op.spec,
            "notes": {"fuzz": "A shrunk input on which cgspec fuzz found implementations disagreeing, "
                              "crashing or returning a non-finite value; expected value from the oracle."},
            "cases": []}
        if all(c["id"] != case["id"] for c in doc["cases"]):
            doc["cases"].append(case)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    else:
        path = pending_dir / f"{case['id'].replace('/', '_')}.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({"op": f.op, "no_oracle": True, "case": case}, indent=1) + "\n",
                        encoding="utf-8")
    try:
        return str(path.relative_to(ROOT))
    except ValueError:
        return str(path)


# --- sharding: a process pool, or a Dask cluster ----------------------------------------

@dataclass(frozen=True)
class Shard:
    """One unit of a campaign: an op's finite or non-finite inputs from one seed (and, with a
    time budget, the seeds after it until `seconds` have passed). Everything a worker needs
    travels in it, so it runs the same on any machine with the same checkout and builds."""

    op: str
    nonfinite: bool
    seed: int
    examples: int
    level: str
    impls: tuple[str, ...]          # --impl specs: python, cpp, rust or LABEL=COMMAND
    timeout: float = 5.0
    seconds: float = 0.0


_WORKER_CLIENTS: dict[tuple[tuple[str, ...], float], list[Client]] = {}


def _clients_for(shard: Shard) -> list[Client]:
    """The worker's clients of the shard's implementations, kept for the worker's life so
    that later shards do not pay the start-up again."""
    from .impls import parse_impl
    from .session import Settings

    key = (shard.impls, shard.timeout)
    if key not in _WORKER_CLIENTS:
        if not _WORKER_CLIENTS:
            import atexit
            atexit.register(_close_worker_clients)
        settings = Settings(level=shard.level, timeout=shard.timeout, start_timeout=max(shard.timeout, 10.0))
        _WORKER_CLIENTS[key] = [Client(parse_impl(s), settings) for s in shard.impls]
    return _WORKER_CLIENTS[key]


def _close_worker_clients() -> None:
    for clients in _WORKER_CLIENTS.values():
        for c in clients:
            c.close()
    _WORKER_CLIENTS.clear()


def run_shard(shard: Shard, clients: Optional[list[Client]] = None,
              progress: Optional[Callable[[int], None]] = None) -> OpFuzz:
    """Fuzz one shard: from its seed, and with a time budget further seeds until it is used
    up or a problem is found. Deterministic for a fixed number of examples."""
    clients = clients if clients is not None else _clients_for(shard)
    f = fuzz_op(shard.op, clients, shard.examples, shard.seed, shard.level, shard.nonfinite, progress=progress)
    seed = shard.seed + 1
    while shard.seconds and f.problem is None and f.seconds < shard.seconds:
        f.add(fuzz_op(shard.op, clients, shard.examples, seed, shard.level, shard.nonfinite, progress=progress))
        seed += 1
    return f


def shards_for(ops: list[str], impls: list[str], examples: int, seed: int, level: str, timeout: float,
               seconds: float = 0.0, seed_ranges: int = 1) -> list[Shard]:
    """The campaign cut by op, finite/non-finite and seed range (`seed_ranges` seeds per op,
    each with its share of the examples), in the order the report lists them."""
    out = []
    runs = [(op, nf) for op in ops for nf in (False, True)]
    for op, nf in runs:
        n = max(examples // 4, 20) if nf else examples
        for k in range(seed_ranges):
            out.append(Shard(op, nf, seed + k * 1_000_003, max(n // seed_ranges, 1), level, tuple(impls),
                             timeout, seconds / (len(runs) * seed_ranges) if seconds else 0.0))
    return out


def merge(shards: list[Shard], results: list[OpFuzz]) -> list[OpFuzz]:
    """One OpFuzz per (op, finite/non-finite), merged in shard order: the same shards give the
    same report however the work was spread."""
    merged: dict[tuple[str, bool], OpFuzz] = {}
    for shard, r in sorted(zip(shards, results), key=lambda sr: (sr[0].op, sr[0].nonfinite, sr[0].seed)):
        key = (shard.op, shard.nonfinite)
        if key in merged:
            merged[key].add(r)
        else:
            merged[key] = r
    return list(merged.values())


def run_shards(shards: list[Shard], workers: int = 1, scheduler: Optional[str] = None,
               on_done: Optional[Callable[[OpFuzz], None]] = None,
               progress: Optional[Callable[[int], None]] = None) -> list[OpFuzz]:
    """Every shard's result, in shard order: in this process (workers 1, no scheduler), over a
    process pool of `workers`, or on the Dask cluster at `scheduler` ("local:N" starts a
    LocalCluster of N single-threaded worker processes here)."""
    on_done = on_done or (lambda f: None)
    if scheduler:
        return _run_on_dask(shards, scheduler, on_done)
    if workers <= 1:
        out = []
        try:
            for s in shards:
                out.append(run_shard(s, progress=progress))
                on_done(out[-1])
        finally:
            _close_worker_clients()
        return out
    from concurrent.futures import ProcessPoolExecutor
    import multiprocessing
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(run_shard, s) for s in shards]
        out = []
        for fut in futures:
            out.append(fut.result())
            on_done(out[-1])
        return out


@contextlib.contextmanager
def dask_client(scheduler: str):
    """A Dask client of the cluster at `scheduler` (tcp://host:8786), or of a LocalCluster of N
    single-threaded worker processes here for "local:N"."""
    try:
        from dask.distributed import Client as DaskClient, LocalCluster
    except ImportError as e:
        raise ValueError("--scheduler needs Dask: pip install 'cgspec[dask]'") from e
    cluster = None
    if scheduler.startswith("local:"):
        cluster = LocalCluster(n_workers=int(scheduler.split(":", 1)[1]), threads_per_worker=1,
                               processes=True, dashboard_address=None)
    try:
        with DaskClient(cluster or scheduler) as dc:
            yield dc
    finally:
        if cluster is not None:
            cluster.close()


def _run_on_dask(shards: list[Shard], scheduler: str, on_done: Callable[[OpFuzz], None]) -> list[OpFuzz]:
    with dask_client(scheduler) as dc:
        futures = dc.map(run_shard, shards, pure=False)
        out = []
        for fut in futures:
            out.append(fut.result())
            on_done(out[-1])
        return out
