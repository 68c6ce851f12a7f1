#pragma once
// The benchmarks' peer: Mesa's llvmpipe (through gfx::HeadlessGl, OSMesa
// where built) on ONE thread (LP_NUM_THREADS=1, set before the context is
// made), drawing the same window-space triangles from a static vertex buffer
// with a pass-through GLSL program: window x, y -> NDC by the inverse of
// gfx::viewport, smooth RGBA, optional depth test and "over" blending.
#include <gfx/headless.h>
#include <gfx/image.h>

#include <memory>
#include <string>
#include <vector>

namespace gfx::bench {

// Wall-clock and CPU seconds of one piece of work. On a machine that other
// processes load, CPU time (the process's, all threads: llvmpipe works on a
// thread of its own while the caller waits in glFinish) counts the work done
// rather than the time spent waiting for a core, so ratios are compared on it.
struct Seconds {
    double wall = 1e300;
    double cpu = 1e300;
};
// The fastest of the two runs, separately for each clock.
inline Seconds best(const Seconds& a, const Seconds& b) {
    return {a.wall < b.wall ? a.wall : b.wall, a.cpu < b.cpu ? a.cpu : b.cpu};
}

// Starts on construction; elapsed() is the time since.
class Stopwatch {
  public:
    Stopwatch();
    Seconds elapsed() const;

  private:
    double wall0_, cpu0_;
};

// One corner: window x, y (pixel centres at integers, y up), NDC z (-1 near
// .. 1 far) and straight RGBA.
struct GlVertex {
    float x, y, z;
    float r, g, b, a;
};

struct GlState {
    bool depth_test = false;  // GL_LESS on NDC z, cleared to the far plane
    bool blend = false;       // src alpha, one minus src alpha (straight "over")
    float clear[4] = {0.0f, 0.0f, 0.0f, 1.0f};
};

class GlPeer {
  public:
    // A width x height llvmpipe context on one thread. Throws
    // std::runtime_error when no headless context can be made.
    GlPeer(int width, int height);
    ~GlPeer();
    GlPeer(const GlPeer&) = delete;
    GlPeer& operator=(const GlPeer&) = delete;

    // "llvmpipe (LLVM 15.0.6, 256 bits)" and the backend.
    std::string describe() const;
    // Uploads the triangles (3 corners each) into a GL_STATIC_DRAW buffer.
    void upload(const std::vector<GlVertex>& corners);
    // Clears, draws every uploaded triangle and waits for the result
    // (glFinish); returns the seconds that took.
    Seconds draw(const GlState& state);
    ImageRgba8 read_back();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace gfx::bench
