"""Every vector as a pytest test of your functions in ops.py, in-process: run `pytest` here.

Needs cgspec installed (its pytest plugin, cgspec.pytest); each test is named by its vector
id, and a failure shows the runner's diff. Ops you have not written yet (still raising
Unsupported) are skipped. `pytest --cgspec-impl 'mine=python3 driver.py'` runs the same
vectors through driver.py and the protocol, as the grader does.
"""

import pytest

cgspec_pytest = pytest.importorskip("cgspec.pytest", reason="pip install cgspec to run the vectors")

import driver  # noqa: E402  (the op table: op -> (your function, argument types))
from cgtypes import Unsupported  # noqa: E402

VECTORS = [v for op in driver.OPS for v in cgspec_pytest.load_vectors(op)]


@pytest.mark.parametrize("vector", VECTORS, ids=[v.id for v in VECTORS])
def test_vector(vector):
    fn = driver.OPS[vector.op][0]

    def call(*args):
        try:
            return fn(*args)
        except Unsupported:
            pytest.skip(f"{vector.op} is not written yet (ops.py raises Unsupported)")
    vector.check(call)
