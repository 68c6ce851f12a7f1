// release.h: a lab.toml without its hidden cases. A hidden case goes with
// every line that belongs to it (its [case.params] sub-table, its own
// comment), and nothing of the visible cases changes.
#include "pipeline/release.h"

#include <gfx/error.h>

#include <catch2/catch.hpp>
#include <string>
#include <toml++/toml.h>

using gfx::grade::strip_hidden_cases;

namespace {

const std::string manifest = R"(# The lab's own comment stays.
lab = "demo"
student_files = ["demo.cpp"]

[grading]
tolerance = 1

[[case]]
name = "demo.visible.first"
scene = "one"
points = 1

# The hidden case's own comment (seed 1234) goes with it.
[[case]]
name = "demo.hidden.secret"
scene = "two"
hidden = true
[case.params]
seed = 1234
triangles = 5000

# --- demo.visible.second: a comment above the next case stays.
[[case]]
name = "demo.visible.second"
scene = "three"
params = { size = 2 }
)";

}  // namespace

TEST_CASE("release: a hidden case leaves with its [case.params] sub-table", "[release]") {
    const std::string released = strip_hidden_cases(manifest);
    const toml::table doc = toml::parse(released);
    const toml::array& cases = *doc["case"].as_array();
    REQUIRE(cases.size() == 2);
    CHECK(cases[0].as_table()->at("name").value_or(std::string()) == "demo.visible.first");
    // The old line scanner ended the hidden case at "[case.params]", so its
    // seed and triangle count became the first visible case's params.
    CHECK_FALSE(cases[0].as_table()->contains("params"));
    CHECK(cases[1].as_table()->at("name").value_or(std::string()) == "demo.visible.second");
    CHECK(released.find("secret") == std::string::npos);
    CHECK(released.find("1234") == std::string::npos);
    CHECK(released.find("5000") == std::string::npos);
}

TEST_CASE("release: comments and order of the visible manifest are kept", "[release]") {
    const std::string released = strip_hidden_cases(manifest);
    CHECK(released.rfind("# The lab's own comment stays.\nlab = \"demo\"\n", 0) == 0);
    CHECK(released.find("# --- demo.visible.second: a comment above the next case stays.\n[[case]]") !=
          std::string::npos);
    CHECK(released.find("\n\n\n") == std::string::npos);
}

TEST_CASE("release: a manifest without hidden cases is unchanged", "[release]") {
    const std::string visible_only = "lab = \"demo\"\n\n[[case]]\nname = \"demo.a\"\n[case.params]\nk = 1\n";
    CHECK(strip_hidden_cases(visible_only) == visible_only);
}

TEST_CASE("release: hidden cases in a row, the last one at the end of the file", "[release]") {
    const std::string text =
        "lab = \"demo\"\n\n[[case]]\nname = \"demo.a\"\n\n[[case]]\nname = \"demo.h1\"\nhidden = true\n\n"
        "[[case]]\nname = \"demo.h2\"\nhidden = true\n[case.params]\nk = 2\n";
    const std::string released = strip_hidden_cases(text);
    CHECK(released == "lab = \"demo\"\n\n[[case]]\nname = \"demo.a\"\n\n");
}

TEST_CASE("release: a malformed manifest is bad input naming the file", "[release]") {
    CHECK_THROWS_AS(strip_hidden_cases("[[case]\nname = 1\n", "labs/demo/lab.toml"), gfx::InputError);
}
