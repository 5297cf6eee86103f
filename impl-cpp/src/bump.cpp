#include "cgref/bump.h"

#include <cmath>
#include <string>

#include "cgref/errors.h"
#include "cgref/numerics.h"
#include "cgref/texture.h"  // check_image: spec/texture.md#sample

namespace cgref::bump {

const char *to_string(BlinnForm f) { return f == BlinnForm::Lecture ? "lecture" : "unit"; }

const char *to_string(Surface s) {
    switch (s) {
    case Surface::Plane: return "plane";
    case Surface::Sphere: return "sphere";
    case Surface::Parabola: return "parabola";
    case Surface::Cone: return "cone";
    case Surface::Wave: return "wave";
    }
    return "?";
}

const char *to_string(Pattern p) {
    switch (p) {
    case Pattern::Dimples: return "dimples";
    case Pattern::Spheres: return "spheres";
    case Pattern::HorizontalWave: return "horizontal_wave";
    case Pattern::VerticalWave: return "vertical_wave";
    case Pattern::Ripple: return "ripple";
    case Pattern::Ripples: return "ripples";
    case Pattern::Mesh: return "mesh";
    case Pattern::Waffle: return "waffle";
    case Pattern::Squares: return "squares";
    case Pattern::DotsAndDimples: return "dots_and_dimples";
    }
    return "?";
}

const char *to_string(ApplyForm f) { return f == ApplyForm::Spec ? "spec" : "lecture"; }

const char *to_string(Edge e) { return e == Edge::Clamp ? "clamp" : "wrap"; }

namespace {

void check_vec(const Vec3 &v, const char *name) {
    if (!finite(v)) throw invalid(std::string(name) + " has a non-finite component");
}

void check_num(double x, const char *name) {
    if (!std::isfinite(x)) throw invalid(std::string(name) + " must be finite");
}

}  // namespace

// spec/bump.md#overflow
const Vec3 &fin(const Vec3 &v, const char *what) {
    if (!finite(v)) throw out_of_range(std::string(what) + " overflows binary64");
    return v;
}

double fin(double x, const char *what) {
    if (!std::isfinite(x)) throw out_of_range(std::string(what) + " overflows binary64");
    return x;
}

// spec/bump.md#vectors
double length(const Vec3 &v, const char *what) {
    double l2 = dot(v, v);  // v is finite, so l2 is never NaN
    if (std::isinf(l2)) throw out_of_range(std::string("|") + what + "|^2 overflows binary64");
    double l = std::sqrt(l2);
    if (l == 0.0) throw degenerate(std::string(what) + " has zero length");
    return l;
}

Vec3 unit(const Vec3 &v, const char *what) { return div(v, length(v, what)); }

// spec/bump.md#blinn-normal
BlinnNormal blinn_normal(const Vec3 &pu, const Vec3 &pv, double bu, double bv, BlinnForm form) {
    check_vec(pu, "pu");
    check_vec(pv, "pv");
    check_num(bu, "bu");
    check_num(bv, "bv");
    Vec3 n = fin(cross(pu, pv), "N");
    // Both forms: the same domain for blinn_normal and exact_normal.
    double n_len = length(n, "N = Pu x Pv");
    Vec3 a = fin(cross(n, pv), "A");
    Vec3 b = fin(cross(n, pu), "B");
    Vec3 d = fin({bu * a.x - bv * b.x, bu * a.y - bv * b.y, bu * a.z - bv * b.z}, "D");
    // Blinn 1978 displaces along N/|N|: the same expansion divides D by |N|.
    if (form == BlinnForm::Unit) d = div(d, n_len);
    Vec3 n_prime = fin({n.x + d.x, n.y + d.y, n.z + d.z}, "N'");
    return {n, a, b, d, n_prime, n_len};
}

// spec/bump.md#exact-normal
ExactNormal exact_normal(const Vec3 &pu, const Vec3 &pv, const Vec3 &nu, const Vec3 &nv,
                         double b, double bu, double bv) {
    check_vec(pu, "pu");
    check_vec(pv, "pv");
    check_vec(nu, "nu");
    check_vec(nv, "nv");
    check_num(b, "b");
    check_num(bu, "bu");
    check_num(bv, "bv");
    Vec3 n = fin(cross(pu, pv), "N");
    length(n, "N = Pu x Pv");  // blinn_normal's check; the value is not used
    // P'u = Pu + Bu N + B Nu, P'v = Pv + Bv N + B Nv: no term dropped.
    Vec3 pu_prime = fin({(pu.x + bu * n.x) + b * nu.x, (pu.y + bu * n.y) + b * nu.y,
                         (pu.z + bu * n.z) + b * nu.z},
                        "P'u");
    Vec3 pv_prime = fin({(pv.x + bv * n.x) + b * nv.x, (pv.y + bv * n.y) + b * nv.y,
                         (pv.z + bv * n.z) + b * nv.z},
                        "P'v");
    Vec3 n_prime = fin(cross(pu_prime, pv_prime), "N'");
    return {n, pu_prime, pv_prime, n_prime};
}

// spec/bump.md#frame-params
const std::vector<std::pair<const char *, double>> &param_defaults(Surface surface) {
    static const std::vector<std::pair<const char *, double>> none{},
        sphere{{"radius", 280.0}},  // the lecture's radius = 280.0
        parabola{{"radius", 280.0}, {"height", 140.0}},
        cone{{"radius", 280.0}, {"height", 280.0}},
        wave{{"amplitude", 20.0}, {"wavelength", 128.0}};
    switch (surface) {
    case Surface::Plane: return none;
    case Surface::Sphere: return sphere;
    case Surface::Parabola: return parabola;
    case Surface::Cone: return cone;
    case Surface::Wave: return wave;
    }
    return none;
}

namespace {

// Defaults filled in, in the table's order; every invalid_argument check before the
// first range check.
std::vector<double> frame_params(Surface surface, const FrameParams &params) {
    const auto &defaults = param_defaults(surface);
    std::vector<double> out;
    for (const auto &[key, def] : defaults) {
        auto it = params.find(key);
        out.push_back(it == params.end() ? def : it->second);
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]))
            throw invalid(std::string("params.") + defaults[i].first + " must be finite");
    for (size_t i = 0; i < out.size(); ++i) {
        std::string key = defaults[i].first;
        // Sizes are positive; heights and amplitudes may be negative.
        if (key == "radius" || key == "wavelength") {
            if (!(SIZE_LO <= out[i] && out[i] <= SIZE_HI))
                throw out_of_range("params." + key + " must be in [2^-60, 2^60]");
        } else if (!(-SIZE_HI <= out[i] && out[i] <= SIZE_HI)) {
            throw out_of_range("|params." + key + "| must be at most 2^60");
        }
    }
    return out;
}

