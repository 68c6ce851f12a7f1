// release.h: what a student release holds, by allowlist, and its check that
// no hidden case is left. Each left-out file has a control: the same kind of
// file that is released.
#include "pipeline/release.h"

#include "sandbox/tree_listing.h"

#include <gfx/error.h>
#include <gfx/files.h>

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using gfx::grade::FileAction;
using gfx::grade::HiddenCases;
using gfx::grade::release_file;

namespace {

const HiddenCases hidden = {{"demo", {"demo.task.secret"}}, {"other", {}}};

FileAction action(const std::string& rel) {
    std::string content;
    return release_file(rel, hidden, "", content);
}

struct TempRepo {
    fs::path root = fs::temp_directory_path() / ("gfx-release-" + std::to_string(::getpid()));
    fs::path repo = root / "repo";
    TempRepo() {
        fs::remove_all(root);
        write("labs/demo/lab.toml",
              "lab = \"demo\"\nstudent_files = [\"demo.cpp\"]\n[[case]]\nname = \"demo.task.visible\"\nscene = \"s\"\n");
        write("labs/demo/hidden.toml", "[[case]]\nname = \"demo.task.secret\"\nscene = \"s\"\n");
        write("labs/demo/demo.cpp", "int f() { return 0; }\n");
        write("labs/demo/README.md", "# demo\n![](../../assets/reference/demo/demo.task.visible.png)\n");
        write("solutions/demo/demo.cpp", "int f() { return 42; }\n");
        write("assets/reference/demo/demo.task.visible.png", "png");
        write("assets/reference/demo/demo.task.secret.png", "png");
        write("assets/reference/demo/MANIFEST.json",
              R"({"cases": {"demo.task.visible": {}, "demo.task.secret": {}}})");
        write("tests/demo_test.cpp", "// calls the solution\n");
        write("tests/image_test.cpp", "// the framework's\n");
        write("bench/demo/bench.cpp", "// timing the solution\n");
        write("CMakeLists.txt", "project(x)\n");
        write("tools/ci/student-workflow.yml", "name: grade\n");
        write(".github/workflows/ci.yml", "name: the course's own CI\n");
    }
    ~TempRepo() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    void write(const std::string& rel, const std::string& text) const {
        fs::create_directories((repo / rel).parent_path());
        std::ofstream(repo / rel) << text;
    }
    gfx::grade::GradeOptions options() const {
        gfx::grade::GradeOptions o;
        o.repo = repo;
        o.labs_root = o.repo / "labs";
        return o;
    }
};

}  // namespace

TEST_CASE("release: the allowlist of top-level files and folders", "[release]") {
    for (const char* kept : {"CMakeLists.txt", "CMakePresets.json", "README.md", "framework/src/image.cpp",
                             "grader/cli/main.cpp", "tools/grade.sh", "docs/design.md", "cmake/gfx_lab.cmake",
                             ".ci/run", "assets/meshes/bunny.obj"}) {
        INFO(kept);
        CHECK(action(kept) == FileAction::copy);
    }
    // solutions/, bench/ and whatever nobody put on the list stay behind.
    for (const char* left : {"solutions/demo/demo.cpp", "bench/demo/bench.cpp", "notes.txt", "scratch/a.cpp",
                             "build/default/CMakeCache.txt", ".github/workflows/ci.yml"}) {
        INFO(left);
        CHECK(action(left) == FileAction::leave_out);
    }
}

// Each file of tools/ is released or not by name: a new tool fails here
// until someone decides which (release.cpp's two lists).
TEST_CASE("release: every file of tools/ is listed as released or not, and only those go", "[release]") {
    const auto& released = gfx::grade::released_tools();
    const auto& unreleased = gfx::grade::unreleased_tools();
    const fs::path source = GFX_SOURCE_DIR;
    const gfx::grade::TreeListing tools = gfx::grade::list_tree(source / "tools");
    REQUIRE(tools.error == "");
    REQUIRE(tools.files.size() >= 10);
    CHECK(tools.links.empty());
    for (const fs::path& file : tools.files) {
        const fs::path rel = "tools" / file;
        INFO(rel.string() << ": a new file of tools/; list it in released_tools() or unreleased_tools()");
        CHECK(released.count(rel) + unreleased.count(rel) == 1);
    }
    // In a release (no solutions/, these tests are released) the unreleased
    // tools are absent, as they should be.
    const bool release = !fs::exists(source / "solutions");
    for (const fs::path& rel : released) {
        INFO(rel.string() << " is listed but not in tools/");
        CHECK(fs::is_regular_file(source / rel));
    }
    for (const fs::path& rel : unreleased) {
        INFO(rel.string() << (release ? " is in a release" : " is listed but not in tools/"));
        CHECK(fs::is_regular_file(source / rel) == !release);
    }
    for (const fs::path& rel : released) CHECK(action(rel.string()) == FileAction::copy);
    for (const fs::path& rel : unreleased) CHECK(action(rel.string()) == FileAction::leave_out);
    // A tool nobody listed stays behind, where tools/ as a whole sent it out.
    CHECK(action("tools/new-instructor-tool.sh") == FileAction::leave_out);
    CHECK(action("tools/ci/new.yml") == FileAction::leave_out);
}

