// The julia lab's scenes:
//   julia     the set, by direct or volume marching (mode=direct|volume), on the CPU or GPU
//   distance  the distance estimator's values over a plane (julia.distance alone)
//   field     one layer of the volume as the volume kernel wrote it (julia.volume)
#include "scenes.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <gfx/error.h>

#include "cpu_render.h"
#include "gpu.h"

namespace julia {
namespace {

[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& why) {
    throw gfx::InputError("--param " + key + "=" + value + ": " + why);
}

double ranged(const gfx::Params& p, const std::string& key, double fallback, double lo, double hi) {
    double v = p.get_double(key, fallback);
    if (!(v >= lo && v <= hi)) {
        std::ostringstream range;
        range << "expected a number from " << lo << " to " << hi;
        bad(key, p.get_string(key, ""), range.str());
    }
    return v;
}

int ranged_int(const gfx::Params& p, const std::string& key, int fallback, int lo, int hi) {
    int v = p.get_int(key, fallback);
    if (v < lo || v > hi)
        bad(key, p.get_string(key, ""), "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    return v;
}

// "a,b,c" or "a,b,c,d": finite numbers, no more and no fewer than n.
std::vector<float> numbers(const gfx::Params& p, const std::string& key, const std::string& fallback, int n) {
    const std::string text = p.get_string(key, fallback);
    std::vector<float> out;
    std::stringstream ss(text);
    std::string part;
    while (std::getline(ss, part, ',')) {
        char* end = nullptr;
        double v = std::strtod(part.c_str(), &end);
        if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(v) || std::fabs(v) > 1e6)
            bad(key, text, "expected " + std::to_string(n) + " finite numbers separated by commas");
        out.push_back(static_cast<float>(v));
    }
    if (static_cast<int>(out.size()) != n)
        bad(key, text, "expected " + std::to_string(n) + " numbers separated by commas");
    return out;
}

Vec3 vec3_of(const std::vector<float>& v) { return {v[0], v[1], v[2]}; }

View view_of(Vec3 eye, Vec3 target, Vec3 up, float fov_degrees, int width, int height) {
    View v;
    v.eye = eye;
    v.forward = normalize(target - eye);
    v.right = normalize(cross(v.forward, up));
    if (dot(v.right, v.right) == 0) v.right = normalize(cross(v.forward, Vec3{0, 0, 1}));
    v.up = cross(v.right, v.forward);
    v.tan_half_fov = std::tan(fov_degrees * 3.14159265358979f / 360.0f);
    v.width = width;
    v.height = height;
    return v;
}

}  // namespace

FrameSettings frame_settings(const gfx::RenderRequest& request) {
    const gfx::Params& p = request.params;
    FrameSettings s;
    Fractal& f = s.fractal;
    std::vector<float> c = numbers(p, "c", "-0.2,0.6,0.2,0.2", 4);
    f.c = {c[0], c[1], c[2], c[3]};
    f.iterations = ranged_int(p, "iterations", 10, 1, 10000);
    f.escape_radius = static_cast<float>(ranged(p, "escape", 4.0, 2.0, 1e18));
    f.power = ranged_int(p, "power", 2, 2, 3);
    // The slice: the scene's z axis turned by `tilt` degrees from j towards k,
    // and the whole slice moved by `offset` along the fourth axis left out.
    const double tilt = ranged(p, "tilt", 0.0, -360.0, 360.0) * 3.14159265358979 / 180.0;
    const float offset = static_cast<float>(ranged(p, "offset", 0.0, -2.0, 2.0));
    const float ct = static_cast<float>(std::cos(tilt)), st = static_cast<float>(std::sin(tilt));
    f.slice.ez = {0.0f, 0.0f, ct, st};
    f.slice.origin = {0.0f, 0.0f, -st * offset, ct * offset};

    const std::string mode = p.get_string("mode", "direct");
    if (mode != "direct" && mode != "volume") bad("mode", mode, "expected direct or volume");
    s.use_volume = mode == "volume";
    const int n = ranged_int(p, "volume", 96, 2, 512);
    s.grid = {n, n, n};
    const std::string layout = p.get_string("layout", "coalesced");
    if (layout != "coalesced" && layout != "strided") bad("layout", layout, "expected coalesced or strided");
    s.strided = layout == "strided";

    MarchSettings& m = s.render.march;
    m.step_factor = static_cast<float>(ranged(p, "step", 0.9, 1e-3, 1.0));
    m.epsilon = static_cast<float>(ranged(p, "epsilon", 1e-3, 0.0, 1.0));
    m.max_steps = ranged_int(p, "max_steps", 160, 1, 100000);
    // The central differences' h: a fraction of a voxel for the volume (its
    // gradient is piecewise linear), the surface's epsilon for direct marching.
    const double default_h = s.use_volume ? 0.5 * 2.0 * box_half / (n - 1) : 1e-2;
    s.render.normal_step = static_cast<float>(ranged(p, "normal_step", default_h, 1e-6, 1.0));

    ShadeSettings& sh = s.render.shade;
    const std::string colour = p.get_string("colour", "normal");
    if (colour == "grey") sh.colouring = Colouring::grey;
    else if (colour == "normal") sh.colouring = Colouring::normal;
    else if (colour == "position") sh.colouring = Colouring::position;
    else bad("colour", colour, "expected grey, normal or position");
    sh.shadows = p.get_bool("shadows", false);

    // The camera: an orbit around the origin (yaw, pitch in degrees, distance),
    // or eye and target given outright.
    const int w = request.width > 0 ? request.width : 320, h = request.height > 0 ? request.height : 240;
    const float fov = static_cast<float>(ranged(p, "fov", 40.0, 0.01, 170.0));
    const double yaw = ranged(p, "yaw", 30.0, -3600.0, 3600.0) * 3.14159265358979 / 180.0;
    const double pitch = ranged(p, "pitch", 20.0, -89.9, 89.9) * 3.14159265358979 / 180.0;
    const double dist = ranged(p, "distance", 4.6, 0.0, 1e6);
    Vec3 eye{static_cast<float>(dist * std::cos(pitch) * std::sin(yaw)), static_cast<float>(dist * std::sin(pitch)),
             static_cast<float>(dist * std::cos(pitch) * std::cos(yaw))};
    if (p.has("eye")) eye = vec3_of(numbers(p, "eye", "", 3));
    Vec3 target = vec3_of(numbers(p, "target", "0,0,0", 3));
    if (length(target - eye) == 0) bad("eye", p.get_string("eye", ""), "the eye is at the target");
    s.view = view_of(eye, target, Vec3{0, 1, 0}, fov, w, h);
    if (request.camera) {
        const gfx::Camera& cam = *request.camera;
        s.view = view_of({cam.eye.x, cam.eye.y, cam.eye.z}, {cam.target.x, cam.target.y, cam.target.z},
                         {cam.up.x, cam.up.y, cam.up.z}, cam.fov_y_degrees, w, h);
    }
    return s;
}

bool wants_gpu(const gfx::RenderRequest& request) {
    const std::string device = request.params.get_string("device", "cpu");
    if (device != "cpu" && device != "gpu") bad("device", device, "expected cpu or gpu");
    if (device == "cpu") return false;
    std::string why;
    if (gpu_available(&why)) return true;
    static bool said = false;
    if (!said) std::cerr << "note: device=gpu: " << why << "; rendering on the CPU\n";
    said = true;
    return false;
}

std::vector<gfx::Scene> all_scenes() {
    std::vector<gfx::Scene> scenes;
    // The --param keys that frame_settings reads, which every scene calls;
    // LabApp rejects a key that a scene does not declare.
    const std::vector<std::string> frame_params{
        "c",       "iterations", "escape", "power", "tilt",  "offset",   "mode",
        "volume",  "layout",     "step",   "epsilon", "max_steps", "normal_step", "colour",
        "shadows", "fov",        "yaw",    "pitch", "distance", "eye",   "target"};
    auto with_frame_params = [&](std::vector<std::string> own) {
        own.insert(own.begin(), frame_params.begin(), frame_params.end());
        return own;
    };

    gfx::Scene julia_scene;
    julia_scene.name = "julia";
    julia_scene.description =
        "a quaternion Julia set by sphere tracing: mode=direct|volume, c=r,i,j,k, device=cpu|gpu";
    julia_scene.width = 320;
    julia_scene.height = 240;
    julia_scene.params = with_frame_params({"device"});
    julia_scene.uses = {"cuda (device=gpu only)"};
    gfx::Camera cam;
    cam.eye = {4.6f * std::cos(0.349f) * std::sin(0.524f), 4.6f * std::sin(0.349f),
               4.6f * std::cos(0.349f) * std::cos(0.524f)};
    cam.fov_y_degrees = 40.0f;
    julia_scene.camera = cam;
    julia_scene.controller = gfx::Scene::Controller::orbit;
    // The renderers live as long as the scene: the viewer's frames reuse the volume.
    auto cpu = std::make_shared<CpuRenderer>();
    auto gpu = std::make_shared<std::unique_ptr<GpuRenderer>>();
    julia_scene.render = [cpu, gpu](const gfx::RenderRequest& r) -> gfx::Frame {
        const bool on_gpu = wants_gpu(r);
        const FrameSettings s = frame_settings(r);
        if (on_gpu) {
            if (!*gpu) *gpu = std::make_unique<GpuRenderer>();
            return (*gpu)->render_to_image(s);
        }
        return cpu->render(s);
    };
    scenes.push_back(julia_scene);

    gfx::Scene distance;
    distance.name = "distance";
    distance.description = "the distance estimate over the plane z = plane (grey d / scale; red 0, blue the bound)";
    distance.width = 161;
    distance.height = 161;
    distance.params = with_frame_params({"plane", "scale"});
    distance.render = [](const gfx::RenderRequest& r) -> gfx::Frame {
        const FrameSettings s = frame_settings(r);
        const float plane = static_cast<float>(ranged(r.params, "plane", 0.0, -box_half, box_half));
        const float scale = static_cast<float>(ranged(r.params, "scale", 0.5, 1e-6, 100.0));
        const int w = s.view.width, h = s.view.height;
        gfx::ImageRgba8 image(w, h);
        auto* pixels = reinterpret_cast<std::uint32_t*>(image.pixels().data());
        cpu_launch({static_cast<unsigned>(h), 1, 1}, {1, 1, 1}, [&](const ThreadIndex& t) {
            const int row = static_cast<int>(t.block.x);
            for (int x = 0; x < w; ++x)
                pixels[static_cast<std::size_t>(row) * w + x] =
                    pack_rgba8(distance_pixel(s.fractal, x, row, w, h, plane, scale));
        });
        return image;
    };
    scenes.push_back(distance);

    gfx::Scene field;
    field.name = "field";
    field.description = "layer `layer` of the volume (volume=N, layout=coalesced|strided), nearest sample per pixel";
    field.width = 128;
    field.height = 128;
    field.params = with_frame_params({"layer", "scale"});
    field.render = [](const gfx::RenderRequest& r) -> gfx::Frame {
        const FrameSettings s = frame_settings(r);
        const VolumeGrid& g = s.grid;
        const int layer = ranged_int(r.params, "layer", g.nz / 2, 0, g.nz - 1);
        const float scale = static_cast<float>(ranged(r.params, "scale", 0.5, 1e-6, 100.0));
        const std::vector<float> volume = cpu_build_volume(s.fractal, g, s.strided);
        const int w = s.view.width, h = s.view.height;
        gfx::ImageRgba8 image(w, h);
        for (int row = 0; row < h; ++row)
            for (int x = 0; x < w; ++x) {
                const int vx = static_cast<int>(static_cast<long long>(x) * g.nx / w);
                const int vy = static_cast<int>(static_cast<long long>(h - 1 - row) * g.ny / h);
                const float d = volume[static_cast<std::size_t>(vx) + g.nx * (vy + static_cast<std::size_t>(g.ny) * layer)];
                // A sample the kernel never wrote (NaN) is magenta.
                const Vec3 c = d == d ? distance_colour(d, scale) : Vec3{1, 0, 1};
                image.pixels()[static_cast<std::size_t>(row) * w + x] = gfx::Rgba8{
                    static_cast<std::uint8_t>(to_unorm8(c.x)), static_cast<std::uint8_t>(to_unorm8(c.y)),
                    static_cast<std::uint8_t>(to_unorm8(c.z)), 255};
            }
        return image;
    };
    scenes.push_back(field);
    return scenes;
}

}  // namespace julia
