// The grader's reports (grader/report/report.h, progress.h): exact content for
// synthetic results, escapes of hostile strings, the JSON round trip, the
// JUnit XML against tests/report/junit.xsd, Gradescope's key set, and the
// HTML page rendered in headless Chromium.
#include "report/report.h"

#include <gfx/image.h>

#include <array>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "report/progress.h"

namespace fs = std::filesystem;
using namespace gfx::grade;
using nlohmann::json;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
const std::string fffd = "\xEF\xBF\xBD";

// Student output at its worst: NUL, escape sequences, a bare CR, invalid
// UTF-8, a surrogate, U+FFFE, markup and a CDATA end.
const std::string hostile = std::string("bad\0byte", 8) +
                            "\x01\x1b[31mred\x1b[0m\r\n<b>&amp;\"quote'</b> ]]> \xff\xfe "
                            "\xED\xA0\x80 \xEF\xBF\xBE caf\xC3\xA9 \xF0\x9F\x98\x80";

struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& name) {
        static std::atomic<int> n{0};
        path = fs::temp_directory_path() / ("gfx-report-test-" + name + "-" +
                                            std::to_string(::getpid()) + "-" + std::to_string(n++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The output of a shell command and its exit status.
std::pair<int, std::string> run(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return {-1, ""};
    std::array<char, 4096> buffer{};
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        out.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool have(const std::string& tool) { return run("command -v " + tool).first == 0; }

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

Metrics sample_metrics() {
    Metrics m;
    m.width = 8;
    m.height = 8;
    m.max_error = 12;
    m.mean_error = 0.75;
    m.fail_share = 0.03125;
    m.psnr = 38.25;
    m.ssim = 0.981;
    m.flip_mean = 0.0123;
    m.flip_p50 = 0.01;
    m.flip_p95 = 0.03;
    m.flip_p99 = 0.05;
    m.nonfinite_pixels = 2;
    m.worst.push_back({3, 4, 12, {255, 12, 0, 255}, {243, 0, 0, 255}});
    m.worst.push_back({7, 0, 9, {1, 2, 3, 255}, {10, 2, 3, 255}});
    return m;
}

CaseResult make_case(const std::string& lab, const std::string& name, Verdict v, double points,
                     double max_points) {
    CaseResult c;
    c.lab = lab;
    c.name = name;
    c.scene = "gradient";
    c.verdict = v;
    c.points = points;
    c.max_points = max_points;
    c.message = v == Verdict::passed ? "ok" : std::string(verdict_name(v));
    c.student_seconds = 0.25;
    c.reference_seconds = 0.125;
    return c;
}

// Two labs: one graded (every verdict the runner gives), one whose build
// failed before any case ran.
SubmissionResult sample_result() {
    SubmissionResult r;
    r.submission = "alice";
    r.source = "/subs/alice";
    r.sandbox = "bubblewrap: no network";
    r.graded_at = "2026-12-13T19:00:00Z";
    LabResult lab;
    lab.lab = "fixture";
    lab.title = "Test fixture: a gradient";

    CaseResult wrong = make_case("fixture", "fixture.shade.wrong", Verdict::wrong, 0, 2);
    wrong.metrics = sample_metrics();
    wrong.message = "max error 12 > tolerance 0";
    wrong.description = "the gradient, off by a bit";
    wrong.student_image = "img/student.png";
    wrong.reference_image = "img/reference.png";
    wrong.heatmap_image = "img/heat.png";
    lab.cases.push_back(wrong);

    CaseResult passed = make_case("fixture", "fixture.shade.gradient", Verdict::passed, 1, 1);
    passed.metrics = Metrics{};
    passed.metrics->width = passed.metrics->height = 8;
    passed.metrics->psnr = inf;
    lab.cases.push_back(passed);

    CaseResult todo = make_case("fixture", "fixture.shade.todo", Verdict::not_attempted, 0, 1);
    todo.todos = {"fixture.shade", "fixture.tint"};
    todo.message = "not implemented: fixture.shade";
    lab.cases.push_back(todo);

    CaseResult crashed = make_case("fixture", "fixture.shade.crash", Verdict::crashed, 0, 1);
    crashed.stderr_tail = hostile;
    crashed.message = "killed by signal 11 " + hostile;
    lab.cases.push_back(crashed);

    CaseResult slow = make_case("fixture", "fixture.shade.slow", Verdict::timed_out, 0, 1);
    slow.stress = true;
    slow.student_seconds = 30;
    lab.cases.push_back(slow);

    CaseResult hidden = make_case("fixture", "fixture.shade.hidden", Verdict::passed, 2, 2);
    hidden.hidden = true;
    hidden.student_image = "img/student.png";
    lab.cases.push_back(hidden);
    r.labs.push_back(lab);

    LabResult broken;
    broken.lab = "scanline";
    broken.title = "Scanline rasterization";
    broken.build_ok = false;
    broken.build_log = "scanline.cpp:12:5: error: expected ';' before '}' token\n" + hostile;
    r.labs.push_back(broken);
    return r;
}

// Field by field, NaN equal to NaN: what "lossless" means for the round trip.
bool same(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return a == b && std::signbit(a) == std::signbit(b);
}
bool same(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same(a[i], b[i])) return false;
    return true;
}
void check_same(const Metrics& a, const Metrics& b) {
    CHECK(a.width == b.width);
    CHECK(a.height == b.height);
    CHECK(same(a.max_error, b.max_error));
    CHECK(same(a.mean_error, b.mean_error));
    CHECK(same(a.fail_share, b.fail_share));
    CHECK(same(a.psnr, b.psnr));
    CHECK(same(a.ssim, b.ssim));
    CHECK(same(a.flip_mean, b.flip_mean));
    CHECK(same(a.flip_p50, b.flip_p50));
    CHECK(same(a.flip_p95, b.flip_p95));
    CHECK(same(a.flip_p99, b.flip_p99));
    CHECK(a.nonfinite_pixels == b.nonfinite_pixels);
    REQUIRE(a.worst.size() == b.worst.size());
    for (std::size_t i = 0; i < a.worst.size(); ++i) {
        CHECK(a.worst[i].x == b.worst[i].x);
        CHECK(a.worst[i].row == b.worst[i].row);
        CHECK(same(a.worst[i].error, b.worst[i].error));
        CHECK(same(a.worst[i].student, b.worst[i].student));
        CHECK(same(a.worst[i].reference, b.worst[i].reference));
    }
}
void check_same(const SubmissionResult& a, const SubmissionResult& b) {
    CHECK(a.submission == b.submission);
    CHECK(a.source == b.source);
    CHECK(a.sandbox == b.sandbox);
    CHECK(a.unsandboxed == b.unsandboxed);
    CHECK(a.graded_at == b.graded_at);
    REQUIRE(a.labs.size() == b.labs.size());
    for (std::size_t i = 0; i < a.labs.size(); ++i) {
        const LabResult &x = a.labs[i], &y = b.labs[i];
        CHECK(x.lab == y.lab);
        CHECK(x.title == y.title);
        CHECK(x.build_ok == y.build_ok);
        CHECK(x.build_log == y.build_log);
        REQUIRE(x.cases.size() == y.cases.size());
        for (std::size_t k = 0; k < x.cases.size(); ++k) {
            const CaseResult &c = x.cases[k], &d = y.cases[k];
            CHECK(c.lab == d.lab);
            CHECK(c.name == d.name);
            CHECK(c.scene == d.scene);
            CHECK(c.description == d.description);
            CHECK(c.hidden == d.hidden);
            CHECK(c.stress == d.stress);
            CHECK(c.verdict == d.verdict);
            CHECK(same(c.points, d.points));
            CHECK(same(c.max_points, d.max_points));
            CHECK(c.message == d.message);
            CHECK(c.todos == d.todos);
            REQUIRE(c.metrics.has_value() == d.metrics.has_value());
            if (c.metrics) check_same(*c.metrics, *d.metrics);
            CHECK(same(c.student_seconds, d.student_seconds));
            CHECK(same(c.reference_seconds, d.reference_seconds));
            CHECK(c.stderr_tail == d.stderr_tail);
            CHECK(c.student_image == d.student_image);
            CHECK(c.reference_image == d.reference_image);
            CHECK(c.heatmap_image == d.heatmap_image);
        }
    }
}

// The sample with valid UTF-8 everywhere: what survives JSON exactly.
SubmissionResult valid_utf8(SubmissionResult r) {
    for (LabResult& lab : r.labs) {
        lab.build_log = sanitize_utf8(lab.build_log);
        for (CaseResult& c : lab.cases) {
            c.stderr_tail = sanitize_utf8(c.stderr_tail);
            c.message = sanitize_utf8(c.message);
        }
    }
    return r;
}

}  // namespace

// ------------------------------------------------------------------ text

TEST_CASE("report: sanitize_utf8 replaces each maximal ill-formed subpart by one U+FFFD",
          "[report]") {
    CHECK(sanitize_utf8("plain ascii") == "plain ascii");
    CHECK(sanitize_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80") ==
          "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
    CHECK(sanitize_utf8(std::string("a\0b", 3)) == std::string("a\0b", 3));  // valid UTF-8
    CHECK(sanitize_utf8("\xff") == fffd);
    CHECK(sanitize_utf8("\xC0\xAF") == fffd + fffd);                        // overlong '/'
    CHECK(sanitize_utf8("\xE0\x80\xAF") == fffd + fffd + fffd);             // overlong, 3 bytes
    CHECK(sanitize_utf8("\xED\xA0\x80") == fffd + fffd + fffd);             // a surrogate
    CHECK(sanitize_utf8("\xF4\x90\x80\x80") == fffd + fffd + fffd + fffd);  // over U+10FFFF
    CHECK(sanitize_utf8("\xE2\x82"
                        "A") == fffd + "A");       // truncated, then good
    CHECK(sanitize_utf8("\xF0\x9F\x98") == fffd);  // truncated at the end
    CHECK(sanitize_utf8("\x80x") == fffd + "x");   // stray continuation
}

TEST_CASE("report: xml_escape makes any bytes legal XML 1.0", "[report]") {
    CHECK(xml_escape("<a href=\"x\">&'</a>") ==
          "&lt;a href=&quot;x&quot;&gt;&amp;&apos;&lt;/a&gt;");
    CHECK(xml_escape("a\tb\nc\rd") == "a&#9;b&#10;c&#13;d");
    CHECK(xml_escape("\x01\x1b[31m") == fffd + fffd + "[31m");
    CHECK(xml_escape(std::string("\0", 1)) == fffd);
    CHECK(xml_escape("\xEF\xBF\xBE\xEF\xBF\xBF") == fffd + fffd);  // U+FFFE, U+FFFF
    CHECK(xml_escape("]]>") == "]]&gt;");
    CHECK(xml_escape("\xff") == fffd);
    CHECK(xml_escape("caf\xC3\xA9") == "caf\xC3\xA9");
    CHECK(html_escape("<script>alert('x')</script>") ==
          "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;");
    CHECK(html_escape("a\nb") == "a\nb");
}

TEST_CASE("report: base64 matches RFC 4648's test vectors", "[report]") {
    CHECK(base64_encode("") == "");
    CHECK(base64_encode("f") == "Zg==");
    CHECK(base64_encode("fo") == "Zm8=");
    CHECK(base64_encode("foo") == "Zm9v");
    CHECK(base64_encode("foob") == "Zm9vYg==");
    CHECK(base64_encode("fooba") == "Zm9vYmE=");
    CHECK(base64_encode("foobar") == "Zm9vYmFy");
    CHECK(base64_encode(std::string("\xff\x00\x80", 3)) == "/wCA");
}

TEST_CASE("report: base64 of an input longer than one encoder call (3 MiB)", "[report]") {
    // The encoder is called per 3 MiB (a multiple of three bytes): the chunks
    // join without padding between them.
    const std::string big(std::size_t(3) << 20, 'x');
    const std::string encoded = base64_encode(big + "fo");
    REQUIRE(encoded.size() == 4 * (((std::size_t(3) << 20) + 2 + 2) / 3));
    CHECK(encoded.substr(0, 8) == "eHh4eHh4");
    CHECK(encoded.substr(encoded.size() - 4) == "Zm8=");
    CHECK(encoded.find('=') == encoded.size() - 1);
}

TEST_CASE("report: verdict names read back", "[report]") {
    for (Verdict v : all_verdicts) CHECK(verdict_from_name(verdict_name(v)) == v);
    CHECK_FALSE(verdict_from_name("Passed").has_value());
    CHECK_FALSE(verdict_from_name("").has_value());
    CHECK(std::size(all_verdicts) == 10);
}

TEST_CASE("report: write_file_atomic replaces the file whole and leaves no temporary", "[report]") {
    TempDir dir("atomic");
    const fs::path file = dir.path / "out.txt";
    write_file_atomic(file, "first");
    write_file_atomic(file, "second");
    CHECK(read_text(file) == "second");
    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir.path)) {
        (void)e;
        ++entries;
    }
    CHECK(entries == 1);
    CHECK_THROWS_WITH(write_file_atomic(dir.path / "no" / "such" / "dir.txt", "x"),
                      Catch::Contains("no/such/dir.txt"));
}

// ------------------------------------------------------------------ JSON

TEST_CASE("report: JSON round trip is lossless, +inf PSNR included", "[report][json]") {
    const SubmissionResult r = valid_utf8(sample_result());
    const std::string text = to_json(r).dump();
    const SubmissionResult back = submission_from_json(json::parse(text));
    check_same(r, back);
    CHECK(std::isinf(back.labs[0].cases[1].metrics->psnr));
    CHECK(back.labs[0].cases[1].metrics->psnr > 0);
    // And again: the second trip is byte for byte the first.
    CHECK(to_json(back).dump() == text);
}

TEST_CASE("report: JSON keeps every double exactly and encodes non-finite ones as strings",
          "[report][json]") {
    SubmissionResult r;
    LabResult lab;
    lab.lab = "x";
    CaseResult c;
    Metrics m;
    m.max_error = 0.1;
    m.mean_error = 1.0 / 3.0;
    m.fail_share = 5e-324;  // the smallest subnormal
    m.psnr = -inf;
    m.ssim = std::numeric_limits<double>::quiet_NaN();
    m.flip_mean = 1.7976931348623157e308;
    m.flip_p50 = -0.0;
    m.nonfinite_pixels = std::size_t(1) << 40;
    m.worst.push_back({-5, 7, inf, {inf, -inf, std::nan("")}, {0.5}});
    c.metrics = m;
    c.student_seconds = 123456.789012345;
    lab.cases.push_back(c);
    r.labs.push_back(lab);

    const json j = to_json(r);
    const json& jm = j["labs"][0]["cases"][0]["metrics"];
    CHECK(jm["psnr"] == "-inf");
    CHECK(jm["ssim"] == "nan");
    CHECK(jm["worst"][0]["error"] == "inf");
    CHECK(jm["worst"][0]["student"] == json::array({"inf", "-inf", "nan"}));
    CHECK(jm["max_error"].is_number_float());
    CHECK(j["format"] == "gfx-grade-result");
    CHECK(j["version"] == 1);
    const SubmissionResult back = submission_from_json(json::parse(j.dump(2)));
    check_same(r, back);
}

TEST_CASE("report: the JSON's field names and values for one case", "[report][json]") {
    SubmissionResult r;
    r.submission = "bob";
    LabResult lab;
    lab.lab = "fixture";
    CaseResult c = make_case("fixture", "fixture.a", Verdict::not_attempted, 0, 1);
    c.todos = {"fixture.shade"};
    lab.cases.push_back(c);
    r.labs.push_back(lab);
    const json expected = json::parse(R"({
      "format": "gfx-grade-result", "version": 1,
      "submission": "bob", "source": "", "sandbox": "", "unsandboxed": false, "graded_at": "", "layout": "", "seconds": 0.0,
      "rejected": "",
      "score": 0.0, "max_score": 1.0,
      "labs": [{"lab": "fixture", "title": "", "build_ok": true, "build_log": "", "build_error": "",
        "missing_file": "", "build_seconds": 0.0,
        "cases": [{"lab": "fixture", "name": "fixture.a", "scene": "gradient", "description": "",
          "hidden": false, "stress": false, "verdict": "not attempted", "points": 0.0,
          "max_points": 1.0, "message": "not attempted", "todos": ["fixture.shade"],
          "metrics": null, "student_seconds": 0.25, "reference_seconds": 0.125,
          "stderr_tail": "", "notes": [], "diagnosis": "", "student_image": "", "reference_image": "",
          "heatmap_image": "", "zoom_image": "", "flip_image": "", "zoom_region": "", "tolerance": 0.0}]}]
    })");
    CHECK(to_json(r) == expected);
}

