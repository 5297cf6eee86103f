"""Every Makefile target says what it does (`name: deps ## text`), so `make help` lists it."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest

from cgspec.paths import ROOT

RULE = re.compile(r"^([a-z][a-z0-9_-]*):(?!=)")


def _targets() -> dict[str, str]:
    out = {}
    for line in (ROOT / "Makefile").read_text(encoding="utf-8").splitlines():
        m = RULE.match(line)
        if m:
            out[m.group(1)] = line
    return out


def test_every_target_line_has_a_help_text():
    targets = _targets()
    assert "test" in targets and "help" in targets
    missing = [t for t, line in targets.items() if "## " not in line]
    assert not missing, f"targets without a `## text` comment: {missing}"


@pytest.mark.skipif(shutil.which("make") is None, reason="no make")
def test_make_help_lists_every_target():
    out = subprocess.run(["make", "-s", "-C", str(ROOT), "help"], capture_output=True, text=True,
                         check=True).stdout
    listed = {line.split()[1] for line in out.splitlines() if line.strip().startswith("make ")}
    assert listed == set(_targets())
