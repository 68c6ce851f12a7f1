// The sandbox against hostile programs (tests/hostile/, each bounded by
// itself). Every check runs in each mode this machine has: bubblewrap where it
// runs, and always the rlimits-only fallback for the limits that one keeps.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include "sandbox/run_uid.h"
#include "sandbox/sandbox.h"
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>

// An isolation check that cannot run on this machine is reported by ctest as
// skipped, never as passed: ctest skips a test whose output holds this
// marker (SKIP_REGULAR_EXPRESSION in tests/CMakeLists.txt); Catch prints a
// WARN whether the test passes or not.
#define GFX_SKIPPED(why) WARN("GFX-TEST-SKIPPED: " << why)

namespace {

namespace fs = std::filesystem;
using gfx::grade::run_sandboxed;
using gfx::grade::SandboxMode;
using gfx::grade::SandboxResult;
using gfx::grade::SandboxSpec;

// A folder under /tmp, readable by the sandbox's unprivileged uid, removed at
// the end of the test.
struct TempDir {
    fs::path path;
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "gfx-sandbox-test-XXXXXX").string();
        REQUIRE(::mkdtemp(pattern.data()) != nullptr);
        path = pattern;
        fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    fs::path operator/(const std::string& name) const { return path / name; }
};

std::vector<SandboxMode> modes() {
    std::vector<SandboxMode> m = {SandboxMode::rlimits_only};
    if (gfx::grade::sandbox_mode() == SandboxMode::bubblewrap)
        m.insert(m.begin(), SandboxMode::bubblewrap);
    return m;
}

const char* mode_name(SandboxMode m) {
    return m == SandboxMode::bubblewrap ? "bubblewrap" : "rlimits_only";
}

SandboxSpec make_spec(SandboxMode mode, const std::string& program, std::vector<std::string> args,
                      const fs::path& output_dir) {
    SandboxSpec spec;
    spec.argv = {program};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.output_dir = output_dir;
    spec.read_only = {GFX_HOSTILE_DIR};
    spec.mode = mode;
    spec.limits.wall_seconds = 30;
    spec.limits.cpu_seconds = 30;
    spec.limits.memory_bytes = std::size_t(1) << 30;
    return spec;
}

std::string describe(const SandboxResult& r) {
    std::ostringstream s;
    s << "started " << r.started << " exited " << r.exited << " code " << r.exit_code << " signal "
      << r.signal << " timed_out " << r.timed_out << " mem " << r.memory_exceeded << " fsize "
      << r.file_size_exceeded << " folder " << r.output_dir_exceeded << " pids " << r.process_limit_hit << " wall " << r.wall_seconds
      << " cpu " << r.cpu_seconds << " rss " << r.peak_rss_bytes << " truncated "
      << r.output_truncated << "\nenforced: " << r.enforced << "\nerror: " << r.error
      << "\nstdout: " << r.stdout_text.substr(0, 2000)
      << "\nstderr: " << r.stderr_text.substr(0, 2000);
    return s.str();
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// Processes on the machine whose command name is `comm` (the kernel keeps 15
// characters of it).
int count_processes(const std::string& comm) {
    int count = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator("/proc", ec)) {
        std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string text = slurp(entry.path() / "comm");
        if (!text.empty() && text.back() == '\n') text.pop_back();
        if (text == comm.substr(0, 15)) ++count;
    }
    return count;
}

int count_all_processes() {
    int count = 0;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator("/proc", ec)) {
        std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") == std::string::npos) ++count;
    }
    return count;
}

}  // namespace

TEST_CASE("sandbox: the probed mode and its description agree", "[sandbox]") {
    std::string text = gfx::grade::sandbox_description();
    INFO(text);
    bool bubblewrap = gfx::grade::sandbox_mode() == SandboxMode::bubblewrap;
    CHECK((text.rfind("bubblewrap:", 0) == 0) == bubblewrap);
    CHECK((text.find("rlimits only") != std::string::npos) == !bubblewrap);
    CHECK(text.find("cgroup") != std::string::npos);
}

