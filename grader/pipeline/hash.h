#pragma once
// SHA-256 (OpenSSL) of bytes and files, as lowercase hex: the reference cache's
// keys and the golden images' manifest.
#include <filesystem>
#include <string>
#include <string_view>

namespace gfx::grade {

std::string sha256_hex(std::string_view bytes);
// Throws gfx::InputError when the file cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace gfx::grade
