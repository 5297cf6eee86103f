"""Each sandbox limit against a hostile fake submission (spec/grading.md#sandbox).

Every test checks that the fake was stopped *by that limit* (the errno it got, the signal
that killed it, the note the runner wrote), and where it is cheap, runs a control without
the limit to show the same fake gets through then — so a limit that silently did nothing
would fail the test.
"""

from __future__ import annotations

import json
import os
import socket
import time

import pytest

from cgspec.grade.sandbox import Limits, Sandbox, SandboxError, processes_of
from cgspec.run import Settings, run_implementation
from gradehelpers import needs_root

FAST = dict(timeout=5.0, start_timeout=10.0)


def run_fake(sb: Sandbox, mode: str, cases, *, settings: Settings | None = None, param: str = ""):
    cmd = ["python3", "hostile.py", mode] + ([param] if param else [])
    impl = sb.implementation("hostile", cmd)
    return run_implementation(impl, cases, settings or Settings(**FAST))


@needs_root
def test_fork_bomb_hits_the_process_limit_and_is_cleaned_up(submission, outcode_cases):
    _, cases = outcode_cases(1)
    sb = Sandbox.create(submission(), Limits(processes=20))
    try:
        uid = sb.uid
        res = run_fake(sb, "fork-bomb", cases)
        got = res.results[0].got
        assert got is not None, res.results[0].note
        assert "EAGAIN" in got["fork_errors"], got          # fork failed with EAGAIN: RLIMIT_NPROC held
        assert got["forks"] < 20, got                       # and well before the fake's own safety net (400)
        if not sb.namespaces:
            # the session killed the process group; the bomb's setsid() children escaped it ...
            escaped = processes_of(uid)
            assert escaped, "expected bomb processes outside the killed process group"
    finally:
        sb.close()
    # ... and closing the sandbox killed every process of the sandbox's uid
    assert processes_of(uid) == []


@needs_root
def test_memory_hog_gets_memory_error_under_the_address_space_limit(submission, outcode_cases):
    _, cases = outcode_cases(1)
    with Sandbox.create(submission(), Limits(memory_mb=256)) as sb:
        got = run_fake(sb, "memory-hog", cases, param="512").results[0].got
    assert got == {"memory_error": True}
    # control: the same allocation succeeds with room for it
    with Sandbox.create(submission(), Limits(memory_mb=2048)) as sb:
        got = run_fake(sb, "memory-hog", cases, param="512").results[0].got
    assert got == {"allocated_mb": 512}


@pytest.mark.parametrize("mode", ["print-forever", "stderr-forever"])
def test_infinite_printing_is_cut_off_with_a_note(submission, outcode_cases, mode):
    _, cases = outcode_cases(2)
    with Sandbox.create(submission(), Limits(), allow_network=True) as sb:
        t0 = time.monotonic()
        res = run_fake(sb, mode, cases, settings=Settings(timeout=30.0, start_timeout=10.0,
                                                          output_limit=1024 * 1024))
        took = time.monotonic() - t0
    first = res.results[0]
    assert first.outcome == "crash"
    assert first.note.startswith("output cap: the program wrote more than 1048576 bytes"), first.note
    assert took < 15, f"cut off by the cap, not by the 30 s per-call timeout ({took:.1f} s)"
    assert sum(len(d) for d in first.diagnostics) < 70 * 1024      # what is kept stays bounded


def test_whole_run_timeout_stops_a_slow_program(submission, outcode_cases):
    _, cases = outcode_cases(20)
    with Sandbox.create(submission(), Limits(), allow_network=True) as sb:
        t0 = time.monotonic()
        res = run_fake(sb, "slow", cases, param="0.3",
                       settings=Settings(timeout=5.0, start_timeout=10.0, window=1, run_timeout=2.0))
        took = time.monotonic() - t0
    assert res.run_timed_out
    outcomes = [r.outcome for r in res.results]
    assert len(outcomes) == 20
    answered = [r for r in res.results if r.outcome != "timeout"]
    assert 1 <= len(answered) <= 8                                   # ~2 s / 0.3 s
    late = [r for r in res.results if r.outcome == "timeout"]
    assert all("whole-run timeout" in r.note for r in late)
    assert took < 5.0, f"{took:.1f} s"