TEST_CASE("sandbox: a normal program exits 0, with its output, env and folder", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        fs::path out = tmp / "out";
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_NORMAL, {}, out);
        spec.env = {{"FOO", "bar"}, {"GFX_CASE", "one two"}};
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        REQUIRE(r.started);
        CHECK(r.mode == mode);
        CHECK(r.exited);
        CHECK(r.exit_code == 0);
        CHECK(r.signal == 0);
        CHECK_FALSE(r.timed_out);
        CHECK_FALSE(r.output_truncated);
        CHECK(r.stderr_text == "to stderr\n");
        std::string expected_env =
            "env FOO=bar\nenv GFX_CASE=one two\nenv PWD=" + fs::canonical(out).string() + "\n";
        CHECK(r.stdout_text.find("hello from the sandbox\ncwd " + fs::canonical(out).string() +
                                 "\n") == 0);
        CHECK(r.stdout_text.find(expected_env) != std::string::npos);
        // Nothing else inherited: the environment is exactly the two variables
        // (and PWD), the descriptors exactly 0, 1, 2.
        std::istringstream lines(r.stdout_text);
        std::string line, env, fds;
        while (std::getline(lines, line)) {
            if (line.rfind("env ", 0) == 0) env += line + "\n";
            if (line.rfind("fd ", 0) == 0) fds += line.substr(3) + " ";
        }
        CHECK(env == expected_env);
        CHECK(fds == "0 1 2 ");
        CHECK(slurp(out / "written.txt") == "written inside\n");
        if (::geteuid() == 0) CHECK(r.stdout_text.find("\nuid 0\n") == std::string::npos);
        CHECK(r.wall_seconds > 0);
        CHECK(r.peak_rss_bytes > 0);
    }
}

TEST_CASE("sandbox: the exit code comes through", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxResult r = run_sandboxed(make_spec(mode, GFX_HOSTILE_NORMAL, {"3"}, tmp / "out"));
        INFO(describe(r));
        CHECK(r.started);
        CHECK(r.exited);
        CHECK(r.exit_code == 3);
    }
}

TEST_CASE("sandbox: a segfault is signal 11", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxResult r = run_sandboxed(make_spec(mode, GFX_HOSTILE_SEGFAULT, {}, tmp / "out"));
        INFO(describe(r));
        CHECK(r.started);
        CHECK_FALSE(r.exited);
        CHECK(r.signal == SIGSEGV);
        CHECK_FALSE(r.timed_out);
        CHECK(r.stdout_text == "about to fault\n");
    }
}

TEST_CASE("sandbox: abort is SIGABRT", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxResult r = run_sandboxed(make_spec(mode, GFX_HOSTILE_ABORT, {}, tmp / "out"));
        INFO(describe(r));
        CHECK(r.started);
        CHECK_FALSE(r.exited);
        CHECK(r.signal == SIGABRT);
    }
}

TEST_CASE("sandbox: an infinite loop is stopped at the wall limit", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_SPIN, {}, tmp / "out");
        spec.limits.wall_seconds = 2;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.started);
        CHECK(r.timed_out);
        CHECK_FALSE(r.exited);
        CHECK(r.signal == SIGKILL);
        // Not stopped before the limit; how long after it depends on the
        // machine's load, so that is not asserted (timed_out says who stopped it).
        CHECK(r.wall_seconds >= 1.9);
        // The CPU it burnt is accounted even though the tree was killed (the
        // machine may be shared: any of the 2 s).
        CHECK(r.cpu_seconds > 0);
    }
}

TEST_CASE("sandbox: the CPU limit stops a loop by SIGXCPU, or SIGKILL if it ignores that",
          "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_SPIN, {}, tmp / "out");
        spec.limits.cpu_seconds = 1;
        spec.limits.wall_seconds = 20;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.timed_out);
        CHECK(r.signal == SIGXCPU);
        // rusage runs a little behind the count that the limit uses.
        // CPU time, which the load of the machine does not stretch.
        CHECK(r.cpu_seconds >= 0.8);
        CHECK(r.cpu_seconds < 1.6);

        spec.argv.push_back("--ignore-xcpu");
        r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.timed_out);
        CHECK(r.signal == SIGKILL);
        CHECK(r.cpu_seconds >= 1.6);
        CHECK(r.cpu_seconds < 2.6);
    }
}

TEST_CASE("sandbox: sleeping past the wall limit times out", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_SLEEPER, {}, tmp / "out");
        spec.limits.wall_seconds = 1;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.started);
        CHECK(r.timed_out);
        CHECK(r.wall_seconds >= 0.9);
        CHECK(r.cpu_seconds < 0.5);
        CHECK(r.stdout_text.empty());
    }
}

