// Known-answer tests of the hdr lab, run against the solution
// (solution-hdr-lib), and of its given code: the asset generator, the
// resampling, the environment-map helpers and the input hygiene.
#include <catch2/catch.hpp>

// A student release has no solutions/: then there is no solution-hdr-lib and
// the lab's headers are not on the include path.
#if !__has_include("hdr.h")
TEST_CASE("hdr: the solution is not built here (a student release)", "[hdr][!mayfail]") {
    WARN("solution-hdr-lib not built; the hdr known-answer tests are skipped");
}
#else

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include <gfx/error.h>
#include <gfx/image.h>
#include <gfx/random.h>
#include <gfx/todo.h>

#include "assets.h"
#include "given.h"
#include "hdr.h"
#include "scenes.h"

namespace {

using hdr::ImageRgbF;
using hdr::RgbF;
constexpr double pi = std::numbers::pi;

double total(const ImageRgbF& img, int c) {
    double s = 0;
    for (const RgbF& p : img.pixels()) s += p[c];
    return s;
}

bool all_finite(const ImageRgbF& img) {
    for (const RgbF& p : img.pixels())
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(p[c])) return false;
    return true;
}

// Sum of L dOmega over an environment (its radiant power per unit area, over 4 pi).
double env_power(const ImageRgbF& env, int c) {
    double s = 0;
    for (int row = 0; row < env.height(); ++row)
        for (int x = 0; x < env.width(); ++x)
            s += env.at(x, row)[c] * hdr::texel_solid_angle(row, env.width(), env.height());
    return s;
}

ImageRgbF env_from(int w, int h, const std::function<RgbF(const glm::vec3&)>& f) {
    ImageRgbF env(w, h);
    for (int row = 0; row < h; ++row)
        for (int x = 0; x < w; ++x) env.at(x, row) = f(hdr::texel_direction(x, row, w, h));
    return env;
}

}  // namespace

// ---- exposure ------------------------------------------------------------------

TEST_CASE("hdr: response curves at known points", "[hdr][exposure]") {
    hdr::Response srgb, gamma, table;
    gamma.kind = hdr::Response::Kind::gamma22;
    table.kind = hdr::Response::Kind::table;
    table.table = {0.0f, 0.5f, 0.75f, 1.0f};  // samples at 0, 1/3, 2/3, 1
    CHECK(hdr::apply_response(0.5f, srgb) == Approx(gfx::srgb_encode(0.5f)));
    CHECK(hdr::apply_response(0.5f, gamma) == Approx(std::pow(0.5, 1 / 2.2)));
    CHECK(hdr::apply_response(1.0f / 6.0f, table) == Approx(0.25f));  // halfway to the 2nd sample
    CHECK(hdr::apply_response(0.5f, table) == Approx(0.625f));
    CHECK(hdr::apply_response(1.0f, table) == 1.0f);
    for (const hdr::Response& f : {srgb, gamma, table}) {
        CHECK(hdr::apply_response(0.0f, f) == 0.0f);
        CHECK(hdr::apply_response(-3.0f, f) == 0.0f);
        CHECK(hdr::apply_response(NAN, f) == 0.0f);
        CHECK(hdr::apply_response(1e30f, f) == Approx(1.0f));  // the sensor saturates
    }
    // The lab's camera curve is increasing from 0 to 1.
    const std::vector<float> cam = hdr::camera_curve_table();
    REQUIRE(cam.size() == 17);
    CHECK(cam.front() == 0.0f);
    CHECK(cam.back() == 1.0f);
    for (std::size_t i = 1; i < cam.size(); ++i) CHECK(cam[i] > cam[i - 1]);
    // Exposure 0 is black everywhere, even for a 1e6 pixel.
    ImageRgbF img(2, 1, RgbF(1e6f));
    const ImageRgbF none = hdr::expose(img, 0.0f, srgb);
    for (const RgbF& p : none.pixels()) CHECK(p == RgbF(0.0f));
    CHECK(hdr::expose(img, 1e-6f, gamma).at(1, 0).g == Approx(1.0f));
}

// ---- Reinhard ------------------------------------------------------------------

TEST_CASE("hdr: the log-average luminance", "[hdr][reinhard]") {
    ImageRgbF img(2, 1);
    img.at(0, 0) = RgbF(1.0f);
    img.at(1, 0) = RgbF(100.0f);
    // exp((log 1 + log 100) / 2) = 10, up to delta.
    CHECK(hdr::log_average_luminance(img) == Approx(10.0).epsilon(1e-5));
    CHECK(hdr::log_average_luminance(ImageRgbF(3, 3)) == Approx(hdr::log_average_delta));
    CHECK(hdr::log_average_luminance(ImageRgbF()) == 0.0f);
}

