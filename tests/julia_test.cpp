// Known-answer tests of the julia lab, run against the solution
// (solution-julia-lib): the distance estimator's closed forms and special
// cases, the volume kernels and the texture lookup, sphere tracing of an
// analytic field, shading, the stress cases' float frames (no NaN or Inf),
// determinism over thread counts, when the volume is rebuilt, the sweep; and,
// where a GPU answers, the GPU's images against the CPU's.
#include <catch2/catch.hpp>

#if !__has_include("julia_render.h")
TEST_CASE("julia: the solution is not built here (a student release)", "[julia][!mayfail]") {
    WARN("solution-julia-lib not built; the julia known-answer tests are skipped");
}
#else

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gfx/manifest.h>
#include <gfx/sweep.h>
#include <gfx/error.h>
#include <gfx/todo.h>

#include "cpu_render.h"
#include "gpu.h"
#include "julia_render.h"
#include "julia_sweep.h"
#include "scenes.h"
#include "window_interop.h"

namespace {

using namespace julia;

Fractal with_c(Quat c, int iterations = 10, float escape = 4.0f) {
    Fractal f;
    f.c = c;
    f.iterations = iterations;
    f.escape_radius = escape;
    return f;
}

gfx::LabManifest manifest() { return gfx::load_manifest(std::string(GFX_SOURCE_DIR) + "/labs/julia/lab.toml"); }

gfx::RenderRequest request_of(const gfx::CaseSpec& c) {
    gfx::RenderRequest r;
    r.width = c.width;
    r.height = c.height;
    for (const auto& [k, v] : c.params) r.params.set(k, v);
    return r;
}

// The unit sphere as a distance field.
struct SphereField {
    JULIA_HD float operator()(Vec3 p) const { return length(p) - 1.0f; }
};

}  // namespace

TEST_CASE("julia: for c = 0 the estimate is exactly 0.5 |q| log |q| (z_n = q^(2^n))", "[julia]") {
    // With c = 0, z_n = q^(2^n) and z'_n = 2^n q^(2^n - 1) commute, so
    // |z_n| log |z_n| / (2 |z'_n|) = 0.5 |q| log |q| whatever n the escape stops at.
    const Fractal f = with_c({0, 0, 0, 0});
    for (Quat q : {Quat{3, 0, 0, 0}, Quat{1.5f, 1.5f, 1.5f, 1.5f}, Quat{0, 0, -2.5f, 0}, Quat{1.2f, -0.3f, 0.4f, 0.9f}}) {
        const float r = length(q);
        const float d = distance_estimate(q, f);
        CHECK(d == Approx(0.5 * r * std::log(r)).epsilon(1e-5));
        // A lower bound of the true distance to the set, the unit ball: |q| - 1.
        CHECK(d <= r - 1.0f);
    }
}

TEST_CASE("julia: far away the estimate follows 0.5 |q| log |q|", "[julia]") {
    const Fractal f = with_c({-0.2f, 0.6f, 0.2f, 0.2f});
    for (float s : {50.0f, 1000.0f, 1e5f}) {
        const Quat q{0, s, 0, 0};
        CHECK(distance_estimate(q, f) == Approx(std::min(0.5 * s * std::log(s), double(max_distance))).epsilon(0.01));
    }
    // Below the bound: q = 5 gives 0.5 * 5 * log 5 = 4.02 > max_distance, so the bound.
    CHECK(distance_estimate(Quat{5, 0, 0, 0}, with_c({0, 0, 0, 0})) == max_distance);
}

TEST_CASE("julia: a point inside the set gives 0, and so does q = 0 with c = 0 (never log 0)", "[julia]") {
    CHECK(distance_estimate(Quat{0.5f, 0, 0, 0}, with_c({0, 0, 0, 0}, 100)) == 0.0f);
    CHECK(distance_estimate(Quat{0, 0, 0, 0}, with_c({0, 0, 0, 0}, 100)) == 0.0f);
    // The fixed point of z^2 - 0.5: inside for every iteration count.
    CHECK(distance_estimate(Quat{static_cast<float>((1 - std::sqrt(3.0)) / 2), 0, 0, 0}, with_c({-0.5f, 0, 0, 0}, 500)) == 0.0f);
}

