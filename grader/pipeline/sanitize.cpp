#include "pipeline/sanitize.h"

#include <fmt/format.h>
#include <gfx/files.h>

#include <algorithm>
#include <regex>
#include <sstream>

#include "pipeline/compiler_log.h"
#include "report/lines.h"
#include "sandbox/sandbox.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

constexpr int max_reruns_per_lab = 4;
constexpr std::size_t max_frames = 12;

std::string rewritten(std::string line, const std::vector<std::string>& from,
                      const std::vector<std::string>& to) {
    for (std::size_t i = 0; i < from.size(); ++i)
        for (std::size_t at = line.find(from[i]); at != std::string::npos;
             at = line.find(from[i], at + to[i].size()))
            line.replace(at, from[i].size(), to[i]);
    return line;
}

// "    #3 0x55d0c4 in zbuffer::clear_depth(...) /path/zbuffer.cpp:57" without
// the address; false for the frames of the system's start-up code.
bool frame_line(const std::string& line, std::string& out) {
    static const std::regex frame(R"(^\s*#(\d+) 0x[0-9a-f]+ (in )?(.*)$)");
    std::smatch m;
    if (!std::regex_match(line, m, frame)) return false;
    std::string what = m[3];
    // The standard library's and the runtime's own frames say nothing to a student.
    if (what.rfind("std::", 0) == 0 || what.rfind("__", 0) == 0 || what.rfind("_start", 0) == 0 ||
        what.find("libsanitizer") != std::string::npos ||
        what.find("libasan") != std::string::npos || what.find("libubsan") != std::string::npos ||
        what.find("libc.so") != std::string::npos)
        return false;
    // A frame without line information names the binary and an offset: drop them.
    what = std::regex_replace(what, std::regex(R"( \([^()]*\+0x[0-9a-f]+\)$)"), "");
    out = "    #" + std::string(m[1]) + " " + what;
    return true;
}

// Where a report starts: ASan's "==PID==ERROR: ..." or UBSan's "runtime error:".
bool report_start(const std::string& line) {
    return (line.find("==ERROR: ") != std::string::npos &&
            line.find("Sanitizer") != std::string::npos) ||
           line.find(": runtime error: ") != std::string::npos;
}

}  // namespace

bool needs_diagnosis(const CaseResult& c) {
    return c.verdict == Verdict::crashed && c.message.rfind("killed by signal", 0) == 0;
}

std::string first_sanitizer_error(const std::string& stderr_text,
                                  const std::vector<std::string>& from,
                                  const std::vector<std::string>& to) {
    const std::vector<std::string> lines = lines_of(stderr_text);
    std::size_t i = 0;
    while (i < lines.size() && !report_start(lines[i])) ++i;
    if (i == lines.size()) return "";
    std::string out;
    // An assertion's own message comes just before ASan's report of the abort.
    if (i > 0 && lines[i - 1].find("Assertion") != std::string::npos)
        out += rewritten(lines[i - 1], from, to) + "\n";
    // The header without ASan's "==PID==" prefix.
    std::string head = std::regex_replace(lines[i], std::regex(R"(^==\d+==)"), "");
    head = std::regex_replace(head, std::regex(R"( at pc 0x[0-9a-f]+ bp 0x[0-9a-f]+ sp 0x[0-9a-f]+)"), "");
    out += rewritten(head, from, to) + "\n";
    // The first stack (and, for ASan, the "located ... allocated by" one).
    std::size_t frames = 0, blank_runs = 0;
    for (std::size_t k = i + 1; k < lines.size() && blank_runs < 2; ++k) {
        std::string frame;
        if (lines[k].empty()) {
            ++blank_runs;
            continue;
        }
        if (lines[k].rfind("SUMMARY:", 0) == 0 ||
            lines[k].find("Shadow bytes") != std::string::npos)
            break;
        if (frame_line(lines[k], frame)) {
            if (frames++ < max_frames) out += rewritten(frame, from, to) + "\n";
        } else if (lines[k].rfind("    #", 0) != 0) {
            out += rewritten(lines[k], from, to) + "\n";
        }
    }
    return out;
}

namespace {

// The rerun of one case with the sanitized binary: the case's sandbox, with
// no address-space limit (ASan reserves terabytes of shadow memory, unused),
// memory bounded by the cgroup.
std::string rerun_sanitized(const GradeOptions& o, const CaseSpec& spec, const fs::path& binary,
                            const std::vector<std::string>& from,
                            const std::vector<std::string>& to) {
    const fs::path run_dir = o.work_root / "runs" / unique_name("asan-");
    fs::create_directories(run_dir);
    SandboxSpec sb = case_sandbox(spec, binary, run_dir, run_dir / ("student." + spec.format));
    sb.no_address_limit = true;
    sb.env["ASAN_OPTIONS"] =
        "detect_leaks=0:handle_abort=1:handle_segv=1:symbolize=1:allocator_may_return_null=1";
    sb.env["UBSAN_OPTIONS"] = "print_stacktrace=1:halt_on_error=1";
    sb.limits.cpu_seconds = spec.timeout_s * 5 + 10;
    sb.limits.wall_seconds = sb.limits.cpu_seconds * 1.5;
    sb.limits.memory_bytes = static_cast<std::size_t>((spec.memory_mb * 3 + 512) * 1024 * 1024);
    sb.limits.max_output_file_bytes = std::size_t(512) << 20;
    apply_sandbox_defaults(o, sb);
    const SandboxResult run = run_sandboxed(sb);
    std::error_code ec;
    fs::remove_all(run_dir, ec);
    if (!run.started) return "the sanitized rerun could not start: " + run.error;
    const std::string found = first_sanitizer_error(run.stderr_text, from, to);
    if (!found.empty()) return found;
    if (run.timed_out) return "the sanitized rerun timed out before any sanitizer error";
    return run.exited
               ? fmt::format("the sanitized rerun found no memory error (it exited {})",
                             run.exit_code)
               : fmt::format("the sanitized rerun found no memory error (killed by signal {})",
                             run.signal);
}

}  // namespace

void diagnose_crashes(const GradeOptions& o, const std::vector<LabManifest>& manifests,
                      const SubmissionLayout& layout, const fs::path& snapshot,
                      const fs::path& build_root, SubmissionResult& result) {
    for (std::size_t i = 0; i < result.labs.size() && i < manifests.size(); ++i) {
        LabResult& lab = result.labs[i];
        if (std::none_of(lab.cases.begin(), lab.cases.end(), needs_diagnosis)) continue;
        std::string log;
        const fs::path binary =
            build_sanitized_lab(o, lab.lab, snapshot, build_root / lab.lab, log);
        // Paths as the student knows them: their file in the submission, the given code in labs/.
        const std::vector<std::string> from{(snapshot / lab.lab).string() + "/",
                                            o.repo.string() + "/"};
        const std::vector<std::string> to{layout.prefix + lab.lab + "/", ""};
        int reruns = 0;
        for (CaseResult& c : lab.cases) {
            if (!needs_diagnosis(c)) continue;
            const CaseSpec* spec = manifests[i].find_case(c.name);
            if (binary.empty()) {
                const std::string first = first_compiler_error(log);
                c.diagnosis =
                    "the sanitized build failed: " + (first.empty() ? log.substr(0, 2000) : first);
            } else if (spec && reruns++ < max_reruns_per_lab) {
                c.diagnosis = rerun_sanitized(o, *spec, binary, from, to);
            }
        }
    }
}

}  // namespace gfx::grade
