// bench-scanline [--count N] [--size WxH] [--tri-size PIXELS] [--repeat R]
//
// The scanline lab's triangle soup (the `soup` scene: 100000 random smooth
// triangles at 1000x1000, the same PCG32 stream) drawn three ways in one run:
//   gfx::rasterize  the framework's given rasterizer (gfx/raster.h), colour
//                   as LerpFields, each pixel through gfx::to_rgba8;
//   solution        the scanline solution's draw_triangle into the lab's
//                   Canvas (which also counts every write);
//   llvmpipe        Mesa's llvmpipe on one thread, the same triangles from a
//                   static vertex buffer (bench/gl_peer).
// Each repeat clears and draws the whole soup; the repeats take turns, so
// that load from other processes falls on all three alike, and the fastest
// repeat of each counts, in wall-clock and in CPU seconds (bench/gl_peer).
// Prints one JSON line per way, then the ratios llvmpipe seconds /
// gfx::rasterize seconds (above 1: faster than llvmpipe), CPU and wall.
#include <gfx/raster.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "canvas.h"
#include "gl_peer.h"
#include "scanline.h"
#include "scenes.h"

namespace {

[[noreturn]] void usage(const char* why) {
    std::fprintf(stderr,
                 "bench-scanline: %s\nusage: bench-scanline [--count N] [--size WxH] "
                 "[--tri-size PIXELS] [--repeat R]\n",
                 why);
    std::exit(2);
}

long parse_long(const char* text, long lo, long hi, const char* flag) {
    char* end = nullptr;
    long v = std::strtol(text, &end, 10);
    if (!end || *end || v < lo || v > hi) usage((std::string(flag) + ": out of range").c_str());
    return v;
}

using Corner = gfx::WindowVertex<glm::vec3>;
using Tri = std::array<Corner, 3>;

// The share of pixels where two images differ by more than 2 in a channel.
double differing_share(const gfx::ImageRgba8& a, const gfx::ImageRgba8& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const gfx::Rgba8 p = a.pixels()[i], q = b.pixels()[i];
        n += std::abs(p.r - q.r) > 2 || std::abs(p.g - q.g) > 2 || std::abs(p.b - q.b) > 2;
    }
    return static_cast<double>(n) / static_cast<double>(a.pixels().size());
}

void print(const char* way, long count, long w, long h, long long fragments,
           const gfx::bench::Seconds& s) {
    std::printf(
        "{\"bench\":\"scanline.soup\",\"rasterizer\":\"%s\",\"triangles\":%ld,"
        "\"width\":%ld,\"height\":%ld,\"fragments\":%lld,\"wall_s\":%.6f,"
        "\"cpu_s\":%.6f,\"fragments_per_cpu_s\":%.0f}\n",
        way, count, w, h, fragments, s.wall, s.cpu, static_cast<double>(fragments) / s.cpu);
}

}  // namespace

int main(int argc, char** argv) {
    long count = 100000, width = 1000, height = 1000, repeat = 5;
    double tri_size = 12.0;
    for (int i = 1; i < argc; ++i) {
        auto value = [&](const char* flag) {
            if (i + 1 >= argc) usage((std::string(flag) + " needs a value").c_str());
            return argv[++i];
        };
        if (!std::strcmp(argv[i], "--count")) {
            count = parse_long(value("--count"), 1, 100'000'000, "--count");
        } else if (!std::strcmp(argv[i], "--repeat")) {
            repeat = parse_long(value("--repeat"), 1, 1000, "--repeat");
        } else if (!std::strcmp(argv[i], "--tri-size")) {
            tri_size = std::atof(value("--tri-size"));
            if (!(tri_size > 0 && tri_size < 1e7)) usage("--tri-size: out of range");
        } else if (!std::strcmp(argv[i], "--size")) {
            const char* s = value("--size");
            if (std::sscanf(s, "%ldx%ld", &width, &height) != 2 || width < 1 || height < 1 ||
                width > gfx::max_image_side || height > gfx::max_image_side)
                usage("--size: expected WIDTHxHEIGHT");
        } else {
            usage((std::string("unknown flag ") + argv[i]).c_str());
        }
    }
    const int w = static_cast<int>(width), h = static_cast<int>(height);
    const auto soup = scanline::make_soup(static_cast<int>(count), 2026, w, h, tri_size, true);
    // The same triangles in each one's own input form, made before any timing.
    std::vector<Tri> tris;
    std::vector<gfx::bench::GlVertex> corners;
    tris.reserve(soup.size());
    corners.reserve(3 * soup.size());
    for (const scanline::Triangle& t : soup) {
        Tri tri;
        int k = 0;
        for (const scanline::Vertex* v : {&t.a, &t.b, &t.c}) {
            tri[static_cast<std::size_t>(k++)] = Corner{v->position.x, v->position.y, v->color};
            corners.push_back({static_cast<float>(v->position.x), static_cast<float>(v->position.y),
                               0.0f, v->color.r, v->color.g, v->color.b, 1.0f});
        }
        tris.push_back(tri);
    }
    const gfx::Rgba8 background{0, 0, 0, 255};

    gfx::bench::GlPeer gl(w, h);
    gl.upload(corners);
    gl.draw({});  // compiles llvmpipe's shaders, outside the timing

    gfx::ImageRgba8 image(w, h);
    long long fragments = 0;
    gfx::bench::Seconds best_given, best_solution, best_gl;
    long long solution_fragments = 0;
    for (long r = 0; r < repeat; ++r) {
        const gfx::bench::Stopwatch given;
        image.fill(background);
        long long n = 0;
        for (const Tri& t : tris)
            gfx::rasterize(t[0], t[1], t[2], w, h, [&](int x, int y, const glm::vec3& c) {
                image.at(x, gfx::window_y_to_row(y, h)) = gfx::to_rgba8(glm::vec4(c, 1.0f));
                ++n;
            });
        best_given = gfx::bench::best(best_given, given.elapsed());
        fragments = n;

        best_gl = gfx::bench::best(best_gl, gl.draw({}));

        scanline::Canvas canvas(w, h, {0.0f, 0.0f, 0.0f});
        const gfx::bench::Stopwatch solution;
        for (const scanline::Triangle& t : soup) scanline::draw_triangle(canvas, t);
        best_solution = gfx::bench::best(best_solution, solution.elapsed());
        solution_fragments = canvas.total_writes();
    }
    print("gfx::rasterize", count, width, height, fragments, best_given);
    print("solution", count, width, height, solution_fragments, best_solution);
    print("llvmpipe", count, width, height, fragments, best_gl);
    std::printf(
        "{\"bench\":\"scanline.soup\",\"peer\":\"%s\",\"repeats\":%ld,"
        "\"speed_vs_llvmpipe_cpu\":%.3f,\"speed_vs_llvmpipe_wall\":%.3f,"
        "\"pixels_differing_from_llvmpipe\":%.5f}\n",
        gl.describe().c_str(), repeat, best_gl.cpu / best_given.cpu, best_gl.wall / best_given.wall,
        differing_share(image, gl.read_back()));
    return 0;
}
