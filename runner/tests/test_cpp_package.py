"""The C++ package: `cmake --install`, then find_package(cgref) from a tiny consumer project
(impl-cpp/cmake/consumer) whose GoogleTest tests are the vectors (cgspec/gtest.h).

Needs the C++ build (make build-cpp); `make test-cpp-package` runs it."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from cgspec.cases import case_files, load_cases
from cgspec.paths import ROOT

BUILD = ROOT / "build" / "cpp"
CONSUMER = ROOT / "impl-cpp" / "cmake" / "consumer"

pytestmark = pytest.mark.skipif(not (BUILD / "CMakeCache.txt").exists() or not shutil.which("cmake"),
                                reason="the C++ build is not configured (make build-cpp)")


def sh(*cmd, ok=(0,), **kw):
    r = subprocess.run([str(c) for c in cmd], text=True, capture_output=True, timeout=900, **kw)
    assert r.returncode in ok, f"{cmd} -> {r.returncode}\n{r.stdout[:3000]}\n{r.stderr[-3000:]}"
    return r


@pytest.fixture(scope="module")
def consumer(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("cpp")
    prefix, build = tmp / "prefix", tmp / "build"
    sh("cmake", "--build", BUILD, "-j2", "--target", "cgref", "cgref_vectors")
    sh("cmake", "--install", BUILD, "--prefix", prefix)
    sh("cmake", "-S", CONSUMER, "-B", build, "-G", "Ninja", f"-DCMAKE_PREFIX_PATH={prefix}")
    sh("cmake", "--build", build, "-j2")
    return prefix, build, tmp      # tmp: a folder with no spec/ in it, to run the binaries from


def outcode_vectors():
    return [c for c in load_cases(case_files()) if c.op == "clip.outcode"]


def test_the_install_carries_the_catalogue_and_every_vector(consumer):
    prefix, _, _ = consumer
    data = prefix / "share" / "cgspec"
    assert (data / "spec" / "ops.json").is_file()
    shipped = sorted(p.relative_to(data / "cases") for p in (data / "cases").rglob("*.json"))
    assert shipped == sorted(p.relative_to(ROOT / "cases") for p in case_files())
    assert (prefix / "lib" / "cmake" / "cgref" / "cgrefConfigVersion.cmake").is_file()


def test_a_right_function_passes_one_test_per_vector(consumer):
    _, build, elsewhere = consumer
    r = sh(build / "outcode_right", cwd=elsewhere)
    n = len(outcode_vectors())
    assert f"[  PASSED  ] {n} tests." in r.stdout
    assert "Vectors/Outcode.Vector/outcode__" in sh(build / "outcode_right", "--gtest_list_tests").stdout \
        or "outcode__" in sh(build / "outcode_right", "--gtest_list_tests").stdout


def test_a_wrong_function_fails_with_the_runners_diff(consumer):
    _, build, elsewhere = consumer
    r = sh(build / "outcode_wrong", ok=(1,), cwd=elsewhere)
    failed = int(re.search(r"\[  FAILED  \] (\d+) tests?, listed below", r.stdout).group(1))
    assert 0 < failed < len(outcode_vectors())
    assert "(clip.outcode): fail" in r.stdout and "spec: spec/clip.md#outcode" in r.stdout
    assert re.search(r"expected: 1\ngot: 2\n", r.stdout) or re.search(r"expected: 2\ngot: 1\n", r.stdout)


def test_ctest_lists_each_vector(consumer):
    _, build, elsewhere = consumer
    r = sh("ctest", "--test-dir", build, "-N")
    assert f"Total Tests: {2 * len(outcode_vectors())}" in r.stdout
    one = outcode_vectors()[0].id.replace("-", "_").replace("/", "__")
    sh("ctest", "--test-dir", build, "-R", f"outcode_right.*{one}$|Outcode.Vector/{one}$", "--output-on-failure")