TEST_CASE("hdr: Reinhard maps a constant image of luminance L_avg to a / (1 + a)", "[hdr][reinhard]") {
    for (float l : {1e-3f, 1.0f, 250.0f, 1e5f})
        for (float a : {0.09f, 0.18f, 0.72f}) {
            INFO("L = " << l << ", a = " << a);
            ImageRgbF img(4, 3, RgbF(l));
            const ImageRgbF out = hdr::reinhard(img, a, INFINITY, hdr::log_average_luminance(img));
            // L_avg = L + delta: the relative error is delta / L at most.
            for (const RgbF& p : out.pixels()) CHECK(p.g == Approx(a / (1 + a)).epsilon(2e-3));
        }
    // L_white: a pixel whose scaled luminance is L_white maps to exactly 1.
    ImageRgbF img(1, 1, RgbF(7.0f));
    CHECK(hdr::reinhard(img, 0.5f, 0.5f, 7.0f).at(0, 0).g == Approx(1.0f));
    // Colour kept: the ratios of a tinted pixel survive.
    img.at(0, 0) = {2.0f, 1.0f, 0.5f};
    const RgbF t = hdr::reinhard(img, 0.18f, INFINITY, 1.0f).at(0, 0);
    CHECK(t.r / t.g == Approx(2.0f));
    CHECK(t.b / t.g == Approx(0.5f));
    // Key 0 and black pixels are black, with no NaN.
    CHECK(hdr::reinhard(img, 0.0f, 10.0f, 1.0f).at(0, 0) == RgbF(0.0f));
    CHECK(hdr::reinhard(ImageRgbF(2, 2), 0.18f, 10.0f, hdr::log_average_delta).at(1, 1) == RgbF(0.0f));
}

// ---- adaptation ----------------------------------------------------------------

TEST_CASE("hdr: exponential adaptation in log space", "[hdr][auto_exposure]") {
    // One step of dt = tau covers 1 - 1/e of the way, in log space.
    const float a = hdr::adapt_luminance(1.0f, 100.0f, 0.5f, 0.5f);
    CHECK(std::log(a) == Approx((1 - std::exp(-1.0)) * std::log(100.0)).epsilon(1e-5));
    // Ten steps of tau / 10 land where one step of tau does.
    float b = 1.0f;
    for (int i = 0; i < 10; ++i) b = hdr::adapt_luminance(b, 100.0f, 0.05f, 0.5f);
    CHECK(b == Approx(a).epsilon(1e-4));
    CHECK(hdr::adapt_luminance(3.0f, 42.0f, 0.1f, 0.0f) == 42.0f);  // tau 0: at once
    CHECK(hdr::adapt_luminance(42.0f, 42.0f, 0.1f, 0.3f) == Approx(42.0f));
}

// ---- blur, glow, vignette ------------------------------------------------------

TEST_CASE("hdr: the Gaussian blur keeps the total energy and constants", "[hdr][blur]") {
    ImageRgbF img(41, 37);
    img.at(20, 18) = {1e5f, 1.0f, 0.0f};  // a sun and a faint pixel, far from the borders
    for (float sigma : {0.7f, 2.0f, 4.5f}) {
        INFO("sigma " << sigma);
        const ImageRgbF out = hdr::gaussian_blur(img, sigma);
        CHECK(total(out, 0) == Approx(1e5).epsilon(1e-5));
        CHECK(total(out, 1) == Approx(1.0).epsilon(1e-5));
        CHECK(out.at(20, 18).r < 1e5f);  // spread, not clamped
        CHECK(out.at(21, 18).r == Approx(out.at(19, 18).r));  // symmetric
        CHECK(out.at(20, 19).r == Approx(out.at(20, 17).r));
        CHECK(out.at(21, 18).r == Approx(out.at(20, 19).r));  // the same both ways
    }
    ImageRgbF flat(9, 4, RgbF(3.0f));
    const ImageRgbF blurred_flat = hdr::gaussian_blur(flat, 5.0f);
    for (const RgbF& p : blurred_flat.pixels()) CHECK(p.r == Approx(3.0f));
    CHECK(hdr::gaussian_blur(img, 0.0f) == img);
    ImageRgbF one(1, 1, RgbF(2.0f));
    CHECK(hdr::gaussian_blur(one, 5.0f).at(0, 0).r == Approx(2.0f));
}

