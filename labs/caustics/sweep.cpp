// The caustics lab's --sweep: the caustic map's error against run time, by
// the mesh method (the lab's: the water mesh refracted, triangles
// rasterized) at water meshes from 32^2 to 1024^2 cells, and by photon
// tracing (random points of the same surface, each ray refracted and binned
// on the floor) at photon counts from 2^14 to 2^22, both against a
// photon-traced reference with many more photons, whose own noise is stated.
#include <gfx/error.h>
#include <gfx/random.h>
#include <gfx/sweep.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "given.h"
#include "scenes.h"

namespace caustics {
namespace {

struct PhotonMap {
    ImageRgbF map;
    double noise_rms = 0.0;  // the estimate's standard deviation, RMS over pixels
};

PhotonMap trace_photons(const Setup& s, int width, int height, long long photons,
                        std::uint64_t seed) {
    const float tile = s.waves.tile;
    const double pixel_area =
        (static_cast<double>(tile) / width) * (static_cast<double>(tile) / height);
    const double share =
        static_cast<double>(tile) * tile / static_cast<double>(std::max(photons, 1LL));
    std::vector<double> sum(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                            0.0);
    std::vector<double> sum_sq(sum.size(), 0.0);
    gfx::Pcg32 rng(seed);
    for (long long i = 0; i < photons; ++i) {
        const float x = (rng.next_float() - 0.5f) * tile, z = (rng.next_float() - 0.5f) * tile;
        const SurfacePoint sp = water_surface(s.waves, x, z, s.t);
        const glm::vec3 p(x, sp.height, z);
        const LightRay ray = light_ray(s.light, p);
        // The light crossing this photon's share of the surface: its flux
        // through the surface element over dx dz, whose vector area is
        // (-h_x, 1, -h_z) dx dz = n / n_y dx dz.
        const float across = -glm::dot(ray.direction, sp.normal) / sp.normal.y;
        if (!(across > 0.0f)) continue;
        const FloorHit hit = refract_to_floor(s.light, p, sp.normal, s.ior);
        if (!hit.valid) continue;
        const glm::dvec2 w = floor_to_window(hit.position, tile, width, height);
        // Pixel (x, y) covers window [x - 1/2, x + 1/2); wrap around the tile.
        const double fx = std::floor(w.x + 0.5), fy = std::floor(w.y + 0.5);
        if (!std::isfinite(fx) || !std::isfinite(fy)) continue;
        const auto wrap = [](double v, int n) {
            const double m = std::fmod(v, static_cast<double>(n));
            return static_cast<int>(m < 0 ? m + n : m);
        };
        const int px = wrap(fx, width), py = wrap(fy, height);
        const double e = ray.irradiance * static_cast<double>(across) * share / pixel_area;
        const std::size_t k = static_cast<std::size_t>(gfx::window_y_to_row(py, height)) *
                                  static_cast<std::size_t>(width) +
                              static_cast<std::size_t>(px);
        sum[k] += e;
        sum_sq[k] += e * e;
    }
    PhotonMap out;
    out.map = ImageRgbF(width, height);
    double variance = 0.0;
    for (std::size_t k = 0; k < sum.size(); ++k) {
        out.map.pixels()[k] = RgbF(static_cast<float>(sum[k]));
        variance += sum_sq[k];  // a pixel's sum of N weighted hits: variance about sum of w^2
    }
    out.noise_rms = std::sqrt(variance / static_cast<double>(sum.size()));
    return out;
}

// The mean of each factor x factor block (width and height divisible by factor).
ImageRgbF box_down(const ImageRgbF& img, int factor) {
    ImageRgbF out(img.width() / factor, img.height() / factor);
    for (int row = 0; row < out.height(); ++row)
        for (int x = 0; x < out.width(); ++x) {
            RgbF s(0.0f);
            for (int j = 0; j < factor; ++j)
                for (int i = 0; i < factor; ++i) s += img.at(x * factor + i, row * factor + j);
            out.at(x, row) = s / static_cast<float>(factor * factor);
        }
    return out;
}

double mean_of(const ImageRgbF& img) {
    double s = 0.0;
    for (const RgbF& p : img.pixels()) s += (static_cast<double>(p.r) + p.g + p.b) / 3.0;
    return s / static_cast<double>(std::max<std::size_t>(img.pixels().size(), 1));
}

// Where two error-against-time curves cross, in log-log (both piecewise
// linear there): the first time of the overlap where their order flips.
std::string crossing(const std::vector<gfx::SweepRow>& a, const std::vector<gfx::SweepRow>& b) {
    const auto at = [](const std::vector<gfx::SweepRow>& c, double log_t, double* log_e) {
        for (std::size_t i = 0; i + 1 < c.size(); ++i) {
            const double t0 = std::log(c[i].time_ms), t1 = std::log(c[i + 1].time_ms);
            if (!(std::min(t0, t1) <= log_t && log_t <= std::max(t0, t1)) || t0 == t1) continue;
            const double f = (log_t - t0) / (t1 - t0);
            *log_e = std::log(c[i].error) + f * (std::log(c[i + 1].error) - std::log(c[i].error));
            return true;
        }
        return false;
    };
    double lo = -1e300, hi = 1e300;
    for (const auto* c : {&a, &b}) {
        double cmin = 1e300, cmax = -1e300;
        for (const gfx::SweepRow& r : *c) {
            cmin = std::min(cmin, std::log(r.time_ms));
            cmax = std::max(cmax, std::log(r.time_ms));
        }
        lo = std::max(lo, cmin);
        hi = std::min(hi, cmax);
    }
    if (!(lo < hi)) return "they do not cross: they do not overlap in time";
    const int steps = 400;
    double previous = 0.0;
    std::string found;
    for (int i = 0; i <= steps; ++i) {
        const double lt = lo + (hi - lo) * i / steps;
        double ea = 0.0, eb = 0.0;
        if (!at(a, lt, &ea) || !at(b, lt, &eb)) continue;
        const double d = ea - eb;
        if (previous != 0.0 && d != 0.0 && (d > 0) != (previous > 0)) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "%sthey cross at about %.3g ms (error %.3g), %s below after it",
                          found.empty() ? "" : "; ", std::exp(lt), std::exp(0.5 * (ea + eb)),
                          d < 0 ? a.front().series.c_str() : b.front().series.c_str());
            found += text;
        }
        if (d != 0.0) previous = d;
    }
    if (!found.empty()) return found;
    char text[200];
    std::snprintf(text, sizeof text,
                  "they do not cross between %.3g and %.3g ms: %s is below there", std::exp(lo),
                  std::exp(hi), previous < 0 ? a.front().series.c_str() : b.front().series.c_str());
    return text;
}

}  // namespace

