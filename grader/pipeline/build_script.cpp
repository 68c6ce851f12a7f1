#include "pipeline/build_script.h"

#include <gfx/files.h>

#include <optional>
#include <set>
#include <sstream>

#include "pipeline/hash.h"
#include "report/files.h"
#include "sandbox/process.h"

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

std::vector<fs::path> make_rule_prerequisites(const std::string& rule) {
    std::vector<fs::path> out;
    std::string word;
    bool target = true;  // the first word ("t.o:") names what is made
    const auto end_word = [&] {
        if (!word.empty() && !target) out.emplace_back(word);
        if (!word.empty() && word.back() == ':') target = false;
        word.clear();
    };
    for (std::size_t i = 0; i < rule.size(); ++i) {
        const char c = rule[i];
        if (c == '\\' && i + 1 < rule.size() && (rule[i + 1] == '\n' || rule[i + 1] == ' ')) {
            if (rule[++i] == ' ') word += ' ';  // "\ " is a space in a name; "\\\n" goes on
            else end_word();
        } else if (c == '$' && i + 1 < rule.size() && rule[i + 1] == '$') {
            word += rule[++i];
        } else if (c == ' ' || c == '\t' || c == '\n') {
            end_word();
        } else {
            word += c;
        }
    }
    end_word();
    return out;
}

namespace {

// The key of a precompiled header: its command, then each file it reads with
// its content's hash ("-" for one that cannot be read), one a line.
std::optional<std::string> precompile_key(const std::string& precompile, const fs::path& gch, const fs::path& cwd) {
    const fs::path deps = gch.string() + ".d";
    // The same command listing what it reads into `deps`; its -o into
    // /dev/null, since with -M it would name the rule's file (our .gch).
    const std::string output = " -o " + shell_quoted(gch.string()) + " ";
    std::string list = precompile;
    if (list.find(output) == std::string::npos) return std::nullopt;
    replace_all(list, output, " -o /dev/null ");
    ProcessResult r = run_process({"/bin/sh", "-c", list + " -M -MF " + shell_quoted(deps.string())}, cwd, 300);
    const std::optional<std::string> rule = try_read_file(deps);
    std::error_code ec;
    fs::remove(deps, ec);
    if (r.exit_code != 0 || !rule) return std::nullopt;
    std::string key = precompile + "\n";
    for (const fs::path& file : make_rule_prerequisites(*rule)) {
        const std::optional<std::string> content = try_read_file(file.is_absolute() ? file : cwd / file);
        key += (content ? sha256_hex(*content) : std::string("-")) + "  " + file.string() + "\n";
    }
    return key;
}

}  // namespace

bool update_precompiled_header(const std::string& precompile, const fs::path& gch, const fs::path& cwd) {
    if (precompile.empty()) return false;
    std::error_code ec;
    fs::create_directories(gch.parent_path(), ec);
    const std::optional<std::string> key = precompile_key(precompile, gch, cwd);
    const fs::path key_file = gch.string() + ".key";
    if (key && fs::exists(gch, ec) && try_read_file(key_file) == key) return true;
    fs::remove(key_file, ec);
    fs::remove(gch, ec);
    if (!key) return false;  // its headers do not even preprocess now
    if (run_process({"/bin/sh", "-c", precompile}, cwd, 300).exit_code != 0) {
        fs::remove(gch, ec);
        return false;
    }
    write_file_atomic(key_file, *key);
    return true;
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
