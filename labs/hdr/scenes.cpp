#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gfx/error.h>
#include <gfx/mesh.h>

#include "assets.h"
#include "given.h"

namespace hdr {
namespace {

constexpr float pi = std::numbers::pi_v<float>;

bool is_file_name(const std::string& name) {
    return name.find('.') != std::string::npos || name.find('/') != std::string::npos;
}

// The scene's input: a generated image at the requested size, or a file
// (any of .hdr, .pfm, .exr, .png) at its own size. Cleaned, with a warning.
ImageRgbF input_image(const gfx::RenderRequest& rq, const std::string& fallback) {
    const std::string name = rq.params.get_string("image", fallback);
    ImageRgbF img;
    if (is_file_name(name)) {
        img = gfx::load_float_image(name);
    } else if (name == "chart") {
        img = make_chart(rq.width, rq.height, rq.params.get_float("lo", 1e-4f),
                         rq.params.get_float("hi", 1e4f));
    } else {
        img = make_asset(name, rq.width, rq.height);
    }
    if (rq.params.get_bool("bad_pixels", false)) img = with_bad_pixels(img);
    sanitize_with_warning(img, "input image " + name);
    return img;
}

// An environment map, w x w/2 texels (param env_width, default 256).
ImageRgbF input_env(const gfx::RenderRequest& rq, const std::string& fallback) {
    const std::string name = rq.params.get_string("env", fallback);
    ImageRgbF env;
    if (is_file_name(name)) {
        env = gfx::load_float_image(name);
    } else {
        const int w = rq.params.get_int("env_width", 256);
        if (w < 2 || w > 4096 || w % 2 != 0)
            throw gfx::InputError("--param env_width=" + std::to_string(w) + ": expected an even number from 2 to 4096");
        env = make_asset(name, w, w / 2);
    }
    sanitize_with_warning(env, "environment " + name);
    return env;
}

float positive_param(const gfx::Params& p, const std::string& key, float fallback) {
    const float v = p.get_float(key, fallback);
    if (!(v >= 0.0f))
        throw gfx::InputError("--param " + key + ": must be a number >= 0");
    return v;
}

// white: a number > 0, or absent / "inf" for the simple operator.
float white_param(const gfx::Params& p) {
    const std::string s = p.get_string("white", "inf");
    if (s == "inf") return std::numeric_limits<float>::infinity();
    const float v = p.get_float("white", 0.0f);
    if (!(v > 0.0f)) throw gfx::InputError("--param white=" + s + ": expected a number > 0 or inf");
    return v;
}

int scale_param(const gfx::Params& p) {
    const int s = p.get_int("scale", 1);
    if (s != 1 && s != 2 && s != 4 && s != 8)
        throw gfx::InputError("--param scale=" + std::to_string(s) + ": expected 1, 2, 4 or 8");
    return s;
}

gfx::Frame tone_mapped(const ImageRgbF& radiance, const gfx::Params& p) {
    const float key = positive_param(p, "key", 0.18f);
    const float white = white_param(p);
    return to_display_8bit(reinhard(radiance, key, white, log_average_luminance(radiance)));
}

// ---- the scenes ---------------------------------------------------------------

gfx::Frame render_asset(const gfx::RenderRequest& rq) {
    return input_image(rq, "sky");
}

gfx::Frame render_exposure(const gfx::RenderRequest& rq) {
    const ImageRgbF img = input_image(rq, "chart");
    const float t = positive_param(rq.params, "t", 1.0f);
    const Response f = response_by_name(rq.params.get_string("curve", "srgb"));
    return to_8bit(expose(img, t, f));
}

gfx::Frame render_reinhard(const gfx::RenderRequest& rq) {
    return tone_mapped(input_image(rq, "sky"), rq.params);
}

// Walking out of a tunnel: the scene is 1/1000 as bright until frame
// `switch_frame`, then full brightness; the eye starts adapted to the dark.
gfx::Frame render_auto_exposure(const gfx::RenderRequest& rq) {
    const ImageRgbF bright = input_image(rq, "sky");
    const int frames = rq.params.get_int("frame", 10);
    const int switch_frame = rq.params.get_int("switch_frame", 1);
    const float dt = positive_param(rq.params, "dt", 1.0f / 30.0f);
    const float tau = positive_param(rq.params, "tau", 0.5f);
    const float key = positive_param(rq.params, "key", 0.18f);
    const float white = white_param(rq.params);
    if (frames < 0 || frames > 1000) throw gfx::InputError("--param frame: expected 0 to 1000");
    ImageRgbF dark = bright;
    for (RgbF& p : dark.pixels()) p *= 1e-3f;
    float adapted = log_average_luminance(dark);
    for (int k = 1; k <= frames; ++k)
        adapted = adapt_luminance(adapted, log_average_luminance(k < switch_frame ? dark : bright), dt, tau);
    const ImageRgbF& shown = frames < switch_frame ? dark : bright;
    return to_display_8bit(reinhard(shown, key, white, adapted));
}

gfx::Frame render_blur(const gfx::RenderRequest& rq) {
    return gaussian_blur(input_image(rq, "chart"), positive_param(rq.params, "sigma", 3.0f));
}

gfx::Frame render_glow(const gfx::RenderRequest& rq) {
    const ImageRgbF img = input_image(rq, "sky");
    const float threshold = positive_param(rq.params, "threshold", 1.0f);
    const float sigma = positive_param(rq.params, "sigma", 4.0f);
    const float strength = positive_param(rq.params, "strength", 0.05f);
    return add_glow(img, threshold, sigma, strength, scale_param(rq.params));
}

gfx::Frame render_vignette(const gfx::RenderRequest& rq) {
    return vignette(input_image(rq, "studio"), positive_param(rq.params, "fov", 60.0f) * pi / 180.0f);
}

// The whole display chain: glow, vignette, then Reinhard, then 8 bits.
gfx::Frame render_post(const gfx::RenderRequest& rq) {
    const ImageRgbF img = input_image(rq, "sky");
    const ImageRgbF glowing = add_glow(img, positive_param(rq.params, "threshold", 1.0f),
                                       positive_param(rq.params, "sigma", 4.0f),
                                       positive_param(rq.params, "strength", 0.05f), scale_param(rq.params));
    const ImageRgbF vignetted = vignette(glowing, positive_param(rq.params, "fov", 60.0f) * pi / 180.0f);
    return tone_mapped(vignetted, rq.params);
}

// HDR radiance of the Fresnel scene; the caller exposes it (or not).
ImageRgbF fresnel_radiance(const gfx::RenderRequest& rq) {
    const ImageRgbF env = input_env(rq, "sky");
    const float f0 = positive_param(rq.params, "f0", 0.04f);
    const float p = positive_param(rq.params, "p", 5.0f);
    const std::vector<SurfaceHit> hits = cast_rays(rq.params.get_string("object", "sphere"), rq.width, rq.height);
    ImageRgbF out(rq.width, rq.height);
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const SurfaceHit& h = hits[i];
        out.pixels()[i] = h.hit ? fresnel_reflection(env, h.normal, h.to_eye, f0, p) : sample_env(env, h.ray);
    }
    return out;
}

// The output: HDR radiance (output=hdr), or exposed with time t through a
// response curve into 8 bits (output=exposed, the default): exposure after.
gfx::Frame hdr_or_exposed(const ImageRgbF& radiance, const gfx::Params& p) {
    const std::string output = p.get_string("output", "exposed");
    if (output == "hdr") return radiance;
    if (output != "exposed") throw gfx::InputError("--param output=" + output + ": expected hdr or exposed");
    return to_8bit(expose(radiance, positive_param(p, "t", 0.5f), response_by_name(p.get_string("curve", "srgb"))));
}

gfx::Frame render_fresnel(const gfx::RenderRequest& rq) {
    return hdr_or_exposed(fresnel_radiance(rq), rq.params);
}

ImageRgbF irradiance_map(const ImageRgbF& env, const std::string& method, int env_width, int width,
                         int height) {
    const ImageRgbF small = downsample_env(env, env_width, env_width / 2);
    if (method == "brute") return irradiance_brute(small, width, height);
    if (method != "sh") throw gfx::InputError("--param method=" + method + ": expected brute or sh");
    const SH9 sh = project_sh(small);
    ImageRgbF out(width, height);
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x) out.at(x, row) = sh_irradiance(sh, texel_direction(x, row, width, height));
    return out;
}

