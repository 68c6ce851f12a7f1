// gfx-grade grade [SUBMISSION]: one submission (a folder or an archive),
// with a progress bar, the terminal table and every report file.
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>

#include "cli/commands.h"
#include "pipeline/archive.h"
#include "pipeline/work_lock.h"
#include "report/progress.h"
#include "report/report.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

// Drives the report's progress bar from grade_submission's events; the bar
// is made once the number of cases is known.
class ProgressAdapter {
  public:
    explicit ProgressAdapter(bool quiet) : quiet_(quiet) {}
    void operator()(const ProgressEvent& e) {
        if (quiet_) return;
        std::lock_guard lock(mutex_);
        if (e.stage == "build") {
            std::fprintf(stderr, "building %s\n", e.item.c_str());
        } else if (e.stage == "cases") {
            bar_ = std::make_unique<Progress>(static_cast<std::size_t>(e.total), stderr);
        } else if (bar_ && e.stage == "begin") {
            bar_->begin(e.item);
        } else if (bar_ && e.stage == "end") {
            bar_->end(e.item, e.verdict, e.seconds);
        }
    }
    void finish() {
        std::lock_guard lock(mutex_);
        if (bar_) bar_->finish();
    }

  private:
    bool quiet_;
    std::mutex mutex_;
    std::unique_ptr<Progress> bar_;
};

}  // namespace

int grade_command(const CommonOptions& c, const std::string& submission_arg, const std::string& out_dir) {
    require_isolation(c.grade);  // before an archive is unpacked or anything written
    fs::path submission = submission_arg.empty() ? c.grade.labs_root : fs::path(submission_arg);
    std::string name = submission_arg.empty() ? "labs" : submission_name(fs::absolute(submission).lexically_normal());
    if (name.empty()) name = "submission";
    fs::path out = fs::absolute(out_dir);
    fs::create_directories(out);
    // Another grader on the same submission in the same work folder would
    // share its snapshot, build folder and unpacked archive: wait for it.
    WorkFolderLock lock(submission_lock_file(c.grade.work_root, submission), "grading " + submission.string());
    ProgressAdapter progress(c.quiet);
    SubmissionResult result =
        grade_submission(c.grade, submission_tree(c.grade, submission), name, out, std::ref(progress));
    remove_unpacked(c.grade, submission);
    progress.finish();
    write_submission_reports(result, out);
    if (!c.quiet) {
        print_terminal_report(result, stdout);
        std::cout << "sandbox: " << result.sandbox << "\n";
        std::cout << "reports: " << (out / "report.html").string() << "\n";
    }
    return exit_status_of(result);
}

}  // namespace gfx::grade
