// mesh.h: procedural shapes against their analytic areas and normals, the
// OBJ loader against a tiny file of known counts and a row of bad files,
// and the normal and tangent builders on degenerate input.
#include <gfx/error.h>
#include <gfx/mesh.h>
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

// One colour a face, in gfx::CubeFace order: front, right, top, back, left, bottom.
const std::array<glm::vec4, 6> test_face_colors = {{
    {0, 0, 1, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {1, 0, 1, 1}, {0, 1, 1, 1}}};

const fs::path data_dir = fs::path(GFX_TEST_DATA_DIR) / "mesh";

glm::vec3 face_normal(const gfx::Mesh& m, std::size_t t) {
    glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
              c = m.positions[m.indices[3 * t + 2]];
    return glm::cross(b - a, c - a);
}

glm::vec3 face_centroid(const gfx::Mesh& m, std::size_t t) {
    return (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
            m.positions[m.indices[3 * t + 2]]) /
           3.0f;
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Every triangle faces away from the point `inside` (true for convex shapes).
void check_outward(const gfx::Mesh& m, const glm::vec3& inside = glm::vec3(0.0f)) {
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        glm::vec3 n = face_normal(m, t);
        if (glm::length(n) == 0.0f) continue;
        INFO("triangle " << t);
        REQUIRE(glm::dot(n, face_centroid(m, t) - inside) > 0.0f);
    }
}

float max_deviation_from_radial(const gfx::Mesh& m) {
    float worst = 0.0f;
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        worst = std::max(worst, std::abs(glm::length(m.normals[v]) - 1.0f));
        worst = std::max(worst, glm::length(m.normals[v] - glm::normalize(m.positions[v])));
    }
    return worst;
}

void check_throws_naming(const fs::path& path, const std::string& what) {
    INFO(path.string());
    try {
        gfx::load_obj(path);
        FAIL("no exception for " << path.string());
    } catch (const gfx::InputError& e) {
        std::string msg = e.what();
        INFO("message: " << msg);
        CHECK(msg.find(path.string()) != std::string::npos);
        CHECK(msg.find(what) != std::string::npos);
    }
}

}  // namespace

TEST_CASE("mesh: sphere areas converge to 4 pi r^2", "[mesh]") {
    const double r = 1.5, exact = 4.0 * std::numbers::pi * r * r;
    const auto radius = static_cast<float>(r);
    // Inscribed polyhedra: always a little under, the gap shrinking with resolution.
    double coarse = gfx::surface_area(gfx::make_uv_sphere(radius, 8, 4));
    double mid = gfx::surface_area(gfx::make_uv_sphere(radius, 32, 16));
    double fine = gfx::surface_area(gfx::make_uv_sphere(radius, 128, 64));
    CHECK(coarse < mid);
    CHECK(mid < fine);
    CHECK(fine < exact);
    CHECK(std::abs(fine - exact) / exact < 0.01);
    CHECK(std::abs(coarse - exact) / exact > 0.05);  // the test can tell coarse from fine

    double ico0 = gfx::surface_area(gfx::make_icosphere(radius, 0));
    double ico5 = gfx::surface_area(gfx::make_icosphere(radius, 5));
    // A regular icosahedron of circumradius r has area 20 (sqrt 3 / 4) a^2,
    // a = r / sin(2 pi / 5).
    const double a = r / std::sin(2.0 * std::numbers::pi / 5.0);
    CHECK(ico0 == Approx(20.0 * std::sqrt(3.0) / 4.0 * a * a).epsilon(1e-5));
    CHECK(ico5 < exact);
    CHECK(std::abs(ico5 - exact) / exact < 0.01);
}

