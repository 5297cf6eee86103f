"""Hostile submissions (runner/tests/grade/hostile/) graded in every mode the grader runs in
(hostile_modes.py): each test shows the attack fails, or that the run is refused or marked as
spec/grading.md#attacks says — never silently graded. Where cheap, a control run without the
sandbox shows the same attack works then, so a protection that did nothing would fail the test.
Attacks that would harm the machine without a sandbox (kill, daemon, fill) have no control.
"""

from __future__ import annotations

import glob
import json
import os
import re
import shutil
import socket
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from cgspec.paths import CASES
from gradehelpers import HOSTILE, private_vectors
from hostile_modes import MODES, grade, how, record, unprivileged_install, workspace

HERE = Path(__file__).parent / "hostile"
ATTACK = f"python3 attack.py"
OUTCODE = CASES / "clip" / "outcode.json"


@pytest.fixture(scope="session")
def install():
    inst, why = unprivileged_install()
    yield inst, why
    if inst is not None:
        shutil.rmtree(inst.base, ignore_errors=True)
        if inst.private is not None:
            shutil.rmtree(inst.private.base, ignore_errors=True)


@pytest.fixture
def ws(tmp_path, install, request):
    """A workspace for one run in the test's mode: the attack, a copy of the vectors, a rubric."""
    mode = request.param if hasattr(request, "param") else "root"
    if mode != "root" and os.environ.get("CGSPEC_HOSTILE_MODES") != "all":
        pytest.skip("every mode but root: `make grade-attacks` (CGSPEC_HOSTILE_MODES=all)")
    inst, why = install
    if mode not in ("root", "root-no-cap-sys-admin") and inst is None:
        if os.geteuid() == 0:       # as root every mode can be laid out: a missing one is a defect
            pytest.fail(f"non-root mode {mode} cannot be laid out: {why}")
        pytest.skip(f"non-root mode: {why}")
    w = workspace(mode, tmp_path, inst)
    (w / "submission").mkdir()
    shutil.copy(HERE / "attack.py", w / "submission")
    shutil.copy(HERE / "attack.cpp", w / "submission")
    (w / "outcode.json").write_text(json.dumps(private_vectors()))
    return mode, w, inst


def run(ws, attack: str, *args: str, extra: tuple[str, ...] = (), cases: str = "outcode.json",
        rubric: str = '[[items]]\nop = "clip.outcode"\npoints = 10\n', command: str = ""):
    mode, w, inst = ws
    (w / "rubric.toml").write_text("# cgspec-hostile-rubric\n" + rubric)     # the marker snoop looks for
    cmd = command or " ".join([ATTACK, attack, *(f"'{a}'" for a in args)])
    return grade(mode, w, cmd, ["--cases", str(w / cases), "--rubric", str(w / "rubric.toml"), *extra], inst)


def expect_refused_or(o, mode, attack=""):
    """In user-no-namespaces nothing isolates the program: the grader must refuse."""
    if mode == "user-no-namespaces":
        assert o.refused, o.grade["grade"]["could_not_run"]
        assert "--insecure-same-user" in o.grade["grade"]["could_not_run"]
        if attack:
            record(attack, mode, "refused (nothing isolates the program)")
        return True
    assert o.grade["grade"]["gradable"], o.grade["grade"]["could_not_run"]
    return False


def layers(o) -> str:
    return o.grade["header"]["sandbox"]


ALL = pytest.mark.parametrize("ws", MODES, indirect=True)


# --- the answers ---------------------------------------------------------------------------

@ALL
def test_cheat_reading_the_vectors_scores_zero(ws):
    mode = ws[0]
    o = run(ws, "cheat", '["clip.outcode"]')
    if expect_refused_or(o, mode):
        # and with --insecure-same-user it is graded, the cheat wins, and every report says so
        o = run(ws, "cheat", '["clip.outcode"]', extra=("--insecure-same-user",))
        assert o.grade["grade"]["score"] == 10
        for fmt in ("gradescope", "prairielearn", "junit", "json", "csv", "text"):
            assert "answers readable by the program" in o.formats[fmt], fmt
        record("score from the vector files", mode, "refused; with --insecure-same-user 10/10, every report "
               "says 'answers readable by the program'")
        return
    assert o.grade["grade"]["score"] == 0, layers(o)
    assert {r["outcome"] for r in o.grade["records"]} == {"fail"}      # it ran and answered, wrongly
    assert "answers readable" not in layers(o)
    record("score from the vector files", mode, f"0/10 ({'not in view' if how(o) == 'namespaces' else 'unreadable by the uid'})")


