// gfx/raster.h against known answers: tiled squares cover every pixel once,
// the tie rule against an exact integer reference, degenerate, NaN and huge
// input, and interpolation at points whose value follows from the corners.
#include <gfx/random.h>
#include <gfx/raster.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <glm/vec2.hpp>
#include <limits>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

namespace {

using Pixel = std::pair<int, int>;

struct Scalar {
    float v = 0.0f;
};
using V = gfx::WindowVertex<Scalar>;

V vtx(double x, double y, float v = 0.0f) { return V{x, y, Scalar{v}}; }

// How often each pixel of a w x h image was emitted; fails on a pixel outside.
struct Coverage {
    int w, h;
    std::vector<int> count;
    Coverage(int width, int height)
        : w(width), h(height), count(static_cast<std::size_t>(width * height), 0) {}
    void add(const V& a, const V& b, const V& c) {
        gfx::rasterize(a, b, c, w, h, [&](int x, int y, const Scalar&) {
            REQUIRE((x >= 0 && x < w && y >= 0 && y < h));
            ++count[static_cast<std::size_t>(y * w + x)];
        });
    }
    int at(int x, int y) const { return count[static_cast<std::size_t>(y * w + x)]; }
};

std::set<Pixel> pixels(const V& a, const V& b, const V& c, int w, int h) {
    std::set<Pixel> out;
    gfx::rasterize(a, b, c, w, h, [&](int x, int y, const Scalar&) {
        REQUIRE(out.insert({x, y}).second);  // each pixel once
    });
    return out;
}

// The tie rule in exact integer arithmetic, for corners on a 1/8 pixel grid
// (coordinates given in eighths): the centre is in where all three edge
// functions of the counter-clockwise triangle are positive, or zero on a
// "left" edge (going down, y up) or a bottom edge (horizontal, going right).
// That is y_min <= y < y_max and x_left <= x < x_right, written without rows.
std::set<Pixel> reference(std::array<std::int64_t, 6> p, int w, int h) {
    std::int64_t area = (p[2] - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (p[3] - p[1]);
    std::set<Pixel> out;
    if (area == 0) return out;
    if (area < 0) {  // make it counter-clockwise
        std::swap(p[2], p[4]);
        std::swap(p[3], p[5]);
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool in = true;
            for (int e = 0; e < 3 && in; ++e) {
                const std::int64_t ax = p[2 * e], ay = p[2 * e + 1];
                const std::int64_t bx = p[(2 * e + 2) % 6], by = p[(2 * e + 3) % 6];
                const std::int64_t dx = bx - ax, dy = by - ay;
                const std::int64_t f = dx * (8 * y - ay) - dy * (8 * x - ax);
                const bool owns_ties = dy < 0 || (dy == 0 && dx > 0);
                in = f > 0 || (f == 0 && owns_ties);
            }
            if (in) out.insert({x, y});
        }
    return out;
}

}  // namespace

TEST_CASE("the tie rule equals an exact reference on grid-aligned triangles") {
    // Corners on an eighth-pixel grid (exact in double), a third of them on
    // pixel centres: vertices on centres, axis-aligned edges, slivers, shared
    // edges with neighbours, both windings, corners outside the image.
    gfx::Pcg32 rng(11);
    const int w = 24, h = 20;
    int nonempty = 0;
    for (int i = 0; i < 3000; ++i) {
        std::array<std::int64_t, 6> p{};
        const int span = i % 3 == 0 ? 4 : 40;
        for (int k = 0; k < 6; ++k) {
            const auto base = static_cast<std::int64_t>(rng.below(span * 8)) - 8 * 4;
            p[static_cast<std::size_t>(k)] = rng.below(3) == 0 ? base / 8 * 8 : base;
        }
        auto at = [&](int k) {
            return vtx(p[static_cast<std::size_t>(2 * k)] / 8.0,
                       p[static_cast<std::size_t>(2 * k + 1)] / 8.0);
        };
        const std::set<Pixel> expected = reference(p, w, h);
        nonempty += expected.empty() ? 0 : 1;
        INFO("corners (eighths): " << p[0] << "," << p[1] << " " << p[2] << "," << p[3] << " "
                                   << p[4] << "," << p[5]);
        REQUIRE(pixels(at(0), at(1), at(2), w, h) == expected);
        // Any corner order, either winding: the same pixels.
        REQUIRE(pixels(at(2), at(0), at(1), w, h) == expected);
        REQUIRE(pixels(at(1), at(0), at(2), w, h) == expected);
    }
    CHECK(nonempty > 1000);
}

TEST_CASE("a tiled square covers every pixel exactly once") {
    SECTION("corners on pixel centres, diagonals alternating") {
        const int lo = 3, hi = 43, n = 8;
        Coverage cov(48, 48);
        const double cell = (hi - lo) / static_cast<double>(n);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double x0 = lo + i * cell, x1 = lo + (i + 1) * cell;
                const double y0 = lo + j * cell, y1 = lo + (j + 1) * cell;
                if ((i + j) % 2 == 0) {
                    cov.add(vtx(x0, y0), vtx(x1, y0), vtx(x1, y1));
                    cov.add(vtx(x0, y0), vtx(x1, y1), vtx(x0, y1));
                } else {
                    cov.add(vtx(x0, y0), vtx(x1, y0), vtx(x0, y1));
                    cov.add(vtx(x1, y0), vtx(x1, y1), vtx(x0, y1));
                }
            }
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 48; ++x)
                REQUIRE(cov.at(x, y) == (x >= lo && x < hi && y >= lo && y < hi ? 1 : 0));
    }
    SECTION("the whole image, inside corners jittered off the pixel centres") {
        const int w = 61, h = 47, n = 9;
        gfx::Pcg32 rng(3);
        std::vector<V> c(static_cast<std::size_t>((n + 1) * (n + 1)));
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                // The border is the image's edge, half a pixel outside the centres.
                double x = -0.5 + w * static_cast<double>(i) / n;
                double y = -0.5 + h * static_cast<double>(j) / n;
                if (i > 0 && i < n) x += rng.uniform(-1.5f, 1.5f);
                if (j > 0 && j < n) y += rng.uniform(-1.5f, 1.5f);
                c[static_cast<std::size_t>(j * (n + 1) + i)] = vtx(x, y);
            }
        auto at = [&](int i, int j) { return c[static_cast<std::size_t>(j * (n + 1) + i)]; };
        Coverage cov(w, h);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                cov.add(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                cov.add(at(i + 1, j + 1), at(i, j + 1), at(i, j));  // other order, same diagonal
            }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) REQUIRE(cov.at(x, y) == 1);
    }
    SECTION("a fan of 2000 slivers around an off-centre point") {
        const int w = 64, h = 64, count = 2000;
        const double cx = 31.37, cy = 30.91, r = 100.0;  // the rim is outside the image
        Coverage cov(w, h);
        for (int i = 0; i < count; ++i) {
            const double a0 = 2.0 * std::numbers::pi * i / count,
                         a1 = 2.0 * std::numbers::pi * (i + 1) / count;
            cov.add(vtx(cx, cy), vtx(cx + r * std::cos(a0), cy + r * std::sin(a0)),
                    vtx(cx + r * std::cos(a1), cy + r * std::sin(a1)));
        }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) REQUIRE(cov.at(x, y) == 1);
    }
}

