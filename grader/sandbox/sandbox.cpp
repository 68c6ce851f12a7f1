// The sandbox for untrusted student code (see sandbox.h for what it promises).
//
// One run is: fork; in the child (async-signal-safe calls only, since the grader
// may be multithreaded) join a fresh cgroup, take stdin from /dev/null and
// stdout/stderr from capped pipes, close every other inherited descriptor, set
// the rlimits, drop to an unprivileged uid when we are root, and exec either
// bwrap (which builds the namespaces and mounts and then execs the command) or
// the command itself. The parent drains the pipes with poll, enforces the wall
// limit and kills the whole tree when it runs out: the namespace's init through
// a pidfd (the pid namespace dies with it), then the process group and the
// cgroup's members as a backstop.
//
// bwrap reports a command killed by signal N as exit code 128+N (it cannot do
// better, being an ordinary parent), so in that mode such codes are read back
// as signals; a student program that calls exit(139) is reported as SIGSEGV.
#include "sandbox/sandbox.h"

#include <gfx/files.h>

#include "sandbox/folder_usage.h"
#include "sandbox/run_uid.h"
#include "sandbox/system_files.h"
#include "sandbox/tree_cpu.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <grp.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>

namespace gfx::grade {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A /proc or cgroup file, read to its end; "" when it is not there (no
// cgroup, an older kernel) or cannot be read.
std::string read_text(const fs::path& path) { return try_read_file(path).value_or(std::string()); }

// cgroup files want one write() of the whole value; an ofstream may split or
// defer it and hide the error.
bool write_text(const fs::path& path, const std::string& text) {
    int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return false;
    bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    ::close(fd);
    return ok;
}

// The value after `key` in a "key value" per line file (memory.events,
// pids.events, memory.oom_control); -1 when absent.
long long read_key(const fs::path& path, const std::string& key) {
    std::istringstream in(read_text(path));
    std::string name;
    long long value = 0;
    while (in >> name >> value) {
        if (name == key) return value;
    }
    return -1;
}

bool contains_word(const std::string& text, const std::string& word) {
    std::istringstream in(text);
    std::string w;
    while (in >> w) {
        if (w == word) return true;
    }
    return false;
}

int open_pidfd(pid_t pid) {
#ifdef SYS_pidfd_open
    return static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
#else
    (void)pid;
    return -1;
#endif
}

bool pidfd_kill(int pidfd, int sig) {
#ifdef SYS_pidfd_send_signal
    return pidfd >= 0 && ::syscall(SYS_pidfd_send_signal, pidfd, sig, nullptr, 0) == 0;
#else
    (void)pidfd;
    (void)sig;
    return false;
#endif
}

// ---------------------------------------------------------------- cgroups

struct CgroupSupport {
    int version = 0;     // 0: none usable, 1: v1 controllers, 2: unified
    fs::path v2_base;    // where run cgroups are made (v2)
    fs::path v1_memory;  // where run cgroups are made, per v1 controller ("" if unusable)
    fs::path v1_pids;
    // CPU: a group per run, all of equal weight, shares the CPU between runs
    // rather than between processes (v2 "cpu" in subtree_control, v1 cpu);
    // the group's usage is the whole tree's CPU time (v2 cpu.stat, always
    // there; v1 cpuacct, which may be mounted with cpu or on its own).
    bool v2_cpu = false;
    fs::path v1_cpu, v1_cpuacct;
    std::string why_not;              // when version == 0
    bool memory_not_charged = false;  // a memory controller exists but accounts nothing

    std::string describe() const {
        if (version == 2) return std::string("cgroup v2 memory.max+pids.max") + (v2_cpu ? "+cpu" : "");
        if (version == 1) {
            std::string parts;
            for (const auto& [dir, name] : {std::pair{&v1_memory, "memory"}, std::pair{&v1_pids, "pids"},
                                            std::pair{&v1_cpu, "cpu"}, std::pair{&v1_cpuacct, "cpuacct"}})
                if (!dir->empty()) parts += (parts.empty() ? "" : "+") + std::string(name);
            return "cgroup v1 " + parts +
                   (memory_not_charged ? " (the memory controller here charges nothing)" : "");
        }
        return "no cgroup (" + why_not + ")";
    }
};

struct MountInfo {
    std::string root, mount_point, fs_type, super_options;
};

std::vector<MountInfo> cgroup_mounts() {
    std::vector<MountInfo> mounts;
    std::istringstream in(read_text("/proc/self/mountinfo"));
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::vector<std::string> f;
        std::string word;
        while (fields >> word) f.push_back(word);
        auto dash = std::find(f.begin(), f.end(), "-");
        if (f.size() < 5 || dash == f.end() || dash + 3 > f.end()) continue;
        MountInfo m{f[3], f[4], *(dash + 1), dash + 3 < f.end() ? *(dash + 3) : ""};
        if (m.fs_type == "cgroup" || m.fs_type == "cgroup2") mounts.push_back(m);
    }
    return mounts;
}

// Our own cgroup in a hierarchy, as a folder: the mount point plus our path
// below the mount's root (a container's cgroup namespace makes them differ).
fs::path cgroup_dir(const MountInfo& mount, std::string path) {
    if (mount.root != "/" && path.rfind(mount.root, 0) == 0) path = path.substr(mount.root.size());
    return fs::path(mount.mount_point) / fs::path(path).relative_path();
}

bool can_make_child(const fs::path& base, const std::string& needed_file) {
    fs::path probe = base / fmt::format("gfx-sandbox-probe-{}", ::getpid());
    ::rmdir(probe.c_str());
    if (::mkdir(probe.c_str(), 0755) != 0) return false;
    bool ok = fs::exists(probe / needed_file);
    ::rmdir(probe.c_str());
    return ok;
}

// Some kernels (or containers) offer a memory controller that charges nothing,
// so its limit would be a promise not kept: a child touches 32 MiB inside a
// probe cgroup and the cgroup must have seen it.
bool memory_is_charged(const fs::path& base, int version) {
    fs::path dir = base / fmt::format("gfx-sandbox-probe-memory-{}", ::getpid());
    ::rmdir(dir.c_str());
    if (::mkdir(dir.c_str(), 0755) != 0) return false;
    std::string procs = (dir / "cgroup.procs").string();
    const std::size_t size = std::size_t(32) << 20;
    int ready[2], go[2];
    if (::pipe2(ready, O_CLOEXEC) != 0) return false;
    if (::pipe2(go, O_CLOEXEC) != 0) {
        ::close(ready[0]);
        ::close(ready[1]);
        return false;
    }
    long long charged = 0;
    pid_t pid = ::fork();
    if (pid == 0) {
        ::close(go[1]);  // or the read below never sees the parent's close
        int fd = ::open(procs.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0 || ::write(fd, "0", 1) != 1) ::_exit(1);
        ::close(fd);
        void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) ::_exit(1);
        std::memset(p, 1, size);
        char c = 1;
        if (::write(ready[1], &c, 1) != 1) ::_exit(1);
        ssize_t ignored = ::read(go[0], &c, 1);  // until the parent has looked
        (void)ignored;
        ::_exit(0);
    }
    ::close(ready[1]);
    ::close(go[0]);
    char c = 0;
    if (pid > 0 && ::read(ready[0], &c, 1) == 1) {
        std::string text =
            read_text(dir / (version == 2 ? "memory.current" : "memory.usage_in_bytes"));
        charged = std::atoll(text.c_str());
    }
    ::close(go[1]);
    ::close(ready[0]);
    if (pid > 0) {
        int status = 0;
        ::waitpid(pid, &status, 0);
    }
    for (int attempt = 0; attempt < 100 && ::rmdir(dir.c_str()) != 0 && errno == EBUSY; ++attempt)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return charged >= static_cast<long long>(size / 2);
}