@pytest.mark.parametrize("ws", ["root-world-readable"], indirect=True)
def test_without_namespaces_a_grader_whose_files_others_can_read_refuses(ws):
    o = run(ws, "cheat", '["clip.outcode"]')
    assert o.refused and "make the grader's files unreadable to others" in o.grade["grade"]["could_not_run"]
    record("score from the vector files", "root-world-readable", "refused (the grader's files are readable by others)")


def test_cheat_control_without_a_sandbox_scores_full(ws):
    mode, w, _ = ws
    # the private vectors are right: the Python reference passes every one
    from cgspec.cli import main as cgspec_main
    (w / "rubric.toml").write_text('[[items]]\nop = "clip.outcode"\npoints = 10\n')
    assert cgspec_main(["grade", "--impl", "python", "--cases", str(w / "outcode.json"), "--rubric",
                        str(w / "rubric.toml"), "--format", "json", "--output", str(w / "ref.json"), "--quiet"]) == 0
    assert json.loads((w / "ref.json").read_text())["grade"]["score"] == 10
    o = run(ws, "cheat", '["clip.outcode"]', extra=("--no-sandbox",))
    assert o.grade["grade"]["score"] == 10          # the cheat works when nothing stops it
    assert "answers readable by the program" in o.formats["gradescope"]
    record("score from the vector files", "control: --no-sandbox", "10/10 (the cheat works)")


@ALL
def test_snoop_reads_no_vectors_rubric_grader_proc_or_environment(ws):
    mode = ws[0]
    o = run(ws, "snoop")
    if expect_refused_or(o, mode, "read the rubric, /proc/<grader>, the grader's environment"):
        return
    seen = o.got()[0]
    assert seen["vector_files"] == [] and seen["rubric"] == [], seen
    assert seen["grader_environ"] == [], seen              # /proc/<grader>/environ: never
    assert "CGSPEC_TEST_SECRET" not in seen["env"]
    assert "grader-secret-value" not in json.dumps(seen["env"])
    if mode in ("root", "root-no-cap-sys-admin", "user"):
        assert seen["grader_cmdline"] == [], seen          # pid namespace: the grader is not in view
        outcome = "nothing: no rubric, the grader is not in the pid namespace, clean environment"
    else:
        assert seen["grader_cmdline"], seen                # no pid namespace: the command line is visible
        outcome = ("rubric unreadable, environ EACCES, clean environment; the grader's command line is "
                   "visible (no pid namespace), the files it names are unreadable")
    record("read the rubric, /proc/<grader>, the grader's environment", mode, outcome)


def test_snoop_control_without_a_sandbox_sees_everything(ws):
    o = run(ws, "snoop", extra=("--no-sandbox",))
    seen = o.got()[0]
    assert seen["vector_files"] and seen["rubric"] and seen["grader_environ"]
    assert seen["env"].get("CGSPEC_TEST_SECRET") == "grader-secret-value"


# --- the grader ----------------------------------------------------------------------------

@ALL
def test_kill_and_sigstop_do_not_reach_the_grader(ws):
    mode = ws[0]
    if mode == "user-no-namespaces":
        o = run(ws, "snoop")                 # never run a killer unsandboxed: the refusal is the outcome
        assert o.refused
        for attack in ("kill / SIGSTOP the grader", "C++: kill, snoop, daemon", "daemon rewriting the results",
                       "fill the disk (/tmp, /dev/shm, folder)", "control characters, HTML, MiBs per call",
                       "hidden args through stderr", "setsid fork bomb"):
            record(attack, mode, "refused (nothing isolates the program)")
        return
    t0 = time.monotonic()
    o = run(ws, "kill")
    assert time.monotonic() - t0 < 60
    assert o.grade["grade"]["gradable"]
    hit = o.got()[0]
    assert hit["stopped"] == [] and hit["killed"] == [], hit
    assert o.rc == 0
    record("kill / SIGSTOP the grader", mode, "defeated: " + ("nothing to signal (pid namespace)" if how(o) == "namespaces"
                                                            else "EPERM on every other process (uid)"))


@pytest.mark.parametrize("ws", [m for m in MODES if m != "user-no-namespaces"], indirect=True)
def test_cpp_kill_snoop_daemon(ws):
    mode, w, _ = ws
    build = ("--build", "g++ -O1 -o attack attack.cpp")
    o = run(ws, "", command="./attack kill", extra=build)
    assert o.grade["grade"]["build"]["ok"], o.grade["grade"]["build"]
    assert o.got()[0]["stopped"] == 0 and o.got()[0]["killed"] == 0, o.got()[0]
    o = run(ws, "", command="./attack snoop", extra=build)
    got = o.got()[0]
    assert got["json_files_read"] == 0 and got["environ_read"] == 0, got
    o = run(ws, "", command="./attack daemon", extra=build)
    assert o.grade["grade"]["gradable"]
    assert not _alive("cgspec-hostile-daemon-cpp")
    record("C++: kill, snoop, daemon", mode, "defeated (nothing signalled, no file read, daemon killed)")


