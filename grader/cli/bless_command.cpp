// gfx-grade bless [--check]: render the golden images (and their
// MANIFEST.json) from the solutions, or compare the solutions' rendering with them.
#include <gfx/error.h>
#include <gfx/files.h>
#include <gfx/image.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <iostream>
#include <set>

#include "cli/commands.h"
#include "pipeline/hash.h"
#include "report/files.h"

namespace gfx::grade {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct BlessLab {
    std::string lab;
    fs::path golden_dir;  // assets/reference/<lab>
    fs::path render_dir;  // golden_dir, or a scratch folder for --check
    json old;             // the MANIFEST.json there before (an object; empty when none)
    json manifest;        // the one being written
    std::set<std::string> files;  // every golden file the manifest's cases name
};

json read_old_manifest(const fs::path& golden_dir) {
    std::error_code ec;
    if (!fs::exists(golden_dir / "MANIFEST.json", ec)) return json();
    try {
        return json::parse(read_file(golden_dir / "MANIFEST.json"));
    } catch (const std::exception&) {
        return json::object();
    }
}

std::string old_hash(const BlessLab& b, const std::string& case_name) {
    return b.old.contains("cases") && b.old["cases"].contains(case_name)
               ? b.old["cases"][case_name].value("sha256", "") : "";
}

// Renders one case into render_dir and records it in the manifest; with
// --check, prints whether it matches. Returns 1 when it differs, else 0.
// --check takes the rendering through the references' cache: the grading of
// the same solution binary (solutions_full, a class) rendered it already.
int bless_case(const CommonOptions& c, const fs::path& bin, BlessLab& b, const CaseSpec& spec, bool check) {
    const std::string file = spec.name + "." + spec.format;
    const fs::path solution = bin / ("solution-" + b.lab);
    double seconds = 0;
    if (check)
        fs::copy_file(cached_reference(c.grade, solution, spec, seconds), b.render_dir / file,
                      fs::copy_options::overwrite_existing);
    else
        seconds = render_reference(c.grade, solution, spec, b.render_dir / file);
    const std::string hash = sha256_file(b.render_dir / file);
    ImageRgbF img = load_float_image(b.render_dir / file);
    // Keep the recorded time while the image is unchanged, so that a
    // re-bless changes no file when nothing changed.
    if (old_hash(b, spec.name) == hash) seconds = b.old["cases"][spec.name].value("seconds", seconds);
    b.manifest["cases"][spec.name] = {{"file", file}, {"sha256", hash}, {"width", img.width()},
                                      {"height", img.height()}, {"scene", spec.scene},
                                      {"params", spec.params}, {"hidden", spec.hidden},
                                      {"seconds", std::round(seconds * 1000) / 1000}};
    if (!check) {
        if (!c.quiet) std::cout << "blessed: " << (b.golden_dir / file).string() << "\n";
        return 0;
    }
    const std::string want = old_hash(b, spec.name);
    std::error_code ec;
    const std::string on_disk = fs::exists(b.golden_dir / file, ec) ? sha256_file(b.golden_dir / file) : "";
    if (want == hash && on_disk == hash) {
        if (!c.quiet) std::cout << "same: " << b.lab << "/" << file << "\n";
        return 0;
    }
    std::cout << fmt::format("differs: {}/{} (solution {}, manifest {}, file {})\n", b.lab, file,
                             hash.substr(0, 12), want.empty() ? "none" : want.substr(0, 12),
                             on_disk.empty() ? "missing" : on_disk.substr(0, 12));
    return 1;
}

// Stale goldens: images of cases that no longer exist.
void remove_stale_goldens(const CommonOptions& c, const BlessLab& b) {
    for (const auto& e : fs::directory_iterator(b.golden_dir)) {
        const std::string f = e.path().filename().string();
        std::string ext = e.path().extension().string();
        for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if ((ext == ".png" || ext == ".hdr" || ext == ".pfm") && !b.files.count(f)) {
            fs::remove(e.path());
            if (!c.quiet) std::cout << "removed stale: " << e.path().string() << "\n";
        }
    }
}

// One lab: every selected case rendered; returns how many differ (--check).
int bless_lab(const CommonOptions& c, const fs::path& bin, const std::string& lab, bool check) {
    const GradeOptions& o = c.grade;
    BlessLab b{lab, o.references_root / lab, {}, {}, {}, {}};
    b.render_dir = check ? o.work_root / "bless-check" / lab : b.golden_dir;
    std::error_code ec;
    if (check) fs::remove_all(b.render_dir, ec);
    fs::create_directories(b.render_dir);
    b.old = read_old_manifest(b.golden_dir);
    b.manifest = {{"lab", lab}, {"generated_by", "gfx-grade bless"}, {"cases", json::object()}};
    const bool partial = !o.case_patterns.empty();
    if (partial && b.old.contains("cases")) b.manifest["cases"] = b.old["cases"];
    int differences = 0;
    for (const CaseSpec& spec : lab_manifest(o, lab).cases) {
        if (!spec.golden) {
            b.manifest["cases"].erase(spec.name);
            continue;  // too large to ship: graded live from the solution only
        }
        b.files.insert(spec.name + "." + spec.format);
        bool match = o.case_patterns.empty();
        for (const std::string& p : o.case_patterns) match = match || case_matches(spec.name, p);
        if (match) differences += bless_case(c, bin, b, spec, check);
    }
    if (check) return differences;
    if (!partial) remove_stale_goldens(c, b);
    write_file_atomic(b.golden_dir / "MANIFEST.json", b.manifest.dump(2) + "\n");
    return differences;
}

}  // namespace

int bless_command(const CommonOptions& c, bool check) {
    const GradeOptions& o = c.grade;
    std::vector<std::string> labs = select_labs(o);
    for (const std::string& lab : labs)
        if (!fs::is_directory(o.solutions_root / lab))
            throw InputError("bless needs the solutions: " + (o.solutions_root / lab).string() + " is missing");
    fs::path bin = build_solutions(o, labs);
    int differences = 0;
    for (const std::string& lab : labs) differences += bless_lab(c, bin, lab, check);
    if (check) std::cout << (differences ? fmt::format("{} golden image(s) differ from the solutions\n", differences)
                                         : std::string("the solutions reproduce every golden image\n"));
    return differences ? 1 : 0;
}

}  // namespace gfx::grade
