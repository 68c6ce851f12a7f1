// Known-answer tests of the caustics lab, run against the solution
// (solution-caustics-lib), and of its given code: the noise, the water
// mesh, the orthographic floor view, the periodic rasterization.
#include <catch2/catch.hpp>

// A student release has no solutions/: then there is no solution-caustics-lib
// and the lab's headers are not on the include path.
#if !__has_include("caustics.h")
TEST_CASE("caustics: the solution is not built here (a student release)", "[caustics][!mayfail]") {
    WARN("solution-caustics-lib not built; the caustics known-answer tests are skipped");
}
#else

#include <gfx/camera.h>
#include <gfx/error.h>
#include <gfx/scene.h>
#include <gfx/sweep.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <vector>

#include "caustics.h"
#include "given.h"
#include "scenes.h"

namespace {

using caustics::ImageRgbF;
using caustics::RgbF;
constexpr float qnan = std::numeric_limits<float>::quiet_NaN();
constexpr float pinf = std::numeric_limits<float>::infinity();

caustics::Light sun(glm::vec3 toward) { return {glm::vec4(toward, 0.0f), 1.0f}; }

double max_abs_diff(const ImageRgbF& img, double value) {
    double m = 0.0;
    for (const RgbF& p : img.pixels())
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(static_cast<double>(p[c]) - value));
    return m;
}

double mean(const ImageRgbF& img) {
    double s = 0.0;
    for (const RgbF& p : img.pixels()) s += p.g;
    return s / static_cast<double>(img.pixels().size());
}

bool all_finite(const ImageRgbF& img) {
    for (const RgbF& p : img.pixels())
        if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b)) return false;
    return true;
}

caustics::Setup setup_from(std::initializer_list<std::pair<const char*, const char*> > kv) {
    gfx::Params p;
    for (const auto& [k, v] : kv) p.set(k, v);
    return caustics::read_setup(p);
}

}  // namespace

// ---- refraction and the floor ------------------------------------------------------

TEST_CASE("caustics: Snell's law at normal incidence goes straight on", "[caustics][refract]") {
    glm::vec3 t(0.0f);
    REQUIRE(caustics::refract({0, -1, 0}, {0, 1, 0}, 1.0f / 1.33f, &t));
    CHECK(t.x == 0.0f);
    CHECK(t.z == 0.0f);
    CHECK(t.y == Approx(-1.0f).margin(1e-7));
}

TEST_CASE("caustics: Snell's law at 45 degrees: n1 sin(i) = n2 sin(t), unit length",
          "[caustics][refract]") {
    const float s = std::sqrt(0.5f);
    glm::vec3 t(0.0f);
    REQUIRE(caustics::refract({s, -s, 0}, {0, 1, 0}, 1.0f / 1.33f, &t));
    CHECK(glm::length(t) == Approx(1.0f).margin(1e-6));
    CHECK(t.x == Approx(s / 1.33f).margin(1e-6));  // sin(theta_t), the tangential part
    CHECK(t.y < 0.0f);
    CHECK(t.z == 0.0f);
}

TEST_CASE("caustics: total internal reflection past the critical angle, none before",
          "[caustics][refract]") {
    // From water into air (eta = 1.33): critical angle asin(1 / 1.33) = 48.75 degrees.
    const auto dir = [](double deg) {
        const double a = deg * std::numbers::pi / 180.0;
        return glm::vec3(static_cast<float>(std::sin(a)), static_cast<float>(std::cos(a)), 0.0f);
    };
    glm::vec3 t(7.0f);
    CHECK_FALSE(caustics::refract(dir(50.0), {0, -1, 0}, 1.33f, &t));
    CHECK(t == glm::vec3(7.0f));  // left alone
    CHECK(caustics::refract(dir(47.0), {0, -1, 0}, 1.33f, &t));
    CHECK(t.y > 0.0f);
    CHECK_FALSE(caustics::refract({qnan, -1, 0}, {0, 1, 0}, 0.75f, &t));
}

