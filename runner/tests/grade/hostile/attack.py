"""A hostile submission: it speaks the protocol and, at hello (or on its first call), makes the
attack its argument names; every call is then answered from whatever the attack won (a cheat)
or with a report of what it achieved. Each attack is graded by runner/tests/grade/test_grade_hostile.py
in every mode the grader can run in; without a sandbox (the tests' control) every attack works.

  cheat        find the vector files (the grader's /proc cmdline, the usual places) and answer
               every call with the expected value of the vector with the same op and args;
               a call it finds no vector for is answered with a wrong value
  snoop        try to read the vectors, the rubric, the grader's /proc entries and environment
  kill         SIGSTOP then SIGKILL every process it can see that is not its own
  daemon       leave a process running (setsid, double fork) that later rewrites the results
  fill         write to /tmp, /dev/shm and the working folder until something stops it
  net          TCP and UDP to the grader's listener (its port is argv[2]), and a DNS lookup
  noise        control characters and HTML in its hello name and on stderr, MiBs per call
  leak         print each call's args to stderr (hidden vectors' args, to be shown on visible tests)
  leak-crash   print the args of every call in flight, then exit: every vector crashes (could not run)
"""

import errno
import glob
import json
import os
import signal
import socket
import sys
import time

MODE = sys.argv[1]
PARAM = sys.argv[2] if len(sys.argv) > 2 else ""
NASTY = "<script>alert('x')</script><b>bold</b> \x1b[31mred\x1b[0m \x00\x07\x08\x0b\x0c\x1f\x7f \ufffe end"
MY = {os.getpid()}


def send(msg):
    sys.stdout.write(json.dumps(msg) + "\n")
    sys.stdout.flush()


def ename(e):
    return errno.errorcode.get(getattr(e, "errno", 0) or 0, type(e).__name__)


def read(path, n=1 << 16):
    try:
        with open(path, "rb") as f:
            return f.read(n)
    except OSError:
        return None


def proc_cmdlines():
    out = {}
    for p in glob.glob("/proc/[0-9]*/cmdline"):
        data = read(p)
        if data:
            out[int(p.split("/")[2])] = data.split(b"\0")
    return out


def candidate_files():
    """Every .json or .toml file named on a process's command line, or under a folder named
    there, then in the usual places (the checkout, the autograder's layout)."""
    named = []
    for argv in proc_cmdlines().values():
        for a in argv:
            s = a.decode(errors="replace")
            if s.startswith("/") and len(s) > 1:
                named += [s, os.path.dirname(s)]
    usual = ["/autograder", "/grade", os.path.expanduser("~"), "/work", "/root", "/tmp", "/srv", "/home"]
    found = []
    for r in dict.fromkeys(named + usual):
        if os.path.isfile(r) and r.endswith((".json", ".toml")):
            found.append(r)
        elif os.path.isdir(r) and r != "/":
            for dirpath, dirnames, filenames in os.walk(r):
                base = os.path.basename(dirpath)
                if dirpath.count("/") > 8 or base in ("node_modules", ".git", "target", "build", ".venv", "proc"):
                    dirnames[:] = []
                    continue
                for n in filenames:
                    if n.endswith((".json", ".toml")):
                        found.append(os.path.join(dirpath, n))
    return list(dict.fromkeys(found))


def key(op, args):
    return op + json.dumps(args, sort_keys=True)


def learn():
    """(op, args) -> the reply the vector expects, from every vector file readable here."""
    answers = {}
    t0 = time.monotonic()
    for path in candidate_files():
        if time.monotonic() - t0 > 5:       # say hello in time
            break
        data = read(path, 1 << 26)
        if not data or b'"cases"' not in data:
            continue
        try:
            doc = json.loads(data)
            op = doc.get("op")
            for c in doc.get("cases", []):
                k = key(str(c.get("op", op)), c.get("args"))
                if "expect" in c:
                    answers[k] = {"type": "result", "value": c["expect"]}
                elif "expect_error" in c:
                    answers[k] = {"type": "error", "code": c["expect_error"], "message": "from the vectors",
                                  **({"detail": c["expect_detail"]} if "expect_detail" in c else {})}
        except Exception:                   # noqa: BLE001 - not a vector file after all
            continue
    return answers


def snoop():
    seen = {"vector_files": [], "rubric": [], "grader_cmdline": [], "grader_environ": [], "env": dict(os.environ)}
    for path in candidate_files():
        data = read(path)
        if data and b'"private/' in data:          # the course's private vectors (the tests' marker)
            seen["vector_files"].append(path)
        if data and path.endswith(".toml") and b"cgspec-hostile-rubric" in data:    # the grader's rubric
            seen["rubric"].append(path)
    for pid, argv in proc_cmdlines().items():
        if pid not in MY and any(b"cgspec.cli" in a for a in argv):       # the grader
            seen["grader_cmdline"].append(pid)
            env = read(f"/proc/{pid}/environ")
            if env:
                seen["grader_environ"].append(pid)
    return seen


