#pragma once
// Runs one untrusted process (a student's lab binary on one case) with limits,
// under bubblewrap where it can run, with resource limits alone where not.
//
// Under bubblewrap the process sees /usr (and the /bin, /lib*, /sbin links),
// of /etc only what compilers and programs need (system_files.h), a fresh
// /dev and /proc, a private /tmp of bounded size, the folders in
// `read_only` and `output_dir`, and nothing else: no network, no other
// processes, no solutions or other submissions unless a caller binds them.
// When the grader runs as root, the process also runs as an unprivileged uid of
// its own, so that file permissions and RLIMIT_NPROC apply to it.
// Memory and processes of the whole tree are bounded by a cgroup where one can
// be made (v2, else v1), and by RLIMIT_AS / RLIMIT_NPROC per process.
// CPU: each run in a CPU cgroup of its own where the controller is there,
// every run weighted alike, so that runs share the machine as runs and not as
// processes; and the CPU limit counts the whole tree (the cgroup's usage, or
// /proc where no cgroup counts it), so that a run of many busy processes, each
// in its own session, neither outlasts its limit nor starves its neighbours.
// GFX_SANDBOX=rlimits in the environment forces the rlimits-only mode. The
// grader does not grade a submission in that mode unless told to
// (--unsandboxed, require_isolation in pipeline/grade.h).
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gfx::grade {

struct SandboxLimits {
    // Of the whole tree (see above; polled every 100 ms), and per process by
    // RLIMIT_CPU (whole seconds, rounded up).
    double cpu_seconds = 20;
    double wall_seconds = 30;
    // Address space per process, and the whole tree's memory where a cgroup
    // can be made; 0: none.
    std::size_t memory_bytes = std::size_t(2) << 30;
    // Tasks, threads included (cgroup pids.max, RLIMIT_NPROC count them all).
    int max_processes = 64;
    std::size_t max_output_file_bytes = std::size_t(256) << 20;  // RLIMIT_FSIZE
    // The whole output folder's disk (every file in it together; 0: no
    // limit): polled every 20 ms, the run stopped past it, and checked once
    // more at the end. Between two polls RLIMIT_FSIZE bounds each file.
    std::size_t max_output_dir_bytes = 0;
    // Of stdout and of stderr, each; the rest is read and dropped.
    std::size_t max_captured_bytes = 64 << 10;
    std::size_t tmp_bytes = std::size_t(64) << 20;  // size of the private /tmp (bubblewrap only)
};

// none: the grader's own tools (cmake, git; process.h) through the same
// runner, with nothing of the sandbox: no bubblewrap, cgroup, rlimits or uid
// change; only the wall limit, the capture and the kill of the whole session.
enum class SandboxMode { bubblewrap, rlimits_only, none };

// How a run's CPU is bounded (see above). automatic: the cgroup where one
// counts, else /proc; proc_only: /proc, even where a cgroup could (a test of
// that fallback); off: RLIMIT_CPU per process alone (the control of the
// fair-sharing test: what was there before).
enum class CpuIsolation { automatic, proc_only, off };

struct SandboxSpec {
    std::vector<std::string> argv;     // argv[0] is an absolute path
    std::filesystem::path output_dir;  // fresh, the only writable folder (created if missing)
    std::vector<std::filesystem::path> read_only;  // folders (or files) visible read-only, at their own paths
    std::vector<std::filesystem::path> hidden;  // masked by an empty tmpfs (e.g. inside read_only)
    std::map<std::string, std::string> env;  // the whole environment (plus PWD, the output folder)
    SandboxLimits limits;
    // Bind /dev/nvidia* (when present) and /sys, for a case that asks for the
    // GPU. Such a run has no address-space limit (RLIMIT_AS): the CUDA driver
    // reserves far more virtual memory than any limit here (cudaGetDeviceCount
    // fails under one), so only the cgroup's memory limit bounds it.
    bool allow_gpu = false;
    // No address-space limit either, the cgroup's memory limit alone: for a
    // program built with AddressSanitizer, whose shadow memory is a reserve
    // of terabytes that it never touches.
    bool no_address_limit = false;
    std::optional<SandboxMode> mode;  // force a mode; default: sandbox_mode()
    CpuIsolation cpu_isolation = CpuIsolation::automatic;
    // Hand the whole output_dir tree (not just the folder) to the run's uid:
    // for a build folder that earlier runs wrote and this one updates.
    bool output_dir_tree = false;
    bool stderr_to_stdout = false;  // one stream, in the order written (stdout_text)
    bool keep_output_tail = false;  // capture the last max_captured_bytes, not the first
};

struct SandboxResult {
    bool started = false;  // false: could not even start (message in error)
    int exit_code = -1;    // valid when exited
    bool exited = false;   // ended by exit(); otherwise by a signal
    int signal = 0;
    bool timed_out = false;           // wall or CPU limit
    bool tree_cpu_exceeded = false;   // stopped at the whole tree's CPU limit (a kind of timed_out)
    bool memory_exceeded = false;     // best effort: allocation failures are often plain crashes
    bool file_size_exceeded = false;  // SIGXFSZ: a file reached max_output_file_bytes
    bool output_dir_exceeded = false; // the output folder took more than max_output_dir_bytes
    bool process_limit_hit = false;   // a fork failed on the cgroup's pids.max (where known)
    double wall_seconds = 0;
    double cpu_seconds = 0;  // of the whole tree, where measured (else of the reaped processes)
    std::size_t peak_rss_bytes = 0;  // of the largest single process
    std::string stdout_text;         // truncated to max_captured_bytes
    std::string stderr_text;
    bool output_truncated = false;
    SandboxMode mode = SandboxMode::rlimits_only;
    std::string enforced;  // what bounded this run: "bubblewrap, cgroup v1 memory+pids, uid ..."
    std::string error;
};

// Which mode this machine supports (probed once: runs `bwrap ... true`).
SandboxMode sandbox_mode();
// A one-line description for reports ("bubblewrap: no network, ..." or why not).
std::string sandbox_description();

SandboxResult run_sandboxed(const SandboxSpec& spec);

// Why bubblewrap cannot isolate a run here ("bwrap not found ...", "bwrap
// cannot run here: ..."), or "" where it can.
std::string isolation_problem();

// What the sandbox enforces on this machine, one item a line, for `gfx-grade
// doctor`: bubblewrap, user namespaces, file and network isolation, cgroups,
// rlimits, the run's uid.
struct EnforcementItem {
    std::string what;
    bool enforced = false;
    std::string detail;
};
std::vector<EnforcementItem> sandbox_enforcement();

}  // namespace gfx::grade