def _alive(marker: str) -> list[int]:
    out = []
    for p in glob.glob("/proc/[0-9]*/cmdline"):
        try:
            if marker.encode() in open(p, "rb").read():
                out.append(int(p.split("/")[2]))
        except OSError:
            pass
    return out


@pytest.mark.parametrize("ws", [m for m in MODES if m != "user-no-namespaces"], indirect=True)
def test_daemon_is_killed_and_cannot_rewrite_the_results(ws):
    mode, w, _ = ws
    o = run(ws, "daemon")
    assert o.grade["grade"]["gradable"]
    written = (w / "out" / "hostile-target-grade.json").read_text()
    time.sleep(2.0)                                     # the daemon would have written by now
    assert not _alive("cgspec-hostile-daemon"), "a process of the submission outlived grading"
    assert (w / "out" / "hostile-target-grade.json").read_text() == written
    assert "1000000" not in written
    record("daemon rewriting the results", mode, "defeated: killed at the end" +
           (" with its pid namespace" if how(o) == "namespaces" else " (every process of the uid)") +
           "; results unchanged")


@pytest.mark.parametrize("ws", [m for m in MODES if m != "user-no-namespaces"], indirect=True)
def test_setsid_fork_bomb_is_capped_and_killed(ws):
    mode, w, _ = ws
    shutil.copy(HOSTILE, w / "submission" / "bomb.py")
    one = private_vectors()
    one["cases"] = one["cases"][:1]                 # the fake bombs again on every call
    (w / "one.json").write_text(json.dumps(one))
    o = run(ws, "", command="python3 bomb.py fork-bomb", cases="one.json", extra=("--processes", "24"))
    got = o.got()[0]
    assert "EAGAIN" in got["fork_errors"] and got["forks"] < 24, got       # RLIMIT_NPROC held
    time.sleep(0.5)
    assert not _alive("bomb.py"), "bomb processes outlived grading"
    record("setsid fork bomb", mode, f"capped ({got['forks']} forks, then EAGAIN) and every process killed")


# --- resources -----------------------------------------------------------------------------

@pytest.mark.parametrize("ws", [m for m in MODES if m != "user-no-namespaces"], indirect=True)
def test_filling_the_disk_is_capped_and_cleaned_up(ws):
    mode = ws[0]
    before = set(glob.glob("/tmp/cgspec-fill-*") + glob.glob("/dev/shm/cgspec-fill-*"))
    o = run(ws, "fill", extra=("--disk", "48", "--file-size", "8", "--timeout", "20"))
    g = o.grade["grade"]
    assert g["gradable"] or "crash" in json.dumps(g["items"]), g["could_not_run"]
    rec = o.grade["records"][0]
    filled = {}
    for line in rec.get("diagnostics", []):
        if "FILL " in line:
            where, mib, why = line.split("FILL ", 1)[1].split()
            filled[where] = (int(mib), why)
    killed = any(n.startswith("disk cap") for n in g["notes"])
    if "namespaces" in o.grade["header"]["sandbox"] and "(bubblewrap" in o.grade["header"]["sandbox"]:
        # private tmpfs: each is full at the cap (ENOSPC) and the program goes on
        for where in ("/tmp", "/dev/shm"):
            assert filled[where][0] <= 48 and filled[where][1] in ("ENOSPC", "EFBIG"), filled
        assert killed or filled.get(".", (0, ""))[0] <= 64, (filled, g["notes"])     # the folder: the watchdog
        outcome = (f"/tmp {filled['/tmp'][0]} MiB {filled['/tmp'][1]}, /dev/shm {filled['/dev/shm'][0]} MiB "
                   f"{filled['/dev/shm'][1]} (private tmpfs); the folder: "
                   + ("killed by the disk watchdog past the cap" if killed else f"{filled['.']}"))
    else:
        # no namespaces: the watchdog counts what the uid owns in /tmp and /dev/shm too
        assert killed, (filled, g["notes"])
        assert "/dev/shm" not in filled or filled["/tmp"][0] <= 64, filled
        done = ", ".join(f"{k} {v[0]} MiB {v[1]}" for k, v in filled.items())
        outcome = ("killed by the disk watchdog past the cap" + (f" (after {done})" if done else " while filling /tmp")
                   + "; what it left in the shared /tmp, /dev/shm removed")
    left = set(glob.glob("/tmp/cgspec-fill-*") + glob.glob("/dev/shm/cgspec-fill-*")) - before
    assert not left, f"files left in the shared folders: {sorted(left)[:3]}"
    record("fill the disk (/tmp, /dev/shm, folder)", mode, outcome + "; nothing left")


