#pragma once
// gfx-grade tolerance's arithmetic, apart from its builds and runs
// (tolerance_command.cpp): from what each build variant of a lab's solution
// measured against a case's reference to the bounds the case should have, a
// table of them, and a lab.toml/hidden.toml patch.
//
// The graded quantity is the case's `tolerance` at its `max_fail_share`
// (pipeline/scoring.cpp): an image passes while the share of pixels whose
// largest channel error exceeds `tolerance` is at most `max_fail_share`. So
// the tolerance an image needs is the smallest t with that share <= the
// allowed one: the (k+1)-th largest pixel error, k = floor(share x pixels).
// A case's proposed tolerance is the worst need over the variants times a
// stated margin, rounded up (whole 8-bit steps for png; 1, 2 or 5 x 10^k for
// the float formats), never below what the reference needs against itself,
// and for the float formats never below a few float roundings of the
// reference (`unit`): runs that all agree to the bit say little about a
// student who orders the formula another way. The further gates (hard_max, min_psnr, min_ssim,
// max_flip_mean) get a line where a variant breaks one, or where the case sets one.
#include <gfx/manifest.h>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "metrics/flip.h"

namespace gfx::grade::tolerance {

// What one variant's image of a case measured against its reference.
struct Observation {
    std::string variant;   // "clang++ -O0, 2 threads"
    double needed = 0;     // the smallest `tolerance` that passes it at the case's max_fail_share
    double max_error = 0;  // against hard_max
    double psnr = std::numeric_limits<double>::infinity();
    double ssim = 1, flip_mean = 0;
};

// The smallest tolerance t under which at most floor(max_fail_share x pixels)
// pixels of `error_map` (each pixel's largest channel error) exceed t.
double needed_tolerance(const ImageF& error_map, double max_fail_share);

// `value` rounded up: to whole steps (png), else to 1, 2 or 5 x 10^k; 0 stays 0.
double round_up(double value, bool whole_steps);

// A number as lab.toml would hold it: "1", "0.0005", "2e-07", "inf".
std::string toml_number(double value);

enum class Flag { fits, tight, loose };

// One bound of a case: its value now, the worst a variant needs, the proposal.
struct Bound {
    std::string key;  // tolerance, hard_max, min_psnr, min_ssim, max_flip_mean
    double current = 0, worst = 0, proposed = 0;
    std::string worst_variant;
    Flag flag = Flag::fits;
};

struct CaseProposal {
    std::string name, format, source;   // source: "labs/x/lab.toml:12"
    std::vector<Bound> bounds;          // tolerance first, then the gates that apply
    std::vector<std::string> problems;  // a variant that did not render, NaN in an image...
    bool tight() const;
    bool flagged() const;  // tight, loose or a problem
};

struct Settings {
    double margin = 2;         // proposed = worst x margin, rounded up
    double loose_factor = 10;  // loose: current > loose_factor x max(proposed, unit)
};

// The bounds of `spec` from its variants' observations and the reference
// against itself (`self`). `unit`: the smallest tolerance worth telling
// apart from 0 for "loose" (1 step for png; the caller's for float images,
// where it is also the proposal's floor).
CaseProposal propose(const CaseSpec& spec, const std::vector<Observation>& observed,
                     const Observation& self, const Settings& settings, double unit);

// The table: one row per case (tolerance), one indented line per further bound.
std::string table(const std::vector<CaseProposal>& cases);

// A unified diff (git apply) of the manifest `text`, shown as `shown_path`,
// that sets every flagged bound of `cases` declared in it to its proposal:
// the case's own key line replaced, or one added after its name. Empty when
// nothing in that file changes.
std::string manifest_patch(const std::string& text, const std::string& shown_path,
                           const std::vector<CaseProposal>& cases, const Settings& settings);

}  // namespace gfx::grade::tolerance
