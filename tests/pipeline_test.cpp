// Known-answer tests of the pipeline lab, run against the solution
// (solution-pipeline-lib), and the OpenGL comparison: the solution and Mesa's
// OpenGL agree within stated bounds on the modes OpenGL can draw.
#include <catch2/catch.hpp>

#if !__has_include("programs.h")
TEST_CASE("pipeline: the solution is not built here (a student release)", "[pipeline][!mayfail]") {
    WARN("solution-pipeline-lib not built; the pipeline known-answer tests are skipped");
}
#else

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include <glm/geometric.hpp>

#include <gfx/error.h>
#include <gfx/image.h>

#include "opengl.h"
#include "pipeline.h"
#include "programs.h"
#include "scenes.h"
#include "sweep.h"
#include "textures.h"

#if GFX_LSAN_MESA_SUPPRESSIONS
// Mesa's own leaks (tests/lsan_mesa.supp), for -DGFX_SANITIZE=ON builds.
extern "C" const char* __lsan_default_suppressions() {
    return
#include "lsan_mesa_supp.inc"
        ;
}
#endif

#if __has_include("metrics/compare.h")
#include "metrics/compare.h"
#define PIPELINE_HAVE_METRICS 1
#endif

// GCC 12 sees the replaced operator delete's free() inlined into the
// standard allocator and takes it for a mismatch with operator new; both are
// the malloc pair below.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

// Counts operator new calls while `counting` is set: the pipeline must
// allocate nothing per vertex, triangle or fragment.
namespace {
bool counting = false;
long allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
    if (counting) ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (Catch2 registers its tests with them): otherwise the
// library's nothrow new allocates what the replaced delete frees, a mismatch
// that AddressSanitizer reports.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return std::malloc(size ? size : 1); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

using namespace pipeline;

Uniforms one_light(const glm::vec3& light_position) {
    Uniforms u;
    u.lights = {{light_position, {0.5f, 0.25f, 1.0f}}};
    u.ambient = glm::vec3(0.1f);
    u.specular_color = glm::vec3(0.3f);
    u.specular_exponent = 10.0f;
    return u;
}

gfx::ImageRgba8 image_of(int w, int h, const std::vector<gfx::Rgba8>& bottom_up) {
    gfx::ImageRgba8 img(w, h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) img.at(i, h - 1 - j) = bottom_up[static_cast<std::size_t>(j * w + i)];
    return img;
}

}  // namespace

TEST_CASE("pipeline: blinn_phong known answers", "[pipeline]") {
    const glm::vec3 kd(0.8f, 0.6f, 0.4f);
    // A point straight ahead, its normal towards the eye, the light at the
    // eye: N.L = 1 and H = N, so colour = kd (ambient + I) + ks.
    Uniforms u = one_light({0.0f, 0.0f, 0.0f});
    const glm::vec3 c = blinn_phong(u, {0.0f, 0.0f, -2.0f}, {0.0f, 0.0f, 3.0f}, kd);
    const glm::vec3 expected = kd * (glm::vec3(0.1f) + glm::vec3(0.5f, 0.25f, 1.0f)) + glm::vec3(0.3f);
    CHECK(c.x == Approx(expected.x).epsilon(1e-6));
    CHECK(c.y == Approx(expected.y).epsilon(1e-6));
    CHECK(c.z == Approx(expected.z).epsilon(1e-6));
    // A light behind the surface: ambient only, no specular.
    u = one_light({0.0f, 0.0f, -5.0f});
    const glm::vec3 back = blinn_phong(u, {0.0f, 0.0f, -2.0f}, {0.0f, 0.0f, 1.0f}, kd);
    CHECK(back.x == Approx(0.08f));
    // A zero-length normal: ambient only, not NaN.
    const glm::vec3 zero = blinn_phong(one_light({0, 0, 0}), {0, 0, -2}, glm::vec3(0.0f), kd);
    CHECK(zero.y == Approx(0.06f));
    // A light exactly at the surface point: it adds nothing, and no NaN.
    const glm::vec3 at = blinn_phong(one_light({1, 2, -2}), {1, 2, -2}, {0, 0, 1}, kd);
    CHECK(at.z == Approx(0.04f));
    // 45 degrees: light along (1, 0, 1)/sqrt2 from the point, viewer along +z.
    const glm::vec3 p(0.0f, 0.0f, -4.0f);
    u = one_light(p + glm::vec3(3.0f, 0.0f, 3.0f));
    const glm::vec3 c45 = blinn_phong(u, p, {0, 0, 1}, kd);
    const float ndl = std::sqrt(0.5f);
    const float ndh = std::cos(3.14159265f / 8.0f);
    CHECK(c45.x == Approx(0.8f * (0.1f + 0.5f * ndl) + 0.3f * std::pow(ndh, 10.0f)).epsilon(1e-5));
}