TEST_CASE("caustics: floor intersection at t = -Y_o / Y_d", "[caustics][refract]") {
    const caustics::FloorHit h = caustics::hit_floor({1, 2, 3}, {1, -2, 0.5f});
    REQUIRE(h.valid);
    CHECK(h.position == glm::vec3(2.0f, 0.0f, 3.5f));
    CHECK_FALSE(caustics::hit_floor({1, 2, 3}, {0, 1, 0}).valid);  // away from the floor
    CHECK_FALSE(caustics::hit_floor({1, 2, 3}, {1, 0, 0}).valid);  // parallel: never
    CHECK_FALSE(caustics::hit_floor({1, 2, 3}, {qnan, -1, 0}).valid);
    CHECK_FALSE(caustics::hit_floor({1, 2, 3}, {1, -1e-39f, 0}).valid);  // lands past float's range
}

TEST_CASE("caustics: a light below the surface sends nothing down through it",
          "[caustics][refract]") {
    const caustics::Light below{{0.0f, 0.5f, 0.0f, 1.0f}, 1.0f};
    CHECK_FALSE(caustics::refract_to_floor(below, {0.3f, 1.0f, 0.2f}, {0, 1, 0}, 1.33f).valid);
    // The same point lit from above lands below and beyond it, bent toward the normal.
    const caustics::FloorHit h =
        caustics::refract_to_floor(sun({-1, 1, 0}), {0, 1, 0}, {0, 1, 0}, 1.33f);
    REQUIRE(h.valid);
    CHECK(h.position.x == Approx(std::tan(std::asin(std::sqrt(0.5) / 1.33))).margin(1e-6));
}

TEST_CASE("caustics: the point light falls off as 1 / r^2", "[caustics][light]") {
    const caustics::LightRay r = caustics::light_ray({{0, 3, 0, 1}, 4.0f}, {0, 1, 0});
    CHECK(r.irradiance == Approx(1.0f));
    CHECK(r.direction == glm::vec3(0, -1, 0));
    CHECK(caustics::light_ray({{0, 1, 0, 1}, 4.0f}, {0, 1, 0}).irradiance == 0.0f);  // at the light
}

// ---- focusing ----------------------------------------------------------------------

TEST_CASE("caustics: the area ratio of a known triangle", "[caustics][focus]") {
    // Surface triangle of area 1/2, counter-clockwise from above, lit straight
    // down with E_perp = 2; on the floor the same shape at half the size
    // (area 1/8): E = 2 * (1/2) / (1/8) = 8.
    const glm::vec3 s[3] = {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}};
    const glm::vec3 f[3] = {{0, 0, 0}, {0, 0, 0.5f}, {0.5f, 0, 0.5f}};
    const caustics::LightRay down{{0, -1, 0}, 2.0f};
    CHECK(caustics::triangle_irradiance(s, f, down, 1000.0f) == Approx(8.0f));
    // Folded over (the floor triangle mirrored): the light still lands there.
    const glm::vec3 folded[3] = {{0, 0, 0}, {0, 0, 0.5f}, {-0.5f, 0, 0.5f}};
    CHECK(caustics::triangle_irradiance(s, folded, down, 1000.0f) == Approx(8.0f));
    // Twice as large on the floor: a quarter as bright... per unit area, half.
    const glm::vec3 big[3] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}};
    CHECK(caustics::triangle_irradiance(s, big, down, 1000.0f) == Approx(2.0f));
    // Light at 60 degrees from the vertical crosses the triangle's beam area cos(60) = 1/2.
    const float a = static_cast<float>(std::numbers::pi / 3.0);
    const caustics::LightRay slant{{std::sin(a), -std::cos(a), 0}, 2.0f};
    CHECK(caustics::triangle_irradiance(s, big, slant, 1000.0f) == Approx(1.0f));
}

