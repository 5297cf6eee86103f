"""`cgspec autograder`: a Gradescope autograder zip (spec/grading.md#gradescope-autograder).

The zip holds, at its root, the two scripts Gradescope runs — `setup.sh` once when the image
is built (with the network: it installs Python, the kit's toolchain, cgspec and fetches the
kit's dependencies for offline builds) and `run_autograder` for each submission — and the
folder `cgspec/` with the runner, the spec, the vectors, the rubric and the starter kit.
`run_autograder` builds and grades the submission in cgspec's sandbox and always leaves a
`/autograder/results/results.json`.
"""

from __future__ import annotations

import io
import shlex
import stat
import zipfile
from pathlib import Path
from typing import Optional, Sequence

from ..cases import case_files
from ..paths import ROOT
from .rubric import default_rubric, load as load_rubric, to_toml
from .scaffold import KITS, files as kit_files

# offline builds in the sandbox: setup.sh fetches the kit's dependencies into /opt/cgspec (readable
# by everyone), the build copies them into the sandbox's HOME first
OFFLINE_BUILD = {
    "python": None,
    "cpp": KITS["cpp"].build,
    "rust": 'cp -r /opt/cgspec/cargo "$HOME/.cargo" && CARGO_HOME="$HOME/.cargo" cargo build --release --offline --quiet',
    "java": ('mkdir -p "$HOME/.m2" && cp -r /opt/cgspec/m2 "$HOME/.m2/repository" && '
             'MAVEN_OPTS="-Xmx768m -XX:+UseSerialGC -XX:ReservedCodeCacheSize=128m -XX:CompressedClassSpaceSize=128m" '
             'mvn -o -q -B -Dmaven.repo.local="$HOME/.m2/repository" package'),
}
PREFETCH = {
    "python": "",
    "cpp": "",
    "rust": ('(cd "$SRC/kit" && CARGO_HOME=/opt/cgspec/cargo cargo fetch --quiet)\n'
             'chmod -R a+rX /opt/cgspec'),
    "java": ('(cd "$SRC/kit" && mvn -q -B -Dmaven.repo.local=/opt/cgspec/m2 package dependency:go-offline)\n'
             'chmod -R a+rX /opt/cgspec'),
}

# Gradescope's limit is 10 minutes by default: the whole grading gets a budget under it, so
# results.json is always written in time (a watchdog writes "time limit reached" if need be).
BUDGET = 540

SETUP = """#!/usr/bin/env bash
# Gradescope runs this once, as root, with the network, when it builds the autograder image
# (Ubuntu 22.04 with Python 3.10, or 24.04 with 3.12). Written by `cgspec autograder --lang {lang}`.
# CGSPEC_AUTOGRADER_ROOT (default /autograder), CGSPEC_PYTHON and CGSPEC_SKIP_APT=1 let a test lay
# it out elsewhere.
set -euo pipefail
AG="${{CGSPEC_AUTOGRADER_ROOT:-/autograder}}"
SRC="$AG/source/cgspec"
if [ "${{CGSPEC_SKIP_APT:-}}" != 1 ]; then
  apt-get update -qq
  # bubblewrap: the sandbox's namespaces (spec/grading.md#layers)
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3 python3-venv util-linux bubblewrap {apt}
fi
"${{CGSPEC_PYTHON:-python3}}" -m venv "$AG/source/.venv"
# the runner's own version ranges (runner/pyproject.toml), not CI's lock file: the pins need a
# newer Python than some images have
"$AG/source/.venv/bin/pip" install -q --disable-pip-version-check "$SRC/runner"
mkdir -p /opt/cgspec
{prefetch}
# the vectors, the rubric and the runner are the grader's alone: where the sandbox has no mount
# namespace its uid must not read them
chmod -R go-rwx "$AG/source"
# the install works: the runner's version, and its grading commands on the zip's spec (as
# run_autograder reads it; `cgspec --version` would want the public vectors, which a zip of
# private ones does not carry)
"$AG/source/.venv/bin/python" -c 'import cgspec; print("cgspec runner", cgspec.__version__)'
CGSPEC_ROOT="$SRC" "$AG/source/.venv/bin/cgspec" grade --help >/dev/null
"""

