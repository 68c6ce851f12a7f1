#include <gfx/error.h>
#include <gfx/files.h>
#include <gfx/mesh.h>
#include <gfx/random.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

namespace gfx {
namespace fs = std::filesystem;

namespace {

// Procedural meshes stay well inside 32-bit indices and a few hundred MB.
constexpr std::size_t max_procedural_vertices = std::size_t{1} << 24;
constexpr const glm::vec3 fallback_normal{0.0f, 1.0f, 0.0f};

bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

template <class V>
bool all_finite(const std::vector<V>& values) {
    return std::all_of(values.begin(), values.end(), [](const V& v) { return finite(v); });
}

// A unit vector perpendicular to unit n, chosen by a fixed rule.
glm::dvec3 any_perpendicular(const glm::dvec3& n) {
    glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(n, axis));
}

glm::dvec3 normalize_or(const glm::dvec3& v, const glm::dvec3& fallback) {
    double len = glm::length(v);
    if (!(len > 0.0) || !std::isfinite(len)) return fallback;
    glm::dvec3 u = v / len;
    return std::isfinite(u.x) && std::isfinite(u.y) && std::isfinite(u.z) ? u : fallback;
}

// Twice the triangle's area along its normal, in double: float edges of
// huge coordinates would overflow in the cross product.
glm::dvec3 face_cross(const Mesh& m, std::size_t t) {
    glm::dvec3 p0(m.positions[m.indices[3 * t]]);
    glm::dvec3 p1(m.positions[m.indices[3 * t + 1]]);
    glm::dvec3 p2(m.positions[m.indices[3 * t + 2]]);
    glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) ? c : glm::dvec3(0.0);
}

// Two vectors as bits, for sorting equal ones together: a total order even
// with NaN (floats' < is not), and +0 and -0 alike (x + 0 turns -0 into +0).
std::array<std::uint32_t, 6> bit_key(const glm::vec3& a, const glm::vec3& b) {
    std::array<std::uint32_t, 6> k{};
    const float f[6] = {a.x + 0.0f, a.y + 0.0f, a.z + 0.0f, b.x + 0.0f, b.y + 0.0f, b.z + 0.0f};
    for (int i = 0; i < 6; ++i) k[i] = std::bit_cast<std::uint32_t>(f[i]);
    return k;
}

[[noreturn]] void bad_parameter(const std::string& function, const std::string& what) {
    throw InputError(function + ": " + what);
}

void check_size(const char* function, float size, const char* name = "size") {
    if (!(size > 0.0f) || !std::isfinite(size))
        bad_parameter(function, std::string(name) + " must be a positive number (got " +
                                    std::to_string(size) + ")");
}

void check_count(const char* function, const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi)
        bad_parameter(function, std::string(name) + " must be " + std::to_string(lo) + " to " +
                                    std::to_string(hi) + " (got " + std::to_string(value) + ")");
}

std::uint32_t to_index(std::size_t i) { return static_cast<std::uint32_t>(i); }

// A unit square's worth of quad: centre c, outward normal n, in-plane axes
// u and v with cross(u, v) = n, half side h. UVs (0,0) to (1,1) along u, v;
// the two triangles are counter-clockwise seen from the n side.
void add_quad(Mesh& m, const glm::vec3& c, const glm::vec3& n, const glm::vec3& u,
              const glm::vec3& v, float h) {
    const std::uint32_t base = to_index(m.positions.size());
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec2& k : corners) {
        m.positions.push_back(c + (2.0f * k.x - 1.0f) * h * u + (2.0f * k.y - 1.0f) * h * v);
        m.normals.push_back(n);
        m.uvs.push_back(k);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

}  // namespace

// ---- Mesh -------------------------------------------------------------------

void Mesh::append(const Mesh& other) {
    const bool was_empty = positions.empty() && indices.empty();
    const std::size_t triangles_before = triangle_count();
    const auto base = to_index(positions.size());
    auto merge = [&](auto& mine, const auto& theirs) {
        if (was_empty) {
            mine = theirs;
        } else if (!mine.empty() && !theirs.empty()) {
            mine.insert(mine.end(), theirs.begin(), theirs.end());
        } else {
            mine.clear();
        }
    };
    merge(normals, other.normals);
    merge(colors, other.colors);
    merge(uvs, other.uvs);
    merge(tangents, other.tangents);
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    for (std::uint32_t i : other.indices) indices.push_back(base + i);

    if (was_empty) {
        material_ids = other.material_ids;
        materials = other.materials;
    } else if (has_materials() && other.has_materials() &&
               material_ids.size() == triangles_before) {
        const auto shift = to_index(materials.size());
        materials.insert(materials.end(), other.materials.begin(), other.materials.end());
        for (std::uint32_t id : other.material_ids) material_ids.push_back(shift + id);
    } else {
        material_ids.clear();
        materials.clear();
    }
}

std::string mesh_problem(const Mesh& m) {
    const std::size_t n = m.positions.size();
    if (n > UINT32_MAX) return "more vertices than 32-bit indices can address";
    if (m.indices.size() % 3 != 0)
        return "index count " + std::to_string(m.indices.size()) + " is not a multiple of 3";
    auto check_attribute = [&](std::size_t size, const char* name) -> std::string {
        if (size != 0 && size != n)
            return std::string(name) + ": " + std::to_string(size) + " entries for " +
                   std::to_string(n) + " vertices";
        return {};
    };
    for (auto [size, name] :
         {std::pair{m.normals.size(), "normals"}, std::pair{m.colors.size(), "colors"},
          std::pair{m.uvs.size(), "uvs"}, std::pair{m.tangents.size(), "tangents"}}) {
        if (auto p = check_attribute(size, name); !p.empty()) return p;
    }
    for (std::size_t i = 0; i < m.indices.size(); ++i)
        if (m.indices[i] >= n)
            return "index " + std::to_string(m.indices[i]) + " (triangle " + std::to_string(i / 3) +
                   ") is out of range for " + std::to_string(n) + " vertices";
    if (!all_finite(m.positions)) return "a position is NaN or infinite";
    if (!all_finite(m.normals)) return "a normal is NaN or infinite";
    if (!all_finite(m.colors)) return "a colour is NaN or infinite";
    if (!all_finite(m.uvs)) return "a UV is NaN or infinite";
    if (!all_finite(m.tangents)) return "a tangent is NaN or infinite";
    if (!m.material_ids.empty()) {
        if (m.material_ids.size() != m.triangle_count())
            return "material_ids: " + std::to_string(m.material_ids.size()) + " entries for " +
                   std::to_string(m.triangle_count()) + " triangles";
        for (std::uint32_t id : m.material_ids)
            if (id >= m.materials.size())
                return "material id " + std::to_string(id) + " is out of range for " +
                       std::to_string(m.materials.size()) + " materials";
    }
    return {};
}

