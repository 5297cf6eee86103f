// Hand-worked cases of spec/render.md and spec/ppm.md#encode at the library level.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cgref/ppm.h"
#include "cgref/render.h"
#include "testing.h"

using namespace cgref;
using namespace cgref::render;

TEST(Render, QuantiseRoundsHalfUpAfterTheClamp) {
    EXPECT_EQ(quantise(0.3), 77);   // 76.5 + 0.5 = 77.0; round-half-even would give 76
    EXPECT_EQ(quantise(0.7), 179);  // 178.5 + 0.5
    EXPECT_EQ(quantise(-0.0), 0);
    EXPECT_EQ(quantise(-5.0), 0);
    EXPECT_EQ(quantise(1.5), 255);
}

TEST(Render, ShadeLambertWithAmbient) {
    Vec3 up{0.0, 0.0, 1.0};
    EXPECT_EQ(shade(up, up, {1.0, 0.5, 0.0}, 0.2), (Pixel{255, 128, 0}));
    EXPECT_EQ(shade(up, {0.0, 0.0, -1.0}, {1.0, 1.0, 1.0}, 0.2), (Pixel{51, 51, 51}));
    EXPECT_EQ(shade(up, {1.0, 0.0, 1.0}, {1.0, 1.0, 1.0}, 0.0), (Pixel{180, 180, 180}));
    EXPECT_EQ(cgtest::error_code([&] { shade(up, {0, 0, 0}, {1, 1, 1}, 0.2); }), "degenerate");
    EXPECT_EQ(cgtest::error_code([&] { shade(up, up, {1, 1, 1}, 1.5); }), "invalid_argument");
}

TEST(Render, NearestHitAndTies) {
    Scene s;
    s.width = s.height = 1;
    s.view = {0.0, 0.0, 1.0, 1.0};
    s.ambient = 0.2;
    s.light = {0.0, 0.0, 1.0};
    SceneObject red, blue;
    red.color = {1.0, 0.0, 0.0};
    blue.color = {0.0, 0.0, 1.0};
    s.objects = {red, blue};
    EXPECT_EQ(scene(s).pixels, (std::vector<int64_t>{255, 0, 0}));  // a tie: the first listed
    s.objects[1].offset = {0.0, 0.0, 1.0};
    EXPECT_EQ(scene(s).pixels, (std::vector<int64_t>{0, 0, 255}));  // the larger z
}

TEST(Ppm, EncodePlainWrapsAt70) {
    Image img;
    img.width = 8;
    img.height = 1;
    img.pixels.assign(24, 255);
    std::vector<uint8_t> f = ppm::encode_ppm(img, ppm::Format::P3);
    std::string text(f.begin(), f.end());
    std::string line17;
    for (int i = 0; i < 17; ++i) line17 += (i ? " 255" : "255");
    EXPECT_EQ(text, "P3\n8 1\n255\n" + line17 + "\n255 255 255 255 255 255 255\n");
    EXPECT_EQ(ppm::decode_ppm(f).pixels.size(), 24u);
}
