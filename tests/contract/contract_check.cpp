// gfx-contract-check: the lab contract (docs/design.md, "The lab contract"),
// checked from the outside on one lab binary. tests/contract/contract.cmake
// runs it on every lab declared through gfx_add_lab:
//
//   gfx-contract-check list      BINARY   --list --json parses; scenes and cases agree
//   gfx-contract-check student   BINARY   each case exits 3 naming exactly its `todo`
//                                         (exit 0 where todo = [])
//   gfx-contract-check solution  BINARY   each case exits 0, names no stub, and its float
//                                         frame (.pfm) is finite and of the case's size
//   gfx-contract-check bad_input BINARY   unknown flags, scenes, cases, params, sizes and
//                                         formats exit 2 with one message and no output
//
// Options: --max-side N renders every case at most N pixels a side (the
// aspect kept), so that a lab's cases take seconds; --timeout S per process;
// --expect-fail REGEX inverts the verdict, for the fixtures that show each
// check can fail: exit 0 only if the check failed with a FAIL line that
// matches REGEX (ECMAScript). It prints `ok: ...` and exits 0, or `FAIL: ...`
// lines and exits 1; bad usage exits 2.
//
// Every run hides the GPUs (CUDA_VISIBLE_DEVICES empty): the contract is the
// CPU path's, which is what CI and the grader's machines run. A case's
// `needs` names the further stubs it needs, which the untouched lab reaches
// only once a `todo` stub is written (a stub returns before calling them) or
// on a GPU; they are not checked here.
// Lines on stderr other than `not implemented: X` must be informational
// (`note: ...`, `warning: ...`); any other line fails the case.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Options {
    std::string mode;
    std::string binary;
    int max_side = 0;        // 0: the cases' own sizes
    double timeout_s = 60.0;
    std::string expect_fail;  // empty: the check must pass
};

struct RunResult {
    int exit_code = -1;      // -1: killed by a signal or by the timeout
    std::string how;         // "exit 3", "signal 11", "timed out after 60 s"
    std::string out;
    std::vector<std::string> err_lines;
};

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) lines.push_back(line);
    return lines;
}

// Runs BINARY ARGS... with stdout and stderr in files of `dir`, the GPUs hidden.
RunResult run(const Options& o, const std::vector<std::string>& args, const fs::path& dir) {
    const fs::path out_path = dir / "stdout.txt", err_path = dir / "stderr.txt";
    std::vector<std::string> argv_text{o.binary};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);

    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0) _exit(126);
        dup2(out, 1);
        dup2(err, 2);
        setenv("CUDA_VISIBLE_DEVICES", "", 1);
        execv(argv[0], argv.data());
        _exit(127);
    }
    RunResult r;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
    int status = 0;
    for (;;) {
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            r.how = "timed out after " + std::to_string(static_cast<int>(o.timeout_s)) + " s";
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (r.how.empty()) {
        if (WIFEXITED(status)) {
            r.exit_code = WEXITSTATUS(status);
            r.how = "exit " + std::to_string(r.exit_code);
        } else {
            r.how = "signal " + std::to_string(WTERMSIG(status));
        }
    }
    r.out = read_file(out_path);
    r.err_lines = lines_of(read_file(err_path));
    fs::remove(out_path);
    fs::remove(err_path);
    return r;
}

// Every failure of this run, one line each naming the case or the flags.
std::vector<std::string> failure_lines;

class Report {
  public:
    void fail(const std::string& what) {
        std::cout << "FAIL: " << what << "\n";
        failure_lines.push_back(what);
        ++failures_;
    }
    int failures() const { return failures_; }

  private:
    int failures_ = 0;
};

std::string quoted_lines(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += (s.empty() ? "" : " | ") + l;
    return "[" + s + "]";
}

constexpr const char* stub_prefix = "not implemented: ";

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// The stubs a run named, and whether every other stderr line is informational.
std::set<std::string> stubs_named(const RunResult& r, std::vector<std::string>& other_lines) {
    std::set<std::string> stubs;
    for (const std::string& line : r.err_lines) {
        if (starts_with(line, stub_prefix)) stubs.insert(line.substr(std::strlen(stub_prefix)));
        else if (!starts_with(line, "note: ") && !starts_with(line, "warning: ")) other_lines.push_back(line);
    }
    return stubs;
}

