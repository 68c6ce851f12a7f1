// Cases that the labs' untouched stubs pass (grade.h, stubs_pass). A stub
// returns a neutral value (no pixel, the input colour, zero); where a case's
// reference is that neutral output (an all-black input, sigma 0, a field of
// view of 0), the stubs draw the reference, and a submission's image there
// proves nothing, however its file differs from the stub (a cosmetic change,
// the GFX_TODO line deleted or redefined). The grader renders each case once
// on the labs' own stubs, cached by the stub binary's hash and the case's
// flags as the references are, and compares that image with the reference by
// the case's tolerances; what it does with the answer is run_case's (a stub
// reached) and stub_credit.h's (the case counts only beside a companion).
#include <gfx/files.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <map>
#include <mutex>
#include <optional>

#include "pipeline/grade.h"
#include "pipeline/hash.h"
#include "report/files.h"
#include "sandbox/sandbox.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

// A file's SHA-256, once per run and path: the stub binaries and the
// references, which do not change while the grader runs.
std::string file_hash(const fs::path& file) {
    static std::mutex mutex;
    static std::map<std::string, std::string> hashes;
    std::lock_guard lock(mutex);
    auto it = hashes.find(file.string());
    if (it == hashes.end()) it = hashes.emplace(file.string(), sha256_file(file)).first;
    return it->second;
}

// Runs the stubs on one case, in the case's sandbox, into `out_file`: true
// when they exited 0 or 3 (a stub reached) and wrote an image.
bool render_stubs(const GradeOptions& o, const fs::path& binary, const CaseSpec& spec, const fs::path& out_file) {
    fs::create_directories(out_file.parent_path());
    const fs::path run_dir = o.work_root / "runs" / unique_name("stubs-");
    fs::create_directories(run_dir);
    const fs::path produced = run_dir / ("stubs." + spec.format);
    SandboxSpec sb = case_sandbox(spec, binary, run_dir, produced);
    sb.limits.cpu_seconds = std::max(60.0, spec.timeout_s * 3);
    sb.limits.wall_seconds = sb.limits.cpu_seconds * 2;
    sb.limits.memory_bytes = static_cast<std::size_t>(std::max(spec.memory_mb, 2048.0) * 1024 * 1024);
    sb.limits.max_output_file_bytes = std::size_t(1) << 30;
    apply_sandbox_defaults(o, sb);
    const SandboxResult r = run_sandboxed(sb);
    std::error_code ec;
    const bool wrote = r.started && r.exited && (r.exit_code == 0 || r.exit_code == 3) && fs::exists(produced, ec);
    bool kept = false;
    if (wrote) {
        try {
            write_atomically(out_file, [&](const fs::path& tmp) {
                fs::copy_file(produced, tmp, fs::copy_options::overwrite_existing);
            });
            kept = true;
        } catch (const std::exception&) {
        }
    }
    fs::remove_all(run_dir, ec);
    return kept;
}

// The key of a case's stub run: the stub binary and the case's flags.
std::string stub_run_key(const fs::path& binary, const CaseSpec& spec) {
    std::string key_text = "stubs\n" + file_hash(binary);
    for (const std::string& a : case_arguments(spec)) key_text += "\n" + a;
    return sha256_hex(key_text + "\n" + spec.format);
}

// The stubs' image of a case, through the cache (WORK/stub-cache/KEY.FORMAT
// and KEY.json, which records whether they wrote one): empty when they did not.
fs::path cached_stub_image(const GradeOptions& o, const fs::path& binary, const CaseSpec& spec, const std::string& key) {
    const fs::path dir = o.work_root / "stub-cache";
    const fs::path image = dir / (key + "." + spec.format), meta = dir / (key + ".json");
    std::error_code ec;
    if (fs::exists(meta, ec)) {
        try {
            const bool wrote = nlohmann::json::parse(read_file(meta)).at("image").get<bool>();
            if (!wrote) return {};
            if (fs::exists(image, ec)) return image;
        } catch (const std::exception&) {
        }
    }
    const bool wrote = render_stubs(o, binary, spec, image);
    write_file_atomic(meta, nlohmann::json{{"case", spec.name}, {"image", wrote}}.dump());
    return wrote ? image : fs::path();
}

bool stub_image_passes(const fs::path& image, const CaseSpec& spec, const GradedImage& reference) {
    if (image.empty()) return false;
    try {
        const ImageInfo info = read_image_info(image);
        if (info.width != reference.rgb.width() || info.height != reference.rgb.height()) return false;
        return image_passes(spec, load_graded_image(image), reference);
    } catch (const std::exception&) {
        return false;  // not an image the grader reads: it passes nothing
    }
}

// What the stubs' verdict is judged by besides the images: the case's
// tolerances (image_passes), so that a verdict cached before `gfx-grade
// tolerance` or an edit of lab.toml is not read back after it.
std::string tolerance_key(const Tolerance& t) {
    const auto opt = [](const std::optional<double>& v) { return v ? fmt::format("{}", *v) : std::string("-"); };
    return fmt::format("tolerance {} {} {} {} {} {}", t.tolerance, t.max_fail_share, t.hard_max, opt(t.min_psnr),
                       opt(t.min_ssim), opt(t.max_flip_mean));
}

}  // namespace

// The verdict is cached too, in WORK/stub-cache/KEY.verdict.json, keyed by the
// stub run, the case's tolerances and the reference file's content (and once per run in memory):
// every case of every submission asks, and a comparison (FLIP, SSIM) costs
// more than reading it back.
bool stubs_pass(const GradeOptions& o, const std::string& lab, const CaseSpec& spec, const GradedImage& reference,
                const fs::path& reference_file) {
    const fs::path binary = build_stubs(o, lab);
    const std::string run_key = stub_run_key(binary, spec);
    static std::mutex mutex;
    static std::map<std::string, bool> known;  // run key + tolerances + reference path: once per run
    const std::string judged_by = tolerance_key(spec.tolerance);
    const std::string memo_key = run_key + "\n" + judged_by + "\n" + reference_file.string();
    {
        std::lock_guard lock(mutex);
        if (auto it = known.find(memo_key); it != known.end()) return it->second;
    }
    const fs::path verdict = o.work_root / "stub-cache" /
                             (sha256_hex(run_key + "\n" + judged_by + "\n" + file_hash(reference_file)) + ".verdict.json");
    std::optional<bool> passes;
    std::error_code ec;
    if (fs::exists(verdict, ec)) {
        try {
            passes = nlohmann::json::parse(read_file(verdict)).at("passes").get<bool>();
        } catch (const std::exception&) {
        }
    }
    if (!passes) {
        passes = stub_image_passes(cached_stub_image(o, binary, spec, run_key), spec, reference);
        write_file_atomic(verdict, nlohmann::json{{"case", spec.name}, {"passes", *passes}}.dump());
    }
    std::lock_guard lock(mutex);
    known[memo_key] = *passes;
    return *passes;
}

}  // namespace gfx::grade
