#include "report/files.h"

#include <gfx/error.h>
#include <gfx/files.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <optional>
#include <string>
#include <system_error>

namespace gfx::grade {
namespace fs = std::filesystem;

void write_file_atomic(const fs::path& path, std::string_view content) {
    write_atomically(path, [&](const fs::path& temp) {
        // open, write and close by hand, so that every error is seen with its
        // reason (a full disk may show only at close).
        const auto fail = [&](int err) {
            throw InputError(path.string() + ": cannot be written (" +
                             std::generic_category().message(err) + ")");
        };
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd < 0) fail(errno);
        for (std::string_view left = content; !left.empty();) {
            const ssize_t n = ::write(fd, left.data(), left.size());
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                const int err = errno;
                ::close(fd);
                fail(err);
            }
            left.remove_prefix(static_cast<std::size_t>(n));
        }
        if (::close(fd) != 0) fail(errno);
    });
}

void write_text_if_changed(const fs::path& path, std::string_view content) {
    if (std::optional<std::string> old = try_read_file(path); old && *old == content) return;
    std::error_code ec;
    // A folder that cannot be made shows as write_file_atomic's error.
    fs::create_directories(path.parent_path(), ec);
    write_file_atomic(path, content);
}

}  // namespace gfx::grade
