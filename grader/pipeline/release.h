#pragma once
// `gfx-grade release`: a student repository without solutions or hidden
// cases, written to a staging folder beside the destination, checked, and
// renamed into place whole.
#include <cstddef>
#include <filesystem>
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

// A lab.toml's text without its hidden [[case]] tables, comments and order
// kept: toml++ reads it, finds each hidden case and its sub-tables
// ([case.params]) by their source lines, and the cut is checked by parsing
// the result (toml++ writes the manifest where the cut does not hold).
// `source` names the file in messages; throws InputError when it is not TOML.
std::string strip_hidden_cases(const std::string& toml_text, const std::string& source = "lab.toml");

}  // namespace gfx::grade
