// Procedural and image textures: spec/texture.md, one function per spec section, in
// the spec's operation order. The uv mappings (plane, triangle, sphere) are in uv.h.
#pragma once

#include <cstdint>

#include "cgref/clip.h"  // Window: the spec's window type (spec/numerics.md)
#include "cgref/image.h"

namespace cgref {

// spec/texture.md#conventions: the stripe and check period and half-period.
constexpr int64_t PERIOD = 50, HALF = 25;

// `lecture` is the slide's (int)x % n; `periodic` its seamless floor-modulus fix.
enum class TextureMode { Lecture, Periodic };
const char *to_string(TextureMode m);

enum class StripeColor { Red, Blue };
const char *to_string(StripeColor c);

enum class CheckColor { Cyan, Magenta };
const char *to_string(CheckColor c);

// A texel index as the lecture's myImage[h][v] takes it: h the column (left to right),
// v the row (row 0 at the top). tile's [i, j] is [h, v].
struct Texel {
    int64_t h, v;
};

struct RGB {
    double r, g, b;
};

// spec/texture.md#floor-int32: floor(x) as an int32, the floor counterpart of
// trunc_int32. NaN is invalid_argument (checked first); infinite or outside int32 after
// flooring, out_of_range: floor_int32(-2147483648.5) fails where trunc_int32 does not.
int32_t floor_int32(double x);

// spec/texture.md#conventions, dim(n): a width or height in [1, 2147483647], else
// invalid_argument. A dimension is never cast from a double.
void check_dim(int64_t n, const char *name);

// spec/texture.md#stripes
StripeColor stripes(double x, TextureMode mode);

// spec/texture.md#checks
CheckColor checks(double x, double y, TextureMode mode);

// spec/texture.md#tile: lecture mode returns C's negative index for x <= -1 on purpose;
// texture.sample is where the out-of-bounds access is rejected.
Texel tile(double x, double y, int64_t width, int64_t height, TextureMode mode);

// spec/texture.md#stretch: the nearest texel of a width x height image stretched
// upright over `region` (y up), clamped to the edge texels.
// Orientation::Tile puts row 0 along ymin, rows growing with y, as `tile` does.
enum class Orientation { Upright, Tile };
const char *to_string(Orientation o);
Texel stretch(double x, double y, const Window &region, int64_t width, int64_t height,
              Orientation orientation = Orientation::Upright);

// spec/texture.md#sample: the structural rules of a valid image; any failure is
// invalid_argument. Shared with bump.image_gradient.
void check_image(const Image &img);

// spec/texture.md#sample, clip(r): <= 0 becomes +0.0 (never -0.0), > 1 becomes 1.0.
double clip_unit(double r);

// spec/texture.md#sample: myImage[h][v] scaled by full_factor / maxval and clipped.
RGB sample(const Image &img, int64_t h, int64_t v, double full_factor);

// sample's lookup after its validation, for a caller that checked the image once
// (spec/render.md#textures); out_of_range outside the image, as sample.
RGB texel(const Image &img, int64_t h, int64_t v, double full_factor);

}  // namespace cgref
