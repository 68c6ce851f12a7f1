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
#include <cstdlib>
#include <glm/vec2.hpp>
#include <limits>
#include <new>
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

// ---- (b) clip-space triangles ----------------------------------------------------

namespace {

struct Uvw {
    float u = 0.0f;
};
using C = gfx::ClipVertex<Uvw>;

C cv(double x, double y, double z, double w, float u = 0.0f) { return C{{x, y, z, w}, Uvw{u}}; }

std::set<Pixel> clip_pixels(const C& a, const C& b, const C& c, int w, int h,
                            const gfx::ClipOptions& options = {}) {
    std::set<Pixel> out;
    gfx::rasterize_clip(a, b, c, w, h, options, [&](int x, int y, float, const Uvw&) {
        REQUIRE(out.insert({x, y}).second);
    });
    return out;
}

// The exact reference of a convex polygon given in eighths of a pixel: the
// union of its fan's triangles (each pixel on a diagonal goes to one of them).
std::set<Pixel> reference_polygon(const std::vector<std::array<std::int64_t, 2>>& p, int w, int h) {
    std::set<Pixel> out;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const std::set<Pixel> part =
            reference({p[0][0], p[0][1], p[i][0], p[i][1], p[i + 1][0], p[i + 1][1]}, w, h);
        for (const Pixel& q : part) REQUIRE(out.insert(q).second);
    }
    return out;
}

// Allocations made by this thread (global operator new replaced below).
thread_local long allocations = 0;

}  // namespace

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (Catch2 registers its tests with them): otherwise the
// library's nothrow new allocates what the replaced delete frees, a mismatch
// that AddressSanitizer reports.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    return std::malloc(size ? size : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

TEST_CASE("near-plane clipping: the pixels of the analytically clipped polygon") {
    // 64 x 64: window x = 32 ndc_x + 31.5, so NDC in 1/256 steps lands on
    // eighths of a pixel, and every cut below is at t = 1/2 or 1/4: exact.
    const int w = 64, h = 64;
    auto eighths = [](double ndc) { return static_cast<std::int64_t>(8 * (32 * ndc + 31.5)); };
    SECTION("one corner behind the near plane (w = 1 for all): a quadrilateral") {
        // z + w: -2 at a, 2 at b and c; the cuts are the midpoints of a-b and c-a.
        const C a = cv(-0.75, -0.5, -3, 1), b = cv(0.75, -0.25, 1, 1), c = cv(0.25, 0.75, 1, 1);
        const auto got = clip_pixels(a, b, c, w, h);
        // Corners in the clipper's order: the cut a-b, b, c, the cut c-a.
        const std::vector<std::array<std::int64_t, 2>> poly = {{eighths(0.0), eighths(-0.375)},
                                                               {eighths(0.75), eighths(-0.25)},
                                                               {eighths(0.25), eighths(0.75)},
                                                               {eighths(-0.25), eighths(0.125)}};
        CHECK(got == reference_polygon(poly, w, h));
        CHECK(got.size() > 400);
        // Without clipping the corner is drawn (w > 0): more pixels.
        gfx::ClipOptions no_clip;
        no_clip.clip_near = false;
        CHECK(clip_pixels(a, b, c, w, h, no_clip).size() > got.size());
    }
    SECTION("two corners behind the eye (w < 0), perspective: a triangle") {
        // a is in front (z + w = 2 at w = 2); b and c have z + w = -2 (w = -1),
        // cut at t = 1/2 from a; the cuts have w = 1/2.
        const C a = cv(0.25, -0.5, 0, 2), b = cv(-1.5, 2, -1, -1), c = cv(1.5, 1, -1, -1);
        const auto got = clip_pixels(a, b, c, w, h);
        // Cut a-b: (-0.625, 0.75, -0.5, 0.5) -> NDC (-1.25, 1.5): partly off screen.
        // Cut c-a: (0.875, 0.25, -0.5, 0.5) -> NDC (1.75, 0.5).
        const std::vector<std::array<std::int64_t, 2>> poly = {{eighths(0.125), eighths(-0.25)},
                                                               {eighths(-1.25), eighths(1.5)},
                                                               {eighths(1.75), eighths(0.5)}};
        CHECK(got == reference_polygon(poly, w, h));
        CHECK(got.size() > 200);
        // Without near clipping a corner behind the eye drops the triangle.
        gfx::ClipOptions no_clip;
        no_clip.clip_near = false;
        CHECK(clip_pixels(a, b, c, w, h, no_clip).empty());
    }
    SECTION("wholly behind the near plane, or NaN: nothing") {
        CHECK(clip_pixels(cv(0, 0, -3, 1), cv(1, 0, -2, 1), cv(0, 1, -5, 1), w, h).empty());
        const double nan = std::numeric_limits<double>::quiet_NaN();
        CHECK(clip_pixels(cv(0, 0, 0, nan), cv(1, 0, 0, 1), cv(0, 1, 0, 1), w, h).empty());
        CHECK(clip_pixels(cv(nan, 0, 0, 1), cv(1, 0, 0, 1), cv(0, 1, 0, 1), w, h).empty());
    }
    SECTION("a quad split into two triangles crossing the plane: each pixel once") {
        // Clipped along the shared diagonal's cut, which both compute alike.
        std::vector<int> count(static_cast<std::size_t>(w * h), 0);
        const C p00 = cv(-0.9, -0.8, -2.3, 1.1), p10 = cv(0.7, -0.9, 0.9, 1.3),
                p11 = cv(0.8, 0.7, 0.4, 1.7), p01 = cv(-0.7, 0.9, -1.9, 0.9);
        for (const auto& t : {std::array<C, 3>{p00, p10, p11}, std::array<C, 3>{p11, p01, p00}})
            gfx::rasterize_clip(t[0], t[1], t[2], w, h, {}, [&](int x, int y, float, const Uvw&) {
                ++count[static_cast<std::size_t>(y * w + x)];
            });
        CHECK(*std::max_element(count.begin(), count.end()) == 1);
        CHECK(std::count(count.begin(), count.end(), 1) > 500);
    }
}

