#pragma once
// gfx/raster.h: the given triangle rasterizer of gfxlabs, the one every lab
// draws with (the scanline lab is the one place where students write their own,
// and tests/raster_test.cpp checks that its solution covers the same pixels).
// The conventions it implements (window space, pixel centres, the tie rule,
// depth) are stated in docs/conventions.md; this file holds their one
// definition in code.
//
// Usage:
//
//   // (a) Window-space triangles. A is what is interpolated: any struct made
//   // only of floats (float, glm::vec3, std::array<float, N>, a struct of
//   // those) with the default policy, or any type with a lerp policy of your own.
//   struct Color { glm::vec3 rgb; };
//   gfx::WindowVertex<Color> a{10.0, 5.0, {{1, 0, 0}}}, b{...}, c{...};
//   gfx::rasterize(a, b, c, width, height,
//                  [&](int x, int y, const Color& f) { /* pixel (x, y), y up */ });
//
//   // The same, every interpolation step through a lab's function
//   // (a + t (b - a) on its attributes; zbuffer::interpolate is one):
//   gfx::rasterize(a, b, c, width, height, emit, zbuffer::interpolate);
//
//   // The same pixels a row at a time (a lab that works on spans of pixels):
//   gfx::rasterize_rows(a, b, c, gfx::PixelRect{0, 0, width, height},
//                       [&](const gfx::RowSpan<Color>& row) { /* row.x_first .. row.x_last */ });
//
//   // (b) Clip-space triangles (after the projection matrix): near-plane
//   // clipping, perspective divide, gfx::viewport's mapping, optional culling,
//   // perspective-correct attributes; emit also gets the window depth (NDC z).
//   gfx::ClipVertex<Color> p{clip_position, {{1, 0, 0}}}, q{...}, r{...};
//   gfx::ClipOptions options;  // near clipping, perspective-correct, no culling
//   gfx::rasterize_clip(p, q, r, width, height, options,
//                       [&](int x, int y, float depth, const Color& f) { ... });
//
//   // Many triangles: tile by tile (the same pixels, in the same order per
//   // pixel, with the framebuffer's tile in cache).
//   gfx::TileBins bins(width, height);
//   for (std::uint32_t i = 0; i < tris.size(); ++i) bins.add(i, tris[i][0], tris[i][1],
//   tris[i][2]); bins.for_each_tile([&](const gfx::PixelRect& tile, const
//   std::vector<std::uint32_t>& list) {
//       for (std::uint32_t i : list) gfx::rasterize(tris[i][0], tris[i][1], tris[i][2], tile,
//       emit);
//   });
//
// The rasterizer allocates nothing (TileBins' lists do, and keep their
// memory); off-screen rows and columns cost nothing.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace gfx {

// Window coordinates beyond this are not drawn: the products of the edge and
// area arithmetic (two coordinates multiplied) must stay far inside double's
// range. Anything a scene needs (1e7 and more) is far inside.
inline constexpr double max_window_coordinate = 1e30;

// A triangle corner in window space: pixel centres at integer (x, y), x right,
// y up (docs/conventions.md). Double, so that a corner 1e7 pixels away still
// places the edges through the image to a small fraction of a pixel.
template <class A>
struct WindowVertex {
    double x = 0.0;
    double y = 0.0;
    A attr{};
};

// The pixels [x0, x1) x [y0, y1) of window space: the image, or a tile of it.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// ---- lerp policies -----------------------------------------------------------

// The default policy: A is made of floats only (no padding, no other types),
// and each float is interpolated as a + t (b - a) with t rounded to float once.
// This form returns a exactly at t = 0 and keeps a constant field exactly
// constant, which (1 - t) a + t b does not. The rasterizer hoists (b - a) out
// of its pixel loop, with the same result as calling it per pixel.
struct LerpFields {
    template <class A>
    A operator()(const A& a, const A& b, double t) const {
        static_assert(std::is_trivially_copyable_v<A> && sizeof(A) % sizeof(float) == 0,
                      "LerpFields interpolates structs made of floats only; give "
                      "gfx::rasterize a lerp policy of your own for other types");
        constexpr std::size_t n = sizeof(A) / sizeof(float);
        float fa[n], fb[n];
        std::memcpy(fa, &a, sizeof(A));
        std::memcpy(fb, &b, sizeof(A));
        const float tf = static_cast<float>(t);
        for (std::size_t i = 0; i < n; ++i) fa[i] = fa[i] + tf * (fb[i] - fa[i]);
        A out;
        std::memcpy(&out, fa, sizeof(A));
        return out;
    }
};

