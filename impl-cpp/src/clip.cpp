#include "cgref/clip.h"

#include <cmath>
#include <string>

#include "cgref/errors.h"
#include "cgref/numerics.h"

namespace cgref {

const char *to_string(Boundary b) {
    switch (b) {
    case Boundary::Top: return "top";
    case Boundary::Left: return "left";
    case Boundary::Bottom: return "bottom";
    case Boundary::Right: return "right";
    }
    return "?";
}

const char *to_string(CsClass c) {
    switch (c) {
    case CsClass::Accept: return "accept";
    case CsClass::Reject: return "reject";
    case CsClass::Clip: return "clip";
    }
    return "?";
}

const char *to_string(Numbering n) { return n == Numbering::Spec ? "spec" : "lecture"; }

const char *to_string(Endpoint e) { return e == Endpoint::P0 ? "p0" : "p1"; }

const char *to_string(LbAction a) {
    switch (a) {
    case LbAction::ReplaceV0: return "replace_v0";
    case LbAction::ReplaceV1: return "replace_v1";
    case LbAction::NoChange: return "no_change";
    case LbAction::Reject: return "reject";
    }
    return "?";
}

// spec/clip.md#validation
void validate_point(const Point2 &p, const char *name) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw invalid(std::string(name) + " has a non-finite coordinate");
}

void validate_window(const Window &w, const char *name) {
    for (double v : {w.xmin, w.ymin, w.xmax, w.ymax})
        if (!std::isfinite(v)) throw invalid(std::string(name) + " has a non-finite bound");
    // Zero width or height is a valid (segment or point) window; only inverted is not.
    if (w.xmin > w.xmax || w.ymin > w.ymax) throw invalid(std::string(name) + " is inverted");
}

// spec/clip.md#clip-domain
void clip_domain(const Point2 &p0, const Point2 &p1, const Window &w) {
    // The Liang-Barsky p and q values, and q for the reversed segment too, so the domain
    // does not depend on direction; every later intermediate is bounded by one of them.
    for (double v : {p1.x - p0.x, p1.y - p0.y, p0.x - w.xmin, w.xmax - p0.x, p0.y - w.ymin,
                     w.ymax - p0.y, p1.x - w.xmin, w.xmax - p1.x, p1.y - w.ymin, w.ymax - p1.y})
        if (std::isinf(v)) throw out_of_range("a coordinate difference overflows binary64");
}

namespace {

// The outcode of an already validated point. Strict comparisons: a point on the
// border has no bit for that edge (closed window), and -0.0 == 0.0.
int region(const Point2 &p, const Window &w) {
    int code = 0;
    if (p.y > w.ymax)
        code |= TOP;
    else if (p.y < w.ymin)
        code |= BOTTOM;
    if (p.x > w.xmax)
        code |= RIGHT;
    else if (p.x < w.xmin)
        code |= LEFT;
    return code;
}

void validate_segment(const Point2 &p0, const Point2 &p1, const Window &w) {
    validate_point(p0, "p0");
    validate_point(p1, "p1");
    validate_window(w);
}

}  // namespace

// spec/clip.md#outcode-numbering
int renumber_outcode(int code, Numbering numbering) {
    if (numbering == Numbering::Spec) return code;
    return (code & TOP) | ((code & BOTTOM) ? 2 : 0) | ((code & RIGHT) ? 1 : 0) |
           ((code & LEFT) ? 4 : 0);
}

// spec/clip.md#outcode
int outcode(const Point2 &p, const Window &w) {
    validate_point(p);
    validate_window(w);
    return region(p, w);
}

// spec/clip.md#cs-classify (errata 1 and 4): only comparisons, so no clip domain.
CsClass cs_classify(const Point2 &p0, const Point2 &p1, const Window &w) {
    int c0 = outcode(p0, w), c1 = outcode(p1, w);
    if ((c0 | c1) == 0) return CsClass::Accept;
    if ((c0 & c1) != 0) return CsClass::Reject;
    return CsClass::Clip;
}

