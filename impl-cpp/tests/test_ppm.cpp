// Hand-worked cases of spec/ppm.md, at the library level and through the wire.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cgref/errors.h"
#include "cgref/ppm.h"
#include "wire.h"

namespace cgref::wire {
std::vector<uint8_t> decode_base64(const std::string &s, const std::string &what);
}

using namespace cgref;
using namespace cgref::ppm;

namespace {

std::vector<uint8_t> B(const std::string &s) { return {s.begin(), s.end()}; }

// The malformed detail a decode raises, "ok" if it succeeds, "other" for anything else.
std::string detail(const std::string &s) {
    try {
        decode_ppm(B(s));
    } catch (const CgError &e) {
        return e.code == "malformed" && e.detail ? *e.detail : "other";
    }
    return "ok";
}

std::vector<uint16_t> pixels(const std::string &s) { return decode_ppm(B(s)).pixels; }

using P = std::vector<uint16_t>;

}  // namespace

TEST(Ppm, Whitespace) {
    const std::string ws = std::string(" \t\n\v\f\r");
    for (int b = 0; b < 256; ++b)
        EXPECT_EQ(is_ws(static_cast<uint8_t>(b)), ws.find(static_cast<char>(b)) != std::string::npos) << b;
}

TEST(Ppm, TextByte) {
    auto bytes = [](const std::string &s) { return Bytes{reinterpret_cast<const uint8_t *>(s.data()), s.size()}; };
    std::string a = "#x\nb", b = "#x\r\nb", c = "#no end", e;
    TextByte r = text_byte(bytes(a), 0);
    EXPECT_FALSE(r.end);
    EXPECT_EQ(r.b, 'b');
    EXPECT_EQ(r.next, 4u);
    r = text_byte(bytes(b), 0);
    EXPECT_EQ(r.b, '\n');  // the CR ends the comment, the LF stays
    EXPECT_TRUE(text_byte(bytes(c), 0).end);
    EXPECT_TRUE(text_byte(bytes(e), 0).end);
}

TEST(Ppm, ReadNumber) {
    std::string s = "2#c\n55\t";
    Number n = read_number(Bytes{reinterpret_cast<const uint8_t *>(s.data()), s.size()}, 0);
    EXPECT_EQ(n.value, 255u);
    EXPECT_EQ(n.next, s.size());
    std::string big(60, '9');
    big += ' ';
    EXPECT_EQ(read_number(Bytes{reinterpret_cast<const uint8_t *>(big.data()), big.size()}, 0).value, CAP);
}

TEST(Ppm, WellFormed) {
    ppm::Image img = decode_ppm(B(std::string("P6\n2 1\n255\n\xff\x00\x00\x00\x00\xff", 17)));
    EXPECT_EQ(img.width, 2u);
    EXPECT_EQ(img.height, 1u);
    EXPECT_EQ(img.channels, 3u);
    EXPECT_EQ(img.maxval, 255u);
    EXPECT_EQ(img.pixels, (P{255, 0, 0, 0, 0, 255}));
    EXPECT_EQ(pixels("P3 1 1 15\n15 0 7\n"), (P{15, 0, 7}));
    EXPECT_EQ(pixels(std::string("P5 2 1 1000\n\x03\xe8\x00\x01", 16)), (P{1000, 1}));
    EXPECT_EQ(decode_ppm(B("P2 1 2 9\n9\n0\n")).channels, 1u);
    EXPECT_EQ(pixels(std::string("P6\n2 1\n65535\n\x00\x00\x01\x00\xff\xff\x12\x34\x00\x01\x80\x00", 26)),
              (P{0, 256, 65535, 4660, 1, 32768}));
}

