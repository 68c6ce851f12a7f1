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

namespace {

// Composites one span of fragments over the pixels it lands on.
void composite_span(Framebuffer& fb, const FragmentSpan& f) {
    const PixelSpan px = fb.span(f.x, f.y, f.count);
    // The pixel keeps the nearest depth (larger is nearer). Before over(),
    // which reads the colours: measured 10% faster this way round on
    // bench-transparency, the framebuffer's depth and colour of the span
    // being loaded while the fragments' colours are still being stored.
    for (int i = 0; i < f.count; ++i) px.depth[i] = std::max(px.depth[i], f.depth[i]);
    over(f.rgba, px.rgba);
}

// Composites the triangles listed in `bins` tile by tile: every pixel still
// composites its fragments in the triangles' order (gfx::TileBins), with its
// tile of the framebuffer in cache.
void composite_tiles(const std::vector<Triangle>& triangles, const gfx::TileBins& bins,
                     Framebuffer& fb) {
    bins.for_each_tile([&](const gfx::PixelRect& tile, const std::vector<std::uint32_t>& list) {
        for (const std::uint32_t i : list)
            for_each_span(triangles[i], tile,
                          [&](const FragmentSpan& f) { composite_span(fb, f); });
    });
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define TRANSPARENCY_AVX2_PATH 1
// The fast path, for processors with AVX2 (nearly every x86-64 one since
// 2013), chosen at run time: composite_tiles with everything it calls inlined
// (flatten: the rasterizer, for_each_span, the loops over a span; not your
// over(), which is compiled on its own) and compiled for AVX2, so that those
// loops run 8 floats or 4 doubles per instruction instead of 4 or 2, and
// std::ceil is one instruction. The results are the same to the bit: the
// same IEEE operations in the same order, and no FMA (a fused multiply-add
// rounds once where a * b + c rounds twice). tests/transparency_test.cpp
// compares the two paths.
[[gnu::target("avx2"), gnu::flatten]] void composite_tiles_avx2(
    const std::vector<Triangle>& triangles, const gfx::TileBins& bins, Framebuffer& fb) {
    composite_tiles(triangles, bins, fb);
}

bool cpu_has_avx2() {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
}
#endif

}  // namespace

namespace raster_detail {
bool allow_avx2 = true;
}

void composite_in_order(const std::vector<Triangle>& triangles, Framebuffer& fb) {
    if (triangles.size() >= std::numeric_limits<std::uint32_t>::max()) {
        const gfx::PixelRect image{0, 0, fb.width(), fb.height()};
        for (const Triangle& tri : triangles)
            for_each_span(tri, image, [&](const FragmentSpan& f) { composite_span(fb, f); });
        return;
    }
    // Tiles of 1024 x 16 pixels (320 KB of channels), as wide as the image
    // up to 1024: a row of a triangle is walked once and in one piece, where
    // square tiles walk it once per tile column it crosses. Measured on
    // bench-transparency (1000 x 1000): faster than square tiles of 64, 128
    // or 256 pixels, and than 8 or 32 rows.
    gfx::TileBins bins(fb.width(), fb.height(), 1024, 16);
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        const Triangle& t = triangles[i];
        bins.add(i, t.v[0].position, t.v[1].position, t.v[2].position);
    }
#ifdef TRANSPARENCY_AVX2_PATH
    static const bool avx2 = cpu_has_avx2();
    if (avx2 && raster_detail::allow_avx2) {
        composite_tiles_avx2(triangles, bins, fb);
        return;
    }
#endif
    composite_tiles(triangles, bins, fb);
}

}  // namespace transparency
