// Known answers of the transparency lab, checked on the solution code.
#include <gfx/camera.h>
#include <gfx/image.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>

#include "composite.h"
#include "raster.h"
#include "scenes.h"

using namespace transparency;

namespace {

const glm::vec4 white{1.0f, 1.0f, 1.0f, 1.0f};
const glm::vec4 black{0.0f, 0.0f, 0.0f, 1.0f};

Framebuffer render(const std::vector<Triangle>& tris, Mode mode, int w, int h, glm::vec4 bg = black,
                   int passes = default_max_passes) {
    Framebuffer fb(w, h, bg);
    draw(tris, fb, mode, passes);
    return fb;
}

// The 8-bit pixel at window (x, y).
gfx::Rgba8 pixel(const Framebuffer& fb, int x, int y) { return gfx::to_rgba8(fb.at(x, y).rgba); }

gfx::Rgba8 rgba8(int r, int g, int b, int a = 255) {
    return {static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
            static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(a)};
}

bool same_floats(const Framebuffer& a, const Framebuffer& b) {
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (a.at(x, y).rgba != b.at(x, y).rgba) return false;
    return true;
}

// The same bits in every channel and depth of every pixel.
bool same_bits(const Framebuffer& a, const Framebuffer& b) {
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const Pixel p = a.at(x, y), q = b.at(x, y);
            const float fp[5] = {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a, p.depth};
            const float fq[5] = {q.rgba.r, q.rgba.g, q.rgba.b, q.rgba.a, q.depth};
            if (std::memcmp(fp, fq, sizeof fp) != 0) return false;
        }
    return true;
}

struct Diff {
    int max = 0;          // largest channel difference, 8-bit steps
    double mean = 0;      // mean over all channels (RGB) and pixels
    double over_one = 0;  // share of pixels with a channel more than 1 step off
};

Diff diff(const gfx::ImageRgba8& a, const gfx::ImageRgba8& b) {
    Diff d;
    double sum = 0;
    std::size_t over = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const gfx::Rgba8 p = a.pixels()[i], q = b.pixels()[i];
        const int e[3] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)};
        const int m = std::max({e[0], e[1], e[2]});
        d.max = std::max(d.max, m);
        sum += e[0] + e[1] + e[2];
        over += m > 1 ? 1 : 0;
    }
    d.mean = sum / (3.0 * static_cast<double>(a.pixels().size()));
    d.over_one = static_cast<double>(over) / static_cast<double>(a.pixels().size());
    return d;
}

int count_fragments(const Triangle& t, int w, int h) {
    int n = 0;
    for_each_fragment(t, w, h, [&](const Fragment&) { ++n; });
    return n;
}

}  // namespace

// ---------------------------------------------------------------------------
// over

TEST_CASE("quiz: 25% transparent red over blue on white has the derived 8-bit values") {
    // alpha 0.75 each. Blue on white: (0.25, 0.25, 1). Red over that:
    // r = 0.75 + 0.25 * 0.25 = 0.8125 -> floor(207.19 + 0.5) = 207
    // g = 0.25 * 0.25 = 0.0625 -> floor(15.94 + 0.5) = 16, b = 0.25 -> 64.
    const glm::vec4 red{1, 0, 0, 0.75f}, blue{0, 0, 1, 0.75f};
    CHECK(gfx::to_rgba8(over(red, over(blue, white))) == rgba8(207, 16, 64));
    CHECK(gfx::to_rgba8(over(blue, over(red, white))) == rgba8(64, 16, 207));
    CHECK(gfx::to_rgba8(over(red, white)) == rgba8(255, 64, 64));
    CHECK(gfx::to_rgba8(over(blue, white)) == rgba8(64, 64, 255));
    // Alpha from a transparent start: 0.75, then 0.75 + 0.25 * 0.75 = 0.9375 -> 239.
    const glm::vec4 clear{0, 0, 0, 0};
    CHECK(gfx::to_unorm8(over(red, clear).a) == 191);
    CHECK(gfx::to_unorm8(over(red, over(blue, clear)).a) == 239);
}

