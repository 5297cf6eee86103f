// The test harness's comparators (spec/numerics.md#comparators), on the comparator
// vectors every implementation of them shares (spec/comparators.json) and on a few
// properties of the double comparison itself.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "compare.h"

using cgtest::json;

namespace {

TEST(Compare, UlpDistance) {
    EXPECT_EQ(cgtest::ulp_distance(0.0, -0.0), 0u);
    EXPECT_EQ(cgtest::ulp_distance(1.0, std::nextafter(1.0, 2.0)), 1u);
    EXPECT_EQ(cgtest::ulp_distance(-5e-324, 5e-324), 2u);
    EXPECT_EQ(cgtest::ulp_distance(-1.0, 1.0), 2 * cgtest::ulp_distance(0.0, 1.0));
}

TEST(Compare, ExactIsBitwise) {
    EXPECT_FALSE(cgtest::compare_double(0.0, -0.0, "exact"));
    EXPECT_TRUE(cgtest::compare_double(-0.0, -0.0, "exact"));
    EXPECT_TRUE(cgtest::compare_double(-0.0, 0.0, "ulps:0"));
    EXPECT_TRUE(cgtest::compare_double(1.0, std::nextafter(1.0, 0.0), "ulps:1"));
    EXPECT_FALSE(cgtest::compare_double(1.0, std::nextafter(1.0, 0.0), "ulps:0"));
    EXPECT_TRUE(cgtest::compare_double(1.0, 1.0 + 1e-10, "absrel:1e-9:1e-9"));
    double inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(cgtest::compare_double(inf, inf, "ulps:4"));
}

cgtest::Catalogue small_catalogue() {
    cgtest::Catalogue cat;
    cat.defaults = {{"strict", "exact"}, {"tolerant", "absrel:1e-9:1e-9"}};
    return cat;
}

TEST(Compare, SubsetRuleAndTypes) {
    json type = json::parse(R"({"type": "object", "fields": {
        "accepted": {"type": "bool"},
        "t": {"type": "number", "nullable": true},
        "n": {"type": "int"},
        "p": {"type": "point", "compare": {"strict": "ulps:1"}}}})");
    auto cat = small_catalogue();
    json got = json::parse(R"({"accepted": true, "t": 5.0, "n": 3, "p": [1.0, -0.0]})");
    // Only the keys given are compared; an integer where a number is declared is a double.
    EXPECT_TRUE(cgtest::compare_result(json::parse(R"({"accepted": true})"), got, type, cat).empty());
    EXPECT_TRUE(cgtest::compare_result(json::parse(R"({"t": 5})"), got, type, cat).empty());
    // The inherited ulps:1 on p: +-0 are 0 apart; exact elsewhere.
    EXPECT_TRUE(cgtest::compare_result(json::parse(R"({"p": [1.0, 0.0]})"), got, type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json::parse(R"({"t": -5.0})"), got, type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json::parse(R"({"t": null})"), got, type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json::parse(R"({"n": 3.0})"), got, type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json::parse(R"({"p": [1.0]})"), got, type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json::parse(R"({"q": 1})"), got, type, cat).empty());
    json exact_type = {{"type", "number"}};
    EXPECT_FALSE(cgtest::compare_result(json(0.0), json(-0.0), exact_type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json(0.0), json("NaN"), exact_type, cat).empty());
}

TEST(Compare, SubsetRuleAtEveryDepth) {
    json type = json::parse(R"({"type": "array", "items": {"type": "object", "fields": {
        "a": {"type": "string"}, "b": {"type": "number"}}}})");
    auto cat = small_catalogue();
    json got = json::parse(R"([{"a": "x", "b": 1.5}, {"a": "y", "b": 2.5}])");
    EXPECT_TRUE(cgtest::compare_result(json::parse(R"([{"a": "x"}, {"b": 2.5}])"), got, type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json::parse(R"([{"a": "x"}])"), got, type, cat).empty());
    EXPECT_FALSE(cgtest::compare_result(json::parse(R"([{"a": "x"}, {"a": "z"}])"), got, type, cat).empty());
}

// spec/comparators.json: the runner's compare.py and the Rust copy pass the same file.
TEST(Compare, SharedComparatorVectors) {
    std::ifstream in(std::filesystem::path(CGSPEC_ROOT) / "spec" / "comparators.json");
    ASSERT_TRUE(in) << "cannot read spec/comparators.json";
    const json doc = json::parse(in);
    cgtest::Catalogue cat;
    cat.defaults = doc.at("defaults");
    size_t checked = 0;
    for (const json &c : doc.at("cases")) {
        const std::string level = c.at("level").get<std::string>();
        auto diffs = cgtest::compare_result(c.at("want"), c.at("got"), c.at("type"), cat, level);
        EXPECT_EQ(diffs.empty(), c.at("pass").get<bool>())
            << c.at("id").get<std::string>() << ": " << c.at("description").get<std::string>()
            << (diffs.empty() ? std::string() : " first diff: " + diffs.front());
        ++checked;
    }
    EXPECT_GT(checked, 50u);
}

}  // namespace