// ---- (a) window-space triangles ----------------------------------------------

// One row of a triangle as the rasterizer walks it: the covered pixels
// x_first .. x_last of row y (inside the clip rectangle), and what gives each
// its attributes: lerp(left, right, t(x)), where left and right are the
// attributes at the row's two exact edge crossings. For a lab that processes
// a row at a time (a span of pixels per call instead of one).
template <class A>
struct RowSpan {
    int y = 0;
    int x_first = 0, x_last = 0;  // inclusive, x_first <= x_last
    double x_left = 0.0;          // the left edge crossing (x_first = ceil(x_left) or the clip)
    double inv_span = 0.0;        // 1 / (x_right - x_left)
    A left{}, right{};
    // How far across the row pixel x is: 0 at the left crossing, 1 at the right.
    double t(int x) const { return (x - x_left) * inv_span; }
    // For LerpFields: base[i] + float(t(x)) * step[i] is float field i of
    // lerp(left, right, t(x)), bit for bit (n = sizeof(A) / sizeof(float)).
    void field_steps(float* base, float* step) const {
        static_assert(std::is_trivially_copyable_v<A> && sizeof(A) % sizeof(float) == 0);
        constexpr std::size_t n = sizeof(A) / sizeof(float);
        std::memcpy(base, &left, sizeof(A));
        std::memcpy(step, &right, sizeof(A));
        for (std::size_t i = 0; i < n; ++i) step[i] -= base[i];
    }
};

namespace raster_detail {

template <class A>
constexpr bool is_float_fields = std::is_trivially_copyable_v<A> && sizeof(A) % sizeof(float) == 0;

// Whether v is a corner the rasterizer can use (false for NaN too).
template <class A>
bool in_range(const WindowVertex<A>& v) {
    return std::abs(v.x) <= max_window_coordinate && std::abs(v.y) <= max_window_coordinate;
}

// The tie break between sorted corners: by y, then by x, so that a triangle's
// corners sort the same whatever order they come in.
template <class A>
bool below(const WindowVertex<A>& p, const WindowVertex<A>& q) {
    return p.y < q.y || (p.y == q.y && p.x < q.x);
}

// One edge of a triangle, evaluated from its lower end (smaller y) whichever
// triangle it belongs to, so that two triangles sharing it compute
// bit-identical crossings: no gap and no pixel covered twice along it.
template <class A>
struct Edge {
    const WindowVertex<A>* lower;
    const WindowVertex<A>* upper;
    double dx, dy;  // upper - lower, dy > 0 on every row the edge is crossed

