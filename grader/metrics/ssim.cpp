#include "metrics/ssim.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "metrics/convolve.h"
#include "metrics/simd.h"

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

namespace {

// The five maps x, y, x^2, y^2, xy of one row, in double. (These loops are
// left to the compiler's vectoriser: the lane type V is unused, and only
// picks the path's target attributes.)
template <class V>
[[gnu::always_inline]] inline void moments_row_impl(const float* xs, const float* ys, int w,
                                                    double* const* in) {
    double* m0 = in[0];
    double* m1 = in[1];
    double* m2 = in[2];
    double* m3 = in[3];
    double* m4 = in[4];
    for (int i = 0; i < w; ++i) {
        const double a = xs[i], b = ys[i];
        m0[i] = a;
        m1[i] = b;
        m2[i] = a * a;
        m3[i] = b * b;
        m4[i] = a * b;
    }
}

// Wang et al.'s ratio at each window position of one row, from the filtered
// maps: the means, and the second moments from which the variances follow.
template <class V>
[[gnu::always_inline]] inline void ssim_row_impl(const double* const* v, int n, double c1,
                                                 double c2, double* out) {
    const double* ex = v[0];
    const double* ey = v[1];
    const double* exx = v[2];
    const double* eyy = v[3];
    const double* exy = v[4];
    for (int i = 0; i < n; ++i) {
        const double mx = ex[i], my = ey[i];
        const double vx = exx[i] - mx * mx;
        const double vy = eyy[i] - my * my;
        const double vxy = exy[i] - mx * my;
        const double num = (2.0 * mx * my + c1) * (2.0 * vxy + c2);
        const double den = (mx * mx + my * my + c1) * (vx + vy + c2);
        out[i] = num / den;
    }
}

GFX_METRICS_KERNEL(moments_row, void, (const float* xs, const float* ys, int w, double* const* in),
                   (xs, ys, w, in), simd::D8, simd::D4, simd::D1)
GFX_METRICS_KERNEL(ssim_row, void, (const double* const* v, int n, double c1, double c2, double* out),
                   (v, n, c1, c2, out), simd::D8, simd::D4, simd::D1)

}  // namespace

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
          ratio(static_cast<std::size_t>(ow)),
          rows(static_cast<std::size_t>(taps)) {}
    double* ring_row(int map, int source_row) {
        const int slot = source_row % taps;
        return ring.data() + static_cast<std::size_t>(map * taps + slot) * static_cast<std::size_t>(ow);
    }
    int w, h, r, taps;
    Kernel1D k;
    int ow, oh;
    double c1, c2;
    std::vector<double> ring, sources, vertical, ratio;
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
    moments_row(xs, ys, w, in);
    for (int m = 0; m < State::maps; ++m) filter_span(in[m] + r, st.ring_row(m, s), ow, st.k);
    if (s < 2 * r) return;

    const int top = s - 2 * r;  // first source row of this output row's window
    double* v[State::maps];
    for (int m = 0; m < State::maps; ++m) {
        for (int j = 0; j < st.taps; ++j) st.rows[static_cast<std::size_t>(j)] = st.ring_row(m, top + j);
        v[m] = st.vertical.data() + static_cast<std::size_t>(m * ow);
        filter_across(st.rows.data(), v[m], ow, st.k);
    }
    ssim_row(v, ow, st.c1, st.c2, st.ratio.data());
    // Four partial sums: one would wait on each add's latency.
    double part[4] = {0, 0, 0, 0};
    int i = 0;
    for (; i + 4 <= ow; i += 4)
        for (int k = 0; k < 4; ++k) part[k] += st.ratio[static_cast<std::size_t>(i + k)];
    for (; i < ow; ++i) part[0] += st.ratio[static_cast<std::size_t>(i)];
    st.sum += (part[0] + part[1]) + (part[2] + part[3]);
}

double SsimStream::mean() const {
    if (s_->pushed < s_->h) throw std::logic_error("ssim: not every row was pushed");
    return s_->sum / (static_cast<double>(s_->ow) * static_cast<double>(s_->oh));
}

}  // namespace gfx::grade