TEST_CASE("mesh: spheres have outward triangles and radial unit normals", "[mesh]") {
    for (const gfx::Mesh& m : {gfx::make_uv_sphere(2.0f, 64, 32), gfx::make_icosphere(2.0f, 3)}) {
        REQUIRE(gfx::mesh_problem(m).empty());
        REQUIRE(m.has_normals());
        check_outward(m);
        CHECK(max_deviation_from_radial(m) < 1e-5f);  // the analytic normals they ship
    }
    // Area-weighted normals are first-order accurate on a sphere: the
    // error halves with each halving of the edges, and falls under 1e-3 at
    // 7 subdivisions (327680 triangles).
    auto smooth_error = [](gfx::Mesh m) {
        m.normals.clear();
        gfx::compute_smooth_normals(m);
        return max_deviation_from_radial(m);
    };
    float previous = smooth_error(gfx::make_icosphere(1.0f, 3));
    for (int s = 4; s <= 7; ++s) {
        float e = smooth_error(gfx::make_icosphere(1.0f, s));
        INFO("subdivisions " << s);
        CHECK(e / previous == Approx(0.5).margin(0.02));
        previous = e;
    }
    CHECK(previous < 1e-3f);
    // The UV sphere's worst vertices sit next to the poles; the same rate.
    float uv_coarse = smooth_error(gfx::make_uv_sphere(1.0f, 64, 32));
    float uv_fine = smooth_error(gfx::make_uv_sphere(1.0f, 256, 128));
    CHECK(uv_fine / uv_coarse == Approx(0.25).margin(0.02));
    CHECK(uv_fine < 5e-3f);
    gfx::Mesh ico = gfx::make_icosphere(1.0f, 2);
    CHECK(ico.triangle_count() == 20 * 16);
    CHECK(ico.vertex_count() == 10 * 16 + 2);  // Euler: V = 10 * 4^s + 2
    gfx::Mesh uv = gfx::make_uv_sphere(1.0f, 16, 8);
    CHECK(uv.triangle_count() == 2 * 16 * 8 - 2 * 16);  // one triangle per pole quad
    CHECK(uv.has_uvs());
}

TEST_CASE("mesh: smooth normals weld UV seams only when asked", "[mesh]") {
    const int slices = 32, stacks = 16;
    gfx::Mesh welded = gfx::make_uv_sphere(1.0f, slices, stacks);
    gfx::Mesh unwelded = welded;
    gfx::compute_smooth_normals(welded, true);
    gfx::compute_smooth_normals(unwelded, false);
    const int ring = stacks / 2;  // the equator: interior normals are radial by symmetry
    auto vertex = [&](int j) { return static_cast<std::size_t>(ring * (slices + 1) + j); };
    auto error = [&](const gfx::Mesh& m, std::size_t v) {
        return glm::length(m.normals[v] - glm::normalize(m.positions[v]));
    };
    CHECK(error(welded, vertex(5)) < 1e-5f);
    CHECK(error(unwelded, vertex(5)) < 1e-5f);
    // On the seam (j = 0 and its twin j = slices), an unwelded vertex sees
    // the faces of one side only: tilted by half a slice, about pi / 32.
    CHECK(error(unwelded, vertex(0)) ==
          Approx(std::sin(std::numbers::pi / 2 / slices) * 2).epsilon(0.1));
    CHECK(error(welded, vertex(0)) < 1e-5f);
    CHECK(welded.normals[vertex(0)] == welded.normals[vertex(slices)]);
}

TEST_CASE("mesh: the torus has area 4 pi^2 R r and outward normals", "[mesh]") {
    const float big = 1.0f, small = 0.25f;
    gfx::Mesh torus = gfx::make_torus(big, small, 96, 48);
    REQUIRE(gfx::mesh_problem(torus).empty());
    const double exact = 4.0 * std::numbers::pi * std::numbers::pi * big * small;
    CHECK(gfx::surface_area(torus) < exact);
    CHECK(gfx::surface_area(torus) == Approx(exact).epsilon(0.005));
    for (std::size_t t = 0; t < torus.triangle_count(); ++t) {
        // Outward: away from the nearest point of the tube's centre circle.
        glm::vec3 c = face_centroid(torus, t);
        glm::vec3 ring = big * glm::normalize(glm::vec3(c.x, 0.0f, c.z));
        INFO("triangle " << t);
        REQUIRE(glm::dot(face_normal(torus, t), c - ring) > 0.0f);
    }
    for (std::size_t v = 0; v < torus.vertex_count(); ++v) {
        glm::vec3 p = torus.positions[v];
        glm::vec3 ring = big * glm::normalize(glm::vec3(p.x, 0.0f, p.z));
        CHECK(glm::length(torus.normals[v] - (p - ring) / small) < 1e-5f);
    }
    CHECK_THROWS_AS(gfx::make_torus(1.0f, 1.0f, 8, 8), gfx::InputError);
}

