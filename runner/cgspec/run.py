"""Running vectors on one implementation: pipelined calls, outcomes, restarts (spec/protocol.md)."""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import orjson

from .cases import Case
from .catalogue import Catalogue, catalogue
from .compare import TOLERANT_RULE_SPEC, TOLERANT_RULES, Diff, compare
from .impls import Implementation
from .session import SLOW, Diagnostics, Process, Settings, await_reply, start, stop

__all__ = ["OUTCOMES", "PASSING", "Implementation", "Settings", "CaseResult", "ImplRun", "judge",
           "run_implementation", "hello_only"]

OUTCOMES = ("pass", "acceptable", "fail", "error-mismatch", "unsupported", "crash", "timeout", "protocol-error",
            "not-run")
PASSING = ("pass", "acceptable")
HEALTHY_SESSION = 16      # calls answered before a failure that make a session count as working
PROGRESS_EVERY = 512      # results between two progress updates (rendering stays off the hot path)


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
    gave_up: str = ""                   # why the rest was not run, when the runner gave up


# --- judging one reply ----------------------------------------------------------------

def byte_match(case: Case, reply: dict[str, Any]) -> bool:
    """A result whose canonical bytes equal the expected value's: a pass at every level, found
    without walking the value (see session.parse_protocol for SLOW)."""
    if case.expect_bytes is None or reply["type"] != "result" or SLOW in reply:
        return False
    try:
        return orjson.dumps(reply["value"], option=orjson.OPT_SORT_KEYS) == case.expect_bytes
    except TypeError:
        return False


def judge(case: Case, reply: dict[str, Any], level: str, cat: Catalogue) -> tuple[str, list[Diff], str]:
    """The outcome of a well-formed reply to a case."""
    if byte_match(case, reply):
        return "pass", [], ""
    kind = reply["type"]
    data = case.data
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
    diffs = compare(data["expect"], reply["value"], node, level, args=case.args)
    if not diffs:
        return "pass", [], ""
    if level == "tolerant":
        rule = node.get("tolerant_rule")
        if rule and not TOLERANT_RULES[rule](data["expect"], reply["value"], node, case.args, level):
            return "acceptable", diffs, f"within the op's tolerant rule ({TOLERANT_RULE_SPEC[rule]})"
        for alt in data.get("acceptable", []):
            if not compare(alt, reply["value"], node, level, args=case.args):
                return "acceptable", diffs, "matches an alternative listed in `acceptable`"
    return "fail", diffs, ""


def reply_got(reply: dict[str, Any]) -> Any:
    """What a case result keeps of a reply: the value, or the error's fields."""
    if reply["type"] == "result":
        return reply["value"]
    return {k: v for k, v in reply.items() if k in ("type", "code", "message", "detail")}


# --- the session loop ------------------------------------------------------------------

