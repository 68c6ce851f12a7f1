// The grader's feedback to a student (issue 11): where it finds the labs of a
// submission, the compiler's first error, what kind of pixels are wrong, the
// error map of the graded quantity.
#include <gfx/manifest.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "metrics/compare.h"
#include "metrics/error_map.h"
#include "pipeline/compiler_log.h"
#include "pipeline/grade.h"
#include "pipeline/layout.h"

#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using gfx::test::TempDir;
using gfx::ImageRgbF;
using gfx::RgbF;
using gfx::grade::detect_layout;
using gfx::grade::first_compiler_error;

void touch(const fs::path& file) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "// student file\n";
}

std::vector<gfx::LabManifest> two_labs() {
    gfx::LabManifest a, b;
    a.lab = "scanline";
    a.student_files = {"scanline.cpp"};
    b.lab = "zbuffer";
    b.student_files = {"zbuffer.cpp"};
    return {a, b};
}

}  // namespace

TEST_CASE("layout: a tree laid out like labs/", "[feedback]") {
    TempDir d;
    touch(d.path / "scanline/scanline.cpp");
    const auto layout = detect_layout(d.path, two_labs());
    CHECK(layout.labs_dir == d.path);
    CHECK(layout.prefix.empty());
    CHECK(layout.description == "laid out like labs/");
}

TEST_CASE("layout: a copy of labs/ and a copy of the repository", "[feedback]") {
    TempDir d;
    touch(d.path / "labs/scanline/scanline.cpp");
    touch(d.path / "labs/zbuffer/zbuffer.cpp");
    auto layout = detect_layout(d.path, two_labs());
    CHECK(layout.labs_dir == d.path / "labs");
    CHECK(layout.prefix == "labs/");
    CHECK(layout.description == "a copy of labs/ (in labs/)");
    touch(d.path / "CMakeLists.txt");
    fs::create_directories(d.path / "framework");
    layout = detect_layout(d.path, two_labs());
    CHECK(layout.prefix == "labs/");
    CHECK(layout.description == "a copy of the repository (its labs/)");
}

TEST_CASE("layout: a repository wrapped in one folder (an archive's top level)", "[feedback]") {
    TempDir d;
    touch(d.path / "gfxlabs/labs/zbuffer/zbuffer.cpp");
    touch(d.path / "gfxlabs/CMakeLists.txt");
    touch(d.path / ".DS_Store");
    const auto layout = detect_layout(d.path, two_labs());
    CHECK(layout.labs_dir == d.path / "gfxlabs/labs");
    CHECK(layout.prefix == "gfxlabs/labs/");
    CHECK(layout.description == "a copy of the repository (its labs/), inside gfxlabs/");
}

TEST_CASE("layout: with no student file anywhere it says so and takes the lab folders",
          "[feedback]") {
    TempDir d;
    touch(d.path / "notes.txt");
    auto layout = detect_layout(d.path, two_labs());
    CHECK(layout.labs_dir == d.path);
    CHECK(layout.description == "laid out like labs/: no student file found there");
    // A lab's folder without its file: the missing file is looked for there.
    touch(d.path / "labs/zbuffer/zbuffer_v2.cpp");
    layout = detect_layout(d.path, two_labs());
    CHECK(layout.prefix == "labs/");
}

TEST_CASE("compiler log: the first error under the student's name, without ninja's lines",
          "[feedback]") {
    const std::string log =
        "[1/3] Building CXX object labs/scanline/CMakeFiles/lab-scanline.dir/scanline.cpp.o\n"
        "FAILED: labs/scanline/CMakeFiles/lab-scanline.dir/scanline.cpp.o\n"
        "/usr/bin/c++ -DGFX -I/work/x -O2 -c labs/scanline/scanline.cpp\n"
        "labs/scanline/scanline.cpp: In function 'void scanline::fill_rows(Canvas&)':\n"
        "labs/scanline/scanline.cpp:12:3: error: 'foo' was not declared in this scope\n"
        "   12 |   foo();\n"
        "      |   ^~~\n"
        "labs/scanline/scanline.cpp:14:1: error: expected ';' before '}' token\n"
        "ninja: build stopped: subcommand failed.\n";
    CHECK(first_compiler_error(log) ==
          "labs/scanline/scanline.cpp: In function 'void scanline::fill_rows(Canvas&)':\n"
          "labs/scanline/scanline.cpp:12:3: error: 'foo' was not declared in this scope\n"
          "   12 |   foo();\n"
          "      |   ^~~\n");
}