Bounds bounds(const Mesh& mesh) {
    Bounds b;
    b.min = glm::vec3(FLT_MAX);
    b.max = glm::vec3(-FLT_MAX);
    for (const glm::vec3& p : mesh.positions) {
        if (!finite(p)) continue;
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

double surface_area(const Mesh& mesh) {
    double sum = 0.0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
        sum += 0.5 * glm::length(face_cross(mesh, t));
    return sum;
}

// ---- OBJ loading ------------------------------------------------------------

namespace {

class ObjError {
  public:
    explicit ObjError(fs::path path) : path_(std::move(path)) {}
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(path_.string() + ": " + what);
    }
    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        throw InputError(path_.string() + ":" + std::to_string(line) + ": " + what);
    }

  private:
    fs::path path_;
};

std::string read_text_file(const fs::path& path, const ObjError& err, const char* kind) {
    std::error_code ec;
    if (!fs::exists(path, ec)) err.fail("no such file");
    if (fs::is_directory(path, ec)) err.fail(std::string("is a folder, not ") + kind);
    std::ifstream in(path, std::ios::binary);
    if (!in) err.fail("cannot be opened");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) err.fail("cannot be read");
    return ss.str();
}

// OBJ is text: a NUL byte or many control characters mean something else.
bool looks_like_text(const std::string& bytes) {
    std::size_t control = 0;
    for (unsigned char c : bytes) {
        if (c == 0) return false;
        if (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++control;
    }
    return control * 100 <= bytes.size();
}

std::vector<std::string_view> split_tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (j > i) out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

// A plain decimal number (the only kind tinyobjloader reads the same way),
// finite once stored as float.
bool parse_real(std::string_view token, float& out) {
    if (token.empty() || token.size() > 64) return false;
    for (char c : token)
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.' ||
              c == 'e' || c == 'E'))
            return false;
    std::string s(token);
    char* end = nullptr;
    double d = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return false;
    out = static_cast<float>(d);
    return std::isfinite(d) && std::isfinite(out);
}

struct ObjScan {
    std::size_t vertices = 0, texcoords = 0, normals = 0;
    bool all_vertices_colored = true;
    bool has_mtllib = false;
    std::set<std::string> used_materials;
    std::size_t faces = 0;
};

// Checks what tinyobjloader lets through silently (it reads "nan" as 0,
// clamps nothing and trusts every index), with the line number of the
// first problem.
ObjScan scan_obj(const std::string& text, const ObjError& err) {
    ObjScan scan;
    struct Corner {
        long long v, vt, vn;
        std::size_t line;
        std::size_t v_count, vt_count, vn_count;  // counts when the face was read
    };
    std::vector<Corner> corners;
    std::size_t line_no = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t eol = text.find('\n', pos);
        if (eol == std::string::npos) eol = text.size();
        std::string_view line(text.data() + pos, eol - pos);
        pos = eol + 1;
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        std::vector<std::string_view> tok = split_tokens(line);
        if (tok.empty() || tok[0][0] == '#') continue;
        const std::string_view key = tok[0];
        if (key == "mtllib") scan.has_mtllib = true;
        if (key == "usemtl" && tok.size() >= 2) scan.used_materials.insert(std::string(tok[1]));
        if (key != "v" && key != "vt" && key != "vn" && key != "f") continue;
        // Trailing comments on data lines.
        for (std::size_t i = 1; i < tok.size(); ++i)
            if (tok[i][0] == '#') {
                tok.resize(i);
                break;
            }
        const std::size_t count = tok.size() - 1;
        if (key == "f") {
            if (count < 3)
                err.fail(line_no, "face with " + std::to_string(count) +
                                      " corners (at least 3 needed; truncated file?)");
            for (std::size_t i = 1; i < tok.size(); ++i) {
                std::string_view c = tok[i];
                long long idx[3] = {0, 0, 0};
                int part = 0;
                std::size_t start = 0;
                for (std::size_t k = 0; k <= c.size(); ++k) {
                    if (k < c.size() && c[k] != '/') continue;
                    if (part > 2)
                        err.fail(line_no,
                                 "face corner '" + std::string(c) + "' has more than 3 parts");
                    std::string_view num = c.substr(start, k - start);
                    if (!num.empty()) {
                        std::string s(num);
                        char* end = nullptr;
                        errno = 0;
                        long long value = std::strtoll(s.c_str(), &end, 10);
                        if (end != s.c_str() + s.size())
                            err.fail(line_no,
                                     "face corner '" + std::string(c) + "' is not a number");
                        if (errno == ERANGE || value == 0 || value > INT32_MAX ||
                            value < -INT32_MAX)
                            err.fail(line_no, "face index " + s + " is out of range");
                        idx[part] = value;
                    } else if (part == 0) {
                        err.fail(line_no,
                                 "face corner '" + std::string(c) + "' has no vertex index");
                    }
                    ++part;
                    start = k + 1;
                }
                corners.push_back(
                    {idx[0], idx[1], idx[2], line_no, scan.vertices, scan.texcoords, scan.normals});
            }
            ++scan.faces;
            continue;
        }
        std::array<float, 7> values{};
        if (count > values.size())
            err.fail(line_no,
                     "'" + std::string(key) + "' line has " + std::to_string(count) + " numbers");
        for (std::size_t i = 0; i < count; ++i)
            if (!parse_real(tok[i + 1], values[i]))
                err.fail(line_no, "'" + std::string(tok[i + 1]) +
                                      "' is not a finite number (NaN, Inf or garbage)");
        if (key == "v") {
            if (count != 3 && count != 4 && count != 6)
                err.fail(line_no, "vertex with " + std::to_string(count) +
                                      " numbers (expected x y z [w] or x y z r g b; truncated?)");
            if (count != 6) scan.all_vertices_colored = false;
            ++scan.vertices;
        } else if (key == "vt") {
            if (count < 1 || count > 3)
                err.fail(line_no, "texture coordinate with " + std::to_string(count) + " numbers");
            ++scan.texcoords;
        } else {
            if (count != 3)
                err.fail(line_no, "normal with " + std::to_string(count) +
                                      " numbers (expected 3; truncated?)");
            ++scan.normals;
        }
    }
    // Positive indices may point forward (to vertices defined later), so
    // they are checked against the totals; negative ones count back from
    // the vertices read so far, as tinyobjloader resolves them.
    auto check = [&](long long idx, std::size_t so_far, std::size_t total, const char* what,
                     std::size_t line) {
        if (idx == 0) return;
        long long resolved = idx > 0 ? idx : static_cast<long long>(so_far) + idx + 1;
        if (resolved < 1 || resolved > static_cast<long long>(total))
            err.fail(line, std::string(what) + " index " + std::to_string(idx) +
                               " is out of range (" + std::to_string(total) + " defined)");
    };
    for (const Corner& c : corners) {
        check(c.v, c.v_count, scan.vertices, "vertex", c.line);
        check(c.vt, c.vt_count, scan.texcoords, "texture coordinate", c.line);
        check(c.vn, c.vn_count, scan.normals, "normal", c.line);
    }
    return scan;
}