TEST_CASE("report: JSON with invalid UTF-8 still dumps, the bad bytes as U+FFFD",
          "[report][json]") {
    const SubmissionResult r = sample_result();
    std::string text;
    REQUIRE_NOTHROW(text = to_json(r).dump());
    const SubmissionResult back = submission_from_json(json::parse(text));
    CHECK(back.labs[0].cases[3].stderr_tail == sanitize_utf8(hostile));
    CHECK(back.labs[0].cases[3].stderr_tail.find(fffd) != std::string::npos);
    CHECK(back.labs[0].cases[3].stderr_tail.find(std::string("\0", 1)) != std::string::npos);
}

TEST_CASE("report: malformed result JSON is rejected, naming the field", "[report][json]") {
    json j = to_json(valid_utf8(sample_result()));
    CHECK_THROWS_WITH(submission_from_json(json::array()), Catch::Contains("the document"));
    json no_format = j;
    no_format.erase("format");
    CHECK_THROWS_WITH(submission_from_json(no_format), Catch::Contains("format"));
    json bad_points = j;
    bad_points["labs"][0]["cases"][2]["points"] = "three";
    CHECK_THROWS_WITH(submission_from_json(bad_points), Catch::Contains("labs[0].cases[2].points"));
    json bad_verdict = j;
    bad_verdict["labs"][0]["cases"][0]["verdict"] = "great";
    CHECK_THROWS_WITH(submission_from_json(bad_verdict),
                      Catch::Contains("labs[0].cases[0].verdict"));
    json bad_width = j;
    bad_width["labs"][0]["cases"][0]["metrics"]["width"] = -3;
    CHECK_THROWS_WITH(submission_from_json(bad_width), Catch::Contains("metrics.width"));
    json bad_todo = j;
    bad_todo["labs"][0]["cases"][2]["todos"][1] = 7;
    CHECK_THROWS_WITH(submission_from_json(bad_todo), Catch::Contains("labs[0].cases[2].todos[1]"));
}

