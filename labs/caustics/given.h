#pragma once
// Given code of the caustics lab: the gradient noise the waves are made of,
// the water mesh, the light's rays, the orthographic view of the floor and
// its periodic rasterization, the caustic map's loop over the mesh, the
// pool's floor, sky and water, and the final image's rendering.
#include <gfx/camera.h>
#include <gfx/image.h>

#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "caustics.h"

namespace caustics {

// ---- gradient noise ----------------------------------------------------------------

// 2D gradient noise (Perlin 2002, "Improving Noise", with the quintic fade
// 6 s^5 - 15 s^4 + 10 s^3) on the integer lattice, periodic with `period`
// cells in u and in v (1 to 256), and its exact partial derivatives. Each
// lattice point has a unit gradient picked by hashing (i mod period, j mod
// period, seed); the value is 0 at every lattice point and lies in about
// [-0.7, 0.7]. Different seeds give unrelated noises.
struct NoiseSample {
    float value = 0.0f;
    float d_du = 0.0f;  // d value / d u
    float d_dv = 0.0f;  // d value / d v
};
NoiseSample gradient_noise(float u, float v, int period, int seed);

// The unit direction in the xz plane (x, z) along which octave k moves.
glm::vec2 wave_direction(int k);

// The largest cell count any octave may have (the noise's period limit):
// waves.cells * 2^(octaves - 1) <= max_cells.
inline constexpr int max_cells = 256;

// ---- the water mesh ----------------------------------------------------------------

// One tile of the water surface as an n x n grid of cells at time t:
// (n + 1)^2 vertices, vertex (i, j) at index j (n + 1) + i, at
// x = -tile/2 + tile i / n, z = -tile/2 + tile j / n, its height and normal
// from water_surface (the student's caustics.surface). The last row and
// column are the first ones moved by one tile (copied, not recomputed), so
// that the mesh repeats without a seam. Each cell is two triangles,
// counter-clockwise seen from above (their vector area points up).
struct WaterMesh {
    int n = 0;
    float tile = 0.0f;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;  // 3 per triangle
    std::size_t triangle_count() const { return indices.size() / 3; }
};
WaterMesh make_water_mesh(const Waves& waves, int n, float t);

// ---- light -------------------------------------------------------------------------

// The light's ray arriving at point p: its unit direction of travel and the
// irradiance it gives a surface facing it there (strength for a directional
// light, strength / r^2 for a point light at distance r). A point light at
// p itself, or a light with a zero or non-finite direction, gives irradiance 0.
LightRay light_ray(const Light& light, const glm::vec3& p);

// ---- the caustic map's view of the floor -------------------------------------------

// The orthographic view from above of one tile of the floor, onto a
// width x height image: the camera at (0, depth, 0) looking down -y with up
// -z, its view volume x, z in [-tile/2, tile/2] (gfx::orthographic, then
// gfx::viewport; docs/conventions.md). In window coordinates (pixel centres
// at integers, y up):
//     x_w = (x / tile + 1/2) width - 1/2,     y_w = (1/2 - z / tile) height - 1/2.
// In double (the rasterizer's window coordinates).
glm::dvec2 floor_to_window(const glm::vec3& p, float tile, int width, int height);

// Draws the window-space triangle a, b, c with gfx::rasterize onto a
// periodic width x height image: the triangle itself and each copy of it
// moved by whole multiples of width in x and height in y that overlaps the
// image, so that a triangle reaching over an edge comes back in at the
// opposite edge. emit(x, y) for every covered pixel (window coordinates, y
// up), once per copy that covers it. A triangle whose bounding box is wider
// or taller than the image is not drawn (returns false): it spreads its
// light over more than the whole tile, a part in (mesh cells)^2 of the
// light at most, and would cost a full image per copy.
bool rasterize_periodic(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, int width,
                        int height, const std::function<void(int, int)>& emit);

// The caustic map at floor point (x, z): bilinear between pixel centres,
// wrapping around the tile's edges.
RgbF sample_map(const ImageRgbF& map, float tile, float x, float z);

// The caustic map of the mesh: width x height pixels over one tile. Each
// vertex's light ray refracted to the floor (refract_to_floor, index `ior`),
// each triangle whose three corners reach the floor weighted by
// triangle_irradiance (its light_ray taken at the surface triangle's
// centroid) and splatted (splat_triangle) into the map, in the mesh's
// triangle order. `channels` selects which colour channels get the light
// (1 each: a grey map).
ImageRgbF make_caustic_map(const WaterMesh& mesh, const Light& light, float ior, int width,
                           int height, float max_concentration, const RgbF& channels = RgbF(1.0f));
// The same with one index per colour channel: one make_caustic_map per
// distinct index, each lighting its own channels.
ImageRgbF make_caustic_map_rgb(const WaterMesh& mesh, const Light& light, const glm::vec3& ior,
                               int width, int height, float max_concentration);

// ---- the pool's floor, sky and water -----------------------------------------------

// The floor's albedo at (x, z): square tiles of 0.5 m, pale blue, with dark
// grout lines 3 cm wide between them.
RgbF floor_albedo(float x, float z);
// Light scattered in the water and off the walls that reaches the floor
// from everywhere: the floor's radiance never falls below albedo * this.
inline constexpr float floor_ambient = 0.04f;
// The radiance of the sky in direction dir (unit): blue, paler toward the
// horizon, a dark pool surround below it, and the sun's glow around a
// directional light's direction.
RgbF sky_radiance(const glm::vec3& dir, const Light& light);
// The fraction of light left after `length` metres of water, per channel:
// exp(-sigma length), sigma = (0.30, 0.06, 0.035) per metre (water absorbs
// red most).
RgbF water_transmittance(float length);

// ---- the final image ---------------------------------------------------------------

// The pool seen through `camera`: the water mesh, repeated tile by tile over
// the view, rasterized with gfx::rasterize_clip (position and normal
// perspective-correct, nearest surface kept), then each pixel shaded once
// with shade_water (or shade_water_dispersed when `dispersion`); pixels that
// see no water show the sky. Linear radiance.
ImageRgbF render_pool(const WaterMesh& mesh, const PoolView& view, const gfx::Camera& camera,
                      int width, int height, bool dispersion);

// Radiance to 8 bits: 1 - exp(-exposure c) per channel, sRGB-encoded,
// rounded by gfx::to_unorm8.
gfx::ImageRgba8 to_display_8bit(const ImageRgbF& radiance, float exposure);

}  // namespace caustics
