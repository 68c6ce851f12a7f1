// gfx-grade tolerance's arithmetic (grader/cli/tolerance.h): the tolerance an
// image needs at a case's max_fail_share, the rounding of a proposal, the
// flags, and the manifest patch. The command end to end, with its builds:
// tests/tolerance.cmake.
#include "cli/tolerance.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

using namespace gfx::grade;
namespace tol = gfx::grade::tolerance;

namespace {

ImageF errors(std::vector<float> values) {
    ImageF map(static_cast<int>(values.size()), 1);
    map.pixels() = std::move(values);
    return map;
}

gfx::CaseSpec case_of(const std::string& name, const std::string& format, double tolerance) {
    gfx::CaseSpec spec;
    spec.name = name;
    spec.format = format;
    spec.tolerance.tolerance = tolerance;
    return spec;
}

tol::Observation seen(const std::string& variant, double needed) {
    tol::Observation o;
    o.variant = variant;
    o.needed = needed;
    o.max_error = needed;
    return o;
}

}  // namespace

TEST_CASE("the tolerance an image needs is its (k+1)-th largest error at the allowed share") {
    const ImageF map = errors({0, 3, 1, 0, 2, 0, 0, 0, 0, 0});
    CHECK(tol::needed_tolerance(map, 0) == 3);     // every pixel must pass: the largest error
    CHECK(tol::needed_tolerance(map, 0.1) == 2);   // one pixel of ten may fail
    CHECK(tol::needed_tolerance(map, 0.19) == 2);  // still one (floor)
    CHECK(tol::needed_tolerance(map, 0.2) == 1);   // two may
    CHECK(tol::needed_tolerance(map, 1) == 0);
    CHECK(tol::needed_tolerance(errors({}), 0) == 0);
}

TEST_CASE("a proposal is rounded up: whole steps for png, 1, 2 or 5 x 10^k for floats") {
    CHECK(tol::round_up(0, true) == 0);
    CHECK(tol::round_up(1, true) == 1);
    CHECK(tol::round_up(1.2, true) == 2);
    CHECK(tol::round_up(1.2e-7, false) == Approx(2e-7));
    CHECK(tol::round_up(2e-7, false) == Approx(2e-7));
    CHECK(tol::round_up(3e-5, false) == Approx(5e-5));
    CHECK(tol::round_up(6e-3, false) == Approx(1e-2));
    CHECK(tol::toml_number(2) == "2");
    CHECK(tol::toml_number(2e-7) == "2e-07");
    CHECK(tol::toml_number(5e-4) == "0.0005");
}

TEST_CASE(
    "a tolerance under a variant's need is tight, one far over the proposal loose, else it fits") {
    const tol::Settings s{2};  // loose: over 10 x the proposal
    const tol::Observation self = seen("the reference itself", 0);
    const std::vector<tol::Observation> obs{seen("g++ -O2, 1 thread", 0),
                                            seen("clang++ -O0, 2 threads", 1)};
    const tol::CaseProposal tight = tol::propose(case_of("lab.a.b", "png", 0), obs, self, s, 1);
    REQUIRE(tight.bounds.size() == 1);
    CHECK(tight.bounds[0].flag == tol::Flag::tight);
    CHECK(tight.bounds[0].worst_variant == "clang++ -O0, 2 threads");
    CHECK(tight.bounds[0].proposed == 2);
    CHECK(tight.tight());
    // The control: the same spread under a tolerance that holds it.
    CHECK_FALSE(tol::propose(case_of("lab.a.b", "png", 1), obs, self, s, 1).flagged());
    CHECK_FALSE(tol::propose(case_of("lab.a.b", "png", 20), obs, self, s, 1).flagged());
    CHECK(tol::propose(case_of("lab.a.b", "png", 21), obs, self, s, 1).bounds[0].flag ==
          tol::Flag::loose);
    // Where every variant is exact, one step is the rule for png, not loose.
    const std::vector<tol::Observation> exact{seen("g++ -O0, 1 thread", 0)};
    CHECK_FALSE(tol::propose(case_of("lab.a.b", "png", 1), exact, self, s, 1).flagged());
    // A float case: 1.2e-7 x 2 rounds up to 5e-7, under the floor of a few
    // float roundings of the reference (`unit`, 1e-6 here); 3e-6 x 2 -> 1e-5.
    const std::vector<tol::Observation> ulp{seen("g++ -O0, 1 thread", 1.2e-7)};
    const tol::CaseProposal f = tol::propose(case_of("lab.a.f", "pfm", 0), ulp, self, s, 1e-6);
    CHECK(f.bounds[0].flag == tol::Flag::tight);
    CHECK(f.bounds[0].proposed == Approx(1e-6));
    const std::vector<tol::Observation> alt{seen("alt g++ -O2, 1 thread", 3e-6)};
    CHECK(tol::propose(case_of("lab.a.f", "pfm", 0), alt, self, s, 1e-6).bounds[0].proposed ==
          Approx(1e-5));
    // A float bound at 10 x the floor is not loose where every run is exact.
    CHECK_FALSE(tol::propose(case_of("lab.a.f", "pfm", 1e-5), exact, self, s, 1e-6).flagged());
}