TEST_CASE("report: report.json written and read back from a file", "[report][json]") {
    TempDir dir("json");
    const SubmissionResult r = valid_utf8(sample_result());
    write_json_report(r, dir.path / "report.json");
    check_same(r, read_json_report(dir.path / "report.json"));
    std::ofstream(dir.path / "broken.json") << "{\"format\": ";
    CHECK_THROWS_WITH(read_json_report(dir.path / "broken.json"), Catch::Contains("broken.json"));
    CHECK_THROWS_WITH(read_json_report(dir.path / "none.json"), Catch::Contains("none.json"));
}

// ------------------------------------------------------------------ JUnit

TEST_CASE("report: JUnit XML of a small result, exactly", "[report][junit]") {
    SubmissionResult r;
    r.submission = "bob & co";
    r.graded_at = "2026-12-13T19:00:00Z";
    LabResult lab;
    lab.lab = "fixture";
    lab.title = "T";
    CaseResult ok = make_case("fixture", "fixture.ok", Verdict::passed, 1, 1);
    ok.scene.clear();
    CaseResult crash = make_case("fixture", "fixture.crash", Verdict::crashed, 0, 2);
    crash.scene.clear();
    crash.message = "killed by \"signal\" 11\n<core>";
    crash.reference_seconds = 0;
    crash.stderr_tail = "boom\x1b!";
    lab.cases = {ok, crash};
    r.labs.push_back(lab);
    const std::string expected =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<testsuites name=\"bob &amp; co\" tests=\"2\" failures=\"0\" errors=\"1\" skipped=\"0\" "
        "time=\"0.500\">\n"
        "  <testsuite name=\"fixture\" tests=\"2\" failures=\"0\" errors=\"1\" skipped=\"0\" "
        "time=\"0.500\""
        " timestamp=\"2026-12-13T19:00:00Z\" id=\"0\">\n"
        "    <properties>\n"
        "      <property name=\"title\" value=\"T\"/>\n"
        "      <property name=\"score\" value=\"1\"/>\n"
        "      <property name=\"max_score\" value=\"3\"/>\n"
        "      <property name=\"build_ok\" value=\"true\"/>\n"
        "    </properties>\n"
        "    <testcase classname=\"fixture\" name=\"fixture.ok\" time=\"0.250\">\n"
        "      <system-out>fixture.ok: passed (1 / 1 points)\n"
        "ok\n"
        "time: student 0.250 s, solution 0.125 s (2.00x)\n"
        "</system-out>\n"
        "    </testcase>\n"
        "    <testcase classname=\"fixture\" name=\"fixture.crash\" time=\"0.250\">\n"
        "      <error message=\"killed by &quot;signal&quot; 11&#10;&lt;core&gt;\" "
        "type=\"crashed\">"
        "killed by &quot;signal&quot; 11\n&lt;core&gt;</error>\n"
        "      <system-out>fixture.crash: crashed (0 / 2 points)\n"
        "killed by &quot;signal&quot; 11\n"
        "&lt;core&gt;\n"
        "time: student 0.250 s\n"
        "</system-out>\n"
        "      <system-err>boom" +
        fffd +
        "!</system-err>\n"
        "    </testcase>\n"
        "  </testsuite>\n"
        "</testsuites>\n";
    CHECK(junit_xml(r) == expected);
}

