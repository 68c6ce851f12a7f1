// The transparency lab's scenes. Every scene takes --param mode=unsorted|sorted|
// peel|wboit (how its triangles are composited; each has its own default) and,
// for peel, --param passes=N (the most layers peeled; default 64).
#include <gfx/app.h>
#include <gfx/error.h>

#include <functional>
#include <string>
#include <vector>

#include "raster.h"
#include "scenes.h"

namespace {

using transparency::Framebuffer;
using transparency::Mode;
using transparency::Triangle;

int checked_int(const gfx::Params& params, const std::string& key, int fallback, int lo, int hi) {
    const int v = params.get_int(key, fallback);
    if (v < lo || v > hi)
        throw gfx::InputError("--param " + key + "=" + std::to_string(v) + ": must be " +
                              std::to_string(lo) + " to " + std::to_string(hi));
    return v;
}

float checked_float(const gfx::Params& params, const std::string& key, float fallback) {
    const float v = params.get_float(key, fallback);
    if (!std::isfinite(v)) throw gfx::InputError("--param " + key + ": must be a finite number");
    return v;
}

// The --param keys of a scene drawn by render_with: its own, then mode and passes.
std::vector<std::string> drawn_params(std::vector<std::string> own) {
    own.insert(own.end(), {"mode", "passes"});
    return own;
}

using Builder = std::function<std::vector<Triangle>(const gfx::RenderRequest&)>;

// A scene whose triangles come from `build`, drawn by --param mode on `background`.
std::function<gfx::Frame(const gfx::RenderRequest&)> render_with(Builder build, Mode default_mode,
                                                                 glm::vec4 background) {
    return [build = std::move(build), default_mode, background](const gfx::RenderRequest& req) {
        const Mode mode = transparency::read_mode(req.params, default_mode);
        const int passes =
            checked_int(req.params, "passes", transparency::default_max_passes, 1, 4096);
        Framebuffer fb(req.width, req.height, background);
        transparency::draw(build(req), fb, mode, passes);
        return gfx::Frame(fb.to_image());
    };
}

}  // namespace

