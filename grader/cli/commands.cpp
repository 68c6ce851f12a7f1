#include "cli/commands.h"

#include <gfx/error.h>
#include <gfx/image.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <iostream>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "pipeline/hash.h"
#include "sandbox/process.h"
#include "report/progress.h"
#include "report/report.h"
#include "sandbox/sandbox.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// An archive unpacks into one folder that may hold the labs directly or one
// folder that does (a zip of "my-labs/"): descend into a lone folder that is
// not itself a lab.
fs::path submission_root(const fs::path& dir, const std::vector<std::string>& labs, int depth = 0) {
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind("__MACOSX", 0) != 0) entries.push_back(e.path());
    if (depth < 4 && entries.size() == 1 && fs::is_directory(entries[0]) && !fs::is_symlink(entries[0]) &&
        std::find(labs.begin(), labs.end(), entries[0].filename().string()) == labs.end())
        return submission_root(entries[0], labs, depth + 1);
    return dir;
}

std::string submission_name(const fs::path& p) {
    std::string name = p.filename().string();
    for (const char* ext : {".tar.gz", ".tar.xz", ".tgz", ".tar", ".zip"}) {
        std::string e = ext;
        if (name.size() > e.size() && lower(name).compare(name.size() - e.size(), e.size(), e) == 0)
            return name.substr(0, name.size() - e.size());
    }
    return name;
}

}  // namespace

bool is_archive(const fs::path& path) {
    std::string n = lower(path.filename().string());
    for (const char* ext : {".zip", ".tar", ".tar.gz", ".tgz", ".tar.xz"}) {
        std::string e = ext;
        if (n.size() > e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0) return true;
    }
    return false;
}

