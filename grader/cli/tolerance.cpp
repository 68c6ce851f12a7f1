// gfx-grade tolerance's arithmetic (tolerance.h says what it computes).
#include "cli/tolerance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <sstream>

#include "report/lines.h"

namespace gfx::grade::tolerance {

double needed_tolerance(const ImageF& error_map, double max_fail_share) {
    std::vector<float> errors = error_map.pixels();
    if (errors.empty()) return 0;
    const auto allowed =
        static_cast<std::size_t>(std::floor(std::max(0.0, max_fail_share) * errors.size()));
    if (allowed >= errors.size()) return 0;
    // The (allowed+1)-th largest: exactly `allowed` pixels may lie above it.
    std::nth_element(errors.begin(), errors.begin() + allowed, errors.end(), std::greater<float>());
    return std::max(0.0f, errors[allowed]);
}

double round_up(double value, bool whole_steps) {
    if (!(value > 0)) return 0;
    if (!std::isfinite(value)) return value;
    if (whole_steps) return std::ceil(value - 1e-9);
    const double decade = std::pow(10.0, std::floor(std::log10(value)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * decade >= value * (1 - 1e-12)) return m * decade;
    return 10 * decade;
}

std::string toml_number(double value) {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (value == std::floor(value) && std::fabs(value) < 1e15)
        return fmt::format("{}", static_cast<long long>(value));
    return fmt::format("{:g}", value);
}

bool CaseProposal::tight() const {
    return std::any_of(bounds.begin(), bounds.end(),
                       [](const Bound& b) { return b.flag == Flag::tight; });
}

bool CaseProposal::flagged() const {
    return !problems.empty() || std::any_of(bounds.begin(), bounds.end(),
                                            [](const Bound& b) { return b.flag != Flag::fits; });
}

namespace {

// The observation that is worst by `better` (true when a is better than b).
template <class Better>
const Observation& worst_by(const std::vector<Observation>& obs, Better better) {
    return *std::min_element(
        obs.begin(), obs.end(),
        [&](const Observation& a, const Observation& b) { return better(b, a); });
}

Bound tolerance_bound(const CaseSpec& spec, const std::vector<Observation>& obs,
                      const Observation& self, const Settings& s, double unit) {
    const bool steps = spec.format == "png";
    const Observation& w = worst_by(
        obs, [](const Observation& a, const Observation& b) { return a.needed < b.needed; });
    Bound b{"tolerance", spec.tolerance.tolerance, w.needed, 0, w.variant, Flag::fits};
    b.proposed = std::max({round_up(w.needed * s.margin, steps), round_up(self.needed, steps),
                           steps ? 0.0 : round_up(unit, false)});
    if (b.current < b.worst)
        b.flag = Flag::tight;
    else if (b.current > s.loose_factor * std::max(b.proposed, unit) * (1 + 1e-9))
        b.flag = Flag::loose;
    return b;
}

// The gates: hard_max only where a variant breaks it (it is a cap for gross
// errors, loose by design); PSNR, SSIM and FLIP where the case sets them.
void gate_bounds(const CaseSpec& spec, const std::vector<Observation>& obs, const Settings& s,
                 std::vector<Bound>& out) {
    const Tolerance& t = spec.tolerance;
    const bool steps = spec.format == "png";
    const Observation& hi = worst_by(
        obs, [](const Observation& a, const Observation& b) { return a.max_error < b.max_error; });
    if (hi.max_error > t.hard_max)
        out.push_back({"hard_max", t.hard_max, hi.max_error,
                       round_up(hi.max_error * s.margin, steps), hi.variant, Flag::tight});
    if (t.min_psnr) {
        const Observation& w = worst_by(
            obs, [](const Observation& a, const Observation& b) { return a.psnr > b.psnr; });
        // An error m times larger lowers PSNR by 20 log10(m) dB.
        const double proposed =
            std::isinf(w.psnr) ? *t.min_psnr : std::floor(w.psnr - 20 * std::log10(s.margin));
        out.push_back({"min_psnr", *t.min_psnr, w.psnr, proposed, w.variant,
                       *t.min_psnr > w.psnr ? Flag::tight : Flag::fits});
    }
    if (t.min_ssim) {
        const Observation& w = worst_by(
            obs, [](const Observation& a, const Observation& b) { return a.ssim > b.ssim; });
        const double proposed = 1 - round_up((1 - w.ssim) * s.margin, false);
        out.push_back({"min_ssim", *t.min_ssim, w.ssim, proposed, w.variant,
                       *t.min_ssim > w.ssim ? Flag::tight : Flag::fits});
    }
    if (t.max_flip_mean) {
        const Observation& w = worst_by(obs, [](const Observation& a, const Observation& b) {
            return a.flip_mean < b.flip_mean;
        });
        out.push_back({"max_flip_mean", *t.max_flip_mean, w.flip_mean,
                       round_up(w.flip_mean * s.margin, false), w.variant,
                       *t.max_flip_mean < w.flip_mean ? Flag::tight : Flag::fits});
    }
}

std::string flag_text(const Bound& b, const Settings& s) {
    if (b.flag == Flag::tight) return "TIGHT: " + b.worst_variant + " fails it";
    if (b.flag == Flag::loose) return fmt::format("loose: over {:g}x the proposal", s.loose_factor);
    return "";
}

}  // namespace

CaseProposal propose(const CaseSpec& spec, const std::vector<Observation>& observed,
                     const Observation& self, const Settings& settings, double unit) {
    CaseProposal p{spec.name, spec.format, spec.source, {}, {}};
    if (observed.empty()) {
        p.problems.push_back("no variant rendered it");
        return p;
    }
    p.bounds.push_back(tolerance_bound(spec, observed, self, settings, unit));
    gate_bounds(spec, observed, settings, p.bounds);
    return p;
}

std::string table(const std::vector<CaseProposal>& cases) {
    const Settings s;
    std::vector<std::vector<std::string>> rows{
        {"case", "format", "current", "worst", "worst variant", "proposed", ""}};
    for (const CaseProposal& c : cases) {
        for (std::size_t i = 0; i < c.bounds.size(); ++i) {
            const Bound& b = c.bounds[i];
            const bool shown = b.worst > 0 || b.flag == Flag::tight;
            rows.push_back({i == 0 ? c.name : "  " + b.key, i == 0 ? c.format : "",
                            toml_number(b.current), fmt::format("{:.3g}", b.worst),
                            shown ? b.worst_variant : "-", toml_number(b.proposed),
                            flag_text(b, s)});
        }
        for (const std::string& problem : c.problems)
            rows.push_back(
                {c.bounds.empty() ? c.name : "", c.format, "", "", "", "", "PROBLEM: " + problem});
    }
    std::vector<std::size_t> width(rows[0].size(), 0);
    for (const auto& r : rows)
        for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
    std::string out;
    for (const auto& r : rows) {
        std::string line;
        for (std::size_t i = 0; i < r.size(); ++i) line += fmt::format("{:<{}}  ", r[i], width[i]);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line + "\n";
    }
    return out;
}

namespace {

bool is_table_header(const std::string& line) {
    const auto first = line.find_first_not_of(" \t");
    return first != std::string::npos && line[first] == '[';
}

// One change to a manifest's lines: `text` replaces line `line` or, with
// `insert`, goes before it.
struct Edit {
    std::size_t line;
    bool insert;
    std::string text;
};

// The edit that sets `key` in the [[case]] table named `name`, or none
// where that table is not in `lines`.
bool edit_for(const std::vector<std::string>& lines, const std::string& name, const Bound& b,
              const Settings& s, Edit& out) {
    const std::regex name_line("^\\s*name\\s*=\\s*\"" +
                               std::regex_replace(name, std::regex("[.]"), "\\.") + "\"");
    const auto at = std::find_if(lines.begin(), lines.end(), [&](const std::string& l) {
        return std::regex_search(l, name_line);
    });
    if (at == lines.end()) return false;
    const std::size_t n = static_cast<std::size_t>(at - lines.begin());
    std::size_t end = n + 1;
    while (end < lines.size() && !is_table_header(lines[end])) ++end;
    std::size_t begin = n;
    while (begin > 0 && !is_table_header(lines[begin])) --begin;
    const std::string why =
        b.worst > 0 ? fmt::format("worst {:.3g} ({}) x {:g}", b.worst, b.worst_variant, s.margin)
                    : std::string("every run matched the reference exactly");
    const std::string text =
        fmt::format("{} = {}  # gfx-grade tolerance: {}", b.key, toml_number(b.proposed), why);
    const std::regex key_line("^\\s*" + b.key + "\\s*=");
    for (std::size_t i = begin; i < end; ++i)
        if (std::regex_search(lines[i], key_line)) {
            out = {i, false, lines[i].substr(0, lines[i].find_first_not_of(" \t")) + text};
            return true;
        }
    out = {n + 1, true, lines[n].substr(0, lines[n].find_first_not_of(" \t")) + text};
    return true;
}

// The diff's lines: ' ', '-' or '+' and the text, with the old line's index.
struct DiffLine {
    char op;
    std::string text;
};

std::string unified_diff(const std::vector<std::string>& lines, std::vector<Edit> edits,
                         const std::string& path) {
    std::sort(edits.begin(), edits.end(),
              [](const Edit& a, const Edit& b) { return a.line < b.line; });
    std::vector<DiffLine> ops;
    std::size_t e = 0;
    for (std::size_t i = 0; i <= lines.size(); ++i) {
        bool replaced = false;
        for (; e < edits.size() && edits[e].line == i; ++e) {
            if (!edits[e].insert) replaced = true, ops.push_back({'-', lines[i]});
            ops.push_back({'+', edits[e].text});
        }
        if (i < lines.size() && !replaced) ops.push_back({' ', lines[i]});
    }
    std::string out = "--- a/" + path + "\n+++ b/" + path + "\n";
    const std::size_t context = 3;
    std::size_t old_line = 0, new_line = 0;  // before ops[i]
    for (std::size_t i = 0; i < ops.size();) {
        if (ops[i].op == ' ') {
            ++old_line, ++new_line, ++i;
            continue;
        }
        // A hunk: back up `context` lines, run to `context` unchanged lines after its last change.
        std::size_t start = i >= context ? i - context : 0, back = i - start;
        std::size_t end = i, quiet = 0;
        for (std::size_t j = i; j < ops.size() && quiet <= 2 * context; ++j) {
            quiet = ops[j].op == ' ' ? quiet + 1 : 0;
            if (ops[j].op != ' ') end = j;
        }
        const std::size_t stop = std::min(ops.size(), end + 1 + context);
        std::size_t old_count = 0, new_count = 0;
        std::string body;
        for (std::size_t j = start; j < stop; ++j) {
            old_count += ops[j].op != '+';
            new_count += ops[j].op != '-';
            body += ops[j].op + ops[j].text + "\n";
        }
        out += fmt::format("@@ -{},{} +{},{} @@\n", old_line - back + 1, old_count,
                           new_line - back + 1, new_count) +
               body;
        for (std::size_t j = i; j < stop; ++j)
            old_line += ops[j].op != '+', new_line += ops[j].op != '-';
        i = stop;
    }
    return out;
}

}  // namespace

std::string manifest_patch(const std::string& text, const std::string& shown_path,
                           const std::vector<CaseProposal>& cases, const Settings& settings) {
    const std::vector<std::string> lines = lines_of(text);
    std::vector<Edit> edits;
    for (const CaseProposal& c : cases)
        for (const Bound& b : c.bounds) {
            Edit edit;
            if (b.flag != Flag::fits && edit_for(lines, c.name, b, settings, edit))
                edits.push_back(edit);
        }
    return edits.empty() ? "" : unified_diff(lines, edits, shown_path);
}

}  // namespace gfx::grade::tolerance
