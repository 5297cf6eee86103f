// The wire layer (spec/numerics.md#numbers-in-json) and the protocol loop
// (spec/protocol.md).
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cgref/bump.h"
#include "cgref/errors.h"
#include "protocol.h"
#include "wire.h"
#include "testing.h"

using namespace cgref;
using namespace cgref::wire;

using namespace cgtest;

namespace {

TEST(Wire, Numbers) {
    EXPECT_TRUE(std::isnan(as_number("NaN", "x")));
    EXPECT_EQ(as_number("Infinity", "x"), std::numeric_limits<double>::infinity());
    EXPECT_EQ(as_number("-Infinity", "x"), -std::numeric_limits<double>::infinity());
    EXPECT_TRUE(same_bits(as_number(json::parse("5"), "x"), 5.0));
    EXPECT_TRUE(same_bits(as_number(json::parse("-0.0"), "x"), -0.0));
    EXPECT_TRUE(same_bits(as_number(json::parse("-7"), "x"), -7.0));
    // 2^64 + 1 is beyond uint64: nlohmann reads it as a double, correctly rounded.
    EXPECT_EQ(as_number(json::parse("18446744073709551617"), "x"), 18446744073709551616.0);
    for (const char *bad : {"true", "null", "\"nan\"", "\"inf\"", "\"5\"", "[5]", "{}"})
        EXPECT_EQ(error_code([&] { as_number(json::parse(bad), "x"); }), "invalid_argument")
            << bad;
}

TEST(Wire, Integers) {
    EXPECT_EQ(as_int(json::parse("5"), "n"), 5);
    EXPECT_EQ(as_int(json::parse("-9223372036854775808"), "n"), INT64_MIN);
    EXPECT_EQ(as_int(json::parse("9223372036854775807"), "n"), INT64_MAX);
    for (const char *bad : {"5.0", "1e3", "9223372036854775808", "\"5\"", "true", "null"})
        EXPECT_EQ(error_code([&] { as_int(json::parse(bad), "n"); }), "invalid_argument") << bad;
}

TEST(Wire, Shapes) {
    json args = json::parse(R"({"p": [1, 2], "w": {"xmin": 0, "ymin": 1, "xmax": 2, "ymax": 3,
                                "extra": "ignored"}, "q": [1, 2, 3], "bad_w": [0, 0, 1, 1],
                                "short_w": {"xmin": 0, "ymin": 0, "xmax": 1}})");
    Point2 p = point(args, "p");
    EXPECT_EQ(p.x, 1.0);
    EXPECT_EQ(p.y, 2.0);
    Window w = window(args, "w");
    EXPECT_EQ(w.xmin, 0.0);
    EXPECT_EQ(w.ymax, 3.0);
    EXPECT_EQ(vec3(args, "q").z, 3.0);
    EXPECT_EQ(error_code([&] { point(args, "q"); }), "invalid_argument");    // 3 numbers
    EXPECT_EQ(error_code([&] { vec3(args, "p"); }), "invalid_argument");     // 2 numbers
    EXPECT_EQ(error_code([&] { window(args, "bad_w"); }), "invalid_argument");
    EXPECT_EQ(error_code([&] { window(args, "short_w"); }), "invalid_argument");
    EXPECT_EQ(error_code([&] { point(args, "missing"); }), "invalid_argument");
    EXPECT_EQ(error_code([&] { point(json(nullptr), "p"); }), "invalid_argument");
    EXPECT_EQ(error_code([&] { point(json::array(), "p"); }), "invalid_argument");
    constexpr bump::Edge edges[] = {bump::Edge::Clamp, bump::Edge::Wrap};
    EXPECT_EQ(enumeration(json::parse(R"({"m": "wrap"})"), "m", edges), bump::Edge::Wrap);
    EXPECT_EQ(error_code([&] { enumeration(json::parse(R"({"m": "x"})"), "m", edges); }),
              "invalid_argument");
    EXPECT_EQ(error_code([&] { enumeration(json::parse(R"({"m": 1})"), "m", edges); }),
              "invalid_argument");
}

// nlohmann writes the shortest round-trip form; -0.0 keeps its sign and its fraction.
TEST(Wire, EncodingRoundTrips) {
    EXPECT_EQ(encode(-0.0).dump(), "-0.0");
    EXPECT_EQ(encode(0.1).dump(), "0.1");
    EXPECT_EQ(encode(10.0).dump(), "10.0");
    EXPECT_EQ(encode(5e-324).dump(), "5e-324");
    for (double d : {0.1, 1e300, 5e-324, -0.0, 0.0, 1.7976931348623157e308, -1.7e308,
                     2.2250738585072014e-308, 2.225073858507201e-308, 1.0 / 3, 123456789.125,
                     9007199254740993.0, 0.30000000000000004}) {
        std::string s = encode(d).dump();
        json back = json::parse(s);
        ASSERT_TRUE(back.is_number_float()) << s;
        EXPECT_TRUE(same_bits(back.get<double>(), d)) << s;
    }
    EXPECT_EQ(encode(std::numeric_limits<double>::quiet_NaN()), "NaN");
    EXPECT_EQ(encode(std::numeric_limits<double>::infinity()), "Infinity");
    EXPECT_EQ(encode(-std::numeric_limits<double>::infinity()), "-Infinity");
}

TEST(Wire, OpTableHasTheSevenClipOps) {
    // Only the clip.* entries: every other area adds its own (and tests them itself).
    std::vector<std::string> names;
    for (const auto &e : op_table())
        if (e.first.rfind("clip.", 0) == 0) names.push_back(e.first);
    EXPECT_EQ(names, (std::vector<std::string>{"clip.cohen_sutherland", "clip.cs_classify",
                                               "clip.lb_pq", "clip.lb_rule", "clip.liang_barsky",
                                               "clip.outcode", "clip.window_to_viewport"}));
}