// Reads .mtl files beside the OBJ, remembering the ones it could not find.
class MtlReader : public tinyobj::MaterialReader {
  public:
    explicit MtlReader(fs::path folder) : folder_(std::move(folder)) {}
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn,
                    std::string* err) override {
        fs::path p = folder_ / name;
        std::error_code ec;
        std::ifstream in;
        if (!fs::is_directory(p, ec)) in.open(p, std::ios::binary);
        if (!in) {
            missing_.push_back(p);
            return false;
        }
        tinyobj::LoadMtl(names, materials, &in, warn, err);
        return true;
    }
    const std::vector<fs::path>& missing() const { return missing_; }

  private:
    fs::path folder_;
    std::vector<fs::path> missing_;
};

glm::vec3 finite_or_zero(const float* v) {
    glm::vec3 c(v[0], v[1], v[2]);
    return finite(c) ? c : glm::vec3(0.0f);
}

}  // namespace

Mesh load_obj(const fs::path& path) {
    const ObjError err(path);
    std::string text = read_text_file(path, err, "an OBJ file");
    if (!looks_like_text(text)) err.fail("not an OBJ file (binary data)");
    const ObjScan scan = scan_obj(text, err);
    if (scan.faces == 0) err.fail("no faces (an empty mesh, or not an OBJ file)");

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> obj_materials;
    std::string warn, error;
    std::istringstream stream(text);
    const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    MtlReader mtl_reader(folder);
    // Not triangulated by tinyobjloader: its ear clipping reads positions
    // before anything checks the indices. Polygons are fanned below.
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &obj_materials, &warn, &error, &stream,
                               &mtl_reader, /*triangulate=*/false,
                               /*default_vcols_fallback=*/false);
    if (!ok) err.fail("not a valid OBJ file (" + error + ")");
    if (!mtl_reader.missing().empty())
        err.fail("material library " + mtl_reader.missing().front().string() + " not found");
    if (scan.has_mtllib) {
        std::set<std::string> defined;
        for (const auto& m : obj_materials) defined.insert(m.name);
        for (const std::string& name : scan.used_materials)
            if (!defined.count(name))
                err.fail("usemtl '" + name + "' names no material of its .mtl files");
    }

    const std::size_t nv = attrib.vertices.size() / 3;
    const std::size_t nvt = attrib.texcoords.size() / 2;
    const std::size_t nvn = attrib.normals.size() / 3;
    if (nv != scan.vertices) err.fail("vertex count disagrees with the parser (malformed file)");

    // An attribute is kept only if every corner of every face has it.
    bool all_uv = nvt > 0, all_normal = nvn > 0, any_material = false;
    std::size_t corner_total = 0;
    for (const auto& shape : shapes) {
        for (const auto& idx : shape.mesh.indices) {
            if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= nv)
                err.fail("vertex index out of range");
            if (idx.texcoord_index < 0 || static_cast<std::size_t>(idx.texcoord_index) >= nvt)
                all_uv = false;
            if (idx.normal_index < 0 || static_cast<std::size_t>(idx.normal_index) >= nvn)
                all_normal = false;
        }
        corner_total += shape.mesh.indices.size();
        for (int id : shape.mesh.material_ids) any_material = any_material || id >= 0;
    }
    const bool colored =
        scan.all_vertices_colored && attrib.colors.size() == attrib.vertices.size();
    if (corner_total > UINT32_MAX) err.fail("too many face corners for 32-bit indices");

    Mesh mesh;
    struct KeyHash {
        std::size_t operator()(const std::array<int, 3>& k) const {
            std::uint64_t h = static_cast<std::uint32_t>(k[0]);
            h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(k[1]);
            h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(k[2]);
            return static_cast<std::size_t>(h ^ (h >> 29));
        }
    };
    std::unordered_map<std::array<int, 3>, std::uint32_t, KeyHash> corner_vertex;
    auto vertex_of = [&](const tinyobj::index_t& idx) {
        std::array<int, 3> key{idx.vertex_index, all_uv ? idx.texcoord_index : -1,
                               all_normal ? idx.normal_index : -1};
        auto [it, inserted] = corner_vertex.try_emplace(key, to_index(mesh.positions.size()));
        if (inserted) {
            const auto v = static_cast<std::size_t>(idx.vertex_index);
            mesh.positions.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                                        attrib.vertices[3 * v + 2]);
            if (colored)
                mesh.colors.emplace_back(attrib.colors[3 * v], attrib.colors[3 * v + 1],
                                         attrib.colors[3 * v + 2], 1.0f);
            if (all_uv) {
                const auto t = static_cast<std::size_t>(idx.texcoord_index);
                mesh.uvs.emplace_back(attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1]);
            }
            if (all_normal) {
                const auto n = static_cast<std::size_t>(idx.normal_index);
                glm::dvec3 normal(attrib.normals[3 * n], attrib.normals[3 * n + 1],
                                  attrib.normals[3 * n + 2]);
                // Files often store unnormalised or zero normals.
                mesh.normals.emplace_back(normalize_or(normal, glm::dvec3(fallback_normal)));
            }
        }
        return it->second;
    };

    std::uint32_t default_material = UINT32_MAX;
    for (const auto& shape : shapes) {
        std::size_t offset = 0;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            const std::size_t corners = shape.mesh.num_face_vertices[f];
            if (corners < 3 || offset + corners > shape.mesh.indices.size()) {
                offset += corners;
                continue;  // the scan already refused faces of fewer corners
            }
            std::uint32_t material = UINT32_MAX;
            if (any_material) {
                int id = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
                if (id >= 0 && static_cast<std::size_t>(id) < obj_materials.size()) {
                    material = static_cast<std::uint32_t>(id);
                } else {
                    if (default_material == UINT32_MAX)
                        default_material = to_index(obj_materials.size());
                    material = default_material;
                }
            }
            const std::uint32_t first = vertex_of(shape.mesh.indices[offset]);
            for (std::size_t k = 1; k + 1 < corners; ++k) {
                mesh.indices.push_back(first);
                mesh.indices.push_back(vertex_of(shape.mesh.indices[offset + k]));
                mesh.indices.push_back(vertex_of(shape.mesh.indices[offset + k + 1]));
                if (any_material) mesh.material_ids.push_back(material);
            }
            offset += corners;
        }
    }
    if (mesh.empty()) err.fail("no triangles");

    if (any_material) {
        for (const auto& m : obj_materials) {
            Material out;
            out.name = m.name;
            out.ambient = finite_or_zero(m.ambient);
            out.diffuse = finite_or_zero(m.diffuse);
            out.specular = finite_or_zero(m.specular);
            out.shininess = std::isfinite(m.shininess) ? m.shininess : 0.0f;
            if (!m.diffuse_texname.empty()) {
                std::string name = m.diffuse_texname;
                std::replace(name.begin(), name.end(), '\\', '/');  // Windows exporters
                out.diffuse_texture = (folder / name).lexically_normal();
            }
            mesh.materials.push_back(std::move(out));
        }
        if (default_material != UINT32_MAX) {
            Material d;
            d.name = "default";
            mesh.materials.push_back(d);
        }
    }
    if (std::string p = mesh_problem(mesh); !p.empty()) err.fail(p);
    return mesh;
}