TEST_CASE("quiz scene: every region has its exact answer, both orders") {
    // Window coordinates: blue covers 8..39, red 24..55, overlap 24..39.
    const Framebuffer rb = render(quiz_squares(true), Mode::unsorted, 64, 64, white);
    CHECK(pixel(rb, 30, 30) == rgba8(207, 16, 64));
    CHECK(pixel(rb, 10, 10) == rgba8(64, 64, 255));
    CHECK(pixel(rb, 50, 50) == rgba8(255, 64, 64));
    CHECK(pixel(rb, 2, 60) == rgba8(255, 255, 255));
    const Framebuffer br = render(quiz_squares(false), Mode::unsorted, 64, 64, white);
    CHECK(pixel(br, 30, 30) == rgba8(64, 16, 207));
    // Edges: pixel 39 is in blue, 40 is not; 24 is in red, 23 is not.
    CHECK(pixel(rb, 39, 10) == rgba8(64, 64, 255));
    CHECK(pixel(rb, 40, 10) == rgba8(255, 255, 255));
    CHECK(pixel(rb, 24, 50) == rgba8(255, 64, 64));
    CHECK(pixel(rb, 23, 50) == rgba8(255, 255, 255));
    // The alpha view (the case quiz_alpha): a transparent start, alpha as grey.
    const gfx::ImageRgba8 alpha =
        render(quiz_squares(true), Mode::unsorted, 64, 64, glm::vec4(0.0f)).alpha_image();
    auto grey = [&](int x, int y) { return alpha.at(x, gfx::window_y_to_row(y, 64)); };
    CHECK(grey(30, 30) == rgba8(239, 239, 239));
    CHECK(grey(10, 10) == rgba8(191, 191, 191));
    CHECK(grey(50, 50) == rgba8(191, 191, 191));
    CHECK(grey(2, 60) == rgba8(0, 0, 0));
    // Every mode agrees on the quiz (the later square is also the nearer).
    for (Mode m : {Mode::sorted, Mode::peel})
        CHECK(same_floats(render(quiz_squares(true), m, 64, 64, white), rb));
}

TEST_CASE("over with alpha 0 leaves the pixel exactly, alpha 1 replaces it") {
    const glm::vec4 backs[] = {{0.3f, 0.6f, 0.9f, 1.0f}, {0.1f, 0.2f, 0.7f, 0.4f}, {0, 0, 0, 0}};
    const glm::vec4 fronts[] = {{1, 0.5f, 0.25f, 0}, {0.123f, 0.456f, 0.789f, 0}};
    for (const glm::vec4& b : backs)
        for (glm::vec4 f : fronts) {
            CHECK(over(f, b) == b);
            f.a = 1.0f;
            CHECK(over(f, b) == f);
        }
    const Framebuffer fb =
        render(alpha_extremes(), Mode::unsorted, 96, 96, {0.25f, 0.5f, 0.75f, 1});
    CHECK(pixel(fb, 12, 12) == rgba8(255, 0, 0));      // red, alpha 1
    CHECK(pixel(fb, 45, 20) == rgba8(255, 0, 0));      // red under the alpha-0 green
    CHECK(pixel(fb, 70, 20) == rgba8(64, 128, 191));   // background under the alpha-0 green
    CHECK(pixel(fb, 60, 70) == rgba8(255, 255, 255));  // white, under the alpha-0 blue
    CHECK(pixel(fb, 30, 70) == rgba8(255, 255, 255));  // white over red
    CHECK(same_floats(render(alpha_extremes(), Mode::peel, 96, 96, {0.25f, 0.5f, 0.75f, 1}), fb));
}

