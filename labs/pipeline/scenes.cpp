// Given code of the pipeline lab: the scenes, and how a scene is drawn
// through the software pipeline.
#include "scenes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gfx/error.h>

#include "opengl.h"
#include "programs.h"
#include "textures.h"

namespace pipeline {

// ---- shading modes ------------------------------------------------------------

const std::vector<Shading>& all_shadings() {
    static const std::vector<Shading> modes = {
        {"trivial", "ConstColorVP", "TrivialColorFP", false},
        {"zbuffer", "ConstColorVP", "ColorZBufferFP", false},
        {"smooth", "SmoothShadedVP", "ColorZBufferFP", false},
        {"textured", "TexturedSmoothShadedVP", "TexturedFP", true},
        {"phong", "FragmentShadedVP", "PhongShadedFP", false},
        {"textured_phong", "TexturedFragmentShadedVP", "TexturedPhongFP", true},
        {"reflection", "FragmentShadedVP", "ReflectionMapFP", false},
        {"normal_map", "NormalMappedVP", "NormalMappedFP", true},
    };
    return modes;
}

const Shading& find_shading(const std::string& name) {
    for (const Shading& s : all_shadings())
        if (s.name == name) return s;
    throw gfx::InputError("--param shading=" + name +
                          ": expected trivial, zbuffer, smooth, textured, phong, textured_phong, "
                          "reflection or normal_map");
}

namespace {

Texture::Filter parse_filter(const std::string& name) {
    if (name == "nearest") return Texture::Filter::nearest;
    if (name == "bilinear") return Texture::Filter::bilinear;
    if (name == "trilinear") return Texture::Filter::trilinear;
    throw gfx::InputError("--param filter=" + name + ": expected nearest, bilinear or trilinear");
}

// The texture a scene binds, by --param texture=NAME (the scene's own by
// default). npot and one are the stress cases' 37 x 23 and 1 x 1 textures.
gfx::ImageRgba8 texture_image(const std::string& name) {
    if (name == "checker") return make_checker_image(64, 64, 8);
    if (name == "grid") return make_grid_image(128, 128);
    if (name == "brick") return make_brick_image(128, 128);
    if (name == "npot") return make_checker_image(37, 23, 5);
    if (name == "one") return gfx::ImageRgba8(1, 1, gfx::Rgba8{200, 120, 40, 255});
    throw gfx::InputError("--param texture=" + name + ": expected checker, grid, brick, npot or one");
}

void set_color(gfx::Mesh& mesh, const glm::vec3& color) {
    mesh.colors.assign(mesh.positions.size(), glm::vec4(color, 1.0f));
}

gfx::Camera look(const glm::vec3& eye, const glm::vec3& target, float near_plane = 0.1f,
                 float far_plane = 50.0f) {
    gfx::Camera c;
    c.eye = eye;
    c.target = target;
    c.fov_y_degrees = 45.0f;
    c.near_plane = near_plane;
    c.far_plane = far_plane;
    return c;
}

// The default lights, in eye space: a white key light above left, a dim
// bluish fill light on the right.
std::vector<Light> default_lights() {
    return {{{-3.0f, 4.0f, 2.0f}, {0.75f, 0.75f, 0.7f}}, {{4.0f, 0.5f, 1.0f}, {0.25f, 0.28f, 0.35f}}};
}

// --param light=default|grazing|surface|one: the stress variants put one
// light in the plane of the surface the scene is about, or on it.
std::vector<Light> lights_for(const std::string& light, const glm::vec3& surface_point_eye,
                              const glm::vec3& grazing_eye) {
    if (light == "default") return default_lights();
    if (light == "one") return {{{-3.0f, 4.0f, 2.0f}, {0.9f, 0.9f, 0.9f}}};
    if (light == "grazing") return {{grazing_eye, {0.9f, 0.9f, 0.9f}}};
    if (light == "surface") return {{surface_point_eye, {0.9f, 0.9f, 0.9f}}, default_lights()[1]};
    throw gfx::InputError("--param light=" + light + ": expected default, one, grazing or surface");
}

// --param normals=zero: every third vertex gets a zero-length normal.
void apply_normals_param(const gfx::Params& params, std::vector<DrawItem>& items) {
    const std::string normals = params.get_string("normals", "mesh");
    if (normals == "mesh") return;
    if (normals != "zero") throw gfx::InputError("--param normals=" + normals + ": expected mesh or zero");
    for (DrawItem& item : items)
        for (std::size_t i = 0; i < item.mesh.normals.size(); i += 3) item.mesh.normals[i] = glm::vec3(0.0f);
}

// ---- the scenes' geometry -------------------------------------------------------

DrawItem triangle_item(float tilt_degrees) {
    DrawItem item;
    gfx::Mesh& m = item.mesh;
    m.positions = {{-1.0f, -0.8f, 0.0f}, {1.0f, -0.8f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    // Like the colours, but not exactly: the texture and the colours do not
    // line up, so that a wrong slot shows.
    m.uvs = {{0.0f, 0.0f}, {1.0f, 0.1f}, {0.4f, 1.0f}};
    m.normals.assign(3, {0.0f, 0.0f, 1.0f});
    m.indices = {0, 1, 2};
    item.model = glm::rotate(glm::mat4(1.0f), glm::radians(tilt_degrees), glm::vec3(0, 1, 0));
    return item;
}

// The cube's face colours in gfx::CubeFace order: those of the zbuffer lab's
// cube, so that the two labs' cube scenes look alike.
constexpr std::array<glm::vec4, 6> cube_face_colors = {{
    {0.0f, 0.0f, 1.0f, 1.0f},  // front  (+z): blue
    {0.0f, 1.0f, 0.0f, 1.0f},  // right  (+x): green
    {1.0f, 0.0f, 0.0f, 1.0f},  // top    (+y): red
    {1.0f, 1.0f, 0.0f, 1.0f},  // back   (-z): yellow
    {1.0f, 0.0f, 1.0f, 1.0f},  // left   (-x): purple
    {0.0f, 1.0f, 1.0f, 1.0f},  // bottom (-y): cyan
}};

gfx::Mesh cube_mesh() {
    return gfx::make_cube(1.5f, cube_face_colors);  // a colour, a normal and uvs 0..1 per face
}

// Object positions become the uvs (x, y), as the Balls scene specifies.
void uv_from_xy(gfx::Mesh& m) {
    m.uvs.resize(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) m.uvs[i] = {m.positions[i].x, m.positions[i].y};
}

}  // namespace

std::vector<DrawItem> make_balls(int segments) {
    // 2048 (the sweep's finest, 8 million triangles) renders in seconds; more would not.
    if (segments < 4 || segments > 2048)
        throw gfx::InputError("--param segments: expected 4 to 2048");
    std::vector<DrawItem> items(2);
    const glm::vec3 colors[2] = {{0.9f, 0.45f, 0.15f}, {0.15f, 0.55f, 0.8f}};
    const glm::vec3 centres[2] = {{-1.05f, 0.0f, 0.0f}, {1.05f, 0.0f, -0.4f}};
    for (int k = 0; k < 2; ++k) {
        gfx::Mesh m = gfx::make_uv_sphere(1.0f, segments, std::max(2, segments / 2));
        set_color(m, colors[k]);
        uv_from_xy(m);
        items[k].mesh = std::move(m);
        items[k].model = glm::translate(glm::mat4(1.0f), centres[k]);
    }
    return items;
}

namespace {

#include "bunny_obj.inc"  // const char bunny_obj[]: assets/meshes/bunny.obj

}  // namespace

gfx::Mesh bunny_mesh() {
    // The file has `v x y z` and `f a b c` lines only (see assets/meshes/README.md).
    gfx::Mesh m;
    std::istringstream in(bunny_obj);
    std::string tag;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream l(line);
        if (!(l >> tag)) continue;
        if (tag == "v") {
            glm::vec3 p;
            l >> p.x >> p.y >> p.z;
            m.positions.push_back(p);
        } else if (tag == "f") {
            for (int i = 0; i < 3; ++i) {
                std::uint32_t k = 0;
                l >> k;
                m.indices.push_back(k - 1);
            }
        }
    }
    // Centre and scale to height 1.
    const gfx::Bounds b = gfx::bounds(m);
    const float s = 1.0f / b.extent().y;
    for (glm::vec3& p : m.positions) p = (p - b.center()) * s;
    return m;
}

namespace {

struct Built {
    std::vector<DrawItem> items;
    gfx::Camera camera;
    std::string texture = "checker";
    // Lights of its own (eye space) in place of the defaults; empty: defaults.
    std::vector<Light> lights;
    // For --param light=grazing|surface: a point on the surface that the
    // scene is about, and one in its tangent plane far to the side (world).
    glm::vec3 surface_point{0.0f};
    glm::vec3 grazing_point{0.0f};
};

Built build_triangle(const gfx::Params& p) {
    Built b;
    const float tilt = p.get_float("tilt", 35.0f);
    if (!(std::abs(tilt) <= 89.0f)) throw gfx::InputError("--param tilt: expected -89 to 89 degrees");
    b.items.push_back(triangle_item(tilt));
    b.camera = look({0.0f, 0.0f, 3.0f}, {0.0f, 0.05f, 0.0f});
    b.texture = "grid";
    const glm::mat4& m = b.items[0].model;
    b.surface_point = glm::vec3(m * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    b.grazing_point = glm::vec3(m * glm::vec4(-40.0f, 0.0f, 0.01f, 1.0f));
    return b;
}

Built build_balls(const gfx::Params& p) {
    Built b;
    b.items = make_balls(p.get_int("segments", 32));
    b.camera = look({0.0f, 0.4f, 4.6f}, {0.0f, 0.0f, -0.2f});
    // The left ball's surface point facing the camera, and a point in its
    // tangent plane there, far to the left.
    b.surface_point = glm::vec3(-1.05f, 0.0f, 1.0f);
    b.grazing_point = glm::vec3(-30.0f, 0.0f, 1.02f);
    return b;
}

Built build_cube(const gfx::Params& p) {
    Built b;
    DrawItem item;
    item.mesh = cube_mesh();
    b.items.push_back(std::move(item));
    const std::string view = p.get_string("view", "corner");
    if (view == "corner") b.camera = look({2.1f, 1.7f, 2.7f}, {0.0f, 0.0f, 0.0f});
    else if (view == "front") b.camera = look({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f});
    // Close enough that the near plane cuts the cube's front corner.
    else if (view == "near") b.camera = look({1.1f, 0.9f, 1.3f}, {0.0f, 0.0f, 0.0f}, 0.6f);
    // Inside the cube, looking at a corner: every triangle seen from behind,
    // several crossing the near plane.
    else if (view == "inside") b.camera = look({0.2f, -0.1f, 0.3f}, {-0.75f, 0.75f, -0.75f}, 0.05f);
    else throw gfx::InputError("--param view=" + view + ": expected corner, front, near or inside");
    b.surface_point = glm::vec3(0.0f, 0.0f, 0.75f);   // the middle of the front face
    b.grazing_point = glm::vec3(-40.0f, 0.2f, 0.76f);  // in the front face's plane
    return b;
}

Built build_meshes(const gfx::Params& p) {
    Built b;
    const std::string mesh = p.get_string("mesh", "torus");
    DrawItem item;
    if (mesh == "torus") {
        item.mesh = gfx::make_torus(1.0f, 0.42f, 48, 24);
        item.model = glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), glm::vec3(1, 0, 0));
        set_color(item.mesh, {1.0f, 1.0f, 1.0f});
        b.texture = "checker";
        b.camera = look({0.0f, 1.2f, 3.6f}, {0.0f, 0.0f, 0.0f});
    } else if (mesh == "globe") {
        item.mesh = gfx::make_uv_sphere(1.0f, 36, 18);
        item.model = glm::rotate(glm::mat4(1.0f), glm::radians(-25.0f), glm::vec3(0, 1, 0));
        set_color(item.mesh, {1.0f, 1.0f, 1.0f});
        b.texture = "grid";
        b.camera = look({0.0f, 0.6f, 3.2f}, {0.0f, 0.0f, 0.0f});
    } else {
        throw gfx::InputError("--param mesh=" + mesh + ": expected torus or globe");
    }
    if (p.get_bool("faceted", false)) gfx::make_faceted(item.mesh);
    b.items.push_back(std::move(item));
    b.surface_point = glm::vec3(0.0f, 0.0f, 1.0f);
    b.grazing_point = glm::vec3(-30.0f, 0.0f, 1.0f);
    return b;
}

Built build_bunny(const gfx::Params& p) {
    Built b;
    DrawItem item;
    item.mesh = bunny_mesh();
    if (p.get_bool("faceted", false)) {
        gfx::make_faceted(item.mesh);
    } else {
        gfx::compute_smooth_normals(item.mesh);
    }
    set_color(item.mesh, {0.85f, 0.82f, 0.78f});
    item.model = glm::rotate(glm::mat4(1.0f), glm::radians(p.get_float("turn", 20.0f)), glm::vec3(0, 1, 0));
    b.items.push_back(std::move(item));
    b.camera = look({0.0f, 0.12f, 1.55f}, {0.0f, 0.0f, 0.0f});
    b.surface_point = glm::vec3(0.0f, 0.0f, 0.3f);
    b.grazing_point = glm::vec3(-30.0f, 0.0f, 0.3f);
    return b;
}

Built build_maze(const gfx::Params& p) {
    Built b;
    const int seed = p.get_int("seed", 4);
    const gfx::MazeLayout layout = gfx::make_maze_layout(6, 6, static_cast<std::uint64_t>(seed));
    gfx::Mesh maze = gfx::make_maze(layout);
    // One draw per material: the floor (checker) and the walls (bricks).
    for (std::uint32_t material = 0; material < 2; ++material) {
        DrawItem item;
        gfx::Mesh& m = item.mesh;
        for (std::size_t t = 0; t < maze.triangle_count(); ++t) {
            if (maze.material_ids[t] != material) continue;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = maze.indices[3 * t + k];
                m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
                m.positions.push_back(maze.positions[i]);
                m.normals.push_back(maze.normals[i]);
                m.uvs.push_back(maze.uvs[i]);
            }
        }
        set_color(m, material == 0 ? glm::vec3(0.8f) : glm::vec3(1.0f));
        item.texture = static_cast<int>(material);
        b.items.push_back(std::move(item));
    }
    // From the first cell's centre, at eye height 0.5, along the open side.
    const glm::vec3 start = layout.cell_center(0, 0) + glm::vec3(0.0f, 0.5f, 0.0f);
    glm::vec3 dir(1.0f, 0.0f, 0.0f);
    if (layout.wall(2, 1)) dir = glm::vec3(0.0f, 0.0f, 1.0f);
    const std::string view = p.get_string("view", "corridor");
    if (view == "corridor") b.camera = look(start - 0.3f * dir, start + dir, 0.05f);
    // Nose against a wall: the near plane cuts the wall's triangles.
    else if (view == "wall") b.camera = look(start, start - glm::vec3(dir.z, 0.0f, dir.x), 0.2f);
    else if (view == "above") b.camera = look({0.5f, 11.0f, 6.0f}, {0.0f, 0.0f, 0.0f}, 1.0f);
    else throw gfx::InputError("--param view=" + view + ": expected corridor, wall or above");
    b.texture = "brick";
    b.surface_point = start + glm::vec3(0.0f, -0.5f, 0.0f);
    b.grazing_point = start + glm::vec3(30.0f, -0.49f, 0.0f);
    return b;
}

Built build_plane(const gfx::Params& p) {
    Built b;
    DrawItem item;
    item.mesh = gfx::make_plane(40.0f);
    const float scale = p.get_float("uv_scale", 20.0f);
    if (!(std::abs(scale) <= 1e6f)) throw gfx::InputError("--param uv_scale: expected -1e6 to 1e6");
    // Coordinates well outside 0..1: the texture repeats.
    for (glm::vec2& uv : item.mesh.uvs) uv = scale * uv - glm::vec2(0.5f * scale);
    set_color(item.mesh, {1.0f, 1.0f, 1.0f});
    item.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f));
    b.items.push_back(std::move(item));
    b.camera = look({0.0f, 0.0f, 3.0f}, {0.0f, -0.35f, 0.0f}, 0.1f, 60.0f);
    // Two lights just above the plane, near and far, so that all of it is lit.
    b.lights = {{{0.0f, 0.5f, -2.0f}, {0.8f, 0.8f, 0.8f}}, {{0.0f, 1.0f, -15.0f}, {0.6f, 0.6f, 0.6f}}};
    b.surface_point = glm::vec3(0.0f, -1.0f, 0.0f);
    b.grazing_point = glm::vec3(0.0f, -0.99f, -30.0f);
    return b;
}

}  // namespace

