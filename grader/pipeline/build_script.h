#pragma once
// A submission's build without CMake. The grader configures one build of the
// labs per labs root (its "shared build", with copies of the labs' own student
// files in the submissions' place) and never builds it: it only asks ninja for
// the commands that would build lab-<lab> there (`ninja -t commands`). For a
// submission those commands are rewritten to read the submission's snapshot
// instead of the copies, and run in the submission's build folder: the same
// compiler flags, objects and link line as a configure of its own would give,
// without the configure (seconds per submission) and without CMake or ninja
// reading the submission's folders.
#include <filesystem>
#include <string>
#include <vector>

namespace gfx::grade {

// The non-empty lines of `ninja -t commands` (in the order ninja would run them).
std::vector<std::string> command_lines(const std::string& ninja_output);

// A lab's precompiled given header (GCC's `header.gch`, made once per shared
// build by the grader from the lab's own header, with the student file's
// exact compile command): the front end of a student file's compile, most of
// its time, is then mostly done. GCC takes `dir/NAME.gch` for `#include
// "NAME"` where it would have read `dir/NAME`, only where it was made with
// the same compiler, flags and macros, and else reads the header itself: the
// compiled code is the same either way.
struct PrecompiledHeader {
    std::filesystem::path dir;         // holds NAME.gch; empty: none
    std::filesystem::path before_dir;  // the -I folder it is searched just before (the lab's given code)
};

// A POSIX sh script that runs `commands` one after the other in `build_dir`,
// with every occurrence of the folder `shared_src` read as `snapshot` and of
// `shared_build` as `build_dir`, and `pch.dir` searched just before
// `pch.before_dir`; it creates the folders that each command's `-o` output
// needs and stops at the first command that fails, with its status.
std::string submission_build_script(const std::vector<std::string>& commands, const std::filesystem::path& shared_src,
                                    const std::filesystem::path& shared_build, const std::filesystem::path& snapshot,
                                    const std::filesystem::path& build_dir, const PrecompiledHeader& pch = {});

// The command that precompiles `header` into `gch` with the flags of
// `compile`, a compile command of a student file as ninja lists it (its
// dependency outputs dropped); "" where `compile` compiles nothing (-c, -o).
std::string precompile_command(const std::string& compile, const std::filesystem::path& header,
                               const std::filesystem::path& gch);

// The files a compile reads, from the make rule that GCC's -M writes
// ("t.o: a.h b\\ c.h \\\n d.h": a.h, "b c.h", d.h), in its order.
std::vector<std::filesystem::path> make_rule_prerequisites(const std::string& rule);

// Makes `gch` with `precompile` (precompile_command's, run by sh in `cwd`)
// unless the key beside it (`gch`.key) says it was made by the same command
// from the same files: every file that the compiler reads for the header (its
// -M list, asked again each time, so that a header that now shadows another is
// seen) with its content. A changed lab, framework or system header (an
// upgrade of GLM or libpng) makes it again: GCC checks a .gch against its
// flags and macros, never against the headers it was made from. Whether `gch`
// is there and current; where it cannot be made, there is none.
bool update_precompiled_header(const std::string& precompile, const std::filesystem::path& gch,
                               const std::filesystem::path& cwd);

// The header that `source` includes first with quotes ("scanline.h"), or "".
std::string first_quoted_include(const std::string& source);

// `text` in single quotes for sh, the quotes inside it escaped.
std::string shell_quoted(const std::string& text);

}  // namespace gfx::grade
