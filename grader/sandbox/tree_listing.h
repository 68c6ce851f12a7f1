#pragma once
// What a folder holds, found without following a single link: the one walk
// for trees that an untrusted submission made or could have planted a link
// in (an unpacked archive, a build folder) and for the grader's own source
// tree, which must take no link into the copy it shows a build.
#include <filesystem>
#include <string>
#include <vector>

namespace gfx::grade {

// Every entry below a folder, by kind, as paths relative to it, each list
// sorted. Folders are entered, never listed.
struct TreeListing {
    std::vector<std::filesystem::path> files;        // regular files
    std::vector<std::filesystem::path> hard_linked;  // those of `files` with more than one name
    std::vector<std::filesystem::path> links;        // symbolic links, to a file, a folder or nothing
    std::vector<std::filesystem::path> special;      // FIFOs, sockets, devices: never opened
    // The first entry that could not be read or entered, its path (the
    // folder's joined with its own) and the reason ("DIR/a/b: Permission
    // denied"); "" when every one was. The walk goes on
    // past it, so the lists hold all that could be read.
    std::string error;
};

// Lists `dir`. Each folder is opened with O_NOFOLLOW relative to its parent's
// open descriptor, and every entry is classified by lstat (fstatat with
// AT_SYMLINK_NOFOLLOW): no link is followed or entered, not even one swapped
// in for a folder during the walk, and no file is opened. A `dir` that does
// not exist is empty; one that is itself a link is an error ("DIR: a
// symbolic link, not followed").
TreeListing list_tree(const std::filesystem::path& dir);

}  // namespace gfx::grade
