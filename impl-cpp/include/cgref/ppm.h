// PPM images: spec/ppm.md. Decodes netpbm P6, P3 (3 channels) and P5, P2 (1 channel)
// files, one function per spec section, reading the bytes left to right exactly as the
// pseudo-code does: the first failing check decides the malformed detail
// (spec/ppm.md#precedence). No JSON, no I/O.
//
// Safety: every byte access is bounds-checked against the input's size; numbers
// saturate instead of overflowing; nothing is allocated for the pixels before the size
// check (width * height <= 2^24) and, for a raw raster, before the raster's length check.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cgref/image.h"

namespace cgref::ppm {

constexpr uint32_t LIMIT = 1u << 24;        // width * height <= 2^24 pixels
constexpr uint32_t CAP = LIMIT + 1;         // numbers saturate here
constexpr uint32_t MAX_MAXVAL = 65535;

// The image object of spec/numerics.md: pixels flat, row-major, row 0 at the top,
// width * height * channels samples, each 0 ... maxval.
struct Image {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 0;
    uint32_t maxval = 0;
    std::vector<uint16_t> pixels;
};

// A read-only view of the file's bytes.
struct Bytes {
    const uint8_t *data = nullptr;
    size_t size = 0;
};

// spec/ppm.md#whitespace: exactly SP, TAB, LF, VT, FF, CR.
bool is_ws(uint8_t b);

// spec/ppm.md#comments: the byte at or after pos once comments are removed.
struct TextByte {
    bool end;      // the data ended (possibly inside a comment)
    uint8_t b;     // the byte, when !end
    size_t next;   // the position just after it, when !end
};
TextByte text_byte(Bytes d, size_t pos);

// spec/ppm.md#magic: "P6", "P3", "P5" or "P2"; returns the magic's second byte.
char read_magic(Bytes d);

// spec/ppm.md#numbers
size_t skip_whitespace(Bytes d, size_t pos);
struct Number {
    uint32_t value;  // saturated at CAP
    size_t next;     // just after the whitespace byte that ends the number
};
Number read_number(Bytes d, size_t pos);

// spec/ppm.md#header (pos: just after the magic)
struct Header {
    uint32_t width, height, maxval;
    size_t raster;   // just after the single whitespace byte after maxval
};
Header read_header(Bytes d, size_t pos);

// spec/ppm.md#raw-raster and #plain-raster: n = width * height * channels.
std::vector<uint16_t> read_raw_raster(Bytes d, size_t pos, size_t n, uint32_t maxval);
std::vector<uint16_t> read_plain_raster(Bytes d, size_t pos, size_t n, uint32_t maxval);

// spec/ppm.md#decode. Throws CgError("malformed", ..., detail).
Image decode_ppm(Bytes d);
Image decode_ppm(const std::vector<uint8_t> &data);

// spec/ppm.md#encode: the unique P6 or P3 file of a colour image (an image object as the
// texture ops take it); invalid_argument for a bad, gray or empty image.
enum class Format { P6, P3 };
const char *to_string(Format f);
std::vector<uint8_t> encode_ppm(const cgref::Image &img, Format format);

}  // namespace cgref::ppm