TEST_CASE("over is the course's formula on general values") {
    const glm::vec4 f{0.2f, 0.4f, 0.6f, 0.3f}, b{0.9f, 0.5f, 0.1f, 0.6f};
    const glm::vec4 o = over(f, b);
    CHECK(o.r == Approx(0.3f * 0.2f + 0.7f * 0.9f));
    CHECK(o.g == Approx(0.3f * 0.4f + 0.7f * 0.5f));
    CHECK(o.b == Approx(0.3f * 0.6f + 0.7f * 0.1f));
    CHECK(o.a == Approx(0.3f + 0.7f * 0.6f));
}

// ---------------------------------------------------------------------------
// The order-dependency example

TEST_CASE("order example: unsorted, sorted and peeled have the derived values") {
    // Arrival: red -0.1, green -0.9, blue -0.5, yellow -0.4, cyan -0.6, alpha
    // 0.5, on black. The last composited weighs 1/2, the one before 1/4, ...
    // Unsorted weights red 1/32, green 1/16, blue 1/8, yellow 1/4, cyan 1/2:
    //   r = 1/32 + 1/4 = 9/32 -> 72; g = 1/16 + 1/4 + 1/2 = 13/16 -> 207;
    //   b = 1/8 + 1/2 = 5/8 -> 159.
    // Back to front: green, cyan, blue, yellow, red: weights 1/32, 1/16, 1/8, 1/4, 1/2:
    //   r = 1/4 + 1/2 = 3/4 -> 191; g = 1/32 + 1/16 + 1/4 = 11/32 -> 88;
    //   b = 1/16 + 1/8 = 3/16 -> 48.
    glm::vec4 unsorted = black;
    for (const OrderLayer& l : order_layers()) unsorted = over(l.rgba, unsorted);
    CHECK(gfx::to_rgba8(unsorted) == rgba8(72, 207, 159));

    const Framebuffer u = render(order_example(), Mode::unsorted, 128, 128);
    const Framebuffer s = render(order_example(), Mode::sorted, 128, 128);
    const Framebuffer p = render(order_example(), Mode::peel, 128, 128);
    CHECK(pixel(u, 60, 60) == rgba8(72, 207, 159));
    CHECK(pixel(s, 60, 60) == rgba8(191, 88, 48));
    CHECK(pixel(p, 60, 60) == rgba8(191, 88, 48));
    CHECK(same_floats(s, p));
    // Where only red (layer 0, 4..15) is: red over black either way, (128, 0, 0).
    CHECK(pixel(u, 8, 8) == rgba8(128, 0, 0));
    // Red and green only (16..27): unsorted green over red, sorted red over green.
    CHECK(pixel(u, 20, 20) == rgba8(64, 128, 0));
    CHECK(pixel(s, 20, 20) == rgba8(128, 64, 0));
}

// ---------------------------------------------------------------------------
// sort

TEST_CASE("centroid depth is the mean of the vertex depths; sort is back to front and stable") {
    auto tri = [](float z0, float z1, float z2, float tag) {
        const glm::vec4 c{tag, 0, 0, 1};
        return Triangle{{{{0, 0, z0}, c}, {{1, 0, z1}, c}, {{0, 1, z2}, c}}};
    };
    CHECK(centroid_depth(tri(-0.3f, -0.6f, -0.9f, 0)) == Approx(-0.6f));
    std::vector<Triangle> ts{tri(-0.1f, -0.1f, -0.1f, 1), tri(-0.5f, -0.5f, -0.5f, 2),
                             tri(-0.9f, -0.8f, -0.7f, 3), tri(-0.5f, -0.5f, -0.5f, 4),
                             tri(-1.0f, 0.0f, -0.5f, 5)};
    sort_back_to_front(ts);
    std::vector<float> tags;
    for (const Triangle& t : ts) tags.push_back(t.v[0].rgba.r);
    // -0.8, then the three at -0.5 in submission order (2, 4, 5), then -0.1.
    CHECK(tags == std::vector<float>{3, 2, 4, 5, 1});
}

