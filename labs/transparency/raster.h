#pragma once
// Given code of the transparency lab: triangles in window space, the fragment
// generator, and the framebuffer that keeps RGBA and depth per pixel.
//
// Window space, pixel centres, the tie rule (why it matters here: a pixel
// covered by both triangles of a shared edge would be blended twice) and the
// 8-bit rounding are the framework's, docs/conventions.md; the fragments come
// from its rasterizer, gfx::rasterize (gfx/raster.h). Depth runs from -1
// (back, the far plane) to 0 (front, the near plane), as in the zbuffer lab:
// a LARGER depth is NEARER the viewer.
#include <gfx/image.h>
#include <gfx/raster.h>

#include <cmath>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <limits>
#include <vector>

namespace transparency {

struct Vertex {
    glm::vec3 position;  // window x, window y, depth in [-1 back, 0 front]
    glm::vec4 rgba;      // straight (not premultiplied) colour and opacity alpha
};

struct Triangle {
    Vertex v[3];
};

// One sample of a triangle at a pixel centre.
struct Fragment {
    int x = 0, y = 0;    // window pixel (y up)
    float depth = 0.0f;  // interpolated, in [-1, 0]
    glm::vec4 rgba{0.0f};
};

// Depth of "no fragment here": behind everything, even the far plane.
inline constexpr float depth_none = -std::numeric_limits<float>::infinity();

// Calls emit(const Fragment&) for every pixel centre of `tri` inside `clip`
// (the image, or a tile of it), row by row from the bottom, left to right.
// Depth and colour are interpolated linearly in window space, a + t (b - a),
// from the corners to each row's two edge crossings and across the row.
// Triangles with zero area or a NaN/Inf coordinate emit nothing; fragments
// with depth outside [-1, 0] are clipped (the near and far planes).
template <class Emit>
void for_each_fragment(const Triangle& tri, const gfx::PixelRect& clip, Emit&& emit) {
    // What is interpolated: floats only, so gfx::LerpFields does it.
    struct Varying {
        float depth;
        glm::vec4 rgba;
    };
    gfx::WindowVertex<Varying> corner[3];
    for (int i = 0; i < 3; ++i) {
        const Vertex& v = tri.v[i];
        if (!std::isfinite(v.position.z)) return;
        corner[i] = {v.position.x, v.position.y, {v.position.z, v.rgba}};
    }
    gfx::rasterize(corner[0], corner[1], corner[2], clip, [&](int x, int y, const Varying& f) {
        if (!(f.depth >= -1.0f && f.depth <= 0.0f)) return;
        emit(Fragment{x, y, f.depth, f.rgba});
    });
}

// The same over the whole width x height image.
template <class Emit>
void for_each_fragment(const Triangle& tri, int width, int height, Emit&& emit) {
    for_each_fragment(tri, gfx::PixelRect{0, 0, width, height}, emit);
}

// A pixel of the framebuffer: its colour and the depth of what it holds.
struct Pixel {
    glm::vec4 rgba{0.0f, 0.0f, 0.0f, 1.0f};
    float depth = depth_none;
};

// RGBA and depth per pixel, addressed in window coordinates (y up).
class Framebuffer {
  public:
    Framebuffer(int width, int height, glm::vec4 background = {0.0f, 0.0f, 0.0f, 1.0f});
    int width() const { return width_; }
    int height() const { return height_; }
    glm::vec4 background() const { return background_; }
    Pixel& at(int x, int y) { return pixels_[index(x, y)]; }
    const Pixel& at(int x, int y) const { return pixels_[index(x, y)]; }
    // Every pixel back to the background colour and depth_none.
    void clear();
    // The image, top row first, through gfx::to_rgba8 (clamp, floor(255 v + 0.5),
    // NaN -> 0). A NaN or Inf channel is also counted and reported on stderr.
    gfx::ImageRgba8 to_image() const;
    // The same, with each pixel's alpha shown as grey (R = G = B = A, opaque).
    gfx::ImageRgba8 alpha_image() const;

  private:
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(x);
    }
    int width_, height_;
    glm::vec4 background_;
    std::vector<Pixel> pixels_;
};

}  // namespace transparency