// The v1 hierarchies (one per controller, or a few mounted together) where
// this process can make a child cgroup of its own.
void probe_v1(const std::vector<MountInfo>& mounts, std::map<std::string, std::string>& own_paths,
              CgroupSupport& support) {
    const std::map<std::string, std::pair<std::string, fs::path*>> controllers = {
        {"memory", {"memory.limit_in_bytes", &support.v1_memory}},
        {"pids", {"pids.max", &support.v1_pids}},
        {"cpu", {"cpu.shares", &support.v1_cpu}},
        {"cpuacct", {"cpuacct.usage", &support.v1_cpuacct}}};
    for (const auto& m : mounts) {
        if (m.fs_type != "cgroup") continue;
        for (const auto& [controller, what] : controllers) {
            std::string options = m.super_options;  // comma separated: "rw,memory"
            std::replace(options.begin(), options.end(), ',', ' ');
            if (!contains_word(options, controller)) continue;
            if (!own_paths.count(controller)) continue;
            fs::path dir = cgroup_dir(m, own_paths[controller]);
            if (!can_make_child(dir, what.first)) continue;
            if (controller == "memory" && !memory_is_charged(dir, 1)) {
                support.memory_not_charged = true;
                continue;
            }
            *what.second = dir;
        }
    }
}

CgroupSupport probe_cgroups() {
    CgroupSupport support;
    std::map<std::string, std::string> own_paths;  // controller ("" for v2) -> path
    std::istringstream in(read_text("/proc/self/cgroup"));
    std::string line;
    while (std::getline(in, line)) {
        auto first = line.find(':');
        auto second = line.find(':', first + 1);
        if (first == std::string::npos || second == std::string::npos) continue;
        std::string controllers = line.substr(first + 1, second - first - 1);
        std::string path = line.substr(second + 1);
        if (controllers.empty()) {
            own_paths[""] = path;
            continue;
        }
        std::istringstream names(controllers);
        std::string name;
        while (std::getline(names, name, ',')) own_paths[name] = path;
    }
    auto mounts = cgroup_mounts();

    for (const auto& m : mounts) {
        if (m.fs_type != "cgroup2" || !own_paths.count("")) continue;
        fs::path dir = cgroup_dir(m, own_paths[""]);
        std::string available = read_text(dir / "cgroup.controllers");
        if (!contains_word(available, "memory") || !contains_word(available, "pids")) continue;
        std::string enabled = read_text(dir / "cgroup.subtree_control");
        const bool cpu = contains_word(available, "cpu");
        if (!contains_word(enabled, "memory") || !contains_word(enabled, "pids") ||
            (cpu && !contains_word(enabled, "cpu"))) {
            // Fails (EBUSY) when our cgroup holds processes and is not the root:
            // cgroup v2 keeps processes and controlled children apart.
            if (!write_text(dir / "cgroup.subtree_control", cpu ? "+memory +pids +cpu" : "+memory +pids"))
                write_text(dir / "cgroup.subtree_control", "+memory +pids");
        }
        if (can_make_child(dir, "pids.max") && can_make_child(dir, "memory.max") &&
            memory_is_charged(dir, 2)) {
            support.version = 2;
            support.v2_base = dir;
            support.v2_cpu = contains_word(read_text(dir / "cgroup.subtree_control"), "cpu");
            return support;
        }
    }
    probe_v1(mounts, own_paths, support);
    if (!support.v1_memory.empty() || !support.v1_pids.empty() || !support.v1_cpu.empty() ||
        !support.v1_cpuacct.empty()) {
        support.version = 1;
        return support;
    }
    support.why_not = mounts.empty() ? "no cgroup file system mounted"
                                     : "cannot create a cgroup with the needed controllers here";
    return support;
}

// The cgroup (one folder per v1 controller, or one v2 folder) of one run.
class RunCgroup {
  public:
    RunCgroup() = default;
    RunCgroup(const RunCgroup&) = delete;
    RunCgroup& operator=(const RunCgroup&) = delete;
    ~RunCgroup() { remove(); }

    // Makes the folders and writes the limits; false (and nothing left behind)
    // when that fails, and the run goes on without a cgroup.
    // `overhead`: processes of our own in the cgroup (the reaper, bwrap's two).
    // `cpu`: a CPU group and its accounting too, where there are (v1: beside
    // the others, and not needed for the run to go on).
    bool create(const CgroupSupport& support, const SandboxLimits& limits, const std::string& name,
                int overhead, bool cpu) {
        version_ = support.version;
        // Past what the files take (and any machine has), no limit at all.
        bool memory_unlimited =
            limits.memory_bytes == 0 || limits.memory_bytes >= (std::size_t(1) << 60);
        bool pids_unlimited = limits.max_processes <= 0 || limits.max_processes >= (1 << 22);
        std::string memory = memory_unlimited ? "max" : std::to_string(limits.memory_bytes);
        std::string pids = pids_unlimited ? "max" : std::to_string(limits.max_processes + overhead);
        bool ok = true;
        if (version_ == 2) {
            memory_dir_ = pids_dir_ = support.v2_base / name;
            ok = make(memory_dir_) && write_text(memory_dir_ / "memory.max", memory) &&
                 write_text(pids_dir_ / "pids.max", pids);
            if (ok && fs::exists(memory_dir_ / "memory.swap.max"))
                write_text(memory_dir_ / "memory.swap.max", "0");
            if (ok && cpu) {
                cpu_usage_file_ = memory_dir_ / "cpu.stat";
                shares_cpu_ = support.v2_cpu;
            }
        } else if (version_ == 1) {
            if (!support.v1_memory.empty()) {
                memory_dir_ = support.v1_memory / name;
                if (memory == "max") memory = "-1";
                ok = ok && make(memory_dir_) &&
                     write_text(memory_dir_ / "memory.limit_in_bytes", memory);
                // memsw (memory + swap) may only be set at or above the memory limit.
                if (ok && fs::exists(memory_dir_ / "memory.memsw.limit_in_bytes"))
                    write_text(memory_dir_ / "memory.memsw.limit_in_bytes", memory);
            }
            if (!support.v1_pids.empty()) {
                pids_dir_ = support.v1_pids / name;
                ok = ok && make(pids_dir_) && write_text(pids_dir_ / "pids.max", pids);
            }
            if (ok && cpu) create_v1_cpu(support, name);
        } else {
            ok = false;
        }
        if (!ok) remove();
        return ok;
    }

    std::vector<std::string> procs_files() const {
        std::vector<std::string> files;
        for (const auto& dir : dirs_) files.push_back((dir / "cgroup.procs").string());
        return files;
    }

