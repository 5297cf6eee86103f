"""Released vector sets: a released id's expectation never changes silently.

A release freezes spec/releases/VERSION.json: the digest of every vector's expectation (its
op, args and expected outcome: expect, expect_error, expect_detail, acceptable). Descriptions,
notes and provenance may be improved freely; an expectation may not. After a release, an id
whose expectation changed, or that was removed, must be listed (in backticks) under a newer
section of CHANGELOG.md (`## [Unreleased]` or `## [x.y.z]`), in `### Changed` or `### Removed`;
otherwise a changed expectation gets a new id. `check` enforces this (runner/tests/test_releases.py).

    python -m cgspec.releases changes          # ids added / changed / removed since the last release
    python -m cgspec.releases check            # exit 1 if an id changed or vanished unlisted
    python -m cgspec.releases freeze 0.2.0     # at release time: write spec/releases/0.2.0.json
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

from .cases import Case, case_files, load_cases, vector_set_hash
from .catalogue import catalogue
from .paths import CASES, ROOT, SPEC

RELEASES = SPEC / "releases"
CHANGELOG = ROOT / "CHANGELOG.md"
EXPECTATION_KEYS = ("args", "expect", "expect_error", "expect_detail", "acceptable")


def digest(case: Case) -> str:
    """What a vector promises: op, args and expected outcome, canonically serialized."""
    doc = {"op": case.op, **{k: case.data[k] for k in EXPECTATION_KEYS if k in case.data}}
    text = json.dumps(doc, sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def current(cases_dir: Path = CASES) -> tuple[dict[str, str], str]:
    files = case_files([cases_dir])
    return {c.id: digest(c) for c in load_cases(files)}, vector_set_hash(files)


def version_key(v: str) -> tuple[int, ...]:
    return tuple(int(x) for x in re.findall(r"\d+", v))


def manifests(releases: Path = RELEASES) -> list[dict]:
    docs = [json.loads(p.read_text(encoding="utf-8")) for p in releases.glob("*.json")]
    return sorted(docs, key=lambda d: version_key(d["version"]))


@dataclass
class Changes:
    since: str
    added: list[str]
    changed: list[str]
    removed: list[str]


def changes(manifest: dict, now: dict[str, str]) -> Changes:
    old = manifest["ids"]
    return Changes(manifest["version"],
                   sorted(set(now) - set(old)),
                   sorted(i for i in set(now) & set(old) if now[i] != old[i]),
                   sorted(set(old) - set(now)))


_SECTION = re.compile(r"^##\s+\[?([^\]\s]+)\]?")
_KIND = re.compile(r"^###\s+(\w+)")


def changelog_entries(text: str) -> dict[str, dict[str, set[str]]]:
    """version (or 'Unreleased') -> kind ('added', 'changed', 'removed') -> ids in backticks."""
    out: dict[str, dict[str, set[str]]] = {}
    version, kind = None, None
    for line in text.splitlines():
        if m := _SECTION.match(line):
            version, kind = m.group(1), None
            out.setdefault(version, {})
        elif (m := _KIND.match(line)) and version is not None:
            kind = m.group(1).lower()
        elif version is not None and kind is not None:
            out[version].setdefault(kind, set()).update(re.findall(r"`([^`\s]+)`", line))
    return out


def unlisted(ch: Changes, changelog: str) -> list[str]:
    """Changed or removed ids no CHANGELOG section newer than the release mentions."""
    listed: dict[str, set[str]] = {"changed": set(), "removed": set()}
    for version, kinds in changelog_entries(changelog).items():
        if version.lower() == "unreleased" or version_key(version) > version_key(ch.since):
            for kind in listed:
                listed[kind] |= kinds.get(kind, set())
    return ([f"changed since {ch.since} without a CHANGELOG entry: {i}" for i in ch.changed
             if i not in listed["changed"]] +
            [f"removed since {ch.since} without a CHANGELOG entry: {i}" for i in ch.removed
             if i not in listed["removed"]])


def check(cases_dir: Path = CASES, releases: Path = RELEASES, changelog: Path = CHANGELOG) -> list[str]:
    docs = manifests(releases)
    if not docs:
        return []
    now, _ = current(cases_dir)
    return unlisted(changes(docs[-1], now), changelog.read_text(encoding="utf-8"))


def freeze(version: str, cases_dir: Path = CASES, releases: Path = RELEASES, force: bool = False) -> Path:
    if catalogue().version != version:
        raise ValueError(f"spec/ops.json says version {catalogue().version}; set it to {version} first")
    target = releases / f"{version}.json"
    if target.exists() and not force:
        raise ValueError(f"{target} exists: a released manifest is never rewritten")
    now, sha = current(cases_dir)
    releases.mkdir(parents=True, exist_ok=True)
    doc = {"version": version, "vectors_sha256": sha, "ids": dict(sorted(now.items()))}
    target.write_text(json.dumps(doc, indent=0, separators=(",", ":")) + "\n", encoding="utf-8")
    return target


def _print_changes(ch: Optional[Changes], out=sys.stdout) -> None:
    if ch is None:
        print("no release yet: every vector is new", file=out)
        return
    print(f"since {ch.since}:", file=out)
    for kind in ("added", "changed", "removed"):
        ids: list[str] = getattr(ch, kind)
        print(f"### {kind.capitalize()} ({len(ids)})", file=out)
        for i in ids:
            print(f"- `{i}`", file=out)


def main(argv: Optional[list[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cgspec.releases", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    sub.add_parser("changes", help="ids added, changed, removed since the last release")
    sub.add_parser("check", help="fail if a released id changed or vanished without a CHANGELOG entry")
    f = sub.add_parser("freeze", help="write spec/releases/VERSION.json")
    f.add_argument("version")
    f.add_argument("--force", action="store_true", help="rewrite an existing manifest (only before publishing)")
    a = p.parse_args(argv)
    if a.cmd == "changes":
        docs = manifests()
        _print_changes(changes(docs[-1], current()[0]) if docs else None)
        return 0
    if a.cmd == "check":
        problems = check()
        for line in problems:
            print(line)
        print(f"{len(problems)} problems" if problems else "ok: every released expectation unchanged or listed")
        return 1 if problems else 0
    print(f"wrote {freeze(a.version, force=a.force)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
