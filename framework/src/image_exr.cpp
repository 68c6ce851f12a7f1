// OpenEXR reading and writing (image.h: load_exr, save_exr), through
// Debian's libopenexr (the C++ API of OpenEXR 3). Kept apart from image.cpp
// so that only this file sees OpenEXR's headers.
//
// Reading takes the first part of a scan-line or tiled file, its R, G and B
// channels (any pixel type, converted to float by the library) or, for a
// greyscale file, its Y channel copied to all three; the data window becomes
// the image (its origin is dropped). Writing stores 32-bit float R, G, B with
// ZIP compression: lossless, so a float image reads back bit for bit.
#include <gfx/error.h>
#include <gfx/files.h>
#include <gfx/image.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfVersion.h>

#include <cstring>
#include <exception>
#include <string>
#include <utility>

namespace gfx {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void exr_fail(const fs::path& path, const std::string& what) {
    throw InputError(path.string() + ": " + what);
}

// The file's bytes as an OpenEXR input stream: read_file reports a missing
// or unreadable file the same way for every format, and a read past the end
// becomes an exception that names the truncation.
class MemoryStream : public Imf::IStream {
  public:
    MemoryStream(const fs::path& path, const std::string& bytes)
        : Imf::IStream(path.c_str()), bytes_(bytes) {}
    bool read(char c[], int n) override {
        if (n < 0 || static_cast<std::size_t>(n) > bytes_.size() - pos_)
            throw std::runtime_error("file ends early (truncated)");
        std::memcpy(c, bytes_.data() + pos_, static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        return pos_ < bytes_.size();
    }
    uint64_t tellg() override { return pos_; }
    void seekg(uint64_t pos) override {
        pos_ = pos > bytes_.size() ? bytes_.size() : static_cast<std::size_t>(pos);
    }

  private:
    const std::string& bytes_;
    std::size_t pos_ = 0;
};

// The data window's size, refused outside 1 to max_image_side a side.
std::pair<int, int> checked_size(const fs::path& path, const Imath::Box2i& window) {
    const long long w = static_cast<long long>(window.max.x) - window.min.x + 1;
    const long long h = static_cast<long long>(window.max.y) - window.min.y + 1;
    if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side)
        exr_fail(path, "image size " + std::to_string(w) + "x" + std::to_string(h) +
                           " is out of range (1 to " + std::to_string(max_image_side) + " a side)");
    return {static_cast<int>(w), static_cast<int>(h)};
}

// Reads `path`, checks its magic number and opens it as an OpenEXR file for
// `read(file, window, w, h)` (the data window and its checked size). Every
// exception of the library becomes an InputError naming the file, one message
// for all of its readers.
template <typename Read>
auto open_exr(const fs::path& path, Read read) {
    const std::string bytes = read_file(path);
    if (bytes.size() < 4 || !Imf::isImfMagic(bytes.data()))
        exr_fail(path, "not an OpenEXR file (bad magic number)");
    try {
        // The header alone: InputFile reads no pixel until readPixels.
        MemoryStream stream(path, bytes);
        Imf::InputFile file(stream);
        const Imath::Box2i window = file.header().dataWindow();
        const auto [w, h] = checked_size(path, window);
        return read(file, window, w, h);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        exr_fail(path, std::string("truncated or corrupt OpenEXR file (") + e.what() + ")");
    }
}

}  // namespace

ImageRgbF load_exr(const fs::path& path) {
    return open_exr(path, [&](Imf::InputFile& file, const Imath::Box2i& window, int w, int h) {
        const Imf::ChannelList& channels = file.header().channels();
        const bool rgb = channels.findChannel("R") || channels.findChannel("G") ||
                         channels.findChannel("B");
        if (!rgb && !channels.findChannel("Y"))
            exr_fail(path, "OpenEXR file has no R, G, B or Y channel");
        ImageRgbF img(w, h);
        char* base = reinterpret_cast<char*>(img.pixels().data());
        Imf::FrameBuffer fb;
        const char* names[3] = {"R", "G", "B"};
        for (int c = 0; c < 3; ++c) {
            // Missing channels read as 0; a greyscale file's Y goes to all three below.
            fb.insert(rgb ? names[c] : "Y",
                      Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), window, sizeof(RgbF),
                                       sizeof(RgbF) * static_cast<std::size_t>(w)));
            if (!rgb) break;
        }
        file.setFrameBuffer(fb);
        file.readPixels(window.min.y, window.max.y);
        if (!rgb)
            for (RgbF& p : img.pixels()) p.g = p.b = p.r;
        return img;
    });
}

ImageInfo read_exr_info(const fs::path& path) {
    return open_exr(path, [](Imf::InputFile&, const Imath::Box2i&, int w, int h) {
        return ImageInfo{w, h, 32, false};
    });
}

void save_exr(const fs::path& path, const ImageRgbF& image) {
    const int w = image.width(), h = image.height();
    if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side)
        exr_fail(path, "cannot save an image of size " + std::to_string(w) + "x" + std::to_string(h));
    write_atomically(path, [&](const fs::path& tmp) {
        try {
            Imf::Header header(w, h);
            header.compression() = Imf::ZIP_COMPRESSION;
            const char* names[3] = {"R", "G", "B"};
            Imf::FrameBuffer fb;
            // OpenEXR's Slice takes a non-const pointer for reading and writing alike.
            char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels().data()));
            for (int c = 0; c < 3; ++c) {
                header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
                fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), sizeof(RgbF),
                                               sizeof(RgbF) * static_cast<std::size_t>(w)));
            }
            Imf::OutputFile file(tmp.c_str(), header);
            file.setFrameBuffer(fb);
            file.writePixels(h);
        } catch (const std::exception& e) {
            exr_fail(path, std::string("cannot be written (") + e.what() + ")");
        }
    });
}

}  // namespace gfx