TEST_CASE("mesh: save_obj and load_obj round-trip exactly", "[mesh]") {
    const fs::path dir =
        fs::temp_directory_path() / ("gfx-mesh-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    struct Cleanup {
        fs::path p;
        ~Cleanup() {
            std::error_code ec;
            fs::remove_all(p, ec);
        }
    } cleanup{dir};
    auto same_corners = [](const gfx::Mesh& a, const gfx::Mesh& b) {
        REQUIRE(a.triangle_count() == b.triangle_count());
        for (std::size_t i = 0; i < a.indices.size(); ++i) {
            const std::uint32_t va = a.indices[i], vb = b.indices[i];
            REQUIRE(a.positions[va] == b.positions[vb]);
            if (a.has_normals()) REQUIRE(a.normals[va] == b.normals[vb]);
            if (a.has_uvs()) REQUIRE(a.uvs[va] == b.uvs[vb]);
            if (a.has_colors()) REQUIRE(glm::vec3(a.colors[va]) == glm::vec3(b.colors[vb]));
        }
    };
    gfx::Mesh maze = gfx::make_maze(4, 3, 9);
    maze.materials[1].diffuse_texture = dir / "tex" / "bricks.png";
    gfx::save_obj(dir / "maze.obj", maze);
    CHECK(fs::exists(dir / "maze.mtl"));
    gfx::Mesh back = gfx::load_obj(dir / "maze.obj");
    same_corners(maze, back);
    CHECK(back.material_ids == maze.material_ids);
    REQUIRE(back.materials.size() == 2);
    CHECK(back.materials[1].diffuse == maze.materials[1].diffuse);
    CHECK(back.materials[1].diffuse_texture == dir / "tex" / "bricks.png");

    gfx::Mesh cube = gfx::make_cube(1.0f, test_face_colors);  // with colours
    gfx::save_obj(dir / "cube.obj", cube);
    gfx::Mesh cube_back = gfx::load_obj(dir / "cube.obj");
    CHECK(cube_back.has_colors());
    same_corners(cube, cube_back);

    gfx::Mesh bare;
    bare.positions = {{0.1f, 0.2f, 0.3f}, {1e-7f, -3e5f, 7.0f}, {0, 1, 0}};
    bare.indices = {0, 1, 2};
    gfx::save_obj(dir / "bare.obj", bare);
    gfx::Mesh bare_back = gfx::load_obj(dir / "bare.obj");
    CHECK_FALSE(bare_back.has_normals());
    CHECK_FALSE(bare_back.has_uvs());
    same_corners(bare, bare_back);

    bare.positions[1].x = NAN;
    CHECK_THROWS_AS(gfx::save_obj(dir / "nan.obj", bare), gfx::InputError);
    CHECK_FALSE(fs::exists(dir / "nan.obj"));
}

TEST_CASE("mesh: the shipped assets load, closed and outward", "[mesh]") {
    const fs::path dir = fs::path(GFX_SOURCE_DIR) / "assets" / "meshes";
    struct Asset {
        const char* file;
        std::size_t vertices, triangles;
        bool normals, uvs;
        double volume;  // 0: only its sign is known
    };
    const double pi = std::numbers::pi;
    const Asset assets[] = {
        {"torus.obj", 325, 576, true, true, 2.0 * pi * pi * 1.0 * 0.35 * 0.35},
        {"gem.obj", 240, 80, true, false, 0.0},
        {"trefoil.obj", 640, 1280, false, false, 0.0},
    };
    for (const Asset& a : assets) {
        INFO(a.file);
        const gfx::Mesh m = gfx::load_obj(dir / a.file);
        CHECK(gfx::mesh_problem(m).empty());
        CHECK(m.vertex_count() == a.vertices);
        CHECK(m.triangle_count() == a.triangles);
        CHECK(m.has_normals() == a.normals);
        CHECK(m.has_uvs() == a.uvs);
        CHECK(fs::file_size(dir / a.file) < 50 * 1024);
        // Divergence theorem: the signed volume of a closed, outward mesh.
        double volume = 0.0;
        for (std::size_t t = 0; t < m.triangle_count(); ++t) {
            glm::dvec3 p0(m.positions[m.indices[3 * t]]), p1(m.positions[m.indices[3 * t + 1]]),
                p2(m.positions[m.indices[3 * t + 2]]);
            volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
        }
        CHECK(volume > 0.0);
        // Inscribed: a 12-gon tube on a 24-gon ring holds about 3 / pi *
        // sin(pi / 12) * 24 / (2 pi) = 0.944 of the smooth torus.
        if (a.volume > 0.0) CHECK(volume / a.volume == Approx(0.944).margin(0.005));
    }
}

