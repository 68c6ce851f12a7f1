#pragma once
// Files: the one way every part of gfxlabs reads a whole file, names a
// temporary, and replaces a file (image saving, the labs' outputs, the
// grader's reports and caches). Errors are gfx::InputError naming the file.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace gfx {

// The whole file, read to its end without trusting the size it reports (a
// /proc or cgroup file reports 0). Throws gfx::InputError naming the file and
// why: no such file, a folder, cannot be opened, cannot be read.
std::string read_file(const std::filesystem::path& path);
// The same, or std::nullopt when it cannot be read for any of those reasons.
std::optional<std::string> try_read_file(const std::filesystem::path& path);

// `prefix` followed by a part that no other call returns: the pid and a
// process-wide counter (unique among the live processes of one pid
// namespace), then a clock tag read once per process, which tells apart the
// processes of other namespaces (a container, a sandbox) that share a folder
// and a pid. For temporaries and run folders.
std::string unique_name(std::string_view prefix = {});

// Writes through `write` to a temporary file of its own in the folder of
// `path` (so the rename never crosses file systems), then renames it into
// place: `path` is never partial, and when several threads or processes write
// it at once it ends up as one writer's whole output. If `write` throws, the
// temporary is removed and the exception passes through (a writer names
// `path` in its own errors); a missing folder or a failed rename throws
// gfx::InputError naming `path`, and leaves no temporary either.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write);

}  // namespace gfx
