#include "sandbox/folder_usage.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <utility>
#include <vector>

#include "sandbox/tree_listing.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

// Folders deeper than this are a run's hiding place, not its output (a lab
// writes one image; a build folder nests ten or so): past it the walk stops
// and the folder counts as over its limit.
constexpr int max_folder_depth = 256;

struct UsageWalk {
    std::size_t max_entries;
    FolderUsage usage;
    std::set<std::pair<dev_t, ino_t>> seen;  // hard links: one inode, counted once

    // Adds what lies in the open folder `fd` (closed here), `depth` below
    // the top. By descriptor, never by path: a path grows with the depth, and
    // past PATH_MAX (4096 bytes, 2000 folders "a/" deep) opening it by name
    // fails, so a walk by path stopped there without a word and counted
    // nothing of the files beneath (320 MiB once, in a 16 MiB folder).
    // Anything it cannot read but a vanished entry counts as over, too.
    void add_folder(int fd, int depth) {
        DIR* dir = ::fdopendir(fd);
        if (!dir) {
            ::close(fd);
            usage.walk_capped = true;
            return;
        }
        while (!usage.walk_capped) {
            errno = 0;
            const dirent* entry = ::readdir(dir);
            if (!entry) {
                if (errno != 0) usage.walk_capped = true;  // an error, not the folder's end
                break;
            }
            const char* name = entry->d_name;
            if (std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) continue;
            if (++usage.entries > max_entries) {
                usage.walk_capped = true;
                break;
            }
            struct stat st {};
            if (::fstatat(::dirfd(dir), name, &st, AT_SYMLINK_NOFOLLOW) != 0) {
                // Gone meanwhile; anything else (a folder made 0444 by its run:
                // listed, but nothing in it stat-able) counts as over.
                if (errno != ENOENT) usage.walk_capped = true;
                continue;
            }
            if (seen.insert({st.st_dev, st.st_ino}).second)
                usage.bytes += static_cast<std::uintmax_t>(st.st_blocks) * 512;
            if (!S_ISDIR(st.st_mode)) continue;
            if (depth >= max_folder_depth) {
                usage.walk_capped = true;
                break;
            }
            // O_NOFOLLOW: a link swapped in since the fstatat is not entered.
            const int sub = ::openat(::dirfd(dir), name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            if (sub >= 0)
                add_folder(sub, depth + 1);
            else if (errno != ENOENT && errno != ENOTDIR && errno != ELOOP)
                usage.walk_capped = true;  // there, but unreadable
        }
        ::closedir(dir);
    }
};

}  // namespace

FolderUsage folder_usage(const fs::path& dir, std::size_t max_entries) {
    UsageWalk walk{max_entries, {}, {}};
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd >= 0)
        walk.add_folder(fd, 1);
    else if (errno != ENOENT)
        walk.usage.walk_capped = true;  // there, but unreadable (a run's chmod 0300 of its own folder)
    return walk.usage;
}

namespace {
// Regular files only, links not followed (list_tree). What cannot be read is
// passed over and the walk goes on: the clean-up takes what it can reach.
template <typename Fn>
void for_each_file(const fs::path& dir, Fn fn) {
    for (const fs::path& rel : list_tree(dir).files) fn(dir / rel);
}
}  // namespace

FolderFiles folder_files(const fs::path& dir) {
    FolderFiles files;
    for_each_file(dir, [&](const fs::path& path) {
        std::error_code ec;
        const auto time = fs::last_write_time(path, ec);
        if (!ec) files[path] = time;
    });
    return files;
}

std::uintmax_t remove_files_written_since(const fs::path& dir, const FolderFiles& before) {
    std::vector<fs::path> written;
    for_each_file(dir, [&](const fs::path& path) {
        std::error_code ec;
        const auto time = fs::last_write_time(path, ec);
        auto it = before.find(path);
        if (it == before.end() || ec || time != it->second) written.push_back(path);
    });
    std::uintmax_t freed = 0;
    for (const fs::path& path : written) {
        struct stat st {};
        if (::lstat(path.c_str(), &st) != 0) continue;
        std::error_code ec;
        if (fs::remove(path, ec)) freed += static_cast<std::uintmax_t>(st.st_blocks) * 512;
    }
    return freed;
}

}  // namespace gfx::grade
