#include <gfx/error.h>
#include <gfx/files.h>
#include <gfx/image.h>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "metrics/compare.h"
#include "report/files.h"
#include "pipeline/grade.h"
#include "pipeline/hash.h"
#include "sandbox/sandbox.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> parse_todos(const std::string& stderr_text) {
    std::vector<std::string> out;
    std::istringstream in(stderr_text);
    std::string line;
    const std::string prefix = "not implemented: ";
    while (std::getline(in, line))
        if (line.rfind(prefix, 0) == 0 && out.size() < 50) out.push_back(line.substr(prefix.size(), 200));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

// The lab's own findings: its stderr lines that start "note: " (at most 10,
// each at most 300 bytes).
std::vector<std::string> parse_notes(const std::string& stderr_text) {
    std::vector<std::string> out;
    std::istringstream in(stderr_text);
    std::string line;
    while (std::getline(in, line) && out.size() < 10)
        if (line.rfind("note: ", 0) == 0) out.push_back(line.substr(0, 300));
    return out;
}

std::string last_lines(const std::string& s, std::size_t max_bytes) {
    return s.size() <= max_bytes ? s : s.substr(s.size() - max_bytes);
}

ImageRgba8 preview_of(const ImageRgbF& img) {
    // Reinhard then sRGB: only for looking at HDR results in the report.
    auto tm = [](float v) {
        if (std::isnan(v)) return 0.0f;
        if (std::isinf(v)) return v > 0 ? 1.0f : 0.0f;
        return v > 0 ? srgb_encode(v / (1.0f + v)) : 0.0f;
    };
    ImageRgba8 out(img.width(), img.height());
    for (std::size_t i = 0; i < img.pixels().size(); ++i) {
        const RgbF& p = img.pixels()[i];
        out.pixels()[i] = {to_unorm8(tm(p.r)), to_unorm8(tm(p.g)), to_unorm8(tm(p.b)), 255};
    }
    return out;
}

double golden_seconds(const fs::path& references_root, const std::string& lab, const std::string& case_name) {
    fs::path manifest = references_root / lab / "MANIFEST.json";
    std::error_code ec;
    if (!fs::exists(manifest, ec)) return 0;
    try {
        auto j = nlohmann::json::parse(read_file(manifest));
        return j.at("cases").at(case_name).value("seconds", 0.0);
    } catch (const std::exception&) {
        return 0;
    }
}

}  // namespace

fs::path cached_reference(const GradeOptions& o, const fs::path& binary, const CaseSpec& spec, double& seconds) {
    static std::mutex mutex;  // the same solution binary is hashed once per run
    static std::map<std::string, std::string> binary_hashes;
    std::string bin_hash;
    {
        std::lock_guard lock(mutex);
        auto it = binary_hashes.find(binary.string());
        if (it == binary_hashes.end())
            it = binary_hashes.emplace(binary.string(), sha256_file(binary)).first;
        bin_hash = it->second;
    }
    std::string key_text = bin_hash;
    for (const std::string& a : case_arguments(spec)) key_text += "\n" + a;
    std::string key = sha256_hex(key_text + "\n" + spec.format);
    fs::path dir = o.work_root / "reference-cache";
    fs::path image = dir / (key + "." + spec.format);
    fs::path meta = dir / (key + ".json");
    std::error_code ec;
    if (fs::exists(image, ec) && fs::exists(meta, ec)) {
        try {
            seconds = nlohmann::json::parse(read_file(meta)).value("seconds", 0.0);
            return image;
        } catch (const std::exception&) {
        }
    }
    seconds = render_reference(o, binary, spec, image);
    write_file_atomic(meta, nlohmann::json{{"case", spec.name}, {"seconds", seconds}}.dump());
    return image;
}