void save_obj(const fs::path& path, const Mesh& mesh, int digits) {
    const ObjError err(path);
    if (std::string p = mesh_problem(mesh); !p.empty()) err.fail("cannot save: " + p);
    digits = std::clamp(digits, 1, 9);
    const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    auto name_of = [](std::string s) {
        // OBJ names end at whitespace.
        for (char& c : s)
            if (std::isspace(static_cast<unsigned char>(c))) c = '_';
        return s.empty() ? std::string("unnamed") : s;
    };
    fs::path mtl_path = path;
    mtl_path.replace_extension(".mtl");
    auto number = [&](std::ostream& out, float v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %.*g", digits, static_cast<double>(v));
        out << buf;
    };
    if (mesh.has_materials()) {
        write_atomically(mtl_path, [&](const fs::path& tmp) {
            std::ofstream out(tmp, std::ios::binary);
            out << "# written by gfx::save_obj\n";
            for (const Material& m : mesh.materials) {
                out << "\nnewmtl " << name_of(m.name) << "\nKa";
                for (int c = 0; c < 3; ++c) number(out, m.ambient[c]);
                out << "\nKd";
                for (int c = 0; c < 3; ++c) number(out, m.diffuse[c]);
                out << "\nKs";
                for (int c = 0; c < 3; ++c) number(out, m.specular[c]);
                out << "\nNs";
                number(out, m.shininess);
                out << "\n";
                if (!m.diffuse_texture.empty())
                    out << "map_Kd "
                        << m.diffuse_texture.lexically_proximate(folder).generic_string() << "\n";
            }
            out.close();
            if (!out) err.fail("cannot write " + mtl_path.string());
        });
    }
    write_atomically(path, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << "# written by gfx::save_obj: " << mesh.vertex_count() << " vertices, "
            << mesh.triangle_count() << " triangles\n";
        if (mesh.has_materials()) out << "mtllib " << mtl_path.filename().string() << "\n";
        for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
            out << "v";
            for (int c = 0; c < 3; ++c) number(out, mesh.positions[v][c]);
            if (mesh.has_colors())
                for (int c = 0; c < 3; ++c) number(out, mesh.colors[v][c]);
            out << "\n";
        }
        for (const glm::vec2& uv : mesh.uvs) {
            out << "vt";
            number(out, uv.x);
            number(out, uv.y);
            out << "\n";
        }
        for (const glm::vec3& n : mesh.normals) {
            out << "vn";
            for (int c = 0; c < 3; ++c) number(out, n[c]);
            out << "\n";
        }
        std::uint32_t current = UINT32_MAX;
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            if (mesh.has_materials() && mesh.material_ids[t] != current) {
                current = mesh.material_ids[t];
                out << "usemtl " << name_of(mesh.materials[current].name) << "\n";
            }
            out << "f";
            for (int k = 0; k < 3; ++k) {
                const std::uint64_t i = std::uint64_t{mesh.indices[3 * t + k]} + 1;  // 1-based
                out << ' ' << i;
                if (mesh.has_uvs() || mesh.has_normals()) out << '/';
                if (mesh.has_uvs()) out << i;
                if (mesh.has_normals()) out << '/' << i;
            }
            out << "\n";
        }
        out.close();
        if (!out) err.fail("cannot be written");
    });
}

