/* tonemap.cpp: showing high dynamic range radiance on a low dynamic range
   screen. The reference solution.

   Radiance in this lab spans up to twelve orders of magnitude (a sun of 1e5
   beside shadows of 1e-3); a screen shows about two. Four ways to bring one
   to the other, each graded by its own cases (`--case hdr.<task>`):

   1. hdr.exposure: a camera. Exposure X = E t (radiance times exposure
      time), then the response curve Z = f(X) clamped to [0, 1] (Debevec &
      Malik 1997, section 2): gamma 2.2, Z = X^(1/2.2); sRGB (IEC 61966-2-1,
      gfx::srgb_encode); or a tabulated camera curve, linear between samples.
   2. hdr.reinhard: Reinhard et al. 2002, "Photographic Tone Reproduction
      for Digital Images": the log-average luminance
          L_avg = exp( (1/N) sum log(delta + L_w(x, y)) ),  delta = 1e-6   (eq. 1)
      sets the scene's key; L = (a / L_avg) L_w maps it to the key value a
      (eq. 2); L_d = L (1 + L / L_white^2) / (1 + L) compresses (eq. 4);
      colour is kept by scaling RGB by L_d / L_w.
   3. hdr.auto_exposure: the eye adapts over time: adapted luminance moves
      toward L_avg exponentially with time constant tau, in log space.
   4. hdr.blur, hdr.glow, hdr.vignette: effects of a real lens, applied in
      HDR, before tone mapping. A glow (bloom) spreads the light of bright
      parts only: threshold in HDR, blur the excess with a Gaussian, add it
      back. Clamping to [0, 1] first would make a 1e5 sun glow no more than a
      white wall. Natural vignetting darkens the corners by cos^4 of the
      angle off axis.
*/
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include <glm/common.hpp>

#include "given.h"
#include "hdr.h"