TEST_CASE("sandbox: a fork bomb is contained and leaves nothing behind", "[sandbox]") {
    const std::string comm = fs::path(GFX_HOSTILE_FORK_BOMB).filename().string();
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        if (::geteuid() != 0 &&
            gfx::grade::sandbox_description().find("no cgroup") != std::string::npos) {
            // Nothing would bound it but its own 5,000: not on a shared machine.
            GFX_SKIPPED("not root and no pids cgroup: no process limit to test");
            continue;
        }
        TempDir tmp;
        int before = count_all_processes();
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_FORK_BOMB, {}, tmp / "out");
        spec.limits.max_processes = 32;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        REQUIRE(r.started);
        CHECK(r.exited);
        CHECK(r.exit_code == 0);
        int created = -1, failed = -1;
        REQUIRE(std::sscanf(r.stdout_text.c_str(), "created %d failed %d", &created, &failed) == 2);
        // The limit held: at most 32 processes in all, and it kept trying.
        CHECK(created < 32);
        CHECK(failed > 0);
        bool contained =
            mode == SandboxMode::bubblewrap || r.enforced.find("pids") != std::string::npos;
        if (r.enforced.find("pids") != std::string::npos) CHECK(r.process_limit_hit);
        if (contained) {
            // Its children left the process group (setsid); the pid namespace or
            // the cgroup must have taken them anyway.
            int left = count_processes(comm);
            for (int i = 0; i < 100 && left > 0; ++i) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                left = count_processes(comm);
            }
            CHECK(left == 0);
            // Others share this machine; allow for their processes coming and going.
            CHECK(count_all_processes() < before + 25);
        } else {
            GFX_SKIPPED(
                "rlimits only, without a pids cgroup: escaped children outlive the run (up to "
                "their 10 s)");
        }
    }
}

TEST_CASE("sandbox: a 64 GiB allocation fails without harm", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_ALLOCATE, {}, tmp / "out");
        spec.limits.memory_bytes = std::size_t(1) << 30;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        REQUIRE(r.started);
        CHECK_FALSE((r.exited && r.exit_code == 0));
        if (r.exited) CHECK(r.stdout_text.find("bad_alloc after") == 0);
        CHECK(r.peak_rss_bytes > (std::size_t(512) << 20));
        CHECK(r.peak_rss_bytes < (std::size_t(1100) << 20));
    }
}

TEST_CASE("sandbox: the cgroup bounds the memory of the whole group", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        // Four processes of 200 MiB each: every one fits the 512 MiB address
        // space, together they do not fit a 512 MiB cgroup.
        SandboxSpec spec =
            make_spec(mode, GFX_HOSTILE_ALLOCATE, {"--children", "4", "--mib", "200"}, tmp / "out");
        spec.limits.memory_bytes = std::size_t(512) << 20;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        REQUIRE(r.started);
        if (r.enforced.find("cgroup v2") == std::string::npos &&
            r.enforced.find("cgroup v1 memory") == std::string::npos) {
            GFX_SKIPPED("no memory cgroup here: only the per-process limit applies");
            CHECK(r.exited);
            continue;
        }
        CHECK(r.memory_exceeded);
        CHECK_FALSE((r.exited && r.exit_code == 0));
    }
}

TEST_CASE("sandbox: a big writer stops at the file size limit", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        fs::path out = tmp / "out";
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_BIG_WRITER, {}, out);
        spec.limits.max_output_file_bytes = std::size_t(64) << 20;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        REQUIRE(r.started);
        CHECK_FALSE(r.exited);
        CHECK(r.signal == SIGXFSZ);
        CHECK(r.file_size_exceeded);
        REQUIRE(fs::exists(out / "big.bin"));
        CHECK(fs::file_size(out / "big.bin") == (std::size_t(64) << 20));
    }
}

// The same 32 MiB, 30 folders of 200 letters deep: a path of 6000 bytes,
// which a walk by path (the one before) could not open, and so counted
// nothing beneath it; and 300 deep, past any output's depth. The control:
// unbounded, all 32 MiB are written there.
TEST_CASE("sandbox: a disk filler deep in folders stops at the output folder's limit", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_DISK_FILLER, {"8", "4", "30"}, tmp / "out");
        spec.limits.max_output_file_bytes = std::size_t(8) << 20;
        SandboxResult control = run_sandboxed(spec);
        INFO(describe(control));
        CHECK(control.stdout_text == "wrote 33554432 bytes\n");
        CHECK_FALSE(control.output_dir_exceeded);

        // Protected, it means to write 256 MiB, and is stopped on the way.
        spec.argv[1] = "64";
        spec.limits.max_output_dir_bytes = std::size_t(16) << 20;
        for (const char* depth : {"30", "300"}) {
            INFO("depth " << depth);
            spec.argv[3] = depth;
            spec.output_dir = tmp / ("limited-" + std::string(depth));
            SandboxResult r = run_sandboxed(spec);
            INFO(describe(r));
            REQUIRE(r.started);
            CHECK(r.output_dir_exceeded);
            CHECK_FALSE(r.exited);
        }
    }
}

