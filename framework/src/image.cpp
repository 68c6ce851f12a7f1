#include <gfx/image.h>

#include <gfx/error.h>
#include <gfx/files.h>

#include <stb_image.h>
#include <stb_image_write.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <system_error>

namespace gfx {
namespace fs = std::filesystem;

glm::vec4 to_vec4(const Rgba8& p) {
    return {from_unorm8(p.r), from_unorm8(p.g), from_unorm8(p.b), from_unorm8(p.a)};
}

float srgb_encode(float linear) {
    if (!(linear > 0.0f)) return 0.0f;
    if (linear >= 1.0f) return 1.0f;
    return linear <= 0.0031308f ? 12.92f * linear
                                : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
    if (!(encoded > 0.0f)) return 0.0f;
    if (encoded >= 1.0f) return 1.0f;
    return encoded <= 0.04045f ? encoded / 12.92f
                               : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
    throw InputError(path.string() + ": " + what);
}

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

// Asks stb for the size first, so that a header claiming a huge image is
// refused before anything is allocated.
void check_header(const fs::path& path, const std::string& bytes, const char* format) {
    int w = 0, h = 0, n = 0;
    if (!stbi_info_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                               static_cast<int>(bytes.size()), &w, &h, &n))
        fail(path, std::string("not a valid ") + format + " file (" + stbi_failure_reason() + ")");
    if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side)
        fail(path, "image size " + std::to_string(w) + "x" + std::to_string(h) +
                       " is out of range (1 to " + std::to_string(max_image_side) + " a side)");
}

void check_size(const fs::path& path, int w, int h) {
    if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side)
        fail(path, "cannot save an image of size " + std::to_string(w) + "x" + std::to_string(h));
}

bool has_png_signature(const std::string& b) {
    return b.size() >= 8 && std::memcmp(b.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
}

// stb's own size check fails over to "unknown image type" for a huge PNG;
// the IHDR chunk (always first, at byte 8) says the size plainly.
void check_png_size(const fs::path& path, const std::string& b) {
    if (b.size() < 24 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) return;
    auto be32 = [&](std::size_t at) {
        return static_cast<unsigned long long>(static_cast<unsigned char>(b[at])) << 24 |
               static_cast<unsigned long long>(static_cast<unsigned char>(b[at + 1])) << 16 |
               static_cast<unsigned long long>(static_cast<unsigned char>(b[at + 2])) << 8 |
               static_cast<unsigned long long>(static_cast<unsigned char>(b[at + 3]));
    };
    unsigned long long w = be32(16), h = be32(20);
    if (w == 0 || h == 0 || w > max_image_side || h > max_image_side)
        fail(path, "image size " + std::to_string(w) + "x" + std::to_string(h) +
                       " is out of range (1 to " + std::to_string(max_image_side) + " a side)");
}

// stb reads past the end of a Radiance file as zeros, so a cut file would
// load as black rows. Walks the scanlines (flat or new-style run-length) and
// returns what is missing; empty if complete or a layout stb will refuse.
std::string hdr_truncation(const std::string& b) {
    std::size_t pos = b.find("\n\n");
    if (pos == std::string::npos) return "truncated .hdr (header never ends)";
    pos += 2;
    std::size_t eol = b.find('\n', pos);
    if (eol == std::string::npos) return "truncated .hdr (no resolution line)";
    long long w = 0, h = 0;
    char tail = 0;
    std::string res = b.substr(pos, eol - pos);
    if (std::sscanf(res.c_str(), "-Y %lld +X %lld%c", &h, &w, &tail) != 2) return {};
    if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side) return {};
    pos = eol + 1;
    auto byte = [&](std::size_t at) { return static_cast<unsigned char>(b[at]); };
    const std::string cut = "truncated .hdr (scanline ";
    for (long long y = 0; y < h; ++y) {
        const bool rle_width = w >= 8 && w < 32768;
        if (rle_width && pos + 4 <= b.size() && byte(pos) == 2 && byte(pos + 1) == 2 &&
            !(byte(pos + 2) & 0x80)) {
            pos += 4;
            for (int channel = 0; channel < 4; ++channel) {
                long long left = w;
                while (left > 0) {
                    if (pos >= b.size())
                        return cut + std::to_string(y) + " of " + std::to_string(h) + ")";
                    int count = byte(pos++);
                    if (count > 128) {
                        count -= 128;
                        pos += 1;
                    } else {
                        if (count == 0) return {};  // stb reports bad RLE data itself
                        pos += static_cast<std::size_t>(count);
                    }
                    left -= count;
                }
                if (pos > b.size())
                    return cut + std::to_string(y) + " of " + std::to_string(h) + ")";
            }
        } else {
            // Flat pixels; stb reads the rest of the image flat from here.
            unsigned long long need = static_cast<unsigned long long>(h - y) * w * 4;
            if (b.size() - std::min(pos, b.size()) < need)
                return cut + std::to_string(y) + " of " + std::to_string(h) + ")";
            return {};
        }
    }
    return {};
}

}  // namespace

ImageRgba8 load_png(const fs::path& path) {
    std::string bytes = read_file(path);
    if (!has_png_signature(bytes)) fail(path, "not a PNG file (bad signature)");
    check_png_size(path, bytes);
    check_header(path, bytes, "PNG");
    int w = 0, h = 0, n = 0;
    std::unique_ptr<stbi_uc, StbFree> data(
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                              static_cast<int>(bytes.size()), &w, &h, &n, 4));
    if (!data) fail(path, std::string("truncated or corrupt PNG (") + stbi_failure_reason() + ")");
    ImageRgba8 img(w, h);
    std::memcpy(img.pixels().data(), data.get(), static_cast<std::size_t>(w) * h * 4);
    return img;
}