// ---- Procedural shapes ------------------------------------------------------

Mesh make_uv_sphere(float radius, int slices, int stacks) {
    check_size("make_uv_sphere", radius, "radius");
    check_count("make_uv_sphere", "slices", slices, 3, 4096);
    check_count("make_uv_sphere", "stacks", stacks, 2, 4096);
    const auto columns = static_cast<std::size_t>(slices) + 1;  // the seam column repeats
    if (columns * (static_cast<std::size_t>(stacks) + 1) > max_procedural_vertices)
        bad_parameter("make_uv_sphere", "slices x stacks is too large");
    Mesh m;
    const double pi = std::numbers::pi;
    for (int i = 0; i <= stacks; ++i) {
        // theta from the north pole (+y); exact poles, so the seam welds.
        const double theta = pi * i / stacks;
        const double st = (i == 0 || i == stacks) ? 0.0 : std::sin(theta);
        const double ct = i == 0 ? 1.0 : i == stacks ? -1.0 : std::cos(theta);
        for (int j = 0; j <= slices; ++j) {
            // phi from +z towards +x, so that +u, +v and the outward normal
            // form a right-handed frame and the triangles below are CCW.
            const double phi = 2.0 * pi * (j == slices ? 0 : j) / slices;
            const glm::dvec3 n(st * std::sin(phi), ct, st * std::cos(phi));
            m.normals.emplace_back(n);
            m.positions.emplace_back(static_cast<double>(radius) * n);
            m.uvs.emplace_back(static_cast<float>(j) / static_cast<float>(slices),
                               1.0f - static_cast<float>(i) / static_cast<float>(stacks));
        }
    }
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const auto a = to_index(i * columns + j);        // top left in UV
            const auto b = to_index((i + 1) * columns + j);  // bottom left
            const auto c = to_index((i + 1) * columns + j + 1);
            const auto d = to_index(i * columns + j + 1);
            // At the poles one triangle of the quad collapses to the point.
            if (i != stacks - 1) m.indices.insert(m.indices.end(), {a, b, c});
            if (i != 0) m.indices.insert(m.indices.end(), {a, c, d});
        }
    }
    return m;
}

Mesh make_icosphere(float radius, int subdivisions) {
    check_size("make_icosphere", radius, "radius");
    check_count("make_icosphere", "subdivisions", subdivisions, 0, 8);
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                 {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                 {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (auto& v : p) v = glm::normalize(v);
    std::vector<std::array<std::uint32_t, 3>> faces = {
        {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
        auto mid = [&](std::uint32_t a, std::uint32_t b) {
            auto key = std::minmax(a, b);
            auto [it, inserted] = midpoint.try_emplace({key.first, key.second}, to_index(p.size()));
            if (inserted) p.push_back(glm::normalize(p[a] + p[b]));
            return it->second;
        };
        std::vector<std::array<std::uint32_t, 3>> next;
        next.reserve(faces.size() * 4);
        for (const auto& f : faces) {
            const std::uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
            // The four children keep the parent's winding.
            next.push_back({f[0], ab, ca});
            next.push_back({f[1], bc, ab});
            next.push_back({f[2], ca, bc});
            next.push_back({ab, bc, ca});
        }
        faces = std::move(next);
    }
    Mesh m;
    for (const auto& v : p) {
        m.normals.emplace_back(v);
        m.positions.emplace_back(static_cast<double>(radius) * v);
    }
    for (const auto& f : faces) {
        // Outward winding, whatever the table above says.
        glm::dvec3 c = glm::cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]);
        if (glm::dot(c, p[f[0]] + p[f[1]] + p[f[2]]) >= 0.0)
            m.indices.insert(m.indices.end(), {f[0], f[1], f[2]});
        else
            m.indices.insert(m.indices.end(), {f[0], f[2], f[1]});
    }
    return m;
}

Mesh make_torus(float major, float minor, int rings, int sides) {
    check_size("make_torus", major, "major radius");
    check_size("make_torus", minor, "minor radius");
    if (!(minor < major)) bad_parameter("make_torus", "the minor radius must be below the major");
    check_count("make_torus", "rings", rings, 3, 4096);
    check_count("make_torus", "sides", sides, 3, 4096);
    const auto columns = static_cast<std::size_t>(sides) + 1;
    if (columns * (static_cast<std::size_t>(rings) + 1) > max_procedural_vertices)
        bad_parameter("make_torus", "rings x sides is too large");
    Mesh m;
    const double pi = std::numbers::pi;
    for (int i = 0; i <= rings; ++i) {
        // theta about +y from +z towards +x, phi around the tube from the
        // outer equator upwards: dP/dtheta x dP/dphi points outward.
        const double theta = 2.0 * pi * (i == rings ? 0 : i) / rings;
        for (int j = 0; j <= sides; ++j) {
            const double phi = 2.0 * pi * (j == sides ? 0 : j) / sides;
            const glm::dvec3 n(std::cos(phi) * std::sin(theta), std::sin(phi),
                               std::cos(phi) * std::cos(theta));
            const glm::dvec3 centre(major * std::sin(theta), 0.0, major * std::cos(theta));
            m.positions.emplace_back(centre + static_cast<double>(minor) * n);
            m.normals.emplace_back(n);
            m.uvs.emplace_back(static_cast<float>(i) / static_cast<float>(rings),
                               static_cast<float>(j) / static_cast<float>(sides));
        }
    }
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < sides; ++j) {
            const auto a = to_index(i * columns + j), b = to_index((i + 1) * columns + j);
            const auto c = b + 1, d = a + 1;
            m.indices.insert(m.indices.end(), {a, b, c, a, c, d});  // CCW in (u, v)
        }
    }
    return m;
}

