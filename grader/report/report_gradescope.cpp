// results.json in Gradescope's autograder format (report.h). Only fields
// that the format defines ("Autograder Specifications", Output format):
//   top level: score, execution_time, output, output_format, visibility,
//              stdout_visibility, tests
//   per test:  score, max_score, status, name, number, output, output_format,
//              tags, visibility
#include <fmt/format.h>

#include <cmath>

#include "report/report.h"
#include "report/report_internal.h"

namespace gfx::grade {

namespace {

using nlohmann::json;

// Gradescope rejects results.json with NaN/Inf (not JSON); a score is finite.
double finite(double v) { return std::isfinite(v) ? v : 0.0; }

json test_json(const CaseResult& c, const std::string& number, std::string output) {
    json tags = json::array();
    tags.push_back(sanitize_utf8(c.lab));
    tags.push_back(verdict_name(c.verdict));
    if (c.stress) tags.push_back("stress");
    if (c.hidden) tags.push_back("hidden");
    return {{"score", finite(c.points)},
            {"max_score", finite(c.max_points)},
            {"status", c.verdict == Verdict::passed ? "passed" : "failed"},
            {"name", sanitize_utf8(c.name)},
            {"number", number},
            {"output", sanitize_utf8(output)},
            {"output_format", "text"},
            {"tags", std::move(tags)},
            // Hidden cases tell students nothing until the due date.
            {"visibility", c.hidden ? "after_due_date" : "visible"}};
}

}  // namespace

nlohmann::json gradescope_json(const SubmissionResult& result) {
    json tests = json::array();
    double seconds = 0;
    int passed = 0, total = 0;
    for (std::size_t i = 0; i < result.labs.size(); ++i) {
        const LabResult& lab = result.labs[i];
        for (std::size_t k = 0; k < lab.cases.size(); ++k) {
            const CaseResult& c = lab.cases[k];
            std::string output = detail::case_details_text(c);
            if (!c.stderr_tail.empty()) output += "\nstderr:\n" + c.stderr_tail;
            if (c.verdict == Verdict::build_failed && !lab.build_log.empty())
                output += "\ncompiler:\n" + lab.build_log;
            tests.push_back(test_json(c, fmt::format("{}.{}", i + 1, k + 1), std::move(output)));
            // Visible cases only: the total is shown at once, and a hidden
            // case's time is a channel out of it (a run sees its case's
            // arguments and can sleep in proportion to a parameter).
            if (!c.hidden && std::isfinite(c.student_seconds) && c.student_seconds > 0)
                seconds += c.student_seconds;
            ++total;
            if (c.verdict == Verdict::passed) ++passed;
        }
        if (lab.cases.empty() && !lab.build_ok) {
            CaseResult build;
            build.lab = lab.lab;
            build.name = lab.lab + ".build";
            build.verdict = Verdict::build_failed;
            tests.push_back(test_json(build, fmt::format("{}.0", i + 1),
                                      "the submission did not build\n" + lab.build_log));
        }
    }
    std::string output =
        fmt::format("{}: {} / {} points, {} of {} cases passed", result.submission,
                    detail::format_number(finite(result.score())),
                    detail::format_number(finite(result.max_score())), passed, total);
    for (const LabResult& lab : result.labs)
        if (!lab.build_ok) output += fmt::format("\n{}: the build failed", lab.lab);
    return {{"score", finite(result.score())},
            {"execution_time", static_cast<long long>(std::ceil(seconds))},
            {"output", sanitize_utf8(output)},
            {"output_format", "text"},
            {"visibility", "visible"},
            {"stdout_visibility", "hidden"},
            {"tests", std::move(tests)}};
}

void write_gradescope(const SubmissionResult& result, const std::filesystem::path& file) {
    write_file_atomic(file, gradescope_json(result).dump(2) + "\n");
}

}  // namespace gfx::grade
