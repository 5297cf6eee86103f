// Protocol bindings of the ppm ops (spec/ops/ppm.json): canonical base64 in, the image
// object out.
#include <cstdint>
#include <string>
#include <vector>

#include "cgref/errors.h"
#include "cgref/ppm.h"
#include "wire.h"

namespace cgref::wire {

namespace {

int b64_value(unsigned char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

}  // namespace

// spec/ppm.md#base64: standard alphabet, padded, canonical (unused bits zero), nothing else.
std::vector<uint8_t> decode_base64(const std::string &s, const std::string &what) {
    if (s.size() % 4 != 0) throw invalid(what + " is not padded base64 (length not a multiple of 4)");
    std::vector<uint8_t> out;
    out.reserve(s.size() / 4 * 3);
    for (size_t i = 0; i < s.size(); i += 4) {
        const bool last = i + 4 == s.size();
        int v[4];
        int pad = 0;
        for (int k = 0; k < 4; ++k) {
            unsigned char c = static_cast<unsigned char>(s[i + k]);
            if (c == '=' && last && k >= 2) {
                v[k] = 0;
                ++pad;
                continue;
            }
            if (pad > 0) throw invalid(what + " has characters after its padding");
            v[k] = b64_value(c);
            if (v[k] < 0) throw invalid(what + " has a character outside the base64 alphabet");
        }
        uint32_t quad = (static_cast<uint32_t>(v[0]) << 18) | (static_cast<uint32_t>(v[1]) << 12) |
                        (static_cast<uint32_t>(v[2]) << 6) | static_cast<uint32_t>(v[3]);
        if (pad == 2 && (v[1] & 0x0F) != 0) throw invalid(what + " is not canonical base64");
        if (pad == 1 && (v[2] & 0x03) != 0) throw invalid(what + " is not canonical base64");
        out.push_back(static_cast<uint8_t>(quad >> 16));
        if (pad < 2) out.push_back(static_cast<uint8_t>(quad >> 8));
        if (pad < 1) out.push_back(static_cast<uint8_t>(quad));
    }
    return out;
}

namespace {

json encode(const ppm::Image &img) {
    json pixels = json::array();
    pixels.get_ref<json::array_t &>().reserve(img.pixels.size());
    for (uint16_t s : img.pixels) pixels.push_back(s);
    return {{"width", img.width},
            {"height", img.height},
            {"channels", img.channels},
            {"maxval", img.maxval},
            {"pixels", std::move(pixels)}};
}

// RFC 4648 section 4, padded: the canonical form decode_base64 accepts.
std::string encode_base64(const std::vector<uint8_t> &bytes) {
    static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t n = static_cast<uint32_t>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) n |= static_cast<uint32_t>(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) n |= bytes[i + 2];
        out.push_back(kAlphabet[(n >> 18) & 63]);
        out.push_back(kAlphabet[(n >> 12) & 63]);
        out.push_back(i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=');
        out.push_back(i + 2 < bytes.size() ? kAlphabet[n & 63] : '=');
    }
    return out;
}

}  // namespace

void register_ppm_ops(OpTable &ops) {
    ops["ppm.encode"] = [](const json &a) {
        Image img = image(a, "image");
        static const ppm::Format kFormats[] = {ppm::Format::P6, ppm::Format::P3};
        return json(encode_base64(ppm::encode_ppm(img, enumeration(a, "format", kFormats))));
    };
    ops["ppm.decode"] = [](const json &a) {
        const json &v = arg(a, "data");
        if (!v.is_string()) throw invalid("data must be a base64 string");
        std::vector<uint8_t> bytes = decode_base64(v.get_ref<const std::string &>(), "data");
        return encode(ppm::decode_ppm(bytes));
    };
}

}  // namespace cgref::wire