int small_env_width(const gfx::Params& p, const ImageRgbF& env) {
    const int w = p.get_int("small_width", 32);
    if (w < 2 || w % 2 != 0 || env.width() % w != 0 || env.height() % (w / 2) != 0)
        throw gfx::InputError("--param small_width=" + std::to_string(w) +
                              ": expected an even divisor of the environment's width " + std::to_string(env.width()));
    return w;
}

// The irradiance map itself, in the environment's layout, at the output size.
gfx::Frame render_irradiance(const gfx::RenderRequest& rq) {
    const ImageRgbF env = input_env(rq, "sky");
    return irradiance_map(env, rq.params.get_string("method", "sh"), small_env_width(rq.params, env), rq.width,
                          rq.height);
}

// A white diffuse object (albedo 0.8) lit by the environment: radiance
// albedo / pi * E(n), E looked up in a 64 x 32 irradiance map.
gfx::Frame render_diffuse(const gfx::RenderRequest& rq) {
    const ImageRgbF env = input_env(rq, "studio");
    const ImageRgbF irr = irradiance_map(env, rq.params.get_string("method", "sh"), small_env_width(rq.params, env), 64, 32);
    const std::vector<SurfaceHit> hits = cast_rays(rq.params.get_string("object", "sphere"), rq.width, rq.height);
    ImageRgbF out(rq.width, rq.height);
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const SurfaceHit& h = hits[i];
        out.pixels()[i] = h.hit ? (0.8f / pi) * sample_env(irr, h.normal) : sample_env(env, h.ray);
    }
    return hdr_or_exposed(out, rq.params);
}