// spec/clip.md#cs-intersect
Point2 cs_intersect(const Point2 &r, const Point2 &o, Boundary boundary, const Window &w) {
    // t is formed first so it stays in [0, 1] after rounding (no overflowing product);
    // the denominator is nonzero because r is strictly outside the boundary and o is not.
    // The boundary coordinate is set exactly; the other is clamped into the span of the
    // two current endpoints, which only undoes rounding (spec/clip.md#cs-lemma).
    switch (boundary) {
    case Boundary::Top: {
        double t = (w.ymax - r.y) / (o.y - r.y);
        double x = r.x + t * (o.x - r.x);
        return {clamp_between(x, r.x, o.x), w.ymax};
    }
    case Boundary::Bottom: {
        double t = (w.ymin - r.y) / (o.y - r.y);
        double x = r.x + t * (o.x - r.x);
        return {clamp_between(x, r.x, o.x), w.ymin};
    }
    case Boundary::Left: {
        double t = (w.xmin - r.x) / (o.x - r.x);
        double y = r.y + t * (o.y - r.y);
        return {w.xmin, clamp_between(y, r.y, o.y)};
    }
    case Boundary::Right: {
        double t = (w.xmax - r.x) / (o.x - r.x);
        double y = r.y + t * (o.y - r.y);
        return {w.xmax, clamp_between(y, r.y, o.y)};
    }
    }
    return r;  // unreachable
}

// spec/clip.md#cohen-sutherland
CohenSutherlandResult cohen_sutherland(Point2 p0, Point2 p1, const Window &w) {
    validate_segment(p0, p1, w);
    clip_domain(p0, p1, w);
    struct {
        Boundary boundary;
        int bit;
    } const order[] = {{Boundary::Top, TOP},
                       {Boundary::Left, LEFT},
                       {Boundary::Bottom, BOTTOM},
                       {Boundary::Right, RIGHT}};
    std::vector<ClipStep> steps;
    for (const auto &[boundary, bit] : order) {
        // The trivial test before each boundary, on the current endpoints.
        int c0 = region(p0, w), c1 = region(p1, w);
        if ((c0 | c1) == 0) return {true, p0, p1, steps};
        if ((c0 & c1) != 0) return {false, std::nullopt, std::nullopt, steps};
        // Both outside this boundary would share its bit, so at most one is replaced.
        if (c0 & bit) {
            p0 = cs_intersect(p0, p1, boundary, w);
            steps.push_back({boundary, Endpoint::P0, p0});
        } else if (c1 & bit) {
            p1 = cs_intersect(p1, p0, boundary, w);
            steps.push_back({boundary, Endpoint::P1, p1});
        }
    }
    // Both endpoints are inside now (spec/clip.md#cs-lemma).
    return {true, p0, p1, steps};
}

// spec/clip.md#lb-pq
std::array<LbPq, 4> lb_pq(const Point2 &p0, const Point2 &p1, const Window &w) {
    validate_segment(p0, p1, w);
    clip_domain(p0, p1, w);
    double dx = p1.x - p0.x, dy = p1.y - p0.y;
    // -dx is a negation, not p0.x - p1.x: it is -0.0 when x0 == x1.
    return {{{-dx, p0.x - w.xmin},    // left:   xmin <= x0 + t*dx
             {dx, w.xmax - p0.x},     // right:  x0 + t*dx <= xmax
             {-dy, p0.y - w.ymin},    // bottom: ymin <= y0 + t*dy
             {dy, w.ymax - p0.y}}};   // top:    y0 + t*dy <= ymax
}

// spec/clip.md#lb-rule
LbRuleResult lb_rule_step(double p, double q, double t0, double t1) {
    if (p == 0) {
        // Parallel to the boundary: outside it (reject) or inside or on it (no change).
        return {q < 0 ? LbAction::Reject : LbAction::NoChange, std::nullopt};
    }
    double t = q / p;
    if (p < 0) {
        // Entering: a lower bound on t.
        if (t > t1) return {LbAction::Reject, t};
        if (t > t0) return {LbAction::ReplaceV0, t};
        return {LbAction::NoChange, t};
    }
    // Leaving: an upper bound on t.
    if (t < t0) return {LbAction::Reject, t};
    if (t < t1) return {LbAction::ReplaceV1, t};
    return {LbAction::NoChange, t};
}