Mesh make_cube(float size, const std::array<glm::vec4, 6>& face_colors) {
    Mesh m = make_cube(size);
    for (int f = 0; f < 6; ++f)
        for (int k = 0; k < 4; ++k) m.colors.push_back(face_colors[static_cast<std::size_t>(f)]);
    return m;
}

Mesh make_cube(float size) {
    check_size("make_cube", size);
    const float h = 0.5f * size;
    // (normal, u, v) per face in CubeFace order, with cross(u, v) = normal.
    const glm::vec3 frames[6][3] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // front
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // right
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // top
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // back
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // left
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // bottom
    };
    Mesh m;
    for (int f = 0; f < 6; ++f) {
        add_quad(m, frames[f][0] * h, frames[f][0], frames[f][1], frames[f][2], h);
    }
    return m;
}

Mesh make_plane(float size) {
    check_size("make_plane", size);
    Mesh m;
    add_quad(m, glm::vec3(0.0f), {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, 0.5f * size);
    return m;
}

Mesh make_grid(int nx, int nz, float size) {
    check_size("make_grid", size);
    check_count("make_grid", "nx", nx, 1, 4096);
    check_count("make_grid", "nz", nz, 1, 4096);
    const auto row = static_cast<std::size_t>(nx) + 1;
    if (row * (static_cast<std::size_t>(nz) + 1) > max_procedural_vertices)
        bad_parameter("make_grid", "nx x nz is too large");
    Mesh m;
    for (int iz = 0; iz <= nz; ++iz) {
        for (int ix = 0; ix <= nx; ++ix) {
            const float fx = static_cast<float>(ix) / static_cast<float>(nx);
            const float fz = static_cast<float>(iz) / static_cast<float>(nz);
            m.positions.emplace_back(size * (fx - 0.5f), 0.0f, size * (fz - 0.5f));
            m.normals.push_back(fallback_normal);
            m.uvs.emplace_back(fx, 1.0f - fz);
        }
    }
    for (int iz = 0; iz < nz; ++iz) {
        for (int ix = 0; ix < nx; ++ix) {
            const auto a = to_index(iz * row + ix), b = a + 1;
            const auto d = to_index((iz + 1) * row + ix), c = d + 1;
            // +z is towards the viewer looking down -y, so (a, d, c) turns
            // counter-clockwise seen from above.
            m.indices.insert(m.indices.end(), {a, d, c, a, c, b});
        }
    }
    return m;
}

// ---- Maze -------------------------------------------------------------------

bool MazeLayout::wall(int bx, int bz) const {
    if (bx < 0 || bz < 0 || bx >= blocks_x() || bz >= blocks_z()) return true;
    return walls[static_cast<std::size_t>(bz) * static_cast<std::size_t>(blocks_x()) +
                 static_cast<std::size_t>(bx)];
}

glm::vec3 MazeLayout::cell_center(int cx, int cz) const {
    const float x0 = -0.5f * static_cast<float>(blocks_x());
    const float z0 = -0.5f * static_cast<float>(blocks_z());
    return {x0 + static_cast<float>(2 * cx + 1) + 0.5f, 0.0f,
            z0 + static_cast<float>(2 * cz + 1) + 0.5f};
}

MazeLayout make_maze_layout(int width, int height, std::uint64_t seed) {
    check_count("make_maze", "width", width, 1, 256);
    check_count("make_maze", "height", height, 1, 256);
    MazeLayout maze;
    maze.width = width;
    maze.height = height;
    const auto bx = static_cast<std::size_t>(maze.blocks_x());
    maze.walls.assign(bx * static_cast<std::size_t>(maze.blocks_z()), true);
    auto open = [&](int x, int z) {
        maze.walls[static_cast<std::size_t>(z) * bx + static_cast<std::size_t>(x)] = false;
    };
    std::vector<bool> visited(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    auto cell = [&](int cx, int cz) {
        return static_cast<std::size_t>(cz) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(cx);
    };
    // Iterative depth-first search (recursive backtracker): from each cell,
    // a random unvisited neighbour in a fixed order, so Pcg32 alone decides.
    Pcg32 rng(seed);
    std::vector<std::pair<int, int>> stack = {{0, 0}};
    visited[0] = true;
    open(1, 1);
    const int dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    while (!stack.empty()) {
        auto [cx, cz] = stack.back();
        int choices[4];
        std::uint32_t n = 0;
        for (int d = 0; d < 4; ++d) {
            const int nx = cx + dirs[d][0], nz = cz + dirs[d][1];
            if (nx >= 0 && nz >= 0 && nx < width && nz < height && !visited[cell(nx, nz)])
                choices[n++] = d;
        }
        if (n == 0) {
            stack.pop_back();
            continue;
        }
        const int d = choices[rng.below(n)];
        const int nx = cx + dirs[d][0], nz = cz + dirs[d][1];
        visited[cell(nx, nz)] = true;
        open(2 * cx + 1 + dirs[d][0], 2 * cz + 1 + dirs[d][1]);  // the wall between
        open(2 * nx + 1, 2 * nz + 1);
        stack.emplace_back(nx, nz);
    }
    return maze;
}

Mesh make_maze(int width, int height, std::uint64_t seed) {
    return make_maze(make_maze_layout(width, height, seed));
}

Mesh make_maze(const MazeLayout& maze) {
    if (maze.width < 1 || maze.height < 1 ||
        maze.walls.size() !=
            static_cast<std::size_t>(maze.blocks_x()) * static_cast<std::size_t>(maze.blocks_z()))
        bad_parameter("make_maze", "the layout's walls do not match its size");
    Mesh m;
    std::vector<std::uint32_t> ids;
    const float x0 = -0.5f * static_cast<float>(maze.blocks_x());
    const float z0 = -0.5f * static_cast<float>(maze.blocks_z());
    auto inside = [&](int bx, int bz) {
        return bx >= 0 && bz >= 0 && bx < maze.blocks_x() && bz < maze.blocks_z();
    };
    auto quad = [&](const glm::vec3& c, const glm::vec3& n, const glm::vec3& u, const glm::vec3& v,
                    std::uint32_t material) {
        add_quad(m, c, n, u, v, 0.5f);
        ids.insert(ids.end(), {material, material});
    };
    // Side faces: (offset to the neighbour block, normal, u, v).
    struct Side {
        int dx, dz;
        glm::vec3 n, u;
    };
    const Side sides[4] = {{1, 0, {1, 0, 0}, {0, 0, -1}},
                           {-1, 0, {-1, 0, 0}, {0, 0, 1}},
                           {0, 1, {0, 0, 1}, {1, 0, 0}},
                           {0, -1, {0, 0, -1}, {-1, 0, 0}}};
    const glm::vec3 up(0, 1, 0);
    for (int bz = 0; bz < maze.blocks_z(); ++bz) {
        for (int bx = 0; bx < maze.blocks_x(); ++bx) {
            const glm::vec3 c(x0 + static_cast<float>(bx) + 0.5f, 0.5f,
                              z0 + static_cast<float>(bz) + 0.5f);
            if (!maze.wall(bx, bz)) {
                quad({c.x, 0.0f, c.z}, up, {1, 0, 0}, {0, 0, -1}, 0);
                continue;
            }
            quad(c + 0.5f * up, up, {1, 0, 0}, {0, 0, -1}, 1);
            for (const Side& s : sides) {
                // Outer faces of the border stay, for views from outside.
                const int nx = bx + s.dx, nz = bz + s.dz;
                if (inside(nx, nz) && maze.wall(nx, nz)) continue;
                quad(c + 0.5f * s.n, s.n, s.u, up, 1);
            }
        }
    }
    m.material_ids = std::move(ids);
    Material floor;
    floor.name = "floor";
    floor.diffuse = {0.55f, 0.55f, 0.55f};
    Material wall;
    wall.name = "wall";
    wall.diffuse = {0.75f, 0.62f, 0.45f};
    m.materials = {floor, wall};
    return m;
}

// ---- Normals and tangents ---------------------------------------------------

void compute_smooth_normals(Mesh& mesh, bool weld_by_position) {
    const std::size_t n = mesh.positions.size();
    // group[v]: the accumulator vertex v shares (itself, or the first vertex
    // at the same position).
    std::vector<std::uint32_t> group(n);
    for (std::size_t i = 0; i < n; ++i) group[i] = to_index(i);
    if (weld_by_position) {
        std::vector<std::uint32_t> order(group);
        auto key = [&](std::uint32_t i) { return bit_key(mesh.positions[i], glm::vec3(0.0f)); };
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
            auto ka = key(a), kb = key(b);
            return ka != kb ? ka < kb : a < b;
        });
        for (std::size_t k = 1; k < order.size(); ++k)
            if (key(order[k]) == key(order[k - 1])) group[order[k]] = group[order[k - 1]];
    }
    std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        bool in_range = true;
        for (int k = 0; k < 3; ++k) in_range = in_range && mesh.indices[3 * t + k] < n;
        if (!in_range) continue;
        // |cross| is twice the area: larger faces weigh more, degenerate ones
        // add exactly nothing.
        const glm::dvec3 c = face_cross(mesh, t);
        for (int k = 0; k < 3; ++k) sum[group[mesh.indices[3 * t + k]]] += c;
    }
    mesh.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        mesh.normals[i] = glm::vec3(normalize_or(sum[group[i]], glm::dvec3(fallback_normal)));
}

