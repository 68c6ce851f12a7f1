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
    : width_(width), height_(height), background_(background) {
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    for (std::vector<float>* plane : {&r_, &g_, &b_, &a_, &depth_}) plane->resize(n);
    clear();
}

void Framebuffer::clear() {
    std::fill(r_.begin(), r_.end(), background_.r);
    std::fill(g_.begin(), g_.end(), background_.g);
    std::fill(b_.begin(), b_.end(), background_.b);
    std::fill(a_.begin(), a_.end(), background_.a);
    std::fill(depth_.begin(), depth_.end(), depth_none);
}

gfx::ImageRgba8 Framebuffer::to_image() const {
    gfx::ImageRgba8 img(width_, height_);
    std::size_t bad = 0;
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const glm::vec4 c = at(x, y).rgba;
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
            const glm::vec4 c = at(x, y).rgba;
            bad += finite(c) ? 0 : 1;
            const std::uint8_t a = gfx::to_unorm8(c.a);
            img.at(x, gfx::window_y_to_row(y, height_)) = gfx::Rgba8{a, a, a, 255};
        }
    report_nonfinite(bad);
    return img;
}

glm::vec4 over(const glm::vec4& front, const glm::vec4& back) {
    const float f[4] = {front.r, front.g, front.b, front.a};
    float b[4] = {back.r, back.g, back.b, back.a};
    over(ConstColourSpan{1, &f[0], &f[1], &f[2], &f[3]}, ColourSpan{1, &b[0], &b[1], &b[2], &b[3]});
    return {b[0], b[1], b[2], b[3]};
}

void composite_in_order(const std::vector<Triangle>& triangles, Framebuffer& fb) {
    auto composite = [&](const FragmentSpan& f) {
        const PixelSpan px = fb.span(f.x, f.y, f.count);
        over(f.rgba, px.rgba);
        // The pixel keeps the nearest depth (larger is nearer).
        for (int i = 0; i < f.count; ++i) px.depth[i] = std::max(px.depth[i], f.depth[i]);
    };
    if (triangles.size() >= std::numeric_limits<std::uint32_t>::max()) {
        const gfx::PixelRect image{0, 0, fb.width(), fb.height()};
        for (const Triangle& tri : triangles) for_each_span(tri, image, composite);
        return;
    }
    // Tile by tile (gfx::TileBins): every pixel still composites its fragments
    // in the triangles' order, with its tile of the framebuffer in cache
    // (128 x 128 pixels, 320 KB of channels: measured faster than 64 or 256
    // on bench-transparency).
    gfx::TileBins bins(fb.width(), fb.height(), 128);
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        const Triangle& t = triangles[i];
        bins.add(i, t.v[0].position, t.v[1].position, t.v[2].position);
    }
    bins.for_each_tile([&](const gfx::PixelRect& tile, const std::vector<std::uint32_t>& list) {
        for (const std::uint32_t i : list) for_each_span(triangles[i], tile, composite);
    });
}

}  // namespace transparency