    Edge(const WindowVertex<A>& p, const WindowVertex<A>& q)
        : lower(p.y <= q.y ? &p : &q),
          upper(p.y <= q.y ? &q : &p),
          dx(upper->x - lower->x),
          dy(upper->y - lower->y) {}
    // The exact crossing with row y, multiplied before divided: for corners
    // on pixel centres the product is exact, so a centre on the edge gives
    // exactly its x (the same expression as the scanline handout's).
    double x_at(double y) const { return lower->x + (y - lower->y) * dx / dy; }
    // How far along the edge row y is, for the attributes.
    double t_at(double y) const { return (y - lower->y) / dy; }
};

// Calls row(RowSpan) for each row of a triangle whose corners are sorted
// (lo, mid, hi) that covers at least one pixel centre inside `clip`.
template <class A, class Row, class Lerp>
void fill_sorted(const WindowVertex<A>& lo, const WindowVertex<A>& mid, const WindowVertex<A>& hi,
                 const PixelRect& clip, Row& row, Lerp& lerp) {
    // Rows ceil(y_lo) .. ceil(y_hi) - 1 (a centre on the bottom corner's row
    // is in, one on the top corner's row is out), clipped to the image in
    // double before any conversion to int.
    const double row_first = std::max(std::ceil(lo.y), static_cast<double>(clip.y0));
    const double row_last = std::min(std::ceil(hi.y) - 1.0, static_cast<double>(clip.y1) - 1.0);
    if (!(row_first <= row_last)) return;
    const Edge<A> long_edge(lo, hi), lower_edge(lo, mid), upper_edge(mid, hi);
    const double first_column = clip.x0, last_column = static_cast<double>(clip.x1) - 1.0;
    for (int y = static_cast<int>(row_first), y_end = static_cast<int>(row_last); y <= y_end; ++y) {
        const double yd = y;
        // The short edge: lo-mid below mid's y, mid-hi from it on (a row
        // through mid belongs to the upper edge, whose lower end is included).
        const Edge<A>& short_edge = yd < mid.y ? lower_edge : upper_edge;
        double x_left = long_edge.x_at(yd);
        double x_right = short_edge.x_at(yd);
        const Edge<A>* e_left = &long_edge;
        const Edge<A>* e_right = &short_edge;
        if (x_right < x_left) {
            std::swap(x_left, x_right);
            std::swap(e_left, e_right);
        }
        // Columns ceil(x_left) .. ceil(x_right) - 1: a centre on the left
        // edge is in, one on the right edge is out.
        const double col_first = std::max(std::ceil(x_left), first_column);
        const double col_last = std::min(std::ceil(x_right) - 1.0, last_column);
        if (!(col_first <= col_last)) continue;  // empty, off-screen (or NaN)
        // t = (x - x_left) / (x_right - x_left) across the row, as one
        // multiplication per pixel; x_right > x_left here.
        const RowSpan<A> span{y,
                              static_cast<int>(col_first),
                              static_cast<int>(col_last),
                              x_left,
                              1.0 / (x_right - x_left),
                              lerp(e_left->lower->attr, e_left->upper->attr, e_left->t_at(yd)),
                              lerp(e_right->lower->attr, e_right->upper->attr, e_right->t_at(yd))};
        row(span);
    }
}

// Calls emit(x, y, attributes) for every pixel of `row`, left to right.
template <class A, class Emit, class Lerp>
void emit_pixels(const RowSpan<A>& row, Emit& emit, Lerp& lerp) {
    if constexpr (std::is_same_v<std::remove_cvref_t<Lerp>, LerpFields>) {
        // LerpFields with (b - a) hoisted out of the loop: the same floats.
        constexpr std::size_t n = sizeof(A) / sizeof(float);
        float base[n], step[n];
        row.field_steps(base, step);
        for (int x = row.x_first; x <= row.x_last; ++x) {
            const float t = static_cast<float>(row.t(x));
            float f[n];
            for (std::size_t i = 0; i < n; ++i) f[i] = base[i] + t * step[i];
            A out;
            std::memcpy(&out, f, sizeof(A));
            emit(x, row.y, static_cast<const A&>(out));
        }
    } else {
        for (int x = row.x_first; x <= row.x_last; ++x)
            emit(x, row.y, static_cast<const A&>(lerp(row.left, row.right, row.t(x))));
    }
}

}  // namespace raster_detail