TEST_CASE("release: a lab's hidden.toml stays behind, its lab.toml goes", "[release]") {
    CHECK(action("labs/demo/hidden.toml") == FileAction::leave_out);
    CHECK(action("labs/demo/lab.toml") == FileAction::copy);
    CHECK(action("labs/demo/demo.cpp") == FileAction::copy);
}

TEST_CASE("release: a lab's own tests stay behind, the framework's go", "[release]") {
    CHECK(action("tests/demo_test.cpp") == FileAction::leave_out);
    CHECK(action("tests/demo_agreement_test.cpp") == FileAction::leave_out);
    CHECK(action("tests/image_test.cpp") == FileAction::copy);
    CHECK(action("tests/demo.cmake") == FileAction::copy);  // guarded by if(TARGET solution-demo)
}

TEST_CASE("release: a hidden case's golden image stays behind, a visible one's goes", "[release]") {
    CHECK(action("assets/reference/demo/demo.task.secret.png") == FileAction::leave_out);
    CHECK(action("assets/reference/demo/demo.task.visible.png") == FileAction::copy);
    CHECK(action("assets/reference/other/demo.task.secret.png") == FileAction::copy);  // another lab's
}

TEST_CASE("release: a repository released, with its check", "[release]") {
    TempRepo t;
    const fs::path dest = t.root / "release";
    const auto summary = gfx::grade::write_release(t.options(), dest, false);
    CHECK(summary.hidden_cases == 1);
    CHECK(fs::exists(dest / "labs/demo/lab.toml"));
    CHECK(fs::exists(dest / "labs/demo/demo.cpp"));
    CHECK(fs::exists(dest / "assets/reference/demo/demo.task.visible.png"));
    CHECK(fs::exists(dest / "tests/image_test.cpp"));
    CHECK_FALSE(fs::exists(dest / "labs/demo/hidden.toml"));
    CHECK_FALSE(fs::exists(dest / "solutions"));
    CHECK_FALSE(fs::exists(dest / "bench"));
    CHECK_FALSE(fs::exists(dest / "tests/demo_test.cpp"));
    CHECK_FALSE(fs::exists(dest / "assets/reference/demo/demo.task.secret.png"));
    // The students' workflow where GitHub Actions runs it, the course's own CI not.
    CHECK(gfx::read_file(dest / ".github/workflows/grade.yml") == "name: grade\n");
    CHECK(fs::exists(dest / "tools/ci/student-workflow.yml"));
    CHECK_FALSE(fs::exists(dest / ".github/workflows/ci.yml"));
    const std::string manifest = gfx::read_file(dest / "assets/reference/demo/MANIFEST.json");
    CHECK(manifest.find("demo.task.visible") != std::string::npos);
    CHECK(manifest.find("demo.task.secret") == std::string::npos);

    // The check fails closed: a released file that names a hidden case
    // stops the release (the handout showed a hidden case's image once).
    t.write("labs/demo/README.md", "![](../../assets/reference/demo/demo.task.secret.png)\n");
    CHECK_THROWS_WITH(gfx::grade::write_release(t.options(), dest, true),
                      Catch::Contains("README.md") && Catch::Contains("demo.task.secret"));
    // A longer name that starts like the hidden one is another case.
    t.write("labs/demo/README.md", "demo.task.secret_small and demo.task.secrets\n");
    CHECK_NOTHROW(gfx::grade::write_release(t.options(), dest, true));
}
