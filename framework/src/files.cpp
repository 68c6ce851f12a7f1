#include <gfx/files.h>

#include <gfx/error.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <system_error>

namespace gfx {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
    throw InputError(path.string() + ": " + what);
}

// Reads the whole file into `out`; returns why it could not, or "" when it
// could. Reads until read() says end of file: the size that fstat reports is
// only a first guess (0 for /proc and cgroup files).
std::string read_whole(const fs::path& path, std::string& out) {
    const auto reason = [](const char* what, int err) {
        return std::string(what) + " (" + std::generic_category().message(err) + ")";
    };
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        return err == ENOENT || err == ENOTDIR ? "no such file" : reason("cannot be opened", err);
    }
    std::string why;
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        why = reason("cannot be read", errno);
    } else if (S_ISDIR(st.st_mode)) {
        why = "is a folder, not a file";
    } else {
        // One byte over the reported size, so that a file of that size ends
        // without growing the buffer.
        const std::size_t guess = st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : 0;
        out.assign(std::max<std::size_t>(guess + 1, 4096), '\0');
        std::size_t used = 0;
        for (;;) {
            if (used == out.size()) out.resize(out.size() * 2);
            const ssize_t n = ::read(fd, out.data() + used, out.size() - used);
            if (n > 0) {
                used += static_cast<std::size_t>(n);
            } else if (n == 0) {
                break;
            } else if (errno != EINTR) {
                why = reason("cannot be read", errno);
                break;
            }
        }
        out.resize(used);
    }
    ::close(fd);
    return why;
}

}  // namespace

std::string read_file(const fs::path& path) {
    std::string bytes;
    if (std::string why = read_whole(path, bytes); !why.empty()) fail(path, why);
    return bytes;
}

std::optional<std::string> try_read_file(const fs::path& path) {
    std::string bytes;
    if (!read_whole(path, bytes).empty()) return std::nullopt;
    return bytes;
}

std::string unique_name(std::string_view prefix) {
    static std::atomic<unsigned long long> counter{0};
    static const unsigned long long clock_tag = static_cast<unsigned long long>(
        std::chrono::system_clock::now().time_since_epoch().count());
    char part[64];
    std::snprintf(part, sizeof part, "%lld-%llu-%08llx", static_cast<long long>(::getpid()),
                  counter.fetch_add(1), clock_tag & 0xffffffffull);
    return std::string(prefix) + part;
}

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
    fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) fail(path, "its folder does not exist");
    // A dot file, which listings and globs of the folder pass over; the name
    // is cut so that the suffix never takes it past the 255-byte limit.
    const fs::path tmp = dir / unique_name("." + path.filename().string().substr(0, 180) + ".tmp-");
    try {
        write(tmp);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        const std::string why = ec.message();
        fs::remove(tmp, ec);
        fail(path, "cannot be written (" + why + ")");
    }
}

}  // namespace gfx
