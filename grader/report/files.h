#pragma once
// The grader's file writes, both on gfx::write_atomically (gfx/files.h): a string
// written whole, and the build snapshot's write that leaves an unchanged file
// alone. Reading is gfx::read_file and gfx::try_read_file.
#include <filesystem>
#include <string_view>

namespace gfx::grade {

// Writes `content` to `path` through a temporary file of its own in the same
// folder and a rename (gfx::write_atomically). Throws gfx::InputError naming
// `path` on any failure, and leaves no temporary behind.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// write_file_atomic into a folder it creates, except that a file that already
// holds `content` is left alone, time stamp and all: ninja then rebuilds
// nothing that depends on it.
void write_text_if_changed(const std::filesystem::path& path, std::string_view content);

}  // namespace gfx::grade