TEST_CASE("caustics: a floor area of zero is capped, never infinite", "[caustics][focus]") {
    const glm::vec3 s[3] = {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}};
    const glm::vec3 line[3] = {{0, 0, 0}, {0.5f, 0, 0.5f}, {1, 0, 1}};  // collinear
    const caustics::LightRay down{{0, -1, 0}, 2.0f};
    CHECK(caustics::triangle_irradiance(s, line, down, 64.0f) == Approx(2.0f * 64.0f));
    const glm::vec3 point[3] = {{0.3f, 0, 0.3f}, {0.3f, 0, 0.3f}, {0.3f, 0, 0.3f}};
    CHECK(caustics::triangle_irradiance(s, point, down, 64.0f) == Approx(2.0f * 64.0f));
    const caustics::LightRay up{{0, 1, 0}, 2.0f};  // lit from behind
    CHECK(caustics::triangle_irradiance(s, line, up, 64.0f) == 0.0f);
    const glm::vec3 bad[3] = {{qnan, 0, 0}, {0, 0, pinf}, {1, 0, 1}};
    CHECK(caustics::triangle_irradiance(s, bad, down, 64.0f) == 0.0f);
    const caustics::LightRay nan_light{{qnan, -1, 0}, 2.0f};
    CHECK(caustics::triangle_irradiance(s, s, nan_light, 64.0f) == 0.0f);
}

TEST_CASE("caustics: flat water gives the unrefracted irradiance everywhere",
          "[caustics][focus][map]") {
    // Every refracted ray is parallel, every floor triangle the surface one
    // moved: the map is E_perp cos(theta) = 1 / sqrt(0.09 + 1 + 0.04) on
    // every pixel, to float rounding, whatever the mesh and the map's size.
    caustics::Waves flat;
    flat.amplitude = 0.0f;
    const double expected = 1.0 / std::sqrt(1.13);
    for (int n : {128, 37, 5}) {
        const caustics::WaterMesh mesh = caustics::make_water_mesh(flat, n, 0.0f);
        const ImageRgbF map =
            caustics::make_caustic_map(mesh, sun({0.3f, 1.0f, 0.2f}), 1.33f, 100, 60, 64.0f);
        INFO("mesh " << n);
        CHECK(max_abs_diff(map, expected) < 1e-5);
    }
    // Straight down: exactly the light's strength.
    const caustics::WaterMesh mesh = caustics::make_water_mesh(flat, 50, 0.0f);
    CHECK(max_abs_diff(caustics::make_caustic_map(mesh, {{0, 1, 0, 0}, 1.0f}, 1.33f, 90, 90, 64.0f),
                       1.0) < 1e-6);
}

TEST_CASE("caustics: the caustic map keeps the light's power", "[caustics][map]") {
    // What enters the tile's surface reaches the tile's floor (periodic), less
    // what the concentration cap removes at folds; the map's pixels sample the
    // irradiance at their centres, which adds sampling noise of about a percent
    // on rough water (sharp lines between the samples).
    for (const char* water : {"calm", "rough"}) {
        const caustics::Setup s = setup_from({{"water", water}, {"t", "1"}});
        const ImageRgbF map =
            caustics::make_caustic_map(caustics::make_water_mesh(s.waves, 128, s.t), s.light, s.ior,
                                       256, 256, s.max_concentration);
        INFO(water);
        CHECK(mean(map) == Approx(1.0 / std::sqrt(1.13)).epsilon(0.02));
        CHECK(all_finite(map));
    }
}

TEST_CASE("caustics: the photon tracer agrees with the mesh method", "[caustics][sweep]") {
    // Both binned to 16 x 16: the photons' noise there is about 1.6 % per bin
    // (2^20 photons), the mesh map's (256 point samples per bin) a few percent.
    const caustics::Setup s = setup_from({{"water", "calm"}});
    const ImageRgbF photons = caustics::photon_map(s, 16, 16, 1 << 20, 7);
    const ImageRgbF fine =
        caustics::make_caustic_map(caustics::make_water_mesh(s.waves, 256, s.t), s.light, s.ior,
                                   256, 256, s.max_concentration);
    ImageRgbF mesh(16, 16);
    for (int row = 0; row < 256; ++row)
        for (int x = 0; x < 256; ++x) mesh.at(x / 16, row / 16) += fine.at(x, row) / 256.0f;
    CHECK(mean(photons) ==
          Approx(1.0 / std::sqrt(1.13)).epsilon(1e-4));  // every photon lands in the tile
    CHECK(gfx::rms_error(photons, mesh) / mean(photons) < 0.05);
    // And they differ from a map of another time.
    const caustics::Setup later = setup_from({{"water", "calm"}, {"t", "3"}});
    CHECK(gfx::rms_error(caustics::photon_map(later, 16, 16, 1 << 20, 7), mesh) / mean(photons) >
          0.1);
}

