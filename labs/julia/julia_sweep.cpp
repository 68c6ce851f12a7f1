#include "julia_sweep.h"

#include <iostream>
#include <string>

#include "cpu_render.h"
#include "gpu.h"
#include "scenes.h"

namespace julia {
namespace {

gfx::ImageRgbF to_float(const gfx::ImageRgba8& image) {
    gfx::ImageRgbF out(image.width(), image.height());
    for (std::size_t i = 0; i < image.pixels().size(); ++i) {
        const gfx::Rgba8& p = image.pixels()[i];
        out.pixels()[i] = {gfx::from_unorm8(p.r), gfx::from_unorm8(p.g), gfx::from_unorm8(p.b)};
    }
    return out;
}

std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace

gfx::SweepTable sweep(const gfx::LabApp::SweepRequest& request) {
    gfx::RenderRequest r = request.request;
    if (r.width == 0) {
        r.width = 160;
        r.height = 120;
    }
    FrameSettings base = frame_settings(r);
    base.use_volume = false;
    (void)r.params.get_string("device", "");  // every row runs on both devices

    FrameSettings reference = base;
    reference.fractal.iterations = 32;
    reference.render.march = {0.5f, 1e-5f, 4000};
    const gfx::ImageRgbF ref = to_float(CpuRenderer().render(reference));

    struct Setting {
        std::string series, label;
        double value;
        FrameSettings frame;
    };
    std::vector<Setting> ladder;
    for (int it : {4, 6, 8, 10, 14, 20, 32}) {
        FrameSettings s = base;
        s.fractal.iterations = it;
        ladder.push_back({"direct, iterations", "iterations=" + std::to_string(it), double(it), s});
    }
    for (float a : {1.0f, 0.9f, 0.75f, 0.5f}) {
        FrameSettings s = base;
        s.render.march.step_factor = a;
        ladder.push_back({"direct, step a", "a=" + short_number(a), a, s});
    }
    for (float e : {1e-2f, 3e-3f, 1e-3f, 3e-4f, 1e-4f}) {
        FrameSettings s = base;
        s.render.march.epsilon = e;
        ladder.push_back({"direct, epsilon", "eps=" + short_number(e), e, s});
    }
    for (int n : {32, 64, 128, 256}) {
        FrameSettings s = base;
        s.use_volume = true;
        s.grid = {n, n, n};
        s.render.normal_step = 0.5f * 2.0f * box_half / static_cast<float>(n - 1);
        ladder.push_back({"volume, resolution", "volume=" + std::to_string(n), double(n), s});
    }

    gfx::SweepTable table;
    table.title = "julia: error against time (" + std::to_string(r.width) + "x" + std::to_string(r.height) + ")";
    table.error_name = "RMS error against the converged image";
    for (const Setting& s : ladder) {
        gfx::ImageRgba8 image;
        // A fresh renderer per row: the volume build is part of the time.
        double ms = gfx::median_time_ms([&] { image = CpuRenderer().render(s.frame); }, 1);
        table.rows.push_back({"cpu " + s.series, s.label, s.value, gfx::rms_error(to_float(image), ref), ms});
    }
    std::string why;
    if (gpu_available(&why)) {
        GpuRenderer gpu;
        for (Setting s : ladder) {
            gfx::ImageRgba8 image = gpu.render_to_image(s.frame);  // warm-up, and the image
            float best = 1e30f;
            for (int run = 0; run < 5; ++run) {
                // Another layout and back forces the volume to be built again.
                FrameSettings other = s.frame;
                other.grid.nx += 1;
                if (s.frame.use_volume) gpu.render_to_image(other);
                gpu.render_to_image(s.frame);
                float ms = gpu.render_ms() + (s.frame.use_volume ? gpu.volume_ms() : 0.0f);
                best = std::min(best, ms);
            }
            table.rows.push_back({"gpu " + s.series, s.label, s.value, gfx::rms_error(to_float(image), ref), best});
        }
    } else {
        std::cerr << "note: --sweep: no GPU rows: " << why << "\n";
    }
    return table;
}

}  // namespace julia
