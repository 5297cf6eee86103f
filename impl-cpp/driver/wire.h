// JSON <-> library types for protocol v1 (spec/numerics.md#numbers-in-json), and the
// op table: op name -> function of the call's `args` object returning the JSON result.
// Each area registers its ops in its own wire_<area>.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cgref/clip.h"
#include "cgref/errors.h"
#include "cgref/image.h"
#include "cgref/texture.h"  // Texel: texture.tile, texture.stretch and uv.sphere
#include "cgref/vec3.h"

namespace cgref::wire {

using json = nlohmann::json;
using OpFn = std::function<json(const json &args)>;
using OpTable = std::map<std::string, OpFn>;

// --- Decoding. Every wrong shape is CgError invalid_argument (spec/numerics.md). ---

// args[name]; a missing argument, or args not an object, is invalid_argument.
const json &arg(const json &args, const std::string &name);

// A JSON number (an integer token is converted to the nearest double) or one of the
// strings "NaN", "Infinity", "-Infinity". Booleans and other strings are mistyped.
double as_number(const json &v, const std::string &what);
// A JSON integer token (no fraction, no exponent) in the range of int64.
int64_t as_int(const json &v, const std::string &what);
// Exactly two (three) numbers.
Point2 as_point(const json &v, const std::string &what);
Vec3 as_vec3(const json &v, const std::string &what);
// An object with xmin, ymin, xmax, ymax; other keys are ignored.
Window as_window(const json &v, const std::string &what);
// An object with width, height, channels, maxval (int64 integer tokens) and pixels
// (an array of them); other keys are ignored. Only the JSON shape is checked here: the
// value rules belong to the op (spec/texture.md#sample, cgref::check_image).
Image as_image(const json &v, const std::string &what);

// The same, for the argument `name` of a call.
double number(const json &args, const std::string &name);
int64_t integer(const json &args, const std::string &name);
Point2 point(const json &args, const std::string &name);
Vec3 vec3(const json &args, const std::string &name);
Window window(const json &args, const std::string &name);
Image image(const json &args, const std::string &name);

// An enum argument: the string naming one of `values` (as the library's to_string spells
// it), else invalid_argument listing them. The one way every enum is decoded.
template <typename E, size_t N>
E enumeration(const json &args, const std::string &name, const E (&values)[N]) {
    const json &v = arg(args, name);
    std::string list;
    for (E e : values) {
        if (v.is_string() && v.get_ref<const std::string &>() == to_string(e)) return e;
        list += (list.empty() ? "" : ", ") + std::string(to_string(e));
    }
    throw invalid(name + " must be one of " + list);
}

// An optional enum argument: absent, `fallback`; present, decoded as enumeration() does.
template <typename E, size_t N>
E optional_enumeration(const json &args, const std::string &name, const E (&values)[N], E fallback) {
    return args.is_object() && !args.contains(name) ? fallback : enumeration(args, name, values);
}

// --- Encoding. Doubles are JSON numbers (nlohmann writes the shortest round-trip
// form and -0.0 as `-0.0`); a non-finite value becomes its string. ---

json encode(double v);
json encode(const Point2 &p);
json encode(const Vec3 &a);
json encode(const Texel &t);  // [h, v], integers
template <typename T>
json encode(const std::optional<T> &v) {
    return v ? encode(*v) : json(nullptr);
}

// --- The op table. ---

void register_clip_ops(OpTable &ops);
void register_texture_ops(OpTable &ops);
void register_uv_ops(OpTable &ops);
void register_bump_ops(OpTable &ops);
void register_ppm_ops(OpTable &ops);
void register_render_ops(OpTable &ops);

// Every area's ops; built once.
const OpTable &op_table();

}  // namespace cgref::wire
