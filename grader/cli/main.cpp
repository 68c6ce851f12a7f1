// gfx-grade: the grader's one binary (docs/design.md, "The layers").
//
//   gfx-grade grade [SUBMISSION] [--lab L]... [--case PATTERN]... [--out DIR]
//   gfx-grade diff A B [--heatmap H.png] [--tolerance T] [--json]
//   gfx-grade bless [--lab L]... [--check]
//   gfx-grade batch DIR [--out DIR] [-j N] [--shard K/N]
//   gfx-grade merge DIR... --out DIR
//   gfx-grade release DEST
//   gfx-grade gradescope OUT.zip
//   gfx-grade check-lab LAB [--solution-binary B] [--student-binary B] [--max-side N]
//   gfx-grade tolerance LAB [--compilers g++,clang++] [--margin M] [--write] [--whole-build]
//   gfx-grade doctor
//
// Exit codes (exit_status in report/result.h, and `gfx-grade --help`): 0
// every case passed (or the command did its job), 1 a student's failure (a
// case did not pass, a lab did not build, a submission was rejected; diff:
// the images differ; bless --check: a golden image differs), 2 usage or bad
// input, 3 a grader fault (no isolation and no --unsandboxed, no reference image, a solution that fails, the
// grader's own build, a bug). Each subcommand lives in its own file
// (cli/<name>_command.cpp).
#include <gfx/error.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.h"
#include "cli/diff_command.h"
#include "report/report.h"

