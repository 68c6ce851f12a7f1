#include "pipeline/release.h"

#include <gfx/error.h>
#include <gfx/files.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "report/files.h"
#include "sandbox/process.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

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

// The top of the repository that a release holds, by allowlist; anything
// else (solutions/, bench/, build and report folders, a folder that nobody
// listed here) stays behind. release_file() names the exceptions inside.
const std::set<std::string>& released_tops() {
    static const std::set<std::string> tops = {
        "CMakeLists.txt", "CMakePresets.json", "README.md", ".clang-format", ".gitignore",  // build files
        ".ci", "cmake", "framework", "grader", "labs", "tools", "docs", "assets", "tests"};
    return tops;
}

// tests/<lab>_test.cpp and tests/<lab>_<topic>_test.cpp test a lab through
// its solution (they link solution-<lab>-lib, and some hold working solution
// code of their own): a release has no solution to link, and must not get
// the code. tests/CMakeLists.txt finds the unit tests by glob, so the
// release's CMake configures without them.
bool is_lab_test(const fs::path& rel, const HiddenCases& labs) {
    if (std::distance(rel.begin(), rel.end()) != 2) return false;
    const std::string file = rel.filename().string();
    const std::string suffix = "_test.cpp";
    if (file.size() <= suffix.size() || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
        return false;
    return labs.count(file.substr(0, file.find('_'))) != 0;
}

}  // namespace

// tools/ file by file (release.h): a new script there stays behind until it is
// listed, and tests/release_test.cpp fails until it is, here or below.
const std::set<fs::path>& released_tools() {
    static const std::set<fs::path> tools = {
        "tools/setup.sh", "tools/grade.sh", "tools/test.sh",     // the README's commands
        "tools/function_size.py", "tools/slowest_tests.py",      // what tools/test.sh runs
        "tools/new-lab",                                         // docs/new-lab.md, tests/new_lab.cmake
        "tools/ci/student-workflow.yml",                         // the students' workflow (mapped_files)
        "tools/gradescope/setup.sh", "tools/gradescope/run_autograder",  // tests/gradescope.cmake
        // docs/instructor.md's class grading, tested by the released tests
        // (tests/slurm.cmake, tests/workflow.cmake).
        "tools/slurm-grade", "tools/check-merge", "tools/compare-classes", "tools/ci/class-matrix.yml"};
    return tools;
}

const std::set<fs::path>& unreleased_tools() {
    // make-class makes a synthetic class out of solutions/ (docs/instructor.md,
    // measuring batch): a release lacks them, so it cannot run there.
    static const std::set<fs::path> tools = {"tools/make-class"};
    return tools;
}

// The students' workflow (tools/ci/student-workflow.yml, linted there by
// tests/workflow.cmake) goes where GitHub Actions looks for it in the
// students' repository; the repository's own .github/ is not released.
const std::map<fs::path, fs::path>& mapped_files() {
    static const std::map<fs::path, fs::path> mapped = {
        {"tools/ci/student-workflow.yml", ".github/workflows/grade.yml"}};
    return mapped;
}

FileAction release_file(const fs::path& rel, const HiddenCases& hidden, const fs::path& repo, std::string& content) {
    auto it = rel.begin();
    const std::string top = it->string();
    const auto depth = std::distance(rel.begin(), rel.end());
    if (!released_tops().count(top)) return FileAction::leave_out;
    if (top == "tools") return released_tools().count(rel) ? FileAction::copy : FileAction::leave_out;
    // labs/<lab>/hidden.toml: the hidden cases.
    if (top == "labs" && depth == 3 && rel.filename() == "hidden.toml") return FileAction::leave_out;
    if (top == "tests" && is_lab_test(rel, hidden)) return FileAction::leave_out;
    // assets/reference/<lab>/<file>: leave out the hidden cases' goldens.
    if (top == "assets" && depth == 4 && std::next(it)->string() == "reference") {
        static const std::set<std::string> none;
        const auto found = hidden.find(std::next(it, 2)->string());
        const std::set<std::string>& lab_hidden = found == hidden.end() ? none : found->second;
        const std::string file = rel.filename().string();
        if (lab_hidden.count(file.substr(0, file.rfind('.')))) return FileAction::leave_out;
        if (file == "MANIFEST.json" && !repo.empty()) {
            auto j = nlohmann::json::parse(read_file(repo / rel));
            for (const std::string& h : lab_hidden) j["cases"].erase(h);
            content = j.dump(2) + "\n";
            return FileAction::rewrite;
        }
    }
    return FileAction::copy;
}

