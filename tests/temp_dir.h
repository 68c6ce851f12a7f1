#pragma once
// A test's temporary folder, removed with all it holds at the end of its
// scope. Readable by every uid (0755 whatever the umask): the grader's
// sandboxed runs and unpackers read what a test puts there.
#include <gfx/files.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace gfx::test {

struct TempDir {
    std::filesystem::path path;

    explicit TempDir(const std::string& prefix = "gfx-test-")
        : path(std::filesystem::temp_directory_path() / gfx::unique_name(prefix)) {
        namespace fs = std::filesystem;
        fs::create_directories(path);
        fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

}  // namespace gfx::test