void make_faceted(Mesh& mesh) {
    Mesh out;
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        bool in_range = true;
        for (int k = 0; k < 3; ++k) in_range = in_range && mesh.indices[3 * t + k] < n;
        if (!in_range) continue;
        const glm::vec3 normal(normalize_or(face_cross(mesh, t), glm::dvec3(fallback_normal)));
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[3 * t + k];
            out.indices.push_back(to_index(out.positions.size()));
            out.positions.push_back(mesh.positions[v]);
            out.normals.push_back(normal);
            if (mesh.has_colors()) out.colors.push_back(mesh.colors[v]);
            if (mesh.has_uvs()) out.uvs.push_back(mesh.uvs[v]);
        }
        if (mesh.has_materials()) out.material_ids.push_back(mesh.material_ids[t]);
    }
    out.materials = std::move(mesh.materials);
    if (!out.has_materials()) out.materials.clear();
    mesh = std::move(out);
}

void compute_tangents(Mesh& mesh) {
    if (!mesh.has_uvs()) throw std::logic_error("compute_tangents: the mesh has no UVs");
    if (!mesh.has_normals()) compute_smooth_normals(mesh);
    const std::size_t n = mesh.positions.size();
    std::vector<glm::dvec3> tan_sum(n, glm::dvec3(0.0)), bitan_sum(n, glm::dvec3(0.0));
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        std::uint32_t i[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1],
                              mesh.indices[3 * t + 2]};
        if (i[0] >= n || i[1] >= n || i[2] >= n) continue;
        const glm::dvec3 e1 = glm::dvec3(mesh.positions[i[1]]) - glm::dvec3(mesh.positions[i[0]]);
        const glm::dvec3 e2 = glm::dvec3(mesh.positions[i[2]]) - glm::dvec3(mesh.positions[i[0]]);
        const glm::dvec2 d1 = glm::dvec2(mesh.uvs[i[1]]) - glm::dvec2(mesh.uvs[i[0]]);
        const glm::dvec2 d2 = glm::dvec2(mesh.uvs[i[2]]) - glm::dvec2(mesh.uvs[i[0]]);
        // dP/du and dP/dv from e = du T + dv B (Lengyel 2001).
        const double det = d1.x * d2.y - d2.x * d1.y;
        const double scale = (std::abs(d1.x) + std::abs(d2.x)) * (std::abs(d1.y) + std::abs(d2.y));
        if (!(std::abs(det) > 1e-12 * scale) || !std::isfinite(det)) continue;  // UVs collapsed
        const glm::dvec3 tangent = (e1 * d2.y - e2 * d1.y) / det;
        const glm::dvec3 bitangent = (e2 * d1.x - e1 * d2.x) / det;
        // Each triangle's unit directions, weighted by its area, so that a
        // sliver with stretched UVs does not dominate.
        const double weight = glm::length(glm::cross(e1, e2));
        const glm::dvec3 tu = normalize_or(tangent, glm::dvec3(0.0));
        const glm::dvec3 bu = normalize_or(bitangent, glm::dvec3(0.0));
        if (!(weight > 0.0) || !std::isfinite(weight)) continue;
        for (std::uint32_t v : i) {
            tan_sum[v] += weight * tu;
            bitan_sum[v] += weight * bu;
        }
    }
    // UV seams split vertices (the sphere's u jumps from 1 to 0) though the
    // surface's tangent runs on across them: copies with the same position
    // and normal share their sums when their tangents agree (within 90
    // degrees, same handedness), so a seam is no crease. Mirrored copies
    // and hard edges (other normals) stay apart.
    std::vector<std::uint32_t> order(n);
    for (std::size_t v = 0; v < n; ++v) order[v] = to_index(v);
    auto key = [&](std::uint32_t v) { return bit_key(mesh.positions[v], mesh.normals[v]); };
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        auto ka = key(a), kb = key(b);
        return ka != kb ? ka < kb : a < b;
    });
    auto handed = [&](std::size_t v) {
        return glm::dot(glm::cross(glm::dvec3(mesh.normals[v]), tan_sum[v]), bitan_sum[v]) < 0.0;
    };
    std::vector<glm::dvec3> tan_shared = tan_sum, bitan_shared = bitan_sum;
    for (std::size_t lo = 0; lo < n;) {
        std::size_t hi = lo + 1;
        while (hi < n && key(order[hi]) == key(order[lo])) ++hi;
        for (std::size_t i = lo; i < hi && hi - lo > 1; ++i) {
            const std::uint32_t v = order[i];
            glm::dvec3 t(0.0), b(0.0);
            for (std::size_t j = lo; j < hi; ++j) {
                const std::uint32_t u = order[j];
                if (u != v && (glm::dot(tan_sum[u], tan_sum[v]) <= 0.0 || handed(u) != handed(v)))
                    continue;
                t += tan_sum[u];
                b += bitan_sum[u];
            }
            tan_shared[v] = t;
            bitan_shared[v] = b;
        }
        lo = hi;
    }
    tan_sum = std::move(tan_shared);
    bitan_sum = std::move(bitan_shared);

    mesh.tangents.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const glm::dvec3 nrm =
            normalize_or(glm::dvec3(mesh.normals[v]), glm::dvec3(fallback_normal));
        // Gram-Schmidt: keep the part of the tangent that lies in the surface.
        glm::dvec3 t = tan_sum[v] - nrm * glm::dot(nrm, tan_sum[v]);
        const double len = glm::length(t);
        const double ref = glm::length(tan_sum[v]);
        t = (len > 1e-9 * ref && len > 0.0) ? t / len : any_perpendicular(nrm);
        if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z))
            t = any_perpendicular(nrm);
        const double w = glm::dot(glm::cross(nrm, t), bitan_sum[v]) < 0.0 ? -1.0 : 1.0;
        mesh.tangents[v] = glm::vec4(glm::vec3(t), static_cast<float>(w));
    }
}