TEST_CASE("pipeline: depth_test is GL_LESS and writes the depth", "[pipeline]") {
    FrameBuffer fb(4, 4);
    fb.clear(glm::vec3(0.0f));
    Fragment f;
    f.x = 1;
    f.y = 2;
    f.z = 0.5f;
    CHECK(depth_test(f, fb));
    CHECK(fb.depth(1, 2) == 0.5f);
    CHECK_FALSE(depth_test(f, fb));  // equal: the first stays
    f.z = 0.25f;
    CHECK(depth_test(f, fb));
    f.z = std::nanf("");
    CHECK_FALSE(depth_test(f, fb));
    CHECK(fb.depth(1, 2) == 0.25f);
}

TEST_CASE("pipeline: programs whose attribute counts differ are refused, naming both", "[pipeline]") {
    FrameBuffer fb(8, 8);
    Pipeline p(fb);
    auto vp = make_vertex_program("SmoothShadedVP");
    auto fp = make_fragment_program("PhongShadedFP");
    REQUIRE(vp);
    REQUIRE(fp);
    try {
        p.set_programs(*vp, *fp, "SmoothShadedVP", "PhongShadedFP");
        FAIL("no error");
    } catch (const gfx::InputError& e) {
        const std::string what = e.what();
        CHECK(what.find("SmoothShadedVP passes 3") != std::string::npos);
        CHECK(what.find("PhongShadedFP reads 9") != std::string::npos);
    }
    // Every shading mode's pair fits.
    for (const Shading& s : all_shadings()) {
        auto v = make_vertex_program(s.vertex_program);
        auto f = make_fragment_program(s.fragment_program);
        REQUIRE(v);
        REQUIRE(f);
        CHECK(v->attribute_count() == f->attribute_count());
    }
}

TEST_CASE("pipeline: a screen-filling quad covers every pixel once with its colour", "[pipeline]") {
    FrameBuffer fb(37, 23);
    fb.clear(glm::vec3(0.0f));
    Pipeline p(fb);
    ConstColorVP vp;
    struct Counting : FragmentProgram {
        mutable int seen = 0;
        int attribute_count() const override { return 3; }
        void fragment(const Fragment& f, FrameBuffer& b) const override {
            ++seen;
            b.set_color(f.x, f.y, read3(f, slot::color));
        }
    } fp;
    p.set_programs(vp, fp);
    // Identity matrices: clip space = object space; the quad spans NDC -1..1.
    p.begin(Primitive::quads);
    const glm::vec3 c(0.25f, 0.5f, 1.0f);
    p.vertex({-1, -1, 0}, c, {0, 0, 1}, {0, 0});
    p.vertex({1, -1, 0}, c, {0, 0, 1}, {1, 0});
    p.vertex({1, 1, 0}, c, {0, 0, 1}, {1, 1});
    p.vertex({-1, 1, 0}, c, {0, 0, 1}, {0, 1});
    p.end();
    CHECK(fp.seen == 37 * 23);
    CHECK(p.stats().triangles == 2);
    for (const gfx::Rgba8& px : fb.image().pixels()) CHECK((px == gfx::Rgba8{64, 128, 255, 255}));
}

