#pragma once
// The functions students write in composite.cpp, and the given code that
// draws with them. See the top of composite.cpp for the formulas.
#include <glm/vec4.hpp>
#include <vector>

#include "raster.h"

namespace transparency {

// --- written by students (composite.cpp) -----------------------------------

// "over" (Porter & Duff 1984) with straight colour, on a span of pixels:
// fragment i of `front` over pixel i of `back`, for i < back.count, in place.
void over(ConstColourSpan front, ColourSpan back);

// The depth of a triangle's centroid: the mean of its three vertex depths.
float centroid_depth(const Triangle& triangle);

// Reorders `triangles` back to front by centroid depth (farthest first); equal
// depths keep their order of submission.
void sort_back_to_front(std::vector<Triangle>& triangles);

// Depth peeling (Everitt 2001) of `triangles` into `fb` (cleared to its
// background by the caller): peels at most `max_passes` layers front to back,
// then composites them back to front over the background with over().
// Returns the number of layers peeled (passes that kept at least one fragment).
int depth_peel(const std::vector<Triangle>& triangles, Framebuffer& fb, int max_passes);

// Optional: weighted blended order-independent transparency (McGuire & Bavoil
// 2013) of `triangles` into `fb` (cleared to its background by the caller).
void weighted_blended(const std::vector<Triangle>& triangles, Framebuffer& fb);
// Its depth weight, for a fragment at depth z in [-1 back, 0 front].
float wboit_weight(float depth);

// --- given -------------------------------------------------------------------

// One fragment over one pixel: your over() above on a span of one pixel.
glm::vec4 over(const glm::vec4& front, const glm::vec4& back);

// Composites every fragment of `triangles`, in the order given, over the
// pixel it lands on, a span at a time (for_each_span, then your over() on the
// span); the pixel keeps the nearest depth drawn into it. No depth test: every
// translucent fragment counts.
void composite_in_order(const std::vector<Triangle>& triangles, Framebuffer& fb);

namespace raster_detail {
// For tests: false makes composite_in_order take its plain path also where
// the processor has AVX2 (see raster.cpp); both give the same pixels, bit
// for bit.
extern bool allow_avx2;
}  // namespace raster_detail

}  // namespace transparency
