#include "pipeline/stub_credit.h"

#include <fmt/format.h>

#include <algorithm>

namespace gfx::grade {

namespace {

bool lists(const CreditCase& c, const std::string& task) {
    return std::find(c.todo.begin(), c.todo.end(), task) != c.todo.end();
}

// "hdr.reinhard.gray, hdr.reinhard.chart or a hidden case": the companions
// of `task` for lab[self] (three by name at most), never a hidden one's name
// (a hidden case has hidden companions only where lab[self] is hidden too).
std::string companion_names(const std::vector<CreditCase>& lab, std::size_t self, const std::string& task) {
    std::vector<std::string> names;
    bool hidden = false;
    for (std::size_t j : companions(lab, self, task)) {
        if (lab[j].hidden) hidden = true;
        else names.push_back(lab[j].name);
    }
    std::vector<std::string> items(names.begin(), names.begin() + std::min<std::size_t>(names.size(), 3));
    if (names.size() > 3) items.push_back(fmt::format("{} more", names.size() - 3));
    if (hidden) items.push_back("a hidden case");
    if (items.empty()) return "none among the cases graded in this run: grade the task's cases, --case " + task;
    std::string out = items[0];
    for (std::size_t k = 1; k < items.size(); ++k) out += (k + 1 == items.size() ? " or " : ", ") + items[k];
    return out;
}

}  // namespace

std::vector<std::size_t> companions(const std::vector<CreditCase>& lab, std::size_t i, const std::string& task) {
    std::vector<std::size_t> out;
    for (std::size_t j = 0; j < lab.size(); ++j)
        if (j != i && lists(lab[j], task) && lab[j].stubs_pass == false && (lab[i].hidden || !lab[j].hidden))
            out.push_back(j);
    return out;
}

std::vector<std::string> unproven_tasks(const std::vector<CreditCase>& lab, std::size_t i) {
    const CreditCase& c = lab[i];
    if (!c.passed || c.stubs_pass != true) return {};
    std::vector<std::string> unproven;
    for (const std::string& task : c.todo) {
        const std::vector<std::size_t> found = companions(lab, i, task);
        if (std::none_of(found.begin(), found.end(), [&](std::size_t j) { return lab[j].passed; }))
            unproven.push_back(task);
    }
    return unproven;
}

std::string uncredited_message(const std::vector<CreditCase>& lab, std::size_t i, const std::vector<std::string>& tasks) {
    const std::string why = "the labs' untouched stubs pass this case too (its reference is what they draw), so its "
                            "image proves no work by itself: it counts once this submission also passes ";
    if (tasks.size() == 1)
        return why + fmt::format("a case of {} that the stubs fail ({})", tasks[0], companion_names(lab, i, tasks[0]));
    std::string wanted;
    for (const std::string& task : tasks)
        wanted += fmt::format("{}{} ({})", wanted.empty() ? "" : "; ", task, companion_names(lab, i, task));
    return why + "for each of its tasks a case of that task that the stubs fail: " + wanted;
}

void credit_stub_cases(LabResult& lab, const std::vector<CaseSpec>& specs) {
    std::vector<CreditCase> facts;
    for (const CaseResult& r : lab.cases) {
        CreditCase c{r.name, {}, r.hidden, r.stubs_pass, r.verdict == Verdict::passed};
        const auto spec = std::find_if(specs.begin(), specs.end(), [&](const CaseSpec& s) { return s.name == r.name; });
        if (spec != specs.end()) c.todo = spec->todo;
        facts.push_back(std::move(c));
    }
    for (std::size_t i = 0; i < facts.size(); ++i) {
        const std::vector<std::string> tasks = unproven_tasks(facts, i);
        if (tasks.empty()) continue;
        CaseResult& r = lab.cases[i];
        r.verdict = Verdict::not_attempted;
        r.points = 0;
        r.message = uncredited_message(facts, i, tasks);
    }
}

}  // namespace gfx::grade
