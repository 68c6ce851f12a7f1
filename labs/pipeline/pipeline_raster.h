#pragma once
// The pipeline's call into the framework's rasterizer (gfx/raster.h,
// rasterize_clip: near-plane clipping, perspective divide, gfx::viewport's
// mapping, back-face culling, perspective-correct attributes), instantiated
// once per attribute count: the pipeline carries only the attributes its two
// programs use, in a fixed-size block on the stack.
#include <array>
#include <utility>

#include <gfx/raster.h>

#include "pipeline.h"

namespace pipeline::detail {

template <int N, class Emit>
void rasterize_n(const Vertex& a, const Vertex& b, const Vertex& c, int width, int height,
                 bool cull_back_faces, Emit& emit) {
    // LerpFields wants a block of floats: a program pair with no attributes
    // still carries one (unused) float.
    constexpr int carried = N > 0 ? N : 1;
    using Block = std::array<float, carried>;
    gfx::ClipVertex<Block> v[3];
    const Vertex* src[3] = {&a, &b, &c};
    for (int i = 0; i < 3; ++i) {
        v[i].position = glm::dvec4(src[i]->position);
        for (int k = 0; k < carried; ++k) v[i].attr[k] = src[i]->attributes[k];
    }
    gfx::ClipOptions options;
    options.cull = cull_back_faces ? gfx::Cull::back : gfx::Cull::none;
    gfx::rasterize_clip(v[0], v[1], v[2], width, height, options,
                        [&emit](int x, int y, float z_ndc, const Block& attributes) {
                            // Window depth as glDepthRange(0, 1): (z_ndc + 1) / 2.
                            emit(x, y, 0.5f * z_ndc + 0.5f, attributes.data());
                        });
}

// emit(x, y, window depth, attributes) for every covered pixel centre; the
// instance for n attributes is picked from 0..max_attributes at run time.
template <class Emit>
void rasterize(const Vertex& a, const Vertex& b, const Vertex& c, int n, int width, int height,
               bool cull_back_faces, Emit&& emit) {
    [&]<int... K>(std::integer_sequence<int, K...>) {
        // set_programs refuses counts outside 0..max_attributes.
        (void)((n == K && (rasterize_n<K>(a, b, c, width, height, cull_back_faces, emit), true)) || ...);
    }(std::make_integer_sequence<int, max_attributes + 1>{});
}

}  // namespace pipeline::detail