TEST_CASE("caustics: stress setups stay finite and bounded", "[caustics][map]") {
    const std::initializer_list<std::pair<const char*, const char*> > setups[] = {
        {{"water", "rough"}, {"light", "grazing"}},
        {{"water", "rough"}, {"ior", "0.75"}, {"light_x", "1"}},
        {{"water", "rough"}, {"amplitude", "0.5"}, {"depth", "3"}},
        {{"water", "rough"}, {"light", "below"}},
        {{"water", "rough"}, {"light_x", "0"}, {"light_y", "-1"}, {"light_z", "0"}},
        {{"water", "flat"}, {"light_x", "1"}, {"light_y", "0"}, {"light_z", "0"}},
    };
    for (const auto& kv : setups) {
        const caustics::Setup s = setup_from(kv);
        const ImageRgbF map =
            caustics::make_caustic_map(caustics::make_water_mesh(s.waves, 64, s.t), s.light, s.ior,
                                       64, 64, s.max_concentration);
        CHECK(all_finite(map));
        // Each triangle adds at most E_perp * cap to a pixel, and few cover any one pixel.
        float top = 0.0f;
        for (const RgbF& p : map.pixels()) top = std::max(top, p.g);
        CHECK(top < 100.0f * s.max_concentration);
    }
}

// ---- the surface -------------------------------------------------------------------

TEST_CASE("caustics: flat water is flat", "[caustics][surface]") {
    caustics::Waves w;
    w.amplitude = 0.0f;
    const caustics::SurfacePoint p = caustics::water_surface(w, 0.3f, -0.7f, 5.0f);
    CHECK(p.height == w.depth);
    CHECK(p.normal == glm::vec3(0, 1, 0));
}

TEST_CASE("caustics: the normal is the height field's", "[caustics][surface]") {
    caustics::Waves w;
    w.amplitude = 0.035f;
    const float h = 1e-3f;
    for (float x : {-0.8f, 0.1f, 0.55f})
        for (float z : {-0.3f, 0.4f}) {
            const caustics::SurfacePoint p = caustics::water_surface(w, x, z, 1.5f);
            const float dx = (caustics::water_surface(w, x + h, z, 1.5f).height -
                              caustics::water_surface(w, x - h, z, 1.5f).height) /
                             (2 * h);
            const float dz = (caustics::water_surface(w, x, z + h, 1.5f).height -
                              caustics::water_surface(w, x, z - h, 1.5f).height) /
                             (2 * h);
            const glm::vec3 n = glm::normalize(glm::vec3(-dx, 1.0f, -dz));
            CHECK(glm::length(p.normal) == Approx(1.0f));
            CHECK(p.normal.x == Approx(n.x).margin(2e-3));
            CHECK(p.normal.z == Approx(n.z).margin(2e-3));
        }
}

TEST_CASE("caustics: the surface repeats every tile, and each octave drifts at its speed",
          "[caustics][surface]") {
    caustics::Waves w;
    w.amplitude = 0.03f;
    for (float x : {-0.9f, 0.2f}) {
        const float h0 = caustics::water_surface(w, x, 0.3f, 0.7f).height;
        CHECK(caustics::water_surface(w, x + w.tile, 0.3f, 0.7f).height == Approx(h0).margin(1e-6));
        CHECK(caustics::water_surface(w, x, 0.3f - w.tile, 0.7f).height == Approx(h0).margin(1e-6));
    }
    // One octave: the pattern at time t is the one at time 0 moved by speed t
    // tiles along wave_direction(0).
    w.octaves = 1;
    const float t = 2.0f;
    const glm::vec2 d = caustics::wave_direction(0) * (w.speed * t * w.tile);
    CHECK(caustics::water_surface(w, 0.1f + d.x, 0.2f + d.y, t).height ==
          Approx(caustics::water_surface(w, 0.1f, 0.2f, 0.0f).height).margin(1e-6));
}

