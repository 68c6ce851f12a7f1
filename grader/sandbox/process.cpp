#include "sandbox/process.h"

#include <unistd.h>

#include <cstdlib>
#include <map>
#include <string_view>

#include "sandbox/sandbox.h"

extern char** environ;

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

// execvp's search: a name with a slash as it is (made absolute), else the
// first executable of that name in $PATH; "" when there is none.
std::string find_in_path(const std::string& name) {
    if (name.find('/') != std::string::npos) return fs::absolute(name).string();
    const char* path = std::getenv("PATH");
    std::string_view dirs = path && *path ? path : "/usr/local/bin:/usr/bin:/bin";
    for (std::size_t start = 0; start <= dirs.size();) {
        std::size_t end = std::min(dirs.find(':', start), dirs.size());
        fs::path candidate = fs::path(dirs.substr(start, end - start).empty() ? "." : std::string(dirs.substr(start, end - start))) / name;
        if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate))
            return fs::absolute(candidate).string();
        start = end + 1;
    }
    return "";
}

std::map<std::string, std::string> own_environment() {
    std::map<std::string, std::string> env;
    for (char** e = environ; e && *e; ++e) {
        std::string_view entry = *e;
        std::size_t eq = entry.find('=');
        if (eq != std::string_view::npos) env.emplace(entry.substr(0, eq), entry.substr(eq + 1));
    }
    return env;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const fs::path& cwd, double timeout_seconds,
                          std::size_t max_output) {
    ProcessResult result;
    if (argv.empty()) return result;
    // The sandbox's runner with nothing of the sandbox: the grader's own
    // environment, uid and limits, in its own session so that a timeout
    // kills everything it started.
    SandboxSpec spec;
    spec.mode = SandboxMode::none;
    spec.argv = argv;
    spec.argv[0] = find_in_path(argv[0]);
    if (spec.argv[0].empty()) {
        result.exit_code = 127;
        result.output = "cannot run " + argv[0] + ": not found in PATH\n";
        return result;
    }
    spec.output_dir = cwd.empty() ? fs::current_path() : cwd;
    spec.env = own_environment();
    spec.limits.wall_seconds = timeout_seconds;
    spec.limits.max_captured_bytes = max_output;
    spec.stderr_to_stdout = true;
    spec.keep_output_tail = true;
    SandboxResult r = run_sandboxed(spec);
    if (!r.started) {
        result.output = r.error;
        return result;
    }
    result.timed_out = r.timed_out;
    result.output = std::move(r.stdout_text);
    if (r.exited && !r.timed_out) result.exit_code = r.exit_code;
    return result;
}

}  // namespace gfx::grade