RUN = """#!/usr/bin/env bash
# Gradescope runs this for each submission (in /autograder/submission), as root. cgspec builds
# and runs the program in its sandbox and writes results.json within the time budget; should
# cgspec itself fail, a could-not-run result is written here, so the student always sees why.
# Written by `cgspec autograder --lang {lang}`.
set -uo pipefail
AG="${{CGSPEC_AUTOGRADER_ROOT:-${{AUTOGRADER:-/autograder}}}}"
SRC="$AG/source/cgspec"
CGSPEC="${{CGSPEC:-$AG/source/.venv/bin/cgspec}}"
export CGSPEC_ROOT="$SRC"
RESULTS="$AG/results/results.json"
mkdir -p "$AG/results"
chmod 700 "$AG/results"
chmod -R go-rwx "$AG/source" 2>/dev/null
rm -f "$RESULTS"
"$CGSPEC" grade "$AG/submission" --impl {impl} {build} --rubric "$SRC/rubric.toml" {cases} \\
  --format gradescope --output "$RESULTS" --time-budget {budget} {extra}
status=$?
if [ ! -s "$RESULTS" ]; then
  cat > "$RESULTS" <<JSON
{{"score": 0, "output": "cgspec could not grade this submission (exit status $status); please tell the course staff.",
 "output_format": "text", "stdout_visibility": "hidden",
 "tests": [{{"name": "could not run: the grader failed (exit status $status)", "number": "0", "score": 0, "max_score": 0,
            "status": "failed", "visibility": "visible", "tags": ["could-not-run"], "output_format": "text",
            "output": "The autograder itself failed before it could write a report (exit status $status)."}}]}}
JSON
fi
exit 0
"""


def _add(z: zipfile.ZipFile, arc: str, data: bytes, executable: bool = False) -> None:
    info = zipfile.ZipInfo(arc, date_time=(2020, 1, 1, 0, 0, 0))
    info.external_attr = ((0o755 if executable else 0o644) | stat.S_IFREG) << 16
    info.compress_type = zipfile.ZIP_DEFLATED
    z.writestr(info, data)


def _add_tree(z: zipfile.ZipFile, src: Path, arc: str, skip: Sequence[str] = ()) -> None:
    for p in sorted(src.rglob("*")):
        rel = p.relative_to(src)
        if any(part in skip or part == "__pycache__" or part.endswith(".egg-info") for part in rel.parts):
            continue
        if p.is_file():
            _add(z, f"{arc}/{rel.as_posix()}", p.read_bytes())


def write_autograder(out: Path, lang: str, command: Optional[str] = None, build: Optional[str] = None,
                     rubric: Optional[str] = None, cases: Sequence[str] = (), grade_args: str = "") -> Path:
    kit = KITS[lang]
    command = command or kit.command
    build = build if build is not None else OFFLINE_BUILD[lang]
    r = load_rubric(rubric) if rubric else default_rubric()
    rubric_text = Path(rubric).read_text() if rubric and rubric.endswith(".toml") else to_toml(r)
    if rubric and not rubric.endswith(".toml"):
        rubric_text = to_toml(r)
    vector_files = case_files(cases)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        case_args = []
        if cases:
            for n, f in enumerate(vector_files):
                arc = f"cgspec/vectors/{n:03d}-{f.name}"
                _add(z, arc, f.read_bytes())
            case_args = ['--cases "$SRC/vectors"']
        else:
            _add_tree(z, ROOT / "cases", "cgspec/cases")
        _add_tree(z, ROOT / "runner", "cgspec/runner", skip=("tests", "build"))
        _add_tree(z, ROOT / "spec", "cgspec/spec")
        for rel, text in kit_files(lang).items():
            _add(z, f"cgspec/kit/{rel}", text.encode())
        _add(z, "cgspec/rubric.toml", rubric_text.encode())
        setup = SETUP.format(lang=lang, apt=" ".join(kit.apt), prefetch=PREFETCH[lang] or "true")
        run = RUN.format(lang=lang, impl=shlex.quote(f"student={command}"),
                         build=f"--build {shlex.quote(build)}" if build else "",
                         cases=" ".join(case_args), budget=BUDGET, extra=grade_args)
        _add(z, "setup.sh", setup.encode(), executable=True)
        _add(z, "run_autograder", run.encode(), executable=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(buf.getvalue())
    return out