namespace hdr {

float apply_response(float exposure, const Response& f) {
    // !(x > 0) also catches NaN: no light, or no meaningful light, is black.
    if (!(exposure > 0.0f)) return 0.0f;
    const float x = std::min(exposure, 1.0f);
    switch (f.kind) {
    case Response::Kind::gamma22:
        return std::pow(x, 1.0f / 2.2f);
    case Response::Kind::srgb:
        return gfx::srgb_encode(x);
    case Response::Kind::table: {
        const std::size_t n = f.table.size();
        if (n < 2) return n == 1 ? f.table[0] : x;
        const float s = x * static_cast<float>(n - 1);
        const std::size_t i = std::min(static_cast<std::size_t>(s), n - 2);
        const float t = s - static_cast<float>(i);
        return f.table[i] + t * (f.table[i + 1] - f.table[i]);
    }
    }
    return 0.0f;
}

ImageRgbF expose(const ImageRgbF& radiance, float t, const Response& f) {
    ImageRgbF out(radiance.width(), radiance.height());
    for (std::size_t i = 0; i < radiance.pixels().size(); ++i) {
        const RgbF& e = radiance.pixels()[i];
        out.pixels()[i] = {apply_response(e.r * t, f), apply_response(e.g * t, f),
                           apply_response(e.b * t, f)};
    }
    return out;
}

namespace {

// The frame-sized loops below are compiled twice, for AVX2 and for any
// x86-64, and the processor picks one when the program starts. AVX2 does
// twice the work per instruction of the SSE2 that x86-64 guarantees, which
// is what keeps a pass over a 4096 x 2048 frame near the speed of memory
// (bench/hdr). FMA is not enabled: both versions round every operation
// alike, so they give the same bits.
#if defined(__x86_64__) && defined(__GNUC__)
#define HDR_FRAME_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define HDR_FRAME_LOOP
#endif

// x if keep, else +0: a mask, not a branch. GCC leaves a branch around a
// float select whose arm divides (the division might trap), and a branch
// stops a loop from being vectorised.
inline float keep_if(bool keep, float x) {
    return std::bit_cast<float>(std::bit_cast<std::uint32_t>(x) & (0u - static_cast<std::uint32_t>(keep)));
}

// A run of pixels as its floats, r g b r g b ...: loops over floats
// vectorise where loops over glm's vec3 do not.
static_assert(sizeof(RgbF) == 3 * sizeof(float));
inline float* channels(RgbF* p) { return &p->r; }
inline const float* channels(const RgbF* p) { return &p->r; }

// Eight floats as one value (GCC's and Clang's vector extension): an AVX2
// register, or two SSE2 ones in the default build; Mask8 holds a comparison
// of two (all bits set where true). Loaded and stored with memcpy, which
// compiles to one unaligned load or store.
typedef float Floats8 __attribute__((vector_size(8 * sizeof(float))));
typedef std::int32_t Mask8 __attribute__((vector_size(8 * sizeof(std::int32_t))));
// No function takes or returns one by value (the helpers below take
// references): a 32-byte vector passed by value has another ABI with AVX
// than without, which GCC notes and Clang refuses.

// How far ahead of a pass over the frame to ask for its memory: 8 KB (2048
// floats), about what a core's memory requests can cover while the pass
// works on what has arrived. The processor's own prefetcher, which this
// helps, is not far enough ahead here on its own: bench/hdr's glow took
// 1.5 ms (10%) longer without it. A hint only: the results are the same.
constexpr std::size_t prefetch_floats = 2048;
// The cache line (64 bytes, 16 floats) that holds p[prefetch_floats], to be
// read, or read and written (`write`).
inline void prefetch_ahead(const float* p, bool write = false) {
    if (write)
        __builtin_prefetch(p + prefetch_floats, 1);
    else
        __builtin_prefetch(p + prefetch_floats, 0);
}
constexpr std::size_t line_floats = 16;

// Eight pixels, r g b r g b ... in 24 floats, as one vector per channel, and
// back: the shuffles that a loop over interleaved pixels needs, written once.
// (GCC's own, for Reinhard's loop over c[3 i + k], took 1.4 times as long:
// bench/hdr.)
struct Pixels8 {
    Floats8 r, g, b;
};
inline void load_pixels8(const float* c, Pixels8& p) {
    Floats8 x0, x1, x2;  // r0 g0 b0 r1 g1 b1 r2 g2 | b2 r3 g3 b3 r4 g4 b4 r5 | g5 b5 r6 g6 b6 r7 g7 b7
    std::memcpy(&x0, c, sizeof x0);
    std::memcpy(&x1, c + 8, sizeof x1);
    std::memcpy(&x2, c + 16, sizeof x2);
    const Floats8 r = __builtin_shufflevector(x0, x1, 0, 3, 6, 9, 12, 15, 0, 0);
    const Floats8 g = __builtin_shufflevector(x0, x1, 1, 4, 7, 10, 13, 0, 0, 0);
    const Floats8 b = __builtin_shufflevector(x0, x1, 2, 5, 8, 11, 14, 0, 0, 0);
    p.r = __builtin_shufflevector(r, x2, 0, 1, 2, 3, 4, 5, 10, 13);
    p.g = __builtin_shufflevector(g, x2, 0, 1, 2, 3, 4, 8, 11, 14);
    p.b = __builtin_shufflevector(b, x2, 0, 1, 2, 3, 4, 9, 12, 15);
}
// v[i] for each channel of pixel i, in the order of the 24 floats.
inline void spread_to_channels(const Floats8& v, Floats8 out[3]) {
    out[0] = __builtin_shufflevector(v, v, 0, 0, 0, 1, 1, 1, 2, 2);
    out[1] = __builtin_shufflevector(v, v, 2, 3, 3, 3, 4, 4, 4, 5);
    out[2] = __builtin_shufflevector(v, v, 5, 5, 6, 6, 6, 7, 7, 7);
}

// Natural log of a positive, normal float: x = 2^e m with m in [sqrt(1/2),
// sqrt(2)), and log m = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + ...) with
// s = (m - 1) / (m + 1), |s| <= 0.1716: the terms to s^9 leave an error under
// 1e-9, far below a float's rounding. Arithmetic and bit operations only, so
// a loop of them vectorises (a library log is a call per value).
inline float log_positive(float x) {
    const std::uint32_t shifted = std::bit_cast<std::uint32_t>(x) - 0x3f3504f3u;  // bits of sqrt(1/2)
    const int e = static_cast<int>(shifted) >> 23;
    const float m = std::bit_cast<float>((shifted & 0x7fffffu) + 0x3f3504f3u);
    const float s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
    const float series = 2.0f + s2 * (2.0f / 3 + s2 * (2.0f / 5 + s2 * (2.0f / 7 + s2 * (2.0f / 9))));
    return static_cast<float>(e) * 0.693147180559945309f + s * series;
}

// The sum of log(delta + max(0, L)) over n pixels. Luminance first, into a
// block of `lanes`-strided partial sums in float (exact enough: a block of
// 512 values), each block's total then added in double (a sum of millions
// of logs loses digits in float).
HDR_FRAME_LOOP double sum_log_luminance(const RgbF* px, std::size_t n) {
    constexpr std::size_t block = 512, lanes = 8;
    float value[block];
    double total = 0.0;
    for (std::size_t i = 0; i < n; i += block) {
        const std::size_t m = std::min(block, n - i);
        const float* c = channels(px + i);
        for (std::size_t j = 0; j < m; ++j) {
            const float l = 0.2126f * c[3 * j] + 0.7152f * c[3 * j + 1] + 0.0722f * c[3 * j + 2];  // luminance()
            value[j] = log_average_delta + keep_if(l > 0.0f, l);  // NaN counts as black
        }
        const std::size_t padded = (m + lanes - 1) / lanes * lanes;
        for (std::size_t j = m; j < padded; ++j) value[j] = 1.0f;  // log 1 = 0
        float partial[lanes] = {};
        for (std::size_t j = 0; j < padded; j += lanes)
            for (std::size_t k = 0; k < lanes; ++k) partial[k] += log_positive(value[j + k]);
        for (const float p : partial) total += p;
    }
    return total;
}

// L_d / L_w for luminance L_w (see reinhard), lane by lane for a float or a
// Floats8: L_d / L_w = scale (1 + L / L_white^2) / (1 + L) with L = scale L_w,
// one division, none by L_w.
template <class F>
void reinhard_ratio(const F& lw, float scale, float inv_white2, F& ratio) {
    const F l = scale * lw;
    ratio = scale * (1.0f + l * inv_white2) / (1.0f + l);
}

// Reinhard's scaling of n pixels in place (see reinhard), eight at a time.
// Colour ratios kept: every channel scaled by L_d / L_w; black (and NaN)
// gives black.
HDR_FRAME_LOOP void scale_by_reinhard(RgbF* px, std::size_t n, float scale, float inv_white2) {
    float* c = channels(px);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8, c += 24) {
        prefetch_ahead(c, true);  // 24 floats: one line, and the next in part
        prefetch_ahead(c + line_floats, true);
        Pixels8 p;
        load_pixels8(c, p);
        const Floats8 lw = 0.2126f * p.r + 0.7152f * p.g + 0.0722f * p.b;  // luminance()
        Floats8 ratio, lit, ratios[3], lits[3];
        reinhard_ratio(lw, scale, inv_white2, ratio);
        lit = __builtin_bit_cast(Floats8, lw > 0.0f);
        spread_to_channels(ratio, ratios);
        spread_to_channels(lit, lits);
        for (std::size_t k = 0; k < 3; ++k) {
            Floats8 x;
            std::memcpy(&x, c + 8 * k, sizeof x);
            const Mask8 scaled = __builtin_bit_cast(Mask8, x * ratios[k]) & __builtin_bit_cast(Mask8, lits[k]);  // keep_if
            std::memcpy(c + 8 * k, &scaled, sizeof scaled);
        }
    }
    for (; i < n; ++i, c += 3) {
        const float lw = 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];  // luminance()
        float ratio;
        reinhard_ratio(lw, scale, inv_white2, ratio);
        for (std::size_t k = 0; k < 3; ++k) c[k] = keep_if(lw > 0.0f, c[k] * ratio);
    }
}