SceneSetup build_scene(const std::string& name, const gfx::Params& params, int width, int height,
                       const std::optional<gfx::Camera>& camera) {
    (void)width;
    (void)height;
    Built b;
    std::string default_shading = "smooth";
    if (name == "triangle") b = build_triangle(params);
    else if (name == "balls") b = build_balls(params), default_shading = "phong";
    else if (name == "cube") b = build_cube(params);
    else if (name == "meshes") b = build_meshes(params), default_shading = "textured_phong";
    else if (name == "bunny") b = build_bunny(params), default_shading = "reflection";
    else if (name == "maze") b = build_maze(params), default_shading = "textured";
    else if (name == "plane") b = build_plane(params), default_shading = "textured";
    else throw gfx::InputError("no scene " + name);

    SceneSetup s;
    s.camera = camera ? *camera : b.camera;
    s.shading = find_shading(params.get_string("shading", default_shading));
    s.filter = parse_filter(params.get_string("filter", "nearest"));
    apply_normals_param(params, b.items);
    const glm::mat4 view = s.camera.view();
    const std::string light = params.get_string("light", "default");
    s.lights = lights_for(light,
                          glm::vec3(view * glm::vec4(b.surface_point, 1.0f)),
                          glm::vec3(view * glm::vec4(b.grazing_point, 1.0f)));
    if (light == "default" && !b.lights.empty()) s.lights = b.lights;
    s.ambient = glm::vec3(0.1f);
    s.specular_color = glm::vec3(params.get_float("specular", 0.5f));
    s.specular_exponent = params.get_float("exponent", 40.0f);
    if (!(s.specular_exponent >= 0.0f && s.specular_exponent <= 1000.0f))
        throw gfx::InputError("--param exponent: expected 0 to 1000");
    if (!(s.specular_color.x >= 0.0f && s.specular_color.x <= 10.0f))
        throw gfx::InputError("--param specular: expected 0 to 10");
    s.cull_back_faces = params.get_bool("cull", false);

    // Only what the shading uses is generated: textures for the textured
    // modes, the sphere map for reflection, the normal map for normal_map.
    const std::string texture = params.get_string("texture", b.texture);
    if (s.shading.textured) {
        s.textures.push_back(texture_image(name == "maze" && !params.has("texture") ? "checker" : texture));
        if (name == "maze") s.textures.push_back(texture_image(texture));
        for (DrawItem& item : b.items) item.texture = std::max(item.texture, 0);
    } else {
        for (DrawItem& item : b.items) item.texture = -1;
    }
    const std::string env = params.get_string("env", "sky");
    environment_radiance(env, glm::vec3(0.0f, 0.0f, 1.0f));  // a bad name fails every mode
    if (s.shading.name == "reflection") s.environment = make_sphere_map(env, 256);
    if (s.shading.name == "normal_map") {
        s.normal_map = make_stud_normal_map(128, 128);
        for (DrawItem& item : b.items)
            if (item.mesh.has_uvs()) gfx::compute_tangents(item.mesh);
    }
    s.items = std::move(b.items);
    return s;
}