    // Kills every process left in the cgroup. v2 (5.14+) has cgroup.kill; v1
    // has no atomic way, so the list is read and killed until it stays empty
    // (pids.max bounds how fast it can refill).
    void kill_all() {
        if (dirs_.empty()) return;
        if (version_ == 2 && write_text(dirs_[0] / "cgroup.kill", "1")) return;
        for (int round = 0; round < 200; ++round) {
            bool any = false;
            for (const auto& dir : dirs_) {
                std::istringstream in(read_text(dir / "cgroup.procs"));
                pid_t pid = 0;
                while (in >> pid) {
                    if (pid > 0) {
                        ::kill(pid, SIGKILL);
                        any = true;
                    }
                }
            }
            if (!any) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }

    bool oom_killed() const {
        if (memory_dir_.empty()) return false;
        if (version_ == 2) return read_key(memory_dir_ / "memory.events", "oom_kill") > 0;
        return read_key(memory_dir_ / "memory.oom_control", "oom_kill") > 0;
    }

    bool limits_processes() const { return !pids_dir_.empty(); }

    // Whether the run has a CPU group of its own, weighted as every other's.
    bool shares_cpu() const { return shares_cpu_; }
    // Whether cpu_seconds() measures the tree.
    bool counts_cpu() const { return !cpu_usage_file_.empty(); }
    // CPU time of every process that ever was in the cgroup, exited ones
    // included; -1 when unknown.
    double cpu_seconds() const {
        if (cpu_usage_file_.empty()) return -1;
        if (version_ == 2) {
            long long usec = read_key(cpu_usage_file_, "usage_usec");
            return usec < 0 ? -1 : static_cast<double>(usec) * 1e-6;
        }
        std::string text = read_text(cpu_usage_file_);
        return text.empty() ? -1 : static_cast<double>(std::atoll(text.c_str())) * 1e-9;
    }

    bool pids_max_hit() const {
        return !pids_dir_.empty() && read_key(pids_dir_ / "pids.events", "max") > 0;
    }

    // rmdir fails while killed members are still exiting; retry briefly.
    void remove() {
        for (auto it = dirs_.rbegin(); it != dirs_.rend(); ++it) {
            for (int attempt = 0; attempt < 200 && ::rmdir(it->c_str()) != 0 && errno == EBUSY;
                 ++attempt) {
                kill_all();
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
        }
        dirs_.clear();
        memory_dir_.clear();
        pids_dir_.clear();
        cpu_usage_file_.clear();
        shares_cpu_ = false;
    }

  private:
    // v1: a cpu group (its shares at the default, the same for every run)
    // and cpuacct's, one folder where the two are mounted together.
    void create_v1_cpu(const CgroupSupport& support, const std::string& name) {
        if (!support.v1_cpu.empty() && make(support.v1_cpu / name)) shares_cpu_ = true;
        if (support.v1_cpuacct.empty()) return;
        const fs::path acct = support.v1_cpuacct / name;
        if (support.v1_cpuacct == support.v1_cpu ? shares_cpu_ : make(acct)) cpu_usage_file_ = acct / "cpuacct.usage";
    }

    bool make(const fs::path& dir) {
        if (::mkdir(dir.c_str(), 0755) != 0) return false;
        dirs_.push_back(dir);
        return true;
    }

    int version_ = 0;
    std::vector<fs::path> dirs_;
    fs::path memory_dir_, pids_dir_;
    fs::path cpu_usage_file_;  // cpu.stat (v2) or cpuacct.usage (v1); "" when none
    bool shares_cpu_ = false;
};

// ---------------------------------------------------------------- the probe

struct Probe {
    SandboxMode mode = SandboxMode::rlimits_only;
    std::string bwrap;           // absolute path of bwrap
    std::string why_not;         // why not bubblewrap
    bool root = false;           // we run as root: the child gets its own uid
    bool bwrap_as_root = false;  // unprivileged user namespaces are off: bwrap stays root
    CgroupSupport cgroups;
};

std::string find_program(const std::string& name) {
    std::vector<std::string> dirs = {"/usr/bin", "/bin", "/usr/local/bin"};
    if (const char* path = std::getenv("PATH")) {
        std::istringstream in(path);
        std::string dir;
        while (std::getline(in, dir, ':')) {
            if (!dir.empty() && dir[0] == '/') dirs.push_back(dir);
        }
    }
    for (const auto& dir : dirs) {
        std::string candidate = dir + "/" + name;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return {};
}

SandboxResult run_with(const SandboxSpec& spec, const Probe& probe);

Probe make_probe() {
    Probe probe;
    probe.root = ::geteuid() == 0;
    probe.cgroups = probe_cgroups();
    const char* forced = std::getenv("GFX_SANDBOX");
    if (forced && std::string(forced) == "rlimits") {
        probe.why_not = "forced by GFX_SANDBOX=rlimits";
        return probe;
    }
    probe.bwrap = find_program("bwrap");
    std::string true_program = find_program("true");
    if (probe.bwrap.empty()) {
        probe.why_not = "bwrap not found (apt-get install bubblewrap)";
        return probe;
    }
    char scratch[] = "/tmp/gfx-sandbox-probe-XXXXXX";
    if (!::mkdtemp(scratch)) {
        probe.why_not =
            fmt::format("cannot make a scratch folder in /tmp: {}", std::strerror(errno));
        return probe;
    }
    ::chmod(scratch, 0755);
    SandboxSpec trial;
    trial.argv = {true_program};
    trial.output_dir = scratch;
    trial.mode = SandboxMode::bubblewrap;
    trial.limits.wall_seconds = 30;
    std::string failure;
    for (bool as_root : {false, true}) {
        if (as_root && !probe.root) break;
        Probe candidate = probe;
        candidate.bwrap_as_root = as_root;
        SandboxResult r = run_with(trial, candidate);
        if (r.started && r.exited && r.exit_code == 0) {
            probe = candidate;
            probe.mode = SandboxMode::bubblewrap;
            break;
        }
        if (failure.empty()) {
            std::string text = !r.error.empty() ? r.error : r.stderr_text;
            failure = text.substr(0, text.find('\n'));
            if (failure.empty()) failure = fmt::format("exit code {}", r.exit_code);
        }
    }
    std::error_code ignored;
    fs::remove_all(scratch, ignored);
    if (probe.mode != SandboxMode::bubblewrap) probe.why_not = "bwrap cannot run here: " + failure;
    return probe;
}

const Probe& the_probe() {
    static const Probe probe = make_probe();
    return probe;
}

// ---------------------------------------------------------------- the child

enum ChildStage : int {
    stage_cgroup = 1,
    stage_stdin,
    stage_fds,
    stage_rlimit,
    stage_uid,
    stage_parent,
    stage_chdir,
    stage_exec,
    stage_reaper,
    stage_access = 100,  // + index into ChildPlan::access_paths
};

struct ChildPlan {
    std::string exec_path;
    std::vector<std::string> argv_text, env_text;
    std::vector<char*> argv, envp;
    std::string chdir_path;  // "" under bwrap (its --chdir does it inside)
    std::vector<std::string> cgroup_procs;
    std::vector<std::pair<int, rlimit>> rlimits;
    bool drop_uid = false;
    bool reaper = false;  // stay as a subreaper above bwrap (see child_main)
    uid_t uid = 0;
    gid_t gid = 0;
    // Checked after the uid drop, so that an unreadable build folder is named
    // instead of failing somewhere inside bwrap.
    std::vector<std::pair<std::string, int>> access_paths;
    pid_t parent = 0;

    void finish() {
        for (auto& a : argv_text) argv.push_back(a.data());
        argv.push_back(nullptr);
        for (auto& e : env_text) envp.push_back(e.data());
        envp.push_back(nullptr);
    }
};

// Moves `fd` onto `target`; with keep_on_exec false it survives exec.
bool place_fd(int fd, int target, bool keep_on_exec) {
    if (::dup2(fd, target) < 0) return false;
    return !keep_on_exec || ::fcntl(target, F_SETFD, FD_CLOEXEC) == 0;
}

// Reports the failed stage and errno to the parent, and ends the child.
[[noreturn]] void child_fail(int error_w, int stage) {
    int message[2] = {stage, errno};
    ssize_t ignored = ::write(error_w, message, sizeof message);
    (void)ignored;
    ::_exit(127);
}

// stdin from /dev/null, stdout and stderr onto the capture pipes, the error
// pipe on 3 (closed by exec), bwrap's status pipe on 4; nothing else of the
// grader's (sockets, other runs' pipes) may leak in. Returns the stage that
// failed, or 0.
int child_place_fds(int out_w, int err_w, int status_w, int& error_w) {
    int devnull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (devnull < 0) return stage_stdin;
    // Lift everything above the targets first so that no dup2 overwrites a
    // descriptor still to be moved (the parent may have had 0-2 closed).
    int high_null = ::fcntl(devnull, F_DUPFD_CLOEXEC, 16);
    int high_out = ::fcntl(out_w, F_DUPFD_CLOEXEC, 16);
    int high_err = ::fcntl(err_w, F_DUPFD_CLOEXEC, 16);
    int high_error = ::fcntl(error_w, F_DUPFD_CLOEXEC, 16);
    int high_status = status_w >= 0 ? ::fcntl(status_w, F_DUPFD_CLOEXEC, 16) : -1;
    if (high_null < 0 || high_out < 0 || high_err < 0 || high_error < 0 || (status_w >= 0 && high_status < 0))
        return stage_fds;
    error_w = high_error;
    if (!place_fd(high_null, 0, false) || !place_fd(high_out, 1, false) || !place_fd(high_err, 2, false) ||
        !place_fd(high_error, 3, true) || (high_status >= 0 && !place_fd(high_status, 4, false)))
        return stage_fds;
    error_w = 3;
    int first_closed = high_status >= 0 ? 5 : 4;
    if (::syscall(SYS_close_range, first_closed, ~0U, 0) != 0) {
        for (int fd = first_closed; fd < 65536; ++fd) ::close(fd);
    }
    return 0;
}

// bwrap's monitor exits as soon as its pid 1 reports the command's status,
// without reaping that pid 1, so the command's CPU time and peak RSS would
// never reach our wait4. This process stays behind as a subreaper: the
// orphaned pid 1 comes to it, it reaps everything, and it ends the way the
// monitor did, its rusage now holding the whole tree's.
[[noreturn]] void child_exec_under_reaper(const ChildPlan& plan, int error_w) {
    if (::prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) child_fail(error_w, stage_reaper);
    const pid_t self = ::getpid();
    pid_t monitor = ::_Fork();  // no atfork handlers: we may be a fork of a threaded process
    if (monitor < 0) child_fail(error_w, stage_reaper);
    if (monitor == 0) {
        if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != self) child_fail(error_w, stage_parent);
        ::execve(plan.exec_path.c_str(), plan.argv.data(), plan.envp.data());
        child_fail(error_w, stage_exec);
    }
    // The pipes are the sandbox's now: the parent sees their end when it ends.
    for (int fd : {1, 2, 3, 4}) ::close(fd);
    int monitor_status = 0;
    bool seen = false;
    for (;;) {
        int status = 0;
        pid_t reaped = ::waitpid(-1, &status, 0);
        if (reaped < 0) {
            if (errno == EINTR) continue;
            break;  // ECHILD: all gone
        }
        if (reaped == monitor) {
            monitor_status = status;
            seen = true;
        }
    }
    if (!seen) ::_exit(127);
    if (WIFSIGNALED(monitor_status)) {
        ::kill(self, WTERMSIG(monitor_status));  // dispositions are the defaults (see child_main)
        ::_exit(128 + WTERMSIG(monitor_status));
    }
    ::_exit(WEXITSTATUS(monitor_status));
}

// Runs in the forked child of a possibly multithreaded parent: only
// async-signal-safe calls, no allocation.
[[noreturn]] void child_main(const ChildPlan& plan, int out_w, int err_w, int status_w, int error_w) {
    ::setsid();
    for (const auto& file : plan.cgroup_procs) {
        int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0 || ::write(fd, "0", 1) != 1) child_fail(error_w, stage_cgroup);
        ::close(fd);
    }
    // Dispositions set to ignore and the blocked mask survive exec; the
    // student's program starts from the defaults.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    for (int sig = 1; sig < NSIG; ++sig) ::sigaction(sig, &dfl, nullptr);
    sigset_t none;
    ::sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (int stage = child_place_fds(out_w, err_w, status_w, error_w)) child_fail(error_w, stage);
    for (const auto& [resource, value] : plan.rlimits) {
        if (::setrlimit(resource, &value) != 0) child_fail(error_w, stage_rlimit);
    }
    if (plan.drop_uid) {
        if (::setgroups(0, nullptr) != 0 || ::setresgid(plan.gid, plan.gid, plan.gid) != 0 ||
            ::setresuid(plan.uid, plan.uid, plan.uid) != 0)
            child_fail(error_w, stage_uid);
    }
    // After the uid change, which clears it; the check closes the race with a
    // parent that died before the prctl.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != plan.parent) child_fail(error_w, stage_parent);
    for (std::size_t i = 0; i < plan.access_paths.size(); ++i) {
        if (::access(plan.access_paths[i].first.c_str(), plan.access_paths[i].second) != 0)
            child_fail(error_w, stage_access + static_cast<int>(i));
    }
    if (!plan.chdir_path.empty() && ::chdir(plan.chdir_path.c_str()) != 0) child_fail(error_w, stage_chdir);
    if (plan.reaper) child_exec_under_reaper(plan, error_w);
    ::execve(plan.exec_path.c_str(), plan.argv.data(), plan.envp.data());
    child_fail(error_w, stage_exec);
}

std::string stage_message(const ChildPlan& plan, int stage, int error) {
    std::string why = std::strerror(error);
    switch (stage) {
        case stage_cgroup:
            return "cannot join the run's cgroup: " + why;
        case stage_stdin:
            return "cannot open /dev/null: " + why;
        case stage_fds:
            return "cannot set up the standard descriptors: " + why;
        case stage_rlimit:
            return "cannot set a resource limit: " + why;
        case stage_uid:
            return fmt::format("cannot switch to uid {}: {}", plan.uid, why);
        case stage_parent:
            return "the grader went away before the start";
        case stage_chdir:
            return fmt::format("cannot enter {}: {}", plan.chdir_path, why);
        case stage_exec:
            return fmt::format("cannot run {}: {}", plan.exec_path, why);
        case stage_reaper:
            return "cannot start the reaper above bwrap: " + why;
        default:
            break;
    }
    std::size_t index = static_cast<std::size_t>(stage - stage_access);
    if (stage >= stage_access && index < plan.access_paths.size()) {
        return fmt::format(
            "uid {} cannot {} {}: {} (the sandbox runs unprivileged: make it and its parents "
            "world-{})",
            plan.uid, plan.access_paths[index].second & W_OK ? "write to" : "read",
            plan.access_paths[index].first, why,
            plan.access_paths[index].second & W_OK ? "writable" : "readable");
    }
    return "cannot start: " + why;
}

// ---------------------------------------------------------------- bwrap arguments

bool is_under(const fs::path& path, const fs::path& root) {
    auto p = path.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++p) {
        if (r->empty()) continue;  // a trailing separator
        if (p == path.end() || *p != *r) return false;
    }
    return true;
}

