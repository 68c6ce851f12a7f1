#include "sandbox/system_files.h"

#include <filesystem>
#include <set>
#include <system_error>

namespace gfx::grade {
namespace fs = std::filesystem;

const std::vector<SystemFile>& etc_allowlist() {
    static const std::vector<SystemFile> files = {
        {"/etc/ld.so.cache", "the dynamic loader: where every program's shared libraries are"},
        // /usr/bin/c++ and /usr/bin/cc (CMake's compilers, and nvcc's host
        // compiler) are links through these (Debian's alternatives); the
        // folder's other links name what else is installed.
        {"/etc/alternatives/c++", "the C++ compiler: /usr/bin/c++ links here"},
        {"/etc/alternatives/cc", "the C compiler: /usr/bin/cc links here"},
        {"/etc/localtime", "the time zone (compilers' and ccache's time stamps), a link into /usr"},
    };
    return files;
}

std::vector<std::string> etc_bwrap_arguments() {
    std::vector<std::string> args = {"--dir", "/etc"};
    std::set<fs::path> folders = {"/", "/etc"};
    for (const SystemFile& file : etc_allowlist()) {
        std::error_code ec;
        const auto status = fs::symlink_status(file.path, ec);
        if (ec || !fs::exists(status)) continue;
        // The folders on the way, made readable (bwrap would make them 0700,
        // closed to the run's uid).
        fs::path folder;
        for (const fs::path& part : fs::path(file.path).parent_path()) {
            folder /= part;
            if (folders.insert(folder).second) args.insert(args.end(), {"--dir", folder.string()});
        }
        if (fs::is_symlink(status)) {
            const fs::path target = fs::read_symlink(file.path, ec);
            if (!ec) args.insert(args.end(), {"--symlink", target.string(), file.path});
        } else {
            args.insert(args.end(), {"--ro-bind", file.path, file.path});
        }
    }
    return args;
}

std::string etc_visible_paths() {
    std::string paths;
    for (const SystemFile& file : etc_allowlist()) {
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(file.path, ec))) continue;
        paths += (paths.empty() ? "" : " ") + std::string(file.path);
    }
    return paths;
}

}  // namespace gfx::grade
