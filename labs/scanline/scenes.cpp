#include "scenes.h"

#include <gfx/error.h>
#include <gfx/random.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "scanline.h"

namespace scanline {
namespace {

using gfx::RenderRequest;

std::function<void(const Triangle&)>& triangle_observer() {
    static std::function<void(const Triangle&)> observer;
    return observer;
}

void observed(const Triangle& t) {
    if (triangle_observer()) triangle_observer()(t);
}

constexpr glm::vec3 background{0.1f, 0.1f, 0.12f};
constexpr glm::vec3 black{0.0f, 0.0f, 0.0f};
// What each triangle adds in the additive stress scenes: 128 of 255, so a pixel
// written once is mid grey, twice is white and never is black.
constexpr glm::vec3 one_coat{0.5f, 0.5f, 0.5f};

Vertex vtx(double x, double y, glm::vec3 color) { return {{x, y}, color}; }

// --param winding=ccw|cw: the corner order (counter-clockwise with y up, or not).
bool clockwise(const RenderRequest& req) {
    std::string w = req.params.get_string("winding", "ccw");
    if (w != "ccw" && w != "cw")
        throw gfx::InputError("--param winding=" + w + ": expected ccw or cw");
    return w == "cw";
}

// --param rotate=0|1|2: which corner comes first (the rasterizer must not care).
Triangle rotated(const Triangle& t, const RenderRequest& req) {
    int r = req.params.get_int("rotate", 0);
    if (r < 0 || r > 2)
        throw gfx::InputError("--param rotate=" + std::to_string(r) + ": expected 0, 1 or 2");
    if (r == 1) return {t.b, t.c, t.a};
    if (r == 2) return {t.c, t.a, t.b};
    return t;
}

// The corners as given, or in the other winding; optionally mirrored left to
// right (so the long edge is on the other side).
Triangle oriented(Triangle t, const RenderRequest& req) {
    if (req.params.get_bool("mirror", false)) {
        const double w = req.width - 1;
        for (Vertex* v : {&t.a, &t.b, &t.c}) v->position.x = w - v->position.x;
        std::swap(t.b, t.c);  // mirroring flips the winding; undo that
    }
    if (clockwise(req)) std::swap(t.b, t.c);
    return rotated(t, req);
}

// Scales a triangle designed for 64x64 to the requested size.
Triangle fit(Triangle t, const RenderRequest& req) {
    const double sx = req.width / 64.0, sy = req.height / 64.0;
    for (Vertex* v : {&t.a, &t.b, &t.c}) {
        v->position.x = (v->position.x + 0.5) * sx - 0.5;  // keep the image's edges fixed
        v->position.y = (v->position.y + 0.5) * sy - 0.5;
    }
    return t;
}

gfx::Frame draw_all(const RenderRequest& req, const std::vector<Triangle>& tris, glm::vec3 bg,
                    Canvas::Mode mode) {
    Canvas canvas(req.width, req.height, bg, mode);
    for (const Triangle& t : tris) {
        observed(t);
        draw_triangle(canvas, t);
    }
    return canvas.take_image();
}

gfx::Frame render_flat_bottom(const RenderRequest& req) {
    const glm::vec3 orange{1.0f, 0.6f, 0.2f};
    Vertex apex = vtx(24.5, 55.25, orange);
    Vertex left = vtx(6.3, 9.6, orange);
    Vertex right = vtx(57.8, 9.6, orange);
    Triangle t = fit({apex, left, right}, req);
    if (clockwise(req)) std::swap(t.b, t.c);
    Canvas canvas(req.width, req.height, background);
    observed(t);
    fill_flat_bottom(canvas, t.a, t.b, t.c);
    return canvas.take_image();
}

// Flat-bottom triangles with corners on pixel centres, in pairs that share an
// edge (a vertical one and a slanted one), drawn additively: each pair must
// come out as one even grey shape.
gfx::Frame render_flat_bottom_ties(const RenderRequest& req) {
    const glm::vec3 c = one_coat;
    const Triangle tris[] = {
        {vtx(16, 40, c), vtx(4, 8, c), vtx(16, 8, c)},
        {vtx(16, 40, c), vtx(16, 8, c), vtx(28, 8, c)},
        {vtx(44, 40, c), vtx(32, 8, c), vtx(52, 8, c)},
        {vtx(44, 40, c), vtx(52, 8, c), vtx(60, 8, c)},
        // Slope 1 edges: a centre on the edge on every row.
        {vtx(10, 46, c), vtx(4, 40, c), vtx(16, 40, c)},
        {vtx(52, 46, c), vtx(46, 40, c), vtx(58, 40, c)},
    };
    Canvas canvas(req.width, req.height, black, Canvas::Mode::add);
    for (const Triangle& t : tris) {
        observed(t);
        fill_flat_bottom(canvas, t.a, t.b, t.c);
    }
    return canvas.take_image();
}

gfx::Frame render_single(const RenderRequest& req, Triangle t) {
    return draw_all(req, {oriented(fit(t, req), req)}, background, Canvas::Mode::replace);
}

gfx::Frame render_worked_example(const RenderRequest& req) {
    int scale = req.params.get_int("scale", 16);
    if (scale < 1 || scale > 1024)
        throw gfx::InputError("--param scale=" + std::to_string(scale) + ": expected 1 to 1024");
    return draw_all(req, {worked_example(scale, 8)}, black, Canvas::Mode::replace);
}

gfx::Frame render_pixel_centres(const RenderRequest& req) {
    const glm::vec3 c = one_coat;
    std::vector<Triangle> tris = {
        // Right triangles, the right angle at each of the four corners.
        {vtx(2, 2, c), vtx(8, 2, c), vtx(2, 8, c)},
        {vtx(11, 2, c), vtx(17, 2, c), vtx(17, 8, c)},
        {vtx(20, 8, c), vtx(26, 2, c), vtx(26, 8, c)},
        {vtx(2, 11, c), vtx(8, 17, c), vtx(2, 17, c)},
        // A square split along its diagonal: one even grey square.
        {vtx(11, 11, c), vtx(17, 11, c), vtx(17, 17, c)},
        {vtx(11, 11, c), vtx(17, 17, c), vtx(11, 17, c)},
        // Steep and shallow edges through centres every second row / column.
        {vtx(20, 11, c), vtx(23, 11, c), vtx(29, 23, c)},
        {vtx(2, 20, c), vtx(14, 26, c), vtx(2, 29, c)},
        // Tiny: a centre at each corner, one or none inside.
        {vtx(20, 26, c), vtx(22, 26, c), vtx(21, 28, c)},
        {vtx(25, 26, c), vtx(26, 26, c), vtx(25, 27, c)},
    };
    return draw_all(req, tris, black, Canvas::Mode::add);
}

gfx::Frame render_tiles(const RenderRequest& req) {
    std::string pattern = req.params.get_string("pattern", "grid");
    if (pattern != "grid" && pattern != "fan" && pattern != "jitter")
        throw gfx::InputError("--param pattern=" + pattern + ": expected grid, fan or jitter");
    int n = req.params.get_int("n", 6);
    if (n < 1 || n > 256)
        throw gfx::InputError("--param n=" + std::to_string(n) + ": expected 1 to 256");
    int seed = req.params.get_int("seed", 1);
    int side = std::min(req.width, req.height);
    int lo = side / 8, hi = side - side / 8;
    return draw_all(req, make_tiles(pattern, lo, hi, n, static_cast<std::uint64_t>(seed)), black,
                    Canvas::Mode::add);
}

gfx::Frame render_slivers(const RenderRequest& req) {
    const double cx = req.width * 0.5 + 0.3, cy = req.height * 0.5 - 0.3;
    const double radius = std::min(req.width, req.height) * 0.45;
    int count = req.params.get_int("count", 360);
    if (count < 3 || count > 100000)
        throw gfx::InputError("--param count=" + std::to_string(count) + ": expected 3 to 100000");
    std::vector<Triangle> tris = make_sliver_fan(cx, cy, radius, count);
    // Needles far thinner than a pixel, in the corners: a few centres or none.
    const glm::vec3 c = one_coat;
    const double w = req.width, h = req.height;
    tris.push_back({vtx(1.2, 1.7, c), vtx(0.2 * w, 2.1, c), vtx(0.2 * w, 2.13, c)});
    tris.push_back({vtx(w - 2.5, 1.1, c), vtx(w - 2.47, 1.1, c), vtx(w - 2.0, 0.2 * h, c)});
    tris.push_back(
        {vtx(1.0, h - 2.0, c), vtx(0.2 * w, h - 2.0 - 1e-9, c), vtx(0.1 * w, h - 2.0 + 1e-9, c)});
    return draw_all(req, tris, black, Canvas::Mode::add);
}

gfx::Frame render_degenerate(const RenderRequest& req) {
    const glm::vec3 c = one_coat;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<Triangle> tris = {
        // The control: a square of two triangles, which must show.
        {vtx(4, 4, c), vtx(20, 4, c), vtx(20, 20, c)},
        {vtx(4, 4, c), vtx(20, 20, c), vtx(4, 20, c)},
        // Zero area: none of these may write a pixel.
        {vtx(30, 10, c), vtx(40, 20, c), vtx(50, 30, c)},              // collinear
        {vtx(30.5, 4.25, c), vtx(60.5, 4.25, c), vtx(45.5, 4.25, c)},  // horizontal
        {vtx(45, 35, c), vtx(45, 60, c), vtx(45, 40, c)},              // vertical
        {vtx(10, 40, c), vtx(10, 40, c), vtx(30, 50, c)},              // two corners the same
        {vtx(40, 40, c), vtx(40, 40, c), vtx(40, 40, c)},              // a point
        {vtx(-1e7, -1e7, c), vtx(1e7, 1e7, c), vtx(0, 0, c)},          // collinear, huge
        // Not a number, or infinite: drawn as nothing.
        {vtx(30, 40, c), vtx(60, 40, c), vtx(nan, 60, c)},
        {vtx(30, 50, c), vtx(60, 50, c), vtx(45, nan, c)},
        {vtx(-inf, 10, c), vtx(60, 10, c), vtx(45, 30, c)},
        {vtx(5, 25, c), vtx(inf, inf, c), vtx(5, 60, c)},
        {vtx(nan, nan, c), vtx(nan, nan, c), vtx(nan, nan, c)},
    };
    return draw_all(req, tris, black, Canvas::Mode::add);
}

gfx::Frame render_offscreen(const RenderRequest& req) {
    const glm::vec3 red{0.9f, 0.2f, 0.2f}, green{0.2f, 0.8f, 0.3f}, blue{0.25f, 0.4f, 1.0f},
        yellow{0.95f, 0.85f, 0.2f}, cover{0.15f, 0.15f, 0.3f}, white{1.0f, 1.0f, 1.0f};
    const double w = req.width, h = req.height;
    std::vector<Triangle> tris = {
        // Covers the whole image, corners far outside it.
        {vtx(-100, -100, cover), vtx(3 * w + 100, -100, cover), vtx(-100, 3 * h + 100, cover)},
        // Partly off each side.
        {vtx(-20.5, 10.2, red), vtx(15.3, 20.7, red), vtx(-5.1, 40.9, red)},
        {vtx(w - 13.4, 30.2, green), vtx(w + 26.3, 35.5, green), vtx(w + 6.1, h - 1.2, green)},
        {vtx(20.2, h - 13.5, blue), vtx(40.7, h + 26.1, blue), vtx(35.3, h - 8.4, blue)},
        {vtx(30.4, -30.6, yellow), vtx(55.8, 12.3, yellow), vtx(45.2, 15.1, yellow)},
        // Wholly off: left, right, below, above, and just past the last centre.
        {vtx(-50, 5, white), vtx(-10, 20, white), vtx(-30, 50, white)},
        {vtx(w + 10, 5, white), vtx(w + 40, 20, white), vtx(w + 30, 50, white)},
        {vtx(10, -40, white), vtx(50, -40, white), vtx(30, -1e-9, white)},
        {vtx(10, h + 40, white), vtx(50, h + 40, white), vtx(30, h - 0.5, white)},
        {vtx(w - 0.5, 10, white), vtx(w + 20, 20, white), vtx(w - 0.5, 40, white)},
        {vtx(-1e-9, 50, white), vtx(-20, 55, white), vtx(-1e-9, 60, white)},
    };
    return draw_all(req, tris, background, Canvas::Mode::replace);
}

gfx::Frame render_huge(const RenderRequest& req) {
    const glm::vec3 red{0.9f, 0.2f, 0.2f}, green{0.2f, 0.8f, 0.3f}, blue{0.25f, 0.4f, 1.0f},
        white{1.0f, 1.0f, 1.0f};
    const double big = 1e7;
    const double s = req.width / 64.0;
    std::vector<Triangle> tris = {
        // Below the line y = x + 10.3 s, whose ends are 1e7 away.
        {vtx(-big, -big + 10.3 * s, red), vtx(big, -big, red), vtx(big, big + 10.3 * s, red)},
        // A band 4 pixels tall across the image.
        {vtx(-big, 40.2 * s, green), vtx(big, 44.7 * s, green), vtx(-big, 47.9 * s, green)},
        // A spike from far below to far above.
        {vtx(20.3 * s, -big, blue), vtx(26.6 * s, -big, blue), vtx(23.4 * s, big, blue)},
        // Wholly off screen, far away.
        {vtx(big, big, white), vtx(big + 5, big, white), vtx(big, big + 5, white)},
        {vtx(-big, -big, white), vtx(-big + 1, -big, white), vtx(-big, big, white)},
    };
    return draw_all(req, tris, background, Canvas::Mode::replace);
}

gfx::Frame render_random(const RenderRequest& req) {
    int count = req.params.get_int("count", 24);
    if (count < 0 || count > 10'000'000)
        throw gfx::InputError("--param count=" + std::to_string(count) +
                              ": expected 0 to 10000000");
    int seed = req.params.get_int("seed", 7);
    double size = req.params.get_double("size", 0.3 * std::min(req.width, req.height));
    if (!(size > 0.0 && size < 1e8))
        throw gfx::InputError("--param size: expected a positive number below 1e8");
    bool smooth = req.params.get_bool("smooth", true);
    return draw_all(
        req,
        make_soup(count, static_cast<std::uint64_t>(seed), req.width, req.height, size, smooth),
        background, Canvas::Mode::replace);
}

}  // namespace

void observe_triangles(std::function<void(const Triangle&)> observer) {
    triangle_observer() = std::move(observer);
}

Triangle worked_example(int scale, int origin) {
    const double s = scale, o = origin;
    return {vtx(o, o, {1, 0, 0}), vtx(4 * s + o, o, {0, 0, 1}),
            vtx(2 * s + o, 2 * s + o, {0, 1, 0})};
}

std::vector<Triangle> make_tiles(const std::string& pattern, int lo, int hi, int n,
                                 std::uint64_t seed) {
    const glm::vec3 c = one_coat;
    std::vector<Triangle> tris;
    if (pattern == "fan") {
        // Corners every `step` pixels round the border, all on pixel centres.
        const int step = std::max(1, (hi - lo) / std::max(1, n * 2));
        std::vector<glm::dvec2> ring;
        for (int x = lo; x < hi; x += step) ring.push_back({x, lo});
        for (int y = lo; y < hi; y += step) ring.push_back({hi, y});
        for (int x = hi; x > lo; x -= step) ring.push_back({x, hi});
        for (int y = hi; y > lo; y -= step) ring.push_back({lo, y});
        const glm::dvec2 centre{(lo + hi) / 2, (lo + hi) / 2};
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const glm::dvec2 p = ring[i], q = ring[(i + 1) % ring.size()];
            tris.push_back({{centre, c}, {p, c}, {q, c}});
        }
        return tris;
    }
    // A grid of (n + 1) x (n + 1) corners; "jitter" moves the inside ones by
    // under a quarter cell, so every cell stays convex and both its triangles
    // stay inside it.
    gfx::Pcg32 rng(seed);
    const double cell = static_cast<double>(hi - lo) / n;
    std::vector<glm::dvec2> corner(static_cast<std::size_t>((n + 1) * (n + 1)));
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            glm::dvec2 p{lo + i * cell, lo + j * cell};
            if (i == n) p.x = hi;  // the border exactly, whatever the rounding
            if (j == n) p.y = hi;
            const bool inside = i > 0 && j > 0 && i < n && j < n;
            if (pattern == "jitter" && inside) {
                p.x += rng.uniform(-0.2f, 0.2f) * cell;
                p.y += rng.uniform(-0.2f, 0.2f) * cell;
            }
            corner[static_cast<std::size_t>(j * (n + 1) + i)] = p;
        }
    }
    auto at = [&](int i, int j) {
        return Vertex{corner[static_cast<std::size_t>(j * (n + 1) + i)], c};
    };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            Vertex p00 = at(i, j), p10 = at(i + 1, j), p01 = at(i, j + 1), p11 = at(i + 1, j + 1);
            if ((i + j) % 2 == 0) {
                tris.push_back({p00, p10, p11});
                tris.push_back({p00, p11, p01});
            } else {
                tris.push_back({p00, p10, p01});
                tris.push_back({p10, p11, p01});
            }
        }
    }
    return tris;
}

