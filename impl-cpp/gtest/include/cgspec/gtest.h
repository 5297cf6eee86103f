#pragma once
// The cgspec vectors as GoogleTest tests: one value-parameterised test per vector of an op,
// named by its id, for your own C++ function.
//
//   #include <cgspec/gtest.h>
//   nlohmann::json my_outcode(const nlohmann::json &args);   // args as the vector files hold them
//   CGSPEC_VECTOR_TESTS(Outcode, "clip.outcode", my_outcode);
//
// Link cgref::vectors (find_package(cgref); it brings GTest and nlohmann_json) and
// GTest::gtest_main. Your function gets the vector's `args` object and returns the result as
// JSON; numbers may be the strings "NaN", "Infinity", "-Infinity" both ways (cgspec::number,
// cgspec::number_json). Throw cgspec::SpecError(code, message[, detail]) for the spec's errors;
// a nlohmann::json::exception thrown while reading a missing or mistyped argument is taken as
// invalid_argument, which is what a driver answers for those. Results are compared with the
// catalogue's comparators (strict by default; $CGSPEC_LEVEL=tolerant). The vectors come from
// $CGSPEC_DATA (a folder with spec/ and cases/), else from where cgref was installed.

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace cgspec {

using json = nlohmann::json;

class SpecError : public std::runtime_error {
  public:
    SpecError(std::string code, const std::string &message = "",
              std::optional<std::string> detail = std::nullopt)
        : std::runtime_error(message.empty() ? code : message), code(std::move(code)),
          detail(std::move(detail)) {}
    std::string code;
    std::optional<std::string> detail;
};

struct Vector {
    std::string op, id, description, file, spec;
    json data;  // the case object: args, expect or expect_error (+ expect_detail), acceptable, flags
    const json &args() const { return data.at("args"); }
};

using Fn = std::function<json(const json &args)>;

// $CGSPEC_DATA, else the data folder this package was built or installed with. These helpers
// are static (one copy per translation unit): CGSPEC_DATA_DIR is the using project's
// definition, and an inline function shared with the library's own copy would break that.
static inline std::filesystem::path data_dir() {
    if (const char *env = std::getenv("CGSPEC_DATA"); env && *env) return env;
#ifdef CGSPEC_DATA_DIR
    return CGSPEC_DATA_DIR;
#else
    return ".";
#endif
}

// Every vector of one op (exact name), in file order; throws if there are none.
std::vector<Vector> load_vectors(const std::string &op, const std::filesystem::path &data);
static inline std::vector<Vector> load_vectors(const std::string &op) { return load_vectors(op, data_dir()); }

// The failure text (the runner's: id, spec anchor, args, expected, got, each differing field),
// empty if the vector passes. level: "strict" or "tolerant".
std::string check(const Vector &v, const Fn &fn, const std::string &level,
                  const std::filesystem::path &data);
// Level from $CGSPEC_LEVEL (default strict), data from data_dir().
static inline std::string check(const Vector &v, const Fn &fn) {
    const char *level = std::getenv("CGSPEC_LEVEL");
    return check(v, fn, level && *level ? level : "strict", data_dir());
}

// A JSON number or "NaN" / "Infinity" / "-Infinity" as a double; else SpecError invalid_argument.
double number(const json &v);
// A double as JSON: non-finite values as those strings.
json number_json(double d);

// The vector id as a GoogleTest name: letters and digits kept, '-' -> '_', '/' -> "__", others _xHH.
std::string gtest_name(const std::string &id);
inline std::string test_name(const testing::TestParamInfo<Vector> &info) { return gtest_name(info.param.id); }
inline void PrintTo(const Vector &v, std::ostream *os) { *os << v.id; }

}  // namespace cgspec

// Defines the test suite SUITE: one test per vector of OP, each calling FN (a cgspec::Fn).
#define CGSPEC_VECTOR_TESTS(SUITE, OP, FN)                                                  \
    class SUITE : public ::testing::TestWithParam<::cgspec::Vector> {};                     \
    TEST_P(SUITE, Vector) {                                                                 \
        const std::string failure_ = ::cgspec::check(GetParam(), (FN));                     \
        if (!failure_.empty()) ADD_FAILURE() << failure_;                                   \
    }                                                                                       \
    INSTANTIATE_TEST_SUITE_P(Vectors, SUITE, ::testing::ValuesIn(::cgspec::load_vectors(OP)), \
                             ::cgspec::test_name)
