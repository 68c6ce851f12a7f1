#include "raster.h"

#include <cstdint>
#include <limits>

namespace zbuffer {

void draw(Framebuffer& fb, const std::vector<Triangle>& triangles) {
    auto write = [&fb](int x, int y, const Attributes& f) { write_fragment(fb, x, y, f); };
    if (triangles.size() >= std::numeric_limits<std::uint32_t>::max()) {
        for (const Triangle& tri : triangles) rasterize(tri, fb.width(), fb.height(), write);
        return;
    }
    gfx::TileBins bins(fb.width(), fb.height());
    for (std::uint32_t i = 0; i < triangles.size(); ++i)
        bins.add(i, triangles[i].v[0], triangles[i].v[1], triangles[i].v[2]);
    bins.for_each_tile([&](const gfx::PixelRect& tile, const std::vector<std::uint32_t>& list) {
        for (const std::uint32_t i : list) rasterize(triangles[i], tile, write);
    });
}

}  // namespace zbuffer