void unpack_archive(const fs::path& archive, const fs::path& dest) {
    std::error_code ec;
    fs::remove_all(dest, ec);
    fs::create_directories(dest);
    std::string n = lower(archive.filename().string());
    std::vector<std::string> argv;
    // The unpacker runs as an unprivileged uid that may not see the class
    // folder: it gets a copy, in a folder of its own beside dest.
    fs::path inbox = dest.parent_path() / ("." + dest.filename().string() + ".archive");
    fs::remove_all(inbox, ec);
    fs::create_directories(inbox);
    fs::permissions(inbox, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                               fs::perms::others_read | fs::perms::others_exec);
    fs::path abs = inbox / (n.size() > 4 && n.compare(n.size() - 4, 4, ".zip") == 0 ? "a.zip" : "a.tar");
    fs::copy_file(archive, abs, ec);
    if (ec) throw InputError(archive.string() + ": cannot be read (" + ec.message() + ")");
    fs::permissions(abs, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    if (n.size() > 4 && n.compare(n.size() - 4, 4, ".zip") == 0)
        argv = {"/usr/bin/unzip", "-q", "-o", abs.string(), "-d", dest.string()};
    else
        argv = {"/usr/bin/tar", "--no-same-owner", "--no-same-permissions", "-xf", abs.string(), "-C", dest.string()};
    // Hostile archives (absolute paths, "..", symlinks out, zip bombs) can
    // write only inside dest: the unpacker runs in the sandbox.
    SandboxSpec sb;
    sb.argv = argv;
    sb.output_dir = dest;
    sb.read_only = {inbox};
    sb.output_dir_tree = true;
    sb.env = {{"PATH", "/usr/bin:/bin"}, {"LANG", "C.UTF-8"}};
    sb.limits.cpu_seconds = 60;
    sb.limits.wall_seconds = 120;
    sb.limits.max_output_file_bytes = std::size_t(256) << 20;
    sb.limits.memory_bytes = std::size_t(1) << 30;
    SandboxResult r = run_sandboxed(sb);
    fs::remove_all(inbox, ec);
    if (!r.started || !r.exited || r.exit_code != 0 || r.timed_out)
        throw InputError(archive.string() + ": cannot be unpacked (" +
                         (r.timed_out ? std::string("took too long")
                                      : r.stderr_text.substr(0, r.stderr_text.find('\n')) + r.error) + ")");
}

std::pair<int, int> parse_shard(const std::string& text) {
    static const std::regex re(R"(^([0-9]{1,6})/([0-9]{1,6})$)");
    std::smatch m;
    if (!std::regex_match(text, m, re)) throw InputError("--shard " + text + ": expected K/N, e.g. 2/8");
    int k = std::stoi(m[1]), n = std::stoi(m[2]);
    if (n < 1 || k < 1 || k > n) throw InputError("--shard " + text + ": need 1 <= K <= N");
    return {k, n};
}

namespace {

// Drives the report's progress bar from grade_submission's events; the bar
// is made once the number of cases is known.
class ProgressAdapter {
  public:
    explicit ProgressAdapter(bool quiet) : quiet_(quiet) {}
    void operator()(const ProgressEvent& e) {
        if (quiet_) return;
        std::lock_guard lock(mutex_);
        if (e.stage == "build") {
            std::fprintf(stderr, "building %s\n", e.item.c_str());
        } else if (e.stage == "cases") {
            bar_ = std::make_unique<Progress>(static_cast<std::size_t>(e.total), stderr);
        } else if (bar_ && e.stage == "begin") {
            bar_->begin(e.item);
        } else if (bar_ && e.stage == "end") {
            bar_->end(e.item, e.verdict, e.seconds);
        }
    }
    void finish() {
        std::lock_guard lock(mutex_);
        if (bar_) bar_->finish();
    }

  private:
    bool quiet_;
    std::mutex mutex_;
    std::unique_ptr<Progress> bar_;
};

SubmissionResult grade_one(const GradeOptions& o, const fs::path& input, const std::string& name,
                           const fs::path& report_dir, const ProgressFn& progress) {
    fs::path tree = input;
    std::error_code ec;
    if (!fs::exists(input, ec)) throw InputError(input.string() + ": no such submission");
    if (fs::is_regular_file(input, ec)) {
        if (!is_archive(input)) throw InputError(input.string() + ": not a folder or an archive (.zip, .tar.gz, .tar)");
        fs::path dest = o.work_root / "unpacked" / (sha256_hex(fs::absolute(input).string()).substr(0, 16));
        unpack_archive(input, dest);
        tree = submission_root(dest, select_labs(o));
    }
    return grade_submission(o, tree, name, report_dir, progress);
}

}  // namespace

int grade_command(const CommonOptions& c, const std::string& submission_arg, const std::string& out_dir) {
    fs::path submission = submission_arg.empty() ? c.grade.labs_root : fs::path(submission_arg);
    std::string name = submission_arg.empty() ? "labs" : submission_name(fs::absolute(submission).lexically_normal());
    if (name.empty()) name = "submission";
    fs::path out = fs::absolute(out_dir);
    fs::create_directories(out);
    ProgressAdapter progress(c.quiet);
    SubmissionResult result = grade_one(c.grade, submission, name, out, std::ref(progress));
    progress.finish();
    write_submission_reports(result, out);
    if (!c.quiet) {
        print_terminal_report(result, stdout);
        std::cout << "sandbox: " << result.sandbox << "\n";
        std::cout << "reports: " << (out / "report.html").string() << "\n";
    }
    return result.all_passed() ? 0 : 1;
}

int bless_command(const CommonOptions& c, bool check) {
    const GradeOptions& o = c.grade;
    std::vector<std::string> labs = select_labs(o);
    for (const std::string& lab : labs)
        if (!fs::is_directory(o.solutions_root / lab))
            throw InputError("bless needs the solutions: " + (o.solutions_root / lab).string() + " is missing");
    fs::path bin = build_solutions(o, labs);
    int differences = 0;
    for (const std::string& lab : labs) {
        LabManifest m = lab_manifest(o, lab);
        fs::path golden_dir = o.references_root / lab;
        fs::path render_dir = check ? o.work_root / "bless-check" / lab : golden_dir;
        std::error_code ec;
        if (check) fs::remove_all(render_dir, ec);
        fs::create_directories(render_dir);
        nlohmann::json old;
        if (fs::exists(golden_dir / "MANIFEST.json", ec)) {
            try {
                old = nlohmann::json::parse(read_file(golden_dir / "MANIFEST.json"));
            } catch (const std::exception&) {
                old = nlohmann::json::object();
            }
        }
        nlohmann::json manifest{{"lab", lab}, {"generated_by", "gfx-grade bless"}, {"cases", nlohmann::json::object()}};
        std::set<std::string> files;
        const bool partial = !o.case_patterns.empty();
        if (partial && old.contains("cases")) manifest["cases"] = old["cases"];
        for (const CaseSpec& spec : m.cases) {
            bool match = o.case_patterns.empty();
            for (const std::string& p : o.case_patterns) match = match || case_matches(spec.name, p);
            std::string file = spec.name + "." + spec.format;
            if (!spec.golden) {
                manifest["cases"].erase(spec.name);
                continue;  // too large to ship: graded live from the solution only
            }
            files.insert(file);
            if (!match) continue;
            double seconds = render_reference(o, bin / ("solution-" + lab), spec, render_dir / file);
            std::string hash = sha256_file(render_dir / file);
            ImageRgbF img = load_float_image(render_dir / file);
            // Keep the recorded time while the image is unchanged, so that a
            // re-bless changes no file when nothing changed.
            if (old.contains("cases") && old["cases"].contains(spec.name) &&
                old["cases"][spec.name].value("sha256", "") == hash)
                seconds = old["cases"][spec.name].value("seconds", seconds);
            manifest["cases"][spec.name] = {{"file", file}, {"sha256", hash}, {"width", img.width()},
                                            {"height", img.height()}, {"scene", spec.scene},
                                            {"params", spec.params}, {"hidden", spec.hidden},
                                            {"seconds", std::round(seconds * 1000) / 1000}};
            if (check) {
                std::string want = old.contains("cases") && old["cases"].contains(spec.name)
                                       ? old["cases"][spec.name].value("sha256", "") : "";
                std::string on_disk = fs::exists(golden_dir / file, ec) ? sha256_file(golden_dir / file) : "";
                if (want != hash || on_disk != hash) {
                    ++differences;
                    std::cout << fmt::format("differs: {}/{} (solution {}, manifest {}, file {})\n", lab, file,
                                             hash.substr(0, 12), want.empty() ? "none" : want.substr(0, 12),
                                             on_disk.empty() ? "missing" : on_disk.substr(0, 12));
                } else if (!c.quiet) {
                    std::cout << "same: " << lab << "/" << file << "\n";
                }
            } else if (!c.quiet) {
                std::cout << "blessed: " << (golden_dir / file).string() << "\n";
            }
        }
        if (check) continue;
        // Stale goldens: images of cases that no longer exist.
        if (!partial) {
            for (const auto& e : fs::directory_iterator(golden_dir)) {
                std::string f = e.path().filename().string();
                std::string ext = lower(e.path().extension().string());
                if ((ext == ".png" || ext == ".hdr" || ext == ".pfm") && !files.count(f)) {
                    fs::remove(e.path());
                    if (!c.quiet) std::cout << "removed stale: " << e.path().string() << "\n";
                }
            }
        }
        write_file_atomic(golden_dir / "MANIFEST.json", manifest.dump(2) + "\n");
    }
    if (check) std::cout << (differences ? fmt::format("{} golden image(s) differ from the solutions\n", differences)
                                         : std::string("the solutions reproduce every golden image\n"));
    return differences ? 1 : 0;
}

int batch_command(const CommonOptions& c, const std::string& dir_arg, const std::string& out_dir,
                  const std::string& shard_arg) {
    fs::path dir = fs::absolute(dir_arg);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir_arg + ": not a folder of submissions");
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir)) {
        std::string n = e.path().filename().string();
        if (n.empty() || n[0] == '.') continue;
        if (e.is_directory() || (e.is_regular_file() && is_archive(e.path()))) entries.push_back(e.path());
    }
    std::sort(entries.begin(), entries.end());
    if (!shard_arg.empty()) {
        auto [k, n] = parse_shard(shard_arg);
        std::vector<fs::path> mine;
        for (std::size_t i = 0; i < entries.size(); ++i)
            if (static_cast<int>(i % static_cast<std::size_t>(n)) == k - 1) mine.push_back(entries[i]);
        entries = std::move(mine);
    }
    std::set<std::string> names;
    for (const fs::path& p : entries)
        if (!names.insert(submission_name(p)).second)
            throw InputError(dir_arg + ": two submissions are both named " + submission_name(p));

    fs::path out = fs::absolute(out_dir);
    fs::create_directories(out);
    GradeOptions o = c.grade;
    // Submissions in parallel, each one's cases in order; the solutions are
    // built once up front so that workers never build them concurrently.
    int workers = std::max(1, o.jobs);
    o.jobs = 1;
    o.build_jobs = 1;
    std::vector<std::string> live;
    for (const std::string& lab : select_labs(o))
        if (have_solutions(o, lab)) live.push_back(lab);
    if (!live.empty()) build_solutions(o, live);

    std::vector<fs::path> todo;
    int resumed = 0;
    for (const fs::path& p : entries) {
        fs::path final_dir = out / submission_name(p);
        if (fs::exists(final_dir / "report.json", ec)) {
            ++resumed;
            continue;
        }
        todo.push_back(p);
    }
    std::unique_ptr<Progress> bar;
    if (!c.quiet) bar = std::make_unique<Progress>(todo.size(), stderr);
    std::atomic<std::size_t> next{0};
    std::atomic<int> done{0}, failed{0};
    std::mutex mutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < todo.size(); i = next++) {
            const fs::path& p = todo[i];
            std::string name = submission_name(p);
            if (bar) {
                std::lock_guard lock(mutex);
                bar->begin(name);
            }
            fs::path partial = out / (".partial-" + name);
            fs::path final_dir = out / name;
            std::error_code e2;
            fs::remove_all(partial, e2);
            fs::create_directories(partial);
            Verdict overall = Verdict::crashed;
            auto start = std::chrono::steady_clock::now();
            try {
                SubmissionResult r = grade_one(o, p, name, partial, {});
                overall = r.all_passed() ? Verdict::passed : Verdict::wrong;
                write_submission_reports(r, partial);
                // The folder appears whole or not at all: a kill before this
                // rename leaves only the .partial folder, redone on resume.
                fs::remove_all(final_dir, e2);
                fs::rename(partial, final_dir);
            } catch (const std::exception& ex) {
                ++failed;
                std::lock_guard lock(mutex);
                std::cerr << "gfx-grade: " << name << ": " << ex.what() << "\n";
            }
            std::lock_guard lock(mutex);
            ++done;
            if (bar) bar->end(name, overall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
    };
    std::vector<std::thread> threads;
    for (int i = 0; i < std::min<int>(workers, static_cast<int>(todo.size())); ++i) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    if (bar) bar->finish();

    std::vector<SubmissionResult> results;
    for (const fs::path& p : entries) {
        fs::path report = out / submission_name(p) / "report.json";
        if (fs::exists(report, ec)) results.push_back(read_json_report(report));
    }
    write_class_summary(results, out);
    if (!c.quiet)
        std::cout << fmt::format("graded {} submission(s) ({} resumed from an earlier run, {} failed); summary: {}\n",
                                 results.size(), resumed, failed.load(), (out / "class.html").string());
    return failed ? 1 : 0;
}

