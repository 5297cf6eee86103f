"""`cgspec run --known-failures`: listed failures do not fail the run, stale and unknown entries are reported."""

import json
import xml.etree.ElementTree as ET

import pytest

from cgspec.cli import main
from cgspec.known_failures import load, parse

GOOD = ("kf/good", {"p": -2.0, "q": 1.0}, {"action": "no_change", "t": -0.5})
# the same arguments with an expectation the reference cannot meet: a failure to list
WRONG = ("kf/wrong", {"p": -2.0, "q": 1.0}, {"action": "replace_v0", "t": -0.5})


@pytest.fixture
def vectors(case_file):
    return case_file([GOOD, WRONG])


def run(vectors, tmp_path, *extra, fmt="json"):
    out = tmp_path / f"out.{fmt}"
    rc = main(["run", "--impl", "python", "--cases", str(vectors), "--quiet",
               "--format", fmt, "--output", str(out), *extra])
    return rc, out


def write(tmp_path, text, name="kf.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_without_a_list_the_failure_fails_the_run(vectors, tmp_path):
    assert run(vectors, tmp_path)[0] == 1


def test_a_listed_failure_does_not_fail_the_run_and_carries_its_reason(vectors, tmp_path, capsys):
    kf = write(tmp_path, '"kf/wrong" = "we always replace V0"\n')
    rc, out = run(vectors, tmp_path, "--known-failures", str(kf))
    assert rc == 0
    records = {r["id"]: r for r in json.loads(out.read_text())["records"]}
    assert records["kf/wrong"]["outcome"] == "fail"
    assert records["kf/wrong"]["known_failure"] == "we always replace V0"
    assert "known_failure" not in records["kf/good"]
    assert "1 listed vectors failed as expected" in capsys.readouterr().err


def test_junit_reports_a_known_failure_as_skipped_not_failed(vectors, tmp_path):
    kf = write(tmp_path, '"kf/wrong" = "we always replace V0"\n')
    rc, out = run(vectors, tmp_path, "--known-failures", str(kf), fmt="junit")
    assert rc == 0
    suite = ET.parse(out).getroot().find("testsuite")
    assert (suite.get("failures"), suite.get("skipped")) == ("0", "1")
    case = [tc for tc in suite.iter("testcase") if tc.get("name") == "kf/wrong"][0]
    skipped = case.find("skipped")
    assert skipped.get("type") == "known-failure" and "we always replace V0" in skipped.get("message")
    assert "replace_v0" in skipped.text          # the diff is still there to read


def test_junit_carries_the_versions(vectors, tmp_path):
    from cgspec.catalogue import catalogue
    from cgspec.cases import vector_set_hash
    rc, out = run(vectors, tmp_path, fmt="junit")
    props = {p.get("name"): p.get("value") for p in ET.parse(out).getroot().iter("property")}
    assert props["catalogue_version"] == catalogue().version
    assert props["vectors_sha256"] == vector_set_hash([vectors])
    assert props["level"] == "strict" and props["runner_version"]


def test_a_listed_vector_that_passes_is_stale_and_an_error_when_strict(vectors, tmp_path, capsys):
    kf = write(tmp_path, '"kf/wrong" = "replaces V0"\n"kf/good" = "used to fail"\n')
    assert run(vectors, tmp_path, "--known-failures", str(kf))[0] == 0
    assert "stale known failure: [python] kf/good now pass" in capsys.readouterr().err
    assert run(vectors, tmp_path, "--known-failures", str(kf), "--strict-known-failures")[0] == 1


def test_an_id_not_in_the_vector_set_is_unknown_and_an_error_when_strict(vectors, tmp_path, capsys):
    kf = write(tmp_path, '"kf/wrong" = "replaces V0"\n"kf/typo" = "no such vector"\n')
    assert run(vectors, tmp_path, "--known-failures", str(kf))[0] == 0
    assert "unknown known failure: kf/typo" in capsys.readouterr().err
    assert run(vectors, tmp_path, "--known-failures", str(kf), "--strict-known-failures")[0] == 1


def test_an_id_filtered_out_by_op_is_not_unknown(vectors, tmp_path, capsys):
    kf = write(tmp_path, '"kf/wrong" = "replaces V0"\n')
    rc, _ = run(vectors, tmp_path, "--known-failures", str(kf), "--strict-known-failures", "--op", "clip.lb_*")
    assert rc == 0
    assert "unknown" not in capsys.readouterr().err


def test_a_table_applies_only_to_its_implementation(vectors, tmp_path):
    other = write(tmp_path, '[someone-else]\n"kf/wrong" = "not ours"\n')
    assert run(vectors, tmp_path, "--known-failures", str(other))[0] == 1
    ours = write(tmp_path, '[python]\n"kf/wrong" = "ours"\n', "ours.toml")
    assert run(vectors, tmp_path, "--known-failures", str(ours))[0] == 0


def test_json_lists_work_like_toml(vectors, tmp_path):
    kf = write(tmp_path, json.dumps({"python": {"kf/wrong": "ours"}}), "kf.json")
    assert run(vectors, tmp_path, "--known-failures", str(kf))[0] == 0


def test_written_template_round_trips(vectors, tmp_path):
    target = tmp_path / "written.toml"
    assert run(vectors, tmp_path, "--write-known-failures", str(target))[0] == 1
    assert load(target).per_impl == {"python": {"kf/wrong": "TODO: fail"}}
    assert run(vectors, tmp_path, "--known-failures", str(target), "--strict-known-failures")[0] == 0


@pytest.mark.parametrize("text", ['"kf/wrong" = ""\n', '"kf/wrong" = 3\n', '[python]\n"kf/wrong" = 3\n', 'not toml ='])
def test_a_bad_list_is_a_usage_error(vectors, tmp_path, text):
    kf = write(tmp_path, text)
    assert run(vectors, tmp_path, "--known-failures", str(kf))[0] == 2


def test_parse_keeps_everywhere_and_per_impl_apart():
    kf = parse({"a": "x", "mine": {"b": "y"}})
    assert kf.for_impl("mine") == {"a": "x", "b": "y"}
    assert kf.for_impl("other") == {"a": "x"}