std::size_t depth(const fs::path& path) {
    return static_cast<std::size_t>(std::distance(path.begin(), path.end()));
}

std::vector<std::string> bwrap_arguments(const Probe& probe, const SandboxSpec& spec,
                                         const std::vector<fs::path>& read_only,
                                         const fs::path& output_dir) {
    std::vector<std::string> a = {
        probe.bwrap,         "--unshare-all", "--unshare-user", "--disable-userns",
        "--die-with-parent", "--new-session", "--hostname",     "sandbox"};
    std::vector<fs::path> visible = {"/usr", "/dev", "/proc", "/tmp"};
    a.insert(a.end(), {"--ro-bind", "/usr", "/usr"});
    // Merged /usr makes these symlinks; older layouts have real folders.
    for (const char* dir : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
        std::error_code ec;
        auto status = fs::symlink_status(dir, ec);
        if (ec || !fs::exists(status)) continue;
        if (fs::is_symlink(status)) {
            a.insert(a.end(), {"--symlink", fs::read_symlink(dir, ec).string(), dir});
        } else if (fs::is_directory(status)) {
            a.insert(a.end(), {"--ro-bind", dir, dir});
            visible.push_back(dir);
        }
    }
    // Of /etc, the allowlist alone (system_files.h).
    for (const SystemFile& file : etc_allowlist()) visible.push_back(file.path);
    const std::vector<std::string> etc = etc_bwrap_arguments();
    a.insert(a.end(), etc.begin(), etc.end());
    // /dev is a tmpfs of bwrap's, in memory and of no size: read-only at the
    // end (below), with /dev/shm (POSIX shared memory) a tmpfs as small as
    // /tmp, or a run could keep gigabytes there past every limit but a memory
    // cgroup's, where there is one.
    const std::string tmp_size = std::to_string(std::max<std::size_t>(spec.limits.tmp_bytes, 4096));
    a.insert(a.end(), {"--dev", "/dev", "--size", tmp_size, "--tmpfs", "/dev/shm", "--proc", "/proc"});
    a.insert(a.end(), {"--size", tmp_size, "--tmpfs", "/tmp"});
    if (spec.allow_gpu) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator("/dev", ec)) {
            std::string name = entry.path().filename().string();
            if (name.rfind("nvidia", 0) == 0)
                a.insert(a.end(), {"--dev-bind", entry.path().string(), entry.path().string()});
        }
        // The CUDA driver reads the PCI topology from /sys.
        a.insert(a.end(), {"--ro-bind-try", "/sys", "/sys"});
        visible.push_back("/sys");
    }
    for (const auto& dir : read_only) {
        a.insert(a.end(), {"--ro-bind", dir.string(), dir.string()});
        visible.push_back(dir);
    }
    visible.push_back(output_dir);
    for (const auto& hidden : spec.hidden) {
        std::error_code ec;
        fs::path path = fs::weakly_canonical(fs::absolute(hidden, ec), ec);
        if (ec || !fs::exists(path)) continue;
        // A path under none of the visible folders is invisible already, and
        // masking it would only make empty folders.
        bool shown = std::any_of(visible.begin(), visible.end(),
                                 [&](const fs::path& v) { return is_under(path, v); });
        if (!shown) continue;
        if (fs::is_directory(path)) {
            a.insert(a.end(), {"--tmpfs", path.string()});
        } else {
            a.insert(a.end(), {"--ro-bind", "/dev/null", path.string()});
        }
    }
    a.insert(a.end(), {"--bind", output_dir.string(), output_dir.string()});
    // The root (bwrap's tmpfs, where /etc's folder and the mount points are)
    // and /dev read-only once they are made: a run writes its output folder,
    // /tmp and /dev/shm.
    a.insert(a.end(), {"--remount-ro", "/", "--remount-ro", "/dev", "--chdir", output_dir.string(),
                       "--json-status-fd", "4", "--"});
    a.insert(a.end(), spec.argv.begin(), spec.argv.end());
    return a;
}

