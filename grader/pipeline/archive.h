#pragma once
// Submissions handed in as archives: recognised by name, unpacked inside the
// sandbox (a hostile archive writes nowhere but its folder), and the folder
// of labs found inside.
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/grade.h"

namespace gfx::grade {

// .zip, .tar, .tar.gz, .tgz, .tar.xz (any case).
bool is_archive(const std::filesystem::path& path);

// Unpacks an archive into `dest`, inside the sandbox so that a hostile
// archive can write nowhere else. Throws InputError naming the archive when
// it cannot be unpacked.
void unpack_archive(const std::filesystem::path& archive, const std::filesystem::path& dest);

// A submission's name: its file name without an archive extension.
std::string submission_name(const std::filesystem::path& path);

// The tree to grade for `input`: the folder itself, or an archive unpacked
// under the work folder (descending into a lone top folder that is not a
// lab). Throws InputError when `input` is neither a folder nor an archive.
std::filesystem::path submission_tree(const GradeOptions& options, const std::filesystem::path& input);

// Removes what submission_tree unpacked for `input` (nothing for a folder):
// once graded, its snapshot holds all that grading needs (a new grading
// unpacks it again), and a class of archives would keep up to 1 GiB each.
void remove_unpacked(const GradeOptions& options, const std::filesystem::path& input);

}  // namespace gfx::grade
