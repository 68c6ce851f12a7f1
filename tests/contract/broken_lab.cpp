// The broken mini-lab: a lab that keeps the contract until GFX_BROKEN_FAULT
// names one rule to break, so that tests/contract.cmake can show that
// gfx-contract-check reports each fault (contract.broken.*). Built twice:
// broken-lab-student (its stubs in place) and broken-lab-solution
// (GFX_BROKEN_SOLUTION=1).
#include <gfx/app.h>
#include <gfx/todo.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace {

const std::string fault = [] {
    const char* f = std::getenv("GFX_BROKEN_FAULT");
    return std::string(f ? f : "none");
}();
constexpr bool is_solution = GFX_BROKEN_SOLUTION != 0;

// The "student code": a stub in the student variant, done in the solution.
float flat_level(float level) {
    if (!is_solution || fault == "stub_in_solution") GFX_TODO("broken.flat");
    if (!is_solution && fault == "extra_stub") GFX_TODO("broken.float");
    if (fault == "error_line") std::cerr << "error: something went wrong, but exit 0\n";
    return is_solution ? level : 0.0f;
}

gfx::Frame render_flat(const gfx::RenderRequest& r) {
    // unread_param: the scene declares `level` but never reads it.
    const float level = flat_level(fault == "unread_param" ? 1.0f : r.params.get_float("level", 1.0f));
    // A lab that draws at its own size, whatever --size says.
    const int w = fault == "wrong_size" ? r.width + 1 : r.width;
    gfx::ImageRgba8 img(w, r.height);
    for (gfx::Rgba8& p : img.pixels()) p = gfx::to_rgba8(glm::vec4(level, level, level, 1.0f));
    if (fault == "nondeterministic")
        img.pixels()[0].r = static_cast<std::uint8_t>(
            std::chrono::steady_clock::now().time_since_epoch().count() & 0xFF);
    return img;
}

gfx::Frame render_float(const gfx::RenderRequest& r) {
    gfx::ImageRgbF img(r.width, r.height);
    if (!is_solution) {
        GFX_TODO("broken.float");
        return img;  // a stub's neutral output, black: one the solution's ramp never equals
    }
    for (int row = 0; row < r.height; ++row)
        for (int x = 0; x < r.width; ++x) img.at(x, row) = {float(x) / r.width, float(row) / r.height, 0.5f};
    // One bad value in the float frame: as 8 bits it would be 0 or 255, unseen.
    if (fault == "nan") img.at(r.width / 2, r.height / 2).g = std::numeric_limits<float>::quiet_NaN();
    if (fault == "inf") img.at(0, 0).b = std::numeric_limits<float>::infinity();
    return img;
}

gfx::Frame render_given(const gfx::RenderRequest& r) {
    if (fault == "given_reaches_stub") GFX_TODO("broken.flat");
    return gfx::ImageRgba8(r.width, r.height);
}

}  // namespace

int main(int argc, char** argv) {
    if (fault == "bad_list" && argc == 3 && std::string(argv[1]) == "--list") {
        std::cout << "{\"lab\": \"broken\", \"scenes\": [\n";  // cut short
        return 0;
    }
    // A lab that drops the --param keys it does not know instead of refusing them.
    std::vector<char*> args(argv, argv + argc);
    if (fault == "accept_param") {
        for (std::size_t i = 1; i + 1 < args.size();) {
            if (std::string(args[i]) == "--param" && std::string(args[i + 1]).rfind("level=", 0) != 0) {
                const auto at = args.begin() + static_cast<std::ptrdiff_t>(i);
                args.erase(at, at + 2);
            } else {
                ++i;
            }
        }
    }

    gfx::LabApp app;
    // undeclared_param: the scene reads `level` but does not declare it.
    app.add_scene({.name = "flat",
                   .description = "one grey level (--param level)",
                   .width = 16,
                   .height = 16,
                   .params = fault == "undeclared_param" ? std::vector<std::string>{}
                                                         : std::vector<std::string>{"level"},
                   // missing_asset: a file the scene would load is not there.
                   .uses = {fault == "missing_asset" ? "assets/meshes/no_such_mesh.obj (not loaded)"
                                                     : "assets/meshes/torus.obj (not loaded)"},
                   .render = render_flat});
    app.add_scene({.name = "float", .description = "a float ramp", .width = 16, .height = 16, .render = render_float});
    app.add_scene({.name = "given", .description = "black, no student code", .width = 4, .height = 4,
                   .render = render_given});
    const int rc = app.run(static_cast<int>(args.size()), args.data());
    if (fault == "two_line_error" && rc == 2) std::cerr << "usage: broken --scene NAME --out FILE\n";
    if (fault == "wrong_exit" && rc == 3) return 0;
    return rc;
}
