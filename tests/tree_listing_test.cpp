// tree_listing.h: list_tree finds a tree's regular files without following a
// link of any kind, lists links and special files apart, and says which entry
// it could not read while listing the rest.
#include "sandbox/tree_listing.h"

#include "sandbox/folder_usage.h"

#include <gfx/files.h>

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "temp_dir.h"

namespace fs = std::filesystem;
using gfx::test::TempDir;
using gfx::grade::list_tree;
using gfx::grade::TreeListing;
using Paths = std::vector<fs::path>;

namespace {

void spit(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// Outside the listed tree: what a link would reach.
void make_secret(const fs::path& dir) { spit(dir / "secret" / "answer.cpp", "the solution\n"); }

// A tree with one of each kind of entry that a hostile submission can make.
void make_tree(const fs::path& tree, const fs::path& secret) {
    spit(tree / "top.cpp", "a\n");
    spit(tree / "sub" / "inner.cpp", "b\n");
    fs::create_symlink(secret / "answer.cpp", tree / "link_to_file.cpp");
    fs::create_symlink(tree / "nowhere.cpp", tree / "dangling.cpp");
    fs::create_directory_symlink(secret, tree / "sub" / "link_to_folder");
    REQUIRE(::mkfifo((tree / "pipe.cpp").c_str(), 0644) == 0);
    fs::create_hard_link(tree / "top.cpp", tree / "sub" / "second_name.cpp");
}

}  // namespace

TEST_CASE("tree listing: links of every kind and FIFOs are listed apart, never followed", "[tree_listing]") {
    TempDir tmp;
    const fs::path tree = tmp.path / "tree", secret = tmp.path / "secret";
    make_secret(tmp.path);
    make_tree(tree, secret);
    // Control: the links do reach the secret, and a walk that follows them
    // (stat, as fs::is_regular_file does) takes it for a file of the tree.
    REQUIRE(fs::is_regular_file(tree / "link_to_file.cpp"));
    REQUIRE(fs::is_regular_file(tree / "sub" / "link_to_folder" / "answer.cpp"));
    std::vector<fs::path> followed;
    for (const auto& e : fs::recursive_directory_iterator(tree, fs::directory_options::follow_directory_symlink))
        if (e.is_regular_file()) followed.push_back(e.path().lexically_relative(tree));
    REQUIRE(std::count(followed.begin(), followed.end(), fs::path("sub/link_to_folder/answer.cpp")) == 1);

    const TreeListing got = list_tree(tree);
    CHECK(got.error == "");
    CHECK(got.files == Paths{"sub/inner.cpp", "sub/second_name.cpp", "top.cpp"});
    CHECK(got.hard_linked == Paths{"sub/second_name.cpp", "top.cpp"});
    CHECK(got.links == Paths{"dangling.cpp", "link_to_file.cpp", "sub/link_to_folder"});
    CHECK(got.special == Paths{"pipe.cpp"});
}

TEST_CASE("tree listing: a missing folder is empty, a link or a file in its place is an error", "[tree_listing]") {
    TempDir tmp;
    make_secret(tmp.path);
    const TreeListing missing = list_tree(tmp.path / "no_such_folder");
    CHECK(missing.error == "");
    CHECK(missing.files.empty());

    fs::create_directory_symlink(tmp.path / "secret", tmp.path / "linked");
    const TreeListing linked = list_tree(tmp.path / "linked");
    CHECK(linked.files.empty());  // the secret stays unread
    CHECK(linked.error == (tmp.path / "linked").string() + ": a symbolic link, not followed");

    const TreeListing file = list_tree(tmp.path / "secret" / "answer.cpp");
    CHECK(file.files.empty());
    CHECK(file.error == (tmp.path / "secret" / "answer.cpp").string() + ": Not a directory");
}

// An unreadable folder: root reads every folder, so the walk runs as nobody.
TEST_CASE("tree listing: an unreadable folder is the error, the rest is still listed", "[tree_listing]") {
    TempDir tmp;
    const fs::path tree = tmp.path / "tree";
    spit(tree / "a" / "open.cpp", "a\n");
    spit(tree / "b" / "locked" / "hidden.cpp", "b\n");
    spit(tree / "c" / "open.cpp", "c\n");
    fs::permissions(tree / "b" / "locked", fs::perms::none);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        if (::geteuid() == 0 && ::setuid(65534) != 0) ::_exit(10);
        const TreeListing got = list_tree(tree);
        const bool error_named = got.error == (tree / "b" / "locked").string() + ": Permission denied";
        const bool rest_listed = got.files == Paths{"a/open.cpp", "c/open.cpp"};
        ::_exit((error_named ? 0 : 1) + (rest_listed ? 0 : 2));
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    INFO("exit 1: the error does not name the locked folder; 2: the rest is not listed; 10: setuid failed");
    CHECK(WEXITSTATUS(status) == 0);
    fs::permissions(tree / "b" / "locked", fs::perms::owner_all);
}

// folder_usage must fail closed where a run, owning its output folder (the
// unprivileged sandbox), takes the grader's read access away: a folder it
// cannot open or list, or one whose entries it cannot stat (made 0444), counts
// as over. Root reads every folder, so the walk runs as nobody; the control
// is the same tree readable again, walked by the same child.
TEST_CASE("folder usage: a folder the walk cannot read counts as over", "[tree_listing]") {
    TempDir tmp;
    const fs::path unlisted = tmp.path / "unlisted", unstatable = tmp.path / "unstatable";
    spit(unlisted / "big.bin", std::string(8192, 'x'));
    spit(unstatable / "d" / "big.bin", std::string(8192, 'x'));
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        if (::geteuid() == 0 && ::setuid(65534) != 0) ::_exit(10);
        const auto usage = [](const fs::path& dir) { return gfx::grade::folder_usage(dir, 1000); };
        const auto open_a = usage(unlisted), open_b = usage(unstatable);  // the control
        const bool control = !open_a.walk_capped && open_a.bytes > 0 && !open_b.walk_capped && open_b.bytes > 0;
        ::_exit(control ? 0 : 1);
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);  // readable: counted, not over

