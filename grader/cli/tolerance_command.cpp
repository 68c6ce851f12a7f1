// gfx-grade tolerance LAB: how far correct builds of a lab's solution spread,
// and the bounds each case should have (docs/instructor.md, "Choosing a
// tolerance"). It builds the lab's solution target alone in one build folder
// per variant (WORK/tolerance/<labs root, solutions>/<variant>: reused, so a
// second run only renders): each compiler of --compilers (g++ and clang++)
// at -O0 and -O2, and the lab's second solution (solutions/<lab>/alt/<lab>)
// where there is one. With the grader's own build (the live reference) each
// renders every selected case, hidden ones included, at GFX_THREADS=1 and 2
// (labs that thread read it; the others render the same twice). Each image
// is compared with the case's reference (its golden image, else the live
// solution's) by the metrics the case is graded with, and tolerance.h turns
// the worst over the variants into a proposal. The framework is the grader's
// own build in every variant, as in every grading (students never compile
// it); --whole-build compiles it with each variant's compiler too, as a
// student's own machine does. Nothing is edited: --write prints a patch.
// Exit 0: every case's bounds hold every variant; 1: a bound is too tight,
// or a variant did not build or render; 2: bad input (an unknown lab, no
// solutions, a compiler that is not installed); 3: the grader's own build.
#include <fmt/format.h>
#include <gfx/error.h>
#include <gfx/files.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "cli/tolerance.h"
#include "metrics/compare.h"
#include "pipeline/hash.h"
#include "pipeline/parallel_for.h"
#include "pipeline/work_lock.h"
#include "report/files.h"
#include "sandbox/process.h"

namespace gfx::grade {
namespace fs = std::filesystem;
namespace tol = tolerance;

namespace {

// One build of the lab's solution, and how it was made.
struct Variant {
    std::string name;  // "clang++ -O2"
    std::string id;    // its folder: "clang++-O2"
    std::string cxx, opt;
    fs::path solutions_root;
    fs::path binary;    // empty: it did not build
    std::string error;  // why not
};

fs::path find_in_path(const std::string& program) {
    if (program.find('/') != std::string::npos)
        return fs::exists(program) ? fs::path(program) : fs::path();
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    std::error_code ec;
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && fs::exists(fs::path(dir) / program, ec)) return fs::path(dir) / program;
    return {};
}

std::string last_lines(const std::string& s, std::size_t n) {
    return s.size() > n ? s.substr(s.size() - n) : s;
}

// A value of a configured build folder's CMakeCache.txt ("KEY:TYPE=value").
std::string cache_value(const fs::path& build_dir, const std::string& key) {
    std::istringstream lines(try_read_file(build_dir / "CMakeCache.txt").value_or(""));
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(key + ":", 0) == 0 && line.find('=') != std::string::npos)
            return line.substr(line.find('=') + 1);
    return "";
}

std::vector<std::string> configure_command(const GradeOptions& o, const std::string& lab,
                                           const Variant& v, const fs::path& dir,
                                           const fs::path& framework) {
    const std::string flags =
        "-" + v.opt + " -DNDEBUG";  // only the optimisation differs from a Release build
    return {"cmake",
            "-S",
            o.repo.string(),
            "-B",
            dir.string(),
            "-G",
            "Ninja",
            "-DCMAKE_BUILD_TYPE=Release",
            "-DCMAKE_CXX_COMPILER=" + v.cxx,
            "-DCMAKE_CXX_FLAGS_RELEASE=" + flags,
            "-DCMAKE_C_FLAGS_RELEASE=" + flags,
            "-DGFX_BUILD_TESTS=OFF",
            "-DGFX_BUILD_GRADER=OFF",
            "-DGFX_CUDA=OFF",
            "-DGFX_LABS=" + lab,
            "-DGFX_LABS_ROOT=" + o.labs_root.string(),
            "-DGFX_SUBMISSION_DIR=" + o.labs_root.string(),
            "-DGFX_SOLUTIONS_ROOT=" + v.solutions_root.string(),
            "-DGFX_BUILD_SOLUTIONS=ON",
            "-DGFX_PREBUILT_FRAMEWORK=" + framework.string()};
}