TEST_CASE("julia: escape, overflow and underflow give finite estimates", "[julia]") {
    // q = 0 exactly: z'_1 = 2 * 0 * 1 = 0, so r log r / 0: the bound.
    CHECK(distance_estimate(Quat{0, 0, 0, 0}, with_c({0.5f, 0.5f, 0, 0})) == max_distance);
    // A huge escape radius: |z|^2 overflows to inf before the test trips.
    // Many iterations: z' overflows to inf (then NaN from inf * 0) near the set.
    const Fractal huge = with_c({-0.2f, 0.6f, 0.2f, 0.2f}, 60, 1e18f);
    const Fractal long_run = with_c({-0.2f, 0.6f, 0.2f, 0.2f}, 1000, 1e10f);
    const Fractal cusp = with_c({0.25f, 0, 0, 0}, 300);
    int zero = 0, positive = 0;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j) {
            const Quat q{-2.0f + 0.1f * i, -2.0f + 0.1f * j, 0.05f, 0};
            for (const Fractal* f : {&huge, &long_run, &cusp}) {
                const float d = distance_estimate(q, *f);
                REQUIRE(std::isfinite(d));
                REQUIRE(d >= 0.0f);
                REQUIRE(d <= max_distance);
                (d == 0 ? zero : positive) += 1;
            }
        }
    CHECK(zero > 0);
    CHECK(positive > 0);
}

TEST_CASE("julia: z^3 + c: for c = 0 the estimate is 0.5 |q| log |q| too", "[julia]") {
    Fractal f = with_c({0, 0, 0, 0});
    f.power = 3;
    const Quat q{1.5f, 0.5f, 0, 0};
    const float r = length(q);
    CHECK(distance_estimate(q, f) == Approx(0.5 * r * std::log(r)).epsilon(1e-4));
    CHECK(distance_estimate(Quat{0.3f, 0, 0, 0}, f) == 0.0f);
}

TEST_CASE("julia: both volume kernels write every sample, the estimate at its grid point", "[julia]") {
    const Fractal f = with_c({-0.291f, -0.399f, 0.339f, 0.437f});
    for (VolumeGrid g : {VolumeGrid{37, 37, 37}, VolumeGrid{33, 5, 70}, VolumeGrid{2, 2, 2}}) {
        const std::vector<float> a = cpu_build_volume(f, g, false), b = cpu_build_volume(f, g, true);
        REQUIRE(a.size() == std::size_t(g.nx) * g.ny * g.nz);
        for (std::size_t i = 0; i < a.size(); ++i) {
            REQUIRE(!std::isnan(a[i]));
            REQUIRE(a[i] == b[i]);
        }
        // The element i = x + nx (y + ny z) is the grid point (x, y, z); corners at +-2.
        const int x = g.nx - 1, y = g.ny / 2, z = 0;
        CHECK(a[x + std::size_t(g.nx) * (y + std::size_t(g.ny) * z)] ==
              distance_estimate(pos_to_quat(grid_point(x, y, z, g), f.slice), f));
        CHECK(grid_point(x, y, z, g).x == box_half);
        CHECK(grid_point(x, y, z, g).z == -box_half);
    }
}

TEST_CASE("julia: the texture lookup returns the samples at grid points and blends between", "[julia]") {
    const int n = 5;
    std::vector<float> data(n * n * n);
    for (int i = 0; i < n * n * n; ++i) data[i] = static_cast<float>(i % 7) * 0.25f;
    const VolumeField<CpuTexture3D> field{{data.data(), n, n, n}};
    VolumeGrid g{n, n, n};
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                REQUIRE(field(grid_point(x, y, z, g)) == data[x + n * (y + n * z)]);
    // Half way between two samples along x: their mean (alpha = 0.5 is exact in 8 bits).
    const Vec3 mid = 0.5f * (grid_point(1, 2, 3, g) + grid_point(2, 2, 3, g));
    CHECK(field(mid) == Approx(0.5 * (data[1 + n * (2 + n * 3)] + data[2 + n * (2 + n * 3)])));
    // Outside the box: clamped to the edge samples, never out of bounds.
    CHECK(field(Vec3{-9, -9, -9}) == data[0]);
    CHECK(std::isfinite(field(Vec3{NAN, 0, 0})));
}

