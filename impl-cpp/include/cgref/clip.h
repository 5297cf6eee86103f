// 2D line clipping: spec/clip.md, one function per spec section, in the spec's
// operation order. y points up (the top edge is ymax); the window is closed.
#pragma once

#include <array>
#include <optional>
#include <vector>

namespace cgref {

struct Point2 {
    double x, y;
};

// An axis-aligned rectangle, y up; also used for viewports.
struct Window {
    double xmin, ymin, xmax, ymax;
};

// Outcode bits (spec/clip.md, conventions; errata 3 on the slide's numbering).
constexpr int TOP = 8, BOTTOM = 4, RIGHT = 2, LEFT = 1;

enum class Boundary { Top, Left, Bottom, Right };
const char *to_string(Boundary b);

// spec/clip.md#validation
void validate_point(const Point2 &p, const char *name = "point");
void validate_window(const Window &w, const char *name = "window");

// spec/clip.md#clip-domain: the six Liang-Barsky differences must be finite.
void clip_domain(const Point2 &p0, const Point2 &p1, const Window &w);

// spec/clip.md#outcode
int outcode(const Point2 &p, const Window &w);

// spec/clip.md#outcode-numbering: the spec's code in the slide's numbering
// (above 8, left 4, below 2, right 1), or as is.
enum class Numbering { Spec, Lecture };
const char *to_string(Numbering n);
int renumber_outcode(int code, Numbering numbering);

// spec/clip.md#cs-classify
enum class CsClass { Accept, Reject, Clip };
const char *to_string(CsClass c);
CsClass cs_classify(const Point2 &p0, const Point2 &p1, const Window &w);

// spec/clip.md#cohen-sutherland
enum class Endpoint { P0, P1 };
const char *to_string(Endpoint e);

struct ClipStep {
    Boundary boundary;
    Endpoint endpoint;
    Point2 point;
};

struct CohenSutherlandResult {
    bool accepted;
    std::optional<Point2> p0, p1;  // empty when rejected
    std::vector<ClipStep> steps;
};

// spec/clip.md#cs-intersect: r is the endpoint being replaced, o the other one.
Point2 cs_intersect(const Point2 &r, const Point2 &o, Boundary boundary, const Window &w);

CohenSutherlandResult cohen_sutherland(Point2 p0, Point2 p1, const Window &w);

// spec/clip.md#lb-pq: t*p <= q for one boundary.
struct LbPq {
    double p, q;
};
// In the order left, right, bottom, top.
std::array<LbPq, 4> lb_pq(const Point2 &p0, const Point2 &p1, const Window &w);

// spec/clip.md#lb-rule
enum class LbAction { ReplaceV0, ReplaceV1, NoChange, Reject };
const char *to_string(LbAction a);

struct LbRuleResult {
    LbAction action;
    std::optional<double> t;  // q / p; empty when p == 0
};

// One boundary's rule against the current parameter interval [t0, t1].
LbRuleResult lb_rule_step(double p, double q, double t0, double t1);
LbRuleResult lb_rule(double p, double q);

// spec/clip.md#liang-barsky
struct LiangBarskyResult {
    bool accepted;
    std::optional<double> t0, t1;
    std::optional<Boundary> t0_boundary, t1_boundary;
    std::optional<Point2> p0, p1;
    std::optional<Boundary> reject_boundary;
};

// spec/clip.md#lb-endpoint: `original` if no boundary set t, else the point at t on
// the input segment p0 + t d, d = (dx, dy), with the boundary coordinate exact.
Point2 lb_endpoint(const Point2 &original, std::optional<Boundary> boundary, double t,
                   const Point2 &p0, const Point2 &d, const Window &w);

LiangBarskyResult liang_barsky(const Point2 &p0, const Point2 &p1, const Window &w);

// spec/clip.md#window-to-viewport
Point2 window_to_viewport(const Point2 &p, const Window &w, const Window &v);

}  // namespace cgref
