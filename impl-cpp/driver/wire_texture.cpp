// Protocol bindings of the texture and uv ops (spec/ops/texture.json).
#include "cgref/texture.h"
#include "cgref/uv.h"
#include "wire.h"

namespace cgref::wire {

namespace {

Vec3 vector3(const json &args, const std::string &name) {
    std::array<double, 3> c = vec3(args, name);
    return {c[0], c[1], c[2]};
}

TextureMode mode(const json &args) {
    return enumeration(args, "mode", {"lecture", "periodic"}) == "lecture" ? TextureMode::Lecture
                                                                           : TextureMode::Periodic;
}

SphereVariant variant(const json &args) {
    return enumeration(args, "variant", {"lecture", "atan2"}) == "lecture"
               ? SphereVariant::Lecture
               : SphereVariant::Atan2;
}

json encode(const Texel &t) { return json::array({t.h, t.v}); }

json encode(const Vec3 &a) {
    return json::array({wire::encode(a.x), wire::encode(a.y), wire::encode(a.z)});
}

json encode(const RGB &c) {
    return json::array({wire::encode(c.r), wire::encode(c.g), wire::encode(c.b)});
}

json encode(const PlaneBasis &b) {
    return {{"u", encode(b.u)}, {"v", encode(b.v)}, {"n", encode(b.n)}};
}

json encode(const TriangleUV &r) {
    json bary = json::array();
    for (double w : r.bary) bary.push_back(wire::encode(w));
    return {{"bary", bary}, {"uv", wire::encode(r.uv)}, {"inside", r.inside}};
}

}  // namespace

// Arguments are decoded into locals, in the order the op lists them, so the first bad
// one is the one reported (C++ leaves the order of call arguments unspecified). Every
// argument is decoded before the library runs, so a mistyped one is always
// invalid_argument, ahead of any out_of_range or degenerate the op itself raises.
void register_texture_ops(OpTable &ops) {
    ops["texture.stripes"] = [](const json &a) {
        double x = number(a, "x");
        TextureMode m = mode(a);
        return json(to_string(stripes(x, m)));
    };
    ops["texture.checks"] = [](const json &a) {
        double x = number(a, "x");
        double y = number(a, "y");
        TextureMode m = mode(a);
        return json(to_string(checks(x, y, m)));
    };
    ops["texture.tile"] = [](const json &a) {
        double x = number(a, "x");
        double y = number(a, "y");
        int64_t width = integer(a, "width");
        int64_t height = integer(a, "height");
        TextureMode m = mode(a);
        return encode(tile(x, y, width, height, m));
    };
    ops["texture.stretch"] = [](const json &a) {
        double x = number(a, "x");
        double y = number(a, "y");
        Window region = window(a, "region");
        int64_t width = integer(a, "width");
        int64_t height = integer(a, "height");
        // `orientation` is optional, checked last (spec/texture.md#stretch).
        Orientation o = a.is_object() && !a.contains("orientation")
                            ? Orientation::Upright
                            : (enumeration(a, "orientation", {"upright", "tile"}) == "tile"
                                   ? Orientation::Tile
                                   : Orientation::Upright);
        return encode(stretch(x, y, region, width, height, o));
    };
    ops["texture.sample"] = [](const json &a) {
        Image img = image(a, "image");
        int64_t h = integer(a, "h");  // an integer token beyond int64 is invalid_argument
        int64_t v = integer(a, "v");
        double full_factor = number(a, "full_factor");
        return encode(sample(img, h, v, full_factor));
    };
    ops["uv.plane_basis"] = [](const json &a) {
        Vec3 n = vector3(a, "n");
        Vec3 p0 = vector3(a, "p0");
        Vec3 p1 = vector3(a, "p1");
        return encode(plane_basis(n, p0, p1));
    };
    ops["uv.plane_coords"] = [](const json &a) {
        Vec3 p = vector3(a, "p");
        Vec3 p0 = vector3(a, "p0");
        Vec3 u = vector3(a, "u");
        Vec3 v = vector3(a, "v");
        return wire::encode(plane_coords(p, p0, u, v));
    };
    ops["uv.triangle"] = [](const json &a) {
        Vec3 va = vector3(a, "a");
        Vec3 vb = vector3(a, "b");
        Vec3 vc = vector3(a, "c");
        Vec3 p = vector3(a, "p");
        Point2 ta = point(a, "ta");
        Point2 tb = point(a, "tb");
        Point2 tc = point(a, "tc");
        return encode(triangle(va, vb, vc, p, ta, tb, tc));
    };
    ops["uv.sphere"] = [](const json &a) {
        Vec3 center = vector3(a, "center");
        double radius = number(a, "radius");
        Vec3 pt = vector3(a, "point");
        int64_t width = integer(a, "width");
        int64_t height = integer(a, "height");
        SphereVariant var = variant(a);
        return encode(sphere(center, radius, pt, width, height, var));
    };
}

}  // namespace cgref::wire