// ---------------------------------------------------------------- the parent

struct Capture {
    int fd = -1;
    std::string* text = nullptr;
    std::size_t cap = 0;
    bool keep_tail = false;  // keep the last `cap` bytes rather than the first
    bool truncated = false;

    // Reads what is there; false at end of file. Past the cap the bytes are
    // read and dropped, so the child never blocks on a full pipe.
    bool drain() {
        char buffer[65536];
        for (;;) {
            ssize_t n = ::read(fd, buffer, sizeof buffer);
            if (n > 0) {
                keep(buffer, static_cast<std::size_t>(n));
                continue;
            }
            if (n == 0) {
                trim();
                return false;
            }
            if (errno == EINTR) continue;
            return errno == EAGAIN || errno == EWOULDBLOCK;
        }
    }

    // The capture at its cap (keep_tail lets it grow to twice that between cuts).
    void trim() {
        if (!keep_tail || text->size() <= cap) return;
        text->erase(0, text->size() - cap);
        truncated = true;
    }

  private:
    void keep(const char* bytes, std::size_t n) {
        if (keep_tail) {
            text->append(bytes, n);
            // Cut only when twice the cap, so that a long output is not
            // moved for every read.
            if (text->size() > 2 * cap) trim();
            return;
        }
        std::size_t room = cap > text->size() ? cap - text->size() : 0;
        std::size_t take = std::min(room, n);
        text->append(bytes, take);
        if (take < n) truncated = true;
    }
};

void close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

double seconds(const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
}

// A limit in seconds that converts to a clock duration without overflow: NaN
// is the smallest allowed, +inf and the absurd are about four months.
double sane_seconds(double value, double smallest) {
    if (std::isnan(value)) return smallest;
    return std::clamp(value, smallest, 1e7);
}

SandboxResult fail_early(SandboxResult r, std::string message) {
    r.started = false;
    r.error = std::move(message);
    return r;
}

// The folders of one run, absolute and canonical.
struct RunPaths {
    fs::path output_dir;              // created when missing
    std::vector<fs::path> read_only;  // parents before children
};

// Checks the spec and resolves its folders; returns what is wrong, or "".
std::string resolve_paths(const SandboxSpec& spec, RunPaths& paths) {
    if (spec.argv.empty() || spec.argv[0].empty() || spec.argv[0][0] != '/')
        return "argv[0] must be an absolute path";
    if (spec.output_dir.empty()) return "no output folder given";
    std::error_code ec;
    paths.output_dir = fs::absolute(spec.output_dir, ec);
    fs::create_directories(paths.output_dir, ec);
    paths.output_dir = fs::canonical(paths.output_dir, ec);
    if (ec) return fmt::format("cannot make {}: {}", spec.output_dir.string(), ec.message());
    for (const auto& dir : spec.read_only) {
        fs::path path = fs::canonical(fs::absolute(dir, ec), ec);
        if (ec) return fmt::format("read-only path {}: {}", dir.string(), ec.message());
        paths.read_only.push_back(path);
    }
    // Parents before children, or a parent's bind would cover its child's.
    std::stable_sort(paths.read_only.begin(), paths.read_only.end(),
                     [](const fs::path& x, const fs::path& y) { return depth(x) < depth(y); });
    return "";
}

// Hands the output folder (and with `tree` everything in it) to the run's
// uid; returns what failed, or "".
std::string hand_to_uid(const fs::path& output_dir, bool tree, uid_t uid, gid_t gid) {
    if (::chown(output_dir.c_str(), uid, gid) != 0)
        return fmt::format("cannot hand {} to the sandbox uid: {}", output_dir.string(), std::strerror(errno));
    if (!tree) return "";
    // lchown: a link the previous run planted must not hand over its target.
    std::error_code walk_error;
    for (auto it = fs::recursive_directory_iterator(output_dir, walk_error);
         !walk_error && it != fs::recursive_directory_iterator(); it.increment(walk_error))
        if (::lchown(it->path().c_str(), uid, gid) != 0)
            return fmt::format("cannot hand {} to the sandbox uid: {}", it->path().string(), std::strerror(errno));
    return "";
}

// The rlimits of the run into plan.rlimits; returns the CPU limit's soft
// value (seconds), which the verdict needs.
rlim_t plan_rlimits(ChildPlan& plan, const SandboxLimits& limits, bool allow_gpu, bool bwrap,
                    bool cgroup_counts_processes) {
    // Never above the hard limits we have ourselves: without CAP_SYS_RESOURCE
    // (a container) raising one fails, and the run would not start.
    auto push_limit = [&plan](int resource, rlim_t soft, rlim_t hard) {
        rlimit own{};
        if (::getrlimit(resource, &own) == 0 && own.rlim_max != RLIM_INFINITY) {
            soft = std::min(soft, own.rlim_max);
            hard = std::min(hard, own.rlim_max);
        }
        plan.rlimits.push_back({resource, rlimit{soft, hard}});
    };
    auto limit = [](std::size_t value) { return static_cast<rlim_t>(value); };
    // Soft limit: SIGXCPU; a program that catches it is killed a second later.
    rlim_t cpu = static_cast<rlim_t>(sane_seconds(std::ceil(limits.cpu_seconds), 1));
    push_limit(RLIMIT_CPU, cpu, cpu + 1);
    // No address-space limit for a GPU run (sandbox.h, allow_gpu).
    if (limits.memory_bytes && !allow_gpu)
        push_limit(RLIMIT_AS, limit(limits.memory_bytes), limit(limits.memory_bytes));
    push_limit(RLIMIT_FSIZE, limit(limits.max_output_file_bytes), limit(limits.max_output_file_bytes));
    push_limit(RLIMIT_CORE, 0, 0);
    if (plan.drop_uid && limits.max_processes > 0) {
        // The reaper, bwrap's monitor and its pid 1 count against the uid too.
        // Where a pids cgroup counts exactly, this is the backstop a little
        // above it, so that the cgroup's event says the limit was hit.
        int overhead = (bwrap ? 3 : 0) + (cgroup_counts_processes ? 2 : 0);
        rlim_t processes = limit(static_cast<std::size_t>(std::min(limits.max_processes, 1 << 22)) +
                                 static_cast<std::size_t>(overhead));
        push_limit(RLIMIT_NPROC, processes, processes);
    }
    return cpu;
}

// What the child executes: bwrap with its arguments, or the command itself;
// its environment, and the folders it must be able to reach.
void plan_command(ChildPlan& plan, const SandboxSpec& spec, const Probe& probe, bool bwrap,
                  const RunPaths& paths) {
    for (const auto& [key, value] : spec.env) plan.env_text.push_back(key + "=" + value);
    // bwrap sets PWD after --chdir (no option stops it); the fallback does the
    // same, so that both modes give the same environment.
    if (!bwrap && !spec.env.count("PWD")) plan.env_text.push_back("PWD=" + paths.output_dir.string());
    if (bwrap) {
        plan.argv_text = bwrap_arguments(probe, spec, paths.read_only, paths.output_dir);
        plan.exec_path = probe.bwrap;
        plan.reaper = true;
    } else {
        plan.argv_text = spec.argv;
        plan.exec_path = spec.argv[0];
        plan.chdir_path = paths.output_dir.string();
    }
    if (plan.drop_uid) {
        for (const auto& dir : paths.read_only) plan.access_paths.push_back({dir.string(), R_OK | X_OK});
        plan.access_paths.push_back({paths.output_dir.string(), W_OK | X_OK});
    }
    plan.finish();
}

