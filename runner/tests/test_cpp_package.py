"""The C++ package: `cmake --install`, then find_package(cgref) from a tiny consumer project
(impl-cpp/cmake/consumer) whose GoogleTest tests are the vectors (cgspec/gtest.h).

Needs the C++ build (make build-cpp); `make test-cpp-package` runs it."""

import os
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


OUTCODE_NO_VALIDATION = '''json clip_outcode(const Point& point, const Window& window) {
    int code = 0;
    if (point[1] > window.ymax) code |= 8;
    else if (point[1] < window.ymin) code |= 4;
    if (point[0] > window.xmax) code |= 2;
    else if (point[0] < window.xmin) code |= 1;
    return code;
}'''


@pytest.mark.skipif(not os.environ.get("CGSPEC_SLOW"), reason="builds a C++ kit with GoogleTest (make test-cpp-kit)")
def test_the_cpp_kit_runs_the_vectors_as_gtests(consumer):
    """The starter kit's tests/vectors.cpp: stubs skipped; a student's outcode that forgets to
    validate passes the geometry and fails exactly the bad-input vectors, with the diff."""
    from cgspec.grade.scaffold import scaffold
    prefix, _, elsewhere = consumer
    kit = scaffold("cpp", elsewhere / "kit")
    ops = (kit / "src" / "ops.cpp").read_text()
    stub = 'json clip_outcode(const Point& point, const Window& window) {\n    throw Unsupported("clip.outcode");\n}'
    assert stub in ops
    (kit / "src" / "ops.cpp").write_text(ops.replace(stub, OUTCODE_NO_VALIDATION))
    build = elsewhere / "kit-build"
    sh("cmake", "-S", kit, "-B", build, "-G", "Ninja", f"-DCMAKE_PREFIX_PATH={prefix}")
    sh("cmake", "--build", build, "-j2")
    n_all = len(load_cases(case_files()))
    listed = sh(build / "student-vectors", "--gtest_list_tests", cwd=elsewhere).stdout
    assert listed.count("\n  ") == n_all                     # one test per vector of every op
    r = sh(build / "student-vectors", "--gtest_filter=*outcode__*", ok=(1,), cwd=elsewhere)
    passed = int(re.search(r"\[  PASSED  \] (\d+) tests?", r.stdout).group(1))
    failed = int(re.search(r"\[  FAILED  \] (\d+) tests?, listed below", r.stdout).group(1))
    # the driver itself rejects missing and mistyped arguments; NaN, infinite and inverted
    # windows reach the function, which does not check them
    bad_input = {c.id.replace("-", "_").replace("/", "__") for c in outcode_vectors() if "expect_error" in c.data}
    failing = set(re.findall(r"\[  FAILED  \] Cgspec/Vectors\.Vector/(\S+), where", r.stdout))
    assert len(failing) == failed > 0 and failing <= bad_input and passed + failed == len(outcode_vectors())
    assert "expected error: invalid_argument" in r.stdout
    r = sh(build / "student-vectors", "--gtest_filter=*lb_rule__*", cwd=elsewhere)
    assert re.search(r"\[  SKIPPED \] \d+ tests?", r.stdout)   # still a stub
    assert sh("ctest", "--test-dir", build, "-N").stdout.count("Test #") == 1