namespace {

void copy_into(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
}

// The reference image of a case (live from the solution through the cache,
// or the golden image), copied into the case's report folder; `problem` says
// why there is none.
struct Reference {
    GradedImage image;
    fs::path file;  // where it was read from
    std::string problem;
};

Reference load_reference(const GradeOptions& o, const CaseSpec& spec, const fs::path& reference_binary,
                         const fs::path& case_dir, const std::string& rel, CaseResult& out) {
    const std::string ext = "." + spec.format;
    Reference ref;
    fs::path reference;
    std::error_code ec;
    try {
        if (!reference_binary.empty()) {
            reference = cached_reference(o, reference_binary, spec, out.reference_seconds);
        } else {
            reference = o.references_root / out.lab / (spec.name + ext);
            out.reference_seconds = golden_seconds(o.references_root, out.lab, spec.name);
            if (!fs::exists(reference, ec))
                ref.problem = "no reference image " + reference.string() + " (run gfx-grade bless)";
        }
    } catch (const std::exception& e) {
        ref.problem = e.what();
    }
    if (!ref.problem.empty()) return ref;
    try {
        ref.image = load_graded_image(reference);
        ref.file = reference;
        copy_into(reference, case_dir / ("reference" + ext));
        if (spec.format != "png") save_png(case_dir / "reference.png", preview_of(ref.image.rgb));
        out.reference_image = rel + "reference.png";
    } catch (const std::exception& e) {
        ref.problem = e.what();
    }
    return ref;
}

// The disk a case's output folder may take: its image twice over (the lab
// writes a temporary beside it) at up to 16 bytes a pixel, and 16 MiB for
// the rest; more is a disk filler. A case without a size counts 2048 x 2048.
std::size_t output_folder_limit(const CaseSpec& spec) {
    const std::size_t pixels = spec.width > 0 && spec.height > 0
                                   ? static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height)
                                   : std::size_t(2048) * 2048;
    return (std::size_t(16) << 20) + 32 * pixels;
}

