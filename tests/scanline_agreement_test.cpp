// The scanline lab's solution (the one rasterizer students write) and the
// framework's gfx::rasterize (the one every other lab draws with) cover
// exactly the same pixels: on every triangle of every case in
// labs/scanline/lab.toml, and on a soup of 100,000 triangles.
#include <gfx/manifest.h>
#include <gfx/raster.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "canvas.h"
#include "scanline.h"
#include "scenes.h"

namespace {

using scanline::Triangle;
using Pixel = std::pair<int, int>;

struct None {};

std::set<Pixel> framework_pixels(const Triangle& t, int w, int h) {
    using V = gfx::WindowVertex<None>;
    const V a{t.a.position.x, t.a.position.y, {}}, b{t.b.position.x, t.b.position.y, {}},
        c{t.c.position.x, t.c.position.y, {}};
    std::set<Pixel> out;
    bool twice = false;
    gfx::rasterize(
        a, b, c, w, h,
        [&](int x, int y, None) {
            twice |= !out.insert({x, y}).second;
        },
        [](None, None, double) { return None{}; });
    REQUIRE(!twice);
    return out;
}

std::set<Pixel> solution_pixels(const Triangle& t, int w, int h) {
    scanline::Canvas canvas(w, h, {0, 0, 0}, scanline::Canvas::Mode::add);
    scanline::draw_triangle(canvas, t);
    REQUIRE(canvas.dropped_writes() == 0);
    std::set<Pixel> out;
    int most = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            most = std::max(most, canvas.writes(x, y));
            if (canvas.writes(x, y) > 0) out.insert({x, y});
        }
    REQUIRE(most <= 1);
    return out;
}

// Triangle i + 1 as an exact 8-bit colour (to_rgba8 gives back the bytes).
glm::vec3 id_colour(std::uint32_t id) {
    return {static_cast<float>(id & 0xff) / 255.0f, static_cast<float>((id >> 8) & 0xff) / 255.0f,
            static_cast<float>((id >> 16) & 0xff) / 255.0f};
}

// Many triangles at once: per pixel, how many triangles cover it and which one
// drew it last, for the solution (its write counts and an image coloured by
// triangle) and the framework. In both orders, so the first writer is
// compared too.
void compare_soup(std::vector<Triangle> tris, int w, int h) {
    REQUIRE(tris.size() < (1u << 24) - 1);
    for (int order = 0; order < 2; ++order) {
        if (order == 1) std::reverse(tris.begin(), tris.end());
        scanline::Canvas canvas(w, h, {0, 0, 0});
        std::vector<int> count(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
        std::vector<std::uint32_t> last(count.size(), 0);
        for (std::uint32_t i = 0; i < tris.size(); ++i) {
            Triangle t = tris[i];
            const glm::vec3 c = id_colour(i + 1);
            t.a.color = t.b.color = t.c.color = c;
            scanline::draw_triangle(canvas, t);
            using V = gfx::WindowVertex<None>;
            gfx::rasterize(
                V{t.a.position.x, t.a.position.y, {}}, V{t.b.position.x, t.b.position.y, {}},
                V{t.c.position.x, t.c.position.y, {}}, w, h,
                [&](int x, int y, None) {
                    const std::size_t k =
                        static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                        static_cast<std::size_t>(x);
                    ++count[k];
                    last[k] = i + 1;
                },
                [](None, None, double) { return None{}; });
        }
        REQUIRE(canvas.dropped_writes() == 0);
        std::int64_t mismatches = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t k = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                      static_cast<std::size_t>(x);
                const gfx::Rgba8 p = canvas.image().at(x, gfx::window_y_to_row(y, h));
                const std::uint32_t drawn = p.r | (p.g << 8) | (p.b << 16);
                if (canvas.writes(x, y) != count[k] || drawn != last[k]) {
                    if (mismatches++ < 5)
                        UNSCOPED_INFO("pixel (" << x << ", " << y << "): solution "
                                                << canvas.writes(x, y) << " writes, last triangle "
                                                << drawn << "; framework " << count[k] << ", "
                                                << last[k]);
                }
            }
        CHECK(mismatches == 0);
    }
}

}  // namespace

TEST_CASE("the same pixels on every triangle of every scanline case") {
    const std::filesystem::path root = GFX_SOURCE_DIR;
    const gfx::LabManifest m = gfx::load_manifest(root / "labs/scanline/lab.toml");
    const std::vector<gfx::Scene> scenes = scanline::make_scenes();
    std::size_t checked = 0;
    for (const gfx::CaseSpec& c : m.cases) {
        INFO("case " << c.name);
        auto scene = std::find_if(scenes.begin(), scenes.end(),
                                  [&](const gfx::Scene& s) { return s.name == c.scene; });
        REQUIRE(scene != scenes.end());
        gfx::RenderRequest req;
        req.width = c.width ? c.width : scene->width;
        req.height = c.height ? c.height : scene->height;
        for (const auto& [k, val] : c.params) req.params.set(k, val);
        std::vector<Triangle> tris;
        scanline::observe_triangles([&](const Triangle& t) { tris.push_back(t); });
        scene->render(req);
        scanline::observe_triangles({});
        REQUIRE(!tris.empty());
        if (tris.size() > 2000) {
            compare_soup(tris, req.width, req.height);
        } else {
            for (const Triangle& t : tris) {
                INFO("triangle (" << t.a.position.x << ", " << t.a.position.y << ") ("
                                  << t.b.position.x << ", " << t.b.position.y << ") ("
                                  << t.c.position.x << ", " << t.c.position.y << ")");
                REQUIRE(framework_pixels(t, req.width, req.height) ==
                        solution_pixels(t, req.width, req.height));
            }
        }
        checked += tris.size();
    }
    CHECK(checked > 1000);
}

TEST_CASE("the same pixels on a soup of 100,000 triangles") {
    // The benchmark's soup (12-pixel triangles), and one of larger ones.
    compare_soup(scanline::make_soup(100000, 2026, 1000, 1000, 12.0, true), 1000, 1000);
    compare_soup(scanline::make_soup(3000, 7, 640, 480, 150.0, false), 640, 480);
}
