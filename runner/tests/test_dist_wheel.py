"""The wheel alone works: installed into fresh venvs (Python 3.10 and 3.13) and used from an empty folder.

Runs only when CGSPEC_WHEEL names the wheel (`make test-dist` builds it and sets it);
installing needs the package index (or pip's cache) for jsonschema, rich and hypothesis.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from cgspec.cases import case_files, vector_set_hash
from cgspec.catalogue import catalogue

WHEEL = os.environ.get("CGSPEC_WHEEL")
PYENV = Path(os.environ.get("PYENV_ROOT", "/root/.pyenv")) / "versions"
PYTHONS = {v: next(iter(sorted(PYENV.glob(f"{v}.*/bin/python3"))), None) for v in ("3.10", "3.13")}

pytestmark = pytest.mark.skipif(not WHEEL, reason="set CGSPEC_WHEEL to a built wheel (make test-dist)")

BROKEN = '''import sys
from cgref import clip
from cgref.driver import main
clip.CS_BOUNDARIES = (("top", clip.TOP), ("bottom", clip.BOTTOM), ("left", clip.LEFT), ("right", clip.RIGHT))
sys.exit(main())
'''


@pytest.fixture(scope="module", params=sorted(PYTHONS))
def env(request, tmp_path_factory):
    python = PYTHONS[request.param]
    if python is None:
        pytest.skip(f"no Python {request.param} under {PYENV}")
    root = tmp_path_factory.mktemp(f"py{request.param}")
    venv = root / "venv"
    subprocess.run([str(python), "-m", "venv", str(venv)], check=True)
    subprocess.run([str(venv / "bin" / "pip"), "install", "-q", "--disable-pip-version-check",
                    str(Path(WHEEL).resolve()), "pytest"], check=True)
    empty = root / "empty"
    empty.mkdir()
    clean = {k: v for k, v in os.environ.items() if not k.startswith(("CGSPEC", "PYTHON", "VIRTUAL_ENV"))}
    clean["PATH"] = f"{venv / 'bin'}:{clean.get('PATH', '/usr/bin:/bin')}"

    def run(*args, ok=(0,), cwd=empty, extra_env=None):
        r = subprocess.run(list(args), cwd=cwd, env={**clean, **(extra_env or {})}, text=True,
                           capture_output=True, timeout=600)
        assert r.returncode in ok, f"{args} -> {r.returncode}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
        return r
    run.venv, run.empty, run.python = venv, empty, str(venv / "bin" / "python")
    return run


def test_the_data_comes_from_the_package_not_a_clone(env):
    r = env(env.python, "-c", "import cgspec.paths as p; print(p.INSTALLED, p.ROOT)")
    installed, root = r.stdout.split()
    assert installed == "True" and root.startswith(str(env.venv))


def test_version_names_the_repositorys_vector_set(env):
    out = env("cgspec", "--version").stdout
    assert f"catalogue {catalogue().version}" in out
    assert vector_set_hash(case_files()) in out          # every vector file shipped, byte for byte


def test_validate_finds_the_schemas(env):
    assert "ok:" in env("cgspec", "validate").stdout


def test_run_the_python_reference(env):
    out = env("cgspec", "run", "--impl", "python", "--op", "clip.*", "--quiet").stdout
    assert "all passed" in out and "clip.liang_barsky" in out


def test_run_my_program_and_see_its_diffs(env):
    (env.empty / "mine.py").write_text(BROKEN)
    r = env("cgspec", "run", "--impl", "mine=python3 mine.py", "--op", "clip.cohen_sutherland",
            "--format", "junit", "--output", "mine.xml", ok=(1,))
    assert "NOT all passed" in r.stdout and "clip.cohen_sutherland" in r.stdout
    assert "<failure" in (env.empty / "mine.xml").read_text()
    good = env("cgspec", "run", "--impl", f"mine={env.python} -m cgref.driver", "--op", "ppm.*", "--quiet")
    assert "all passed" in good.stdout


def test_scaffold_grade_report(env):
    env("cgspec", "scaffold", "--lang", "python", "kit")
    assert (env.empty / "kit" / "driver.py").is_file()
    env("cgspec", "grade", "kit", "--impl", "student=python3 driver.py", "--op", "clip.*",
        "--format", "json", "--output", "grade.json", "--quiet")
    grade = json.loads((env.empty / "grade.json").read_text())["grade"]
    assert grade["max_score"] > 0 and grade["score"] == 0       # the stubs answer unsupported
    env("cgspec", "report", "grade.json", "-o", "report.html")
    assert "clip." in (env.empty / "report.html").read_text()


SOLVED_LB_RULE = """
from cgref import clip as _clip
from cgref.errors import CgError as _CgError

def clip_lb_rule(p, q):
    try:
        return _clip.lb_rule(p, q)
    except _CgError as e:
        raise SpecError(e.code, str(e)) from None
"""


def test_pytest_plugin_from_the_wheel(env):
    from cgspec.cases import load_cases
    n = sum(1 for c in load_cases(case_files()) if c.op == "clip.lb_rule")
    r = env("pytest", "-q", "-p", "no:cacheprovider", "--cgspec-impl", "python", "--cgspec-op", "clip.lb_rule")
    assert f"{n} passed" in r.stdout
    env("cgspec", "scaffold", "--lang", "python", "pykit")
    r = env("pytest", "-q", "-p", "no:cacheprovider", "pykit", "-k", "lb-rule")
    assert f"{n} skipped" in r.stdout                       # stubs: Unsupported
    with open(env.empty / "pykit" / "ops.py", "a") as f:
        f.write(SOLVED_LB_RULE)
    r = env("pytest", "-q", "-p", "no:cacheprovider", "pykit", "-k", "lb-rule")
    assert " passed" in r.stdout and "failed" not in r.stdout


def test_cargo_test_on_the_wheels_data(env):
    """cgspec data-dir gives the Rust harness (impl-rust/cgspec-vectors) the installed vectors."""
    import shutil
    from cgspec.paths import ROOT
    if not shutil.which("cargo"):
        pytest.skip("no cargo")
    data = env("cgspec", "data-dir").stdout.strip()
    assert data.startswith(str(env.venv))
    r = env("cargo", "test", "--release", "--quiet", "--manifest-path", str(ROOT / "impl-rust" / "Cargo.toml"),
            "-p", "cgspec-vectors", "--test", "harness", cwd=ROOT, extra_env={"CGSPEC_DATA": data})
    # the same count as the repository's vectors, read from the wheel's copy
    from cgspec.cases import load_cases
    n = sum(1 for c in load_cases(case_files()) if c.op == "clip.outcode")
    assert f"{n} passed" in r.stdout
    # and it is the wheel's copy it read: with no data there, the harness stops
    env("cargo", "test", "--release", "--quiet", "--manifest-path", str(ROOT / "impl-rust" / "Cargo.toml"),
        "-p", "cgspec-vectors", "--test", "harness", cwd=ROOT, extra_env={"CGSPEC_DATA": str(env.empty)}, ok=(101,))