std::string joined(const std::set<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return "{" + s + "}";
}

// A little-endian colour PFM (what LabApp writes for --out x.pfm): its size,
// and how many of its values are NaN or Inf (all exponent bits set).
struct PfmCheck {
    bool readable = false;
    std::string problem;
    int width = 0, height = 0;
    std::size_t non_finite = 0;
};

PfmCheck check_pfm(const fs::path& path) {
    PfmCheck c;
    const std::string data = read_file(path);
    std::istringstream head(data);
    std::string magic;
    double scale = 0;
    head >> magic >> c.width >> c.height >> scale;
    if (!head || magic != "PF" || c.width < 1 || c.height < 1) {
        c.problem = "not a colour PFM";
        return c;
    }
    head.get();  // the one whitespace byte after the scale
    const std::size_t body = static_cast<std::size_t>(head.tellg());
    const std::size_t values = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height) * 3;
    if (data.size() != body + values * 4) {
        c.problem = "PFM body of " + std::to_string(data.size() - body) + " bytes, expected " +
                    std::to_string(values * 4);
        return c;
    }
    const bool little = scale < 0;
    for (std::size_t i = 0; i < values; ++i) {
        const auto* b = reinterpret_cast<const unsigned char*>(data.data() + body + 4 * i);
        const std::uint32_t bits = little ? (b[0] | b[1] << 8 | b[2] << 16 | std::uint32_t(b[3]) << 24)
                                          : (b[3] | b[2] << 8 | b[1] << 16 | std::uint32_t(b[0]) << 24);
        if (((bits >> 23) & 0xFFu) == 0xFFu) ++c.non_finite;
    }
    c.readable = true;
    return c;
}

struct Listing {
    json j;
    bool ok = false;
};

Listing list_lab(const Options& o, const fs::path& dir, Report& report) {
    Listing l;
    RunResult r = run(o, {"--list", "--json"}, dir);
    if (r.exit_code != 0) {
        report.fail("--list --json: " + r.how + " " + quoted_lines(r.err_lines));
        return l;
    }
    try {
        l.j = json::parse(r.out);
    } catch (const json::exception& e) {
        report.fail(std::string("--list --json does not parse: ") + e.what());
        return l;
    }
    try {
        if (l.j.at("lab").get<std::string>().empty()) report.fail("--list --json: no lab name");
        if (l.j.at("scenes").empty()) report.fail("--list --json lists no scene");
        if (l.j.at("cases").empty()) report.fail("--list --json lists no case");
        for (const json& s : l.j.at("scenes")) {
            s.at("name").get<std::string>();
            s.at("params").get<std::vector<std::string>>();
        }
        for (const json& c : l.j.at("cases")) {
            c.at("name").get<std::string>();
            c.at("scene").get<std::string>();
            c.at("width").get<int>();
            c.at("height").get<int>();
            c.at("todo").get<std::vector<std::string>>();
            c.at("needs").get<std::vector<std::string>>();
            c.at("params").get<std::map<std::string, std::string>>();
        }
    } catch (const json::exception& e) {
        report.fail(std::string("--list --json: ") + e.what());
        return l;
    }
    l.ok = report.failures() == 0;
    return l;
}

const json* scene_of(const json& listing, const std::string& name) {
    for (const json& s : listing["scenes"])
        if (s["name"] == name) return &s;
    return nullptr;
}

// The size a case renders at: its own (or its scene's), scaled to fit
// --max-side; {0, 0} where its scene is not listed.
std::pair<int, int> render_size(const Options& o, const json& listing, const json& c) {
    int w = c["width"], h = c["height"];
    if (w == 0) {
        const json* s = scene_of(listing, c["scene"]);
        if (!s) return {0, 0};
        w = (*s)["width"];
        h = (*s)["height"];
    }
    if (o.max_side <= 0 || std::max(w, h) <= o.max_side) return {w, h};
    const double k = double(o.max_side) / std::max(w, h);
    return {std::max(1, int(std::lround(w * k))), std::max(1, int(std::lround(h * k)))};
}