// Twice the signed area of a window-space triangle: positive when a, b, c run
// counter-clockwise (x right, y up), the front face in OpenGL's default.
template <class A>
double signed_area2(const WindowVertex<A>& a, const WindowVertex<A>& b, const WindowVertex<A>& c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

// The pixels of rasterize below (the same tie rule, the same attributes), a
// row at a time: row(const RowSpan<A>&) for each row that covers a pixel
// inside `clip`, bottom to top. rasterize is this with a loop over each row's
// pixels.
template <class A, class Row, class Lerp = LerpFields>
bool rasterize_rows(const WindowVertex<A>& a, const WindowVertex<A>& b, const WindowVertex<A>& c,
                    const PixelRect& clip, Row&& row, Lerp&& lerp = {}) {
    using raster_detail::below;
    if (clip.x1 <= clip.x0 || clip.y1 <= clip.y0) return false;
    if (!raster_detail::in_range(a) || !raster_detail::in_range(b) || !raster_detail::in_range(c))
        return false;
    const WindowVertex<A>* lo = &a;
    const WindowVertex<A>* mid = &b;
    const WindowVertex<A>* hi = &c;
    if (below(*mid, *lo)) std::swap(lo, mid);
    if (below(*hi, *mid)) std::swap(mid, hi);
    if (below(*mid, *lo)) std::swap(lo, mid);
    // From the sorted corners, so that the corners' order never decides
    // whether a nearly flat triangle counts as flat.
    if (signed_area2(*lo, *mid, *hi) == 0.0) return false;
    raster_detail::fill_sorted(*lo, *mid, *hi, clip, row, lerp);
    return true;
}

// Calls emit(x, y, attributes) once for every pixel centre (x, y) of the
// width x height image that the triangle covers, by the tie rule of
// docs/conventions.md: the centre is inside when y_min <= y < y_max and, on
// its row, x_left <= x < x_right; rows ceil(y_min) .. ceil(y_max) - 1, columns
// ceil(x_left) .. ceil(x_right) - 1. Two triangles sharing an edge never both
// cover a pixel on it, and a tiled square covers each pixel exactly once.
// Rows from bottom to top, each left to right.
//
// Attributes: lerp(a, b, t) = a + t (b - a) gives them at each row's two edge
// crossings (t along the edge from its lower end) and at each pixel between
// them (t across the row from the left crossing), with exact unrounded
// crossings. Window-space (screen-linear) interpolation: exact for anything
// affine in window x and y, such as NDC depth; rasterize_clip below does
// perspective-correct interpolation.
//
// Draws nothing for a triangle of zero area (collinear corners), with a NaN or
// Inf coordinate, or with a coordinate beyond max_window_coordinate. Corner
// order and winding do not matter. Returns whether the triangle was drawable.
template <class A, class Emit, class Lerp = LerpFields>
bool rasterize(const WindowVertex<A>& a, const WindowVertex<A>& b, const WindowVertex<A>& c,
               int width, int height, Emit&& emit, Lerp&& lerp = {}) {
    return rasterize(a, b, c, PixelRect{0, 0, width, height}, emit, lerp);
}

// The same, emitting only the pixels inside `clip` (a tile of the image): the
// same pixels with the same attributes as the whole image's call has there,
// since the crossings and t never depend on where the clipping starts.
template <class A, class Emit, class Lerp = LerpFields>
bool rasterize(const WindowVertex<A>& a, const WindowVertex<A>& b, const WindowVertex<A>& c,
               const PixelRect& clip, Emit&& emit, Lerp&& lerp = {}) {
    auto pixels = [&](const RowSpan<A>& row) { raster_detail::emit_pixels(row, emit, lerp); };
    return rasterize_rows(a, b, c, clip, pixels, lerp);
}

// Tiles for drawing many triangles with a cache-sized piece of the
// framebuffer at a time, as hardware and llvmpipe do: each triangle is listed
// in every tile its bounding box meets, in the order added; drawing tile by
// tile, each triangle clipped to the tile (rasterize with a PixelRect), gives
// every pixel the same fragments in the same order as drawing the triangles
// one after the other, so order-dependent results (a depth test's ties,
// blending) are unchanged. Keep one TileBins and clear() it between frames:
// its lists keep their memory.
class TileBins {
  public:
    TileBins(int width, int height, int tile_size = 64)
        : TileBins(width, height, tile_size, tile_size) {}
    // Tiles of tile_width x tile_height pixels: rows of the image (tile_width
    // = width) or any other rectangle.
    TileBins(int width, int height, int tile_width, int tile_height)
        : width_(std::max(width, 0)),
          height_(std::max(height, 0)),
          tile_width_(std::max(tile_width, 1)),
          tile_height_(std::max(tile_height, 1)),
          columns_((width_ + tile_width_ - 1) / tile_width_),
          rows_((height_ + tile_height_ - 1) / tile_height_),
          lists_(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_)) {}

    void clear() {
        for (std::vector<std::uint32_t>& list : lists_) list.clear();
    }

    // Lists triangle `index` in the tiles its corners' bounding box meets
    // (none when it is off the image). Corners: anything with
    // window x and y members (WindowVertex, glm::vec2, glm::vec3, ...).
    template <class Corner>
    void add(std::uint32_t index, const Corner& a, const Corner& b, const Corner& c) {
        const double ax = a.x, bx = b.x, cx = c.x, ay = a.y, by = b.y, cy = c.y;
        const double x_min = std::min({ax, bx, cx}), x_max = std::max({ax, bx, cx});
        const double y_min = std::min({ay, by, cy}), y_max = std::max({ay, by, cy});
        // The covered pixels lie in [ceil(min), ceil(max) - 1]: floor and
        // ceil give a range that holds them, clipped in double first.
        const double x0 = std::max(std::floor(x_min), 0.0);
        const double x1 = std::min(std::ceil(x_max), static_cast<double>(width_) - 1.0);
        const double y0 = std::max(std::floor(y_min), 0.0);
        const double y1 = std::min(std::ceil(y_max), static_cast<double>(height_) - 1.0);
        if (!(x0 <= x1 && y0 <= y1)) return;  // off the image, or NaN
        const int tx0 = static_cast<int>(x0) / tile_width_,
                  tx1 = static_cast<int>(x1) / tile_width_;
        const int ty0 = static_cast<int>(y0) / tile_height_,
                  ty1 = static_cast<int>(y1) / tile_height_;
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx)
                lists_[static_cast<std::size_t>(ty * columns_ + tx)].push_back(index);
    }

    // Calls draw(tile, indices) for every tile that lists a triangle, with the
    // tile's PixelRect and its triangles' indices in the order added.
    template <class Draw>
    void for_each_tile(Draw&& draw) const {
        for (int ty = 0; ty < rows_; ++ty)
            for (int tx = 0; tx < columns_; ++tx) {
                const std::vector<std::uint32_t>& list =
                    lists_[static_cast<std::size_t>(ty * columns_ + tx)];
                if (list.empty()) continue;
                const PixelRect tile{tx * tile_width_, ty * tile_height_,
                                     std::min((tx + 1) * tile_width_, width_),
                                     std::min((ty + 1) * tile_height_, height_)};
                draw(tile, static_cast<const std::vector<std::uint32_t>&>(list));
            }
    }

  private:
    int width_, height_, tile_width_, tile_height_, columns_, rows_;
    std::vector<std::vector<std::uint32_t>> lists_;
};

