#pragma once
// The grader's reports, all written from one SubmissionResult (result.h):
//
//   report.json   to_json / submission_from_json, a lossless round trip; the
//                 batch command stores each submission's result this way and
//                 `merge` reads them back.
//   junit.xml     JUnit XML as Jenkins, GitLab and Ant read it (a <testsuite>
//                 per lab, a <testcase> per case); tests/report/junit.xsd.
//   results.json  Gradescope's autograder results format.
//   report.html   self-contained (images as data URIs), opens offline.
//   the terminal  a table per lab with subtotals and a score line.
//   class.csv, class.html
//                 submissions x labs, for `batch`.
//
// Every file is written atomically: to a temporary file beside it, then
// renamed, so that an interrupted run never leaves a half report that a
// later `merge` or a CI job would read as whole.
//
// Student text (stderr, messages) may hold anything: every writer makes it
// valid for its format (UTF-8 repaired, XML-forbidden characters replaced,
// terminal control sequences neutralised) and replaces Unicode's bidi
// controls (U+202A-U+202E, U+2066-U+2069, U+200E, U+200F, U+061C), which
// would make a name or message read otherwise than it is.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/files.h"  // write_file_atomic, which every report is written with
#include "report/result.h"

namespace gfx::grade {

// ---------------------------------------------------------------- verdicts

// Every verdict, in the order reports list them.
inline constexpr Verdict all_verdicts[] = {
    Verdict::passed,        Verdict::wrong,   Verdict::bad_output, Verdict::missing_output,
    Verdict::not_attempted, Verdict::crashed, Verdict::timed_out,  Verdict::build_failed,
    Verdict::missing_file, Verdict::grader_error};
// The inverse of verdict_name; nullopt for any other text.
std::optional<Verdict> verdict_from_name(std::string_view name);

// ---------------------------------------------------------------- text

// `text` as valid UTF-8: every byte that is not part of a well-formed UTF-8
// sequence (overlong forms, surrogates and code points over U+10FFFF count as
// malformed) becomes U+FFFD, and so does every bidi control. Valid input
// without bidi controls comes back unchanged.
std::string sanitize_utf8(std::string_view text);
// `text` safe to print to a terminal, its line breaks kept: every other
// control character (ESC, BEL, C1), bidi control and malformed byte becomes
// U+FFFD. For the grader's messages, which quote what a submission named
// (an archive member, a link's target).
std::string terminal_lines(std::string_view text);
// Escapes for XML 1.0 text and attribute values (quotes, <, >, &; tab, CR and
// LF as character references so attribute normalisation keeps them). Input
// goes through sanitize_utf8 first, and characters XML 1.0 forbids (C0
// controls other than tab, LF, CR; U+FFFE, U+FFFF) become U+FFFD.
std::string xml_escape(std::string_view text);
// Escapes for HTML text and attribute values, with the same repairs.
std::string html_escape(std::string_view text);
// Standard base64 (RFC 4648, with padding).
std::string base64_encode(std::string_view bytes);

// ---------------------------------------------------------------- JSON
//
// Field names follow result.h. Numbers that JSON cannot hold (PSNR of
// identical images is +inf; a broken image can give NaN) are written as the
// strings "inf", "-inf" and "nan"; every number field reads back either form.
// Strings are written as valid UTF-8 (sanitize_utf8), so the round trip is
// exact for every result whose strings are valid UTF-8. The top level carries
// "format": "gfx-grade-result" and "version": 1.

nlohmann::json to_json(const SubmissionResult& result);
// One case's metrics as report.json holds them (also `gfx-grade diff --json`).
nlohmann::json metrics_to_json(const Metrics& metrics);
// A number as report.json writes it: finite as is, else "inf", "-inf", "nan".
nlohmann::json json_number(double value);
// Throws std::runtime_error (naming the field) on a document that is not a
// result of this format. Fields that are missing take result.h's defaults.
SubmissionResult submission_from_json(const nlohmann::json& json);
// report.json: to_json, indented.
void write_json_report(const SubmissionResult& result, const std::filesystem::path& file);
// Reads a file written by write_json_report; errors name the file.
SubmissionResult read_json_report(const std::filesystem::path& file);

// ---------------------------------------------------------------- JUnit
//
// <testsuites> per submission, <testsuite> per lab, <testcase> per case with
// classname = lab, name = case, time = the student's seconds. Verdicts:
//   passed                              no child
//   wrong, bad output, no output        <failure message type>
//   crashed, timed out, build failed    <error message type>
//   not attempted                       <skipped message>
// The metrics and times go to the case's <system-out>, the student's stderr
// to its <system-err>; a failed build's log to the suite's <system-err>.
// A lab whose build failed and that lists no cases gets one <testcase> named
// "<lab>.build" with an <error>.
std::string junit_xml(const SubmissionResult& result);
void write_junit(const SubmissionResult& result, const std::filesystem::path& file);

// ---------------------------------------------------------------- Gradescope
//
// Gradescope's results.json: top level score, execution_time, output,
// output_format, visibility, stdout_visibility, tests; per test score,
// max_score, status, name, number, output, output_format, tags, visibility.
// Hidden cases are "after_due_date", the others "visible"; a failed build
// without cases becomes one test worth nothing with the compiler's message.
nlohmann::json gradescope_json(const SubmissionResult& result);
void write_gradescope(const SubmissionResult& result, const std::filesystem::path& file);

// ---------------------------------------------------------------- terminal

// Colour when `stream` is a terminal and NO_COLOR is not set (no-color.org).
bool stream_wants_color(std::FILE* stream);
// The table: per case its verdict, points, max error, PSNR, SSIM, FLIP and
// the student's time against the solution's, with the failure message and
// the stubs reached under each case that did not pass; a subtotal per lab; a
// final score line. ANSI colours only when `color`.
std::string terminal_report(const SubmissionResult& result, bool color);
// terminal_report to `stream`, coloured per stream_wants_color.
void print_terminal_report(const SubmissionResult& result, std::FILE* stream = stdout);

// ---------------------------------------------------------------- HTML

struct HtmlOptions {
    // For a copy that students may see before the due date: hidden cases show
    // their verdict and points only, no images, metrics or output.
    bool redact_hidden = false;
    // Images larger than this are linked (relative path) instead of embedded.
    std::size_t max_embedded_image_bytes = std::size_t(16) << 20;
};

// The page. Image paths in `result` are relative to `report_dir`; PNG files
// there are embedded as data URIs, anything missing or not PNG is named in
// a placeholder.
std::string html_report(const SubmissionResult& result, const std::filesystem::path& report_dir,
                        const HtmlOptions& options = {});
// Writes report_dir/report.html.
void write_html_report(const SubmissionResult& result, const std::filesystem::path& report_dir,
                       const HtmlOptions& options = {});

// ---------------------------------------------------------------- all of them

// report.json, junit.xml, results.json and report.html in `report_dir`.
void write_submission_reports(const SubmissionResult& result,
                              const std::filesystem::path& report_dir);

// ---------------------------------------------------------------- class summary
//
// Rows: submissions in the order given. Lab columns: the union of the
// submissions' labs in order of first appearance.
// CSV (RFC 4180, CRLF line ends): submission, score, max_score, then per lab
// "<lab>" (its score, empty when the submission lacks the lab) and
// "<lab> max", then the submission's count of each verdict. Text fields that
// a spreadsheet would run as a formula (leading = + - @, tab, CR) get a
// leading apostrophe.
std::string class_summary_csv(const std::vector<SubmissionResult>& results);
// The same as one self-contained HTML table, per cell the lab's score and
// its verdict counts. `report_links[i]`, where given and not empty, is the
// relative path of submission i's report.html, which its name links to.
std::string class_summary_html(const std::vector<SubmissionResult>& results,
                               const std::vector<std::filesystem::path>& report_links = {});
// The share of the points of each submission in ten bins (0-9 %, ..., 90-100 %)
// as a self-contained SVG bar chart.
std::string score_histogram_svg(const std::vector<SubmissionResult>& results);
struct CasePassRate {
    std::string name;
    int passed = 0;
    int graded = 0;  // the submissions that had the case
};
// Every case of the class, the lowest pass rate first.
std::vector<CasePassRate> case_pass_rates(const std::vector<SubmissionResult>& results);
// class.html's statistics: the histogram, the pass rates, and the `slowest`
// submissions by grading time with their build and case seconds.
std::string class_statistics_html(const std::vector<SubmissionResult>& results, std::size_t slowest = 10);
// class.csv, class.html and class-histogram.svg in `dir`; names link to dir/<submission>/report.html
// where that file exists (the layout of `batch` and `merge`).
void write_class_summary(const std::vector<SubmissionResult>& results,
                         const std::filesystem::path& dir);

}  // namespace gfx::grade
