// `gfx-grade diff` on its own: gfx-diff [diff] STUDENT REFERENCE [options].
#include <iostream>
#include <string>
#include <vector>

#include "cli/diff_command.h"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args.front() == "diff") args.erase(args.begin());
    return gfx::grade::run_diff(args, std::cout, std::cerr);
}
