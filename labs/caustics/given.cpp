#include "given.h"

#include <gfx/random.h>
#include <gfx/raster.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <limits>
#include <numbers>

namespace caustics {
namespace {

// A fixed permutation of 0..255 (Perlin's construction, shuffled by a fixed
// PCG32 seed) and 256 unit gradients at evenly spaced angles.
struct NoiseTables {
    std::array<std::uint8_t, 256> perm{};
    std::array<glm::vec2, 256> gradient{};
    NoiseTables() {
        for (int i = 0; i < 256; ++i)
            perm[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
        gfx::Pcg32 rng(20261221u);
        for (std::uint32_t i = 255; i > 0; --i) std::swap(perm[i], perm[rng.below(i + 1)]);
        for (int i = 0; i < 256; ++i) {
            const double a = 2.0 * std::numbers::pi * i / 256.0;
            gradient[static_cast<std::size_t>(i)] =
                glm::vec2(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)));
        }
    }
};
const NoiseTables& noise_tables() {
    static const NoiseTables tables;
    return tables;
}

int wrap(int i, int period) {
    const int m = i % period;
    return m < 0 ? m + period : m;
}

float fade(float s) { return s * s * s * (s * (s * 6.0f - 15.0f) + 10.0f); }
float fade_derivative(float s) { return 30.0f * s * s * (s * (s - 2.0f) + 1.0f); }

}  // namespace

NoiseSample gradient_noise(float u, float v, int period, int seed) {
    if (!std::isfinite(u) || !std::isfinite(v)) return {};
    period = std::clamp(period, 1, max_cells);
    const NoiseTables& tb = noise_tables();
    // Reduce to one period first: the lattice index then fits an int for any
    // finite u, v, and the fraction keeps float's precision near the origin.
    const float pu = static_cast<float>(period);
    u -= pu * std::floor(u / pu);
    v -= pu * std::floor(v / pu);
    const float fu0 = std::floor(u), fv0 = std::floor(v);
    const int i0 = wrap(static_cast<int>(fu0), period), j0 = wrap(static_cast<int>(fv0), period);
    const int i1 = wrap(i0 + 1, period), j1 = wrap(j0 + 1, period);
    const float fu = u - fu0, fv = v - fv0;
    const auto grad = [&](int i, int j) {
        const std::uint8_t h = tb.perm[static_cast<std::uint8_t>(
            tb.perm[static_cast<std::uint8_t>(tb.perm[static_cast<std::uint8_t>(i)] + j)] + seed)];
        return tb.gradient[h];
    };
    const glm::vec2 g00 = grad(i0, j0), g10 = grad(i1, j0), g01 = grad(i0, j1), g11 = grad(i1, j1);
    // Each corner's linear ramp g . (offset from the corner), blended by the fades.
    const float n00 = glm::dot(g00, glm::vec2(fu, fv));
    const float n10 = glm::dot(g10, glm::vec2(fu - 1.0f, fv));
    const float n01 = glm::dot(g01, glm::vec2(fu, fv - 1.0f));
    const float n11 = glm::dot(g11, glm::vec2(fu - 1.0f, fv - 1.0f));
    const float s = fade(fu), t = fade(fv), ds = fade_derivative(fu), dt = fade_derivative(fv);
    // n = A + s B + t C + s t D with A..D the ramps' combinations below.
    const float b = n10 - n00, c = n01 - n00, d = n00 - n10 - n01 + n11;
    const glm::vec2 gb = g10 - g00, gc = g01 - g00, gd = g00 - g10 - g01 + g11;
    NoiseSample out;
    out.value = n00 + s * b + t * c + s * t * d;
    out.d_du = g00.x + s * gb.x + t * gc.x + s * t * gd.x + ds * (b + t * d);
    out.d_dv = g00.y + s * gb.y + t * gc.y + s * t * gd.y + dt * (c + s * d);
    return out;
}

glm::vec2 wave_direction(int k) {
    // Spread so that no two of the first four octaves move alike.
    static constexpr float angles[8] = {0.35f, 2.20f, 4.05f, 5.40f, 1.25f, 3.10f, 4.70f, 0.80f};
    const float a = angles[static_cast<std::size_t>(wrap(k, 8))];
    return {std::cos(a), std::sin(a)};
}

