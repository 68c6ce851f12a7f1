// gfx-grade check-lab LAB: whether a lab's manifests (lab.toml, hidden.toml)
// hold together with its code, before a student meets the difference. It
// parses them strictly (gfx/manifest.h: exit 2 naming file, line and key),
// then asks the lab binary for its scenes and renders every case, hidden ones
// included:
//   - with the solution: it must exit 0 and reach no stub, and read every
//     param the case sets (a param no scene read changes nothing: a typo or
//     a key of another mode);
//   - with the stubs (the student variant): it must reach exactly the stubs
//     the case's `todo` lists;
//   - and, for a case whose `todo` is not empty and that the stubs pass
//     (their image within its tolerance of the solution's, or of the golden
//     image where the case ran at its own size): its image proves no work,
//     so the grader credits it only beside a passed case of each of its
//     tasks that the stubs fail (pipeline/stub_credit.h). A notice where
//     the lab has such a case for every task, an error where it has none
//     for one (no honest student could ever get that case's points);
// and every case's scene must exist and declare its params, every asset its
// scene uses (an `assets/...` path in Scene::uses) must exist, and where
// there are no solutions (a student release) every case with a golden image
// must have it. One line per finding; exit 0 none, 1 some, 2 bad input.
#include <gfx/error.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "pipeline/stub_credit.h"
#include "pipeline/parallel_for.h"
#include "sandbox/process.h"

namespace gfx::grade {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Findings {
    std::mutex mutex;
    std::vector<std::string> lines;
    std::vector<std::string> notices;  // the cases the stubs pass: reported, failing nothing
    void add(const std::string& line) {
        std::lock_guard lock(mutex);
        lines.push_back(line);
    }
    void notice(const std::string& line) {
        std::lock_guard lock(mutex);
        notices.push_back(line);
    }
};

// One run of a lab binary: its exit code, the stubs it reached and the
// params it did not read (from its stderr), whether it wrote `out`.
struct LabRun {
    ProcessResult process;
    std::set<std::string> stubs;
    std::vector<std::string> unread;
    bool wrote = false;
};

// `out` is removed after the run unless `keep`.
LabRun run_lab(const fs::path& binary, const std::vector<std::string>& args, const fs::path& out, double timeout,
               bool keep = false) {
    std::vector<std::string> argv{binary.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    if (!out.empty()) argv.insert(argv.end(), {"--out", out.string()});
    LabRun r;
    r.process = run_process(argv, {}, timeout, 4 << 20);
    std::istringstream lines(r.process.output);
    const std::string stub = "not implemented: ", note = "note: param ";
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(stub, 0) == 0) r.stubs.insert(line.substr(stub.size()));
        if (line.rfind(note, 0) == 0 && line.find(" was not read") != std::string::npos)
            r.unread.push_back(line.substr(note.size(), line.find(' ', note.size()) - note.size()));
    }
    std::error_code ec;
    r.wrote = !out.empty() && fs::exists(out, ec);
    if (r.wrote && !keep) fs::remove(out, ec);
    return r;
}

std::string how(const LabRun& r) {
    if (r.process.timed_out) return "timed out";
    if (r.process.exit_code < 0) return "did not start or was killed";
    std::string last = r.process.output;
    while (!last.empty() && last.back() == '\n') last.pop_back();
    last = last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1);
    return fmt::format("exit {}{}", r.process.exit_code, last.empty() ? "" : ": " + last);
}

std::string joined(const std::set<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return "{" + out + "}";
}

// The binaries check-lab runs: the flags' where given, else the lab's
// binaries beside gfx-grade (the same build tree), else the grader's own
// build of the solution.
struct Binaries {
    fs::path solution, student;
};

Binaries find_binaries(const GradeOptions& o, const std::string& lab, const CheckLabOptions& k) {
    Binaries b{k.solution_binary, k.student_binary};
    std::error_code ec;
    const fs::path beside = fs::read_symlink("/proc/self/exe", ec).parent_path();
    const bool solutions = fs::is_directory(o.solutions_root / lab, ec);
    if (b.solution.empty() && solutions) {
        b.solution = beside / ("solution-" + lab);
        if (!fs::exists(b.solution, ec)) b.solution = build_solutions(o, {lab}) / ("solution-" + lab);
    }
    if (b.student.empty() && fs::exists(beside / ("lab-" + lab), ec)) b.student = beside / ("lab-" + lab);
    return b;
}

// The case's flags, its size scaled down to at most max_side pixels a side
// (0: as it is): what check-lab looks at does not depend on the size.
std::vector<std::string> scaled_arguments(CaseSpec spec, const json& scene, int max_side) {
    if (spec.width == 0) spec.width = scene.value("width", 0), spec.height = scene.value("height", 0);
    const int side = std::max(spec.width, spec.height);
    if (max_side > 0 && side > max_side) {
        const double k = double(max_side) / side;
        spec.width = std::max(1, int(std::lround(spec.width * k)));
        spec.height = std::max(1, int(std::lround(spec.height * k)));
    }
    return case_arguments(spec);
}

