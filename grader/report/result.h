#pragma once
// What grading produced: per case, per lab, per submission. Every report
// (terminal, JSON, JUnit, Gradescope, HTML) is written from these.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "metrics/metrics.h"

namespace gfx::grade {

// grader_error: the grader's fault (no reference image, the solution
// crashed), never the student's; such a result is incomplete (exit 3).
enum class Verdict {
    passed, wrong, not_attempted, crashed, timed_out, build_failed, missing_output, bad_output,
    missing_file,  // a student file is not where the layout says it should be
    grader_error,
};
const char* verdict_name(Verdict v);  // "passed", "wrong", "not attempted", ...

struct CaseResult {
    std::string lab;
    std::string name;
    std::string scene;
    std::string description;
    bool hidden = false;
    bool stress = false;
    Verdict verdict = Verdict::wrong;
    double points = 0;
    double max_points = 0;
    std::string message;          // one line: why it failed, or "ok"
    std::vector<std::string> todos;  // stubs reached
    // Whether the labs' untouched stubs pass this case too (grade.h,
    // stubs_pass): measured for a case with a `todo` whose lab built; the
    // credit rule reads it (pipeline/stub_credit.h). Not in the reports.
    std::optional<bool> stubs_pass;
    std::optional<Metrics> metrics;
    double student_seconds = 0;   // wall time of the student's process
    double reference_seconds = 0; // the solution's, same case (0 if unknown)
    std::string stderr_tail;
    // The lab's own findings, its stderr lines that start "note: " (the
    // scanline canvas: writes outside the image, pixels written twice).
    std::vector<std::string> notes;
    // After a crash or a write out of bounds: the first error of the rerun
    // under AddressSanitizer and UBSan, with its stack ("" if not rerun).
    std::string diagnosis;
    // Relative to the report folder. heatmap: the graded quantity (error over
    // the tolerance); zoom: the worst region of it enlarged; flip: FLIP.
    std::string student_image, reference_image, heatmap_image, zoom_image, flip_image;
    std::string zoom_region;  // what zoom.png shows: "x 10..25, y 3..18 [rows 45..60]"
    double tolerance = 0;     // the case's, in the units of max_error (the error map's scale)
};

struct LabResult {
    std::string lab;
    std::string title;
    bool build_ok = true;
    std::string build_log;        // the compiler's message when the build failed
    std::string build_error;      // its first error, under the student's file name ("" if none found)
    std::string missing_file;     // the student file looked for and not found (submission-relative)
    double build_seconds = 0;     // wall time of its build (0: not built)
    std::vector<CaseResult> cases;
};

struct SubmissionResult {
    std::string submission;       // its name (folder or archive name)
    std::string source;           // the path graded
    std::string sandbox;          // sandbox_description() when graded
    bool unsandboxed = false;     // graded with --unsandboxed: no isolation (every report says so)
    std::string graded_at;        // ISO 8601 UTC
    std::string layout;           // where the labs were found ("a copy of the repository (its labs/)")
    double seconds = 0;           // wall time of grading it: builds and cases
    // Why the submission could not be graded at all (a corrupt archive, a
    // link inside it): it still gets its row, with 0 points. Empty: graded.
    std::string rejected;
    std::vector<LabResult> labs;
    double score() const;
    double max_score() const;
    // Every case that is worth points passed (optional, 0-point cases are
    // shown but never fail a submission), every lab built, none rejected.
    bool all_passed() const;
    // Some case could not be graded through the grader's fault.
    bool grader_fault() const;
};

// Now as ISO 8601 UTC ("2026-01-31T12:00:00Z"), by gmtime_r: results are
// made in parallel workers, and gmtime's buffer is shared.
std::string utc_timestamp();

// gfx-grade's exit codes (docs/instructor.md, `gfx-grade --help`).
namespace exit_status {
inline constexpr int passed = 0;          // every graded case passed
inline constexpr int student_failure = 1; // a case failed, a lab did not build, a submission was rejected
inline constexpr int bad_input = 2;       // usage: a bad flag, a missing folder, a malformed manifest
inline constexpr int grader_fault = 3;    // the grader could not grade: no reference, a broken solution, a bug
}  // namespace exit_status

// 0, 1 or 3 for one submission (a grader fault outweighs the student's failures:
// the result is incomplete).
int exit_status_of(const SubmissionResult& result);

}  // namespace gfx::grade
