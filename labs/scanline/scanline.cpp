// Scanline rasterization of triangles with per-vertex colour: your file.
//
// The task (the course's project series on scanline rasterization; the
// textbook treatment is Foley, van Dam, Feiner & Hughes, "Computer Graphics:
// Principles and Practice", 2nd ed., section 3.6 "Filling polygons", and
// Shirley & Marschner, "Fundamentals of Computer Graphics", section 8.1).
// Three tasks, each with its own grading cases (README.md):
//
//   1. scanline.flat_bottom  fill_rows: fill the pixel rows between two edges,
//                            each row from its left crossing to its right one;
//                            fill_flat_bottom: a triangle whose two lower
//                            corners share a y is the rows between its two
//                            slanted edges.
//   2. scanline.arbitrary    draw_triangle: any triangle. Sort the corners by y
//                            and split at the middle corner: a flat-top part
//                            below it, a flat-bottom part above it.
//   3. scanline.interpolate  interpolate: colour as three scalar fields (r, g,
//                            b), interpolated down the edges to the row's two
//                            ends, then across the row:
//                              F(X) = F(A) + t (F(B) - F(A)),  t = (X - A) / (B - A).
//
// Window space: pixel centres at integer (x, y), x right, y UP. Canvas::put_pixel
// takes window coordinates; the canvas does the flip to image rows.
//
// Which pixels (the tie rule of every gfxlabs rasterizer, docs/conventions.md):
// a triangle owns the pixel centre (x, y) when
//   y_low <= y < y_high   and, on that row,   x_left <= x < x_right,
// i.e. rows    ceil(y_low)  .. ceil(y_high) - 1
// and columns  ceil(x_left) .. ceil(x_right) - 1,
// so a centre on an edge shared by two triangles goes to exactly one of them.
// Crossings are exact doubles; never round them before the ceil.
//
// Until you finish a task its stub draws nothing (or, for interpolate, returns
// the first colour), so the lab always runs; a reached stub makes the lab exit
// with code 3 and print `not implemented: <task>`.
#include "scanline.h"

#include <gfx/todo.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace scanline {

// Task scanline.interpolate.
// Return F(A) + t (F(B) - F(A)) for each channel: fa at t = 0, fb at t = 1.
// (glm::vec3 has r, g, b members and +, -, * by a float.)
glm::vec3 interpolate(const glm::vec3& fa, const glm::vec3& fb, double t) {
    // Equal ends need no interpolation, so the one-colour cases of tasks 1 and
    // 2 never count this stub as reached.
    if (fa != fb) GFX_TODO("scanline.interpolate");
    (void)t;
    return fa;
}

// Task scanline.flat_bottom.
// Fill every pixel row y with y_low <= y < y_high between edges e0 and e1.
//
//  - Rows: from ceil(y_low) to ceil(y_high) - 1: a centre exactly on y_low is
//    in, one exactly on y_high is out (the triangle on the other side has it).
//    Clip the range to 0 .. canvas.height() - 1 BEFORE looping, in double
//    (a corner may be at 1e7; never loop over rows outside the image, and
//    never convert a double outside the int range to int).
//  - On row y, where edge e crosses it (lower end P = e.lower.position, upper
//    end Q = e.upper.position; P.y < Q.y for every row you visit):
//        x = P.x + (y - P.y) * (Q.x - P.x) / (Q.y - P.y)
//    Multiply before dividing: for corners on pixel centres the product is
//    exact, so a centre lying on the edge gives exactly its x. Always use the
//    edge's own two ends, never a point computed on it: the triangle across
//    the edge computes the same numbers only if you both start from them.
//  - The two crossings can come in either order (the winding is free): the
//    smaller x is the left end.
//  - Columns: from ceil(x_left) to ceil(x_right) - 1, clipped to
//    0 .. canvas.width() - 1, again before looping. Skip the row if empty.
//  - Colour: constant is fine first: use e0.lower.color. For task
//    scanline.interpolate, give each end the colour
//        interpolate(e.lower.color, e.upper.color, t),  t = (y - P.y) / (Q.y - P.y),
//    and each pixel on the row
//        interpolate(left colour, right colour, s),  s = (x - x_left) / (x_right - x_left),
//    with x_left and x_right the exact crossings, not the rounded columns.
//  - Write each pixel with canvas.put_pixel(x, y, colour).
void fill_rows(Canvas& canvas, double y_low, double y_high, const Edge& e0, const Edge& e1) {
    GFX_TODO("scanline.flat_bottom");
    (void)canvas, (void)y_low, (void)y_high, (void)e0, (void)e1;
}

// Task scanline.flat_bottom.
// A flat-bottom triangle: base0 and base1 share the lowest y, apex is above.
// Its pixels are the rows from the base (included) up to the apex (excluded)
// between the edges base0-apex and base1-apex; make each with make_edge, which
// puts the lower end first. base0 may be left or right of base1.
void fill_flat_bottom(Canvas& canvas, const Vertex& apex, const Vertex& base0,
                      const Vertex& base1) {
    GFX_TODO("scanline.flat_bottom");
    (void)canvas, (void)apex, (void)base0, (void)base1;
}

// Task scanline.arbitrary.
// Any triangle, its corners in any order.
//  - Draw nothing when a coordinate is NaN or infinite (std::isfinite), or when
//    the triangle has zero area: (b - a) x (c - a) == 0 (collinear corners).
//  - Sort the corners by y: bottom, middle, top.
//  - The long edge runs bottom-top. The flat-top part below the middle corner
//    is the rows from bottom.y to middle.y between edges bottom-middle and the
//    long edge; the flat-bottom part above it is the rows from middle.y to
//    top.y between edges middle-top and the long edge. Give both halves the
//    long edge itself (not a split point on it: see fill_rows); fill_rows
//    makes rows [bottom.y, middle.y) and [middle.y, top.y), which never overlap.
//  - A triangle that is already flat-bottom or flat-top needs no special case:
//    one of the two halves has no rows.
void draw_triangle(Canvas& canvas, const Vertex& a, const Vertex& b, const Vertex& c) {
    GFX_TODO("scanline.arbitrary");
    (void)canvas, (void)a, (void)b, (void)c;
}

}  // namespace scanline
