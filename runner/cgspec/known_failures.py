"""Known-failure lists: vector ids expected to fail for an implementation, each with a reason.

The idea of toml-test's `-skip` and test262's expectations files: a port that does not yet
handle some cases lists them, so its run stays green while everything else must pass, and
the list shrinks as the port improves. A listed vector that passes is *stale* (the list
should lose it); with --strict-known-failures a stale or unknown entry fails the run.

The file is TOML (or JSON of the same shape):

    # applies to every implementation in the run
    "lb-rule/entering-t-negative" = "we clamp t to [0, 1] before the table"

    # applies only to the implementation labelled `mine` (--impl mine=...)
    [mine]
    "cs/touch-corner-bottom-left" = "touching segments are dropped"
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

try:
    import tomllib
except ModuleNotFoundError:         # Python 3.10
    import tomli as tomllib  # type: ignore[no-redef]

from .run import CaseResult, ImplRun


@dataclass(frozen=True)
class KnownFailures:
    everywhere: dict[str, str]                  # id -> reason, for every implementation
    per_impl: dict[str, dict[str, str]]         # label -> id -> reason
    source: str = ""

    def for_impl(self, label: str) -> dict[str, str]:
        return {**self.everywhere, **self.per_impl.get(label, {})}

    def all_ids(self) -> set[str]:
        return set(self.everywhere).union(*self.per_impl.values())


def parse(doc: dict, source: str = "") -> KnownFailures:
    everywhere: dict[str, str] = {}
    per_impl: dict[str, dict[str, str]] = {}
    for key, value in doc.items():
        if isinstance(value, str):
            everywhere[key] = _reason(value, key, source)
        elif isinstance(value, dict):
            per_impl[key] = {}
            for cid, reason in value.items():
                if not isinstance(reason, str):
                    raise ValueError(f"{source}: [{key}] {cid!r}: the reason must be a string")
                per_impl[key][cid] = _reason(reason, cid, source)
        else:
            raise ValueError(f"{source}: {key!r}: expected a reason (string) or a table of id = reason")
    return KnownFailures(everywhere, per_impl, source)


def _reason(reason: str, cid: str, source: str) -> str:
    if not reason.strip():
        raise ValueError(f"{source}: {cid!r}: give a reason, not an empty string")
    return reason


def load(path: Path | str) -> KnownFailures:
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    try:
        doc = json.loads(text) if path.suffix == ".json" else tomllib.loads(text)
    except (ValueError, tomllib.TOMLDecodeError) as e:
        raise ValueError(f"known-failures file {path}: {e}") from None
    return parse(doc, str(path))


@dataclass
class Verdict:
    """What the list did to one run."""
    known: list[CaseResult] = field(default_factory=list)        # listed and failing: expected
    stale: list[CaseResult] = field(default_factory=list)        # listed and passing: drop from the list
    unknown: list[tuple[str, str]] = field(default_factory=list)  # (label or '*', id) not in the vector set

    def problems(self, strict: bool) -> bool:
        return strict and bool(self.stale or self.unknown)

    def lines(self) -> list[str]:
        out = []
        if self.known:
            out.append(f"known failures: {len(self.known)} listed vectors failed as expected")
        for r in self.stale:
            out.append(f"stale known failure: [{r.impl}] {r.case.id} now {r.outcome}: remove it from the list")
        for label, cid in self.unknown:
            where = "" if label == "*" else f"[{label}] "
            out.append(f"unknown known failure: {where}{cid} is not a vector id in this vector set")
        return out


def apply(kf: KnownFailures, runs: Iterable[ImplRun], all_ids: set[str]) -> Verdict:
    """Mark listed failing results (CaseResult.known_failure = reason); find stale and unknown entries.

    all_ids: every id in the loaded vector files (before --op selection), so an entry for a
    vector that was only filtered out is not called unknown."""
    v = Verdict()
    runs = list(runs)
    for run in runs:
        listed = kf.for_impl(run.impl.label)
        for r in run.results:
            reason = listed.get(r.case.id)
            if reason is None:
                continue
            if r.passed:
                v.stale.append(r)
            else:
                r.known_failure = reason
                v.known.append(r)
    labels = {run.impl.label for run in runs}
    v.unknown += [("*", cid) for cid in sorted(set(kf.everywhere) - all_ids)]
    for label, ids in sorted(kf.per_impl.items()):
        if label in labels:
            v.unknown += [(label, cid) for cid in sorted(set(ids) - all_ids)]
    return v


def template(results: Iterable[CaseResult]) -> str:
    """A known-failures file listing every non-passing result, reasons to be filled in."""
    lines = ["# cgspec known failures: vector id = \"why it fails\" (cgspec run --known-failures FILE)"]
    by_impl: dict[str, list[CaseResult]] = {}
    for r in results:
        if not r.passed:
            by_impl.setdefault(r.impl, []).append(r)
    for label, rs in by_impl.items():
        lines += ["", f"[{json.dumps(label)}]"]
        lines += [f"{json.dumps(r.case.id)} = {json.dumps('TODO: ' + r.outcome)}" for r in rs]
    return "\n".join(lines) + "\n"
