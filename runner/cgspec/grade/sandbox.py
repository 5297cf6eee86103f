"""The sandbox a student's program runs in (spec/grading.md#sandbox).

Layers, from the strongest the machine allows down to the weakest, detected once at start
(`detect_layers`) and named in every report:

- namespaces: bubblewrap (`bwrap`) gives the program its own user, mount, pid, network, IPC
  and UTS namespaces. Its filesystem holds the system's libraries and toolchains (read-only),
  its private copy of the submission (read-write), a private HOME, and size-capped private
  tmpfs /tmp and /dev/shm: never the vectors, the rubric, the runner or the grader's
  processes. When the program's first process ends, the pid namespace's init ends and the
  kernel kills every process left in it.
- a dedicated uid (started as root): every process runs as an unprivileged uid of its own
  (no passwd entry, no process), so it cannot signal the grader or read what the grader keeps
  0700/0600, RLIMIT_NPROC counts its processes alone, and cleanup kills every process of it.
  With bubblewrap, bubblewrap itself runs as that uid.
- network without bubblewrap: unshare(CLONE_NEWNET) as root, or the unprivileged route
  CLONE_NEWUSER | CLONE_NEWNET (`unshare -U -n`) where the first is refused (root without
  CAP_SYS_ADMIN, as in Docker).
- resource limits (setrlimit): address space, CPU seconds, processes, file size, no core
  dumps; a total disk cap (the tmpfs sizes, and a watchdog on the submission copy and home).

Applied through `Implementation.command` (the bwrap argv), `preexec_fn`, `cwd` and `env`, so
the runner's session code (bounded pipes, process groups, restarts) is the same for a
sandboxed program. A preexec failure writes its errno to the program's stderr before it
exits, so the report keeps it.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import errno
import os
import pwd
import random
import re
import resource
import secrets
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
PR_SET_DUMPABLE = 4
MiB = 1024 * 1024
UID_RANGE = (200_000, 299_999)      # dedicated sandbox uids: no passwd entry, no process
SAFE_PATH = "/usr/local/bin:/usr/bin:/bin"
BUILD_LOG_KEEP = 64 * 1024          # bytes of build output kept (head and tail)
DENY_ENV = "CGSPEC_SANDBOX_DENY"    # layers to treat as refused (tests: "namespaces unavailable")
# what the program's filesystem view holds besides its own folders (read-only, if present)
SYSTEM_RO = ("/usr", "/etc", "/opt", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32")
ANSWERS_READABLE = "answers readable by the program"


LIVE: set = set()                   # the sandboxes not yet closed (the time-budget watchdog reaps them)


class SandboxError(Exception):
    """The sandbox cannot be set up as asked (answers readable, network not isolated when required)."""


@dataclass
class Limits:
    timeout: float = 5.0            # per call (Settings.timeout)
    start_timeout: float = 10.0     # for the hello reply
    run_timeout: float = 300.0      # the whole run
    build_timeout: float = 180.0    # the build step
    memory_mb: int = 2048           # RLIMIT_AS of the program
    cpu_seconds: int = 300          # RLIMIT_CPU of each process
    processes: int = 64             # RLIMIT_NPROC (processes and threads of the uid)
    file_size_mb: int = 64          # RLIMIT_FSIZE
    output_mb: float = 16.0         # stdout + stderr of one process before it is cut off
    build_memory_mb: int = 4096     # the build's RLIMIT_AS (compilers reserve a lot)
    build_processes: int = 512      # the build's RLIMIT_NPROC (make -j, cargo, javac threads)
    disk_mb: int = 1024             # everything the program writes: submission copy + home, and each of /tmp, /dev/shm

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


def _become(uid: int) -> None:
    os.setgroups([])
    os.setgid(uid)
    os.setuid(uid)


def _enter_netns(route: str) -> None:
    """In the child: a new, empty network namespace (loopback only, down)."""
    if route == "netns":
        unshare(CLONE_NEWNET)
        return
    uid, gid = os.getuid(), os.getgid()
    # after a uid switch the process is not dumpable and may not write its own /proc/self maps
    _libc.prctl(PR_SET_DUMPABLE, 1, 0, 0, 0)
    unshare(CLONE_NEWUSER | CLONE_NEWNET)
    # map the user to itself so files keep their owner; setgroups must be denied first
    _write("/proc/self/setgroups", "deny")
    _write("/proc/self/uid_map", f"{uid} {uid} 1")
    _write("/proc/self/gid_map", f"{gid} {gid} 1")


def _probe(fn: Callable[[], None]) -> str:
    """Run fn in a forked child; '' if it worked, else the error with its errno name."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(r)
        try:
            fn()
            os._exit(0)
        except BaseException as e:      # noqa: BLE001 - the child reports whatever failed
            try:
                name = errno.errorcode.get(getattr(e, "errno", None) or 0, "")
                os.write(w, f"{e}{f' ({name})' if name else ''}".encode()[:500])
            finally:
                os._exit(1)
    os.close(w)
    with os.fdopen(r, "rb") as f:
        msg = f.read().decode(errors="replace")
    _, status = os.waitpid(pid, 0)
    return "" if os.waitstatus_to_exitcode(status) == 0 else (msg or f"exit status {status}")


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


