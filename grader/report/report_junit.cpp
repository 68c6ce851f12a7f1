// junit.xml: the JUnit XML that Jenkins, GitLab and Ant read (report.h);
// tests/report/junit.xsd is the schema it is checked against.
#include <fmt/format.h>

#include <cmath>
#include <regex>

#include "report/report.h"
#include "report/report_internal.h"

namespace gfx::grade {

namespace {

using detail::Outcome;
using detail::xml_text;

// JUnit readers parse time as a plain decimal: no exponent, no inf.
std::string junit_time(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
    return fmt::format("{:.3f}", seconds);
}

// Only a valid xs:dateTime goes into the timestamp attribute.
bool is_xs_datetime(const std::string& s) {
    static const std::regex pattern(R"(\d{4}-(0[1-9]|1[0-2])-(0[1-9]|[12]\d|3[01]))"  // date
                                    R"(T([01]\d|2[0-3]):[0-5]\d:[0-5]\d(\.\d+)?)"     // time
                                    R"((Z|[+-]\d{2}:\d{2})?)");                       // zone
    return std::regex_match(s, pattern);
}

struct Counts {
    int tests = 0, failures = 0, errors = 0, skipped = 0;
    double time = 0;
    void add(Outcome o, double t) {
        ++tests;
        if (o == Outcome::failure) ++failures;
        if (o == Outcome::error) ++errors;
        if (o == Outcome::skipped) ++skipped;
        if (std::isfinite(t) && t > 0) time += t;
    }
    void add(const Counts& c) {
        tests += c.tests;
        failures += c.failures;
        errors += c.errors;
        skipped += c.skipped;
        time += c.time;
    }
    std::string attributes() const {
        return fmt::format(R"(tests="{}" failures="{}" errors="{}" skipped="{}" time="{}")", tests,
                           failures, errors, skipped, junit_time(time));
    }
};

Counts lab_counts(const LabResult& lab) {
    Counts c;
    for (const CaseResult& k : lab.cases) c.add(detail::outcome(k.verdict), k.student_seconds);
    if (lab.cases.empty() && !lab.build_ok) c.add(Outcome::error, 0);
    return c;
}

void write_case(std::string& out, const CaseResult& c, const std::string& classname) {
    out += fmt::format(R"(    <testcase classname="{}" name="{}" time="{}")", xml_escape(classname),
                       xml_escape(c.name), junit_time(c.student_seconds));
    const Outcome o = detail::outcome(c.verdict);
    const std::string message = xml_escape(c.message.empty() ? verdict_name(c.verdict) : c.message);
    const std::string type = xml_escape(verdict_name(c.verdict));
    out += ">\n";
    switch (o) {
        case Outcome::passed:
            break;
        case Outcome::skipped:
            out += fmt::format("      <skipped message=\"{}\"/>\n", message);
            break;
        case Outcome::failure:
        case Outcome::error:
            out += fmt::format("      <{} message=\"{}\" type=\"{}\">{}</{}>\n",
                               o == Outcome::failure ? "failure" : "error", message, type,
                               xml_text(c.message), o == Outcome::failure ? "failure" : "error");
            break;
    }
    out += "      <system-out>" + xml_text(detail::case_details_text(c)) + "</system-out>\n";
    if (!c.stderr_tail.empty())
        out += "      <system-err>" + xml_text(c.stderr_tail) + "</system-err>\n";
    out += "    </testcase>\n";
}

}  // namespace

std::string junit_xml(const SubmissionResult& result) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    Counts total;
    std::vector<Counts> per_lab;
    for (const LabResult& lab : result.labs) {
        per_lab.push_back(lab_counts(lab));
        total.add(per_lab.back());
    }
    out += fmt::format("<testsuites name=\"{}\" {}>\n", xml_escape(result.submission),
                       total.attributes());
    const std::string timestamp =
        is_xs_datetime(result.graded_at) ? " timestamp=\"" + result.graded_at + "\"" : "";
    for (std::size_t i = 0; i < result.labs.size(); ++i) {
        const LabResult& lab = result.labs[i];
        out += fmt::format("  <testsuite name=\"{}\" {}{} id=\"{}\">\n", xml_escape(lab.lab),
                           per_lab[i].attributes(), timestamp, i);
        out += "    <properties>\n";
        const auto property = [&](const char* name, const std::string& value) {
            out += fmt::format("      <property name=\"{}\" value=\"{}\"/>\n", name,
                               xml_escape(value));
        };
        property("title", lab.title);
        property("score", detail::format_number(detail::lab_points(lab)));
        property("max_score", detail::format_number(detail::lab_max_points(lab)));
        property("build_ok", lab.build_ok ? "true" : "false");
        if (!result.sandbox.empty()) property("sandbox", result.sandbox);
        out += "    </properties>\n";
        for (const CaseResult& c : lab.cases) write_case(out, c, lab.lab);
        if (lab.cases.empty() && !lab.build_ok) {
            CaseResult build;
            build.name = lab.lab + ".build";
            build.verdict = Verdict::build_failed;
            build.message = "the submission did not build";
            write_case(out, build, lab.lab);
        }
        if (!lab.build_ok && !lab.build_log.empty())
            out += "    <system-err>" + xml_text(lab.build_log) + "</system-err>\n";
        out += "  </testsuite>\n";
    }
    out += "</testsuites>\n";
    return out;
}

void write_junit(const SubmissionResult& result, const std::filesystem::path& file) {
    write_file_atomic(file, junit_xml(result));
}

}  // namespace gfx::grade
