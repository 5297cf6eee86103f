"""Properties run through the protocol against every built reference implementation, or the
implementations named in CGSPEC_IMPLS (comma-separated NAME or LABEL=COMMAND).

CGSPEC_PROFILE selects the hypothesis profile: `ci` (default: bounded and deterministic,
for `make test`) or `long` (for `make fuzz`).
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

from cgspec.client import Client
from cgspec.impls import available_references, parse_impl
from cgspec.session import Settings

_QUIET = [HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large]
settings.register_profile("ci", max_examples=2000, derandomize=True, deadline=None, database=None,
                          suppress_health_check=_QUIET)
settings.register_profile("long", max_examples=10_000, deadline=None, suppress_health_check=_QUIET)
settings.load_profile(os.environ.get("CGSPEC_PROFILE", "ci"))


def _impls():
    names = os.environ.get("CGSPEC_IMPLS")
    return [parse_impl(n) for n in names.split(",")] if names else available_references()


IMPLS = _impls()


@pytest.fixture(scope="module", params=IMPLS, ids=[i.label for i in IMPLS])
def impl(request):
    """A protocol client of one implementation, kept for the whole module."""
    with Client(request.param, Settings(timeout=10)) as c:
        yield c


def pytest_terminal_summary(terminalreporter):
    from batched import CHECKED
    if CHECKED:
        terminalreporter.write_line(
            f"properties: {sum(CHECKED.values())} inputs over {len(CHECKED)} properties x implementations "
            f"(fewest {min(CHECKED.values())}: {min(CHECKED, key=CHECKED.get)}; "
            f"profile: {settings.default.max_examples} examples per property and implementation)")
