#pragma once
// gfx::LabApp: the one command line every lab binary shares (docs/design.md, "The
// lab contract").
//
//   lab-scanline --list [--json]           scenes and grading cases
//   lab-scanline --scene worked_example --out out.png [--size 64x64]
//                [--param key=value]... [--time] [--window]
//   lab-scanline --case scanline.worked_example --out out.png
//   lab-julia --sweep [DIR] [--scene NAME] [--size WxH] [--param key=value]...
//
// Exit codes (gfx/error.h): 0 done; 2 bad input, with one message naming the
// file or flag; 3 a GFX_TODO stub was reached (the image is still written);
// 1 anything unexpected. The output image is written to a temporary file and
// renamed, so no failure leaves a partial image behind.
#include <filesystem>
#include <functional>
#include <string>

#include <gfx/scene.h>
#include <gfx/sweep.h>

#ifndef GFX_LAB_NAME
#define GFX_LAB_NAME ""
#endif
#ifndef GFX_LAB_MANIFEST
#define GFX_LAB_MANIFEST ""
#endif

namespace gfx {

class LabApp {
  public:
    // `lab` and `manifest` default to what gfx_add_lab compiles into the lab
    // (default arguments are evaluated in the lab's own translation unit).
    explicit LabApp(std::string lab = GFX_LAB_NAME, std::string manifest = GFX_LAB_MANIFEST);

    void add_scene(Scene scene) { scenes_.add(std::move(scene)); }
    const SceneRegistry& scenes() const { return scenes_; }

    // --sweep [DIR] (gfx/sweep.h): the lab measures its error against run
    // time over a ladder of settings; LabApp writes DIR/sweep.{csv,md,svg}
    // (DIR defaults to "sweep") and prints the table. `scene` is the --scene
    // given, or nullptr for the lab's own choice.
    struct SweepRequest {
        const Scene* scene = nullptr;
        RenderRequest request;
        std::filesystem::path dir;
    };
    using SweepFunction = std::function<SweepTable(const SweepRequest&)>;
    void set_sweep(SweepFunction sweep) { sweep_ = std::move(sweep); }
    // A lab's own --window viewer in place of gfx::show_scene_in_window (for
    // a display path of its own, such as CUDA-OpenGL interop).
    using WindowFunction = std::function<int(const Scene&, const RenderRequest&)>;
    void set_window(WindowFunction window) { window_ = std::move(window); }

    // Parses the flags, renders, writes, reports. Never throws.
    int run(int argc, char** argv);

  private:
    int run_checked(int argc, char** argv);
    int run_sweep(const Scene* scene, RenderRequest request, const std::string& dir);
    std::string lab_;
    std::string manifest_;
    SceneRegistry scenes_;
    SweepFunction sweep_;
    WindowFunction window_;
};

// Saves a frame by the extension of `path` (.png for 8-bit; .hdr, .pfm or .exr for
// float; an 8-bit frame may also go to .hdr/.pfm/.exr and a float one to .png).
void save_frame(const std::string& path, const Frame& frame);

}  // namespace gfx
