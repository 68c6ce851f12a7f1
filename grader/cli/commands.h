#pragma once
// The subcommands of gfx-grade behind main.cpp's flags, one file each
// (grade_command.cpp, bless_command.cpp, ...; diff in diff_command.h).
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/grade.h"

namespace gfx::grade {

struct CommonOptions {
    GradeOptions grade;
    bool golden = false;
    bool no_hidden = false;
    bool quiet = false;
};

// gfx-grade check-lab LAB (check_lab_command.cpp).
struct CheckLabOptions {
    std::string lab;
    std::filesystem::path solution_binary;  // empty: beside gfx-grade, else built from solutions/
    std::filesystem::path student_binary;   // empty: beside gfx-grade, else the stubs are not run
    int max_side = 0;                       // render each case at most this many pixels a side; 0: its size
};

int grade_command(const CommonOptions& options, const std::string& submission, const std::string& out_dir);
int bless_command(const CommonOptions& options, bool check);
int batch_command(const CommonOptions& options, const std::string& dir, const std::string& out_dir,
                  const std::string& shard);
int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir);
int release_command(const CommonOptions& options, const std::string& dest, bool force);
// gfx-grade tolerance LAB (tolerance_command.cpp).
struct ToleranceOptions {
    std::string lab;
    std::vector<std::string> compilers{"g++", "clang++"};  // each built at -O0 and -O2
    double margin = 2;         // proposed bound = the worst over the variants x margin, rounded up
    bool write = false;        // print a lab.toml/hidden.toml patch of the flagged cases
    bool whole_build = false;  // compile the framework with each variant too
};

int gradescope_command(const CommonOptions& options, const std::string& out_zip);
int check_lab_command(const CommonOptions& options, const CheckLabOptions& check);
int tolerance_command(const CommonOptions& options, const ToleranceOptions& tolerance);
// What the sandbox enforces here; 0 where it isolates, exit_status::grader_fault where not.
int doctor_command();

}  // namespace gfx::grade
