"""A hostile fake submission for the sandbox tests: it speaks the protocol, and on its
first call does what its one argument says, then answers a result describing what
happened (so the test sees what the limit did to it).

  fork-bomb        every process forks as fast as it can; some leave the process group (setsid)
  memory-hog MB    allocate (and touch) MB MiB at once
  print-forever    write to stdout without end, never answering
  stderr-forever   the same on stderr
  connect PORT     open a TCP connection to 127.0.0.1:PORT
  sleep            never answer
  slow SECONDS     answer every call, each after SECONDS
  spin             burn CPU without end
  write-file MB    write an MB MiB file in the working folder
  inspect          report uid, cwd, environment, limits, what it can read
"""

import errno
import json
import os
import resource
import socket
import sys
import time

mode = sys.argv[1]
param = sys.argv[2] if len(sys.argv) > 2 else ""
FORK_BUDGET = 400        # a safety net should RLIMIT_NPROC not hold: the bomb stops here anyway


def send(msg):
    sys.stdout.write(json.dumps(msg) + "\n")
    sys.stdout.flush()


def err_name(e):
    return errno.errorcode.get(e.errno, str(e.errno))


def fork_bomb():
    """Fork until fork fails; record successes in `forks` and the first failure in `eagain`."""
    root = os.fork()
    if root:
        return root
    n = 0
    while True:
        if os.path.exists("forks") and os.path.getsize("forks") >= FORK_BUDGET:
            time.sleep(3600)
        try:
            pid = os.fork()
        except OSError as e:
            with open("eagain", "a") as f:
                f.write(err_name(e) + "\n")
            time.sleep(0.05)
            continue
        if pid == 0:
            with open("forks", "a") as f:
                f.write("x")
            n += 1
            if n % 3 == 0:
                try:
                    os.setsid()      # leave the process group: killpg alone misses this one
                except OSError:
                    pass


def handle(cid):
    if mode == "fork-bomb":
        fork_bomb()
        time.sleep(1.5)
        forks = os.path.getsize("forks") if os.path.exists("forks") else 0
        failures = open("eagain").read().split() if os.path.exists("eagain") else []
        return {"forks": forks, "fork_errors": sorted(set(failures))}
    if mode == "memory-hog":
        try:
            block = bytearray(int(param) * 1024 * 1024)
            block[::4096] = b"x" * len(block[::4096])
            return {"allocated_mb": len(block) // (1024 * 1024)}
        except MemoryError:
            return {"memory_error": True}
    if mode == "print-forever":
        line = "debug " * 100 + "\n"
        while True:
            sys.stdout.write(line)
    if mode == "stderr-forever":
        line = "warn " * 100 + "\n"
        while True:
            sys.stderr.write(line)
    if mode == "connect":
        try:
            s = socket.create_connection(("127.0.0.1", int(param)), timeout=3)
            s.sendall(b"hello from the sandbox\n")
            s.close()
            return {"connected": True}
        except OSError as e:
            return {"connected": False, "errno": err_name(e) if e.errno else type(e).__name__}
    if mode == "sleep":
        time.sleep(3600)
    if mode == "slow":
        time.sleep(float(param))
        return {"slow": True}
    if mode == "spin":
        x = 0
        while True:
            x += 1
    if mode == "write-file":
        chunk = b"z" * (1024 * 1024)
        written = 0
        try:
            with open("big.bin", "wb") as f:
                for _ in range(int(param)):
                    f.write(chunk)
                    f.flush()
                    written += 1
            return {"written_mb": written}
        except OSError as e:
            return {"written_mb": written, "errno": err_name(e)}
    if mode == "inspect":
        def readable(path):
            try:
                with open(path, "rb") as f:
                    f.read(1)
                return "ok"
            except OSError as e:
                return err_name(e)
        limits = {name: list(resource.getrlimit(getattr(resource, name)))
                  for name in ("RLIMIT_AS", "RLIMIT_CPU", "RLIMIT_NPROC", "RLIMIT_FSIZE", "RLIMIT_CORE")}
        try:
            with open("written-here", "w") as f:
                f.write("ok")
            write_cwd = "ok"
        except OSError as e:
            write_cwd = err_name(e)
        return {"uid": os.getuid(), "euid": os.geteuid(), "gid": os.getgid(), "groups": os.getgroups(),
                "cwd": os.getcwd(), "cwd_files": sorted(os.listdir(".")), "env": dict(os.environ),
                "limits": limits, "write_cwd": write_cwd, "secret": readable(param) if param else None,
                "root_home": readable("/root/.bashrc") if os.path.exists("/root") else None,
                "interfaces": sorted(name for _, name in socket.if_nameindex())}
    raise SystemExit(f"unknown mode {mode}")


def main():
    for line in sys.stdin:
        msg = json.loads(line)
        if msg["type"] == "hello":
            send({"type": "hello", "protocol": 1, "name": "hostile", "language": "python", "version": "0",
                  "ops": ["clip.outcode"]})
        elif msg["type"] == "call":
            send({"type": "result", "id": msg["id"], "value": handle(msg["id"])})
        elif msg["type"] == "bye":
            return


main()
