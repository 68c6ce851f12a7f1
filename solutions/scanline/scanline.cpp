// Scanline rasterization of triangles with per-vertex colour (the solution).
//
// The task (the course's project series on scanline rasterization; the
// textbook treatment is Foley, van Dam, Feiner & Hughes, "Computer Graphics:
// Principles and Practice", 2nd ed., section 3.6 "Filling polygons", and
// Shirley & Marschner, "Fundamentals of Computer Graphics", section 8.1):
//
//   1. scanline.flat_bottom  fill the rows between two edges; a flat-bottom
//                            triangle is the rows between its two slanted edges.
//   2. scanline.arbitrary    any triangle: sort its corners by y and split it at
//                            the middle corner into a flat-top part below and
//                            a flat-bottom part above.
//   3. scanline.interpolate  colour as three scalar fields, interpolated down the
//                            edges to the row's ends, then across the row:
//                              F(X) = F(A) + t (F(B) - F(A)),  t = (X - A) / (B - A).
//
// Which pixels: the tie rule of every gfxlabs rasterizer (docs/conventions.md),
// rows ceil(y_low) .. ceil(y_high) - 1 and columns ceil(x_left) ..
// ceil(x_right) - 1; tests/scanline_agreement_test.cpp checks that this file
// covers exactly the pixels of the framework's gfx::rasterize.
#include "scanline.h"

#include <gfx/todo.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace scanline {

glm::vec3 interpolate(const glm::vec3& fa, const glm::vec3& fb, double t) {
    const auto tf = static_cast<float>(t);
    return {fa.r + tf * (fb.r - fa.r), fa.g + tf * (fb.g - fa.g), fa.b + tf * (fb.b - fa.b)};
}

namespace {

// Where an edge crosses row y: the exact x, never rounded, and its colour.
struct Crossing {
    double x;
    glm::vec3 color;
};

Crossing cross(const Edge& e, double y) {
    const glm::dvec2 p = e.lower.position;
    const glm::dvec2 q = e.upper.position;
    // Multiply before dividing: for corners on pixel centres the product is
    // exact, so a centre that lies on the edge gives exactly its x.
    const double x = p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y);
    const double t = (y - p.y) / (q.y - p.y);
    return {x, interpolate(e.lower.color, e.upper.color, t)};
}

}  // namespace

void fill_rows(Canvas& canvas, double y_low, double y_high, const Edge& e0, const Edge& e1) {
    // Rows ceil(y_low) .. ceil(y_high) - 1, clipped to the image in double so
    // that a corner at 1e7 (or 1e300) never overflows an int.
    const double row_first = std::max(std::ceil(y_low), 0.0);
    const double row_end = std::min(std::ceil(y_high), static_cast<double>(canvas.height()));
    if (!(row_first < row_end)) return;  // also false for NaN
    const double width = canvas.width();
    for (int y = static_cast<int>(row_first); y < static_cast<int>(row_end); ++y) {
        Crossing left = cross(e0, y);
        Crossing right = cross(e1, y);
        // Either winding: the edges never cross inside the rows, so one is
        // left of the other on every row.
        if (right.x < left.x) std::swap(left, right);
        const double col_first = std::max(std::ceil(left.x), 0.0);
        const double col_end = std::min(std::ceil(right.x), width);
        if (!(col_first < col_end)) continue;  // empty row (or NaN from overflow)
        const double span = right.x - left.x;  // > 0 here: ceil(l) < ceil(r)
        for (int x = static_cast<int>(col_first); x < static_cast<int>(col_end); ++x) {
            const double s = (x - left.x) / span;
            canvas.put_pixel(x, y, interpolate(left.color, right.color, s));
        }
    }
}

void fill_flat_bottom(Canvas& canvas, const Vertex& apex, const Vertex& base0,
                      const Vertex& base1) {
    // The base's own row belongs to the triangle (y_low <= y), the apex's does
    // not (y < y_high): the triangle above or below takes it.
    fill_rows(canvas, base0.position.y, apex.position.y, make_edge(base0, apex),
              make_edge(base1, apex));
}

void draw_triangle(Canvas& canvas, const Vertex& a, const Vertex& b, const Vertex& c) {
    for (const Vertex* v : {&a, &b, &c})
        if (!std::isfinite(v->position.x) || !std::isfinite(v->position.y)) return;
    const glm::dvec2 ab = b.position - a.position;
    const glm::dvec2 ac = c.position - a.position;
    // Twice the signed area; zero means the corners are collinear. (NaN, from
    // overflow at absurd coordinates, is let through: the row clipping drops it.)
    if (ab.x * ac.y - ab.y * ac.x == 0.0) return;

    const Vertex* v[3] = {&a, &b, &c};
    std::sort(v, v + 3,
              [](const Vertex* p, const Vertex* q) { return p->position.y < q->position.y; });
    const Vertex& bottom = *v[0];
    const Vertex& middle = *v[1];
    const Vertex& top = *v[2];
    // The long edge bottom-top is shared by both halves, evaluated from its
    // real ends: a split vertex computed on it would be rounded, and the
    // neighbour across that edge would then disagree about its pixels.
    const Edge long_edge = make_edge(bottom, top);
    fill_rows(canvas, bottom.position.y, middle.position.y, make_edge(bottom, middle), long_edge);
    fill_rows(canvas, middle.position.y, top.position.y, make_edge(middle, top), long_edge);
}

}  // namespace scanline
