// gfx-grade merge DIR... --out DIR: the outputs of several batch shards as
// one class (each submission's folder copied once, one class summary).
#include <gfx/error.h>

#include <fmt/format.h>

#include <iostream>
#include <map>

#include "cli/commands.h"
#include "report/report.h"

namespace gfx::grade {
namespace fs = std::filesystem;

namespace {

// Submission name -> its graded folder, over every shard's output; throws
// InputError when two shards both hold a submission.
std::map<std::string, fs::path> graded_submissions(const std::vector<std::string>& dirs) {
    std::error_code ec;
    std::map<std::string, fs::path> seen;
    for (const std::string& d : dirs) {
        if (!fs::is_directory(d, ec)) throw InputError(d + ": not a folder");
        for (const auto& e : fs::directory_iterator(d)) {
            std::string name = e.path().filename().string();
            if (!e.is_directory() || name[0] == '.' || !fs::exists(e.path() / "report.json", ec)) continue;
            if (seen.count(name) && fs::canonical(seen[name]) != fs::canonical(e.path()))
                throw InputError("submission " + name + " is in both " + seen[name].parent_path().string() + " and " + d);
            seen[name] = e.path();
        }
    }
    return seen;
}

}  // namespace

int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir) {
    fs::path out = fs::absolute(out_dir);
    fs::create_directories(out);
    std::error_code ec;
    std::vector<SubmissionResult> results;
    for (const auto& [name, from] : graded_submissions(dirs)) {
        fs::path to = out / name;
        if (fs::absolute(from).lexically_normal() != to.lexically_normal()) {
            fs::path tmp = out / (".merge-" + name);
            fs::remove_all(tmp, ec);
            fs::copy(from, tmp, fs::copy_options::recursive);
            fs::remove_all(to, ec);
            fs::rename(tmp, to);
        }
        results.push_back(read_json_report(to / "report.json"));
    }
    write_class_summary(results, out);
    std::cout << fmt::format("merged {} submission(s) into {}\n", results.size(), out.string());
    return 0;
}

}  // namespace gfx::grade
