// gfx-grade batch DIR: every submission of a class folder (or one shard of
// it), in parallel, resumably; then the class summary.
#include <gfx/error.h>

#include <fmt/format.h>
#include <gfx/error.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>

#include "cli/commands.h"
#include "pipeline/archive.h"
#include "pipeline/batch.h"
#include "pipeline/parallel_for.h"
#include "pipeline/work_lock.h"
#include "report/progress.h"
#include "report/report.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

struct BatchRun {
    GradeOptions options;  // one case at a time per submission
    fs::path out;
    std::unique_ptr<Progress> bar;  // null when quiet
    std::mutex mutex;               // the bar and stderr
    std::atomic<int> faults{0};     // submissions the grader could not grade (exit 3)
    // Rejected submissions with no folder of their own to keep a report in
    // (named like the summary): their rows only.
    std::vector<SubmissionResult> unsaved;
};

// Thrown past a rejected submission's grading (not a std::exception: not a fault).
struct Rejected {};

// The result of a submission that cannot be graded (a corrupt archive): no
// labs, 0 points, the reason; it keeps its row in the class summary.
SubmissionResult rejected_result(const fs::path& submission, const std::string& name, const std::string& why) {
    SubmissionResult r;
    r.submission = name;
    r.source = submission.string();
    r.graded_at = utc_timestamp();
    r.rejected = why;
    return r;
}

// Grades one submission into out/.partial-NAME, then renames it to out/NAME.
void grade_into_folder(BatchRun& run, const fs::path& submission) {
    const std::string name = submission_name(submission);
    if (run.bar) {
        std::lock_guard lock(run.mutex);
        run.bar->begin(name);
    }
    const fs::path partial = run.out / (".partial-" + name), final_dir = run.out / name;
    std::error_code ec;
    Verdict overall = Verdict::grader_error;
    const auto start = std::chrono::steady_clock::now();
    try {
        WorkFolderLock lock(submission_lock_file(run.options.work_root, submission), "grading " + submission.string());
        SubmissionResult r;
        fs::path tree;
        // Before anything is written under its name.
        std::string problem = reserved_name_problem(name);
        if (!problem.empty()) {
            // No folder of its own to hold a report: its row only.
            std::lock_guard lock_rows(run.mutex);
            run.unsaved.push_back(rejected_result(submission, name, problem));
            std::cerr << "gfx-grade: " << terminal_lines(name + ": " + problem) << "\n";
            throw Rejected{};
        }
        fs::remove_all(partial, ec);
        fs::create_directories(partial);
        try {
            tree = submission_tree(run.options, submission);
        } catch (const InputError& e) {
            r = rejected_result(submission, name, e.what());  // the student's: a bad archive
        }
        if (r.rejected.empty()) r = grade_submission(run.options, tree, name, partial, {});
        remove_unpacked(run.options, submission);
        overall = r.all_passed() ? Verdict::passed : r.grader_fault() ? Verdict::grader_error : Verdict::wrong;
        if (!r.rejected.empty()) overall = Verdict::build_failed;
        write_submission_reports(r, partial);
        // The folder appears whole or not at all: a kill before this
        // rename leaves only the .partial folder, redone on resume.
        fs::remove_all(final_dir, ec);
        fs::rename(partial, final_dir);
    } catch (const Rejected&) {
        overall = Verdict::build_failed;
    } catch (const std::exception& ex) {
        ++run.faults;
        std::lock_guard lock(run.mutex);
        std::cerr << "gfx-grade: " << terminal_lines(name + ": " + ex.what()) << "\n";
    }
    std::lock_guard lock(run.mutex);
    if (run.bar)
        run.bar->end(name, overall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

int batch_command(const CommonOptions& c, const std::string& dir_arg, const std::string& out_dir,
                  const std::string& shard_arg) {
    require_isolation(c.grade);  // before anything: refused, the whole batch is
    const std::vector<fs::path> entries = list_submissions(dir_arg, shard_arg);
    BatchRun run;
    run.out = fs::absolute(out_dir);
    fs::create_directories(run.out);
    run.options = c.grade;
    // Submissions in parallel, each one's cases in order; the solutions are
    // built once up front so that workers never build them concurrently.
    const int workers = std::max(1, run.options.jobs);
    run.options.jobs = 1;
    run.options.build_jobs = 1;
    std::vector<std::string> live;
    for (const std::string& lab : select_labs(run.options))
        if (have_solutions(run.options, lab)) live.push_back(lab);
    if (!live.empty()) build_solutions(run.options, live);

    std::vector<fs::path> todo;
    int resumed = 0;
    std::error_code ec;
    for (const fs::path& p : entries) {
        if (fs::exists(run.out / submission_name(p) / "report.json", ec)) ++resumed;
        else todo.push_back(p);
    }
    if (!c.quiet) run.bar = std::make_unique<Progress>(todo.size(), stderr);
    parallel_for(todo.size(), workers, [&](std::size_t i) { grade_into_folder(run, todo[i]); });
    if (run.bar) run.bar->finish();

    std::vector<SubmissionResult> results;
    for (const fs::path& p : entries) {
        fs::path report = run.out / submission_name(p) / "report.json";
        if (fs::exists(report, ec)) results.push_back(read_json_report(report));
    }
    results.insert(results.end(), run.unsaved.begin(), run.unsaved.end());
    write_class_summary(results, run.out);
    int rejected = 0, faults = run.faults.load();
    bool all_passed = true;
    for (const SubmissionResult& r : results) {
        rejected += !r.rejected.empty();
        faults += r.grader_fault();
        all_passed = all_passed && r.all_passed();
    }
    if (!c.quiet)
        std::cout << fmt::format("graded {} submission(s) ({} resumed from an earlier run, {} rejected, {} not "
                                 "graded through a grader fault); summary: {}\n",
                                 results.size(), resumed, rejected, faults, (run.out / "class.html").string());
    // As for one submission: 3 where the grader failed one, else 1 where
    // any student's case failed (or a submission was rejected), else 0.
    if (faults) return exit_status::grader_fault;
    return all_passed ? exit_status::passed : exit_status::student_failure;
}

}  // namespace gfx::grade