// out[i] = sum over k < taps of weights[k] * rows[k][i], for i < n: one row of
// a separable filter, each input row shifted or picked by the caller. The
// terms are added in order of k to a sum that starts at 0, as tap by tap into
// a zeroed row, but 64 floats at a time held in registers: each output float
// is stored once, not once a tap.
HDR_FRAME_LOOP void weighted_rows(float* out, const float* const* rows, const float* weights, std::size_t taps,
                                  std::size_t n) {
    constexpr std::size_t lanes = 8, vectors = 8, block = lanes * vectors;
    std::size_t i = 0;
    for (; i + block <= n; i += block) {
        Floats8 sum[vectors];
        for (Floats8& v : sum) v = Floats8{};
        for (std::size_t k = 0; k < taps; ++k)
            for (std::size_t v = 0; v < vectors; ++v) {
                Floats8 in;
                std::memcpy(&in, rows[k] + i + lanes * v, sizeof in);
                sum[v] += weights[k] * in;
            }
        std::memcpy(out + i, sum, sizeof sum);
    }
    for (; i < n; ++i) {
        float sum = 0.0f;
        for (std::size_t k = 0; k < taps; ++k) sum += weights[k] * rows[k][i];
        out[i] = sum;
    }
}

}  // namespace

float log_average_luminance(const ImageRgbF& radiance) {
    if (radiance.empty()) return 0.0f;
    const double sum = sum_log_luminance(radiance.pixels().data(), radiance.pixels().size());
    return static_cast<float>(std::exp(sum / static_cast<double>(radiance.pixels().size())));
}