TEST_CASE("report: JUnit counts, outcomes and the failed build", "[report][junit]") {
    const std::string xml = junit_xml(sample_result());
    // fixture: 6 cases (wrong, passed, not attempted, crashed, timed out,
    // passed); scanline: one build error.
    CHECK(
        xml.find("<testsuites name=\"alice\" tests=\"7\" failures=\"1\" errors=\"3\" skipped=\"1\" "
                 "time=\"31.250\">") != std::string::npos);
    CHECK(
        xml.find(
            "<testsuite name=\"fixture\" tests=\"6\" failures=\"1\" errors=\"2\" skipped=\"1\"") !=
        std::string::npos);
    CHECK(
        xml.find(
            "<testsuite name=\"scanline\" tests=\"1\" failures=\"0\" errors=\"1\" skipped=\"0\"") !=
        std::string::npos);
    CHECK(xml.find("<failure message=\"max error 12 &gt; tolerance 0\" type=\"wrong\">") !=
          std::string::npos);
    CHECK(xml.find("<skipped message=\"not implemented: fixture.shade\"/>") != std::string::npos);
    CHECK(xml.find("<error message=\"timed out\" type=\"timed out\">") != std::string::npos);
    CHECK(xml.find("<testcase classname=\"scanline\" name=\"scanline.build\" time=\"0.000\">") !=
          std::string::npos);
    CHECK(xml.find("expected &apos;;&apos; before &apos;}&apos; token") != std::string::npos);
    // The metrics are in the wrong case's system-out.
    CHECK(xml.find("PSNR: 38.2 dB, SSIM: 0.981, FLIP: mean 0.0123") != std::string::npos);
    CHECK(xml.find("(3, 4) error 12: student [255, 12, 0, 255], reference [243, 0, 0, 255]") !=
          std::string::npos);
    // Nothing XML forbids made it through.
    CHECK(xml.find('\x1b') == std::string::npos);
    CHECK(xml.find('\0') == std::string::npos);
    CHECK(xml.find('\x01') == std::string::npos);
    CHECK(sanitize_utf8(xml) == xml);
}

TEST_CASE("report: JUnit times and timestamps that readers would choke on are left out",
          "[report][junit]") {
    SubmissionResult r = sample_result();
    r.graded_at = "yesterday";
    r.labs[0].cases[0].student_seconds = std::nan("");
    r.labs[0].cases[1].student_seconds = -2;
    r.labs[0].cases[2].student_seconds = inf;
    r.labs[0].cases[3].student_seconds = 1e-9;
    const std::string xml = junit_xml(r);
    CHECK(xml.find("timestamp=") == std::string::npos);
    CHECK(xml.find("name=\"fixture.shade.wrong\" time=\"0.000\"") != std::string::npos);
    CHECK(xml.find("name=\"fixture.shade.gradient\" time=\"0.000\"") != std::string::npos);
    CHECK(xml.find("name=\"fixture.shade.todo\" time=\"0.000\"") != std::string::npos);
    CHECK(xml.find("name=\"fixture.shade.crash\" time=\"0.000\"") != std::string::npos);
    // The suite's time: the finite, positive ones (30 + 0.25 + 1e-9).
    CHECK(xml.find("<testsuite name=\"fixture\" tests=\"6\" failures=\"1\" errors=\"2\" "
                   "skipped=\"1\" time=\"30.250\"") != std::string::npos);
    r.graded_at = "2026-12-13T19:00:00.5+01:00";
    CHECK(junit_xml(r).find("timestamp=\"2026-12-13T19:00:00.5+01:00\"") != std::string::npos);
}

TEST_CASE("report: junit.xml is well formed and valid against tests/report/junit.xsd",
          "[report][junit]") {
    REQUIRE(have("xmllint"));  // Debian libxml2-utils (tools/setup.sh --test)
    const fs::path xsd = GFX_SOURCE_DIR "/tests/report/junit.xsd";
    TempDir dir("junit");
    const fs::path file = dir.path / "junit.xml";
    write_junit(sample_result(), file);
    const auto [rc, out] = run("xmllint --noout --schema " + quote(xsd) + " " + quote(file));
    INFO(out);
    CHECK(rc == 0);

    // An XML reader gets the hostile message back, minus what XML forbids.
    const auto [rc2, message] =
        run("xmllint --xpath 'string(//testcase[@name=\"fixture.shade.crash\"]/error/@message)' " +
            quote(file));
    CHECK(rc2 == 0);
    CHECK(message.find("killed by signal 11 bad" + fffd + "byte" + fffd + fffd + "[31mred") == 0);
    CHECK(message.find("\r\n<b>&amp;\"quote'</b> ]]> ") != std::string::npos);  // CR survived
    CHECK(message.find("caf\xC3\xA9 \xF0\x9F\x98\x80") != std::string::npos);

    // The schema has teeth: these must fail it.
    const auto invalid = [&](const std::string& doc) {
        std::ofstream(dir.path / "bad.xml") << doc;
        return run("xmllint --noout --schema " + quote(xsd) + " " + quote(dir.path / "bad.xml"))
                   .first != 0;
    };
    CHECK(
        invalid("<testsuites><testsuite name=\"a\" tests=\"1\"><testcase "
                "name=\"x\"/></testsuite></testsuites>"));
    CHECK(invalid("<testsuites><testsuite name=\"a\" tests=\"-1\"/></testsuites>"));
    CHECK(invalid(
        "<testsuites><testsuite name=\"a\" tests=\"1\"><testcase name=\"x\" classname=\"a\" "
        "time=\"1e3\"/></testsuite></testsuites>"));
    CHECK(invalid(
        "<testsuites><testsuite name=\"a\" tests=\"1\" timestamp=\"yesterday\"/></testsuites>"));
    CHECK(invalid(
        "<testsuites><testsuite name=\"a\" tests=\"1\"><testcase name=\"x\" classname=\"a\">"
        "<failure/><skipped/></testcase></testsuite></testsuites>"));
    CHECK_FALSE(invalid(
        "<testsuites><testsuite name=\"a\" tests=\"1\"><testcase name=\"x\" classname=\"a\" "
        "time=\"0.5\"><failure message=\"m\">t</failure><system-out>o</system-out>"
        "</testcase></testsuite></testsuites>"));
}