const Frame MISS{};

}  // namespace

// spec/bump.md#frame
Frame frame(Surface surface, double x, double y, const FrameParams &params) {
    check_num(x, "x");
    check_num(y, "y");
    std::vector<double> p = frame_params(surface, params);
    switch (surface) {
    case Surface::Plane: return plane_frame(x, y);
    case Surface::Sphere: return sphere_frame(x, y, p[0]);
    case Surface::Parabola: return parabola_frame(x, y, p[0], p[1]);
    case Surface::Cone: return cone_frame(x, y, p[0], p[1]);
    case Surface::Wave: return wave_frame(x, y, p[0], p[1]);
    }
    return MISS;  // unreachable
}

// spec/bump.md#plane: slide "Bump Map - Plane"; x and y come back bit for bit.
Frame plane_frame(double x, double y) {
    return {true,
            Vec3{x, y, 0.0},
            Vec3{0.0, 0.0, 1.0},
            Vec3{1.0, 0.0, 0.0},
            Vec3{0.0, 1.0, 0.0},
            x,
            y,
            Vec3{-1.0, 0.0, 0.0},  // the lecture's Du = -dP/duu (erratum 4)
            Vec3{0.0, 1.0, 0.0}};
}

// spec/bump.md#sphere
std::optional<Vec3> lecture_tangent(const Vec3 &w) {
    double l = std::sqrt(dot(w, w));
    if (l == 0.0) return std::nullopt;  // the lecture's Norm(0) is 0/0
    // -1*Norm(w): multiplying by -1 is negation, bit for bit.
    return Vec3{-(w.x / l), -(w.y / l), -(w.z / l)};
}

