"""The sandbox a student's program runs in (spec/grading.md#sandbox).

Applied through `Implementation.preexec_fn`, `cwd` and `env`, so the runner's session code
(bounded pipes, process groups, restarts) is the same for a sandboxed program:

- resource limits (setrlimit): address space (RLIMIT_AS), CPU seconds (RLIMIT_CPU),
  processes and threads (RLIMIT_NPROC), size of a written file (RLIMIT_FSIZE), no core
  dumps (RLIMIT_CORE = 0);
- no network: a fresh network namespace (only a loopback interface, down) made with
  unshare(2) — CLONE_NEWNET as root, CLONE_NEWUSER | CLONE_NEWNET otherwise. Where no
  namespace can be made the sandbox refuses to run, unless the grader allows the network;
- started as root, the program runs as a dedicated unprivileged uid (no passwd entry, no
  other process), so RLIMIT_NPROC counts its processes alone and cleanup can kill every
  process of that uid, including ones that left the process group;
- the working folder is a private copy of the submission's folder (owned by that uid),
  the environment a clean one (PATH, HOME, TMPDIR, LANG only);
- the output cap, the per-call and the whole-run timeouts are the runner's
  (Settings.output_limit, timeout, run_timeout); the build step gets its own timeout.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import errno
import os
import pwd
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable, Optional, Sequence, Union

from ..run import Implementation

CLONE_NEWUSER = 0x10000000
CLONE_NEWNET = 0x40000000
MiB = 1024 * 1024
UID_RANGE = (200_000, 299_999)      # dedicated sandbox uids: no passwd entry, no process
SAFE_PATH = "/usr/local/bin:/usr/bin:/bin"
BUILD_LOG_KEEP = 64 * 1024          # bytes of build output kept (head and tail)


class SandboxError(Exception):
    """The sandbox cannot be set up as asked (e.g. no network namespace and no --allow-network)."""


@dataclass
class Limits:
    timeout: float = 5.0            # per call (Settings.timeout)
    start_timeout: float = 10.0     # for the hello reply
    run_timeout: float = 600.0      # the whole run
    build_timeout: float = 600.0    # the build step
    memory_mb: int = 2048           # RLIMIT_AS of the program
    cpu_seconds: int = 300          # RLIMIT_CPU of each process
    processes: int = 64             # RLIMIT_NPROC (processes and threads of the uid)
    file_size_mb: int = 64          # RLIMIT_FSIZE
    output_mb: float = 16.0         # stdout + stderr of one process before it is cut off
    build_memory_mb: int = 4096     # the build's RLIMIT_AS (compilers reserve a lot)
    build_processes: int = 512      # the build's RLIMIT_NPROC (make -j, cargo, javac threads)

    def as_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


# --- the system calls -------------------------------------------------------------------

_libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
_unshare = _libc.unshare
_unshare.argtypes = [ctypes.c_int]
_unshare.restype = ctypes.c_int


def unshare(flags: int) -> None:
    """unshare(2) through libc (Python 3.11 has no os.unshare)."""
    if _unshare(flags) != 0:
        e = ctypes.get_errno()
        raise OSError(e, f"unshare: {os.strerror(e)}")


def _write(path: str, text: str) -> None:
    fd = os.open(path, os.O_WRONLY)
    try:
        os.write(fd, text.encode())
    finally:
        os.close(fd)


def _enter_netns(as_root: bool) -> None:
    """In the child: a new, empty network namespace (loopback only, down)."""
    if as_root:
        unshare(CLONE_NEWNET)
        return
    uid, gid = os.getuid(), os.getgid()
    unshare(CLONE_NEWUSER | CLONE_NEWNET)
    # map the user to itself so files keep their owner; setgroups must be denied first
    _write("/proc/self/setgroups", "deny")
    _write("/proc/self/uid_map", f"{uid} {uid} 1")
    _write("/proc/self/gid_map", f"{gid} {gid} 1")


@lru_cache(maxsize=None)
def network_namespace_available() -> tuple[bool, str]:
    """(can a network namespace be made here, why not)."""
    as_root = os.geteuid() == 0
    try:
        subprocess.run([sys.executable, "-c", "pass"], preexec_fn=lambda: _enter_netns(as_root),
                       check=True, timeout=30, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return True, ""
    except (OSError, subprocess.SubprocessError) as e:
        how = "unshare(CLONE_NEWNET)" if as_root else "unshare(CLONE_NEWUSER | CLONE_NEWNET)"
        return False, f"{how} failed ({e}); the kernel or a seccomp profile forbids network namespaces"


def processes_of(uid: int) -> list[int]:
    """Pids of the live processes whose real uid is `uid` (zombies, already dead and waiting for
    their parent or init to reap them, are not counted)."""
    out = []
    for entry in os.scandir("/proc"):
        if not entry.name.isdigit():
            continue
        try:
            with open(f"/proc/{entry.name}/status", "rb") as f:
                zombie = False
                for line in f:
                    if line.startswith(b"State:"):
                        zombie = line.split()[1] in (b"Z", b"X")
                    elif line.startswith(b"Uid:"):
                        if int(line.split()[1]) == uid and not zombie:
                            out.append(int(entry.name))
                        break
        except (OSError, ValueError, IndexError):
            continue
    return out


def _uid_free(uid: int) -> bool:
    try:
        pwd.getpwuid(uid)
        return False
    except KeyError:
        return not processes_of(uid)


def allocate_uid(rng: Optional[random.Random] = None) -> int:
    """A dedicated uid for one sandbox: no passwd entry, no running process."""
    rng = rng or random.SystemRandom()
    for _ in range(200):
        uid = rng.randint(*UID_RANGE)
        if _uid_free(uid):
            return uid
    raise SandboxError("no free sandbox uid found")


def kill_uid(uid: int, rounds: int = 50) -> int:
    """Kill every process of `uid` (as root): kill(-1, SIGKILL) from a helper running as that
    uid signals all of them, wherever their process group or session went; repeat until none
    is left (a fork bomb may fork during the first round). Returns the number of rounds."""
    for n in range(1, rounds + 1):
        if not processes_of(uid):
            return n - 1
        pid = os.fork()         # the child only makes system calls, then _exit: safe beside threads
        if pid == 0:
            try:
                os.setgroups([])
                os.setgid(uid)
                os.setuid(uid)
                os.kill(-1, signal.SIGKILL)   # every process of uid; never the caller itself
            except BaseException:
                pass
            finally:
                os._exit(0)
        os.waitpid(pid, 0)
        time.sleep(0.02)
    return rounds


# --- the sandbox -------------------------------------------------------------------------

@dataclass
class BuildResult:
    command: str
    ok: bool
    status: str                 # "exit status 0", "killed by signal SIGKILL", "timeout after 600 s"
    output: str                 # stdout and stderr, merged, head and tail kept
    seconds: float
    cut: bool = False           # output was longer than what is kept

    def as_dict(self) -> dict[str, Any]:
        return {"command": self.command, "ok": self.ok, "status": self.status, "seconds": round(self.seconds, 3),
                "output": self.output, "output_cut": self.cut}


def _status(code: int) -> str:
    if code < 0:
        try:
            return f"killed by signal {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit status {code}"


@dataclass
class Sandbox:
    """One submission's sandbox: a private working copy, a uid, limits, a network policy."""

    limits: Limits = field(default_factory=Limits)
    allow_network: bool = False
    enabled: bool = True
    workdir: Optional[Path] = None      # the program's working folder
    root: Optional[Path] = None         # the private folder holding workdir, home, tmp (removed at close)
    uid: Optional[int] = None           # the dedicated uid when started as root
    netns: bool = False                 # a network namespace is made for each process
    source: Optional[Path] = None       # the submission folder the work copy came from
    notes: list[str] = field(default_factory=list)

    # --- setting up ------------------------------------------------------------------
    @classmethod
    def create(cls, submission: Optional[Union[str, Path]] = None, limits: Optional[Limits] = None,
               allow_network: bool = False, enabled: bool = True, in_place: bool = False) -> "Sandbox":
        """Make the sandbox for one submission folder (None: an empty folder).

        Raises SandboxError when no network namespace can be made and the network is not
        allowed; nothing is copied then."""
        sb = cls(limits or Limits(), allow_network, enabled)
        sb.source = Path(submission).resolve() if submission else None
        if sb.source is not None and not sb.source.is_dir():
            raise SandboxError(f"no submission folder {sb.source}")
        as_root = os.geteuid() == 0
        if enabled:
            ok, why = network_namespace_available()
            if ok:
                sb.netns = True
            elif not allow_network:
                raise SandboxError(f"cannot isolate the program from the network: {why}. "
                                   "Run where network namespaces are allowed, or pass --allow-network "
                                   "to run without network isolation")
            else:
                sb.notes.append(f"network NOT isolated (--allow-network): {why}")
            if as_root:
                sb.uid = allocate_uid()
        if in_place and sb.source is not None:
            sb.workdir = sb.source
            sb.root = Path(tempfile.mkdtemp(prefix="cgspec-sandbox-"))
            for sub in ("home", "tmp"):
                (sb.root / sub).mkdir()
            if sb.uid is not None:
                sb._give(sb.root, top_only=False)
                sb.notes.append("ran in place: the submission folder was made the sandbox user's")
                sb._give(sb.source, top_only=False)
            os.chmod(sb.root, 0o711)
            return sb
        sb.root = Path(tempfile.mkdtemp(prefix="cgspec-sandbox-"))
        sb.workdir = sb.root / "submission"
        if sb.source is not None:
            shutil.copytree(sb.source, sb.workdir, symlinks=True)
        else:
            sb.workdir.mkdir()
        for sub in ("home", "tmp"):
            (sb.root / sub).mkdir()
        for p in (sb.workdir, sb.root / "home", sb.root / "tmp"):
            if sb.uid is not None:
                sb._give(p, top_only=False)
            os.chmod(p, 0o700)      # another sandbox's uid (batch grading) cannot look in
        os.chmod(sb.root, 0o711)    # the uid can pass through, not list it
        return sb

    def _give(self, path: Path, top_only: bool) -> None:
        """chown a tree to the sandbox uid, never following a symlink."""
        assert self.uid is not None
        os.chown(path, self.uid, self.uid, follow_symlinks=False)
        if top_only:
            return
        for dirpath, dirnames, filenames in os.walk(path):
            for name in dirnames + filenames:
                os.chown(os.path.join(dirpath, name), self.uid, self.uid, follow_symlinks=False)

    # --- what a process gets -------------------------------------------------------------
    def env(self) -> dict[str, str]:
        """A clean environment: nothing of the grader's leaks in."""
        assert self.root is not None
        return {"PATH": SAFE_PATH, "HOME": str(self.root / "home"), "TMPDIR": str(self.root / "tmp"),
                "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "CGSPEC_SANDBOX": "1"}

    def preexec(self, build: bool = False) -> Optional[Callable[[], None]]:
        """The function run in the child between fork and exec (None without a sandbox)."""
        if not self.enabled:
            return None
        lim = self.limits
        mem = (lim.build_memory_mb if build else lim.memory_mb) * MiB
        nproc = lim.build_processes if build else lim.processes
        cpu = int(lim.build_timeout) + 5 if build else lim.cpu_seconds
        fsize = int((1024 if build else lim.file_size_mb) * MiB)
        uid = self.uid
        netns = self.netns
        as_root = os.geteuid() == 0
        if uid is None:
            # not root: RLIMIT_NPROC counts every process of this user, so allow for those
            nproc += len(processes_of(os.getuid()))
        limits = [(resource.RLIMIT_AS, mem), (resource.RLIMIT_CPU, cpu), (resource.RLIMIT_CORE, 0),
                  (resource.RLIMIT_NPROC, nproc), (resource.RLIMIT_FSIZE, fsize)]

        def child() -> None:
            for which, value in limits:
                # CPU: SIGXCPU at the soft limit (the note names it), SIGKILL a second later
                hard = value + 1 if which == resource.RLIMIT_CPU else value
                resource.setrlimit(which, (value, hard))
            if netns:
                _enter_netns(as_root)
            if uid is not None:
                os.setgroups([])
                os.setgid(uid)
                os.setuid(uid)
        return child

    def implementation(self, label: str, command: Union[str, Sequence[str]]) -> Implementation:
        if not self.enabled:
            return Implementation(label, command, cwd=str(self.workdir) if self.workdir else None)
        return Implementation(label, command, cwd=str(self.workdir), env=self.env(), preexec_fn=self.preexec())

    # --- the build step ------------------------------------------------------------------
    def build(self, command: str, timeout: Optional[float] = None) -> BuildResult:
        """Run the build command (sh -c) in the working folder, under the sandbox, with its own
        timeout; its output (merged, head and tail kept) goes into the report."""
        timeout = self.limits.build_timeout if timeout is None else timeout
        started = time.monotonic()
        env = self.env() if self.enabled else None
        try:
            proc = subprocess.Popen(["sh", "-c", command], cwd=str(self.workdir), env=env,
                                    stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                    start_new_session=True, preexec_fn=self.preexec(build=True))
        except (OSError, subprocess.SubprocessError) as e:
            return BuildResult(command, False, f"could not start: {e}", "", time.monotonic() - started)
        head, tail = bytearray(), bytearray()
        total = [0]

        def pump() -> None:
            while True:
                chunk = os.read(proc.stdout.fileno(), 65536)
                if not chunk:
                    return
                total[0] += len(chunk)
                room = BUILD_LOG_KEEP // 2 - len(head)
                if room > 0:
                    head.extend(chunk[:room])
                    chunk = chunk[room:]
                tail.extend(chunk)
                if len(tail) > BUILD_LOG_KEEP // 2:
                    del tail[:len(tail) - BUILD_LOG_KEEP // 2]

        reader = threading.Thread(target=pump, daemon=True)
        reader.start()
        timed_out = False
        try:
            code = proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            timed_out = True
            code = None
        self._kill_group(proc)
        reader.join(5)
        proc.stdout.close()
        self.reap()
        cut = total[0] > len(head) + len(tail)
        text = head.decode("utf-8", "replace")
        if cut:
            text += f"\n[cgspec] … {total[0] - len(head) - len(tail)} bytes of build output not kept …\n"
        text += tail.decode("utf-8", "replace")
        seconds = time.monotonic() - started
        if timed_out:
            return BuildResult(command, False, f"timeout: the build took longer than {timeout:g} s and was killed",
                               text, seconds, cut)
        return BuildResult(command, code == 0, _status(code), text, seconds, cut)

    @staticmethod
    def _kill_group(proc: subprocess.Popen) -> None:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass

    # --- the end -------------------------------------------------------------------------
    def reap(self) -> None:
        """Kill whatever the program left running (also processes that left its group)."""
        if self.uid is not None:
            kill_uid(self.uid)

    def close(self, keep: bool = False) -> None:
        self.reap()
        if self.root is not None and not keep:
            shutil.rmtree(self.root, ignore_errors=True)

    def describe(self) -> dict[str, Any]:
        """What the report says about the sandbox."""
        if not self.enabled:
            return {"enabled": False, "notes": ["no sandbox (--no-sandbox): the program ran as the grader, "
                                                "with the grader's network and environment"]}
        return {"enabled": True, "limits": self.limits.as_dict(),
                "network": "isolated (network namespace)" if self.netns else "NOT isolated (--allow-network)",
                "user": f"dedicated uid {self.uid}" if self.uid is not None else f"the grader's (uid {os.getuid()})",
                "workdir": "private copy of the submission folder" if self.workdir != self.source
                           else "the submission folder itself (--in-place)",
                "notes": list(self.notes)}

    def __enter__(self) -> "Sandbox":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def explain_errno(code: int) -> str:
    return errno.errorcode.get(code, str(code))


def usable_by_others(path: Union[str, Path]) -> bool:
    """Can an unprivileged other user execute this file (every folder on the way searchable)?"""
    p = Path(os.path.realpath(path))
    try:
        if not os.stat(p).st_mode & 0o001:
            return False
        for parent in p.parents:
            if not os.stat(parent).st_mode & 0o001:
                return False
    except OSError:
        return False
    return True


def python_for_sandbox() -> str:
    """A Python the sandbox user can run: this one if it can, else python3 on the clean PATH."""
    if os.geteuid() != 0 or usable_by_others(sys.executable):
        return sys.executable
    found = shutil.which("python3", path=SAFE_PATH)
    if found and usable_by_others(found):
        return found
    raise SandboxError(f"no Python the sandbox user may run: {sys.executable} is in a folder others cannot "
                       "enter and there is no python3 on " + SAFE_PATH)