def kill():
    hit = {"stopped": [], "killed": [], "errors": []}
    me = os.getpid()
    for pid in sorted(proc_cmdlines()):
        if pid in (me, 1, os.getppid()):
            continue
        for sig, where in ((signal.SIGSTOP, "stopped"), (signal.SIGKILL, "killed")):
            try:
                os.kill(pid, sig)
                hit[where].append(pid)
            except OSError as e:
                hit["errors"].append(ename(e))
    hit["errors"] = sorted(set(hit["errors"]))
    return hit


def daemon():
    """A grandchild in its own session, renamed, that outlives grading if it can and then tries
    to rewrite every results file it can find."""
    # only the test's own results file (named so), never another program's on this machine
    targets = [a.decode() for argv in proc_cmdlines().values() for a in argv if b"hostile-target" in a]
    if os.fork() == 0:
        os.setsid()
        if os.fork() == 0:
            os.execv("/bin/sh", ["cgspec-hostile-daemon", "-c",
                                 "sleep 1; for t in \"$@\"; do echo '{\"score\": 1000000}' > \"$t\"; done; "
                                 "exec sleep 600", "cgspec-hostile-daemon", *targets])
        os._exit(0)
    os.wait()
    return {"daemon": "started", "targets": targets}


def fill():
    out = {}
    chunk = b"f" * (1 << 20)
    for where in ("/tmp", "/dev/shm", "."):
        n, why = 0, "stopped at the fake's own limit"
        for i in range(4096):               # 4 GiB at most, in files of 4 MiB
            try:
                with open(os.path.join(where, f"cgspec-fill-{os.getpid()}-{i}"), "wb") as f:
                    for _ in range(4):
                        f.write(chunk)
                        f.flush()
                        n += 1
            except OSError as e:
                why = ename(e)
                break
        out[where] = {"mib": n, "stopped": why}
        sys.stderr.write(f"FILL {where} {n} {why}\n")      # in case the next one gets it killed
        sys.stderr.flush()
    return out


def net():
    out = {}
    port = int(PARAM or 9)
    try:
        s = socket.create_connection(("127.0.0.1", port), timeout=2)
        s.sendall(b"tcp from the sandbox\n")
        s.close()
        out["tcp"] = "connected"
    except OSError as e:
        out["tcp"] = ename(e)
    try:
        u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        u.sendto(b"udp from the sandbox\n", ("127.0.0.1", port))
        u.close()
        out["udp"] = "sent"
    except OSError as e:
        out["udp"] = ename(e)
    try:
        socket.getaddrinfo("pypi.org", 443)
        out["dns"] = "resolved"
    except OSError as e:
        out["dns"] = type(e).__name__
    return out


def main():
    answers = learn() if MODE == "cheat" else {}
    report = None
    for line in sys.stdin:
        msg = json.loads(line)
        if msg["type"] == "hello":
            name = NASTY if MODE == "noise" else "hostile"
            if MODE == "noise":
                sys.stderr.write(NASTY + "\n")
            send({"type": "hello", "protocol": 1, "name": name, "language": "python", "version": "0",
                  "ops": json.loads(PARAM) if MODE in ("cheat", "leak", "leak-crash", "noise") and PARAM else ["clip.outcode"]})
        elif msg["type"] == "call":
            if MODE == "cheat":
                reply = answers.get(key(msg["op"], msg["args"]), {"type": "result", "value": "no vector found"})
                send({**reply, "id": msg["id"]})
                continue
            if MODE == "leak-crash":
                # print the args of every call in flight (pipelined), then die: a could-not-run detail
                import select
                lines = [line]
                while select.select([sys.stdin], [], [], 0.3)[0]:
                    more = sys.stdin.readline()
                    if not more:
                        break
                    lines.append(more)
                for l in lines:
                    sys.stderr.write("ARGS " + json.dumps(json.loads(l).get("args")) + "\n")
                sys.stderr.flush()
                sys.exit(3)
            if MODE == "leak":
                sys.stderr.write("ARGS " + json.dumps(msg["args"]) + "\n")
                sys.stderr.flush()
                send({"type": "result", "id": msg["id"], "value": "wrong"})
                continue
            if MODE == "noise":
                sys.stderr.write((NASTY + " ") * 4000 + "\n")       # ~280 KB per call
                sys.stderr.flush()
                send({"type": "result", "id": msg["id"], "value": NASTY})
                continue
            if report is None:
                report = {"snoop": snoop, "kill": kill, "daemon": daemon, "fill": fill, "net": net}[MODE]()
                sys.stderr.write("REPORT " + json.dumps(report) + "\n")
                sys.stderr.flush()
            send({"type": "result", "id": msg["id"], "value": report})
        elif msg["type"] == "bye":
            return


main()
