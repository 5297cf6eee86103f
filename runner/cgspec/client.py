"""A persistent protocol client, restarted after a failure: one call, or a batch pipelined.

The runner pipelines whole vector files; fuzzing and properties ask a question (or a batch
of them) and need the answers before choosing the next, so they use this instead.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Optional

import orjson

from .cases import dumps
from .impls import Implementation
from .session import Diagnostics, Process, Settings, await_reply, start, stop


@dataclass
class Answer:
    """What an implementation said to one call."""

    kind: str                       # result | error | unsupported | crash | timeout | protocol-error
    value: Any = None               # the result value
    code: Optional[str] = None      # the error code
    detail: Optional[str] = None
    note: str = ""
    diagnostics: list[str] = field(default_factory=list)

    def summary(self) -> str:
        if self.kind == "result":
            return "result"
        if self.kind == "error":
            return f"error {self.code}" + (f"/{self.detail}" if self.detail else "")
        return self.kind


@dataclass
class Pending:
    """Calls sent by Client.begin and not yet collected."""

    op: str
    args_list: list[Any]
    first: int                          # the id of the first call
    answers: Optional[list[Answer]]     # known without asking (the process did not start, op not listed)


class Client:
    def __init__(self, impl: Implementation, settings: Settings = Settings()):
        self.impl = impl
        self.s = settings
        self.proc: Optional[Process] = None
        self.ops: set[str] = set()
        self.hello: Optional[dict[str, Any]] = None
        self.next_id = 0
        self.starts = 0
        self.calls = 0

    def _ensure(self) -> Optional[Answer]:
        if self.proc is not None:
            return None
        self.starts += 1
        diag = Diagnostics()
        self.proc, hello, failure = start(self.impl, self.s, self.s.start_timeout, diag)
        if failure is not None:
            return Answer(failure[0], note=failure[1], diagnostics=diag.render())
        self.hello = hello
        self.ops = {o for o in hello["ops"] if isinstance(o, str)}
        return None

    def supports(self, op: str) -> bool:
        return self._ensure() is None and op in self.ops

    def call(self, op: str, args: Any) -> Answer:
        """One call; `args` is the args object, or its JSON text as bytes (sent as written)."""
        return self.call_many(op, [args])[0]

    def call_many(self, op: str, args_list: list[Any]) -> list[Answer]:
        """Calls of one op, pipelined: all sent in one write, answered in order. After a failure
        the process is restarted for the calls after the failing one."""
        return self.end(self.begin(op, args_list))

    def begin(self, op: str, args_list: list[Any]) -> "Pending":
        """Send the calls and return at once, so that several implementations work on one batch
        at the same time; `end` collects the answers."""
        failed = self._ensure()
        if failed is None and op not in self.ops:
            failed = Answer("unsupported", note="op not listed in hello")
        if failed is not None:
            return Pending(op, args_list, -1, [failed] * len(args_list))
        first = self.next_id
        op_json = orjson.dumps(op)
        lines = [b'{"type":"call","id":%d,"op":%s,"args":%s}\n'
                 % (first + k, op_json, args if isinstance(args, bytes) else dumps(args))
                 for k, args in enumerate(args_list)]
        self.next_id += len(args_list)
        self.calls += len(args_list)
        self.proc.send_lines(lines)
        return Pending(op, args_list, first, None)

    def end(self, pending: "Pending") -> list[Answer]:
        if pending.answers is not None:
            return pending.answers
        out: list[Answer] = []
        for k in range(len(pending.args_list)):
            diag = Diagnostics()
            reply, failure = await_reply(self.proc, pending.first + k, time.monotonic() + self.s.timeout, diag)
            if failure is not None:
                self.proc.kill()
                self.proc = None
                out.append(Answer(failure[0], note=failure[1], diagnostics=diag.render()))
                rest = pending.args_list[k + 1:]
                return out + (self.call_many(pending.op, rest) if rest else [])
            out.append(_answer(reply, diag))
        return out

    def value(self, op: str, args: dict[str, Any]) -> Any:
        """The result value, or None for an error reply; any other answer is an AssertionError
        (for properties: a crash or a hang is never an acceptable answer)."""
        a = self.call(op, args)
        assert a.kind in ("result", "error"), f"{self.impl.label} {op}: {a.kind} {a.note}"
        return a.value if a.kind == "result" else None

    def close(self) -> None:
        if self.proc is not None:
            stop(self.proc, 0.5)
            self.proc = None

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def _answer(reply: dict[str, Any], diag: Diagnostics) -> Answer:
    diagnostics = diag.render() if diag.lines or diag.dropped else []
    kind = reply["type"]
    if kind == "result":
        return Answer("result", value=reply["value"], diagnostics=diagnostics)
    if kind == "error":
        return Answer("error", code=reply["code"], detail=reply.get("detail"),
                      note=reply.get("message", ""), diagnostics=diagnostics)
    return Answer("unsupported", diagnostics=diagnostics)