TEST_CASE("compiler log: a warning is skipped, a linker error found, nothing is empty",
          "[feedback]") {
    CHECK(first_compiler_error(
              "a.cpp:1:2: warning: unused\nb.cpp:3:4: fatal error: x.h: No such file\n")
              .rfind("b.cpp:3:4: fatal error: x.h", 0) == 0);
    CHECK(first_compiler_error("/usr/bin/ld: scanline.cpp.o: undefined reference to `f()'\n") ==
          "/usr/bin/ld: scanline.cpp.o: undefined reference to `f()'\n");
    CHECK(first_compiler_error("[1/1] Linking\n").empty());
}

namespace {

// A 32x32 grey background with a white 8x8 square at image columns and rows 8..15.
ImageRgbF square_scene() {
    ImageRgbF img(32, 32, RgbF(0.2f));
    for (int row = 8; row < 16; ++row)
        for (int x = 8; x < 16; ++x) img.at(x, row) = RgbF(1.0f);
    return img;
}

gfx::grade::Comparison compare_with(const ImageRgbF& student, const ImageRgbF& reference,
                                    double tolerance) {
    gfx::grade::CompareOptions o;
    o.tolerance = tolerance;
    o.compute_flip = false;
    auto cmp = gfx::grade::compare(student, reference, o);
    gfx::grade::classify_wrong_pixels(student, reference, cmp.error_map, tolerance, cmp.metrics);
    return cmp;
}

}  // namespace

TEST_CASE("pixels: missing, extra and wrong-value pixels are told apart", "[feedback]") {
    const ImageRgbF reference = square_scene();
    ImageRgbF student = reference;
    for (int x = 8; x < 16; ++x) student.at(x, 8) = RgbF(0.2f);   // a row of the square missing
    for (int x = 8; x < 13; ++x) student.at(x, 16) = RgbF(1.0f);  // five pixels extra below it
    student.at(10, 10) = RgbF(0.5f);                              // one of a wrong colour
    const auto cmp = compare_with(student, reference, 1);
    CHECK(cmp.metrics.missing_pixels == 8);
    CHECK(cmp.metrics.extra_pixels == 5);
    CHECK(cmp.metrics.wrong_value_pixels == 1);
}

TEST_CASE(
    "error map: an off-by-4 error over tolerance 1 is bright, exact is black, within is slate",
    "[feedback]") {
    const ImageRgbF reference = square_scene();
    ImageRgbF student = reference;
    student.at(9, 9) = RgbF(1.0f - 4.0f / 255.0f);   // off by 4
    student.at(9, 10) = RgbF(1.0f - 1.0f / 255.0f);  // off by 1: within
    const auto cmp = compare_with(student, reference, 1);
    const gfx::ImageRgba8 map =
        gfx::grade::error_map_image(cmp.error_map, 1, cmp.metrics.max_error);
    const gfx::Rgba8 over = map.at(9, 9), within = map.at(9, 10), exact = map.at(0, 0);
    CHECK(int(over.r) + over.g + over.b > 3 * 150);  // the top of magma: pale yellow
    CHECK(within.r == gfx::grade::within_color.r);
    CHECK(exact.r == 0);
    CHECK(exact.g == 0);
    // Nearest neighbour: each pixel a whole square, no blur.
    const int f = gfx::grade::enlarge_factor(map.width(), map.height());
    CHECK(f == 8);
    const gfx::ImageRgba8 big = gfx::grade::enlarge_nearest(map, f);
    CHECK(big.at(9 * f, 9 * f).r == over.r);
    CHECK(big.at(9 * f + f - 1, 9 * f + f - 1).g == over.g);
    CHECK(big.at(9 * f + f, 9 * f).r == exact.r);
}

TEST_CASE("error map: the zoom finds the worst region and names it in window coordinates",
          "[feedback]") {
    ImageRgbF reference(64, 48, RgbF(0.0f)), student = reference;
    for (int row = 40; row < 44; ++row)
        for (int x = 50; x < 54; ++x) student.at(x, row) = RgbF(1.0f);
    const auto cmp = compare_with(student, reference, 0);
    const auto region = gfx::grade::worst_region(cmp.error_map, 0, 16);
    REQUIRE(region.width == 16);
    CHECK(region.x <= 50);
    CHECK(region.x + region.width >= 54);
    CHECK(region.row <= 40);
    CHECK(region.row + region.height >= 44);
    CHECK(gfx::grade::describe_region({50, 40, 4, 4}, 48) == "x 50..53, y 4..7 [rows 40..43]");
    CHECK(gfx::grade::worst_region(cmp.error_map, 1000, 16).width == 0);
    CHECK(gfx::grade::window_pixel(11, 2, 64) == "(11, 61) [row 2]");
}
