#include <gfx/manifest.h>

#include <gfx/error.h>

#include <toml++/toml.h>

#include <fnmatch.h>

#include <charconv>
#include <set>

namespace gfx {
namespace {

[[noreturn]] void bad(const std::filesystem::path& path, const std::string& what) {
    throw InputError(path.string() + ": " + what);
}

double number_or(const toml::node_view<const toml::node>& n, double fallback,
                 const std::filesystem::path& path, const std::string& key) {
    if (!n) return fallback;
    if (auto v = n.value<double>()) return *v;
    bad(path, key + " must be a number");
}

void read_tolerance(const toml::node_view<const toml::node>& t, Tolerance& tol,
                    const std::filesystem::path& path) {
    tol.tolerance = number_or(t["tolerance"], tol.tolerance, path, "tolerance");
    tol.max_fail_share = number_or(t["max_fail_share"], tol.max_fail_share, path, "max_fail_share");
    tol.hard_max = number_or(t["hard_max"], tol.hard_max, path, "hard_max");
    if (t["min_psnr"]) tol.min_psnr = number_or(t["min_psnr"], 0, path, "min_psnr");
    if (t["min_ssim"]) tol.min_ssim = number_or(t["min_ssim"], 0, path, "min_ssim");
    if (t["max_flip_mean"]) tol.max_flip_mean = number_or(t["max_flip_mean"], 0, path, "max_flip_mean");
}

// The shortest decimal that reads back as the same double.
std::string shortest(double d) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, end);
}

}  // namespace

const CaseSpec* LabManifest::find_case(const std::string& name) const {
    for (const CaseSpec& c : cases)
        if (c.name == name) return &c;
    return nullptr;
}

LabManifest load_manifest(const std::filesystem::path& path) {
    toml::table root;
    try {
        root = toml::parse_file(path.string());
    } catch (const toml::parse_error& e) {
        std::string msg(e.description());
        if (std::error_code ec; !std::filesystem::exists(path, ec)) msg = "no such file";
        bad(path, msg + " (line " + std::to_string(e.source().begin.line) + ")");
    }
    LabManifest m;
    m.path = path;
    m.lab = root["lab"].value_or(std::string());
    m.title = root["title"].value_or(std::string());
    if (m.lab.empty()) bad(path, "missing `lab = \"name\"`");
    if (auto* files = root["student_files"].as_array()) {
        for (auto& f : *files) {
            auto s = f.value<std::string>();
            if (!s) bad(path, "student_files must be a list of strings");
            m.student_files.push_back(*s);
        }
    }
    if (m.student_files.empty()) bad(path, "student_files is missing or empty");

    CaseSpec defaults;
    auto g = toml::node_view<const toml::node>(root["grading"].node());
    read_tolerance(g, defaults.tolerance, path);
    defaults.timeout_s = number_or(g["timeout_s"], defaults.timeout_s, path, "timeout_s");
    defaults.memory_mb = number_or(g["memory_mb"], defaults.memory_mb, path, "memory_mb");

    std::set<std::string> seen;
    if (auto* cases = root["case"].as_array()) {
        for (auto& node : *cases) {
            auto* t = node.as_table();
            if (!t) bad(path, "[[case]] entries must be tables");
            auto c = toml::node_view<const toml::node>(*t);
            CaseSpec cs = defaults;
            cs.name = c["name"].value_or(std::string());
            cs.scene = c["scene"].value_or(std::string());
            if (cs.name.empty() || cs.scene.empty()) bad(path, "every [[case]] needs a name and a scene");
            if (!seen.insert(cs.name).second) bad(path, "case " + cs.name + " is declared twice");
            if (auto* size = c["size"].as_array()) {
                if (size->size() != 2 || !(*size)[0].is_integer() || !(*size)[1].is_integer())
                    bad(path, cs.name + ": size must be [width, height]");
                cs.width = static_cast<int>(*(*size)[0].value<int64_t>());
                cs.height = static_cast<int>(*(*size)[1].value<int64_t>());
                if (cs.width < 1 || cs.height < 1 || cs.width > 16384 || cs.height > 16384)
                    bad(path, cs.name + ": size out of range");
            }
            if (auto* params = c["params"].as_table()) {
                for (auto& [k, v] : *params) {
                    std::string value;
                    if (auto s = v.value_exact<std::string>()) value = *s;
                    else if (auto i = v.value_exact<int64_t>()) value = std::to_string(*i);
                    else if (auto d = v.value_exact<double>()) value = shortest(*d);
                    else if (auto b = v.value_exact<bool>()) value = *b ? "true" : "false";
                    else bad(path, cs.name + ": param " + std::string(k.str()) + " must be a string, number or boolean");
                    cs.params[std::string(k.str())] = value;
                }
            }
            cs.points = number_or(c["points"], 1.0, path, cs.name + ".points");
            cs.stress = c["stress"].value_or(false);
            cs.hidden = c["hidden"].value_or(false);
            cs.partial = c["partial"].value_or(false);
            cs.description = c["description"].value_or(std::string());
            cs.format = c["format"].value_or(std::string("png"));
            cs.golden = c["golden"].value_or(true);
            if (cs.format != "png" && cs.format != "hdr" && cs.format != "pfm")
                bad(path, cs.name + ": format must be \"png\", \"hdr\" or \"pfm\"");
            for (auto [key, list] : {std::pair{"todo", &cs.todo}, std::pair{"needs", &cs.needs}})
                if (auto* names = c[key].as_array())
                    for (auto& n : *names) {
                        auto s = n.value<std::string>();
                        if (!s) bad(path, cs.name + ": " + key + " must be a list of stub names");
                        list->push_back(*s);
                    }
            read_tolerance(c, cs.tolerance, path);
            cs.timeout_s = number_or(c["timeout_s"], cs.timeout_s, path, cs.name + ".timeout_s");
            cs.memory_mb = number_or(c["memory_mb"], cs.memory_mb, path, cs.name + ".memory_mb");
            m.cases.push_back(std::move(cs));
        }
    }
    return m;
}

bool case_matches(const std::string& name, const std::string& pattern) {
    if (pattern.empty() || pattern == name) return true;
    if (pattern.find_first_of("*?[") == std::string::npos)
        return name.size() > pattern.size() && name.compare(0, pattern.size(), pattern) == 0 &&
               name[pattern.size()] == '.';
    // fnmatch(3) without FNM_PATHNAME or FNM_PERIOD: '*' spans dots too.
    return ::fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

}  // namespace gfx
