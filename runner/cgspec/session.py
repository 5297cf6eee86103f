"""One implementation process speaking protocol v1 (spec/protocol.md).

The process runs in its own process group; three threads move bytes so that nothing the
implementation does (not reading stdin, printing forever, never ending a line) can block
or exhaust the runner: a writer thread feeds stdin, a reader thread turns stdout into
bounded lines on a bounded queue, and a second reader keeps the newest stderr lines.
"""

from __future__ import annotations

import json
import os
import queue
import re
import signal
import subprocess
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Optional, Sequence, Union

import orjson

if TYPE_CHECKING:
    from .impls import Implementation

MAX_MESSAGE = 4 * 1024 * 1024   # a protocol line longer than this is cut and cannot parse
MAX_DIAG_LINE = 8 * 1024        # diagnostic output kept per line
MAX_DIAG_CASE = 64 * 1024       # diagnostic output kept per case
STDOUT_QUEUE = 16               # chunks of lines in flight from the reader; it blocks (and so does the child) beyond
STDERR_KEEP = 256               # newest stderr lines kept between two replies

PROTOCOL_TYPES = ("hello", "result", "error", "unsupported")
ERROR_CODES = ("invalid_argument", "out_of_range", "degenerate", "malformed")


@dataclass
class Settings:
    """How the runner and the client drive an implementation."""

    level: str = "strict"
    timeout: float = 5.0                # per call, from when the call is the oldest unanswered
    start_timeout: float = 10.0         # for the hello reply
    window: int = 256                   # calls in flight
    max_start_failures: int = 3
    max_failed_sessions: int = 10       # give up after this many failed sessions in a row (0: never)
    run_timeout: Optional[float] = None     # whole run, seconds; the rest is reported timeout
    output_limit: Optional[int] = None      # bytes of stdout+stderr per process before it is cut off


@dataclass
class Diagnostics:
    """Non-protocol output attributed to one case, bounded."""

    lines: list[str] = field(default_factory=list)
    size: int = 0
    dropped: int = 0

    def add(self, source: str, text: str, cut: bool = False) -> None:
        if len(text) > MAX_DIAG_LINE:
            text, cut = text[:MAX_DIAG_LINE], True
        line = f"[{source}] {text}" + (" [line cut]" if cut else "")
        if self.size + len(line) > MAX_DIAG_CASE:
            self.dropped += 1
            return
        self.lines.append(line)
        self.size += len(line)

    def extend(self, other: "Diagnostics") -> None:
        for line in other.lines:
            if self.size + len(line) > MAX_DIAG_CASE:
                self.dropped += 1
            else:
                self.lines.append(line)
                self.size += len(line)
        self.dropped += other.dropped

    def render(self) -> list[str]:
        out = list(self.lines)
        if self.dropped:
            out.append(f"[runner] {self.dropped} more lines of output not kept (limit {MAX_DIAG_CASE} bytes per case)")
        return out


class Event:
    LINE = "line"
    EOF = "eof"


def _read_lines(stream, sink: Callable[[bytes, bool], None], max_len: int,
                count: Optional[Callable[[int], bool]] = None,
                end_chunk: Optional[Callable[[], None]] = None) -> None:
    """Split a byte stream into lines, keeping at most max_len bytes of each.

    `count`, if given, is told the size of every chunk read; when it returns False the
    stream is read no further (the output cap, see Process). `end_chunk`, if given, is
    called after the lines completed by each chunk went to the sink."""
    buf = bytearray()
    cut = False
    fd = stream.fileno()
    try:
        while True:
            chunk = os.read(fd, 65536)
            if not chunk:
                break
            if count is not None and not count(len(chunk)):
                break
            start = 0
            while True:
                nl = chunk.find(b"\n", start)
                piece = chunk[start:] if nl < 0 else chunk[start:nl]
                room = max_len - len(buf)
                if len(piece) > room:
                    buf += piece[:max(room, 0)]
                    cut = True
                else:
                    buf += piece
                if nl < 0:
                    break
                sink(bytes(buf), cut)
                buf.clear()
                cut = False
                start = nl + 1
            if end_chunk is not None:
                end_chunk()
    except (OSError, ValueError):
        pass
    if buf:
        sink(bytes(buf), cut)