// ------------------------------------------------------------------ Gradescope

TEST_CASE("report: Gradescope results.json has exactly the format's keys", "[report][gradescope]") {
    const json g = gradescope_json(sample_result());
    const std::set<std::string> top_expected = {
        "score",      "execution_time",    "output", "output_format",
        "visibility", "stdout_visibility", "tests"};
    std::set<std::string> top;
    for (const auto& [k, v] : g.items()) top.insert(k);
    CHECK(top == top_expected);
    const std::set<std::string> test_expected = {"score",         "max_score", "status",
                                                 "name",          "number",    "output",
                                                 "output_format", "tags",      "visibility"};
    REQUIRE(g["tests"].size() == 7);
    for (const json& t : g["tests"]) {
        std::set<std::string> keys;
        for (const auto& [k, v] : t.items()) keys.insert(k);
        CHECK(keys == test_expected);
        CHECK(t["score"].is_number());
        CHECK(t["max_score"].is_number());
        CHECK(t["name"].is_string());
        CHECK(t["number"].is_string());
        CHECK(t["output"].is_string());
        CHECK(t["tags"].is_array());
        CHECK((t["status"] == "passed" || t["status"] == "failed"));
    }
    CHECK(g["score"] == 3.0);
    CHECK(g["execution_time"] == 31);  // 31.25 s of student time less the hidden case's 0.25, rounded up
    CHECK(g["visibility"] == "visible");
    CHECK(g["stdout_visibility"] == "hidden");
    CHECK(g["output"] == "alice: 3 / 8 points, 2 of 6 cases passed\nscanline: the build failed");
}

// The top level is visible at once: a hidden case's run time must not reach
// it (its run sees the case's arguments and could sleep to tell them). The
// control: the same case made visible adds its time.
TEST_CASE("report: Gradescope's execution time leaves the hidden cases out", "[report][gradescope]") {
    SubmissionResult r = sample_result();
    CaseResult& hidden = r.labs[0].cases.back();
    REQUIRE(hidden.hidden);
    hidden.student_seconds = 100;
    CHECK(gradescope_json(r)["execution_time"] == 31);
    hidden.hidden = false;
    CHECK(gradescope_json(r)["execution_time"] == 131);
}

TEST_CASE("report: Gradescope hides hidden cases until the due date", "[report][gradescope]") {
    const json g = gradescope_json(sample_result());
    const json& tests = g["tests"];
    CHECK(tests[0]["name"] == "fixture.shade.wrong");
    CHECK(tests[0]["number"] == "1.1");
    CHECK(tests[0]["visibility"] == "visible");
    CHECK(tests[0]["status"] == "failed");
    CHECK(tests[0]["score"] == 0.0);
    CHECK(tests[0]["max_score"] == 2.0);
    CHECK(tests[0]["tags"] == json::array({"fixture", "wrong"}));
    CHECK(tests[1]["status"] == "passed");
    CHECK(tests[4]["tags"] == json::array({"fixture", "timed out", "stress"}));
    CHECK(tests[5]["name"] == "fixture.shade.hidden");
    CHECK(tests[5]["visibility"] == "after_due_date");
    CHECK(tests[5]["tags"] == json::array({"fixture", "passed", "hidden"}));
    int after_due = 0;
    for (const json& t : tests) after_due += t["visibility"] == "after_due_date";
    CHECK(after_due == 1);
    CHECK(tests[6]["name"] == "scanline.build");
    CHECK(tests[6]["number"] == "2.0");
    CHECK(tests[6]["max_score"] == 0.0);
    CHECK(tests[6]["output"].get<std::string>().find("expected ';' before '}' token") !=
          std::string::npos);
    CHECK(tests[3]["output"].get<std::string>().find("stderr:\nbad") != std::string::npos);
    CHECK(tests[2]["output"].get<std::string>().find(
              "not implemented: fixture.shade fixture.tint") != std::string::npos);
    // Dumps with the strict UTF-8 handler: every string is valid.
    CHECK_NOTHROW(g.dump());

    // A score Gradescope could not parse never gets out.
    SubmissionResult broken = sample_result();
    broken.labs[0].cases[0].points = std::nan("");
    broken.labs[0].cases[0].max_points = inf;
    const json b = gradescope_json(broken);
    CHECK(b["tests"][0]["score"] == 0.0);
    CHECK(b["tests"][0]["max_score"] == 0.0);
    CHECK(b["score"] == 0.0);  // the total is NaN too
    CHECK(b.dump().find("null") == std::string::npos);
}

// ------------------------------------------------------------------ terminal

TEST_CASE("report: terminal table of a small result, exactly", "[report][terminal]") {
    SubmissionResult r;
    r.submission = "bob";
    LabResult lab;
    lab.lab = "fixture";
    lab.title = "Gradient";
    CaseResult ok = make_case("fixture", "fixture.ok", Verdict::passed, 1, 1);
    ok.metrics = Metrics{};
    ok.metrics->psnr = inf;
    CaseResult wrong = make_case("fixture", "fixture.wrong.case", Verdict::wrong, 0, 2);
    wrong.metrics = sample_metrics();
    wrong.message = "max error 12 > tolerance 0\x1b[2J";
    wrong.hidden = true;
    lab.cases = {ok, wrong};
    r.labs.push_back(lab);
    const std::string expected =
        "gfx-grade: bob\n"
        "\n"
        "fixture  Gradient\n"
        "  case                         verdict  points  max err     PSNR    SSIM    FLIP  time s  "
        "solution\n"
        "  fixture.ok                   passed    1 / 1        0      inf  1.0000  0.0000   0.250  "
        "   0.125  2.00x\n"
        "  fixture.wrong.case [hidden]  wrong     0 / 2       12  38.2 dB  0.9810  0.0123   0.250  "
        "   0.125  2.00x\n"
        "      max error 12 > tolerance 0" +
        fffd +
        "[2J\n"
        "  subtotal                               1 / 3\n"
        "\n"
        "score: 1 / 3 points (33.3%), 1 of 2 cases passed\n";
    CHECK(terminal_report(r, false) == expected);
}

TEST_CASE("report: a grading without isolation says so in every report", "[report]") {
    SubmissionResult r = sample_result();
    r.unsandboxed = true;
    r.sandbox = "UNSANDBOXED (--unsandboxed): resource limits only";
    CHECK(terminal_report(r, false).find("\nUNSANDBOXED (--unsandboxed)") != std::string::npos);
    CHECK(html_report(r, fs::temp_directory_path()).find("class=\"unsandboxed\"") != std::string::npos);
    CHECK(to_json(r).at("unsandboxed") == true);
    CHECK(submission_from_json(to_json(r)).unsandboxed);
    // The control: an isolated grading has none of it.
    r.unsandboxed = false;
    CHECK(terminal_report(r, false).find("UNSANDBOXED") == std::string::npos);
    CHECK(html_report(r, fs::temp_directory_path()).find("class=\"unsandboxed\"") == std::string::npos);
    CHECK(to_json(r).at("unsandboxed") == false);
}