// Configures (unless its folder was configured by the same command) and
// builds solution-<lab> of `v` under `root`; sets binary or error.
void build_variant(const GradeOptions& o, const std::string& lab, const fs::path& root,
                   const fs::path& framework, Variant& v) {
    const fs::path dir = root / v.id;
    WorkFolderLock lock(root / (v.id + ".lock"), "building the solution variant " + v.name);
    const std::vector<std::string> configure = configure_command(o, lab, v, dir, framework);
    std::string text;
    for (const std::string& a : configure) text += a + "\n";
    const fs::path stamp = dir / "gfx-grade-configure.txt";
    std::error_code ec;
    if (try_read_file(stamp) != text || !fs::exists(dir / "build.ninja", ec)) {
        fs::remove(dir / "CMakeCache.txt", ec);  // a new compiler needs a fresh cache
        fs::create_directories(dir);
        ProcessResult conf = run_process(configure, {}, 900);
        if (conf.exit_code != 0) {
            v.error = "configure failed:\n" + last_lines(conf.output, 3000);
            return;
        }
        write_file_atomic(stamp, text);
    }
    ProcessResult b = run_process({"cmake", "--build", dir.string(), "--target", "solution-" + lab,
                                   "-j", std::to_string(std::max(1, o.build_jobs))},
                                  {}, 1800);
    if (b.exit_code != 0) {
        v.error = "build failed:\n" + last_lines(b.output, 3000);
        return;
    }
    v.binary = dir / "bin" / ("solution-" + lab);
}

// The variants to build: each compiler at -O0 and -O2, and the second
// solution with the first compiler at -O2. Bad input for a missing compiler.
std::vector<Variant> variants_to_build(const GradeOptions& o, const ToleranceOptions& t) {
    if (t.compilers.empty()) throw InputError("tolerance: --compilers names no compiler");
    std::vector<Variant> out;
    for (const std::string& cxx : t.compilers) {
        const fs::path found = find_in_path(cxx);
        if (found.empty())
            throw InputError(fmt::format(
                "tolerance: the compiler {} is not installed here (Debian: apt-get install {}, "
                "or tools/setup.sh --test); or leave it out: --compilers g++",
                cxx, cxx.find("clang") != std::string::npos ? "clang" : "g++"));
        const std::string name = fs::path(cxx).filename().string();
        for (const char* opt : {"O0", "O2"})
            out.push_back({name + " -" + opt,
                           name + "-" + opt,
                           found.string(),
                           opt,
                           o.solutions_root,
                           {},
                           {}});
    }
    const fs::path alt = o.solutions_root / t.lab / "alt";
    std::error_code ec;
    if (fs::is_directory(alt / t.lab, ec)) {
        const Variant& first = out[1];  // the first compiler at -O2
        out.push_back({"alt " + first.name, "alt-" + first.id, first.cxx, "O2", alt, {}, {}});
    }
    return out;
}

// One render: a binary at a thread count. The grader's own build is one.
struct Run {
    std::string label;  // "clang++ -O0, 2 threads"
    fs::path binary, dir;
    int threads = 0;
};

// Renders `spec` with `run` into its folder; returns the image, or empty
// with `error` set.
fs::path render(const CaseSpec& spec, const Run& run, std::string& error) {
    const fs::path out = run.dir / (spec.name + "." + spec.format);
    std::vector<std::string> argv{"env", fmt::format("GFX_THREADS={}", run.threads),
                                  run.binary.string()};
    if (run.threads == 0) argv.erase(argv.begin(), argv.begin() + 2);  // the grader's: every core
    for (const std::string& a : case_arguments(spec)) argv.push_back(a);
    argv.insert(argv.end(), {"--out", out.string()});
    // -O0 runs several times slower than the grader's build.
    const ProcessResult r = run_process(argv, {}, std::max(120.0, 6 * spec.timeout_s), 64 << 10);
    std::error_code ec;
    if (r.exit_code == 0 && fs::exists(out, ec)) return out;
    error = fmt::format("{}: {}", run.label,
                        r.timed_out
                            ? std::string("timed out")
                            : fmt::format("exit {}: {}", r.exit_code, last_lines(r.output, 300)));
    return {};
}

// Every run of the grader's build and of the variants that built, at 1 and 2 threads.
std::vector<Run> make_runs(const std::vector<Variant>& variants, const fs::path& grader_binary,
                           const fs::path& renders) {
    std::vector<Run> runs;
    std::vector<std::pair<std::string, fs::path>> builds{{"grader's build", grader_binary}};
    for (const Variant& v : variants)
        if (!v.binary.empty()) builds.emplace_back(v.name, v.binary);
    for (const auto& [name, binary] : builds)
        for (int threads : {1, 2}) {
            std::string id = name + "-t" + std::to_string(threads);
            for (char& ch : id)
                if (ch == ' ' || ch == '\'') ch = '_';
            runs.push_back({fmt::format("{}, {} thread{}", name, threads, threads > 1 ? "s" : ""),
                            binary, renders / id, threads});
        }
    return runs;
}

// A case's reference and every run's image of it.
struct CaseImages {
    fs::path reference;
    std::vector<std::pair<std::string, fs::path>> images;  // run label, image
    std::vector<std::string> problems;
};

