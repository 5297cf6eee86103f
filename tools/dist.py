"""`make dist`: one wheel with the runner, the Python reference and the whole suite.

Stages build/dist/stage/ — runner/ (its pyproject, with the license files and README its
symlinks point to), cgref/ from impl-python/, and cgspec/_data/ holding spec/, cases/ and
CHANGELOG.md exactly as in the repository (so cgspec.paths finds them and the vector-set
hash is the repository's) — and builds a pure-Python wheel from it into dist/.

    python tools/dist.py [--out dist]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", ".pytest_cache")


def runner_ignore(folder: str, names: list[str]) -> set[str]:
    """The runner's own tests stay in the repository; everything else of runner/ ships."""
    return IGNORE(folder, names) | ({"tests"} if Path(folder) == ROOT / "runner" else set())


def stage(target: Path) -> Path:
    if target.exists():
        shutil.rmtree(target)
    # symlinks=False copies what runner/LICENSE, runner/README.md … point to
    shutil.copytree(ROOT / "runner", target, symlinks=False, ignore=runner_ignore)
    shutil.copytree(ROOT / "impl-python" / "cgref", target / "cgref", ignore=IGNORE)
    data = target / "cgspec" / "_data"
    shutil.copytree(ROOT / "spec", data / "spec", ignore=IGNORE)
    shutil.copytree(ROOT / "cases", data / "cases", ignore=IGNORE)
    shutil.copy2(ROOT / "CHANGELOG.md", data / "CHANGELOG.md")
    return target


def build(out: Path) -> Path:
    src = stage(ROOT / "build" / "dist" / "stage")
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("cgspec-*.whl"):
        old.unlink()
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--disable-pip-version-check", "--no-deps",
                    "--wheel-dir", str(out), str(src)], check=True)
    wheel = next(out.glob("cgspec-*.whl"))
    check(wheel)
    return wheel


def check(wheel: Path) -> None:
    """The wheel holds every vector file, the catalogue, the schemas, the spec and cgref."""
    names = set(zipfile.ZipFile(wheel).namelist())
    wanted = ["cgspec/_data/spec/" + str(p.relative_to(ROOT / "spec")) for p in (ROOT / "spec").rglob("*") if p.is_file()]
    wanted += ["cgspec/_data/cases/" + str(p.relative_to(ROOT / "cases")) for p in (ROOT / "cases").rglob("*.json")]
    wanted += ["cgspec/_data/CHANGELOG.md", "cgspec/cli.py", "cgref/driver.py", "cgref/clip.py"]
    missing = sorted(w for w in wanted if w not in names)
    if missing:
        raise SystemExit(f"{wheel.name} lacks {len(missing)} files, e.g. {missing[:5]}")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", default=str(ROOT / "dist"))
    wheel = build(Path(p.parse_args().out))
    n = len(zipfile.ZipFile(wheel).namelist())
    print(f"{wheel.relative_to(ROOT) if wheel.is_relative_to(ROOT) else wheel}: "
          f"{wheel.stat().st_size / 1e6:.2f} MB compressed, {n} files")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