TEST_CASE("perspective-correct interpolation: the value at the surface point seen") {
    // A triangle in clip space (w from 1 to 4); u is linear over it in clip
    // space. At pixel (x, y), the surface point P(s, r) = p0 + s e1 + r e2 with
    // P.x = nx P.w and P.y = ny P.w (nx, ny: the pixel centre's NDC) gives u.
    const int w = 80, h = 60;
    const glm::dvec4 p0(-1.8, -1.5, -0.5, 2.0), p1(3.6, -0.8, 1.0, 4.0), p2(-0.2, 0.9, 0.2, 1.0);
    const float u0 = 0.0f, u1 = 1.0f, u2 = 0.25f;
    const glm::dvec4 e1 = p1 - p0, e2 = p2 - p0;
    auto analytic = [&](int x, int y, double& u, double& z_ndc) {
        const double nx = (x + 0.5) / (0.5 * w) - 1.0, ny = (y + 0.5) / (0.5 * h) - 1.0;
        // (e1.x - nx e1.w) s + (e2.x - nx e2.w) r = nx p0.w - p0.x, and the same for y.
        const double a = e1.x - nx * e1.w, b = e2.x - nx * e2.w, e = nx * p0.w - p0.x;
        const double c = e1.y - ny * e1.w, d = e2.y - ny * e2.w, f = ny * p0.w - p0.y;
        const double det = a * d - b * c;
        const double s = (e * d - b * f) / det, r = (a * f - e * c) / det;
        u = u0 + s * (u1 - u0) + r * (u2 - u0);
        const glm::dvec4 p = p0 + s * e1 + r * e2;
        z_ndc = p.z / p.w;
    };
    const C a{p0, {u0}}, b{p1, {u1}}, c{p2, {u2}};
    int count = 0;
    double worst_linear = 0.0;
    gfx::rasterize_clip(a, b, c, w, h, {}, [&](int x, int y, float depth, const Uvw& v) {
        double u, z;
        analytic(x, y, u, z);
        ++count;
        REQUIRE(v.u == Approx(u).margin(2e-5));
        REQUIRE(depth == Approx(z).margin(2e-5));
    });
    CHECK(count > 500);
    // Screen-linear interpolation differs (by far more than rounding) where w varies.
    gfx::ClipOptions linear;
    linear.interpolation = gfx::Interpolation::screen_linear;
    gfx::rasterize_clip(a, b, c, w, h, linear, [&](int x, int y, float depth, const Uvw& v) {
        double u, z;
        analytic(x, y, u, z);
        worst_linear = std::max(worst_linear, std::abs(v.u - u));
        REQUIRE(depth == Approx(z).margin(2e-5));  // depth is affine: the same either way
    });
    CHECK(worst_linear > 0.05);
}

TEST_CASE("a lab's lerp policy in clip space: perspective-correct through it too") {
    // The same triangle as above, u as a double through a policy of its own.
    const int w = 80, h = 60;
    using D = gfx::ClipVertex<double>;
    const D a{{-1.8, -1.5, -0.5, 2.0}, 0.0}, b{{3.6, -0.8, 1.0, 4.0}, 1.0},
        c{{-0.2, 0.9, 0.2, 1.0}, 0.25};
    std::vector<double> with_policy;
    std::vector<float> with_fields;
    auto lerp = [](double p, double q, double t) { return p + t * (q - p); };
    gfx::rasterize_clip(
        a, b, c, w, h, {}, [&](int, int, float, double u) { with_policy.push_back(u); }, lerp);
    const C fa{a.position, {0.0f}}, fb{b.position, {1.0f}}, fc{c.position, {0.25f}};
    gfx::rasterize_clip(fa, fb, fc, w, h, {},
                        [&](int, int, float, const Uvw& u) { with_fields.push_back(u.u); });
    REQUIRE(with_policy.size() == with_fields.size());
    for (std::size_t i = 0; i < with_policy.size(); ++i)
        REQUIRE(with_policy[i] == Approx(with_fields[i]).margin(2e-5));
}

