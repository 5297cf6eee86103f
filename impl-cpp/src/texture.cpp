#include "cgref/texture.h"

#include <cmath>
#include <string>

#include "cgref/errors.h"
#include "cgref/numerics.h"

namespace cgref {

const char *to_string(TextureMode m) { return m == TextureMode::Lecture ? "lecture" : "periodic"; }
const char *to_string(StripeColor c) { return c == StripeColor::Red ? "red" : "blue"; }
const char *to_string(Orientation o) { return o == Orientation::Upright ? "upright" : "tile"; }
const char *to_string(CheckColor c) { return c == CheckColor::Cyan ? "cyan" : "magenta"; }

// spec/texture.md#floor-int32
int32_t floor_int32(double x) {
    if (std::isnan(x)) throw invalid("NaN where an int is needed");
    if (std::isinf(x)) throw out_of_range("an infinite value converted to int");
    // Check the floored value before converting: the cast is undefined out of range.
    // Both bounds are exact doubles, so the comparison is exact.
    double f = std::floor(x);
    if (f < -2147483648.0 || f > 2147483647.0)
        throw out_of_range("floor(" + format_double(x) + ") is outside int32");
    return static_cast<int32_t>(f);
}

// spec/texture.md#conventions, dim(n)
void check_dim(int64_t n, const char *name) {
    if (n < 1 || n > 2147483647)
        throw invalid(std::string(name) + " must be an integer in [1, 2147483647]");
}

namespace {

// Infinity is left to the conversion, which calls it out_of_range (spec/numerics.md).
void require_not_nan(double x, const char *name) {
    if (std::isnan(x)) throw invalid(std::string(name) + " is NaN");
}

// The lecture's `(int)x % n` (truncating cast, C remainder) or its seamless fix. Both
// stay in int32 for n in [1, 2147483647]: a % n lies in (-n, n), r + n in (0, n).
int64_t cell_index(double x, int64_t n, TextureMode mode) {
    if (mode == TextureMode::Lecture) return c_rem(trunc_int32(x), n);
    return floor_mod(floor_int32(x), n);
}

// spec/texture.md#stretch, cell(t, n). Clamped on the double first, so the conversion
// only sees [0, n), where floor equals truncation and no cast can fail; -0.0 gives 0.
int64_t cell(double t, int64_t n) {
    if (t < 0) return 0;
    if (t >= static_cast<double>(n)) return n - 1;
    return static_cast<int64_t>(std::floor(t));
}

}  // namespace

// spec/texture.md#stripes
StripeColor stripes(double x, TextureMode mode) {
    require_not_nan(x, "x");
    int64_t r = cell_index(x, PERIOD, mode);
    // In lecture mode r <= 0 for every x <= -1, so the whole negative side is red.
    return r < HALF ? StripeColor::Red : StripeColor::Blue;
}

// spec/texture.md#checks (erratum 1: the slide's >= 235 is >= 25).
CheckColor checks(double x, double y, TextureMode mode) {
    require_not_nan(x, "x");
    require_not_nan(y, "y");
    int64_t rx = cell_index(x, PERIOD, mode);  // x before y: only the message differs
    int64_t ry = cell_index(y, PERIOD, mode);
    if ((rx < HALF && ry < HALF) || (rx >= HALF && ry >= HALF)) return CheckColor::Cyan;
    return CheckColor::Magenta;
}

// spec/texture.md#tile
Texel tile(double x, double y, int64_t width, int64_t height, TextureMode mode) {
    require_not_nan(x, "x");
    require_not_nan(y, "y");
    check_dim(width, "width");
    check_dim(height, "height");
    int64_t i = cell_index(x, width, mode);
    int64_t j = cell_index(y, height, mode);
    return {i, j};
}

// spec/texture.md#stretch
Texel stretch(double x, double y, const Window &region, int64_t width, int64_t height,
              Orientation orientation) {
    if (!std::isfinite(x) || !std::isfinite(y)) throw invalid("x and y must be finite");
    validate_window(region, "region");  // four finite bounds, not inverted
    check_dim(width, "width");
    check_dim(height, "height");
    double rw = region.xmax - region.xmin;
    double rh = region.ymax - region.ymin;
    if (!std::isfinite(rw) || !std::isfinite(rh))
        throw out_of_range("the region's extent overflows binary64");
    if (rw == 0 || rh == 0) throw degenerate("zero-width or zero-height region");
    double ox = x - region.xmin;
    // rows go down from the top edge, or (tile) up from the bottom one
    double oy = orientation == Orientation::Upright ? region.ymax - y : y - region.ymin;
    // Divide first, then scale: (ox / rw) * width and (ox * width) / rw differ in the
    // last bit, and so can the cell at a knife edge.
    double sx = ox / rw;
    double sy = oy / rh;
    double tx = sx * static_cast<double>(width);
    double ty = sy * static_cast<double>(height);
    for (double s : {ox, oy, sx, sy, tx, ty})
        if (!std::isfinite(s)) throw out_of_range("a stretch intermediate overflows binary64");
    int64_t i = cell(tx, width);
    int64_t j = cell(ty, height);
    return {i, j};
}

// spec/texture.md#sample (a valid image)
void check_image(const Image &img) {
    if (img.width < 0 || img.width > 2147483647 || img.height < 0 || img.height > 2147483647)
        throw invalid("image width and height must be in [0, 2147483647]");
    if (img.channels != 1 && img.channels != 3) throw invalid("image.channels must be 1 or 3");
    if (img.maxval < 1 || img.maxval > 65535) throw invalid("image.maxval must be in [1, 65535]");
    // (2^31 - 1)^2 * 3 overflows int64 but not uint64.
    uint64_t count = static_cast<uint64_t>(img.width) * static_cast<uint64_t>(img.height) *
                     static_cast<uint64_t>(img.channels);
    if (static_cast<uint64_t>(img.pixels.size()) != count)
        throw invalid("image.pixels has the wrong length");
    for (int64_t s : img.pixels)
        if (s < 0 || s > img.maxval)
            throw invalid("image sample is not an integer in [0, maxval]");
}

// spec/texture.md#sample, clip(r)
double clip_unit(double r) {
    if (r <= 0.0) return 0.0;  // also turns -0.0 into +0.0
    if (r > 1.0) return 1.0;
    return r;
}

// spec/texture.md#sample
RGB sample(const Image &img, int64_t h, int64_t v, double full_factor) {
    check_image(img);
    if (!std::isfinite(full_factor)) throw invalid("full_factor must be finite");
    return texel(img, h, v, full_factor);
}

RGB texel(const Image &img, int64_t h, int64_t v, double full_factor) {
    // An index outside the array C indexes; also every index into an empty image.
    if (!(0 <= h && h < img.width && 0 <= v && v < img.height))
        throw out_of_range("texel (" + std::to_string(h) + ", " + std::to_string(v) +
                           ") is outside the " + std::to_string(img.width) + " x " +
                           std::to_string(img.height) + " image");
    // [h][v] is column h, row v of the row-major pixels; exact, since the index is
    // below pixels.size().
    int64_t base = (v * img.width + h) * img.channels;
    double sr, sg, sb;
    if (img.channels == 3) {
        sr = static_cast<double>(img.pixels[base]);
        sg = static_cast<double>(img.pixels[base + 1]);
        sb = static_cast<double>(img.pixels[base + 2]);
    } else {
        sr = sg = sb = static_cast<double>(img.pixels[base]);  // gray: one sample for all three
    }
    // maxval, not the lecture's 255 after a (byte) cast: identical for 8-bit images.
    double m = static_cast<double>(img.maxval);
    return {clip_unit(full_factor * (sr / m)), clip_unit(full_factor * (sg / m)),
            clip_unit(full_factor * (sb / m))};
}

}  // namespace cgref
