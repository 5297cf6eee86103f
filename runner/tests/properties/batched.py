"""Batched properties: `given_batched` is @given for a property of one input that checks
BATCH inputs per hypothesis example with one pipelined round trip per op and round.
The conftest prints how many inputs each property ran.

One hypothesis example is a list of BATCH inputs. The property body runs on each of them
with a client that answers from a cache: a call not yet answered stops the body (Need), the
calls the bodies are waiting for go to the implementation pipelined (one write per op and
round), and the stopped bodies run again, until every body has finished. So each round trip
answers a whole batch, and a failing batch still shrinks to the one input that fails.
"""

from __future__ import annotations

import functools
import inspect
import random
from typing import Any, Callable

from hypothesis import example, given, settings, strategies as st
from hypothesis.errors import UnsatisfiedAssumption

from cgspec.cases import dumps
from cgspec.client import Client
from cgspec.fuzz import recombine

BATCH = 16      # inputs checked per hypothesis example
DRAWN = 4       # of which hypothesis draws this many; the rest are recombined from them
CHECKED: dict[str, int] = {}    # inputs run per property and implementation (all phases), for the summary


class Need(BaseException):
    """A call whose answer is not cached yet (a BaseException: no property catches it)."""


class Batcher:
    def __init__(self, client: Client):
        self.client = client
        self.cache: dict[tuple[str, bytes], Any] = {}
        self.needed: dict[tuple[str, bytes], tuple[str, Any]] = {}

    def call(self, op: str, args: Any):
        key = (op, dumps(args))
        if key not in self.cache:
            self.needed[key] = (op, args)
            raise Need()
        return self.cache[key]

    def value(self, op: str, args: Any) -> Any:
        a = self.call(op, args)
        assert a.kind in ("result", "error"), f"{self.client.impl.label} {op}: {a.kind} {a.note}"
        return a.value if a.kind == "result" else None

    def fetch(self) -> None:
        by_op: dict[str, list[tuple[tuple[str, bytes], Any]]] = {}
        for key, (op, args) in self.needed.items():
            by_op.setdefault(op, []).append((key, args))
        pending = [(op, items, self.client.begin(op, [k[1] for k, _ in items])) for op, items in by_op.items()]
        for op, items, p in pending:
            for (key, _), answer in zip(items, self.client.end(p)):
                self.cache[key] = answer
        self.needed.clear()


def run_batched(batcher: Batcher, bodies: list[Callable[[], None]]) -> None:
    waiting = list(bodies)
    while waiting:
        still = []
        for body in waiting:
            try:
                body()
            except Need:
                still.append(body)
            except UnsatisfiedAssumption:
                pass            # this input is rejected; the others in the batch still count
        if len(still) == len(waiting) and not batcher.needed:
            raise RuntimeError("a property body is waiting for nothing")
        waiting = still
        if waiting:
            batcher.fetch()


def recombine_inputs(drawn: list[tuple], limit: int) -> list[tuple]:
    """BATCH inputs from a few drawn ones: the drawn inputs first, then new ones. With several
    arguments (independent strategies) each argument comes from one drawn input; with one
    argument, an args object, its parts are recombined as cgspec fuzz does (fuzz.recombine).
    Deterministic; a drawn list of one input gives that input alone."""
    if len(drawn) < 2:
        return list(drawn)
    if len(drawn[0]) == 1:
        if not all(isinstance(d[0], dict) for d in drawn):
            return list(drawn)
        return [(a,) for a in recombine([d[0] for d in drawn], limit)]
    out = list(drawn)
    rng = random.Random(len(drawn))
    space = len(drawn) ** len(drawn[0])
    picks_seen: set[tuple[int, ...]] = {(i,) * len(drawn[0]) for i in range(len(drawn))}
    while len(out) < min(limit, space):
        picks = tuple(rng.randrange(len(drawn)) for _ in drawn[0])
        if picks in picks_seen:
            continue
        picks_seen.add(picks)
        out.append(tuple(drawn[i][k] for k, i in enumerate(picks)))
    return out


def given_batched(*strategies: st.SearchStrategy, recombinable: bool = True) -> Callable:
    """@given for a property `test(impl, x, y, ...)` of one input, run on BATCH inputs per
    example: DRAWN drawn by hypothesis, the rest recombined from them (recombine_inputs).
    The profile's example count is divided by the inputs per example, so at least as many
    inputs are checked (the summary line says how many). Explicit @example inputs, decorated
    below, are kept as one-input examples. A failure names the input it failed on. With
    `recombinable=False` (one argument that is not an args object: bytes, an image) hypothesis
    draws all BATCH inputs."""
    def decorate(fn: Callable) -> Callable:
        names = list(inspect.signature(fn).parameters)[1:]
        assert len(names) == len(strategies), f"{fn.__name__}: one strategy per argument after impl"
        item = st.tuples(*strategies)
        drawn = DRAWN if recombinable else BATCH
        batch = st.integers(0, 7).flatmap(
            lambda k: st.lists(item, min_size=drawn if k else 1, max_size=drawn))

        def one(b: Batcher, xs: tuple) -> None:
            try:
                fn(b, *xs)
            except AssertionError as e:
                raise AssertionError(f"{e} [input: {dict(zip(names, xs))!r}]") from e

        def test(impl, inputs):
            inputs = recombine_inputs([tuple(x) for x in inputs], BATCH)
            key = f"{fn.__name__}[{impl.impl.label}]"
            CHECKED[key] = CHECKED.get(key, 0) + len(inputs)
            b = Batcher(impl)
            run_batched(b, [functools.partial(one, b, xs) for xs in inputs])

        test.__name__, test.__qualname__, test.__doc__ = fn.__name__, fn.__qualname__, fn.__doc__
        test.__module__ = fn.__module__
        for ex in getattr(fn, "hypothesis_explicit_examples", []):
            values = dict(zip(names, ex.args), **ex.kwargs)
            test = example(inputs=[tuple(values[n] for n in names)])(test)
        # about 7 in 8 examples draw DRAWN inputs and recombine them into BATCH (fewer where the
        # space of recombinations is small, and where hypothesis shrinks): budget 11/16 BATCH each
        per_batch = -(-settings.default.max_examples // (BATCH * 11 // 16))
        return settings(max_examples=per_batch)(given(inputs=batch)(test))
    return decorate
