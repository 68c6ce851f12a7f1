// The credit rule for cases that the labs' stubs pass (pipeline/stub_credit.h):
// such a case counts only where the same submission passes, for every task
// of its todo, a case of that task that the stubs fail; a visible case's
// companions are visible (a hidden one would show its verdict at once), a
// hidden case may have hidden ones, and no message names a hidden case.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "pipeline/stub_credit.h"

using namespace gfx::grade;

namespace {

// hdr as it is: reinhard.black is drawn by the stubs (a black input), the
// others are not; glow.zero needs reinhard and glow, and the stubs draw it too.
std::vector<gfx::CaseSpec> specs() {
    auto spec = [](std::string name, std::vector<std::string> todo, bool hidden = false) {
        gfx::CaseSpec s;
        s.name = std::move(name);
        s.todo = std::move(todo);
        s.hidden = hidden;
        return s;
    };
    return {spec("hdr.reinhard.black", {"hdr.reinhard"}), spec("hdr.reinhard.gray", {"hdr.reinhard"}),
            spec("hdr.reinhard.chart", {"hdr.reinhard"}), spec("hdr.glow.zero", {"hdr.reinhard", "hdr.glow"}),
            spec("hdr.glow.sky", {"hdr.reinhard", "hdr.glow"}, true), spec("hdr.given", {})};
}

bool stubs_draw(const std::string& name) { return name == "hdr.reinhard.black" || name == "hdr.glow.zero"; }

// A lab result where the cases named in `passed` passed (2 points each) and
// the others are wrong; stubs_pass as measured, unknown for the given case.
LabResult graded(const std::vector<std::string>& passed) {
    LabResult lab;
    lab.lab = "hdr";
    for (const gfx::CaseSpec& s : specs()) {
        CaseResult c;
        c.lab = "hdr";
        c.name = s.name;
        c.hidden = s.hidden;
        c.max_points = 2;
        const bool ok = std::find(passed.begin(), passed.end(), s.name) != passed.end();
        c.verdict = ok ? Verdict::passed : Verdict::wrong;
        c.points = ok ? 2 : 0;
        c.message = ok ? "ok" : "wrong";
        if (!s.todo.empty()) c.stubs_pass = stubs_draw(s.name);
        lab.cases.push_back(c);
    }
    return lab;
}

const CaseResult& find(const LabResult& lab, const std::string& name) {
    return *std::find_if(lab.cases.begin(), lab.cases.end(), [&](const CaseResult& c) { return c.name == name; });
}

double score(const LabResult& lab) {
    double s = 0;
    for (const CaseResult& c : lab.cases) s += c.points;
    return s;
}

}  // namespace

TEST_CASE("a case the stubs pass counts nothing on its own", "[stub_credit]") {
    // The marker deleted from untouched stubs: only what the stubs draw passes.
    LabResult lab = graded({"hdr.reinhard.black", "hdr.glow.zero", "hdr.given"});
    const LabResult control = lab;
    CHECK(score(control) == 6);  // without the rule: 4 points for no work
    credit_stub_cases(lab, specs());
    CHECK(score(lab) == 2);      // the given case alone
    const CaseResult& black = find(lab, "hdr.reinhard.black");
    CHECK(black.verdict == Verdict::not_attempted);
    CHECK(black.points == 0);
    CHECK(black.message.find("(hdr.reinhard.gray or hdr.reinhard.chart)") != std::string::npos);
    // glow.zero lacks both tasks; glow's only companion is hidden: it is no
    // companion of a visible case, and it is never named.
    const CaseResult& zero = find(lab, "hdr.glow.zero");
    CHECK(zero.verdict == Verdict::not_attempted);
    CHECK(zero.message.find("hdr.glow (none among the cases graded in this run") != std::string::npos);
    CHECK(zero.message.find("hidden") == std::string::npos);
    CHECK(zero.message.find("hdr.glow.sky") == std::string::npos);
    CHECK(find(lab, "hdr.given").verdict == Verdict::passed);
}

