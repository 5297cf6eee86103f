"""peers/run.py without the peer libraries: the projection of the vectors, the summary, and the
adapters' protocol loop (peers/protocol.py) through the runner with a stand-in library."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "peers"))
import run as peers  # noqa: E402

STAND_IN = '''
import sys
sys.path.insert(0, {peers!r})
from clip_common import CLIP_OPS, result, segment
from protocol import PeerError, serve
from cgref import clip
from cgref.errors import CgError

def lb(args):
    (x0, y0), (x1, y1), w = segment(args)
    try:
        r = clip.liang_barsky((x0, y0), (x1, y1), clip.Window(*w))
    except CgError as e:
        raise PeerError(e.code, str(e))
    return result(r.p0, r.p1) if r.accepted else result()

sys.exit(serve("stand-in", "0", {{"clip.liang_barsky": lb}}))
'''


def test_projection_keeps_ids_and_args_and_cuts_expectations(tmp_path):
    files = peers.write_cases("x", {"clip.liang_barsky": ("accepted", "p0", "p1"), "ppm.decode": ("width",)}, tmp_path)
    assert sorted(f.name for f in files) == ["clip.liang_barsky.json", "ppm.decode.json"]
    orig = json.loads((ROOT / "cases" / "clip" / "liang_barsky.json").read_text())
    cut = json.loads((tmp_path / "clip.liang_barsky.json").read_text())
    assert [c["id"] for c in cut["cases"]] == [c["id"] for c in orig["cases"]]
    for o, c in zip(orig["cases"], cut["cases"]):
        assert c["args"] == o["args"]
        if "expect" in o and isinstance(o["expect"], dict):
            assert c["expect"] == {k: o["expect"][k] for k in ("accepted", "p0", "p1") if k in o["expect"]}
        assert c.get("expect_error") == o.get("expect_error")
    ppm = json.loads((tmp_path / "ppm.decode.json").read_text())
    assert not any("expect_detail" in c for c in ppm["cases"])
    assert any("expect_error" in c for c in ppm["cases"])


def run_peer(adapter, cases, out):
    cmd = [str(Path(sys.executable).with_name("cgspec")), "run", "--impl", f"peer={sys.executable} {adapter}",
           "--cases", str(cases), "--level", "tolerant", "--format", "json", "--output", str(out), "--quiet"]
    subprocess.run(cmd, check=False)
    return json.loads(out.read_text())["records"]


def test_a_stand_in_peer_passes_and_a_wrong_one_fails(tmp_path):
    cases = tmp_path / "cases"
    peers.write_cases("x", {"clip.liang_barsky": ("accepted", "p0", "p1")}, cases)
    adapter = tmp_path / "stand_in.py"
    adapter.write_text(STAND_IN.format(peers=str(ROOT / "peers")))
    recs = run_peer(adapter, cases, tmp_path / "r.json")
    outcomes = {r["outcome"] for r in recs}
    assert outcomes <= {"pass", "acceptable"}, outcomes        # the reference, judged on {accepted, p0, p1}
    wrong = tmp_path / "wrong.py"        # drops segments that only touch the window (as Shapely does)
    wrong.write_text(STAND_IN.format(peers=str(ROOT / "peers")).replace(
        "return result(r.p0, r.p1) if r.accepted else result()",
        "return result(r.p0, r.p1) if r.accepted and r.p0 != r.p1 else result()"))
    bad = run_peer(wrong, cases, tmp_path / "w.json")
    failed = [r["id"] for r in bad if r["outcome"] == "fail"]
    assert failed and all(r["outcome"] in ("pass", "acceptable", "fail") for r in bad)
    assert any("touch" in i for i in failed)


def test_the_summary_groups_failures_by_note():
    header = {"implementations": [{"hello": {"version": "9.9"}}]}
    along = next(c for c in json.loads((ROOT / "cases" / "clip" / "liang_barsky.json").read_text())["cases"]
                 if "along-edge" in c.get("flags", ()))
    recs = [
        {"id": along["id"], "op": "clip.liang_barsky", "outcome": "fail",
         "expect": {"accepted": True}, "got": {"accepted": False}},
        {"id": "lb/inside", "op": "clip.liang_barsky", "outcome": "pass", "expect": {"accepted": True}, "got": {}},
        {"id": "lb/nan-p0-x", "op": "clip.liang_barsky", "outcome": "unsupported", "expect_error": "invalid_argument"},
    ]
    text = peers.summarize({"shapely": {"header": header, "records": recs}})
    assert "| shapely | `clip.liang_barsky` | 3 | 1 | 1 | 1 |" in text
    assert "Version: 9.9." in text
    assert "### shapely · `clip.liang_barsky`: 1 of 3 passed, 1 unsupported" in text
    row = next(line for line in text.splitlines() if line.startswith("| **along-edge**"))
    assert "another result" in row and along["id"] in row
