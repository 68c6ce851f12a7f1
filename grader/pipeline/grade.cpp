#include "pipeline/grade.h"

#include <gfx/error.h>
#include <gfx/files.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <thread>  // hardware_concurrency

#include "report/files.h"
#include "pipeline/compiler_log.h"
#include "pipeline/build_script.h"
#include "pipeline/hash.h"
#include "pipeline/layout.h"
#include "pipeline/parallel_for.h"
#include "pipeline/sanitize.h"
#include "pipeline/snapshot.h"
#include "pipeline/work_lock.h"
#include "pipeline/source_tree.h"
#include "pipeline/stub_credit.h"
#include "sandbox/folder_usage.h"
#include "sandbox/process.h"
#include "sandbox/sandbox.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

// A student file larger than this is not source code.
constexpr std::uintmax_t max_student_file_bytes = 1 << 20;

std::string safe_name(const std::string& name) {
    std::string out;
    for (char c : name)
        out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
    if (out.empty() || out[0] == '.') out = "_" + out;
    return out.substr(0, 64);
}

std::string tail(const std::string& s, std::size_t n) {
    return s.size() <= n ? s : "..." + s.substr(s.size() - n);
}

// The compiler names a student file by its path in the snapshot
// (WORK/submissions/NAME/src/LAB/FILE, since the lab builds it in place); the
// student knows it by its path in the submission, `shown` + FILE:
// "labs/scanline/scanline.cpp:12:3: error: ...".
std::string with_student_file_names(std::string log, const fs::path& lab_snapshot, const std::string& shown) {
    const std::string prefix = lab_snapshot.string() + "/";
    for (std::size_t at = log.find(prefix); at != std::string::npos; at = log.find(prefix, at)) {
        log.replace(at, prefix.size(), shown);
        at += shown.size();
    }
    return log;
}

struct CaseTask {
    std::string lab;
    CaseSpec spec;
    fs::path student_binary;      // empty when the build failed
    fs::path reference_binary;    // empty: golden images
    std::size_t result_index;
};

}  // namespace

namespace {

std::string unsandboxed_description() {
    const std::string problem = isolation_problem();
    return "UNSANDBOXED (--unsandboxed): resource limits only, no isolation of files or network: the "
           "submission's code could read whatever the grader's user can, the solutions included, and reach "
           "the network" +
           (problem.empty() ? std::string("; bubblewrap works here but was not used") : "; " + problem);
}

}  // namespace

void require_isolation(const GradeOptions& o) {
    if (o.unsandboxed) return;
    const std::string problem = isolation_problem();
    if (problem.empty()) return;
    throw IsolationUnavailable(
        "refusing to grade: the sandbox cannot isolate a submission on this machine (" + problem +
        "); its code would run with resource limits alone, able to read the solutions and reach the network. "
        "`gfx-grade doctor` says what works here; fix bubblewrap, or pass --unsandboxed to grade without "
        "isolation (every report then says so)");
}

