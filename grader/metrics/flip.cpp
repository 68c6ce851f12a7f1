#include "metrics/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "metrics/convolve.h"
#include "metrics/simd.h"

namespace gfx::grade {

double pixels_per_degree(double distance_m, double width_m, double resolution_px) {
    return distance_m * (resolution_px / width_m) * (std::numbers::pi / 180.0);
}

double default_pixels_per_degree() { return pixels_per_degree(0.7, 0.7, 3840.0); }

const char* tone_mapper_name(ToneMapper t) {
    switch (t) {
        case ToneMapper::aces:
            return "aces";
        case ToneMapper::hable:
            return "hable";
        case ToneMapper::reinhard:
            return "reinhard";
    }
    return "unknown";
}

namespace {

constexpr double pi = std::numbers::pi;

// FLIP's parameters (the HPG 2020 paper, sections 3 and 4).
constexpr double q_c = 0.7;
constexpr double p_c = 0.4;
constexpr double p_t = 0.95;
constexpr double q_f = 0.5;
constexpr double feature_width_deg = 0.082;  // w: peak-to-trough of the edge detector
struct Csf {
    double a1, b1, a2, b2;
};
constexpr Csf csf_achromatic{1.0, 0.0047, 0.0, 1e-5};
constexpr Csf csf_red_green{1.0, 0.0053, 0.0, 1e-5};
constexpr Csf csf_blue_yellow{34.1, 0.04, 13.5, 0.025};

// Linear sRGB to CIE XYZ, derived from the sRGB primaries and the D65 white
// point (IEC 61966-2-1) in exact rational form; rows give X, Y, Z.
constexpr double rgb_to_xyz[3][3] = {
    {10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
    {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
    {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0}};

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 inverse(const Mat3& m) {
    const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    Mat3 r;
    r[0] = {c00 / det, (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det};
    r[1] = {c01 / det, (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det};
    r[2] = {c02 / det, (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det};
    return r;
}

// Linear RGB <-> XYZ divided by the white point (Xn, Yn, Zn) = XYZ(1, 1, 1),
// the normalised coordinates that both YCxCz and CIELAB start from. Rows of
// to_n sum to 1, so white maps to (1, 1, 1).
struct ColourMatrices {
    float to_n[3][3];
    float from_n[3][3];
};

const ColourMatrices& colour_matrices() {
    static const ColourMatrices m = [] {
        Mat3 to{};
        for (int i = 0; i < 3; ++i) {
            const double white = rgb_to_xyz[i][0] + rgb_to_xyz[i][1] + rgb_to_xyz[i][2];
            for (int j = 0; j < 3; ++j) to[i][j] = rgb_to_xyz[i][j] / white;
        }
        const Mat3 from = inverse(to);
        ColourMatrices out{};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                out.to_n[i][j] = static_cast<float>(to[i][j]);
                out.from_n[i][j] = static_cast<float>(from[i][j]);
            }
        return out;
    }();
    return m;
}

// Tone curves as rational polynomials (k0 x^2 + k1 x + k2) / (k3 x^2 + k4 x + k5).
std::array<double, 6> tone_coefficients(ToneMapper t) {
    switch (t) {
        case ToneMapper::reinhard:
            return {0.0, 1.0, 0.0, 0.0, 1.0, 1.0};  // x / (1 + x)
        case ToneMapper::hable: {
            // Hable's filmic curve, (x (A x + C B) + D E) / (x (A x + B) + D F) - E / F
            // over one denominator, with white point W = 11.2 scaled to 1 and an
            // exposure bias of 2 folded into the coefficients.
            const double a = 0.15, b = 0.50, c = 0.10, d = 0.20, e = 0.02, f = 0.30;
            const double w = 11.2;
            std::array<double, 6> k = {a * f - a * e, c * b * f - b * e, 0.0, a * f,
                                       b * f,         d * f * f};
            const double white =
                (k[3] * w * w + k[4] * w + k[5]) / (k[0] * w * w + k[1] * w + k[2]);
            k[0] *= 4.0 * white;
            k[1] *= 2.0 * white;
            k[3] *= 4.0;
            k[4] *= 2.0;
            return k;
        }
        case ToneMapper::aces:
            break;
    }
    // Narkowicz's ACES fit x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14) of 0.6 x.
    return {0.6 * 0.6 * 2.51, 0.6 * 0.03, 0.0, 0.6 * 0.6 * 2.43, 0.6 * 0.59, 0.14};
}

// The largest exposure-compensated value FLIP's pipeline needs to see: past
// it every curve here is flat at 1 (after the clamp), and x^2 stays finite.
constexpr float tone_input_cap = 1e15f;

struct ToneCurve {
    float k[6];
    explicit ToneCurve(ToneMapper t) {
        const auto c = tone_coefficients(t);
        for (int i = 0; i < 6; ++i) k[i] = static_cast<float>(c[static_cast<std::size_t>(i)]);
    }
    float operator()(float x) const {
        x = x > 0.0f ? std::min(x, tone_input_cap) : 0.0f;
        const float y = (k[0] * x * x + k[1] * x + k[2]) / (k[3] * x * x + k[4] * x + k[5]);
        return std::clamp(y, 0.0f, 1.0f);
    }
};

// The kernels of one LDR-FLIP evaluation, all for one pixels-per-degree.
struct FlipKernels {
    Kernel1D csf_a, csf_rg;
    // The blue-yellow filter is alpha1 g1(x) g1(y) + alpha2 g2(x) g2(y): the
    // horizontal kernels carry the weights alpha, the vertical ones not.
    Kernel1D csf_by1, csf_by2, csf_by1_v, csf_by2_v;
    Kernel1D gauss, edge, point;
    int max_radius = 0;
};

// Drops the outer taps that are below float resolution relative to the
// centre: the achromatic and red-green filters are ~1 pixel wide on a support
// sized for the blue-yellow one, and their outer taps are ~1e-20.
void trim_negligible_taps(Kernel1D& k) {
    const float centre = std::abs(k.at(0));
    int r = k.radius;
    while (r > 0 && std::abs(k.at(r)) < 1e-10f * centre) --r;
    if (r == k.radius) return;
    std::vector<float> taps(k.taps.begin() + (k.radius - r), k.taps.end() - (k.radius - r));
    k.taps = std::move(taps);
    k.radius = r;
}

// One Gaussian term exp(-pi^2 x^2 / b) of a contrast sensitivity filter,
// sampled at x = j / ppd degrees, normalised to sum 1; `sum` gets its sum
// before normalising (the 2D filter's normalisation needs it).
Kernel1D csf_term(double b, double ppd, int radius, double& sum) {
    Kernel1D k;
    k.radius = radius;
    std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
    sum = 0;
    for (int j = -radius; j <= radius; ++j) {
        const double x = j / ppd;
        w[static_cast<std::size_t>(j + radius)] = std::exp(-pi * pi * x * x / b);
        sum += w[static_cast<std::size_t>(j + radius)];
    }
    k.taps.resize(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) k.taps[i] = static_cast<float>(w[i] / sum);
    return k;
}

FlipKernels make_kernels(double ppd) {
    if (!(ppd > 0) || !std::isfinite(ppd) || ppd > 1e4)
        throw std::invalid_argument("FLIP: pixels per degree must be in (0, 1e4]");
    FlipKernels ks;
    const double b_max = std::max({csf_achromatic.b1, csf_achromatic.b2, csf_red_green.b1,
                                   csf_red_green.b2, csf_blue_yellow.b1, csf_blue_yellow.b2});
    const int r = static_cast<int>(std::ceil(3.0 * std::sqrt(b_max / (2.0 * pi * pi)) * ppd));

    // The 2D filter a1 sqrt(pi/b1) G1(x) G1(y) + a2 sqrt(pi/b2) G2(x) G2(y),
    // normalised over the (2r + 1)^2 grid, is sum_i alpha_i g_i(x) g_i(y) with
    // g_i = G_i / S_i and alpha_i = a_i sqrt(pi / b_i) S_i^2 / (sum of both).
    auto two_terms = [&](const Csf& c, Kernel1D& k1, Kernel1D& k2, Kernel1D* v1, Kernel1D* v2) {
        double s1 = 0, s2 = 0;
        k1 = csf_term(c.b1, ppd, r, s1);
        k2 = csf_term(c.b2, ppd, r, s2);
        if (v1) *v1 = k1;
        if (v2) *v2 = k2;
        const double m1 = c.a1 * std::sqrt(pi / c.b1) * s1 * s1;
        const double m2 = c.a2 * std::sqrt(pi / c.b2) * s2 * s2;
        // Scaling the horizontal kernel alone scales the product.
        for (float& t : k1.taps) t = static_cast<float>(t * (m1 / (m1 + m2)));
        for (float& t : k2.taps) t = static_cast<float>(t * (m2 / (m1 + m2)));
    };
    Kernel1D unused;
    // a2 = 0 for these two: alpha1 = 1, one Gaussian in both directions.
    two_terms(csf_achromatic, ks.csf_a, unused, nullptr, nullptr);
    two_terms(csf_red_green, ks.csf_rg, unused, nullptr, nullptr);
    two_terms(csf_blue_yellow, ks.csf_by1, ks.csf_by2, &ks.csf_by1_v, &ks.csf_by2_v);
    trim_negligible_taps(ks.csf_a);
    trim_negligible_taps(ks.csf_rg);

    // Feature detectors: the 2D kernels -x g(x) g(y) and (x^2/sd^2 - 1) g(x) g(y),
    // their positive and negative weights normalised to +1 and -1 separately,
    // factor into a normalised 1D derivative times the 1D Gaussian g / sum g.
    const double sd = 0.5 * feature_width_deg * ppd;
    const int fr = static_cast<int>(std::ceil(3.0 * sd));
    const std::size_t n = static_cast<std::size_t>(2 * fr + 1);
    std::vector<double> g(n), d(n), p(n);
    double g_sum = 0, d_pos = 0, p_pos = 0, p_neg = 0;
    for (int j = -fr; j <= fr; ++j) {
        const std::size_t i = static_cast<std::size_t>(j + fr);
        g[i] = std::exp(-0.5 * j * j / (sd * sd));
        d[i] = -j * g[i];
        p[i] = (j * j / (sd * sd) - 1.0) * g[i];
        g_sum += g[i];
        if (d[i] > 0) d_pos += d[i];
        if (p[i] > 0) p_pos += p[i];
        if (p[i] < 0) p_neg -= p[i];
    }
    auto fill = [&](Kernel1D& k, KernelSymmetry s) {
        k.radius = fr;
        k.symmetry = s;
        k.taps.resize(n);
    };
    fill(ks.gauss, KernelSymmetry::even);
    fill(ks.edge, KernelSymmetry::odd);
    fill(ks.point, KernelSymmetry::even);
    for (std::size_t i = 0; i < n; ++i) {
        ks.gauss.taps[i] = static_cast<float>(g[i] / g_sum);
        ks.edge.taps[i] = static_cast<float>(d[i] / d_pos);  // odd: |negative sum| = d_pos
        ks.point.taps[i] = static_cast<float>(p[i] > 0 ? p[i] / p_pos : p[i] / p_neg);
    }
    ks.edge.taps[static_cast<std::size_t>(fr)] = 0.0f;
    ks.max_radius = std::max(
        {ks.csf_a.radius, ks.csf_rg.radius, ks.csf_by1.radius, ks.csf_by2.radius, ks.gauss.radius});
    return ks;
}

// Hunt-adjusted CIELAB of a clamped linear RGB colour, in double: for the
// colour-difference normalisation c_max.
std::array<double, 3> hunt_lab(double r, double g, double b) {
    double n[3];
    for (int i = 0; i < 3; ++i) {
        const double white = rgb_to_xyz[i][0] + rgb_to_xyz[i][1] + rgb_to_xyz[i][2];
        n[i] = (rgb_to_xyz[i][0] * r + rgb_to_xyz[i][1] * g + rgb_to_xyz[i][2] * b) / white;
    }
    const double d = 6.0 / 29.0;
    auto f = [d](double t) { return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0; };
    const double l = 116.0 * f(n[1]) - 16.0;
    const double a = 500.0 * (f(n[0]) - f(n[1]));
    const double bb = 200.0 * (f(n[1]) - f(n[2]));
    return {l, 0.01 * l * a, 0.01 * l * bb};
}

double hyab(const std::array<double, 3>& x, const std::array<double, 3>& y) {
    return std::abs(x[0] - y[0]) + std::hypot(x[1] - y[1], x[2] - y[2]);
}

// ---- Row kernels ----------------------------------------------------------
// Each works on n values with n a multiple of 8 (the buffers carry slack
// past the image width, whose lanes are computed and never used), on
// structure-of-arrays rows, compiled for each path (simd.h).

int round_up(int n) { return (n + simd::row_multiple - 1) / simd::row_multiple * simd::row_multiple; }

using Transfer = detail::FlipTransfer;

template <class V>
[[gnu::always_inline]] inline void transfer_row_impl(float* c, int n,
                                                                      const Transfer& t) {
    // Constants into locals first: the stores below could alias `t` as far
    // as the compiler knows, which would reload them in every iteration.
    const bool srgb = t.srgb;
    const V scale = simd::broadcast<V>(t.scale);
    V k[6];
    for (int i = 0; i < 6; ++i) k[i] = simd::broadcast<V>(t.k[i]);
    const V knee = simd::broadcast<V>(0.04045f), inv_slope = simd::broadcast<V>(1.0f / 12.92f);
    const V offset = simd::broadcast<V>(0.055f), inv_scale = simd::broadcast<V>(1.0f / 1.055f);
    const V gamma = simd::broadcast<V>(2.4f);
    for (int x = 0; x < n; x += simd::lanes_of<V>) {
        V v = simd::load<V>(c + x);
        if (srgb) {
            // NaN and negative values read as 0, values above 1 as 1.
            v = simd::clamp(v, 0.0f, 1.0f);
            const V high = simd::pow((v + offset) * inv_scale, gamma);
            v = simd::select(v <= knee, v * inv_slope, high);
        } else {
            const V e = simd::clamp(v * scale, 0.0f, tone_input_cap);
            const V num = (k[0] * e + k[1]) * e + k[2];
            const V den = (k[3] * e + k[4]) * e + k[5];
            v = simd::clamp(num / den, 0.0f, 1.0f);
        }
        simd::store(c + x, v);
    }
}

// sRGB encoding of values in [0, 1] (gfx::srgb_encode, with simd::pow).
template <class V>
[[gnu::always_inline]] inline void srgb_encode_row_impl(float* c, int n) {
    for (int x = 0; x < n; x += simd::lanes_of<V>) {
        const V v = simd::clamp(simd::load<V>(c + x), 0.0f, 1.0f);
        const V high = simd::broadcast<V>(1.055f) *
                           simd::pow(v, simd::broadcast<V>(1.0f / 2.4f)) -
                       simd::broadcast<V>(0.055f);
        V e = simd::select(v <= simd::broadcast<V>(0.0031308f), simd::broadcast<V>(12.92f) * v, high);
        e = simd::select(v >= simd::broadcast<V>(1.0f), simd::broadcast<V>(1.0f), e);
        simd::store(c + x, e);
    }
}

// Whether each of v[0, n) (n a multiple of 8) is q / 255 for an integer q
// in [0, 255], exactly as from_unorm8 makes it; q[i] gets each q.
template <class V>
[[gnu::always_inline]] inline bool quantised_row_impl(const float* v, int n,
                                                                       int* q) {
    simd::IntOf<V> all = simd::IntOf<V>{} == simd::IntOf<V>{};  // all lanes true
    for (int x = 0; x < n; x += simd::lanes_of<V>) {
        const V c = simd::clamp(simd::load<V>(v + x), 0.0f, 1.0f);  // NaN: 0, and no match
        const simd::IntOf<V> k = simd::to_int(c * simd::broadcast<V>(255.0f) + simd::broadcast<V>(0.5f));
        all &= simd::to_float(k) / simd::broadcast<V>(255.0f) == simd::load<V>(v + x);
        std::memcpy(q + x, &k, sizeof k);
    }
    bool ok = true;
    for (int i = 0; i < simd::lanes_of<V>; ++i) ok &= all[i] != 0;
    return ok;
}

// Linear RGB to YCxCz, and the achromatic value (Y + 16) / 116 = Y / Yn
// that the feature detectors see.
template <class V>
[[gnu::always_inline]] inline void ycxcz_row_impl(const float* r, const float* g,
                                                                   const float* b, int n,
                                                                   const ColourMatrices& cm,
                                                                   float* y_out, float* cx_out,
                                                                   float* cz_out, float* a_out) {
    V m[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[i][j] = simd::broadcast<V>(cm.to_n[i][j]);
    for (int x = 0; x < n; x += simd::lanes_of<V>) {
        const V rv = simd::load<V>(r + x), gv = simd::load<V>(g + x), bv = simd::load<V>(b + x);
        V c[3];
        for (int i = 0; i < 3; ++i) c[i] = m[i][0] * rv + m[i][1] * gv + m[i][2] * bv;
        simd::store(y_out + x, simd::broadcast<V>(116.0f) * c[1] - simd::broadcast<V>(16.0f));
        simd::store(cx_out + x, simd::broadcast<V>(500.0f) * (c[0] - c[1]));
        simd::store(cz_out + x, simd::broadcast<V>(200.0f) * (c[1] - c[2]));
        simd::store(a_out + x, c[1]);
    }
}

// CIELAB's f(t): cube root above (6/29)^3, linear below. The cube root of
// t in [(6/29)^3, 1]: a first guess from the bit pattern (exponent divided by
// 3, computed in float so that it vectorises) and two Halley steps, each
// tripling the correct digits (~5% -> 1e-4 -> float precision).
constexpr float lab_delta = 6.0f / 29.0f;
constexpr float lab_delta3 = lab_delta * lab_delta * lab_delta;

template <class V>
[[gnu::always_inline]] inline V lab_f(V t) {
    const V c = simd::max(t, simd::broadcast<V>(lab_delta3));
    const simd::IntOf<V> guess =
        simd::to_int(simd::to_float(simd::bits(c)) * simd::broadcast<V>(1.0f / 3.0f)) + 709921077;
    V y = simd::from_bits(guess);
    for (int i = 0; i < 2; ++i) {
        const V y3 = y * y * y;
        y = y * (y3 + simd::broadcast<V>(2.0f) * c) / (simd::broadcast<V>(2.0f) * y3 + c);
    }
    const V linear =
        t * simd::broadcast<V>(1.0f / (3.0f * lab_delta * lab_delta)) + simd::broadcast<V>(4.0f / 29.0f);
    return simd::select(t > simd::broadcast<V>(lab_delta3), y, linear);
}

// Rows of the vertical pass: filtered Y, Cx, Cz (two terms), edge x and y,
// point x and y.
enum Vertical { v_y, v_cx, v_cz1, v_cz2, v_ex, v_ey, v_px, v_py, n_vertical };
// What each image contributes per pixel: Hunt-adjusted L, a, b of the
// filtered colours, and the norms of the edge and point responses.
enum Output { o_l, o_a, o_b, o_edge, o_point, n_outputs };

template <class V>
[[gnu::always_inline]] inline void lab_features_row_impl(const float* const* v,
                                                                          int n,
                                                                          const ColourMatrices& cm,
                                                                          float* const* out) {
    V to[3][3], from[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            to[i][j] = simd::broadcast<V>(cm.to_n[i][j]);
            from[i][j] = simd::broadcast<V>(cm.from_n[i][j]);
        }
    const float* in[n_vertical];
    for (int i = 0; i < n_vertical; ++i) in[i] = v[i];
    float* dst[n_outputs];
    for (int i = 0; i < n_outputs; ++i) dst[i] = out[i];
    for (int x = 0; x < n; x += simd::lanes_of<V>) {
        // Filtered YCxCz back to linear RGB, clamped to the RGB cube.
        const V yn =
            (simd::load<V>(in[v_y] + x) + simd::broadcast<V>(16.0f)) * simd::broadcast<V>(1.0f / 116.0f);
        const V xn = yn + simd::load<V>(in[v_cx] + x) * simd::broadcast<V>(1.0f / 500.0f);
        const V zn = yn - (simd::load<V>(in[v_cz1] + x) + simd::load<V>(in[v_cz2] + x)) *
                               simd::broadcast<V>(1.0f / 200.0f);
        V rgb[3];
        for (int i = 0; i < 3; ++i)
            rgb[i] = simd::clamp(from[i][0] * xn + from[i][1] * yn + from[i][2] * zn, 0.0f, 1.0f);
        V f[3];
        for (int i = 0; i < 3; ++i)
            f[i] = lab_f(to[i][0] * rgb[0] + to[i][1] * rgb[1] + to[i][2] * rgb[2]);
        const V l = simd::broadcast<V>(116.0f) * f[1] - simd::broadcast<V>(16.0f);
        const V hunt = simd::broadcast<V>(0.01f) * l;  // chroma scales with lightness
        simd::store(dst[o_l] + x, l);
        simd::store(dst[o_a] + x, hunt * (simd::broadcast<V>(500.0f) * (f[0] - f[1])));
        simd::store(dst[o_b] + x, hunt * (simd::broadcast<V>(200.0f) * (f[1] - f[2])));
        const V ex = simd::load<V>(in[v_ex] + x), ey = simd::load<V>(in[v_ey] + x);
        const V px = simd::load<V>(in[v_px] + x), py = simd::load<V>(in[v_py] + x);
        simd::store(dst[o_edge] + x, simd::sqrt(ex * ex + ey * ey));
        simd::store(dst[o_point] + x, simd::sqrt(px * px + py * py));
    }
}

// The constants of the colour-difference remapping and the feature term.
struct Remap {
    float pc_cmax;     // p_c c_max: below it errors map linearly onto [0, p_t]
    float low_slope;   // p_t / (p_c c_max)
    float high_slope;  // (1 - p_t) / (c_max - p_c c_max)
};

// FLIP of one row from both images' per-pixel quantities.
template <class V>
[[gnu::always_inline]] inline void flip_row_impl(const float* const* ref_rows,
                                                                  const float* const* test_rows,
                                                                  int n, const Remap& remap,
                                                                  float* out) {
    const float* ref[n_outputs];
    const float* test[n_outputs];
    for (int i = 0; i < n_outputs; ++i) {
        ref[i] = ref_rows[i];
        test[i] = test_rows[i];
    }
    const struct {
        float pc_cmax, low_slope, high_slope;
    } m = {remap.pc_cmax, remap.low_slope, remap.high_slope};
    for (int x = 0; x < n; x += simd::lanes_of<V>) {
        auto at = [x](const float* const* rows, int i) { return simd::load<V>(rows[i] + x); };
        const V da = at(ref, o_a) - at(test, o_a);
        const V db = at(ref, o_b) - at(test, o_b);
        const V dl = at(ref, o_l) - at(test, o_l);
        const V distance = simd::max(dl, -dl) + simd::sqrt(da * da + db * db);  // HyAB
        const V powered = simd::pow(distance, simd::broadcast<V>(static_cast<float>(q_c)));
        // Past c_max (colours further apart than green and blue) the map would
        // leave [0, 1], FLIP's range, so it is clamped.
        const V e_c = simd::min(
            simd::broadcast<V>(1.0f),
            simd::select(
                powered < simd::broadcast<V>(m.pc_cmax), simd::broadcast<V>(m.low_slope) * powered,
                simd::broadcast<V>(static_cast<float>(p_t)) +
                    (powered - simd::broadcast<V>(m.pc_cmax)) * simd::broadcast<V>(m.high_slope)));
        const V de = at(ref, o_edge) - at(test, o_edge);
        const V dp = at(ref, o_point) - at(test, o_point);
        const V feature = simd::max(simd::max(de, -de), simd::max(dp, -dp));
        const V e_f =
            simd::min(simd::broadcast<V>(1.0f),
                      simd::sqrt(feature * simd::broadcast<V>(0.70710678f)));  // ^q_f, q_f = 1/2
        simd::store(out + x, simd::pow(e_c, simd::broadcast<V>(1.0f) - e_f));
    }
}

// Each row kernel at every width of the build (simd.h): 16 floats for CPUs
// with AVX-512 (the same operations per lane as the 8-float x86-64-v3 code,
// hence the same values), 8 for those with AVX2 (x86-64-v3), one for the
// scalar path. Rows are padded to simd::row_multiple, so every width covers
// them whole.
#define GFX_FLIP_ROW_KERNEL(NAME, RET, PARAMS, ARGS) \
    GFX_METRICS_KERNEL(NAME, RET, PARAMS, ARGS, simd::V16, simd::V8, simd::V1)

GFX_FLIP_ROW_KERNEL(transfer_row, void, (float* c, int n, const Transfer& t), (c, n, t))
GFX_FLIP_ROW_KERNEL(srgb_encode_row, void, (float* c, int n), (c, n))
GFX_FLIP_ROW_KERNEL(quantised_row, bool, (const float* v, int n, int* q), (v, n, q))
GFX_FLIP_ROW_KERNEL(ycxcz_row, void,
                    (const float* r, const float* g, const float* b, int n,
                     const ColourMatrices& cm, float* y_out, float* cx_out, float* cz_out,
                     float* a_out),
                    (r, g, b, n, cm, y_out, cx_out, cz_out, a_out))
GFX_FLIP_ROW_KERNEL(lab_features_row, void,
                    (const float* const* v, int n, const ColourMatrices& cm, float* const* out),
                    (v, n, cm, out))
GFX_FLIP_ROW_KERNEL(flip_row, void,
                    (const float* const* ref_rows, const float* const* test_rows, int n,
                     const Remap& remap, float* out),
                    (ref_rows, test_rows, n, remap, out))
#undef GFX_FLIP_ROW_KERNEL

// Runs one image through both FLIP pipelines, streaming rows: each row is
// converted, filtered horizontally into a ring of the last 2R + 1 rows, and
// as soon as the rows below it are in, filtered vertically and handed on as
// n_outputs rows of padded_width() floats. No full-size intermediate planes.
class FlipPipeline {
  public:
    FlipPipeline(const FlipKernels& k, int width, int height)
        : k_(k),
          w_(width),
          h_(height),
          depth_(2 * k.max_radius + 1),
          stride_(static_cast<std::size_t>(round_up(width))) {
        // Room for the lead (below) and both borders.
        padded_stride_ = static_cast<std::size_t>(
            round_up(static_cast<int>(stride_) + 2 * k_.max_radius + simd::row_multiple));
        padded_.resize(4 * padded_stride_);
        linear_.resize(3 * stride_);
        // Ring rows 64 bytes longer than the padded width: the vertical pass
        // reads the same column of 2R + 1 rows, which at a stride of a
        // multiple of 4 KiB (width 1024) would all fall into one L1 set.
        ring_stride_ = stride_ + 16;
        ring_.resize(static_cast<std::size_t>(n_ring * depth_) * ring_stride_);
        vertical_.resize(n_vertical * stride_);
        outputs_.resize(n_outputs * stride_);
        q_.resize(stride_);
        rows_.resize(static_cast<std::size_t>(depth_));
        // sRGB decoding of the 256 values q / 255 that 8-bit inputs hold,
        // through transfer_row itself: rows of such values read the table
        // and get the very same numbers as the vector code would give.
        simd::Buffer<float> q(256);
        for (int i = 0; i < 256; ++i) q[static_cast<std::size_t>(i)] = static_cast<float>(i) / 255.0f;
        transfer_row(q.data(), 256, Transfer{});
        std::copy(q.begin(), q.begin() + 256, srgb_table_.begin());
    }

    int padded_width() const { return static_cast<int>(stride_); }

    // Feeds source row s (rows go in order 0, 1, ...) as planar R, G, B rows
    // of padded_width() values, the lanes past the width 0.
    void push(const float* const* rgb, int s, const Transfer& transfer) {
        horizontal(rgb, s, transfer);
    }
    // Whether output row y can be made once source rows up to s are in.
    bool ready(int y, int s) const { return y < h_ && std::min(y + k_.max_radius, h_ - 1) <= s; }
    // Output row y: n_outputs rows of padded_width() floats, valid until the next call.
    const float* const* emit(int y) {
        for (int m = 0; m < n_outputs; ++m)
            out_[m] = outputs_.data() + static_cast<std::size_t>(m) * stride_;
        vertical(y, out_);
        return out_;
    }

  private:
    // Ring maps: CSF-filtered Y, Cx, Cz (two terms), and the Gaussian, edge
    // and point responses of the achromatic channel, all horizontal only.
    enum Ring { ring_y, ring_cx, ring_cz1, ring_cz2, ring_g, ring_d, ring_p, n_ring };

    float* ring_row(int map, int source_row) {
        const int slot = source_row % depth_;
        return ring_.data() + static_cast<std::size_t>(map * depth_ + slot) * ring_stride_;
    }

    // One plane of a row to linear values in `linear`.
    void to_linear(const float* in, float* linear, const Transfer& transfer) {
        const int n = padded_width();
        // Rows of 8-bit values (every one some q / 255) read the table.
        if (transfer.srgb && quantised_row(in, n, q_.data())) {
            for (int x = 0; x < n; ++x) linear[x] = srgb_table_[static_cast<std::size_t>(q_[x])];
            return;
        }
        std::copy(in, in + n, linear);
        transfer_row(linear, n, transfer);
    }

    void horizontal(const float* const* rgb, int s, const Transfer& transfer) {
        float* lr = linear_.data();
        float* lg = lr + stride_;
        float* lb = lg + stride_;
        to_linear(rgb[0], lr, transfer);
        to_linear(rgb[1], lg, transfer);
        to_linear(rgb[2], lb, transfer);

        const int r = k_.max_radius;
        const int n = padded_width();
        // Each padded row starts r floats before a 32-byte boundary, so that
        // the image's own values are aligned.
        const std::size_t lead = static_cast<std::size_t>(round_up(r) - r);
        float* py = padded_.data() + lead;
        float* pcx = py + padded_stride_;
        float* pcz = pcx + padded_stride_;
        float* pa = pcz + padded_stride_;
        ycxcz_row(lr, lg, lb, n, colour_matrices(), py + r, pcx + r, pcz + r, pa + r);
        for (float* p : {py, pcx, pcz, pa}) {  // clamp-to-edge borders
            std::fill(p, p + r, p[r]);
            std::fill(p + r + w_, p + 2 * r + w_, p[r + w_ - 1]);
        }
        filter_span(py + r, ring_row(ring_y, s), w_, k_.csf_a);
        filter_span(pcx + r, ring_row(ring_cx, s), w_, k_.csf_rg);
        // One kernel at a time: a sweep of all the kernels that share an
        // input (filter_span_multi) was faster on AMD Zen, slower on Intel.
        filter_span(pcz + r, ring_row(ring_cz1, s), w_, k_.csf_by1);
        filter_span(pcz + r, ring_row(ring_cz2, s), w_, k_.csf_by2);
        filter_span(pa + r, ring_row(ring_g, s), w_, k_.gauss);
        filter_span(pa + r, ring_row(ring_d, s), w_, k_.edge);
        filter_span(pa + r, ring_row(ring_p, s), w_, k_.point);
    }

    void across(int map, int y, const Kernel1D& k, float* out) {
        for (int j = -k.radius; j <= k.radius; ++j)
            rows_[static_cast<std::size_t>(j + k.radius)] =
                ring_row(map, std::clamp(y + j, 0, h_ - 1));
        filter_across(rows_.data(), out, w_, k);
    }

    void vertical(int y, float* const* out) {
        float* v[n_vertical];
        for (int m = 0; m < n_vertical; ++m)
            v[m] = vertical_.data() + static_cast<std::size_t>(m) * stride_;
        across(ring_y, y, k_.csf_a, v[v_y]);
        across(ring_cx, y, k_.csf_rg, v[v_cx]);
        across(ring_cz1, y, k_.csf_by1_v, v[v_cz1]);
        across(ring_cz2, y, k_.csf_by2_v, v[v_cz2]);
        across(ring_d, y, k_.gauss, v[v_ex]);  // edges across x: derivative in x, Gaussian in y
        across(ring_p, y, k_.gauss, v[v_px]);
        {
            // Edges across y and points across y read the same rows.
            const Kernel1D& k = k_.edge;
            for (int j = -k.radius; j <= k.radius; ++j)
                rows_[static_cast<std::size_t>(j + k.radius)] =
                    ring_row(ring_g, std::clamp(y + j, 0, h_ - 1));
            float* outs[2] = {v[v_ey], v[v_py]};
            const Kernel1D* ks[2] = {&k_.edge, &k_.point};
            filter_across_multi(rows_.data(), outs, w_, ks, 2);
        }
        lab_features_row(v, padded_width(), colour_matrices(), out);
    }

    const FlipKernels& k_;
    int w_, h_, depth_;
    std::size_t stride_, padded_stride_ = 0, ring_stride_ = 0;
    simd::Buffer<float> padded_, linear_, ring_, vertical_, outputs_;
    simd::Buffer<int> q_;
    std::array<float, 256> srgb_table_{};
    std::vector<const float*> rows_;
    float* out_[n_outputs] = {};
};

Remap make_remap() {
    const auto green = hunt_lab(0, 1, 0);
    const auto blue = hunt_lab(0, 0, 1);
    const double c_max = std::pow(hyab(green, blue), q_c);
    static_assert(q_f == 0.5, "the feature exponent is applied as a square root");
    return {static_cast<float>(p_c * c_max), static_cast<float>(p_t / (p_c * c_max)),
            static_cast<float>((1.0 - p_t) / (c_max - p_c * c_max))};
}

}  // namespace

// Both images' pipelines in lockstep, so that each map row is made as soon
// as both images' rows are in.
struct FlipStream::Pipelines {
    Pipelines(int w, int h, double ppd, const Transfer& t)
        : kernels(make_kernels(ppd)),
          transfer(t),
          remap(make_remap()),
          height(h),
          test(kernels, w, h),
          reference(kernels, w, h),
          row(static_cast<std::size_t>(reference.padded_width())) {}
    FlipKernels kernels;
    Transfer transfer;
    Remap remap;
    int height;
    FlipPipeline test, reference;
    simd::Buffer<float> row;
    int pushed = 0;  // source rows in
    int next = 0;    // the next map row to make
};

FlipStream::FlipStream(int width, int height, double pixels_per_degree)
    : FlipStream(width, height, pixels_per_degree, Transfer{}) {}

FlipStream::FlipStream(int width, int height, double pixels_per_degree, const Transfer& transfer) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("FLIP: empty image");
    p_ = std::make_unique<Pipelines>(width, height, pixels_per_degree, transfer);
}

FlipStream::~FlipStream() = default;

int FlipStream::padded_width() const { return p_->reference.padded_width(); }

void FlipStream::push(const float* const* test_rgb, const float* const* reference_rgb) {
    if (p_->pushed >= p_->height) throw std::logic_error("FLIP: more rows than the image has");
    p_->test.push(test_rgb, p_->pushed, p_->transfer);
    p_->reference.push(reference_rgb, p_->pushed, p_->transfer);
    ++p_->pushed;
}

bool FlipStream::pop(int& row, const float*& values) {
    Pipelines& p = *p_;
    if (p.pushed == 0 || !p.reference.ready(p.next, p.pushed - 1)) return false;
    const float* const* r = p.reference.emit(p.next);
    const float* const* t = p.test.emit(p.next);
    flip_row(r, t, p.reference.padded_width(), p.remap, p.row.data());
    row = p.next++;
    values = p.row.data();
    return true;
}

namespace {

// Planar rows of an interleaved image, padded with zeros to `padded`.
class PlanarRows {
  public:
    PlanarRows(int width, int padded) : w_(width), n_(static_cast<std::size_t>(padded)), buf_(3 * n_, 0.0f) {}
    const float* const* operator()(const ImageRgbF& image, int y) {
        const RgbF* in = &image.at(0, y);
        for (int c = 0; c < 3; ++c) planes_[c] = buf_.data() + static_cast<std::size_t>(c) * n_;
        for (int x = 0; x < w_; ++x)
            for (int c = 0; c < 3; ++c) planes_[c][x] = in[x][c];
        return planes_;
    }

  private:
    int w_;
    std::size_t n_;
    simd::Buffer<float> buf_;
    float* planes_[3] = {};
};

// FLIP of two images, each converted to linear RGB by `transfer`;
// `store(row, values)` gets each row of the map.
template <class Store>
void flip_linear(const ImageRgbF& test, const ImageRgbF& reference, double ppd,
                 const Transfer& transfer, Store&& store) {
    FlipStream stream(reference.width(), reference.height(), ppd, transfer);
    PlanarRows test_rows(reference.width(), stream.padded_width());
    PlanarRows reference_rows(reference.width(), stream.padded_width());
    for (int s = 0; s < reference.height(); ++s) {
        stream.push(test_rows(test, s), reference_rows(reference, s));
        int y = 0;
        const float* values = nullptr;
        while (stream.pop(y, values)) store(y, values);
    }
}

void check_sizes(const ImageRgbF& test, const ImageRgbF& reference) {
    if (test.width() != reference.width() || test.height() != reference.height())
        throw std::invalid_argument("FLIP: the two images differ in size");
}

}  // namespace

float tone_map(float x, ToneMapper tone_mapper) { return ToneCurve(tone_mapper)(x); }

void tone_map_srgb_row(float* values, int n, float scale, ToneMapper tone_mapper) {
    if (n % simd::row_multiple != 0)
        throw std::invalid_argument("tone_map_srgb_row: n must be a multiple of 16");
    Transfer t;
    t.srgb = false;
    t.scale = scale;
    const auto k = tone_coefficients(tone_mapper);
    for (int j = 0; j < 6; ++j) t.k[j] = static_cast<float>(k[static_cast<std::size_t>(j)]);
    transfer_row(values, n, t);
    srgb_encode_row(values, n);
}

ImageF flip_ldr(const ImageRgbF& test, const ImageRgbF& reference, double ppd) {
    check_sizes(test, reference);
    ImageF map(reference.width(), reference.height());
    if (map.empty()) return map;
    const int w = reference.width();
    flip_linear(test, reference, ppd, Transfer{},
                [&](int y, const float* row) { std::copy(row, row + w, &map.at(0, y)); });
    return map;
}

ExposureRange flip_exposure_range(const ImageRgbF& reference, ToneMapper tone_mapper,
                                  int max_exposures) {
    ExposureRange range;
    std::vector<float> lum;
    lum.reserve(reference.pixels().size());
    float y_max = 0;
    for (const RgbF& p : reference.pixels()) {
        auto pos = [](float v) { return v > 0.0f ? std::min(v, 3.0e38f) : 0.0f; };
        const float y = 0.2126f * pos(p.r) + 0.7152f * pos(p.g) + 0.0722f * pos(p.b);
        lum.push_back(y);
        y_max = std::max(y_max, y);
    }
    if (!(y_max > 0.0f)) return range;  // all black: one exposure would do; keep two at 0

    auto median = [](std::vector<float>& v) {
        const std::size_t mid = v.size() / 2;
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
        double m = v[mid];
        if (v.size() % 2 == 0) {
            const float below =
                *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
            m = 0.5 * (m + below);
        }
        return m;
    };
    double y_mid = median(lum);
    if (!(y_mid > 0.0)) {
        std::erase_if(lum, [](float v) { return !(v > 0.0f); });
        y_mid = median(lum);
    }

    // The x where T(x) = 0.85: the positive root of
    // (k0 - t k3) x^2 + (k1 - t k4) x + (k2 - t k5) = 0.
    const auto k = tone_coefficients(tone_mapper);
    const double t = 0.85;
    const double a = k[0] - t * k[3], b = k[1] - t * k[4], c = k[2] - t * k[5];
    const double x_t = std::abs(a) < 1e-12 ? -c / b : (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);

    range.start = std::log2(x_t / y_max);
    range.stop = std::log2(x_t / y_mid);
    range.count = std::clamp(static_cast<int>(std::ceil(range.stop - range.start)), 2,
                             std::max(2, max_exposures));
    return range;
}

ImageF flip_hdr(const ImageRgbF& test, const ImageRgbF& reference, const FlipOptions& options) {
    check_sizes(test, reference);
    ImageF map(reference.width(), reference.height(), 0.0f);
    if (map.empty()) return map;
    const ExposureRange range =
        options.exposures
            ? *options.exposures
            : flip_exposure_range(reference, options.tone_mapper, options.max_exposures);
    const int count = std::max(1, range.count);
    const double step = (range.stop - range.start) / std::max(count - 1, 1);
    Transfer transfer;
    transfer.srgb = false;
    const auto k = tone_coefficients(options.tone_mapper);
    for (int j = 0; j < 6; ++j) transfer.k[j] = static_cast<float>(k[static_cast<std::size_t>(j)]);
    const int w = reference.width();
    for (int i = 0; i < count; ++i) {
        transfer.scale = static_cast<float>(std::exp2(range.start + i * step));
        flip_linear(test, reference, options.pixels_per_degree, transfer, [&](int y, const float* row) {
            float* out = &map.at(0, y);
            for (int x = 0; x < w; ++x) out[x] = std::max(out[x], row[x]);
        });
    }
    return map;
}

}  // namespace gfx::grade