TEST(Wire, ClipResultsEncodeAsTheCatalogueSays) {
    const OpTable &ops = op_table();
    json w = {{"xmin", 0}, {"ymin", 0}, {"xmax", 10}, {"ymax", 10}};
    json lb = ops.at("clip.liang_barsky")({{"p0", {-5, 5}}, {"p1", {15, 5}}, {"window", w}});
    EXPECT_EQ(lb.dump(), R"({"accepted":true,"p0":[0.0,5.0],"p1":[10.0,5.0],)"
                         R"("reject_boundary":null,"t0":0.25,"t0_boundary":"left",)"
                         R"("t1":0.75,"t1_boundary":"right"})");
    json cs = ops.at("clip.cohen_sutherland")({{"p0", {-5, 5}}, {"p1", {15, 5}}, {"window", w}});
    EXPECT_EQ(cs.dump(), R"({"accepted":true,"p0":[0.0,5.0],"p1":[10.0,5.0],"steps":[)"
                         R"({"boundary":"left","endpoint":"p0","point":[0.0,5.0]},)"
                         R"({"boundary":"right","endpoint":"p1","point":[10.0,5.0]}]})");
    json pq = ops.at("clip.lb_pq")({{"p0", {3, -2}}, {"p1", {3, 12}}, {"window", w}});
    EXPECT_EQ(pq.dump(), "[[-0.0,3.0],[0.0,7.0],[-14.0,-2.0],[14.0,12.0]]");
    EXPECT_EQ(ops.at("clip.lb_rule")({{"p", 0}, {"q", -1}}).dump(),
              R"({"action":"reject","t":null})");
    EXPECT_EQ(ops.at("clip.outcode")({{"point", {-1, 11}}, {"window", w}}).dump(), "9");
    EXPECT_EQ(ops.at("clip.cs_classify")({{"p0", {1, 1}}, {"p1", {2, 2}}, {"window", w}}).dump(),
              R"("accept")");
    EXPECT_EQ(ops.at("clip.window_to_viewport")(
                      {{"point", {5, 5}}, {"window", w}, {"viewport", w}})
                  .dump(),
              "[5.0,5.0]");
    EXPECT_EQ(error_code([&] { ops.at("clip.outcode")({{"point", {"NaN", 0}}, {"window", w}}); }),
              "invalid_argument");
    EXPECT_EQ(error_code([&] { ops.at("clip.lb_rule")({{"p", 1}}); }), "invalid_argument");
}

std::vector<json> run(const std::string &input) {
    std::istringstream in(input);
    std::ostringstream out;
    EXPECT_EQ(serve(in, out, op_table()), 0);
    std::vector<json> replies;
    std::istringstream lines(out.str());
    for (std::string line; std::getline(lines, line);) replies.push_back(json::parse(line));
    return replies;
}

TEST(Protocol, Session) {
    auto r = run(
        "{\"type\":\"hello\",\"protocol\":1}\n"
        "\n   \r\n"
        "{\"type\":\"call\",\"id\":7,\"op\":\"clip.outcode\",\"args\":{\"point\":[-1,11],"
        "\"window\":{\"xmin\":0,\"ymin\":0,\"xmax\":10,\"ymax\":10}}}\n"
        "{\"type\":\"call\",\"id\":8,\"op\":\"clip.nope\",\"args\":{}}\n"
        "{\"type\":\"call\",\"id\":9,\"op\":\"clip.lb_rule\",\"args\":{\"p\":\"NaN\",\"q\":1}}\r\n"
        "{\"type\":\"call\",\"id\":10,\"op\":\"clip.lb_rule\"}\n"
        "{\"type\":\"bye\"}\n"
        "{\"type\":\"call\",\"id\":11,\"op\":\"clip.outcode\",\"args\":{}}\n");
    ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(r[0]["type"], "hello");
    EXPECT_EQ(r[0]["protocol"], 1);
    EXPECT_EQ(r[0]["name"], "cgref-cpp");
    EXPECT_EQ(r[0]["language"], "cpp");
    EXPECT_EQ(r[0]["version"], "0.1.0");
    EXPECT_EQ(r[0]["ops"].size(), op_table().size());
    // Sorted, as the table is (bump.* sorts before clip.*).
    EXPECT_EQ(r[0]["ops"][0], op_table().begin()->first);
    EXPECT_EQ(r[1], json::parse(R"({"type":"result","id":7,"value":9})"));
    EXPECT_EQ(r[2], json::parse(R"({"type":"unsupported","id":8})"));
    EXPECT_EQ(r[3]["type"], "error");
    EXPECT_EQ(r[3]["id"], 9);
    EXPECT_EQ(r[3]["code"], "invalid_argument");
    EXPECT_TRUE(r[3]["message"].is_string());
    EXPECT_FALSE(r[3].contains("detail"));
    EXPECT_EQ(r[4]["code"], "invalid_argument");  // no args at all
}

TEST(Protocol, EndOfInputEndsTheSession) {
    auto r = run("{\"type\":\"hello\",\"protocol\":1}");  // no trailing newline, no bye
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0]["type"], "hello");
}

TEST(Protocol, RepliesKeepTheDocumentedKeyOrder) {
    std::istringstream in("{\"type\":\"call\",\"id\":1,\"op\":\"clip.lb_rule\","
                          "\"args\":{\"p\":-2,\"q\":-0.0}}\n");
    std::ostringstream out;
    serve(in, out, op_table());
    EXPECT_EQ(out.str(),
              "{\"type\":\"result\",\"id\":1,\"value\":{\"action\":\"no_change\",\"t\":0.0}}\n");
}

}  // namespace