TEST_CASE("julia: sphere tracing a unit sphere hits at t = 3 and misses beside it", "[julia]") {
    const MarchSettings m{0.9f, 1e-4f, 200};
    const Hit hit = march(SphereField{}, Ray{{0, 0, 4}, {0, 0, -1}}, 0.0f, 10.0f, m);
    REQUIRE(hit.hit);
    CHECK(hit.t == Approx(3.0f).margin(2e-4));
    CHECK(!march(SphereField{}, Ray{{0, 1.5f, 4}, {0, 0, -1}}, 0.0f, 10.0f, m).hit);
    // Past t_exit: a miss even though the sphere is further on.
    CHECK(!march(SphereField{}, Ray{{0, 0, 4}, {0, 0, -1}}, 0.0f, 2.5f, m).hit);
    // Epsilon far below float resolution at t ~ 1000 (steps of 6e-5): the
    // relative threshold still stops the march, near the true distance.
    const Hit far = march(SphereField{}, Ray{{0, 0, 1001}, {0, 0, -1}}, 0.0f, 2000.0f, MarchSettings{0.9f, 1e-12f, 400});
    REQUIRE(far.hit);
    CHECK(far.t == Approx(1000.0f).margin(0.01));
    // The normal of the sphere is the position.
    const Vec3 n = estimate_normal(SphereField{}, Vec3{0.6f, 0.0f, 0.8f}, 1e-3f);
    CHECK(n.x == Approx(0.6f).margin(1e-3));
    CHECK(n.z == Approx(0.8f).margin(1e-3));
}

TEST_CASE("julia: shading: a grey surface facing the key light", "[julia]") {
    ShadeSettings s;
    s.colouring = Colouring::grey;
    s.specular = 0;
    const float lit[2] = {1, 1}, dark[2] = {0, 0};
    const Vec3 n = s.lights[0].dir;
    const Vec3 c = shade(Vec3{}, n, n, s, lit);
    // 0.8 (ambient + 1 * key + max(0, n . fill) * fill): n . fill = -0.4082...
    CHECK(c.x == Approx(0.8 * (0.15 + 0.85)).epsilon(1e-5));
    CHECK(c.z == Approx(0.8 * (0.15 + 0.8)).epsilon(1e-5));
    const Vec3 shadowed = shade(Vec3{}, n, n, s, dark);
    CHECK(shadowed.x == Approx(0.8 * 0.15).epsilon(1e-5));
    // Coloured by normal: 0.5 + 0.5 n; by position: (p + 2) / 4.
    s.colouring = Colouring::position;
    s.ambient = 1;
    const Vec3 p = shade(Vec3{2, -2, 0}, Vec3{0, 0, -1}, Vec3{0, 0, 1}, s, dark);
    CHECK(p.x == Approx(1.0f));
    CHECK(p.y == Approx(0.0f));
    CHECK(p.z == Approx(0.5f));
}

TEST_CASE("julia: the box from inside, and rays along its faces", "[julia]") {
    float t0 = -1, t1 = -1;
    REQUIRE(intersect_box(Ray{{0.5f, 0.2f, 1.9f}, {0, 0, -1}}, box_half, t0, t1));
    CHECK(t0 == 0.0f);
    CHECK(t1 == Approx(3.9f));
    // Along the top face (y = 2, zero y direction): counted as inside.
    REQUIRE(intersect_box(Ray{{4.5f, 2.0f, 0.2f}, {-1, 0, 0}}, box_half, t0, t1));
    CHECK(t0 == Approx(2.5f));
    CHECK(!intersect_box(Ray{{4.5f, 2.01f, 0.2f}, {-1, 0, 0}}, box_half, t0, t1));
}

TEST_CASE("julia: every case's float frame is finite, and the stub-free solution reaches no stub", "[julia]") {
    gfx::clear_todos();
    for (const gfx::CaseSpec& c : manifest().cases) {
        if (c.scene != "julia") continue;
        const gfx::RenderRequest r = request_of(c);
        const FrameSettings s = frame_settings(r);
        std::vector<float> volume;
        if (s.use_volume) volume = cpu_build_volume(s.fractal, s.grid, s.strided);
        const std::vector<Vec3> frame = cpu_render_float(s, s.use_volume ? &volume : nullptr);
        for (const Vec3& p : frame) {
            INFO(c.name);
            REQUIRE(std::isfinite(p.x));
            REQUIRE(std::isfinite(p.y));
            REQUIRE(std::isfinite(p.z));
        }
    }
    CHECK(gfx::todos_reached().empty());
}

