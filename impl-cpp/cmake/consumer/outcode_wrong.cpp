// A student's outcode with LEFT and RIGHT swapped: the vectors that need either bit fail.
#include <cgspec/gtest.h>

using cgspec::json;
using cgspec::number;

static json outcode(const json &args) {
    const json &p = args.at("point"), &w = args.at("window");
    double x = number(p.at(0)), y = number(p.at(1));
    int code = 0;
    if (y > number(w.at("ymax"))) code |= 8;
    if (y < number(w.at("ymin"))) code |= 4;
    if (x > number(w.at("xmax"))) code |= 1;   // the bug: RIGHT is 2
    if (x < number(w.at("xmin"))) code |= 2;   // and LEFT is 1
    return code;
}

CGSPEC_VECTOR_TESTS(Outcode, "clip.outcode", outcode);