TEST_CASE("report: terminal colour only when asked, student text never raw", "[report][terminal]") {
    const SubmissionResult r = sample_result();
    const std::string plain = terminal_report(r, false);
    CHECK(plain.find('\x1b') == std::string::npos);
    CHECK(plain.find('\r') == std::string::npos);
    CHECK(plain.find("score: 3 / 8 points (37.5%), 2 of 6 cases passed") != std::string::npos);
    CHECK(plain.find("not implemented: fixture.shade fixture.tint") != std::string::npos);
    CHECK(plain.find(
              "  build failed\n    scanline.cpp:12:5: error: expected ';' before '}' token\n") !=
          std::string::npos);
    CHECK(plain.find("fixture.shade.slow [stress]") != std::string::npos);
    const std::string coloured = terminal_report(r, true);
    CHECK(coloured.find("\x1b[32mpassed ") != std::string::npos);
    CHECK(coloured.find("\x1b[1;31mcrashed") != std::string::npos);
    CHECK(coloured.find("\x1b[33mnot attempted") != std::string::npos);
    // The only escapes are ours: SGR sequences.
    for (std::size_t at = coloured.find('\x1b'); at != std::string::npos;
         at = coloured.find('\x1b', at + 1)) {
        const std::size_t m = coloured.find('m', at);
        REQUIRE(m != std::string::npos);
        const std::string seq = coloured.substr(at + 1, m - at);
        CHECK((seq == "[0m" || seq == "[1m" || seq == "[2m" || seq == "[31m" || seq == "[32m" ||
               seq == "[33m" || seq == "[1;31m" || seq == "[1;32m"));
    }
}

TEST_CASE("report: no colour on a file or with NO_COLOR", "[report][terminal]") {
    FILE* f = std::tmpfile();
    REQUIRE(f);
    CHECK_FALSE(stream_wants_color(f));
    print_terminal_report(sample_result(), f);
    std::rewind(f);
    std::string text(1 << 16, '\0');
    text.resize(std::fread(text.data(), 1, text.size(), f));
    std::fclose(f);
    CHECK(text == terminal_report(sample_result(), false));
    ::setenv("NO_COLOR", "1", 1);
    CHECK_FALSE(stream_wants_color(stdout));
    ::unsetenv("NO_COLOR");
}

// ------------------------------------------------------------------ progress

namespace {

struct FakeClock {
    double now = 0;
    Progress::Clock fn() {
        return [this] { return now; };
    }
};

std::string drain(FILE* f) {
    std::fflush(f);
    std::rewind(f);
    std::string text(1 << 20, '\0');
    text.resize(std::fread(text.data(), 1, text.size(), f));
    return text;
}

}  // namespace

TEST_CASE("report: progress elapsed time format", "[report][progress]") {
    CHECK(Progress::format_elapsed(0) == "0:00");
    CHECK(Progress::format_elapsed(7.9) == "0:07");
    CHECK(Progress::format_elapsed(65) == "1:05");
    CHECK(Progress::format_elapsed(754) == "12:34");
    CHECK(Progress::format_elapsed(3723) == "1:02:03");
    CHECK(Progress::format_elapsed(std::nan("")) == "0:00");
    CHECK(Progress::format_elapsed(-5) == "0:00");
}

TEST_CASE("report: progress prints plain lines when not on a terminal", "[report][progress]") {
    FILE* f = std::tmpfile();
    REQUIRE(f);
    FakeClock clock;
    {
        Progress p(3, f, false, clock.fn());
        p.begin("lab.a");
        clock.now = 1.5;
        p.end("lab.a", Verdict::passed, 0.5);
        p.begin("lab.b\x1b[2J");
        clock.now = 62;
        p.end("lab.b\x1b[2J", Verdict::wrong, 1.25);
        p.note("building scanline");
        CHECK(p.done() == 2);
    }
    CHECK(drain(f) ==
          "[1/3] lab.a: passed (0.500 s, elapsed 0:01)\n"
          "[2/3] lab.b" +
              fffd +
              "[2J: wrong (1.250 s, elapsed 1:02)\n"
              "building scanline\n");
    std::fclose(f);
}

TEST_CASE("report: progress redraws one line in place on a terminal", "[report][progress]") {
    FILE* f = std::tmpfile();
    REQUIRE(f);
    FakeClock clock;
    Progress p(4, f, true, clock.fn(), 100);
    p.begin("lab.first");
    clock.now = 1;
    p.end("lab.first", Verdict::passed, 0.5);
    clock.now = 2;
    p.begin("lab.second");
    clock.now = 2.01;
    p.begin("lab.third");  // too soon after the last redraw: none
    clock.now = 2.5;
    p.begin("lab.fourth");
    clock.now = 3;
    p.end("lab.second", Verdict::crashed, 0.75);
    p.finish();
    p.end("lab.third", Verdict::passed, 1);  // after finish: nothing
    const std::string text = drain(f);
    std::fclose(f);
    const std::string expected =
        "\r\x1b[K[------------------------] 0/4  0:00  lab.first"
        "\r\x1b[K[######------------------] 1/4  0:01 (eta 0:03)"
        "\r\x1b[K[######------------------] 1/4  0:02 (eta 0:06)  lab.second"
        "\r\x1b[K[######------------------] 1/4  0:02 (eta 0:07)  lab.fourth +2"
        "\r\x1b[K[2/4] lab.second: crashed (0.750 s, elapsed 0:03)\n"
        "\r\x1b[K[############------------] 2/4  0:03 (eta 0:03)  1 not passed  lab.fourth +1"
        "\r\x1b[K[############------------] 2/4  0:03 (eta 0:03)  1 not passed  lab.fourth +1\n";
    CHECK(text == expected);
}

TEST_CASE("report: progress bar fits the terminal's width", "[report][progress]") {
    FILE* f = std::tmpfile();
    REQUIRE(f);
    FakeClock clock;
    Progress p(10, f, true, clock.fn(), 50);
    p.begin("a.very.long.case.name.that.would.never.fit.in.fifty.columns");
    const std::string text = drain(f);
    p.finish();  // before the stream closes: finish() writes the line's end
    std::fclose(f);
    REQUIRE(text.rfind("\r\x1b[K", 0) == 0);
    const std::string line = text.substr(4);
    CHECK(line.size() == 49);
    CHECK(line.substr(line.size() - 3) == "...");
}

