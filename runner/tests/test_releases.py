"""Released vector ids: an expectation never changes silently (CHANGELOG.md, spec/releases/)."""

import json

import pytest

from cgspec.catalogue import catalogue
from cgspec.releases import changes, check, current, freeze, manifests

VERSION = catalogue().version


def test_the_repository_keeps_the_rule():
    """Every id of the last release is unchanged, or its change is in CHANGELOG.md."""
    assert manifests(), "no released manifest in spec/releases"
    assert check() == []


def test_the_catalogue_is_not_older_than_the_last_release():
    from cgspec.releases import version_key
    assert version_key(VERSION) >= version_key(manifests()[-1]["version"])


@pytest.fixture
def suite(tmp_path):
    cases = tmp_path / "cases"
    cases.mkdir()
    doc = {"op": "clip.lb_rule", "spec": "spec/clip.md#lb-rule", "notes": {}, "cases": [
        {"id": "a", "description": "one", "provenance": "hand", "args": {"p": -2.0, "q": 1.0},
         "expect": {"action": "no_change", "t": -0.5}},
        {"id": "b", "description": "two", "provenance": "hand", "args": {"p": 0.0, "q": -1.0},
         "expect": {"action": "reject", "t": None}}]}
    (cases / "lb.json").write_text(json.dumps(doc))
    releases = tmp_path / "releases"
    freeze(VERSION, cases, releases)
    changelog = tmp_path / "CHANGELOG.md"
    changelog.write_text(f"# Changelog\n\n## [Unreleased]\n\n### Changed\n\n## [{VERSION}]\n\n### Added\n")

    def edit(fn):
        d = json.loads((cases / "lb.json").read_text())
        fn(d["cases"])
        (cases / "lb.json").write_text(json.dumps(d))

    def problems():
        return check(cases, releases, changelog)

    return edit, problems, changelog, cases, releases


def test_wording_may_change_without_an_entry(suite):
    edit, problems, *_ = suite
    edit(lambda cs: cs[0].update(description="clearer", provenance="hand: worked on paper", flags=["x"]))
    assert problems() == []


def test_a_changed_expectation_needs_an_entry_in_a_newer_section(suite):
    edit, problems, changelog, *_ = suite
    edit(lambda cs: cs[0]["expect"].update(t=-0.25))
    assert problems() == [f"changed since {VERSION} without a CHANGELOG entry: a"]
    # listing it under the release it was frozen in does not count
    changelog.write_text(changelog.read_text() + "### Changed\n- `a`: t is -0.25\n")
    assert problems() != []
    changelog.write_text(changelog.read_text().replace("## [Unreleased]\n\n### Changed\n",
                                                       "## [Unreleased]\n\n### Changed\n- `a`: t fixed\n"))
    assert problems() == []


def test_changed_args_error_or_alternatives_count_as_changes(suite):
    edit, problems, *_ = suite
    edit(lambda cs: cs[1]["args"].update(q=-2.0))
    assert problems() == [f"changed since {VERSION} without a CHANGELOG entry: b"]
    edit(lambda cs: (cs[1]["args"].update(q=-1.0), cs[1].update(acceptable=[{"action": "reject", "t": 0.0}])))
    assert problems() == [f"changed since {VERSION} without a CHANGELOG entry: b"]


def test_a_removed_id_needs_an_entry_and_an_added_one_does_not(suite):
    edit, problems, changelog, cases, releases = suite
    edit(lambda cs: (cs.pop(1), cs.append({**cs[0], "id": "c"})))
    assert problems() == [f"removed since {VERSION} without a CHANGELOG entry: b"]
    ch = changes(manifests(releases)[-1], current(cases)[0])
    assert (ch.added, ch.changed, ch.removed) == (["c"], [], ["b"])
    changelog.write_text(changelog.read_text().replace("## [Unreleased]\n",
                                                       "## [Unreleased]\n\n### Removed\n- `b` duplicate\n"))
    assert problems() == []


def test_a_released_manifest_is_never_rewritten(suite):
    *_, cases, releases = suite
    with pytest.raises(ValueError, match="never rewritten"):
        freeze(VERSION, cases, releases)
    with pytest.raises(ValueError, match="set it to"):
        freeze("99.0.0", cases, releases)