TEST_CASE("coplanar: sorting keeps submission order, peeling drops the second coplanar fragment") {
    const glm::vec4 yellow{1, 1, 0, 0.5f}, green{0, 1, 0, 0.5f}, magenta{1, 0, 1, 0.5f};
    const Framebuffer s = render(coplanar_quads(), Mode::sorted, 96, 96);
    const Framebuffer p = render(coplanar_quads(), Mode::peel, 96, 96);
    // (40, 40) is in all three.
    CHECK(pixel(s, 40, 40) == gfx::to_rgba8(over(magenta, over(green, over(yellow, black)))));
    CHECK(pixel(p, 40, 40) == gfx::to_rgba8(over(green, over(yellow, black))));
    // Outside the overlap both agree: magenta alone over yellow at (70, 70).
    CHECK(pixel(s, 70, 70) == pixel(p, 70, 70));
    CHECK(pixel(p, 70, 70) == gfx::to_rgba8(over(magenta, over(yellow, black))));
}

TEST_CASE("intersecting quads: peeling is right per pixel, sorting by centroid is not") {
    const glm::vec4 red{1.0f, 0.15f, 0.1f, 0.6f}, blue{0.1f, 0.3f, 1.0f, 0.6f};
    const gfx::Rgba8 red_front = gfx::to_rgba8(over(red, over(blue, black)));
    const gfx::Rgba8 blue_front = gfx::to_rgba8(over(blue, over(red, black)));
    const Framebuffer p = render(intersecting_quads(), Mode::peel, 128, 128);
    const Framebuffer s = render(intersecting_quads(), Mode::sorted, 128, 128);
    // The overlap is y 48..79; the quads cross at x = 63.5.
    int sorted_wrong = 0;
    for (int y = 48; y < 80; ++y)
        for (int x = 16; x < 112; ++x) {
            const gfx::Rgba8 want = x <= 63 ? red_front : blue_front;
            REQUIRE(pixel(p, x, y) == want);
            sorted_wrong += pixel(s, x, y) == want ? 0 : 1;
        }
    // Each triangle of one quad is wholly before or after each of the other's:
    // a large part of the overlap must come out wrong.
    CHECK(sorted_wrong > 500);
    CHECK(red_front != blue_front);
}

// ---------------------------------------------------------------------------
// peel

TEST_CASE("peeling equals sorted compositing on non-intersecting layers") {
    for (int layers : {1, 2, 5, 24, 40}) {
        const auto tris = many_layers(128, 128, layers, 7);
        CHECK(
            same_floats(render(tris, Mode::sorted, 128, 128), render(tris, Mode::peel, 128, 128)));
    }
    CHECK(same_floats(render(order_example(), Mode::sorted, 128, 128),
                      render(order_example(), Mode::peel, 128, 128)));
}

TEST_CASE("peeling N layers takes N passes; fewer passes drop the farthest layers") {
    for (int n : {1, 3, 16, 24, 50}) {
        const auto tris = many_layers(96, 96, n, 3);
        Framebuffer full(96, 96, black);
        CHECK(depth_peel(tris, full, 1000) == n);
        Framebuffer exact(96, 96, black);
        CHECK(depth_peel(tris, exact, n) == n);
        CHECK(same_floats(full, exact));
        if (n > 1) {
            Framebuffer short_of_one(96, 96, black);
            CHECK(depth_peel(tris, short_of_one, n - 1) == n - 1);
            CHECK_FALSE(same_floats(full, short_of_one));
            // The centre has all n layers; with n - 1 passes it lacks the farthest.
            std::vector<Triangle> sorted = tris;
            sort_back_to_front(sorted);
            sorted.erase(sorted.begin(), sorted.begin() + 2);  // its two triangles
            Framebuffer without(96, 96, black);
            composite_in_order(sorted, without);
            CHECK(short_of_one.at(48, 48).rgba == without.at(48, 48).rgba);
        }
    }
    Framebuffer empty(16, 16, black);
    CHECK(depth_peel({}, empty, 10) == 0);
    CHECK(empty.at(3, 3).rgba == black);
}

