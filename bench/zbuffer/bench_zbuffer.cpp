// bench-zbuffer: the zbuffer lab's soup scene (100000 interpenetrating
// triangles at 1000x1000) drawn in one run by
//   given     the lab's given code with the solution's functions: clear_depth,
//             then draw (gfx::rasterize with zbuffer::interpolate for every
//             step, write_fragment's depth test, set_color's rounding);
//   llvmpipe  Mesa's llvmpipe on one thread, the same triangles from a static
//             vertex buffer, GL_LESS on NDC z = -2 depth - 1 (the lab's
//             "larger depth is nearer" turned into OpenGL's convention).
// The repeats take turns and the fastest of each counts, in wall-clock and in
// CPU seconds (bench/gl_peer). Prints one JSON line per way, then the ratios
// llvmpipe seconds / given seconds (above 1: faster than llvmpipe), CPU and wall.
//
//   bench-zbuffer [--count N] [--size S] [--runs R] [--seed K]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "gl_peer.h"
#include "raster.h"
#include "scenes.h"

namespace {

long long parse(const char* text, const char* flag) {
    char* end = nullptr;
    long long v = std::strtoll(text, &end, 10);
    if (!end || *end != '\0' || v <= 0) {
        std::fprintf(stderr, "bench-zbuffer: %s %s: expected a positive integer\n", flag, text);
        std::exit(2);
    }
    return v;
}

double differing_share(const gfx::ImageRgba8& a, const gfx::ImageRgba8& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const gfx::Rgba8 p = a.pixels()[i], q = b.pixels()[i];
        n += std::abs(p.r - q.r) > 2 || std::abs(p.g - q.g) > 2 || std::abs(p.b - q.b) > 2;
    }
    return static_cast<double>(n) / static_cast<double>(a.pixels().size());
}

}  // namespace

int main(int argc, char** argv) {
    long long count = 100000, size = 1000, runs = 5, seed = 1;
    for (int i = 1; i < argc; ++i) {
        const char* flag = argv[i];
        if (i + 1 >= argc) {
            std::fprintf(stderr, "bench-zbuffer: %s needs a value\n", flag);
            return 2;
        }
        const char* value = argv[++i];
        if (!std::strcmp(flag, "--count"))
            count = parse(value, flag);
        else if (!std::strcmp(flag, "--size"))
            size = std::min(parse(value, flag), 16384LL);
        else if (!std::strcmp(flag, "--runs"))
            runs = parse(value, flag);
        else if (!std::strcmp(flag, "--seed"))
            seed = parse(value, flag);
        else {
            std::fprintf(stderr, "bench-zbuffer: unknown flag %s\n", flag);
            return 2;
        }
    }
    const int w = static_cast<int>(size), h = static_cast<int>(size);
    const auto tris = zbuffer::soup_triangles(w, h, static_cast<int>(count),
                                              static_cast<std::uint64_t>(seed), 0.025 * w);
    long long fragments = 0;
    std::vector<gfx::bench::GlVertex> corners;
    corners.reserve(3 * tris.size());
    for (const zbuffer::Triangle& t : tris) {
        zbuffer::rasterize(t, w, h, [&](int, int, const zbuffer::Attributes&) { ++fragments; });
        for (const zbuffer::Vertex& v : t.v)
            corners.push_back({static_cast<float>(v.x), static_cast<float>(v.y),
                               -2.0f * v.attr.depth - 1.0f, v.attr.color.r, v.attr.color.g,
                               v.attr.color.b, v.attr.color.a});
    }
    gfx::bench::GlPeer gl(w, h);
    gl.upload(corners);
    gfx::bench::GlState state;
    state.depth_test = true;
    gl.draw(state);  // compiles llvmpipe's shaders, outside the timing

    gfx::bench::Seconds best, best_gl;
    zbuffer::Framebuffer fb(w, h);
    for (long long r = 0; r < runs; ++r) {
        const gfx::bench::Stopwatch watch;
        fb.color.fill({0, 0, 0, 255});
        zbuffer::clear_depth(fb.depth);
        zbuffer::draw(fb, tris);
        best = gfx::bench::best(best, watch.elapsed());
        best_gl = gfx::bench::best(best_gl, gl.draw(state));
    }
    unsigned checksum = 0;
    for (const gfx::Rgba8& p : fb.color.pixels()) checksum = checksum * 31u + p.r + p.g + p.b;
    for (const auto& [way, s] :
         {std::pair<const char*, gfx::bench::Seconds>{"given", best}, {"llvmpipe", best_gl}})
        std::printf(
            "{\"bench\":\"zbuffer.soup\",\"rasterizer\":\"%s\",\"width\":%d,"
            "\"height\":%d,\"triangles\":%lld,\"fragments\":%lld,\"wall_s\":%.6f,"
            "\"cpu_s\":%.6f,\"fragments_per_cpu_s\":%.0f}\n",
            way, w, h, count, fragments, s.wall, s.cpu, static_cast<double>(fragments) / s.cpu);
    std::printf(
        "{\"bench\":\"zbuffer.soup\",\"peer\":\"%s\",\"runs\":%lld,\"checksum\":%u,"
        "\"speed_vs_llvmpipe_cpu\":%.3f,\"speed_vs_llvmpipe_wall\":%.3f,"
        "\"pixels_differing_from_llvmpipe\":%.5f}\n",
        gl.describe().c_str(), runs, checksum, best_gl.cpu / best.cpu, best_gl.wall / best.wall,
        differing_share(fb.color, gl.read_back()));
    return 0;
}
