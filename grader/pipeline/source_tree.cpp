#include "pipeline/source_tree.h"

#include <gfx/files.h>

#include <set>
#include <utility>

#include "pipeline/grade.h"
#include "pipeline/hash.h"
#include "report/files.h"
#include "sandbox/tree_listing.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

// The regular files under `dir` (list_tree: no symbolic link is followed or
// copied), as paths relative to it. The grader's own tree: a part of it that
// cannot be read is its fault, never a submission's missing given code.
std::vector<fs::path> regular_files(const fs::path& dir) {
    TreeListing tree = list_tree(dir);
    if (!tree.error.empty()) throw GraderFault("the source tree cannot be read: " + tree.error);
    return std::move(tree.files);
}

struct TreeReader {
    SourceTree tree;

    void copy(const fs::path& from, const fs::path& rel) { tree[rel] = read_file(from); }
    void copy_folder(const fs::path& from, const fs::path& rel, const fs::path& except = {}) {
        for (const fs::path& file : regular_files(from))
            if (except.empty() || *file.begin() != except) copy(from / file, rel / file);
    }
};

}  // namespace

bool is_given_build_file(const fs::path& rel) {
    static const std::set<std::string> code = {".c", ".cc", ".cpp", ".cu", ".cuh", ".h", ".hpp", ".inc", ".inl"};
    const std::string name = rel.filename().string();
    return name == "CMakeLists.txt" || rel == "lab.toml" || rel.extension() == ".cmake" ||
           code.count(rel.extension().string()) > 0;
}

SourceTree read_source_tree(const fs::path& repo, const fs::path& labs_root, const std::vector<std::string>& labs) {
    TreeReader reader;
    reader.copy(repo / "CMakeLists.txt", "CMakeLists.txt");
    reader.copy_folder(repo / "cmake", "cmake");
    reader.copy_folder(repo / "framework", "framework");
    reader.copy_folder(repo / "assets", "assets", "reference");
    for (const std::string& lab : labs) {
        for (const fs::path& file : regular_files(labs_root / lab)) {
            if (!is_given_build_file(file)) continue;
            reader.copy(labs_root / lab / file, fs::path("labs") / lab / file);
        }
    }
    return std::move(reader.tree);
}

std::string source_tree_key(const SourceTree& tree) {
    // Each path and content with its length: no two trees hash alike by
    // moving bytes from one file into the next.
    std::string text;
    for (const auto& [rel, content] : tree)
        text += rel.generic_string() + "\n" + std::to_string(content.size()) + "\n" + content;
    return sha256_hex(text);
}

void write_source_tree(const SourceTree& tree, const fs::path& dest) {
    for (const auto& [rel, content] : tree) write_text_if_changed(dest / rel, content);
    // What an earlier tree held and this one does not.
    for (const fs::path& file : regular_files(dest))
        if (!tree.count(file)) fs::remove(dest / file);
}

void write_source_tree(const fs::path& repo, const fs::path& labs_root, const std::vector<std::string>& labs,
                       const fs::path& dest) {
    write_source_tree(read_source_tree(repo, labs_root, labs), dest);
}

}  // namespace gfx::grade