std::vector<Triangle> make_sliver_fan(double cx, double cy, double radius, int count) {
    const glm::vec3 c = one_coat;
    std::vector<glm::dvec2> rim(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const double a = 2.0 * std::numbers::pi * i / count;
        rim[static_cast<std::size_t>(i)] = {cx + radius * std::cos(a), cy + radius * std::sin(a)};
    }
    std::vector<Triangle> tris;
    for (int i = 0; i < count; ++i)
        tris.push_back({{{cx, cy}, c},
                        {rim[static_cast<std::size_t>(i)], c},
                        {rim[static_cast<std::size_t>((i + 1) % count)], c}});
    return tris;
}

std::vector<Triangle> make_soup(int count, std::uint64_t seed, int width, int height, double size,
                                bool smooth) {
    gfx::Pcg32 rng(seed);
    std::vector<Triangle> tris;
    tris.reserve(static_cast<std::size_t>(std::max(count, 0)));
    auto color = [&] { return glm::vec3{rng.next_float(), rng.next_float(), rng.next_float()}; };
    for (int i = 0; i < count; ++i) {
        const double cx = rng.uniform(-0.5f, width - 0.5f);
        const double cy = rng.uniform(-0.5f, height - 0.5f);
        Triangle t;
        const glm::vec3 flat = color();
        for (Vertex* v : {&t.a, &t.b, &t.c}) {
            v->position = {cx + size * rng.uniform(-1.0f, 1.0f),
                           cy + size * rng.uniform(-1.0f, 1.0f)};
            v->color = smooth ? color() : flat;
        }
        tris.push_back(t);
    }
    return tris;
}

