#include "PngProjectChunk.h"

#include "ImageFile.h"
#include "ZlibData.h"

#include <QFile>
#include <QtEndian>

#include <array>
#include <cstring>

namespace strata::render {
namespace {

constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
constexpr qsizetype kSignatureBytes = 8;
// A chunk: its data's length (4 bytes, big-endian, at most 2^31 - 1), its type (4), the data, then the
// CRC-32 of type and data (4).
constexpr qsizetype kHeaderBytes = 8;
constexpr qsizetype kCrcBytes = 4;
constexpr quint32 kMaxChunkLength = 0x7fffffffu;
// IEND, which has no data: its whole bytes, CRC included.
constexpr std::array<unsigned char, 12> kIend{0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};

// The keyword and the NUL that ends it: what the chunk's data starts with.
QByteArray keywordPrefix()
{
    return QByteArray(kProjectMetadataKey) + '\0';
}

QString describe(const QFile& file)
{
    return file.errorString();
}

} // namespace

Status appendProjectChunk(const QString& path, QByteArrayView json)
{
    auto failed = [&](const QString& why) { return fail(QStringLiteral("%1: %2").arg(path, why).toStdString()); };
    const QByteArray prefix = keywordPrefix();
    if (quint64(json.size()) + quint64(prefix.size()) > kMaxChunkLength)
        return failed(QStringLiteral("the project is too large for a PNG chunk"));
    QFile file(path);
    if (!file.open(QIODevice::ReadWrite)) return failed(describe(file));
    const qint64 size = file.size();
    std::array<unsigned char, kIend.size()> end{};
    if (size < kSignatureBytes + qint64(end.size()) || !file.seek(size - qint64(end.size())) ||
        file.read(reinterpret_cast<char*>(end.data()), qint64(end.size())) != qint64(end.size()) || end != kIend)
        return failed(QStringLiteral("not a PNG that ends in its IEND chunk"));
    // Over the old IEND: the chunk, then IEND again.
    const QByteArray type("tEXt");
    char header[kHeaderBytes];
    qToBigEndian(quint32(prefix.size() + json.size()), header);
    std::memcpy(header + 4, type.constData(), 4);
    char crc[kCrcBytes];
    qToBigEndian(crc32Of(json, crc32Of(prefix, crc32Of(type))), crc);
    const bool written = file.seek(size - qint64(end.size())) && file.write(header, kHeaderBytes) == kHeaderBytes &&
                         file.write(prefix) == prefix.size() &&
                         file.write(json.data(), json.size()) == json.size() &&
                         file.write(crc, kCrcBytes) == kCrcBytes &&
                         file.write(reinterpret_cast<const char*>(kIend.data()), qint64(kIend.size())) == qint64(kIend.size()) &&
                         file.flush();
    if (!written) return failed(QStringLiteral("the project could not be written into it: %1").arg(describe(file)));
    return {};
}

namespace {

// The text of a project chunk's data past its keyword: tEXt's as it is, zTXt's and iTXt's (which a tool
// that re-saves the image may write instead: ImageMagick compresses long texts) inflated when compressed.
Result<QByteArray> textOf(const QByteArray& type, QByteArray rest, qint64 maxBytes, const QString& path)
{
    auto failed = [&](const QString& why) { return fail(QStringLiteral("%1: %2").arg(path, why).toStdString()); };
    const auto tooLarge = [&](double bytes) {
        return failed(QStringLiteral("the project it carries is %1 MiB, more than the %2 MiB a project may hold")
                          .arg(bytes / (1024.0 * 1024.0), 0, 'f', 1)
                          .arg(maxBytes / (1024 * 1024)));
    };
    bool compressed = false;
    qsizetype at = 0;
    if (type == "zTXt") {
        compressed = true;
        at = 1; // the compression method, 0 (zlib) being the only one
        if (rest.isEmpty() || rest[0] != 0) return failed(QStringLiteral("damaged: the project's zTXt chunk is not zlib"));
    } else if (type == "iTXt") {
        // The compression flag and method, then the language tag and the translated keyword, each ended by NUL.
        if (rest.size() < 2 || (rest[0] != 0 && rest[0] != 1) || (rest[0] == 1 && rest[1] != 0))
            return failed(QStringLiteral("damaged: the project's iTXt chunk is not one PNG defines"));
        compressed = rest[0] == 1;
        const qsizetype language = rest.indexOf('\0', 2);
        const qsizetype translated = language < 0 ? -1 : rest.indexOf('\0', language + 1);
        if (translated < 0) return failed(QStringLiteral("damaged: the project's iTXt chunk is not one PNG defines"));
        at = translated + 1;
    }
    if (!compressed) {
        if (rest.size() - at > maxBytes) return tooLarge(double(rest.size() - at));
        return at == 0 ? std::move(rest) : rest.sliced(at);
    }
    bool over = false;
    std::optional<QByteArray> text = zlibInflateAtMost(QByteArrayView(rest).sliced(at), qsizetype(maxBytes), over);
    if (over) return tooLarge(double(maxBytes) + 1.0);
    if (!text) return failed(QStringLiteral("damaged: the project it carries does not inflate"));
    return std::move(*text);
}

} // namespace

Result<std::optional<QByteArray>> readProjectChunk(const QString& path, qint64 maxBytes)
{
    auto failed = [&](const QString& why) { return fail(QStringLiteral("%1: %2").arg(path, why).toStdString()); };
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return failed(QStringLiteral("cannot read: %1").arg(describe(file)));
    if (file.read(kSignatureBytes) != QByteArray(kSignature, kSignatureBytes))
        return failed(QStringLiteral("cannot read: not a PNG file (it does not start with PNG's signature)"));
    const QByteArray prefix = keywordPrefix();
    const qint64 size = file.size();
    for (;;) {
        const QByteArray header = file.read(kHeaderBytes);
        if (header.size() != kHeaderBytes)
            return failed(QStringLiteral("the file is truncated (it ends before its IEND chunk)"));
        const quint32 length = qFromBigEndian<quint32>(header.constData());
        const QByteArray type = header.sliced(4);
        if (length > kMaxChunkLength)
            return failed(QStringLiteral("damaged: a %1 chunk's length is not PNG's").arg(QString::fromLatin1(type)));
        if (qint64(length) + kCrcBytes > size - file.pos())
            return failed(QStringLiteral("the file is truncated (inside its %1 chunk)").arg(QString::fromLatin1(type)));
        if (type == "IEND") return std::optional<QByteArray>();
        const bool text = type == "tEXt" || type == "zTXt" || type == "iTXt";
        if (text && length >= quint32(prefix.size())) {
            const QByteArray start = file.read(prefix.size());
            if (start.size() != prefix.size()) return failed(QStringLiteral("the file is truncated"));
            if (start == prefix) {
                const qint64 restBytes = qint64(length) - prefix.size();
                // Text is at most the project's size; compressed, barely more at worst (zlib's stored blocks).
                if (restBytes > maxBytes + maxBytes / 256 + 4096)
                    return failed(QStringLiteral("the project it carries is %1 MiB, more than the %2 MiB a project may hold")
                                      .arg(double(restBytes) / (1024.0 * 1024.0), 0, 'f', 1)
                                      .arg(maxBytes / (1024 * 1024)));
                QByteArray rest = file.read(restBytes);
                const QByteArray crc = file.read(kCrcBytes);
                if (rest.size() != restBytes || crc.size() != kCrcBytes)
                    return failed(QStringLiteral("the file is truncated (inside the project it carries)"));
                if (qFromBigEndian<quint32>(crc.constData()) != crc32Of(rest, crc32Of(prefix, crc32Of(type))))
                    return failed(QStringLiteral("damaged: the project it carries fails its checksum"));
                Result<QByteArray> project = textOf(type, std::move(rest), maxBytes, path);
                if (!project) return fail(project.message());
                return std::optional<QByteArray>(std::move(*project));
            }
            if (!file.seek(file.pos() + qint64(length) - prefix.size() + kCrcBytes))
                return failed(QStringLiteral("the file is truncated"));
            continue;
        }
        if (!file.seek(file.pos() + qint64(length) + kCrcBytes))
            return failed(QStringLiteral("the file is truncated (it ends before its IEND chunk)"));
    }
}

} // namespace strata::render
