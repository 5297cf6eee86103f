// Rendering the lecture's pictures: spec/render.md, one function per spec section.
// Frames, patterns, perturbed normals, texels and mappings are the functions of bump.h,
// texture.h and uv.h; this area adds the light model, the pixel grid and the nearest hit.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "cgref/bump.h"
#include "cgref/clip.h"
#include "cgref/image.h"
#include "cgref/texture.h"
#include "cgref/uv.h"
#include "cgref/vec3.h"

namespace cgref::render {

constexpr int64_t MAX_SIDE = 4096;

using Colour = std::array<double, 3>;
using Pixel = std::array<int64_t, 3>;

enum class TextureKind { Stripes, Checks, Tile, Stretch, Sphere, Triangle };
const char *to_string(TextureKind k);

struct Texture {
    TextureKind kind = TextureKind::Stripes;
    TextureMode mode = TextureMode::Periodic;           // stripes, checks, tile
    Image image;                                         // tile, stretch, sphere, triangle
    Window region{0.0, 0.0, 0.0, 0.0};                   // stretch
    SphereVariant variant = SphereVariant::Atan2;        // sphere
    Vec3 a{0, 0, 0}, b{0, 0, 0}, c{0, 0, 0};             // triangle corners
    Point2 ta{0, 0}, tb{0, 0}, tc{0, 0};                 // and their texture coordinates
};

// A gray image as a height map (spec/bump.md#image-gradient) at floor(uu), floor(vv).
struct BumpImage {
    Image image;
    double scale = 0.0;
    bump::Edge edge = bump::Edge::Wrap;
};

struct SceneObject {
    bump::Surface surface = bump::Surface::Plane;
    bump::FrameParams params;
    Vec3 offset{0.0, 0.0, 0.0};
    std::optional<Window> extent;
    Colour color{0.0, 0.0, 0.0};
    std::optional<bump::Pattern> pattern;
    std::optional<Texture> texture;
    std::optional<BumpImage> bump_image;
};

struct Scene {
    int64_t width = 0, height = 0;
    Window view{0.0, 0.0, 0.0, 0.0};
    Colour background{0.0, 0.0, 0.0};
    double ambient = 0.0;
    Vec3 light{0.0, 0.0, 0.0};
    std::vector<SceneObject> objects;
};

// spec/render.md#quantise: floor(clamp(c) * 255 + 0.5).
int64_t quantise(double c);

// spec/render.md#shade
Pixel shade(const Vec3 &n, const Vec3 &light, const Colour &color, double ambient);

// spec/render.md#validation: the value rules, in the spec's order.
void check_scene(const Scene &s);

// spec/render.md#camera
struct Steps {
    double sx, sy;
};
Steps pixel_steps(const Scene &s);
Point2 pixel(const Scene &s, const Steps &steps, int64_t col, int64_t row);

// spec/render.md#pixel
Pixel render_pixel(const Scene &s, const Steps &steps, int64_t col, int64_t row);

// spec/render.md#scene: width x height x 3 samples, maxval 255, row 0 at the top.
Image scene(const Scene &s);

}  // namespace cgref::render