TEST_CASE("pipeline: attributes are perspective-correct", "[pipeline]") {
    // A plane receding in depth; u = the world x, so at every pixel u must
    // equal the x where the pixel's ray meets the plane.
    const int w = 64, h = 48;
    FrameBuffer fb(w, h);
    Pipeline p(fb);
    gfx::Camera cam;
    cam.eye = {0.0f, 1.0f, 0.0f};
    cam.target = {0.3f, 0.2f, -3.0f};
    p.set_projection(cam.projection(static_cast<float>(w) / h));
    p.set_modelview(cam.view());
    struct Check : FragmentProgram {
        glm::mat4 inverse;
        int w = 0, h = 0;
        mutable double worst = 0.0;
        mutable int count = 0;
        int attribute_count() const override { return 5; }
        void fragment(const Fragment& f, FrameBuffer&) const override {
            // The pixel centre's ray, in world space, meets y = 0 at x.
            const glm::vec4 ndc((f.x + 0.5f) * 2.0f / w - 1.0f, (f.y + 0.5f) * 2.0f / h - 1.0f, 0.0f, 1.0f);
            glm::vec4 a = inverse * glm::vec4(ndc.x, ndc.y, -1.0f, 1.0f);
            glm::vec4 b = inverse * glm::vec4(ndc.x, ndc.y, 1.0f, 1.0f);
            const glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
            const float t = pa.y / (pa.y - pb.y);
            const float x = pa.x + t * (pb.x - pa.x);
            worst = std::max(worst, static_cast<double>(std::abs(x - f.attributes[3])));
            ++count;
        }
    } fp;
    fp.inverse = glm::inverse(cam.projection(static_cast<float>(w) / h) * cam.view());
    fp.w = w;
    fp.h = h;
    auto vp = make_vertex_program("TexturedSmoothShadedVP");
    p.set_lights({});
    p.set_material(glm::vec3(1.0f), glm::vec3(0.0f), 1.0f);
    p.set_programs(*vp, fp);
    p.begin(Primitive::triangle_fan);
    for (const glm::vec2 xz : {glm::vec2(-4, 1), glm::vec2(4, 1), glm::vec2(4, -12), glm::vec2(-4, -12)})
        p.vertex({xz.x, 0.0f, xz.y}, glm::vec3(1.0f), {0, 1, 0}, {xz.x, xz.y});
    p.end();
    CHECK(fp.count > 500);
    CHECK(fp.worst < 2e-3);
}

TEST_CASE("pipeline: drawing allocates nothing per vertex, triangle or fragment", "[pipeline]") {
    // Every shading mode on the Balls with back faces culled and a mesh
    // crossing the near plane (the cube from inside): begin/vertex/end, the
    // clipper, the rasterizer and the programs allocate nothing.
    for (const char* scene : {"balls", "cube"})
        for (const Shading& s : all_shadings()) {
            gfx::Params params;
            params.set("shading", s.name);
            params.set("filter", "trilinear");
            if (std::string(scene) == "cube") params.set("view", "inside");
            else params.set("cull", "true");
            const SceneSetup setup = build_scene(scene, params, 64, 48);
            SoftwareRenderer r(setup, 64, 48);
            r.draw();  // first use: the mipmaps
            FrameBuffer fb(64, 48);
            auto vp = make_vertex_program(s.vertex_program);
            auto fp = make_fragment_program(s.fragment_program);
            std::vector<std::unique_ptr<Texture>> textures;
            for (const gfx::ImageRgba8& img : setup.textures) textures.push_back(std::make_unique<Texture>(img, setup.filter));
            for (auto& t : textures) (void)t->levels();
            const Texture env(setup.environment.empty() ? gfx::ImageRgba8(1, 1) : setup.environment, Texture::Filter::bilinear);
            const Texture nmap(setup.normal_map.empty() ? gfx::ImageRgba8(1, 1) : setup.normal_map, Texture::Filter::bilinear);
            Pipeline p(fb);
            p.set_projection(setup.camera.projection(64.0f / 48.0f));
            p.set_lights(setup.lights);
            p.set_cull_back_faces(setup.cull_back_faces);
            p.set_programs(*vp, *fp);
            p.set_textures(textures.empty() ? nullptr : textures[0].get(), &env, &nmap);
            const DrawItem& item = setup.items[0];
            p.set_modelview(setup.camera.view() * item.model);
            allocations = 0;
            counting = true;
            p.begin(Primitive::triangles);
            for (const std::uint32_t i : item.mesh.indices) {
                VertexInput in;
                in.position = item.mesh.positions[i];
                in.normal = item.mesh.normals[i];
                in.uv = item.mesh.has_uvs() ? item.mesh.uvs[i] : glm::vec2(0.0f);
                p.vertex(in);
            }
            p.end();
            counting = false;
            INFO(scene << " " << s.name);
            CHECK(p.stats().fragments > 0);
            CHECK(allocations == 0);
        }
}