@dataclass
class Reply:
    """A parsed protocol message from the implementation."""

    msg: dict[str, Any]

    @property
    def type(self) -> str:
        return self.msg["type"]


def parse_protocol(line: str) -> Optional[dict[str, Any]]:
    """The message if the line is a protocol message, else None (it is diagnostic output).

    orjson reads the common case. Lines it refuses (bare NaN tokens, 1e400, lone surrogates)
    or would read differently (integers past 64 bits, which it makes floats: an integer
    token of 19 digits or more) are read by the json module, so every message is what the json module
    reads. Those are marked with SLOW: their values may hold floats that orjson writes as
    null, so they never take the byte-match shortcut (run.byte_match)."""
    if _LONG_DIGITS.search(line):
        return _parse_slow(line)
    try:
        msg = orjson.loads(line)
    except orjson.JSONDecodeError:
        return _parse_slow(line)
    if isinstance(msg, dict) and msg.get("type") in PROTOCOL_TYPES:
        return msg
    return None


_LONG_DIGITS = re.compile(r"(?<![0-9.])[0-9]{19,}(?![0-9.eE])")   # an integer token of 19+ digits
SLOW = "\0json"    # set on a message the json module read; never a key of a JSON message


def _parse_slow(line: str) -> Optional[dict[str, Any]]:
    try:
        msg = json.loads(line)
    except (ValueError, RecursionError):
        return None
    if isinstance(msg, dict) and msg.get("type") in PROTOCOL_TYPES:
        msg[SLOW] = True
        return msg
    return None


def shape_error(msg: dict[str, Any]) -> Optional[str]:
    """Why a reply message (not hello) has the wrong shape, or None."""
    cid = msg.get("id")
    if not isinstance(cid, int) or isinstance(cid, bool):
        return f"a {msg['type']} message without an integer id"
    if msg["type"] == "result" and "value" not in msg:
        return "a result message without a value"
    if msg["type"] == "error":
        if msg.get("code") not in ERROR_CODES:
            return f"an error message with code {msg.get('code')!r}, not one of the closed list"
        if "detail" in msg and not isinstance(msg["detail"], str):
            return "an error message whose detail is not a string"
    return None


