"""The modes the grader runs in, for the hostile submissions' tests (imported by name).

Each mode runs `cgspec grade` as a separate process, as a course would run it:

  root                   as root: bubblewrap namespaces + a dedicated uid (the strongest)
  root-no-cap-sys-admin  as root under `capsh --drop=cap_sys_admin` (Docker's default, as on
                         Gradescope): CLONE_NEWNET as root is refused; bubblewrap still runs as
                         the dedicated uid through an unprivileged user namespace
  root-no-namespaces     as root where no namespace can be made (CGSPEC_SANDBOX_DENY=namespaces,
                         as a seccomp profile that refuses unshare would): the dedicated uid only
  root-world-readable    (not in MODES: a refusal) root-no-namespaces from a copy of the runner
                         that others may read: refused, the answers would be readable
  user                   as an unprivileged user (nobody, through setpriv): bubblewrap namespaces,
                         no uid to switch to
  user-no-namespaces     as nobody where no namespace can be made: no isolation at all, so the
                         grader refuses (with --insecure-same-user it grades and says so)

The non-root modes need a copy of the runner that nobody can read: the checkout may sit in a
folder only root may enter (a clone under /root), so `unprivileged_install` copies the runner,
its dependencies, the spec and the submissions into a 0755 folder for a system python3.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import cgspec
from cgspec.paths import ROOT

NOBODY = 65534
MODES = ("root", "root-no-cap-sys-admin", "root-no-namespaces", "user", "user-no-namespaces")
DEPENDENCIES = ("attr", "attrs", "jsonschema", "jsonschema_specifications", "referencing", "rpds", "rich",
                "markdown_it", "mdurl", "pygments", "typing_extensions.py", "hypothesis", "sortedcontainers",
                "_hypothesis_globals.py", "exceptiongroup", "tomli", "orjson")
GRADE = "import sys; from cgspec.cli import main; sys.exit(main())"


@dataclass
class Install:
    """A copy of the runner an unprivileged user can run: PYTHONPATH and CGSPEC_ROOT for python3;
    `private` is the same copy in a 0700 folder (root's, as a course's grader keeps it)."""
    base: Path
    python: str
    private: Optional["Install"] = None

    def env(self) -> dict[str, str]:
        return {"PATH": "/usr/local/bin:/usr/bin:/bin", "PYTHONPATH": str(self.base / "lib"),
                "CGSPEC_ROOT": str(self.base / "root"), "LANG": "C.UTF-8", "HOME": str(self.base)}


def unprivileged_install() -> tuple[Optional[Install], str]:
    """(the install, '') or (None, why the non-root modes cannot run here)."""
    if os.geteuid() != 0:
        return None, "the non-root modes switch to nobody, which needs root"
    py = shutil.which("python3", path="/usr/bin:/bin")
    if not py:
        return None, "no system python3"
    ver = subprocess.run([py, "-c", "import sys; print('%d.%d' % sys.version_info[:2])"], capture_output=True,
                         text=True).stdout.strip()
    if ver != "%d.%d" % sys.version_info[:2]:
        return None, f"the system python3 is {ver}, the runner's dependencies are built for {sys.version_info[:2]}"
    base = Path(tempfile.mkdtemp(prefix="cgspec-hostile-"))
    os.chmod(base, 0o755)
    site = Path(cgspec.__file__).parents[0]
    shutil.copytree(site, base / "lib" / "cgspec", ignore=shutil.ignore_patterns("__pycache__"))
    import jsonschema
    deps = Path(jsonschema.__file__).parents[1]
    for name in DEPENDENCIES:
        src = deps / name
        if src.is_dir():
            shutil.copytree(src, base / "lib" / name, ignore=shutil.ignore_patterns("__pycache__"))
        elif src.exists():
            shutil.copy2(src, base / "lib" / name)
    (base / "root").mkdir()
    shutil.copytree(ROOT / "spec", base / "root" / "spec")
    shutil.copytree(ROOT / "impl-python" / "cgref", base / "root" / "impl-python" / "cgref")
    for dirpath, dirnames, filenames in os.walk(base):
        os.chmod(dirpath, 0o755)
        for n in filenames:
            os.chmod(os.path.join(dirpath, n), 0o644)
    inst = Install(base, py)
    r = subprocess.run(["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups", py, "-c",
                        "import cgspec.cli"], env=inst.env(), capture_output=True, text=True)
    if r.returncode != 0:
        shutil.rmtree(base, ignore_errors=True)
        return None, f"the runner does not import as nobody: {r.stderr[-300:]}"
    priv = Path(tempfile.mkdtemp(prefix="cgspec-hostile-private-"))      # 0700
    shutil.copytree(base / "lib", priv / "lib")
    shutil.copytree(base / "root", priv / "root")
    inst.private = Install(priv, py)
    return inst, ""


@dataclass
class Outcome:
    rc: int
    formats: dict[str, str]         # format -> the text written
    stderr: str

    @property
    def grade(self) -> dict:
        return json.loads(self.formats["json"])

    @property
    def refused(self) -> bool:
        g = self.grade["grade"]
        return not g["gradable"] and "sandbox could not be set up" in (g["could_not_run"] or "")

    def got(self) -> list:
        return [r.get("got") for r in self.grade["records"]]


def workspace(mode: str, tmp_path: Path, install: Optional[Install]) -> Path:
    """Where a run's submission, vectors and reports go: under pytest's 0700 folder as root,
    in the unprivileged install (owned by nobody) otherwise."""
    if mode.startswith("user"):
        assert install is not None
        ws = Path(tempfile.mkdtemp(prefix="ws-", dir=install.base))
        os.chown(ws, NOBODY, NOBODY)
        return ws
    ws = tmp_path / f"ws-{mode}"
    ws.mkdir()
    return ws


def give(ws: Path, mode: str) -> None:
    if mode.startswith("user"):
        for dirpath, dirnames, filenames in os.walk(ws):
            os.chown(dirpath, NOBODY, NOBODY)
            for n in filenames:
                os.chown(os.path.join(dirpath, n), NOBODY, NOBODY)


def grade(mode: str, ws: Path, command: str, args: list[str], install: Optional[Install],
          timeout: float = 180) -> Outcome:
    """`cgspec grade ws/submission --impl hostile=COMMAND ARGS… --all-formats ws/out` in `mode`;
    the json report goes to ws/out/hostile-target-grade.json (the daemon attack looks for it)."""
    out = ws / "out"
    out.mkdir(exist_ok=True)
    give(ws, mode)
    argv = ["grade", str(ws / "submission"), "--impl", f"hostile={command}", "--all-formats", str(out),
            "--format", "json", "--output", str(out / "hostile-target-grade.json"), "--quiet", *args]
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "LANG": "C.UTF-8",
           "CGSPEC_TEST_SECRET": "grader-secret-value"}
    if mode.startswith("user"):
        assert install is not None
        env.update(install.env())
        cmd = ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups", install.python, "-c", GRADE,
               *argv]
    elif mode == "root-no-namespaces":
        # no mount namespace: the grader's files must be its own (0700), as spec/grading.md asks
        assert install is not None and install.private is not None
        env.update(install.private.env())
        cmd = [install.python, "-c", GRADE, *argv]
    elif mode == "root-world-readable":
        # the same, from a copy others may read: the grader must refuse
        assert install is not None
        env.update(install.env())
        env["CGSPEC_SANDBOX_DENY"] = "namespaces"
        cmd = [install.python, "-c", GRADE, *argv]
    else:
        env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
        env["CGSPEC_ROOT"] = str(ROOT)
        cmd = [sys.executable, "-c", GRADE, *argv]
        if mode == "root-no-cap-sys-admin":
            cmd = ["capsh", "--drop=cap_sys_admin", f"--shell={sys.executable}", "--", "-c", GRADE, *argv]
    if mode.endswith("no-namespaces"):
        env["CGSPEC_SANDBOX_DENY"] = "namespaces"
    r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout, cwd="/")
    formats = {}
    for fmt, name in (("gradescope", "gradescope.json"), ("prairielearn", "prairielearn.json"),
                      ("junit", "junit.xml"), ("json", "grade.json"), ("csv", "grade.csv"), ("text", "grade.txt")):
        p = out / name
        if p.exists():
            formats[fmt] = p.read_text(encoding="utf-8")
    assert "json" in formats, f"no report written ({mode}, rc {r.returncode}): {r.stderr[-2000:]}"
    return Outcome(r.returncode, formats, r.stderr)


def record(attack: str, mode: str, outcome: str) -> None:
    """With CGSPEC_HOSTILE_TABLE=FILE, append the measured outcome (`make grade-attacks` prints the table)."""
    path = os.environ.get("CGSPEC_HOSTILE_TABLE")
    if path:
        with open(path, "a", encoding="utf-8") as f:
            f.write(json.dumps({"attack": attack, "mode": mode, "outcome": outcome}) + "\n")


def how(o: Outcome) -> str:
    """Which layer stopped it: the mount/pid namespaces, or the uid."""
    return "namespaces" if "namespaces (bubblewrap" in o.grade["header"]["sandbox"] else "uid"


def print_table(path: str) -> None:
    rows = [json.loads(line) for line in open(path, encoding="utf-8")]
    attacks = list(dict.fromkeys(r["attack"] for r in rows))
    modes = [m for m in (*MODES, "root-world-readable") if any(r["mode"] == m for r in rows)]
    cell = {(r["attack"], r["mode"]): r["outcome"] for r in rows}
    print("| attack | " + " | ".join(modes) + " |")
    print("|---|" + "---|" * len(modes))
    for a in attacks:
        print(f"| {a} | " + " | ".join(cell.get((a, m), "—") for m in modes) + " |")


if __name__ == "__main__":
    print_table(sys.argv[1])