void transform(Mesh& mesh, const glm::mat4& m) {
    const glm::mat3 linear(m);
    const glm::vec3 offset(m[3]);
    const float det = glm::determinant(linear);
    // The cofactor matrix is det * inverse-transpose: the normal transform
    // without dividing by det, so a singular m gives no Inf.
    const glm::dmat3 l(linear);
    glm::dmat3 cof;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            // cofactor(r, c) from the 2x2 minor that skips row r and column c.
            const int c0 = (c + 1) % 3, c1 = (c + 2) % 3, r0 = (r + 1) % 3, r1 = (r + 2) % 3;
            cof[c][r] = l[c0][r0] * l[c1][r1] - l[c1][r0] * l[c0][r1];
        }
    }
    const double sign = det < 0.0f ? -1.0 : 1.0;
    for (glm::vec3& p : mesh.positions) p = linear * p + offset;
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
        const glm::dvec3 nrm =
            normalize_or(sign * (cof * glm::dvec3(mesh.normals[v])), glm::dvec3(fallback_normal));
        mesh.normals[v] = glm::vec3(nrm);
    }
    for (std::size_t v = 0; v < mesh.tangents.size(); ++v) {
        glm::dvec3 t = l * glm::dvec3(mesh.tangents[v]);
        glm::dvec3 nrm = v < mesh.normals.size() ? glm::dvec3(mesh.normals[v]) : glm::dvec3(0.0);
        t -= nrm * glm::dot(nrm, t);
        glm::dvec3 fallback = glm::length(nrm) > 0.5 ? any_perpendicular(nrm) : glm::dvec3(1, 0, 0);
        const float w = mesh.tangents[v].w * static_cast<float>(sign);
        mesh.tangents[v] = glm::vec4(glm::vec3(normalize_or(t, fallback)), w);
    }
    if (det < 0.0f)
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
            std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
}

}  // namespace gfx
