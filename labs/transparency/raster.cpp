#include "raster.h"

#include <gfx/camera.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "composite.h"

namespace transparency {
namespace {

bool finite(const glm::vec4& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

void report_nonfinite(std::size_t count) {
    // Written as 0 by to_unorm8, but a NaN is always a bug: say so.
    if (count > 0)
        std::fprintf(stderr, "warning: %zu pixels have a NaN or Inf channel (written as 0)\n",
                     count);
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, glm::vec4 background)
    : width_(width),
      height_(height),
      background_(background),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
              Pixel{background, depth_none}) {}

void Framebuffer::clear() {
    for (Pixel& p : pixels_) p = Pixel{background_, depth_none};
}

gfx::ImageRgba8 Framebuffer::to_image() const {
    gfx::ImageRgba8 img(width_, height_);
    std::size_t bad = 0;
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const glm::vec4& c = at(x, y).rgba;
            bad += finite(c) ? 0 : 1;
            img.at(x, gfx::window_y_to_row(y, height_)) = gfx::to_rgba8(c);
        }
    report_nonfinite(bad);
    return img;
}

gfx::ImageRgba8 Framebuffer::alpha_image() const {
    gfx::ImageRgba8 img(width_, height_);
    std::size_t bad = 0;
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const glm::vec4& c = at(x, y).rgba;
            bad += finite(c) ? 0 : 1;
            const std::uint8_t a = gfx::to_unorm8(c.a);
            img.at(x, gfx::window_y_to_row(y, height_)) = gfx::Rgba8{a, a, a, 255};
        }
    report_nonfinite(bad);
    return img;
}

void composite_in_order(const std::vector<Triangle>& triangles, Framebuffer& fb) {
    auto composite = [&](const Fragment& f) {
        Pixel& px = fb.at(f.x, f.y);
        px.rgba = over(f.rgba, px.rgba);
        px.depth = std::max(px.depth, f.depth);  // larger depth is nearer
    };
    if (triangles.size() >= std::numeric_limits<std::uint32_t>::max()) {
        for (const Triangle& tri : triangles)
            for_each_fragment(tri, fb.width(), fb.height(), composite);
        return;
    }
    // Tile by tile (gfx::TileBins): every pixel still composites its fragments
    // in the triangles' order, with its tile of the framebuffer in cache.
    gfx::TileBins bins(fb.width(), fb.height());
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        const Triangle& t = triangles[i];
        bins.add(i, t.v[0].position, t.v[1].position, t.v[2].position);
    }
    bins.for_each_tile([&](const gfx::PixelRect& tile, const std::vector<std::uint32_t>& list) {
        for (const std::uint32_t i : list) for_each_fragment(triangles[i], tile, composite);
    });
}

}  // namespace transparency