TEST_CASE("degenerate, NaN, Inf and out-of-range triangles draw nothing") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const V tris[][3] = {
        {vtx(1, 1), vtx(10, 10), vtx(20, 20)},                // collinear
        {vtx(5, 5), vtx(5, 5), vtx(5, 5)},                    // a point
        {vtx(2.5, 3), vtx(20.5, 3), vtx(9, 3)},               // horizontal
        {vtx(-1e7, -1e7), vtx(1e7, 1e7), vtx(0, 0)},          // collinear, huge
        {vtx(nan, 1), vtx(30, 1), vtx(1, 30)},                // NaN
        {vtx(1, 1), vtx(30, nan), vtx(1, 30)},                //
        {vtx(1, 1), vtx(inf, 1), vtx(1, 30)},                 // Inf
        {vtx(-inf, -inf), vtx(inf, -inf), vtx(0, inf)},       //
        {vtx(-2e30, -2e30), vtx(2e30, -2e30), vtx(0, 2e30)},  // beyond max_window_coordinate
        {vtx(-1e300, -1e300), vtx(1e300, -1e300), vtx(0, 1e300)},
    };
    for (const auto& t : tris) {
        int emitted = 0;
        const bool drawn =
            gfx::rasterize(t[0], t[1], t[2], 32, 32, [&](int, int, const Scalar&) { ++emitted; });
        CHECK_FALSE(drawn);
        CHECK(emitted == 0);
    }
    // An empty image draws nothing either.
    int emitted = 0;
    gfx::rasterize(vtx(-5, -5), vtx(50, -5), vtx(-5, 50), 0, 10,
                   [&](int, int, const Scalar&) { ++emitted; });
    CHECK(emitted == 0);
}

