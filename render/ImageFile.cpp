#include "ImageFile.h"

#include "PngProjectChunk.h"
#include "ProjectFile.h"
#include "RegularFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include <unistd.h>

namespace strata::render {
namespace {

QString qs(const std::string& s)
{
    return QString::fromStdString(s);
}

// core's diagnostics (a message, or nullopt) as render's Status.
Status statusOf(const std::optional<QString>& problem)
{
    if (problem) return fail(problem->toStdString());
    return {};
}

// Why the image just written at `path` does not decode whole at width x height, or nullopt.
std::optional<QString> readBackError(const QString& path, int width, int height)
{
    OIIO::ImageSpec config;
    config.attribute("oiio:try_all_readers", 0);
    auto in = OIIO::ImageInput::open(path.toStdString(), &config);
    if (!in) return QStringLiteral("the written file does not read back: %1").arg(qs(OIIO::geterror()));
    if (in->spec().width != width || in->spec().height != height)
        return QStringLiteral("the written file reads back as %1 x %2").arg(in->spec().width).arg(in->spec().height);
    std::vector<unsigned char> pixels(size_t(width) * size_t(height) * size_t(in->spec().nchannels));
    const bool ok = in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::UINT8, pixels.data());
    const std::string late = in->geterror();
    in->close();
    if (!ok || !late.empty())
        return QStringLiteral("the written file is truncated (%1)").arg(late.empty() ? QStringLiteral("read failed") : qs(late));
    return std::nullopt;
}

// The display pixels at 8 bits, rounded to nearest: v * 255 / 65535 is never exactly halfway between two
// integers (65535 = 255 * 257 and 257 is odd), so this is the value OpenImageIO's conversion through float
// gives, at a tenth of its cost (it was half the time of writing a PNG).
std::vector<uint8_t> toEightBits(const std::vector<uint16_t>& pixels)
{
    std::vector<uint8_t> out(pixels.size());
    std::transform(pixels.begin(), pixels.end(), out.begin(),
                   [](uint16_t v) { return uint8_t((uint32_t(v) * 255u + 32767u) / 65535u); });
    return out;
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

Status imageWriteProblem(const QString& path, const ImageWriteOptions& options)
{
    const auto format = imageFormatForPath(path);
    if (!format)
        return fail(QStringLiteral("%1: unknown image format '.%2' (use .png, .jpg, .tif or .exr)")
                        .arg(path, QFileInfo(path).suffix())
                        .toStdString());
    const bool exr = *format == QLatin1String("exr");
    const int depth = options.bitDepth == 0 ? (exr ? 16 : 8) : options.bitDepth;
    const std::set<int> allowed =
        exr ? std::set<int>{16, 32}
            : (*format == QLatin1String("jpg") ? std::set<int>{8} : std::set<int>{8, 16});
    if (!allowed.count(depth))
        return fail(QStringLiteral(
                        "%1: %2-bit is not available for .%3 (PNG/TIFF: 8 or 16, JPEG: 8, EXR: 16 or 32)")
                        .arg(path)
                        .arg(depth)
                        .arg(*format)
                        .toStdString());
    return statusOf(checkReplaceable(path));
}

Status writeImage(const QString& path, const RenderedImage& image, const ImageWriteOptions& options,
                  const QByteArray& projectJson)
{
    if (Status writable = imageWriteProblem(path, options); !writable) return writable;
    const QString format = *imageFormatForPath(path);
    const bool exr = format == QLatin1String("exr");
    const int depth = options.bitDepth == 0 ? (exr ? 16 : 8) : options.bitDepth;

    OIIO::TypeDesc fileType = exr ? (depth == 32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF)
                                  : (depth == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    OIIO::ImageSpec spec(image.width, image.height, 4, fileType);
    spec.attribute("Software", "Strata");
    if (!exr) spec.attribute("oiio:ColorSpace", "sRGB");
    // A PNG's project is a chunk of Strata's own, appended once OpenImageIO has written the image
    // (render/PngProjectChunk.h: OpenImageIO keeps every string attribute for good). EXR's stays an
    // attribute of OpenImageIO's.
    const bool pngWithProject = format == QLatin1String("png") && !projectJson.isEmpty();
    if (exr) spec.attribute(kProjectMetadataKey, OIIO::string_view(projectJson.constData(), size_t(projectJson.size())));
    if (format == QLatin1String("jpg")) spec.attribute("Compression", "jpeg:92");
    // One PNG filter for every row ("up": each byte less the one above) instead of libpng's trial of all
    // five per row: a render of the default project at 1280x720 encodes in about half the time, 3% larger.
    if (format == QLatin1String("png")) spec.attribute("png:filter", 0x20); // PNG_FILTER_UP

    // Write next to the target under a unique temporary name with the same extension (OIIO picks its
    // writer by it), check it reads back whole, then rename: a failed, interrupted or concurrent export
    // never leaves a half file where the image should be, and anything but a regular file is not replaced.
    const QString target = replacementTarget(path);
    QString tempError;
    const QString temporary = createTemporaryBeside(target, tempError);
    if (temporary.isEmpty()) return fail(tempError.toStdString());
    auto failed = [&](const QString& what, const QString& why) -> Status {
        QFile::remove(temporary);
        const double bytes = double(image.width) * image.height * 4 * (depth / 8.0) + double(projectJson.size());
        return fail(QStringLiteral("%1: %2: %3")
                        .arg(path, what, writeFailureReason(temporary, qint64(bytes), why))
                        .toStdString());
    };
    auto out = OIIO::ImageOutput::create(temporary.toStdString());
    if (!out) return failed(QStringLiteral("cannot write"), qs(OIIO::geterror()));
    if (!out->open(temporary.toStdString(), spec)) return failed(QStringLiteral("cannot write"), qs(out->geterror()));
    const bool ok = exr        ? out->write_image(OIIO::TypeDesc::HALF, image.sceneLinear.data())
                    : depth == 8 ? out->write_image(OIIO::TypeDesc::UINT8, toEightBits(image.display).data())
                                 : out->write_image(OIIO::TypeDesc::UINT16, image.display.data());
    const QString e = ok ? QString() : qs(out->geterror());
    const bool closed = out->close();
    if (!ok || !closed) return failed(QStringLiteral("write failed"), e.isEmpty() ? qs(out->geterror()) : e);
    if (pngWithProject)
        if (Status appended = appendProjectChunk(temporary, projectJson); !appended)
            return failed(QStringLiteral("write failed"), QString::fromStdString(appended.message()));
    // Encoders do not all report a short write (a full disk gave a truncated PNG and success): the file
    // is decoded again, whole, before it may replace anything.
    if (auto broken = readBackError(temporary, image.width, image.height))
        return failed(QStringLiteral("write failed"), *broken);
    if (pngWithProject) {
        const Result<std::optional<QByteArray>> carried = readProjectChunk(temporary, projectJson.size());
        if (!carried || !*carried || (*carried)->size() != projectJson.size())
            return failed(QStringLiteral("write failed"),
                          carried ? QStringLiteral("the project it carries does not read back")
                                  : QString::fromStdString(carried.message()));
    }
    // On the disk before it replaces anything: a power cut after the rename must not leave an empty file
    // where the old image was (core/RegularFile.cpp's atomic writes do the same).
    if (QFile written(temporary); !written.open(QIODevice::ReadOnly) || ::fsync(written.handle()) != 0)
        return failed(QStringLiteral("write failed"), QStringLiteral("the file could not be flushed to the disk"));
    return statusOf(replaceWith(temporary, target));
}

Result<QByteArray> readProjectFromImage(const QString& path)
{
    auto failed = [](const QString& message) { return fail(message.toStdString()); };
    const auto format = imageFormatForPath(path);
    if (!format || (*format != QLatin1String("png") && *format != QLatin1String("exr")))
        return failed(QStringLiteral("%1: only PNG and EXR images carry a Strata project").arg(path));
    if (auto notRegular = checkRegularFile(path)) return failed(QStringLiteral("%1: %2").arg(path, *notRegular));
    const auto none = [&] {
        return failed(
            QStringLiteral("%1: this image carries no Strata project (only images exported by Strata do)").arg(path));
    };
    if (*format == QLatin1String("png")) {
        Result<std::optional<QByteArray>> chunk = readProjectChunk(path, kMaxProjectFileBytes);
        if (!chunk) return fail(chunk.message());
        if (!*chunk || (*chunk)->isEmpty()) return none();
        return std::move(**chunk);
    }
    // Only the header is read, with the reader the extension names (no guessing among all formats).
    OIIO::ImageSpec config;
    config.attribute("oiio:try_all_readers", 0);
    auto in = OIIO::ImageInput::open(path.toStdString(), &config);
    if (!in) return failed(QStringLiteral("%1: cannot read: %2").arg(path, qs(OIIO::geterror())));
    const std::string json = in->spec().get_string_attribute(kProjectMetadataKey);
    in->close();
    // The rule for project files holds for the project an image carries.
    if (qint64(json.size()) > kMaxProjectFileBytes)
        return failed(QStringLiteral("%1: the project it carries is %2 MiB, more than the %3 MiB a project may hold")
                          .arg(path)
                          .arg(double(json.size()) / (1024.0 * 1024.0), 0, 'f', 1)
                          .arg(kMaxProjectFileBytes / (1024 * 1024)));
    if (json.empty()) return none();
    return QByteArray(json.data(), qsizetype(json.size()));
}

} // namespace strata::render