// The parent's ends of the child's pipes; the write ends are the child's.
struct Pipes {
    int out[2] = {-1, -1}, err[2] = {-1, -1}, status[2] = {-1, -1}, error[2] = {-1, -1};
    ~Pipes() { close_all(); }
    void close_all() {
        for (int* p : {out, err, status, error}) {
            close_fd(p[0]);
            close_fd(p[1]);
        }
    }
};

// Forks the child and waits until it has exec'd (the error pipe closes) or
// reported the stage that failed. Returns the message of a failure, or "".
std::string start_child(const ChildPlan& plan, bool bwrap, bool stderr_to_stdout, Pipes& pipes, pid_t& pid) {
    if (::pipe2(pipes.out, O_CLOEXEC) != 0 || ::pipe2(pipes.err, O_CLOEXEC) != 0 ||
        ::pipe2(pipes.error, O_CLOEXEC) != 0 || (bwrap && ::pipe2(pipes.status, O_CLOEXEC) != 0))
        return std::string("cannot make pipes: ") + std::strerror(errno);
    pid = ::fork();
    if (pid < 0) return std::string("cannot fork: ") + std::strerror(errno);
    if (pid == 0)
        child_main(plan, pipes.out[1], stderr_to_stdout ? pipes.out[1] : pipes.err[1], pipes.status[1],
                   pipes.error[1]);
    for (int* p : {pipes.out, pipes.err, pipes.status, pipes.error}) close_fd(p[1]);
    int message[2] = {0, 0};
    ssize_t got;
    do {
        got = ::read(pipes.error[0], message, sizeof message);
    } while (got < 0 && errno == EINTR);
    close_fd(pipes.error[0]);
    if (got != static_cast<ssize_t>(sizeof message)) return "";
    int wstatus = 0;
    ::waitpid(pid, &wstatus, 0);
    return stage_message(plan, message[0], message[1]);
}

// The whole tree's CPU time, polled against its limit: from the run's
// cgroup where it counts (exited processes included), else from /proc (the
// child's descendants and the processes of the run's uid), whose members are
// then also what a kill must reach (a new session leaves the process group).
class TreeCpu {
  public:
    TreeCpu(const RunCgroup& cgroup, pid_t root, long uid, CpuIsolation mode, double limit)
        : cgroup_(cgroup), root_(root), uid_(uid),
          from_cgroup_(mode == CpuIsolation::automatic && cgroup.counts_cpu()),
          limit_(mode == CpuIsolation::off ? 0 : limit), next_(Clock::now() + poll) {}

    // Whether the tree is over its limit (measured once per poll).
    bool over(Clock::time_point now) {
        if (limit_ <= 0 || now < next_) return false;
        next_ = now + poll;
        last_ = from_cgroup_ ? cgroup_.cpu_seconds() : proc_tree_cpu_seconds(root_, uid_);
        return last_ > limit_;
    }
    bool was_over() const { return limit_ > 0 && last_ > limit_; }
    Clock::time_point next_check() const { return limit_ > 0 ? next_ : Clock::time_point::max(); }

    // The tree's members that /proc finds, killed (a cgroup's kill covers
    // them where the cgroup counts).
    void kill_all() const {
        if (from_cgroup_ || limit_ <= 0) return;
        std::vector<pid_t> members;
        proc_tree_cpu_seconds(root_, uid_, &members);
        for (pid_t member : members)
            if (member != root_) ::kill(member, SIGKILL);
    }
    void measure_last() { last_ = from_cgroup_ ? cgroup_.cpu_seconds() : -1; }
    double last() const { return last_; }

  private:
    static constexpr auto poll = std::chrono::milliseconds(100);
    const RunCgroup& cgroup_;
    const pid_t root_;
    const long uid_;
    const bool from_cgroup_;
    const double limit_;  // 0: none
    Clock::time_point next_;
    double last_ = -1;
};

// The output folder's disk against its limit, polled (folder_usage.h).
class OutputBudget {
  public:
    OutputBudget(const fs::path& dir, std::size_t limit) : dir_(dir), limit_(limit), next_(Clock::now() + poll) {}

    // Whether the folder is over its limit (walked once per poll; `now` =
    // time_point::max() walks it now).
    bool over(Clock::time_point now) {
        if (limit_ == 0 || now < next_) return false;
        next_ = now == Clock::time_point::max() ? now : now + poll;
        // A walk of millions of empty files would take long and prove nothing:
        // past as many entries as the limit has KiB, it is over too.
        FolderUsage usage = folder_usage(dir_, std::max<std::size_t>(limit_ >> 10, 1000));
        return usage.walk_capped || usage.bytes > limit_;
    }
    Clock::time_point next_check() const { return limit_ > 0 ? next_ : Clock::time_point::max(); }

  private:
    static constexpr auto poll = std::chrono::milliseconds(20);
    const fs::path dir_;
    const std::size_t limit_;  // 0: none
    Clock::time_point next_;
};

