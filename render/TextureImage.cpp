#include "TextureImage.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <string_view>

#include "RegularFile.h"

#include <QFile>
#include <QFileInfo>

namespace OCIO = OCIO_NAMESPACE;

namespace strata::render {
namespace {

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

// Converts interleaved pixels from `colourSpace` to scene-linear in place; raw data is left alone.
bool toSceneLinear(TextureImage& image, const QString& colourSpace, const ColourConfig& colour,
                   QString& error)
{
    if (image.channels < 3) return true; // single-channel maps are data
    try {
        auto cfg = colour.config();
        const std::string space = colourSpace.toStdString();
        if (!cfg->getColorSpace(space.c_str())) {
            error = QStringLiteral("colour space \"%1\" is not in the %2 OCIO config")
                        .arg(colourSpace, qs(colour.source()));
            return false;
        }
        if (cfg->getColorSpace(space.c_str())->isData()) return true;
        auto cpu = cfg->getProcessor(space.c_str(), OCIO::ROLE_SCENE_LINEAR)->getDefaultCPUProcessor();
        OCIO::PackedImageDesc desc(image.pixels.data(), image.width, image.height, image.channels);
        cpu->apply(desc);
        return true;
    } catch (const std::exception& e) {
        error = QStringLiteral("converting from \"%1\": %2").arg(colourSpace, qs(e.what()));
        return false;
    }
}

} // namespace

bool isAllowedTextureFormat(const char* oiioFormatName)
{
    static const std::string_view allowed[] = {"png", "jpeg", "tiff", "openexr", "targa"};
    return std::find(std::begin(allowed), std::end(allowed), std::string_view(oiioFormatName)) != std::end(allowed);
}

bool isAllowedTextureFile(const QString& path)
{
    static const QStringList allowed = {"png", "jpg", "jpeg", "tif", "tiff", "exr", "tga"};
    return allowed.contains(QFileInfo(path).suffix().toLower());
}

std::shared_ptr<const TextureImage> loadTexture(const QString& path, const QString& colourSpace,
                                                const ColourConfig& colour, QString& error,
                                                const TextureLimits& limits)
{
    try {
        if (!isAllowedTextureFile(path)) {
            error = QStringLiteral("%1: .%2 is not a texture format Strata reads (PNG, JPEG, TIFF, EXR, TGA)")
                        .arg(path, QFileInfo(path).suffix());
            return nullptr;
        }
        if (!QFileInfo::exists(path)) {
            error = QStringLiteral("%1: file not found").arg(path);
            return nullptr;
        }
        // Every texture is read into memory first, from a regular file only and no larger than a decoded
        // texture may be: a FIFO or /dev/zero behind the name is refused here, never handed to OIIO's
        // format probe (where it hung). Bundled textures (":/textures/...") come the same way.
        QString readError;
        const auto fileBytes = readRegularFile(path, qint64(limits.maxDecodedBytes), readError);
        if (!fileBytes) {
            error = QStringLiteral("%1: %2").arg(path, readError);
            return nullptr;
        }
        // The reader the extension names, and no other: a file is never handed to every plugin in turn.
        OIIO::ImageSpec config;
        config.attribute("oiio:try_all_readers", 0);
        OIIO::Filesystem::IOMemReader memory(fileBytes->constData(), size_t(fileBytes->size()));
        void* proxy = &memory;
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        auto in = OIIO::ImageInput::open(path.toStdString(), &config, &memory);
        if (!in) {
            error = QStringLiteral("%1: cannot read: %2").arg(path, qs(OIIO::geterror()));
            return nullptr;
        }
        // What the file is, not what it is called: a BMP, GIF or WebP renamed *.png is refused.
        if (!isAllowedTextureFormat(in->format_name())) {
            error = QStringLiteral("%1: the file is %2 data, not a texture format Strata reads (PNG, JPEG, TIFF, "
                                   "EXR, TGA), whatever its name says")
                        .arg(path, QString::fromLatin1(in->format_name()));
            return nullptr;
        }
        const OIIO::ImageSpec& spec = in->spec();
        const double bytes =
            double(spec.width) * double(spec.height) * double(spec.nchannels) * sizeof(float);
        if (spec.width < 1 || spec.height < 1 || spec.width > limits.maxSide ||
            spec.height > limits.maxSide || bytes > limits.maxDecodedBytes || spec.nchannels < 1 ||
            spec.nchannels > 16) {
            error =
                QStringLiteral("%1: the file claims %2 x %3 pixels of %4 channels (%5 MiB decoded); textures "
                               "are limited to %6 pixels a side and %7 MiB")
                    .arg(path)
                    .arg(spec.width)
                    .arg(spec.height)
                    .arg(spec.nchannels)
                    .arg(bytes / (1024.0 * 1024.0), 0, 'f', 0)
                    .arg(limits.maxSide)
                    .arg(limits.maxDecodedBytes / (1024.0 * 1024.0), 0, 'f', 0);
            return nullptr;
        }
        auto image = std::make_shared<TextureImage>();
        image->width = spec.width;
        image->height = spec.height;
        image->channels = std::min(spec.nchannels, 4);
        image->sourceBits = int(spec.format.size() * 8);
        image->pixels.resize(size_t(image->width) * size_t(image->height) * size_t(image->channels));
        const bool ok = in->read_image(0, 0, 0, image->channels, OIIO::TypeDesc::FLOAT, image->pixels.data());
        // Truncated JPEG and TIFF files can return true with the problem only in the error state.
        const std::string late = in->geterror();
        in->close();
        if (!ok || !late.empty()) {
            error = QStringLiteral("%1: the image data is broken or truncated: %2")
                        .arg(path, late.empty() ? QStringLiteral("read failed") : qs(late));
            return nullptr;
        }
        QString colourError;
        if (!toSceneLinear(*image, colourSpace, colour, colourError)) {
            error = QStringLiteral("%1: %2").arg(path, colourError);
            return nullptr;
        }
        return image;
    } catch (const std::exception& e) {
        error = QStringLiteral("%1: %2").arg(path, qs(e.what()));
        return nullptr;
    }
}

std::shared_ptr<const TextureImage> checkerPlaceholder(int channels)
{
    auto image = std::make_shared<TextureImage>();
    image->width = image->height = 64;
    image->channels = channels;
    image->placeholder = true;
    image->pixels.resize(size_t(64 * 64 * channels));
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool on = ((x / 8) + (y / 8)) % 2 == 0;
            float* p = &image->pixels[size_t((y * 64 + x) * channels)];
            for (int c = 0; c < channels; ++c) p[c] = on ? (c == 1 ? 0.0f : 1.0f) : (c == 3 ? 1.0f : 0.0f);
            if (channels >= 4) p[3] = 1.0f;
        }
    return image;
}