// --case NAME --out OUT, and --size where the case is scaled down (else the
// frame's size shows that the case's own size was applied).
std::vector<std::string> case_args(const Options& o, const json& listing, const json& c, const fs::path& out) {
    std::vector<std::string> args{"--case", c["name"].get<std::string>(), "--out", out.string()};
    auto [w, h] = render_size(o, listing, c);
    const int own_w = c["width"], own_h = c["height"];
    if (w > 0 && (own_w == 0 || w != own_w || h != own_h)) {
        args.push_back("--size");
        args.push_back(std::to_string(w) + "x" + std::to_string(h));
    }
    return args;
}

int check_list(const Options& o, const fs::path& dir) {
    Report report;
    Listing l = list_lab(o, dir, report);
    if (!l.ok) return 1;
    std::set<std::string> scene_names, case_names;
    for (const json& s : l.j["scenes"])
        if (!scene_names.insert(s["name"]).second) report.fail("scene " + s["name"].get<std::string>() + " listed twice");
    for (const json& c : l.j["cases"]) {
        const std::string name = c["name"];
        if (!case_names.insert(name).second) report.fail("case " + name + " listed twice");
        const json* s = scene_of(l.j, c["scene"]);
        if (!s) {
            report.fail("case " + name + ": scene " + c["scene"].get<std::string>() + " is not listed");
            continue;
        }
        const auto declared = (*s)["params"].get<std::vector<std::string>>();
        for (const auto& [key, value] : c["params"].items())
            if (std::find(declared.begin(), declared.end(), key) == declared.end())
                report.fail("case " + name + ": param " + key + " is not declared by scene " +
                            (*s)["name"].get<std::string>());
        const auto todo = c["todo"].get<std::vector<std::string>>();
        for (const std::string& t : c["needs"].get<std::vector<std::string>>())
            if (std::find(todo.begin(), todo.end(), t) != todo.end())
                report.fail("case " + name + ": " + t + " is in both todo and needs");
    }
    // The plain listing and --help work too.
    RunResult text = run(o, {"--list"}, dir);
    if (text.exit_code != 0) report.fail("--list: " + text.how);
    RunResult help = run(o, {"--help"}, dir);
    if (help.exit_code != 0) report.fail("--help: " + help.how);
    for (const char* flag : {"--list", "--json", "--scene", "--case", "--out", "--size", "--param", "--window", "--time"})
        if (help.out.find(flag) == std::string::npos) report.fail(std::string("--help does not mention ") + flag);
    if (report.failures()) return 1;
    std::cout << "ok: " << scene_names.size() << " scenes, " << case_names.size() << " cases listed\n";
    return 0;
}

int check_student(const Options& o, const fs::path& dir) {
    Report report;
    Listing l = list_lab(o, dir, report);
    if (!l.ok) return 1;
    int n = 0;
    for (const json& c : l.j["cases"]) {
        const std::string name = c["name"];
        const fs::path out = dir / "student.png";
        RunResult r = run(o, case_args(o, l.j, c, out), dir);
        std::vector<std::string> other;
        const std::set<std::string> stubs = stubs_named(r, other);
        const auto todo_list = c["todo"].get<std::vector<std::string>>();
        const std::set<std::string> todo(todo_list.begin(), todo_list.end());
        const int expected = todo.empty() ? 0 : 3;
        if (r.exit_code != expected)
            report.fail(name + ": the student variant gave " + r.how + ", expected exit " + std::to_string(expected) +
                        " " + quoted_lines(r.err_lines));
        else if (stubs != todo)
            report.fail(name + ": named the stubs " + joined(stubs) + ", its todo lists " + joined(todo));
        else if (!other.empty())
            report.fail(name + ": stderr lines that are neither a stub nor a note: " + quoted_lines(other));
        else if (!fs::exists(out) || fs::file_size(out) == 0)
            report.fail(name + ": the student variant wrote no image");
        fs::remove(out);
        ++n;
    }
    if (report.failures()) return 1;
    std::cout << "ok: " << n << " cases on the stubs exit 3 naming exactly their todo (0 where it is empty)\n";
    return 0;
}