TEST_CASE("pipeline: nearest and bilinear lookups", "[pipeline]") {
    // 2 x 2 texels, bottom row first: black, red / green, white.
    const gfx::ImageRgba8 img = image_of(2, 2, {{0, 0, 0, 255}, {255, 0, 0, 255}, {0, 255, 0, 255}, {255, 255, 255, 255}});
    const Texture t(img, Texture::Filter::bilinear);
    // At a texel centre, bilinear returns that texel exactly.
    CHECK(t.sample_bilinear({0.75f, 0.25f}) == glm::vec3(1, 0, 0));
    // In the middle, the mean of the four.
    const glm::vec3 mid = t.sample_bilinear({0.5f, 0.5f});
    CHECK(mid.x == Approx(0.5f));
    CHECK(mid.y == Approx(0.5f));
    CHECK(mid.z == Approx(0.25f));
    // u = 0 lies between texel 1 (wrapped) and texel 0: their mean.
    const glm::vec3 edge = t.sample_bilinear({0.0f, 0.25f});
    CHECK(edge.x == Approx(0.5f));
    // Repeat far outside 0..1, and NaN.
    CHECK(t.sample_bilinear({1000.75f, -999.75f}) == glm::vec3(1, 0, 0));
    CHECK(std::isfinite(t.sample_bilinear({std::nanf(""), 0.5f}).x));
    CHECK(t.sample_nearest({0.74f, 0.26f}) == glm::vec3(1, 0, 0));
    CHECK(t.sample_nearest({-0.01f, 0.99f}) == glm::vec3(1, 1, 1));
    // 1 x 1: every lookup the one texel.
    const Texture one(gfx::ImageRgba8(1, 1, gfx::Rgba8{51, 102, 153, 255}));
    CHECK(one.sample_bilinear({0.3f, 0.9f}).z == Approx(0.6f));
}

TEST_CASE("pipeline: mipmaps and trilinear", "[pipeline]") {
    const gfx::ImageRgba8 img = image_of(2, 2, {{0, 0, 0, 255}, {255, 0, 0, 255}, {0, 255, 0, 255}, {255, 255, 255, 255}});
    const Texture t(img, Texture::Filter::trilinear);
    REQUIRE(t.levels() == 2);
    CHECK(t.texel(1, 0, 0).x == Approx(0.5f));
    CHECK(t.texel(1, 0, 0).z == Approx(0.25f));
    CHECK(t.sample_trilinear({0.75f, 0.25f}, -1.0f) == glm::vec3(1, 0, 0));
    CHECK(t.sample_trilinear({0.75f, 0.25f}, 1.0f).y == Approx(0.5f));
    CHECK(t.sample_trilinear({0.75f, 0.25f}, 0.5f).x == Approx(0.75f));
    // lod: one texel per pixel is level 0; four per pixel level 2.
    CHECK(t.lod({0.5f, 0.0f}, {0.0f, 0.5f}) == Approx(0.0f));
    CHECK(t.lod({2.0f, 0.0f}, {0.0f, 0.1f}) == Approx(2.0f));
}

TEST_CASE("pipeline: the generated textures and sphere maps", "[pipeline]") {
    // Deterministic, the asked size, and the sphere map's centre is what the
    // viewer sees reflected straight back: the environment towards +z.
    for (const char* env : {"sky", "room", "stripes"}) {
        const gfx::ImageRgba8 a = make_sphere_map(env, 64), b = make_sphere_map(env, 64);
        CHECK(a == b);
        CHECK(a.width() == 64);
        // Texel (32, 32) from the bottom (image row 31): s = t = 1/64. Its
        // ball normal n reflects the view ray (0, 0, -1) into r.
        const float st = 2.0f * (32.5f / 64.0f) - 1.0f;
        const glm::vec3 n(st, st, std::sqrt(1.0f - 2.0f * st * st));
        const glm::vec3 r(2.0f * n.z * n.x, 2.0f * n.z * n.y, 2.0f * n.z * n.z - 1.0f);
        const gfx::Rgba8 expect = gfx::to_rgba8(glm::vec4(environment_radiance(env, glm::normalize(r)), 1.0f));
        CHECK(a.at(32, 31) == expect);
        // The rim (a corner, outside the ball) looks straight back (r = -z).
        const gfx::Rgba8 rim = gfx::to_rgba8(glm::vec4(environment_radiance(env, {0.0f, 0.0f, -1.0f}), 1.0f));
        CHECK(std::abs(int(a.at(0, 0).g) - int(rim.g)) <= 64);
    }
    CHECK_THROWS_AS(make_sphere_map("nope", 8), gfx::InputError);
    // The normal map holds unit normals with z >= 0.
    const gfx::ImageRgba8 n = make_stud_normal_map(32, 32);
    for (const gfx::Rgba8& p : n.pixels()) {
        const glm::vec3 v = 2.0f * glm::vec3(p.r, p.g, p.b) / 255.0f - 1.0f;
        CHECK(glm::length(v) == Approx(1.0f).margin(0.02));
        CHECK(v.z >= 0.0f);
    }
    CHECK(make_checker_image(37, 23, 5).width() == 37);
}