// Watches a started child to its end: drains its output, reads bwrap's
// status (the sandbox's pid 1), enforces the wall limit by killing in steps,
// and reaps it.
class Watch {
  public:
    // `tree_cpu_limit`: the whole tree's CPU seconds, 0 for none; `uid`: the
    // run's own uid, or -1 (TreeCpu); `output_dir`: canonical.
    Watch(const SandboxSpec& spec, SandboxResult& result, RunCgroup& cgroup, Pipes& pipes, pid_t pid, bool bwrap,
          Clock::time_point start, double tree_cpu_limit, long uid, const fs::path& output_dir)
        : result_(result), cgroup_(cgroup), pid_(pid), bwrap_(bwrap), start_(start),
          tree_cpu_(cgroup, pid, uid, spec.cpu_isolation, tree_cpu_limit),
          output_(output_dir, spec.limits.max_output_dir_bytes),
          captures_{{pipes.out[0], &result.stdout_text, spec.limits.max_captured_bytes, spec.keep_output_tail},
                    {pipes.err[0], &result.stderr_text, spec.limits.max_captured_bytes, spec.keep_output_tail}},
          status_fd_(pipes.status[0]) {
        pipes.out[0] = pipes.err[0] = pipes.status[0] = -1;  // ours now
        for (auto& c : captures_) ::fcntl(c.fd, F_SETFL, O_NONBLOCK);
        if (status_fd_ >= 0) ::fcntl(status_fd_, F_SETFL, O_NONBLOCK);
        child_pidfd_ = open_pidfd(pid_);
        const double wall = sane_seconds(spec.limits.wall_seconds, 0);
        deadline_ = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wall));
    }
    Watch(const Watch&) = delete;
    Watch& operator=(const Watch&) = delete;
    ~Watch() {
        for (auto& c : captures_) close_fd(c.fd);
        close_fd(status_fd_);
        close_fd(child_pidfd_);
        close_fd(init_pidfd_);
    }

    // Until the child has exited and its pipes are closed (or 2 s after its
    // exit: a grandchild may hold them); then reaps it into `usage`.
    int run(rusage& usage) {
        for (;;) {
            const auto now = Clock::now();
            advance_kills(now);
            const bool pipes_open = captures_[0].fd >= 0 || captures_[1].fd >= 0;
            if (exited_ && (!pipes_open || now >= drain_deadline_)) break;
            if (!wait_for_events(now)) break;
            for (auto& c : captures_)
                if (c.fd >= 0 && !c.drain()) close_fd(c.fd);
            read_status();
            check_exit();
        }
        if (!exited_) {
            ::kill(-pid_, SIGKILL);
            ::kill(pid_, SIGKILL);
            end_time_ = Clock::now();
        }
        // While the child is unreaped its pid is ours: the /proc walk from it
        // cannot reach a stranger that took the pid over.
        tree_cpu_.kill_all();
        int wstatus = 0;
        while (::wait4(pid_, &wstatus, 0, &usage) < 0 && errno == EINTR) {
        }
        cgroup_.kill_all();
        tree_cpu_.measure_last();
        // Whatever it wrote between the last poll and its end.
        if (output_.over(Clock::time_point::max())) result_.output_dir_exceeded = true;
        for (auto& c : captures_) {
            c.trim();
            result_.output_truncated = result_.output_truncated || c.truncated;
        }
        result_.wall_seconds = std::chrono::duration<double>(end_time_ - start_).count();
        return wstatus;
    }

    // The whole tree's CPU seconds at the end, where the cgroup counted
    // them (-1 otherwise: /proc forgets the exited).
    double tree_cpu_seconds() const { return tree_cpu_.last(); }

  private:
    static constexpr auto gentle = std::chrono::milliseconds(300);
    static constexpr auto hard = std::chrono::milliseconds(1000);

    // In steps, so that the CPU time of a killed command still reaches us:
    // 1. (bwrap) the children of the sandbox's pid 1, which then reaps the
    //    command and exits the ordinary way, its rusage intact (killing pid 1
    //    first loses the command's rusage in the namespace's teardown);
    // 2. (bwrap) pid 1 itself, which takes the whole namespace down;
    // 3. everything: the process group, the child, the cgroup's members.
    void kill_step(int stage) {
        kill_stage_ = stage;
        if (stage == 1) {
            // Its children cannot be reaped (and their pids reused) between the
            // read and the kill by anyone but pid 1, pinned by init_pidfd.
            std::istringstream children(read_text(fmt::format("/proc/{}/task/{}/children", init_pid_, init_pid_)));
            pid_t child = 0;
            while (children >> child) ::kill(child, SIGKILL);
        } else if (stage == 2) {
            pidfd_kill(init_pidfd_, SIGKILL);
        } else {
            // pid is unreaped until after this, so its process group id cannot
            // have been reused.
            pidfd_kill(init_pidfd_, SIGKILL);
            ::kill(-pid_, SIGKILL);
            ::kill(pid_, SIGKILL);
            cgroup_.kill_all();
            tree_cpu_.kill_all();
        }
    }

    void advance_kills(Clock::time_point now) {
        if (exited_) return;
        if (kill_stage_ == 0 && (now >= deadline_ || tree_cpu_.over(now) || output_.over(now))) {
            // Which one it was (the first that held, in this order).
            result_.timed_out = now >= deadline_ || tree_cpu_.was_over();
            result_.tree_cpu_exceeded = now < deadline_ && tree_cpu_.was_over();
            result_.output_dir_exceeded = !result_.timed_out;
            killed_at_ = now;
            kill_step(bwrap_ && init_pidfd_ >= 0 ? 1 : 3);
        } else if (kill_stage_ == 1 && now >= killed_at_ + gentle) {
            kill_step(2);
        } else if (kill_stage_ == 2 && now >= killed_at_ + hard) {
            kill_step(3);
        }
    }

    // Polls the pipes and the child until something happens or the next
    // deadline; false when poll itself fails.
    bool wait_for_events(Clock::time_point now) {
        std::array<pollfd, 4> fds{};
        nfds_t count = 0;
        for (auto& c : captures_)
            if (c.fd >= 0) fds[count++] = {c.fd, POLLIN, 0};
        if (status_fd_ >= 0) fds[count++] = {status_fd_, POLLIN, 0};
        if (!exited_ && child_pidfd_ >= 0) fds[count++] = {child_pidfd_, POLLIN, 0};
        auto until = exited_            ? drain_deadline_
                     : kill_stage_ == 0 ? std::min({deadline_, tree_cpu_.next_check(), output_.next_check()})
                     : kill_stage_ == 1 ? killed_at_ + gentle
                     : kill_stage_ == 2 ? killed_at_ + hard
                                        : now + std::chrono::milliseconds(100);
        auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count() + 1;
        // Without a pidfd the child's exit is only seen by polling waitid.
        long long cap_ms = child_pidfd_ >= 0 ? 1000 : 20;
        int timeout = static_cast<int>(std::clamp<long long>(wait_ms, 0, cap_ms));
        int ready = ::poll(fds.data(), count, timeout);
        return !(ready < 0 && errno != EINTR);
    }

    // bwrap's --json-status-fd names the sandbox's pid 1 ("child-pid"), which
    // a pidfd then pins for the kill steps.
    void read_status() {
        if (status_fd_ < 0) return;
        char buffer[4096];
        ssize_t n;
        while ((n = ::read(status_fd_, buffer, sizeof buffer)) > 0) status_text_.append(buffer, n);
        if (n == 0) close_fd(status_fd_);
        auto at = status_text_.find("\"child-pid\":");
        if (init_pidfd_ < 0 && at != std::string::npos) {
            long child = std::strtol(status_text_.c_str() + at + 12, nullptr, 10);
            if (child > 0) {
                init_pid_ = static_cast<pid_t>(child);
                init_pidfd_ = open_pidfd(init_pid_);
            }
            if (kill_stage_ > 0) pidfd_kill(init_pidfd_, SIGKILL);
        }
    }

    void check_exit() {
        if (exited_) return;
        siginfo_t info{};
        // WNOWAIT: seen but not reaped, so its pid (and process group id)
        // stays ours while the rest of the tree is killed.
        if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
            info.si_pid == pid_) {
            exited_ = true;
            end_time_ = Clock::now();
            drain_deadline_ = end_time_ + std::chrono::seconds(2);
            ::kill(-pid_, SIGKILL);
            cgroup_.kill_all();
            tree_cpu_.kill_all();
        }
    }

    SandboxResult& result_;
    RunCgroup& cgroup_;
    const pid_t pid_;
    const bool bwrap_;
    const Clock::time_point start_;
    TreeCpu tree_cpu_;
    OutputBudget output_;
    Capture captures_[2];
    int status_fd_ = -1;
    std::string status_text_;
    int child_pidfd_ = -1;
    int init_pidfd_ = -1;  // bwrap's pid 1 of the sandbox: killing it ends the namespace
    pid_t init_pid_ = 0;
    Clock::time_point deadline_{}, end_time_{}, killed_at_{}, drain_deadline_{};
    bool exited_ = false;
    int kill_stage_ = 0;  // how far the killing has gone (kill_step)
};

// The verdict's facts from the reaped status and rusage.
void read_outcome(SandboxResult& result, int wstatus, const rusage& usage, const RunCgroup& cgroup, bool bwrap,
                  rlim_t cpu_limit) {
    result.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    result.peak_rss_bytes = static_cast<std::size_t>(std::max(0L, usage.ru_maxrss)) * 1024;
    if (WIFEXITED(wstatus)) {
        result.exited = true;
        result.exit_code = WEXITSTATUS(wstatus);
        if (bwrap && result.exit_code > 128 && result.exit_code < 128 + NSIG) {
            result.exited = false;
            result.signal = result.exit_code - 128;
            result.exit_code = -1;
        } else if (bwrap && result.exit_code == 1 && result.stderr_text.rfind("bwrap: ", 0) == 0) {
            // bwrap itself failed (a mount, or exec of a command not visible inside).
            result.started = false;
            result.error = result.stderr_text.substr(0, result.stderr_text.find('\n'));
        }
    } else if (WIFSIGNALED(wstatus)) {
        result.signal = WTERMSIG(wstatus);
    }
    result.file_size_exceeded = result.signal == SIGXFSZ;
    result.memory_exceeded = cgroup.oom_killed();
    // SIGKILL at the hard CPU limit (soft + 1 s): rusage runs a little behind
    // the scheduler's count that the limit uses, hence the margin. (No CPU
    // limit in SandboxMode::none: cpu_limit 0.)
    if (result.signal == SIGXCPU ||
        (cpu_limit > 0 && result.signal == SIGKILL && !result.memory_exceeded &&
         result.cpu_seconds >= static_cast<double>(cpu_limit + 1) - 0.5))
        result.timed_out = true;
    result.process_limit_hit = cgroup.pids_max_hit();
}

std::string cpu_description(CpuIsolation mode, const RunCgroup& cgroup) {
    if (mode == CpuIsolation::off) return "CPU time per process only";
    return fmt::format("CPU time of the whole tree (from {}){}",
                       mode == CpuIsolation::automatic && cgroup.counts_cpu() ? "the cgroup" : "/proc",
                       cgroup.shares_cpu() ? ", a CPU group of its own" : "");
}