CaseImages render_case(const GradeOptions& o, const std::string& lab, const CaseSpec& spec,
                       const std::vector<Run>& runs, const fs::path& renders,
                       const fs::path& grader_binary) {
    CaseImages ci;
    std::string error;
    const fs::path golden = o.references_root / lab / (spec.name + "." + spec.format);
    std::error_code ec;
    if (spec.golden && fs::exists(golden, ec)) {
        ci.reference = golden;
    } else {  // what grading compares with: the grader's build on every core
        ci.reference =
            render(spec, {"the live reference", grader_binary, renders / "reference", 0}, error);
        if (ci.reference.empty()) ci.problems.push_back(error);
    }
    for (const Run& run : runs) {
        const fs::path image = render(spec, run, error);
        if (image.empty())
            ci.problems.push_back(error);
        else
            ci.images.emplace_back(run.label, image);
    }
    return ci;
}

// What an image measures against the reference, by the case's own metrics.
tol::Observation observe(const CaseSpec& spec, const GradedImage& image,
                         const GradedImage& reference, const std::string& label,
                         std::vector<std::string>& problems) {
    CompareOptions options;
    options.hdr = spec.format != "png";
    options.tolerance = spec.tolerance.tolerance;
    options.compute_ssim = spec.tolerance.min_ssim.has_value();
    options.compute_flip = spec.tolerance.max_flip_mean.has_value();
    options.keep_flip_map = false;
    options.student_alpha = image.alpha;
    options.reference_alpha = reference.alpha;
    const Comparison cmp = compare(image.rgb, reference.rgb, options);
    const Metrics& m = cmp.metrics;
    if (m.nonfinite_pixels)
        problems.push_back(fmt::format("{}: {} NaN or Inf pixel(s)", label, m.nonfinite_pixels));
    if (m.alpha_pixels)
        problems.push_back(fmt::format("{}: alpha differs at {} pixel(s)", label, m.alpha_pixels));
    return {label,       tol::needed_tolerance(cmp.error_map, spec.tolerance.max_fail_share),
            m.max_error, m.psnr,
            m.ssim,      m.flip_mean};
}

// The unit under which a float case's tolerance counts as 0 for "loose":
// 1e-6 of the reference's largest value (about 8 float roundings there).
double float_unit(const ImageRgbF& reference) {
    float peak = 1;
    for (const RgbF& p : reference.pixels()) peak = std::max({peak, p.r, p.g, p.b});
    return 1e-6 * peak;
}

tol::CaseProposal measure_case(const CaseSpec& spec, const CaseImages& ci,
                               const tol::Settings& settings) {
    std::vector<std::string> problems = ci.problems;
    std::vector<tol::Observation> observed;
    tol::Observation self;
    double unit = 1;
    try {
        if (ci.reference.empty()) throw InputError("no reference image");
        const GradedImage reference = load_graded_image(ci.reference);
        self = observe(spec, reference, reference, "the reference itself", problems);
        if (spec.format != "png") unit = float_unit(reference.rgb);
        for (const auto& [label, path] : ci.images) {
            try {
                observed.push_back(
                    observe(spec, load_graded_image(path), reference, label, problems));
            } catch (const InputError& e) {
                problems.push_back(label + ": " + e.what());
            }
        }
    } catch (const InputError& e) {
        problems.push_back(e.what());
    }
    tol::CaseProposal p = tol::propose(spec, observed, self, settings, unit);
    p.problems.insert(p.problems.end(), problems.begin(), problems.end());
    return p;
}

// --write: the patch of each manifest file that declares a flagged case,
// its paths from the labs root's parent (the repository, for labs/).
void print_patch(const LabManifest& m, const GradeOptions& o,
                 const std::vector<tol::CaseProposal>& cases, const tol::Settings& settings) {
    const fs::path base = fs::absolute(o.labs_root).lexically_normal().parent_path();
    std::string patch;
    for (const fs::path& file : {m.path, m.hidden_path})
        if (!file.empty())
            patch += tol::manifest_patch(
                read_file(file),
                fs::absolute(file).lexically_normal().lexically_relative(base).string(), cases,
                settings);
    std::cout << (patch.empty() ? "no change to propose: every bound fits\n"
                                : "# the flagged cases' proposed bounds; review, then in " +
                                      base.string() + ": patch -p1 (or git apply)\n" + patch);
}

struct Timing {
    double build_seconds, total_seconds;
    fs::path renders;
};

bool has_problems(const tol::CaseProposal& p) { return !p.problems.empty(); }

bool is_loose(const tol::CaseProposal& p) {
    return std::any_of(p.bounds.begin(), p.bounds.end(),
                       [](const tol::Bound& b) { return b.flag == tol::Flag::loose; });
}

