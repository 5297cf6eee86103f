"""Running vectors on one implementation: pipelined calls, outcomes, restarts (spec/protocol.md)."""

from __future__ import annotations

import subprocess
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

from .cases import Case
from .catalogue import Catalogue, catalogue
from .compare import Diff, compare
from .session import Diagnostics, Process, await_reply, greet

OUTCOMES = ("pass", "acceptable", "fail", "error-mismatch", "unsupported", "crash", "timeout", "protocol-error")
PASSING = ("pass", "acceptable")


@dataclass
class Implementation:
    label: str
    command: Any                        # a shell string or an argv list
    cwd: Optional[str] = None
    env: Optional[dict[str, str]] = None
    preexec_fn: Optional[Callable[[], None]] = None


@dataclass
class Settings:
    level: str = "strict"
    timeout: float = 5.0                # per call, from when the call is the oldest unanswered
    start_timeout: float = 10.0         # for the hello reply
    window: int = 64                    # calls in flight
    max_start_failures: int = 3
    run_timeout: Optional[float] = None     # whole run, seconds; the rest is reported timeout
    output_limit: Optional[int] = None      # bytes of stdout+stderr per process before it is cut off


@dataclass
class CaseResult:
    impl: str
    case: Case
    outcome: str
    got: Any = None                     # the reply message (result value or error), if any
    diffs: list[Diff] = field(default_factory=list)
    note: str = ""                      # why, for outcomes that are not a comparison
    diagnostics: list[str] = field(default_factory=list)
    seconds: float = 0.0
    known_failure: str = ""             # the reason, when a known-failures list expects this to fail

    @property
    def passed(self) -> bool:
        return self.outcome in PASSING


@dataclass
class ImplRun:
    impl: Implementation
    hello: Optional[dict[str, Any]]
    results: list[CaseResult]
    starts: int = 0
    run_timed_out: bool = False


# --- judging one reply ----------------------------------------------------------------

def judge(case: Case, reply: dict[str, Any], level: str, cat: Catalogue) -> tuple[str, list[Diff], str]:
    """The outcome of a well-formed reply to a case."""
    data = case.data
    kind = reply["type"]
    if kind == "unsupported":
        return "unsupported", [], "the implementation answered unsupported"
    if "expect_error" in data:
        want = data["expect_error"]
        if kind == "error" and reply["code"] == want:
            detail = data.get("expect_detail")
            if detail is None or reply.get("detail") == detail:
                return "pass", [], ""
            return "error-mismatch", [], f"expected detail {detail!r}, got {reply.get('detail')!r}"
        if kind == "error":
            return "error-mismatch", [], f"expected error {want!r}, got error {reply['code']!r}"
        return "error-mismatch", [], f"expected error {want!r}, got a result"
    if kind == "error":
        return "error-mismatch", [], f"expected a result, got error {reply['code']!r}: {reply.get('message', '')}"
    node = cat.ops[case.op].result if case.op in cat.ops else {}
    diffs = compare(data["expect"], reply["value"], node, level)
    if not diffs:
        return "pass", [], ""
    if level == "tolerant":
        for alt in data.get("acceptable", []):
            if not compare(alt, reply["value"], node, level):
                return "acceptable", diffs, "matches an alternative listed in `acceptable`"
    return "fail", diffs, ""


# --- the session loop ------------------------------------------------------------------

