#pragma once
// The hdr lab's scenes: each builds its HDR input (assets.h, or a file given
// with --param image=FILE), cleans it (given.h: sanitize), and runs the
// student functions (hdr.h) on it. Also the lab's sweep (irradiance error
// against time) and the ray caster the Fresnel and diffuse scenes share.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <gfx/app.h>
#include <gfx/scene.h>

#include "hdr.h"

namespace hdr {

// The camera-curve samples of the `camera` response (17 values, increasing):
// a film-like S-curve, the kind Debevec & Malik recover from photographs.
std::vector<float> camera_curve_table();
// A response by name: gamma22, srgb or camera. InputError otherwise.
Response response_by_name(const std::string& name);

// A surface point seen through a pixel: hit or not, unit normal, unit
// direction toward the eye.
struct SurfaceHit {
    bool hit = false;
    glm::vec3 normal{0.0f};
    glm::vec3 to_eye{0.0f};
    glm::vec3 ray{0.0f};  // the eye ray's unit direction (for the background)
};
// The Fresnel and diffuse scenes' geometry (object: sphere or mesh, a
// tilted torus of gfx::make_torus with smooth normals) seen through each
// pixel of a width x height image, by ray casting.
std::vector<SurfaceHit> cast_rays(const std::string& object, int width, int height);

// The irradiance sweep: brute force and SH against a converged brute-force
// map, over environment resolutions.
gfx::SweepTable irradiance_sweep(const gfx::RenderRequest& request);

std::vector<gfx::Scene> all_scenes();

}  // namespace hdr
