#pragma once
// The scanline lab's scenes, and the triangle lists behind them, shared by
// main.cpp, the tests (tests/scanline_test.cpp) and the benchmark.
#include <gfx/scene.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "canvas.h"

namespace scanline {

// Every scene of the lab, in the order --list shows them.
std::vector<gfx::Scene> make_scenes();

// While set, every triangle a scene draws is also passed to `observer`, in
// drawing order (an empty function: none). For the test that compares the
// solution's rasterizer with the framework's on every case's triangles
// (tests/scanline_agreement_test.cpp); single-threaded use only.
void observe_triangles(std::function<void(const Triangle&)> observer);

// The worked example: (0,0) red, (4,0) blue, (2,2) green, scaled by `scale`
// and moved by `origin`; its colour at (2,1) * scale + origin is exactly
// (0.25, 0.5, 0.25).
Triangle worked_example(int scale, int origin);

// A tiled square [lo, hi) x [lo, hi) of triangles that share edges. Pattern
// "grid": n x n cells, corners on pixel centres, diagonals alternating;
// "fan": triangles around the square's centre, corners on pixel centres;
// "jitter": the grid with its inside corners moved off the pixel centres.
// Drawn additively, every pixel centre inside the square must be written once.
std::vector<Triangle> make_tiles(const std::string& pattern, int lo, int hi, int n,
                                 std::uint64_t seed = 1);

// A fan of thin slivers sharing edges, around (cx, cy), covering the disc of
// the given radius's polygon exactly once.
std::vector<Triangle> make_sliver_fan(double cx, double cy, double radius, int count);

// `count` random triangles in a width x height image (a deterministic PCG32
// stream): corners within `size` pixels of a random centre; with `smooth`
// each corner has its own colour, otherwise the whole triangle has one.
std::vector<Triangle> make_soup(int count, std::uint64_t seed, int width, int height, double size,
                                bool smooth);

}  // namespace scanline
