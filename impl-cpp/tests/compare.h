// The strict/tolerant comparators of spec/numerics.md#comparators, and the catalogue's
// per-field comparator declarations (spec/ops.json, spec/ops/*.json), for the in-process
// vector test, in-process. The runner's implementation (runner/cgspec/compare.py) and the
// Rust copy (impl-rust/cgref-driver/tests/vectors.rs) pass the same comparator vectors,
// spec/comparators.json (test_compare.cpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cgtest {

using json = nlohmann::json;

// How many representable doubles lie between a and b (both finite); +-0 are 0 apart.
uint64_t ulp_distance(double a, double b);

// `exact` (identical bits), `ulps:N` or `absrel:A:R` applied to two doubles.
// Throws std::invalid_argument for an unknown comparator.
bool compare_double(double want, double got, const std::string &comparator);

struct Catalogue {
    json defaults;                  // ops.json "defaults.compare": level -> comparator
    std::map<std::string, json> ops;  // op name -> its catalogue entry
};

// spec/ops.json plus the union of spec/ops/*.json.
Catalogue load_catalogue(const std::filesystem::path &spec_dir);

// Compare a result against `expect` under the op's result type tree at `level`
// ("strict" or "tolerant"), with the subset rule for objects at every depth.
// Returns one line per difference, empty when they match.
std::vector<std::string> compare_result(const json &expect, const json &got,
                                        const json &result_type, const Catalogue &cat,
                                        const std::string &level = "strict");

}  // namespace cgtest