// What can be checked without running the case: its scene, params, assets
// and, without solutions, its golden image. Returns the scene's listing.
const json* check_statically(const GradeOptions& o, const std::string& lab, const CaseSpec& c, const json& scenes,
                             bool solutions, Findings& f) {
    const auto it = std::find_if(scenes.begin(), scenes.end(), [&](const json& s) { return s["name"] == c.scene; });
    if (it == scenes.end()) {
        f.add(fmt::format("{}: case {}: no scene {} in the lab", c.source, c.name, c.scene));
        return nullptr;
    }
    const auto declared = (*it)["params"].get<std::vector<std::string>>();
    for (const auto& [key, value] : c.params)
        if (std::find(declared.begin(), declared.end(), key) == declared.end())
            f.add(fmt::format("{}: case {}: param {} is not declared by scene {}", c.source, c.name, key, c.scene));
    std::error_code ec;
    for (const std::string& use : (*it)["uses"].get<std::vector<std::string>>()) {
        const std::string path = use.substr(0, use.find(' '));
        if (path.rfind("assets/", 0) == 0 && !fs::exists(o.repo / path, ec))
            f.add(fmt::format("{}: case {}: scene {} uses {}, which is missing", c.source, c.name, c.scene, path));
    }
    const fs::path golden = o.references_root / lab / (c.name + "." + c.format);
    if (!solutions && c.golden && !fs::exists(golden, ec))
        f.add(fmt::format("{}: case {}: no reference image {} (and no solution to render one)", c.source, c.name,
                          golden.string()));
    return &*it;
}

void check_solution_run(const CaseSpec& c, const LabRun& r, Findings& f) {
    if (r.process.exit_code != 0 || !r.wrote)
        f.add(fmt::format("{}: case {}: the solution failed ({})", c.source, c.name, how(r)));
    if (!r.stubs.empty())
        f.add(fmt::format("{}: case {}: the solution reaches the stubs {}", c.source, c.name, joined(r.stubs)));
    for (const std::string& key : r.unread)
        f.add(fmt::format("{}: case {}: param {} is read by no scene code (it changes nothing)", c.source, c.name, key));
}

void check_student_run(const CaseSpec& c, const LabRun& r, bool unread_too, Findings& f) {
    const std::set<std::string> todo(c.todo.begin(), c.todo.end());
    for (const std::string& s : r.stubs)
        if (!todo.count(s))
            f.add(fmt::format("{}: case {}: the stubs reach {}, which its todo {} does not list", c.source, c.name, s,
                              joined(todo)));
    for (const std::string& s : todo)
        if (!r.stubs.count(s))
            f.add(fmt::format("{}: case {}: its todo lists {}, which the stubs do not reach", c.source, c.name, s));
    const int want = todo.empty() ? 0 : 3;
    if (r.process.exit_code != want || !r.wrote)
        f.add(fmt::format("{}: case {}: the stubs {}, expected exit {} and an image", c.source, c.name, how(r), want));
    if (unread_too)
        for (const std::string& key : r.unread)
            f.add(fmt::format("{}: case {}: param {} is read by no scene code (it changes nothing)", c.source, c.name, key));
}

