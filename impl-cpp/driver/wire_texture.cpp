// Protocol bindings of the texture ops (spec/ops/texture.json).
#include "cgref/texture.h"
#include "wire.h"

namespace cgref::wire {

namespace {

// The encode overloads below extend wire.h's (double, Point2, Vec3, Texel, optional).
using wire::encode;

constexpr TextureMode kModes[] = {TextureMode::Lecture, TextureMode::Periodic};

json encode(const RGB &c) {
    return json::array({encode(c.r), encode(c.g), encode(c.b)});
}

}  // namespace

// Arguments are decoded into locals, in the order the op lists them, so the first bad
// one is the one reported (C++ leaves the order of call arguments unspecified). Every
// argument is decoded before the library runs, so a mistyped one is always
// invalid_argument, ahead of any out_of_range or degenerate the op itself raises.
void register_texture_ops(OpTable &ops) {
    ops["texture.stripes"] = [](const json &a) {
        double x = number(a, "x");
        TextureMode m = enumeration(a, "mode", kModes);
        return json(to_string(stripes(x, m)));
    };
    ops["texture.checks"] = [](const json &a) {
        double x = number(a, "x");
        double y = number(a, "y");
        TextureMode m = enumeration(a, "mode", kModes);
        return json(to_string(checks(x, y, m)));
    };
    ops["texture.tile"] = [](const json &a) {
        double x = number(a, "x");
        double y = number(a, "y");
        int64_t width = integer(a, "width");
        int64_t height = integer(a, "height");
        TextureMode m = enumeration(a, "mode", kModes);
        return encode(tile(x, y, width, height, m));
    };
    ops["texture.stretch"] = [](const json &a) {
        double x = number(a, "x");
        double y = number(a, "y");
        Window region = window(a, "region");
        int64_t width = integer(a, "width");
        int64_t height = integer(a, "height");
        // `orientation` is optional, checked last (spec/texture.md#stretch).
        static const Orientation kOrientations[] = {Orientation::Upright, Orientation::Tile};
        Orientation o = optional_enumeration(a, "orientation", kOrientations, Orientation::Upright);
        return encode(stretch(x, y, region, width, height, o));
    };
    ops["texture.sample"] = [](const json &a) {
        Image img = image(a, "image");
        int64_t h = integer(a, "h");  // an integer token beyond int64 is invalid_argument
        int64_t v = integer(a, "v");
        double full_factor = number(a, "full_factor");
        return encode(sample(img, h, v, full_factor));
    };
}

}  // namespace cgref::wire