// A signal's name ("SIGSEGV"), from glibc's table: strsignal is not
// thread-safe, and cases run in parallel.
std::string signal_name(int signal) {
    const char* abbrev = sigabbrev_np(signal);
    return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

// The most bytes an image file of w x h takes in any of the formats read:
// 16 a pixel (RGBA in 32-bit floats, the widest), 16 a row (PNG's filter
// bytes, EXR's line offsets), 64 KiB of header. More is padding (after a
// PNG's IEND, a PFM's last pixel) that the report folder and the images
// report.html embeds would keep, case after case.
std::uintmax_t max_image_file_bytes(int w, int h) {
    return (std::uintmax_t(64) << 10) + 16 * static_cast<std::uintmax_t>(w) * static_cast<std::uintmax_t>(h) +
           16 * static_cast<std::uintmax_t>(h);
}

// The student's image, its size checked against the reference's before a
// pixel is decoded (a small PNG can declare 16384 x 16384), and its file
// against that size: false with the verdict set when it is not there, not an
// image, not that size or padded.
bool read_student_image(const fs::path& file, const std::optional<std::pair<int, int>>& expected, CaseResult& out,
                        GradedImage& student) {
    std::error_code ec;
    auto status = fs::symlink_status(file, ec);
    auto fail = [&](Verdict v, std::string message) {
        out.verdict = v;
        out.message = std::move(message);
        out.points = 0;
        return false;
    };
    if (ec || !fs::is_regular_file(status)) return fail(Verdict::missing_output, "exited 0 but wrote no image");
    try {
        const ImageInfo info = read_image_info(file);
        if (expected && (info.width != expected->first || info.height != expected->second))
            return fail(Verdict::wrong, fmt::format("image is {}x{}, the reference is {}x{}", info.width,
                                                    info.height, expected->first, expected->second));
        const std::uintmax_t bytes = fs::file_size(file), most = max_image_file_bytes(info.width, info.height);
        if (bytes > most)
            return fail(Verdict::bad_output, fmt::format("the image file takes {} bytes, more than any {}x{} image "
                                                         "needs ({} at most): something follows the image",
                                                         bytes, info.width, info.height, most));
        student = load_graded_image(file);
    } catch (const std::exception& e) {
        return fail(Verdict::bad_output, e.what());
    }
    return true;
}

// The student's run, in a fresh folder that is the only thing it may write:
// its image into `student` (and the report folder) when it wrote one of the
// `expected` size, else false with the verdict set. A run that reached a
// GFX_TODO stub (exit 3) and still wrote an image goes on to be compared
// (run_case decides); `stub_reached` says so.
bool run_student(const GradeOptions& o, const CaseSpec& spec, const fs::path& student_binary,
                 const std::optional<std::pair<int, int>>& expected, const fs::path& case_dir,
                 const std::string& rel, CaseResult& out, GradedImage& student, bool& stub_reached) {
    const std::string ext = "." + spec.format;
    fs::path run_dir = o.work_root / "runs" / unique_name();
    fs::create_directories(run_dir);
    fs::path student_out = run_dir / ("student" + ext);
    SandboxSpec sb = case_sandbox(spec, student_binary, run_dir, student_out);
    sb.limits.cpu_seconds = spec.timeout_s;
    sb.limits.wall_seconds = spec.timeout_s * 1.5 + 1;
    sb.limits.memory_bytes = static_cast<std::size_t>(spec.memory_mb * 1024 * 1024);
    sb.limits.max_output_dir_bytes = output_folder_limit(spec);
    sb.limits.max_output_file_bytes = std::min(std::size_t(512) << 20, sb.limits.max_output_dir_bytes);
    apply_sandbox_defaults(o, sb);
    SandboxResult run = run_sandboxed(sb);
    out.student_seconds = run.wall_seconds;
    out.stderr_tail = last_lines(run.stderr_text, 4000);
    out.todos = parse_todos(run.stderr_text);
    out.notes = parse_notes(run.stderr_text);

    std::error_code ec;
    auto finish = [&](Verdict v, std::string message) {
        out.verdict = v;
        out.message = std::move(message);
        out.points = 0;
        fs::remove_all(run_dir, ec);
        return false;
    };
    if (!run.started) return finish(Verdict::crashed, "could not start: " + run.error);
    if (run.output_dir_exceeded)
        return finish(Verdict::crashed, fmt::format("stopped: it wrote more than {} MiB into its output folder, the "
                                                    "limit for this case's image",
                                                    sb.limits.max_output_dir_bytes >> 20));
    if (run.timed_out)
        return finish(Verdict::timed_out, fmt::format("stopped after {:.1f} s (limit {:.0f} s of CPU, {:.0f} s of wall time)",
                                                      run.wall_seconds, sb.limits.cpu_seconds, sb.limits.wall_seconds));
    if (!run.exited)
        return finish(Verdict::crashed, fmt::format("killed by signal {} ({}){}", run.signal, signal_name(run.signal),
                                                    run.memory_exceeded ? ", out of memory" : ""));
    stub_reached = run.exit_code == 3;
    if (run.exit_code != 0 && !stub_reached) {
        std::string why = run.stderr_text.substr(0, run.stderr_text.find('\n'));
        if (why.size() > 300) why = why.substr(0, 300);
        return finish(Verdict::crashed, fmt::format("exit code {}{}{}", run.exit_code, why.empty() ? "" : ": ", why));
    }
    if (!read_student_image(student_out, expected, out, student)) {
        if (stub_reached) return finish(Verdict::not_attempted, "exit code 3: a GFX_TODO stub was reached");
        return finish(out.verdict, out.message);
    }
    copy_into(student_out, case_dir / ("student" + ext));
    if (spec.format != "png") save_png(case_dir / "student.png", preview_of(student.rgb));
    out.student_image = rel + "student.png";
    fs::remove_all(run_dir, ec);
    return true;
}

// out.stubs_pass: whether the labs' own stubs pass this case too, for the
// stub judgement below and the credit rule after every case is judged
// (stub_credit.h). Where it cannot be told, a passed case is a grader error
// (whether it counts is not known); a failed one keeps its verdict.
void measure_stubs(const GradeOptions& o, const CaseSpec& spec, const Reference& ref, CaseResult& out) {
    try {
        out.stubs_pass = stubs_pass(o, out.lab, spec, ref.image, ref.file);
    } catch (const std::exception& e) {
        if (out.verdict != Verdict::passed) return;
        out.verdict = Verdict::grader_error;
        out.points = 0;
        out.message = std::string("cannot tell whether the labs' stubs pass this case: ") + e.what();
    }
}

// A run that reached a stub (exit 3) and wrote an image. A stub that shows in
// the image is "not attempted". Where the image passes but the labs' own
// stubs pass the case too (their neutral output is its reference), it proves
// nothing: "not attempted", whatever the file looks like (a cosmetic change to
// the stub, a renamed marker: any stub reached counts). Elsewhere the image
// proves the work: passed, with a note about the marker left in.
void judge_stub_run(CaseResult& out) {
    const std::string stubs = out.todos.empty() ? std::string("GFX_TODO") : fmt::format("{}", fmt::join(out.todos, ", "));
    if (out.verdict == Verdict::passed && out.stubs_pass != true) {
        out.message = "ok; stub marker left in: " + stubs + " reached (remove the GFX_TODO line)";
        return;
    }
    const std::string why = out.verdict == Verdict::passed
                                ? "this case's reference equals what the untouched stubs draw, so its image proves "
                                  "nothing and it counts only once the stub is replaced (once the function is done, "
                                  "remove the GFX_TODO line)"
                                : out.message;
    out.verdict = Verdict::not_attempted;
    out.points = 0;
    out.message = "exit code 3: a GFX_TODO stub was reached (" + stubs + "); " + why;
}

}  // namespace