class Process:
    """A running implementation: send lines, receive events, kill the whole group.

    `output_limit` (bytes, stdout and stderr together, over the life of the process) is the
    output cap: past it the process group is killed and `output_cut` is set, so the case
    awaiting a reply ends as a crash whose note says the program was cut off."""

    def __init__(self, command: Union[str, Sequence[str]], cwd: Optional[str] = None,
                 env: Optional[dict[str, str]] = None, preexec_fn: Optional[Callable[[], None]] = None,
                 output_limit: Optional[int] = None):
        self.output_limit = output_limit
        self.output_bytes = 0
        self.output_cut = False
        self._count_lock = threading.Lock()
        shell = isinstance(command, str)
        self.proc = subprocess.Popen(
            command, shell=shell, cwd=cwd, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, start_new_session=True, bufsize=0, preexec_fn=preexec_fn)
        # lists of (kind, text, cut, when read), one list per chunk read: the read time orders
        # stdout against stderr; `_ready` holds the rest of the list being consumed
        self.events: "queue.Queue[list[tuple[str, str, bool, float]]]" = queue.Queue(maxsize=STDOUT_QUEUE)
        self._ready: deque[tuple[str, str, bool, float]] = deque()
        self.stderr: deque[tuple[str, bool, float]] = deque(maxlen=STDERR_KEEP)
        self.stderr_lock = threading.Lock()
        self.stderr_dropped = 0
        self._outbox: "queue.Queue[Optional[bytes]]" = queue.Queue()
        self._alive = True
        self._threads = [
            threading.Thread(target=self._pump_stdout, daemon=True),
            threading.Thread(target=self._pump_stderr, daemon=True),
            threading.Thread(target=self._pump_stdin, daemon=True),
        ]
        for t in self._threads:
            t.start()

    # --- threads -----------------------------------------------------------------
    def _pump_stdout(self) -> None:
        batch: list[tuple[str, str, bool, float]] = []

        def sink(raw: bytes, cut: bool) -> None:
            batch.append((Event.LINE, raw.decode("utf-8", errors="replace"), cut, 0.0))

        def end_chunk() -> None:
            if batch:
                when = time.monotonic()
                self._put([(k, t, c, when) for k, t, c, _ in batch])
                batch.clear()
        _read_lines(self.proc.stdout, sink, MAX_MESSAGE, self._count if self.output_limit else None, end_chunk)
        end_chunk()
        self._put([(Event.EOF, "", False, time.monotonic())])

    def _count(self, n: int) -> bool:
        """Add n bytes of output; past the cap, kill the group and stop reading."""
        with self._count_lock:
            self.output_bytes += n
            over = self.output_bytes > self.output_limit
            if over and not self.output_cut:
                self.output_cut = True
                try:
                    os.killpg(self.proc.pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
        return not over

    def _put(self, ev: list[tuple[str, str, bool, float]]) -> None:
        while self._alive:
            try:
                self.events.put(ev, timeout=0.1)
                return
            except queue.Full:
                continue

    def _pump_stderr(self) -> None:
        def sink(raw: bytes, cut: bool) -> None:
            text = raw[:MAX_DIAG_LINE].decode("utf-8", errors="replace")
            with self.stderr_lock:
                if len(self.stderr) == self.stderr.maxlen:
                    self.stderr_dropped += 1
                self.stderr.append((text, cut or len(raw) > MAX_DIAG_LINE, time.monotonic()))
        _read_lines(self.proc.stderr, sink, MAX_DIAG_LINE + 1, self._count if self.output_limit else None)

    def _pump_stdin(self) -> None:
        while True:
            data = self._outbox.get()
            if data is None:
                break
            try:
                self.proc.stdin.write(data)
                self.proc.stdin.flush()
            except (BrokenPipeError, OSError, ValueError):
                break
        try:
            self.proc.stdin.close()
        except (OSError, ValueError):
            pass

    # --- API -------------------------------------------------------------------------
    def send(self, msg: dict[str, Any]) -> None:
        self._outbox.put((json.dumps(msg, allow_nan=False, separators=(",", ":")) + "\n").encode())

    def send_lines(self, lines: list[bytes]) -> None:
        """Protocol lines already encoded (each ends in a newline), written in one go."""
        if lines:
            self._outbox.put(b"".join(lines))

    def close_stdin(self) -> None:
        self._outbox.put(None)

    def next_event(self, timeout: float) -> Optional[tuple[str, str, bool, float]]:
        if not self._ready:
            try:
                self._ready.extend(self.events.get(timeout=max(timeout, 0.0)))
            except queue.Empty:
                return None
        return self._ready.popleft()

    def drain_stderr(self, diag: Diagnostics, until: float = float("inf")) -> None:
        """Move the stderr lines read before `until` (a monotonic time) into diag."""
        if not self.stderr and not self.stderr_dropped:
            return      # the common case, without the lock (a stale read only defers lines to the next case)
        with self.stderr_lock:
            lines = [e for e in self.stderr if e[2] <= until]
            later = [e for e in self.stderr if e[2] > until]
            self.stderr.clear()
            self.stderr.extend(later)
            dropped, self.stderr_dropped = self.stderr_dropped, 0
        for text, cut, _ in lines:
            diag.add("stderr", text, cut)
        diag.dropped += dropped

    def cut_note(self) -> str:
        """The note for a process the output cap stopped, else ""."""
        if not self.output_cut:
            return ""
        return (f"output cap: the program wrote more than {self.output_limit} bytes to stdout and stderr "
                "and was cut off (killed)")

    def exit_description(self) -> str:
        code = self.proc.poll()
        if code is None:
            return "still running"
        if code < 0:
            try:
                return f"killed by signal {signal.Signals(-code).name}"
            except ValueError:
                return f"killed by signal {-code}"
        return f"exited with status {code}"

    def join_stderr(self, timeout: float) -> None:
        """Wait (briefly) until stderr is read to its end, after the process has exited."""
        self._threads[1].join(timeout)

    def wait_exit(self, timeout: float) -> Optional[int]:
        try:
            return self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None

    def kill(self) -> None:
        self._alive = False
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        try:
            self.proc.kill()
        except OSError:
            pass
        self.proc.wait()
        self._outbox.put(None)
        for stream in (self.proc.stdout, self.proc.stderr):
            try:
                stream.close()
            except OSError:
                pass


Failure = tuple[str, str]   # (outcome, reason): "crash" | "timeout" | "protocol-error"


def start(impl: "Implementation", settings: Settings, timeout: float,
          diag: Diagnostics) -> tuple[Optional[Process], Optional[dict[str, Any]], Optional[Failure]]:
    """Start an implementation (with the settings' output cap) and greet it within `timeout`:
    (process, hello, None), or (None, None, failure) with the process gone and its output in diag."""
    try:
        proc = Process(impl.command, impl.cwd, impl.env, impl.preexec_fn, output_limit=settings.output_limit)
    except (OSError, subprocess.SubprocessError) as e:
        return None, None, ("crash", f"could not start: {e}")
    hello, failure = greet(proc, timeout, diag)
    if failure is not None:
        proc.kill()
        proc.drain_stderr(diag)
        return None, None, failure
    return proc, hello, None


def stop(proc: Process, timeout: float, diag: Optional[Diagnostics] = None) -> None:
    """End a session politely: bye, close stdin, wait up to `timeout` for the exit, keep the
    stderr that came after the last reply in diag, then kill the group whatever it did."""
    proc.send({"type": "bye"})
    proc.close_stdin()
    if proc.wait_exit(timeout) is not None:
        proc.join_stderr(1.0)
    if diag is not None:
        proc.drain_stderr(diag)
    proc.kill()


def greet(proc: Process, timeout: float, diag: Diagnostics) -> tuple[Optional[dict[str, Any]], Optional[Failure]]:
    """Send hello and wait for the implementation's; (hello, None) or (None, failure)."""
    proc.send({"type": "hello", "protocol": 1})
    deadline = time.monotonic() + timeout
    while True:
        ev = proc.next_event(deadline - time.monotonic())
        if ev is None:
            return None, ("timeout", f"no hello reply within {timeout:g} s")
        kind, line, cut, _ = ev
        if kind == Event.EOF:
            proc.wait_exit(1.0)
            if proc.cut_note():
                return None, ("crash", f"no hello reply: {proc.cut_note()}")
            return None, ("crash", f"no hello reply: the process {proc.exit_description()}")
        msg = None if cut else parse_protocol(line)
        if msg is None:
            diag.add("stdout", line, cut)
            continue
        if msg["type"] != "hello" or msg.get("protocol") != 1 or not isinstance(msg.get("ops"), list):
            return None, ("protocol-error", f"bad hello reply: {line[:200]}")
        return msg, None


def await_reply(proc: Process, cid: int, deadline: float,
                diag: Diagnostics) -> tuple[Optional[dict[str, Any]], Optional[Failure]]:
    """Wait for the reply to call `cid`, keeping other output in diag; (reply, None) or (None, failure).

    stderr read before the reply was read is this case's; later lines wait for the next case."""
    until = float("inf")
    try:
        while True:
            ev = proc.next_event(deadline - time.monotonic())
            if ev is None:
                return None, ("timeout", "no reply within the per-call timeout")
            kind, line, cut, when = ev
            if kind == Event.EOF:
                proc.wait_exit(1.0)
                proc.join_stderr(1.0)   # a crash's traceback belongs to this case
                if proc.cut_note():
                    return None, ("crash", proc.cut_note())
                return None, ("crash", f"the process {proc.exit_description()} while a reply was awaited")
            msg = None if cut else parse_protocol(line)
            if msg is None:
                diag.add("stdout", line, cut)
                continue
            if msg["type"] == "hello":
                return None, ("protocol-error", "a hello message in the middle of the session")
            bad = shape_error(msg)
            if bad:
                return None, ("protocol-error", bad)
            if msg["id"] != cid:
                return None, ("protocol-error", f"reply with id {msg['id']} while id {cid} was awaited "
                                                "(replies must come in request order)")
            until = when
            return msg, None
    finally:
        proc.drain_stderr(diag, until)
