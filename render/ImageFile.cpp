#include "ImageFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <set>

namespace strata::render {
namespace {

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

} // namespace

std::optional<QString> imageFormatForPath(const QString& path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext == QLatin1String("png")) return QStringLiteral("png");
    if (ext == QLatin1String("jpg") || ext == QLatin1String("jpeg")) return QStringLiteral("jpg");
    if (ext == QLatin1String("tif") || ext == QLatin1String("tiff")) return QStringLiteral("tif");
    if (ext == QLatin1String("exr")) return QStringLiteral("exr");
    return std::nullopt;
}

std::optional<QString> writeImage(const QString& path, const RenderedImage& image,
                                  const ImageWriteOptions& options, const QByteArray& projectJson)
{
    const auto format = imageFormatForPath(path);
    if (!format)
        return QStringLiteral("%1: unknown image format '.%2' (use .png, .jpg, .tif or .exr)")
            .arg(path, QFileInfo(path).suffix());
    const bool exr = *format == QLatin1String("exr");
    int depth = options.bitDepth;
    if (depth == 0) depth = exr ? 16 : 8;
    const std::set<int> allowed =
        exr ? std::set<int>{16, 32}
            : (*format == QLatin1String("jpg") ? std::set<int>{8} : std::set<int>{8, 16});
    if (!allowed.count(depth))
        return QStringLiteral(
                   "%1: %2-bit is not available for .%3 (PNG/TIFF: 8 or 16, JPEG: 8, EXR: 16 or 32)")
            .arg(path)
            .arg(depth)
            .arg(*format);

    OIIO::TypeDesc fileType = exr ? (depth == 32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF)
                                  : (depth == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    OIIO::ImageSpec spec(image.width, image.height, 4, fileType);
    spec.attribute("Software", "Strata");
    if (!exr) spec.attribute("oiio:ColorSpace", "sRGB");
    if (exr || *format == QLatin1String("png"))
        spec.attribute(kProjectMetadataKey, std::string(projectJson.constData(), size_t(projectJson.size())));
    if (*format == QLatin1String("jpg")) spec.attribute("Compression", "jpeg:92");

    // Write next to the target under a temporary name with the same extension, then rename: a failed or
    // interrupted export never leaves a half file where the image should be.
    const QFileInfo info(path);
    const QString temporary = info.absoluteDir().filePath(
        QStringLiteral(".%1.strata-partial.%2").arg(info.completeBaseName(), info.suffix()));
    auto out = OIIO::ImageOutput::create(temporary.toStdString());
    if (!out) return QStringLiteral("%1: %2").arg(path, qs(OIIO::geterror()));
    if (!out->open(temporary.toStdString(), spec)) {
        const QString e = qs(out->geterror());
        QFile::remove(temporary);
        return QStringLiteral("%1: cannot write: %2").arg(path, e);
    }
    const bool ok = exr ? out->write_image(OIIO::TypeDesc::HALF, image.sceneLinear.data())
                        : out->write_image(OIIO::TypeDesc::UINT16, image.display.data());
    const QString e = ok ? QString() : qs(out->geterror());
    const bool closed = out->close();
    if (!ok || !closed) {
        QFile::remove(temporary);
        return QStringLiteral("%1: write failed: %2").arg(path, e.isEmpty() ? qs(out->geterror()) : e);
    }
    QFile::remove(path);
    if (!QFile::rename(temporary, path)) {
        QFile::remove(temporary);
        return QStringLiteral("%1: cannot move the finished image into place").arg(path);
    }
    return std::nullopt;
}

std::optional<QByteArray> readProjectFromImage(const QString& path, QString& error)
{
    const auto format = imageFormatForPath(path);
    if (!format || (*format != QLatin1String("png") && *format != QLatin1String("exr"))) {
        error = QStringLiteral("%1: only PNG and EXR images carry a Strata project").arg(path);
        return std::nullopt;
    }
    // Only the header is read, with the reader the extension names (no guessing among all formats).
    OIIO::ImageSpec config;
    config.attribute("oiio:try_all_readers", 0);
    auto in = OIIO::ImageInput::open(path.toStdString(), &config);
    if (!in) {
        error = QStringLiteral("%1: cannot read: %2").arg(path, qs(OIIO::geterror()));
        return std::nullopt;
    }
    const std::string json = in->spec().get_string_attribute(kProjectMetadataKey);
    in->close();
    if (json.empty()) {
        error = QStringLiteral("%1: this image carries no Strata project (only images exported by Strata do)")
                    .arg(path);
        return std::nullopt;
    }
    return QByteArray(json.data(), qsizetype(json.size()));
}

} // namespace strata::render