SoftwareRenderer::SoftwareRenderer(const SceneSetup& s, int width, int height)
    : setup_(s), width_(width), height_(height), framebuffer_(width, height),
      vp_(make_vertex_program(s.shading.vertex_program)),
      fp_(make_fragment_program(s.shading.fragment_program)) {
    if (!vp_ || !fp_)
        throw std::logic_error("programs.cpp: make_*_program lacks " + s.shading.name + "'s programs");
    for (const gfx::ImageRgba8& img : s.textures) textures_.push_back(std::make_unique<Texture>(img, s.filter));
    if (!s.environment.empty())
        environment_ = std::make_unique<Texture>(s.environment, Texture::Filter::bilinear);
    if (!s.normal_map.empty())
        normal_map_ = std::make_unique<Texture>(s.normal_map, Texture::Filter::bilinear);
}

const gfx::ImageRgba8& SoftwareRenderer::draw() {
    const SceneSetup& s = setup_;
    framebuffer_.clear(s.background);
    Pipeline p(framebuffer_);
    const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
    p.set_projection(s.camera.projection(aspect));
    p.set_lights(s.lights);
    p.set_material(s.ambient, s.specular_color, s.specular_exponent);
    p.set_cull_back_faces(s.cull_back_faces);
    p.set_programs(*vp_, *fp_, s.shading.vertex_program.c_str(), s.shading.fragment_program.c_str());
    const glm::mat4 view = s.camera.view();
    for (const DrawItem& item : s.items) {
        const gfx::Mesh& m = item.mesh;
        p.set_modelview(view * item.model);
        p.set_textures(item.texture >= 0 ? textures_[static_cast<std::size_t>(item.texture)].get() : nullptr,
                       environment_.get(), normal_map_.get());
        VertexInput in;
        p.begin(Primitive::triangles);
        for (const std::uint32_t i : m.indices) {
            in.position = m.positions[i];
            in.color = m.has_colors() ? glm::vec3(m.colors[i]) : glm::vec3(1.0f);
            in.normal = m.has_normals() ? m.normals[i] : glm::vec3(0.0f, 0.0f, 1.0f);
            in.uv = m.has_uvs() ? m.uvs[i] : glm::vec2(0.0f);
            in.tangent = m.has_tangents() ? m.tangents[i] : glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
            p.vertex(in);
        }
        p.end();
    }
    stats_ = p.stats();
    return framebuffer_.image();
}