TEST_CASE("mesh: the cube, and one colour a face", "[mesh]") {
    const gfx::Mesh bare = gfx::make_cube(2.0f);
    CHECK_FALSE(bare.has_colors());
    const gfx::Mesh cube = gfx::make_cube(2.0f, test_face_colors);
    CHECK(cube.positions == bare.positions);
    CHECK(cube.normals == bare.normals);
    CHECK(cube.uvs == bare.uvs);
    CHECK(cube.indices == bare.indices);
    REQUIRE(gfx::mesh_problem(cube).empty());
    CHECK(cube.triangle_count() == 12);
    CHECK(cube.vertex_count() == 24);
    REQUIRE(cube.has_colors());
    REQUIRE(cube.has_normals());
    CHECK(cube.has_uvs());
    CHECK_FALSE(cube.has_tangents());
    check_outward(cube);

    struct Face {
        glm::vec3 normal;
        glm::vec4 color;
        const char* name;
    };
    const Face faces[] = {
        {{0, 0, 1}, {0, 0, 1, 1}, "front blue"},   {{1, 0, 0}, {0, 1, 0, 1}, "right green"},
        {{0, 1, 0}, {1, 0, 0, 1}, "top red"},      {{0, 0, -1}, {1, 1, 0, 1}, "back yellow"},
        {{-1, 0, 0}, {1, 0, 1, 1}, "left purple"}, {{0, -1, 0}, {0, 1, 1, 1}, "bottom cyan"},
    };
    std::set<int> seen;
    for (std::size_t t = 0; t < cube.triangle_count(); ++t) {
        glm::vec3 n = glm::normalize(face_normal(cube, t));
        for (int f = 0; f < 6; ++f) {
            if (glm::dot(n, faces[f].normal) < 0.999f) continue;
            INFO(faces[f].name << ", triangle " << t);
            seen.insert(f);
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = cube.indices[3 * t + k];
                CHECK(cube.colors[v] == faces[f].color);
                CHECK(cube.normals[v] == faces[f].normal);
                // On the face's plane, at half the size from the centre.
                CHECK(glm::dot(cube.positions[v], faces[f].normal) == 1.0f);
            }
        }
    }
    CHECK(seen.size() == 6);
    gfx::Bounds b = gfx::bounds(cube);
    CHECK(b.min == glm::vec3(-1.0f));
    CHECK(b.max == glm::vec3(1.0f));
    CHECK(gfx::surface_area(cube) == Approx(24.0));
}

TEST_CASE("mesh: plane and grid face up with the documented layout", "[mesh]") {
    gfx::Mesh plane = gfx::make_plane(4.0f);
    CHECK(plane.triangle_count() == 2);
    for (std::size_t t = 0; t < 2; ++t)
        CHECK(glm::normalize(face_normal(plane, t)) == glm::vec3(0, 1, 0));
    CHECK(gfx::surface_area(plane) == Approx(16.0));

    const int nx = 4, nz = 3;
    gfx::Mesh grid = gfx::make_grid(nx, nz, 2.0f);
    REQUIRE(gfx::mesh_problem(grid).empty());
    CHECK(grid.vertex_count() == (nx + 1) * (nz + 1));
    CHECK(grid.triangle_count() == 2 * nx * nz);
    for (std::size_t t = 0; t < grid.triangle_count(); ++t)
        CHECK(glm::normalize(face_normal(grid, t)).y == Approx(1.0f));
    // Vertex (ix, iz) = iz * (nx + 1) + ix.
    const auto at = [&](int ix, int iz) { return grid.positions[iz * (nx + 1) + ix]; };
    CHECK(at(0, 0) == glm::vec3(-1, 0, -1));
    CHECK(at(nx, nz) == glm::vec3(1, 0, 1));
    CHECK(at(2, 0).x == Approx(0.0f).margin(1e-7));
    CHECK(grid.uvs[0] == glm::vec2(0, 1));
    CHECK(grid.uvs[nz * (nx + 1) + nx] == glm::vec2(1, 0));

    // A heightfield ridge along z: smooth normals lean away from it.
    for (int iz = 0; iz <= nz; ++iz) grid.positions[iz * (nx + 1) + 2].y = 1.0f;
    gfx::compute_smooth_normals(grid);
    // Interior vertex (ix, 1) is index 5 + ix; its six triangles split three
    // and three across the ridge, so the ridge top's normal is straight up.
    CHECK(grid.normals[6].x < 0.0f);
    CHECK(grid.normals[8].x > 0.0f);
    CHECK(grid.normals[7].x == Approx(0.0f).margin(1e-6));
    CHECK(grid.normals[7].y == Approx(1.0f));

    CHECK_THROWS_AS(gfx::make_grid(0, 3, 1.0f), gfx::InputError);
    CHECK_THROWS_AS(gfx::make_plane(NAN), gfx::InputError);
    CHECK_THROWS_AS(gfx::make_uv_sphere(1.0f, 2, 8), gfx::InputError);
    CHECK_THROWS_AS(gfx::make_icosphere(-1.0f, 2), gfx::InputError);
    CHECK_THROWS_AS(gfx::make_icosphere(1.0f, 99), gfx::InputError);
}

