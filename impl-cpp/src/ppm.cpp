// spec/ppm.md: see include/cgref/ppm.h.
#include "cgref/ppm.h"
#include "cgref/texture.h"

#include <algorithm>

#include "cgref/errors.h"

namespace cgref::ppm {

namespace {

constexpr uint8_t CR = 0x0D, LF = 0x0A, HASH = '#';

bool is_digit(uint8_t b) { return b >= '0' && b <= '9'; }

[[noreturn]] void fail(const char *detail, const std::string &message) {
    throw malformed(detail, message);
}

}  // namespace

bool is_ws(uint8_t b) {
    return b == 0x20 || b == 0x09 || b == 0x0A || b == 0x0B || b == 0x0C || b == 0x0D;
}

TextByte text_byte(Bytes d, size_t pos) {
    while (pos < d.size && d.data[pos] == HASH) {
        ++pos;
        while (pos < d.size && d.data[pos] != CR && d.data[pos] != LF) ++pos;
        if (pos == d.size) return {true, 0, pos};  // a comment running to the end of the data
        ++pos;                                     // its CR or LF belongs to the comment
    }
    if (pos >= d.size) return {true, 0, pos};
    return {false, d.data[pos], pos + 1};
}

char read_magic(Bytes d) {
    if (d.size < 1) fail("truncated", "the data is empty");
    if (d.data[0] != 'P') fail("bad_magic", "the first byte is not 'P'");
    if (d.size < 2) fail("truncated", "the data ends inside the magic number");
    char m = static_cast<char>(d.data[1]);
    if (m != '2' && m != '3' && m != '5' && m != '6')
        fail("bad_magic", "unsupported magic number (P2, P3, P5, P6 are read)");
    return m;
}

size_t skip_whitespace(Bytes d, size_t pos) {
    for (;;) {
        TextByte r = text_byte(d, pos);
        if (r.end || !is_ws(r.b)) return pos;
        pos = r.next;
    }
}

Number read_number(Bytes d, size_t pos) {
    TextByte r = text_byte(d, pos);
    if (r.end) fail("truncated", "the data ends where a number is needed");
    if (!is_digit(r.b)) fail("bad_header", "a byte that is not a digit where a number is needed");
    uint32_t v = 0;
    while (!r.end && is_digit(r.b)) {
        v = v * 10 + static_cast<uint32_t>(r.b - '0');  // v <= CAP before: at most 167772179
        if (v > LIMIT) v = CAP;
        pos = r.next;
        r = text_byte(d, pos);
    }
    if (r.end) fail("truncated", "the data ends right after a number");
    if (!is_ws(r.b)) fail("bad_header", "a number is followed by a byte that is not whitespace");
    return {v, r.next};
}

Header read_header(Bytes d, size_t pos) {
    TextByte r = text_byte(d, pos);
    if (r.end) fail("truncated", "the data ends after the magic number");
    if (!is_ws(r.b)) fail("bad_header", "no whitespace after the magic number");
    Number w = read_number(d, skip_whitespace(d, pos));
    if (w.value == 0) fail("bad_header", "the width is zero");
    if (w.value > LIMIT) fail("too_large", "the width exceeds 2^24");
    Number h = read_number(d, skip_whitespace(d, w.next));
    if (h.value == 0) fail("bad_header", "the height is zero");
    if (h.value > LIMIT) fail("too_large", "the height exceeds 2^24");
    // Both <= 2^24 here, so the 64-bit product is below 2^48.
    if (static_cast<uint64_t>(w.value) * h.value > LIMIT)
        fail("too_large", std::to_string(w.value) + " x " + std::to_string(h.value) +
                              " exceeds 2^24 pixels");
    Number m = read_number(d, skip_whitespace(d, h.next));
    if (m.value < 1 || m.value > MAX_MAXVAL) fail("maxval_out_of_range", "maxval must be 1 ... 65535");
    return {w.value, h.value, m.value, m.next};
}

std::vector<uint16_t> read_raw_raster(Bytes d, size_t pos, size_t n, uint32_t maxval) {
    const size_t size = maxval < 256 ? 1 : 2;
    // pos <= d.size always (it is just after a byte that was read); n * size < 2^27.
    if (pos > d.size || d.size - pos < n * size)
        fail("truncated", "the raster needs " + std::to_string(n * size) + " bytes");
    const uint8_t *p = d.data + pos;
    std::vector<uint16_t> pixels(n);  // only now: the data holds at least n bytes
    for (size_t i = 0; i < n; ++i) {
        uint32_t s = size == 1 ? p[i] : (static_cast<uint32_t>(p[2 * i]) << 8) | p[2 * i + 1];
        if (s > maxval)
            fail("sample_exceeds_maxval", "sample " + std::to_string(i) + " is " + std::to_string(s) +
                                              ", above maxval " + std::to_string(maxval));
        pixels[i] = static_cast<uint16_t>(s);
    }
    return pixels;
}

std::vector<uint16_t> read_plain_raster(Bytes d, size_t pos, size_t n, uint32_t maxval) {
    std::vector<uint16_t> pixels;
    // Each sample takes at least a digit and a whitespace byte: never reserve more than
    // the data could hold.
    size_t rest = pos <= d.size ? d.size - pos : 0;
    pixels.reserve(std::min(n, rest / 2 + 1));
    for (size_t i = 0; i < n; ++i) {
        Number s = read_number(d, skip_whitespace(d, pos));
        if (s.value > maxval)
            fail("sample_exceeds_maxval", "sample " + std::to_string(i) + " is above maxval " +
                                              std::to_string(maxval));
        pixels.push_back(static_cast<uint16_t>(s.value));
        pos = s.next;
    }
    return pixels;
}

Image decode_ppm(Bytes d) {
    char magic = read_magic(d);
    uint32_t channels = (magic == '6' || magic == '3') ? 3 : 1;
    Header h = read_header(d, 2);
    size_t n = static_cast<size_t>(h.width) * h.height * channels;  // <= 3 * 2^24
    Image img;
    img.width = h.width;
    img.height = h.height;
    img.channels = channels;
    img.maxval = h.maxval;
    if (magic == '6' || magic == '5')
        img.pixels = read_raw_raster(d, h.raster, n, h.maxval);
    else
        img.pixels = read_plain_raster(d, h.raster, n, h.maxval);
    return img;
}

Image decode_ppm(const std::vector<uint8_t> &data) {
    return decode_ppm(Bytes{data.data(), data.size()});
}

// --- spec/ppm.md#encode ---

namespace {

constexpr size_t LINE_MAX = 70;  // ppm(5): no line longer than 70 characters

void append(std::vector<uint8_t> &out, const std::string &text) {
    out.insert(out.end(), text.begin(), text.end());
}

}  // namespace

const char *to_string(Format f) { return f == Format::P6 ? "P6" : "P3"; }

std::vector<uint8_t> encode_ppm(const cgref::Image &img, Format format) {
    cgref::check_image(img);
    if (img.channels != 3) throw cgref::invalid("ppm.encode writes colour images (channels 3)");
    if (img.width < 1 || img.height < 1 || img.width * img.height > static_cast<int64_t>(LIMIT))
        throw cgref::invalid("width and height must be at least 1 and width * height at most 2^24");
    std::vector<uint8_t> out;
    append(out, std::string(format == Format::P6 ? "P6" : "P3") + "\n" + std::to_string(img.width) +
                    " " + std::to_string(img.height) + "\n" + std::to_string(img.maxval) + "\n");
    if (format == Format::P6) {
        for (int64_t sample : img.pixels) {
            if (img.maxval >= 256) out.push_back(static_cast<uint8_t>(sample >> 8));
            out.push_back(static_cast<uint8_t>(sample & 0xFF));
        }
        return out;
    }
    size_t line = 0;
    for (size_t i = 0; i < img.pixels.size(); ++i) {
        std::string token = std::to_string(img.pixels[i]);
        append(out, token);
        line += token.size();
        bool last = i + 1 == img.pixels.size();
        if (last || line + 1 + std::to_string(img.pixels[i + 1]).size() > LINE_MAX) {
            out.push_back('\n');
            line = 0;
        } else {
            out.push_back(' ');
            line += 1;
        }
    }
    return out;
}

}  // namespace cgref::ppm