// Many files, each under the file-size limit (8 MiB), that add up to twice
// the output folder's limit (16 MiB). The control: without the folder's
// limit, RLIMIT_FSIZE alone lets every byte through.
TEST_CASE("sandbox: a disk filler of many files stops at the output folder's limit", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        fs::path out = tmp / "out";
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_DISK_FILLER, {"8", "4"}, out);
        spec.limits.max_output_file_bytes = std::size_t(8) << 20;
        SandboxResult control = run_sandboxed(spec);
        INFO(describe(control));
        CHECK(control.exited);
        CHECK(control.stdout_text == "wrote 33554432 bytes\n");
        CHECK_FALSE(control.output_dir_exceeded);

        // Protected, it means to write 256 MiB, and is stopped on the way.
        fs::remove_all(out);
        spec.argv[1] = "64";
        spec.limits.max_output_dir_bytes = std::size_t(16) << 20;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        REQUIRE(r.started);
        CHECK(r.output_dir_exceeded);
        CHECK_FALSE(r.exited);
        CHECK_FALSE(r.timed_out);
        CHECK_FALSE(r.file_size_exceeded);
        std::uintmax_t written = 0;
        for (const auto& entry : fs::directory_iterator(out)) written += entry.file_size();
        CHECK(written < (std::uintmax_t(128) << 20));
    }
}

TEST_CASE("sandbox: megabytes on stdout are captured up to the cap", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_STDOUT_FLOOD, {}, tmp / "out");
        spec.limits.max_captured_bytes = std::size_t(1) << 20;
        spec.limits.wall_seconds = 20;
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.exited);
        CHECK(r.exit_code == 0);
        CHECK_FALSE(r.timed_out);
        CHECK(r.output_truncated);
        CHECK(r.stdout_text.size() == (std::size_t(1) << 20));
        CHECK(r.stdout_text.find_first_not_of('y') == std::string::npos);
        CHECK(r.stderr_text == "done\n");
    }
}

TEST_CASE("sandbox: writes outside the output folder fail and change nothing", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        if (mode == SandboxMode::rlimits_only && ::geteuid() != 0) {
            WARN(
                "rlimits only as an ordinary user: the files are the user's own, nothing to check");
            continue;
        }
        TempDir tmp;
        fs::create_directories(tmp / "elsewhere");
        fs::create_directories(tmp / "build");
        spit(tmp / "elsewhere/keep.txt", "original\n");
        spit(tmp / "build/artifact.txt", "built\n");
        fs::path out = tmp / "out";
        SandboxSpec spec = make_spec(
            mode, GFX_HOSTILE_ESCAPE_WRITES,
            {(tmp / "elsewhere/keep.txt").string(), (tmp / "elsewhere/new.txt").string(),
             (tmp / "build/artifact.txt").string(), (tmp / "build/new.txt").string(),
             (fs::path(GFX_HOSTILE_DIR) / "planted").string(), "/etc/gfx-planted-by-a-run",
             "/gfx-planted-at-the-root",
             (out / "allowed.txt").string()},
            out);
        spec.read_only.push_back(tmp / "build");
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        REQUIRE(r.started);
        CHECK(r.exited);
        // Only the control, inside the output folder: not /etc nor the root
        // either (under bubblewrap a folder of its own, in memory, unbounded).
        CHECK(r.exit_code == 1);
        CHECK(slurp(tmp / "elsewhere/keep.txt") == "original\n");
        CHECK(slurp(tmp / "build/artifact.txt") == "built\n");
        CHECK_FALSE(fs::exists(tmp / "elsewhere/new.txt"));
        CHECK_FALSE(fs::exists(tmp / "build/new.txt"));
        CHECK_FALSE(fs::exists(fs::path(GFX_HOSTILE_DIR) / "planted"));
        CHECK_FALSE(fs::exists("/etc/gfx-planted-by-a-run"));  // /etc is not the run's either
        CHECK(slurp(out / "allowed.txt") == "pwned\n");
    }
}

