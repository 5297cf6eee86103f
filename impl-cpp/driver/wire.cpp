#include "wire.h"

#include <cmath>
#include <limits>

#include "cgref/errors.h"

namespace cgref::wire {

const json &arg(const json &args, const std::string &name) {
    if (!args.is_object()) throw invalid("missing argument '" + name + "'");
    auto it = args.find(name);
    if (it == args.end()) throw invalid("missing argument '" + name + "'");
    return *it;
}

double as_number(const json &v, const std::string &what) {
    // is_number() is false for booleans, so `true` is mistyped as the spec requires.
    if (v.is_number_unsigned()) return static_cast<double>(v.get<uint64_t>());
    if (v.is_number_integer()) return static_cast<double>(v.get<int64_t>());
    if (v.is_number_float()) return v.get<double>();
    if (v.is_string()) {
        const auto &s = v.get_ref<const std::string &>();
        if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
        if (s == "Infinity") return std::numeric_limits<double>::infinity();
        if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
    }
    throw invalid(what + " must be a number");
}

int64_t as_int(const json &v, const std::string &what) {
    // nlohmann keeps an integer token as an integer when it fits 64 bits, and parses
    // one with a fraction or an exponent (`5.0`, `1e3`) as a float.
    if (v.is_number_unsigned()) {
        uint64_t u = v.get<uint64_t>();
        if (u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
            throw invalid(what + " is outside the range of a 64-bit integer");
        return static_cast<int64_t>(u);
    }
    if (v.is_number_integer()) return v.get<int64_t>();
    throw invalid(what + " must be an integer");
}

namespace {

template <size_t N>
std::array<double, N> as_vector(const json &v, const std::string &what) {
    if (!v.is_array() || v.size() != N)
        throw invalid(what + " must be an array of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) out[i] = as_number(v[i], what);
    return out;
}

}  // namespace

Point2 as_point(const json &v, const std::string &what) {
    auto c = as_vector<2>(v, what);
    return {c[0], c[1]};
}

Vec3 as_vec3(const json &v, const std::string &what) {
    auto c = as_vector<3>(v, what);
    return {c[0], c[1], c[2]};
}

Window as_window(const json &v, const std::string &what) {
    if (!v.is_object()) throw invalid(what + " must be an object with xmin, ymin, xmax, ymax");
    // Decoded in this order so the first bad bound is the one reported.
    double xmin = as_number(arg(v, "xmin"), what + ".xmin");
    double ymin = as_number(arg(v, "ymin"), what + ".ymin");
    double xmax = as_number(arg(v, "xmax"), what + ".xmax");
    double ymax = as_number(arg(v, "ymax"), what + ".ymax");
    return {xmin, ymin, xmax, ymax};
}

Image as_image(const json &v, const std::string &what) {
    if (!v.is_object()) throw invalid(what + " must be an image object");
    Image img;
    // Decoded in the spec's order so the first bad field is the one reported.
    img.width = as_int(arg(v, "width"), what + ".width");
    img.height = as_int(arg(v, "height"), what + ".height");
    img.channels = as_int(arg(v, "channels"), what + ".channels");
    img.maxval = as_int(arg(v, "maxval"), what + ".maxval");
    const json &pixels = arg(v, "pixels");
    if (!pixels.is_array()) throw invalid(what + ".pixels must be an array of integers");
    img.pixels.reserve(pixels.size());
    for (const json &s : pixels) img.pixels.push_back(as_int(s, what + ".pixels[]"));
    return img;
}

double number(const json &args, const std::string &name) {
    return as_number(arg(args, name), name);
}
int64_t integer(const json &args, const std::string &name) {
    return as_int(arg(args, name), name);
}
Point2 point(const json &args, const std::string &name) {
    return as_point(arg(args, name), name);
}
Vec3 vec3(const json &args, const std::string &name) {
    return as_vec3(arg(args, name), name);
}
Window window(const json &args, const std::string &name) {
    return as_window(arg(args, name), name);
}
Image image(const json &args, const std::string &name) { return as_image(arg(args, name), name); }

json encode(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    return v;
}

json encode(const Point2 &p) { return json::array({encode(p.x), encode(p.y)}); }
json encode(const Vec3 &a) { return json::array({encode(a.x), encode(a.y), encode(a.z)}); }
json encode(const Texel &t) { return json::array({t.h, t.v}); }

const OpTable &op_table() {
    static const OpTable table = [] {
        OpTable ops;
        register_clip_ops(ops);
        register_texture_ops(ops);
        register_uv_ops(ops);
        register_bump_ops(ops);
        register_ppm_ops(ops);
        register_render_ops(ops);
        // Later areas: ...
        return ops;
    }();
    return table;
}

}  // namespace cgref::wire