TEST_CASE("a passed companion of every task makes it count, exactly what is done", "[stub_credit]") {
    // reinhard done (gray passes), glow left neutral (sky fails).
    LabResult lab = graded({"hdr.reinhard.black", "hdr.reinhard.gray", "hdr.glow.zero"});
    credit_stub_cases(lab, specs());
    CHECK(find(lab, "hdr.reinhard.black").verdict == Verdict::passed);
    CHECK(find(lab, "hdr.reinhard.black").points == 2);
    const CaseResult& zero = find(lab, "hdr.glow.zero");
    CHECK(zero.verdict == Verdict::not_attempted);
    CHECK(zero.message.find("a case of hdr.glow that the stubs fail (none among") != std::string::npos);
    CHECK(zero.message.find("hdr.reinhard (") == std::string::npos);  // that task is proven
    CHECK(score(lab) == 4);
    // Both done, but glow's only passed companion is hidden: the visible
    // glow.zero still does not count, or its points would tell the student
    // the hidden case's verdict before the due date (without the rule's
    // visibility condition it would count: 8 points).
    LabResult full = graded({"hdr.reinhard.black", "hdr.reinhard.gray", "hdr.glow.zero", "hdr.glow.sky"});
    credit_stub_cases(full, specs());
    CHECK(find(full, "hdr.glow.zero").verdict == Verdict::not_attempted);
    CHECK(score(full) == 6);
}

TEST_CASE("a hidden companion counts for a hidden case only", "[stub_credit]") {
    std::vector<CreditCase> lab{{"d.t.zero", {"d.t"}, false, true, true},       // visible, the stubs draw it
                                {"d.t.quiet", {"d.t"}, true, true, true},       // hidden, the stubs draw it
                                {"d.t.sky", {"d.t"}, true, false, true}};       // hidden companion, passed
    CHECK(unproven_tasks(lab, 0) == std::vector<std::string>{"d.t"});
    CHECK(companions(lab, 0, "d.t").empty());
    CHECK(unproven_tasks(lab, 1).empty());
    CHECK(companions(lab, 1, "d.t") == std::vector<std::size_t>{2});
    CHECK(uncredited_message(lab, 0, {"d.t"}).find("hidden") == std::string::npos);
}

TEST_CASE("a companion must itself be failed by the stubs and passed", "[stub_credit]") {
    std::vector<CreditCase> lab{{"a.t.zero", {"a.t"}, false, true, true},
                                {"a.t.one", {"a.t"}, false, true, true},    // the stubs pass it too
                                {"a.t.two", {"a.t"}, false, false, false},  // not passed
                                {"a.t.three", {"a.t"}, false, std::nullopt, true}};  // not measured
    CHECK(unproven_tasks(lab, 0) == std::vector<std::string>{"a.t"});
    CHECK(companions(lab, 0, "a.t") == std::vector<std::size_t>{2});
    CHECK(uncredited_message(lab, 0, {"a.t"}).find("(a.t.two)") != std::string::npos);
    lab[2].passed = true;
    CHECK(unproven_tasks(lab, 0).empty());
    CHECK(unproven_tasks(lab, 2).empty());  // the stubs fail it: it counts as it is
    // No companion at all (check-lab fails such a lab): said so.
    const std::vector<CreditCase> alone{{"b.t.zero", {"b.t"}, false, true, true}};
    CHECK(uncredited_message(alone, 0, {"b.t"}).find("none among the cases graded in this run: grade the task's cases, --case b.t)") != std::string::npos);
}

TEST_CASE("at most three companions are named", "[stub_credit]") {
    std::vector<CreditCase> lab{{"c.t.zero", {"c.t"}, false, true, true}};
    for (int k = 0; k < 5; ++k) lab.push_back({"c.t." + std::to_string(k), {"c.t"}, k == 4, false, false});
    const std::string m = uncredited_message(lab, 0, unproven_tasks(lab, 0));
    CHECK(m.find("(c.t.0, c.t.1, c.t.2 or 1 more)") != std::string::npos);
    CHECK(m.find("c.t.4") == std::string::npos);
}
