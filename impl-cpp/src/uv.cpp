#include "cgref/uv.h"

#include <cmath>
#include <string>

#include "cgref/errors.h"
#include "cgref/numerics.h"

namespace cgref {

const char *to_string(SphereVariant v) { return v == SphereVariant::Lecture ? "lecture" : "atan2"; }

namespace {

void require_finite(const Vec3 &a, const char *name) {
    if (!finite(a)) throw invalid(std::string(name) + " has a non-finite component");
}

void require_finite(const Point2 &a, const char *name) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y))
        throw invalid(std::string(name) + " has a non-finite component");
}

}  // namespace

// spec/texture.md#plane-basis
PlaneBasis plane_basis(const Vec3 &n, const Vec3 &p0, const Vec3 &p1) {
    require_finite(n, "n");
    require_finite(p0, "p0");
    require_finite(p1, "p1");
    double nn = dot(n, n);
    Vec3 d = sub(p1, p0);
    double dd = dot(d, d);
    if (!std::isfinite(nn) || !finite(d) || !std::isfinite(dd))
        throw out_of_range("|n|^2, p1 - p0 or |p1 - p0|^2 overflows binary64");
    // A square below 2^-1022 has too few bits to normalise; the test is also the zero test.
    if (nn < MIN_NORMAL) throw degenerate("zero (or subnormal-length) normal");
    if (dd < MIN_NORMAL) throw degenerate("p1 = p0 (or closer than 1.5e-154)");
    Vec3 N = div(n, std::sqrt(nn));
    // Project p1 - p0 onto the plane (Gram-Schmidt), so u is perpendicular to N even
    // when the two points are not exactly in the plane. A product, then a subtraction.
    double k = dot(d, N);
    Vec3 w{d.x - k * N.x, d.y - k * N.y, d.z - k * N.z};
    // Project again: one pass leaves ~eps/sin(angle) along N; twice is enough.
    double k2 = dot(w, N);
    w = {w.x - k2 * N.x, w.y - k2 * N.y, w.z - k2 * N.z};
    double ww = dot(w, w);
    // The squared sine of the angle between d and N, ww / dd <= SIN2_MIN, undivided.
    if (ww <= SIN2_MIN * dd || ww < MIN_NORMAL)
        throw degenerate("p1 - p0 is parallel to the normal");
    Vec3 u = div(w, std::sqrt(ww));
    Vec3 v = cross(N, u);  // not renormalised: unit to rounding already
    return {u, v, N};
}

// spec/texture.md#plane-coords
Point2 plane_coords(const Vec3 &p, const Vec3 &p0, const Vec3 &u, const Vec3 &v) {
    require_finite(p, "p");
    require_finite(p0, "p0");
    require_finite(u, "u");
    require_finite(v, "v");
    Vec3 d = sub(p, p0);
    if (!finite(d)) throw out_of_range("p - p0 overflows binary64");
    double uu = dot(u, u);
    double vv = dot(v, v);
    double uv = dot(u, v);
    // Written as !(... <= ...) so an overflowing uu (infinite) is a bad basis, not
    // out_of_range: the comparison is false for it.
    if (!(std::fabs(uu - 1.0) <= ORTHO_TOL && std::fabs(vv - 1.0) <= ORTHO_TOL &&
          std::fabs(uv) <= ORTHO_TOL))
        throw degenerate("u, v are not an orthonormal basis");
    // The dot products drop the component along N: an off-plane P gets its projection's.
    double a = dot(d, u);
    double b = dot(d, v);
    if (!std::isfinite(a) || !std::isfinite(b))
        throw out_of_range("a plane coordinate overflows binary64");
    return {a, b};
}