TEST_CASE("peeling keeps the nearest depth in the framebuffer") {
    Framebuffer fb(128, 128, black);
    depth_peel(order_example(), fb, 64);
    CHECK(fb.at(60, 60).depth == -0.1f);    // red, the nearest of all five
    CHECK(fb.at(120, 120).depth == -0.6f);  // cyan alone
    CHECK(fb.at(1, 120).depth == depth_none);
}

// ---------------------------------------------------------------------------
// The fragment generator (given code) and the shared-edge stress scene

TEST_CASE("fragments follow the tie rule: a tiled square covers each pixel once") {
    std::vector<Triangle> tris;
    add_rect(tris, 3, 5, 13, 9, -0.5f, {1, 1, 1, 0.5f});
    int n = 0;
    for (const Triangle& t : tris) n += count_fragments(t, 32, 32);
    CHECK(n == 10 * 4);
    // Edges on pixel centres: the square [2, 6] x [2, 6] covers centres 2..5.
    const glm::vec4 c{1, 1, 1, 1};
    Triangle a{{{{2, 2, -0.5f}, c}, {{6, 2, -0.5f}, c}, {{6, 6, -0.5f}, c}}};
    Triangle b{{{{2, 2, -0.5f}, c}, {{6, 6, -0.5f}, c}, {{2, 6, -0.5f}, c}}};
    std::set<std::pair<int, int>> seen;
    int total = 0;
    for (const Triangle& t : {a, b})
        for_each_fragment(t, 32, 32, [&](const Fragment& f) {
            seen.insert({f.x, f.y});
            ++total;
        });
    CHECK(total == 16);
    CHECK(seen.size() == 16);
    CHECK(seen.count({2, 2}) == 1);
    CHECK(seen.count({6, 6}) == 0);
}

TEST_CASE("degenerate, NaN, Inf and huge triangles") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec4 c{1, 1, 1, 1};
    CHECK(count_fragments({{{{0, 0, -0.5f}, c}, {{5, 5, -0.5f}, c}, {{9, 9, -0.5f}, c}}}, 16, 16) ==
          0);
    CHECK(count_fragments({{{{nan, 0, -0.5f}, c}, {{5, 0, -0.5f}, c}, {{0, 9, -0.5f}, c}}}, 16,
                          16) == 0);
    // Covering the whole image from 1e7 away: every pixel once.
    const Triangle huge{
        {{{-1e7f, -1e7f, -0.5f}, c}, {{1e7f, -1e7f, -0.5f}, c}, {{0, 1e7f, -0.5f}, c}}};
    CHECK(count_fragments(huge, 64, 64) == 64 * 64);
    // Depth beyond the far plane is clipped.
    CHECK(count_fragments({{{{0, 0, -1.5f}, c}, {{9, 0, -1.5f}, c}, {{0, 9, -1.5f}, c}}}, 16, 16) ==
          0);
}

TEST_CASE("shared edges: every fan pixel blended exactly once, the strip rows exact") {
    const Framebuffer fb = render(shared_edges(128, 128), Mode::unsorted, 128, 128);
    const gfx::Rgba8 once = rgba8(128, 64, 0), strip = rgba8(0, 64, 128), bg = rgba8(0, 0, 0);
    int fan = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            const gfx::Rgba8 p = pixel(fb, x, y);
            if (y <= 128 / 6) {
                REQUIRE(p == strip);  // rows 0..21 of the 1e7-wide triangle
            } else {
                REQUIRE((p == once || p == bg));
                fan += p == once ? 1 : 0;
            }
        }
    // The fan is a 24-gon of radius 0.34 * 128 = 43.52: area 24/2 r^2 sin(15 deg).
    const double area = 12.0 * 43.52 * 43.52 * std::sin(2.0 * 3.14159265358979 / 24.0);
    CHECK(std::abs(fan - area) < 0.02 * area);
    CHECK(pixel(fb, 64, 72) == once);  // the shared vertex on a pixel centre
}

// ---------------------------------------------------------------------------
// Weighted blended OIT (optional task) and how far it is from peeling