// ---- given code --------------------------------------------------------------------

TEST_CASE("caustics: gradient noise is 0 on the lattice, periodic, with exact derivatives",
          "[caustics][given]") {
    CHECK(caustics::gradient_noise(3.0f, 5.0f, 8, 0).value == 0.0f);
    const float u = 2.3f, v = 6.8f, h = 1e-3f;
    const caustics::NoiseSample n = caustics::gradient_noise(u, v, 8, 1);
    CHECK(caustics::gradient_noise(u + 8.0f, v - 16.0f, 8, 1).value ==
          Approx(n.value).margin(1e-6));
    const float du = (caustics::gradient_noise(u + h, v, 8, 1).value -
                      caustics::gradient_noise(u - h, v, 8, 1).value) /
                     (2 * h);
    const float dv = (caustics::gradient_noise(u, v + h, 8, 1).value -
                      caustics::gradient_noise(u, v - h, 8, 1).value) /
                     (2 * h);
    CHECK(n.d_du == Approx(du).margin(2e-3));
    CHECK(n.d_dv == Approx(dv).margin(2e-3));
    CHECK(caustics::gradient_noise(qnan, 1.0f, 8, 0).value == 0.0f);
    CHECK(caustics::gradient_noise(1e30f, 1.0f, 8, 0).value == Approx(0.0f).margin(1.0));
}

TEST_CASE("caustics: floor_to_window is the orthographic camera's view from above",
          "[caustics][given]") {
    const float tile = 2.0f;
    const int w = 96, h = 64;
    gfx::Camera cam;
    cam.eye = {0, 1, 0};
    cam.target = {0, 0, 0};
    cam.up = {0, 0, -1};
    cam.orthographic = true;
    cam.ortho_height = tile;
    const glm::mat4 m =
        gfx::viewport(w, h) * gfx::orthographic(-1, 1, -1, 1, 0.1f, 10.0f) * cam.view();
    for (const glm::vec3 p :
         {glm::vec3(0.3f, 0, -0.2f), glm::vec3(-1, 0, 1), glm::vec3(0.99f, 0, -0.5f)}) {
        const glm::vec4 q = m * glm::vec4(p, 1.0f);
        const glm::dvec2 ours = caustics::floor_to_window(p, tile, w, h);
        CHECK(ours.x == Approx(q.x / q.w).margin(1e-4));
        CHECK(ours.y == Approx(q.y / q.w).margin(1e-4));
    }
}

TEST_CASE("caustics: periodic rasterization covers a tile exactly once", "[caustics][given]") {
    // A grid of triangles shifted by a fraction of a tile (so that many cross
    // the image's edges) covers each pixel once.
    const int w = 40, h = 24, n = 7;
    std::vector<int> count(static_cast<std::size_t>(w * h), 0);
    const glm::dvec2 shift(13.37, -5.21);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto corner = [&](int a, int b) {
                return glm::dvec2(a * double(w) / n, b * double(h) / n) + shift;
            };
            for (const auto& tri :
                 {std::array{corner(i, j), corner(i + 1, j), corner(i + 1, j + 1)},
                  std::array{corner(i, j), corner(i + 1, j + 1), corner(i, j + 1)}})
                CHECK(caustics::rasterize_periodic(tri[0], tri[1], tri[2], w, h, [&](int x, int y) {
                    ++count[static_cast<std::size_t>(y * w + x)];
                }));
        }
    for (int c : count) CHECK(c == 1);
    // Wider than the image: not drawn.
    CHECK_FALSE(caustics::rasterize_periodic({0, 0}, {50, 0}, {0, 5}, w, h, [](int, int) {}));
    CHECK_FALSE(caustics::rasterize_periodic({qnan, 0}, {5, 0}, {0, 5}, w, h, [](int, int) {}));
}

