"""The vectors inside pytest: a plugin (entry point `pytest11`, loaded when cgspec is installed).

Through the protocol, every vector one pytest item named by its id:

    pytest --cgspec-impl 'mine=python3 driver.py' [--cgspec-op 'clip.*'] [--cgspec-level tolerant]

In-process, a student's own test parametrized over an op's vectors, calling their function
with the arguments decoded into Python values (numbers as floats, non-finite included; points
and vectors as tuples; windows and images as cgref's dataclasses; other values as JSON), and
the result compared the way the runner compares it:

    from cgspec.pytest import vectors

    @vectors("clip.lb_rule")
    def test_lb_rule(vector):
        vector.check(my_lb_rule)        # calls my_lb_rule(p, q) in the catalogue's argument order

A function signals a spec error by raising an exception with a `code` attribute (and `detail`
for malformed PPM data), e.g. the starter kit's SpecError or cgref's CgError. Either way a
failure shows the runner's diff: expected vs got per field, with the ULP distance and the
spec anchor. Vectors that test the protocol layer's argument checks (a missing argument, one
of the wrong JSON shape) cannot be called in-process and are skipped; `--cgspec-impl` runs them.
"""

from __future__ import annotations

import fnmatch
from functools import lru_cache
from dataclasses import dataclass
from typing import Any, Callable, Optional

import pytest

from .cases import Case, case_files, load_cases
from .catalogue import catalogue
from .run import CaseResult, Implementation, Settings, judge, run_implementation


class VectorFailure(AssertionError):
    """A vector did not pass; the message is the runner's failure text."""


def failure_text(r: CaseResult) -> str:
    from .report import failure_text as runner_text
    return runner_text(r)


# --- through the protocol: pytest --cgspec-impl ------------------------------------------

def pytest_addoption(parser: pytest.Parser) -> None:
    g = parser.getgroup("cgspec", "cgspec vectors as pytest items")
    g.addoption("--cgspec-impl", action="append", default=[], metavar="LABEL=COMMAND",
                help="run every vector on this program (or python/cpp/rust), one test item per vector id")
    g.addoption("--cgspec-op", action="append", default=[], metavar="GLOB", help="only ops matching (repeatable)")
    g.addoption("--cgspec-cases", action="append", default=[], metavar="PATH",
                help="vector file or folder (repeatable; default: the suite's)")
    g.addoption("--cgspec-level", choices=("strict", "tolerant"), default="strict")
    g.addoption("--cgspec-timeout", type=float, default=5.0, help="per-call timeout in seconds")
    g.addoption("--cgspec-known-failures", metavar="FILE",
                help="known-failures list (TOML/JSON, as cgspec run): listed failures are xfail")
    g.addoption("--cgspec-skip-unsupported", action="store_true",
                help="an op the program answers `unsupported` is skipped, not failed")


def _select(cases: list[Case], globs: list[str]) -> list[Case]:
    return [c for c in cases if not globs or any(fnmatch.fnmatchcase(c.op, g) for g in globs)]


class _LazyRun:
    """One pipelined run of every selected vector, started by the first item that needs it."""

    def __init__(self, impl: Implementation, cases: list[Case], settings: Settings):
        self.impl, self.cases, self.settings = impl, cases, settings
        self.results: Optional[dict[str, CaseResult]] = None

    def result(self, case: Case) -> CaseResult:
        if self.results is None:
            run = run_implementation(self.impl, self.cases, self.settings)
            self.results = {r.case.id: r for r in run.results}
        return self.results[case.id]


class CgspecImpl(pytest.Collector):
    def collect(self):            # items are made in pytest_collection_modifyitems
        return []


class VectorItem(pytest.Item):
    def __init__(self, *, run: _LazyRun, case: Case, known: Optional[str], skip_unsupported: bool, **kw):
        super().__init__(**kw)
        self.run, self.case, self.known, self.skip_unsupported = run, case, known, skip_unsupported
        self.add_marker(pytest.mark.cgspec)

    def runtest(self) -> None:
        r = self.run.result(self.case)
        if r.passed:
            return
        if self.known:
            pytest.xfail(f"known failure: {self.known}")
        if r.outcome == "unsupported" and self.skip_unsupported:
            pytest.skip(f"{self.case.op}: unsupported")
        raise VectorFailure(failure_text(r))

    def repr_failure(self, excinfo, style=None):
        if isinstance(excinfo.value, VectorFailure):
            return str(excinfo.value)
        return super().repr_failure(excinfo, style)

    def reportinfo(self):
        return self.case.file, None, f"{self.case.op} {self.case.id}"


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "cgspec: a cgspec vector (from --cgspec-impl or @vectors)")


@pytest.hookimpl(tryfirst=True)       # before -k / -m deselect the items
def pytest_collection_modifyitems(session: pytest.Session, config: pytest.Config, items: list) -> None:
    specs = config.getoption("cgspec_impl")
    if not specs:
        return
    from .impls import parse_impl
    cases = _select(load_cases(case_files(config.getoption("cgspec_cases"))), config.getoption("cgspec_op"))
    if not cases:
        raise pytest.UsageError("--cgspec-op selects no vectors")
    known = None
    if config.getoption("cgspec_known_failures"):
        from .known_failures import load
        known = load(config.getoption("cgspec_known_failures"))
    timeout = config.getoption("cgspec_timeout")
    settings = Settings(level=config.getoption("cgspec_level"), timeout=timeout, start_timeout=max(timeout, 10.0))
    for spec in specs:
        try:
            impl = parse_impl(spec)
        except (ValueError, FileNotFoundError) as e:
            raise pytest.UsageError(f"--cgspec-impl: {e}") from None
        listed = known.for_impl(impl.label) if known else {}
        run = _LazyRun(impl, cases, settings)
        parent = CgspecImpl.from_parent(session, name=f"cgspec[{impl.label}]", nodeid=f"cgspec[{impl.label}]")
        for case in cases:
            items.append(VectorItem.from_parent(parent, name=case.id, run=run, case=case,
                                                known=listed.get(case.id),
                                                skip_unsupported=config.getoption("cgspec_skip_unsupported")))