TEST_CASE("mesh: the maze is perfect and follows its seed", "[mesh]") {
    const int w = 9, h = 7;
    gfx::MazeLayout layout = gfx::make_maze_layout(w, h, 42);
    // A perfect maze on w x h cells is a spanning tree: w h - 1 open walls
    // between cells, and every cell reachable from (0, 0).
    int open_between = 0;
    for (int bz = 0; bz < layout.blocks_z(); ++bz)
        for (int bx = 0; bx < layout.blocks_x(); ++bx)
            if (!layout.wall(bx, bz) && (bx % 2 == 0 || bz % 2 == 0)) ++open_between;
    CHECK(open_between == w * h - 1);
    std::vector<bool> reached(static_cast<std::size_t>(w * h));
    std::vector<std::pair<int, int>> todo = {{0, 0}};
    reached[0] = true;
    int count = 1;
    while (!todo.empty()) {
        auto [cx, cz] = todo.back();
        todo.pop_back();
        const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (auto& s : d) {
            int nx = cx + s[0], nz = cz + s[1];
            if (nx < 0 || nz < 0 || nx >= w || nz >= h || reached[nz * w + nx]) continue;
            if (layout.wall(2 * cx + 1 + s[0], 2 * cz + 1 + s[1])) continue;
            reached[nz * w + nx] = true;
            ++count;
            todo.emplace_back(nx, nz);
        }
    }
    CHECK(count == w * h);
    for (int bx = 0; bx < layout.blocks_x(); ++bx) CHECK(layout.wall(bx, 0));  // closed border
    CHECK(layout.wall(-1, 3));

    gfx::Mesh a = gfx::make_maze(w, h, 42), again = gfx::make_maze(w, h, 42);
    gfx::Mesh other = gfx::make_maze(w, h, 43);
    REQUIRE(gfx::mesh_problem(a).empty());
    CHECK(a.positions == again.positions);
    CHECK(a.indices == again.indices);
    CHECK(gfx::make_maze_layout(w, h, 43).walls != layout.walls);
    CHECK(other.positions != a.positions);
    REQUIRE(a.materials.size() == 2);
    CHECK(a.materials[0].name == "floor");
    CHECK(a.materials[1].name == "wall");
    // The floor's visible area is the open blocks (1 each); walls are unit high.
    int open_blocks = 0;
    for (bool wall : layout.walls) open_blocks += wall ? 0 : 1;
    double floor_area = 0.0;
    for (std::size_t t = 0; t < a.triangle_count(); ++t)
        if (a.material_ids[t] == 0) floor_area += 0.5 * glm::length(face_normal(a, t));
    CHECK(floor_area == Approx(open_blocks));
    gfx::Bounds b = gfx::bounds(a);
    CHECK(b.min == glm::vec3(-0.5f * (2 * w + 1), 0.0f, -0.5f * (2 * h + 1)));
    CHECK(b.max == glm::vec3(0.5f * (2 * w + 1), 1.0f, 0.5f * (2 * h + 1)));
    CHECK(layout.cell_center(0, 0) ==
          glm::vec3(-0.5f * (2 * w + 1) + 1.5f, 0.0f, -0.5f * (2 * h + 1) + 1.5f));
    // Every face points out of its block: the normal points into open air.
    for (std::size_t t = 0; t < a.triangle_count(); ++t) {
        glm::vec3 n = glm::normalize(face_normal(a, t));
        glm::vec3 probe = face_centroid(a, t) + 0.25f * n;
        int bx = static_cast<int>(std::floor(probe.x + 0.5f * (2 * w + 1)));
        int bz = static_cast<int>(std::floor(probe.z + 0.5f * (2 * h + 1)));
        bool air = probe.y > 1.0f || !layout.wall(bx, bz) || bx < 0 || bz < 0 ||
                   bx >= layout.blocks_x() || bz >= layout.blocks_z();
        INFO("triangle " << t);
        REQUIRE(air);
    }
    CHECK_THROWS_AS(gfx::make_maze(0, 5, 1), gfx::InputError);
}