WaterMesh make_water_mesh(const Waves& waves, int n, float t) {
    WaterMesh m;
    m.n = std::max(n, 1);
    m.tile = waves.tile;
    const int row = m.n + 1;
    m.positions.resize(static_cast<std::size_t>(row) * static_cast<std::size_t>(row));
    m.normals.resize(m.positions.size());
    const float half = 0.5f * waves.tile;
    for (int j = 0; j < row; ++j)
        for (int i = 0; i < row; ++i) {
            const std::size_t k = static_cast<std::size_t>(j * row + i);
            const float x = -half + waves.tile * static_cast<float>(i) / static_cast<float>(m.n);
            const float z = -half + waves.tile * static_cast<float>(j) / static_cast<float>(m.n);
            if (i < m.n && j < m.n) {
                const SurfacePoint s = water_surface(waves, x, z, t);
                m.positions[k] = glm::vec3(x, s.height, z);
                m.normals[k] = s.normal;
            } else {
                // The periodic copy of vertex (i mod n, j mod n), one tile on.
                const std::size_t src = static_cast<std::size_t>((j % m.n) * row + (i % m.n));
                m.positions[k] = glm::vec3(x, m.positions[src].y, z);
                m.normals[k] = m.normals[src];
            }
        }
    m.indices.reserve(static_cast<std::size_t>(m.n) * static_cast<std::size_t>(m.n) * 6);
    for (int j = 0; j < m.n; ++j)
        for (int i = 0; i < m.n; ++i) {
            // a (i, j), b (i + 1, j), c (i + 1, j + 1), d (i, j + 1): seen from
            // above (x right, -z up), a d c and a c b run counter-clockwise.
            const auto a = static_cast<std::uint32_t>(j * row + i), b = a + 1;
            const auto d = static_cast<std::uint32_t>((j + 1) * row + i), c = d + 1;
            for (std::uint32_t v : {a, d, c, a, c, b}) m.indices.push_back(v);
        }
    return m;
}

LightRay light_ray(const Light& light, const glm::vec3& p) {
    LightRay r;
    const glm::vec3 l(light.position);
    if (light.position.w == 0.0f) {
        const float len = glm::length(l);
        if (!(len > 0.0f) || !std::isfinite(len)) return r;
        r.direction = -l / len;
        r.irradiance = light.strength;
        return r;
    }
    const glm::vec3 v = p - l / light.position.w;
    const float r2 = glm::dot(v, v);
    if (!(r2 > 0.0f) || !std::isfinite(r2)) return r;
    r.direction = v / std::sqrt(r2);
    r.irradiance = light.strength / r2;
    return r;
}

glm::dvec2 floor_to_window(const glm::vec3& p, float tile, int width, int height) {
    return {(static_cast<double>(p.x) / tile + 0.5) * width - 0.5,
            (0.5 - static_cast<double>(p.z) / tile) * height - 0.5};
}

bool rasterize_periodic(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, int width,
                        int height, const std::function<void(int, int)>& emit) {
    if (width <= 0 || height <= 0) return false;
    const double x_min = std::min({a.x, b.x, c.x}), x_max = std::max({a.x, b.x, c.x});
    const double y_min = std::min({a.y, b.y, c.y}), y_max = std::max({a.y, b.y, c.y});
    // Also false for NaN, whose comparisons all fail.
    if (!(x_max - x_min <= width && y_max - y_min <= height)) return false;
    if (!(std::abs(x_min) < 1e9 && std::abs(y_min) < 1e9)) return false;
    // The image spans [-1/2, size - 1/2) in window space: copy k covers the
    // triangle moved by -k size, for each k whose shifted box meets it.
    const auto first = [](double lo, int size) {
        return static_cast<int>(std::floor((lo + 0.5) / size));
    };
    const int kx0 = first(x_min, width), kx1 = first(x_max, width);
    const int ky0 = first(y_min, height), ky1 = first(y_max, height);
    const auto emit_pixel = [&](int x, int y, float) { emit(x, y); };
    for (int ky = ky0; ky <= ky1; ++ky)
        for (int kx = kx0; kx <= kx1; ++kx) {
            const double dx = -static_cast<double>(kx) * width,
                         dy = -static_cast<double>(ky) * height;
            const gfx::WindowVertex<float> wa{a.x + dx, a.y + dy, 0.0f},
                wb{b.x + dx, b.y + dy, 0.0f}, wc{c.x + dx, c.y + dy, 0.0f};
            gfx::rasterize(wa, wb, wc, width, height, emit_pixel);
        }
    return true;
}

