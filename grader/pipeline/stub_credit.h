#pragma once
// Which passed cases count where the labs' own stubs pass them too (issue 10).
//
// A stub returns a neutral value (no pixel, the input colour, zero). Where a
// case's reference is that neutral output (an all-black input, sigma 0, a
// test that hides every face), a submission that keeps the stub and only
// deletes or redefines its GFX_TODO marker passes the case, and no image can
// tell it from a finished function: a student can always write the neutral
// value by hand. So such a case counts only beside the work it tests:
//
//   a case C that the labs' untouched stubs pass counts only if, for every
//   task in C's `todo`, the same submission also passes a case of the same
//   lab that lists that task and that the stubs fail (a companion).
//
// Otherwise C is "not attempted" with 0 points, and its message says why and
// which cases would make it count. A visible case's companions are visible:
// its points are shown at once, and a hidden companion would tell the student
// that hidden case's verdict before the due date. A hidden case may have
// hidden companions too; a message never names one ("a hidden case"). The rule runs once, after every
// case of a submission is judged (grade_submission), so that every report is
// written from the same verdicts.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <gfx/manifest.h>

#include "report/result.h"

namespace gfx::grade {

// A case of one lab as the rule sees it.
struct CreditCase {
    std::string name;
    std::vector<std::string> todo;   // the manifest's: the stubs its scene reaches
    bool hidden = false;
    std::optional<bool> stubs_pass;  // whether the labs' stubs pass it; unknown where not measured
    bool passed = false;             // this submission passed it
};

// The cases of `lab` that can make lab[i] count for `task` (in its todo):
// the others that list `task` and that the stubs are known to fail, visible
// ones only where lab[i] is visible.
std::vector<std::size_t> companions(const std::vector<CreditCase>& lab, std::size_t i, const std::string& task);

// The tasks of lab[i]'s todo for which this submission passed no companion.
// Empty where lab[i] counts as it is: the stubs fail it (or were not
// measured), it was not passed, or every task has a passed companion.
std::vector<std::string> unproven_tasks(const std::vector<CreditCase>& lab, std::size_t i);

// Why lab[i] does not count and what would make it: for each of `tasks`, the
// visible companions (at most three named) or "a hidden case".
std::string uncredited_message(const std::vector<CreditCase>& lab, std::size_t i,
                               const std::vector<std::string>& tasks);

// The rule on one lab's results: each passed case whose stubs_pass is true
// and whose unproven_tasks are not empty becomes "not attempted", 0 points,
// with uncredited_message. `specs`: the lab's cases, for their `todo`.
void credit_stub_cases(LabResult& lab, const std::vector<CaseSpec>& specs);

}  // namespace gfx::grade
