#include <gfx/error.h>
#include <gfx/manifest.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

TEST_CASE("manifest: the fixture lab's cases, with defaults applied", "[manifest]") {
    gfx::LabManifest m = gfx::load_manifest(GFX_SOURCE_DIR "/tests/fixture_lab/labs/fixture/lab.toml");
    CHECK(m.lab == "fixture");
    REQUIRE(m.student_files == std::vector<std::string>{"shade.cpp"});
    REQUIRE(m.cases.size() == 5);
    CHECK(m.cases[0].width == 16);
    CHECK(m.cases[0].height == 8);
    CHECK(m.cases[0].points == 2.0);
    CHECK(m.cases[0].tolerance.tolerance == 0.0);
    CHECK(m.cases[0].tolerance.hard_max == 255.0);  // the default
    CHECK(m.cases[0].format == "png");
    CHECK_FALSE(m.cases[0].hidden);
    CHECK(m.cases[4].hidden);
    CHECK(m.cases[2].format == "pfm");
    CHECK(m.cases[2].timeout_s == 3.0);
    CHECK(m.cases[3].params.at("tint") == "0.5");
    // The tinted scene shades before it tints: its cases reach both stubs.
    CHECK(m.cases[3].todo == std::vector<std::string>{"fixture.shade", "fixture.tint"});
    CHECK(m.cases[3].needs.empty());
}

TEST_CASE("manifest: a missing file names the file", "[manifest]") {
    CHECK_THROWS_WITH(gfx::load_manifest("/no/such/lab.toml"), Catch::Contains("/no/such/lab.toml"));
}

TEST_CASE("manifest: case patterns", "[manifest]") {
    CHECK(gfx::case_matches("zbuffer.depth_test.cube", "zbuffer.depth_test"));
    CHECK_FALSE(gfx::case_matches("zbuffer.depth_tests.cube", "zbuffer.depth_test"));
    CHECK(gfx::case_matches("zbuffer.depth_test.cube", "zbuffer.*.cube"));
    CHECK(gfx::case_matches("a.b", "a.b"));
    CHECK(gfx::case_matches("a.b", "*"));
    CHECK_FALSE(gfx::case_matches("a.b", "b*"));
    // A glob is fnmatch(3)'s: '?' and classes too, '*' across dots.
    CHECK(gfx::case_matches("zbuffer.depth_test.cube", "zbuffer.depth_test.cub?"));
    CHECK(gfx::case_matches("zbuffer.depth_test.cube", "zbuffer.*"));
    CHECK(gfx::case_matches("scanline.fill.t1", "scanline.fill.t[0-9]"));
    CHECK_FALSE(gfx::case_matches("scanline.fill.tx", "scanline.fill.t[0-9]"));
}

namespace {
std::filesystem::path write_temp(const std::string& name, const std::string& text) {
    auto p = std::filesystem::temp_directory_path() / ("gfx-manifest-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(p) << text;
    return p;
}
}  // namespace

TEST_CASE("manifest: malformed manifests name the file and the problem", "[manifest]") {
    const char* base = "lab = \"x\"\nstudent_files = [\"a.cpp\"]\n";
    struct Bad { const char* name; std::string text; const char* says; };
    std::vector<Bad> bad = {
        {"syntax.toml", "lab = \"x\n", "line"},
        {"nolab.toml", "student_files = [\"a.cpp\"]\n", "lab"},
        {"nofiles.toml", "lab = \"x\"\n", "student_files"},
        {"dup.toml", std::string(base) + "[[case]]\nname=\"x.a\"\nscene=\"s\"\n[[case]]\nname=\"x.a\"\nscene=\"s\"\n", "twice"},
        {"size.toml", std::string(base) + "[[case]]\nname=\"x.a\"\nscene=\"s\"\nsize=[0, 5]\n", "size"},
        {"points.toml", std::string(base) + "[[case]]\nname=\"x.a\"\nscene=\"s\"\npoints=\"many\"\n", "points"},
        {"format.toml", std::string(base) + "[[case]]\nname=\"x.a\"\nscene=\"s\"\nformat=\"bmp\"\n", "format"},
    };
    for (const Bad& b : bad) {
        auto p = write_temp(b.name, b.text);
        INFO(b.name);
        CHECK_THROWS_AS(gfx::load_manifest(p), gfx::InputError);
        CHECK_THROWS_WITH(gfx::load_manifest(p), Catch::Contains(p.string()) && Catch::Contains(b.says));
        std::filesystem::remove(p);
    }
}
