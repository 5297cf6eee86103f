// The shared vectors (spec/cases.md), run in-process through the wire layer and
// compared at the strict level with the catalogue's comparators.
//
// Every *.json under $CGSPEC_CASES (a file or a folder; default <repo>/cases) is one
// parameterised test. Cases of ops this implementation lacks are skipped and counted.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cgref/errors.h"
#include "compare.h"
#include "wire.h"

namespace fs = std::filesystem;
using cgtest::json;

namespace {

fs::path repo_root() { return fs::path(CGSPEC_ROOT); }

fs::path cases_path() {
    const char *env = std::getenv("CGSPEC_CASES");
    return env && *env ? fs::path(env) : repo_root() / "cases";
}

// Every vector file, sorted, so test names and order are stable.
std::vector<fs::path> vector_files() {
    std::vector<fs::path> files;
    fs::path root = cases_path();
    std::error_code ec;
    if (fs::is_regular_file(root, ec)) return {root};
    if (!fs::is_directory(root, ec)) return files;
    for (const auto &e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

json read_json(const fs::path &p) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error("cannot read " + p.string());
    return json::parse(in);
}

const cgtest::Catalogue &catalogue() {
    static const cgtest::Catalogue cat = cgtest::load_catalogue(repo_root() / "spec");
    return cat;
}

// What a call answered: a result (encoded and read back, so the JSON encoding is
// tested too) or a CgError.
struct Outcome {
    bool ok = false;
    json value;
    std::string code, message;
    std::optional<std::string> detail;
    std::string describe() const {
        if (ok) return "result " + value.dump();
        return "error " + code + (detail ? " (" + *detail + ")" : "") + ": " + message;
    }
};

Outcome call(const cgref::wire::OpFn &fn, const json &args) {
    Outcome o;
    try {
        o.value = json::parse(fn(args).dump());
        o.ok = true;
    } catch (const cgref::CgError &e) {
        o.code = e.code;
        o.message = e.what();
        o.detail = e.detail;
    }
    return o;
}

// The failures of one case, empty if it passes.
std::vector<std::string> check_case(const json &c, const cgref::wire::OpFn &fn,
                                    const json &result_type) {
    Outcome got = call(fn, c.value("args", json::object()));
    if (c.contains("expect_error")) {
        std::string code = c["expect_error"].get<std::string>();
        std::optional<std::string> detail;
        if (c.contains("expect_detail")) detail = c["expect_detail"].get<std::string>();
        if (got.ok || got.code != code || (detail && got.detail != detail))
            return {"expected error " + code + (detail ? " (" + *detail + ")" : "") + ", got " +
                    got.describe()};
        return {};
    }
    if (!c.contains("expect")) return {"the case has neither expect nor expect_error"};
    if (!got.ok) return {"expected " + c["expect"].dump() + ", got " + got.describe()};
    std::vector<std::string> diffs =
        cgtest::compare_result(c["expect"], got.value, result_type, catalogue(), "strict");
    if (!diffs.empty())
        diffs.insert(diffs.begin(),
                     "expected " + c["expect"].dump() + "\n  got      " + got.value.dump());
    return diffs;
}

std::string test_name(const testing::TestParamInfo<fs::path> &info) {
    std::string rel = fs::relative(info.param, cases_path()).generic_string();
    if (rel.empty() || rel == ".") rel = info.param.filename().generic_string();
    std::string name;
    for (char ch : rel) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    return name;  // stable: the file's path; gtest reports a clash, should one arise
}

class VectorFile : public testing::TestWithParam<fs::path> {};

TEST_P(VectorFile, Strict) {
    const json file = read_json(GetParam());
    const std::string op = file.at("op").get<std::string>();
    const json &cases = file.at("cases");
    const auto &ops = cgref::wire::op_table();
    auto fn = ops.find(op);
    if (fn == ops.end())
        GTEST_SKIP() << op << " is not implemented: " << cases.size() << " cases skipped";
    auto entry = catalogue().ops.find(op);
    ASSERT_NE(entry, catalogue().ops.end()) << op << " is not in the op catalogue";
    const json &result_type = entry->second.at("result");

    size_t failed = 0;
    for (const json &c : cases) {
        std::vector<std::string> diffs = check_case(c, fn->second, result_type);
        if (diffs.empty()) continue;
        ++failed;
        std::string msg = c.value("id", "(no id)") + ":";
        for (const std::string &d : diffs) msg += "\n  " + d;
        ADD_FAILURE() << msg;
    }
    std::cout << GetParam().generic_string() << ": " << op << ", " << cases.size() << " cases, "
              << cases.size() - failed << " passed, " << failed << " failed\n";
}

INSTANTIATE_TEST_SUITE_P(Cases, VectorFile, testing::ValuesIn(vector_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(VectorFile);

// Counts the whole suite, and fails when there is nothing to run.
TEST(Vectors, Summary) {
    std::vector<fs::path> files = vector_files();
    ASSERT_FALSE(files.empty()) << "no vector files under " << cases_path();
    const auto &ops = cgref::wire::op_table();
    size_t run = 0, skipped = 0;
    std::set<std::string> missing;
    for (const fs::path &p : files) {
        json file = read_json(p);
        size_t n = file.at("cases").size();
        std::string op = file.at("op").get<std::string>();
        if (ops.count(op)) {
            run += n;
        } else {
            skipped += n;
            missing.insert(op);
        }
    }
    std::cout << files.size() << " vector files under " << cases_path().generic_string()
              << ": " << run << " cases run, " << skipped << " skipped (op not implemented";
    for (const std::string &op : missing) std::cout << " " << op;
    std::cout << ")\n";
}

}  // namespace