TEST_CASE("report: progress from many threads counts every case once", "[report][progress]") {
    FILE* f = std::tmpfile();
    REQUIRE(f);
    Progress p(1000, f, false);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&p, t] {
            for (int i = 0; i < 250; ++i) {
                const std::string name = "c" + std::to_string(t) + "." + std::to_string(i);
                p.begin(name);
                p.end(name, Verdict::passed, 0.01);
            }
        });
    for (auto& t : threads) t.join();
    CHECK(p.done() == 1000);
    p.finish();
    const std::string text = drain(f);
    std::fclose(f);
    CHECK(std::count(text.begin(), text.end(), '\n') == 1000);
    CHECK(text.find("[1000/1000]") != std::string::npos);
}

// ------------------------------------------------------------------ HTML

namespace {

const gfx::Rgba8 student_colour{255, 0, 255, 255};    // magenta
const gfx::Rgba8 reference_colour{0, 255, 255, 255};  // cyan
const gfx::Rgba8 heat_colour{255, 255, 0, 255};       // yellow

void make_images(const fs::path& dir) {
    fs::create_directories(dir / "img");
    gfx::save_png(dir / "img/student.png", gfx::ImageRgba8(8, 8, student_colour));
    gfx::save_png(dir / "img/reference.png", gfx::ImageRgba8(8, 8, reference_colour));
    gfx::save_png(dir / "img/heat.png", gfx::ImageRgba8(8, 8, heat_colour));
    gfx::save_png(dir / "img/wide.png", gfx::ImageRgba8(4, 2, heat_colour));
}

}  // namespace

TEST_CASE("report: HTML embeds the images and every detail, and nothing external",
          "[report][html]") {
    TempDir dir("html");
    make_images(dir.path);
    SubmissionResult r = sample_result();
    r.submission = "<script>alert(1)</script>";
    r.labs[0].cases[2].student_image = "img/wide.png";
    r.labs[0].cases[4].student_image = "img/nope.png";
    const std::string page = html_report(r, dir.path);

    CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
    const std::string student_uri =
        "data:image/png;base64," + base64_encode(read_text(dir.path / "img/student.png"));
    CHECK(page.find("src=\"" + student_uri + "\"") != std::string::npos);
    CHECK(page.find(base64_encode(read_text(dir.path / "img/reference.png"))) != std::string::npos);
    CHECK(page.find(base64_encode(read_text(dir.path / "img/heat.png"))) != std::string::npos);
    // 8x8 magnified 32 times, 4x2 64 times would be too much: capped at 32.
    CHECK(page.find("width=\"256\" height=\"256\"") != std::string::npos);
    CHECK(page.find("width=\"128\" height=\"64\"") != std::string::npos);
    CHECK(page.find("image-rendering: pixelated") != std::string::npos);
    CHECK(page.find("missing: img/nope.png") != std::string::npos);
    // Self-contained: no fetches of any kind.
    CHECK(page.find("http://") == std::string::npos);
    CHECK(page.find("https://") == std::string::npos);
    CHECK(page.find("<script") == std::string::npos);
    CHECK(page.find("<link") == std::string::npos);
    CHECK(page.find("@import") == std::string::npos);
    CHECK(page.find("&lt;script&gt;alert(1)&lt;/script&gt;") != std::string::npos);
    // Details.
    CHECK(page.find("3 / 8 points (37.5%)") != std::string::npos);
    CHECK(page.find("<code>fixture.shade</code> <code>fixture.tint</code>") != std::string::npos);
    CHECK(page.find("expected &#39;;&#39; before &#39;}&#39; token") != std::string::npos);
    CHECK(
        // x 3, row 4 of 8 is window y 3: (x, y) then [row].
        page.find("<td class=\"num\">3</td><td class=\"num\">3</td><td class=\"num\">[4]</td><td class=\"num\">12</td>"
                  "<td class=\"num\">255, 12, 0, 255</td><td class=\"num\">243, 0, 0, 255</td>") !=
        std::string::npos);
    CHECK(page.find("<td>ratio</td><td class=\"num\">2.00x</td>") != std::string::npos);
    CHECK(page.find("<td>PSNR</td><td class=\"num\">inf</td>") != std::string::npos);
    CHECK(page.find("<span class=\"tag\">hidden</span>") != std::string::npos);
    CHECK(page.find('\x1b') == std::string::npos);
    CHECK(page.find('\0') == std::string::npos);
    CHECK(sanitize_utf8(page) == page);

    // Redacted for students: the hidden case keeps its verdict, loses its image.
    HtmlOptions redact;
    redact.redact_hidden = true;
    SubmissionResult only_hidden = sample_result();
    only_hidden.labs[0].cases.erase(only_hidden.labs[0].cases.begin());
    const std::string redacted = html_report(only_hidden, dir.path, redact);
    CHECK(redacted.find(base64_encode(read_text(dir.path / "img/student.png"))) ==
          std::string::npos);
    CHECK(redacted.find("details shown after the due date") != std::string::npos);
    CHECK(html_report(only_hidden, dir.path)
              .find(base64_encode(read_text(dir.path / "img/student.png"))) != std::string::npos);
}

TEST_CASE("report: the HTML report renders in headless Chromium with its images",
          "[report][html][chromium]") {
    REQUIRE(have("chromium"));  // Debian chromium (tools/setup.sh --test)
    TempDir dir("chromium");
    make_images(dir.path);
    const SubmissionResult r = sample_result();
    write_submission_reports(r, dir.path);
    for (const char* name : {"report.json", "junit.xml", "results.json", "report.html"})
        CHECK(fs::is_regular_file(dir.path / name));

    // Kept in the build folder, to be looked at.
    const fs::path shot = fs::path(GFX_BINARY_DIR) / "tests" / "report_screenshot.png";
    fs::create_directories(shot.parent_path());
    fs::remove(shot);
    const fs::path profile = dir.path / "chromium-profile";
    const std::string command =
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync "
        "--hide-scrollbars "
        "--user-data-dir=" +
        quote(profile) + " --screenshot=" + quote(shot) + " --window-size=1280,2000 " +
        quote("file://" + (dir.path / "report.html").string());
    const auto [rc, out] = run(command);
    INFO(out);
    fs::copy_file(dir.path / "report.html", fs::path(shot).replace_extension(".html"),
                  fs::copy_options::overwrite_existing);
    REQUIRE(fs::is_regular_file(shot));
    const gfx::ImageRgba8 image = gfx::load_png(shot);
    CHECK(image.width() == 1280);
    CHECK(image.height() == 2000);
    const auto count = [&](gfx::Rgba8 want) {
        std::size_t n = 0;
        for (const gfx::Rgba8& p : image.pixels())
            n += std::abs(p.r - want.r) <= 3 && std::abs(p.g - want.g) <= 3 &&
                 std::abs(p.b - want.b) <= 3;
        return n;
    };
    // Each 8x8 image is drawn 256x256 (minus its 1 px border at most).
    CHECK(count(student_colour) >= 250 * 250);
    CHECK(count(reference_colour) >= 250 * 250);
    CHECK(count(heat_colour) >= 250 * 250);
    // Not blank: text and rules in something darker than the background.
    std::size_t dark = 0;
    for (const gfx::Rgba8& p : image.pixels()) dark += p.r < 80 && p.g < 80 && p.b < 80;
    CHECK(dark > 2000);
}

