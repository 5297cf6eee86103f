// Protocol bindings of the bump ops (spec/ops/bump.json).
#include "cgref/bump.h"
#include "cgref/errors.h"
#include "wire.h"

namespace cgref::wire {

namespace {

using namespace cgref::bump;

Vec3 vector3(const json &args, const std::string &name) {
    std::array<double, 3> c = vec3(args, name);
    return {c[0], c[1], c[2]};
}

// One of an enum's spellings (its to_string), else invalid_argument.
template <typename E, size_t N>
E choice(const json &args, const std::string &name, const E (&values)[N]) {
    const json &v = arg(args, name);
    std::string list;
    for (E e : values) {
        if (v.is_string() && v.get_ref<const std::string &>() == to_string(e)) return e;
        list += (list.empty() ? "" : ", ") + std::string(to_string(e));
    }
    throw invalid(name + " must be one of " + list);
}

constexpr BlinnForm kForms[] = {BlinnForm::Lecture, BlinnForm::Unit};
constexpr Surface kSurfaces[] = {Surface::Plane, Surface::Sphere, Surface::Parabola,
                                 Surface::Cone, Surface::Wave};
constexpr Pattern kPatterns[] = {Pattern::Dimples,      Pattern::Spheres, Pattern::HorizontalWave,
                                 Pattern::VerticalWave, Pattern::Ripple,  Pattern::Ripples,
                                 Pattern::Mesh,         Pattern::Waffle,  Pattern::Squares,
                                 Pattern::DotsAndDimples};
constexpr Edge kEdges[] = {Edge::Clamp, Edge::Wrap};

json encode(const Vec3 &a) {
    return json::array({wire::encode(a.x), wire::encode(a.y), wire::encode(a.z)});
}
json encode(const std::optional<Vec3> &a) { return a ? encode(*a) : json(nullptr); }

json encode(const BlinnNormal &r) {
    return {{"n", encode(r.n)},
            {"a", encode(r.a)},
            {"b", encode(r.b)},
            {"d", encode(r.d)},
            {"n_prime", encode(r.n_prime)},
            {"n_len", wire::encode(r.n_len)}};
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
            {"uu", wire::encode(f.uu)},
            {"vv", wire::encode(f.vv)},
            {"lecture_du", encode(f.lecture_du)},
            {"lecture_dv", encode(f.lecture_dv)}};
}

json encode_bump(double b, double bu, double bv) {
    return {{"b", wire::encode(b)}, {"bu", wire::encode(bu)}, {"bv", wire::encode(bv)}};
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
        Vec3 pu = vector3(a, "pu");
        Vec3 pv = vector3(a, "pv");
        double bu = number(a, "bu");
        double bv = number(a, "bv");
        BlinnForm form = choice(a, "form", kForms);
        return encode(blinn_normal(pu, pv, bu, bv, form));
    };
    ops["bump.exact_normal"] = [](const json &a) {
        Vec3 pu = vector3(a, "pu");
        Vec3 pv = vector3(a, "pv");
        Vec3 nu = vector3(a, "nu");
        Vec3 nv = vector3(a, "nv");
        double b = number(a, "b");
        double bu = number(a, "bu");
        double bv = number(a, "bv");
        return encode(exact_normal(pu, pv, nu, nv, b, bu, bv));
    };
    ops["bump.frame"] = [](const json &a) {
        Surface surface = choice(a, "surface", kSurfaces);
        double x = number(a, "x");
        double y = number(a, "y");
        FrameParams params = frame_params(a, surface);
        return encode(frame(surface, x, y, params));
    };
    ops["bump.pattern"] = [](const json &a) {
        Pattern name = choice(a, "name", kPatterns);
        double uu = number(a, "uu");
        double vv = number(a, "vv");
        Bump r = pattern(name, uu, vv);
        return encode_bump(r.b, r.bu, r.bv);
    };
    ops["bump.apply"] = [](const json &a) {
        Vec3 n = vector3(a, "n");
        Vec3 du = vector3(a, "du");
        Vec3 dv = vector3(a, "dv");
        double bu = number(a, "bu");
        double bv = number(a, "bv");
        // `form` is optional (spec/bump.md#apply-lecture): absent means "spec".
        std::string form = a.is_object() && !a.contains("form")
                               ? std::string("spec")
                               : enumeration(a, "form", {"spec", "lecture"});
        return encode(form == "lecture" ? apply_lecture(n, du, dv, bu, bv)
                                        : apply(n, du, dv, bu, bv));
    };
    ops["bump.image_gradient"] = [](const json &a) {
        Image img = image(a, "image");
        int64_t u = integer(a, "u");
        int64_t v = integer(a, "v");
        double scale = number(a, "scale");
        Edge edge = choice(a, "edge", kEdges);
        ImageGradient r = image_gradient(img, u, v, scale, edge);
        return encode_bump(r.b, r.bu, r.bv);
    };
}

}  // namespace cgref::wire