void run_case(const GradeOptions& o, const CaseSpec& spec, const fs::path& student_binary,
              const fs::path& reference_binary, const fs::path& report_dir, CaseResult& out) {
    fs::path case_dir = report_dir / out.lab / spec.name;
    std::error_code ec;
    fs::remove_all(case_dir, ec);
    fs::create_directories(case_dir);
    const std::string rel = out.lab + "/" + spec.name + "/";

    // The reference first: it is needed for the heat map and the times even
    // when the student's run fails.
    const Reference ref = load_reference(o, spec, reference_binary, case_dir, rel, out);
    if (student_binary.empty()) return;  // build failed: verdict already set
    if (!ref.problem.empty()) {
        // The grader's fault, never the student's "wrong"; the student's
        // code is not run against nothing.
        out.verdict = Verdict::grader_error;
        out.message = "no reference to compare with: " + ref.problem;
        out.points = 0;
        return;
    }
    GradedImage student;
    bool stub_reached = false;
    const std::pair<int, int> expected{ref.image.rgb.width(), ref.image.rgb.height()};
    const bool ran = run_student(o, spec, student_binary, expected, case_dir, rel, out, student, stub_reached);
    if (ran) score_case(spec, student, ref.image, case_dir, rel, out);
    if (!spec.todo.empty() || stub_reached) measure_stubs(o, spec, ref, out);
    if (ran && stub_reached && out.verdict != Verdict::grader_error) judge_stub_run(out);
}

}  // namespace gfx::grade

namespace gfx::grade {

bool case_uses_gpu(const CaseSpec& spec) {
    auto device = spec.params.find("device");
    return device != spec.params.end() && device->second == "gpu";
}

SandboxSpec case_sandbox(const CaseSpec& spec, const fs::path& binary, const fs::path& run_dir,
                         const fs::path& out_file) {
    SandboxSpec sb;
    sb.argv = {binary.string()};
    for (const std::string& a : case_arguments(spec)) sb.argv.push_back(a);
    sb.argv.insert(sb.argv.end(), {"--out", out_file.string()});
    sb.output_dir = run_dir;
    // The binary alone, not its folder: nothing else of a build is in sight.
    // No scene reads a file at run time (inputs are generated, the pipeline
    // lab's bunny is compiled in), so no asset is bound either.
    sb.read_only = {binary};
    sb.env = {{"PATH", "/usr/bin:/bin"}, {"HOME", run_dir.string()}, {"LANG", "C.UTF-8"}};
    sb.allow_gpu = case_uses_gpu(spec);
    return sb;
}

void apply_sandbox_defaults(const GradeOptions& o, SandboxSpec& spec) {
    if (o.unsandboxed) spec.mode = SandboxMode::rlimits_only;
}

}  // namespace gfx::grade
