"""cgspec grade --batch on a Dask LocalCluster of two workers grades like the local batch."""

from __future__ import annotations

import csv

import pytest

from cgspec.cli import main as cgspec_main
from cgspec.grade import commands
from cgspec.grade.demo import BROKEN
from cgspec.paths import CASES

CLIP = CASES / "clip" / "cohen_sutherland.json"


def rows(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if not any(w in k for w in ("second", "time", "started", "date"))}
                for r in csv.DictReader(f)]


def test_batch_on_a_local_cluster_gives_the_same_grades(tmp_path):
    pytest.importorskip("dask.distributed")
    root = tmp_path / "submissions"
    for name, text in [("alice", BROKEN), ("bob", "this is not python"),
                       ("carol", BROKEN.replace("clip.CS_BOUNDARIES = ", "_ = "))]:
        (root / name).mkdir(parents=True)
        (root / name / "broken.py").write_text(text)
    py = commands.reference_python_command()
    # broken.py imports the reference, which the sandbox gets as a provided copy
    args = ["grade", str(root), "--batch", "--impl", f"s={py[0]} broken.py",
            "--provide", str(commands.reference_provides("python")[0]),
            "--cases", str(CLIP), "--format", "csv", "--quiet"]
    local, dask = tmp_path / "local.csv", tmp_path / "dask.csv"
    assert cgspec_main(args + ["--jobs", "2", "--output", str(local)]) in (0, 1)
    assert cgspec_main(args + ["--scheduler", "local:2", "--output", str(dask)]) in (0, 1)
    assert rows(local) == rows(dask)
    assert [r["submission"].rsplit("/", 1)[-1] for r in rows(dask)] == ["alice", "bob", "carol"]
    assert len({r["score"] for r in rows(dask)}) > 1         # the three submissions grade differently
