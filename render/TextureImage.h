#pragma once
// Loading texture images with OpenImageIO, defensively: allow-listed formats only, the header checked
// before any pixel is decoded, OIIO's error state checked even after a read that "succeeded" (truncated
// JPEG and TIFF files do that), every exception caught here. Pixels are kept as float (16-bit and float
// heights keep their precision) and converted from their colour space to scene-linear with OCIO.
// A file that cannot be used becomes a visible checker placeholder with a message naming it.

#include "ColourConfig.h"

#include <QString>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace strata::render {

struct TextureImage {
    int width = 0;
    int height = 0;
    int channels = 0;          // 1 (height, roughness, AO), 3 or 4
    std::vector<float> pixels; // rows top-down, channels interleaved, scene-linear or raw data
    int sourceBits = 0;        // bits per channel in the file (8, 16, 32), for messages and tests
    bool placeholder = false;
};

struct TextureLimits {
    int maxSide = 16384;
    double maxDecodedBytes = 1024.0 * 1024 * 1024; // as floats in memory
};

// The formats read: png, jpg/jpeg, tif/tiff, exr, tga (by the file name, before it is opened).
bool isAllowedTextureFile(const QString& path);
// The same by the format OpenImageIO detected in the data ("png", "jpeg", "tiff", "openexr", "targa").
bool isAllowedTextureFormat(const char* oiioFormatName);

// nullptr with `error` set (naming the file and the reason) when the file cannot be used.
std::shared_ptr<const TextureImage> loadTexture(const QString& path, const QString& colourSpace,
                                                const ColourConfig& colour, QString& error,
                                                const TextureLimits& limits = {});

// A magenta/black checker, impossible to mistake for a real texture.
std::shared_ptr<const TextureImage> checkerPlaceholder(int channels);

// Textures by path, colour space and file time: a file changed on disk is read again. Thread-safe.
class TextureCache {
public:
    explicit TextureCache(std::shared_ptr<const ColourConfig> colour);
    // Never fails: a missing or broken file gives the placeholder and `warning`.
    std::shared_ptr<const TextureImage> get(const QString& path, const QString& colourSpace, int channels,
                                            QString& warning);
    // What the cache already holds for the file (current as of its modification time), without reading
    // it: nullptr when it is not loaded, or failed to load. For the GUI thread, which must not decode.
    std::shared_ptr<const TextureImage> peek(const QString& path, const QString& colourSpace) const;
    size_t size() const;

private:
    struct Entry {
        std::filesystem::file_time_type time;
        std::shared_ptr<const TextureImage> image;
    };
    std::shared_ptr<const ColourConfig> colour_;
    mutable std::mutex mutex_;
    std::map<std::pair<QString, QString>, Entry> entries_;
};

} // namespace strata::render