int check_solution(const Options& o, const fs::path& dir) {
    Report report;
    Listing l = list_lab(o, dir, report);
    if (!l.ok) return 1;
    int n = 0;
    bool first = true;
    for (const json& c : l.j["cases"]) {
        const std::string name = c["name"];
        // .pfm: a float frame is written as it is (an 8-bit frame converted).
        const fs::path out = dir / "solution.pfm";
        const std::vector<std::string> args = case_args(o, l.j, c, out);
        RunResult r = run(o, args, dir);
        std::vector<std::string> other;
        const std::set<std::string> stubs = stubs_named(r, other);
        ++n;
        if (!stubs.empty()) {
            report.fail(name + ": the solution reached the stubs " + joined(stubs) + " (" + r.how + ")");
            continue;
        }
        if (r.exit_code != 0) {
            report.fail(name + ": the solution gave " + r.how + " " + quoted_lines(r.err_lines));
            continue;
        }
        if (!other.empty()) report.fail(name + ": stderr lines that are not notes: " + quoted_lines(other));
        const PfmCheck pfm = check_pfm(out);
        auto [w, h] = render_size(o, l.j, c);
        if (!pfm.readable) report.fail(name + ": " + out.filename().string() + ": " + pfm.problem);
        else if (pfm.non_finite > 0)
            report.fail(name + ": " + std::to_string(pfm.non_finite) + " NaN or Inf values in the float frame");
        else if (w > 0 && (pfm.width != w || pfm.height != h))
            report.fail(name + ": a " + std::to_string(pfm.width) + "x" + std::to_string(pfm.height) +
                        " frame, expected " + std::to_string(w) + "x" + std::to_string(h));
        if (first) {
            // Deterministic: the same flags give the same bytes.
            const std::string bytes = read_file(out);
            RunResult again = run(o, args, dir);
            if (again.exit_code != 0 || read_file(out) != bytes)
                report.fail(name + ": two runs with the same flags wrote different frames");
            // --time prints one JSON line with the render time.
            std::vector<std::string> timed{"--case", name, "--time"};
            if (args.size() > 4) timed.insert(timed.end(), args.begin() + 4, args.end());
            RunResult t = run(o, timed, dir);
            try {
                const std::vector<std::string> lines = lines_of(t.out);
                const json line = json::parse(lines.empty() ? std::string("null") : lines.back());
                if (t.exit_code != 0 || !(line.at("render_ms").get<double>() >= 0) || line.at("scene") != c["scene"])
                    report.fail(name + ": --time gave " + t.how + " and " + t.out);
            } catch (const json::exception&) {
                report.fail(name + ": --time printed no JSON line: " + t.out);
            }
            first = false;
        }
        fs::remove(out);
    }
    // Every output went through a temporary file renamed into place.
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        report.fail("the solution's runs left " + e.path().filename().string() + " behind");
    if (report.failures()) return 1;
    std::cout << "ok: " << n << " solution cases exit 0 with finite float frames of their size\n";
    return 0;
}

// One bad command line: exit 2, one line on stderr that contains `names`,
// no output file left in `dir`.
void expect_bad_input(const Options& o, const fs::path& dir, Report& report, const std::vector<std::string>& args,
                      const std::string& names) {
    std::string shown;
    for (const std::string& a : args) shown += (shown.empty() ? "" : " ") + fs::path(a).filename().string();
    RunResult r = run(o, args, dir);
    if (r.exit_code != 2) report.fail(shown + ": " + r.how + ", expected exit 2 " + quoted_lines(r.err_lines));
    else if (r.err_lines.size() != 1) report.fail(shown + ": " + std::to_string(r.err_lines.size()) +
                                                  " lines on stderr, expected one message " + quoted_lines(r.err_lines));
    else if (r.err_lines[0].find(names) == std::string::npos)
        report.fail(shown + ": the message does not name " + names + ": " + r.err_lines[0]);
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        report.fail(shown + ": left " + e.path().filename().string() + " behind");
        fs::remove_all(e.path());
    }
}