TEST_CASE("hdr: glow adds strength x the energy over the threshold", "[hdr][glow]") {
    ImageRgbF img(32, 32, RgbF(0.5f));
    img.at(16, 16) = RgbF(1001.0f);
    for (int scale : {1, 2, 4}) {
        INFO("scale " << scale);
        const ImageRgbF out = hdr::add_glow(img, 1.0f, 2.0f, 0.1f, scale);
        // Box down, normalised Gaussian, bilinear up: the energy of the excess
        // (1000) comes back times strength, up to the upsampling's edge terms.
        CHECK(total(out, 0) - total(img, 0) == Approx(100.0).epsilon(0.02));
        CHECK(out.at(0, 0).r == Approx(0.5f).margin(1e-4));  // far away: untouched
    }
    // Nothing over the threshold: no change at all.
    ImageRgbF dim(8, 8, RgbF(0.9f));
    CHECK(hdr::add_glow(dim, 1.0f, 3.0f, 1.0f, 2) == dim);
}

TEST_CASE("hdr: vignetting follows the cos^4 law", "[hdr][vignette]") {
    const float fov = static_cast<float>(pi / 2);  // f = h / 2
    ImageRgbF img(21, 11, RgbF(1.0f));
    const ImageRgbF out = hdr::vignette(img, fov);
    CHECK(out.at(10, 5).r == 1.0f);  // the centre
    // d = 5.5 = f at (10, 5 - 5.5)? rows are whole: use x = 10 + 5.5 -> not a pixel;
    // pixel (15, 5) is 5 away: (1 + (5 / 5.5)^2)^-2.
    CHECK(out.at(15, 5).r == Approx(1.0 / std::pow(1.0 + std::pow(5.0 / 5.5, 2), 2)));
    CHECK(hdr::vignette(img, 0.0f) == img);
}

// ---- Fresnel -------------------------------------------------------------------

TEST_CASE("hdr: Fresnel weight and reflection", "[hdr][fresnel]") {
    CHECK(hdr::fresnel_weight(1.0f, 0.04f, 5.0f) == Approx(0.04f));
    CHECK(hdr::fresnel_weight(0.0f, 0.04f, 5.0f) == Approx(1.0f));
    CHECK(hdr::fresnel_weight(-0.5f, 0.04f, 5.0f) == Approx(1.0f));
    CHECK(hdr::fresnel_weight(0.5f, 0.0f, 1.0f) == Approx(0.5f));
    CHECK(hdr::fresnel_weight(NAN, 0.04f, 5.0f) == Approx(0.04f));
    // A constant environment reflects as F L.
    const ImageRgbF env(16, 8, RgbF(2.0f));
    const glm::vec3 n(0, 0, 1), v = glm::normalize(glm::vec3(0.6f, 0, 0.8f));
    CHECK(hdr::fresnel_reflection(env, n, v, 0.04f, 5.0f).g ==
          Approx(2.0f * hdr::fresnel_weight(0.8f, 0.04f, 5.0f)));
    // The mirror direction: straight up into a sky that is bright only above.
    const ImageRgbF sky = env_from(64, 32, [](const glm::vec3& d) { return RgbF(d.y > 0.9f ? 5.0f : 0.0f); });
    CHECK(hdr::fresnel_reflection(sky, glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), 1.0f, 5.0f).r == Approx(5.0f));
}

// ---- irradiance ------------------------------------------------------------------

TEST_CASE("hdr: irradiance of a constant environment is pi L, both ways", "[hdr][irradiance]") {
    // At 128 x 64 texels the midpoint sums of the band-2 terms are within
    // ~1e-4 of their integrals (0): the known answer holds to 1e-3.
    const ImageRgbF env(128, 64, RgbF(1.5f, 2.0f, 0.25f));
    const hdr::SH9 sh = hdr::project_sh(env);
    CHECK(sh.c[0].g == Approx(2.0 * 0.282095 * 4 * pi).epsilon(1e-5));
    for (int k = 1; k < 9; ++k) CHECK(std::abs(sh.c[static_cast<std::size_t>(k)].g) < 2e-3f);
    const ImageRgbF brute = hdr::irradiance_brute(env, 8, 4);
    for (int row = 0; row < 4; ++row)
        for (int x = 0; x < 8; ++x) {
            const glm::vec3 n = hdr::texel_direction(x, row, 8, 4);
            CHECK(hdr::sh_irradiance(sh, n).g == Approx(pi * 2.0).epsilon(1e-3));
            CHECK(hdr::sh_irradiance(sh, n).b == Approx(pi * 0.25).epsilon(1e-3));
            // The brute-force sum of max(0, n.w) dOmega over texels: pi, to the map's resolution.
            CHECK(brute.at(x, row).g == Approx(pi * 2.0).epsilon(5e-3));
        }
}