TEST_CASE("the proposal never goes under what the reference needs against itself") {
    const tol::CaseProposal p =
        tol::propose(case_of("lab.a.b", "png", 0), {seen("g++ -O2, 1 thread", 0)},
                     seen("the reference itself", 1), tol::Settings{}, 1);
    CHECK(p.bounds[0].proposed == 1);
}

TEST_CASE("the gates a case sets get their own bounds, hard_max only where a variant breaks it") {
    gfx::CaseSpec spec = case_of("lab.a.b", "png", 4);
    spec.tolerance.min_ssim = 0.999;
    spec.tolerance.hard_max = 2;
    tol::Observation o = seen("clang++ -O2, 1 thread", 3);
    o.ssim = 0.99;
    const tol::CaseProposal p =
        tol::propose(spec, {o}, seen("the reference itself", 0), tol::Settings{}, 1);
    REQUIRE(p.bounds.size() == 3);
    CHECK(p.bounds[1].key == "hard_max");
    CHECK(p.bounds[1].flag == tol::Flag::tight);
    CHECK(p.bounds[2].key == "min_ssim");
    CHECK(p.bounds[2].flag == tol::Flag::tight);
    CHECK(p.bounds[2].proposed == Approx(0.98));  // 1 - (1 - 0.99) x 2
    CHECK(tol::table({p}).find("TIGHT: clang++ -O2, 1 thread fails it") != std::string::npos);
}

TEST_CASE(
    "the patch replaces a case's own key, or adds one after its name, and leaves fitting cases "
    "alone") {
    const std::string toml =
        "[grading]\ntolerance = 1\n\n"
        "[[case]]\nname = \"lab.a.own\"\nscene = \"s\"\ntolerance = 0  # exact\npoints = 1\n\n"
        "[[case]]\nname = \"lab.a.inherits\"\nscene = \"s\"\npoints = 1\n\n"
        "[[case]]\nname = \"lab.a.fits\"\nscene = \"s\"\ntolerance = 3\n";
    const std::vector<tol::Observation> obs{seen("g++ -O0, 1 thread", 2)};
    const tol::Observation self = seen("the reference itself", 0);
    std::vector<tol::CaseProposal> cases;
    for (const char* name : {"lab.a.own", "lab.a.inherits", "lab.a.fits"}) {
        gfx::CaseSpec spec = case_of(name, "png", std::string(name) == "lab.a.fits" ? 3 : 1);
        cases.push_back(tol::propose(spec, obs, self, tol::Settings{}, 1));
    }
    const std::string patch =
        tol::manifest_patch(toml, "labs/lab/lab.toml", cases, tol::Settings{});
    CHECK(patch.find("--- a/labs/lab/lab.toml\n+++ b/labs/lab/lab.toml\n") == 0);
    CHECK(patch.find("-tolerance = 0  # exact\n+tolerance = 4  # gfx-grade tolerance: worst 2 (g++ "
                     "-O0, 1 thread) x 2\n") != std::string::npos);
    CHECK(patch.find(" name = \"lab.a.inherits\"\n+tolerance = 4") != std::string::npos);
    CHECK(patch.find("tolerance = 3") ==
          std::string::npos);  // a case that fits is not in the patch
    CHECK(patch.find("@@ -4,") !=
          std::string::npos);  // the first hunk: 3 lines of context before line 7
    CHECK(tol::manifest_patch(toml, "labs/lab/lab.toml", {cases[2]}, tol::Settings{}).empty());
}
