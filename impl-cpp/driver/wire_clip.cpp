// Protocol bindings of the clip ops (spec/ops/clip.json).
#include "cgref/clip.h"
#include "wire.h"

namespace cgref::wire {

namespace {

// The encode overloads below extend wire.h's (double, Point2, Vec3, Texel, optional).
using wire::encode;

json encode(Boundary b) { return to_string(b); }
json encode(const std::optional<Boundary> &b) { return b ? encode(*b) : json(nullptr); }

json encode(const CohenSutherlandResult &r) {
    json steps = json::array();
    for (const ClipStep &s : r.steps)
        steps.push_back({{"boundary", to_string(s.boundary)},
                         {"endpoint", to_string(s.endpoint)},
                         {"point", encode(s.point)}});
    return {{"accepted", r.accepted},
            {"p0", encode(r.p0)},
            {"p1", encode(r.p1)},
            {"steps", steps}};
}

json encode(const std::array<LbPq, 4> &pq) {
    json out = json::array();
    for (const LbPq &e : pq) out.push_back(json::array({encode(e.p), encode(e.q)}));
    return out;
}

json encode(const LbRuleResult &r) {
    return {{"action", to_string(r.action)}, {"t", encode(r.t)}};
}

json encode(const LiangBarskyResult &r) {
    return {{"accepted", r.accepted},
            {"t0", encode(r.t0)},
            {"t1", encode(r.t1)},
            {"t0_boundary", encode(r.t0_boundary)},
            {"t1_boundary", encode(r.t1_boundary)},
            {"p0", encode(r.p0)},
            {"p1", encode(r.p1)},
            {"reject_boundary", encode(r.reject_boundary)}};
}

// Arguments are decoded into locals, in the order the op lists them, so the first
// bad one is the one reported (C++ leaves the order of call arguments unspecified).
json segment_op(const json &a, json (*f)(const Point2 &, const Point2 &, const Window &)) {
    Point2 p0 = point(a, "p0");
    Point2 p1 = point(a, "p1");
    Window w = window(a, "window");
    return f(p0, p1, w);
}

}  // namespace

void register_clip_ops(OpTable &ops) {
    ops["clip.outcode"] = [](const json &a) {
        Point2 p = point(a, "point");
        Window w = window(a, "window");
        // `numbering` is optional, checked after point and window (spec/clip.md#outcode-numbering).
        static const Numbering kNumberings[] = {Numbering::Spec, Numbering::Lecture};
        Numbering n = optional_enumeration(a, "numbering", kNumberings, Numbering::Spec);
        return json(renumber_outcode(outcode(p, w), n));
    };
    ops["clip.cs_classify"] = [](const json &a) {
        return segment_op(a, [](const Point2 &p0, const Point2 &p1, const Window &w) {
            return json(to_string(cs_classify(p0, p1, w)));
        });
    };
    ops["clip.cohen_sutherland"] = [](const json &a) {
        return segment_op(a, [](const Point2 &p0, const Point2 &p1, const Window &w) {
            return encode(cohen_sutherland(p0, p1, w));
        });
    };
    ops["clip.lb_pq"] = [](const json &a) {
        return segment_op(a, [](const Point2 &p0, const Point2 &p1, const Window &w) {
            return encode(lb_pq(p0, p1, w));
        });
    };
    ops["clip.lb_rule"] = [](const json &a) {
        double p = number(a, "p");
        double q = number(a, "q");
        return encode(lb_rule(p, q));
    };
    ops["clip.liang_barsky"] = [](const json &a) {
        return segment_op(a, [](const Point2 &p0, const Point2 &p1, const Window &w) {
            return encode(liang_barsky(p0, p1, w));
        });
    };
    ops["clip.window_to_viewport"] = [](const json &a) {
        Point2 p = point(a, "point");
        Window w = window(a, "window");
        Window v = window(a, "viewport");
        return encode(window_to_viewport(p, w, v));
    };
}

}  // namespace cgref::wire