ImageRgbF reinhard(ImageRgbF radiance, float key, float white, float log_average) {
    // key / L_avg; L_avg >= delta > 0 for any image the given code passes.
    const float scale = log_average > 0.0f && key > 0.0f ? key / log_average : 0.0f;
    // 1 / L_white^2: 0 for an infinite white point (the simple operator).
    const float inv_white2 = std::isfinite(white) && white > 0.0f ? 1.0f / (white * white) : 0.0f;
    // In place: `radiance` is this function's own copy (or the caller's, moved in).
    scale_by_reinhard(radiance.pixels().data(), radiance.pixels().size(), scale, inv_white2);
    return radiance;
}

float adapt_luminance(float adapted, float target, float dt, float tau) {
    if (!(tau > 0.0f) || !(adapted > 0.0f)) return target;
    const float k = 1.0f - std::exp(-dt / tau);
    return std::exp(std::log(adapted) + k * (std::log(target) - std::log(adapted)));
}

ImageRgbF gaussian_blur(const ImageRgbF& image, float sigma) {
    if (!(sigma > 0.0f) || image.empty()) return image;
    const int radius = static_cast<int>(std::ceil(3.0f * sigma));
    std::vector<float> weights(static_cast<std::size_t>(2 * radius + 1));
    double total = 0.0;
    for (int k = -radius; k <= radius; ++k) {
        const double wk = std::exp(-0.5 * (k * k) / (double(sigma) * sigma));
        weights[static_cast<std::size_t>(k + radius)] = static_cast<float>(wk);
        total += wk;
    }
    for (float& wk : weights) wk = static_cast<float>(wk / total);

    const int w = image.width(), h = image.height();
    const std::size_t row_floats = 3 * static_cast<std::size_t>(w), taps = weights.size();
    // Horizontal pass into `across`, then vertical into `out`; edges clamped.
    // Each output row is a weighted sum of input rows: for the horizontal
    // pass the row padded by its edge pixels and shifted by k, for the
    // vertical pass the rows above and below.
    // (`across` is written whole before it is read: not zeroed first.)
    const auto across = std::make_unique_for_overwrite<float[]>(row_floats * static_cast<std::size_t>(h));
    ImageRgbF out(w, h);
    std::vector<RgbF> padded(static_cast<std::size_t>(w + 2 * radius));
    std::vector<const float*> rows(taps);
    for (int y = 0; y < h; ++y) {
        const RgbF* row = &image.at(0, y);
        std::fill_n(padded.begin(), radius, row[0]);
        std::copy(row, row + w, padded.begin() + radius);
        std::fill_n(padded.begin() + radius + w, radius, row[w - 1]);
        for (std::size_t k = 0; k < taps; ++k) rows[k] = channels(&padded[k]);
        weighted_rows(&across[row_floats * static_cast<std::size_t>(y)], rows.data(), weights.data(), taps, row_floats);
    }
    for (int y = 0; y < h; ++y) {
        for (int k = -radius; k <= radius; ++k)
            rows[static_cast<std::size_t>(k + radius)] =
                &across[row_floats * static_cast<std::size_t>(std::clamp(y + k, 0, h - 1))];
        weighted_rows(channels(&out.at(0, y)), rows.data(), weights.data(), taps, row_floats);
    }
    return out;
}

