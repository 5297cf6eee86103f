"""A persistent, synchronous protocol client: one call at a time, restarted after a failure.

The runner pipelines whole vector files; fuzzing and properties ask one question at a
time and need the answer before choosing the next, so they use this instead.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Optional

from .run import Implementation, Settings
from .session import Diagnostics, Process, await_reply, greet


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
        try:
            self.proc = Process(self.impl.command, self.impl.cwd, self.impl.env, self.impl.preexec_fn)
        except OSError as e:
            return Answer("crash", note=f"could not start: {e}")
        diag = Diagnostics()
        hello, failure = greet(self.proc, self.s.start_timeout, diag)
        if failure is not None:
            self.close()
            return Answer(failure[0], note=failure[1], diagnostics=diag.render())
        self.hello = hello
        self.ops = {o for o in hello["ops"] if isinstance(o, str)}
        return None

    def supports(self, op: str) -> bool:
        return self._ensure() is None and op in self.ops

    def call(self, op: str, args: dict[str, Any]) -> Answer:
        failed = self._ensure()
        if failed is not None:
            return failed
        if op not in self.ops:
            return Answer("unsupported", note="op not listed in hello")
        cid = self.next_id
        self.next_id += 1
        self.calls += 1
        self.proc.send({"type": "call", "id": cid, "op": op, "args": args})
        diag = Diagnostics()
        reply, failure = await_reply(self.proc, cid, time.monotonic() + self.s.timeout, diag)
        if failure is not None:
            self.close()
            return Answer(failure[0], note=failure[1], diagnostics=diag.render())
        kind = reply["type"]
        if kind == "result":
            return Answer("result", value=reply["value"], diagnostics=diag.render())
        if kind == "error":
            return Answer("error", code=reply["code"], detail=reply.get("detail"),
                          note=reply.get("message", ""), diagnostics=diag.render())
        return Answer("unsupported", diagnostics=diag.render())

    def value(self, op: str, args: dict[str, Any]) -> Any:
        """The result value, or None for an error reply; any other answer is an AssertionError
        (for properties: a crash or a hang is never an acceptable answer)."""
        a = self.call(op, args)
        assert a.kind in ("result", "error"), f"{self.impl.label} {op}: {a.kind} {a.note}"
        return a.value if a.kind == "result" else None

    def close(self) -> None:
        if self.proc is not None:
            self.proc.send({"type": "bye"})
            self.proc.close_stdin()
            self.proc.wait_exit(0.5)
            self.proc.kill()
            self.proc = None

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()
