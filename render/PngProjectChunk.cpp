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

Result<std::optional<QByteArray>> readProjectChunk(const QString& path, qint64 maxBytes)
{
    auto failed = [&](const QString& why) { return fail(QStringLiteral("%1: %2").arg(path, why).toStdString()); };
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return failed(QStringLiteral("cannot read: %1").arg(describe(file)));
    if (file.read(kSignatureBytes) != QByteArray(kSignature, kSignatureBytes))
        return failed(QStringLiteral("cannot read: not a PNG file (it does not start with PNG's signature)"));
    const QByteArray prefix = keywordPrefix();
    for (;;) {
        const QByteArray header = file.read(kHeaderBytes);
        if (header.size() != kHeaderBytes)
            return failed(QStringLiteral("the file is truncated (it ends before its IEND chunk)"));
        const quint32 length = qFromBigEndian<quint32>(header.constData());
        const QByteArray type = header.sliced(4);
        if (length > kMaxChunkLength) return failed(QStringLiteral("damaged: a %1 chunk's length is not PNG's").arg(QString::fromLatin1(type)));
        if (type == "IEND") return std::optional<QByteArray>();
        if (type == "tEXt" && length >= quint32(prefix.size())) {
            const QByteArray start = file.read(prefix.size());
            if (start.size() != prefix.size()) return failed(QStringLiteral("the file is truncated"));
            if (start == prefix) {
                const qint64 textBytes = qint64(length) - prefix.size();
                if (textBytes > maxBytes)
                    return failed(QStringLiteral("the project it carries is %1 MiB, more than the %2 MiB a project may hold")
                                      .arg(double(textBytes) / (1024.0 * 1024.0), 0, 'f', 1)
                                      .arg(maxBytes / (1024 * 1024)));
                QByteArray text = file.read(textBytes);
                const QByteArray crc = file.read(kCrcBytes);
                if (text.size() != textBytes || crc.size() != kCrcBytes)
                    return failed(QStringLiteral("the file is truncated (inside the project it carries)"));
                if (qFromBigEndian<quint32>(crc.constData()) != crc32Of(text, crc32Of(prefix, crc32Of(type))))
                    return failed(QStringLiteral("damaged: the project it carries fails its checksum"));
                return std::optional<QByteArray>(std::move(text));
            }
            if (!file.seek(file.pos() + qint64(length) - prefix.size() + kCrcBytes))
                return failed(QStringLiteral("the file is truncated"));
            continue;
        }
        if (!file.seek(file.pos() + qint64(length) + kCrcBytes) || file.pos() > file.size())
            return failed(QStringLiteral("the file is truncated (it ends before its IEND chunk)"));
    }
}

} // namespace strata::render