RgbF sample_map(const ImageRgbF& map, float tile, float x, float z) {
    const int w = map.width(), h = map.height();
    if (w == 0 || h == 0) return RgbF(0.0f);
    const glm::dvec2 p = floor_to_window(glm::vec3(x, 0.0f, z), tile, w, h);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return RgbF(0.0f);
    const double fx0 = std::floor(p.x), fy0 = std::floor(p.y);
    const float tx = static_cast<float>(p.x - fx0), ty = static_cast<float>(p.y - fy0);
    // Wrap in double before any conversion to int.
    const auto wrap_d = [](double i, int size) {
        const double m = std::fmod(i, static_cast<double>(size));
        return static_cast<int>(m < 0 ? m + size : m);
    };
    const int x0 = wrap_d(fx0, w), x1 = wrap_d(fx0 + 1, w), y0 = wrap_d(fy0, h),
              y1 = wrap_d(fy0 + 1, h);
    const auto at = [&](int xx, int yy) { return map.at(xx, gfx::window_y_to_row(yy, h)); };
    const RgbF bottom = at(x0, y0) + tx * (at(x1, y0) - at(x0, y0));
    const RgbF top = at(x0, y1) + tx * (at(x1, y1) - at(x0, y1));
    return bottom + ty * (top - bottom);
}

ImageRgbF make_caustic_map(const WaterMesh& mesh, const Light& light, float ior, int width,
                           int height, float max_concentration, const RgbF& channels) {
    ImageRgbF map(width, height);
    std::vector<FloorHit> hits(mesh.positions.size());
    for (std::size_t i = 0; i < hits.size(); ++i)
        hits[i] = refract_to_floor(light, mesh.positions[i], mesh.normals[i], ior);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t* idx = &mesh.indices[3 * t];
        if (!hits[idx[0]].valid || !hits[idx[1]].valid || !hits[idx[2]].valid) continue;
        const glm::vec3 surface[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]],
                                      mesh.positions[idx[2]]};
        const glm::vec3 floor[3] = {hits[idx[0]].position, hits[idx[1]].position,
                                    hits[idx[2]].position};
        const LightRay ray = light_ray(light, (surface[0] + surface[1] + surface[2]) / 3.0f);
        const float e = triangle_irradiance(surface, floor, ray, max_concentration);
        if (e == 0.0f) continue;  // NaN goes on, to show in the map
        splat_triangle(map, floor, mesh.tile, e * channels);
    }
    return map;
}

ImageRgbF make_caustic_map_rgb(const WaterMesh& mesh, const Light& light, const glm::vec3& ior,
                               int width, int height, float max_concentration) {
    if (ior.r == ior.g && ior.g == ior.b)
        return make_caustic_map(mesh, light, ior.g, width, height, max_concentration);
    ImageRgbF map(width, height);
    for (int c = 0; c < 3; ++c) {
        RgbF mask(0.0f);
        mask[c] = 1.0f;
        const ImageRgbF one =
            make_caustic_map(mesh, light, ior[c], width, height, max_concentration, mask);
        for (std::size_t i = 0; i < map.pixels().size(); ++i)
            map.pixels()[i][c] = one.pixels()[i][c];
    }
    return map;
}

RgbF floor_albedo(float x, float z) {
    const float size = 0.5f, grout = 0.03f;
    const float u = x / size - std::floor(x / size), v = z / size - std::floor(z / size);
    const float edge = std::min(std::min(u, 1.0f - u), std::min(v, 1.0f - v)) * size;
    if (!(edge >= 0.5f * grout)) return RgbF(0.18f, 0.22f, 0.26f);  // grout (and NaN)
    return RgbF(0.55f, 0.78f, 0.82f);
}

RgbF sky_radiance(const glm::vec3& dir, const Light& light) {
    const float len = glm::length(dir);
    if (!(len > 0.0f) || !std::isfinite(len)) return RgbF(0.0f);
    const glm::vec3 d = dir / len;
    if (d.y < 0.0f) return RgbF(0.10f, 0.11f, 0.12f);  // the pool's surround, below the horizon
    const float up = d.y;
    RgbF sky =
        RgbF(0.85f, 0.92f, 1.0f) + up * (RgbF(0.22f, 0.42f, 0.85f) - RgbF(0.85f, 0.92f, 1.0f));
    if (light.position.w == 0.0f) {
        const float l = glm::length(glm::vec3(light.position));
        if (l > 0.0f && std::isfinite(l)) {
            const float c = std::max(0.0f, glm::dot(d, glm::vec3(light.position) / l));
            sky += light.strength * (RgbF(20.0f, 18.0f, 14.0f) * std::pow(c, 2000.0f) +
                                     RgbF(0.6f, 0.5f, 0.3f) * std::pow(c, 40.0f));
        }
    }
    return sky;
}

