// Formatting shared by the report writers (report_internal.h).
#include <fmt/format.h>

#include <cmath>

#include "report/report_internal.h"

namespace gfx::grade::detail {

std::string format_number(double v) { return fmt::format("{}", v); }

std::string format_psnr(double psnr) {
    if (std::isinf(psnr) && psnr > 0) return "inf";
    if (std::isnan(psnr)) return "nan";
    return fmt::format("{:.1f} dB", psnr);
}

std::string format_seconds(double s) {
    if (!std::isfinite(s)) return format_number(s);
    return fmt::format("{:.3f} s", s);
}

namespace {

// Four significant digits: enough for errors and shares, short in a table.
std::string short_number(double v) {
    if (!std::isfinite(v)) return format_number(v);
    return fmt::format("{:.4g}", v);
}

std::string channel_list(const std::vector<double>& values) {
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out += ", ";
        out += short_number(values[i]);
    }
    return out + "]";
}

}  // namespace

std::string case_details_text(const CaseResult& c) {
    std::string out;
    out += fmt::format("{}: {} ({} / {} points)\n", c.name, verdict_name(c.verdict),
                       format_number(c.points), format_number(c.max_points));
    if (!c.message.empty()) out += c.message + "\n";
    if (!c.description.empty()) out += c.description + "\n";
    if (!c.scene.empty()) out += "scene: " + c.scene + "\n";
    if (c.metrics) {
        const Metrics& m = *c.metrics;
        out += fmt::format("image: {}x{}\n", m.width, m.height);
        out += fmt::format("max error: {}, mean error: {}, over tolerance: {}% of pixels\n",
                           short_number(m.max_error), short_number(m.mean_error),
                           short_number(100.0 * m.fail_share));
        out += fmt::format("PSNR: {}, SSIM: {}, FLIP: mean {} (p50 {}, p95 {}, p99 {})\n",
                           format_psnr(m.psnr), short_number(m.ssim), short_number(m.flip_mean),
                           short_number(m.flip_p50), short_number(m.flip_p95),
                           short_number(m.flip_p99));
        if (m.nonfinite_pixels)
            out += fmt::format("NaN or Inf pixels in the output: {}\n", m.nonfinite_pixels);
        if (!m.worst.empty()) {
            out += "worst pixels (x, row from the top):\n";
            for (const WorstPixel& p : m.worst)
                out += fmt::format("  ({}, {}) error {}: student {}, reference {}\n", p.x, p.row,
                                   short_number(p.error), channel_list(p.student),
                                   channel_list(p.reference));
        }
    }
    out += "time: student " + format_seconds(c.student_seconds);
    if (c.reference_seconds > 0) {
        out += ", solution " + format_seconds(c.reference_seconds);
        out += fmt::format(" ({:.2f}x)", c.student_seconds / c.reference_seconds);
    }
    out += "\n";
    if (!c.todos.empty()) {
        out += "not implemented:";
        for (const std::string& t : c.todos) out += " " + t;
        out += "\n";
    }
    if (!c.student_image.empty()) out += "student image: " + c.student_image + "\n";
    if (!c.reference_image.empty()) out += "reference image: " + c.reference_image + "\n";
    if (!c.heatmap_image.empty()) out += "heat map: " + c.heatmap_image + "\n";
    return out;
}

double lab_points(const LabResult& lab) {
    double s = 0;
    for (const CaseResult& c : lab.cases) s += c.points;
    return s;
}

double lab_max_points(const LabResult& lab) {
    double s = 0;
    for (const CaseResult& c : lab.cases) s += c.max_points;
    return s;
}

}  // namespace gfx::grade::detail