def processes_with_token(token: str) -> list[int]:
    """Pids of this user's processes started with CGSPEC_SANDBOX=token (bwrap's outer process
    keeps it; killing that one ends its pid namespace)."""
    needle = f"CGSPEC_SANDBOX={token}".encode()
    out = []
    for entry in os.scandir("/proc"):
        if entry.name.isdigit():
            try:
                with open(f"/proc/{entry.name}/environ", "rb") as f:
                    if needle in f.read().split(b"\0"):
                        out.append(int(entry.name))
            except OSError:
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
                _become(uid)
                os.kill(-1, signal.SIGKILL)   # every process of uid; never the caller itself
            except BaseException:
                pass
            finally:
                os._exit(0)
        os.waitpid(pid, 0)
        time.sleep(0.02)
    return rounds


# --- detecting the layers ------------------------------------------------------------------

@dataclass(frozen=True)
class Layers:
    """What this machine allows, probed once at start."""
    namespaces: bool            # bubblewrap: user, mount, pid, net, ipc, uts namespaces
    uid: bool                   # a dedicated unprivileged uid (root only)
    net: str                    # "bwrap" | "netns" (CLONE_NEWNET) | "userns" (CLONE_NEWUSER|CLONE_NEWNET) | ""
    why_not: tuple[tuple[str, str], ...] = ()   # (layer, why it is not available)

    def reasons(self) -> dict[str, str]:
        return dict(self.why_not)


def _denied(value: str) -> set[str]:
    deny = {d.strip() for d in value.split(",") if d.strip()}
    if "namespaces" in deny:
        deny |= {"bwrap", "netns", "userns"}
    return deny


def _bwrap_probe_argv() -> list[str]:
    return [*_bwrap_base(), "--", "/bin/true"]


def _bwrap_base() -> list[str]:
    argv = ["bwrap", "--unshare-all", "--die-with-parent", "--new-session", "--cap-drop", "ALL"]
    for p in SYSTEM_RO:
        if os.path.islink(p):
            argv += ["--symlink", os.readlink(p), p]
        elif os.path.isdir(p):
            argv += ["--ro-bind", p, p]
    return argv + ["--proc", "/proc", "--dev", "/dev"]


def detect_layers() -> Layers:
    """The layers this machine allows (probed once per value of CGSPEC_SANDBOX_DENY)."""
    return _detect(os.environ.get(DENY_ENV, ""))