TEST_CASE("weighted blended OIT: exact for one layer, close to peeling on the cubes") {
    const glm::vec4 f{0.2f, 0.6f, 1.0f, 0.4f};
    std::vector<Triangle> one;
    add_rect(one, 0, 0, 8, 8, -0.3f, f);
    const Framebuffer w = render(one, Mode::wboit, 8, 8, black);
    const glm::vec4 want = over(f, black);
    CHECK(w.at(3, 3).rgba.r == Approx(want.r).margin(1e-6));
    CHECK(w.at(3, 3).rgba.g == Approx(want.g).margin(1e-6));
    CHECK(w.at(3, 3).rgba.b == Approx(want.b).margin(1e-6));
    CHECK(w.at(3, 3).rgba.a == Approx(1.0f).margin(1e-6));
    CHECK(wboit_weight(0.0f) == 3000.0f);
    CHECK(wboit_weight(-1.0f) == 0.01f);
    CHECK(wboit_weight(-0.5f) == Approx(375.0f));

    // The measurement the handout reports (mean and max over RGB, 8-bit steps).
    struct Scene {
        const char* name;
        std::vector<Triangle> tris;
        int w, h;
        glm::vec4 bg;
    };
    const glm::vec4 cube_bg{0.08f, 0.08f, 0.1f, 1.0f};
    const Scene scenes[] = {
        {"order", order_example(), 128, 128, black},
        {"cubes", nested_cubes(cubes_camera(30, 20), 192, 192), 192, 192, cube_bg},
        {"intersecting", intersecting_quads(), 128, 128, black},
        {"many_layers", many_layers(128, 128, 24, 7), 128, 128, black},
    };
    for (const Scene& s : scenes) {
        const Diff d = diff(render(s.tris, Mode::wboit, s.w, s.h, s.bg).to_image(),
                            render(s.tris, Mode::peel, s.w, s.h, s.bg).to_image());
        std::printf("wboit vs peel, %s: mean %.2f, max %d steps\n", s.name, d.mean, d.max);
        // Approximate, not wrong: bounded, and not accidentally equal.
        CHECK(d.max > 0);
        CHECK(d.max < 160);
        CHECK(d.mean < 16.0);
    }
}

// ---------------------------------------------------------------------------
// Tolerances: a correct student sort that rounds differently passes the cases.

TEST_CASE("sort cases tolerate a differently rounded correct centroid") {
    // Another correct sort: the sum times 1/3 in double, in another order. The
    // share of pixels it puts more than one step off must fit max_fail_share.
    auto other_sort_error = [](const std::vector<Triangle>& tris, int w, int h) {
        std::vector<Triangle> other = tris;
        std::stable_sort(other.begin(), other.end(), [](const Triangle& a, const Triangle& b) {
            auto key = [](const Triangle& t) {
                return (double(t.v[2].position.z) + t.v[1].position.z + t.v[0].position.z) *
                       (1.0 / 3.0);
            };
            return key(a) < key(b);
        });
        Framebuffer fb(w, h, black);
        composite_in_order(other, fb);
        return diff(fb.to_image(), render(tris, Mode::sorted, w, h).to_image());
    };
    for (auto [yaw, pitch] : {std::pair{30.0f, 20.0f}, {75.0f, -12.0f}, {-35.0f, 55.0f}}) {
        const Diff d = other_sort_error(nested_cubes(cubes_camera(yaw, pitch), 192, 192), 192, 192);
        std::printf("cubes yaw %g pitch %g: other sort off by > 1 step at %.4f%% of pixels\n",
                    static_cast<double>(yaw), static_cast<double>(pitch), 100.0 * d.over_one);
        CHECK(d.over_one <= 0.002);  // the cases' max_fail_share
    }
    // The hidden soup case: 400 x 400, 800 triangles, seed 3.
    const Diff d = other_sort_error(triangle_soup(400, 400, 800, 3), 400, 400);
    std::printf("soup: other sort off by > 1 step at %.4f%% of pixels\n", 100.0 * d.over_one);
    CHECK(d.over_one <= 0.002);
}

