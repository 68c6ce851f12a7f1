#pragma once
// A class folder: which submissions it holds, and the share of them one
// shard of a batch grades (`--shard K/N`).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gfx::grade {

// "K/N" -> (K, N) with 1 <= K <= N; throws InputError.
std::pair<int, int> parse_shard(const std::string& text);

// The submissions in `dir` (folders and archives, dot files left out),
// sorted, as absolute paths; with a shard "K/N" (empty: all), every N-th from the K-th. Throws
// InputError when `dir` is not a folder or two submissions share a name.
std::vector<std::filesystem::path> list_submissions(const std::filesystem::path& dir, const std::string& shard);

}  // namespace gfx::grade