// spec/texture.md#triangle ([RTCD] 3.4: Cramer's rule on the 2x2 Gram system).
TriangleUV triangle(const Vec3 &a, const Vec3 &b, const Vec3 &c, const Vec3 &p,
                    const Point2 &ta, const Point2 &tb, const Point2 &tc) {
    require_finite(a, "a");
    require_finite(b, "b");
    require_finite(c, "c");
    require_finite(p, "p");
    require_finite(ta, "ta");
    require_finite(tb, "tb");
    require_finite(tc, "tc");
    Vec3 v0 = sub(b, a), v1 = sub(c, a), v2 = sub(p, a);
    double d00 = dot(v0, v0);
    double d01 = dot(v0, v1);
    double d11 = dot(v1, v1);
    double d20 = dot(v2, v0);
    double d21 = dot(v2, v1);
    double m = d00 * d11;
    double q = d01 * d01;
    double denom = m - q;  // |v0 x v1|^2, by Lagrange's identity
    if (!finite(v0) || !finite(v1) || !finite(v2))
        throw out_of_range("a triangle edge overflows binary64");
    for (double s : {d00, d01, d11, d20, d21, m, q, denom})
        if (!std::isfinite(s)) throw out_of_range("a triangle intermediate overflows binary64");
    // The squared sine of the angle at A against SIN2_MIN, undivided; a subnormal
    // denominator keeps too few bits to divide by.
    if (denom <= SIN2_MIN * m || denom < MIN_NORMAL) throw degenerate("zero-area triangle");
    double beta = (d11 * d20 - d01 * d21) / denom;   // weight of B
    double gamma = (d00 * d21 - d01 * d20) / denom;  // weight of C
    double alpha = (1.0 - beta) - gamma;             // weight of A, last
    double s = (alpha * ta.x + beta * tb.x) + gamma * tc.x;
    double t = (alpha * ta.y + beta * tb.y) + gamma * tc.y;
    // Everything after the degenerate test flows into these five through + - x and a
    // division by the finite non-zero denom, so they catch every overflow.
    for (double r : {alpha, beta, gamma, s, t})
        if (!std::isfinite(r))
            throw out_of_range("a barycentric coordinate or uv overflows binary64");
    bool inside = alpha >= 0 && beta >= 0 && gamma >= 0;  // closed; -0.0 >= 0 holds
    return {{alpha, beta, gamma}, {s, t}, inside};
}

// spec/texture.md#sphere
Texel sphere(const Vec3 &center, double radius, const Vec3 &point, int64_t width,
             int64_t height, SphereVariant variant) {
    require_finite(center, "center");
    if (!std::isfinite(radius)) throw invalid("radius must be finite");
    require_finite(point, "point");
    check_dim(width, "width");
    check_dim(height, "height");
    Vec3 dp = sub(point, center);
    double s = dot(dp, dp);
    if (!finite(dp) || !std::isfinite(s))
        throw out_of_range("point - center or its square overflows binary64");
    if (!(radius > 0)) throw degenerate("radius must be positive");
    if (s < MIN_NORMAL) throw degenerate("point too close to the centre for the tolerance test");
    double dist = std::sqrt(s);
    if (!(std::fabs(dist - radius) <= SPHERE_TOL * radius))
        throw degenerate("point is not on the sphere");
    double dx = dp.x, dy = dp.y, dz = dp.z;
    // -0.0 -> +0.0, so the atan2 seam belongs to +pi (spec/texture.md#sphere-zero).
    if (dx == 0) dx = 0.0;
    // |y| may exceed R by the tolerance or a rounding; acos is NaN past +-1.
    double ratio = clamp(dy / radius, -1.0, 1.0);
    double phi = std::acos(ratio);  // libm; +0 at the north pole (y = +R)
    double vr, hr;
    if (variant == SphereVariant::Lecture) {
        double theta;
        if (dz != 0)
            theta = std::atan(dx / dz);  // libm; dx / dz may be +-Infinity: atan gives +-pi/2
        else if (dx > 0)
            theta = PI_2;  // z = 0 (erratum 3): the limit from the front, z > 0
        else if (dx < 0)
            theta = -PI_2;
        else
            theta = 0.0;  // a pole: longitude undefined
        vr = (phi * static_cast<double>(height)) / PI;
        hr = ((theta + PI_2) * static_cast<double>(width)) / PI;
    } else {
        double theta;
        if (dx == 0 && dz == 0)
            theta = 0.0;  // a pole
        else
            theta = std::atan2(dx, dz);  // libm; in [-pi, pi], 0 toward +z, +pi/2 toward +x
        vr = (phi * static_cast<double>(height)) / PI;
        hr = ((theta + PI) * static_cast<double>(width)) / TWO_PI;
    }
    // C's assignment of a double to an int, toward zero; it cannot fail here (vr and hr
    // lie in [0, n + 1)), but it is still the checked cast.
    int64_t v = trunc_int32(vr);
    int64_t h = trunc_int32(hr);
    // The clamps, then the flips, in integers.
    if (v < 0)
        v = 0;
    else if (v >= height)
        v = height - 1;
    v = height - v - 1;
    if (h < 0)
        h = 0;
    else if (h >= width)
        h = width - 1;
    h = width - h - 1;
    return {h, v};
}

}  // namespace cgref