// spec/bump.md#sphere: slide "Bump Map Code - Big Sphere".
Frame sphere_frame(double x, double y, double r) {
    double d = (r * r - y * y) - x * x;  // radius*radius - y*y - x*x, left to right
    if (d < 0.0) return MISS;            // also d = -inf when a square overflows
    double z = std::sqrt(d);             // d is never -0.0: z is +0.0 on the rim
    Vec3 point{x, y, z};
    Vec3 n = unit(point, "(x, y, z)");
    // du = dP/duu = (z, 0, -x) K; dv = dP/dvv = (xy/s, -s, yz/s) K.
    Vec3 du{z * K, 0.0, (-x) * K};
    double s = std::sqrt(x * x + z * z);
    Vec3 dv = s == 0.0 ? Vec3{0.0, 0.0, y * K}  // a pole: the theta = 0 limit
                       : Vec3{((x * y) / s) * K, (-s) * K, ((y * z) / s) * K};
    double c = clamp(y / r, -1.0, 1.0);  // a guard: unreachable on a hit (spec/bump.md#sphere)
    double vv = (std::acos(c) * 360.0) / PI;
    double theta;
    if (z == 0.0)  // the rim, before any division: x/z would be +-inf, or 0/0 at a pole
        theta = x > 0.0 ? H : (x < 0.0 ? -H : 0.0);
    else
        theta = std::atan(x / z);
    double uu = ((H + theta) * 360.0) / PI;
    return {true,
            point,
            n,
            du,
            dv,
            uu,
            vv,
            lecture_tangent({z, 0.0, -x}),
            lecture_tangent({-(x * y), x * x + z * z, -(y * z)})};
}

// spec/bump.md#height-fields: P = (uu, vv, h(uu, vv)), uu = x, vv = y; right-handed.
Frame height_field_frame(double x, double y, double z, double hx, double hy) {
    Vec3 n = unit({-hx, -hy, 1.0}, "(-hx, -hy, 1)");
    return {true, Vec3{x, y, z}, n, Vec3{1.0, 0.0, hx}, Vec3{0.0, 1.0, hy}, x, y,
            std::nullopt, std::nullopt};
}

// spec/bump.md#height-fields: h = H (1 - (x^2 + y^2)/R^2).
Frame parabola_frame(double x, double y, double radius, double height) {
    double rr = radius * radius;
    double d2 = x * x + y * y;
    if (!(d2 <= rr)) return MISS;  // the rim hits; d2 = +inf misses
    double z = height * (1.0 - d2 / rr);
    double c = (2.0 * height) / rr;
    return height_field_frame(x, y, z, -(c * x), -(c * y));
}

// spec/bump.md#height-fields: h = H - (H/R) rho.
Frame cone_frame(double x, double y, double radius, double height) {
    double rr = radius * radius;
    double d2 = x * x + y * y;
    if (!(d2 <= rr)) return MISS;
    double rho = std::sqrt(d2);
    double m = height / radius;
    double z = height - m * rho;
    // The apex has no tangent plane: take the axis (also rho underflowing to 0).
    if (rho == 0.0) return height_field_frame(x, y, z, 0.0, 0.0);
    return height_field_frame(x, y, z, -((m * x) / rho), -((m * y) / rho));
}

// spec/bump.md#height-fields: h = (A/2) W(x 32/L).
Frame wave_frame(double x, double y, double amplitude, double wavelength) {
    double k = 32.0 / wavelength;
    double a = fin(x * k, "x * k");
    Profile w = wave(a);
    double z = (amplitude * w.h) / 2.0;
    double hx = ((amplitude * w.g) * k) / 2.0;
    return height_field_frame(x, y, z, hx, 0.0);
}

// spec/bump.md#cell
Cell cell(double w) {
    double m2 = std::fmod(w, 64.0);  // exact, the sign of w; never a floor formula
    if (m2 < 0.0) m2 = m2 + 64.0;    // one rounding; may land on 64.0
    if (m2 == 64.0) m2 = 0.0;        // w a hair below a multiple of 64
    if (m2 >= 32.0) return {m2 - 32.0, 1};  // exact (Sterbenz)
    if (m2 == 0.0) m2 = 0.0;                // -0.0 becomes +0.0
    return {m2, 0};
}

// spec/bump.md#wave
Profile wave(double x) {
    double m = cell(x).m;
    if (m < 16.0) return {(m * (16.0 - m)) / 32.0, (8.0 - m) / 16.0};
    double n = m - 16.0;  // exact
    // 0.0 - ..., not a negation: W(16) is +0.
    return {0.0 - (n * (16.0 - n)) / 32.0, (n - 8.0) / 16.0};
}

