// A submission's build from the shared build's commands (pipeline/build_script.h):
// the rewritten commands read the submission's snapshot, never the shared
// build's copies of the student files, write into the submission's build
// folder, and the script stops at the first failure, also one inside CMake's
// `: && a && b && :` shape, where `set -e` would go on.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gfx/files.h>

#include "pipeline/build_script.h"

namespace {

namespace fs = std::filesystem;
using gfx::grade::command_lines;
using gfx::grade::shell_quoted;
using gfx::grade::submission_build_script;

struct Folders {
    fs::path root = fs::temp_directory_path() / gfx::unique_name("build-script-");
    fs::path shared_src = root / "shared" / "src";
    fs::path shared_build = root / "shared" / "build";
    fs::path snapshot = root / "submission" / "src";
    fs::path build = root / "submission" / "build";
    Folders() {
        for (const fs::path& p : {shared_src / "lab", snapshot / "lab", build}) fs::create_directories(p);
        std::ofstream(shared_src / "lab" / "f.cpp") << "the lab's stub\n";
        std::ofstream(snapshot / "lab" / "f.cpp") << "the submission's file\n";
    }
    ~Folders() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    int run(const std::string& script) const {
        fs::path file = root / "script.sh";
        std::ofstream(file) << script;
        return std::system(("/bin/sh " + shell_quoted(file.string()) + " >/dev/null 2>&1").c_str());
    }
};

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("ninja's command list is its non-empty lines, in order") {
    CHECK(command_lines("a -o x\n\n  \nb && c\n") == std::vector<std::string>{"a -o x", "b && c"});
    CHECK(command_lines("").empty());
}

TEST_CASE("the rewritten commands compile the snapshot's file into the submission's build folder") {
    Folders f;
    // The shape of a compile command: the source by its absolute path, the
    // object (whose folder does not exist yet) relative to the build folder,
    // its name holding the source's path as CMake writes it.
    const std::string object = "labs/lab/CMakeFiles/lib.dir" + f.shared_src.string() + "/lab/f.cpp.o";
    const std::string compile = "sh -c 'cp \"$1\" \"$3\"' cc " + (f.shared_src / "lab" / "f.cpp").string() +
                                " -o " + object + " -I" + (f.shared_build / "gen").string();
    const std::string script =
        submission_build_script({compile}, f.shared_src, f.shared_build, f.snapshot, f.build);
    CHECK(script.find(f.shared_src.string() + "/") == std::string::npos);
    CHECK(script.find(f.shared_build.string() + "/") == std::string::npos);
    CHECK(script.find("-I" + (f.build / "gen").string()) != std::string::npos);
    REQUIRE(f.run(script) == 0);
    const fs::path written = f.build / ("labs/lab/CMakeFiles/lib.dir" + f.snapshot.string() + "/lab/f.cpp.o");
    CHECK(read(written) == "the submission's file\n");
    // Control: the commands as the shared build has them read its stub.
    const fs::path shared_object = f.build / object;
    fs::create_directories(shared_object.parent_path());
    REQUIRE(f.run("cd " + shell_quoted(f.build.string()) + " && " + compile + "\n") == 0);
    CHECK(read(shared_object) == "the lab's stub\n");
}

TEST_CASE("the script stops at the first failing command, inside an && chain too") {
    Folders f;
    const std::vector<std::string> commands{": && touch first && :", ": && false && :", ": && touch after && :"};
    CHECK(f.run(submission_build_script(commands, f.shared_src, f.shared_build, f.snapshot, f.build)) != 0);
    CHECK(fs::exists(f.build / "first"));
    CHECK_FALSE(fs::exists(f.build / "after"));
    // Control: under `set -e` the same commands go on past the failure.
    CHECK(f.run("set -e\ncd " + shell_quoted(f.build.string()) + "\n: && false && :\n: && touch after && :\n") == 0);
    CHECK(fs::exists(f.build / "after"));
}

TEST_CASE("shell quoting survives quotes and spaces") {
    CHECK(shell_quoted("a b") == "'a b'");
    CHECK(shell_quoted("it's") == "'it'\\''s'");
}

// The precompiled given header (build_script.h, PrecompiledHeader).
TEST_CASE("the lab's header is the source's first quoted include, after comments") {
    using gfx::grade::first_quoted_include;
    CHECK(first_quoted_include("/* task\n   #include \"no.h\" */\n// x\n\n#include \"scanline.h\"\n#include <a>\n") ==
          "scanline.h");
    CHECK(first_quoted_include("#  include \"raster.h\"\n") == "raster.h");
    // Controls: a system header first, or code before any include: none (GCC
    // takes a precompiled header only for the first include).
    CHECK(first_quoted_include("#include <gfx/todo.h>\n#include \"scanline.h\"\n").empty());
    CHECK(first_quoted_include("#define X 1\n#include \"scanline.h\"\n").empty());
    CHECK(first_quoted_include("int x;\n#include \"scanline.h\"\n").empty());
}

TEST_CASE("the header is precompiled with the student file's flags, into the .gch") {
    const std::string compile = "/usr/bin/c++ -DA=\\\"x\\\" -I/s/lab -I/t/labs/lab -O3 -std=c++20 -MD -MT o.o -MF o.o.d "
                                "-o o.o -c /s/lab/f.cpp";
    CHECK(gfx::grade::precompile_command(compile, "/t/labs/lab/f.h", "/p/lab/f.h.gch") ==
          "/usr/bin/c++ -DA=\\\"x\\\" -I/s/lab -I/t/labs/lab -O3 -std=c++20 -o '/p/lab/f.h.gch' -x c++-header -c "
          "'/t/labs/lab/f.h'");
    CHECK(gfx::grade::precompile_command("ar qc lib.a o.o", "/t/f.h", "/p/f.h.gch").empty());  // compiles nothing
}

TEST_CASE("a student file's compile searches the precompiled header's folder just before the given code's") {
    Folders f;
    const fs::path given = f.root / "tree" / "labs" / "lab", pch = f.root / "pch" / "lab";
    const std::string compile = "c++ -I" + (f.shared_src / "lab").string() + " -I" + given.string() + " -O3 -o " +
                                (f.shared_build / "f.o").string() + " -c " + (f.shared_src / "lab" / "f.cpp").string();
    const std::string link = "c++ -I" + given.string() + " f.o -o bin/lab";  // not a compile: unchanged
    const std::string script = submission_build_script({compile, link}, f.shared_src, f.shared_build, f.snapshot,
                                                       f.build, {pch, given});
    CHECK(script.find(" -I" + (f.snapshot / "lab").string() + " -I" + pch.string() + " -I" + given.string() + " ") !=
          std::string::npos);
    CHECK(script.find("c++ -I" + given.string() + " f.o -o bin/lab") != std::string::npos);
    // The control: without one, the command is as ninja gave it.
    CHECK(submission_build_script({compile}, f.shared_src, f.shared_build, f.snapshot, f.build).find(pch.string()) ==
          std::string::npos);
}

TEST_CASE("a make rule's prerequisites: escaped spaces, continued lines, the target left out") {
    using gfx::grade::make_rule_prerequisites;
    using Paths = std::vector<fs::path>;
    CHECK(make_rule_prerequisites("t.o: a.h /usr/include/b\\ c.h \\\n  d$$.h\n") ==
          Paths{"a.h", "/usr/include/b c.h", "d$.h"});
    CHECK(make_rule_prerequisites("").empty());
}

// GCC takes a .gch whatever became of the headers it was made from: the key
// of its inputs (the -M list's files by content) is what makes it again. The
// "system" header here stands for GLM or libpng after an upgrade.
TEST_CASE("the precompiled header is made again when a header it includes changes, and only then") {
    Folders f;
    const fs::path given = f.root / "tree" / "labs" / "lab", system = f.root / "usr" / "include";
    const fs::path gch = f.root / "pch" / "lab" / "f.h.gch";
    for (const fs::path& p : {given, system, f.shared_build}) fs::create_directories(p);
    std::ofstream(given / "f.h") << "#pragma once\n#include <dep.h>\ninline int f() { return g(); }\n";
    std::ofstream(system / "dep.h") << "#pragma once\ninline int g() { return 1; }\n";
    const std::string compile = "c++ -isystem " + system.string() + " -I" + given.string() + " -std=c++20 -MD -MT o.o "
                                "-MF o.o.d -o o.o -c " + (f.shared_src / "lab" / "f.cpp").string();
    const std::string precompile = gfx::grade::precompile_command(compile, given / "f.h", gch);
    const auto key = [&] { return read(gch.string() + ".key"); };

    REQUIRE(gfx::grade::update_precompiled_header(precompile, gch, f.shared_build));
    REQUIRE(fs::exists(gch));
    const std::string first_key = key();
    CHECK(first_key.find((system / "dep.h").string()) != std::string::npos);  // the system header is in it
    // The same inputs: kept, not made again.
    const auto made = fs::last_write_time(gch);
    fs::last_write_time(gch, made - std::chrono::hours(1));
    REQUIRE(gfx::grade::update_precompiled_header(precompile, gch, f.shared_build));
    CHECK(fs::last_write_time(gch) == made - std::chrono::hours(1));
    // The system header upgraded, the command the same: made again. (The
    // control: the old key, the command alone, did not change.)
    std::ofstream(system / "dep.h") << "#pragma once\ninline int g() { return 2; }\n";
    REQUIRE(gfx::grade::update_precompiled_header(precompile, gch, f.shared_build));
    CHECK(fs::last_write_time(gch) != made - std::chrono::hours(1));
    CHECK(key() != first_key);
    CHECK(key().substr(0, key().find('\n')) == first_key.substr(0, first_key.find('\n')));  // same command
    // A header that no longer compiles: no .gch, the build reads the header.
    std::ofstream(system / "dep.h") << "#error broken\n";
    CHECK_FALSE(gfx::grade::update_precompiled_header(precompile, gch, f.shared_build));
    CHECK_FALSE(fs::exists(gch));
}