TEST_CASE("julia: the image does not depend on the number of threads", "[julia]") {
    gfx::RenderRequest r;
    r.width = 97;
    r.height = 61;
    r.params.set("mode", "volume");
    r.params.set("volume", "40");
    const FrameSettings s = frame_settings(r);
    setenv("GFX_THREADS", "1", 1);
    const gfx::ImageRgba8 one = CpuRenderer().render(s);
    setenv("GFX_THREADS", "3", 1);
    const gfx::ImageRgba8 three = CpuRenderer().render(s);
    unsetenv("GFX_THREADS");
    CHECK(one.pixels() == three.pixels());
}

TEST_CASE("julia: the volume is rebuilt for a new c or resolution, never for a camera move", "[julia]") {
    gfx::RenderRequest r;
    r.width = 24;
    r.height = 16;
    r.params.set("mode", "volume");
    r.params.set("volume", "24");
    CpuRenderer cpu;
    FrameSettings s = frame_settings(r);
    cpu.render(s);
    s.view.eye = Vec3{0, 0.5f, 4};
    s.render.march.step_factor = 0.5f;
    cpu.render(s);
    CHECK(cpu.volume_builds() == 1);
    s.fractal.c.r += 0.01f;
    cpu.render(s);
    s.grid = {25, 24, 24};
    cpu.render(s);
    s.use_volume = false;
    cpu.render(s);
    CHECK(cpu.volume_builds() == 3);
}

// same_volume decides for the CPU and the GPU renderer alike (julia_host.cu
// calls it before build_volume): each parameter the volume's samples depend on
// must make it false, and each one they do not depend on must leave it true.
TEST_CASE("julia: same_volume: c, slice, iterations, escape, power, resolution and layout; never camera or march",
          "[julia]") {
    auto frame = [](std::map<std::string, std::string> extra) {
        gfx::RenderRequest r;
        r.width = 24;
        r.height = 16;
        r.params.set("mode", "volume");
        r.params.set("volume", "24");
        for (const auto& [k, v] : extra) r.params.set(k, v);
        return frame_settings(r);
    };
    const FrameSettings base = frame({});
    CHECK(same_volume(base, frame({})));
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"c", "-0.2,0.6,0.2,0.25"}, {"tilt", "10"}, {"offset", "0.1"},
                                                          {"iterations", "11"}, {"escape", "5"}, {"power", "3"},
                                                          {"volume", "25"}, {"layout", "strided"}}) {
        INFO(key << "=" << value << " needs another volume");
        CHECK_FALSE(same_volume(base, frame({{key, value}})));
    }
    for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"yaw", "50"}, {"pitch", "-10"}, {"distance", "3"}, {"fov", "60"}, {"eye", "1,2,3"}, {"target", "0.1,0,0"},
             {"step", "0.5"}, {"epsilon", "1e-4"}, {"max_steps", "50"}, {"normal_step", "0.01"},
             {"colour", "grey"}, {"shadows", "true"}}) {
        INFO(key << "=" << value << " keeps the volume");
        CHECK(same_volume(base, frame({{key, value}})));
    }
    FrameSettings resized = base;
    resized.view.width = 640;
    resized.view.height = 480;
    CHECK(same_volume(base, resized));
    // The renderer follows it: a slice change rebuilds, a camera move does not.
    CpuRenderer cpu;
    cpu.render(base);
    cpu.render(frame({{"yaw", "50"}, {"step", "0.5"}}));
    CHECK(cpu.volume_builds() == 1);
    cpu.render(frame({{"yaw", "50"}, {"tilt", "10"}}));
    CHECK(cpu.volume_builds() == 2);
}

TEST_CASE("julia: bad parameters name themselves", "[julia]") {
    for (const char* bad : {"iterations=0", "escape=1", "escape=1e19", "volume=1", "step=0", "mode=both",
                            "colour=red", "c=1,2,3", "c=1,2,3,nan", "eye=0,0,0", "layout=z"}) {
        gfx::RenderRequest r;
        const std::string p = bad;
        r.params.set(p.substr(0, p.find('=')), p.substr(p.find('=') + 1));
        INFO(bad);
        CHECK_THROWS_AS(frame_settings(r), gfx::InputError);
    }
}