TEST(Ppm, Choices) {
    EXPECT_EQ(pixels("P3\v1\f1\v255\f1 2 3\v"), (P{1, 2, 3}));
    EXPECT_EQ(detail("P6 1 1 255#c\nABC"), "bad_header");
    EXPECT_EQ(pixels("P6 1 1 255#c\n\nABC"), (P{65, 66, 67}));
    EXPECT_EQ(decode_ppm(B("P3 1 1 25#c\n5 1 2 3\n")).maxval, 255u);
    EXPECT_EQ(detail("P6#c\n1 1 255\nABC"), "bad_header");
    EXPECT_EQ(detail("P6 +1 1 255\nABC"), "bad_header");
    EXPECT_EQ(detail("P6 2_1 1 255\nABC"), "bad_header");
    EXPECT_EQ(decode_ppm(B("P6 01 001 0000000000000255\nABC")).maxval, 255u);
    EXPECT_EQ(detail("P3 1 1 255\n1 2 3"), "truncated");
    EXPECT_EQ(pixels("P6 1 1 255\nABCP6 1 1 255\nDEF"), (P{65, 66, 67}));
    EXPECT_EQ(pixels("P6\r\n1 1\r\n255\r\nAB"), (P{10, 65, 66}));
    EXPECT_EQ(pixels("P6 1 1 255 #c\nABC"), (P{35, 99, 10}));
    EXPECT_EQ(pixels("P3 1 1 255\n1#x\n2 3 4\n"), (P{12, 3, 4}));
    EXPECT_EQ(detail("P6 0 1 255\n"), "bad_header");
    EXPECT_EQ(detail("P6 1 1 60\n\x3c\x3d\x3c"), "sample_exceeds_maxval");
    EXPECT_EQ(detail("P1 1 1\n1\n"), "bad_magic");
    EXPECT_EQ(detail("P61 1 255\nABC"), "bad_header");
    EXPECT_EQ(detail("P6 2x 1 255\n"), "bad_header");
}

TEST(Ppm, LimitsAndPrecedence) {
    EXPECT_EQ(detail(""), "truncated");
    EXPECT_EQ(detail("P"), "truncated");
    EXPECT_EQ(detail("X"), "bad_magic");
    EXPECT_EQ(detail("P6 4097 4096 255\n"), "too_large");
    EXPECT_EQ(detail("P6 4096 4096 255\n"), "truncated");
    EXPECT_EQ(detail("P6 65536 65536 255\n"), "too_large");
    EXPECT_EQ(detail("P6 99999999999999999999999 1 255\n"), "too_large");
    EXPECT_EQ(detail("P6 5000 5000 0\n"), "too_large");
    EXPECT_EQ(detail("P6 0 0 0"), "bad_header");
    EXPECT_EQ(detail("P6 1 1 0"), "truncated");
    EXPECT_EQ(detail("P6 1 1 0\n"), "maxval_out_of_range");
    EXPECT_EQ(detail("P6 1 1 65536\n"), "maxval_out_of_range");
    EXPECT_EQ(detail("P6 2 1 100\n\xff\xff\xff"), "truncated");
    EXPECT_EQ(detail("P3 2 1 255\n256 x\n"), "sample_exceeds_maxval");
    EXPECT_EQ(detail("P3 2 1 255\nx 256\n"), "bad_header");
    EXPECT_EQ(detail("P6\n1 1\n# no end"), "truncated");
}

TEST(Ppm, Base64) {
    using cgref::wire::decode_base64;
    EXPECT_EQ(decode_base64("", "d"), std::vector<uint8_t>{});
    EXPECT_EQ(decode_base64("QQ==", "d"), std::vector<uint8_t>{'A'});
    EXPECT_EQ(decode_base64("QUI=", "d"), (std::vector<uint8_t>{'A', 'B'}));
    EXPECT_EQ(decode_base64("QUJD", "d"), (std::vector<uint8_t>{'A', 'B', 'C'}));
    for (const char *bad : {"QR==", "QUJ=", "QUJ", "QQ=", "Q===", "=QQQ", "QQ==QQ==", " QQ=", "QQ=A", "-_8=", "QQ\n="}) {
        try {
            decode_base64(bad, "d");
            ADD_FAILURE() << bad << " was accepted";
        } catch (const CgError &e) {
            EXPECT_EQ(e.code, "invalid_argument") << bad;
        }
    }
}

TEST(Ppm, Wire) {
    const auto &ops = cgref::wire::op_table();
    auto fn = ops.at("ppm.decode");
    using cgref::wire::json;
    json img = fn(json{{"data", "UDUgMSAxIDI1NQoH"}});  // "P5 1 1 255\n\x07"
    EXPECT_EQ(img, (json{{"width", 1}, {"height", 1}, {"channels", 1}, {"maxval", 255}, {"pixels", {7}}}));
    for (const json &args : {json::object(), json{{"data", 5}}, json{{"data", nullptr}}, json{{"data", "QR=="}}}) {
        try {
            fn(args);
            ADD_FAILURE() << args.dump();
        } catch (const CgError &e) {
            EXPECT_EQ(e.code, "invalid_argument");
        }
    }
    try {
        fn(json{{"data", ""}});
        ADD_FAILURE();
    } catch (const CgError &e) {
        EXPECT_EQ(e.code, "malformed");
        EXPECT_EQ(e.detail.value_or(""), "truncated");
    }
}
