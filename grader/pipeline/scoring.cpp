// From a student image and its reference to a verdict and points, by the
// case's tolerances in lab.toml (gfx/manifest.h):
//   passed   no NaN/Inf pixel, alpha as the reference's (within
//            `tolerance`), every pixel within hard_max, the share of
//            pixels over `tolerance` at most max_fail_share, and PSNR, SSIM
//            and FLIP within their limits where the manifest sets them;
//   wrong    otherwise. With `partial = true` a wrong image still earns
//            points x (share of pixels within tolerance), unless a pixel is
//            NaN/Inf, its alpha off or over hard_max.
// Pixels are named in window coordinates, (x, y) with y up as the handouts
// write them, and their image row (from the top) in brackets once.
#include <fmt/format.h>

#include <cmath>

#include "metrics/compare.h"
#include "metrics/error_map.h"
#include "pipeline/grade.h"
#include "report/report.h"

namespace gfx::grade {
namespace fs = std::filesystem;

GradedImage load_graded_image(const fs::path& path) {
    GradedImage image;
    image.rgb = load_float_image(path, &image.alpha);
    return image;
}

namespace {

// An image for looking at: LDR as it is, HDR through Reinhard and sRGB.
ImageRgba8 viewable(const ImageRgbF& img, bool hdr) {
    ImageRgba8 out(img.width(), img.height());
    const auto v = [hdr](float c) {
        if (!std::isfinite(c)) return c > 0 ? 1.0f : 0.0f;
        return hdr ? (c > 0 ? srgb_encode(c / (1.0f + c)) : 0.0f) : c;
    };
    for (std::size_t i = 0; i < img.pixels().size(); ++i) {
        const RgbF& p = img.pixels()[i];
        out.pixels()[i] = {to_unorm8(v(p.r)), to_unorm8(v(p.g)), to_unorm8(v(p.b)), 255};
    }
    return out;
}

// The maps of the case folder: heatmap.png, the error over the tolerance
// (error_map.h); zoom.png, its worst region beside the two images; flip.png.
void write_maps(const Comparison& cmp, const ImageRgbF& student, const ImageRgbF& reference, bool hdr,
                double tolerance, const fs::path& case_dir, const std::string& rel, CaseResult& out) {
    const Metrics& m = cmp.metrics;
    const ImageRgba8 map = error_map_image(cmp.error_map, tolerance, m.max_error);
    save_png(case_dir / "heatmap.png", enlarge_nearest(map, enlarge_factor(map.width(), map.height())));
    out.heatmap_image = rel + "heatmap.png";
    if (!cmp.flip_map.empty()) {
        const ImageRgba8 flip = heat_map(cmp.flip_map, 1.0f);
        save_png(case_dir / "flip.png", enlarge_nearest(flip, enlarge_factor(flip.width(), flip.height())));
        out.flip_image = rel + "flip.png";
    }
    // A zoom where the whole image is more than the region it shows.
    const PixelRegion region = worst_region(cmp.error_map, tolerance, 16);
    if (region.width == 0 || (region.width == m.width && region.height == m.height)) return;
    const int factor = std::max(4, 192 / std::max(region.width, region.height));
    save_png(case_dir / "zoom.png",
             zoom_strip(viewable(student, hdr), viewable(reference, hdr), map, region, factor));
    out.zoom_image = rel + "zoom.png";
    out.zoom_region = describe_region(region, m.height);
}

// "12 pixels: 10 missing, 2 extra": the kinds of the pixels over the tolerance.
std::string pixel_kinds(const Metrics& m) {
    std::string out;
    const auto add = [&](std::size_t n, const char* what) {
        if (n > 0) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", n, what);
    };
    add(m.missing_pixels, "missing (background where the reference draws)");
    add(m.extra_pixels, "extra (drawn where the reference has background)");
    add(m.wrong_value_pixels, "of a wrong value");
    return out;
}

}  // namespace

std::string window_pixel(int x, int row, int height) {
    return fmt::format("({}, {}) [row {}]", x, height - 1 - row, row);
}

namespace {

CompareOptions compare_options(const CaseSpec& spec, const GradedImage& student, const GradedImage& reference) {
    CompareOptions options;
    options.hdr = spec.format != "png";
    options.tolerance = spec.tolerance.tolerance;
    options.student_alpha = student.alpha;
    options.reference_alpha = reference.alpha;
    return options;
}

// Why an image with the metrics `m` fails the tolerances `t` (none: it passes).
std::vector<std::string> failing_reasons(const Tolerance& t, const Metrics& m) {
    std::vector<std::string> reasons;
    if (m.nonfinite_pixels > 0) reasons.push_back(fmt::format("{} pixel(s) are NaN or Inf", m.nonfinite_pixels));
    if (m.alpha_pixels > 0)
        reasons.push_back(fmt::format("alpha differs from the reference's at {} pixel(s)", m.alpha_pixels));
    if (m.max_error > t.hard_max) reasons.push_back(fmt::format("max error {:.3g} over the hard limit {:.3g}", m.max_error, t.hard_max));
    if (m.fail_share > t.max_fail_share) {
        const std::string kinds = pixel_kinds(m);
        reasons.push_back(fmt::format("{} pixels ({:.2f}%) are off by more than {:.3g} (allowed: {:.2f}%){}{}",
                                      m.failing_pixels, 100 * m.fail_share, t.tolerance, 100 * t.max_fail_share,
                                      kinds.empty() ? "" : ": ", kinds));
    }
    if (t.min_psnr && !(m.psnr >= *t.min_psnr)) reasons.push_back(fmt::format("PSNR {:.2f} dB under {:.2f}", m.psnr, *t.min_psnr));
    if (t.min_ssim && !(m.ssim >= *t.min_ssim)) reasons.push_back(fmt::format("SSIM {:.4f} under {:.4f}", m.ssim, *t.min_ssim));
    if (t.max_flip_mean && !(m.flip_mean <= *t.max_flip_mean))
        reasons.push_back(fmt::format("mean FLIP {:.4f} over {:.4f}", m.flip_mean, *t.max_flip_mean));
    return reasons;
}

}  // namespace

bool image_passes(const CaseSpec& spec, const GradedImage& image, const GradedImage& reference) {
    if (image.rgb.width() != reference.rgb.width() || image.rgb.height() != reference.rgb.height()) return false;
    CompareOptions options = compare_options(spec, image, reference);
    options.keep_error_map = options.keep_flip_map = false;  // the verdict alone
    options.compute_flip = spec.tolerance.max_flip_mean.has_value();
    options.compute_ssim = spec.tolerance.min_ssim.has_value();
    const Comparison cmp = compare(image.rgb, reference.rgb, options);
    return failing_reasons(spec.tolerance, cmp.metrics).empty();
}

void score_case(const CaseSpec& spec, const GradedImage& student, const GradedImage& reference,
                const fs::path& case_dir, const std::string& rel, CaseResult& out) {
    CompareOptions options = compare_options(spec, student, reference);
    options.keep_error_map = true;  // the graded quantity, the first map
    Comparison cmp = compare(student.rgb, reference.rgb, options);
    if (!options.hdr) classify_wrong_pixels(student.rgb, reference.rgb, cmp.error_map, options.tolerance, cmp.metrics);
    const Metrics& m = cmp.metrics;
    out.metrics = m;
    out.tolerance = options.tolerance;
    write_maps(cmp, student.rgb, reference.rgb, options.hdr, options.tolerance, case_dir, rel, out);

    const Tolerance& t = spec.tolerance;
    const std::vector<std::string> reasons = failing_reasons(t, m);
    if (reasons.empty()) {
        out.verdict = Verdict::passed;
        out.points = spec.points;
        out.message = "ok";
        return;
    }
    out.verdict = Verdict::wrong;
    std::string msg;
    for (const std::string& r : reasons) msg += (msg.empty() ? "" : "; ") + r;
    if (!m.worst.empty() && m.nonfinite_pixels == 0)
        msg += fmt::format("; worst pixel {}: off by {:.3g}", window_pixel(m.worst[0].x, m.worst[0].row, m.height),
                           m.worst[0].error);
    out.message = msg;
    out.points = 0;
    if (spec.partial && m.nonfinite_pixels == 0 && m.alpha_pixels == 0 && m.max_error <= t.hard_max)
        out.points = spec.points * std::clamp(1.0 - m.fail_share, 0.0, 1.0);
}

}  // namespace gfx::grade