SandboxResult run_with(const SandboxSpec& spec, const Probe& probe) {
    SandboxResult result;
    result.mode = spec.mode.value_or(probe.mode);
    const bool bwrap = result.mode == SandboxMode::bubblewrap;
    const bool trusted = result.mode == SandboxMode::none;
    if (bwrap && probe.bwrap.empty()) return fail_early(result, "bubblewrap asked for, but " + probe.why_not);
    RunPaths paths;
    if (std::string problem = resolve_paths(spec, paths); !problem.empty()) return fail_early(result, problem);

    // Held until the run's last process is gone (declared before the cgroup).
    const RunUidSlot slot;
    if (!slot.ok()) return fail_early(result, "more than 1000 runs at once in one grader");
    ChildPlan plan;
    plan.parent = ::getpid();
    // A root bwrap (no unprivileged user namespaces) needs its privileges.
    plan.drop_uid = !trusted && probe.root && !(bwrap && probe.bwrap_as_root);
    // One uid per run in flight (run_uid.h), so that RLIMIT_NPROC, which
    // counts per uid, is not shared between runs graded in parallel.
    plan.uid = plan.gid = static_cast<uid_t>(
        200000000u + (static_cast<unsigned>(::getpid()) % 100000u) * RunUidSlot::count + slot.slot());
    if (plan.drop_uid)
        if (std::string problem = hand_to_uid(paths.output_dir, spec.output_dir_tree, plan.uid, plan.gid);
            !problem.empty())
            return fail_early(result, problem);

    std::vector<std::string> enforced = {bwrap ? "bubblewrap" : trusted ? "none (a trusted tool)" : "rlimits only"};
    RunCgroup cgroup;
    rlim_t cpu_limit = 0;
    if (!trusted) {
        if (cgroup.create(probe.cgroups, spec.limits, unique_name("gfx-sandbox-"), bwrap ? 3 : 0,
                          spec.cpu_isolation == CpuIsolation::automatic)) {
            plan.cgroup_procs = cgroup.procs_files();
            enforced.push_back(probe.cgroups.describe());
        } else {
            enforced.push_back(probe.cgroups.version ? "no cgroup (cannot create this run's)"
                                                     : probe.cgroups.describe());
        }
        cpu_limit = plan_rlimits(plan, spec.limits, spec.allow_gpu || spec.no_address_limit, bwrap,
                                 cgroup.limits_processes());
        enforced.push_back(cpu_description(spec.cpu_isolation, cgroup));
        enforced.push_back(plan.drop_uid ? fmt::format("uid {} (RLIMIT_NPROC applies)", plan.uid)
                                         : "own uid (RLIMIT_NPROC not set)");
    }
    result.enforced = fmt::format("{}", fmt::join(enforced, ", "));
    plan_command(plan, spec, probe, bwrap, paths);

    Pipes pipes;
    const auto start = Clock::now();
    pid_t pid = -1;
    if (std::string problem = start_child(plan, bwrap, spec.stderr_to_stdout, pipes, pid); !problem.empty())
        return fail_early(result, problem);
    result.started = true;
    rusage usage{};
    // The tree's bound is a second above the limit, like a process's hard
    // one: a lone process still meets its SIGXCPU (at the soft limit) first.
    const double tree_cpu_limit = trusted ? 0 : sane_seconds(spec.limits.cpu_seconds, 0) + 1;
    Watch watch(spec, result, cgroup, pipes, pid, bwrap, start, tree_cpu_limit,
                plan.drop_uid ? static_cast<long>(plan.uid) : -1, paths.output_dir);
    int wstatus = watch.run(usage);
    read_outcome(result, wstatus, usage, cgroup, bwrap, cpu_limit);
    result.cpu_seconds = std::max(result.cpu_seconds, watch.tree_cpu_seconds());
    return result;
}

}  // namespace

SandboxMode sandbox_mode() { return the_probe().mode; }

std::string sandbox_description() {
    const Probe& p = the_probe();
    std::string uid = p.root ? "an unprivileged uid per run (RLIMIT_NPROC applies)"
                             : "the grader's own uid (no RLIMIT_NPROC)";
    if (p.mode == SandboxMode::bubblewrap) {
        return fmt::format(
            "bubblewrap: no network, own pid/ipc/uts/user namespaces, read-only system and "
            "build, only the output folder writable, private /tmp{}; {}; CPU time of the whole "
            "tree; rlimits on CPU, address space, file size; {}",
            p.bwrap_as_root ? " (bwrap as root: no unprivileged user namespaces)" : "",
            p.cgroups.describe(), uid);
    }
    return fmt::format(
        "rlimits only ({}): CPU, address space, file size, process group kill; {}; {}; "
        "no file system or network isolation",
        p.why_not, p.cgroups.describe(), uid);
}

SandboxResult run_sandboxed(const SandboxSpec& spec) { return run_with(spec, the_probe()); }

std::string isolation_problem() {
    const Probe& p = the_probe();
    return p.mode == SandboxMode::bubblewrap ? "" : p.why_not;
}

namespace {

std::string first_line_of(const std::string& text) { return text.substr(0, text.find('\n')); }

// The kernel's switches for user namespaces, as "name=value" ("" where absent).
std::string userns_settings() {
    std::string out;
    for (const char* file : {"/proc/sys/user/max_user_namespaces", "/proc/sys/kernel/unprivileged_userns_clone"}) {
        std::string value = first_line_of(read_text(file));
        if (value.empty()) continue;
        out += (out.empty() ? "" : ", ") + fs::path(file).filename().string() + "=" + value;
    }
    return out.empty() ? "no sysctl visible" : out;
}

std::string bwrap_version(const Probe& p) {
    if (p.bwrap.empty()) return "";
    SandboxSpec spec;
    spec.argv = {p.bwrap, "--version"};
    spec.mode = SandboxMode::none;
    char scratch[] = "/tmp/gfx-sandbox-doctor-XXXXXX";
    if (!::mkdtemp(scratch)) return "";
    spec.output_dir = scratch;
    spec.limits.wall_seconds = 10;
    SandboxResult r = run_with(spec, p);
    std::error_code ignored;
    fs::remove_all(scratch, ignored);
    return first_line_of(r.stdout_text);
}

}  // namespace

std::vector<EnforcementItem> sandbox_enforcement() {
    const Probe& p = the_probe();
    const bool bwrap = p.mode == SandboxMode::bubblewrap;
    std::vector<EnforcementItem> items;
    const std::string version = bwrap_version(p);
    items.push_back({"bubblewrap", bwrap,
                     bwrap ? fmt::format("{} ({}) runs a trial command", p.bwrap, version.empty() ? "?" : version)
                           : p.why_not});
    items.push_back({"user namespaces", bwrap && !p.bwrap_as_root,
                     (bwrap && !p.bwrap_as_root ? "unprivileged ones work"
                      : bwrap                   ? "no unprivileged ones: bwrap runs as root"
                                                : "not usable by bubblewrap") +
                         std::string(" (") + userns_settings() + ")"});
    items.push_back({"file isolation", bwrap,
                     bwrap ? "each run sees the system, its allowlisted folders and its output folder only"
                           : "none: a run reads whatever the grader's user can"});
    items.push_back({"system files", bwrap,
                     bwrap ? "/usr, and of /etc only: " + etc_visible_paths()
                           : "all of /etc and the rest of the machine"});
    items.push_back({"network isolation", bwrap,
                     bwrap ? "own network namespace: no route out, not even to the host's loopback" : "none: a run reaches the network"});
    items.push_back({"cgroups", p.cgroups.version != 0 && !p.cgroups.memory_not_charged, p.cgroups.describe()});
    items.push_back({"rlimits", true, "CPU, address space, file size, core dumps per process"});
    items.push_back({"own uid per run", p.root && !(bwrap && p.bwrap_as_root),
                     p.root ? (bwrap && p.bwrap_as_root ? "no: bwrap keeps root's uid (it needs its privileges)"
                                                        : "an unprivileged uid per run, RLIMIT_NPROC applies")
                            : "the grader's own uid (not root: it cannot switch); RLIMIT_NPROC not set"});
    return items;
}

}  // namespace gfx::grade