int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir) {
    fs::path out = fs::absolute(out_dir);
    fs::create_directories(out);
    std::error_code ec;
    std::map<std::string, fs::path> seen;
    for (const std::string& d : dirs) {
        if (!fs::is_directory(d, ec)) throw InputError(d + ": not a folder");
        for (const auto& e : fs::directory_iterator(d)) {
            std::string name = e.path().filename().string();
            if (!e.is_directory() || name[0] == '.' || !fs::exists(e.path() / "report.json", ec)) continue;
            if (seen.count(name) && fs::canonical(seen[name]) != fs::canonical(e.path()))
                throw InputError("submission " + name + " is in both " + seen[name].parent_path().string() + " and " + d);
            seen[name] = e.path();
        }
    }
    std::vector<SubmissionResult> results;
    for (const auto& [name, from] : seen) {
        fs::path to = out / name;
        if (fs::absolute(from).lexically_normal() != to.lexically_normal()) {
            fs::path tmp = out / (".merge-" + name);
            fs::remove_all(tmp, ec);
            fs::copy(from, tmp, fs::copy_options::recursive);
            fs::remove_all(to, ec);
            fs::rename(tmp, to);
        }
        results.push_back(read_json_report(to / "report.json"));
    }
    write_class_summary(results, out);
    std::cout << fmt::format("merged {} submission(s) into {}\n", results.size(), out.string());
    return 0;
}