namespace {

namespace g = gfx::grade;

// Every flag's value, filled by CLI11.
struct Flags {
    g::CommonOptions common;
    std::string submission, out_dir = "grade-out";
    bool check = false;
    std::string batch_dir, shard;
    std::vector<std::string> merge_dirs;
    std::string release_dest;
    bool release_force = false;
    std::string gradescope_zip;
    g::CheckLabOptions check_lab;
    g::ToleranceOptions tolerance;
};

struct Subcommands {
    CLI::App *grade, *diff, *bless, *batch, *merge, *release, *gradescope, *check_lab, *tolerance, *doctor;
};

void add_common(CLI::App* sub, g::CommonOptions& common) {
    sub->add_option("--repo", common.grade.repo, "The grader's own copy of gfxlabs (default: this build's source)");
    sub->add_option("--labs-root", common.grade.labs_root, "Folder of the labs' given code (default: REPO/labs)");
    sub->add_option("--solutions", common.grade.solutions_root, "Folder of the solutions (default: REPO/solutions)");
    sub->add_option("--references", common.grade.references_root, "Golden images (default: REPO/assets/reference)");
    sub->add_option("--work", common.grade.work_root, "Builds and the reference cache (default: REPO/build/grade)");
    sub->add_option("--lab", common.grade.labs, "Only this lab (repeatable)");
    sub->add_option("--case", common.grade.case_patterns, "Only cases matching: a name, a prefix ending at a dot, or a glob");
    sub->add_flag("--golden", common.golden, "Compare with the golden images even where solutions/ exists");
    sub->add_flag("--no-hidden", common.no_hidden, "Leave out the hidden cases");
    sub->add_flag("--unsandboxed", common.grade.unsandboxed,
                  "Grade without isolation (resource limits only, no bubblewrap), even where bubblewrap cannot "
                  "run; every report says so");
    sub->add_option("-j,--jobs", common.grade.jobs, "Cases (or submissions, for batch) run at once");
    sub->add_option("--cuda", common.grade.cuda,
                    "Compile the labs' CUDA code: auto (where this machine has an NVIDIA GPU), on, off")
        ->check(CLI::IsMember({"auto", "on", "off"}));
    sub->add_flag("--quiet", common.quiet, "No progress and no table");
}

// diff's arguments all go to its own parser (diff_command.h), the one that
// `gfx-grade diff --help` describes and gfx-diff uses: every option its usage
// and messages name (--hdr, --ldr, --heatmap-source, --ramp...) is accepted.
CLI::App* add_diff(CLI::App& app) {
    auto* diff = app.add_subcommand("diff", "Compare two images and print every metric (diff --help)");
    diff->prefix_command();
    diff->set_help_flag();
    return diff;
}

Subcommands declare(CLI::App& app, Flags& f) {
    Subcommands s{};
    s.grade = app.add_subcommand("grade", "Grade one submission (default: this repository's labs/)");
    s.grade->add_option("submission", f.submission, "A tree laid out like labs/ (or an archive of one)");
    s.grade->add_option("--out", f.out_dir, "Report folder");
    add_common(s.grade, f.common);

    s.diff = add_diff(app);

    s.bless = app.add_subcommand("bless", "Render the golden images from the solutions into assets/reference/");
    s.bless->add_flag("--check", f.check, "Render into a temporary folder and compare with the golden images");
    add_common(s.bless, f.common);

    s.batch = app.add_subcommand("batch", "Grade every submission in a folder, in parallel, resumably");
    s.batch->add_option("dir", f.batch_dir, "Folder of submissions: one folder or archive each")->required();
    s.batch->add_option("--out", f.out_dir, "Output folder (results per submission, class summary)");
    s.batch->add_option("--shard", f.shard, "K/N: grade only the K-th of N shares of the submissions");
    add_common(s.batch, f.common);

    s.merge = app.add_subcommand("merge", "Merge the outputs of several batch shards into one class summary");
    s.merge->add_option("dirs", f.merge_dirs, "Output folders of the shards")->required();
    s.merge->add_option("--out", f.out_dir, "Merged output folder")->required();

    s.release = app.add_subcommand("release", "Write a student repository without solutions or hidden cases");
    s.release->add_option("dest", f.release_dest, "New folder to write")->required();
    s.release->add_flag("--force", f.release_force, "Replace DEST if it exists");
    add_common(s.release, f.common);

    s.gradescope = app.add_subcommand("gradescope", "Write Gradescope's autograder zip (setup.sh, run_autograder, gfxlabs/)");
    s.gradescope->add_option("zip", f.gradescope_zip, "The .zip file to write")->required();
    s.gradescope->add_option("--repo", f.common.grade.repo, "The gfxlabs to pack (default: this build's source)");
    s.gradescope->add_flag("--quiet", f.common.quiet, "No summary line");

    s.check_lab = app.add_subcommand("check-lab", "Check a lab's manifests against its code: render every case");
    s.check_lab->add_option("lab", f.check_lab.lab, "The lab")->required();
    s.check_lab->add_option("--solution-binary", f.check_lab.solution_binary,
                            "The solution variant (default: beside gfx-grade, else built from solutions/)");
    s.check_lab->add_option("--student-binary", f.check_lab.student_binary,
                            "The stubs' variant, lab-LAB (default: beside gfx-grade)");
    s.check_lab->add_option("--max-side", f.check_lab.max_side, "Render each case at most N pixels a side");
    add_common(s.check_lab, f.common);

    s.tolerance = app.add_subcommand("tolerance", "Measure the spread of a lab's solution across compilers, -O0/-O2 and "
                                                  "threads, and propose each case's bounds");
    s.tolerance->add_option("lab", f.tolerance.lab, "The lab")->required();
    s.tolerance->add_option("--compilers", f.tolerance.compilers, "C++ compilers, each built at -O0 and -O2")
        ->delimiter(',');
    s.tolerance->add_option("--margin", f.tolerance.margin, "Proposed bound = the worst over the variants x this");
    s.tolerance->add_flag("--write", f.tolerance.write, "Print a lab.toml/hidden.toml patch of the flagged cases");
    s.tolerance->add_flag("--whole-build", f.tolerance.whole_build,
                          "Compile the framework with each variant too (as a student's own machine does)");
    add_common(s.tolerance, f.common);

    s.doctor = app.add_subcommand("doctor", "Say what the sandbox enforces on this machine");
    return s;
}

int dispatch(const Subcommands& s, Flags& f) {
    if (*s.diff) return g::run_diff(s.diff->remaining(), std::cout, std::cerr);
    if (*s.doctor) return g::doctor_command();
    g::CommonOptions& common = f.common;
    g::resolve_defaults(common.grade);
    common.grade.include_hidden = !common.no_hidden;
    common.grade.live_references = !common.golden;
    if (*s.grade) return g::grade_command(common, f.submission, f.out_dir);
    if (*s.bless) return g::bless_command(common, f.check);
    if (*s.batch) return g::batch_command(common, f.batch_dir, f.out_dir, f.shard);
    if (*s.merge) return g::merge_command(f.merge_dirs, f.out_dir);
    if (*s.release) return g::release_command(common, f.release_dest, f.release_force);
    if (*s.gradescope) return g::gradescope_command(common, f.gradescope_zip);
    if (*s.check_lab) return g::check_lab_command(common, f.check_lab);
    if (*s.tolerance) return g::tolerance_command(common, f.tolerance);
    return gfx::exit_code::bad_input;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"gfx-grade: build, run, compare, score and report gfxlabs submissions", "gfx-grade"};
    app.require_subcommand(1);
    app.footer("exit status: 0 every case passed (or the command did its job); 1 a student's failure (a case\n"
               "failed, a lab did not build, a submission was rejected; diff: the images differ); 2 usage or\n"
               "bad input; 3 a grader fault (no reference, a failing solution, the grader's own build).");
    Flags flags;
    const Subcommands subcommands = declare(app, flags);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        std::cerr << "gfx-grade: " << e.what() << " (see --help)\n";
        return gfx::exit_code::bad_input;
    }
    // A message may quote what a submission named (an archive member, a
    // link's target): printed with its control characters replaced, so that
    // it cannot retitle, clear or recolour the instructor's terminal.
    try {
        return dispatch(subcommands, flags);
    } catch (const gfx::InputError& e) {
        std::cerr << "gfx-grade: " << g::terminal_lines(e.what()) << "\n";
        return g::exit_status::bad_input;
    } catch (const g::GraderFault& e) {
        std::cerr << "gfx-grade: grader fault: " << g::terminal_lines(e.what()) << "\n";
        return g::exit_status::grader_fault;
    } catch (const g::IsolationUnavailable& e) {
        std::cerr << "gfx-grade: " << g::terminal_lines(e.what()) << "\n";
        return g::exit_status::grader_fault;
    } catch (const std::exception& e) {
        std::cerr << "gfx-grade: internal error: " << g::terminal_lines(e.what()) << "\n";
        return g::exit_status::grader_fault;
    }
}