gfx::ImageRgba8 render_software(const SceneSetup& s, int width, int height, PipelineStats* stats) {
    SoftwareRenderer r(s, width, height);
    gfx::ImageRgba8 image = r.draw();
    if (stats) *stats = r.stats();
    return image;
}

// ---- the registry ---------------------------------------------------------------

namespace {

// --param opengl=off|only|beside: the software pipeline, OpenGL's picture of
// the same setup (opengl.h), or both side by side (software left).
gfx::Frame render_request(const std::string& name, const gfx::RenderRequest& r) {
    const SceneSetup setup = build_scene(name, r.params, r.width, r.height, r.camera);
    const std::string opengl = r.params.get_string("opengl", "off");
    if (opengl == "off") return render_software(setup, r.width, r.height);
    if (opengl == "only") return render_opengl(setup, r.width, r.height);
    if (opengl == "beside") {
        const gfx::ImageRgba8 sw = render_software(setup, r.width, r.height);
        const gfx::ImageRgba8 gl = render_opengl(setup, r.width, r.height);
        gfx::ImageRgba8 both(2 * r.width, r.height);
        for (int row = 0; row < r.height; ++row)
            for (int x = 0; x < r.width; ++x) {
                both.at(x, row) = sw.at(x, row);
                both.at(r.width + x, row) = gl.at(x, row);
            }
        return both;
    }
    throw gfx::InputError("--param opengl=" + opengl + ": expected off, only or beside");
}

// `own_params`: the --param keys of the scene's build_* function; every scene
// also reads build_scene's and render_request's (LabApp rejects any other key).
gfx::Scene scene(const std::string& name, const std::string& description, int w, int h,
                 std::vector<std::string> own_params, std::vector<std::string> uses,
                 gfx::Scene::Controller controller) {
    gfx::Scene s;
    s.name = name;
    s.description = description +
                    "; --param shading=trivial|zbuffer|smooth|textured|phong|textured_phong|"
                    "reflection|normal_map, filter=nearest|bilinear|trilinear, texture=checker|"
                    "grid|brick|npot|one, env=sky|room|stripes, light=default|one|grazing|surface, "
                    "normals=mesh|zero, specular, exponent, cull, opengl=off|only|beside";
    s.width = w;
    s.height = h;
    s.params = std::move(own_params);
    s.params.insert(s.params.end(), {"shading", "filter", "texture", "env", "light", "normals", "specular",
                                     "exponent", "cull", "opengl"});
    s.uses = std::move(uses);
    s.camera = build_scene(name, gfx::Params{}, w, h).camera;
    s.controller = controller;
    s.render = [name](const gfx::RenderRequest& r) -> gfx::Frame { return render_request(name, r); };
    return s;
}

}  // namespace

