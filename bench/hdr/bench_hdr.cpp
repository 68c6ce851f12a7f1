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
// input's bytes into a buffer of the same size. Both run `runs` times; each
// reports its median. Buffers are kept by the allocator between runs
// (M_MMAP_THRESHOLD raised), as a renderer's frame loop keeps its targets:
// neither side pays for fresh pages each run.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "assets.h"
#include "hdr.h"

namespace {

double median_ms(const std::function<void()>& work, int runs) {
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        work();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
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
    int width = 4096, height = 2048, runs = 7;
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
    mallopt(M_MMAP_THRESHOLD, 1 << 30);  // large buffers reused, not unmapped
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    const hdr::ImageRgbF input = hdr::make_sky(width, height);
    const std::size_t bytes = input.pixels().size() * sizeof(hdr::RgbF);

    std::vector<char> copy(bytes);
    const double copy_ms = median_ms([&] { std::memcpy(copy.data(), input.pixels().data(), bytes); }, runs);

    hdr::ImageRgbF display;
    double glow_ms = 0, tone_ms = 0;
    const double frame_ms = median_ms(
        [&] {
            const auto t0 = std::chrono::steady_clock::now();
            hdr::ImageRgbF glowing = hdr::add_glow(input, 1.0f, 8.0f, 0.05f, 4);
            const auto t1 = std::chrono::steady_clock::now();
            display = hdr::reinhard(glowing, 0.18f, INFINITY, hdr::log_average_luminance(glowing));
            const auto t2 = std::chrono::steady_clock::now();
            glow_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
            tone_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
        },
        runs);
    // Use the results, so that nothing is optimised away.
    volatile float sink = display.pixels()[display.pixels().size() / 2].g + static_cast<float>(copy[bytes / 2]);
    (void)sink;
    std::printf(
        "{\"bench\":\"hdr\",\"width\":%d,\"height\":%d,\"bytes\":%zu,\"runs\":%d,\"copy_ms\":%.3f,"
        "\"copy_gb_s\":%.2f,\"frame_ms\":%.3f,\"glow_ms\":%.3f,\"tone_map_ms\":%.3f,\"ratio\":%.2f}\n",
        width, height, bytes, runs, copy_ms, 2e-6 * static_cast<double>(bytes) / copy_ms, frame_ms, glow_ms,
        tone_ms, frame_ms / copy_ms);
    return 0;
}