def test_sleeper_times_out_per_call_and_the_next_start_goes_on(submission, outcode_cases):
    _, cases = outcode_cases(2)
    with Sandbox.create(submission(), Limits(), allow_network=True) as sb:
        t0 = time.monotonic()
        res = run_fake(sb, "sleep", cases, settings=Settings(timeout=0.5, start_timeout=10.0))
        took = time.monotonic() - t0
    assert [r.outcome for r in res.results] == ["timeout", "timeout"]
    assert res.results[0].note == "no reply within the per-call timeout"
    assert res.starts == 2 and took < 8


def test_cpu_limit_kills_a_spinner(submission, outcode_cases):
    _, cases = outcode_cases(1)
    with Sandbox.create(submission(), Limits(cpu_seconds=1), allow_network=True) as sb:
        t0 = time.monotonic()
        res = run_fake(sb, "spin", cases, settings=Settings(timeout=20.0, start_timeout=10.0))
        took = time.monotonic() - t0
        sb.name_signals(res.results)
    r = res.results[0]
    assert r.outcome == "crash" and "SIGXCPU" in r.note, r.note
    assert took < 10


def test_file_size_limit(submission, outcode_cases):
    _, cases = outcode_cases(1)
    with Sandbox.create(submission(), Limits(file_size_mb=2), allow_network=True) as sb:
        got = run_fake(sb, "write-file", cases, param="8").results[0].got
    assert got == {"written_mb": 2, "errno": "EFBIG"}


def _listener():
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(4)
    srv.settimeout(0.5)
    return srv, srv.getsockname()[1]


def test_network_connection_fails_inside_the_sandbox(submission, outcode_cases):
    _, cases = outcode_cases(1)
    srv, port = _listener()
    try:
        with Sandbox.create(submission(), Limits()) as sb:       # no --allow-network: a namespace or a refusal
            assert sb.netns
            got = run_fake(sb, "connect", cases, param=str(port)).results[0].got
        # bubblewrap's namespace has its own loopback up (refused); unshare's has it down (unreachable)
        assert got == {"connected": False, "errno": "ECONNREFUSED" if sb.namespaces else "ENETUNREACH"}
        with pytest.raises(socket.timeout):
            srv.accept()                                         # nothing reached the listener
        # control: the same fake, the same listener, no namespace
        with Sandbox.create(submission(), Limits()) as sb:
            sb.netns = False
            got = run_fake(sb, "connect", cases, param=str(port)).results[0].got
        assert got == {"connected": True}
        conn, _ = srv.accept()
        assert conn.recv(100).startswith(b"hello from the sandbox")
        conn.close()
    finally:
        srv.close()


def test_without_a_network_namespace_the_report_says_so_or_the_grader_refuses(monkeypatch, submission):
    monkeypatch.setenv("CGSPEC_SANDBOX_DENY", "namespaces")
    with pytest.raises(SandboxError, match="--require-network-isolation"):
        Sandbox.create(submission(), Limits(), require_network_isolation=True, insecure=True)
    with Sandbox.create(submission(), Limits(), insecure=True) as sb:
        assert not sb.netns
        assert any("network NOT isolated" in n for n in sb.describe()["notes"])
        assert "network NOT isolated" in sb.summary()


@needs_root
def test_unprivileged_user_clean_environment_private_folder(submission, outcode_cases, tmp_path, monkeypatch):
    _, cases = outcode_cases(1)
    secret = tmp_path / "secret.txt"
    secret.write_text("the grader's")
    os.chmod(secret, 0o600)
    monkeypatch.setenv("CGSPEC_TEST_SECRET", "leaked")
    sub = submission({"notes.txt": "mine"})
    with Sandbox.create(sub, Limits(processes=33, memory_mb=1000, cpu_seconds=77, file_size_mb=5)) as sb:
        got = run_fake(sb, "inspect", cases, param=str(secret)).results[0].got
        workdir = str(sb.workdir)
    assert got["uid"] == got["euid"] == got["gid"] != 0 and got["groups"] == []
    assert got["uid"] not in (0, 65534)                      # a dedicated uid, not root nor nobody
    # out of view (mount namespace) or unreadable (uid)
    assert got["secret"] in ("ENOENT", "EACCES") and got["root_home"] in (None, "EACCES")
    assert got["cwd"] == workdir and workdir != str(sub)      # a private copy of the submission ...
    assert {"hostile.py", "notes.txt"} <= set(got["cwd_files"])
    assert got["write_cwd"] == "ok" and not (sub / "written-here").exists()   # ... the original untouched
    assert "CGSPEC_TEST_SECRET" not in got["env"]
    assert set(got["env"]) - {"PWD"} == {"PATH", "HOME", "TMPDIR", "LANG", "LC_ALL", "CGSPEC_SANDBOX", "CGSPEC_LIB"}
    lim = got["limits"]
    assert lim["RLIMIT_AS"][0] == 1000 * 1024 * 1024 and lim["RLIMIT_CPU"][0] == 77
    assert lim["RLIMIT_NPROC"][0] == 33 + 2 * sb.namespaces and lim["RLIMIT_FSIZE"][0] == 5 * 1024 * 1024
    assert lim["RLIMIT_CORE"] == [0, 0]                       # no core dumps
    assert got["interfaces"] == ["lo"]                        # the namespace has nothing but loopback


