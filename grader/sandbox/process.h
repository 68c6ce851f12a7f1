#pragma once
// Runs a trusted helper command (cmake, git) and waits for it: the grader's own
// tools, not student code. The same runner as the sandbox's (sandbox.h), in
// SandboxMode::none: the grader's environment and uid, $PATH searched for
// argv[0], no limits but the timeout, which kills the whole session.
#include <filesystem>
#include <string>
#include <vector>

namespace gfx::grade {

struct ProcessResult {
    int exit_code = -1;     // -1 when it could not start or was killed
    bool timed_out = false;
    std::string output;     // stdout and stderr together, cut to the last max_output bytes
};

ProcessResult run_process(const std::vector<std::string>& argv, const std::filesystem::path& cwd = {},
                          double timeout_seconds = 600, std::size_t max_output = 256 << 10);

}  // namespace gfx::grade