ImageRgbF bright_pass(const ImageRgbF& radiance, float threshold) {
    ImageRgbF out(radiance.width(), radiance.height());
    for (std::size_t i = 0; i < radiance.pixels().size(); ++i)
        out.pixels()[i] = glm::max(radiance.pixels()[i] - threshold, RgbF(0.0f));
    return out;
}

namespace {

// One row of the box-downsampled bright pass: the sum of max(0, c - threshold)
// over `rows` full-resolution rows, column by column (column_sums; vectorised),
// then (downsample_bright) over each block of `scale` columns, divided by the
// block's pixel count: what downsample_box(bright_pass(...)) gives, summed in
// another order.
HDR_FRAME_LOOP void sum_bright_rows(const RgbF* row, int w, int rows, float threshold, RgbF* column_sums) {
    const std::size_t n = 3 * static_cast<std::size_t>(w);
    float* sum = channels(column_sums);
    const float* c = channels(row);
    // 64 columns at a time, their sums over the rows held in registers
    // (each row added in order, from 0: the same sums as row by row).
    constexpr std::size_t lanes = 8, vectors = 8, block = lanes * vectors;
    std::size_t i = 0;
    for (; i + block <= n; i += block) {
        Floats8 acc[vectors];
        for (Floats8& v : acc) v = Floats8{};
        for (int y = 0; y < rows; ++y)
            for (std::size_t v = 0; v < vectors; ++v) {
                const float* p = c + n * static_cast<std::size_t>(y) + i + lanes * v;
                if (v % 2 == 0) prefetch_ahead(p);  // two vectors a cache line
                Floats8 x;
                std::memcpy(&x, p, sizeof x);
                x -= threshold;
                // std::max(x, 0): 0 where x < 0, else x (NaN and -0 kept).
                acc[v] += __builtin_bit_cast(Floats8, __builtin_bit_cast(Mask8, x) & ~(x < 0.0f));
            }
        std::memcpy(sum + i, acc, sizeof acc);
    }
    for (; i < n; ++i) {
        float acc = 0.0f;
        for (int y = 0; y < rows; ++y) acc += std::max(c[n * static_cast<std::size_t>(y) + i] - threshold, 0.0f);
        sum[i] = acc;
    }
}

ImageRgbF downsample_bright(const ImageRgbF& radiance, float threshold, int scale) {
    const int w = radiance.width(), h = radiance.height();
    const int sw = (w + scale - 1) / scale, sh = (h + scale - 1) / scale;
    ImageRgbF small(sw, sh);
    std::vector<RgbF> column_sums(static_cast<std::size_t>(w));
    for (int sy = 0; sy < sh; ++sy) {
        const int y0 = sy * scale, rows = std::min(h, y0 + scale) - y0;
        sum_bright_rows(&radiance.at(0, y0), w, rows, threshold, column_sums.data());
        for (int sx = 0; sx < sw; ++sx) {
            const int x0 = sx * scale, x1 = std::min(w, x0 + scale);
            RgbF sum(0.0f);
            for (int x = x0; x < x1; ++x) sum += column_sums[static_cast<std::size_t>(x)];
            small.at(sx, sy) = sum / static_cast<float>((x1 - x0) * rows);
        }
    }
    return small;
}

// One small row bilinearly widened to the full width w: the horizontal half
// of upsample_bilinear (given.cpp). Full-resolution column x reads small
// columns a and b = min(a + 1, sw - 1) with weight t on b; a never decreases
// with x, so the columns come in runs of equal a (about `scale` long), and
// the difference s_b - s_a is taken once per run instead of once per column.
struct Widening {
    std::vector<int> run_end;  // for each small column a, one past its run's last column x
    std::vector<float> t;      // for each column x, the weight of b
    Widening(int w, int sw, float inv_scale) : run_end(static_cast<std::size_t>(sw), 0), t(static_cast<std::size_t>(w)) {
        for (int x = 0; x < w; ++x) {
            const float sx = std::clamp((static_cast<float>(x) + 0.5f) * inv_scale - 0.5f, 0.0f,
                                        static_cast<float>(sw - 1));
            const int a = static_cast<int>(sx);
            run_end[static_cast<std::size_t>(a)] = x + 1;
            t[static_cast<std::size_t>(x)] = sx - static_cast<float>(a);
        }
        // The last small column may be no column's a (only a b): an empty run.
        for (std::size_t a = 1; a < run_end.size(); ++a) run_end[a] = std::max(run_end[a], run_end[a - 1]);
    }
    void widen(const RgbF* small_row, std::vector<RgbF>& out) const {
        const std::size_t sw = run_end.size();
        std::size_t x = 0;
        for (std::size_t a = 0; a < sw; ++a) {
            const RgbF sa = small_row[a], d = small_row[std::min(a + 1, sw - 1)] - sa;
            for (const std::size_t end = static_cast<std::size_t>(run_end[a]); x < end; ++x) out[x] = sa + t[x] * d;
        }
    }
};

// o += strength * (top + ty (bottom - top)) over a row: the vertical half of
// the bilinear upsampling, added in place.
HDR_FRAME_LOOP void add_interpolated_row(RgbF* o, const RgbF* top, const RgbF* bottom, std::size_t n, float ty,
                                         float strength) {
    float* out = channels(o);
    const float *a = channels(top), *b = channels(bottom);
    // A cache line at a time, with the line prefetch_floats ahead asked for.
    std::size_t i = 0;
    for (; i + line_floats <= 3 * n; i += line_floats) {
        prefetch_ahead(out + i, true);
        for (std::size_t v = 0; v < line_floats; v += 8) {
            Floats8 x, y, z;
            std::memcpy(&x, out + i + v, sizeof x);
            std::memcpy(&y, a + i + v, sizeof y);
            std::memcpy(&z, b + i + v, sizeof z);
            x += strength * (y + ty * (z - y));
            std::memcpy(out + i + v, &x, sizeof x);
        }
    }
    for (; i < 3 * n; ++i) out[i] += strength * (a[i] + ty * (b[i] - a[i]));
}

}  // namespace

