// gfx-grade: the grader's one binary (DESIGN.md, "The grader").
//
//   gfx-grade grade [SUBMISSION] [--lab L]... [--case PATTERN]... [--out DIR]
//   gfx-grade diff A B [--heatmap H.png] [--tolerance T] [--json]
//   gfx-grade bless [--lab L]... [--check]
//   gfx-grade batch DIR [--out DIR] [-j N] [--shard K/N]
//   gfx-grade merge DIR... --out DIR
//   gfx-grade release DEST
//
// Exit codes: 0 every case passed (or the command did its job), 1 a case did
// not pass (or bless --check found a difference), 2 bad input.
#include <gfx/error.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.h"
#include "cli/diff_command.h"

int main(int argc, char** argv) {
    namespace g = gfx::grade;
    CLI::App app{"gfx-grade: build, run, compare, score and report gfxlabs submissions", "gfx-grade"};
    app.require_subcommand(1);
    g::CommonOptions common;
    auto add_common = [&](CLI::App* sub) {
        sub->add_option("--repo", common.grade.repo, "The grader's own copy of gfxlabs (default: this build's source)");
        sub->add_option("--labs-root", common.grade.labs_root, "Folder of the labs' given code (default: REPO/labs)");
        sub->add_option("--solutions", common.grade.solutions_root, "Folder of the solutions (default: REPO/solutions)");
        sub->add_option("--references", common.grade.references_root, "Golden images (default: REPO/assets/reference)");
        sub->add_option("--work", common.grade.work_root, "Builds and the reference cache (default: REPO/build/grade)");
        sub->add_option("--lab", common.grade.labs, "Only this lab (repeatable)");
        sub->add_option("--case", common.grade.case_patterns, "Only cases matching: a name, a prefix ending at a dot, or a glob");
        sub->add_flag("--golden", common.golden, "Compare with the golden images even where solutions/ exists");
        sub->add_flag("--no-hidden", common.no_hidden, "Leave out the hidden cases");
        sub->add_flag("--rlimits-only", common.grade.force_rlimits_only, "Do not use bubblewrap (resource limits only)");
        sub->add_option("-j,--jobs", common.grade.jobs, "Cases (or submissions, for batch) run at once");
        sub->add_option("--cuda", common.grade.cuda,
                        "Compile the labs' CUDA code: auto (where this machine has an NVIDIA GPU), on, off")
            ->check(CLI::IsMember({"auto", "on", "off"}));
        sub->add_flag("--quiet", common.quiet, "No progress and no table");
    };

    auto* grade = app.add_subcommand("grade", "Grade one submission (default: this repository's labs/)");
    std::string submission, out_dir = "grade-out";
    grade->add_option("submission", submission, "A tree laid out like labs/ (or an archive of one)");
    grade->add_option("--out", out_dir, "Report folder");
    add_common(grade);

    auto* diff = app.add_subcommand("diff", "Compare two images and print every metric");
    g::DiffOptions diff_options;
    std::string heatmap_path, heatmap_source = "flip";
    diff->add_option("a", diff_options.student, "The image under test (.png, .hdr, .pfm)")->required();
    diff->add_option("b", diff_options.reference, "The reference image")->required();
    diff->add_option("--heatmap", heatmap_path, "Write a heat map of the difference (PNG)");
    diff->add_option("--heatmap-of", heatmap_source, "flip (default) or error")->check(CLI::IsMember({"flip", "error"}));
    diff->add_option("--tolerance", diff_options.tolerance, "Per-channel tolerance (8-bit steps, or absolute for HDR)");
    diff->add_option("--ppd", diff_options.pixels_per_degree, "FLIP's pixels per degree of visual angle");
    diff->add_option("--worst", diff_options.worst_count, "How many of the worst pixels to list");
    diff->add_flag("--json", diff_options.json, "Print JSON");

    auto* bless = app.add_subcommand("bless", "Render the golden images from the solutions into assets/reference/");
    bool check = false;
    bless->add_flag("--check", check, "Render into a temporary folder and compare with the golden images");
    add_common(bless);

    auto* batch = app.add_subcommand("batch", "Grade every submission in a folder, in parallel, resumably");
    std::string batch_dir, shard;
    batch->add_option("dir", batch_dir, "Folder of submissions: one folder or archive each")->required();
    batch->add_option("--out", out_dir, "Output folder (results per submission, class summary)");
    batch->add_option("--shard", shard, "K/N: grade only the K-th of N shares of the submissions");
    add_common(batch);

    auto* merge = app.add_subcommand("merge", "Merge the outputs of several batch shards into one class summary");
    std::vector<std::string> merge_dirs;
    merge->add_option("dirs", merge_dirs, "Output folders of the shards")->required();
    merge->add_option("--out", out_dir, "Merged output folder")->required();

    auto* release = app.add_subcommand("release", "Write a student repository without solutions or hidden cases");
    std::string release_dest;
    bool release_force = false;
    release->add_option("dest", release_dest, "New folder to write")->required();
    release->add_flag("--force", release_force, "Replace DEST if it exists");
    add_common(release);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        std::cerr << "gfx-grade: " << e.what() << " (see --help)\n";
        return gfx::exit_code::bad_input;
    }
    try {
        if (*diff) {
            if (!heatmap_path.empty()) diff_options.heatmap = heatmap_path;
            diff_options.heatmap_source = heatmap_source == "error" ? g::HeatMapSource::error : g::HeatMapSource::flip;
            return g::run_diff(diff_options, std::cout, std::cerr);
        }
        g::resolve_defaults(common.grade);
        common.grade.include_hidden = !common.no_hidden;
        common.grade.live_references = !common.golden;
        if (*grade) return g::grade_command(common, submission, out_dir);
        if (*bless) return g::bless_command(common, check);
        if (*batch) return g::batch_command(common, batch_dir, out_dir, shard);
        if (*merge) return g::merge_command(merge_dirs, out_dir);
        if (*release) return g::release_command(common, release_dest, release_force);
    } catch (const gfx::InputError& e) {
        std::cerr << "gfx-grade: " << e.what() << "\n";
        return gfx::exit_code::bad_input;
    } catch (const std::exception& e) {
        std::cerr << "gfx-grade: internal error: " << e.what() << "\n";
        return gfx::exit_code::bad_input;
    }
    return gfx::exit_code::bad_input;
}