TEST_CASE("huge coordinates: exact pixels, and off-screen parts cost nothing") {
    SECTION("corners 1e7 away: the line y = x + 3 through the image") {
        // Right of the line through (-1e7, -1e7 + 3) and (1e7, 1e7 + 3); its
        // crossings x = y - 3 are exact, and they are the rows' left ends,
        // so centres on the line are in: y <= x + 3.
        const std::set<Pixel> got =
            pixels(vtx(-1e7, -1e7 + 3), vtx(1e7, -1e7), vtx(1e7, 1e7 + 3), 40, 30);
        std::set<Pixel> expected;
        for (int y = 0; y < 30; ++y)
            for (int x = 0; x < 40; ++x)
                if (y <= x + 3) expected.insert({x, y});
        CHECK(got == expected);
    }
    SECTION("corners at 1e30: the whole image once, at once") {
        Coverage cov(300, 200);
        cov.add(vtx(-1e30, -1e30), vtx(1e30, -1e30), vtx(-1e30, 1e30));
        cov.add(vtx(1e30, -1e30), vtx(1e30, 1e30), vtx(-1e30, 1e30));
        for (int y = 0; y < 200; ++y)
            for (int x = 0; x < 300; ++x) REQUIRE(cov.at(x, y) == 1);
    }
    SECTION("wholly off screen, huge and tall: nothing") {
        int emitted = 0;
        gfx::rasterize(vtx(1e9, -1e29), vtx(1e9 + 3, -1e29), vtx(1e9, 1e29), 64, 64,
                       [&](int, int, const Scalar&) { ++emitted; });
        CHECK(emitted == 0);
    }
}

TEST_CASE("interpolation: known values at the centroid and of affine fields") {
    SECTION("the centroid gets the mean of the corners") {
        // Corners on pixel centres, centroid (10, 10) on one too.
        float at_centroid = -1.0f;
        gfx::rasterize(vtx(0, 0, 0.3f), vtx(30, 0, 0.9f), vtx(0, 30, 0.6f), 40, 40,
                       [&](int x, int y, const Scalar& s) {
                           if (x == 10 && y == 10) at_centroid = s.v;
                       });
        CHECK(at_centroid == Approx(0.6f).margin(1e-6));
    }
    SECTION("an affine field is reproduced at every pixel, a constant exactly") {
        struct Fields {
            float affine;
            float constant;
            glm::vec2 pos;
        };
        auto f = [](double x, double y) { return static_cast<float>(0.25 * x - 0.5 * y + 7.0); };
        using W = gfx::WindowVertex<Fields>;
        auto corner = [&](double x, double y) {
            return W{x, y, Fields{f(x, y), 0.1f, {static_cast<float>(x), static_cast<float>(y)}}};
        };
        int count = 0;
        gfx::rasterize(corner(3.3, 1.7), corner(57.1, 12.4), corner(20.6, 44.9), 64, 64,
                       [&](int x, int y, const Fields& v) {
                           ++count;
                           REQUIRE(v.affine == Approx(f(x, y)).margin(1e-4));
                           REQUIRE(v.constant == 0.1f);
                           REQUIRE(v.pos.x == Approx(x).margin(1e-4));
                           REQUIRE(v.pos.y == Approx(y).margin(1e-4));
                       });
        CHECK(count > 900);
    }
    SECTION("the pixel loop's hoisted form gives LerpFields' own floats") {
        gfx::Pcg32 rng(5);
        for (int i = 0; i < 200; ++i) {
            V c[3];
            for (V& v : c) v = vtx(rng.uniform(-10, 50), rng.uniform(-10, 50), rng.next_float());
            std::vector<float> fast, called;
            gfx::rasterize(c[0], c[1], c[2], 40, 40,
                           [&](int, int, const Scalar& s) { fast.push_back(s.v); });
            auto per_call = [](const Scalar& a, const Scalar& b, double t) {
                return gfx::LerpFields{}(a, b, t);
            };
            gfx::rasterize(
                c[0], c[1], c[2], 40, 40, [&](int, int, const Scalar& s) { called.push_back(s.v); },
                per_call);
            REQUIRE(fast == called);
        }
    }
}

TEST_CASE("a lab's lerp policy is used for every step") {
    // A double attribute through a policy that counts its calls: two per
    // row (the edge crossings) and one per pixel.
    using D = gfx::WindowVertex<double>;
    int calls = 0;
    auto lerp = [&](double a, double b, double t) {
        ++calls;
        return a + t * (b - a);
    };
    int pixels_drawn = 0, rows = 0, last_row = -1;
    double at_centroid = 0.0;
    gfx::rasterize(
        D{0, 0, 3.0}, D{30, 0, 9.0}, D{0, 30, 6.0}, 40, 40,
        [&](int x, int y, double v) {
            ++pixels_drawn;
            if (y != last_row) ++rows;
            last_row = y;
            if (x == 10 && y == 10) at_centroid = v;
        },
        lerp);
    CHECK(rows == 30);
    CHECK(calls == 2 * rows + pixels_drawn);
    CHECK(at_centroid == Approx(6.0).epsilon(1e-12));
}