ImageRgbF add_glow(ImageRgbF radiance, float threshold, float sigma, float strength, int scale) {
    // The bright part is never clamped: a pixel at 1e5 glows 1e5 times more
    // than one just over the threshold. Two passes over the full image, not
    // five: the bright pass is fused into the box downsampling, the bilinear
    // upsampling into the final sum; each full-resolution row is read and
    // written once, and each small row is widened once.
    const int w = radiance.width(), h = radiance.height();
    if (scale <= 1) {
        const ImageRgbF glow = gaussian_blur(bright_pass(radiance, threshold), sigma);
        for (std::size_t i = 0; i < radiance.pixels().size(); ++i)
            radiance.pixels()[i] += strength * glow.pixels()[i];
        return radiance;
    }
    const ImageRgbF blurred = gaussian_blur(downsample_bright(radiance, threshold, scale), sigma / static_cast<float>(scale));
    const int sw = blurred.width(), sh = blurred.height();
    const float inv = 1.0f / static_cast<float>(scale);
    const Widening widening(w, sw, inv);
    std::vector<RgbF> top(static_cast<std::size_t>(w)), bottom(top.size());
    int top_row = -1, bottom_row = -1;  // the small rows `top` and `bottom` hold
    for (int y = 0; y < h; ++y) {
        const float sy = std::clamp((static_cast<float>(y) + 0.5f) * inv - 0.5f, 0.0f, static_cast<float>(sh - 1));
        const int ya = static_cast<int>(sy), yb = std::min(ya + 1, sh - 1);
        if (ya != top_row && ya == bottom_row) {  // moved down one small row: reuse it
            std::swap(top, bottom);
            std::swap(top_row, bottom_row);
        } else if (ya != top_row) {
            widening.widen(&blurred.at(0, ya), top);
            top_row = ya;
        }
        if (yb != bottom_row) {
            widening.widen(&blurred.at(0, yb), bottom);
            bottom_row = yb;
        }
        add_interpolated_row(&radiance.at(0, y), top.data(), bottom.data(), top.size(), sy - static_cast<float>(ya),
                             strength);
    }
    return radiance;
}

ImageRgbF vignette(ImageRgbF radiance, float fov) {
    if (!(fov > 0.0f)) return radiance;
    const int w = radiance.width(), h = radiance.height();
    const double f = (h / 2.0) / std::tan(fov / 2.0);
    const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (f * f);
            // cos^4(theta) with tan(theta) = d / f.
            const double c4 = 1.0 / ((1.0 + d2) * (1.0 + d2));
            radiance.at(x, y) *= static_cast<float>(c4);
        }
    return radiance;
}

}  // namespace hdr