void save_png(const fs::path& path, const ImageRgba8& image) {
    check_size(path, image.width(), image.height());
    write_atomically(path, [&](const fs::path& tmp) {
        if (!stbi_write_png(tmp.c_str(), image.width(), image.height(), 4, image.pixels().data(),
                            image.width() * 4))
            fail(path, "cannot be written");
    });
}

ImageRgbF load_hdr(const fs::path& path) {
    std::string bytes = read_file(path);
    auto* p = reinterpret_cast<const stbi_uc*>(bytes.data());
    if (!stbi_is_hdr_from_memory(p, static_cast<int>(bytes.size())))
        fail(path, "not a Radiance .hdr file (missing #?RADIANCE header)");
    check_header(path, bytes, "Radiance .hdr");
    if (std::string cut = hdr_truncation(bytes); !cut.empty()) fail(path, cut);
    int w = 0, h = 0, n = 0;
    std::unique_ptr<float, StbFree> data(
        stbi_loadf_from_memory(p, static_cast<int>(bytes.size()), &w, &h, &n, 3));
    if (!data) fail(path, std::string("truncated or corrupt .hdr (") + stbi_failure_reason() + ")");
    ImageRgbF img(w, h);
    std::memcpy(img.pixels().data(), data.get(), static_cast<std::size_t>(w) * h * 3 * sizeof(float));
    return img;
}

void save_hdr(const fs::path& path, const ImageRgbF& image) {
    check_size(path, image.width(), image.height());
    write_atomically(path, [&](const fs::path& tmp) {
        if (!stbi_write_hdr(tmp.c_str(), image.width(), image.height(), 3,
                            &image.pixels().data()->x))
            fail(path, "cannot be written");
    });
}

// PFM: "PF\n<w> <h>\n<scale>\n" then rows of float RGB, bottom row first;
// a negative scale means little-endian (the only kind we write).
ImageRgbF load_pfm(const fs::path& path) {
    std::string bytes = read_file(path);
    std::istringstream in(bytes);
    std::string magic;
    in >> magic;
    if (magic != "PF") fail(path, magic == "Pf" ? "greyscale PFM is not supported" : "not a PFM file (expected PF)");
    long long w = 0, h = 0;
    double scale = 0;
    if (!(in >> w >> h >> scale)) fail(path, "malformed PFM header");
    if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side)
        fail(path, "image size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range");
    if (scale == 0.0 || !std::isfinite(scale)) fail(path, "PFM scale must be a non-zero number");
    in.get();  // the single whitespace after the scale
    std::size_t offset = static_cast<std::size_t>(in.tellg());
    std::size_t need = static_cast<std::size_t>(w * h * 3) * sizeof(float);
    if (bytes.size() < offset || bytes.size() - offset < need)
        fail(path, "truncated PFM (" + std::to_string(bytes.size() - std::min(offset, bytes.size())) +
                       " bytes of pixels, " + std::to_string(need) + " needed)");
    const bool little = scale < 0;
    ImageRgbF img(static_cast<int>(w), static_cast<int>(h));
    const char* src = bytes.data() + offset;
    for (long long row = 0; row < h; ++row) {
        for (long long x = 0; x < w; ++x) {
            float rgb[3];
            for (int c = 0; c < 3; ++c) {
                std::uint32_t u;
                std::memcpy(&u, src, 4);
                src += 4;
                if (!little) u = __builtin_bswap32(u);
                std::memcpy(&rgb[c], &u, 4);
            }
            img.at(static_cast<int>(x), static_cast<int>(h - 1 - row)) = {rgb[0], rgb[1], rgb[2]};
        }
    }
    return img;
}

void save_pfm(const fs::path& path, const ImageRgbF& image) {
    check_size(path, image.width(), image.height());
    write_atomically(path, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << "PF\n" << image.width() << " " << image.height() << "\n-1.0\n";
        for (int row = image.height() - 1; row >= 0; --row)
            out.write(reinterpret_cast<const char*>(&image.at(0, row)),
                      static_cast<std::streamsize>(image.width() * sizeof(RgbF)));
        out.close();
        if (!out) fail(path, "cannot be written");
    });
}

ImageRgbF load_float_image(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".hdr") return load_hdr(path);
    if (ext == ".pfm") return load_pfm(path);
    if (ext == ".exr") return load_exr(path);
    if (ext == ".png") {
        ImageRgba8 png = load_png(path);
        ImageRgbF out(png.width(), png.height());
        // from_unorm8 of all 256 values, looked up: three divisions a pixel
        // were most of the conversion's time.
        static const std::array<float, 256> value = [] {
            std::array<float, 256> t{};
            for (int q = 0; q < 256; ++q) t[static_cast<std::size_t>(q)] = from_unorm8(static_cast<std::uint8_t>(q));
            return t;
        }();
        for (std::size_t i = 0; i < png.pixels().size(); ++i) {
            const Rgba8& p = png.pixels()[i];
            out.pixels()[i] = {value[p.r], value[p.g], value[p.b]};
        }
        return out;
    }
    fail(path, "unknown image format '" + ext + "' (expected .png, .hdr, .pfm or .exr)");
}

}  // namespace gfx