TEST_CASE("mesh: the tiny OBJ loads with known counts and material", "[mesh]") {
    const gfx::Mesh m = gfx::load_obj(data_dir / "tiny.obj");
    REQUIRE(gfx::mesh_problem(m).empty());
    CHECK(m.vertex_count() == 5);
    CHECK(m.triangle_count() == 3);  // a quad fanned into two, and a triangle
    CHECK(m.has_normals());
    CHECK(m.has_uvs());
    CHECK_FALSE(m.has_colors());
    REQUIRE(m.materials.size() == 2);
    CHECK(m.material_ids == std::vector<std::uint32_t>{0, 0, 1});
    CHECK(m.materials[0].name == "checker");
    CHECK(m.materials[0].diffuse_texture ==
          (data_dir / "textures" / "checker.png").lexically_normal());
    CHECK(fs::exists(m.materials[0].diffuse_texture));
    CHECK(m.materials[1].diffuse_texture.empty());
    CHECK(m.materials[1].diffuse == glm::vec3(0.5f, 0.25f, 0.125f));
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
        CHECK(glm::normalize(face_normal(m, t)) == glm::vec3(0, 0, 1));  // CCW kept
    gfx::Bounds b = gfx::bounds(m);
    CHECK(b.min == glm::vec3(0, 0, 0));
    CHECK(b.max == glm::vec3(2, 1, 0));
}

TEST_CASE("mesh: bad OBJ files throw InputError naming the file", "[mesh]") {
    check_throws_naming(data_dir / "no_such_file.obj", "no such file");
    check_throws_naming(data_dir, "folder");
    check_throws_naming(data_dir / "bad_garbage.obj", "not an OBJ");
    check_throws_naming(data_dir / "bad_text.obj", "no faces");
    check_throws_naming(data_dir / "bad_index.obj", "out of range");
    check_throws_naming(data_dir / "bad_negative_index.obj", "out of range");
    check_throws_naming(data_dir / "bad_nan.obj", "not a finite number");
    check_throws_naming(data_dir / "bad_inf.obj", "not a finite number");
    check_throws_naming(data_dir / "bad_truncated.obj", "truncated");
    check_throws_naming(data_dir / "bad_truncated_vertex.obj", "truncated");
    check_throws_naming(data_dir / "bad_no_faces.obj", "no faces");
    check_throws_naming(data_dir / "bad_missing_mtl.obj", "nowhere.mtl");
    // The line number of the problem is in the message.
    CHECK_THROWS_WITH(gfx::load_obj(data_dir / "bad_nan.obj"), Catch::Contains("bad_nan.obj:2:"));
}

