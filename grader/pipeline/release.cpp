#include "pipeline/release.h"

#include <gfx/error.h>
#include <gfx/image.h>

#include <nlohmann/json.hpp>

#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "report/files.h"
#include "sandbox/process.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

using HiddenCases = std::map<std::string, std::set<std::string>>;  // lab -> hidden case names

// The files of the repository: git's list (tracked and untracked, ignored
// ones left out) where it is a git checkout, else every file outside the
// build and report folders.
std::vector<fs::path> repository_files(const fs::path& repo) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::exists(repo / ".git", ec)) {
        ProcessResult r = run_process({"git", "-C", repo.string(), "ls-files", "-z", "--cached", "--others", "--exclude-standard"}, {}, 60, 64 << 20);
        if (r.exit_code == 0) {
            std::string s = r.output;
            for (std::size_t start = 0; start < s.size();) {
                std::size_t end = s.find('\0', start);
                if (end == std::string::npos) end = s.size();
                if (end > start) files.emplace_back(s.substr(start, end - start));
                start = end + 1;
            }
            return files;
        }
    }
    for (auto it = fs::recursive_directory_iterator(repo); it != fs::recursive_directory_iterator(); ++it) {
        std::string top = fs::relative(it->path(), repo).begin()->string();
        if (top == ".git" || top == "build" || top == "grade-out") {
            it.disable_recursion_pending();
            continue;
        }
        if (it->is_regular_file()) files.push_back(fs::relative(it->path(), repo));
    }
    return files;
}

HiddenCases hidden_cases(const GradeOptions& o) {
    HiddenCases hidden;
    for (const std::string& lab : select_labs(o))
        for (const CaseSpec& cs : lab_manifest(o, lab).cases)
            if (cs.hidden) hidden[lab].insert(cs.name);
    return hidden;
}

fs::path checked_destination(const GradeOptions& o, const fs::path& dest_arg, bool force) {
    fs::path dest = fs::absolute(dest_arg).lexically_normal();
    std::error_code ec;
    if (fs::exists(dest, ec)) {
        if (!force) throw InputError(dest_arg.string() + ": already exists (use --force to replace it)");
        fs::remove_all(dest);
    }
    if (dest.string().rfind(o.repo.string() + "/", 0) == 0 && dest.string().rfind((o.repo / "build").string(), 0) != 0)
        throw InputError(dest_arg.string() + ": inside the repository; write the release elsewhere");
    return dest;
}

// What the release holds in place of repository file `rel`: nothing (left
// out), the file as it is (copied), or rewritten text.
enum class FileAction { leave_out, copy, rewrite };

FileAction release_file(const fs::path& repo, const fs::path& rel, const HiddenCases& hidden, std::string& content) {
    auto it = rel.begin();
    const std::string top = it->string();
    if (top == "solutions" || top == "build" || top == "grade-out") return FileAction::leave_out;
    const fs::path src = repo / rel;
    std::error_code ec;
    if (!fs::is_regular_file(src, ec)) return FileAction::leave_out;
    // assets/reference/<lab>/<file>: leave out the hidden cases' goldens.
    if (top == "assets" && std::distance(rel.begin(), rel.end()) == 4 && std::next(it)->string() == "reference") {
        static const std::set<std::string> none;
        const auto found = hidden.find(std::next(it, 2)->string());
        const std::set<std::string>& lab_hidden = found == hidden.end() ? none : found->second;
        const std::string file = rel.filename().string();
        if (lab_hidden.count(file.substr(0, file.rfind('.')))) return FileAction::leave_out;
        if (file == "MANIFEST.json") {
            auto j = nlohmann::json::parse(read_file(src));
            for (const std::string& h : lab_hidden) j["cases"].erase(h);
            content = j.dump(2) + "\n";
            return FileAction::rewrite;
        }
    }
    if (top == "labs" && rel.filename() == "lab.toml") {
        content = strip_hidden_cases(read_file(src), src.string());
        return FileAction::rewrite;
    }
    return FileAction::copy;
}

// Check what we wrote: no solutions, no hidden case left anywhere.
void check_release(const fs::path& staging, const HiddenCases& hidden, const std::vector<std::string>& labs) {
    for (const std::string& lab : labs) {
        fs::path toml = staging / "labs" / lab / "lab.toml";
        if (!fs::exists(toml)) continue;
        for (const CaseSpec& cs : load_manifest(toml).cases)
            if (cs.hidden || (hidden.count(lab) && hidden.at(lab).count(cs.name)))
                throw std::runtime_error("release: hidden case " + cs.name + " survived in " + toml.string());
    }
    if (fs::exists(staging / "solutions")) throw std::runtime_error("release: solutions/ was copied");
}


}  // namespace

std::string strip_hidden_cases(const std::string& toml_text, const std::string& /*source*/) {
    static const std::regex hidden_re(R"(^\s*hidden\s*=\s*true\b)");
    std::istringstream in(toml_text);
    std::string line, out, block;
    bool in_case = false, hidden = false;
    auto flush = [&] {
        if (!(in_case && hidden)) out += block;
        block.clear();
    };
    while (std::getline(in, line)) {
        std::string trimmed = line.substr(line.find_first_not_of(" \t") == std::string::npos ? line.size() : line.find_first_not_of(" \t"));
        if (trimmed.rfind("[", 0) == 0) {
            flush();
            in_case = trimmed.rfind("[[case]]", 0) == 0;
            hidden = false;
        }
        if (in_case && std::regex_search(line, hidden_re)) hidden = true;
        block += line + "\n";
    }
    flush();
    return out;
}

ReleaseSummary write_release(const GradeOptions& o, const fs::path& dest_arg, bool force) {
    ReleaseSummary summary;
    summary.dest = checked_destination(o, dest_arg, force);
    const std::vector<std::string> labs = select_labs(o);
    const HiddenCases hidden = hidden_cases(o);
    for (const auto& [lab, names] : hidden) summary.hidden_cases += names.size();

    const fs::path staging = summary.dest.parent_path() / ("." + summary.dest.filename().string() + ".staging");
    std::error_code ec;
    fs::remove_all(staging, ec);
    for (const fs::path& rel : repository_files(o.repo)) {
        std::string content;
        const FileAction action = release_file(o.repo, rel, hidden, content);
        if (action == FileAction::leave_out) continue;
        const fs::path src = o.repo / rel, to = staging / rel;
        fs::create_directories(to.parent_path());
        if (action == FileAction::rewrite) write_file_atomic(to, content);
        else fs::copy_file(src, to);
        fs::permissions(to, fs::status(src).permissions(), ec);
        ++summary.files_copied;
    }
    check_release(staging, hidden, labs);
    fs::rename(staging, summary.dest);
    return summary;
}

}  // namespace gfx::grade