    fs::permissions(unlisted, fs::perms::owner_write | fs::perms::owner_exec | fs::perms::others_write |
                                  fs::perms::others_exec);  // 0303: writable, not listable
    fs::permissions(unstatable / "d", fs::perms::owner_read | fs::perms::others_read);  // 0404: listed, not entered
    const pid_t locked = ::fork();
    REQUIRE(locked >= 0);
    if (locked == 0) {
        if (::geteuid() == 0 && ::setuid(65534) != 0) ::_exit(10);
        const bool a = gfx::grade::folder_usage(unlisted, 1000).walk_capped;
        const bool b = gfx::grade::folder_usage(unstatable, 1000).walk_capped;
        ::_exit((a ? 0 : 1) + (b ? 0 : 2));
    }
    REQUIRE(::waitpid(locked, &status, 0) == locked);
    REQUIRE(WIFEXITED(status));
    INFO("exit 1: an unlistable folder is not over; 2: a folder of unstatable entries is not over; 10: setuid failed");
    CHECK(WEXITSTATUS(status) == 0);
    fs::permissions(unlisted, fs::perms::owner_all);
    fs::permissions(unstatable / "d", fs::perms::owner_all);
}

// folder_usage.h's clean-up after a build past its folder's limit walks the
// build folder with list_tree: what a link points at outside it stays.
TEST_CASE("tree listing: remove_files_written_since removes the new files, never a link's target", "[tree_listing]") {
    TempDir tmp;
    const fs::path build = tmp.path / "build", secret = tmp.path / "secret";
    make_secret(tmp.path);
    spit(build / "old.o", "old\n");
    const gfx::grade::FolderFiles before = gfx::grade::folder_files(build);
    CHECK(before.size() == 1);
    make_tree(build, secret);
    const std::uintmax_t freed = gfx::grade::remove_files_written_since(build, before);
    CHECK(freed > 0);
    CHECK(fs::exists(build / "old.o"));
    CHECK_FALSE(fs::exists(build / "top.cpp"));
    CHECK_FALSE(fs::exists(build / "sub" / "inner.cpp"));
    CHECK(fs::exists(secret / "answer.cpp"));  // through link_to_file.cpp and sub/link_to_folder
    CHECK(fs::is_symlink(build / "link_to_file.cpp"));  // links and FIFOs stay, as folder_usage.h says
}
