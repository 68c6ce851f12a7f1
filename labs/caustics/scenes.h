#pragma once
// The caustics lab's scenes (each reads its --param values, checks them and
// runs the student functions through the given code) and its sweep: the
// caustic map's error against run time, the mesh method against photon
// tracing (sweep.cpp).
#include <gfx/app.h>
#include <gfx/scene.h>

#include <cstdint>
#include <vector>

#include "caustics.h"

namespace caustics {

// Everything a scene's --param flags set, checked (InputError otherwise).
struct Setup {
    Waves waves;
    float t = 0.0f;
    Light light;
    float ior = water_ior;
    int mesh = 128;                   // caustic map: cells across the water mesh
    float max_concentration = 64.0f;  // the cap on A_beam / |A_floor|
    bool dispersion = false;
    float ior_spread = 0.01f;  // dispersion: ior - spread, ior, ior + spread for R, G, B
    glm::vec3 iors() const;    // the index per colour channel
};
// Reads every parameter the lab knows (so that none is reported unused).
Setup read_setup(const gfx::Params& params);

// The photon-traced caustic map (sweep.cpp): `photons` random points of the
// surface, uniform over one tile, each carrying the flux E_perp (-d . n / n_y)
// tile^2 / photons of its ray (the light crossing its share of the surface),
// refracted to the floor (refract_to_floor) and binned into the
// width x height map, divided by a pixel's area. Deterministic for a seed.
ImageRgbF photon_map(const Setup& setup, int width, int height, long long photons,
                     std::uint64_t seed);

// --sweep: error against run time of the mesh method (water meshes 32^2 to
// 1024^2) and of photon tracing, against a photon-traced reference.
gfx::SweepTable caustic_sweep(const gfx::RenderRequest& request);

std::vector<gfx::Scene> all_scenes();

}  // namespace caustics
