"""Where the suite lives: spec/, cases/ and CHANGELOG.md, in a checkout or inside the installed package.

From a clone (or an editable install) ROOT is the repository root. An installed wheel
(`make dist`) carries the same tree in cgspec/_data/ (spec/, cases/, CHANGELOG.md), so
relative paths, and with them the vector-set hash, are the same either way. CGSPEC_ROOT
overrides both.
"""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DATA = Path(__file__).resolve().parent / "_data"


def repo_root() -> Path:
    """CGSPEC_ROOT if set, else the data installed with the package, else the checkout (editable)."""
    env = os.environ.get("CGSPEC_ROOT")
    if env:
        return Path(env).resolve()
    if (PACKAGE_DATA / "spec" / "ops.json").is_file():
        return PACKAGE_DATA
    return Path(__file__).resolve().parents[2]


ROOT = repo_root()
SPEC = ROOT / "spec"
CASES = ROOT / "cases"
INSTALLED = ROOT == PACKAGE_DATA        # a wheel: no implementations to build, no generators' outputs


def cgref_path() -> Path:
    """The folder that holds the cgref package (the Python reference): impl-python/ in a checkout,
    site-packages when installed from the wheel."""
    checkout = ROOT / "impl-python"
    if (checkout / "cgref").is_dir():
        return checkout
    import cgref
    return Path(cgref.__file__).resolve().parents[1]