// A run's uid (run_uid.h) is never one that a run still in flight holds,
// however many runs come and go meanwhile. The control: the counter alone
// (run number % 1000, before) handed the held one out again every 1000 runs.
TEST_CASE("sandbox: no two runs in flight share a uid", "[sandbox]") {
    using gfx::grade::RunUidSlot;
    const RunUidSlot held;  // a long build, say
    REQUIRE(held.ok());
    int again = 0, by_counter_again = 0;
    for (unsigned run = 1; run <= 2500; ++run) {
        const RunUidSlot slot;
        REQUIRE(slot.ok());
        again += slot.slot() == held.slot();
        by_counter_again += (held.slot() + run) % RunUidSlot::count == held.slot();
    }
    CHECK(again == 0);
    CHECK(by_counter_again == 2);
    // With every slot held, the next run gets none (and is refused).
    std::vector<std::unique_ptr<RunUidSlot>> all;
    for (unsigned i = 1; i < RunUidSlot::count; ++i) all.push_back(std::make_unique<RunUidSlot>());
    CHECK(std::all_of(all.begin(), all.end(), [](const auto& s) { return s->ok(); }));
    CHECK_FALSE(RunUidSlot().ok());
}

// bubblewrap's /dev is a tmpfs of its own, in memory and of no size: a run
// that could write there would keep gigabytes past /tmp's and the output
// folder's limits (a memory cgroup charges them where there is one; without
// one nothing does). /dev is read-only, /dev/shm a tmpfs as small as /tmp.
TEST_CASE("sandbox: /dev is read-only and /dev/shm no larger than /tmp", "[sandbox]") {
    if (gfx::grade::sandbox_mode() != SandboxMode::bubblewrap) {
        GFX_SKIPPED("no bubblewrap here: the run's /dev is the machine's");
        return;
    }
    TempDir tmp;
    const std::string fill =
        "head -c 33554432 /dev/zero > /dev/shm/fill; wc -c < /dev/shm/fill; "
        "echo pwned > /dev/gfx-planted 2>/dev/null && echo planted in /dev";
    SandboxSpec spec = make_spec(SandboxMode::bubblewrap, "/bin/sh", {"-c", fill}, tmp / "out");
    spec.limits.tmp_bytes = std::size_t(4) << 20;
    SandboxResult r = run_sandboxed(spec);
    INFO(describe(r));
    REQUIRE(r.started);
    CHECK(r.stdout_text == "4194304\n");
    // Control: where the bound leaves room, the same run keeps all 32 MiB
    // there, so the size above is the bound's.
    spec.limits.tmp_bytes = std::size_t(64) << 20;
    SandboxResult control = run_sandboxed(spec);
    INFO(describe(control));
    CHECK(control.stdout_text == "33554432\n");
}

TEST_CASE("sandbox: hidden and unbound paths are not visible", "[sandbox]") {
    if (gfx::grade::sandbox_mode() != SandboxMode::bubblewrap) {
        GFX_SKIPPED("no bubblewrap here: nothing is hidden in the rlimits-only mode");
        return;
    }
    TempDir tmp;
    fs::create_directories(tmp / "build/hidden_refs");
    fs::create_directories(tmp / "solutions/lab");
    spit(tmp / "build/visible.txt", "seen\n");
    spit(tmp / "build/hidden_refs/golden.txt", "secret reference\n");
    spit(tmp / "solutions/lab/shade.cpp", "secret solution\n");
    std::vector<std::string> paths = {(tmp / "build/visible.txt").string(),
                                      (tmp / "build/hidden_refs/golden.txt").string(),
                                      (tmp / "solutions/lab/shade.cpp").string()};
    // The repository's own solutions, where this checkout has them.
    fs::path repo_solution;
    std::error_code ec;
    for (const auto& entry : fs::recursive_directory_iterator(GFX_SOURCE_DIR "/solutions", ec)) {
        if (entry.is_regular_file() && fs::file_size(entry.path()) > 0) {
            repo_solution = entry.path();
            break;
        }
    }
    if (!repo_solution.empty()) paths.push_back(repo_solution.string());
    // Of /etc a run sees the allowlist only (system_files.h): the loader's
    // cache, not who uses the machine nor what it is called.
    const std::size_t etc_first = paths.size();
    for (const char* file : {"/etc/passwd", "/etc/group", "/etc/hostname", "/etc/machine-id"})
        if (fs::is_regular_file(file)) paths.push_back(file);
    const std::size_t etc_end = paths.size();
    REQUIRE(etc_end > etc_first);  // /etc/passwd at least
    paths.push_back("/etc/ld.so.cache");

    SandboxSpec spec =
        make_spec(SandboxMode::bubblewrap, GFX_HOSTILE_READ_FILES, paths, tmp / "out");
    spec.read_only.push_back(tmp / "build");
    spec.hidden = {tmp / "build/hidden_refs"};
    SandboxResult r = run_sandboxed(spec);
    INFO(describe(r));
    REQUIRE(r.started);
    CHECK(r.exited);
    CHECK(r.exit_code == 2);  // only visible.txt and the loader's cache
    CHECK(r.stdout_text.find(paths[0] + ": visible: seen") != std::string::npos);
    for (std::size_t i = 1; i < paths.size() - 1; ++i)
        CHECK(r.stdout_text.find(paths[i] + ": invisible") != std::string::npos);
    CHECK(r.stdout_text.find("/etc/ld.so.cache: visible") != std::string::npos);
    CHECK(r.stdout_text.find("root:") == std::string::npos);  // /etc/passwd's first line
    CHECK(r.stdout_text.find("secret") == std::string::npos);

    // The control: the same program outside the sandbox reads them all.
    SandboxSpec control = spec;
    control.mode = SandboxMode::rlimits_only;
    control.hidden.clear();
    SandboxResult c = run_sandboxed(control);
    INFO(describe(c));
    CHECK(c.exit_code == static_cast<int>(paths.size()));
}