RgbF water_transmittance(float length) {
    const float l = std::max(length, 0.0f);
    if (!std::isfinite(l)) return RgbF(0.0f);
    return {std::exp(-0.30f * l), std::exp(-0.06f * l), std::exp(-0.035f * l)};
}

ImageRgbF render_pool(const WaterMesh& mesh, const PoolView& view, const gfx::Camera& camera,
                      int width, int height, bool dispersion) {
    struct Attributes {
        glm::vec3 position;
        glm::vec3 normal;
    };
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> depth(count, std::numeric_limits<float>::infinity());
    std::vector<Attributes> nearest(count);
    const glm::mat4 vp =
        camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view();
    gfx::ClipOptions options;  // near clipping, perspective-correct
    // Tiles around the camera's target: the default view sees about four
    // tiles across; tiles out of view cost their vertices' transform only.
    const int reach = 3;
    const float tile = mesh.tile;
    const int cx = static_cast<int>(std::lround(camera.target.x / tile));
    const int cz = static_cast<int>(std::lround(camera.target.z / tile));
    std::vector<gfx::ClipVertex<Attributes>> clip(mesh.positions.size());
    for (int tz = cz - reach; tz <= cz + reach; ++tz)
        for (int tx = cx - reach; tx <= cx + reach; ++tx) {
            const glm::vec3 offset(static_cast<float>(tx) * tile, 0.0f,
                                   static_cast<float>(tz) * tile);
            for (std::size_t i = 0; i < clip.size(); ++i) {
                const glm::vec3 p = mesh.positions[i] + offset;
                clip[i].position = glm::dvec4(vp * glm::vec4(p, 1.0f));
                clip[i].attr = {p, mesh.normals[i]};
            }
            for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
                const std::uint32_t* idx = &mesh.indices[3 * t];
                gfx::rasterize_clip(clip[idx[0]], clip[idx[1]], clip[idx[2]], width, height,
                                    options, [&](int x, int y, float z, const Attributes& a) {
                                        const std::size_t k = static_cast<std::size_t>(
                                                                  gfx::window_y_to_row(y, height)) *
                                                                  static_cast<std::size_t>(width) +
                                                              static_cast<std::size_t>(x);
                                        if (!(z < depth[k])) return;  // NDC z: smaller is nearer
                                        depth[k] = z;
                                        nearest[k] = a;
                                    });
            }
        }
    ImageRgbF out(width, height);
    const glm::mat4 inverse_vp = glm::inverse(vp);
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x) {
            const std::size_t k = static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(x);
            if (std::isfinite(depth[k])) {
                const glm::vec3 n = nearest[k].normal;
                const float len = glm::length(n);
                const glm::vec3 unit =
                    len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
                out.at(x, row) =
                    dispersion ? shade_water_dispersed(view, camera.eye, nearest[k].position, unit)
                               : shade_water(view, camera.eye, nearest[k].position, unit);
                continue;
            }
            // No water here: the sky, along the pixel centre's ray.
            const float nx =
                (2.0f * static_cast<float>(x) + 1.0f) / static_cast<float>(width) - 1.0f;
            const float ny =
                1.0f - (2.0f * static_cast<float>(row) + 1.0f) / static_cast<float>(height);
            const glm::vec4 far = inverse_vp * glm::vec4(nx, ny, 1.0f, 1.0f);
            out.at(x, row) = sky_radiance(glm::vec3(far) / far.w - camera.eye, view.light);
        }
    return out;
}

gfx::ImageRgba8 to_display_8bit(const ImageRgbF& radiance, float exposure) {
    gfx::ImageRgba8 out(radiance.width(), radiance.height());
    for (std::size_t i = 0; i < radiance.pixels().size(); ++i) {
        glm::vec4 c(1.0f);
        for (int ch = 0; ch < 3; ++ch) {
            const float v = radiance.pixels()[i][ch];
            c[ch] = std::isfinite(v)
                        ? gfx::srgb_encode(1.0f - std::exp(-exposure * std::max(v, 0.0f)))
                        : 0.0f;
        }
        out.pixels()[i] = gfx::to_rgba8(c);
    }
    return out;
}

}  // namespace caustics