// spec/bump.md#dimples: slide "Bump Map Code - Dimples".
Bump dimples(double uu, double vv) {
    int64_t iu = c_rem(trunc_int32(uu), 30) - 15;
    int64_t iv = c_rem(trunc_int32(vv), 30) - 15;
    // Each int converted to double before its product; every step is exact.
    double r2 = (225.0 - static_cast<double>(iu) * static_cast<double>(iu)) -
                static_cast<double>(iv) * static_cast<double>(iv);
    if (r2 > 100.0) {  // strict: r2 == 100 is the flat rim
        double root = std::sqrt(r2);
        // The lecture's Bu = iu/sqrt(r2) is the gradient of b = 10 - sqrt(r2): a depression.
        return {10.0 - root, static_cast<double>(iu) / root, static_cast<double>(iv) / root};
    }
    return {0.0, 0.0, 0.0};
}

// spec/bump.md#patterns
Bump cap(double s, double t) {
    double q = (225.0 - s * s) - t * t;
    if (q > 100.0) {
        double r = std::sqrt(q);
        return {r - 10.0, (-s) / r, (-t) / r};
    }
    return {0.0, 0.0, 0.0};
}

Bump cup(double s, double t) {
    double q = (225.0 - s * s) - t * t;
    if (q > 100.0) {
        double r = std::sqrt(q);
        return {10.0 - r, s / r, t / r};
    }
    return {0.0, 0.0, 0.0};
}

Profile ridge(double s) {
    double d = 16.0 - std::fabs(s);  // fabs clears the sign bit
    if (d < 4.0) {
        double g = s > 0.0 ? d / 4.0 : (0.0 - d) / 4.0;
        return {(16.0 - d * d) / 8.0, g};
    }
    return {0.0, 0.0};
}

namespace {

struct Gradient {
    double bu, bv;
};

// spec/bump.md#patterns, ring_gradient(g, s, t, rho): the gradient of a radial height.
Gradient ring_gradient(double g, double s, double t, double rho) {
    if (rho == 0.0) return {0.0, 0.0};  // the centre (also rho underflowing to 0)
    return {(g * s) / rho, (g * t) / rho};
}

// spec/bump.md#patterns, dominant(s, t): c = max(|s|, |t|), a tie going to u.
struct Dominant {
    double c;
    bool along_u;
    double side;
};

Dominant dominant(double s, double t) {
    double as = std::fabs(s), at = std::fabs(t);
    if (as >= at) return {as, true, s};
    return {at, false, t};
}

Bump bevel(double b, bool along_u, double g) {
    return along_u ? Bump{b, g, 0.0} : Bump{b, 0.0, g};
}

}  // namespace

Bump waffle(double s, double t) {
    Dominant d = dominant(s, t);
    if (d.c < 8.0) return {-2.0, 0.0, 0.0};
    if (d.c < 12.0) return bevel((d.c - 12.0) / 2.0, d.along_u, d.side > 0.0 ? 0.5 : -0.5);
    return {0.0, 0.0, 0.0};
}

Bump squares(double s, double t) {
    Dominant d = dominant(s, t);
    if (d.c < 10.0) return {2.0, 0.0, 0.0};
    if (d.c < 14.0) return bevel((14.0 - d.c) / 2.0, d.along_u, d.side > 0.0 ? -0.5 : 0.5);
    return {0.0, 0.0, 0.0};
}

// spec/bump.md#pattern
Bump pattern(Pattern name, double uu, double vv) {
    if (std::isnan(uu) || std::isnan(vv)) throw invalid("uu and vv must not be NaN");
    // Both NaN checks come first; then only dimples' int cast sees an infinity.
    if (name == Pattern::Dimples) return dimples(uu, vv);
    check_num(uu, "uu");
    check_num(vv, "vv");
    switch (name) {
    case Pattern::HorizontalWave: {
        Profile w = wave(vv);
        return {w.h, 0.0, w.g};
    }
    case Pattern::VerticalWave: {
        Profile w = wave(uu);
        return {w.h, w.g, 0.0};
    }
    case Pattern::Ripple: {
        double r2 = fin(uu * uu + vv * vv, "uu^2 + vv^2");
        double rho = std::sqrt(r2);
        Profile w = wave(rho + 8.0);  // a crest at the centre: smooth there
        Gradient g = ring_gradient(w.g, uu, vv, rho);
        return {w.h, g.bu, g.bv};
    }
    default: break;
    }
    Cell cu = cell(uu), cv = cell(vv);
    double s = cu.m - 16.0, t = cv.m - 16.0;  // exact; a border is s = -16
    switch (name) {
    case Pattern::Spheres: return cap(s, t);
    case Pattern::DotsAndDimples: return cu.odd == cv.odd ? cap(s, t) : cup(s, t);
    case Pattern::Ripples: {
        double rho = std::sqrt(s * s + t * t);
        Profile w = wave(4.0 * rho + 8.0);
        Gradient g = ring_gradient(w.g, s, t, rho);
        return {w.h / 4.0, g.bu, g.bv};
    }
    case Pattern::Mesh: {
        Profile hs = ridge(s), ht = ridge(t);
        return {hs.h + ht.h, hs.g, ht.g};
    }
    case Pattern::Waffle: return waffle(s, t);
    default: return squares(s, t);
    }
}