// The header, the table, the summary and, with --write, the patch. Returns the exit status.
int report(const GradeOptions& o, const LabManifest& m, const ToleranceOptions& t,
           const std::vector<Variant>& variants, const std::vector<CaseSpec>& gpu,
           const std::vector<tol::CaseProposal>& cases, const Timing& time) {
    std::string built;
    for (const Variant& v : variants) built += ", " + v.name;
    std::cout << fmt::format(
        "tolerance {}: {} case(s), each rendered by the grader's build (the live reference){}, "
        "each at GFX_THREADS=1 and 2\n",
        t.lab, cases.size(), built);
    std::cout << fmt::format(
        "reference: the golden image ({}) where a case has one, else the live solution's\n",
        (o.references_root / t.lab).string());
    std::cout << (t.whole_build
                      ? "framework: compiled by each variant's compiler (--whole-build)\n"
                      : "framework: the grader's own build in every variant, as in grading\n");
    std::cout << fmt::format(
        "proposed: the worst over the runs x {:g}, rounded up (png: whole 8-bit steps; float: "
        "1, 2 or 5 x 10^k, at least 1e-6 x the reference's peak); loose: over 10 x the proposal "
        "(png: or 10 steps)\n",
        t.margin);
    bool failed = false;
    for (const Variant& v : variants)
        if (v.binary.empty()) {
            std::cout << fmt::format("variant {} did not build ({}): its runs are left out\n",
                                     v.name, v.error);
            failed = true;
        }
    std::cout << "\n" << tol::table(cases) << "\n";
    for (const CaseSpec& spec : gpu)
        std::cout << "skipped (a GPU case; the variants build the CPU path): " << spec.name << "\n";
    const auto tight = std::count_if(cases.begin(), cases.end(),
                                     [](const tol::CaseProposal& p) { return p.tight(); });
    const auto loose = std::count_if(cases.begin(), cases.end(), is_loose);
    const auto problems = std::count_if(cases.begin(), cases.end(), has_problems);
    std::cout << fmt::format(
        "tolerance {}: {} too tight, {} loose, {} with problems, of {} case(s); {:.0f} s "
        "(builds {:.0f} s, renders and comparisons {:.0f} s); the images: {}\n",
        t.lab, tight, loose, problems, cases.size(), time.total_seconds, time.build_seconds,
        time.total_seconds - time.build_seconds, time.renders.string());
    if (t.write) print_patch(m, o, cases, tol::Settings{t.margin});
    return failed || tight > 0 || problems > 0 ? 1 : 0;
}

}  // namespace

int tolerance_command(const CommonOptions& c, const ToleranceOptions& t) {
    const auto start = std::chrono::steady_clock::now();
    const auto since = [&start] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    GradeOptions o = c.grade;
    o.labs = {t.lab};
    select_labs(o);  // bad input for a lab that is not there
    const LabManifest m = lab_manifest(o, t.lab);
    if (!have_solutions(o, t.lab))
        throw InputError("tolerance needs the lab's solution: " +
                         (o.solutions_root / t.lab).string() + " is missing");
    if (!(t.margin >= 1)) throw InputError("tolerance: --margin must be at least 1");
    std::vector<Variant> variants = variants_to_build(o, t);
    std::vector<CaseSpec> cases, gpu;
    for (const CaseSpec& spec : select_cases(o, m))
        (case_uses_gpu(spec) ? gpu : cases).push_back(spec);

    const fs::path grader_binary = build_solutions(o, {t.lab}) / ("solution-" + t.lab);
    const fs::path framework = t.whole_build
                                   ? fs::path()
                                   : fs::path(cache_value(grader_binary.parent_path().parent_path(),
                                                          "GFX_PREBUILT_FRAMEWORK"));
    const fs::path root =
        o.work_root / "tolerance" /
        sha256_hex(o.labs_root.string() + "\n" + o.solutions_root.string() + "\n" + t.lab)
            .substr(0, 12);
    // Two runs on one lab take turns: they would share (and clear) its renders.
    WorkFolderLock run_lock(root / "run.lock", "measuring the tolerances of " + t.lab);
    for (Variant& v : variants) {
        if (!c.quiet) std::cerr << "tolerance: building " << v.name << "\n";
        build_variant(o, t.lab, root, framework, v);
    }
    const double build_seconds = since();
    const fs::path renders = root / "renders";
    std::error_code ec;
    fs::remove_all(renders, ec);
    const std::vector<Run> runs = make_runs(variants, grader_binary, renders);
    for (const Run& run : runs) fs::create_directories(run.dir);
    fs::create_directories(renders / "reference");
    std::vector<tol::CaseProposal> proposals(cases.size());
    const tol::Settings settings{t.margin};
    parallel_for(cases.size(), std::max(1, o.jobs), [&](std::size_t i) {
        proposals[i] = measure_case(
            cases[i], render_case(o, t.lab, cases[i], runs, renders, grader_binary), settings);
    });
    return report(o, m, t, variants, gpu, proposals, {build_seconds, since(), renders});
}

}  // namespace gfx::grade
