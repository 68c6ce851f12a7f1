#pragma once
// Given code of the transparency lab: triangles in window space, the fragment
// generator, and the framebuffer that keeps RGBA and depth per pixel.
//
// Window space, pixel centres, the tie rule (why it matters here: a pixel
// covered by both triangles of a shared edge would be blended twice) and the
// 8-bit rounding are the framework's, docs/conventions.md; the fragments come
// from its rasterizer, gfx::rasterize (gfx/raster.h): one at a time
// (for_each_fragment) or a row's run at a time (for_each_span, for over() on
// spans). Depth runs from -1 (back, the far plane) to 0 (front, the near
// plane), as in the zbuffer lab: a LARGER depth is NEARER the viewer.
#include <gfx/image.h>
#include <gfx/raster.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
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

// Whether a fragment at `depth` lies between the far and near planes (false
// for NaN): the fragments outside are clipped.
inline bool in_depth_range(float depth) { return depth >= -1.0f && depth <= 0.0f; }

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
        if (!in_depth_range(f.depth)) return;
        emit(Fragment{x, y, f.depth, f.rgba});
    });
}

// The same over the whole width x height image.
template <class Emit>
void for_each_fragment(const Triangle& tri, int width, int height, Emit&& emit) {
    for_each_fragment(tri, gfx::PixelRect{0, 0, width, height}, emit);
}

// The colours of `count` consecutive pixels of one row, channel by channel
// (a "structure of arrays"): pixel i is (r[i], g[i], b[i], a[i]). Kept apart,
// each channel's values lie side by side in memory, so that a loop over i can
// run as vector instructions, several pixels per instruction. __restrict
// promises that the four arrays do not overlap, which the compiler needs to
// know before it vectorises.
struct ColourSpan {
    int count = 0;
    float* __restrict r = nullptr;
    float* __restrict g = nullptr;
    float* __restrict b = nullptr;
    float* __restrict a = nullptr;
};

// The same, read only: the fragments' colours.
struct ConstColourSpan {
    int count = 0;
    const float* __restrict r = nullptr;
    const float* __restrict g = nullptr;
    const float* __restrict b = nullptr;
    const float* __restrict a = nullptr;
};

// Fragments of one triangle side by side on one row: pixels x .. x + count - 1
// of row y, with their interpolated depth (depth[i], in [-1, 0]) and colour.
struct FragmentSpan {
    int x = 0, y = 0, count = 0;
    const float* depth = nullptr;
    ConstColourSpan rgba;
};

// At most this many fragments per FragmentSpan: a longer row comes as several.
inline constexpr int span_capacity = 64;

namespace raster_detail {

// The depth and colour arrays of one FragmentSpan.
struct SpanArrays {
    alignas(32) float depth[span_capacity];
    alignas(32) float r[span_capacity];
    alignas(32) float g[span_capacity];
    alignas(32) float b[span_capacity];
    alignas(32) float a[span_capacity];
};

// Pixels x0 .. x0 + n - 1 of `row` (n <= span_capacity) into `out`: their
// depth and colour, base + t step as gfx::rasterize computes them, in a loop
// the compiler vectorises.
template <class Row>
void fill_span(const Row& row, int x0, int n, const float* base, const float* step,
               SpanArrays& out) {
    // Whole groups of 8 (span_capacity is a multiple of 8), so that the
    // vector loop needs no scalar remainder; the pixels past n are computed
    // and never used.
    static_assert(span_capacity % 8 == 0);
    const int padded = (n + 7) / 8 * 8;
    for (int i = 0; i < padded; ++i) {
        const float t = static_cast<float>(row.t(x0 + i));
        out.depth[i] = base[0] + t * step[0];
        out.r[i] = base[1] + t * step[1];
        out.g[i] = base[2] + t * step[2];
        out.b[i] = base[3] + t * step[3];
        out.a[i] = base[4] + t * step[4];
    }
}

// Whether all n fragments of `s` lie inside [-1, 0]. Depth is monotonic
// along the row (t never decreases with x, and each rounding keeps the
// order), so it is enough that the first and the last do. (A NaN or infinite
// base, step or t makes the first or the last fragment NaN or infinite too.)
inline bool all_in_depth_range(const SpanArrays& s, int n) {
    return in_depth_range(s.depth[0]) && in_depth_range(s.depth[n - 1]);
}

// emit() for each run of fragments of `s` (pixels x0 .. x0 + n - 1 of row y)
// inside [-1, 0]: the row cut where the near or far plane clips it.
template <class Emit>
void emit_runs(int x0, int y, int n, const SpanArrays& s, Emit& emit) {
    for (int i = 0; i < n;) {
        if (!in_depth_range(s.depth[i])) {
            ++i;
            continue;
        }
        int end = i + 1;
        while (end < n && in_depth_range(s.depth[end])) ++end;
        const int count = end - i;
        emit(static_cast<const FragmentSpan&>(FragmentSpan{
            x0 + i, y, count, s.depth + i, {count, s.r + i, s.g + i, s.b + i, s.a + i}}));
        i = end;
    }
}

}  // namespace raster_detail

