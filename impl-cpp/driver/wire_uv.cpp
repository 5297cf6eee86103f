// Protocol bindings of the uv ops (spec/ops/uv.json).
#include "cgref/uv.h"
#include "wire.h"

namespace cgref::wire {

namespace {

// The encode overloads below extend wire.h's (double, Point2, Vec3, Texel, optional).
using wire::encode;

constexpr SphereVariant kVariants[] = {SphereVariant::Lecture, SphereVariant::Atan2};

json encode(const PlaneBasis &b) {
    return {{"u", encode(b.u)}, {"v", encode(b.v)}, {"n", encode(b.n)}};
}

json encode(const TriangleUV &r) {
    json bary = json::array();
    for (double w : r.bary) bary.push_back(encode(w));
    return {{"bary", bary}, {"uv", encode(r.uv)}, {"inside", r.inside}};
}

}  // namespace

// Arguments are decoded into locals, in the order the op lists them, so the first bad
// one is the one reported (C++ leaves the order of call arguments unspecified). Every
// argument is decoded before the library runs, so a mistyped one is always
// invalid_argument, ahead of any out_of_range or degenerate the op itself raises.
void register_uv_ops(OpTable &ops) {
    ops["uv.plane_basis"] = [](const json &a) {
        Vec3 n = vec3(a, "n");
        Vec3 p0 = vec3(a, "p0");
        Vec3 p1 = vec3(a, "p1");
        return encode(plane_basis(n, p0, p1));
    };
    ops["uv.plane_coords"] = [](const json &a) {
        Vec3 p = vec3(a, "p");
        Vec3 p0 = vec3(a, "p0");
        Vec3 u = vec3(a, "u");
        Vec3 v = vec3(a, "v");
        return encode(plane_coords(p, p0, u, v));
    };
    ops["uv.triangle"] = [](const json &a) {
        Vec3 va = vec3(a, "a");
        Vec3 vb = vec3(a, "b");
        Vec3 vc = vec3(a, "c");
        Vec3 p = vec3(a, "p");
        Point2 ta = point(a, "ta");
        Point2 tb = point(a, "tb");
        Point2 tc = point(a, "tc");
        return encode(triangle(va, vb, vc, p, ta, tb, tc));
    };
    ops["uv.sphere"] = [](const json &a) {
        Vec3 center = vec3(a, "center");
        double radius = number(a, "radius");
        Vec3 pt = vec3(a, "point");
        int64_t width = integer(a, "width");
        int64_t height = integer(a, "height");
        SphereVariant var = enumeration(a, "variant", kVariants);
        return encode(sphere(center, radius, pt, width, height, var));
    };
}

}  // namespace cgref::wire