std::vector<gfx::Scene> all_scenes() {
    using C = gfx::Scene::Controller;
    std::vector<gfx::Scene> s;
    s.push_back(scene("triangle", "one triangle, red, green and blue corners, tilted; --param tilt=35",
                      160, 120, {"tilt"}, {"colours", "normals", "uvs"}, C::orbit));
    s.push_back(scene("balls", "two spheres, spherical normals, uv = (x, y); --param segments=32",
                      320, 240, {"segments"}, {"procedural UV spheres", "normals", "uvs"}, C::orbit));
    s.push_back(scene("cube", "the six-coloured cube, uv 0..1 per face; --param view=corner|front|near|inside",
                      160, 120, {"view"}, {"gfx::make_cube", "colours", "normals", "uvs"}, C::orbit));
    s.push_back(scene("meshes", "a textured torus or globe; --param mesh=torus|globe, faceted=false",
                      200, 150, {"mesh", "faceted"}, {"procedural torus and UV sphere", "normals", "uvs"},
                      C::orbit));
    s.push_back(scene("bunny", "the Stanford bunny, mirror-like; --param faceted=false, turn=20",
                      200, 150, {"faceted", "turn"}, {"assets/meshes/bunny.obj (compiled in)", "normals"},
                      C::orbit));
    s.push_back(scene("maze", "a random maze seen from inside, floor and brick walls; --param "
                              "seed=4, view=corridor|wall|above",
                      200, 150, {"seed", "view"}, {"gfx::make_maze", "normals", "uvs"}, C::fly));
    s.push_back(scene("plane", "a textured plane receding to the horizon; --param uv_scale=20",
                      200, 150, {"uv_scale"}, {"gfx::make_plane", "uvs"}, C::orbit));
    return s;
}

}  // namespace pipeline
