// The spec's value types (spec/numerics.md) and the two ways an op says no. Do not edit.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

using json = nlohmann::json;

using Point = std::array<double, 2>;  // [x, y]
using Vec3 = std::array<double, 3>;   // [x, y, z]

// A window or viewport {"xmin", "ymin", "xmax", "ymax"} (y up: top is ymax).
struct Window {
    double xmin, ymin, xmax, ymax;
};

// {"width", "height", "channels", "maxval", "pixels"}: pixels flat, row-major, row 0 at the top.
struct Image {
    int64_t width, height, channels, maxval;
    std::vector<int64_t> pixels;
};

// Throw (the stubs do) for an op you have not implemented: the runner reports `unsupported`.
struct Unsupported : std::runtime_error {
    explicit Unsupported(const std::string& op) : std::runtime_error("unsupported: " + op) {}
};

// Throw for the errors the spec defines: SpecError("invalid_argument", "why"), and for
// malformed PPM data SpecError("malformed", "why", "bad_magic").
struct SpecError : std::runtime_error {
    std::string code, detail;
    SpecError(std::string c, const std::string& message, std::string d = "")
        : std::runtime_error(message), code(std::move(c)), detail(std::move(d)) {}
};

// Results are JSON values. A double goes through num() so that non-finite values become the
// strings "NaN", "Infinity", "-Infinity" (nlohmann would write null); -0.0 keeps its sign.
inline json num(double x) {
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "Infinity" : "-Infinity";
    return x;
}
inline json point(const Point& p) { return json::array({num(p[0]), num(p[1])}); }
inline json vec3(const Vec3& v) { return json::array({num(v[0]), num(v[1]), num(v[2])}); }
