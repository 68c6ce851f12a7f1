#include "pipeline/build_script.h"

#include <set>
#include <sstream>

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

void replace_all(std::string& text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

// The folders of the files a command writes with `-o FILE` (compiler, linker):
// ninja creates them before it runs a command, so the commands assume them.
void output_folders(const std::string& command, std::set<std::string>& out) {
    for (std::size_t at = command.find(" -o "); at != std::string::npos; at = command.find(" -o ", at + 4)) {
        std::size_t begin = at + 4;
        std::size_t end = command.find(' ', begin);
        fs::path file = command.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        if (file.has_parent_path()) out.insert(file.parent_path().string());
    }
}

}  // namespace

std::vector<std::string> command_lines(const std::string& ninja_output) {
    std::vector<std::string> out;
    std::istringstream in(ninja_output);
    for (std::string line; std::getline(in, line);)
        if (line.find_first_not_of(" \t\r") != std::string::npos) out.push_back(line);
    return out;
}

std::string shell_quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string submission_build_script(const std::vector<std::string>& commands, const fs::path& shared_src,
                                    const fs::path& shared_build, const fs::path& snapshot,
                                    const fs::path& build_dir, const PrecompiledHeader& pch) {
    // Folder names end with '/' here so that /a/src never matches /a/src2.
    const std::string src_from = shared_src.string() + "/", src_to = snapshot.string() + "/";
    const std::string build_from = shared_build.string() + "/", build_to = build_dir.string() + "/";
    std::vector<std::string> rewritten;
    std::set<std::string> folders;
    for (std::string c : commands) {
        replace_all(c, src_from, src_to);
        replace_all(c, build_from, build_to);
        if (!pch.dir.empty() && c.find(" -c ") != std::string::npos) {
            const std::string given = " -I" + pch.before_dir.string() + " ";
            replace_all(c, given, " -I" + pch.dir.string() + given);
        }
        output_folders(c, folders);
        rewritten.push_back(std::move(c));
    }
    std::string script = "cd " + shell_quoted(build_dir.string()) + " || exit 1\n";
    for (const std::string& f : folders) script += "mkdir -p " + shell_quoted(f) + " || exit 1\n";
    // Not `set -e`: it does not stop at a failure inside `a && b && c`, the
    // shape of CMake's archive and link commands.
    for (const std::string& c : rewritten) script += c + " || exit $?\n";
    return script;
}

std::string precompile_command(const std::string& compile, const fs::path& header, const fs::path& gch) {
    std::istringstream in(compile);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    std::string out;
    bool compiles = false, writes = false;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string& w = words[i];
        if (w == "-MD" || w == "-MMD") continue;
        if ((w == "-MT" || w == "-MF" || w == "-MQ") && i + 1 < words.size()) {
            ++i;
            continue;
        }
        if (w == "-o" && i + 1 < words.size()) {
            out += " -o " + shell_quoted(gch.string());
            writes = true;
            ++i;
        } else if (w == "-c" && i + 1 < words.size()) {
            out += " -x c++-header -c " + shell_quoted(header.string());
            compiles = true;
            ++i;
        } else {
            out += " " + w;  // as ninja would pass it to sh (CMake's \"quoted\" macros)
        }
    }
    return compiles && writes ? out.substr(1) : "";
}

std::string first_quoted_include(const std::string& source) {
    std::istringstream in(source);
    bool in_comment = false;
    for (std::string line; std::getline(in, line);) {
        std::size_t at = line.find_first_not_of(" \t");
        if (at == std::string::npos) continue;
        if (in_comment) {
            if (line.find("*/") != std::string::npos) in_comment = false;
            continue;
        }
        if (line.compare(at, 2, "/*") == 0) {
            in_comment = line.find("*/", at + 2) == std::string::npos;
            continue;
        }
        if (line.compare(at, 2, "//") == 0) continue;
        if (line[at] != '#') return "";  // code before any include
        const std::size_t word = line.find_first_not_of(" \t", at + 1);
        if (word == std::string::npos || line.compare(word, 7, "include") != 0) return "";
        const std::size_t open = line.find_first_not_of(" \t", word + 7);
        if (open == std::string::npos || line[open] != '"') return "";  // <...>: not the lab's own
        const std::size_t close = line.find('"', open + 1);
        return close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
    }
    return "";
}

}  // namespace gfx::grade
