#include "raster.h"

namespace zbuffer {

void draw(Framebuffer& fb, const std::vector<Triangle>& triangles) {
    for (const Triangle& tri : triangles) {
        rasterize(tri, fb.width(), fb.height(),
                  [&fb](int x, int y, const Attributes& f) { write_fragment(fb, x, y, f); });
    }
}

}  // namespace zbuffer