TEST_CASE("mesh: every cut and every flipped byte of an OBJ loads or throws InputError",
          "[mesh]") {
    const fs::path dir = fs::temp_directory_path() / ("gfx-mesh-cut-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    struct Cleanup {
        fs::path p;
        ~Cleanup() {
            std::error_code ec;
            fs::remove_all(p, ec);
        }
    } cleanup{dir};
    fs::copy_file(data_dir / "tiny.mtl", dir / "tiny.mtl");
    std::string text;
    {
        std::ifstream in(data_dir / "tiny.obj", std::ios::binary);
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    REQUIRE(text.size() > 100);
    const fs::path cut = dir / "tiny.obj";
    auto try_load = [&](const std::string& bytes) {
        {
            std::ofstream out(cut, std::ios::binary | std::ios::trunc);
            out << bytes;
        }
        try {
            gfx::Mesh m = gfx::load_obj(cut);
            // Whatever loads is consistent.
            REQUIRE(gfx::mesh_problem(m).empty());
            return 1;
        } catch (const gfx::InputError& e) {
            REQUIRE(std::string(e.what()).find(cut.string()) != std::string::npos);
            return 0;
        }
    };
    int loaded = 0;
    for (std::size_t n = 0; n <= text.size(); ++n) loaded += try_load(text.substr(0, n));
    CHECK(loaded > 0);                 // the full file, and cuts after its last face
    CHECK(loaded < static_cast<int>(text.size()));  // most cuts break a face or the mtllib
    const char replacements[] = {'\0', '/', '-', '9', ' ', '\n', 'x', '.'};
    for (std::size_t i = 0; i < text.size(); ++i) {
        std::string bytes = text;
        bytes[i] = replacements[i % sizeof replacements];
        try_load(bytes);
    }
}

TEST_CASE("mesh: tangents of a UV-mapped quad are its axes", "[mesh]") {
    // A quad in the xy plane facing +z with u along +x and v along +y:
    // tangent +x, bitangent +y = cross(n, t), so w = +1.
    gfx::Mesh quad;
    quad.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
    quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    gfx::compute_tangents(quad);
    REQUIRE(quad.has_normals());
    REQUIRE(quad.has_tangents());
    for (std::size_t v = 0; v < 4; ++v) {
        CHECK(quad.normals[v] == glm::vec3(0, 0, 1));
        CHECK(glm::length(glm::vec3(quad.tangents[v]) - glm::vec3(1, 0, 0)) < 1e-6f);
        CHECK(quad.tangents[v].w == 1.0f);
    }

    SECTION("mirrored in u: tangent -x, handedness -1") {
        for (auto& uv : quad.uvs) uv.x = 1.0f - uv.x;
        gfx::compute_tangents(quad);
        for (std::size_t v = 0; v < 4; ++v) {
            CHECK(glm::length(glm::vec3(quad.tangents[v]) - glm::vec3(-1, 0, 0)) < 1e-6f);
            CHECK(quad.tangents[v].w == -1.0f);
        }
    }
    SECTION("rotated UVs: u along +y gives tangent +y") {
        quad.uvs = {{0, 1}, {0, 0}, {1, 0}, {1, 1}};  // u grows with y, v shrinks with x
        gfx::compute_tangents(quad);
        for (std::size_t v = 0; v < 4; ++v) {
            CHECK(glm::length(glm::vec3(quad.tangents[v]) - glm::vec3(0, 1, 0)) < 1e-6f);
            CHECK(quad.tangents[v].w == 1.0f);  // bitangent -x = cross(+z, +y)
        }
    }
    SECTION("the cube's faces: tangent along each face's u axis") {
        gfx::Mesh cube = gfx::make_cube(1.0f);
        gfx::compute_tangents(cube);
        for (std::size_t v = 0; v < cube.vertex_count(); ++v) {
            glm::vec3 t(cube.tangents[v]);
            CHECK(std::abs(glm::dot(t, cube.normals[v])) < 1e-6f);
            CHECK(glm::length(t) == Approx(1.0f));
            CHECK(cube.tangents[v].w == 1.0f);
        }
        CHECK(glm::vec3(cube.tangents[0]) == glm::vec3(1, 0, 0));  // front face: u along +x
    }
    SECTION("a UV sphere: along the parallels, the same on both sides of the seam") {
        const int slices = 24, stacks = 12;
        gfx::Mesh sphere = gfx::make_uv_sphere(1.0f, slices, stacks);
        gfx::compute_tangents(sphere);
        const int ring = stacks / 2;  // the equator
        for (int j = 0; j <= slices; ++j) {
            INFO("slice " << j);
            const double phi = 2.0 * std::numbers::pi * j / slices;  // from +z towards +x
            const glm::vec3 expect(static_cast<float>(std::cos(phi)), 0.0f,
                                   static_cast<float>(-std::sin(phi)));
            const glm::vec4 t = sphere.tangents[static_cast<std::size_t>(ring * (slices + 1) + j)];
            CHECK(glm::length(glm::vec3(t) - expect) < 1e-5f);
            CHECK(t.w == 1.0f);
        }
    }
    SECTION("the loaded OBJ's quad") {
        gfx::Mesh m = gfx::load_obj(data_dir / "tiny.obj");
        gfx::compute_tangents(m);
        CHECK(glm::length(glm::vec3(m.tangents[0]) - glm::vec3(1, 0, 0)) < 1e-6f);
    }
}

TEST_CASE("mesh: degenerate triangles and UVs produce no NaN", "[mesh]") {
    gfx::Mesh m;
    m.positions = {
        {0, 0, 0},     {1, 0, 0},         {0, 1, 0},          // a good triangle
        {5, 5, 5},     {5, 5, 5},         {5, 5, 5},          // all three corners at one point
        {0, 0, 2},     {1, 0, 2},         {2, 0, 2},          // collinear
        {9, 9, 9},                                            // isolated: in no triangle
        {0, 0, 3e19f}, {3e19f, 0, 3e19f}, {0, 3e19f, 3e19f},  // would overflow in float
    };
    m.uvs = {{0, 0},    {1, 0}, {0, 1}, {0, 0},       {0, 0},       {0, 0},      {0, 0},
             {0.5f, 0}, {1, 0}, {0, 0}, {0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}};  // last: UVs on
                                                                                    // one point
    m.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12};
    gfx::compute_smooth_normals(m, false);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        INFO("vertex " << v);
        CHECK(finite(m.normals[v]));
        CHECK(glm::length(m.normals[v]) == Approx(1.0f));
    }
    CHECK(m.normals[0] == glm::vec3(0, 0, 1));
    CHECK(m.normals[9] == glm::vec3(0, 1, 0));  // the isolated vertex's defined normal
    CHECK(m.normals[3] == glm::vec3(0, 1, 0));
    CHECK(glm::length(m.normals[10] - glm::vec3(0, 0, 1)) < 1e-6f);  // no overflow
    gfx::compute_tangents(m);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        INFO("vertex " << v);
        glm::vec3 t(m.tangents[v]);
        CHECK(finite(t));
        CHECK(glm::length(t) == Approx(1.0f));
        CHECK(std::abs(glm::dot(t, m.normals[v])) < 1e-5f);
        CHECK(std::abs(m.tangents[v].w) == 1.0f);
    }
    gfx::Mesh faceted = m;
    gfx::make_faceted(faceted);
    CHECK(faceted.vertex_count() == 12);
    for (const glm::vec3& n : faceted.normals) CHECK(finite(n));
    CHECK(gfx::mesh_problem(faceted).empty());

    gfx::Mesh empty;
    CHECK(gfx::bounds(empty).empty());
    CHECK(gfx::bounds(empty).center() == glm::vec3(0.0f));
    gfx::compute_smooth_normals(empty);
    CHECK(empty.normals.empty());
}