// The same fragments as for_each_fragment, with the same depth and colour to
// the bit, a row piece at a time: calls emit(const FragmentSpan&) for each run
// of fragments of a row (at most span_capacity long; a row is cut where a
// fragment is clipped by the near or far plane), in for_each_fragment's
// order. The arrays are valid during the call only.
template <class Emit>
void for_each_span(const Triangle& tri, const gfx::PixelRect& clip, Emit&& emit) {
    struct Varying {
        float depth;
        glm::vec4 rgba;
    };
    static_assert(sizeof(Varying) == 5 * sizeof(float));
    gfx::WindowVertex<Varying> corner[3];
    for (int i = 0; i < 3; ++i) {
        const Vertex& v = tri.v[i];
        if (!std::isfinite(v.position.z)) return;
        corner[i] = {v.position.x, v.position.y, {v.position.z, v.rgba}};
    }
    // A whole span (every fragment inside [-1, 0]: nearly always) is emitted
    // one span late, after the next one is computed: by then the stores that
    // filled its arrays are done, and emit() reads them faster (measured 6%
    // faster on bench-transparency). Two sets of arrays take turns.
    raster_detail::SpanArrays arrays[2];
    int next = 0;
    FragmentSpan waiting;
    bool has_waiting = false;
    gfx::rasterize_rows(
        corner[0], corner[1], corner[2], clip, [&](const gfx::RowSpan<Varying>& row) {
            float base[5], step[5];
            row.field_steps(base, step);
            for (int x0 = row.x_first; x0 <= row.x_last; x0 += span_capacity) {
                const int n = std::min(span_capacity, row.x_last - x0 + 1);
                raster_detail::SpanArrays& s = arrays[next];
                raster_detail::fill_span(row, x0, n, base, step, s);
                if (has_waiting) emit(static_cast<const FragmentSpan&>(waiting));
                has_waiting = raster_detail::all_in_depth_range(s, n);
                if (has_waiting) {
                    waiting = FragmentSpan{x0, row.y, n, s.depth, {n, s.r, s.g, s.b, s.a}};
                    next = 1 - next;
                } else {
                    raster_detail::emit_runs(x0, row.y, n, s, emit);
                }
            }
        });
    if (has_waiting) emit(static_cast<const FragmentSpan&>(waiting));
}

// A pixel of the framebuffer: its colour and the depth of what it holds.
struct Pixel {
    glm::vec4 rgba{0.0f, 0.0f, 0.0f, 1.0f};
    float depth = depth_none;
};

// `count` consecutive pixels of one row of the framebuffer: their colours
// and depths (depth[i] is pixel i's), written in place.
struct PixelSpan {
    ColourSpan rgba;
    float* __restrict depth = nullptr;
};

// RGBA and depth per pixel, addressed in window coordinates (y up). Stored
// channel by channel (one array of r for the whole image, one of g, ...), so
// that a row's pixels are a ColourSpan.
class Framebuffer {
  public:
    Framebuffer(int width, int height, glm::vec4 background = {0.0f, 0.0f, 0.0f, 1.0f});
    int width() const { return width_; }
    int height() const { return height_; }
    glm::vec4 background() const { return background_; }
    // Pixel (x, y)'s colour and depth.
    Pixel at(int x, int y) const {
        const std::size_t i = index(x, y);
        return {{r_[i], g_[i], b_[i], a_[i]}, depth_[i]};
    }
    void set(int x, int y, const Pixel& p) {
        const std::size_t i = index(x, y);
        r_[i] = p.rgba.r;
        g_[i] = p.rgba.g;
        b_[i] = p.rgba.b;
        a_[i] = p.rgba.a;
        depth_[i] = p.depth;
    }
    // Pixels x .. x + count - 1 of row y, to composite a FragmentSpan into.
    PixelSpan span(int x, int y, int count) {
        const std::size_t i = index(x, y);
        return {{count, &r_[i], &g_[i], &b_[i], &a_[i]}, &depth_[i]};
    }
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
    std::vector<float> r_, g_, b_, a_, depth_;
};

}  // namespace transparency
