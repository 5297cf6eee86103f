// Protocol bindings of the render ops (spec/ops/render.json): the scene JSON's shape.
// Only shapes are checked here; the value rules and their order are render::check_scene's.
#include <string>

#include "cgref/errors.h"
#include "cgref/render.h"
#include "wire.h"

namespace cgref::wire {

namespace {

using namespace cgref::render;

template <typename E, size_t N>
E pick(const json &v, const std::string &what, const E (&values)[N]) {
    std::string list;
    for (E e : values) {
        if (v.is_string() && v.get_ref<const std::string &>() == to_string(e)) return e;
        list += (list.empty() ? "" : ", ") + std::string(to_string(e));
    }
    throw invalid(what + " must be one of " + list);
}

constexpr bump::Surface kSurfaces[] = {bump::Surface::Plane, bump::Surface::Sphere,
                                       bump::Surface::Parabola, bump::Surface::Cone,
                                       bump::Surface::Wave};
constexpr bump::Pattern kPatterns[] = {
    bump::Pattern::Dimples, bump::Pattern::Spheres, bump::Pattern::HorizontalWave,
    bump::Pattern::VerticalWave, bump::Pattern::Ripple, bump::Pattern::Ripples,
    bump::Pattern::Mesh, bump::Pattern::Waffle, bump::Pattern::Squares,
    bump::Pattern::DotsAndDimples};
constexpr TextureKind kKinds[] = {TextureKind::Stripes, TextureKind::Checks, TextureKind::Tile,
                                  TextureKind::Stretch, TextureKind::Sphere, TextureKind::Triangle};
constexpr bump::Edge kEdges[] = {bump::Edge::Clamp, bump::Edge::Wrap};
constexpr TextureMode kModes[] = {TextureMode::Lecture, TextureMode::Periodic};
constexpr SphereVariant kVariants[] = {SphereVariant::Lecture, SphereVariant::Atan2};

const json &object(const json &v, const std::string &what) {
    if (!v.is_object()) throw invalid(what + " must be an object");
    return v;
}

// A key left out and a key given as null are the same (spec/render.md#scene).
const json *optional_key(const json &o, const char *key) {
    auto it = o.find(key);
    return it == o.end() || it->is_null() ? nullptr : &*it;
}

Vec3 as_vector3(const json &v, const std::string &what) { return as_vec3(v, what); }

Colour as_colour(const json &v, const std::string &what) {
    Vec3 c = as_vec3(v, what);
    return {c.x, c.y, c.z};
}

Texture texture_of(const json &v, const std::string &what) {
    const json &t = object(v, what);
    Texture out;
    out.kind = pick(arg(t, "kind"), what + ".kind", kKinds);
    TextureKind k = out.kind;
    if (k == TextureKind::Stripes || k == TextureKind::Checks || k == TextureKind::Tile)
        out.mode = pick(arg(t, "mode"), what + ".mode", kModes);
    if (k == TextureKind::Tile || k == TextureKind::Stretch || k == TextureKind::Sphere ||
        k == TextureKind::Triangle)
        out.image = as_image(arg(t, "image"), what + ".image");
    if (k == TextureKind::Stretch) out.region = as_window(arg(t, "region"), what + ".region");
    if (k == TextureKind::Sphere) out.variant = pick(arg(t, "variant"), what + ".variant", kVariants);
    if (k == TextureKind::Triangle) {
        out.a = as_vector3(arg(t, "a"), what + ".a");
        out.b = as_vector3(arg(t, "b"), what + ".b");
        out.c = as_vector3(arg(t, "c"), what + ".c");
        out.ta = as_point(arg(t, "ta"), what + ".ta");
        out.tb = as_point(arg(t, "tb"), what + ".tb");
        out.tc = as_point(arg(t, "tc"), what + ".tc");
    }
    return out;
}

SceneObject scene_object(const json &v, const std::string &what) {
    const json &o = object(v, what);
    SceneObject out;
    out.surface = pick(arg(o, "surface"), what + ".surface", kSurfaces);
    if (const json *p = optional_key(o, "params")) {
        object(*p, what + ".params");
        for (const auto &[key, def] : bump::param_defaults(out.surface)) {
            auto it = p->find(key);
            if (it != p->end()) out.params[key] = as_number(*it, what + ".params." + key);
        }
    }
    if (const json *off = optional_key(o, "offset")) out.offset = as_vector3(*off, what + ".offset");
    if (const json *e = optional_key(o, "extent")) out.extent = as_window(*e, what + ".extent");
    out.color = as_colour(arg(o, "color"), what + ".color");
    if (const json *b = optional_key(o, "bump")) {
        object(*b, what + ".bump");
        if (b->contains("pattern")) {
            out.pattern = pick((*b)["pattern"], what + ".bump.pattern", kPatterns);
        } else {
            BumpImage bi;
            bi.image = as_image(arg(*b, "image"), what + ".bump.image");
            bi.scale = as_number(arg(*b, "scale"), what + ".bump.scale");
            bi.edge = pick(arg(*b, "edge"), what + ".bump.edge", kEdges);
            out.bump_image = bi;
        }
    }
    if (const json *t = optional_key(o, "texture")) out.texture = texture_of(*t, what + ".texture");
    return out;
}

Scene scene_arg(const json &a) {
    const json &s = object(arg(a, "scene"), "scene");
    const json &objects = arg(s, "objects");
    if (!objects.is_array()) throw invalid("scene.objects must be an array");
    Scene out;
    out.width = as_int(arg(s, "width"), "scene.width");
    out.height = as_int(arg(s, "height"), "scene.height");
    out.view = as_window(arg(s, "view"), "scene.view");
    out.background = as_colour(arg(s, "background"), "scene.background");
    out.ambient = as_number(arg(s, "ambient"), "scene.ambient");
    out.light = as_vector3(arg(s, "light"), "scene.light");
    for (size_t i = 0; i < objects.size(); ++i)
        out.objects.push_back(scene_object(objects[i], "scene.objects[" + std::to_string(i) + "]"));
    return out;
}

json encode(const Image &img) {
    json pixels = json::array();
    pixels.get_ref<json::array_t &>().reserve(img.pixels.size());
    for (int64_t sample : img.pixels) pixels.push_back(sample);
    return {{"width", img.width},
            {"height", img.height},
            {"channels", img.channels},
            {"maxval", img.maxval},
            {"pixels", std::move(pixels)}};
}

}  // namespace

void register_render_ops(OpTable &ops) {
    ops["render.shade"] = [](const json &a) {
        Vec3 n = as_vector3(arg(a, "n"), "n");
        Vec3 light = as_vector3(arg(a, "light"), "light");
        Colour color = as_colour(arg(a, "color"), "color");
        double ambient = number(a, "ambient");
        Pixel p = shade(n, light, color, ambient);
        return json::array({p[0], p[1], p[2]});
    };
    ops["render.scene"] = [](const json &a) { return encode(scene(scene_arg(a))); };
}

}  // namespace cgref::wire