@lru_cache(maxsize=None)
def _detect(deny_value: str) -> Layers:
    deny = _denied(deny_value)
    why: dict[str, str] = {}
    as_root = os.geteuid() == 0
    test_uid: Optional[int] = None
    uid_ok = False
    if not as_root:
        why["uid"] = "the grader is not root: no uid to switch to"
    elif "uid" in deny:
        why["uid"] = f"refused ({DENY_ENV})"
    else:
        test_uid = allocate_uid()
        err = _probe(lambda: _become(test_uid))
        uid_ok = not err
        if err:
            why["uid"] = f"setuid failed: {err}"
            test_uid = None

    def as_sandbox_user(fn: Callable[[], None]) -> Callable[[], None]:
        def run() -> None:
            if test_uid is not None:
                _become(test_uid)
            fn()
        return run

    ns_ok = False
    bwrap = shutil.which("bwrap", path=SAFE_PATH)
    if "bwrap" in deny:
        why["namespaces"] = f"bubblewrap refused ({DENY_ENV})"
    elif not bwrap:
        why["namespaces"] = "bubblewrap (bwrap) is not installed (Debian/Ubuntu package: bubblewrap)"
    else:
        argv = _bwrap_probe_argv()

        def run_bwrap() -> None:
            p = subprocess.run(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               timeout=30, env={"PATH": SAFE_PATH}, cwd="/")
            if p.returncode != 0:
                raise OSError(p.stderr.decode(errors="replace").strip() or f"bwrap exit status {p.returncode}")
        err = _probe(as_sandbox_user(run_bwrap))
        ns_ok = not err
        if err:
            why["namespaces"] = f"bubblewrap could not make namespaces: {err}"
    net = "bwrap" if ns_ok else ""
    if not ns_ok:
        tried = []
        if as_root and "netns" not in deny:
            err = _probe(lambda: _enter_netns("netns"))
            if not err:
                net = "netns"
            else:
                tried.append(f"unshare(CLONE_NEWNET): {err}")
        elif as_root:
            tried.append(f"unshare(CLONE_NEWNET) refused ({DENY_ENV})")
        if not net and "userns" not in deny:
            err = _probe(as_sandbox_user(lambda: _enter_netns("userns")))
            if not err:
                net = "userns"
            else:
                tried.append(f"unshare(CLONE_NEWUSER | CLONE_NEWNET): {err}")
        elif not net:
            tried.append(f"unshare(CLONE_NEWUSER | CLONE_NEWNET) refused ({DENY_ENV})")
        if not net:
            why["network"] = "; ".join(tried)
    return Layers(ns_ok, uid_ok, net, tuple(sorted(why.items())))


def network_namespace_available() -> tuple[bool, str]:
    """(can the program's network be isolated here, why not)."""
    lay = detect_layers()
    return bool(lay.net), lay.reasons().get("network", "")


def readable_as(uid: Optional[int], paths: Sequence[Path]) -> list[str]:
    """The paths (files, or folders: their listing and first file) a process of `uid` can read."""
    if not paths:
        return []
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(r)
        found = []
        try:
            if uid is not None:
                _become(uid)
            for p in paths:
                try:
                    if os.path.isdir(p):
                        names = sorted(os.listdir(p))
                        files = [n for n in names if os.path.isfile(os.path.join(p, n))]
                        if files:
                            with open(os.path.join(p, files[0]), "rb") as f:
                                f.read(1)
                    else:
                        with open(p, "rb") as f:
                            f.read(1)
                    found.append(str(p))
                except OSError:
                    pass
            os.write(w, "\0".join(found).encode())
        finally:
            os._exit(0)
    os.close(w)
    with os.fdopen(r, "rb") as f:
        data = f.read().decode()
    os.waitpid(pid, 0)
    return [x for x in data.split("\0") if x]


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


def _tree_bytes(path: Path) -> int:
    total = 0
    for dirpath, dirnames, filenames in os.walk(path):
        for n in filenames + dirnames:
            try:
                total += os.lstat(os.path.join(dirpath, n)).st_blocks * 512
            except OSError:
                pass
    return total


def _owned_entries(top: str, uid: int) -> list[str]:
    """Entries directly in `top` owned by `uid` (what a program without a mount namespace left in /tmp)."""
    out = []
    try:
        for e in os.scandir(top):
            try:
                if e.stat(follow_symlinks=False).st_uid == uid:
                    out.append(e.path)
            except OSError:
                pass
    except OSError:
        pass
    return out


