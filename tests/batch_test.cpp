// A batch's output folder: one folder per submission beside the class
// summary (grader/pipeline/batch.h). A submission named like a summary file
// would take its name; it is rejected, whatever its case.
#include "pipeline/batch.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "report/report.h"

#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using gfx::test::TempDir;
using gfx::grade::reserved_name_problem;

}  // namespace

TEST_CASE("batch: a submission named like a class summary file is rejected, any case", "[batch]") {
    for (const char* name :
         {"class.html", "class.csv", "Class.HTML", "CLASS.csv", ".partial-alice", ""}) {
        INFO(name);
        CHECK(reserved_name_problem(name).rfind("rejected: ", 0) == 0);
    }
    CHECK(
        reserved_name_problem("class.html") ==
        "rejected: a submission may not be named class.html, the class summary's name; rename it");
    for (const char* name : {"alice", "class", "class.html2", "my-class.csv", "class_html"}) {
        INFO(name);
        CHECK(reserved_name_problem(name) == "");
    }
}

TEST_CASE("batch: every file the class summary writes is a reserved name", "[batch]") {
    TempDir out;
    gfx::grade::write_class_summary({}, out.path);
    int files = 0;
    for (const auto& entry : fs::directory_iterator(out.path)) {
        INFO(entry.path().filename().string());
        CHECK(reserved_name_problem(entry.path().filename().string()) != "");
        ++files;
    }
    CHECK(files >= 2);
}

TEST_CASE("batch: the control: a submission's folder named class.html stops the class summary",
          "[batch]") {
    // What the batch made of a submission called class.html before the check:
    // its results in OUT/class.html/, where the summary then cannot go.
    TempDir out;
    fs::create_directories(out.path / "class.html");
    CHECK_THROWS(gfx::grade::write_class_summary({}, out.path));
}
