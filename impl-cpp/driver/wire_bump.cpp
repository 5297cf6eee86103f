// Protocol bindings of the bump ops (spec/ops/bump.json).
#include "cgref/bump.h"
#include "cgref/errors.h"
#include "wire.h"

namespace cgref::wire {

namespace {

// The encode overloads below extend wire.h's (double, Point2, Vec3, Texel, optional).
using wire::encode;

using namespace cgref::bump;

constexpr BlinnForm kForms[] = {BlinnForm::Lecture, BlinnForm::Unit};
constexpr Surface kSurfaces[] = {Surface::Plane, Surface::Sphere, Surface::Parabola,
                                 Surface::Cone, Surface::Wave};
constexpr Pattern kPatterns[] = {Pattern::Dimples,      Pattern::Spheres, Pattern::HorizontalWave,
                                 Pattern::VerticalWave, Pattern::Ripple,  Pattern::Ripples,
                                 Pattern::Mesh,         Pattern::Waffle,  Pattern::Squares,
                                 Pattern::DotsAndDimples};
constexpr Edge kEdges[] = {Edge::Clamp, Edge::Wrap};


json encode(const BlinnNormal &r) {
    return {{"n", encode(r.n)},
            {"a", encode(r.a)},
            {"b", encode(r.b)},
            {"d", encode(r.d)},
            {"n_prime", encode(r.n_prime)},
            {"n_len", encode(r.n_len)}};
}

json encode(const ExactNormal &r) {
    return {{"n", encode(r.n)},
            {"pu_prime", encode(r.pu_prime)},
            {"pv_prime", encode(r.pv_prime)},
            {"n_prime", encode(r.n_prime)}};
}

// A miss has every field but hit null (not absent).
json encode(const Frame &f) {
    return {{"hit", f.hit},
            {"point", encode(f.point)},
            {"n", encode(f.n)},
            {"du", encode(f.du)},
            {"dv", encode(f.dv)},
            {"uu", encode(f.uu)},
            {"vv", encode(f.vv)},
            {"lecture_du", encode(f.lecture_du)},
            {"lecture_dv", encode(f.lecture_dv)}};
}

json encode_bump(double b, double bu, double bv) {
    return {{"b", encode(b)}, {"bu", encode(bu)}, {"bv", encode(bv)}};
}

// spec/bump.md#frame-params: params must be an object; only the keys the surface reads
// are decoded (any other key, of any type, is ignored), and a present one must be a
// number. Finiteness and ranges are the op's checks.
FrameParams frame_params(const json &args, Surface surface) {
    const json &p = arg(args, "params");
    if (!p.is_object()) throw invalid("params must be an object");
    FrameParams out;
    for (const auto &[key, def] : param_defaults(surface)) {
        auto it = p.find(key);
        if (it != p.end()) out[key] = as_number(*it, std::string("params.") + key);
    }
    return out;
}

}  // namespace

// Arguments are decoded into locals, in the order the op lists them, so the first bad
// one is the one reported; every decoding error is invalid_argument, ahead of anything
// the op itself raises.
void register_bump_ops(OpTable &ops) {
    ops["bump.blinn_normal"] = [](const json &a) {
        Vec3 pu = vec3(a, "pu");
        Vec3 pv = vec3(a, "pv");
        double bu = number(a, "bu");
        double bv = number(a, "bv");
        BlinnForm form = enumeration(a, "form", kForms);
        return encode(blinn_normal(pu, pv, bu, bv, form));
    };
    ops["bump.exact_normal"] = [](const json &a) {
        Vec3 pu = vec3(a, "pu");
        Vec3 pv = vec3(a, "pv");
        Vec3 nu = vec3(a, "nu");
        Vec3 nv = vec3(a, "nv");
        double b = number(a, "b");
        double bu = number(a, "bu");
        double bv = number(a, "bv");
        return encode(exact_normal(pu, pv, nu, nv, b, bu, bv));
    };
    ops["bump.frame"] = [](const json &a) {
        Surface surface = enumeration(a, "surface", kSurfaces);
        double x = number(a, "x");
        double y = number(a, "y");
        FrameParams params = frame_params(a, surface);
        return encode(frame(surface, x, y, params));
    };
    ops["bump.pattern"] = [](const json &a) {
        Pattern name = enumeration(a, "name", kPatterns);
        double uu = number(a, "uu");
        double vv = number(a, "vv");
        Bump r = pattern(name, uu, vv);
        return encode_bump(r.b, r.bu, r.bv);
    };
    ops["bump.apply"] = [](const json &a) {
        Vec3 n = vec3(a, "n");
        Vec3 du = vec3(a, "du");
        Vec3 dv = vec3(a, "dv");
        double bu = number(a, "bu");
        double bv = number(a, "bv");
        // `form` is optional (spec/bump.md#apply-lecture): absent means "spec".
        static const ApplyForm kApplyForms[] = {ApplyForm::Spec, ApplyForm::Lecture};
        ApplyForm form = optional_enumeration(a, "form", kApplyForms, ApplyForm::Spec);
        return encode(form == ApplyForm::Lecture ? apply_lecture(n, du, dv, bu, bv)
                                        : apply(n, du, dv, bu, bv));
    };
    ops["bump.image_gradient"] = [](const json &a) {
        Image img = image(a, "image");
        int64_t u = integer(a, "u");
        int64_t v = integer(a, "v");
        double scale = number(a, "scale");
        Edge edge = enumeration(a, "edge", kEdges);
        ImageGradient r = image_gradient(img, u, v, scale, edge);
        return encode_bump(r.b, r.bu, r.bv);
    };
}

}  // namespace cgref::wire
