#pragma once
// Indexed triangle meshes: positions and triangles always; normals, colours,
// UVs and tangents only where a file has them or a function adds them.
//
// Conventions every lab relies on:
// - A triangle is three consecutive entries of `indices`, counter-clockwise
//   seen from outside (the side its normal points to), as OpenGL's default
//   GL_CCW front face.
// - An optional attribute is a vector that is either empty (absent) or holds
//   exactly one entry per position; has_normals() etc. say which.
// - Tangents are vec4: xyz along +u of the UV map, perpendicular to the
//   normal; w = +1 or -1 is the handedness, so bitangent = w * cross(n, t).
//
// Bad files throw gfx::InputError naming the file and the problem. Bad
// parameters of the procedural shapes (they come from --param flags) throw
// InputError too, naming the function and the parameter.
#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

namespace gfx {

struct Material {
    std::string name;
    glm::vec3 ambient{0.0f};   // Ka
    glm::vec3 diffuse{0.8f};   // Kd
    glm::vec3 specular{0.0f};  // Ks
    float shininess = 0.0f;    // Ns
    // map_Kd resolved against the OBJ's folder; empty when the material has
    // none. Not checked or loaded here: a scene loads only what it uses.
    std::filesystem::path diffuse_texture;
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;  // 3 per triangle, CCW from outside

    std::vector<glm::vec3> normals;   // unit length
    std::vector<glm::vec4> colors;    // linear RGBA in [0, 1]
    std::vector<glm::vec2> uvs;       // v up: (0, 0) is the image's bottom-left
    std::vector<glm::vec4> tangents;  // xyz unit, w = handedness (see above)

    // One per triangle, indexing `materials`; both empty when the mesh has
    // no materials. Loaded OBJ triangles without a usemtl get a "default".
    std::vector<std::uint32_t> material_ids;
    std::vector<Material> materials;

    std::size_t vertex_count() const { return positions.size(); }
    std::size_t triangle_count() const { return indices.size() / 3; }
    bool empty() const { return indices.empty(); }
    bool has_normals() const { return !normals.empty(); }
    bool has_colors() const { return !colors.empty(); }
    bool has_uvs() const { return !uvs.empty(); }
    bool has_tangents() const { return !tangents.empty(); }
    bool has_materials() const { return !material_ids.empty(); }

