#pragma once
// The image value of spec/numerics.md, shared by ppm.decode, texture.sample and
// bump.image_gradient: pixels flat, row-major, row 0 at the top, samples as stored
// (not rescaled). The fields are wide enough to hold anything the wire can decode, so
// each op's own checks (spec/texture.md#sample) decide what is valid.

#include <cstdint>
#include <vector>

namespace cgref {

struct Image {
    int64_t width = 0;
    int64_t height = 0;
    int64_t channels = 3;
    int64_t maxval = 255;
    std::vector<int64_t> pixels;
};

}  // namespace cgref