// ---- (b) clip-space triangles ------------------------------------------------

// A triangle corner in clip space (after the projection matrix, before the
// perspective divide), in double, and the attributes it carries.
template <class A>
struct ClipVertex {
    glm::dvec4 position{0.0, 0.0, 0.0, 1.0};
    A attr{};
};

// Which faces rasterize_clip drops, by their winding in window space (x
// right, y up): front faces run counter-clockwise, OpenGL's default.
enum class Cull { none, back, front };

// How attributes vary across the window: perspective-correct (each attribute
// divided by w, it and 1/w interpolated in window space, then divided per
// fragment: the value at the surface point seen through the pixel centre), or
// screen-linear (interpolated in window space as they are, like depth).
enum class Interpolation { perspective, screen_linear };

struct ClipOptions {
    // Clip against OpenGL's near plane z = -w (NDC z = -1), keeping z >= -w:
    // what is behind the eye or nearer than the plane is cut off. Without it
    // a triangle with a corner at w <= 0 is dropped whole.
    bool clip_near = true;
    // Also clip against the far plane z = w (NDC z = 1).
    bool clip_far = false;
    Cull cull = Cull::none;
    Interpolation interpolation = Interpolation::perspective;
};

namespace raster_detail {

// What the window-space pass carries for rasterize_clip: NDC z (affine in
// window space), 1/w, and the attributes (divided by w when perspective-correct).
template <class A>
struct Carried {
    float z;
    float inv_w;
    A attr;
};

// The lab's lerp on the attributes, a + t (b - a) in float on the two scalars.
template <class Lerp>
struct CarriedLerp {
    Lerp& lerp;
    template <class A>
    Carried<A> operator()(const Carried<A>& a, const Carried<A>& b, double t) const {
        const float tf = static_cast<float>(t);
        return {a.z + tf * (b.z - a.z), a.inv_w + tf * (b.inv_w - a.inv_w),
                lerp(a.attr, b.attr, t)};
    }
};

// Clips the convex polygon `in` (n corners) to the half-space where
// distance(v) >= 0, into `out`; returns the new corner count (at most n + 1).
// Each crossing edge is cut from its inside corner, so that two triangles
// sharing the edge get the same cut point to the bit.
template <class A, class Distance, class Lerp>
int clip_polygon(const ClipVertex<A>* in, int n, ClipVertex<A>* out, Distance distance,
                 Lerp& lerp) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
        const ClipVertex<A>& p = in[i];
        const ClipVertex<A>& q = in[(i + 1) % n];
        const double dp = distance(p.position), dq = distance(q.position);
        if (dp >= 0.0) out[m++] = p;
        if ((dp >= 0.0) != (dq >= 0.0)) {
            const ClipVertex<A>& inside = dp >= 0.0 ? p : q;
            const ClipVertex<A>& outside = dp >= 0.0 ? q : p;
            const double d_in = dp >= 0.0 ? dp : dq, d_out = dp >= 0.0 ? dq : dp;
            const double t = d_in / (d_in - d_out);  // in [0, 1): d_in >= 0 > d_out
            out[m++] = ClipVertex<A>{inside.position + t * (outside.position - inside.position),
                                     lerp(inside.attr, outside.attr, t)};
        }
    }
    return m;
}

}  // namespace raster_detail

