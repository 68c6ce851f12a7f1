#include "pipeline/release.h"

#include <gfx/error.h>
#include <gfx/files.h>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <iterator>
#include <map>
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

// The line (1-based) of every table header in `table`'s subtree: the tables
// that are not inline ([x], [[x]], [x.y], and those dotted keys make).
void header_lines(const toml::table& table, std::set<std::size_t>& lines) {
    for (auto&& [key, node] : table) {
        if (const toml::table* t = node.as_table(); t && !t->is_inline()) {
            lines.insert(t->source().begin.line);
            header_lines(*t, lines);
        } else if (const toml::array* a = node.as_array(); a && a->is_array_of_tables()) {
            for (const toml::node& element : *a) {
                lines.insert(element.source().begin.line);
                header_lines(*element.as_table(), lines);
            }
        }
    }
}

bool is_blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

bool is_comment(const std::string& line) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    return first != std::string::npos && line[first] == '#';
}

// The lines (1-based, first and last) of one hidden case in `lines`: from
// the comment lines directly above its [[case]] header (its own comment) to
// the last key of the case and of its sub-tables ([case.params]), before the
// next header that is not one of them; comments above that header stay.
std::pair<std::size_t, std::size_t> case_lines(const std::vector<std::string>& lines, const toml::table& hidden_case,
                                               const std::set<std::size_t>& all_headers) {
    std::set<std::size_t> own{hidden_case.source().begin.line};
    header_lines(hidden_case, own);
    std::size_t first = *own.begin(), last = lines.size();
    for (std::size_t h : all_headers)
        if (h > first && !own.count(h)) {
            last = h - 1;
            break;
        }
    while (last > first && (is_blank(lines[last - 1]) || is_comment(lines[last - 1]))) --last;
    while (first > 1 && is_comment(lines[first - 2])) --first;
    return {first, last};
}

// The text without the lines of its hidden [[case]] tables (case_lines).
std::string cut_hidden_cases(const std::string& text, const toml::table& doc) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::set<std::size_t> all_headers;
    header_lines(doc, all_headers);
    std::vector<bool> drop(lines.size() + 2, false);  // 1-based
    for (const toml::node& element : *doc["case"].as_array()) {
        const toml::table* c = element.as_table();
        if (!c || !(*c)["hidden"].value_or(false)) continue;
        auto [first, last] = case_lines(lines, *c, all_headers);
        for (std::size_t l = first; l <= last; ++l) drop[l] = true;
        // One blank line where the case was, not two.
        std::size_t before = first - 1;
        while (before > 0 && drop[before]) --before;
        if (last < lines.size() && is_blank(lines[last]) && (before == 0 || is_blank(lines[before - 1])))
            drop[last + 1] = true;
    }
    std::string out;
    for (std::size_t l = 1; l <= lines.size(); ++l)
        if (!drop[l]) out += lines[l - 1] + "\n";
    return out;
}

}  // namespace

std::string strip_hidden_cases(const std::string& toml_text, const std::string& source) {
    toml::table doc;
    try {
        doc = toml::parse(toml_text, source);
    } catch (const toml::parse_error& e) {
        throw InputError(source + ": " + std::string(e.description()) + " (line " +
                         std::to_string(e.source().begin.line) + ")");
    }
    toml::table visible = doc;  // what the release's manifest must parse to
    toml::array* cases = visible["case"].as_array();
    if (!cases) return toml_text;
    for (std::size_t i = cases->size(); i-- > 0;)
        if (const toml::table* c = cases->get(i)->as_table(); c && (*c)["hidden"].value_or(false))
            cases->erase(cases->begin() + static_cast<std::ptrdiff_t>(i));
    std::string cut = cut_hidden_cases(toml_text, doc);
    // The text cut keeps comments and order; where the file's layout defeats
    // it, toml++ writes the manifest itself (comments lost, content exact).
    try {
        if (toml::parse(cut, source) == visible) return cut;
    } catch (const toml::parse_error&) {
    }
    std::ostringstream written;
    written << toml::toml_formatter(visible) << "\n";
    return written.str();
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