class _Runner:
    """Drives one implementation through a list of cases: a pipeline of up to `window` calls,
    one case awaited at a time in order; after a failure the rest of the pipeline goes to a
    fresh process. Each step of `run` is a method below."""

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
        self.gave_up = ""
        self._op_json: dict[str, bytes] = {}

    # --- process -------------------------------------------------------------------
    def start(self) -> tuple[bool, str, str]:
        """Start and greet; (ok, outcome if not ok, reason)."""
        self.starts += 1
        start_timeout = self.s.start_timeout
        if self.run_deadline is not None:
            start_timeout = max(min(start_timeout, self.run_deadline - time.monotonic()), 0.0)
        diag = Diagnostics()
        self.proc, hello, failure = start(self.impl, self.s, start_timeout, diag)
        if failure is not None:
            self.start_diag.extend(diag)
            return False, failure[0], failure[1]
        self.hello = hello
        self.ops = {o for o in hello["ops"] if isinstance(o, str)}
        self.start_diag.extend(diag)
        self.answered = 0               # calls answered by this process
        return True, "", ""

    def stop(self) -> None:
        """Kill the process (after a failure: nothing more is read from it)."""
        if self.proc is not None:
            self.proc.kill()
            self.proc = None

    def bye(self, last: Optional[CaseResult] = None) -> None:
        """End the session; stderr that arrives after the last reply is kept with the last case."""
        if self.proc is None:
            return
        diag = Diagnostics()
        stop(self.proc, self.s.timeout, diag)
        if last is not None:
            last.diagnostics.extend(diag.render())
        self.proc = None

    # --- the run -------------------------------------------------------------------
    def run(self, cases: list[Case]) -> list[CaseResult]:
        self.cases = cases
        self.results: list[Optional[CaseResult]] = [None] * len(cases)
        self.pending: deque[int] = deque(range(len(cases)))
        self.inflight: deque[tuple[int, int, float]] = deque()   # (case index, call id, sent at)
        self.unreported = 0
        self.start_failures = 0         # starts that failed in a row
        self.failed_sessions = 0        # sessions that ended in a failure in a row
        if self.s.run_timeout is not None:
            self.run_deadline = time.monotonic() + self.s.run_timeout
        while self.pending or self.inflight:
            if self._out_of_time():
                self._time_out_the_rest()
                break
            if self.proc is None:
                if not self._restart():
                    break
                if self.proc is None:
                    continue
            self._fill_pipeline()
            if self.inflight:
                self._await_head()
        self.progress(self.unreported)
        self.bye(self.results[-1] if cases else None)
        return [r for r in self.results if r is not None]

    def _finish(self, i: int, r: CaseResult) -> None:
        self.results[i] = r
        self.unreported += 1
        if self.unreported >= PROGRESS_EVERY:
            self.progress(self.unreported)
            self.unreported = 0

    def _out_of_time(self) -> bool:
        return self.run_deadline is not None and time.monotonic() >= self.run_deadline

    def _requeue_inflight(self) -> None:
        """The calls in flight go back to the front of the queue, in order, for a fresh process."""
        for i, _, _ in reversed(self.inflight):
            self.pending.appendleft(i)
        self.inflight.clear()

    def _finish_pending(self, outcome: str, note: str, diagnostics: Optional[list[str]] = None) -> None:
        for i in self.pending:
            self._finish(i, CaseResult(self.impl.label, self.cases[i], outcome, note=note,
                                       diagnostics=list(diagnostics or [])))
        self.pending.clear()

    def _time_out_the_rest(self) -> None:
        self.run_timed_out = True
        self._requeue_inflight()
        self._finish_pending("timeout", f"whole-run timeout: the run passed {self.s.run_timeout:g} s "
                                        "before this case was answered")
        self.stop()

    def _restart(self) -> bool:
        """Start a process; False when the run gives up (too many failed starts in a row)."""
        ok, outcome, why = self.start()
        if ok:
            self.start_failures = 0
            return True
        self.start_failures += 1
        if self.start_failures >= self.s.max_start_failures:
            self._finish_pending(outcome, f"{why} ({self.start_failures} starts failed in a row)",
                                 self.start_diag.render())
            return False
        return True

    def _call_line(self, cid: int, case: Case) -> bytes:
        op = self._op_json.get(case.op)
        if op is None:
            op = self._op_json[case.op] = orjson.dumps(case.op)
        return b'{"type":"call","id":%d,"op":%s,"args":%s}\n' % (cid, op, case.wire_args())

    def _fill_pipeline(self) -> None:
        """Send calls until `window` are in flight (in one write; topped up once half have been
        answered, so writes are few); cases of ops the hello did not list are answered here."""
        if len(self.inflight) > self.s.window // 2:
            return
        lines: list[bytes] = []
        now = time.monotonic()
        while self.pending and len(self.inflight) < self.s.window:
            i = self.pending.popleft()
            case = self.cases[i]
            if case.op not in self.ops:
                self._finish(i, CaseResult(self.impl.label, case, "unsupported",
                                           note="op not listed in the implementation's hello"))
                continue
            cid = self.next_id
            self.next_id += 1
            lines.append(self._call_line(cid, case))
            self.inflight.append((i, cid, now))
        self.proc.send_lines(lines)

    def _await_head(self) -> None:
        """Wait for the oldest call's reply and judge it; on a failure, end the session."""
        head, head_id, sent_at = self.inflight[0]
        diag = Diagnostics()
        if self.start_diag.lines or self.start_diag.dropped:
            diag.extend(self.start_diag)
            self.start_diag = Diagnostics()
        started = max(sent_at, self.head_since)
        deadline = started + self.s.timeout
        if self.run_deadline is not None:
            deadline = min(deadline, self.run_deadline)
        reply, failure = await_reply(self.proc, head_id, deadline, diag)
        self.inflight.popleft()
        self.head_since = time.monotonic()
        elapsed = self.head_since - started
        case = self.cases[head]
        if failure is not None:
            self._session_failed(head, failure, diag, elapsed)
            return
        self.answered += 1
        outcome, diffs, note = judge(case, reply, self.s.level, self.cat)
        self._finish(head, CaseResult(self.impl.label, case, outcome, got=reply_got(reply), diffs=diffs,
                                      note=note, diagnostics=diag.render() if diag.lines or diag.dropped else [],
                                      seconds=elapsed))

    def _session_failed(self, head: int, failure: tuple[str, str], diag: Diagnostics, elapsed: float) -> None:
        """The head case gets the failure; the rest of the pipeline goes to a fresh process,
        unless too many sessions in a row have failed (then the rest is not run)."""
        outcome, note = failure
        if outcome == "timeout" and self._out_of_time():
            self.run_timed_out = True
            note = (f"whole-run timeout: the run passed {self.s.run_timeout:g} s "
                    "while this reply was awaited")
        self._finish(head, CaseResult(self.impl.label, self.cases[head], outcome, note=note,
                                      diagnostics=diag.render(), seconds=elapsed))
        self._requeue_inflight()
        self.stop()
        self.failed_sessions = 1 if self.answered >= HEALTHY_SESSION else self.failed_sessions + 1
        limit = self.s.max_failed_sessions
        if limit and self.failed_sessions >= limit and self.pending:
            self.gave_up = (f"gave up after {self.failed_sessions} sessions in a row ended in a crash, timeout "
                            f"or protocol error (the last: {outcome} at {self.cases[head].id}); "
                            f"{len(self.pending)} cases not run (--max-failed-sessions)")
            self._finish_pending("not-run", f"not run: the runner {self.gave_up}")


def run_implementation(impl: Implementation, cases: list[Case], settings: Settings = Settings(),
                       progress: Optional[Callable[[int], None]] = None,
                       cat: Optional[Catalogue] = None) -> ImplRun:
    r = _Runner(impl, settings, cat or catalogue(), progress)
    results = r.run(cases)
    return ImplRun(impl, r.hello, results, r.starts, r.run_timed_out, r.gave_up)


def hello_only(impl: Implementation, settings: Settings = Settings()) -> Optional[dict[str, Any]]:
    """Start, greet, say bye: the hello reply, or None."""
    r = _Runner(impl, settings, catalogue(), None)
    ok, _, _ = r.start()
    if ok:
        r.bye()
        return r.hello
    return None