    // Appends `other`'s vertices and triangles. An attribute is kept only if
    // both meshes have it (or this one is empty); materials are appended
    // and `other`'s material ids shifted to match.
    void append(const Mesh& other);
};

// Empty when the mesh is consistent (attribute sizes, indices in range,
// finite values, material ids in range); otherwise what is wrong.
std::string mesh_problem(const Mesh& mesh);

struct Bounds {
    // An empty mesh has min > max (FLT_MAX, -FLT_MAX): no Inf to propagate.
    glm::vec3 min{3.4e38f};
    glm::vec3 max{-3.4e38f};
    bool empty() const { return min.x > max.x; }
    glm::vec3 center() const { return empty() ? glm::vec3(0.0f) : 0.5f * (min + max); }
    glm::vec3 extent() const { return empty() ? glm::vec3(0.0f) : max - min; }
};
Bounds bounds(const Mesh& mesh);

// Loads a Wavefront OBJ (and the .mtl files it names, relative to the OBJ's
// folder). Polygons are fan-triangulated, so they must be convex. A vertex
// of the result is one distinct (position, uv, normal) corner of the file.
// Normals, UVs and colours (the "v x y z r g b" extension) are kept only if
// every face corner has them. Throws InputError for a missing file, one that
// is not OBJ text, an index out of range, a NaN/Inf or short vertex, a face
// of fewer than 3 corners (e.g. a truncated file), a missing .mtl, or a file
// with no triangles.
Mesh load_obj(const std::filesystem::path& path);

// Writes the mesh as OBJ (positions, and colours, UVs and normals where it
// has them; one index for all, as every vertex carries all its attributes)
// through write_atomically. With materials, also writes the .mtl beside it
// (same stem), map_Kd relative to the OBJ's folder. `digits` significant
// digits: 9 (the default) round-trips every float exactly.
void save_obj(const std::filesystem::path& path, const Mesh& mesh, int digits = 9);

// Procedural shapes, all centred at the origin, with normals and UVs.
// UV sphere: `slices` around +y (>= 3), `stacks` pole to pole (>= 2); the
// seam and the poles repeat vertices (for the UVs), so smooth normals weld
// by position (see compute_smooth_normals).
Mesh make_uv_sphere(float radius, int slices, int stacks);
// Icosahedron split `subdivisions` times (0..8: 20 * 4^s triangles), each
// new vertex pushed onto the sphere. Normals, no UVs (no seam to place).
Mesh make_icosphere(float radius, int subdivisions);

// A torus around the y axis: the tube's centre circle has radius `major`
// in the xz plane, the tube radius `minor` (0 < minor < major). `rings`
// segments around y (u), `sides` around the tube (v); seams repeat vertices.
Mesh make_torus(float major, float minor, int rings, int sides);

// A cube of side `size`: 24 vertices (4 a face, each with the face's normal),
// 12 triangles (two a face, counter-clockwise from outside), UVs over [0, 1]
// per face; the faces in CubeFace order. No colours, unless `face_colors`
// gives one per face (in CubeFace order) for all four of its vertices.
enum class CubeFace { front, right, top, back, left, bottom };  // +z, +x, +y, -z, -x, -y
Mesh make_cube(float size);
Mesh make_cube(float size, const std::array<glm::vec4, 6>& face_colors);

// A square of side `size` in the xz plane at y = 0, facing +y, UVs over
// [0, 1] with u along +x and v along -z.
Mesh make_plane(float size);
// A heightfield-ready grid: nx by nz cells over the square [-size/2, size/2]^2
// in xz at y = 0, facing +y. Vertex (ix, iz) is index iz * (nx + 1) + ix,
// at x = -size/2 + size * ix / nx, z = -size/2 + size * iz / nz; UV
// (ix / nx, 1 - iz / nz). Set positions[i].y and call compute_smooth_normals.
Mesh make_grid(int nx, int nz, float size);

// A perfect maze (one path between any two cells) of width x height cells,
// carved by a depth-first search driven by Pcg32(seed): the same seed gives
// the same maze everywhere.
struct MazeLayout {
    int width = 0;   // cells along x
    int height = 0;  // cells along z
    // Blocks of a (2 width + 1) x (2 height + 1) grid, row-major along x:
    // cell (cx, cz) is block (2 cx + 1, 2 cz + 1); true where a wall stands.
    std::vector<bool> walls;
    int blocks_x() const { return 2 * width + 1; }
    int blocks_z() const { return 2 * height + 1; }
    bool wall(int bx, int bz) const;  // outside the grid counts as wall
    // World centre of cell (cx, cz) at floor height (y = 0). Blocks are
    // 1 x 1 x 1 world units and the grid is centred at the origin.
    glm::vec3 cell_center(int cx, int cz) const;
};
MazeLayout make_maze_layout(int width, int height, std::uint64_t seed);
// The layout as geometry: a floor (material 0, "floor") under the whole grid
// and unit wall blocks (material 1, "wall"), only the faces that can be seen
// (none between two blocks, none under a block). Width and height 1..256.
Mesh make_maze(int width, int height, std::uint64_t seed);
Mesh make_maze(const MazeLayout& layout);

// Area-weighted vertex normals. With weld_by_position (the default),
// vertices at the same position share one normal, so UV seams and split
// colours do not show as creases. A degenerate triangle adds nothing; a
// vertex whose sum is zero (isolated, or on opposed faces) gets +y. Never
// NaN for finite input.
void compute_smooth_normals(Mesh& mesh, bool weld_by_position = true);
// Every triangle its own three vertices with the face normal (flat
// shading); colours, UVs and materials are copied per corner, tangents
// dropped (call compute_tangents again). Degenerate faces get +y.
void make_faceted(Mesh& mesh);
// Per-vertex tangents from the UVs (Lengyel's method), orthogonalised
// against the normals (computed first if absent). Triangles with degenerate
// UVs add nothing; mirrored UVs get w = -1; a vertex with no usable
// triangle gets a tangent perpendicular to its normal and w = +1. Copies of
// a vertex on a UV seam (same position and normal, tangents within 90
// degrees, same handedness) share one tangent, so the seam shows no crease.
// Throws std::logic_error if the mesh has no UVs.
void compute_tangents(Mesh& mesh);

// Positions by m, normals by its inverse transpose, tangents by m (then
// re-normalised); a mirroring m (negative determinant) also flips the
// triangles' winding so that they stay counter-clockwise from outside.
void transform(Mesh& mesh, const glm::mat4& m);

// Sum of the triangles' areas, in double.
double surface_area(const Mesh& mesh);

}  // namespace gfx