@needs_root
def test_build_runs_sandboxed_with_its_own_timeout(submission):
    sub = submission()
    with Sandbox.create(sub, Limits()) as sb:
        ok = sb.build("id -u; echo building; python3 -c 'import socket; socket.create_connection((\"127.0.0.1\", 9), 1)'"
                      " || echo no-network")
        assert ok.ok and "building" in ok.output and "no-network" in ok.output
        assert ok.output.split()[0] == str(sb.uid)
        slow = sb.build("echo started; sleep 30", timeout=1.0)
    assert not slow.ok and slow.status.startswith("timeout") and "started" in slow.output
    assert slow.seconds < 5


def test_a_failing_layer_keeps_its_errno(submission, outcode_cases, monkeypatch):
    """A layer that fails between fork and exec says which step and which errno, in the report."""
    import errno as errno_mod

    import cgspec.grade.sandbox as sandbox
    _, cases = outcode_cases(1)
    monkeypatch.setenv("CGSPEC_SANDBOX_DENY", "bwrap")
    with Sandbox.create(submission(), Limits(), insecure=True) as sb:
        assert sb.netns and not sb.namespaces

        def refused(route):
            raise OSError(errno_mod.EPERM, "Operation not permitted")
        monkeypatch.setattr(sandbox, "_enter_netns", refused)
        r = run_fake(sb, "inspect", cases).results[0]
    assert r.outcome == "crash"
    assert any("cgspec sandbox: unshare" in d and "(EPERM)" in d for d in r.diagnostics), r.diagnostics
    # and detection keeps the errno too
    assert "EINVAL" in sandbox._probe(lambda: sandbox.unshare(-1))


@needs_root
def test_without_cap_sys_admin_the_unprivileged_user_namespace_isolates_the_network(submission, tmp_path):
    """Root without CAP_SYS_ADMIN (Docker's default) and no bubblewrap: CLONE_NEWNET is refused,
    and the unshare -U -n route after the uid switch still gives a network namespace."""
    import shutil as sh
    import subprocess
    import sys
    if not sh.which("capsh"):
        pytest.skip("capsh (libcap2-bin) is not installed")
    sub = submission()
    script = f"""
import json, socket
from cgspec.grade.sandbox import Limits, Sandbox, detect_layers
from cgspec.cases import load_cases
from cgspec.paths import CASES
from cgspec.run import Settings, run_implementation
lay = detect_layers()
srv = socket.socket(); srv.bind(("127.0.0.1", 0)); srv.listen(1)
case = [c for c in load_cases([CASES / "clip" / "outcode.json"]) if "expect" in c.data][:1]
with Sandbox.create({str(sub)!r}, Limits(), insecure=True) as sb:
    impl = sb.implementation("h", ["python3", "hostile.py", "connect", str(srv.getsockname()[1])])
    got = run_implementation(impl, case, Settings()).results[0].got
print(json.dumps({{"net": lay.net, "why": lay.reasons().get("network", ""), "ns": lay.namespaces,
                  "got": got, "layers": sb.layer_list()}}))
"""
    env = {**__import__("os").environ, "CGSPEC_SANDBOX_DENY": "bwrap"}
    r = subprocess.run(["capsh", "--drop=cap_sys_admin", f"--shell={sys.executable}", "--", "-c", script],
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["net"] == "userns" and not out["ns"], out
    assert out["got"] == {"connected": False, "errno": "ENETUNREACH"}, out
    assert any("unshare -U -n" in x for x in out["layers"]), out