TEST_CASE("pipeline: the bunny", "[pipeline]") {
    const gfx::Mesh m = bunny_mesh();
    CHECK(m.vertex_count() == 1839);
    CHECK(m.triangle_count() == 3674);
    CHECK(gfx::mesh_problem(m).empty());
    CHECK(gfx::bounds(m).extent().y == Approx(1.0f));
    // Counter-clockwise from outside (so back-face culling keeps the outside):
    // a positive signed volume, though the scan is open at the bottom.
    double volume = 0.0;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const glm::dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]),
            c(m.positions[m.indices[3 * t + 2]]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    CHECK(volume > 0.0);
}

TEST_CASE("pipeline: every scene renders without NaN in every mode", "[pipeline]") {
    for (const char* scene : {"triangle", "balls", "cube", "meshes", "bunny", "maze", "plane"})
        for (const Shading& s : all_shadings()) {
            gfx::Params params;
            params.set("shading", s.name);
            params.set("filter", "trilinear");
            const SceneSetup setup = build_scene(scene, params, 48, 36);
            PipelineStats stats;
            const gfx::ImageRgba8 img = render_software(setup, 48, 36, &stats);
            CHECK(stats.fragments > 0);
            CHECK(img.width() == 48);
        }
}

#ifdef PIPELINE_HAVE_METRICS
// The bounds: measured agreement (README.md, "OpenGL beside it") is 53 dB or
// more and mean FLIP 0.003 or less on these scenes, identical images for the
// triangle; the bounds leave room for another Mesa version.
constexpr double min_psnr_vs_opengl = 40.0;
constexpr double max_flip_vs_opengl = 0.01;

TEST_CASE("pipeline: the solution and OpenGL agree", "[pipeline][opengl]") {
    std::string why;
    if (!opengl_supports("smooth", &why)) {
        WARN("no headless OpenGL here: " << why);
        return;
    }
    struct Spec {
        const char* scene;
        const char* shading;
        const char* filter;
    };
    const Spec specs[] = {{"triangle", "smooth", "nearest"},  {"balls", "smooth", "nearest"},
                          {"meshes", "smooth", "nearest"},    {"bunny", "smooth", "nearest"},
                          {"triangle", "textured", "nearest"}, {"meshes", "textured", "nearest"},
                          {"meshes", "textured", "bilinear"}, {"maze", "textured", "bilinear"},
                          {"balls", "phong", "nearest"},      {"bunny", "phong", "nearest"},
                          {"meshes", "phong", "nearest"}};
    const int w = 200, h = 150;
    for (const Spec& s : specs) {
        gfx::Params params;
        params.set("shading", s.shading);
        params.set("filter", s.filter);
        const SceneSetup setup = build_scene(s.scene, params, w, h);
        gfx::ImageRgba8 gl;
        try {
            gl = render_opengl(setup, w, h);
        } catch (const gfx::InputError& e) {
            WARN("no headless OpenGL here: " << e.what());
            return;
        }
        const gfx::ImageRgba8 sw = render_software(setup, w, h);
        gfx::grade::CompareOptions options;
        options.tolerance = 1;
        const gfx::grade::Metrics m = gfx::grade::compare_images(to_float_image(sw), to_float_image(gl), options);
        // Reported on every run (ctest -V shows it).
        std::printf("pipeline vs OpenGL: %-8s %-8s %-8s PSNR %6.2f dB  mean FLIP %.4f  max %3.0f  over 1: %.4f%%\n",
                    s.scene, s.shading, s.filter, m.psnr, m.flip_mean, m.max_error, 100.0 * m.fail_share);
        INFO(s.scene << " " << s.shading << " " << s.filter << ": PSNR " << m.psnr << " FLIP " << m.flip_mean);
        CHECK(m.psnr >= min_psnr_vs_opengl);
        CHECK(m.flip_mean <= max_flip_vs_opengl);
    }
}
#endif

#endif