TEST_CASE("mesh: transforms keep normals and winding outward", "[mesh]") {
    gfx::Mesh sphere = gfx::make_icosphere(1.0f, 1);
    // Non-uniform scale, a mirror and a move: normals by the inverse
    // transpose, winding flipped by the mirror.
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 0)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(-2, 1, 0.5f));
    gfx::transform(sphere, m);
    check_outward(sphere, {3, 0, 0});
    for (std::size_t v = 0; v < sphere.vertex_count(); ++v) {
        // An ellipsoid's normal is along (x / a^2, y / b^2, z / c^2).
        glm::vec3 p = sphere.positions[v] - glm::vec3(3, 0, 0);
        glm::vec3 expect = glm::normalize(p / glm::vec3(4, 1, 0.25f));
        CHECK(glm::length(sphere.normals[v] - expect) < 1e-5f);
    }
    gfx::Mesh flat = gfx::make_plane(1.0f);
    gfx::transform(flat, glm::scale(glm::mat4(1.0f), glm::vec3(1, 0, 1)));  // singular
    for (const glm::vec3& n : flat.normals) CHECK(n == glm::vec3(0, 1, 0));
}

TEST_CASE("mesh: append keeps shared attributes and shifts materials", "[mesh]") {
    gfx::Mesh a = gfx::make_maze(2, 2, 1);
    const std::size_t va = a.vertex_count(), ta = a.triangle_count();
    gfx::Mesh b = gfx::make_maze(2, 2, 2);
    a.append(b);
    CHECK(a.vertex_count() == va + b.vertex_count());
    CHECK(a.materials.size() == 4);
    CHECK(a.material_ids[ta] == b.material_ids[0] + 2);
    CHECK(a.indices[3 * ta] == b.indices[0] + va);
    CHECK(gfx::mesh_problem(a).empty());
    a.append(gfx::make_icosphere(1.0f, 0));  // no UVs, no materials
    CHECK_FALSE(a.has_uvs());
    CHECK_FALSE(a.has_materials());
    CHECK(a.has_normals());
    CHECK(gfx::mesh_problem(a).empty());

    gfx::Mesh broken = gfx::make_cube(1.0f);
    broken.indices.back() = 99;
    CHECK_THAT(gfx::mesh_problem(broken), Catch::Contains("out of range"));
    broken = gfx::make_cube(1.0f);
    broken.normals.pop_back();
    CHECK_THAT(gfx::mesh_problem(broken), Catch::Contains("normals"));
}
