#pragma once
// The source tree that a submission's build sees: a copy of the grader's
// repository made by allowlist, so that nothing but the given code is in
// sight of a student's #include or .incbin (docs/design.md, "The grader").
//
//   CMakeLists.txt, cmake/    the project's top level
//   framework/                its CMake file, headers and sources (the library itself comes prebuilt)
//   assets/ but reference/    what a lab's CMake file reads (the pipeline lab compiles its bunny in)
//   labs/<lab>/               each lab's code and CMake files, and its lab.toml (not hidden.toml)
//
// Nothing else: no solutions, golden images, README pictures, build or report
// folders, other submissions or hidden manifests.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gfx::grade {

// The tree's files, each path in the tree with its content.
using SourceTree = std::map<std::filesystem::path, std::string>;

// That tree for the labs `labs` of `labs_root` (folders laid out like labs/),
// from the repository `repo`, read into memory.
SourceTree read_source_tree(const std::filesystem::path& repo, const std::filesystem::path& labs_root,
                            const std::vector<std::string>& labs);

// A hash of the tree's paths and contents, and of nothing else: two copies of
// the same labs (a release, a second checkout) have the same key wherever
// they lie, so the grader builds their given code once (grade.cpp).
std::string source_tree_key(const SourceTree& tree);

// Writes `tree` into `dest`. A file that already holds its content keeps its
// time stamp (an incremental build rebuilds nothing); files of an earlier tree
// that this one lacks are removed.
void write_source_tree(const SourceTree& tree, const std::filesystem::path& dest);
void write_source_tree(const std::filesystem::path& repo, const std::filesystem::path& labs_root,
                       const std::vector<std::string>& labs, const std::filesystem::path& dest);

// Whether a lab's file (its path inside the lab folder) belongs in the tree:
// code, CMake files and its top lab.toml; never hidden.toml, the hidden cases.
bool is_given_build_file(const std::filesystem::path& rel);

}  // namespace gfx::grade
