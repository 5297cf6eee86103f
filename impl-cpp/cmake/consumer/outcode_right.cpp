// clip.outcode through the installed reference library: every vector must pass.
#include <cgref/clip.h>
#include <cgref/errors.h>
#include <cgspec/gtest.h>

using cgspec::json;
using cgspec::number;

static cgref::Point2 point(const json &v) {
    if (!v.is_array() || v.size() != 2) throw cgspec::SpecError("invalid_argument", "point: two numbers");
    return {number(v[0]), number(v[1])};
}

static cgref::Window window(const json &v) {
    if (!v.is_object()) throw cgspec::SpecError("invalid_argument", "window: an object");
    return {number(v.at("xmin")), number(v.at("ymin")), number(v.at("xmax")), number(v.at("ymax"))};
}

static json outcode(const json &args) {
    try {
        cgref::Point2 p = point(args.at("point"));
        cgref::Window w = window(args.at("window"));
        // `numbering` is optional, checked after point and window (spec/clip.md#outcode-numbering)
        cgref::Numbering n = cgref::Numbering::Spec;
        if (args.contains("numbering")) {
            const json &v = args.at("numbering");
            if (v == "lecture") n = cgref::Numbering::Lecture;
            else if (v != "spec") throw cgspec::SpecError("invalid_argument", "numbering: spec or lecture");
        }
        return cgref::renumber_outcode(cgref::outcode(p, w), n);
    } catch (const cgref::CgError &e) {
        throw cgspec::SpecError(e.code, e.what(), e.detail);
    }
}

CGSPEC_VECTOR_TESTS(Outcode, "clip.outcode", outcode);
