// spec/render.md: the light model, the pixel grid and the nearest-hit rule; every other
// step calls the bump, texture and uv functions.
#include "cgref/render.h"

#include <cmath>
#include <string>
#include <utility>

#include "cgref/errors.h"

namespace cgref::render {

const char *to_string(TextureKind k) {
    switch (k) {
        case TextureKind::Stripes: return "stripes";
        case TextureKind::Checks: return "checks";
        case TextureKind::Tile: return "tile";
        case TextureKind::Stretch: return "stretch";
        case TextureKind::Sphere: return "sphere";
        case TextureKind::Triangle: return "triangle";
    }
    return "?";
}

namespace {

const Colour RED{1.0, 0.0, 0.0}, BLUE{0.0, 0.0, 1.0}, CYAN{0.0, 1.0, 1.0}, MAGENTA{1.0, 0.0, 1.0};
const Window UNIT_SQUARE{0.0, 0.0, 1.0, 1.0};
const Vec3 ORIGIN{0.0, 0.0, 0.0};

void require_finite(const Vec3 &v, const std::string &name) {
    if (!finite(v)) throw invalid(name + " must be finite");
}
void require_finite(const Colour &c, const std::string &name) {
    require_finite(Vec3{c[0], c[1], c[2]}, name);
}

void check_ambient(double ambient) {
    if (!(std::isfinite(ambient) && 0.0 <= ambient && ambient <= 1.0))
        throw invalid("ambient must be a finite number in [0, 1]");
}

void check_window(const Window &w, const std::string &name, bool strict) {
    if (!(std::isfinite(w.xmin) && std::isfinite(w.ymin) && std::isfinite(w.xmax) &&
          std::isfinite(w.ymax)))
        throw invalid(name + " must be finite");
    bool ok = strict ? (w.xmin < w.xmax && w.ymin < w.ymax) : (w.xmin <= w.xmax && w.ymin <= w.ymax);
    if (!ok) throw invalid(name + " is inverted or empty");
}

void check_texture(const Texture &t, bump::Surface surface, const std::string &name) {
    TextureKind k = t.kind;
    if (k == TextureKind::Tile || k == TextureKind::Stretch || k == TextureKind::Sphere ||
        k == TextureKind::Triangle) {
        check_image(t.image);
        if (t.image.width == 0 || t.image.height == 0) throw invalid(name + ".image is empty");
    }
    if (k == TextureKind::Stretch) check_window(t.region, name + ".region", false);
    if (k == TextureKind::Sphere && surface != bump::Surface::Sphere)
        throw invalid(name + ": the sphere mapping needs the sphere surface");
    if (k == TextureKind::Triangle) {
        require_finite(t.a, name + ".a");
        require_finite(t.b, name + ".b");
        require_finite(t.c, name + ".c");
        for (const Point2 *p : {&t.ta, &t.tb, &t.tc})
            if (!(std::isfinite(p->x) && std::isfinite(p->y)))
                throw invalid(name + ": texture coordinates must be finite");
    }
}

Colour to_colour(const RGB &c) { return {c.r, c.g, c.b}; }

Colour texel_colour(const SceneObject &o, const bump::Frame &f, const std::optional<TriangleUV> &tri) {
    if (!o.texture) return o.color;
    const Texture &t = *o.texture;
    const Vec3 &p = *f.point;
    switch (t.kind) {
        case TextureKind::Stripes: return stripes(p.x, t.mode) == StripeColor::Red ? RED : BLUE;
        case TextureKind::Checks: return checks(p.x, p.y, t.mode) == CheckColor::Cyan ? CYAN : MAGENTA;
        default: break;
    }
    const Image &img = t.image;
    Texel ij{0, 0};
    if (t.kind == TextureKind::Tile) {
        ij = tile(p.x, p.y, img.width, img.height, t.mode);
    } else if (t.kind == TextureKind::Stretch) {
        ij = stretch(p.x, p.y, t.region, img.width, img.height);
    } else if (t.kind == TextureKind::Sphere) {
        auto r = o.params.find("radius");
        double radius = r == o.params.end() ? 280.0 : r->second;
        ij = sphere(ORIGIN, radius, p, img.width, img.height, t.variant);
    } else {
        ij = stretch(tri->uv.x, tri->uv.y, UNIT_SQUARE, img.width, img.height);
    }
    return to_colour(texel(img, ij.h, ij.v, 1.0));
}

}  // namespace

int64_t quantise(double c) {
    double q = c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
    return static_cast<int64_t>(std::floor(q * 255.0 + 0.5));
}

Pixel shade(const Vec3 &n, const Vec3 &light, const Colour &color, double ambient) {
    require_finite(n, "n");
    require_finite(light, "light");
    require_finite(color, "color");
    check_ambient(ambient);
    Vec3 m = bump::unit(n, "n");
    Vec3 l = bump::unit(light, "light");
    double c = dot(m, l);
    if (!(c > 0.0)) c = 0.0;
    double k = ambient + (1.0 - ambient) * c;
    return {quantise(color[0] * k), quantise(color[1] * k), quantise(color[2] * k)};
}

void check_scene(const Scene &s) {
    if (!(1 <= s.width && s.width <= MAX_SIDE)) throw invalid("width must be in [1, 4096]");
    if (!(1 <= s.height && s.height <= MAX_SIDE)) throw invalid("height must be in [1, 4096]");
    check_window(s.view, "view", true);
    require_finite(s.background, "background");
    check_ambient(s.ambient);
    require_finite(s.light, "light");
    for (size_t i = 0; i < s.objects.size(); ++i) {
        const SceneObject &o = s.objects[i];
        std::string name = "objects[" + std::to_string(i) + "]";
        for (const auto &kv : bump::param_defaults(o.surface)) {
            auto it = o.params.find(kv.first);
            if (it != o.params.end() && !std::isfinite(it->second))
                throw invalid(name + ".params." + kv.first + " must be finite");
        }
        require_finite(o.offset, name + ".offset");
        if (o.extent) check_window(*o.extent, name + ".extent", false);
        require_finite(o.color, name + ".color");
        if (o.bump_image) {
            check_image(o.bump_image->image);
            if (o.bump_image->image.width == 0 || o.bump_image->image.height == 0)
                throw invalid(name + ".bump.image is empty");
            if (!std::isfinite(o.bump_image->scale)) throw invalid(name + ".bump.scale must be finite");
        }
        if (o.texture) check_texture(*o.texture, o.surface, name + ".texture");
    }
    // The parameter ranges (spec/bump.md#frame-params), by the frame's own checks.
    for (const SceneObject &o : s.objects) bump::frame(o.surface, 0.0, 0.0, o.params);
    bump::unit(s.light, "light");
}

Steps pixel_steps(const Scene &s) {
    double sx = (s.view.xmax - s.view.xmin) / static_cast<double>(s.width);
    double sy = (s.view.ymax - s.view.ymin) / static_cast<double>(s.height);
    return {bump::fin(sx, "view width"), bump::fin(sy, "view height")};
}

Point2 pixel(const Scene &s, const Steps &steps, int64_t col, int64_t row) {
    int64_t v = (s.height - 1) - row;
    return {s.view.xmin + static_cast<double>(col) * steps.sx,
            s.view.ymin + static_cast<double>(v) * steps.sy};
}

Pixel render_pixel(const Scene &s, const Steps &steps, int64_t col, int64_t row) {
    Point2 xy = pixel(s, steps, col, row);
    const SceneObject *best = nullptr;
    bump::Frame best_f;
    std::optional<TriangleUV> best_tri;
    double best_z = 0.0;
    for (const SceneObject &o : s.objects) {
        double xo = xy.x - o.offset.x;
        double yo = xy.y - o.offset.y;
        if (o.extent) {
            const Window &e = *o.extent;
            if (!(e.xmin <= xo && xo <= e.xmax && e.ymin <= yo && yo <= e.ymax)) continue;
        }
        bump::Frame f = bump::frame(o.surface, xo, yo, o.params);
        if (!f.hit) continue;
        std::optional<TriangleUV> tri;
        if (o.texture && o.texture->kind == TextureKind::Triangle) {
            const Texture &t = *o.texture;
            tri = triangle(t.a, t.b, t.c, *f.point, t.ta, t.tb, t.tc);
            if (!tri->inside) continue;
        }
        double z = f.point->z + o.offset.z;
        if (best == nullptr || z > best_z) {
            best = &o;
            best_f = f;
            best_tri = tri;
            best_z = z;
        }
    }
    if (best == nullptr)
        return {quantise(s.background[0]), quantise(s.background[1]), quantise(s.background[2])};
    Vec3 normal = *best_f.n;
    std::optional<std::pair<double, double>> g;
    if (best->pattern) {
        bump::Bump p = bump::pattern(*best->pattern, *best_f.uu, *best_f.vv);
        g = {p.bu, p.bv};
    } else if (best->bump_image) {
        const BumpImage &bi = *best->bump_image;
        bump::ImageGradient ig = bump::sample_gradient(bi.image, floor_int32(*best_f.uu),
                                                       floor_int32(*best_f.vv), bi.scale, bi.edge);
        g = {ig.bu, ig.bv};
    }
    if (g) {
        try {
            normal = bump::apply(*best_f.n, *best_f.du, *best_f.dv, g->first, g->second);
        } catch (const CgError &e) {
            if (e.code != "degenerate") throw;  // the sphere's poles keep the unperturbed normal
        }
    }
    return shade(normal, s.light, texel_colour(*best, best_f, best_tri), s.ambient);
}

Image scene(const Scene &s) {
    check_scene(s);
    Steps steps = pixel_steps(s);
    Image img;
    img.width = s.width;
    img.height = s.height;
    img.channels = 3;
    img.maxval = 255;
    img.pixels.reserve(static_cast<size_t>(s.width * s.height * 3));
    for (int64_t row = 0; row < s.height; ++row)
        for (int64_t col = 0; col < s.width; ++col)
            for (int64_t sample : render_pixel(s, steps, col, row)) img.pixels.push_back(sample);
    return img;
}

}  // namespace cgref::render