// Whether the stubs pass case `c` (see the top of this file): `stub_image`
// against `reference`, the solution's image at the same flags or the golden
// one; unknown where either image is missing or unreadable (check_student_run
// says why) or the case has no todo.
std::optional<bool> stubs_pass_at(const CaseSpec& c, const fs::path& stub_image, const fs::path& reference) {
    std::error_code ec;
    if (c.todo.empty() || !fs::exists(stub_image, ec) || !fs::exists(reference, ec)) return std::nullopt;
    try {
        return image_passes(c, load_graded_image(stub_image), load_graded_image(reference));
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

// The cases the stubs pass: each counts for a student only beside a passed
// case of its task that the stubs fail (pipeline/stub_credit.h). A notice
// where every task of its todo has such a case (visible for a visible case), an
// error where one has none: that case could never count. A case whose stub
// verdict is unknown (scaled, without a solution) is taken as a companion.
void check_stub_companions(const std::vector<CaseSpec>& cases, const std::map<std::string, bool>& verdicts,
                           Findings& f) {
    std::vector<CreditCase> lab;
    for (const CaseSpec& c : cases) {
        const auto v = verdicts.find(c.name);
        lab.push_back({c.name, c.todo, c.hidden, v == verdicts.end() ? false : v->second, false});
    }
    for (std::size_t i = 0; i < lab.size(); ++i) {
        if (lab[i].stubs_pass != true) continue;
        const CaseSpec& c = cases[i];
        std::string alone;
        for (const std::string& task : c.todo)
            if (companions(lab, i, task).empty()) alone += (alone.empty() ? "" : ", ") + task;
        if (!alone.empty())
            f.add(fmt::format("{}: case {}: the stubs pass it (their untouched output is within its tolerance of "
                              "the reference), and no case that the stubs fail lists {} in its todo: it could never "
                              "count for a student, who gets points for it only beside a passed case of each of its "
                              "tasks that the stubs fail; add one", c.source, c.name, alone));
        else
            f.notice(fmt::format("{}: case {}: the stubs pass it (their untouched output is within its tolerance of "
                                 "the reference): its image proves no work, so it counts only beside a passed case "
                                 "of each of its tasks that the stubs fail", c.source, c.name));
    }
}

}  // namespace

int check_lab_command(const CommonOptions& c, const CheckLabOptions& k) {
    GradeOptions o = c.grade;
    o.labs = {k.lab};
    select_labs(o);  // bad input for a lab that is not there
    const LabManifest m = lab_manifest(o, k.lab);  // strict: bad input naming file, line and key
    std::error_code ec;
    const Binaries bin = find_binaries(o, k.lab, k);
    const bool solutions = !bin.solution.empty();  // else the golden images are the references
    const fs::path lister = bin.solution.empty() ? bin.student : bin.solution;
    if (lister.empty()) throw InputError("check-lab " + k.lab + ": no lab binary to run (give --student-binary)");
    Findings f;
    const LabRun listing = run_lab(lister, {"--list", "--json"}, {}, 60);
    json list;
    if (listing.process.exit_code == 0) list = json::parse(listing.process.output, nullptr, false);
    if (list.is_discarded() || !list.contains("scenes")) {
        std::cout << fmt::format("check-lab {}: {} --list --json: {}\n", k.lab, lister.string(), how(listing));
        return 1;
    }
    std::map<std::string, bool> stub_verdicts;  // case: whether the stubs pass it, where known
    const fs::path scratch = o.work_root / "check-lab" / k.lab;
    fs::create_directories(scratch);
    parallel_for(m.cases.size(), o.jobs, [&](std::size_t i) {
        const CaseSpec& cs = m.cases[i];
        const json* scene = check_statically(o, k.lab, cs, list["scenes"], solutions, f);
        if (!scene) return;
        const auto args = scaled_arguments(cs, *scene, k.max_side);
        const fs::path out = scratch / (cs.name + ".solution." + cs.format);
        const fs::path stub_out = scratch / (cs.name + ".stubs." + cs.format);
        const double timeout = std::max(60.0, cs.timeout_s * 3);
        if (!bin.solution.empty()) check_solution_run(cs, run_lab(bin.solution, args, out, timeout, true), f);
        if (bin.student.empty()) return;
        check_student_run(cs, run_lab(bin.student, args, stub_out, timeout, true), bin.solution.empty(), f);
        // Without a solution, the golden image where the case ran at its own size.
        const fs::path golden = o.references_root / k.lab / (cs.name + "." + cs.format);
        std::optional<bool> passes;
        if (!bin.solution.empty()) passes = stubs_pass_at(cs, stub_out, out);
        else if (args == scaled_arguments(cs, *scene, 0)) passes = stubs_pass_at(cs, stub_out, golden);
        std::lock_guard lock(f.mutex);
        if (passes) stub_verdicts[cs.name] = *passes;
    });
    check_stub_companions(m.cases, stub_verdicts, f);
    fs::remove_all(scratch, ec);
    std::sort(f.lines.begin(), f.lines.end());
    for (const std::string& line : f.lines) std::cout << "check-lab: " << line << "\n";
    std::sort(f.notices.begin(), f.notices.end());
    for (const std::string& line : f.notices) std::cout << "check-lab: notice: " << line << "\n";
    const auto hidden = std::count_if(m.cases.begin(), m.cases.end(), [](const CaseSpec& s) { return s.hidden; });
    std::cout << fmt::format("check-lab {}: solution {}; stubs {}\n", k.lab,
                             bin.solution.empty() ? "none (no solutions/)" : bin.solution.string(),
                             bin.student.empty() ? "not run (no lab-" + k.lab + " binary; --student-binary)" : bin.student.string());
    std::cout << fmt::format("check-lab {}: {} cases ({} hidden): {}{}\n", k.lab, m.cases.size(), hidden,
                             f.lines.empty() ? "ok" : std::to_string(f.lines.size()) + " problem(s)",
                             f.notices.empty() ? "" : fmt::format("; {} case(s) the stubs pass (notices)", f.notices.size()));
    return f.lines.empty() ? 0 : 1;
}

}  // namespace gfx::grade