// Window x and y of a clip-space position: the perspective divide, then
// gfx::viewport's mapping (gfx/camera.h) in double. z is NDC z, kept as is.
inline glm::dvec3 clip_to_window(const glm::dvec4& clip, int width, int height) {
    const double hw = 0.5 * width, hh = 0.5 * height;
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {hw * ndc.x + (hw - 0.5), hh * ndc.y + (hh - 0.5), ndc.z};
}

// Calls emit(x, y, depth, attributes) for every pixel centre of the width x
// height image that the triangle covers after clipping (options), with the
// tie rule of rasterize above. depth is NDC z (-1 at the near plane, 1 at the
// far one), interpolated linearly in window space, where it is affine.
// The lerp policy is as for rasterize; it also cuts the attributes at the
// clip planes, and with perspective-correct interpolation it scales them:
// lerp(A{}, a, s) must be s a (A{} is zero), as it is for a + t (b - a).
// A clipped triangle is a convex polygon of up to 5 corners, drawn as a fan
// of triangles; nothing is allocated.
template <class A, class Emit, class Lerp = LerpFields>
void rasterize_clip(const ClipVertex<A>& a, const ClipVertex<A>& b, const ClipVertex<A>& c,
                    int width, int height, const ClipOptions& options, Emit&& emit,
                    Lerp&& lerp = {}) {
    using raster_detail::Carried;
    if (width <= 0 || height <= 0) return;
    ClipVertex<A> poly[5] = {a, b, c}, scratch[5];
    int n = 3;
    if (options.clip_near) {
        n = raster_detail::clip_polygon(
            poly, n, scratch, [](const glm::dvec4& p) { return p.z + p.w; }, lerp);
        std::copy(scratch, scratch + n, poly);
    }
    if (options.clip_far && n >= 3) {
        n = raster_detail::clip_polygon(
            poly, n, scratch, [](const glm::dvec4& p) { return p.w - p.z; }, lerp);
        std::copy(scratch, scratch + n, poly);
    }
    if (n < 3) return;

    const bool perspective = options.interpolation == Interpolation::perspective;
    WindowVertex<Carried<A>> win[5];
    for (int i = 0; i < n; ++i) {
        const glm::dvec4& p = poly[i].position;
        // Behind the eye (possible only without near clipping), or NaN.
        if (!(p.w > 0.0)) return;
        const glm::dvec3 w = clip_to_window(p, width, height);
        const double inv_w = 1.0 / p.w;
        win[i].x = w.x;
        win[i].y = w.y;
        win[i].attr.z = static_cast<float>(w.z);
        win[i].attr.inv_w = static_cast<float>(inv_w);
        if (perspective)
            win[i].attr.attr = lerp(A{}, poly[i].attr, inv_w);
        else
            win[i].attr.attr = poly[i].attr;
    }

    auto emit_fragment = [&](int x, int y, const Carried<A>& f) {
        if (!perspective) {
            emit(x, y, f.z, static_cast<const A&>(f.attr));
            return;
        }
        // Back from attribute / w to the attribute: one division per fragment.
        const float w = 1.0f / f.inv_w;
        if constexpr (std::is_same_v<std::remove_cvref_t<Lerp>, LerpFields>) {
            constexpr std::size_t k = sizeof(A) / sizeof(float);
            float v[k];
            std::memcpy(v, &f.attr, sizeof(A));
            for (std::size_t i = 0; i < k; ++i) v[i] *= w;
            A out;
            std::memcpy(&out, v, sizeof(A));
            emit(x, y, f.z, static_cast<const A&>(out));
        } else {
            emit(x, y, f.z, static_cast<const A&>(lerp(A{}, f.attr, w)));
        }
    };
    for (int i = 1; i + 1 < n; ++i) {
        const WindowVertex<Carried<A>>& p = win[0];
        const WindowVertex<Carried<A>>& q = win[i];
        const WindowVertex<Carried<A>>& r = win[i + 1];
        const double area = signed_area2(p, q, r);
        if (options.cull == Cull::back && area < 0.0) continue;   // clockwise: a back face
        if (options.cull == Cull::front && area > 0.0) continue;  // counter-clockwise: a front face
        if constexpr (std::is_same_v<std::remove_cvref_t<Lerp>, LerpFields>) {
            rasterize(p, q, r, width, height, emit_fragment, LerpFields{});
        } else {
            rasterize(p, q, r, width, height, emit_fragment,
                      raster_detail::CarriedLerp<std::remove_reference_t<Lerp>>{lerp});
        }
    }
}

}  // namespace gfx