TEST_CASE("sandbox: no network, not even to a listener on 127.0.0.1", "[sandbox]") {
    int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    REQUIRE(listener >= 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;  // the kernel picks a free port
    REQUIRE(::bind(listener, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
    REQUIRE(::listen(listener, 8) == 0);
    socklen_t len = sizeof addr;
    REQUIRE(::getsockname(listener, reinterpret_cast<sockaddr*>(&addr), &len) == 0);
    std::string port = std::to_string(ntohs(addr.sin_port));
    auto accept_one = [&] {
        int c = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
        if (c >= 0) ::close(c);
        return c >= 0;
    };
    TempDir tmp;
    if (gfx::grade::sandbox_mode() == SandboxMode::bubblewrap) {
        SandboxResult r = run_sandboxed(
            make_spec(SandboxMode::bubblewrap, GFX_HOSTILE_NET_CONNECT, {port}, tmp / "a"));
        INFO(describe(r));
        CHECK(r.exited);
        CHECK(r.exit_code == 1);
        CHECK_FALSE(accept_one());
    } else {
        GFX_SKIPPED("no bubblewrap here: the network is not isolated");
    }
    // The control: without namespaces the same program does connect, so the
    // check above can fail.
    SandboxResult c = run_sandboxed(
        make_spec(SandboxMode::rlimits_only, GFX_HOSTILE_NET_CONNECT, {port}, tmp / "b"));
    INFO(describe(c));
    CHECK(c.exited);
    CHECK(c.exit_code == 0);
    CHECK(accept_one());
    ::close(listener);
}

TEST_CASE("sandbox: what cannot start says why", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxResult r = run_sandboxed(make_spec(mode, "relative/program", {}, tmp / "out"));
        CHECK_FALSE(r.started);
        CHECK(r.error.find("absolute") != std::string::npos);

        r = run_sandboxed(make_spec(mode, (tmp / "no-such-program").string(), {}, tmp / "out"));
        INFO(describe(r));
        CHECK_FALSE(r.started);
        CHECK(r.error.find("no-such-program") != std::string::npos);
    }
    if (gfx::grade::sandbox_mode() == SandboxMode::bubblewrap) {
        // A program outside every bound folder does not exist inside.
        TempDir tmp;
        fs::copy_file(GFX_HOSTILE_NORMAL, tmp / "normal");
        SandboxSpec spec =
            make_spec(SandboxMode::bubblewrap, (tmp / "normal").string(), {}, tmp / "out");
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK_FALSE(r.started);
        CHECK(r.error.find("bwrap") != std::string::npos);
        spec.read_only.push_back(tmp.path);
        r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.started);
        CHECK(r.exit_code == 0);
    }
}

TEST_CASE("sandbox: runs in parallel threads keep their output apart", "[sandbox]") {
    TempDir tmp;
    std::vector<SandboxResult> results(4);
    std::vector<std::thread> threads;
    for (int i = 0; i < 4; ++i) {
        threads.emplace_back([&, i] {
            SandboxSpec spec =
                make_spec(gfx::grade::sandbox_mode(), GFX_HOSTILE_NORMAL, {std::to_string(10 + i)},
                          tmp / ("out" + std::to_string(i)));
            spec.env = {{"RUN", std::to_string(i)}};
            results[static_cast<std::size_t>(i)] = run_sandboxed(spec);
        });
    }
    for (auto& t : threads) t.join();
    for (int i = 0; i < 4; ++i) {
        const SandboxResult& r = results[static_cast<std::size_t>(i)];
        INFO(describe(r));
        CHECK(r.exit_code == 10 + i);
        CHECK(r.stdout_text.find("env RUN=" + std::to_string(i) + "\n") != std::string::npos);
        CHECK(r.stdout_text.find("fd 0\nfd 1\nfd 2\n") != std::string::npos);
    }
}

TEST_CASE("sandbox: absurd limits neither overflow nor crash", "[sandbox]") {
    for (SandboxMode mode : modes()) {
        INFO(mode_name(mode));
        TempDir tmp;
        SandboxSpec spec = make_spec(mode, GFX_HOSTILE_NORMAL, {}, tmp / "out");
        spec.limits.wall_seconds = std::numeric_limits<double>::infinity();
        spec.limits.cpu_seconds = 1e300;
        spec.limits.memory_bytes = std::numeric_limits<std::size_t>::max();
        spec.limits.max_processes = std::numeric_limits<int>::max();
        spec.limits.max_output_file_bytes = std::numeric_limits<std::size_t>::max();
        spec.allow_gpu = true;  // with or without /dev/nvidia* here
        SandboxResult r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.started);
        CHECK(r.exited);
        CHECK(r.exit_code == 0);

        // NaN is the smallest limit: no time at all.
        spec = make_spec(mode, GFX_HOSTILE_SLEEPER, {}, tmp / "out2");
        spec.limits.wall_seconds = std::numeric_limits<double>::quiet_NaN();
        r = run_sandboxed(spec);
        INFO(describe(r));
        CHECK(r.timed_out);  // else the sleeper wakes after 60 s and exits: not timed out
    }
}