TextureCache::TextureCache(std::shared_ptr<const ColourConfig> colour)
    : colour_(std::move(colour))
{
}

size_t TextureCache::size() const
{
    std::lock_guard lock(mutex_);
    return entries_.size();
}

std::shared_ptr<const TextureImage> TextureCache::peek(const QString& path, const QString& colourSpace) const
{
    std::error_code ec;
    const auto time = std::filesystem::last_write_time(path.toStdString(), ec);
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(std::make_pair(path, colourSpace));
    if (it == entries_.end()) return nullptr;
    // Qt resources (":/textures/...") have no file time and never change: what is cached is current.
    if (path.startsWith(QLatin1Char(':'))) return it->second.image;
    return !ec && it->second.time == time ? it->second.image : nullptr;
}

std::shared_ptr<const TextureImage> TextureCache::get(const QString& path, const QString& colourSpace,
                                                      int channels, QString& warning)
{
    std::error_code ec;
    const auto time = std::filesystem::last_write_time(path.toStdString(), ec);
    const auto key = std::make_pair(path, colourSpace);
    {
        std::lock_guard lock(mutex_);
        const auto it = entries_.find(key);
        // Qt resources have no file time and never change; files are current while their time is.
        const bool resource = path.startsWith(QLatin1Char(':'));
        if (it != entries_.end() && (resource || (!ec && it->second.time == time))) return it->second.image;
    }
    QString error;
    std::shared_ptr<const TextureImage> image = loadTexture(path, colourSpace, *colour_, error);
    if (!image) {
        warning = error;
        return checkerPlaceholder(channels);
    }
    std::lock_guard lock(mutex_);
    entries_[key] = {time, image};
    return image;
}

} // namespace strata::render