TEST_CASE("hdr: brute force and SH agree for a smooth environment", "[hdr][irradiance]") {
    // L(w) = 1 + 0.5 y + 0.3 x z + 0.2 (x^2 - y^2): bands 0 to 2 only, where the
    // 9-coefficient irradiance is exact; the brute force converges to it.
    const ImageRgbF env = env_from(128, 64, [](const glm::vec3& d) {
        return RgbF(1.0f + 0.5f * d.y + 0.3f * d.x * d.z + 0.2f * (d.x * d.x - d.y * d.y));
    });
    const hdr::SH9 sh = hdr::project_sh(env);
    const ImageRgbF brute = hdr::irradiance_brute(env, 16, 8);
    double worst = 0;
    for (int row = 0; row < 8; ++row)
        for (int x = 0; x < 16; ++x) {
            const double e_sh = hdr::sh_irradiance(sh, hdr::texel_direction(x, row, 16, 8)).r;
            worst = std::max(worst, std::abs(e_sh - brute.at(x, row).r) / brute.at(x, row).r);
        }
    CHECK(worst < 2e-3);
    // And for the sky (sun and all), SH keeps within a few percent: its known bound.
    const ImageRgbF sky = hdr::downsample_env(hdr::make_sky(256, 128), 64, 32);
    const hdr::SH9 sky_sh = hdr::project_sh(sky);
    const ImageRgbF sky_brute = hdr::irradiance_brute(sky, 16, 8);
    double err = 0, ref = 0;
    for (int row = 0; row < 8; ++row)
        for (int x = 0; x < 16; ++x) {
            const RgbF d = hdr::sh_irradiance(sky_sh, hdr::texel_direction(x, row, 16, 8)) - sky_brute.at(x, row);
            err += glm::dot(glm::dvec3(d), glm::dvec3(d));
            ref += glm::dot(glm::dvec3(sky_brute.at(x, row)), glm::dvec3(sky_brute.at(x, row)));
        }
    CHECK(std::sqrt(err / ref) < 0.1);
}

// ---- given code: environment maps, resampling, hygiene ---------------------------

TEST_CASE("hdr: texel solid angles sum to 4 pi, directions are unit and invert", "[hdr][given]") {
    double sum = 0;
    for (int row = 0; row < 16; ++row) sum += 32 * hdr::texel_solid_angle(row, 32, 16);
    CHECK(sum == Approx(4 * pi).epsilon(1e-12));
    // The middle column looks down -z, a quarter across +x, the top row up.
    CHECK(hdr::texel_direction(15, 8, 32, 16).z < -0.9f);
    CHECK(hdr::texel_direction(8, 8, 32, 16).x > 0.9f);
    CHECK(hdr::texel_direction(3, 0, 32, 16).y > 0.95f);
    // sample_env at a texel's own direction returns that texel.
    gfx::Pcg32 rng(5);
    ImageRgbF env(32, 16);
    for (RgbF& p : env.pixels()) p = RgbF(rng.next_float(), rng.next_float(), rng.next_float());
    for (int row = 0; row < 16; ++row)
        for (int x = 0; x < 32; ++x) {
            const glm::vec3 d = hdr::texel_direction(x, row, 32, 16);
            CHECK(glm::length(d) == Approx(1.0f));
            CHECK(hdr::sample_env(env, d).g == Approx(env.at(x, row).g).margin(1e-4));
        }
    CHECK(hdr::sample_env(env, glm::vec3(0.0f)) == RgbF(0.0f));
}