# --- in-process: @vectors(op) ------------------------------------------------------------

class ArgumentShape(Exception):
    """The vector's arguments do not decode: it tests the protocol layer, not the function."""


def _decode(t: dict[str, Any], v: Any, where: str) -> Any:
    from cgref.errors import CgError
    from cgref.wire import codec
    try:
        if v is None and t.get("nullable"):
            return None
        kind = t.get("type")
        if kind == "number":
            return codec.as_number(v, where)
        if kind == "int":
            return codec.as_int(v, where)
        if kind in ("point", "vec3"):
            return codec.as_vector(v, 2 if kind == "point" else 3, where)
        if kind == "window":
            return codec.as_window(v, where)
        if kind == "image":
            return codec.as_image(v, where)
        if kind == "string" and "enum" in t:
            return codec.as_enum(v, tuple(t["enum"]), where)
        if kind == "array" and "items" in t and isinstance(v, list):
            return [_decode(t["items"], x, f"{where}[{i}]") for i, x in enumerate(v)]
        return v
    except CgError as e:
        raise ArgumentShape(str(e)) from None


@dataclass(frozen=True)
class Vector:
    case: Case
    level: str = "strict"

    @property
    def id(self) -> str:
        return self.case.id

    @property
    def op(self) -> str:
        return self.case.op

    @property
    def args(self) -> dict[str, Any]:
        """The arguments as JSON (non-finite numbers as "NaN", "Infinity", "-Infinity")."""
        return self.case.args

    @property
    def expect(self) -> Any:
        return self.case.data.get("expect")

    @property
    def expect_error(self) -> Optional[str]:
        return self.case.data.get("expect_error")

    def values(self) -> list[Any]:
        """The arguments decoded, in the catalogue's order (the order the starter kits use)."""
        spec = catalogue().ops[self.op].args
        missing = [name for name in spec if name not in self.args]
        if missing or set(self.args) - set(spec):
            raise ArgumentShape(f"arguments {sorted(self.args)} are not the catalogue's {list(spec)}")
        return [_decode(t, self.args[name], name) for name, t in spec.items()]

    def check(self, fn: Callable[..., Any]) -> None:
        """Call fn with the decoded arguments; fail with the runner's diff unless it passes."""
        try:
            values = self.values()
        except ArgumentShape as e:
            pytest.skip(f"{self.id} checks the protocol layer's argument decoding ({e}); "
                        "run it through the protocol (pytest --cgspec-impl or cgspec run)")
        try:
            got = fn(*values)
        except Exception as e:          # noqa: BLE001 - a spec error is any exception with a code
            if not isinstance(getattr(e, "code", None), str):
                raise
            return self.check_error(e)
        self.check_value(got)

    def check_value(self, got: Any) -> None:
        """Compare a result (Python values: dataclasses, tuples, floats) with the expectation."""
        from cgref.wire.codec import encode
        self._judge({"type": "result", "value": encode(got)})

    def check_error(self, error: Any) -> None:
        """Compare a raised spec error (an object with `code`, maybe `detail`) with the expectation."""
        reply = {"type": "error", "code": error.code, "message": str(error)}
        if getattr(error, "detail", None) is not None:
            reply["detail"] = error.detail
        self._judge(reply)

    def _judge(self, reply: dict[str, Any]) -> None:
        outcome, diffs, note = judge(self.case, reply, self.level, catalogue())
        if outcome in ("pass", "acceptable"):
            return
        got = reply.get("value") if reply["type"] == "result" else reply
        r = CaseResult("in-process", self.case, outcome, got=got, diffs=diffs, note=note)
        raise VectorFailure(failure_text(r))

    def __repr__(self) -> str:
        return f"Vector({self.id!r})"


@lru_cache(maxsize=8)
def _loaded(cases: tuple[str, ...]) -> list[Case]:
    """One read of the vector files per session, however many tests a module decorates."""
    return load_cases(case_files(cases))


def load_vectors(op: str, level: str = "strict", cases: Optional[list[str]] = None) -> list[Vector]:
    """Every vector of an op (an exact op name, or a glob like 'clip.*')."""
    found = _select(_loaded(tuple(cases or ())), [op])
    if not found:
        raise ValueError(f"no vectors for op {op!r}")
    return [Vector(c, level) for c in found]


def vectors(op: str, *, level: str = "strict", cases: Optional[list[str]] = None,
            where: Optional[Callable[[Vector], bool]] = None):
    """Parametrize a test over an op's vectors: the argument `vector` is a Vector, its test id the vector id."""
    vs = [v for v in load_vectors(op, level, cases) if where is None or where(v)]
    return pytest.mark.parametrize("vector", [pytest.param(v, id=v.id, marks=pytest.mark.cgspec) for v in vs])
