#pragma once
// The subcommands of gfx-grade behind main.cpp's flags.
#include <string>
#include <vector>

#include "pipeline/grade.h"

namespace gfx::grade {

struct CommonOptions {
    GradeOptions grade;
    bool golden = false;
    bool no_hidden = false;
    bool quiet = false;
};

int grade_command(const CommonOptions& options, const std::string& submission, const std::string& out_dir);
int bless_command(const CommonOptions& options, bool check);
int batch_command(const CommonOptions& options, const std::string& dir, const std::string& out_dir,
                  const std::string& shard);
int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir);
int release_command(const CommonOptions& options, const std::string& dest, bool force);

// Unpacks an archive (.zip, .tar, .tar.gz, .tgz, .tar.xz) into `dest`, inside
// the sandbox so that a hostile archive can write nowhere else. Throws
// InputError naming the archive when it cannot be unpacked.
void unpack_archive(const std::filesystem::path& archive, const std::filesystem::path& dest);
bool is_archive(const std::filesystem::path& path);

// "K/N" -> (K, N) with 1 <= K <= N; throws InputError.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace gfx::grade