// ---- ray casting ----------------------------------------------------------------

struct Tri {
    glm::vec3 p[3];
    glm::vec3 n[3];
};

const std::vector<Tri>& torus_triangles() {
    static const std::vector<Tri> tris = [] {
        gfx::Mesh m = gfx::make_torus(0.75f, 0.32f, 48, 24);
        gfx::transform(m, glm::rotate(glm::mat4(1.0f), 1.1f, glm::vec3(1.0f, 0.0f, 0.3f)));
        std::vector<Tri> out;
        for (std::size_t t = 0; t < m.triangle_count(); ++t) {
            Tri tri;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = m.indices[3 * t + static_cast<std::size_t>(k)];
                tri.p[k] = m.positions[i];
                tri.n[k] = m.normals[i];
            }
            out.push_back(tri);
        }
        return out;
    }();
    return tris;
}

}  // namespace

std::vector<SurfaceHit> cast_rays(const std::string& object, int width, int height) {
    const bool sphere = object == "sphere";
    if (!sphere && object != "mesh") throw gfx::InputError("--param object=" + object + ": expected sphere or mesh");
    // Eye at (0, 0, 3.2) looking down -z, 45 degree vertical field of view.
    const glm::vec3 eye(0.0f, 0.0f, 3.2f);
    const float tan_half = std::tan(22.5f * pi / 180.0f);
    std::vector<SurfaceHit> hits(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    const std::vector<Tri>* tris = sphere ? nullptr : &torus_triangles();
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x) {
            // Pixel centres; y up in the camera, rows from the top.
            const float sx = (2.0f * (x + 0.5f) / width - 1.0f) * tan_half * width / height;
            const float sy = (1.0f - 2.0f * (row + 0.5f) / height) * tan_half;
            const glm::vec3 d = glm::normalize(glm::vec3(sx, sy, -1.0f));
            SurfaceHit& h = hits[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
            h.ray = d;
            h.to_eye = -d;
            if (sphere) {
                // |eye + t d|^2 = 1: t^2 + 2 b t + c = 0.
                const float b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1.0f;
                const float disc = b * b - c;
                if (disc < 0.0f) continue;
                const float t = -b - std::sqrt(disc);
                if (t <= 0.0f) continue;
                h.hit = true;
                h.normal = glm::normalize(eye + t * d);
                continue;
            }
        }
    if (sphere) return hits;
    // The mesh: each triangle tested only against the pixels of its screen
    // bounding box (every corner is in front of the eye), nearest hit kept.
    std::vector<float> nearest(hits.size(), std::numeric_limits<float>::infinity());
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    auto to_pixel = [&](const glm::vec3& p) {
        const glm::vec3 q = p - eye;
        const float px = (q.x / (-q.z * tan_half * aspect) + 1.0f) * 0.5f * width - 0.5f;
        const float py = (1.0f - q.y / (-q.z * tan_half)) * 0.5f * height - 0.5f;
        return glm::vec2(px, py);
    };
    for (const Tri& tri : *tris) {
        glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-lo);
        for (const glm::vec3& p : tri.p) {
            const glm::vec2 q = to_pixel(p);
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
        const int x0 = std::max(0, static_cast<int>(std::floor(lo.x)) - 1);
        const int x1 = std::min(width - 1, static_cast<int>(std::ceil(hi.x)) + 1);
        const int r0 = std::max(0, static_cast<int>(std::floor(lo.y)) - 1);
        const int r1 = std::min(height - 1, static_cast<int>(std::ceil(hi.y)) + 1);
        const glm::vec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
        const glm::vec3 tv = eye - tri.p[0];
        for (int row = r0; row <= r1; ++row)
            for (int x = x0; x <= x1; ++x) {
                const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
                SurfaceHit& h = hits[i];
                const glm::vec3 d = h.ray;
                // Moller-Trumbore.
                const glm::vec3 pv = glm::cross(d, e2);
                const float det = glm::dot(e1, pv);
                if (std::abs(det) < 1e-12f) continue;
                const float inv = 1.0f / det;
                const float u = glm::dot(tv, pv) * inv;
                if (u < 0.0f || u > 1.0f) continue;
                const glm::vec3 qv = glm::cross(tv, e1);
                const float v = glm::dot(d, qv) * inv;
                if (v < 0.0f || u + v > 1.0f) continue;
                const float t = glm::dot(e2, qv) * inv;
                if (t <= 1e-4f || t >= nearest[i]) continue;
                nearest[i] = t;
                h.hit = true;
                const glm::vec3 n = glm::normalize((1.0f - u - v) * tri.n[0] + u * tri.n[1] + v * tri.n[2]);
                h.normal = glm::dot(n, d) > 0.0f ? -n : n;  // face the eye
            }
    }
    return hits;
}

std::vector<float> camera_curve_table() {
    // f(X) = X^0.6 / (X^0.6 + (1 - X)^0.6 * 0.35)... sampled: a toe, a long
    // mid-tone and a soft shoulder, increasing from 0 to 1.
    std::vector<float> t;
    for (int i = 0; i <= 16; ++i) {
        const double x = i / 16.0;
        const double a = std::pow(x, 0.55), b = 0.4 * std::pow(1.0 - x, 0.9);
        t.push_back(static_cast<float>(a / (a + b)));
    }
    return t;
}

Response response_by_name(const std::string& name) {
    Response r;
    if (name == "gamma22") r.kind = Response::Kind::gamma22;
    else if (name == "srgb") r.kind = Response::Kind::srgb;
    else if (name == "camera") {
        r.kind = Response::Kind::table;
        r.table = camera_curve_table();
    } else {
        throw gfx::InputError("--param curve=" + name + ": expected gamma22, srgb or camera");
    }
    return r;
}

gfx::SweepTable irradiance_sweep(const gfx::RenderRequest& rq) {
    // The sky at 512 x 256; the converged reference: brute force over the
    // whole map. Each rung downsamples to w x w/2 and computes a 32 x 16 map.
    const ImageRgbF env = make_asset(rq.params.get_string("env", "sky"), 512, 256);
    const int ow = 32, oh = 16;
    const ImageRgbF reference = irradiance_brute(env, ow, oh);
    gfx::SweepTable table;
    table.title = "Irradiance of the " + rq.params.get_string("env", "sky") + ": brute force vs 9 SH coefficients";
    table.error_name = "relative RMS error of E against brute force at 512x256";
    double ref_rms = 0.0;
    for (const RgbF& p : reference.pixels()) ref_rms += glm::dot(glm::dvec3(p), glm::dvec3(p));
    ref_rms = std::sqrt(ref_rms / (3.0 * static_cast<double>(reference.pixels().size())));
    for (const char* method : {"brute", "sh"}) {
        for (int w : {4, 8, 16, 32, 64, 128, 256}) {
            ImageRgbF map;
            const double ms = gfx::median_time_ms([&] { map = irradiance_map(env, method, w, ow, oh); }, 3);
            table.rows.push_back({std::string(method == std::string("sh") ? "9 SH coefficients" : "brute force"),
                                  "env " + std::to_string(w) + "x" + std::to_string(w / 2), double(w),
                                  gfx::rms_error(map, reference) / std::max(ref_rms, 1e-30), ms});
        }
    }
    return table;
}

std::vector<gfx::Scene> all_scenes() {
    using S = gfx::Scene;
    std::vector<S> s;
    // The --param keys a scene reads (LabApp rejects any other): those of its
    // input (input_image, input_env), of its output (tone_mapped,
    // hdr_or_exposed), then its own.
    using Keys = std::vector<std::string>;
    auto keys = [](std::initializer_list<Keys> parts) {
        Keys all;
        for (const Keys& part : parts) all.insert(all.end(), part.begin(), part.end());
        return all;
    };
    const Keys image{"image", "lo", "hi", "bad_pixels"}, env{"env", "env_width"};
    const Keys tone{"key", "white"}, exposed{"output", "t", "curve"};
    auto add = [&](const char* name, const char* what, int w, int h, std::vector<std::string> uses, Keys params,
                   std::function<gfx::Frame(const gfx::RenderRequest&)> f) {
        S sc;
        sc.name = name;
        sc.description = what;
        sc.width = w;
        sc.height = h;
        sc.params = std::move(params);
        sc.uses = std::move(uses);
        sc.render = std::move(f);
        s.push_back(std::move(sc));
    };
    add("asset", "a generated HDR image (image=sky|studio|chart|black), written as is", 256, 128,
        {"generated image"}, image, render_asset);
    add("exposure", "Z = f(E t): exposure t through a response curve (curve=gamma22|srgb|camera)", 256, 128,
        {"generated image"}, keys({image, {"t", "curve"}}), render_exposure);
    add("reinhard", "Reinhard's photographic operator (key, white)", 256, 128, {"generated image"},
        keys({image, tone}), render_reinhard);
    add("auto_exposure", "out of a tunnel: adaptation over frames (frame, tau, dt)", 256, 128,
        {"generated image"},
        keys({image, tone, {"frame", "switch_frame", "dt", "tau"}}), render_auto_exposure);
    add("blur", "separable Gaussian blur of HDR values (sigma)", 256, 128, {"generated image"},
        keys({image, {"sigma"}}), render_blur);
    add("glow", "bright parts over a threshold, blurred in HDR and added back", 256, 128,
        {"generated image"},
        keys({image, {"threshold", "sigma", "strength", "scale"}}), render_glow);
    add("vignette", "natural vignetting, cos^4 (fov)", 256, 128, {"generated image"},
        keys({image, {"fov"}}), render_vignette);
    add("post", "glow, vignette and Reinhard: the whole display chain", 256, 128, {"generated image"},
        keys({image, tone, {"threshold", "sigma", "strength", "scale", "fov"}}), render_post);
    add("fresnel", "an HDR environment reflected by a sphere or a mesh, (1 - V.N)^p", 200, 150,
        {"environment map", "torus mesh (object=mesh)"}, keys({env, exposed, {"f0", "p", "object"}}),
        render_fresnel);
    add("irradiance", "the diffuse irradiance map (method=brute|sh)", 64, 32, {"environment map"},
        keys({env, {"method", "small_width"}}), render_irradiance);
    add("diffuse", "a diffuse object lit by the environment's irradiance", 200, 150,
        {"environment map", "torus mesh (object=mesh)"},
        keys({env, exposed, {"method", "small_width", "object"}}), render_diffuse);
    return s;
}

}  // namespace hdr