// ------------------------------------------------------------------ class summary

namespace {

SubmissionResult tiny(const std::string& name,
                      std::vector<std::pair<std::string, std::vector<Verdict>>> labs) {
    SubmissionResult r;
    r.submission = name;
    for (const auto& [lab_name, verdicts] : labs) {
        LabResult lab;
        lab.lab = lab_name;
        for (std::size_t i = 0; i < verdicts.size(); ++i) {
            const bool ok = verdicts[i] == Verdict::passed;
            lab.cases.push_back(make_case(lab_name, lab_name + "." + std::to_string(i), verdicts[i],
                                          ok ? 1.5 : 0, 1.5));
        }
        if (verdicts.empty()) lab.build_ok = false;
        r.labs.push_back(lab);
    }
    return r;
}

}  // namespace

TEST_CASE("report: class summary CSV, exactly", "[report][class]") {
    const std::vector<SubmissionResult> results = {
        tiny("alice",
             {{"zbuffer", {Verdict::passed, Verdict::wrong}}, {"scanline", {Verdict::passed}}}),
        tiny("=HYPERLINK(\"x\")", {{"scanline", {Verdict::crashed, Verdict::not_attempted}}}),
        tiny("carol, jr", {{"zbuffer", {}}}),
    };
    const std::string expected =
        "submission,score,max_score,zbuffer,zbuffer max,scanline,scanline max,passed,wrong,bad "
        "output,"
        "no output,not attempted,crashed,timed out,build failed,missing file,grader error,status,note\r\n"
        "alice,3,4.5,1.5,3,1.5,1.5,2,1,0,0,0,0,0,0,0,0,graded,\r\n"
        "\"'=HYPERLINK(\"\"x\"\")\",0,3,,,0,3,0,0,0,0,1,1,0,0,0,0,graded,\r\n"
        "\"carol, jr\",0,0,0,0,,,0,0,0,0,0,0,0,1,0,0,graded,\r\n";
    CHECK(class_summary_csv(results) == expected);
    CHECK(class_summary_csv({}) ==
          "submission,score,max_score,passed,wrong,bad output,no output,not "
          "attempted,crashed,timed out,"
          "build failed,missing file,grader error,status,note\r\n");
}

TEST_CASE("report: class summary HTML table and its files", "[report][class]") {
    TempDir dir("class");
    const std::vector<SubmissionResult> results = {
        tiny("alice", {{"zbuffer", {Verdict::passed, Verdict::wrong}}}),
        tiny("<bob>",
             {{"zbuffer", {Verdict::passed, Verdict::passed}}, {"scanline", {Verdict::timed_out}}}),
    };
    fs::create_directories(dir.path / "alice");
    std::ofstream(dir.path / "alice" / "report.html") << "<!DOCTYPE html>";
    write_class_summary(results, dir.path);
    CHECK(read_text(dir.path / "class.csv") == class_summary_csv(results));
    const std::string page = read_text(dir.path / "class.html");
    CHECK(page.find("<a href=\"alice/report.html\">alice</a>") != std::string::npos);
    CHECK(page.find("<td class=\"name\">&lt;bob&gt;</td>") != std::string::npos);
    CHECK(page.find("<th>zbuffer</th><th>scanline</th>") != std::string::npos);
    // alice's zbuffer cell: 1.5 of 3, one passed, one wrong.
    CHECK(page.find("<td class=\"num\">1.5 / 3<span class=\"c ok\" title=\"passed\">1</span>"
                    "<span class=\"c fail\" title=\"wrong\">1</span></td><td></td>") !=
          std::string::npos);
    // The means: total (1.5 + 3) / 2, zbuffer (1.5 + 3) / 2, scanline 0 / 1.
    CHECK(
        page.find(
            "<tr class=\"mean\"><td>mean</td><td class=\"num\">2.25</td><td class=\"num\">2.25</td>"
            "<td class=\"num\">0.00</td></tr>") != std::string::npos);
    CHECK(page.find("http") == std::string::npos);
}

TEST_CASE("report json: the per-channel errors and the failing-pixel count survive the round trip") {
    gfx::grade::SubmissionResult r;
    r.submission = "s";
    gfx::grade::LabResult lab;
    lab.lab = "fixture";
    gfx::grade::CaseResult c;
    c.lab = "fixture";
    c.name = "fixture.shade.gradient";
    gfx::grade::Metrics m;
    m.channel_max_error = {3, 0, 255};
    m.channel_mean_error = {0.5, 0, 12.25};
    m.failing_pixels = 17;
    c.metrics = m;
    lab.cases.push_back(c);
    r.labs.push_back(lab);
    const gfx::grade::SubmissionResult back = gfx::grade::submission_from_json(gfx::grade::to_json(r));
    const gfx::grade::Metrics& b = *back.labs.at(0).cases.at(0).metrics;
    CHECK(b.channel_max_error == m.channel_max_error);
    CHECK(b.channel_mean_error == m.channel_mean_error);
    CHECK(b.failing_pixels == 17);
}

TEST_CASE("report: class statistics: histogram bins, pass rates, slowest", "[report][class]") {
    // Shares of the points: 1/1 (full marks: the last bin), 0/1, 1/2, 1/2.
    std::vector<SubmissionResult> results = {
        tiny("full", {{"scanline", {Verdict::passed}}}),
        tiny("none", {{"scanline", {Verdict::crashed}}}),
        tiny("half", {{"scanline", {Verdict::passed}}, {"zbuffer", {Verdict::wrong}}}),
        tiny("half2", {{"scanline", {Verdict::passed}}, {"zbuffer", {Verdict::timed_out}}}),
    };
    results[1].seconds = 30;
    results[2].seconds = 3;
    results[2].labs[0].build_seconds = 1.25;
    const std::string svg = score_histogram_svg(results);
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(svg.find("<title>0-9%: 1</title>") != std::string::npos);
    CHECK(svg.find("<title>50-59%: 2</title>") != std::string::npos);
    CHECK(svg.find("<title>90-100%: 1</title>") != std::string::npos);
    CHECK(svg.find("<title>10-19%: 0</title>") != std::string::npos);
    const std::vector<CasePassRate> rates = case_pass_rates(results);
    REQUIRE(rates.size() == 2);
    CHECK((rates[0].name == "zbuffer.0" && rates[0].passed == 0 && rates[0].graded == 2));
    CHECK((rates[1].name == "scanline.0" && rates[1].passed == 3 && rates[1].graded == 4));
    const std::string html = class_statistics_html(results, 2);
    CHECK(html.find("http") == std::string::npos);  // inline: no namespace, nothing external
    const std::size_t none = html.find("<td class=\"name\">none</td>");
    const std::size_t half = html.find("<td class=\"name\">half</td>");
    CHECK((none != std::string::npos && half != std::string::npos && none < half));
    CHECK(html.find("<td class=\"name\">full</td>", html.find("Slowest")) == std::string::npos);
    CHECK(html.find("<td class=\"num\">75%</td>") != std::string::npos);
}