std::vector<gfx::Scene> make_scenes() {
    std::vector<gfx::Scene> s;
    // `params`: the --param keys the scene reads (LabApp rejects any other).
    auto add = [&](std::string name, std::string description, int w, int h,
                   std::vector<std::string> params,
                   std::function<gfx::Frame(const RenderRequest&)> render) {
        gfx::Scene scene;
        scene.name = std::move(name);
        scene.description = std::move(description);
        scene.width = w;
        scene.height = h;
        scene.params = std::move(params);
        scene.render = std::move(render);
        s.push_back(std::move(scene));
    };
    add("flat_bottom",
        "one flat-bottom triangle, one colour (fill_flat_bottom); "
        "--param winding=ccw|cw",
        64, 64, {"winding"}, render_flat_bottom);
    add("flat_bottom_ties",
        "flat-bottom triangles on pixel centres sharing edges, drawn additively", 64, 48, {},
        render_flat_bottom_ties);
    add("flat_top", "one flat-top triangle, one colour; --param winding=ccw|cw, rotate=0..2", 64,
        64, {"winding", "rotate", "mirror"}, [](const RenderRequest& r) {
            const glm::vec3 c{0.3f, 0.8f, 0.4f};
            return render_single(r, {vtx(36.2, 8.9, c), vtx(58.1, 54.4, c), vtx(7.7, 54.4, c)});
        });
    add("arbitrary",
        "one general triangle, one colour; --param winding=ccw|cw, rotate=0..2, "
        "mirror=true",
        64, 64, {"winding", "rotate", "mirror"}, [](const RenderRequest& r) {
            const glm::vec3 c{0.4f, 0.6f, 1.0f};
            return render_single(r, {vtx(9.3, 14.7, c), vtx(55.6, 27.2, c), vtx(22.9, 58.1, c)});
        });
    add("smooth",
        "one general triangle with red, green and blue corners; --param "
        "winding=ccw|cw, rotate=0..2, mirror=true",
        64, 64, {"winding", "rotate", "mirror"}, [](const RenderRequest& r) {
            return render_single(r, {vtx(6.5, 8.25, {1, 0, 0}), vtx(58.75, 21.5, {0, 1, 0}),
                                     vtx(27.0, 57.5, {0, 0, 1})});
        });
    add("worked_example",
        "(0,0) red, (4,0) blue, (2,2) green scaled by --param scale (16) "
        "and moved by (8,8): at (2,1) the colour is (0.25, 0.5, 0.25)",
        80, 48, {"scale"}, render_worked_example);
    add("pixel_centres", "small triangles with every corner on a pixel centre, drawn additively",
        32, 32, {}, render_pixel_centres);
    add("tiles",
        "a square tiled by triangles sharing edges, drawn additively: even grey "
        "means every pixel once; --param pattern=grid|fan|jitter, n, seed",
        128, 128, {"pattern", "n", "seed"}, render_tiles);
    add("slivers",
        "a fan of slivers sharing edges and needles thinner than a pixel, drawn "
        "additively; --param count",
        128, 128, {"count"}, render_slivers);
    add("degenerate",
        "a square of two triangles among zero-area and NaN/Inf triangles, which "
        "must draw nothing",
        64, 64, {}, render_degenerate);
    add("offscreen", "triangles partly and wholly outside the image", 64, 64, {}, render_offscreen);
    add("huge", "triangles with corners 1e7 pixels away", 64, 64, {}, render_huge);
    add("random", "random triangles; --param count, seed, size, smooth=true|false", 128, 128, {"count", "seed", "size", "smooth"},
        render_random);
    add("soup", "a soup of 100000 small random triangles (the benchmark); --param count, seed",
        1000, 1000, {"count", "seed"}, [](const RenderRequest& r) {
            int count = r.params.get_int("count", 100000);
            if (count < 0 || count > 10'000'000)
                throw gfx::InputError("--param count=" + std::to_string(count) +
                                      ": expected 0 to 10000000");
            int seed = r.params.get_int("seed", 2026);
            return draw_all(
                r,
                make_soup(count, static_cast<std::uint64_t>(seed), r.width, r.height, 12.0, true),
                background, Canvas::Mode::replace);
        });
    return s;
}

}  // namespace scanline
