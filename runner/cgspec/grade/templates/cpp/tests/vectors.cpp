// Every vector as a GoogleTest test of your functions in src/ops.cpp: `ctest --test-dir build`
// or `./build/student-vectors --gtest_filter='*lb_rule*'`. Do not edit.
//
// Built when cgref is installed (find_package(cgref): cgspec/gtest.h and the vectors), e.g.
// cmake -S . -B build -DCMAKE_PREFIX_PATH=<cgref's install prefix>. Each test is named by its
// vector id; a failure shows the runner's diff. Ops still throwing Unsupported are skipped.
#include <cgspec/gtest.h>

// The driver's decoding and op table, in this file; its protocol loop is not needed here.
#define main cgspec_student_driver_main
#include "../src/driver.cpp"
#undef main

namespace {

cgspec::json call(const std::string &op, const cgspec::json &args) {
    try {
        return dispatch(op, args);
    } catch (const BadArgument &e) {  // the driver answers these invalid_argument
        throw cgspec::SpecError("invalid_argument", e.what());
    } catch (const SpecError &e) {
        throw cgspec::SpecError(e.code, e.what(),
                                e.detail.empty() ? std::nullopt : std::optional<std::string>(e.detail));
    }
}

std::vector<cgspec::Vector> all_vectors() {
    std::vector<cgspec::Vector> out;
    for (const char *op : OPS) {
        std::vector<cgspec::Vector> v = cgspec::load_vectors(op);
        out.insert(out.end(), v.begin(), v.end());
    }
    return out;
}

class Vectors : public testing::TestWithParam<cgspec::Vector> {};

TEST_P(Vectors, Vector) {
    const cgspec::Vector &v = GetParam();
    if (is_stub(v.op)) GTEST_SKIP() << v.op << " is not written yet (src/ops.cpp throws Unsupported)";
    const std::string failure = cgspec::check(v, [&](const cgspec::json &a) { return call(v.op, a); });
    if (!failure.empty()) ADD_FAILURE() << failure;
}

INSTANTIATE_TEST_SUITE_P(Cgspec, Vectors, testing::ValuesIn(all_vectors()), cgspec::test_name);

}  // namespace
