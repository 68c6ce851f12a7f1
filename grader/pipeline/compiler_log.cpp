#include "pipeline/compiler_log.h"

#include <regex>
#include <sstream>
#include <vector>

#include "report/lines.h"

namespace gfx::grade {

namespace {

// A diagnostic's first line: FILE:LINE:COL: KIND: (GCC and Clang).
const std::regex& diagnostic() {
    static const std::regex re(R"(^[^ :][^:]*:\d+:(\d+:)? (fatal error|error|warning|note): )");
    return re;
}

bool is_error(const std::string& line) {
    std::smatch m;
    return std::regex_search(line, m, diagnostic()) && m[2] != "warning" && m[2] != "note";
}

// What the build tools print around the compiler: ninja's progress and
// failure lines, the command lines, the closing summary.
bool is_build_tool_line(const std::string& line) {
    return line.rfind("[", 0) == 0 || line.rfind("FAILED:", 0) == 0 ||
           line.rfind("ninja:", 0) == 0 || line.rfind("/usr/bin/", 0) == 0 ||
           line.find(" errors generated") != std::string::npos ||
           line.find("compilation terminated") != std::string::npos;
}

}  // namespace

std::string first_compiler_error(const std::string& log) {
    const std::vector<std::string> lines = lines_of(log);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (!is_error(lines[i])) continue;
        std::string out;
        // GCC's context line ("scanline.cpp: In function 'void f()':").
        if (i > 0 && lines[i - 1].find(": In ") != std::string::npos) out += lines[i - 1] + "\n";
        out += lines[i] + "\n";
        for (std::size_t k = i + 1; k < lines.size() && k < i + 12; ++k) {
            if (is_error(lines[k]) || is_build_tool_line(lines[k])) break;
            if (lines[k].find(": In ") != std::string::npos &&
                !std::regex_search(lines[k], diagnostic()))
                break;
            out += lines[k] + "\n";
        }
        return out;
    }
    for (const std::string& line : lines)
        if (line.find("undefined reference") != std::string::npos ||
            line.rfind("CMake Error", 0) == 0 || line.find("error:") != std::string::npos)
            return line + "\n";
    return "";
}

}  // namespace gfx::grade
