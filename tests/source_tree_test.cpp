// source_tree.h: the copy of the repository that a submission's build sees
// holds what the allowlist names and nothing else (no solutions, golden
// images, README pictures, build folders, hidden cases or hidden manifests),
// and keeps the time stamps of what did not change.
#include "pipeline/source_tree.h"

#include <gfx/files.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

#include "temp_dir.h"

namespace fs = std::filesystem;
using gfx::test::TempDir;

namespace {

void spit(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

std::set<std::string> files_in(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).string());
    return out;
}

const char* manifest = R"(lab = "demo"
student_files = ["demo.cpp"]

[[case]]
name = "demo.visible"
scene = "one"
)";

// A repository with one of everything: what the tree holds and what it must not.
void make_repo(const fs::path& repo) {
    spit(repo / "CMakeLists.txt", "project(x)\n");
    spit(repo / "cmake/gfx_lab.cmake", "# lab\n");
    spit(repo / "framework/CMakeLists.txt", "# framework\n");
    spit(repo / "framework/include/gfx/app.h", "// app\n");
    spit(repo / "framework/src/app.cpp", "// app\n");
    spit(repo / "assets/meshes/bunny.obj", "v 0 0 0\n");
    spit(repo / "assets/reference/demo/demo.visible.png", "golden");
    spit(repo / "solutions/demo/demo.cpp", "// the solution\n");
    spit(repo / "build/default/bin/solution-demo", "binary");
    spit(repo / "grade-out/demo/reference.png", "reported");
    spit(repo / "labs/demo/CMakeLists.txt", "# demo\n");
    spit(repo / "labs/demo/lab.toml", manifest);
    spit(repo / "labs/demo/hidden.toml", "[[case]]\nname = \"demo.secret\"\nscene = \"two\"\n");
    spit(repo / "labs/demo/main.cpp", "// main\n");
    spit(repo / "labs/demo/demo.cpp", "// stub\n");
    spit(repo / "labs/demo/demo.h", "// header\n");
    spit(repo / "labs/demo/README.md", "handout\n");
    spit(repo / "labs/demo/images/expected.png", "a picture of the solution's output");
    spit(repo / "labs/demo/sub/lab.toml", manifest);  // only the lab's own manifest is copied
    spit(repo / "labs/other/lab.toml", "lab = \"other\"\n");  // a lab not asked for
}

}  // namespace

TEST_CASE("source tree: the allowlist and nothing else", "[source_tree]") {
    TempDir tmp;
    const fs::path repo = tmp.path / "repo", tree = tmp.path / "tree";
    make_repo(repo);
    gfx::grade::write_source_tree(repo, repo / "labs", {"demo"}, tree);
    const std::set<std::string> expected = {
        "CMakeLists.txt",        "cmake/gfx_lab.cmake",    "framework/CMakeLists.txt", "framework/include/gfx/app.h",
        "framework/src/app.cpp", "assets/meshes/bunny.obj", "labs/demo/CMakeLists.txt", "labs/demo/lab.toml",
        "labs/demo/main.cpp",    "labs/demo/demo.cpp",      "labs/demo/demo.h"};
    CHECK(files_in(tree) == expected);
    const std::string copied = gfx::read_file(tree / "labs/demo/lab.toml");
    CHECK(copied.find("demo.visible") != std::string::npos);
    CHECK(copied == manifest);
    for (const std::string& file : files_in(tree))
        CHECK(gfx::read_file(tree / file).find("demo.secret") == std::string::npos);

    // The control: the repository itself holds all that was left out.
    CHECK(files_in(repo).size() == expected.size() + 9);
}

TEST_CASE("source tree: a second write keeps time stamps and drops what went", "[source_tree]") {
    TempDir tmp;
    const fs::path repo = tmp.path / "repo", tree = tmp.path / "tree";
    make_repo(repo);
    gfx::grade::write_source_tree(repo, repo / "labs", {"demo"}, tree);
    const auto old_time = fs::last_write_time(tree / "labs/demo/main.cpp") - std::chrono::hours(1);
    fs::last_write_time(tree / "labs/demo/main.cpp", old_time);
    fs::remove(repo / "labs/demo/demo.h");
    spit(repo / "labs/demo/demo.cpp", "// changed\n");
    gfx::grade::write_source_tree(repo, repo / "labs", {"demo"}, tree);
    CHECK(fs::last_write_time(tree / "labs/demo/main.cpp") == old_time);  // ninja rebuilds nothing
    CHECK_FALSE(fs::exists(tree / "labs/demo/demo.h"));
    CHECK(gfx::read_file(tree / "labs/demo/demo.cpp") == "// changed\n");
}

TEST_CASE("source tree: a symbolic link in a lab is not followed", "[source_tree]") {
    TempDir tmp;
    const fs::path repo = tmp.path / "repo", tree = tmp.path / "tree";
    make_repo(repo);
    fs::create_symlink(repo / "solutions/demo/demo.cpp", repo / "labs/demo/linked.cpp");
    fs::create_directory_symlink(repo / "solutions/demo", repo / "labs/demo/linked_folder");
    gfx::grade::write_source_tree(repo, repo / "labs", {"demo"}, tree);
    CHECK_FALSE(fs::exists(tree / "labs/demo/linked.cpp"));
    CHECK_FALSE(fs::exists(tree / "labs/demo/linked_folder"));
}

// The grader names the folders of the given code's build and of the shared
// build by this key (grade.cpp): a copy of the same labs elsewhere (a release,
// a second checkout) must find them, and any change of what they compile
// must not.
TEST_CASE("source tree: its key is the content's, not the labs folder's path", "[source_tree]") {
    TempDir tmp;
    const fs::path repo = tmp.path / "repo", copy = tmp.path / "elsewhere" / "release";
    make_repo(repo);
    fs::create_directories(copy);
    fs::copy(repo / "labs", copy / "labs", fs::copy_options::recursive);
    const auto key_of = [&](const fs::path& labs_root) {
        return gfx::grade::source_tree_key(gfx::grade::read_source_tree(repo, labs_root, {"demo"}));
    };
    const std::string original = key_of(repo / "labs");
    CHECK(key_of(copy / "labs") == original);

    // What the tree leaves out changes nothing: the hidden cases, the handout.
    spit(copy / "labs/demo/README.md", "another handout\n");
    fs::remove(copy / "labs/demo/hidden.toml");
    CHECK(key_of(copy / "labs") == original);

    // The controls: a byte of given code, a lab's manifest or a file renamed
    // makes another key.
    spit(copy / "labs/demo/main.cpp", "// main \n");
    CHECK(key_of(copy / "labs") != original);
    spit(copy / "labs/demo/main.cpp", "// main\n");
    REQUIRE(key_of(copy / "labs") == original);
    spit(copy / "labs/demo/lab.toml", std::string(manifest) + "\n");
    CHECK(key_of(copy / "labs") != original);
    spit(copy / "labs/demo/lab.toml", manifest);
    fs::rename(copy / "labs/demo/demo.h", copy / "labs/demo/demo2.h");
    CHECK(key_of(copy / "labs") != original);
    fs::rename(copy / "labs/demo/demo2.h", copy / "labs/demo/demo.h");
    CHECK(key_of(copy / "labs") == original);
}
