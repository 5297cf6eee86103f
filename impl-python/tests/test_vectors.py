"""Every shared vector whose op cgref implements, run in-process through the wire layer.

Results are compared with the runner's comparators (cgspec.compare; the C++ and Rust tests carry copies)
at the strict level, exactly as `cgspec run` would compare them over the protocol.
"""

from __future__ import annotations

import pytest

from cgref.errors import CgError
from cgref.wire import OPS, call
from cgspec.cases import case_files, load_cases
from cgspec.catalogue import catalogue
from cgspec.compare import compare

CASES = [c for c in load_cases(case_files()) if c.op in OPS]


def test_there_are_vectors_to_run():
    assert len(CASES) > 0


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_vector(case):
    data = case.data
    if "expect_error" in data:
        with pytest.raises(CgError) as err:
            call(case.op, case.args)
        assert err.value.code == data["expect_error"], err.value.message
        if "expect_detail" in data:
            assert err.value.detail == data["expect_detail"]
        return
    got = call(case.op, case.args)
    diffs = compare(data["expect"], got, catalogue().ops[case.op].result, "strict")
    assert not diffs, "\n".join(f"{d.path}: want {d.want!r} got {d.got!r} ({d.reason})" for d in diffs)