ImageRgbF photon_map(const Setup& setup, int width, int height, long long photons,
                     std::uint64_t seed) {
    return trace_photons(setup, width, height, photons, seed).map;
}

gfx::SweepTable caustic_sweep(const gfx::RenderRequest& rq) {
    gfx::Params params = rq.params;
    if (!params.has("water")) params.set("water", "rough");
    if (!params.has("t")) params.set("t", "1");
    const Setup s = read_setup(params);
    const auto read_int = [&](const char* key, int fallback, int lo, int hi) {
        const int v = params.get_int(key, fallback);
        if (v < lo || v > hi)
            throw gfx::InputError(std::string("--param ") + key +
                                  ": expected a whole number from " + std::to_string(lo) + " to " +
                                  std::to_string(hi));
        return v;
    };
    const int bins = read_int("bins", 64, 4, 1024);
    // The mesh method's maps at bins * this per side, boxed down to the bins:
    // the map's pixels sample the irradiance at their centres, so this sets
    // how finely a caustic line is seen, whatever the mesh.
    const int coarse_samples = read_int("supersample", 4, 1, 16);
    const int fine_samples = read_int("fine_supersample", 16, 1, 32);
    const int max_mesh = read_int("max_mesh", 1024, 32, 2048);
    const int min_photons_log2 = read_int("min_photons_log2", 14, 8, 30);
    const int max_photons_log2 = read_int("max_photons_log2", 22, 8, 30);
    const int reference_log2 = read_int("reference_photons_log2", 24, 8, 30);
    const int runs = read_int("runs", 3, 1, 100);
    for (const std::string& key : params.unread())
        throw gfx::InputError("--param " + key + ": not a parameter of the sweep");

    const PhotonMap reference = trace_photons(s, bins, bins, 1LL << reference_log2, 0x5eedULL);
    const double mean = std::max(mean_of(reference.map), 1e-30);
    gfx::SweepTable table;
    char title[320];
    std::snprintf(title, sizeof title,
                  "Caustic map, %s water, t = %g, %dx%d bins: reference 2^%d photons, noise %.2g%%",
                  params.get_string("water", "rough").c_str(), static_cast<double>(s.t), bins, bins,
                  reference_log2, 100.0 * reference.noise_rms / mean);
    table.title = title;
    table.error_name = "RMS error / mean irradiance, against the reference";

    std::vector<std::vector<gfx::SweepRow>> mesh_series;
    for (int supersample : {coarse_samples, fine_samples}) {
        std::vector<gfx::SweepRow>& rows = mesh_series.emplace_back();
        const int size = bins * supersample;
        const std::string series = "mesh, map " + std::to_string(size) + "^2";  // boxed to the bins
        for (int n = 32; n <= max_mesh; n *= 2) {
            ImageRgbF map;
            const double ms = gfx::median_time_ms(
                [&] {
                    const WaterMesh mesh = make_water_mesh(s.waves, n, s.t);
                    map = box_down(
                        make_caustic_map(mesh, s.light, s.ior, size, size, s.max_concentration),
                        supersample);
                },
                runs);
            rows.push_back({series, "mesh " + std::to_string(n) + "^2", static_cast<double>(n),
                            gfx::rms_error(map, reference.map) / mean, ms});
        }
    }
    std::vector<gfx::SweepRow> photon_rows;
    for (int k = min_photons_log2; k <= max_photons_log2; k += 2) {
        ImageRgbF map;
        const double ms = gfx::median_time_ms(
            [&] {
                map = trace_photons(s, bins, bins, 1LL << k, 0xfaceULL + static_cast<unsigned>(k))
                          .map;
            },
            runs);
        photon_rows.push_back({"photon tracing", "2^" + std::to_string(k) + " photons",
                               std::ldexp(1.0, k), gfx::rms_error(map, reference.map) / mean, ms});
    }
    for (const std::vector<gfx::SweepRow>& rows : mesh_series)
        table.rows.insert(table.rows.end(), rows.begin(), rows.end());
    table.rows.insert(table.rows.end(), photon_rows.begin(), photon_rows.end());
    std::printf("reference: 2^%d photons, noise %.3g%% RMS of the mean irradiance %.4g\n",
                reference_log2, 100.0 * reference.noise_rms / mean, mean);
    for (const std::vector<gfx::SweepRow>& rows : mesh_series)
        std::printf("%s against photon tracing: %s\n", rows.front().series.c_str(),
                    crossing(rows, photon_rows).c_str());
    return table;
}

}  // namespace caustics