int main(int argc, char** argv) {
    gfx::LabApp app;
    const glm::vec4 black{0.0f, 0.0f, 0.0f, 1.0f};

    app.add_scene({.name = "quiz",
                   .description = "the quiz: a 25% transparent red square over a blue one on white "
                                  "(--param order=blue_over_red for the reverse; view=alpha shows "
                                  "alpha over a transparent background)",
                   .width = 64,
                   .height = 64,
                   .params = {"order", "view", "mode"},
                   .uses = {},
                   .render = [](const gfx::RenderRequest& req) -> gfx::Frame {
                       const std::string order = req.params.get_string("order", "red_over_blue");
                       if (order != "red_over_blue" && order != "blue_over_red")
                           throw gfx::InputError("--param order=" + order +
                                                 ": expected red_over_blue or blue_over_red");
                       const std::string view = req.params.get_string("view", "color");
                       if (view != "color" && view != "alpha")
                           throw gfx::InputError("--param view=" + view +
                                                 ": expected color or alpha");
                       const Mode mode = transparency::read_mode(req.params, Mode::unsorted);
                       // The alpha view starts from a fully transparent pixel, so
                       // the image shows how A = Fa + (1 - Fa) Ba accumulates.
                       const glm::vec4 bg =
                           view == "alpha" ? glm::vec4(0.0f) : glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
                       Framebuffer fb(req.width, req.height, bg);
                       transparency::draw(transparency::quiz_squares(order == "red_over_blue"), fb,
                                          mode, transparency::default_max_passes);
                       return view == "alpha" ? fb.alpha_image() : fb.to_image();
                   }});
    app.add_scene({.name = "order",
                   .description = "the order-dependency example: five layers at depths -0.1, -0.9, "
                                  "-0.5, -0.4, -0.6 arriving in that order, alpha 0.5, on black",
                   .width = 128,
                   .height = 128,
                   .params = drawn_params({}),
                   .uses = {},
                   .render = render_with(
                       [](const gfx::RenderRequest&) { return transparency::order_example(); },
                       Mode::unsorted, black)});
    const gfx::Camera cubes_start = transparency::cubes_camera(30.0f, 20.0f);
    app.add_scene(
        {.name = "cubes",
         .description = "three nested translucent cubes (--param yaw=, pitch= in degrees)",
         .width = 192,
         .height = 192,
         .params = drawn_params({"yaw", "pitch"}),
         .uses = {},
         .camera = cubes_start,
         .controller = gfx::Scene::Controller::orbit,
         .render = render_with(
             [](const gfx::RenderRequest& req) {
                 const float yaw = checked_float(req.params, "yaw", 30.0f);
                 const float pitch = checked_float(req.params, "pitch", 20.0f);
                 const gfx::Camera cam =
                     req.camera ? *req.camera : transparency::cubes_camera(yaw, pitch);
                 return transparency::nested_cubes(cam, req.width, req.height);
             },
             Mode::sorted, {0.08f, 0.08f, 0.1f, 1.0f})});
    app.add_scene({.name = "intersecting",
                   .description = "two quads that cross in depth: no order of triangles is right",
                   .width = 128,
                   .height = 128,
                   .params = drawn_params({}),
                   .uses = {},
                   .render = render_with(
                       [](const gfx::RenderRequest&) { return transparency::intersecting_quads(); },
                       Mode::sorted, black)});
    app.add_scene({.name = "many_layers",
                   .description = "--param layers=N (default 24) turned squares, alpha 0.2, in a "
                                  "shuffled order (--param seed=)",
                   .width = 128,
                   .height = 128,
                   .params = drawn_params({"layers", "seed"}),
                   .uses = {},
                   .render = render_with(
                       [](const gfx::RenderRequest& req) {
                           const int layers = checked_int(req.params, "layers", 24, 1, 1000);
                           const int seed = checked_int(req.params, "seed", 7, 0, 1 << 30);
                           return transparency::many_layers(req.width, req.height, layers,
                                                            static_cast<unsigned>(seed));
                       },
                       Mode::sorted, black)});
    app.add_scene({.name = "coplanar",
                   .description = "two translucent squares at the same depth over a third",
                   .width = 96,
                   .height = 96,
                   .params = drawn_params({}),
                   .uses = {},
                   .render = render_with(
                       [](const gfx::RenderRequest&) { return transparency::coplanar_quads(); },
                       Mode::sorted, black)});
    app.add_scene({.name = "alpha_extremes",
                   .description = "alpha 0 (invisible) and alpha 1 (opaque) layers",
                   .width = 96,
                   .height = 96,
                   .params = drawn_params({}),
                   .uses = {},
                   .render = render_with(
                       [](const gfx::RenderRequest&) { return transparency::alpha_extremes(); },
                       Mode::unsorted, {0.25f, 0.5f, 0.75f, 1.0f})});
    app.add_scene({.name = "shared_edges",
                   .description =
                       "a fan of translucent triangles sharing edges and a vertex, a strip "
                       "with vertices 1e7 off screen, and degenerate triangles",
                   .width = 128,
                   .height = 128,
                   .params = drawn_params({}),
                   .uses = {},
                   .render = render_with(
                       [](const gfx::RenderRequest& req) {
                           return transparency::shared_edges(req.width, req.height);
                       },
                       Mode::unsorted, black)});
    app.add_scene({.name = "soup",
                   .description =
                       "a soup of interpenetrating translucent triangles (--param count=, "
                       "seed=)",
                   .width = 1000,
                   .height = 1000,
                   .params = drawn_params({"count", "seed"}),
                   .uses = {},
                   .render = render_with(
                       [](const gfx::RenderRequest& req) {
                           const int count = checked_int(req.params, "count", 3000, 0, 1000000);
                           const int seed = checked_int(req.params, "seed", 1, 0, 1 << 30);
                           return transparency::triangle_soup(req.width, req.height, count,
                                                              static_cast<unsigned>(seed));
                       },
                       Mode::sorted, black)});
    return app.run(argc, argv);
}