class _Runner:
    def __init__(self, impl: Implementation, settings: Settings, cat: Catalogue,
                 progress: Optional[Callable[[int], None]]):
        self.impl = impl
        self.s = settings
        self.cat = cat
        self.progress = progress or (lambda n: None)
        self.proc: Optional[Process] = None
        self.hello: Optional[dict[str, Any]] = None
        self.ops: set[str] = set()
        self.next_id = 0
        self.starts = 0
        self.start_diag = Diagnostics()
        self.head_since = 0.0           # when the current head call became the oldest unanswered
        self.run_deadline: Optional[float] = None
        self.run_timed_out = False

    def start(self) -> tuple[bool, str, str]:
        """Start and greet; (ok, outcome if not ok, reason)."""
        self.starts += 1
        try:
            self.proc = Process(self.impl.command, self.impl.cwd, self.impl.env, self.impl.preexec_fn,
                                output_limit=self.s.output_limit)
        except (OSError, subprocess.SubprocessError) as e:
            self.proc = None
            return False, "crash", f"could not start: {e}"
        diag = Diagnostics()
        start_timeout = self.s.start_timeout
        if self.run_deadline is not None:
            start_timeout = max(min(start_timeout, self.run_deadline - time.monotonic()), 0.0)
        hello, failure = greet(self.proc, start_timeout, diag)
        if failure is not None:
            self.stop(diag)
            return False, failure[0], failure[1]
        self.hello = hello
        self.ops = {o for o in hello["ops"] if isinstance(o, str)}
        self.start_diag.extend(diag)
        return True, "", ""

    def stop(self, diag: Optional[Diagnostics] = None) -> None:
        if self.proc is not None:
            self.proc.kill()
            if diag is not None:
                self.proc.drain_stderr(diag)
                self.start_diag.extend(diag)
            self.proc = None

    def bye(self, last: Optional[CaseResult] = None) -> None:
        """End the session; stderr that arrives after the last reply is kept with the last case."""
        if self.proc is None:
            return
        self.proc.send({"type": "bye"})
        self.proc.close_stdin()
        if self.proc.wait_exit(self.s.timeout) is not None:
            self.proc.join_stderr(1.0)
        if last is not None:
            diag = Diagnostics()
            self.proc.drain_stderr(diag)
            last.diagnostics.extend(diag.render())
        self.proc.kill()
        self.proc = None

    def run(self, cases: list[Case]) -> list[CaseResult]:
        results: dict[int, CaseResult] = {}
        pending: deque[int] = deque(range(len(cases)))
        inflight: deque[tuple[int, int, float]] = deque()   # (case index, call id, sent at)
        diags: dict[int, Diagnostics] = {}
        failures_in_row = 0

        def finish(i: int, r: CaseResult) -> None:
            results[i] = r
            self.progress(1)

        if self.s.run_timeout is not None:
            self.run_deadline = time.monotonic() + self.s.run_timeout

        def out_of_time() -> bool:
            return self.run_deadline is not None and time.monotonic() >= self.run_deadline

        while pending or inflight:
            if out_of_time():
                self.run_timed_out = True
                for i, _, _ in reversed(inflight):
                    pending.appendleft(i)
                inflight.clear()
                for i in list(pending):
                    finish(i, CaseResult(self.impl.label, cases[i], "timeout",
                                         note=f"whole-run timeout: the run passed {self.s.run_timeout:g} s "
                                              "before this case was answered"))
                pending.clear()
                self.stop()
                break
            if self.proc is None:
                ok, outcome, why = self.start()
                if not ok:
                    failures_in_row += 1
                    if failures_in_row >= self.s.max_start_failures:
                        for i in list(pending):
                            finish(i, CaseResult(self.impl.label, cases[i], outcome,
                                                 note=f"{why} ({failures_in_row} starts failed in a row)",
                                                 diagnostics=self.start_diag.render()))
                        pending.clear()
                        break
                    continue
                failures_in_row = 0
            # fill the pipeline; cases of ops the hello did not list are answered here
            while pending and len(inflight) < self.s.window:
                i = pending.popleft()
                case = cases[i]
                if case.op not in self.ops:
                    finish(i, CaseResult(self.impl.label, case, "unsupported",
                                         note="op not listed in the implementation's hello"))
                    continue
                cid = self.next_id
                self.next_id += 1
                self.proc.send({"type": "call", "id": cid, "op": case.op, "args": case.args})
                inflight.append((i, cid, time.monotonic()))
            if not inflight:
                continue
            head, head_id, sent_at = inflight[0]
            diag = diags.setdefault(head, Diagnostics())
            if self.start_diag.lines or self.start_diag.dropped:
                diag.extend(self.start_diag)
                self.start_diag = Diagnostics()
            started = max(sent_at, self.head_since)
            deadline = started + self.s.timeout
            if self.run_deadline is not None:
                deadline = min(deadline, self.run_deadline)
            reply, failure = await_reply(self.proc, head_id, deadline, diag)
            inflight.popleft()
            self.head_since = time.monotonic()
            elapsed = self.head_since - started
            if failure is not None:
                outcome, note = failure
                if outcome == "timeout" and out_of_time():
                    self.run_timed_out = True
                    note = (f"whole-run timeout: the run passed {self.s.run_timeout:g} s "
                            "while this reply was awaited")
                finish(head, CaseResult(self.impl.label, cases[head], outcome, note=note,
                                        diagnostics=diag.render(), seconds=elapsed))
                # the rest of the pipeline goes to a fresh process, in order
                for i, _, _ in reversed(inflight):
                    pending.appendleft(i)
                inflight.clear()
                self.stop()
                continue
            outcome, diffs, note = judge(cases[head], reply, self.s.level, self.cat)
            got = reply.get("value") if reply["type"] == "result" else {
                k: v for k, v in reply.items() if k in ("type", "code", "message", "detail")}
            finish(head, CaseResult(self.impl.label, cases[head], outcome, got=got, diffs=diffs,
                                    note=note, diagnostics=diag.render(), seconds=elapsed))
        self.bye(results.get(len(cases) - 1))
        return [results[i] for i in range(len(cases)) if i in results]


def run_implementation(impl: Implementation, cases: list[Case], settings: Settings = Settings(),
                       progress: Optional[Callable[[int], None]] = None,
                       cat: Optional[Catalogue] = None) -> ImplRun:
    r = _Runner(impl, settings, cat or catalogue(), progress)
    results = r.run(cases)
    return ImplRun(impl, r.hello, results, r.starts, r.run_timed_out)


def hello_only(impl: Implementation, settings: Settings = Settings()) -> Optional[dict[str, Any]]:
    """Start, greet, say bye: the hello reply, or None."""
    r = _Runner(impl, settings, catalogue(), None)
    ok, _, _ = r.start()
    if ok:
        r.bye()
        return r.hello
    return None
