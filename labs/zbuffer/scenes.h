#pragma once
// Given code of the zbuffer lab: the 3D part (camera to window space) and the
// scenes. Every scene builds its triangles here and draws them through the
// rasterizer (raster.h) and your functions (zbuffer.cpp).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <gfx/camera.h>
#include <gfx/image.h>
#include <gfx/mesh.h>
#include <gfx/scene.h>

#include "raster.h"

namespace zbuffer {

// ---- 3D to window space ----------------------------------------------------

// A triangle in world space, with a colour per corner.
struct Face {
    glm::vec3 p[3];
    glm::vec4 color[3];
};

// A gfx::Mesh's triangles as faces; corners without colours get `color`.
std::vector<Face> mesh_faces(const gfx::Mesh& mesh, const glm::vec4& color = {1, 1, 1, 1});

// OpenGL NDC z (-1 near .. 1 far) to this lab's depth (0 near .. -1 far).
inline double ndc_to_depth(double z_ndc) { return -0.5 * (z_ndc + 1.0); }

// Transforms faces to window space through the camera (gfx::Camera view and
// projection, gfx::viewport), in double, with depth = ndc_to_depth(z_ndc)
// rounded to float. This lab does no clipping against the near plane: a face
// with a corner behind the eye or in front of the near plane is dropped whole
// (the scenes keep everything between the planes).
std::vector<Triangle> project(const std::vector<Face>& faces, const gfx::Camera& camera,
                              int width, int height);

// ---- the scenes' geometry --------------------------------------------------

// The six-coloured cube's face colours, in gfx::CubeFace order (the order the
// faces are drawn in).
inline constexpr std::array<glm::vec4, 6> cube_face_colors = {{
    {0.0f, 0.0f, 1.0f, 1.0f},  // front  (+z): blue
    {0.0f, 1.0f, 0.0f, 1.0f},  // right  (+x): green
    {1.0f, 0.0f, 0.0f, 1.0f},  // top    (+y): red
    {1.0f, 1.0f, 0.0f, 1.0f},  // back   (-z): yellow
    {1.0f, 0.0f, 1.0f, 1.0f},  // left   (-x): purple
    {0.0f, 1.0f, 1.0f, 1.0f},  // bottom (-y): cyan
}};
inline constexpr glm::vec4 cube_front = cube_face_colors[0];
inline constexpr glm::vec4 cube_right = cube_face_colors[1];
inline constexpr glm::vec4 cube_top = cube_face_colors[2];
inline constexpr glm::vec4 cube_back = cube_face_colors[3];
inline constexpr glm::vec4 cube_left = cube_face_colors[4];
inline constexpr glm::vec4 cube_bottom = cube_face_colors[5];

// The cube [-1, 1]^3 (gfx::make_cube(2, cube_face_colors)): two triangles per
// face, faces in the order above (front, right, top, back, left, bottom), or reversed.
std::vector<Face> cube_faces(bool reverse = false);
// Named views of the cube: front, right, top, back, left, bottom, corner
// (front, right and top visible), opposite (back, left, bottom), low.
gfx::Camera cube_camera(const std::string& view);
std::vector<std::string> cube_views();

// The two interpenetrating triangles in window space (see the handout):
// A (red) with depth falling to the right, B (blue) rising to the right
// (slant = false) or rising upwards (slant = true).
std::vector<Triangle> interpenetrating_triangles(int width, int height, bool slant);
// Depth planes of the two: the intersection line is where they are equal.
double interpenetrating_depth_a(double x, double y, int width, int height);
double interpenetrating_depth_b(double x, double y, int width, int height, bool slant);

// The random triangle soup, deterministic for a seed (gfx::Pcg32).
std::vector<Triangle> soup_triangles(int width, int height, int count, std::uint64_t seed,
                                     double max_size);

// The base depths of the precision scene's bands (exact floats).
std::vector<double> precision_bases();

// ---- renders (what the scenes return) ----------------------------------------

// Interpolated depth as grey, g = depth + 1 (front white, back black), no
// depth test and no clear: only interpolate() is needed. shape: triangle,
// quad or huge.
gfx::ImageRgba8 render_depth_ramp(int width, int height, const std::string& shape);
// The depth buffer right after clear_depth: green where it holds exactly -1,
// else grey depth + 1 (a fresh, uncleared buffer shows white).
gfx::ImageRgba8 render_cleared(int width, int height);
// Overlapping constant-depth rectangles sent straight to write_fragment onto
// a buffer the given code fills with -1 itself: only the depth test is needed.
gfx::ImageRgba8 render_rectangles(int width, int height, bool reverse, bool with_nan);
// A full frame: clear_depth, then the triangles through the depth test.
gfx::ImageRgba8 render_triangles(int width, int height, const std::vector<Triangle>& tris);
gfx::ImageRgba8 render_cube(int width, int height, const gfx::Camera& camera, bool reverse);
gfx::ImageRgba8 render_interpenetrating(int width, int height, bool slant, bool reverse);
// mode: same (one tilted triangle drawn twice), flat (two at one constant
// depth), nearly (the second 1e-4 in front of the first's plane).
gfx::ImageRgba8 render_coplanar(int width, int height, const std::string& mode, bool reverse);
// Bands of two constant-depth rectangles, the second `delta` nearer.
gfx::ImageRgba8 render_precision(int width, int height, double delta);
gfx::ImageRgba8 render_huge(int width, int height, bool reverse);
// A torus with a sphere through it (gfx::make_torus, gfx::make_icosphere),
// coloured by their normals; view: front or above.
std::vector<Face> mesh_scene_faces();
gfx::Camera mesh_camera(const std::string& view);
gfx::ImageRgba8 render_meshes(int width, int height, const gfx::Camera& camera, bool reverse);
// Two frames into one framebuffer: the cube from `corner`, then (clear_depth
// again) from `opposite`; the result must equal the second view alone.
gfx::ImageRgba8 render_two_frames(int width, int height);

// Every scene of the lab, for LabApp.
std::vector<gfx::Scene> all_scenes();

}  // namespace zbuffer