LbRuleResult lb_rule(double p, double q) {
    if (!std::isfinite(p) || !std::isfinite(q)) throw invalid("p and q must be finite");
    LbRuleResult r = lb_rule_step(p, q, 0.0, 1.0);
    // q / p overflows when p is subnormal; a result never holds an infinite t.
    if (r.t && std::isinf(*r.t)) throw out_of_range("q/p overflows binary64");
    return r;
}

// spec/clip.md#lb-endpoint
Point2 lb_endpoint(const Point2 &original, std::optional<Boundary> boundary, double t,
                   const Point2 &p0, const Point2 &d, const Window &w) {
    // An unclipped endpoint is the input, clamped: inside, it comes back bit for bit
    // (never x0 + 0*dx, which loses -0.0); outside, which only happens when q/p rounded
    // to exactly 0 or 1, it lands on the border where the exact endpoint is.
    if (!boundary)
        return {clamp(original.x, w.xmin, w.xmax), clamp(original.y, w.ymin, w.ymax)};
    // The boundary coordinate is exact; the other is clamped into the window's range,
    // which only undoes rounding since the exact endpoint of an accepted segment is in
    // the closed window.
    switch (*boundary) {
    case Boundary::Left: return {w.xmin, clamp(p0.y + t * d.y, w.ymin, w.ymax)};
    case Boundary::Right: return {w.xmax, clamp(p0.y + t * d.y, w.ymin, w.ymax)};
    case Boundary::Bottom: return {clamp(p0.x + t * d.x, w.xmin, w.xmax), w.ymin};
    case Boundary::Top: return {clamp(p0.x + t * d.x, w.xmin, w.xmax), w.ymax};
    }
    return original;  // unreachable
}

// spec/clip.md#liang-barsky
LiangBarskyResult liang_barsky(const Point2 &p0, const Point2 &p1, const Window &w) {
    std::array<LbPq, 4> pq = lb_pq(p0, p1, w);  // validates and checks the clip domain
    const Point2 d{p1.x - p0.x, p1.y - p0.y};
    const Boundary order[] = {Boundary::Left, Boundary::Right, Boundary::Bottom,
                              Boundary::Top};
    double t0 = 0.0, t1 = 1.0;
    std::optional<Boundary> b0, b1;
    for (int i = 0; i < 4; ++i) {
        // An infinite t (subnormal p) is only compared, never stored: +-Infinity either
        // rejects or changes nothing, as the exact value would.
        LbRuleResult r = lb_rule_step(pq[i].p, pq[i].q, t0, t1);
        if (r.action == LbAction::Reject)
            return {false,        std::nullopt, std::nullopt, std::nullopt,
                    std::nullopt, std::nullopt, std::nullopt, order[i]};
        if (r.action == LbAction::ReplaceV0) {
            t0 = *r.t;
            b0 = order[i];
        } else if (r.action == LbAction::ReplaceV1) {
            t1 = *r.t;
            b1 = order[i];
        }
    }
    return {true,
            t0,
            t1,
            b0,
            b1,
            lb_endpoint(p0, b0, t0, p0, d, w),
            lb_endpoint(p1, b1, t1, p0, d, w),
            std::nullopt};
}

// spec/clip.md#window-to-viewport
Point2 window_to_viewport(const Point2 &p, const Window &w, const Window &v) {
    validate_point(p);
    validate_window(w);
    validate_window(v, "viewport");
    double ww = w.xmax - w.xmin, wh = w.ymax - w.ymin;
    double vw = v.xmax - v.xmin, vh = v.ymax - v.ymin;
    if (std::isinf(ww) || std::isinf(wh) || std::isinf(vw) || std::isinf(vh))
        throw out_of_range("a window or viewport extent overflows binary64");
    if (ww == 0 || wh == 0) throw degenerate("the window has zero width or height");
    double sx = vw / ww, sy = vh / wh;
    // The offset is formed before the scale, so w.xmin maps to v.xmin exactly.
    double ex = p.x - w.xmin, ey = p.y - w.ymin;
    double mx = ex * sx, my = ey * sy;
    double x = mx + v.xmin, y = my + v.ymin;
    for (double s : {sx, sy, ex, ey, mx, my, x, y})
        if (!std::isfinite(s)) throw out_of_range("the mapped point overflows binary64");
    return {x, y};
}

}  // namespace cgref
