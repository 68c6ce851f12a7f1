#include "sandbox/tree_listing.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

struct Walk {
    fs::path root;
    TreeListing out;

    void note_error(const fs::path& rel, int err) {
        if (out.error.empty()) out.error = (rel.empty() ? root : root / rel).string() + ": " + std::strerror(err);
    }
    void list_folder(int fd, const fs::path& rel);
};

// Lists the open folder `fd` (which it closes), found at `rel`.
void Walk::list_folder(int fd, const fs::path& rel) {
    DIR* dir = ::fdopendir(fd);
    if (!dir) {
        note_error(rel, errno);
        ::close(fd);
        return;
    }
    for (;;) {
        errno = 0;  // readdir's end and its error look alike but for errno
        const dirent* entry = ::readdir(dir);
        if (!entry) {
            if (errno != 0) note_error(rel, errno);
            break;
        }
        const char* name = entry->d_name;
        if (std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0) continue;
        const fs::path path = rel / name;
        struct stat st {};
        if (::fstatat(::dirfd(dir), name, &st, AT_SYMLINK_NOFOLLOW) != 0) {
            note_error(path, errno);
        } else if (S_ISREG(st.st_mode)) {
            out.files.push_back(path);
            if (st.st_nlink > 1) out.hard_linked.push_back(path);
        } else if (S_ISLNK(st.st_mode)) {
            out.links.push_back(path);
        } else if (S_ISDIR(st.st_mode)) {
            // O_NOFOLLOW: a link put here since the fstatat is refused, not entered.
            const int sub = ::openat(::dirfd(dir), name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            if (sub < 0)
                note_error(path, errno);
            else
                list_folder(sub, path);
        } else {
            out.special.push_back(path);
        }
    }
    ::closedir(dir);
}

}  // namespace

TreeListing list_tree(const fs::path& dir) {
    Walk walk{dir, {}};
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        struct stat st {};
        if (::lstat(dir.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
            walk.out.error = dir.string() + ": a symbolic link, not followed";
        else if (err != ENOENT)
            walk.out.error = dir.string() + ": " + std::strerror(err);
        return walk.out;
    }
    walk.list_folder(fd, {});
    TreeListing& out = walk.out;
    for (auto* list : {&out.files, &out.hard_linked, &out.links, &out.special})
        std::sort(list->begin(), list->end());
    return out;
}

}  // namespace gfx::grade
