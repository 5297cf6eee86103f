"""cgspec fuzz sharded: the same shards give the same merged report in this process, over a
process pool, and on a Dask LocalCluster of two workers."""

from __future__ import annotations

import pytest

from cgspec.fuzz import merge, run_shards, shards_for

IMPLS = ["python", "rust"]
OPS = ["clip.outcode", "clip.lb_rule"]


def summary(results):
    return [(f.op, f.nonfinite, f.examples, f.drawn, f.compared, f.results, f.problem, f.seeds) for f in results]


@pytest.fixture(scope="module")
def shards():
    from cgspec.impls import BUILT
    if not BUILT["rust"].exists():
        pytest.skip("the rust driver is not built")
    return shards_for(OPS, IMPLS, 400, 0, "strict", 5.0, seed_ranges=2)


@pytest.fixture(scope="module")
def in_process(shards):
    return summary(merge(shards, run_shards(shards, workers=1)))


def test_shards_cover_each_op_and_seed_range(shards):
    assert len(shards) == len(OPS) * 2 * 2
    assert len({(s.op, s.nonfinite, s.seed) for s in shards}) == len(shards)


def test_a_process_pool_gives_the_same_report(shards, in_process):
    assert summary(merge(shards, run_shards(shards, workers=2))) == in_process
    assert all(r[2] > 0 for r in in_process)


def test_a_dask_local_cluster_of_two_workers_gives_the_same_report(shards, in_process):
    pytest.importorskip("dask.distributed")
    assert summary(merge(shards, run_shards(shards, scheduler="local:2"))) == in_process