TEST_CASE("hdr: downsampling keeps the power of an environment and of an image", "[hdr][given]") {
    const ImageRgbF sky = hdr::make_sky(256, 128);
    for (int w : {128, 32, 8, 2}) {
        INFO("width " << w);
        const ImageRgbF small = hdr::downsample_env(sky, w, w / 2);
        CHECK(env_power(small, 0) == Approx(env_power(sky, 0)).epsilon(1e-5));
    }
    CHECK_THROWS_AS(hdr::downsample_env(sky, 100, 50), gfx::InputError);
    ImageRgbF img(10, 7, RgbF(0.0f));
    img.at(4, 4) = RgbF(16.0f);
    const ImageRgbF small = hdr::downsample_box(img, 4);
    CHECK(small.width() == 3);
    CHECK(small.height() == 2);
    CHECK(small.at(1, 1).r == Approx(16.0f / 12.0f));  // a partial block: 4 x 3 pixels
    const ImageRgbF flat = hdr::upsample_bilinear(ImageRgbF(3, 2, RgbF(2.0f)), 10, 7, 4);
    for (const RgbF& p : flat.pixels()) CHECK(p.r == Approx(2.0f));
}

TEST_CASE("hdr: sanitize sets NaN, Inf and negatives to 0 and counts them", "[hdr][given]") {
    const ImageRgbF chart = hdr::make_chart(64, 48);
    ImageRgbF bad = hdr::with_bad_pixels(chart);
    CHECK_FALSE(all_finite(bad));
    const long long n = hdr::sanitize(bad);
    CHECK(n == (64 * 48 + 16) / 17);
    CHECK(all_finite(bad));
    for (const RgbF& p : bad.pixels()) CHECK(glm::min(p.r, glm::min(p.g, p.b)) >= 0.0f);
    ImageRgbF clean = chart;
    CHECK(hdr::sanitize(clean) == 0);
    CHECK(clean == chart);
}

TEST_CASE("hdr: the generated assets are deterministic and have the promised radiance", "[hdr][assets]") {
    const ImageRgbF sky = hdr::make_sky(512, 256);
    CHECK(sky == hdr::make_sky(512, 256));
    float peak = 0;
    for (const RgbF& p : sky.pixels()) peak = std::max(peak, p.r);
    CHECK(peak == Approx(hdr::sun_radiance));  // a texel wholly inside the sun
    // The sun's irradiance at normal incidence: 1e5 x its solid angle, kept
    // by the supersampled edge (within a few percent at 0.7 degree texels).
    const double r = hdr::sun_radius_degrees * pi / 180;
    const double sun_solid_angle = 2 * pi * (1 - std::cos(r));
    double sun_power = 0;
    const glm::vec3 s = hdr::sun_direction();
    for (int row = 0; row < 256; ++row)
        for (int x = 0; x < 512; ++x)
            if (glm::dot(hdr::texel_direction(x, row, 512, 256), s) > std::cos(3 * r))
                sun_power += sky.at(x, row).r * hdr::texel_solid_angle(row, 512, 256);
    CHECK(sun_power == Approx(1e5 * sun_solid_angle).epsilon(0.15));  // plus the aureole's share
    CHECK(s.y == Approx(0.5f));  // 30 degrees up

    const ImageRgbF chart = hdr::make_chart(170, 40);
    float lo = INFINITY, hi = 0;
    for (const RgbF& p : chart.pixels()) {
        lo = std::min(lo, p.g);
        hi = std::max(hi, p.g);
    }
    CHECK(chart.at(0, 0).g == Approx(1e-4f));
    CHECK(chart.at(169, 0).g == Approx(1e4f));
    CHECK(chart.at(85, 0).g == Approx(1.0f));  // the middle stripe
    CHECK(lo >= 0.25f * 1e-4f);
    CHECK(hi <= 1e4f * 1.0001f);

    const ImageRgbF studio = hdr::make_studio(256, 128);
    CHECK(studio == hdr::make_studio(256, 128));
    float brightest = 0;
    for (const RgbF& p : studio.pixels()) brightest = std::max(brightest, p.r);
    CHECK(brightest == Approx(300.0f));  // the strip light
    CHECK(all_finite(studio));
    CHECK_THROWS_AS(hdr::make_asset("nope", 4, 4), gfx::InputError);
    const ImageRgbF one = hdr::make_asset("sky", 1, 1);
    CHECK(all_finite(one));
}

TEST_CASE("hdr: NaN and Inf input never reach a scene's output", "[hdr][scenes]") {
    for (const gfx::Scene& scene : hdr::all_scenes()) {
        if (scene.name == "fresnel" || scene.name == "irradiance" || scene.name == "diffuse") continue;
        INFO("scene " << scene.name);
        gfx::RenderRequest rq;
        rq.width = 24;
        rq.height = 16;
        rq.params.set("bad_pixels", "true");
        const gfx::Frame frame = scene.render(rq);
        if (const auto* f = std::get_if<ImageRgbF>(&frame)) CHECK(all_finite(*f));
    }
    gfx::clear_todos();
}

#endif