TEST_CASE("julia: --sweep rows are finite and each ladder reaches the reference's neighbourhood", "[julia]") {
    gfx::LabApp::SweepRequest req;
    req.request.width = 40;
    req.request.height = 30;
    const gfx::SweepTable t = sweep(req);
    REQUIRE(t.rows.size() >= 20);
    double first_eps = -1, last_eps = -1;
    for (const gfx::SweepRow& row : t.rows) {
        CHECK(std::isfinite(row.error));
        CHECK(row.error >= 0);
        CHECK(row.time_ms >= 0);
        if (row.series == "cpu direct, epsilon") {
            if (first_eps < 0) first_eps = row.error;
            last_eps = row.error;
        }
    }
    // A smaller epsilon comes closer to the converged image.
    CHECK(last_eps <= first_eps);
}

TEST_CASE("julia: on a GPU, the images match the CPU's within each case's tolerance", "[julia][gpu]") {
    std::string why;
    if (!gpu_available(&why)) {
        WARN("no GPU here (" << why << "): the GPU agreement test runs on a GPU machine (bench/julia/run_on_gpu.sh)");
        return;
    }
    GpuRenderer gpu;
    for (const gfx::CaseSpec& c : manifest().cases) {
        if (c.scene != "julia") continue;
        const FrameSettings s = frame_settings(request_of(c));
        const gfx::ImageRgba8 a = CpuRenderer().render(s), b = gpu.render_to_image(s);
        long long over = 0;
        for (std::size_t i = 0; i < a.pixels().size(); ++i) {
            const gfx::Rgba8 &p = a.pixels()[i], &q = b.pixels()[i];
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            if (d > c.tolerance.tolerance) ++over;
        }
        INFO(c.name);
        CHECK(double(over) / double(a.pixels().size()) <= c.tolerance.max_fail_share);
    }
    // A camera move keeps the GPU's volume; another c builds a new one.
    gfx::RenderRequest r;
    r.width = 32;
    r.height = 24;
    r.params.set("mode", "volume");
    r.params.set("volume", "32");
    FrameSettings s = frame_settings(r);
    GpuRenderer fresh;
    fresh.render_to_image(s);
    s.view.eye = Vec3{0.3f, 0.2f, 4};
    fresh.render_to_image(s);
    CHECK(fresh.volume_builds() == 1);
    s.fractal.c.i += 0.01f;
    fresh.render_to_image(s);
    CHECK(fresh.volume_builds() == 2);
    CHECK(gfx::todos_reached().empty());
}

// The display path (window_interop.cu) through an offscreen EGL context on
// the GPU: the frames read back from the framebuffer equal the GPU's own
// images (the interop path only moves pixels) and the CPU's within the
// marched cases' tolerance; a camera move keeps the volume.
TEST_CASE("julia: on a GPU, the CUDA-OpenGL interop frames (EGL) match the CPU's", "[julia][gpu]") {
    std::string why;
    if (!gpu_available(&why)) {
        WARN("no GPU here (" << why << "): the interop test runs on a GPU machine (bench/julia/run_on_gpu.sh)");
        return;
    }
    gfx::RenderRequest r;
    r.width = 96;
    r.height = 72;
    r.params.set("mode", "volume");
    r.params.set("volume", "48");
    InteropRun run;
    try {
        run = run_interop(r, InteropSurface::headless, 3, 20.0f);
    } catch (const InteropUnavailable& e) {
        WARN("no OpenGL context on the GPU here (" << e.what() << ")");
        return;
    }
    INFO("OpenGL renderer " << run.gl_renderer);
    REQUIRE(run.frames.size() == 3);
    GpuRenderer gpu;
    for (std::size_t f = 0; f < run.frames.size(); ++f) {
        const gfx::ImageRgba8 cpu = CpuRenderer().render(run.settings[f]), own = gpu.render_to_image(run.settings[f]);
        REQUIRE(run.frames[f].width() == cpu.width());
        REQUIRE(run.frames[f].height() == cpu.height());
        long long over = 0, unequal = 0;
        for (std::size_t i = 0; i < cpu.pixels().size(); ++i) {
            const gfx::Rgba8 &p = cpu.pixels()[i], &q = run.frames[f].pixels()[i], &o = own.pixels()[i];
            over += std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)}) > 4;
            unequal += o.r != q.r || o.g != q.g || o.b != q.b || o.a != q.a;
        }
        INFO("frame " << f);
        CHECK(unequal == 0);
        CHECK(double(over) / double(cpu.pixels().size()) <= 0.02);
    }
    CHECK(run.volume_builds == 1);
}

#endif
