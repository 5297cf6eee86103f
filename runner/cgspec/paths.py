"""Where the suite lives: the repository root holds spec/, cases/ and the implementations."""

from __future__ import annotations

import os
from pathlib import Path


def repo_root() -> Path:
    """CGSPEC_ROOT if set, else the checkout this package was installed from (editable)."""
    env = os.environ.get("CGSPEC_ROOT")
    if env:
        return Path(env).resolve()
    return Path(__file__).resolve().parents[2]


ROOT = repo_root()
SPEC = ROOT / "spec"
CASES = ROOT / "cases"