@dataclass(eq=False)
class Sandbox:
    """One submission's sandbox: a private working copy, the layers, limits."""

    limits: Limits = field(default_factory=Limits)
    allow_network: bool = False         # do not isolate the network (trusted tests only)
    enabled: bool = True
    workdir: Optional[Path] = None      # the program's working folder
    root: Optional[Path] = None         # the private folder holding workdir, home, tmp, lib (removed at close)
    uid: Optional[int] = None           # the dedicated uid when started as root
    netns: bool = False                 # the program's network is isolated
    namespaces: bool = False            # bubblewrap: user, mount, pid, net namespaces
    net_route: str = ""
    answers_readable: bool = False
    source: Optional[Path] = None       # the submission folder the work copy came from
    token: str = ""                     # CGSPEC_SANDBOX=token marks this sandbox's outer processes
    notes: list[str] = field(default_factory=list)
    layers: Optional[Layers] = None
    disk_exceeded: bool = False
    _stop: threading.Event = field(default_factory=threading.Event)
    _watch: Optional[threading.Thread] = None

    # --- setting up ------------------------------------------------------------------
    @classmethod
    def create(cls, submission: Optional[Union[str, Path]] = None, limits: Optional[Limits] = None,
               allow_network: bool = False, enabled: bool = True, in_place: bool = False,
               protected: Sequence[Union[str, Path]] = (), provide: Sequence[Union[str, Path]] = (),
               insecure: bool = False, require_network_isolation: bool = False) -> "Sandbox":
        """Make the sandbox for one submission folder (None: an empty folder).

        `protected`: the grader's files (vectors, rubric, runner) that must be out of the
        program's reach; `provide`: files or folders the program may use, copied (readable)
        into the sandbox's lib folder (CGSPEC_LIB, also on PYTHONPATH).
        Raises SandboxError, before anything is copied, when the answers would be readable
        and `insecure` is not given, or the network cannot be isolated and
        `require_network_isolation` is."""
        sb = cls(limits or Limits(), allow_network, enabled)
        sb.source = Path(submission).resolve() if submission else None
        if sb.source is not None and not sb.source.is_dir():
            raise SandboxError(f"no submission folder {sb.source}")
        sb.token = secrets.token_hex(8)
        if enabled:
            lay = sb.layers = detect_layers()
            why = lay.reasons()
            sb.namespaces = lay.namespaces
            if lay.uid:
                sb.uid = allocate_uid()
            if not allow_network:
                sb.net_route = lay.net
                sb.netns = bool(lay.net)
                if not sb.netns:
                    msg = f"network NOT isolated: {why.get('network', 'no namespace could be made')}"
                    if require_network_isolation:
                        raise SandboxError(f"cannot isolate the program from the network "
                                           f"(--require-network-isolation): {why.get('network', '')}")
                    sb.notes.append(msg)
            else:
                sb.notes.append("network NOT isolated (--allow-network)")
            if not sb.namespaces:
                # no mount namespace: the answers are out of reach only if the uid cannot read them
                paths = [Path(p) for p in protected]
                if sb.uid is None:
                    readable = [str(p) for p in paths]
                    cause = (f"the program runs as the grader's own user (uid {os.getuid()}): "
                             f"{why.get('uid', '')}; and without a mount namespace "
                             f"({why.get('namespaces', '')}) it can read every file the grader can")
                else:
                    readable = readable_as(sb.uid, paths)
                    cause = (f"without a mount namespace ({why.get('namespaces', '')}) the sandbox's uid can still "
                             f"read files others may read, e.g. {', '.join(readable[:3])}: make the grader's files "
                             f"unreadable to others (chmod -R go-rwx on their folder)")
                if readable:
                    if not insecure:
                        raise SandboxError(f"refusing to grade: the vectors' expected values would be readable "
                                           f"by the program: {cause}. Pass --insecure-same-user to grade anyway "
                                           f"(the report then says '{ANSWERS_READABLE}')")
                    sb.answers_readable = True
                    sb.notes.append(f"{ANSWERS_READABLE} (--insecure-same-user): {cause}")
        sb.root = Path(tempfile.mkdtemp(prefix="cgspec-sandbox-"))
        try:
            sb._populate(in_place, provide)
        except BaseException:
            shutil.rmtree(sb.root, ignore_errors=True)
            raise
        LIVE.add(sb)
        if enabled:
            sb._watch = threading.Thread(target=sb._disk_watchdog, daemon=True)
            sb._watch.start()
        return sb

    def _populate(self, in_place: bool, provide: Sequence[Union[str, Path]]) -> None:
        """The private folder: the submission copy, HOME, tmp, the provided lib, owned and moded."""
        sb = self
        assert sb.root is not None
        if in_place and sb.source is not None:
            sb.workdir = sb.source
        else:
            sb.workdir = sb.root / "submission"
            if sb.source is not None:
                shutil.copytree(sb.source, sb.workdir, symlinks=True)
            else:
                sb.workdir.mkdir()
        for sub in ("home", "tmp", "lib"):
            (sb.root / sub).mkdir()
        for p in provide:
            p = Path(p)
            dst = sb.root / "lib" / p.name
            if p.is_dir():
                shutil.copytree(p, dst, ignore=shutil.ignore_patterns("__pycache__"))
            else:
                shutil.copy2(p, dst)
        for dirpath, dirnames, filenames in os.walk(sb.root / "lib"):
            os.chmod(dirpath, 0o755)
            for n in filenames:
                f = os.path.join(dirpath, n)
                os.chmod(f, 0o755 if os.stat(f).st_mode & 0o100 else 0o644)
        own = [sb.workdir, sb.root / "home", sb.root / "tmp"]
        for p in own:
            if sb.uid is not None:
                sb._give(p)
            if p != sb.source:
                os.chmod(p, 0o700)      # another sandbox's uid (batch grading) cannot look in
        if in_place and sb.uid is not None and sb.source is not None:
            sb.notes.append("ran in place: the submission folder was made the sandbox user's")
        os.chmod(sb.root, 0o711)        # the uid can pass through, not list it

    def _give(self, path: Path) -> None:
        """chown a tree to the sandbox uid, never following a symlink."""
        assert self.uid is not None
        os.chown(path, self.uid, self.uid, follow_symlinks=False)
        for dirpath, dirnames, filenames in os.walk(path):
            for name in dirnames + filenames:
                os.chown(os.path.join(dirpath, name), self.uid, self.uid, follow_symlinks=False)

    # --- the disk cap --------------------------------------------------------------------
    def disk_used(self) -> int:
        """Bytes the program's files take on disk (outside its tmpfs, which caps itself)."""
        assert self.root is not None
        used = _tree_bytes(self.root)
        if self.workdir is not None and not str(self.workdir).startswith(str(self.root)):
            used += _tree_bytes(self.workdir)
        if not self.namespaces and self.uid is not None:
            for top in ("/tmp", "/dev/shm"):
                for p in _owned_entries(top, self.uid):
                    used += _tree_bytes(Path(p)) if os.path.isdir(p) else os.lstat(p).st_blocks * 512
        return used

    def _disk_watchdog(self) -> None:
        cap = self.limits.disk_mb * MiB
        while not self._stop.wait(0.25):
            try:
                used = self.disk_used()
            except OSError:
                continue
            if used > cap:
                if not self.disk_exceeded:
                    self.notes.append(f"disk cap: the program's files passed {self.limits.disk_mb} MiB "
                                      f"({used // MiB} MiB); its processes were killed")
                self.disk_exceeded = True
                self.reap()

    # --- what a process gets -------------------------------------------------------------
    def env(self) -> dict[str, str]:
        """A clean environment: nothing of the grader's leaks in."""
        assert self.root is not None
        tmp = "/tmp" if self.namespaces else str(self.root / "tmp")
        env = {"PATH": SAFE_PATH, "HOME": str(self.root / "home"), "TMPDIR": tmp,
               "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "CGSPEC_SANDBOX": self.token,
               "CGSPEC_LIB": str(self.root / "lib")}
        if any((self.root / "lib").iterdir()):
            env["PYTHONPATH"] = str(self.root / "lib")
        return env

    def wrap(self, argv: Sequence[str]) -> list[str]:
        """The argv that runs `argv` in the namespaces (unchanged without them)."""
        if not self.enabled or not self.namespaces:
            return list(argv)
        assert self.root is not None and self.workdir is not None
        size = str(self.limits.disk_mb * MiB)
        home = str(self.root / "home")
        lib = str(self.root / "lib")
        wd = str(self.workdir)
        net = [] if self.netns else ["--share-net"]
        return [*_bwrap_base(), *net,
                "--size", size, "--tmpfs", "/tmp", "--size", size, "--tmpfs", "/dev/shm",
                "--bind", wd, wd, "--bind", home, home, "--ro-bind", lib, lib,
                "--chdir", wd, "--", *argv]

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
        route = "" if self.namespaces or not self.netns else self.net_route
        if uid is None:
            # not root: RLIMIT_NPROC counts every process of this user, so allow for those
            nproc += len(processes_of(os.getuid()))
        if self.namespaces:
            nproc += 2          # bubblewrap's own processes (outer monitor, the namespace's init)
        limits = [(resource.RLIMIT_AS, mem), (resource.RLIMIT_CPU, cpu), (resource.RLIMIT_CORE, 0),
                  (resource.RLIMIT_NPROC, nproc), (resource.RLIMIT_FSIZE, fsize)]

        def child() -> None:
            step = "setrlimit"
            try:
                for which, value in limits:
                    # CPU: SIGXCPU at the soft limit (the note names it), SIGKILL a second later
                    hard = value + 1 if which == resource.RLIMIT_CPU else value
                    resource.setrlimit(which, (value, hard))
                if route == "netns":
                    step = "unshare(CLONE_NEWNET)"
                    _enter_netns(route)
                if uid is not None:
                    step = f"switching to uid {uid}"
                    _become(uid)
                if route == "userns":
                    step = "unshare(CLONE_NEWUSER | CLONE_NEWNET)"
                    _enter_netns(route)
            except OSError as e:
                # stderr is the program's pipe by now: the report keeps the errno
                name = errno.errorcode.get(e.errno or 0, "?")
                os.write(2, f"cgspec sandbox: {step} failed: {e.strerror} ({name})\n".encode())
                os._exit(126)
        return child

    def implementation(self, label: str, command: Union[str, Sequence[str]]) -> Implementation:
        if not self.enabled:
            return Implementation(label, command, cwd=str(self.workdir) if self.workdir else None)
        argv = ["sh", "-c", command] if isinstance(command, str) else list(command)
        return Implementation(label, self.wrap(argv), cwd=str(self.workdir), env=self.env(),
                              preexec_fn=self.preexec())

    # --- the build step ------------------------------------------------------------------
    def build(self, command: str, timeout: Optional[float] = None) -> BuildResult:
        """Run the build command (sh -c) in the working folder, under the sandbox, with its own
        timeout; its output (merged, head and tail kept) goes into the report."""
        timeout = self.limits.build_timeout if timeout is None else timeout
        started = time.monotonic()
        env = self.env() if self.enabled else None
        try:
            proc = subprocess.Popen(self.wrap(["sh", "-c", command]), cwd=str(self.workdir), env=env,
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

    def name_signals(self, results: Sequence[Any]) -> None:
        """Inside bubblewrap a process killed by signal N reaches the runner as exit status 128 + N
        (the namespace's init exits with it): name the signal, as the runner does without namespaces."""
        if not self.namespaces:
            return
        for r in results:
            m = re.search(r"exited with status (\d+)", r.note)
            if m and 128 < int(m.group(1)) < 128 + 65:
                try:
                    name = signal.Signals(int(m.group(1)) - 128).name
                except ValueError:
                    continue
                r.note += f" (128 + {int(m.group(1)) - 128}: killed by signal {name})"

    # --- the end -------------------------------------------------------------------------
    def reap(self) -> None:
        """Kill whatever the program left running (also processes that left its group): every
        process marked with this sandbox's token (bubblewrap's outer process, whose pid namespace
        dies with it, and whatever kept the environment), until none is left; then every process
        of the uid."""
        for _ in range(50):
            pids = processes_with_token(self.token) if self.token else []
            for pid in pids:
                try:
                    os.kill(pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
            if not pids:
                break
            time.sleep(0.02)
        if self.uid is not None:
            kill_uid(self.uid)

    def close(self, keep: bool = False) -> None:
        LIVE.discard(self)
        self._stop.set()
        self.reap()
        if self.uid is not None and not self.namespaces:
            for top in ("/tmp", "/dev/shm"):        # what it left in the shared folders
                for p in _owned_entries(top, self.uid):
                    if os.path.isdir(p) and not os.path.islink(p):
                        shutil.rmtree(p, ignore_errors=True)
                    else:
                        try:
                            os.unlink(p)
                        except OSError:
                            pass
        if self.root is not None and not keep:
            shutil.rmtree(self.root, ignore_errors=True)

    def layer_list(self) -> list[str]:
        """The layers that were active, as a list of short names."""
        if not self.enabled:
            return ["none (--no-sandbox)"]
        out = []
        if self.namespaces:
            out.append("namespaces (bubblewrap: user, mount, pid, net, ipc)")
        if self.uid is not None:
            # no number: it is drawn at random for each sandbox, and the layers are provenance
            # that must read the same for the same grading (describe()["user"] has the uid)
            out.append("dedicated uid")
        if self.netns and not self.namespaces:
            out.append("network namespace (" + ("unshare CLONE_NEWNET" if self.net_route == "netns"
                                                else "unshare -U -n") + ")")
        out.append("rlimits")
        out.append("disk cap " + (f"{self.limits.disk_mb} MiB (tmpfs /tmp, /dev/shm; watched folder)"
                                  if self.namespaces else f"{self.limits.disk_mb} MiB (watched folder)"))
        return out

    def summary(self) -> str:
        """One line for every report: the layers, and what was missing."""
        if not self.enabled:
            return "no sandbox (--no-sandbox): the program ran as the grader; " + ANSWERS_READABLE
        parts = [" + ".join(self.layer_list())]
        if not self.netns:
            parts.append("network NOT isolated")
        if self.answers_readable:
            parts.append(ANSWERS_READABLE)
        if not self.namespaces:
            parts.append("no mount/pid namespace")
        return "; ".join(parts)

    def describe(self) -> dict[str, Any]:
        """What the report says about the sandbox."""
        if not self.enabled:
            return {"enabled": False, "layers": self.layer_list(), "summary": self.summary(),
                    "answers_readable": True,
                    "notes": ["no sandbox (--no-sandbox): the program ran as the grader, "
                              "with the grader's network and environment"]}
        return {"enabled": True, "limits": self.limits.as_dict(), "layers": self.layer_list(),
                "summary": self.summary(),
                "namespaces": self.namespaces, "answers_readable": self.answers_readable,
                "unavailable": self.layers.reasons() if self.layers else {},
                "network": ("isolated (network namespace)" if self.netns else "NOT isolated"),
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
    """A Python the sandbox user can run: this one if it can (and, with namespaces, if it is in
    the system folders the program's view holds), else python3 on the clean PATH."""
    def fits(exe: str) -> bool:
        real = os.path.realpath(exe)
        if detect_layers().namespaces and not any(real.startswith(d + "/") for d in SYSTEM_RO):
            return False
        return os.geteuid() != 0 or usable_by_others(real)
    if fits(sys.executable):
        return sys.executable
    found = shutil.which("python3", path=SAFE_PATH)
    if found and fits(found):
        return found
    raise SandboxError(f"no Python the sandbox user may run: {sys.executable} is outside the sandbox's view "
                       "and there is no python3 on " + SAFE_PATH)