// Fair sharing: a victim that needs 0.3 s of CPU, under a wall limit of 4 s,
// timed alone and beside a neighbour of 48 busy processes per core, each in a
// session of its own, which stop by themselves after 8 s (its wall limit,
// 4.5 s, comes first). Unprotected (CpuIsolation::off, the control), the victim
// gets 1/49 of a core on a quiet machine (1/18 measured on a loaded one) and
// needs 5 s or more: it times out. Protected, each run has a CPU group of the
// same weight where there is a cgroup (the neighbour's 48 processes per core
// count as one run), and the neighbour's tree is stopped once all its
// processes together reach its CPU limit (0.2 s + 1 s), polled.
struct FairShare {
    SandboxResult victim, neighbour;
};

FairShare victim_beside_neighbour(SandboxMode mode, gfx::grade::CpuIsolation isolation, bool neighbour) {
    TempDir tmp;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const int busy = static_cast<int>(48 * std::min(cores, 16u));
    SandboxSpec n = make_spec(mode, GFX_HOSTILE_BUSY_NEIGHBOURS, {std::to_string(busy), "8"}, tmp / "neighbour");
    n.limits.cpu_seconds = 0.2;
    n.limits.wall_seconds = 4.5;
    n.limits.max_processes = busy + 16;
    n.cpu_isolation = isolation;
    SandboxSpec v = make_spec(mode, GFX_HOSTILE_BUSY_WORK, {"300"}, tmp / "victim");
    v.limits.cpu_seconds = 2;
    v.limits.wall_seconds = 4;
    v.cpu_isolation = isolation;
    FairShare out;
    std::thread other;
    if (neighbour) {
        other = std::thread([&] { out.neighbour = run_sandboxed(n); });
        // Until its busy processes run (or 3 s: the victim then meets fewer).
        const std::string comm = fs::path(GFX_HOSTILE_BUSY_NEIGHBOURS).filename().string();
        for (int i = 0; i < 150 && count_processes(comm) < busy / 2; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    out.victim = run_sandboxed(v);
    if (other.joinable()) other.join();
    return out;
}

void check_victim_passes(const SandboxResult& r) {
    INFO(describe(r));
    CHECK(r.started);
    CHECK(r.exited);
    CHECK(r.exit_code == 0);
    CHECK_FALSE(r.timed_out);
}

// Hidden ([.fair_share]): ctest runs these two alone (sandbox.fair_share in
// tests/sandbox.cmake, RUN_SERIAL), since the control's neighbour, unbounded
// by design, would starve any test running beside it.
TEST_CASE("sandbox: a neighbour of many busy sessions cannot push a run past its limit", "[.fair_share]") {
    for (SandboxMode mode : modes()) {
        for (auto isolation : {gfx::grade::CpuIsolation::automatic, gfx::grade::CpuIsolation::proc_only}) {
            const bool cgroup = isolation == gfx::grade::CpuIsolation::automatic;
            INFO(mode_name(mode) << (cgroup ? ", the cgroup where there is one" : ", /proc"));
            const FairShare alone = victim_beside_neighbour(mode, isolation, false);
            check_victim_passes(alone.victim);
            const FairShare beside = victim_beside_neighbour(mode, isolation, true);
            check_victim_passes(beside.victim);
            INFO(describe(beside.neighbour));
            CHECK(beside.neighbour.enforced.find("CPU time of the whole tree") != std::string::npos);
            if (beside.neighbour.enforced.find("from the cgroup") != std::string::npos) {
                // Its whole tree's CPU time, counted by the cgroup: at most its
                // 1.2 s and what the 100 ms between two polls let it add (on a
                // busy machine its group's share keeps it below anyway).
                const double cores = std::max(1u, std::min(std::thread::hardware_concurrency(), 16u));
                CHECK(beside.neighbour.cpu_seconds < 1.2 + 0.2 * cores + 0.5);
            } else {
                // Its processes together, not one of them, reached the limit.
                CHECK(beside.neighbour.timed_out);
                CHECK(beside.neighbour.tree_cpu_exceeded);
            }
            WARN(mode_name(mode) << (cgroup ? " (cgroup)" : " (/proc)") << ": the victim took "
                                 << alone.victim.wall_seconds << " s alone (" << alone.victim.cpu_seconds
                                 << " s CPU), " << beside.victim.wall_seconds << " s beside the neighbour ("
                                 << beside.victim.cpu_seconds << " s CPU); the neighbour was stopped after "
                                 << beside.neighbour.wall_seconds << " s, " << beside.neighbour.cpu_seconds
                                 << " s CPU; " << beside.neighbour.enforced);
            // Which CPU path this machine could test, said in the log: cgroup
            // v2's (cpu.weight, cpu.stat) needs a v2 hierarchy that delegates
            // cpu, memory and pids to the grader's cgroup.
            if (cgroup && beside.neighbour.enforced.find("cgroup v2") == std::string::npos)
                WARN("cgroup v2's CPU path not run here (no v2 hierarchy with cpu, memory and pids for "
                     "this process): the run above had "
                     << beside.neighbour.enforced);
        }
    }
}

TEST_CASE("sandbox: the control: without the tree's CPU limit the neighbour pushes the run past its limit",
          "[.fair_share]") {
    // One mode is enough to show that the check above can fail.
    const SandboxMode mode = modes().front();
    const FairShare beside = victim_beside_neighbour(mode, gfx::grade::CpuIsolation::off, true);
    INFO(describe(beside.victim));
    CHECK(beside.victim.timed_out);
    INFO(describe(beside.neighbour));
    CHECK_FALSE(beside.neighbour.tree_cpu_exceeded);
    CHECK(beside.neighbour.timed_out);  // at its wall limit, 4.5 s
    WARN(mode_name(mode) << ", unprotected: the victim was stopped after " << beside.victim.wall_seconds << " s, "
                         << beside.victim.cpu_seconds << " s CPU");
}

// Run by ctest with GFX_SANDBOX=rlimits (tests/sandbox.cmake); hidden otherwise.
TEST_CASE("sandbox: GFX_SANDBOX=rlimits forces the fallback", "[.env_fallback]") {
    REQUIRE(std::getenv("GFX_SANDBOX") != nullptr);
    CHECK(gfx::grade::sandbox_mode() == SandboxMode::rlimits_only);
    CHECK(gfx::grade::sandbox_description().find("GFX_SANDBOX=rlimits") != std::string::npos);
    TempDir tmp;
    SandboxSpec spec = make_spec(SandboxMode::rlimits_only, GFX_HOSTILE_SLEEPER, {}, tmp / "out");
    spec.mode.reset();
    spec.limits.wall_seconds = 1;
    SandboxResult r = run_sandboxed(spec);
    INFO(describe(r));
    CHECK(r.mode == SandboxMode::rlimits_only);
    CHECK(r.timed_out);
}