namespace {

// lab.toml without its hidden [[case]] blocks, comments and order kept.
std::string strip_hidden_cases(const std::string& toml_text) {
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

}  // namespace

int release_command(const CommonOptions& c, const std::string& dest_arg, bool force) {
    const GradeOptions& o = c.grade;
    fs::path dest = fs::absolute(dest_arg).lexically_normal();
    std::error_code ec;
    if (fs::exists(dest, ec)) {
        if (!force) throw InputError(dest_arg + ": already exists (use --force to replace it)");
        fs::remove_all(dest);
    }
    if (dest.string().rfind(o.repo.string() + "/", 0) == 0 && dest.string().rfind((o.repo / "build").string(), 0) != 0)
        throw InputError(dest_arg + ": inside the repository; write the release elsewhere");
    std::vector<std::string> labs = select_labs(o);
    std::map<std::string, std::set<std::string>> hidden;  // lab -> hidden case names
    for (const std::string& lab : labs)
        for (const CaseSpec& cs : lab_manifest(o, lab).cases)
            if (cs.hidden) hidden[lab].insert(cs.name);

    fs::path staging = dest.parent_path() / ("." + dest.filename().string() + ".staging");
    fs::remove_all(staging, ec);
    int copied = 0;
    for (const fs::path& rel : repository_files(o.repo)) {
        auto it = rel.begin();
        std::string top = it->string();
        if (top == "solutions" || top == "build" || top == "grade-out") continue;
        fs::path src = o.repo / rel;
        if (!fs::is_regular_file(src, ec)) continue;
        fs::path to = staging / rel;
        std::string content;
        bool rewritten = false;
        // assets/reference/<lab>/<file>: leave out the hidden cases' goldens.
        if (top == "assets" && std::distance(rel.begin(), rel.end()) == 4 && std::next(it)->string() == "reference") {
            std::string lab = std::next(it, 2)->string();
            std::string file = rel.filename().string();
            std::string stem = file.substr(0, file.rfind('.'));
            if (hidden[lab].count(stem)) continue;
            if (file == "MANIFEST.json") {
                auto j = nlohmann::json::parse(read_file(src));
                for (const std::string& h : hidden[lab]) j["cases"].erase(h);
                content = j.dump(2) + "\n";
                rewritten = true;
            }
        }
        if (top == "labs" && rel.filename() == "lab.toml") {
            content = strip_hidden_cases(read_file(src));
            rewritten = true;
        }
        fs::create_directories(to.parent_path());
        if (rewritten) write_file_atomic(to, content);
        else fs::copy_file(src, to);
        fs::permissions(to, fs::status(src).permissions(), ec);
        ++copied;
    }
    // Check what we wrote: no solutions, no hidden case left anywhere.
    for (const std::string& lab : labs) {
        fs::path toml = staging / "labs" / lab / "lab.toml";
        if (!fs::exists(toml)) continue;
        for (const CaseSpec& cs : load_manifest(toml).cases)
            if (cs.hidden) throw std::runtime_error("release: hidden case " + cs.name + " survived in " + toml.string());
    }
    if (fs::exists(staging / "solutions")) throw std::runtime_error("release: solutions/ was copied");
    fs::rename(staging, dest);
    if (!c.quiet) {
        std::size_t n = 0;
        for (auto& [lab, names] : hidden) n += names.size();
        std::cout << fmt::format("released {} files to {} (solutions/ and {} hidden case(s) left out)\n", copied,
                                 dest.string(), n);
    }
    return 0;
}

}  // namespace gfx::grade
