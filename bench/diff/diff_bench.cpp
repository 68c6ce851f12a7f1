// Times compare.h's metrics on a synthetic W x H pair (a smooth gradient with
// a disc, and the same with noise), best of N runs, one thread:
//   gfx-diff-bench [--cpu] [--narrow | --scalar] [--8bit] [--only NAME] [W H [N]]
// --cpu reports this thread's CPU time instead of wall time; --narrow keeps
// to the 8-float (AVX2) code on a CPU with AVX-512; --scalar runs the
// portable one-lane code (vector_path.h).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <glm/common.hpp>

#include "metrics/compare.h"
#include "metrics/convolve.h"
#include "metrics/flip.h"
#include "metrics/ssim.h"
#include "metrics/vector_path.h"

namespace {

// This thread's CPU time: on a shared machine, wall time also counts the
// time other processes held the core.
double thread_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

bool use_cpu_time = false;

double best_ms(int runs, const std::function<void()>& f) {
    double best = 1e300;
    for (int i = 0; i < runs; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = thread_ms();
        f();
        const double c1 = thread_ms();
        const auto t1 = std::chrono::steady_clock::now();
        const double wall = std::chrono::duration<double, std::milli>(t1 - t0).count();
        best = std::min(best, use_cpu_time ? c1 - c0 : wall);
    }
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "--cpu") == 0) {
        use_cpu_time = true;
        --argc;
        ++argv;
    }
    if (argc > 1 && std::strcmp(argv[1], "--narrow") == 0) {
        gfx::grade::detail::widest_path = gfx::grade::VectorPath::narrow;
        --argc;
        ++argv;
    } else if (argc > 1 && std::strcmp(argv[1], "--scalar") == 0) {
        gfx::grade::detail::widest_path = gfx::grade::VectorPath::scalar;
        --argc;
        ++argv;
    }
    // --8bit: both images rounded to q / 255, as 8-bit PNGs read back.
    bool eight_bit = false;
    if (argc > 1 && std::strcmp(argv[1], "--8bit") == 0) {
        eight_bit = true;
        --argc;
        ++argv;
    }
    // --only NAME: run just that part (errors, ssim, flip, all, hdr), for perf stat.
    const char* only = nullptr;
    if (argc > 2 && std::strcmp(argv[1], "--only") == 0) {
        only = argv[2];
        argc -= 2;
        argv += 2;
    }
    auto want = [only](const char* name) { return !only || std::strcmp(only, name) == 0; };
    const int w = argc > 2 ? std::atoi(argv[1]) : 1024;
    const int h = argc > 2 ? std::atoi(argv[2]) : 1024;
    const int runs = argc > 3 ? std::atoi(argv[3]) : 5;
    gfx::ImageRgbF a(w, h), b(w, h);
    std::uint32_t state = 12345u;
    auto noise = [&state] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float u = static_cast<float>(x) / static_cast<float>(w);
            const float v = static_cast<float>(y) / static_cast<float>(h);
            const bool disc = (u - 0.5f) * (u - 0.5f) + (v - 0.5f) * (v - 0.5f) < 0.1f;
            a.at(x, y) = disc ? gfx::RgbF(0.9f, 0.3f, 0.2f) : gfx::RgbF(u, v, 0.5f * (u + v));
            const gfx::RgbF n(noise(), noise(), noise());
            b.at(x, y) = glm::clamp(a.at(x, y) + 0.04f * (n - 0.5f), 0.0f, 1.0f);
        }

    if (eight_bit)
        for (auto* img : {&a, &b})
            for (auto& p : img->pixels())
                for (int c = 0; c < 3; ++c) p[c] = gfx::from_unorm8(gfx::to_unorm8(p[c]));
    gfx::grade::CompareOptions all;
    gfx::grade::CompareOptions psnr_only;
    psnr_only.compute_flip = false;
    psnr_only.compute_ssim = false;
    const auto ya = gfx::grade::luminance(a);
    const auto yb = gfx::grade::luminance(b);
    double sink = 0;
    std::printf("%dx%d, best of %d, one thread, %s time, %s code:\n", w, h, runs,
                use_cpu_time ? "CPU" : "wall",
                gfx::grade::vector_path_name(gfx::grade::vector_path()));
    if (want("errors"))
        std::printf("  errors+PSNR+worst  %8.2f ms\n", best_ms(runs, [&] {
                        sink += gfx::grade::compare_images(b, a, psnr_only).psnr;
                    }));
    if (want("ssim"))
        std::printf("  SSIM (on luma)     %8.2f ms\n",
                    best_ms(runs, [&] { sink += gfx::grade::ssim(yb, ya); }));
    if (want("flip"))
        std::printf("  LDR-FLIP map       %8.2f ms\n",
                    best_ms(runs, [&] { sink += gfx::grade::flip_ldr(b, a).pixels()[0]; }));
    if (want("all"))
        std::printf(
            "  compare_images     %8.2f ms   (errors, PSNR, SSIM, FLIP and percentiles)\n",
            best_ms(runs, [&] { sink += gfx::grade::compare_images(b, a, all).flip_mean; }));
    if (want("hdr")) {
        gfx::ImageRgbF ha = a, hb = b;
        for (auto* img : {&ha, &hb})
            for (auto& p : img->pixels()) p = p * p * 8.0f;
        gfx::grade::CompareOptions hdr;
        hdr.hdr = true;
        const auto range = gfx::grade::flip_exposure_range(ha, gfx::grade::ToneMapper::aces);
        const double t_hdr = best_ms(std::max(1, runs / 2), [&] {
            sink += gfx::grade::compare_images(hb, ha, hdr).flip_mean;
        });
        std::printf("  HDR compare_images %8.2f ms   (%d exposures, %.2f to %.2f stops)\n", t_hdr,
                    range.count, range.start, range.stop);
    }
    return sink == 12345.678 ? 1 : 0;
}