namespace {

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

// Whether `text` names case `name` (not a longer name that starts or ends
// like it: lab.task.big_small is not lab.task.big).
bool names_case(const std::string& text, const std::string& name) {
    for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
        const std::size_t end = at + name.size();
        const bool starts = at == 0 || !(is_name_char(text[at - 1]) || text[at - 1] == '.');
        if (starts && (end == text.size() || !is_name_char(text[end]))) return true;
    }
    return false;
}

// Check what we wrote, failing closed: no solutions, no hidden.toml, no
// manifest with a hidden case, and no hidden case's name in any file.
void check_release(const fs::path& staging, const HiddenCases& hidden, const std::vector<std::string>& labs) {
    if (fs::exists(staging / "solutions")) throw std::runtime_error("release: solutions/ was copied");
    for (const std::string& lab : labs) {
        const fs::path toml = staging / "labs" / lab / "lab.toml";
        if (fs::exists(hidden_manifest_path(toml))) throw std::runtime_error("release: " + lab + "'s hidden.toml was copied");
        if (!fs::exists(toml)) continue;
        for (const CaseSpec& cs : load_manifest(toml).cases)
            if (cs.hidden) throw std::runtime_error("release: hidden case " + cs.name + " in " + toml.string());
    }
    for (const auto& entry : fs::recursive_directory_iterator(staging)) {
        if (!entry.is_regular_file()) continue;
        const std::string text = read_file(entry.path());
        for (const auto& [lab, names] : hidden)
            for (const std::string& name : names)
                if (names_case(text, name))
                    throw std::runtime_error("release: " + entry.path().string() + " names hidden case " + name);
    }
}

}  // namespace

ReleaseSummary write_release(const GradeOptions& o, const fs::path& dest_arg, bool force) {
    ReleaseSummary summary;
    summary.dest = checked_destination(o, dest_arg, force);
    const std::vector<std::string> labs = select_labs(o);
    HiddenCases hidden = hidden_cases(o);
    for (const std::string& lab : labs) hidden[lab];  // every lab a key, for is_lab_test
    for (const auto& [lab, names] : hidden) summary.hidden_cases += names.size();

    const fs::path staging = summary.dest.parent_path() / ("." + summary.dest.filename().string() + ".staging");
    std::error_code ec;
    fs::remove_all(staging, ec);
    for (const fs::path& rel : repository_files(o.repo)) {
        const fs::path src = o.repo / rel;
        if (!fs::is_regular_file(fs::symlink_status(src, ec))) continue;  // nor a link to anything
        std::string content;
        const FileAction action = release_file(rel, hidden, o.repo, content);
        if (action == FileAction::leave_out) continue;
        std::vector<fs::path> targets = {staging / rel};
        if (const auto mapped = mapped_files().find(rel); mapped != mapped_files().end())
            targets.push_back(staging / mapped->second);
        for (const fs::path& to : targets) {
            fs::create_directories(to.parent_path());
            if (action == FileAction::rewrite) write_file_atomic(to, content);
            else fs::copy_file(src, to);
            fs::permissions(to, fs::status(src).permissions(), ec);
            ++summary.files_copied;
        }
    }
    try {
        check_release(staging, hidden, labs);
    } catch (...) {
        fs::remove_all(staging, ec);
        throw;
    }
    fs::rename(staging, summary.dest);
    return summary;
}

}  // namespace gfx::grade
