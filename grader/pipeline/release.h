#pragma once
// `gfx-grade release`: a student repository without solutions or hidden
// cases, copied by allowlist into a staging folder beside the destination,
// checked, and renamed into place whole.
#include <cstddef>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "pipeline/grade.h"

namespace gfx::grade {

struct ReleaseSummary {
    std::filesystem::path dest;  // absolute
    int files_copied = 0;
    std::size_t hidden_cases = 0;  // left out, over every lab
};

// Writes the release of options.repo to `dest` (replacing it only with
// `force`). Throws InputError for a destination that exists or lies inside
// the repository, std::runtime_error when the check of what it wrote fails.
ReleaseSummary write_release(const GradeOptions& options, const std::filesystem::path& dest, bool force);

using HiddenCases = std::map<std::string, std::set<std::string>>;  // every lab -> its hidden case names

// What the release holds in place of repository file `rel` (relative to the
// repository): nothing, the file as it is, or `content` (a golden images'
// MANIFEST.json without the hidden cases, read from `repo`). By allowlist:
// the build files, .ci, cmake, framework, grader, labs without hidden.toml,
// the tools of released_tools(), docs, assets without the hidden cases' goldens, tests without the
// labs' own tests (which link and hold solution code).
enum class FileAction { leave_out, copy, rewrite };
FileAction release_file(const std::filesystem::path& rel, const HiddenCases& hidden,
                        const std::filesystem::path& repo, std::string& content);

// tools/, by file: what a release holds (the README's commands, what the
// released tests and docs call) and what it does not. Every file of tools/
// is in one of the two (tests/release_test.cpp).
const std::set<std::filesystem::path>& released_tools();
const std::set<std::filesystem::path>& unreleased_tools();

// Released files that the release holds a second time under another path
// (repository path -> release path): tools/ci/student-workflow.yml as
// .github/workflows/grade.yml, where GitHub Actions runs it.
const std::map<std::filesystem::path, std::filesystem::path>& mapped_files();

}  // namespace gfx::grade
