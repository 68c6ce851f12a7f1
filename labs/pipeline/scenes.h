#pragma once
// Given code of the pipeline lab: the scenes. A scene is built once as a
// SceneSetup (meshes with their model matrices, camera, lights, material,
// textures, the program pair) and then drawn by the software pipeline
// (render_software) or by OpenGL (opengl.h): the same data both ways.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <gfx/camera.h>
#include <gfx/image.h>
#include <gfx/mesh.h>
#include <gfx/scene.h>

#include "pipeline.h"

namespace pipeline {

// A shading mode: the vertex and fragment program pair it runs.
struct Shading {
    std::string name;  // the --param shading= value
    std::string vertex_program;
    std::string fragment_program;
    bool textured = false;  // binds the scene's texture
};
// trivial, zbuffer, smooth, textured, phong, textured_phong, reflection,
// normal_map. Throws gfx::InputError for another name.
const Shading& find_shading(const std::string& name);
const std::vector<Shading>& all_shadings();

struct DrawItem {
    gfx::Mesh mesh;             // positions, normals, colours, uvs (tangents for normal_map)
    glm::mat4 model{1.0f};      // object to world: rotations and translations only
    int texture = -1;           // index into SceneSetup::textures, -1: none
};

struct SceneSetup {
    gfx::Camera camera;
    std::vector<DrawItem> items;
    std::vector<Light> lights;  // EYE space (they move with the camera)
    glm::vec3 ambient{0.1f};
    glm::vec3 specular_color{0.5f};
    float specular_exponent = 40.0f;
    glm::vec3 background{0.0f};
    Shading shading;
    Texture::Filter filter = Texture::Filter::nearest;
    std::vector<gfx::ImageRgba8> textures;
    gfx::ImageRgba8 environment;  // the sphere map (reflection only)
    gfx::ImageRgba8 normal_map;   // normal_map only
    bool cull_back_faces = false;
};

// Builds scene `name` for a width x height frame from its --param values
// (reads every parameter it understands; see all_scenes for the list).
SceneSetup build_scene(const std::string& name, const gfx::Params& params, int width, int height,
                       const std::optional<gfx::Camera>& camera = std::nullopt);

// A setup ready to draw through the software pipeline many times (the
// frame buffer, textures and programs made once): draw() clears and draws
// one frame. The benchmark's frame, and render_software's.
class SoftwareRenderer {
  public:
    SoftwareRenderer(const SceneSetup& setup, int width, int height);
    const gfx::ImageRgba8& draw();
    const PipelineStats& stats() const { return stats_; }

  private:
    const SceneSetup& setup_;
    int width_;
    int height_;
    FrameBuffer framebuffer_;
    std::unique_ptr<VertexProcessor> vp_;
    std::unique_ptr<FragmentProcessor> fp_;
    std::vector<std::unique_ptr<Texture>> textures_;
    std::unique_ptr<Texture> environment_;
    std::unique_ptr<Texture> normal_map_;
    PipelineStats stats_;
};

// Draws a setup through the software pipeline once; `stats` gets the counts.
gfx::ImageRgba8 render_software(const SceneSetup& setup, int width, int height,
                                PipelineStats* stats = nullptr);

// The Balls scene's two spheres with `segments` slices (segments / 2 stacks)
// each, uv = (x, y) of the object-space position.
std::vector<DrawItem> make_balls(int segments);

// The Stanford bunny (assets/meshes/bunny.obj, compiled into the lab),
// centred at the origin with height 1.
gfx::Mesh bunny_mesh();

// Every scene of the lab, for gfx::LabApp.
std::vector<gfx::Scene> all_scenes();

}  // namespace pipeline
