// Given code of the pipeline lab: the --sweep tables (sweep.h).
#include "sweep.h"

#include <time.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scenes.h"

namespace pipeline {

gfx::ImageRgbF to_float_image(const gfx::ImageRgba8& img) {
    gfx::ImageRgbF out(img.width(), img.height());
    for (std::size_t i = 0; i < img.pixels().size(); ++i) {
        const gfx::Rgba8 p = img.pixels()[i];
        out.pixels()[i] = {gfx::from_unorm8(p.r), gfx::from_unorm8(p.g), gfx::from_unorm8(p.b)};
    }
    return out;
}

namespace {

// The mean of each k x k block: the supersampled reference down to the frame.
gfx::ImageRgbF box_down(const gfx::ImageRgbF& big, int k) {
    gfx::ImageRgbF out(big.width() / k, big.height() / k);
    for (int row = 0; row < out.height(); ++row)
        for (int x = 0; x < out.width(); ++x) {
            glm::vec3 sum(0.0f);
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i) sum += big.at(k * x + i, k * row + j);
            out.at(x, row) = sum / static_cast<float>(k * k);
        }
    return out;
}

// Median CPU time of this thread over `runs` frames, in milliseconds: the
// renderer is single-threaded, and on a busy machine its CPU time is steadier
// than the wall time (on an idle one they agree).
template <class F>
double median_cpu_ms(F&& work, int runs) {
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        timespec a{}, b{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
        work();
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
        ms.push_back(1e3 * static_cast<double>(b.tv_sec - a.tv_sec) + 1e-6 * static_cast<double>(b.tv_nsec - a.tv_nsec));
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

struct Measured {
    gfx::ImageRgbF image;
    double ms = 0.0;
};

Measured render(const std::string& scene, const gfx::Params& params, int w, int h, int runs) {
    const SceneSetup setup = build_scene(scene, params, w, h);
    SoftwareRenderer r(setup, w, h);
    Measured m;
    m.ms = median_cpu_ms([&] { r.draw(); }, runs);
    m.image = to_float_image(r.draw());
    return m;
}

}  // namespace

gfx::SweepTable run_sweep(const gfx::LabApp::SweepRequest& request) {
    const int w = request.request.width > 0 ? request.request.width : 320;
    const int h = request.request.height > 0 ? request.request.height : 240;

    // (a) Shading against tessellation.
    gfx::SweepTable shading;
    shading.title = "pipeline: the Balls, per-vertex vs per-fragment shading against tessellation";
    shading.error_name = "RMS error against per-fragment at 2048 segments";
    auto balls = [&](const char* mode, int segments, int runs) {
        gfx::Params p;
        p.set("shading", mode);
        p.set("segments", std::to_string(segments));
        return render("balls", p, w, h, runs);
    };
    const gfx::ImageRgbF reference = balls("phong", 2048, 1).image;
    for (const char* mode : {"smooth", "phong"})
        for (int segments = 8; segments <= 2048; segments *= 2) {
            const Measured m = balls(mode, segments, segments >= 512 ? 1 : 3);
            shading.rows.push_back({std::string(mode == std::string("smooth") ? "per-vertex (smooth)"
                                                                              : "per-fragment (phong)"),
                                    "segments=" + std::to_string(segments), static_cast<double>(segments),
                                    gfx::rms_error(m.image, reference), m.ms});
        }

    // (b) Filtering against texture frequency on the receding plane.
    gfx::SweepTable filtering;
    filtering.title = "pipeline: the receding plane, texture filters against a 16x supersampled reference";
    filtering.error_name = "RMS error against 4x4 supersampled bilinear";
    for (int scale = 5; scale <= 80; scale *= 2) {
        gfx::Params ref;
        ref.set("shading", "textured");
        ref.set("filter", "bilinear");
        ref.set("uv_scale", std::to_string(scale));
        const gfx::ImageRgbF truth = box_down(render("plane", ref, 4 * w, 4 * h, 1).image, 4);
        for (const char* filter : {"nearest", "bilinear", "trilinear"}) {
            gfx::Params p = ref;
            p.set("filter", filter);
            const Measured m = render("plane", p, w, h, 3);
            filtering.rows.push_back({filter, "uv_scale=" + std::to_string(scale), static_cast<double>(scale),
                                      gfx::rms_error(m.image, truth), m.ms});
        }
    }
    gfx::write_sweep(request.dir / "filtering", filtering);
    return shading;
}

}  // namespace pipeline