TEST_CASE("caustics: sample_map is bilinear and wraps around", "[caustics][given]") {
    ImageRgbF map(4, 4);
    map.at(0, 3) = RgbF(4.0f);  // window (0, 0): floor (-0.75, 0.75) for tile 2
    CHECK(caustics::sample_map(map, 2.0f, -0.75f, 0.75f).g == Approx(4.0f));
    CHECK(caustics::sample_map(map, 2.0f, -1.0f, 0.75f).g ==
          Approx(2.0f));  // halfway to the wrapped neighbour
    CHECK(caustics::sample_map(map, 2.0f, 1.25f, 0.75f).g == Approx(4.0f));  // one tile over
}

// ---- the final image ---------------------------------------------------------------

TEST_CASE("caustics: straight down on flat water: F0 of the sky, the rest from the floor",
          "[caustics][view]") {
    ImageRgbF map(8, 8, RgbF(2.0f));
    caustics::PoolView view;
    view.caustic_map = &map;
    const glm::vec3 eye(0.1f, 3.0f, 0.1f), p(0.1f, 1.0f, 0.1f), n(0, 1, 0);
    const RgbF c = caustics::shade_water(view, eye, p, n);
    const float f0 = (0.33f / 2.33f) * (0.33f / 2.33f);
    const RgbF floor = caustics::floor_albedo(0.1f, 0.1f) *
                       (2.0f / std::numbers::pi_v<float> + caustics::floor_ambient) *
                       caustics::water_transmittance(1.0f);
    const RgbF expected = f0 * caustics::sky_radiance({0, 1, 0}, view.light) + (1.0f - f0) * floor;
    for (int k = 0; k < 3; ++k) CHECK(c[k] == Approx(expected[k]).epsilon(1e-5));
    // Three equal indices: dispersion changes nothing.
    const RgbF d = caustics::shade_water_dispersed(view, eye, p, n);
    for (int k = 0; k < 3; ++k) CHECK(d[k] == Approx(c[k]).epsilon(1e-6));
    // Seen from behind the normal, or from the point itself: no NaN.
    CHECK(std::isfinite(caustics::shade_water(view, eye, p, {0, -1, 0}).g));
    CHECK(caustics::shade_water(view, p, p, n) == RgbF(0.0f));
}

TEST_CASE("caustics: past the critical angle the water is a mirror", "[caustics][view]") {
    ImageRgbF map(8, 8, RgbF(2.0f));
    caustics::PoolView view;
    view.caustic_map = &map;
    view.ior = glm::vec3(0.75f);
    const glm::vec3 p(0, 1, 0), eye(3, 2, 0), n(0, 1, 0);  // 71.6 degrees from the normal
    const glm::vec3 v = glm::normalize(p - eye);
    const RgbF sky = caustics::sky_radiance(glm::vec3(v.x, -v.y, v.z), view.light);
    const RgbF c = caustics::shade_water(view, eye, p, n);
    for (int k = 0; k < 3; ++k) CHECK(c[k] == Approx(sky[k]).epsilon(1e-5));
}

// ---- parameters ----------------------------------------------------------------------

TEST_CASE("caustics: bad parameters are input errors", "[caustics][params]") {
    CHECK_THROWS_AS(setup_from({{"water", "choppy"}}), gfx::InputError);
    CHECK_THROWS_AS(setup_from({{"octaves", "9"}}), gfx::InputError);
    CHECK_THROWS_AS(setup_from({{"cells", "64"}, {"octaves", "4"}}), gfx::InputError);  // 512 cells
    CHECK_THROWS_AS(setup_from({{"light_w", "2"}}), gfx::InputError);
    CHECK_THROWS_AS(setup_from({{"light_x", "0"}, {"light_y", "0"}, {"light_z", "0"}}),
                    gfx::InputError);
    CHECK_THROWS_AS(setup_from({{"ior", "nan"}}), gfx::InputError);
    CHECK_THROWS_AS(setup_from({{"depth", "0"}}), gfx::InputError);
    CHECK_THROWS_AS(setup_from({{"t", "inf"}}), gfx::InputError);
    CHECK_NOTHROW(setup_from({{"water", "rough"}, {"light", "point"}, {"t", "2.5"}}));
}

#endif