TEST_CASE("a differently arranged correct over stays within the one-step tolerance") {
    // b + a (f - b) in float, and the course's form in double: both correct,
    // both must land within one 8-bit step of the solution everywhere.
    const glm::vec4 cube_bg{0.08f, 0.08f, 0.1f, 1.0f};
    for (auto [yaw, pitch] : {std::pair{30.0f, 20.0f}, {75.0f, -12.0f}, {-35.0f, 55.0f}}) {
        std::vector<Triangle> tris = nested_cubes(cubes_camera(yaw, pitch), 192, 192);
        sort_back_to_front(tris);
        Framebuffer ref(192, 192, cube_bg);
        composite_in_order(tris, ref);
        Framebuffer lerp(192, 192, cube_bg), dbl(192, 192, cube_bg);
        for (const Triangle& t : tris)
            for_each_fragment(t, 192, 192, [&](const Fragment& f) {
                Pixel b = lerp.at(f.x, f.y);
                b.rgba = b.rgba + f.rgba.a * (glm::vec4(glm::vec3(f.rgba), 1.0f) - b.rgba);
                lerp.set(f.x, f.y, b);
                Pixel d = dbl.at(f.x, f.y);
                const double a = f.rgba.a;
                d.rgba =
                    glm::vec4(glm::dvec4(a * glm::dvec3(f.rgba) + (1.0 - a) * glm::dvec3(d.rgba),
                                         a + (1.0 - a) * d.rgba.a));
                dbl.set(f.x, f.y, d);
            });
        CHECK(diff(lerp.to_image(), ref.to_image()).max <= 1);
        CHECK(diff(dbl.to_image(), ref.to_image()).max <= 1);
    }
}

namespace {

// Every fragment for_each_span emits, one per pixel, in its order.
std::vector<Fragment> span_fragments(const Triangle& t, const gfx::PixelRect& clip) {
    std::vector<Fragment> out;
    for_each_span(t, clip, [&](const FragmentSpan& s) {
        CHECK(s.count > 0);
        CHECK(s.count <= span_capacity);
        CHECK(s.rgba.count == s.count);
        for (int i = 0; i < s.count; ++i)
            out.push_back(
                {s.x + i, s.y, s.depth[i], {s.rgba.r[i], s.rgba.g[i], s.rgba.b[i], s.rgba.a[i]}});
    });
    return out;
}

bool same_fragments(const std::vector<Fragment>& a, const std::vector<Fragment>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].depth != b[i].depth ||
            a[i].rgba != b[i].rgba)
            return false;
    return true;
}

}  // namespace

TEST_CASE("for_each_span emits for_each_fragment's fragments, bit for bit and in order") {
    // The soup (rows wider than span_capacity, clipped to the image and to a
    // tile), and a triangle whose depth crosses the near and far planes, so
    // that its rows are cut where fragments are clipped.
    std::vector<Triangle> tris = triangle_soup(300, 200, 60, 5);
    const glm::vec4 c{0.2f, 0.4f, 0.6f, 0.5f};
    tris.push_back({{{{-20, 10, -1.6f}, c}, {{290, 40, 0.7f}, c}, {{40, 190, -0.3f}, c}}});
    std::size_t fragments = 0;
    for (const Triangle& t : tris)
        for (const gfx::PixelRect clip : {gfx::PixelRect{0, 0, 300, 200}, {64, 64, 192, 192}}) {
            std::vector<Fragment> want;
            for_each_fragment(t, clip, [&](const Fragment& f) { want.push_back(f); });
            CHECK(same_fragments(span_fragments(t, clip), want));
            fragments += want.size();
        }
    CHECK(fragments > 30000);
    // The last triangle is clipped by depth within its rows: fewer fragments
    // than covered pixels, so the cut rows above were exercised.
    const Triangle& cut = tris.back();
    std::size_t covered = 0;
    gfx::WindowVertex<float> corner[3];
    for (int i = 0; i < 3; ++i) corner[i] = {cut.v[i].position.x, cut.v[i].position.y, 0.0f};
    gfx::rasterize(corner[0], corner[1], corner[2], 300, 200, [&](int, int, float) { ++covered; });
    const std::size_t kept = span_fragments(cut, {0, 0, 300, 200}).size();
    CHECK(kept > 1000);
    CHECK(kept < covered - 1000);
    // The control: a fragment list with one float changed is told apart.
    std::vector<Fragment> want;
    for_each_fragment(tris[0], 300, 200, [&](const Fragment& f) { want.push_back(f); });
    std::vector<Fragment> changed = want;
    REQUIRE(!changed.empty());
    changed[changed.size() / 2].rgba.g = std::nextafter(changed[changed.size() / 2].rgba.g, 2.0f);
    CHECK_FALSE(same_fragments(changed, want));
}

