#include "compare.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace cgtest {

namespace {

// Map a double's bits onto a line where adjacent doubles are adjacent integers and
// both zeros are 0: negative values mirror to negative integers.
int64_t ordinal(double d) {
    int64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    return bits < 0 ? -(bits & INT64_MAX) : bits;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string show(const json &v) { return v.dump(); }

struct Comparer {
    const std::string &level;
    std::vector<std::string> diffs;

    void fail(const std::string &path, const std::string &what) {
        diffs.push_back((path.empty() ? std::string("(root)") : path) + ": " + what);
    }

    void number(const json &want, const json &got, const std::string &cmp,
                const std::string &path) {
        if (!want.is_number()) return fail(path, "expect holds " + show(want) + ", not a number");
        if (!got.is_number()) return fail(path, "want " + show(want) + ", got " + show(got));
        // A JSON integer where a number is declared compares as a double.
        double w = want.get<double>(), g = got.get<double>();
        if (!compare_double(w, g, cmp))
            fail(path, "want " + show(want) + ", got " + show(got) + " (" + cmp + ")");
    }

    void exact(const json &want, const json &got, const std::string &path) {
        // Integers, booleans, strings, null: equality of value and of JSON kind
        // (an integer result is an integer token; nlohmann's == also equates 5 and 5.0).
        bool integral = want.is_number_integer() || got.is_number_integer();
        bool same = integral ? want.is_number_integer() && got.is_number_integer() && want == got
                             : want.type() == got.type() && want == got;
        if (!same) fail(path, "want " + show(want) + ", got " + show(got));
    }

    // Structure only, no declared types below (an undeclared field).
    void untyped(const json &want, const json &got, const std::string &cmp,
                 const std::string &path) {
        if (want.is_number_float() || (want.is_number() && got.is_number_float()))
            return number(want, got, cmp, path);
        if (want.is_object()) return object(want, got, json::object(), cmp, path);
        if (want.is_array()) return array(want, got, json(), cmp, path, -1);
        exact(want, got, path);
    }

    void object(const json &want, const json &got, const json &fields, const std::string &cmp,
                const std::string &path) {
        if (!want.is_object()) return fail(path, "expect holds " + show(want) + ", not an object");
        if (!got.is_object()) return fail(path, "want an object, got " + show(got));
        // The subset rule: only the keys expect gives are compared.
        for (const auto &[key, w] : want.items()) {
            std::string sub = path + "/" + key;
            auto g = got.find(key);
            if (g == got.end()) {
                fail(sub, "missing in the result");
                continue;
            }
            auto f = fields.find(key);
            if (f == fields.end())
                untyped(w, *g, cmp, sub);
            else
                node(w, *g, *f, cmp, sub);
        }
    }

    void array(const json &want, const json &got, const json &items, const std::string &cmp,
               const std::string &path, long length) {
        if (!want.is_array()) return fail(path, "expect holds " + show(want) + ", not an array");
        if (!got.is_array()) return fail(path, "want an array, got " + show(got));
        if (want.size() != got.size())
            return fail(path, "want " + std::to_string(want.size()) + " items, got " +
                                  std::to_string(got.size()) + ": " + show(got));
        if (length >= 0 && got.size() != static_cast<size_t>(length))
            fail(path, "the catalogue declares " + std::to_string(length) + " items");
        for (size_t i = 0; i < want.size(); ++i) {
            std::string sub = path + "/" + std::to_string(i);
            if (items.is_null())
                untyped(want[i], got[i], cmp, sub);
            else
                node(want[i], got[i], items, cmp, sub);
        }
    }

    // One node of the catalogue's result type tree. A node's "compare" applies to it
    // and everything below it.
    void node(const json &want, const json &got, const json &type, std::string cmp,
              const std::string &path) {
        if (auto c = type.find("compare"); c != type.end() && c->contains(level))
            cmp = (*c)[level].get<std::string>();
        if (want.is_null() || got.is_null()) {
            if (!(want.is_null() && got.is_null()))
                fail(path, "want " + show(want) + ", got " + show(got));
            return;
        }
        const std::string t = type.value("type", "");
        if (t == "number") return number(want, got, cmp, path);
        if (t == "int" || t == "string" || t == "bool") return exact(want, got, path);
        static const json num = {{"type", "number"}};
        if (t == "point") return array(want, got, num, cmp, path, 2);
        if (t == "vec3") return array(want, got, num, cmp, path, 3);
        if (t == "window")
            return object(want, got,
                          {{"xmin", num}, {"ymin", num}, {"xmax", num}, {"ymax", num}}, cmp,
                          path);
        if (t == "object") return object(want, got, type.value("fields", json::object()), cmp, path);
        if (t == "array")
            return array(want, got, type.value("items", json()), cmp, path,
                         type.value("length", -1L));
        untyped(want, got, cmp, path);
    }
};

}  // namespace

uint64_t ulp_distance(double a, double b) {
    int64_t ia = ordinal(a), ib = ordinal(b);
    // The difference of two ordinals fits in uint64 (each is within +-2^63).
    return ia > ib ? static_cast<uint64_t>(ia) - static_cast<uint64_t>(ib)
                   : static_cast<uint64_t>(ib) - static_cast<uint64_t>(ia);
}

bool compare_double(double want, double got, const std::string &comparator) {
    if (comparator == "exact") return same_bits(want, got);
    if (comparator.rfind("ulps:", 0) == 0) {
        uint64_t n = std::stoull(comparator.substr(5));
        return std::isfinite(want) && std::isfinite(got) && ulp_distance(want, got) <= n;
    }
    if (comparator.rfind("absrel:", 0) == 0) {
        std::string rest = comparator.substr(7);
        size_t colon = rest.find(':');
        if (colon == std::string::npos) throw std::invalid_argument("bad comparator " + comparator);
        double abs_tol = std::stod(rest.substr(0, colon)), rel = std::stod(rest.substr(colon + 1));
        double bound = rel * std::fabs(want);
        if (abs_tol > bound) bound = abs_tol;
        return std::isfinite(want) && std::isfinite(got) && std::fabs(got - want) <= bound;
    }
    throw std::invalid_argument("unknown comparator " + comparator);
}

Catalogue load_catalogue(const std::filesystem::path &spec_dir) {
    auto read = [](const std::filesystem::path &p) {
        std::ifstream in(p);
        if (!in) throw std::runtime_error("cannot read " + p.string());
        return json::parse(in);
    };
    Catalogue cat;
    cat.defaults = read(spec_dir / "ops.json").at("defaults").at("compare");
    for (const auto &entry : std::filesystem::directory_iterator(spec_dir / "ops")) {
        if (entry.path().extension() != ".json") continue;
        const json area = read(entry.path());  // named: a temporary would dangle in the loop
        for (const auto &[name, op] : area.at("ops").items()) cat.ops[name] = op;
    }
    return cat;
}

std::vector<std::string> compare_result(const json &expect, const json &got,
                                        const json &result_type, const Catalogue &cat,
                                        const std::string &level) {
    Comparer c{level, {}};
    c.node(expect, got, result_type, cat.defaults.at(level).get<std::string>(), "");
    return c.diffs;
}

}  // namespace cgtest