TEST_CASE("back-face culling by winding in window space") {
    const int w = 32, h = 32;
    const C a = cv(-0.5, -0.5, 0, 1), b = cv(0.5, -0.5, 0, 1), c = cv(0, 0.5, 0, 1);  // ccw
    gfx::ClipOptions back, front;
    back.cull = gfx::Cull::back;
    front.cull = gfx::Cull::front;
    const auto ccw = clip_pixels(a, b, c, w, h);
    REQUIRE(!ccw.empty());
    CHECK(clip_pixels(a, b, c, w, h, back) == ccw);
    CHECK(clip_pixels(a, b, c, w, h, front).empty());
    CHECK(clip_pixels(a, c, b, w, h, back).empty());
    CHECK(clip_pixels(a, c, b, w, h, front) == ccw);
    CHECK(clip_pixels(a, c, b, w, h) == ccw);
}

TEST_CASE("the rasterizer allocates nothing per triangle") {
    gfx::Pcg32 rng(9);
    long emitted = 0;
    const long before = allocations;
    for (int i = 0; i < 300; ++i) {
        auto r = [&] { return static_cast<double>(rng.uniform(-1.5f, 1.5f)); };
        const C a = cv(r(), r(), r(), 1.0 + r() / 2), b = cv(r(), r(), r(), 1.0),
                c = cv(r(), r(), r(), 0.7 + r() / 3);
        gfx::ClipOptions o;
        o.clip_far = i % 2 == 0;
        gfx::rasterize_clip(a, b, c, 64, 64, o, [&](int, int, float, const Uvw&) { ++emitted; });
        gfx::rasterize(vtx(r() * 40, r() * 40), vtx(r() * 40, r() * 40), vtx(r() * 40, r() * 40),
                       64, 64, [&](int, int, const Scalar&) { ++emitted; });
    }
    CHECK(allocations == before);
    CHECK(emitted > 10000);
}

TEST_CASE("tile by tile: the same fragments, in the same order per pixel") {
    // Random triangles (some off screen, some huge) drawn in order and through
    // TileBins with tiles of several shapes: every pixel receives the same sequence of
    // (triangle, attribute) fragments, bit for bit.
    gfx::Pcg32 rng(21);
    const int w = 70, h = 45;
    std::vector<std::array<V, 3>> tris;
    for (int i = 0; i < 400; ++i) {
        const double s = i % 50 == 0 ? 1e6 : 25.0;
        auto r = [&](double lo, double hi) {
            return static_cast<double>(rng.uniform(float(lo), float(hi)));
        };
        const double cx = r(-10, w + 10), cy = r(-10, h + 10);
        tris.push_back({vtx(cx + s * r(-1, 1), cy + s * r(-1, 1), rng.next_float()),
                        vtx(cx + s * r(-1, 1), cy + s * r(-1, 1), rng.next_float()),
                        vtx(cx + s * r(-1, 1), cy + s * r(-1, 1), rng.next_float())});
    }
    using Seq = std::vector<std::vector<std::pair<std::uint32_t, float>>>;
    Seq in_order(static_cast<std::size_t>(w * h)), tiled(static_cast<std::size_t>(w * h));
    for (std::uint32_t i = 0; i < tris.size(); ++i)
        gfx::rasterize(tris[i][0], tris[i][1], tris[i][2], w, h,
                       [&](int x, int y, const Scalar& s) {
                           in_order[static_cast<std::size_t>(y * w + x)].push_back({i, s.v});
                       });
    // Square tiles, rows of the image, and tall rectangles.
    const struct {
        int width, height, count;
    } shapes[] = {{16, 16, 5 * 3}, {w, 7, 1 * 7}, {23, 30, 4 * 2}};
    for (const auto& shape : shapes) {
        gfx::TileBins bins(w, h, shape.width, shape.height);
        for (std::uint32_t i = 0; i < tris.size(); ++i)
            bins.add(i, tris[i][0], tris[i][1], tris[i][2]);
        for (auto& pixel : tiled) pixel.clear();
        int tiles = 0;
        bins.for_each_tile([&](const gfx::PixelRect& tile, const std::vector<std::uint32_t>& list) {
            ++tiles;
            for (const std::uint32_t i : list)
                gfx::rasterize(
                    tris[i][0], tris[i][1], tris[i][2], tile, [&](int x, int y, const Scalar& s) {
                        REQUIRE((x >= tile.x0 && x < tile.x1 && y >= tile.y0 && y < tile.y1));
                        tiled[static_cast<std::size_t>(y * w + x)].push_back({i, s.v});
                    });
        });
        CHECK(tiles == shape.count);
        CHECK(tiled == in_order);
    }
    std::size_t fragments = 0;
    for (const auto& p : in_order) fragments += p.size();
    CHECK(fragments > 20000);
}
