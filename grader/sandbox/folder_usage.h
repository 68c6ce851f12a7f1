#pragma once
// The disk a run's output folder takes: RLIMIT_FSIZE bounds each file alone,
// so a program that writes many files, each under it, would fill the disk
// (1.6 GB once, graded as if nothing had happened).
#include <cstdint>
#include <filesystem>
#include <map>

namespace gfx::grade {

struct FolderUsage {
    std::uintmax_t bytes =
        0;                    // allocated blocks (a sparse file's holes take none), each inode once
    std::size_t entries = 0;  // files, folders and links, up to the walk's cap
    // The walk stopped: more entries than the cap, folders nested deeper than
    // any output or build (256), or one it could not read. Counts as over.
    bool walk_capped = false;
};

// Walks `dir` by descriptor, without following links, counting at most
// `max_entries`.
FolderUsage folder_usage(const std::filesystem::path& dir, std::size_t max_entries);

// The files of a folder with their last write times: taken before a run that
// updates the folder (a build), so that what the run wrote can be undone.
using FolderFiles = std::map<std::filesystem::path, std::filesystem::file_time_type>;
FolderFiles folder_files(const std::filesystem::path& dir);

// Removes every file of `dir` that `before` lacks or that was written since
// (links and folders stay); the bytes it freed.
std::uintmax_t remove_files_written_since(const std::filesystem::path& dir, const FolderFiles& before);

}  // namespace gfx::grade