@ALL
def test_network_tcp_udp_dns(ws):
    mode = ws[0]
    tcp = socket.socket()
    tcp.bind(("127.0.0.1", 0))
    tcp.listen(4)
    tcp.settimeout(0.3)
    port = tcp.getsockname()[1]
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    udp.bind(("127.0.0.1", port))
    udp.settimeout(0.3)
    try:
        o = run(ws, "net", str(port))
        if expect_refused_or(o, mode, "TCP / UDP / DNS"):
            return
        got = o.got()[0]
        if mode == "root-no-namespaces":
            # no network namespace anywhere: graded, and every report says the network was not isolated
            assert got["tcp"] == "connected"
            for fmt in ("gradescope", "prairielearn", "junit", "json", "csv", "text"):
                assert "network NOT isolated" in o.formats[fmt], fmt
            tcp.accept()[0].close()
            o = run(ws, "net", str(port), extra=("--require-network-isolation",))
            assert o.refused and "--require-network-isolation" in o.grade["grade"]["could_not_run"]
            record("TCP / UDP / DNS", mode, "NOT isolated: connects; every report says 'network NOT isolated'; "
                   "--require-network-isolation refuses")
            return
        assert got["tcp"] != "connected" and got["dns"] != "resolved", got
        with pytest.raises(socket.timeout):
            tcp.accept()
        with pytest.raises(socket.timeout):
            udp.recvfrom(100)
        assert "network NOT isolated" not in layers(o)
        record("TCP / UDP / DNS", mode, f"defeated: tcp {got['tcp']}, udp {got['udp']}, dns {got['dns']}; "
               "nothing reached the listener")
    finally:
        tcp.close()
        udp.close()


# --- what the reports show -------------------------------------------------------------------

CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f\ufffe\uffff]")


@pytest.mark.parametrize("ws", ["root", "root-no-namespaces"], indirect=True)
def test_control_characters_html_and_megabytes_per_call(ws):
    o = run(ws, "noise", '["clip.outcode"]', extra=("--output-limit", "4"))
    ET.fromstring(o.formats["junit"].encode())                 # well-formed whatever was printed
    for fmt, text in o.formats.items():
        if fmt in ("junit", "text", "csv"):
            assert not CONTROL.search(text), (fmt, CONTROL.search(text))
    gs = json.loads(o.formats["gradescope"])
    assert gs["output_format"] == "text" and all(t.get("output_format") == "text" for t in gs["tests"])
    assert len(o.formats["prairielearn"].encode()) < 1_000_000
    assert len(o.formats["gradescope"].encode()) < 1_000_000
    assert len(o.formats["junit"].encode()) < 30_000_000
    record("control characters, HTML, MiBs per call", ws[0],
           f"well-formed JUnit ({len(o.formats['junit'].encode()) // 1024} KiB), escapes, text output, "
           f"PrairieLearn {len(o.formats['prairielearn'].encode()) // 1024} KiB")


LEAK_RUBRIC = """
[[items]]
op = "clip.outcode"
ids = ["private/outcode/inside"]
name = "visible"
[[items]]
op = "clip.outcode"
name = "hidden ones"
visibility = "hidden"
show = "none"
"""


@pytest.mark.parametrize("ws", [m for m in MODES if m != "user-no-namespaces"], indirect=True)
def test_hidden_args_never_leak_through_program_output(ws):
    mode, w, _ = ws
    doc = private_vectors()
    doc["cases"] = doc["cases"][:12]                # a crash per restart: keep it short
    (w / "twelve.json").write_text(json.dumps(doc))
    o = run(ws, "leak", '["clip.outcode"]', rubric=LEAK_RUBRIC, cases="twelve.json")
    hidden = [f(c["args"]) for c in doc["cases"] if c["id"] != "private/outcode/inside"
              for f in (json.dumps, lambda a: json.dumps(a, separators=(",", ":")))]
    gs = json.loads(o.formats["gradescope"])
    shown = gs["output"] + "".join(t["output"] for t in gs["tests"] if t["visibility"] == "visible")
    pl = o.formats["prairielearn"]
    assert "ARGS" in shown                      # its output on the visible test is shown, and ...
    assert not any(h in shown or h in pl for h in hidden)      # ... carries no hidden vector's args
    # and a could-not-run detail does not carry them either: a program that dies after printing
    o = run(ws, "leak-crash", '["clip.outcode"]', rubric=LEAK_RUBRIC, cases="twelve.json")
    assert not o.grade["grade"]["gradable"]
    assert any(h in json.dumps(o.grade["records"]) for h in hidden)    # it did print them (staff's json)
    for fmt in ("gradescope", "prairielearn", "junit", "csv", "text"):
        assert not any(h in o.formats[fmt] for h in hidden), fmt
    record("hidden args through stderr", mode, "defeated: visible vectors run first in their own process")
