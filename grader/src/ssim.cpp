#include "ssim.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "convolve.h"

namespace gfx::grade {

ImageF luminance(const ImageRgbF& image) {
    ImageF out(image.width(), image.height());
    const auto& in = image.pixels();
    auto& y = out.pixels();
    for (std::size_t i = 0; i < in.size(); ++i)
        y[i] = 0.2126f * in[i].r + 0.7152f * in[i].g + 0.0722f * in[i].b;
    return out;
}

double ssim(const ImageF& x, const ImageF& y, const SsimOptions& options) {
    if (x.width() != y.width() || x.height() != y.height())
        throw std::invalid_argument("ssim: the two images differ in size");
    const int w = x.width();
    return detail::ssim_rows(
        w, x.height(),
        [&](int s, float* xr, float* yr) {
            std::copy(&x.at(0, s), &x.at(0, s) + w, xr);
            std::copy(&y.at(0, s), &y.at(0, s) + w, yr);
        },
        options);
}

double detail::ssim_rows(int w, int h, const SsimRows& source, const SsimOptions& options) {
    if (w == 0 || h == 0) return 1.0;
    SsimStream stream(w, h, options);
    std::vector<float> rows(2 * static_cast<std::size_t>(w));
    for (int s = 0; s < h; ++s) {
        source(s, rows.data(), rows.data() + w);
        stream.push(rows.data(), rows.data() + w);
    }
    return stream.mean();
}

// Only window positions wholly inside the image count, so the horizontal
// pass runs on the valid span of each row (no padding) and the vertical pass
// on the valid rows: the SSIM map is (w - 2r) x (h - 2r).
//
// A ring of the last 2r + 1 horizontally filtered rows of the five maps x, y,
// x^2, y^2, xy: each source row is filtered once, and the whole working set
// stays in cache. Double precision throughout: the variances are
// differences of nearly equal sums, and in float their rounding (~1e-7 of
// x^2) would show against C2 = 9e-4 in flat regions.
struct SsimStream::State {
    static constexpr int maps = 5;
    State(int width, int height, const SsimOptions& o)
        : w(width),
          h(height),
          r(std::min({o.radius, (w - 1) / 2, (h - 1) / 2})),
          taps(2 * r + 1),
          k(gaussian_kernel(o.sigma, r)),
          ow(w - 2 * r),
          oh(h - 2 * r),
          c1((o.k1 * o.data_range) * (o.k1 * o.data_range)),
          c2((o.k2 * o.data_range) * (o.k2 * o.data_range)),
          ring(static_cast<std::size_t>(maps * taps) * static_cast<std::size_t>(ow)),
          sources(static_cast<std::size_t>(maps * w)),
          vertical(static_cast<std::size_t>(maps * ow)),
          rows(static_cast<std::size_t>(taps)) {}
    double* ring_row(int map, int source_row) {
        const int slot = source_row % taps;
        return ring.data() + static_cast<std::size_t>(map * taps + slot) * static_cast<std::size_t>(ow);
    }
    int w, h, r, taps;
    Kernel1D k;
    int ow, oh;
    double c1, c2;
    std::vector<double> ring, sources, vertical;
    std::vector<const double*> rows;
    int pushed = 0;
    double sum = 0;
};

SsimStream::SsimStream(int width, int height, const SsimOptions& options) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("ssim: empty image");
    if (!(options.data_range > 0) || !(options.sigma > 0))
        throw std::invalid_argument("ssim: data range and sigma must be positive");
    s_ = std::make_unique<State>(width, height, options);
}

SsimStream::~SsimStream() = default;

void SsimStream::push(const float* xs, const float* ys) {
    State& st = *s_;
    if (st.pushed >= st.h) throw std::logic_error("ssim: more rows than the image has");
    const int s = st.pushed++;
    const int w = st.w, r = st.r, ow = st.ow;
    double* in[State::maps];
    for (int m = 0; m < State::maps; ++m) in[m] = st.sources.data() + static_cast<std::size_t>(m * w);
    for (int i = 0; i < w; ++i) {
        const double a = xs[i], b = ys[i];
        in[0][i] = a;
        in[1][i] = b;
        in[2][i] = a * a;
        in[3][i] = b * b;
        in[4][i] = a * b;
    }
    for (int m = 0; m < State::maps; ++m) filter_span(in[m] + r, st.ring_row(m, s), ow, st.k);
    if (s < 2 * r) return;

    const int top = s - 2 * r;  // first source row of this output row's window
    double* v[State::maps];
    for (int m = 0; m < State::maps; ++m) {
        for (int j = 0; j < st.taps; ++j) st.rows[static_cast<std::size_t>(j)] = st.ring_row(m, top + j);
        v[m] = st.vertical.data() + static_cast<std::size_t>(m * ow);
        filter_across(st.rows.data(), v[m], ow, st.k);
    }
    const double c1 = st.c1, c2 = st.c2;
    double row_sum = 0;
    for (int i = 0; i < ow; ++i) {
        const double mx = v[0][i], my = v[1][i];
        const double vx = v[2][i] - mx * mx;
        const double vy = v[3][i] - my * my;
        const double vxy = v[4][i] - mx * my;
        const double num = (2.0 * mx * my + c1) * (2.0 * vxy + c2);
        const double den = (mx * mx + my * my + c1) * (vx + vy + c2);
        row_sum += num / den;
    }
    st.sum += row_sum;
}

double SsimStream::mean() const {
    if (s_->pushed < s_->h) throw std::logic_error("ssim: not every row was pushed");
    return s_->sum / (static_cast<double>(s_->ow) * static_cast<double>(s_->oh));
}

}  // namespace gfx::grade