void resolve_defaults(GradeOptions& o) {
    if (o.repo.empty()) o.repo = GFX_SOURCE_DIR;
    o.repo = fs::absolute(o.repo).lexically_normal();
    if (o.labs_root.empty()) o.labs_root = o.repo / "labs";
    if (o.solutions_root.empty()) o.solutions_root = o.repo / "solutions";
    if (o.references_root.empty()) o.references_root = o.repo / "assets" / "reference";
    if (o.work_root.empty()) o.work_root = o.repo / "build" / "grade";
    o.labs_root = fs::absolute(o.labs_root).lexically_normal();
    o.solutions_root = fs::absolute(o.solutions_root).lexically_normal();
    o.references_root = fs::absolute(o.references_root).lexically_normal();
    o.work_root = fs::absolute(o.work_root).lexically_normal();
    if (o.jobs < 1) o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::vector<std::string> select_labs(const GradeOptions& o) {
    std::vector<std::string> all;
    std::error_code ec;
    if (!fs::is_directory(o.labs_root, ec)) throw InputError(o.labs_root.string() + ": no labs folder");
    for (const auto& entry : fs::directory_iterator(o.labs_root))
        if (entry.is_directory() && fs::exists(entry.path() / "lab.toml"))
            all.push_back(entry.path().filename().string());
    std::sort(all.begin(), all.end());
    if (o.labs.empty()) return all;
    for (const std::string& lab : o.labs)
        if (std::find(all.begin(), all.end(), lab) == all.end())
            throw InputError("--lab " + lab + ": no such lab in " + o.labs_root.string());
    return o.labs;
}

LabManifest lab_manifest(const GradeOptions& o, const std::string& lab) {
    LabManifest m = load_manifest(o.labs_root / lab / "lab.toml");
    if (m.lab != lab) throw InputError((o.labs_root / lab / "lab.toml").string() + ": lab = \"" + m.lab +
                                       "\" but the folder is " + lab);
    return m;
}

std::vector<CaseSpec> select_cases(const GradeOptions& o, const LabManifest& m) {
    std::vector<CaseSpec> out;
    for (const CaseSpec& c : m.cases) {
        if (c.hidden && !o.include_hidden) continue;
        bool match = o.case_patterns.empty();
        for (const std::string& p : o.case_patterns) match = match || case_matches(c.name, p);
        if (match) out.push_back(c);
    }
    return out;
}

bool have_solutions(const GradeOptions& o, const std::string& lab) {
    std::error_code ec;
    return o.live_references && fs::is_directory(o.solutions_root / lab, ec);
}

std::vector<std::string> case_arguments(const CaseSpec& spec) {
    std::vector<std::string> args{"--scene", spec.scene};
    if (spec.width > 0) args.insert(args.end(), {"--size", fmt::format("{}x{}", spec.width, spec.height)});
    for (const auto& [k, v] : spec.params) args.insert(args.end(), {"--param", k + "=" + v});
    return args;
}

bool builds_cuda(const GradeOptions& o) {
    if (o.cuda == "on") return true;
    if (o.cuda == "off") return false;
    std::error_code ec;
    return fs::exists("/dev/nvidiactl", ec);
}

namespace {

std::vector<std::string> configure_command(const GradeOptions& o, const fs::path& build_dir,
                                           const fs::path& submission_dir, bool solutions,
                                           const std::vector<std::string>& labs,
                                           const fs::path& prebuilt_framework = {},
                                           const fs::path& prebuilt_given = {}) {
    std::string lab_list;
    for (const std::string& l : labs) lab_list += (lab_list.empty() ? "" : ";") + l;
    return {"cmake", "-S", o.repo.string(), "-B", build_dir.string(), "-G", "Ninja",
            "-DCMAKE_BUILD_TYPE=Release", "-DGFX_BUILD_TESTS=OFF", "-DGFX_BUILD_GRADER=OFF",
            "-DGFX_LABS_ROOT=" + o.labs_root.string(),
            "-DGFX_SOLUTIONS_ROOT=" + (solutions ? o.solutions_root.string() : (build_dir / "no-solutions").string()),
            std::string("-DGFX_BUILD_SOLUTIONS=") + (solutions ? "ON" : "OFF"),
            "-DGFX_SUBMISSION_DIR=" + submission_dir.string(), "-DGFX_LABS=" + (lab_list.empty() ? "none" : lab_list),
            "-DGFX_PREBUILT_FRAMEWORK=" + prebuilt_framework.string(),
            "-DGFX_PREBUILT_GIVEN=" + prebuilt_given.string(),
            std::string("-DGFX_CUDA=") + (builds_cuda(o) ? "ON" : "OFF")};
}

// A configure of the framework's or the solutions' build (trusted code, the
// repository's own files) with the warning flags of the build that compiled
// this grader: -Werror where it had it (CI's preset ci), so that each compile
// command is the one that build ran and ccache has its object. A submission's
// build never gets -Werror.
std::vector<std::string> trusted_configure(std::vector<std::string> command) {
    if (GFX_GRADER_WERROR) command.push_back("-DGFX_WERROR=ON");
    return command;
}

std::mutex& build_mutex() {
    static std::mutex m;
    return m;
}

// The one-time builds (framework, solutions) are trusted and run before any
// case: on every core, whatever -j the cases or a batch's submissions use.
std::string one_time_build_jobs() {
    return std::to_string(std::max(2u, std::thread::hardware_concurrency()));
}

// Configures DIR with COMMAND unless its last configure was the same command:
// the build (ninja) re-runs CMake by itself when a CMake input changed, so
// configuring again would only repeat the checks.
ProcessResult configure_unless_done(const std::vector<std::string>& command, const fs::path& dir) {
    std::string text;
    for (const std::string& a : command) text += a + "\n";
    const fs::path stamp = dir / "gfx-grade-configure.txt";
    std::error_code ec;
    if (fs::exists(dir / "build.ninja", ec) && try_read_file(stamp) == text) return {0, false, ""};
    fs::remove(stamp, ec);
    ProcessResult conf = run_process(command, {}, 600);
    if (conf.exit_code == 0) write_file_atomic(stamp, text);
    return conf;
}

// The framework, compiled once per grader work folder from the grader's own
// copy; every submission links it, so a submission compiles only its lab.
fs::path prebuilt_framework(const GradeOptions& o) {
    std::lock_guard lock(build_mutex());
    static std::map<std::string, fs::path> built;
    auto it = built.find(o.work_root.string());
    if (it != built.end()) return it->second;
    fs::path dir = o.work_root / "framework";
    // Grader processes that share the work folder (ctest's grader tests, a
    // batch's shards on one machine) build it once, one after the other;
    // build_mutex does the same between the threads of one process.
    WorkFolderLock folder_lock(o.work_root / "framework.lock", "building the framework");
    // No labs (GFX_LABS=none): the same configure whichever labs are graded,
    // so that graders of other labs sharing the folder do not redo it.
    GradeOptions no_labs = o;
    no_labs.labs_root = o.repo / "labs";
    ProcessResult conf = configure_unless_done(trusted_configure(configure_command(no_labs, dir, no_labs.labs_root, false, {})), dir);
    if (conf.exit_code != 0) throw GraderFault("configuring the framework failed:\n" + tail(conf.output, 4000));
    ProcessResult b = run_process({"cmake", "--build", dir.string(), "-j", one_time_build_jobs(), "--target", "gfx_framework"}, {}, 1800);
    if (b.exit_code != 0) throw GraderFault("building the framework failed:\n" + tail(b.output, 4000));
    fs::path lib = dir / "framework" / "libgfx_framework.a";
    built[o.work_root.string()] = lib;
    return lib;
}

// What a submission's build sees (its code is untrusted: a student file can
// #include or .incbin any path it can see, so its compile and link commands run in
// the sandbox too): an allowlist of the source tree (source_tree.h), the
// prebuilt framework library and given code, its own snapshot and its own
// build folder, the only one it may write. Nothing else of the repository,
// the work folder or other submissions is there to see.
struct BuildInputs {
    fs::path tree;       // prebuilt_source_tree
    fs::path framework;  // the library's folder
    fs::path given;      // prebuilt_given's build folder
    fs::path snapshot;   // the submission's student files
    fs::path pch;        // the shared build's precompiled headers (pch/); may be empty
};

// The whole of a submission's build folder (RLIMIT_FSIZE bounds each file
// alone, and a lab's object and binary each take what the source makes them:
// a few lines of assembler write hundreds of MiB). A real build takes 1 to 20
// MiB, every lab of the course together; a sanitized lab's, a few times one.
constexpr std::size_t max_build_folder_bytes = std::size_t(256) << 20;

// A build step's outcome; over_folder_limit: stopped past
// max_build_folder_bytes, and what it wrote removed again.
struct BuildStepResult : ProcessResult {
    bool over_folder_limit = false;
};

std::string build_folder_message() {
    return fmt::format("stopped: the build wrote more than {} MiB into its build folder, the limit for a "
                       "submission's build (a lab's build takes a few MiB); what it wrote was removed",
                       max_build_folder_bytes >> 20);
}

// Runs a step of a submission's build in the sandbox.
BuildStepResult sandboxed_build_step(const GradeOptions& o, const std::vector<std::string>& argv,
                                     const fs::path& build_dir, const BuildInputs& in, double timeout) {
    SandboxSpec sb;
    sb.argv = argv;
    if (!sb.argv.empty() && sb.argv[0].find('/') == std::string::npos) sb.argv[0] = "/usr/bin/" + sb.argv[0];
    sb.output_dir = build_dir;
    sb.output_dir_tree = true;  // incremental: earlier runs' files are updated
    sb.read_only = {in.tree, in.snapshot, in.framework, in.given};
    std::error_code ec;
    if (!in.pch.empty() && fs::is_directory(in.pch, ec)) sb.read_only.push_back(in.pch);
    sb.env = {{"PATH", "/usr/local/cuda/bin:/usr/bin:/bin"}, {"HOME", build_dir.string()}, {"LANG", "C.UTF-8"},
              {"CCACHE_DISABLE", "1"}};
    sb.limits.cpu_seconds = timeout;
    sb.limits.wall_seconds = timeout;
    sb.limits.memory_bytes = std::size_t(8) << 30;
    sb.limits.max_processes = 256;
    sb.limits.max_output_file_bytes = std::size_t(1) << 30;
    sb.limits.max_output_dir_bytes = max_build_folder_bytes;
    sb.limits.max_captured_bytes = 64 << 10;
    sb.limits.tmp_bytes = std::size_t(512) << 20;
    apply_sandbox_defaults(o, sb);
    const FolderFiles before = folder_files(build_dir);
    SandboxResult r = run_sandboxed(sb);
    BuildStepResult out;
    out.timed_out = r.timed_out;
    out.exit_code = r.started && r.exited ? r.exit_code : -1;
    out.output = r.stdout_text + r.stderr_text + (r.started ? "" : r.error);
    if (r.output_dir_exceeded) {
        // Not kept on the grader's disk (a class of such builds would fill it).
        remove_files_written_since(build_dir, before);
        out.over_folder_limit = true;
        out.exit_code = -1;
        out.output = build_folder_message() + "\n" + out.output;
    }
    return out;
}

// The source tree of the submissions' builds and of the labs' given code
// (source_tree.h), written once per grader run and work folder from the
// grader's copy, with every lab of the labs root (one tree whichever labs a
// grading selects, so that a submission's build folder keeps its source).
// Its folder is named by its content, not by where the labs lie: a copy of the
// same labs (a release, a second checkout) finds the same tree, and the builds
// configured from it (prebuilt_given, shared_build) are reused, not redone.
struct PrebuiltTree {
    fs::path dir;
    std::string key;  // source_tree_key
};

PrebuiltTree prebuilt_source_tree(const GradeOptions& o) {
    GradeOptions all_labs = o;
    all_labs.labs.clear();
    const std::vector<std::string> labs = select_labs(all_labs);
    std::lock_guard lock(build_mutex());
    static std::map<std::string, PrebuiltTree> built;  // work folder + repository + labs root: once per run
    const std::string what = o.work_root.string() + "\n" + o.repo.string() + "\n" + o.labs_root.string();
    auto found = built.find(what);
    if (found != built.end()) return found->second;
    const SourceTree tree = read_source_tree(o.repo, o.labs_root, labs);
    const std::string key = source_tree_key(tree);
    const fs::path dir = o.work_root / "source" / key.substr(0, 12);
    WorkFolderLock folder_lock(dir.string() + ".lock", "writing the builds' source tree");
    write_source_tree(tree, dir);
    return built[what] = PrebuiltTree{dir, key};
}

// What else decides the objects of a build configured from that tree: the
// compiler CMake would pick (its flags are in the configure command, which
// configure_unless_done compares), once per run.
std::string compiler_identity() {
    static const std::string identity = [] {
        std::string id;
        for (const char* name : {"CXX", "CC", "CXXFLAGS", "CFLAGS", "LDFLAGS"}) {
            const char* value = std::getenv(name);
            id += std::string(name) + "=" + (value ? value : "") + "\n";
        }
        const char* cxx = std::getenv("CXX");
        ProcessResult version = run_process({cxx && *cxx ? cxx : "c++", "--version"}, {}, 60);
        return id + version.output.substr(0, version.output.find('\n'));
    }();
    return identity;
}

// The folder name of a build configured from the tree for `labs`.
std::string tree_build_name(const GradeOptions& o, const PrebuiltTree& tree, const std::vector<std::string>& labs) {
    std::string what = tree.key + "\n" + compiler_identity() + "\ncuda=" + (builds_cuda(o) ? "on" : "off");
    for (const std::string& l : labs) what += "\n" + l;
    return sha256_hex(what).substr(0, 12);
}

// The options of a build configured from the tree instead of the repository.
GradeOptions in_tree_options(const GradeOptions& o, const fs::path& tree) {
    GradeOptions in_tree = o;
    in_tree.repo = tree;
    in_tree.labs_root = tree / "labs";
    return in_tree;
}

// A build folder configured from another source tree (one made before the
// allowlist, from the repository itself) cannot be configured from this
// one: CMake refuses. Such a folder starts again.
void forget_other_source(const fs::path& build_dir, const fs::path& tree) {
    const std::string cache = try_read_file(build_dir / "CMakeCache.txt").value_or("");
    const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
    const std::size_t at = cache.find(key);
    if (at == std::string::npos) return;
    const std::size_t end = cache.find('\n', at);
    if (cache.substr(at + key.size(), end - at - key.size()) == tree.string()) return;
    std::error_code ec;
    fs::remove_all(build_dir, ec);
}

// The labs' given code, compiled once per content (prebuilt_source_tree) and
// lab selection from the grader's copy (trusted, like the framework): every
// submission's build and the solutions' link these objects and compile their
// student files alone. A lab whose student files include a header (julia.h)
// has no shared given code (cmake/gfx_lab.cmake) and compiles its own in each
// build. It holds every lab graded (buildable or not): one build of it serves
// every submission, whichever files they lack, and the solutions.
fs::path prebuilt_given(const GradeOptions& o) {
    std::vector<std::string> labs = select_labs(o);
    std::sort(labs.begin(), labs.end());
    fs::path framework = prebuilt_framework(o);
    const PrebuiltTree tree = prebuilt_source_tree(o);
    const fs::path dir = o.work_root / "given" / tree_build_name(o, tree, labs);
    std::lock_guard lock(build_mutex());
    static std::set<std::string> built;  // once per run
    if (built.count(dir.string())) return dir;
    WorkFolderLock folder_lock(dir.string() + ".lock", "building the labs' given code");
    forget_other_source(dir, tree.dir);
    fs::create_directories(dir);
    const GradeOptions in_tree = in_tree_options(o, tree.dir);
    ProcessResult conf =
        configure_unless_done(configure_command(in_tree, dir, in_tree.labs_root, false, labs, framework), dir);
    if (conf.exit_code != 0) throw GraderFault("configuring the labs' given code failed:\n" + tail(conf.output, 4000));
    ProcessResult b = run_process({"cmake", "--build", dir.string(), "-j", one_time_build_jobs(), "--target", "gfx-given"}, {}, 1800);
    if (b.exit_code != 0) throw GraderFault("building the labs' given code failed:\n" + tail(b.output, 4000));
    built.insert(dir.string());
    return dir;
}

// The submissions' shared build (pipeline/build_script.h): configured once
// per labs root and lab selection, like the given code, with copies of the
// labs' own student files (trusted) standing for a submission's; never built.
struct SharedBuild {
    fs::path src;    // the copies: src/<lab>/<file>
    fs::path build;  // the configured build folder
};

SharedBuild shared_build(const GradeOptions& o) {
    std::vector<std::string> labs = select_labs(o);
    std::sort(labs.begin(), labs.end());
    fs::path framework = prebuilt_framework(o);
    fs::path given = prebuilt_given(o);
    // Configured from the allowlisted source tree, so that the commands a
    // submission's build runs name the tree's files, never the repository's.
    const PrebuiltTree tree = prebuilt_source_tree(o);
    const fs::path dir = o.work_root / "shared-build" / tree_build_name(o, tree, labs);
    std::lock_guard lock(build_mutex());
    static std::set<std::string> configured;  // once per run
    SharedBuild shared{dir / "src", dir / "build"};
    if (configured.count(dir.string())) return shared;
    WorkFolderLock folder_lock(dir.string() + ".lock", "configuring the shared build folder");
    for (const std::string& lab : labs)
        for (const std::string& file : lab_manifest(o, lab).student_files)
            write_text_if_changed(shared.src / lab / file, read_file(o.labs_root / lab / file));
    const GradeOptions in_tree = in_tree_options(o, tree.dir);
    forget_other_source(shared.build, tree.dir);
    fs::create_directories(shared.build);
    std::vector<std::string> configure =
        configure_command(in_tree, shared.build, shared.src, false, labs, framework, given);
    configure.push_back("-DCMAKE_CXX_FLAGS=-D_GLIBCXX_ASSERTIONS");  // an index out of range aborts, named
    ProcessResult conf = configure_unless_done(configure, shared.build);
    if (conf.exit_code != 0) throw InputError("configuring the submissions' build failed:\n" + tail(conf.output, 4000));
    // Re-runs CMake where a lab's CMake files changed since that configure.
    ProcessResult regen = run_process({"ninja", "-C", shared.build.string(), "build.ninja"}, {}, 600);
    if (regen.exit_code != 0) throw InputError("configuring the submissions' build failed:\n" + tail(regen.output, 4000));
    configured.insert(dir.string());
    return shared;
}

// The commands that build lab-<lab> in the shared build, asked of ninja once
// per run and lab.
std::vector<std::string> shared_build_commands(const SharedBuild& shared, const std::string& lab) {
    std::lock_guard lock(build_mutex());
    static std::map<std::string, std::vector<std::string>> commands;
    std::string key = shared.build.string() + "\n" + lab;
    auto found = commands.find(key);
    if (found != commands.end()) return found->second;
    ProcessResult r = run_process({"ninja", "-C", shared.build.string(), "-t", "commands", "lab-" + lab}, {}, 120);
    if (r.exit_code != 0) throw InputError("listing the build commands of lab-" + lab + " failed:\n" + tail(r.output, 4000));
    return commands[key] = command_lines(r.output);
}

// The lab's precompiled given header (build_script.h), made once per shared
// build (trusted, outside the sandbox) from the header that the lab's first
// student file includes first, with that file's compile command; none where
// there is no such header or it does not precompile (the build reads the
// header then, as without).
PrecompiledHeader precompiled_header(const SharedBuild& shared, const fs::path& tree, const LabManifest& m,
                                     const std::vector<std::string>& commands) {
    const fs::path given = tree / "labs" / m.lab;
    std::string file, compile;
    for (const std::string& f : m.student_files) {
        const std::string source = " -c " + (shared.src / m.lab / f).string();
        for (const std::string& c : commands)
            if (c.size() >= source.size() && c.compare(c.size() - source.size(), source.size(), source) == 0) {
                file = f;
                compile = c;
            }
        if (!compile.empty()) break;
    }
    if (compile.empty()) return {};
    const std::string header = first_quoted_include(try_read_file(shared.src / m.lab / file).value_or(""));
    const auto& students = m.student_files;
    std::error_code ec;
    if (header.empty() || header.find('/') != std::string::npos || !fs::is_regular_file(given / header, ec) ||
        std::find(students.begin(), students.end(), header) != students.end())
        return {};
    const fs::path dir = shared.build.parent_path() / "pch" / m.lab;
    const std::string command = precompile_command(compile, given / header, dir / (header + ".gch"));
    std::lock_guard lock(build_mutex());
    static std::map<std::string, PrecompiledHeader> made;  // once per run
    auto found = made.find(dir.string());
    if (found != made.end()) return found->second;
    WorkFolderLock folder_lock(dir.string() + ".lock", "precompiling the lab's header");
    if (!update_precompiled_header(command, dir / (header + ".gch"), shared.build)) return made[dir.string()] = {};
    return made[dir.string()] = PrecompiledHeader{dir, given};
}

}  // namespace

fs::path build_solutions(const GradeOptions& o, const std::vector<std::string>& labs) {
    fs::path framework = prebuilt_framework(o);
    fs::path given = prebuilt_given(o);
    std::lock_guard lock(build_mutex());
    static std::set<std::string> built;  // work folder + labs: once per run
    // A build folder per labs, solutions and lab selection: graders that share
    // the work folder with others (the fixture lab's, the real labs') never
    // reconfigure one another's solutions, nor rebuild a binary in use.
    std::string what = o.labs_root.string() + "\n" + o.solutions_root.string();
    for (const std::string& l : labs) what += "\n" + l;
    fs::path dir = o.work_root / "solutions" / sha256_hex(what).substr(0, 12);
    std::string key = o.work_root.string() + "\n" + what;
    if (built.count(key)) return dir / "build" / "bin";
    WorkFolderLock folder_lock(dir.string() + ".lock", "building the solutions");
    fs::create_directories(dir);
    ProcessResult conf = configure_unless_done(
        trusted_configure(configure_command(o, dir / "build", o.labs_root, true, labs, framework, given)), dir / "build");
    if (conf.exit_code != 0) throw GraderFault("configuring the solutions failed:\n" + tail(conf.output, 4000));
    std::vector<std::string> build{"cmake", "--build", (dir / "build").string(), "-j", one_time_build_jobs(), "--target"};
    for (const std::string& lab : labs) build.push_back("solution-" + lab);
    ProcessResult b = run_process(build, {}, 1800);
    if (b.exit_code != 0) throw GraderFault("building the solutions failed:\n" + tail(b.output, 4000));
    built.insert(key);
    return dir / "build" / "bin";
}

fs::path build_stubs(const GradeOptions& o, const std::string& lab) {
    const SharedBuild shared = shared_build(o);
    std::lock_guard lock(build_mutex());
    static std::set<std::string> built;  // shared build + lab: once per run
    const fs::path binary = shared.build / "bin" / ("lab-" + lab);
    const std::string key = shared.build.string() + "\n" + lab;
    if (built.count(key)) return binary;
    // The shared build's own lock: no other grader reconfigures it meanwhile.
    WorkFolderLock folder_lock(shared.build.parent_path().string() + ".lock", "building the labs' stubs");
    ProcessResult b = run_process({"cmake", "--build", shared.build.string(), "-j", one_time_build_jobs(), "--target", "lab-" + lab}, {}, 1800);
    std::error_code ec;
    if (b.exit_code != 0 || !fs::exists(binary, ec))
        throw GraderFault("building the stubs of " + lab + " failed:\n" + tail(b.output, 4000));
    built.insert(key);
    return binary;
}

double render_reference(const GradeOptions& o, const fs::path& binary, const CaseSpec& spec, const fs::path& out_file) {
    // The solution runs in the same sandbox as the students' code, so that
    // the two run times in a report are measured alike.
    fs::create_directories(out_file.parent_path());
    fs::path run_dir = o.work_root / "runs" / unique_name("ref-");
    fs::create_directories(run_dir);
    fs::path produced = run_dir / ("reference" + out_file.extension().string());
    SandboxSpec sb = case_sandbox(spec, binary, run_dir, produced);
    sb.limits.cpu_seconds = std::max(60.0, spec.timeout_s * 3);
    sb.limits.wall_seconds = sb.limits.cpu_seconds * 2;
    sb.limits.memory_bytes = static_cast<std::size_t>(std::max(spec.memory_mb, 2048.0) * 1024 * 1024);
    sb.limits.max_output_file_bytes = std::size_t(1) << 30;
    if (o.unsandboxed) sb.mode = SandboxMode::rlimits_only;
    SandboxResult r = run_sandboxed(sb);
    std::error_code ec;
    if (!r.started || !r.exited || r.exit_code != 0 || !fs::exists(produced, ec)) {
        fs::remove_all(run_dir, ec);
        throw GraderFault(fmt::format("the solution of {} failed ({}): {}{}", spec.name,
                                     r.timed_out ? "timed out" : !r.exited ? "killed by a signal" : "exit " + std::to_string(r.exit_code),
                                     tail(r.stderr_text, 2000), r.error));
    }
    try {
        write_atomically(out_file, [&](const fs::path& tmp) {
            std::error_code copy_ec;
            fs::copy_file(produced, tmp, fs::copy_options::overwrite_existing, copy_ec);
            if (copy_ec) throw InputError(out_file.string() + ": cannot be written (" + copy_ec.message() + ")");
        });
    } catch (...) {
        fs::remove_all(run_dir, ec);
        throw;
    }
    fs::remove_all(run_dir, ec);
    return r.wall_seconds;
}

namespace {

SubmissionResult new_result(const GradeOptions& o, const fs::path& submission, const std::string& name) {
    SubmissionResult result;
    result.submission = name;
    result.source = fs::absolute(submission).lexically_normal().string();
    result.unsandboxed = o.unsandboxed;
    result.sandbox = o.unsandboxed ? unsandboxed_description() : sandbox_description();
    result.graded_at = utc_timestamp();
    return result;
}

// 1. Snapshot the student files, lab by lab, from where the layout found
//    them: one LabResult per lab (in the order of `labs`), failed where a file
//    is missing; returns the labs to build.
std::vector<std::string> snapshot_labs(const fs::path& submission, const SubmissionLayout& layout, const fs::path& snapshot,
                                       const std::vector<LabManifest>& manifests, SubmissionResult& result) {
    result.layout = layout.description;
    std::vector<std::string> buildable;
    for (const LabManifest& m : manifests) {
        LabResult lr;
        lr.lab = m.lab;
        lr.title = m.title;
        // From the submission's root: no component of the layout's prefix
        // (labs/, a wrapper folder) may be a link either.
        std::string problem = snapshot_student_files(submission, layout.prefix + m.lab, m.student_files,
                                                     snapshot / m.lab, max_student_file_bytes, lr.missing_file);
        if (!problem.empty()) {
            lr.build_ok = false;
            lr.build_log = problem;
        } else {
            buildable.push_back(m.lab);
        }
        result.labs.push_back(std::move(lr));
    }
    return buildable;
}

// 2. Build each lab on its own, so that a compile error in one lab leaves the
//    others graded: the shared build's commands for it, rewritten for this
//    snapshot (no configure of its own), in the sandbox.
void build_labs(const GradeOptions& o, const std::vector<std::string>& buildable, const fs::path& build_dir,
                const fs::path& snapshot, const SubmissionLayout& layout, const std::string& name,
                const ProgressFn& progress, SubmissionResult& result) {
    if (buildable.empty()) return;
    const fs::path bin_dir = build_dir / "bin";
    const fs::path framework = prebuilt_framework(o);
    const SharedBuild shared = shared_build(o);
    const BuildInputs in{prebuilt_source_tree(o).dir, framework.parent_path(), prebuilt_given(o), snapshot,
                         shared.build.parent_path() / "pch"};
    fs::create_directories(build_dir);
    int built = 0;
    for (LabResult& lr : result.labs) {
        if (std::find(buildable.begin(), buildable.end(), lr.lab) == buildable.end()) continue;
        if (progress) progress({name, "build", lr.lab, built, static_cast<int>(buildable.size()), {}, 0});
        std::error_code ec;
        fs::remove(bin_dir / ("lab-" + lr.lab), ec);  // never grade a stale binary
        const std::vector<std::string> commands = shared_build_commands(shared, lr.lab);
        const PrecompiledHeader pch = precompiled_header(shared, in.tree, lab_manifest(o, lr.lab), commands);
        const std::string script =
            submission_build_script(commands, shared.src, shared.build, snapshot, build_dir, pch);
        const auto start = std::chrono::steady_clock::now();
        BuildStepResult b = sandboxed_build_step(o, {"/bin/sh", "-c", script}, build_dir, in, 900);
        lr.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++built;
        if (b.exit_code != 0 || !fs::exists(bin_dir / ("lab-" + lr.lab), ec)) {
            lr.build_ok = false;
            lr.build_log = b.timed_out ? "the build took longer than 15 minutes"
                                       : tail(with_student_file_names(b.output, snapshot / lr.lab,
                                                                      layout.prefix + lr.lab + "/"),
                                              12000);
            lr.build_error = b.over_folder_limit ? build_folder_message() : first_compiler_error(lr.build_log);
        }
    }
}

// 4. The cases to run: a CaseResult in its lab for each (build_failed where
//    the lab did not build), and the task that fills it.
std::vector<CaseTask> case_tasks(const GradeOptions& o, const std::vector<LabManifest>& manifests,
                                 const std::vector<std::string>& live_labs, const fs::path& bin_dir,
                                 const fs::path& solution_bin, SubmissionResult& result) {
    std::vector<CaseTask> tasks;
    for (std::size_t i = 0; i < manifests.size(); ++i) {
        LabResult& lr = result.labs[i];
        const bool live = std::find(live_labs.begin(), live_labs.end(), lr.lab) != live_labs.end();
        for (const CaseSpec& spec : select_cases(o, manifests[i])) {
            if (!live && !spec.golden) continue;  // no golden image to compare with
            CaseResult cr;
            cr.lab = lr.lab;
            cr.name = spec.name;
            cr.scene = spec.scene;
            cr.description = spec.description;
            cr.hidden = spec.hidden;
            cr.stress = spec.stress;
            cr.max_points = spec.points;
            if (!lr.missing_file.empty()) {
                cr.verdict = Verdict::missing_file;
                cr.message = "missing file " + lr.missing_file;
            } else if (!lr.build_ok) {
                cr.verdict = Verdict::build_failed;
                cr.message = "the lab did not build (the compiler's first error is above)";
            }
            lr.cases.push_back(cr);
            tasks.push_back(CaseTask{lr.lab, spec, lr.build_ok ? bin_dir / ("lab-" + lr.lab) : fs::path(),
                                     live ? solution_bin / ("solution-" + lr.lab) : fs::path(), lr.cases.size() - 1});
        }
    }
    return tasks;
}

// 5. Run them, o.jobs at a time, reporting each case's start and end.
void run_cases(const GradeOptions& o, const std::vector<CaseTask>& tasks, const std::string& name,
               const fs::path& report_dir, const ProgressFn& progress, SubmissionResult& result) {
    if (progress) progress({name, "cases", "", 0, static_cast<int>(tasks.size()), {}, 0});
    std::atomic<int> done{0};
    std::mutex progress_mutex;
    parallel_for(tasks.size(), o.jobs, [&](std::size_t i) {
        const CaseTask& t = tasks[i];
        LabResult& lr = *std::find_if(result.labs.begin(), result.labs.end(),
                                      [&](const LabResult& l) { return l.lab == t.lab; });
        CaseResult& cr = lr.cases[t.result_index];
        if (progress) {
            std::lock_guard lock(progress_mutex);
            progress({name, "begin", t.spec.name, done, static_cast<int>(tasks.size()), {}, 0});
        }
        run_case(o, t.spec, t.student_binary, t.reference_binary, report_dir, cr);
        int d = ++done;
        if (progress) {
            std::lock_guard lock(progress_mutex);
            progress({name, "end", t.spec.name, d, static_cast<int>(tasks.size()), cr.verdict, cr.student_seconds});
        }
    });
}

}  // namespace

fs::path build_sanitized_lab(const GradeOptions& o, const std::string& lab, const fs::path& snapshot,
                             const fs::path& build_dir, std::string& log) {
    fs::create_directories(build_dir);
    // The same allowlist as the submission's own build (BuildInputs).
    const fs::path framework = prebuilt_framework(o);
    const BuildInputs in{prebuilt_source_tree(o).dir, framework.parent_path(), prebuilt_given(o), snapshot};
    GradeOptions in_tree = o;
    in_tree.repo = in.tree;
    in_tree.labs_root = in.tree / "labs";
    std::vector<std::string> configure =
        configure_command(in_tree, build_dir, snapshot, false, {lab}, framework, in.given);
    // Without _GLIBCXX_ASSERTIONS: ASan then names the bad access itself.
    configure.insert(configure.end(), {"-DGFX_SANITIZE=ON", "-DCMAKE_CXX_FLAGS=-g -O1"});
    BuildStepResult conf = sandboxed_build_step(o, configure, build_dir, in, 300);
    BuildStepResult b = conf.exit_code != 0 ? conf
                                          : sandboxed_build_step(o, {"cmake", "--build", build_dir.string(), "-j",
                                                                     std::to_string(o.build_jobs), "--target", "lab-" + lab},
                                                                 build_dir, in, 900);
    const fs::path binary = build_dir / "bin" / ("lab-" + lab);
    std::error_code ec;
    if (b.exit_code == 0 && fs::exists(binary, ec)) return binary;
    log = with_student_file_names(b.output, snapshot / lab, lab + "/");
    return {};
}

SubmissionResult grade_submission(const GradeOptions& o, const fs::path& submission, const std::string& name,
                                  const fs::path& report_dir, const ProgressFn& progress) {
    require_isolation(o);
    const auto start = std::chrono::steady_clock::now();
    SubmissionResult result = new_result(o, submission, name);
    std::vector<std::string> labs = select_labs(o);
    std::sort(labs.begin(), labs.end());
    fs::path work = o.work_root / "submissions" /
                    (safe_name(name) + "-" + sha256_hex(result.source).substr(0, 12));
    fs::path snapshot = work / "src";
    fs::path build_dir = work / "build";
    fs::create_directories(report_dir);

    std::vector<LabManifest> manifests;
    for (const std::string& lab : labs) manifests.push_back(lab_manifest(o, lab));
    const SubmissionLayout layout = detect_layout(submission, manifests);
    const std::vector<std::string> buildable = snapshot_labs(submission, layout, snapshot, manifests, result);
    build_labs(o, buildable, build_dir, snapshot, layout, name, progress, result);

    // 3. References: the solutions' binaries, built once per grader run.
    std::vector<std::string> live_labs;
    for (const std::string& lab : labs)
        if (have_solutions(o, lab)) live_labs.push_back(lab);
    fs::path solution_bin;
    if (!live_labs.empty()) solution_bin = build_solutions(o, live_labs);

    run_cases(o, case_tasks(o, manifests, live_labs, build_dir / "bin", solution_bin, result), name, report_dir,
              progress, result);
    // 6. Once every case is judged: a case that the labs' stubs pass counts
    //    only beside a passed case of its task that they fail (stub_credit.h).
    for (std::size_t i = 0; i < manifests.size(); ++i) credit_stub_cases(result.labs[i], manifests[i].cases);
    // 7. A crash explained: the lab rebuilt with the sanitizers, the case rerun.
    diagnose_crashes(o, manifests, layout, snapshot, work / "build-sanitized", result);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace gfx::grade
