#pragma once
// Text taken apart into lines: compiler and sanitizer logs, manifests.
#include <sstream>
#include <string>
#include <vector>

namespace gfx::grade {

// The lines of `text` without their '\n', a last one without it too; an
// empty line stays ("a\n\nb": "a", "", "b"), a final '\n' adds none.
inline std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

}  // namespace gfx::grade
