#include "pipeline/archive.h"

#include <gfx/error.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

#include "pipeline/hash.h"
#include "sandbox/sandbox.h"
#include "sandbox/tree_listing.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

constexpr std::array<std::string_view, 5> archive_extensions{".tar.gz", ".tar.xz", ".tgz", ".tar", ".zip"};

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The archive extension that `name` ends with (longest first), or "".
std::string_view archive_extension(const std::string& name) {
    const std::string n = lower(name);
    for (std::string_view e : archive_extensions)
        if (n.size() > e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0) return e;
    return {};
}

bool is_zip(const fs::path& archive) { return archive_extension(archive.filename().string()) == ".zip"; }

// An archive unpacks into one folder that may hold the labs directly or one
// folder that does (a zip of "my-labs/"): descend into a lone folder that is
// not itself a lab.
fs::path submission_root(const fs::path& dir, const std::vector<std::string>& labs, int depth = 0) {
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind("__MACOSX", 0) != 0) entries.push_back(e.path());
    if (depth < 4 && entries.size() == 1 && fs::is_directory(entries[0]) && !fs::is_symlink(entries[0]) &&
        std::find(labs.begin(), labs.end(), entries[0].filename().string()) == labs.end())
        return submission_root(entries[0], labs, depth + 1);
    return dir;
}

// The unpacker runs as an unprivileged uid that may not see the class
// folder: it gets a copy, in a folder of its own beside dest. Returns the copy.
fs::path copy_into_inbox(const fs::path& archive, const fs::path& inbox) {
    std::error_code ec;
    fs::remove_all(inbox, ec);
    fs::create_directories(inbox);
    fs::permissions(inbox, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                               fs::perms::others_read | fs::perms::others_exec);
    fs::path copy = inbox / (is_zip(archive) ? "a.zip" : "a.tar");
    fs::copy_file(archive, copy, ec);
    if (ec) throw InputError(archive.string() + ": cannot be read (" + ec.message() + ")");
    fs::permissions(copy, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    return copy;
}

// The first member of an unpacked archive that is a link: a symbolic link
// (a relative one reaches the solutions from anywhere: `fixture ->
// ../../solutions/fixture`) or a regular file with a second name (a hard link
// member), as "NAME is a link (...)"; "" when there is none. Nothing is
// followed on the way (list_tree); a tree it cannot walk whole is refused too.
std::string first_link_member(const fs::path& dest) {
    const TreeListing tree = list_tree(dest);
    if (!tree.error.empty()) return "? is unreadable (the unpacked archive cannot be walked: " + tree.error + ")";
    if (!tree.links.empty()) {
        std::error_code ec;
        const fs::path& link = tree.links.front();
        return link.string() + " is a link (symbolic, to " + fs::read_symlink(dest / link, ec).string() + ")";
    }
    if (!tree.hard_linked.empty()) return tree.hard_linked.front().string() + " is a link (a hard link)";
    return "";
}

// The disk an unpacked archive may take: 64 MiB, and 16 times the archive's
// own size (a repository with its build folder packs 3 to 5 to 1), at most
// 1 GiB. A student's files take a few hundred KiB; an archive bomb packs
// gigabytes of zeros a thousand to one, and RLIMIT_FSIZE bounds each file alone.
std::uintmax_t max_unpacked_bytes(std::uintmax_t archive_bytes) {
    constexpr std::uintmax_t base = std::uintmax_t(64) << 20, most = std::uintmax_t(1) << 30;
    return std::min(most, base + 16 * std::min(archive_bytes, most));
}

}  // namespace

bool is_archive(const fs::path& path) { return !archive_extension(path.filename().string()).empty(); }

std::string submission_name(const fs::path& path) {
    const std::string name = path.filename().string();
    return name.substr(0, name.size() - archive_extension(name).size());
}

void unpack_archive(const fs::path& archive, const fs::path& dest) {
    std::error_code ec;
    fs::remove_all(dest, ec);
    fs::create_directories(dest);
    const fs::path inbox = dest.parent_path() / ("." + dest.filename().string() + ".archive");
    const fs::path copy = copy_into_inbox(archive, inbox);
    // Hostile archives (absolute paths, "..", symlinks out, zip bombs) can
    // write only inside dest: the unpacker runs in the sandbox. A link member
    // is refused after (first_link_member): inside dest it can still point at
    // the solutions.
    SandboxSpec sb;
    if (is_zip(archive))
        sb.argv = {"/usr/bin/unzip", "-q", "-o", copy.string(), "-d", dest.string()};
    else
        sb.argv = {"/usr/bin/tar", "--no-same-owner", "--no-same-permissions", "-xf", copy.string(), "-C", dest.string()};
    sb.output_dir = dest;
    sb.read_only = {inbox};
    sb.output_dir_tree = true;
    sb.env = {{"PATH", "/usr/bin:/bin"}, {"LANG", "C.UTF-8"}};
    sb.limits.cpu_seconds = 60;
    sb.limits.wall_seconds = 120;
    sb.limits.max_output_file_bytes = std::size_t(256) << 20;
    sb.limits.max_output_dir_bytes = static_cast<std::size_t>(max_unpacked_bytes(fs::file_size(copy, ec)));
    sb.limits.memory_bytes = std::size_t(1) << 30;
    SandboxResult r = run_sandboxed(sb);
    fs::remove_all(inbox, ec);
    if (r.output_dir_exceeded) {
        fs::remove_all(dest, ec);
        throw InputError(archive.string() + ": rejected: it unpacks to more than " +
                         std::to_string(sb.limits.max_output_dir_bytes >> 20) +
                         " MiB (the limit for an archive of its size: 64 MiB and 16 times its own size, at "
                         "most 1 GiB); submit the student files alone");
    }
    if (!r.started || !r.exited || r.exit_code != 0 || r.timed_out)
        throw InputError(archive.string() + ": cannot be unpacked (" +
                         (r.timed_out ? std::string("took too long")
                                      : r.stderr_text.substr(0, r.stderr_text.find('\n')) + r.error) + ")");
    if (std::string link = first_link_member(dest); !link.empty()) {
        fs::remove_all(dest, ec);
        throw InputError(archive.string() + ": rejected: archive member " + link + "; submit the files themselves");
    }
}

namespace {
fs::path unpacked_folder(const GradeOptions& o, const fs::path& input) {
    return o.work_root / "unpacked" / (sha256_hex(fs::absolute(input).string()).substr(0, 16));
}
}  // namespace

fs::path submission_tree(const GradeOptions& o, const fs::path& input) {
    std::error_code ec;
    if (!fs::exists(input, ec)) throw InputError(input.string() + ": no such submission");
    if (!fs::is_regular_file(input, ec)) return input;
    if (!is_archive(input)) throw InputError(input.string() + ": not a folder or an archive (.zip, .tar.gz, .tar)");
    fs::path dest = unpacked_folder(o, input);
    unpack_archive(input, dest);
    return submission_root(dest, select_labs(o));
}

void remove_unpacked(const GradeOptions& o, const fs::path& input) {
    std::error_code ec;
    if (fs::is_regular_file(input, ec) && is_archive(input)) fs::remove_all(unpacked_folder(o, input), ec);
}

}  // namespace gfx::grade
