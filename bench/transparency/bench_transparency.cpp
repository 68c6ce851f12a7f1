// bench-transparency: triangles and fragments per second of the transparency
// lab's soup scene (3000 large translucent triangles at 1000x1000) for each
// way of compositing (the given code with the solution's functions), and of
// llvmpipe on one thread blending the same triangles in the same order from a
// static vertex buffer (src alpha, one minus src alpha: "over" onto the opaque
// background), best of several runs taken in turns.
//
//   bench-transparency [--count N] [--size S] [--runs R] [--seed K] [--passes P]
//
// Prints one JSON line per mode, llvmpipe's, then the ratio llvmpipe seconds /
// unsorted seconds (the given rasterizer and composite_in_order against the
// same blending in llvmpipe). `fragments` are the fragments the scene
// produces (pixel centres covered, summed over triangles); depth peeling walks
// them once per pass, so it also reports `passes` and `fragment_visits`, and
// its fragments_per_s counts visits.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "composite.h"
#include "gl_peer.h"
#include "raster.h"
#include "scenes.h"

namespace {

long long parse(const char* text, const char* flag) {
    char* end = nullptr;
    const long long v = std::strtoll(text, &end, 10);
    if (!end || *end != '\0' || v <= 0) {
        std::fprintf(stderr, "bench-transparency: %s %s: expected a positive integer\n", flag,
                     text);
        std::exit(2);
    }
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    long long count = 3000, size = 1000, runs = 3, seed = 1, passes = 64;
    for (int i = 1; i < argc; ++i) {
        const char* flag = argv[i];
        if (i + 1 >= argc) {
            std::fprintf(stderr, "bench-transparency: %s needs a value\n", flag);
            return 2;
        }
        const char* value = argv[++i];
        if (!std::strcmp(flag, "--count"))
            count = std::min(parse(value, flag), 10000000LL);
        else if (!std::strcmp(flag, "--size"))
            size = std::min(parse(value, flag), 16384LL);
        else if (!std::strcmp(flag, "--runs"))
            runs = parse(value, flag);
        else if (!std::strcmp(flag, "--seed"))
            seed = parse(value, flag);
        else if (!std::strcmp(flag, "--passes"))
            passes = std::min(parse(value, flag), 4096LL);
        else {
            std::fprintf(stderr, "bench-transparency: unknown flag %s\n", flag);
            return 2;
        }
    }
    const int side = static_cast<int>(size);
    const auto tris = transparency::triangle_soup(side, side, static_cast<int>(count),
                                                  static_cast<unsigned>(seed));
    long long fragments = 0;
    for (const transparency::Triangle& t : tris)
        transparency::for_each_fragment(t, side, side,
                                        [&](const transparency::Fragment&) { ++fragments; });

    std::vector<gfx::bench::GlVertex> corners;
    corners.reserve(3 * tris.size());
    for (const transparency::Triangle& t : tris)
        for (const transparency::Vertex& v : t.v)
            corners.push_back({v.position.x, v.position.y, -2.0f * v.position.z - 1.0f, v.rgba.r,
                               v.rgba.g, v.rgba.b, v.rgba.a});
    gfx::bench::GlPeer gl(side, side);
    gl.upload(corners);
    gfx::bench::GlState blend;
    blend.blend = true;
    gl.draw(blend);  // compiles llvmpipe's shaders, outside the timing

    using transparency::Mode;
    const std::pair<const char*, Mode> modes[] = {{"unsorted", Mode::unsorted},
                                                  {"sorted", Mode::sorted},
                                                  {"peel", Mode::peel},
                                                  {"wboit", Mode::wboit}};
    gfx::bench::Seconds best_gl, best_unsorted;
    for (const auto& [name, mode] : modes) {
        gfx::bench::Seconds best;
        int layers = 0;
        for (long long r = 0; r < runs; ++r) {
            transparency::Framebuffer fb(side, side);
            const gfx::bench::Stopwatch watch;
            if (mode == Mode::peel) {
                layers = transparency::depth_peel(tris, fb, static_cast<int>(passes));
            } else {
                transparency::draw(tris, fb, mode, static_cast<int>(passes));
            }
            best = gfx::bench::best(best, watch.elapsed());
            if (mode == Mode::unsorted) best_gl = gfx::bench::best(best_gl, gl.draw(blend));
        }
        if (mode == Mode::unsorted) best_unsorted = best;
        // Peeling walks every fragment in each pass, plus the pass that finds
        // none (skipped when the cap stops it first).
        const long long walks = mode == Mode::peel ? std::min<long long>(layers + 1, passes) : 1;
        const long long visits = fragments * walks;
        std::printf(
            "{\"bench\":\"transparency\",\"mode\":\"%s\",\"size\":%lld,\"triangles\":%lld,"
            "\"fragments\":%lld,\"passes\":%lld,\"fragment_visits\":%lld,\"wall_s\":%.4f,"
            "\"cpu_s\":%.4f,\"fragments_per_cpu_s\":%.0f}\n",
            name, size, count, fragments, walks, visits, best.wall, best.cpu,
            static_cast<double>(visits) / best.cpu);
    }
    std::printf(
        "{\"bench\":\"transparency\",\"mode\":\"llvmpipe\",\"size\":%lld,"
        "\"triangles\":%lld,\"fragments\":%lld,\"wall_s\":%.4f,\"cpu_s\":%.4f,"
        "\"fragments_per_cpu_s\":%.0f}\n",
        size, count, fragments, best_gl.wall, best_gl.cpu,
        static_cast<double>(fragments) / best_gl.cpu);
    // The same picture? llvmpipe blends in 8 bits, the lab in float: a few
    // levels apart where many layers overlap.
    transparency::Framebuffer fb(side, side);
    transparency::draw(tris, fb, Mode::unsorted, static_cast<int>(passes));
    const gfx::ImageRgba8 ours = fb.to_image(), theirs = gl.read_back();
    std::size_t differing = 0;
    for (std::size_t i = 0; i < ours.pixels().size(); ++i) {
        const gfx::Rgba8 p = ours.pixels()[i], q = theirs.pixels()[i];
        differing += std::abs(p.r - q.r) > 4 || std::abs(p.g - q.g) > 4 || std::abs(p.b - q.b) > 4;
    }
    std::printf(
        "{\"bench\":\"transparency\",\"peer\":\"%s\",\"runs\":%lld,"
        "\"speed_vs_llvmpipe_cpu\":%.3f,\"speed_vs_llvmpipe_wall\":%.3f,"
        "\"pixels_differing_from_llvmpipe\":%.5f}\n",
        gl.describe().c_str(), runs, best_gl.cpu / best_unsorted.cpu,
        best_gl.wall / best_unsorted.wall,
        static_cast<double>(differing) / static_cast<double>(ours.pixels().size()));
    return 0;
}