int check_bad_input(const Options& o, const fs::path& dir) {
    Report report;
    Listing l = list_lab(o, dir, report);
    if (!l.ok) return 1;
    const std::string out = (dir / "out.png").string();
    const std::string first_scene = l.j["scenes"][0]["name"];
    int n = 0;
    auto bad = [&](const std::vector<std::string>& args, const std::string& names) {
        expect_bad_input(o, dir, report, args, names);
        ++n;
    };
    bad({"--no-such-flag"}, "--no-such-flag");
    bad({"--scene", "no_such_scene", "--out", out}, "no_such_scene");
    bad({"--case", l.j["lab"].get<std::string>() + ".no_such_case", "--out", out}, "no_such_case");
    for (const json& s : l.j["scenes"])
        bad({"--scene", s["name"], "--param", "no_such_param=1", "--out", out}, "no_such_param");
    const std::string first_case = l.j["cases"][0]["name"];
    bad({"--case", first_case, "--param", "no_such_param=1", "--out", out}, "no_such_param");
    bad({"--scene", first_scene, "--param", "novalue", "--out", out}, "novalue");
    // A malformed value of a numeric param that a case sets (so that its
    // scene reads it there): the first such case of the lab.
    for (const json& c : l.j["cases"]) {
        std::string key;
        for (const auto& [k, v] : c["params"].items()) {
            const std::string text = v.get<std::string>();
            char* end = nullptr;
            std::strtod(text.c_str(), &end);
            if (!text.empty() && *end == '\0') {
                key = k;
                break;
            }
        }
        if (key.empty()) continue;
        bad({"--case", c["name"].get<std::string>(), "--param", key + "=not_a_number", "--out", out}, key);
        break;
    }
    for (const char* size : {"0x5", "5", "100000x2", "axb", "-3x4", "5x"})
        bad({"--scene", first_scene, "--size", size, "--out", out}, size);
    bad({"--scene", first_scene, "--size", "8x8", "--out", (dir / "out.bmp").string()}, "out.bmp");
    bad({"--scene", first_scene, "--size", "8x8", "--out", (dir / "missing-dir" / "out.png").string()}, "missing-dir");
    bad({"--scene", first_scene}, "--out");
    if (report.failures()) return 1;
    std::cout << "ok: " << n << " bad command lines exit 2 with one message and no output\n";
    return 0;
}

int usage(const std::string& why) {
    std::cerr << "error: " << why
              << " (usage: gfx-contract-check list|student|solution|bad_input BINARY [--max-side N] "
                 "[--timeout S] [--expect-fail REGEX])\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--max-side" || a == "--timeout") && i + 1 < argc) {
            char* end = nullptr;
            const double v = std::strtod(argv[++i], &end);
            if (*end != '\0' || !(v > 0) || v > 1e6) return usage(a + " " + argv[i] + ": expected a positive number");
            if (a == "--max-side") o.max_side = static_cast<int>(v);
            else o.timeout_s = v;
        } else if (a == "--expect-fail" && i + 1 < argc) {
            o.expect_fail = argv[++i];
        } else if (starts_with(a, "--")) {
            return usage("unknown flag " + a);
        } else {
            positional.push_back(a);
        }
    }
    if (positional.size() != 2) return usage("expected a check and a binary");
    try {
        std::regex check_syntax(o.expect_fail);
    } catch (const std::regex_error& e) {
        return usage("--expect-fail " + o.expect_fail + ": " + e.what());
    }
    o.mode = positional[0];
    o.binary = fs::absolute(positional[1]).string();
    if (access(o.binary.c_str(), X_OK) != 0) return usage(o.binary + ": not an executable");
    int (*check)(const Options&, const fs::path&) = nullptr;
    if (o.mode == "list") check = check_list;
    else if (o.mode == "student") check = check_student;
    else if (o.mode == "solution") check = check_solution;
    else if (o.mode == "bad_input") check = check_bad_input;
    else return usage("unknown check " + o.mode);

    // A folder of its own for the outputs: the bad-input check looks for
    // anything left behind in it.
    std::string pattern = (fs::temp_directory_path() / "gfx-contract-XXXXXX").string();
    if (!mkdtemp(pattern.data())) return usage(std::string("mkdtemp: ") + std::strerror(errno));
    const fs::path dir = pattern;
    int rc = 1;
    try {
        rc = check(o, dir);
    } catch (const std::exception& e) {
        std::cout << "FAIL: " << e.what() << "\n";
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
    if (o.expect_fail.empty()) return rc;
    const std::regex wanted(o.expect_fail);
    const bool caught = std::any_of(failure_lines.begin(), failure_lines.end(),
                                    [&](const std::string& line) { return std::regex_search(line, wanted); });
    if (rc != 0 && caught) {
        std::cout << "ok: the fault was reported (" << o.expect_fail << ")\n";
        return 0;
    }
    std::cout << "UNCAUGHT: " << o.mode << " " << (rc == 0 ? "passed" : "failed otherwise")
              << ", expected a failure matching " << o.expect_fail << "\n";
    return 1;
}
