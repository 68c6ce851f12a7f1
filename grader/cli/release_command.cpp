// gfx-grade release DEST: the student repository (pipeline/release.h).
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.h"
#include "pipeline/release.h"

namespace gfx::grade {

int release_command(const CommonOptions& c, const std::string& dest, bool force) {
    const ReleaseSummary summary = write_release(c.grade, dest, force);
    if (!c.quiet)
        std::cout << fmt::format("released {} files to {} (solutions/ and {} hidden case(s) left out)\n",
                                 summary.files_copied, summary.dest.string(), summary.hidden_cases);
    return 0;
}

}  // namespace gfx::grade
