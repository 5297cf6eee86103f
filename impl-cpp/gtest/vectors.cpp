// cgspec/gtest.h: loading an op's vectors and judging a function's answer to one.
// The comparators are the C++ reference tests' own (tests/compare.cpp), not a second copy.
#include "cgspec/gtest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>

#include "compare.h"

namespace fs = std::filesystem;

namespace cgspec {
namespace {

json read_json(const fs::path &p) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error("cgspec: cannot read " + p.string());
    return json::parse(in);
}

const cgtest::Catalogue &catalogue(const fs::path &data) {
    static std::mutex m;
    static std::map<fs::path, cgtest::Catalogue> cache;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(data);
    if (it == cache.end()) it = cache.emplace(data, cgtest::load_catalogue(data / "spec")).first;
    return it->second;
}

std::string compact(const json &v, size_t limit = 2000) {
    std::string s = v.dump();
    return s.size() <= limit ? s : s.substr(0, limit) + "... (" + std::to_string(s.size()) + " chars)";
}

struct Reply {
    bool ok = false;
    json value;
    std::string code, message;
    std::optional<std::string> detail;
};

Reply call(const Fn &fn, const json &args) {
    Reply r;
    try {
        r.value = json::parse(fn(args).dump());  // read back, as a driver's reply would be
        r.ok = true;
    } catch (const SpecError &e) {
        r.code = e.code;
        r.message = e.what();
        r.detail = e.detail;
    } catch (const json::exception &e) {  // reading a missing or mistyped argument
        r.code = "invalid_argument";
        r.message = e.what();
    }
    return r;
}

// Every test process loads its op's vectors at start-up (gtest_discover_tests runs one per
// vector), so files whose leading "op" names another op are not parsed in full.
bool may_hold(const fs::path &p, const std::string &op) {
    std::ifstream in(p);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
    static const std::regex lead(R"re(^\s*\{\s*"op"\s*:\s*"([^"\\]*)")re");
    std::smatch m;
    return !std::regex_search(head, m, lead) || m[1] == op;
}

}  // namespace

std::vector<Vector> load_vectors(const std::string &op, const fs::path &data) {
    std::vector<fs::path> files;
    for (const auto &e : fs::recursive_directory_iterator(data / "cases"))
        if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<Vector> out;
    for (const fs::path &p : files) {
        if (!may_hold(p, op)) continue;
        json doc = read_json(p);
        if (doc.value("op", "") != op) continue;
        for (const json &c : doc.at("cases"))
            out.push_back(Vector{op, c.at("id").get<std::string>(), c.value("description", ""),
                                 fs::relative(p, data).generic_string(), doc.value("spec", ""), c});
    }
    if (out.empty()) throw std::runtime_error("cgspec: no vectors for op " + op + " under " + (data / "cases").string());
    return out;
}

std::string check(const Vector &v, const Fn &fn, const std::string &level, const fs::path &data) {
    const json &c = v.data;
    Reply got;
    try {
        got = call(fn, v.args());
    } catch (const std::exception &e) {
        got.code = "crash";
        got.message = std::string("threw ") + e.what();
    }
    std::string outcome = "pass";
    std::vector<std::string> diffs;
    if (c.contains("expect_error")) {
        std::string want = c["expect_error"].get<std::string>();
        std::optional<std::string> detail;
        if (c.contains("expect_detail")) detail = c["expect_detail"].get<std::string>();
        if (got.ok || got.code != want || (detail && got.detail != detail)) outcome = "error-mismatch";
    } else if (!got.ok) {
        outcome = got.code == "crash" ? "crash" : "error-mismatch";
    } else {
        const cgtest::Catalogue &cat = catalogue(data);
        auto entry = cat.ops.find(v.op);
        if (entry == cat.ops.end()) throw std::runtime_error("cgspec: " + v.op + " is not in the catalogue");
        const json &type = entry->second.at("result");
        diffs = cgtest::compare_result(c.at("expect"), got.value, type, cat, level);
        if (!diffs.empty()) {
            outcome = "fail";
            if (level == "tolerant" && c.contains("acceptable"))
                for (const json &alt : c["acceptable"])
                    if (cgtest::compare_result(alt, got.value, type, cat, level).empty()) outcome = "pass";
        }
    }
    if (outcome == "pass") return "";
    std::string s = v.id + " (" + v.op + "): " + outcome + "\nspec: " + v.spec + "   file: " + v.file + "\n";
    if (!v.description.empty()) s += "description: " + v.description + "\n";
    s += "args: " + compact(v.args()) + "\n";
    if (c.contains("expect_error"))
        s += "expected error: " + c["expect_error"].get<std::string>() +
             (c.contains("expect_detail") ? " (" + c["expect_detail"].get<std::string>() + ")" : "") + "\n";
    else
        s += "expected: " + compact(c.at("expect")) + "\n";
    if (got.ok)
        s += "got: " + compact(got.value) + "\n";
    else
        s += "got error " + got.code + (got.detail ? " (" + *got.detail + ")" : "") + ": " + got.message + "\n";
    for (const std::string &d : diffs) s += "  " + d + "\n";
    return s;
}

double number(const json &v) {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
        const std::string &s = v.get_ref<const std::string &>();
        if (s == "NaN") return std::nan("");
        if (s == "Infinity") return HUGE_VAL;
        if (s == "-Infinity") return -HUGE_VAL;
    }
    throw SpecError("invalid_argument", "expected a number, got " + v.dump());
}

json number_json(double d) {
    if (std::isnan(d)) return "NaN";
    if (std::isinf(d)) return d > 0 ? "Infinity" : "-Infinity";
    return d;
}

std::string gtest_name(const std::string &id) {
    std::string out;
    for (unsigned char ch : id) {
        if (std::isalnum(ch)) {
            out += static_cast<char>(ch);
        } else if (ch == '-') {
            out += '_';
        } else if (ch == '/') {
            out += "__";
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "_x%02X", ch);
            out += buf;
        }
    }
    return out;
}

}  // namespace cgspec
