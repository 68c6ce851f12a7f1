#pragma once
// Grading one submission: snapshot its student files, build the student
// variant out of tree against the grader's own framework, run every selected
// case in the sandbox, compare with the reference (rendered live from the
// solution and cached by content hash, or the golden image), score.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gfx/image.h>
#include <gfx/manifest.h>

#include "report/result.h"
#include "sandbox/sandbox.h"

namespace gfx::grade {

// The grader's own failure (its framework, given code or solutions do not
// build): exit 3, never the student's fault nor bad input.
struct GraderFault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct GradeOptions {
    std::filesystem::path repo;             // the grader's own copy: framework, given code, manifests
    std::filesystem::path labs_root;        // repo/labs
    std::filesystem::path solutions_root;   // repo/solutions; absent in a student release
    std::filesystem::path references_root;  // repo/assets/reference
    std::filesystem::path work_root;        // builds and the reference cache
    std::vector<std::string> labs;          // empty: every lab
    std::vector<std::string> case_patterns; // empty: every case
    bool include_hidden = true;
    bool live_references = true;            // render references from solutions/ when it exists
    int jobs = 1;                           // cases run at once
    int build_jobs = 2;
    // Grade with resource limits alone, without bubblewrap's isolation, and
    // say so in every report: where bubblewrap cannot run, the grader
    // refuses to grade without it (require_isolation).
    bool unsandboxed = false;
    // Whether the builds compile the labs' CUDA code: "auto" does where this
    // machine has an NVIDIA GPU (/dev/nvidiactl), the only place that code
    // can run; elsewhere the labs' CPU paths render every case either way.
    std::string cuda = "auto";              // auto, on, off
};

// Whether the builds of `options` compile CUDA code (GradeOptions::cuda).
bool builds_cuda(const GradeOptions& options);

// Thrown where a submission would run without isolation and --unsandboxed
// was not given: a fault of the grading machine, not of the submission.
class IsolationUnavailable : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Throws IsolationUnavailable unless bubblewrap isolates here or
// options.unsandboxed says to grade without it.
void require_isolation(const GradeOptions& options);

// Fills repo-relative defaults for the paths left empty.
void resolve_defaults(GradeOptions& options);

// The labs under labs_root (folders with a lab.toml), sorted; throws
// InputError for a --lab that does not exist.
std::vector<std::string> select_labs(const GradeOptions& options);
LabManifest lab_manifest(const GradeOptions& options, const std::string& lab);
std::vector<CaseSpec> select_cases(const GradeOptions& options, const LabManifest& manifest);
bool have_solutions(const GradeOptions& options, const std::string& lab);

struct ProgressEvent {
    std::string submission;
    std::string stage;   // "build" (item: a lab), "cases" (total known), "begin", "end" (item: a case)
    std::string item;
    int done = 0;
    int total = 0;
    Verdict verdict = Verdict::passed;  // "end" only
    double seconds = 0;                 // "end" only
};
using ProgressFn = std::function<void(const ProgressEvent&)>;

// Grades `submission` (a tree laid out like labs/) and writes each case's
// images under report_dir/<lab>/<case>/. Never throws for a broken
// submission: every failure becomes a verdict.
SubmissionResult grade_submission(const GradeOptions& options, const std::filesystem::path& submission,
                                  const std::string& name, const std::filesystem::path& report_dir,
                                  const ProgressFn& progress = {});

// Builds the solution variants of `labs` (trusted code, no sandbox) and
// returns the folder of their binaries; throws GraderFault when the build fails.
std::filesystem::path build_solutions(const GradeOptions& options, const std::vector<std::string>& labs);

// The labs' own stubs as a submission's build makes them: lab-<lab> of the
// submissions' shared build (whose copies of the student files are the labs'
// stubs), built there once per labs root (trusted, like the solutions) and
// kept up to date by ninja. Throws GraderFault when the build fails.
std::filesystem::path build_stubs(const GradeOptions& options, const std::string& lab);

// Runs one case of a solution binary into `out_file`; returns its wall time.
// Throws GraderFault when the solution fails (a broken reference is a bug).
double render_reference(const GradeOptions& options, const std::filesystem::path& binary,
                        const CaseSpec& spec, const std::filesystem::path& out_file);

// The reference image of a case, rendered by the solution `binary` through a
// cache in the work folder keyed by the binary's hash and the case's flags
// (the same binary and flags render the same bytes); its wall time in
// `seconds`. Throws GraderFault as render_reference does.
std::filesystem::path cached_reference(const GradeOptions& options, const std::filesystem::path& binary,
                                       const CaseSpec& spec, double& seconds);

// Runs one case: the student's binary in the sandbox (an empty path: the lab
// did not build, `out` is left as it is), the reference (live from
// `reference_binary` through the cache, or the golden image when empty),
// compare, score. Images go to report_dir/<lab>/<case>/.
void run_case(const GradeOptions& options, const CaseSpec& spec, const std::filesystem::path& student_binary,
              const std::filesystem::path& reference_binary, const std::filesystem::path& report_dir,
              CaseResult& out);

// An image as the grader compares it: float RGB, and a PNG's alpha (one
// value a pixel; empty for the float formats, which have none).
struct GradedImage {
    ImageRgbF rgb;
    std::vector<float> alpha;
};

// Reads `path` (throws InputError naming the file's problem). Check its
// header's size first (read_image_info): a small file can declare a huge image.
GradedImage load_graded_image(const std::filesystem::path& path);

// Whether the labs' untouched stubs pass `spec`: their image, rendered once
// per stub binary and case (cached in WORK/stub-cache like the references),
// passes against `reference` (read from `reference_file`) by the case's
// tolerances; the verdict is cached there too, by the reference's content.
// On such a case the image proves no work: a run that reaches a stub there is
// "not attempted" (run_case), and a passed one counts only beside a passed
// case of the same task that the stubs fail (stub_credit.h). A stub run that
// writes no image of the reference's size does not pass. Throws GraderFault
// when the stubs do not build.
bool stubs_pass(const GradeOptions& options, const std::string& lab, const CaseSpec& spec,
                const GradedImage& reference, const std::filesystem::path& reference_file);

// Whether `image` passes against `reference` by the case's tolerances:
// score_case's verdict, without its maps.
bool image_passes(const CaseSpec& spec, const GradedImage& image, const GradedImage& reference);

// Compares, writes the heat map into case_dir, sets verdict, points, message.
void score_case(const CaseSpec& spec, const GradedImage& student, const GradedImage& reference,
                const std::filesystem::path& case_dir, const std::string& rel, CaseResult& out);

// A pixel as messages name it: "(x, y) [row R]", window coordinates (y up,
// as the handouts) and the image row from the top.
std::string window_pixel(int x, int row, int height);

// What every student process gets whatever it runs: the mode (--unsandboxed
// forces resource limits alone). What it sees is the caller's allowlist
// (read_only and output_dir), never the repository or the work folder whole.
void apply_sandbox_defaults(const GradeOptions& options, SandboxSpec& spec);

// The lab binary's flags for a case (--scene, --size, --param...).
std::vector<std::string> case_arguments(const CaseSpec& spec);

// Whether a case asks for the GPU (params device = "gpu"): its runs, the
// student's and the solution's, get the GPU's device nodes in the sandbox.
bool case_uses_gpu(const CaseSpec& spec);

// The sandbox of one run of a case, student's or solution's, before its
// limits: `binary` with the case's flags writing `out_file` in `run_dir`, the
// only writable folder; the binary itself read-only; the GPU for gpu cases.
SandboxSpec case_sandbox(const CaseSpec& spec, const std::filesystem::path& binary,
                         const std::filesystem::path& run_dir, const std::filesystem::path& out_file);

}  // namespace gfx::grade