TEST_CASE("composite_in_order's AVX2 and plain paths give the same pixels, bit for bit") {
    // The soup over an image wider than a tile (1024 x 16) with a triangle cut
    // by the near and far planes; the plain path is the one taken where the
    // processor has no AVX2.
    std::vector<Triangle> tris = triangle_soup(1100, 90, 400, 9);
    const glm::vec4 c{0.2f, 0.4f, 0.6f, 0.5f};
    tris.push_back({{{{-20, 10, -1.6f}, c}, {{1090, 40, 0.7f}, c}, {{40, 85, -0.3f}, c}}});
    Framebuffer fast(1100, 90, white), plain(1100, 90, white);
    composite_in_order(tris, fast);
    raster_detail::allow_avx2 = false;
    composite_in_order(tris, plain);
    raster_detail::allow_avx2 = true;
    CHECK(same_bits(fast, plain));
    // Both are the plain definition: every fragment of every triangle in
    // order, over() on one pixel at a time.
    Framebuffer one_by_one(1100, 90, white);
    for (const Triangle& t : tris)
        for_each_fragment(t, 1100, 90, [&](const Fragment& f) {
            Pixel p = one_by_one.at(f.x, f.y);
            p.rgba = over(f.rgba, p.rgba);
            p.depth = std::max(p.depth, f.depth);
            one_by_one.set(f.x, f.y, p);
        });
    CHECK(same_bits(plain, one_by_one));
    // The control: one channel of one pixel one ulp away is told apart.
    Pixel p = plain.at(555, 45);
    REQUIRE(p.depth != depth_none);
    p.rgba.b = std::nextafter(p.rgba.b, 2.0f);
    plain.set(555, 45, p);
    CHECK_FALSE(same_bits(fast, plain));
}

TEST_CASE("over on a span gives every pixel what a span of one pixel gives it") {
    // Spans of every length up to 19 (the vector loop's remainders included),
    // against over() on one pixel at a time.
    for (int n = 1; n < 20; ++n) {
        std::vector<float> fr(n), fg(n), fb(n), fa(n), br(n), bg(n), bb(n), ba(n);
        for (int i = 0; i < n; ++i) {
            fr[i] = 0.05f * i, fg[i] = 1.0f - 0.03f * i, fb[i] = 0.5f, fa[i] = 0.07f * i;
            br[i] = 0.3f, bg[i] = 0.01f * i, bb[i] = 0.9f, ba[i] = 0.5f + 0.02f * i;
        }
        std::vector<glm::vec4> want(n);
        for (int i = 0; i < n; ++i)
            want[i] =
                over(glm::vec4(fr[i], fg[i], fb[i], fa[i]), glm::vec4(br[i], bg[i], bb[i], ba[i]));
        over(ConstColourSpan{n, fr.data(), fg.data(), fb.data(), fa.data()},
             ColourSpan{n, br.data(), bg.data(), bb.data(), ba.data()});
        for (int i = 0; i < n; ++i) CHECK(glm::vec4(br[i], bg[i], bb[i], ba[i]) == want[i]);
    }
}
