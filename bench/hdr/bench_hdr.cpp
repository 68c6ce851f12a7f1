// bench-hdr: tone mapping with glow (the hdr lab's solution) of a 4096 x 2048
// float RGB image, against a plain copy of the same bytes, in one run, on one
// thread. The work is bound by memory bandwidth: the target is a ratio of at
// most 4 (issue 15).
//
//   bench-hdr [--width W] [--height H] [--runs R]
//
// The frame: glow (threshold 1, sigma 8, strength 0.05, on a 4x smaller
// buffer: add_glow), then the log-average luminance and Reinhard's operator
// (key 0.18) of the result: linear display values, as the lab's post scene
// computes them before the 8-bit encoding. The peer: std::memcpy of the
// input's bytes into a buffer of the same size (the bytes the frame reads and
// writes, on the same thread). Both run `runs` times, taking turns; each
// reports its median, the copy also its fastest and slowest run. Buffers are
// kept by the allocator between runs (mmap off), as a renderer's frame loop
// keeps its targets: neither side pays for fresh pages each run. add_glow and reinhard take the frame by
// value and work in place on it (std::move), as a frame loop would.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <ctime>
#include <vector>

#include "assets.h"
#include "hdr.h"

namespace {

// Wall time and this thread's CPU time. On a loaded machine (more runnable
// threads than cores) wall time counts the time the thread waited for a
// core, which a longer task suffers more often: the CPU-time ratio is the
// fairer one there; on an idle machine the two agree.
struct Clock {
    std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
    double cpu = cpu_ms();
    static double cpu_ms() {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
    }
    double wall_ms() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall).count();
    }
    double cpu_elapsed_ms() const { return cpu_ms() - cpu; }
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int parse(const char* text, const char* flag) {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (!end || *end != '\0' || v <= 0 || v > 16384) {
        std::fprintf(stderr, "bench-hdr: %s %s: expected a positive integer\n", flag, text);
        std::exit(2);
    }
    return static_cast<int>(v);
}

}  // namespace

int main(int argc, char** argv) {
    int width = 4096, height = 2048, runs = 11;
    for (int i = 1; i < argc; i += 2) {
        if (i + 1 >= argc) {
            std::fprintf(stderr, "bench-hdr: %s needs a value\n", argv[i]);
            return 2;
        }
        if (!std::strcmp(argv[i], "--width")) width = parse(argv[i + 1], argv[i]);
        else if (!std::strcmp(argv[i], "--height")) height = parse(argv[i + 1], argv[i]);
        else if (!std::strcmp(argv[i], "--runs")) runs = parse(argv[i + 1], argv[i]);
        else {
            std::fprintf(stderr, "bench-hdr: unknown flag %s\n", argv[i]);
            return 2;
        }
    }
    // Large buffers from the heap and kept there, not mapped and unmapped per
    // run: a renderer's frame loop reuses its targets, so neither the frame
    // nor the copy pays for fresh pages.
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    const hdr::ImageRgbF input = hdr::make_sky(width, height);
    const std::size_t bytes = input.pixels().size() * sizeof(hdr::RgbF);

    // The peer and the frame take turns, run by run: on a machine shared with
    // other work, both then see the same load (all copies first, then all
    // frames, let a change of load between the two halves move the ratio).
    // The frame a renderer hands to post-processing: a fresh copy of the
    // input each run, made before either clock starts. Each timed part then
    // follows a copy of the frame's size, whose written lines it may have to
    // evict: the peer after that fresh copy, the frame after the peer.
    std::vector<char> copy(bytes);
    hdr::ImageRgbF frame, display;
    std::vector<double> copy_wall, copy_cpu, glow_cpu, log_cpu, tone_cpu, frame_cpu, frame_wall;
    for (int r = 0; r < runs; ++r) {
        frame = input;
        const Clock peer;
        std::memcpy(copy.data(), input.pixels().data(), bytes);
        copy_cpu.push_back(peer.cpu_elapsed_ms());
        copy_wall.push_back(peer.wall_ms());

        const Clock c;
        hdr::ImageRgbF glowing = hdr::add_glow(std::move(frame), 1.0f, 8.0f, 0.05f, 4);
        const double glowed = c.cpu_elapsed_ms();
        const float log_average = hdr::log_average_luminance(glowing);
        const double logged = c.cpu_elapsed_ms();
        display = hdr::reinhard(std::move(glowing), 0.18f, INFINITY, log_average);
        frame_cpu.push_back(c.cpu_elapsed_ms());
        frame_wall.push_back(c.wall_ms());
        glow_cpu.push_back(glowed);
        log_cpu.push_back(logged - glowed);
        tone_cpu.push_back(frame_cpu.back() - logged);
    }
    // Use the results, so that nothing is optimised away.
    volatile float sink = display.pixels()[display.pixels().size() / 2].g + static_cast<float>(copy[bytes / 2]);
    (void)sink;
    const double copy_ms = median(copy_cpu);
    std::printf(
        "{\"bench\":\"hdr\",\"width\":%d,\"height\":%d,\"bytes\":%zu,\"runs\":%d,"
        "\"copy_cpu_ms\":%.3f,\"copy_cpu_min_ms\":%.3f,\"copy_cpu_max_ms\":%.3f,\"copy_gb_s\":%.2f,"
        "\"frame_cpu_ms\":%.3f,\"glow_cpu_ms\":%.3f,"
        "\"log_average_cpu_ms\":%.3f,\"reinhard_cpu_ms\":%.3f,\"ratio_cpu\":%.2f,\"copy_wall_ms\":%.3f,\"frame_wall_ms\":%.3f,"
        "\"ratio_wall\":%.2f}\n",
        width, height, bytes, runs, copy_ms, *std::min_element(copy_cpu.begin(), copy_cpu.end()),
        *std::max_element(copy_cpu.begin(), copy_cpu.end()), 2e-6 * static_cast<double>(bytes) / copy_ms, median(frame_cpu),
        median(glow_cpu), median(log_cpu), median(tone_cpu), median(frame_cpu) / copy_ms, median(copy_wall), median(frame_wall),
        median(frame_wall) / median(copy_wall));
    return 0;
}