// spec/bump.md#apply
Vec3 apply(const Vec3 &n, const Vec3 &du, const Vec3 &dv, double bu, double bv) {
    check_vec(n, "n");
    check_vec(du, "du");
    check_vec(dv, "dv");
    check_num(bu, "bu");
    check_num(bv, "bv");
    Vec3 m = unit(n, "n");
    Vec3 c = fin(cross(du, dv), "du x dv");
    double t = fin(dot(m, c), "n . (du x dv)");  // the signed area, +-|du x dv|
    if (t == 0.0) throw degenerate("du, dv and n span no volume");
    Vec3 a = fin(cross(m, dv), "n x dv");
    Vec3 b = fin(cross(m, du), "n x du");
    // Blinn's unit form with the signed t in place of |du x dv|, so that a left-handed
    // frame (the lecture's sphere) still raises along n.
    Vec3 d = fin({(bu * a.x - bv * b.x) / t, (bu * a.y - bv * b.y) / t, (bu * a.z - bv * b.z) / t},
                 "D");
    Vec3 p = fin({m.x + d.x, m.y + d.y, m.z + d.z}, "n + D");
    return unit(p, "n + D");
}

// spec/bump.md#apply-lecture
Vec3 apply_lecture(const Vec3 &n, const Vec3 &du, const Vec3 &dv, double bu, double bv) {
    check_vec(n, "n");
    check_vec(du, "du");
    check_vec(dv, "dv");
    check_num(bu, "bu");
    check_num(bv, "bv");
    Vec3 d = fin({bu * du.x - bv * dv.x, bu * du.y - bv * dv.y, bu * du.z - bv * dv.z}, "D");
    return fin({n.x + d.x, n.y + d.y, n.z + d.z}, "N + D");
}

// spec/bump.md#image-gradient
ImageGradient image_gradient(const Image &image, int64_t u, int64_t v, double scale, Edge edge) {
    check_image(image);
    check_num(scale, "scale");
    if (u < INT32_MIN || u > INT32_MAX) throw out_of_range("u is outside int32");
    if (v < INT32_MIN || v > INT32_MAX) throw out_of_range("v is outside int32");
    if (image.width == 0 || image.height == 0)
        throw degenerate("an empty image has no height to sample");
    return sample_gradient(image, u, v, scale, edge);
}

ImageGradient sample_gradient(const Image &image, int64_t u, int64_t v, double scale, Edge edge) {
    const int64_t w = image.width, h = image.height, ch = image.channels;
    const int64_t big_g = ch * image.maxval;  // the gray value of white
    auto edge_index = [edge](int64_t i, int64_t size) -> int64_t {
        if (edge == Edge::Wrap) return floor_mod(i, size);
        return i < 0 ? 0 : (i > size - 1 ? size - 1 : i);
    };
    // j counts rows up from the bottom (v up, like the plane's vv = y). All int64.
    auto gray = [&](int64_t i, int64_t j) -> int64_t {
        int64_t col = edge_index(i, w);
        int64_t row = (h - 1) - edge_index(j, h);
        int64_t base = (row * w + col) * ch;
        int64_t sum = 0;
        for (int64_t k = 0; k < ch; ++k) sum += image.pixels[static_cast<size_t>(base + k)];
        return sum;
    };
    // Differences on exact integers, then one division each, then the scale.
    int64_t d_u = gray(u + 1, v) - gray(u - 1, v);
    int64_t d_v = gray(u, v + 1) - gray(u, v - 1);
    double b = (static_cast<double>(gray(u, v)) / static_cast<double>(big_g)) * scale;
    double bu = (static_cast<double>(d_u) / static_cast<double>(2 * big_g)) * scale;
    double bv = (static_cast<double>(d_v) / static_cast<double>(2 * big_g)) * scale;
    return {b, bu, bv};
}

}  // namespace cgref::bump
