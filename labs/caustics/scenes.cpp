#include "scenes.h"

#include <gfx/error.h>

#include <cmath>
#include <string>

#include "given.h"

namespace caustics {
namespace {

[[noreturn]] void bad(const std::string& key, const std::string& what) {
    throw gfx::InputError("--param " + key + ": " + what);
}

float finite_param(const gfx::Params& p, const std::string& key, float fallback) {
    const float v = p.get_float(key, fallback);
    if (!std::isfinite(v)) bad(key, "must be a finite number");
    return v;
}

float ranged_param(const gfx::Params& p, const std::string& key, float fallback, float lo,
                   float hi) {
    const float v = p.get_float(key, fallback);
    if (!(v >= lo && v <= hi))
        bad(key, "expected a number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return v;
}

int int_param(const gfx::Params& p, const std::string& key, int fallback, int lo, int hi) {
    const int v = p.get_int(key, fallback);
    if (v < lo || v > hi)
        bad(key,
            "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return v;
}

// Window pixel (x, row) of a width x height image over one tile: the floor
// point under its centre (the inverse of floor_to_window).
glm::vec2 pixel_to_floor(int x, int row, int width, int height, float tile) {
    return {((static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 0.5f) * tile,
            ((static_cast<float>(row) + 0.5f) / static_cast<float>(height) - 0.5f) * tile};
}

gfx::Camera pool_camera() {
    gfx::Camera c;
    c.eye = glm::vec3(0.0f, 2.5f, 2.0f);
    c.target = glm::vec3(0.0f, 0.2f, -0.7f);
    c.fov_y_degrees = 50.0f;
    c.near_plane = 0.05f;
    c.far_plane = 50.0f;
    return c;
}

// ---- the scenes ------------------------------------------------------------------

// caustics.surface alone: per pixel of one tile, (h - depth, n_x, n_z).
gfx::Frame render_surface(const gfx::RenderRequest& rq) {
    const Setup s = read_setup(rq.params);
    ImageRgbF out(rq.width, rq.height);
    for (int row = 0; row < rq.height; ++row)
        for (int x = 0; x < rq.width; ++x) {
            const glm::vec2 f = pixel_to_floor(x, row, rq.width, rq.height, s.waves.tile);
            const SurfacePoint p = water_surface(s.waves, f.x, f.y, s.t);
            out.at(x, row) = RgbF(p.height - s.waves.depth, p.normal.x, p.normal.z);
        }
    return out;
}

// caustics.refract: per pixel, where the light through the surface point
// above lands on the floor, as (floor x - x, floor z - z, 1), or (0, 0, 0)
// where none lands.
gfx::Frame render_refraction(const gfx::RenderRequest& rq) {
    const Setup s = read_setup(rq.params);
    ImageRgbF out(rq.width, rq.height);
    for (int row = 0; row < rq.height; ++row)
        for (int x = 0; x < rq.width; ++x) {
            const glm::vec2 f = pixel_to_floor(x, row, rq.width, rq.height, s.waves.tile);
            const SurfacePoint p = water_surface(s.waves, f.x, f.y, s.t);
            const FloorHit hit =
                refract_to_floor(s.light, glm::vec3(f.x, p.height, f.y), p.normal, s.ior);
            if (hit.valid) out.at(x, row) = RgbF(hit.position.x - f.x, hit.position.z - f.y, 1.0f);
        }
    return out;
}

// The caustic map of one tile, in HDR (irradiance).
gfx::Frame render_caustic_map(const gfx::RenderRequest& rq) {
    const Setup s = read_setup(rq.params);
    const WaterMesh mesh = make_water_mesh(s.waves, s.mesh, s.t);
    return make_caustic_map_rgb(mesh, s.light, s.iors(), rq.width, rq.height, s.max_concentration);
}

// The pool through the camera: 8 bits (output=ldr) or linear radiance (output=hdr).
gfx::Frame render_pool_scene(const gfx::RenderRequest& rq) {
    const Setup s = read_setup(rq.params);
    const int map_size = int_param(rq.params, "map_size", 256, 1, 4096);
    const int view_mesh = int_param(rq.params, "view_mesh", 48, 1, 512);
    const float exposure = ranged_param(rq.params, "exposure", 2.5f, 0.0f, 1e6f);
    const std::string output = rq.params.get_string("output", "ldr");
    if (output != "ldr" && output != "hdr") bad("output", "expected ldr or hdr");
    const ImageRgbF map = make_caustic_map_rgb(make_water_mesh(s.waves, s.mesh, s.t), s.light,
                                               s.iors(), map_size, map_size, s.max_concentration);
    PoolView view;
    view.caustic_map = &map;
    view.tile = s.waves.tile;
    view.ior = s.iors();
    view.light = s.light;
    const gfx::Camera camera = rq.camera ? *rq.camera : pool_camera();
    ImageRgbF radiance = caustics::render_pool(make_water_mesh(s.waves, view_mesh, s.t), view,
                                               camera, rq.width, rq.height, s.dispersion);
    if (output == "hdr") return radiance;
    return to_display_8bit(radiance, exposure);
}

}  // namespace

glm::vec3 Setup::iors() const {
    if (!dispersion) return glm::vec3(ior);
    return {ior - ior_spread, ior, ior + ior_spread};
}

Setup read_setup(const gfx::Params& p) {
    Setup s;
    const std::string water = p.get_string("water", "calm");
    float amplitude = 0.0f;
    if (water == "calm")
        amplitude = 0.008f;
    else if (water == "rough")
        amplitude = 0.035f;
    else if (water == "flat")
        amplitude = 0.0f;
    else
        bad("water", "expected calm, rough or flat");
    Waves& w = s.waves;
    w.amplitude = ranged_param(p, "amplitude", amplitude, 0.0f, 10.0f);
    w.gain = ranged_param(p, "gain", w.gain, 0.0f, 2.0f);
    w.cells = int_param(p, "cells", w.cells, 1, max_cells);
    w.octaves = int_param(p, "octaves", w.octaves, 1, 8);
    if (w.cells << (w.octaves - 1) > max_cells)
        bad("octaves", "cells * 2^(octaves - 1) = " + std::to_string(w.cells << (w.octaves - 1)) +
                           " is over the noise's period limit " + std::to_string(max_cells));
    w.speed = ranged_param(p, "speed", w.speed, -100.0f, 100.0f);
    w.depth = ranged_param(p, "depth", w.depth, 1e-3f, 1e3f);
    w.tile = ranged_param(p, "tile", w.tile, 1e-3f, 1e3f);
    s.t = ranged_param(p, "t", 0.0f, -1e6f, 1e6f);

    const std::string light = p.get_string("light", "sun");
    glm::vec4 position;
    float strength = 1.0f;
    if (light == "sun")
        position = {0.3f, 1.0f, 0.2f, 0.0f};
    else if (light == "zenith")
        position = {0.0f, 1.0f, 0.0f, 0.0f};
    else if (light == "point") {
        position = {0.4f, 3.0f, 0.3f, 1.0f};
        strength = 4.0f;  // about 1 W/m^2 at the surface, 2 m below it
    } else if (light == "grazing")
        position = {1.0f, 0.06f, 0.3f, 0.0f};
    else if (light == "below")
        position = {0.2f, 0.5f, 0.1f, 1.0f};
    else
        bad("light", "expected sun, zenith, point, grazing or below");
    s.light.position = {
        finite_param(p, "light_x", position.x), finite_param(p, "light_y", position.y),
        finite_param(p, "light_z", position.z), finite_param(p, "light_w", position.w)};
    if (s.light.position.w != 0.0f && s.light.position.w != 1.0f)
        bad("light_w", "expected 0 (directional) or 1 (point)");
    if (s.light.position.w == 0.0f && glm::vec3(s.light.position) == glm::vec3(0.0f))
        bad("light_x",
            "a directional light needs a direction: light_x, light_y, light_z are all 0");
    s.light.strength = ranged_param(p, "strength", strength, 0.0f, 1e6f);
    s.ior = ranged_param(p, "ior", water_ior, 0.2f, 5.0f);
    s.mesh = int_param(p, "mesh", s.mesh, 1, 2048);
    s.max_concentration = ranged_param(p, "max_concentration", s.max_concentration, 1.0f, 1e9f);
    s.dispersion = p.get_bool("dispersion", false);
    s.ior_spread = ranged_param(p, "ior_spread", s.ior_spread, 0.0f, 0.1f);
    return s;
}

std::vector<gfx::Scene> all_scenes() {
    std::vector<gfx::Scene> s;
    // The --param keys of read_setup, which every scene reads; LabApp rejects
    // a key that a scene does not declare.
    const std::vector<std::string> setup_params{
        "water", "amplitude", "gain",  "cells",    "octaves", "speed",    "depth",
        "tile",  "t",         "light", "light_x",  "light_y", "light_z",  "light_w",
        "strength", "ior",    "mesh",  "max_concentration", "dispersion", "ior_spread"};
    auto add = [&](const char* name, const char* what, int w, int h, std::vector<std::string> uses,
                   std::function<gfx::Frame(const gfx::RenderRequest&)> f) {
        gfx::Scene sc;
        sc.name = name;
        sc.description = what;
        sc.width = w;
        sc.height = h;
        sc.params = setup_params;
        sc.uses = std::move(uses);
        sc.render = std::move(f);
        s.push_back(std::move(sc));
    };
    add("surface", "the water surface over one tile: (height - depth, normal x, normal z), HDR",
        128, 128, {"gradient noise"}, render_surface);
    add("refraction", "where the light through each surface point lands: (dx, dz, reached), HDR",
        128, 128, {"gradient noise"}, render_refraction);
    add("caustic_map", "the caustic map of one tile of the floor: irradiance, HDR", 256, 256,
        {"gradient noise", "water mesh"}, render_caustic_map);
    add("pool",
        "the pool through the camera: the floor through the water, lit by the caustic map, and the "
        "sky reflected",
        200, 150, {"gradient noise", "water mesh", "caustic map"}, render_pool_scene);
    s.back().params.insert(s.back().params.end(), {"map_size", "view_mesh", "exposure", "output"});
    s.back().camera = pool_camera();
    s.back().controller = gfx::Scene::Controller::orbit;
    return s;
}

}  // namespace caustics
