// libFuzzer target for the PPM decoder (spec/ppm.md), built with
//   clang++ -fsanitize=fuzzer,address,undefined   (make fuzz-ppm)
//
// On every input it checks, besides "no crash, no sanitizer report":
//  1. decode_ppm either throws CgError malformed with one of the six details, or returns
//     an image with 1 <= width, height; width * height <= 2^24; channels 1 or 3 as the
//     magic says; 1 <= maxval <= 65535; width * height * channels samples, each <= maxval;
//  2. a decoded image written back in the plainest raw and plain layouts decodes to the
//     same image (a differential check of the raw and the plain reader);
//  3. the wire's base64 decoder: the input read as text either is rejected
//     (invalid_argument) or is canonical (re-encoding gives it back), and the canonical
//     encoding of the input decodes to the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "cgref/errors.h"
#include "cgref/ppm.h"
#include "wire.h"

namespace cgref::wire {
std::vector<uint8_t> decode_base64(const std::string &s, const std::string &what);
// wire_ppm.cpp's register_ppm_ops refers to arg(), defined in wire.cpp with the other
// areas' table; the target links wire_ppm.cpp alone, so it brings the same definition.
const json &arg(const json &args, const std::string &name) {
    if (!args.is_object() || !args.contains(name)) throw invalid("missing argument '" + name + "'");
    return args[name];
}
}  // namespace cgref::wire

namespace {

#define CHECK(cond)                                                                      \
    do {                                                                                 \
        if (!(cond)) {                                                                   \
            std::fprintf(stderr, "fuzz_ppm: property failed: %s (line %d)\n", #cond, __LINE__); \
            std::abort();                                                                \
        }                                                                                \
    } while (0)

const std::set<std::string> kDetails = {"bad_magic", "bad_header", "maxval_out_of_range",
                                        "sample_exceeds_maxval", "truncated", "too_large"};

std::string encode_base64(const uint8_t *p, size_t n) {
    static const char *A = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < n; i += 3) {
        uint32_t v = static_cast<uint32_t>(p[i]) << 16;
        if (i + 1 < n) v |= static_cast<uint32_t>(p[i + 1]) << 8;
        if (i + 2 < n) v |= p[i + 2];
        out += A[(v >> 18) & 63];
        out += A[(v >> 12) & 63];
        out += i + 1 < n ? A[(v >> 6) & 63] : '=';
        out += i + 2 < n ? A[v & 63] : '=';
    }
    return out;
}

std::vector<uint8_t> write_back(const cgref::ppm::Image &img, bool raw) {
    std::string magic = img.channels == 3 ? (raw ? "P6" : "P3") : (raw ? "P5" : "P2");
    std::string head = magic + "\n" + std::to_string(img.width) + " " + std::to_string(img.height) + "\n" +
                       std::to_string(img.maxval) + "\n";
    std::vector<uint8_t> out(head.begin(), head.end());
    for (uint16_t s : img.pixels) {
        if (raw) {
            if (img.maxval > 255) out.push_back(static_cast<uint8_t>(s >> 8));
            out.push_back(static_cast<uint8_t>(s & 0xFF));
        } else {
            std::string t = std::to_string(s) + "\n";
            out.insert(out.end(), t.begin(), t.end());
        }
    }
    return out;
}

void check_decode(const uint8_t *data, size_t size) {
    using namespace cgref::ppm;
    Image img;
    try {
        img = decode_ppm(Bytes{data, size});
    } catch (const cgref::CgError &e) {
        CHECK(e.code == "malformed");
        CHECK(e.detail && kDetails.count(*e.detail) == 1);
        return;
    }
    CHECK(size >= 2 && data[0] == 'P');
    CHECK(img.channels == ((data[1] == '6' || data[1] == '3') ? 3u : 1u));
    CHECK(img.width >= 1 && img.height >= 1);
    CHECK(static_cast<uint64_t>(img.width) * img.height <= LIMIT);
    CHECK(img.maxval >= 1 && img.maxval <= MAX_MAXVAL);
    CHECK(img.pixels.size() == static_cast<size_t>(img.width) * img.height * img.channels);
    for (uint16_t s : img.pixels) CHECK(s <= img.maxval);
    // A raw raster holds at least its samples' bytes: the decoder never made more
    // samples than the input could hold (no amplification).
    CHECK(img.pixels.size() <= size);
    if (img.pixels.size() <= 4096) {
        for (bool raw : {true, false}) {
            Image again = decode_ppm(write_back(img, raw));
            CHECK(again.width == img.width && again.height == img.height);
            CHECK(again.channels == img.channels && again.maxval == img.maxval);
            CHECK(again.pixels == img.pixels);
        }
    }
}

void check_base64(const uint8_t *data, size_t size) {
    std::string text(reinterpret_cast<const char *>(data), size);
    try {
        std::vector<uint8_t> bytes = cgref::wire::decode_base64(text, "data");
        CHECK(encode_base64(bytes.data(), bytes.size()) == text);
    } catch (const cgref::CgError &e) {
        CHECK(e.code == "invalid_argument");
    }
    std::vector<uint8_t> back = cgref::wire::decode_base64(encode_base64(data, size), "data");
    CHECK(back == std::vector<uint8_t>(data, data + size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    check_decode(data, size);
    check_base64(data, size);
    return 0;
}
