#include "sandbox/folder_usage.h"

#include <sys/stat.h>

#include <set>
#include <utility>
#include <vector>

#include "sandbox/tree_listing.h"

namespace gfx::grade {
namespace fs = std::filesystem;

FolderUsage folder_usage(const fs::path& dir, std::size_t max_entries) {
    FolderUsage usage;
    std::set<std::pair<dev_t, ino_t>> seen;  // hard links: one inode, counted once
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(
             dir, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (++usage.entries > max_entries) {
            usage.walk_capped = true;
            break;
        }
        struct stat st {};
        if (::lstat(it->path().c_str(), &st) != 0) continue;  // gone meanwhile
        if (seen.insert({st.st_dev, st.st_ino}).second)
            usage.bytes += static_cast<std::uintmax_t>(st.st_blocks) * 512;
    }
    return usage;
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
