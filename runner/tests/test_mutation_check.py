"""The mutation harness's test command kills a planted bug and passes the reference."""

from __future__ import annotations

import shutil
from pathlib import Path

from cgspec.mutation import check
from cgspec.paths import ROOT


def _tree(tmp_path: Path, edit=None) -> str:
    shutil.copytree(ROOT / "impl-python" / "cgref", tmp_path / "cgref", ignore=shutil.ignore_patterns("__pycache__"))
    if edit:
        p = tmp_path / "cgref" / "clip.py"
        p.write_text(edit(p.read_text()))
    return str(tmp_path)


def test_check_passes_the_reference(tmp_path):
    assert check(_tree(tmp_path), ["clip.lb_rule"]) == 0


def test_check_kills_a_flipped_comparison(tmp_path):
    # the rules table's entering test `t > t0` becomes `t >= t0`: t = 0 would replace V0
    tree = _tree(tmp_path, lambda s: s.replace("        if t > t0:\n", "        if t >= t0:\n", 1))
    assert check(tree, ["clip.lb_rule"]) == 1
